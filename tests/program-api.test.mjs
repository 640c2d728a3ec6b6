// Jogging and programs through the JS API, in Node against the built module
// (web/pkg/puma560.js): exact jog steps and every reason a jog stops, the
// paper's run as a one-move program, checks that find what the issue lists,
// and hostile programs and options that get an InvalidProgram (or a kind)
// and leave the module healthy.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { throwsKind } from './support/errors.mjs';

const root = new URL('../', import.meta.url);
const api = await import(new URL('web/pkg/puma560.js', root).href);
await api.default({
  module_or_path: readFileSync(fileURLToPath(new URL('web/pkg/puma560_bg.wasm', root))),
});
const { Robot, jtraj, colon } = api;
const robot = Robot.puma560();
const fixtures = JSON.parse(readFileSync(fileURLToPath(new URL('tests/fixtures/traj.json', root)), 'utf8'));

const QA = [0, 0, 0, 0, 0, 0];
const QB = [Math.PI / 2, 0, -Math.PI / 2, 0, 0, 0];
const deg = Math.PI / 180;

function maxDiff(a, b) {
  assert.equal(a.length, b.length);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}


/** The example program. */
const example = () => ({
  format: 'puma-pendant-program', version: 1, robot: 'puma560',
  points: [{ name: 'P1', q: [0, 0, 0, 0, 0, 0] }, { name: 'P2', q: [1.5708, 0, -1.5708, 0, 0, 0] }],
  start: 'P1',
  moves: [{ type: 'MoveJ', to: 'P2', duration: 1.96 },
    { type: 'MoveL', to: 'P1', duration: 2.5 },
    { type: 'Wait', duration: 0.5 }],
});

test('jog +10 mm in x, world and tool, is exact', () => {
  const q = [0.3, -0.6, -1.1, 0.4, 0.7, 0.2];
  const T = robot.fkine(q);
  const world = robot.jog(q, [0.01, 0, 0, 0, 0, 0], 'world');
  assert.equal(world.moved, true);
  assert.equal(world.stoppedBy, null);
  assert.ok(world.q instanceof Float64Array && !('free' in world));
  const Tw = robot.fkine(world.q);
  const expected = Float64Array.from(T);
  expected[3] += 0.01;
  assert.ok(maxDiff(Tw, expected) < 1e-12, `world: ${maxDiff(Tw, expected)}`);
  // It says what it aimed at, and nothing is outside.
  assert.ok(world.target instanceof Float64Array && maxDiff(world.target, expected) < 1e-15);
  assert.equal(world.outsideWorkspace, 0);
  // Tool: along the tool's own x axis, the first column of R.
  const tool = robot.jog(q, [0.01, 0, 0, 0, 0, 0], 'tool');
  const Tt = robot.fkine(tool.q);
  const e2 = Float64Array.from(T);
  e2[3] += 0.01 * T[0]; e2[7] += 0.01 * T[4]; e2[11] += 0.01 * T[8];
  assert.ok(maxDiff(Tt, e2) < 1e-12, `tool: ${maxDiff(Tt, e2)}`);
  assert.equal(robot.configuration(tool.q), robot.configuration(q));
});

test('a stopped jog says why and does not move', () => {
  const lim = robot.qlim();
  const atLimit = [lim[1], 0, -1, 0, 0.5, 0];
  // Turning about the waist further: the tool point on a circle about z.
  const T = robot.fkine(atLimit);
  const [x, y] = [T[3], T[7]];
  const a = 0.01;
  const d = [x * Math.cos(a) - y * Math.sin(a) - x, x * Math.sin(a) + y * Math.cos(a) - y, 0, 0, 0, a];
  const stop = robot.jog(atLimit, d, 'world');
  assert.equal(stop.moved, false);
  assert.deepEqual([...stop.q], atLimit);
  assert.equal(stop.stoppedBy.kind, 'OutOfLimits');
  assert.equal(stop.stoppedBy.joint, 1);
  assert.match(stop.stoppedBy.message, /joint 1/);
  const far = robot.jog(robot.named('qr'), [0, 0, 0.5, 0, 0, 0], 'world');
  assert.equal(far.stoppedBy.kind, 'Unreachable');
  assert.equal(far.stoppedBy.joint, null);
  assert.ok(far.stoppedBy.by > 0);
  // The target it could not reach, and how far outside the workspace it is: what
  // workspaceDistance says of that target (half a metre above the arm stretched up,
  // less a fraction of a millimetre, measured off the plane of the arm).
  const up = Float64Array.from(robot.fkine(robot.named('qr')));
  up[11] += 0.5;
  assert.ok(maxDiff(far.target, up) < 1e-15);
  assert.equal(far.outsideWorkspace, robot.workspaceDistance(up));
  assert.ok(far.outsideWorkspace > 0.499 && far.outsideWorkspace < 0.5, `${far.outsideWorkspace}`);
  assert.equal(stop.outsideWorkspace, 0, 'past the waist limit is still inside: the other shoulder reaches it');
  // Across the wrist singularity: about joint 5's axis from θ5 = +0.5° by −1°.
  const q = [0.3, -0.5, -1.0, 0.4, 0.5 * deg, 0.2];
  const frames = robot.fkineAll(q);
  const z5 = [frames[4 * 16 + 2], frames[4 * 16 + 6], frames[4 * 16 + 10]];
  const sing = robot.jog(q, [0, 0, 0, ...z5.map((v) => -v * deg)], 'world');
  assert.equal(sing.stoppedBy.kind, 'Singular');
  assert.equal(sing.stoppedBy.joint, 5);
  assert.equal(sing.stoppedBy.singularity, 'Wrist');
});

