// The course page of the host-protocol tests (tests/host/): a second local
// server, so another origin than the pendant's, and the helpers that open
// the page and drive its pendants through embed.js. `embed.test.mjs` uses
// it from 127.0.0.1 (another origin, the same site), `embed-cross-site`
// from localhost (another site, as a school's page is).

import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';

import { pendantUrl } from './browser.mjs';

const FILES = {
  '/': ['tests/host/index.html', 'text/html'],
  '/course.js': ['tests/host/course.js', 'text/javascript'],
  '/blank.html': ['tests/host/blank.html', 'text/html'],
  '/readme.html': ['tests/host/readme.html', 'text/html'],
};
const root = new URL('../../', import.meta.url);

/**
 * Serves the course page on a free port of 127.0.0.1; `hostname` is the
 * name its URL uses ('127.0.0.1' or 'localhost'). embed.js is not among its
 * files: the page imports it from the pendant's server.
 *
 * @returns {Promise<{url: string, close(): Promise<void>}>}
 */
export async function startCourseServer(hostname = '127.0.0.1') {
  const server = createServer(async (req, res) => {
    const path = new URL(req.url, 'http://x').pathname;
    if (path === '/readme.js') {
      res.writeHead(200, { 'content-type': 'text/javascript', 'cache-control': 'no-store' });
      res.end(await readmeScript());
      return;
    }
    const file = FILES[path];
    if (!file) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': file[1], 'cache-control': 'no-store' });
    res.end(await readFile(new URL(file[0], root)));
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  return {
    url: `http://${hostname}:${server.address().port}/`,
    close: () => new Promise((resolve) => server.close(resolve)),
  };
}

/**
 * The README's host-API example as `/readme.js`, run as written: the
 * pendant's folder is its server (embed.js imported from there, across
 * origins) and the names it leaves to the reader — `plot`, `cheer`,
 * `program` — are defined before it. `window.readme` says how it went.
 */
async function readmeScript() {
  const readme = await readFile(new URL('README.md', root), 'utf8');
  const from = readme.indexOf('```js\n', readme.indexOf('### The host API'));
  const snippet = readme.slice(from + 6, readme.indexOf('```', from + 6));
  const pendant = pendantUrl();
  const code = snippet
    .replaceAll("'./pendant/embed.js'", JSON.stringify(new URL('embed.js', pendant).href))
    .replaceAll("'./pendant/index.html'", JSON.stringify(new URL('index.html', pendant).href));
  const qA = [0, 0, 0, 0, 0, 0];
  const qB = [Math.PI / 2, 0, -Math.PI / 2, 0, 0, 0];
  const program = {
    format: 'puma-pendant-program', version: 1, robot: 'puma560', start: 'A',
    points: [{ name: 'A', q: qA }, { name: 'B', q: qB }], moves: [{ type: 'MoveJ', to: 'B', duration: 0.5 }],
  };
  const [imports, body] = splitImports(code);
  return `${imports}
window.readme = { poses: 0, cheers: 0 };
const plot = () => window.readme.poses++;
const cheer = () => window.readme.cheers++;
const program = ${JSON.stringify(program)};
try {
${body}
  window.readme.done = true;
  window.readme.pendant = p;
} catch (e) {
  window.readme.error = { kind: e.kind, message: e.message };
}
`;
}

/** The leading `import` lines of a module's text, and the rest. */
function splitImports(code) {
  const lines = code.split('\n');
  const n = lines.findIndex((l) => !l.startsWith('import '));
  return [lines.slice(0, n).join('\n'), lines.slice(n).join('\n')];
}

/**
 * Opens the course page at `hostUrl` in a new context of `browser` with its
 * two pendants ready, runs `fn({page, frames, info, context})`, then checks
 * that nothing logged an error. `query` adds to the page's parameters
 * (`lang`, `panels`, passed on to embedPendant).
 */
export async function withCourse(browser, hostUrl, fn, { query = {}, context: contextOptions } = {}) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 1100 }, ...contextOptions });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(`${m.text()} (${m.location()?.url})`));
  page.on('pageerror', (e) => errors.push(e.stack || e.message));
  try {
    const url = new URL(hostUrl);
    url.searchParams.set('pendant', new URL('index.html', pendantUrl()).href);
    for (const [k, v] of Object.entries(query)) if (v !== undefined) url.searchParams.set(k, v);
    await page.goto(url.href);
    const info = await page.evaluate(() => window.course.ready);
    assert.equal(info.length, 2);
    const frames = await Promise.all((await page.$$('iframe')).map((h) => h.contentFrame()));
    assert.equal(frames.length, 2, 'two pendant frames');
    await fn({ page, frames, info, context });
    assert.deepEqual(errors, [], 'no console or page errors');
  } finally {
    await context.close();
  }
}

/** `pendants[i][method](...args)` on the course page: `{ok, value}` or `{ok: false, error}` (the Error's fields). */
export const call = (page, i, method, ...args) => page.evaluate(
  async ([k, m, a]) => {
    try {
      return { ok: true, value: await window.course.pendants[k][m](...a) };
    } catch (e) {
      return { ok: false, error: { ...e, message: e.message, kind: e.kind } };
    }
  },
  [i, method, args],
);

/** The messages of `type` pendant `i` has sent so far. */
export const events = (page, i, type) => page.evaluate(([k, t]) => window.course.events[k].filter((m) => m.type === t), [i, type]);

/** The largest |a[k] − b[k]|. */
export const maxDiff = (a, b) => Math.max(...a.map((v, k) => Math.abs(v - b[k])));
