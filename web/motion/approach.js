// A run starts where the arm is (issue 16 §3): before a motion plays from a
// pose the arm is not at — a program or the A→B path started from elsewhere,
// a loop's return to its start, a "go to" — the arm first makes an approach,
// a MoveJ from where it is, planned and checked by the module like any
// taught move (its duration is the module's approachDuration, its problems
// checkProgram's). Nothing is snapped into place.

import { approachDuration } from '../pkg/puma560.js';
import { PROGRAM_FORMAT, PROGRAM_VERSION } from '../program/store.js';
import { severity } from '../core/problems.js';

/** The approach's sample step, s: the display rate. */
export const APPROACH_DT = 1 / 120;

/** Whether two joint vectors are the same to the last bit. */
export function sameQ(a, b) {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/**
 * The approach from `from` to `to` (rad): `{motion: null}` when the arm is
 * already there, `{motion}` (a planned one-move motion, `{n, t, q, tmax}`)
 * when it can be made, else `{problem}` (the first thing that stops it, a
 * module problem to word with describeError). `qdmax` (rad/s, six) paces
 * it, as a program's speed limit; omitted, 0.5 rad/s.
 */
export function planApproach(robot, from, to, { qdmax = null } = {}) {
  if (sameQ(from, to)) return { motion: null };
  const program = {
    format: PROGRAM_FORMAT, version: PROGRAM_VERSION, robot: 'puma560',
    points: [{ name: 'here', q: Array.from(from) }, { name: 'there', q: Array.from(to) }],
    start: 'here',
    moves: [{ type: 'MoveJ', to: 'there', duration: approachDuration(from, to, qdmax) }],
  };
  const options = { dt: APPROACH_DT, qdmax };
  let problems;
  try {
    ({ problems } = robot.checkProgram(program, options));
  } catch (e) {
    return { problem: e };
  }
  const bad = problems.find((p) => severity(p) === 'bad');
  if (bad) return { problem: bad };
  const plan = robot.planProgram(program, options);
  return { motion: { ...plan, tmax: plan.t[plan.n - 1] } };
}
