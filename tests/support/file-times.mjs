// A node:test reporter for `cargo xtask test`: one line per test file,
// `<file>\t<milliseconds>\t<ok|failed>`, which xtask reads back to print
// each file's time. It runs beside the spec reporter (the output for
// people), e.g. `node --test --test-reporter=spec
// --test-reporter-destination=stdout
// --test-reporter=./tests/support/file-times.mjs
// --test-reporter-destination=<file> tests/*.test.mjs`.
//
// A file's time is the whole run of its process: loading it, its hooks
// (launching Chromium) and its tests. Node 20 reports it as the file's own
// `test:complete` (named by its path, at nesting 0); later versions as a
// `test:summary` naming the file. Whichever comes first counts.

export default async function* fileTimes(source) {
  const seen = new Set();
  for await (const { type, data } of source) {
    let line = null;
    if (type === 'test:complete' && data.nesting === 0 && data.file && data.name === data.file) {
      line = [data.file, data.details.duration_ms, data.details.passed];
    } else if (type === 'test:summary' && data.file) {
      line = [data.file, data.duration_ms, data.success];
    }
    if (line && !seen.has(line[0])) {
      seen.add(line[0]);
      const [file, ms, passed] = line;
      yield `${file}\t${ms.toFixed(0)}\t${passed ? 'ok' : 'failed'}\n`;
    }
  }
}
