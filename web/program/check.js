// Checking and planning a taught program with the wasm module: the one
// definition that the page runs in place for a short program and that
// programWorker.js runs off the page's thread for a long one (programRun.js
// decides which, by the number of samples). Everything here is plain data in
// and out, so that a worker's answer is the same value, copied.

import { thinTipPath } from '../motion/transport.js';

/**
 * How many samples `moves` ({duration} s each) give at step `dt` (s): what
 * a check costs, since every sample is checked (limits, reach, singularity,
 * speed, collision). The core counts the same way before it plans.
 */
export function sampleCount(moves, dt) {
  let n = 1;
  for (const m of moves) n += Math.floor(m.duration / dt) + 1;
  return n;
}

/**
 * A thrown error as a plain value that survives a worker's copy: its kind
 * and every own property of a plain type (the data fields, and the message
 * describeError falls back on), which a copied Error would lose.
 */
function plainError(e) {
  const out = { kind: 'Error' };
  if (e !== null && typeof e === 'object') {
    for (const k of Object.getOwnPropertyNames(e)) {
      const v = e[k];
      if (v === null || ['string', 'number', 'boolean'].includes(typeof v)) out[k] = v;
    }
  }
  return out;
}

/**
 * The problems of `program` as run from where the arm is (`here`, rad):
 * checked with the approach as move 0 (robot.withApproach) unless the arm is
 * at the start point, and given back numbered by the program's own moves
 * (the approach's as move -1) and timed on the program's own motion (the
 * approach's on its own). `approach` is move 0's duration, s, or null. A
 * program the module refuses is checked as it is (and says why).
 */
function checkFrom(robot, program, options, here) {
  let run = null;
  try {
    if (here) run = robot.withApproach(program, here, { qdmax: options.qdmax });
  } catch {
    /* an ill-formed program: its check says why */
  }
  const { problems } = robot.checkProgram(run ?? program, options);
  if (!run) return { problems, approach: null };
  const approach = run.moves[0].duration;
  const mine = (p) => (p.move === null ? p : { ...p, move: p.move - 1, t: p.move === 0 ? p.t : p.t - approach });
  // The arm's own pose as the start (in contact, say) is the approach's to report, not the program's.
  const theirs = (p) => !(p.move === null && p.point === run.start);
  return { problems: problems.filter(theirs).map(mine), approach };
}

/**
 * `robot.checkProgram` (from `here`, see checkFrom) and, unless the program
 * is malformed, `robot.planProgram` of `program` with `options` ({dt, qdmax}),
 * and the plan's tool positions for the plots and the view's trail:
 * `{problems, approach, plan, tips, trail}` (plan null for a malformed
 * program; tips and trail null without a motion of two samples or more), or
 * `{error}` (a plain value) when the module refuses the options (too many
 * samples).
 */
export function checkAndPlan(robot, program, options, here = null) {
  try {
    const { problems, approach } = checkFrom(robot, program, options, here);
    let plan = null;
    if (!problems.some((p) => p.kind === 'InvalidProgram')) plan = robot.planProgram(program, options);
    if (!plan || plan.n < 2) return { problems, approach, plan, tips: null, trail: null };
    return { problems, approach, plan, tips: robot.tipPositions(plan.q), trail: thinTipPath(robot, plan.q) };
  } catch (e) {
    return { error: plainError(e) };
  }
}

/** The typed arrays of a `checkAndPlan` result, to transfer rather than copy. */
export function buffersOf(out) {
  const arrays = out.plan ? [out.plan.t, out.plan.q, out.plan.qd, out.plan.qdd, out.plan.move, out.plan.ends, out.tips, out.trail] : [];
  return [...new Set(arrays.filter((a) => ArrayBuffer.isView(a)).map((a) => a.buffer))];
}
