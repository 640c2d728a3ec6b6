// Every bundled arm through the JS API, in Node against the built module: the
// Robotics Toolbox's 24 DH models load by name (Robot.models / Robot.model),
// and each one's fkine, jacob0 and manipulability equal the toolbox's own at
// random joint vectors inside its limits (tests/fixtures/dh-zoo.json, written
// by tests/fixtures/dh_zoo.py with roboticstoolbox-python 1.5.0); ikine solves
// the poses fkine makes (numerically for every arm but the PUMA family), a jog
// step moves the tool by what it asked, and a taught program plans and checks.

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
const { Robot } = api;
const zoo = JSON.parse(readFileSync(fileURLToPath(new URL('tests/fixtures/dh-zoo.json', root)), 'utf8'));

const flat = (rows) => rows.flat();
const maxDiff = (a, b) => {
  assert.equal(a.length, b.length);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
};

test('Robot.models names the paper\'s two tables and the toolbox\'s 24 DH models', () => {
  const names = Robot.models();
  assert.deepEqual(names.slice(0, 2), ['table1', 'table1AsPrinted']);
  assert.equal(names.length, 26);
  for (const name of Object.keys(zoo.models)) assert.ok(names.includes(name), name);
  assert.equal(Robot.model('table1').toJson(), Robot.puma560().toJson());
  assert.equal(Robot.model('table1AsPrinted').toJson(), Robot.puma560AsPrinted().toJson());
  const err = throwsKind(() => Robot.model('ur6'), 'UnknownModel', { model: 'ur6' });
  assert.ok(err.known.includes('ur5') && err.known.includes('table1'));
  // modelJson: each model's own text, which fromJson reads back into the same robot.
  for (const name of names) {
    const text = Robot.modelJson(name);
    const [a, b] = [Robot.model(name), Robot.fromJson(text)];
    assert.equal(b.toJson(), a.toJson(), name);
    assert.equal(JSON.parse(text).name, a.name, name);
    a.free();
    b.free();
  }
  throwsKind(() => Robot.modelJson('ur6'), 'UnknownModel', { model: 'ur6' });
});

test('every bundled arm: fkine to 1e-12, jacob0 to 1e-10 and manipulability equal the toolbox\'s', () => {
  for (const [name, { n, cases }] of Object.entries(zoo.models)) {
    const robot = Robot.model(name);
    assert.equal(robot.dof, n, name);
    assert.equal(robot.joints().length, n);
    for (const c of cases) {
      assert.ok(maxDiff(robot.fkine(c.q), flat(c.T)) <= 1e-12, `${name} fkine at ${c.q}`);
      assert.ok(maxDiff(robot.jacob0(c.q), flat(c.jacob0)) <= 1e-10, `${name} jacob0 at ${c.q}`);
      assert.ok(Math.abs(robot.manipulability(c.q) - c.manipulability) <= 1e-10, `${name} manipulability`);
      assert.equal(robot.fkineAll(c.q).length, 16 * n);
    }
  }
});