test('bad jog arguments throw with a kind', () => {
  throwsKind(() => robot.jog([0, 0, 0, 0, 0, 0], [0, 0, 0], 'world'), 'WrongLength');
  throwsKind(() => robot.jog([0, 0, 0, 0, 0, 0], [NaN, 0, 0, 0, 0, 0], 'world'), 'NotFinite');
  throwsKind(() => robot.jog([0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], 'base'), 'BadJogFrame');
  throwsKind(() => robot.jog([0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], 7), 'WrongType');
  throwsKind(() => robot.jog([0, 0, 0, 0, 0, 0], [1e3, 0, 0, 0, 0, 0], 'tool'), 'OutOfRange');
});

test("the paper's run is a one-move program", () => {
  const program = {
    format: 'puma-pendant-program', version: 1, robot: 'puma560',
    points: [{ name: 'qA', q: QA }, { name: 'qB', q: QB }], start: 'qA',
    moves: [{ type: 'MoveJ', to: 'qB', duration: 1.96 }],
  };
  const plan = robot.planProgram(program, { dt: 0.056 });
  assert.equal(plan.n, 36);
  const ref = jtraj(QA, QB, colon(0.056, 2));
  assert.ok(maxDiff(plan.q, ref.q) < 1e-12);
  assert.ok(maxDiff(plan.qd, ref.qd) < 1e-12);
  const fx = fixtures.paper_A_to_B;
  assert.ok(maxDiff(plan.q, fx.q.flat()) < 1e-12, 'and the toolbox');
  assert.equal(plan.t[35], 1.96);
  assert.deepEqual([...plan.move], new Array(36).fill(0));
  assert.deepEqual([...plan.ends], [1.96]);
  assert.deepEqual(plan.problems, []);
  // The same as JSON text.
  const again = robot.planProgram(JSON.stringify(program), { dt: 0.056 });
  assert.deepEqual(again.q, plan.q);
});

test('the example program plans and checks', () => {
  const plan = robot.planProgram(example());
  assert.equal(plan.n, 1 + 196 + 250 + 50);
  assert.equal(plan.q.length, plan.n * 6);
  assert.deepEqual([...plan.ends], [1.96, 4.46, 4.96]);
  const counts = [0, 0, 0];
  for (const m of plan.move) counts[m]++;
  assert.deepEqual(counts, [197, 250, 50]);
  const check = robot.checkProgram(example());
  assert.deepEqual(check, { ok: true, problems: [] });
});

test('check finds a point outside the limits and a line through a singularity', () => {
  const p = example();
  p.points[1].q = [1.5708, 1.2, -1.5708, 0, 0, 0];
  const c = robot.checkProgram(p);
  assert.equal(c.ok, false);
  const lim = c.problems.find((x) => x.kind === 'OutOfLimits');
  assert.equal(lim.move, 0);
  assert.equal(lim.point, 'P2');
  assert.equal(lim.joint, 2);
  assert.ok(lim.t > 0 && lim.t <= 1.96);
  assert.match(lim.message, /joint 2/);

  const a = [0.3, -0.5, -1.0, 0.4, 20 * deg, 0.2];
  const b = [0.3, -0.5, -1.0, 0.4, -20 * deg, 0.2];
  const line = {
    format: 'puma-pendant-program', version: 1, robot: 'puma560',
    points: [{ name: 'A', q: a }, { name: 'B', q: b }], start: 'A',
    moves: [{ type: 'MoveL', to: 'B', duration: 2 }],
  };
  const s = robot.checkProgram(line);
  const kinds = s.problems.map((x) => x.kind);
  assert.ok(kinds.includes('Singular') && kinds.includes('ConfigChange'), kinds.join());
  const sing = s.problems.find((x) => x.kind === 'Singular');
  assert.ok(Math.abs(sing.t - 1) <= 0.011, `halfway: ${sing.t}`);
  // TooFast with speed limits.
  const fast = robot.checkProgram(example(), { qdmax: [1, 1, 1, 1, 1, 1] });
  assert.equal(fast.problems[0].kind, 'TooFast');
  assert.equal(fast.problems[0].move, 0);
});

