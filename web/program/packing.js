// A taught program in a link: its JSON, deflated (the browser's own
// CompressionStream, "deflate-raw") and written in base64url, so that
// `?prog=` survives any URL handling. A 3-point, 3-move program is about
// 260 characters this way against 780 as percent-encoded JSON. Reading a
// link only yields text; the wasm module decides whether it is a program
// (programStorage.readProgram), as for a file or localStorage.

/** The largest program text a link may unpack to, in bytes (guards against a deflate bomb). */
export const MAX_LINK_PROGRAM_BYTES = 1024 * 1024;

/** Program JSON `text` as the `prog=` value. */
export async function packProgram(text) {
  const stream = new Blob([text]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  const bytes = new Uint8Array(await new Response(stream).arrayBuffer());
  let binary = '';
  for (const b of bytes) binary += String.fromCharCode(b);
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/**
 * The program text of a `prog=` value. Rejects with an Error whose `kind`
 * is "BadLink" (`problem`: "NotBase64", "NotDeflate", "TooLarge",
 * "NotText") for anything that is not one.
 */
export async function unpackProgram(value) {
  const s = String(value).trim().replace(/-/g, '+').replace(/_/g, '/');
  let binary;
  try {
    if (!/^[A-Za-z0-9+/]*$/.test(s)) throw new Error('not base64url');
    binary = atob(s + '='.repeat((4 - (s.length % 4)) % 4));
  } catch {
    throw linkError('NotBase64');
  }
  const bytes = Uint8Array.from(binary, (c) => c.charCodeAt(0));
  const reader = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate-raw')).getReader();
  const chunks = [];
  let size = 0;
  try {
    for (;;) {
      const { done, value: chunk } = await reader.read();
      if (done) break;
      size += chunk.length;
      if (size > MAX_LINK_PROGRAM_BYTES) {
        reader.cancel().catch(() => {});
        throw linkError('TooLarge');
      }
      chunks.push(chunk);
    }
  } catch (e) {
    throw e.kind === 'BadLink' ? e : linkError('NotDeflate');
  }
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(concat(chunks, size));
  } catch {
    throw linkError('NotText');
  }
}

function concat(chunks, size) {
  const out = new Uint8Array(size);
  let at = 0;
  for (const c of chunks) {
    out.set(c, at);
    at += c.length;
  }
  return out;
}

function linkError(problem) {
  const e = new Error(`the link's program is not a packed program (${problem})`);
  e.kind = 'BadLink';
  e.problem = problem;
  return e;
}
