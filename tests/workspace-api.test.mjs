// The workspace through the JS API, in Node against the built module
// (web/pkg/puma560.js): robot.workspace()'s boundary and robot.workspaceDistance
// of points and poses, inside, outside and hostile.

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
const robot = Robot.puma560();
const deg = Math.PI / 180;

test('workspace() is the boundary in the arm plane, two loops for Table 1, and J1’s range', () => {
  const ws = robot.workspace();
  assert.ok(ws.boundary instanceof Float64Array);
  assert.deepEqual(ws.j1.map((v) => Math.round(v / deg)), [-160, 160]);
  assert.equal(ws.loops.length, 2);
  assert.equal(ws.loops.reduce((a, b) => a + b, 0) * 2, ws.boundary.length);
  assert.equal(ws.offset, 0.1491);
  assert.equal(ws.frame.length, 16);
  let far = 0;
  for (let i = 0; i < ws.loops[0] * 2; i += 2) far = Math.max(far, Math.hypot(ws.boundary[i], ws.boundary[i + 1]));
  assert.ok(Math.abs(far - (0.4318 + Math.hypot(0.0203, 0.4331))) < 1e-9, far);
  // Cached: the same numbers again.
  assert.deepEqual(robot.workspace().boundary, ws.boundary);
});

test('workspaceDistance: every pose inside the limits is inside, a point 12 mm beyond the reach is out by 12 mm', () => {
  const lim = robot.qlim();
  let worst = -Infinity;
  for (let k = 0; k < 500; k++) {
    const q = Array.from({ length: 6 }, (_, i) => lim[2 * i] + Math.random() * (lim[2 * i + 1] - lim[2 * i]));
    const T = robot.fkine(q);
    worst = Math.max(worst, robot.workspaceDistance(T), robot.workspaceDistance([T[3], T[7], T[11]]));
  }
  assert.ok(worst <= 1e-9, worst);
  // Pose B with the elbow fully stretched (q3 = −atan2(d4, a3) = −92.68°), 12 mm further out radially.
  const T = robot.fkine([Math.PI / 2, 0, -Math.atan2(0.4331, -0.0203), 0, 0, 0]);
  const p = [T[3], T[7], T[11]];
  const n = Math.hypot(...p);
  const d = robot.workspaceDistance(p.map((v) => (v * (n + 0.012)) / n));
  assert.ok(Math.abs(d - 0.012) < 1e-6, d);
  assert.ok(robot.workspaceDistance([0, 0, 0]) > 0.1, 'the shoulder itself is outside');
  // The IK agrees: that target is Unreachable.
  const far = Float64Array.from(T);
  [far[3], far[7], far[11]] = p.map((v) => (v * (n + 0.012)) / n);
  throwsKind(() => robot.ikine(far, [0, 0, 0, 0, 0, 0]), 'Unreachable');
});

test('workspaceDistance refuses what is not a point or a pose, with the usual kinds', () => {
  throwsKind(() => robot.workspaceDistance([1, 2]), 'WrongLength');
  throwsKind(() => robot.workspaceDistance(new Float64Array(6)), 'WrongLength');
  throwsKind(() => robot.workspaceDistance([0, NaN, 0]), 'NotFinite');
  throwsKind(() => robot.workspaceDistance(new Array(16).fill(0)), 'NotATransform');
  throwsKind(() => robot.workspaceDistance('x'), 'WrongType');
  throwsKind(() => robot.workspaceDistance(), 'WrongType');
  // Still healthy.
  assert.ok(robot.workspaceDistance([0.5, 0.2, 0.1]) < 0);
});
