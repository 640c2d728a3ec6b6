// The JS API as a course page uses it, in Node against the built module
// (web/pkg/puma560.js): results are plain values, nothing a caller passes can
// break the module, and every refusal is an Error with a `kind` and its data.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { throwsKind } from './support/errors.mjs';

const root = new URL('../', import.meta.url);
const api = await import(new URL('web/pkg/puma560.js', root).href);
const exports = await api.default({
  module_or_path: readFileSync(fileURLToPath(new URL('web/pkg/puma560_bg.wasm', root))),
});
const { Robot, Viewer, jtraj, trapezoidal, ctraj, colon, tr2rpy, rpy2tr } = api;

/** Bytes of wasm memory (it only ever grows). */
const wasmBytes = () => exports.memory.buffer.byteLength;

const QB = [Math.PI / 2, 0, -Math.PI / 2, 0, 0, 0];
const TB = [0, 1, 0, -0.1491, 0, 0, 1, 0.8649, 1, 0, 0, -0.0203, 0, 0, 0, 1];

function maxDiff(a, b) {
  assert.equal(a.length, b.length);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

/** The module still works: a new Robot gives the paper's TB. */
function assertHealthy() {
  const r = Robot.puma560();
  assert.ok(maxDiff(r.fkine(QB), TB) < 1e-12, 'fkine(qB) = TB');
  r.free();
}


/** An array whose element 3 throws when read. */
function throwingArray(value = new Error('x')) {
  const bad = [0, 0, 0, 0, 0, 0];
  Object.defineProperty(bad, 3, { get() { throw value; } });
  return bad;
}

function detached(n) {
  const a = new Float64Array(n);
  structuredClone(a.buffer, { transfer: [a.buffer] });
  return a;
}

/** Every number reachable in `value` (typed arrays, arrays, objects). */
function* numbersIn(value, seen = new Set()) {
  if (typeof value === 'number') yield value;
  else if (ArrayBuffer.isView(value)) yield* value;
  else if (value && typeof value === 'object' && !(value instanceof Error) && !seen.has(value)) {
    seen.add(value);
    for (const v of Object.values(value)) yield* numbersIn(v, seen);
  }
}

/** No `free` anywhere in a result: it is plain data. */
function assertPlain(value, path = 'result') {
  if (value === null || typeof value !== 'object' || ArrayBuffer.isView(value)) return;
  if (value instanceof Error) return;
  assert.equal(value.free, undefined, `${path} has no free()`);
  const proto = Object.getPrototypeOf(value);
  assert.ok(proto === Object.prototype || proto === Array.prototype, `${path} is a plain object or array`);
  for (const [k, v] of Object.entries(value)) assertPlain(v, `${path}.${k}`);
}

test('every result is a plain value with no free()', () => {
  const r = Robot.puma560();
  const qA = r.named('qA');
  const T = r.fkine(QB);
  const t = colon(0.056, 2);
  const results = {
    ikine: r.ikine(T, qA),
    jtraj: jtraj(qA, QB, t),
    trapezoidal: trapezoidal(qA, QB, t),
    ctraj: ctraj(r.fkine(qA), T, t),
    robotCtraj: r.ctraj(r.fkine(qA), T, t),
    clamp: r.clamp([9, 9, 9, 9, 9, 9]),
    singularities: r.singularities(QB),
    dhTable: r.dhTable(),
    namedPoses: r.namedPoses(),
  };
  for (const [name, value] of Object.entries(results)) assertPlain(value, name);
  const s = results.ikine[0];
  assert.deepEqual(Object.keys(s).sort(), ['config', 'q', 'withinLimits', 'wristSingular']);
  assert.equal(s.config, 'lun');
  assert.ok(s.q instanceof Float64Array && maxDiff(s.q, QB) < 1e-12);
  const j = results.jtraj;
  assert.equal(j.n, 36);
  for (const k of ['q', 'qd', 'qdd']) assert.ok(j[k] instanceof Float64Array && j[k].length === 36 * 6, k);
  r.free();
});

test('200,000 unfreed ikine + jtraj calls leave wasm memory flat', () => {
  const r = Robot.puma560();
  const T = r.fkine(QB);
  const qA = r.named('qA');
  const t = colon(0.056, 2);
  for (let i = 0; i < 2000; i++) { r.ikine(T, qA); jtraj(qA, QB, t); }
  const before = wasmBytes();
  for (let i = 0; i < 200_000; i++) {
    r.ikine(T, qA);
    jtraj(qA, QB, t);
  }
  assert.equal(wasmBytes(), before, 'wasm memory did not grow');
  r.free();
});

test('an argument that throws while being read poisons nothing', () => {
  const r = Robot.puma560();
  const before = wasmBytes();
  for (let i = 0; i < 5000; i++) {
    const err = throwsKind(() => r.fkine(throwingArray()), 'Unreadable', { what: 'joint vector q' });
    assert.equal(err.cause.message, 'x');
  }
  throwsKind(() => r.ikine(TB, throwingArray()), 'Unreadable');
  throwsKind(() => jtraj(throwingArray(), QB, 10), 'Unreadable');
  const e42 = throwsKind(() => r.fkine(throwingArray(42)), 'Unreadable');
  assert.equal(e42.cause, 42, 'a thrown 42 is kept as the cause, not rethrown');
  for (let i = 0; i < 2000; i++) throwsKind(() => r.fkine(detached(6)), 'Unreadable');
  throwsKind(() => r.fkineInto(QB, detached(16)), 'Unreadable');
  assert.ok(wasmBytes() - before < 1 << 20, 'no memory leaked per refused call');
  assert.ok(maxDiff(r.fkine(QB), TB) < 1e-12, 'the same robot still works');
  r.free(); // not "borrowed"
  assertHealthy();
});

test('a proxy or a getter on the array itself cannot break it either', () => {
  const r = Robot.puma560();
  const proxy = new Proxy([0, 0, 0, 0, 0, 0], { get(t, k) { if (k === 'length') throw new Error('no'); return t[k]; } });
  throwsKind(() => r.fkine(proxy), 'Unreadable');
  // A typed array is read by its true length, whatever its `length` says.
  const sneaky = new Float64Array(6);
  Object.defineProperty(sneaky, 'length', { get() { throw new Error('no'); } });
  assert.ok(maxDiff(r.fkine(sneaky), r.fkine([0, 0, 0, 0, 0, 0])) === 0, 'a throwing length getter is not read');
  const liar = new Float64Array(64);
  Object.defineProperty(liar, 'length', { value: 6 });
  for (let i = 0; i < 2000; i++) throwsKind(() => r.fkine(liar), 'WrongLength', { expected: 6, length: 64 });
  const shortOut = new Float64Array(1);
  Object.defineProperty(shortOut, 'length', { value: 16 });
  throwsKind(() => r.fkineInto(QB, shortOut), 'WrongLength', { expected: 16, length: 1 });
  const tagged = { length: 6, 0: 0, 1: 0, 2: 0, 3: 0, 4: 0, 5: 0, [Symbol.toStringTag]: 'Float64Array' };
  throwsKind(() => r.fkine(tagged), 'WrongType');
  const out = new Float64Array(16);
  r.fkineInto(QB, out);
  assert.ok(maxDiff(out, TB) < 1e-12, 'fkineInto still writes the caller\u2019s array');
  r.free();
  assertHealthy();
});

test('a non-string where a string belongs is a WrongType error', () => {
  const r = Robot.puma560();
  const before = wasmBytes();
  throwsKind(() => Robot.fromJson(5), 'WrongType', { got: 'a number' });
  throwsKind(() => Robot.fromJson({ length: 1e8 }), 'WrongType');
  throwsKind(() => Robot.fromJson(null), 'WrongType');
  throwsKind(() => Robot.fromJson(undefined), 'WrongType');
  throwsKind(() => r.named(5), 'WrongType');
  throwsKind(() => r.named(null), 'WrongType');
  throwsKind(() => r.ikine6s(TB, 5), 'WrongType');
  throwsKind(() => tr2rpy(TB, {}), 'WrongType');
  throwsKind(() => rpy2tr([0, 0, 0], Symbol('s')), 'WrongType');
  throwsKind(() => Robot.fromJson('x'.repeat((1 << 20) + 1)), 'TooLong');
  assert.ok(wasmBytes() - before < 4 << 20, 'no memory grown for a refused string');
  r.free();
  assertHealthy();
});

test('a BigInt64Array or a string where a vector belongs is a WrongType error', () => {
  const r = Robot.puma560();
  throwsKind(() => r.fkine(new BigInt64Array(6)), 'WrongType');
  throwsKind(() => r.fkine('0,0,0,0,0,0'), 'WrongType');
  throwsKind(() => r.fkine({ length: 6 }), 'WrongType');
  throwsKind(() => r.fkine([0, 0, 0, 0, 0, 1n]), 'WrongType', { index: 6 });
  throwsKind(() => r.fkine(new Float64Array(1e7)), 'WrongLength', { expected: 6, length: 1e7 });
  throwsKind(() => r.fkineMany(new Array(7).fill(0)), 'WrongLength');
  assert.equal(r.fkine(new Float32Array(6)).length, 16, 'other numeric typed arrays convert');
  r.free();
});

test('wrong this, a freed object and a freed robot argument are kinds too', () => {
  const r = Robot.puma560();
  throwsKind(() => Robot.prototype.fkine.call({}, QB), 'WrongThis');
  throwsKind(() => Robot.prototype.fkine.call(undefined, QB), 'WrongThis');
  throwsKind(() => Object.getOwnPropertyDescriptor(Robot.prototype, 'name').get.call(5), 'WrongThis');
  throwsKind(() => Viewer.prototype.setPose.call({}, r, QB), 'WrongThis');
  r.free();
  throwsKind(() => r.fkine(QB), 'Freed');
  throwsKind(() => r.name, 'Freed');
  throwsKind(() => r.free(), 'Freed');
  const disposed = Robot.puma560();
  disposed[Symbol.dispose]();
  throwsKind(() => disposed.fkine(QB), 'Freed');
  disposed[Symbol.dispose](); // disposing twice (free() then `using`) is harmless
  r[Symbol.dispose]();
  assertHealthy();
});

test('errors carry their data in SI units', () => {
  const r = Robot.puma560();
  const lim = throwsKind(() => r.checkLimits([3, 0, 0, 0, 0, 0]), 'OutOfLimits', { joint: 1, value: 3 });
  assert.ok(Math.abs(lim.max - (160 * Math.PI) / 180) < 1e-15);
  const far = [1, 0, 0, 2, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  const reach = throwsKind(() => r.ikine(far, QB), 'Unreachable', { reason: 'TooFar' });
  assert.ok(reach.by > 1 && reach.by < 2, `by ${reach.by} m`);
  throwsKind(() => r.fkine([0, 0, 0]), 'WrongLength', { expected: 6, length: 3, what: 'joint vector q' });
  throwsKind(() => r.fkine([0, NaN, 0, 0, 0, 0]), 'NotFinite', { index: 2 });
  throwsKind(() => r.named('qX'), 'UnknownPose', { pose: 'qX' });
  const order = throwsKind(() => rpy2tr([0, 0, 0], 'abc'), 'BadRpyOrder');
  assert.equal(order.given, 'abc');
  r.free();
});

test('a huge reference vector returns promptly, and every answer reproduces T', () => {
  const r = Robot.puma560();
  const T = r.fkine(QB);
  for (const big of [6e16, 1e10, 1e16, 6e19, 1e154, 1e300, -6e16]) {
    const sols = r.ikine(T, [0, 0, 0, big, 0, 0]); // must answer, not refuse
    assert.equal(sols.length, 8);
    assert.ok(sols[0].withinLimits, 'inside the limits first');
    for (const s of sols) assert.ok(maxDiff(r.fkine(s.q), T) < 1e-9, `qref4 = ${big}: ${s.config}`);
    const qref = [0, 0, 0, big, 0, 0];
    try {
      assert.ok(maxDiff(r.fkine(r.ikine6s(T, 'lun', qref)), T) < 1e-9, `ikine6s, qref4 = ${big}`);
    } catch (e) {
      assert.equal(e.kind, 'OutOfLimits', e.message); // q4 kept at the reduced reference
    }
    const path = r.ctraj(r.fkine(r.named('qA')), T, 5, qref);
    const skipped = new Set(path.problems.map((p) => p.index));
    for (let k = 0; k < path.n; k++) {
      if (skipped.has(k)) continue;
      const qk = path.q.subarray(6 * k, 6 * k + 6);
      assert.ok(maxDiff(r.fkine(qk), path.T.subarray(16 * k, 16 * k + 16)) < 1e-9, `ctraj sample ${k}, qref4 = ${big}`);
    }
  }
  r.free();
});

test('tiny time steps give finite trajectories or an InvalidTime error', () => {
  const r = Robot.puma560();
  const q0 = r.named('qz');
  const ones = [1, 1, 1, 1, 1, 1];
  for (const t of [[0, 1e-160], [0, 5e-324], [0, 1e-300, 2e-300]]) {
    for (const f of [() => trapezoidal(q0, ones, t), () => jtraj(q0, ones, t), () => ctraj(TB, TB, t)]) {
      try {
        const out = f();
        for (const x of numbersIn(out)) assert.ok(Number.isFinite(x), `finite output for t = ${t}`);
      } catch (e) {
        assert.equal(e.kind, 'InvalidTime', e.message);
      }
    }
  }
  r.free();
});

// --- The fuzz: every function and method with hostile values. -------------

/** A fuzz argument for a failure message (some cannot be stringified). */
function show(value) {
  try {
    return typeof value === 'symbol' ? value.toString() : String(value);
  } catch {
    return '(an object that cannot be shown)';
  }
}

/** A small deterministic PRNG (mulberry32). */
function rng(seed) {
  return () => {
    seed |= 0; seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const SPECIAL = [NaN, Infinity, -Infinity, -0, 0, 1e308, -1e308, 5e-324, 1e16, 6e16, 1.5, -3];

function hostile(rand) {
  const pick = (a) => a[Math.floor(rand() * a.length)];
  const vec = (n) => Array.from({ length: n }, () => (rand() < 0.3 ? pick(SPECIAL) : (rand() - 0.5) * 6));
  const makers = [
    () => pick(SPECIAL),
    () => vec(pick([0, 1, 3, 5, 6, 7, 12, 16, 17, 36])),
    () => Float64Array.from(vec(pick([3, 6, 16]))),
    () => vec(6),
    () => vec(16),
    () => Array.from(TB),
    () => [...QB],
    () => pick(['', 'lun', 'rdf', 'xyz', 'zyx', 'qA', 'qB', 'abc', '{', '{"name":"x"}', '0,0,0,0,0,0']),
    () => pick([null, undefined, true, false, {}, [], () => 1, Symbol('s'), 10n, new Date(0)]),
    () => throwingArray(pick([new Error('x'), 42, undefined])),
    () => detached(pick([0, 6, 16])),
    () => new BigInt64Array(6),
    () => new Proxy([0, 0, 0, 0, 0, 0], { get() { throw new Error('proxy'); } }),
    () => ({ length: pick([6, 1e8, -1, NaN]) }),
    () => Object.defineProperty(new Float64Array(pick([1, 16, 64])), 'length', { value: pick([3, 6, 16]) }),
    () => pick([2, 10, 0, 1, 2.5, 1e6, 1e7, -5]),
  ];
  return pick(makers)();
}

test('fuzz: every call ends in a clean Error with a kind or a finite answer, and the module stays healthy', () => {
  const rand = rng(560);
  const robot = Robot.puma560();
  const methods = Object.getOwnPropertyNames(Robot.prototype).filter(
    (k) => !['constructor', 'free'].includes(k) && !k.startsWith('__') && typeof Object.getOwnPropertyDescriptor(Robot.prototype, k).value === 'function',
  );
  const functions = Object.entries(api).filter(([k, v]) => typeof v === 'function' && !/^[A-Z_]|^default$|^initSync$/.test(k));
  const statics = ['puma560', 'puma560AsPrinted', 'fromJson'];
  const calls = [
    ...methods.map((m) => [`robot.${m}`, (args) => robot[m](...args)]),
    ...functions.map(([k, f]) => [k, (args) => f(...args)]),
    ...statics.map((s) => [`Robot.${s}`, (args) => Robot[s](...args)]),
  ];
  assert.ok(calls.length > 30, `${calls.length} entry points`);
  let answers = 0;
  let refusals = 0;
  for (let i = 0; i < 30_000; i++) {
    if (i % 1000 === 0) assertHealthy();
    const [name, call] = calls[Math.floor(rand() * calls.length)];
    const args = Array.from({ length: Math.floor(rand() * 5) }, () => hostile(rand));
    let out;
    try {
      out = call(args);
    } catch (e) {
      assert.ok(e instanceof Error, `${name}: threw a non-Error ${String(e)}`);
      assert.equal(typeof e.kind, 'string', `${name}: an Error without kind: ${e.message}`);
      assert.ok(!/\{\w+(:\w+)?\}/.test(e.message), `${name}: a placeholder left in "${e.message}"`);
      refusals++;
      continue;
    }
    answers++;
    if (out instanceof Robot) { out.free(); continue; }
    for (const x of numbersIn(out)) if (!Number.isFinite(x)) assert.fail(`${name}(${args.map(show)}) gave ${x}`);
    assertPlain(out, name);
  }
  assert.ok(answers > 1000 && refusals > 1000, `${answers} answers, ${refusals} refusals`);
  robot.free();
  assertHealthy();
});

// --- Issue 16 §6: hostile input refused in milliseconds -----------------------------------

/** Runs `fn`, which must throw an Error of `kind` within `ms` milliseconds; returns it. */
function refusedWithin(ms, fn, kind, fields) {
  const start = performance.now();
  const err = throwsKind(fn, kind, fields);
  const took = performance.now() - start;
  assert.ok(took < ms, `refused in ${took.toFixed(0)} ms, more than ${ms}`);
  return err;
}

/** A small valid program. */
function smallProgram() {
  return {
    format: 'puma-pendant-program', version: 1, robot: 'puma560', start: 'A',
    points: [{ name: 'A', q: [0, 0, 0, 0, 0, 0] }, { name: 'B', q: [0.5, 0, -0.5, 0, 0, 0] }],
    moves: [{ type: 'MoveJ', to: 'B', duration: 1 }],
  };
}

test('a huge length is refused before anything is copied, at every entry point', () => {
  const r = Robot.puma560();
  // Array.from({ length: 1e9 }) once ran the process out of memory after 22 s.
  refusedWithin(200, () => r.checkProgram(smallProgram(), { qdmax: { length: 1e9 } }), 'WrongType',
    { what: 'joint speed limits qdmax' });
  refusedWithin(200, () => r.planProgram(smallProgram(), { qdmax: new Float64Array(1e7) }), 'WrongLength',
    { what: 'joint speed limits qdmax', max: 12, length: 1e7 });
  const long = [];
  long.length = 2 ** 32 - 1;
  refusedWithin(200, () => r.checkProgram(smallProgram(), { qdmax: long }), 'WrongLength');
  // A typed array as the program: JSON.stringify listed its 10⁷ keys (8 s) before anything was checked.
  const start = performance.now();
  const [check, ...others] = r.checkProgram(new Float64Array(9_999_996)).problems;
  assert.ok(performance.now() - start < 500, `checkProgram took ${performance.now() - start} ms`);
  assert.deepEqual(others, []);
  assert.equal(check.kind, 'InvalidProgram');
  assert.equal(check.problem, 'NotJson');
  assert.match(check.message, /longer than 1048576 characters/);
  refusedWithin(500, () => r.planProgram({ ...smallProgram(), points: new Float64Array(6e6) }), 'InvalidProgram',
    { problem: 'NotJson' });
  const sparse = [];
  sparse.length = 2 ** 32 - 1;
  refusedWithin(500, () => r.planProgram({ ...smallProgram(), moves: sparse }), 'InvalidProgram', { problem: 'NotJson' });
  refusedWithin(500, () => r.planProgram({ ...smallProgram(), robot: 'x'.repeat(2 ** 21) }), 'InvalidProgram',
    { problem: 'NotJson' });
  // Lists of numbers: the length is checked before the copy.
  refusedWithin(200, () => r.fkineMany(new Float64Array(6 * 2 ** 20)), 'WrongLength', { max: 6 * 2 ** 16 });
  refusedWithin(200, () => r.tipPositions(new Float64Array(6e6)), 'WrongLength', { max: 1_048_572 });
  assert.equal(r.fkineMany(new Float64Array(6 * 2 ** 16)).length, 16 * 2 ** 16);
  refusedWithin(200, () => jtraj(QB, QB, new Float64Array(1e7)), 'WrongLength');
  refusedWithin(200, () => r.tipPositions({ length: 1e9 }), 'WrongType');
  // Still fine: the small program plans, with qdmax as a plain array or a Float64Array.
  assert.equal(r.checkProgram(smallProgram(), { qdmax: [9, 9, 9, 9, 9, 9] }).ok, true);
  assert.equal(r.checkProgram(smallProgram(), { qdmax: new Float64Array(6).fill(9) }).ok, true);
  r.free();
  assertHealthy();
});

test('programToScript refuses a huge typed array in milliseconds', async () => {
  const { programToScript } = await import(new URL('web/pkg/script.js', root).href);
  // 4.4 s once, through a plain JSON.stringify.
  refusedWithin(500, () => programToScript(new Float64Array(6e6), 'python'), 'InvalidProgram', { problem: 'NotJson' });
  assert.match(programToScript(smallProgram(), 'python'), /^#!\/usr\/bin\/env python3\n# A PUMA560/);
  assertHealthy();
});

test('every sampled result is bounded in bytes, and a path’s problems in number', () => {
  const r = Robot.puma560();
  const before = wasmBytes();
  // 30 s and 2.2 GB once (875,917 problems, each holding an Error).
  const T0 = r.fkine(r.named('qn'));
  const far = api.xyzRpy2tr([3, 3, 3], [0, 0, 0]);
  const huge = refusedWithin(200, () => r.ctraj(T0, far, 1e6), 'InvalidTime', { problem: 'TooManySamples', value: 1e6 });
  const most = huge.limit;
  assert.ok(most > 1000 && most * 35 * 8 <= 8 * 2 ** 20, `${most} samples of 35 numbers fit 8 MiB`);
  const start = performance.now();
  const path = r.ctraj(T0, far, most);
  assert.ok(performance.now() - start < 5000, 'the largest path is made in seconds');
  assert.equal(path.n, most);
  assert.equal(path.problems.length, 100);
  assert.ok(path.moreProblems > most / 2, `${path.moreProblems} more problems`);
  assert.ok(path.problems.every((p) => p.error instanceof Error && p.error.kind === p.kind));
  // Joint and Cartesian trajectories, time vectors: each refused past its own limit.
  const joint = refusedWithin(200, () => jtraj(QB, QB, 1e6), 'InvalidTime', { problem: 'TooManySamples' });
  assert.ok(joint.limit * (19 * 8 + 4) <= 8 * 2 ** 20);
  assert.equal(jtraj(QB, QB, joint.limit).n, joint.limit);
  const cart = refusedWithin(200, () => ctraj(T0, far, 1e6), 'InvalidTime', { problem: 'TooManySamples' });
  assert.ok(cart.limit * 30 * 8 <= 8 * 2 ** 20);
  refusedWithin(200, () => api.timeVector(1, 1e-6), 'InvalidTime', { problem: 'StepTooSmall' });
  refusedWithin(200, () => colon(1e-6, 1), 'InvalidTime', { problem: 'StepTooSmall' });
  refusedWithin(200, () => trapezoidal(QB, QB, 2 ** 40), 'InvalidTime', { problem: 'TooManySamples' });
  throwsKind(() => jtraj(QB, QB, 2.5), 'InvalidTime', { problem: 'BadSampleCount' });
  // A program of 10⁶ samples (3–5 s and 300–470 MB once) is refused before it is planned.
  const long = { ...smallProgram(), moves: [{ type: 'MoveJ', to: 'B', duration: 3600 }, { type: 'Wait', duration: 3600 }] };
  refusedWithin(200, () => r.planProgram(long), 'InvalidTime', { problem: 'StepTooSmall' });
  assert.ok(wasmBytes() - before < 64 * 2 ** 20, `wasm memory grew by ${(wasmBytes() - before) / 2 ** 20} MiB`);
  r.free();
  assertHealthy();
});

test('a workspace point beyond the length limit is OutOfRange, as a transform’s translation is', () => {
  const r = Robot.puma560();
  // Once 0.1491, and −5.98e153 ("inside").
  for (const p of [[1e155, 0, 0], [1e154, 1e154, 1e154], [0, -2e6, 0]]) {
    throwsKind(() => r.workspaceDistance(p), 'OutOfRange', { what: 'point p', limit: 1e6 });
  }
  throwsKind(() => r.workspaceDistance([1, 0, 2e6, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), 'NotATransform');
  assert.ok(Math.abs(r.workspaceDistance([1e6, 0, 0]) - 1e6) < 2);
  assert.ok(r.workspaceDistance([0.5, 0.2, 0.3]) < 0);
  r.free();
});

test('a lone surrogate in a name or any other text is NotUnicode, not read as U+FFFD', () => {
  const r = Robot.puma560();
  // Both read as U+FFFD once: checkProgram passed and the Python script died with KeyError.
  const program = { ...smallProgram(), points: [{ name: '\uD800', q: [0, 0, 0, 0, 0, 0] }], start: '\uFFFD', moves: [{ type: 'Wait', duration: 1 }] };
  const [problem, ...rest] = r.checkProgram(program).problems;
  assert.deepEqual(rest, []);
  assert.equal(problem.kind, 'InvalidProgram');
  assert.equal(problem.problem, 'NotUnicode');
  assert.equal(problem.path, 'points[0].name');
  throwsKind(() => r.planProgram(JSON.stringify(program)), 'InvalidProgram', { problem: 'NotUnicode' });
  throwsKind(() => r.planProgram({ ...smallProgram(), moves: [{ type: 'MoveJ', to: 'B\uDC00', duration: 1 }] }),
    'InvalidProgram', { problem: 'NotUnicode', path: 'moves[0].to' });
  // A pair is one character, and fine.
  assert.equal(r.checkProgram({ ...smallProgram(), points: [{ name: '\uD83D\uDE00', q: [0, 0, 0, 0, 0, 0] }], start: '\uD83D\uDE00', moves: [{ type: 'Wait', duration: 1 }] }).ok, true);
  // Other texts: a jog frame, a pose name, a robot model.
  throwsKind(() => r.jog(QB, [0, 0, 0, 0, 0, 0], 'world\uD800'), 'NotUnicode', { what: 'jog frame' });
  throwsKind(() => r.named('q\uDFFF'), 'NotUnicode');
  const model = JSON.parse(r.toJson());
  model.name = 'x\uD800';
  throwsKind(() => Robot.fromJson(JSON.stringify(model)), 'Json');
  r.free();
  assertHealthy();
});

test('a Proxy whose getPrototypeOf throws is a kinded error as this, as an argument or as options', async () => {
  const { programToScript } = await import(new URL('web/pkg/script.js', root).href);
  const r = Robot.puma560();
  const hostile = new Proxy({}, { getPrototypeOf() { throw new Error('no prototype'); } });
  throwsKind(() => Robot.prototype.fkine.call(hostile, QB), 'WrongThis');
  throwsKind(() => Viewer.prototype.zoom.call(hostile, 2), 'WrongThis');
  throwsKind(() => programToScript(smallProgram(), 'python', { robot: hostile }), 'WrongThis');
  for (const call of [() => programToScript(smallProgram(), 'python', hostile), () => r.fkine(hostile), () => r.planProgram(smallProgram(), hostile), () => r.checkProgram(smallProgram(), hostile),
    () => r.planProgram(hostile), () => r.jog(QB, hostile, 'world'), () => jtraj(QB, QB, hostile)]) {
    let err;
    try { call(); } catch (e) { err = e; }
    if (err !== undefined) assert.ok(typeof err.kind === 'string', `${call}: ${err}`);
  }
  r.free();
  assertHealthy();
});
