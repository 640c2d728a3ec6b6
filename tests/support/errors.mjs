// The JS API's refusals, for the Node tests: every one is an Error with a
// `kind`, a finished English message and its data as fields.

import assert from 'node:assert/strict';

/**
 * Calls `fn`, which must throw an Error of `kind` whose message is finished
 * (no `{placeholder}` left) and readable, and whose fields include `fields`.
 * Returns the error.
 */
export function throwsKind(fn, kind, fields = {}) {
  let err;
  try {
    fn();
  } catch (e) {
    err = e;
  }
  assert.ok(err instanceof Error, `expected an Error of kind ${kind}, got ${String(err)}`);
  assert.equal(err.kind, kind, `kind of "${err.message}"`);
  assert.equal(typeof err.message, 'string');
  assert.ok(err.message.length > 10, 'a message a student can read');
  assert.ok(!/\{\w+\}/.test(err.message), `a finished message: ${err.message}`);
  for (const [k, v] of Object.entries(fields)) assert.deepEqual(err[k], v, `field ${k} of "${err.message}"`);
  return err;
}
