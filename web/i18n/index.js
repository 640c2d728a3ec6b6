// The page's words: one catalogue per language with the same keys
// (en.js, zh.js; another language is one more import in CATALOGUES), `t(key,
// args)` for the page's own strings and `describeError(err, prefs)` for
// every error the page shows.
//
// Errors thrown by the wasm module carry `kind` and data fields in SI units
// (rad, m). ERROR_FIELDS below says which fields each kind needs and of
// what type; a catalogue turns them into words in the page's units. When a
// kind is unknown or its fields are missing (an older module, or an error
// from the page itself), describeError falls back to the Error's message.

import en from './en.js';
import { length, arm } from './words.js';
import zh from './zh.js';

/** Every catalogue, by language code. A new language adds one line here. */
export const CATALOGUES = { en, zh };

let current = en;

/** Switches the language of the strings built from now on (unknown codes keep the current one). */
export function setLanguage(code) {
  if (CATALOGUES[code]) current = CATALOGUES[code];
  return current.lang;
}

/** Words for the paper's PUMA560 (named bodies) or for another arm (numbered links). */
export function setArmWords({ paper }) {
  arm.paper = Boolean(paper);
}

/** Which arm the words are for now: `{paper}`. */
export function armWords() {
  return { paper: arm.paper };
}

/** The code of the current language, e.g. "en". */
export function language() {
  return current.lang;
}

/**
 * The fields each error kind of the wasm module carries and their types
 * ('string', 'number' — which may be NaN or ±Infinity —, 'integer',
 * 'string[]'). Every catalogue has an entry in `errors` for each kind here.
 */
export const ERROR_FIELDS = {
  WrongLength: { what: 'string', length: 'integer' }, // and expected, or multiple and max
  UnknownPart: { part: 'string' },
  Canvas: {},
  NotFinite: { what: 'string', index: 'integer', value: 'number' },
  OutOfLimits: { joint: 'integer', value: 'number', min: 'number', max: 'number' }, // and current (rad) where a motion stopped
  Unreachable: { reason: 'string', by: 'number' },
  NoSuchConfiguration: { config: 'string' },
  BadConfiguration: { given: 'string' },
  UnknownPose: { pose: 'string', known: 'string[]' },
  UnknownModel: { model: 'string', known: 'string[]' },
  BadJointIndex: { index: 'integer', dof: 'integer' },
  NotSolved: { seeds: 'integer' },
  Json: { detail: 'string' },
  InvalidModel: { problem: 'string' },
  InvalidTime: { problem: 'string' },
  NotATransform: { problem: 'string' },
  UnsupportedGeometry: { parameter: 'string', problem: 'string' },
  OutOfRange: { what: 'string', index: 'integer', value: 'number', limit: 'number' },
  BadRpyOrder: { given: 'string' },
  BadLanguage: { given: 'string', known: 'string[]' },
  WrongType: { what: 'string', expected: 'string', got: 'string' },
  Unreadable: { what: 'string' },
  TooLong: { what: 'string', max: 'integer' },
  NotUnicode: { what: 'string' },
  WrongThis: { what: 'string', className: 'string' },
  Freed: { what: 'string', className: 'string' },
  BadJogFrame: { given: 'string' },
  Singular: { singularity: 'string', joint: 'integer', jumps: 'jump[]' },
  ConfigChange: { from: 'string', to: 'string', joint: 'integer', jumps: 'jump[]' },
  TooFast: { joint: 'integer', value: 'number', limit: 'number', minDuration: 'number' },
  Collision: { a: 'string', b: 'string', distance: 'number' },
  InvalidProgram: { path: 'string', problem: 'string' },
  // the page's own (goal.js, host.js, programLink.js)
  BadGoal: { problem: 'string' },
  BadMessage: { problem: 'string', field: 'string' },
  NotRunnable: { problem: 'string' },
  BadLink: { problem: 'string' },
};

/** The checks of ERROR_FIELDS' types, by type name. */
export const FIELD_CHECKS = {
  string: (v) => typeof v === 'string',
  number: (v) => typeof v === 'number',
  integer: (v) => Number.isInteger(v),
  'string[]': (v) => Array.isArray(v) && v.every((x) => typeof x === 'string'),
  'jump[]': (v) => Array.isArray(v) && v.every((x) => Number.isInteger(x?.joint) && typeof x.by === 'number'),
};

/** The unit preferences as plain values, from the page's prefs store or a plain object. */
function unitPrefs(prefs) {
  if (prefs && typeof prefs.get === 'function') return { angle: prefs.get('angle'), length: prefs.get('length') };
  return { angle: prefs?.angle === 'rad' ? 'rad' : 'deg', length: prefs?.length === 'mm' ? 'mm' : 'm' };
}

/** "target is out of reach" → "Target is out of reach." (in Chinese, ending with "。"). */
function sentence(text) {
  const s = String(text).trim();
  if (s === '') return s;
  const first = s.charAt(0).toUpperCase() + s.slice(1);
  return /[.!?…。！？]$/.test(first) ? first : `${first}${current.fullStop ?? '.'}`;
}

/**
 * " The target is outside the workspace by 12.3 mm." for a distance (m) past a
 * micrometre, else "": what the IK panel, a stopped jog and a stopped drag add
 * to a reason that does not give it already (an Unreachable one does: its
 * `by` is this same distance).
 */
export function outsideWorkspace(distance, prefs) {
  if (!(distance > 1e-6)) return '';
  return ` ${t('workspace.outsideBy', { distance: length(distance, unitPrefs(prefs)) })}`;
}

/**
 * Why a motion toward a target stopped (`err`), with how far (m, or a
 * function giving it) the target is outside the workspace: an Unreachable
 * reason gives that distance itself (its `by`), any other gets
 * outsideWorkspace's sentence. So a message has one distance.
 */
export function describeStop(err, distance, prefs) {
  const text = describeError(err, prefs);
  if (err?.kind === 'Unreachable') return text;
  return text + outsideWorkspace(typeof distance === 'function' ? distance() : distance, prefs);
}

/**
 * The text the page shows for `err` (a thrown value) in the current
 * language and the page's units (`prefs`: the prefs store, or
 * {angle: 'deg'|'rad', length: 'm'|'mm'}). Always a sentence; never throws.
 */
export function describeError(err, prefs) {
  const p = unitPrefs(prefs);
  const kind = err?.kind;
  const spec = typeof kind === 'string' && Object.hasOwn(ERROR_FIELDS, kind) ? ERROR_FIELDS[kind] : null;
  const say = spec ? current.errors[kind] ?? en.errors[kind] : null;
  if (say && Object.entries(spec).every(([name, type]) => FIELD_CHECKS[type](err[name]))) {
    try {
      const text = say(err, p);
      if (typeof text === 'string' && text !== '') return sentence(text);
    } catch {
      /* a field the catalogue could not use: the message below */
    }
  }
  const message = err?.message ?? (err == null ? '' : String(err));
  return sentence(message || t('error.unknown'));
}

/**
 * The page's own string `key` ("joints.clamped", …) with `args`, in the
 * current language (English when the current catalogue lacks the key).
 */
export function t(key, args = {}) {
  const entry = current.text[key] ?? en.text[key];
  if (entry === undefined) return key;
  return typeof entry === 'function' ? entry(args) : entry;
}