test('malformed programs are InvalidProgram with where', () => {
  const cases = [
    ['{', 'NotJson', ''],
    [42, 'WrongType', ''],
    [null, 'WrongType', ''],
    [{ ...example(), extra: 1 }, 'UnknownField', ''],
    [{ ...example(), moves: 'no' }, 'WrongType', 'moves'],
    [{ ...example(), start: 'P7' }, 'UnknownPoint', 'start'],
    [{ ...example(), points: [{ name: 'P1', q: [0, 0, 0] }] }, 'WrongType', 'points[0].q'],
    [{ ...example(), points: [{ name: 'P1', q: [0, 0, 0, 0, 0, NaN] }] }, 'WrongType', 'points[0].q[5]'],
    [{ ...example(), moves: [{ type: 'MoveJ', to: 'P2', duration: -1 }] }, 'BadDuration', 'moves[0].duration'],
    [{ ...example(), moves: [{ type: 'Jump', to: 'P2', duration: 1 }] }, 'UnknownMoveType', 'moves[0].type'],
    [{ ...example(), moves: [] }, 'NoMoves', 'moves'],
    [{ ...example(), version: 2 }, 'BadVersion', 'version'],
    [{ ...example(), format: 'x' }, 'BadFormat', 'format'],
  ];
  for (const [program, problem, path] of cases) {
    const e = throwsKind(() => robot.planProgram(program), 'InvalidProgram');
    assert.equal(e.problem, problem, `${JSON.stringify(program)?.slice(0, 60)}: ${e.message}`);
    assert.equal(e.path, path, e.message);
    const c = robot.checkProgram(program);
    assert.equal(c.ok, false);
    assert.equal(c.problems[0].kind, 'InvalidProgram');
    assert.equal(c.problems[0].problem, problem);
    // validateProgram reads the form alone: the same problems, nothing planned
    assert.deepEqual(robot.validateProgram(program), c);
  }
  // a well-formed program passes validateProgram whatever its motion (checkProgram finds the limit)
  const outside = { ...example(), points: example().points.map((p, i) => (i === 1 ? { ...p, q: [0, 0, 3, 0, 0, 0] } : p)) };
  assert.deepEqual(robot.validateProgram(outside), { ok: true, problems: [] });
  assert.equal(robot.checkProgram(outside).ok, false);
  const moveProblem = robot.checkProgram({ ...example(), moves: [{ type: 'Wait', duration: 1 }, { type: 'MoveL', to: 'Q', duration: 1 }] });
  assert.equal(moveProblem.problems[0].move, 1, 'the problem names its move');
});

test('hostile programs and options cannot break the module', () => {
  const cyclic = example();
  cyclic.self = cyclic;
  assert.equal(throwsKind(() => robot.planProgram(cyclic), 'InvalidProgram').problem, 'NotJson');
  const getter = example();
  Object.defineProperty(getter, 'moves', { enumerable: true, get() { throw new Error('boom'); } });
  throwsKind(() => robot.planProgram(getter), 'InvalidProgram');
  const proxy = new Proxy(example(), { ownKeys() { throw new Error('trap'); } });
  assert.equal(robot.checkProgram(proxy).problems[0].problem, 'NotJson');
  throwsKind(() => robot.planProgram('x'.repeat((1 << 20) + 1)), 'InvalidProgram');
  throwsKind(() => robot.planProgram(example(), { dt: 0 }), 'InvalidTime');
  throwsKind(() => robot.planProgram(example(), { dt: 1e-9 }), 'InvalidTime');
  throwsKind(() => robot.planProgram(example(), { dt: 'fast' }), 'WrongType');
  throwsKind(() => robot.planProgram(example(), { qdmax: [1, 2] }), 'WrongLength');
  throwsKind(() => robot.planProgram(example(), { get dt() { throw 42; } }), 'Unreadable');
  throwsKind(() => robot.planProgram(example(), 5), 'WrongType');
  const many = { ...example(), points: Array.from({ length: 1001 }, (_, i) => ({ name: `P${i}`, q: QA })) };
  assert.equal(throwsKind(() => robot.planProgram(many), 'InvalidProgram').problem, 'TooMany');
  // Afterwards the module is fine.
  assert.equal(robot.planProgram(example()).n, 497);
});

