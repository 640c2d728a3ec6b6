// The error schema is defined once, in the core (KinematicsError and its
// codes): the module's errorExamples() throws-as-data one Error of every kind
// and of every problem, reason and singularity code, and this test ties the
// page's side to it: every kind has its fields in ERROR_FIELDS with the types
// it says, and every catalogue words every example in its own language (no
// fallback to the module's English message).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { CATALOGUES, ERROR_FIELDS, FIELD_CHECKS, describeError, setLanguage } from '../web/i18n/index.js';

const root = new URL('../', import.meta.url);
const api = await import(new URL('web/pkg/puma560.js', root).href);
await api.default({
  module_or_path: readFileSync(fileURLToPath(new URL('web/pkg/puma560_bg.wasm', root))),
});


const examples = api.errorExamples();

test('every kind the module throws has its fields in ERROR_FIELDS, of the types it says', () => {
  const kinds = new Set(examples.map((e) => e.kind));
  assert.ok(kinds.size >= 23, `${kinds.size} kinds`);
  for (const e of examples) {
    assert.ok(e instanceof Error, e.kind);
    assert.ok(Object.hasOwn(ERROR_FIELDS, e.kind), `ERROR_FIELDS has no ${e.kind}`);
    for (const [field, type] of Object.entries(ERROR_FIELDS[e.kind])) {
      assert.ok(FIELD_CHECKS[type](e[field]), `${e.kind}.${field} is ${type}: ${JSON.stringify(e[field])}`);
    }
  }
});

test('every catalogue words every example in its own language', () => {
  try {
    for (const code of Object.keys(CATALOGUES)) {
      setLanguage(code);
      for (const example of examples) {
        // The module's own message replaced: a text that falls back to it shows the marker.
        const e = Object.assign(new Error('FALLBACK'), example);
        e.kind = example.kind;
        for (const prefs of [{ angle: 'deg', length: 'm' }, { angle: 'rad', length: 'mm' }]) {
          const text = describeError(e, prefs);
          assert.ok(!text.includes('FALLBACK'), `${code} ${e.kind} (${e.problem ?? e.reason ?? ''}) is worded by the catalogue: ${text}`);
          assert.ok(text.length > 10, `${code} ${e.kind}: ${text}`);
          assert.ok(!/undefined|NaN|\{\w+\}/.test(text.replace(/NaN \(not a number\)|非数值/g, '')), `${code} ${e.kind}: ${text}`);
          if (code === 'zh') assert.match(text, /[\u4e00-\u9fff]/, `zh ${e.kind} (${e.problem ?? e.reason ?? ''}): ${text}`);
        }
      }
    }
  } finally {
    setLanguage('en');
  }
});