test('every bundled arm solves the poses its own fkine makes: ≥ 99 % to 1e-9, inside the limits', () => {
  let solved = 0;
  let tried = 0;
  for (const [name, { n, cases }] of Object.entries(zoo.models)) {
    const robot = Robot.model(name);
    const numeric = robot.ikSolver === 'numeric';
    // The toolbox's Puma560 (standard DH) is of the PUMA family: the closed form; every other arm numeric.
    assert.equal(numeric, name !== 'puma560', `${name}: ${robot.ikSolver}`);
    const mid = Float64Array.from(robot.joints(), (j) => (j.qlim[0] + j.qlim[1]) / 2);
    for (const c of cases) {
      tried++;
      const T = robot.fkine(c.q);
      let solutions;
      try {
        solutions = robot.ikine(T, mid);
      } catch (e) {
        assert.equal(e.kind, 'NotSolved', `${name}: ${e.message}`);
        continue;
      }
      assert.ok(solutions.length >= 1);
      const best = solutions[0];
      assert.equal(best.q.length, n);
      if (numeric) {
        assert.equal(best.config, null, 'a numeric solution has no configuration');
        assert.ok(solutions.every((s) => s.withinLimits));
      }
      if (best.withinLimits && maxDiff(robot.fkine(best.q), T) <= 1e-9) solved++;
    }
    if (numeric) {
      assert.equal(robot.configuration(cases[0].q), null, `${name} has no configuration labels`);
      assert.equal(robot.singularities(cases[0].q), null, `${name} has no named singularities`);
      assert.ok(robot.minSingularValue(cases[0].q) >= 0);
    }
    // The workspace: exact for the PUMA family, else the sampled reach envelope, which holds
    // the arm's own poses to within 6 % of its reach (99 % within 1 %: crates/kinematics/tests/reach.rs).
    const ws = robot.workspace();
    assert.equal(ws.kind, numeric ? 'sampled' : 'exact', name);
    if (numeric) {
      assert.equal(ws.samples, 20000);
      assert.deepEqual([ws.loops.length, ws.boundary.length], [1, 2 * ws.loops[0]]);
      let reach = 0;
      for (let i = 0; i < ws.boundary.length; i += 2) reach = Math.max(reach, Math.hypot(ws.boundary[i], ws.boundary[i + 1]));
      for (const c of cases) {
        const T = robot.fkine(c.q);
        assert.ok(robot.workspaceDistance([T[3], T[7], T[11]]) <= 0.06 * reach, `${name}: a pose of its own inside its envelope`);
        assert.equal(robot.workspaceDistance(T), robot.workspaceDistance([T[3], T[7], T[11]]), `${name}: a pose is its tool point`);
      }
      const far = robot.workspaceDistance([ws.frame[3] + 3 * reach, ws.frame[7], ws.frame[11]]);
      assert.ok(far >= 1.9 * reach, `${name}: a point three reaches away is outside (${far})`);
    }
  }
  assert.ok(solved >= 0.99 * tried, `solved ${solved} of ${tried}`);
});

test('robot.ikineLM solves the toolbox\'s own ikine_LM targets to 1e-9, where the toolbox reaches 1e-4', () => {
  const lm = JSON.parse(readFileSync(fileURLToPath(new URL('tests/fixtures/ikine-lm-baseline.json', root)), 'utf8'));
  let solved = 0;
  let tried = 0;
  for (const [name, m] of Object.entries(lm.models)) {
    const robot = Robot.model(name);
    for (const t of m.targets.slice(0, 10)) {
      tried++;
      const T = Float64Array.from(t.T.flat());
      try {
        const s = robot.ikineLM(T, t.q0);
        assert.equal(s.config, null);
        if (s.withinLimits && maxDiff(robot.fkine(s.q), T) <= 1e-9) solved++;
      } catch (e) {
        assert.equal(e.kind, 'NotSolved', `${name}: ${e.message}`);
      }
    }
  }
  assert.ok(solved >= 0.99 * tried, `ikineLM solved ${solved} of ${tried}`);
  assert.equal(lm.total.ikine_lm.success_1e9, 0, 'the toolbox\'s defaults stop at about 1e-4');
});

test('a jog step of every bundled arm moves the tool by what it asked, or says why not', () => {
  let moved = 0;
  for (const [name, { cases }] of Object.entries(zoo.models)) {
    const robot = Robot.model(name);
    const q = cases.map((c) => c.q).find((v) => robot.selfCollisions(v).every((k) => k.distance > 0));
    if (!q) continue;
    const before = robot.fkine(q);
    const jog = robot.jog(q, [0, 0, 0.001, 0, 0, 0], 'world');
    if (!jog.moved) {
      assert.ok(['NotSolved', 'Collision'].includes(jog.stoppedBy.kind), `${name}: ${jog.stoppedBy.message}`);
      continue;
    }
    moved++;
    const after = robot.fkine(jog.q);
    const want = Float64Array.from(before);
    want[11] += 0.001;
    assert.ok(maxDiff(after, want) <= 1e-9, `${name}: the tool moved 1 mm up and nothing else`);
    assert.ok(robot.withinLimits(jog.q));
  }
  // Arms of fewer than six joints cannot move straight up from every pose.
  assert.ok(moved >= 18, `${moved} arms jogged`);
});