test('selfCollisions: lower limits bring the forearm to the pedestal; the named poses are clear', () => {
  const lower = Array.from({ length: 6 }, (_, i) => robot.qlim()[2 * i]);
  const contacts = robot.selfCollisions(lower);
  assert.equal(contacts[0].a, 'pedestal');
  assert.equal(contacts[0].b, 'link3');
  assert.ok(contacts[0].distance < 0.03);
  assert.ok(Object.getPrototypeOf(contacts[0]) === Object.prototype, 'a plain object');
  for (const name of ['qA', 'qB', 'qz', 'qr', 'qs', 'qn']) assert.deepEqual(robot.selfCollisions(robot.named(name)), [], name);
  throwsKind(() => robot.selfCollisions([0, 0]), 'WrongLength');
});

/** Jogs from `q` 2 mm at a time horizontally towards the waist axis until the jog stops. */
function jogTowardsTheAxis(q) {
  for (let n = 0; n < 400; n++) {
    const T = robot.fkine(q);
    const h = Math.hypot(T[3], T[7]);
    const jog = robot.jog(q, [-0.002 * T[3] / h, -0.002 * T[7] / h, 0, 0, 0, 0], 'world');
    if (!jog.moved) return { q, n, jog };
    q = jog.q;
  }
  return { q, n: 400, jog: null };
}

test('a jog into the pedestal stops with Collision; a jog away from it moves', () => {
  // Near the lower limits of joints 2 and 3 the wrist (link 5's hub) reaches the pedestal first.
  const start = [0.05, -3.22, -3.67, 0.24, 0.77, 0];
  const { q, n, jog } = jogTowardsTheAxis(start);
  assert.ok(n > 10, `${n} jogs before the stop`);
  assert.equal(jog.moved, false);
  assert.deepEqual([...jog.q], [...q], 'a stopped jog does not move');
  const why = jog.stoppedBy;
  assert.equal(why.kind, 'Collision');
  assert.equal(why.a, 'pedestal');
  assert.equal(why.b, 'link5');
  assert.ok(why.distance < 0 && why.distance > -0.005, `${why.distance}`);
  assert.equal(why.joint, null);
  assert.match(why.message, /^self-collision: pedestal and link5 would overlap \(surface distance -\d+\.\d mm\)$/);
  // Where it stopped nothing overlaps, and the way back is open.
  assert.ok(robot.selfCollisions(q).every((c) => c.distance >= 0));
  const T = robot.fkine(q);
  const h = Math.hypot(T[3], T[7]);
  const back = robot.jog(q, [0.002 * T[3] / h, 0.002 * T[7] / h, 0, 0, 0, 0], 'world');
  assert.equal(back.moved, true);
  assert.equal(back.stoppedBy, null);
});

test('checkProgram and planProgram report a MoveJ through the pedestal as Collision', () => {
  const program = {
    format: 'puma-pendant-program', version: 1, robot: 'puma560', start: 'A',
    points: [{ name: 'A', q: [0.02, -3.4, -3.77, 0.22, 0.56, 0] }, { name: 'B', q: [-0.42, -3.86, -3.77, -0.26, -0.24, 0] }],
    moves: [{ type: 'Wait', duration: 0.5 }, { type: 'MoveJ', to: 'B', duration: 1 }],
  };
  const check = robot.checkProgram(program);
  assert.equal(check.ok, false);
  assert.equal(check.problems.length, 1, JSON.stringify(check.problems));
  const [p] = check.problems;
  assert.equal(p.kind, 'Collision');
  assert.equal(p.move, 1);
  assert.equal(p.point, null, 'both points are clear');
  assert.equal(p.a, 'pedestal');
  assert.equal(p.b, 'link5');
  assert.ok(p.distance < 0);
  assert.ok(p.t > 0.5 && p.t < 1.5, `${p.t}`);
  // The time is that of the first planned sample where two bodies overlap.
  const plan = robot.planProgram(program);
  assert.deepEqual(plan.problems, check.problems);
  let first = -1;
  for (let k = 0; k < plan.n && first < 0; k++) {
    if (robot.selfCollisions(plan.q.subarray(6 * k, 6 * k + 6)).some((c) => c.distance < 0)) first = k;
  }
  assert.equal(plan.t[first], p.t);
  assert.equal(plan.move[first], 1);
  // The example program stays clean.
  assert.deepEqual(robot.checkProgram(example()).problems, []);
});