test('a taught program of every bundled arm plans, checks and ends on its last point', () => {
  for (const [name, { n, cases }] of Object.entries(zoo.models)) {
    const robot = Robot.model(name);
    const program = {
      format: 'puma-pendant-program', version: 1, robot: name,
      points: [{ name: 'P1', q: cases[0].q }, { name: 'P2', q: cases[1].q }],
      start: 'P1',
      moves: [{ type: 'MoveJ', to: 'P2', duration: 2 }, { type: 'Wait', duration: 0.5 }, { type: 'MoveJ', to: 'P1', duration: 2 }],
    };
    const plan = robot.planProgram(program, { dt: 0.05 });
    assert.equal(plan.q.length, plan.n * n, name);
    assert.deepEqual(Array.from(plan.q.slice((plan.n - 1) * n)), cases[0].q);
    const check = robot.checkProgram(program, { dt: 0.05 });
    for (const p of check.problems) assert.equal(p.kind, 'Collision', `${name}: ${p.message}`);
    // A point of another arm's length is refused, naming it.
    const wrong = { ...program, points: [{ name: 'P1', q: [...cases[0].q, 0] }, program.points[1]] };
    const refused = robot.checkProgram(wrong, { dt: 0.05 });
    assert.equal(refused.ok, false);
    assert.equal(refused.problems[0].kind, 'InvalidProgram');
  }
});

test('a run from where the arm is, speed limits and ikine6s for arms of 3, 6 and 7 joints', () => {
  for (const name of ['planar3', 'ur5', 'panda']) {
    const robot = Robot.model(name);
    const { n, cases } = zoo.models[name];
    const program = {
      format: 'puma-pendant-program', version: 1, robot: name,
      points: [{ name: 'P1', q: cases[0].q }, { name: 'P2', q: cases[1].q }],
      start: 'P1', moves: [{ type: 'MoveJ', to: 'P2', duration: 2 }],
    };
    const run = robot.withApproach(program, cases[2].q);
    assert.deepEqual(run.points.map((p) => p.q.length), [n, n, n], `${name}: every point of the arm's length`);
    assert.deepEqual(run.points[0].q, cases[2].q);
    assert.deepEqual(run.points[1].q, cases[0].q);
    assert.equal(robot.planProgram(run, { dt: 0.05 }).q.length % n, 0);
    const slow = robot.checkProgram(program, { dt: 0.05, qdmax: new Array(n).fill(1e-3) });
    assert.ok(slow.problems.some((p) => p.kind === 'TooFast' && p.move === 0), name);
    throwsKind(() => robot.checkProgram(program, { qdmax: new Array(n + 1).fill(1) }), 'WrongLength', { expected: n });
    // No configurations: ikine6s says why at once.
    throwsKind(() => robot.ikine6s(robot.fkine(cases[0].q), 'lun'), name === 'ur5' ? 'UnsupportedGeometry' : 'InvalidModel');
  }
});

test('bad input to any arm is a worded error, never a panic', () => {
  const ur5 = Robot.model('ur5');
  throwsKind(() => ur5.fkine([0, 0, 0, 0, 0]), 'WrongLength', { expected: 6, length: 5 });
  throwsKind(() => ur5.A(7, 0), 'BadJointIndex', { index: 7, dof: 6 });
  const planar2 = Robot.model('planar2');
  throwsKind(() => planar2.fkine([0, 0, 0]), 'WrongLength', { expected: 2, length: 3 });
  throwsKind(() => planar2.fkine([0, NaN]), 'NotFinite');
  // A pose the two-link planar arm cannot reach: the numeric IK says so.
  const far = Float64Array.from([1, 0, 0, 10, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  throwsKind(() => planar2.ikine(far, [0, 0]), 'NotSolved');
  // And the module still works.
  assert.equal(planar2.fkine([0, 0]).length, 16);
});
