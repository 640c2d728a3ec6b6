// An exercise's goal: a pose the student must bring the tool to, given as
// a pose T (or x, y, z + RPY) or as joints (then the goal arm is drawn too),
// and a tolerance. The status — how far the tool is, and whether that is
// within the tolerance — follows every change of q; the view shows the goal
// frame. The distance is the wasm module's poseDistance (Rust), so nothing
// here computes geometry.

import { poseDistance, xyzRpy2tr } from '../pkg/puma560.js';
import { DEG_PER_RAD } from '../core/format.js';

/** How near counts as reached unless the exercise says otherwise: 5 mm and 2°. */
export const DEFAULT_TOL = Object.freeze({ pos: 0.005, ang: 2 / DEG_PER_RAD });

/**
 * @param {object} deps
 * @param {ReturnType<import('../core/state.js').createState>} deps.state
 * @param {object} deps.view the page's view (setGoal)
 * @param {ReturnType<import('../view/ghosts.js').createGhosts>} deps.ghosts the ghost arms (the goal arm is one)
 */
export function createGoal({ state, view, ghosts }) {
  let goal = null; // {T: Float64Array(16), q: Float64Array|null, tol: {pos, ang}}
  let status = null; // {reached, pos, ang}
  const listeners = new Set();

  /**
   * The goal as the exercise gives it — `{T}` (16 numbers, row-major),
   * `{xyz, rpy}` (m, rad; RPY zyx as the readout) or `{q}` (rad) — with an
   * optional `tol: {pos (m), ang (rad)}`. Throws the module's Error (with
   * `kind`) for a malformed pose, joints outside the limits or a pose out
   * of reach, and changes nothing then.
   */
  function set(spec) {
    if (spec === null || typeof spec !== 'object') throw goalError('NoGoal');
    const tol = readTol(spec.tol ?? goal?.tol ?? DEFAULT_TOL);
    let T;
    let q = null;
    if (spec.q !== undefined) {
      q = Float64Array.from(state.robot.checkLimits(spec.q));
      T = state.robot.fkine(q);
    } else if (spec.T !== undefined) {
      T = Float64Array.from(spec.T);
      poseDistance(T, T); // throws for anything that is not a pose
      state.robot.ikine6s(T); // throws Unreachable
    } else if (spec.xyz !== undefined && spec.rpy !== undefined) {
      T = xyzRpy2tr(spec.xyz, spec.rpy, 'zyx');
      state.robot.ikine6s(T);
    } else {
      throw goalError('NoGoal');
    }
    goal = { T, q, tol };
    view.setGoal(T);
    if (q) ghosts.set('goal', [{ q: Array.from(q), style: 'goal' }]);
    else ghosts.clear('goal');
    update(true);
  }

  function clear() {
    if (!goal) return;
    goal = null;
    status = null;
    view.setGoal(null);
    ghosts.clear('goal');
    for (const fn of listeners) fn(null);
  }

  /** Recomputes the status; tells listeners when it is new or `reached` changed. */
  function update(force = false) {
    if (!goal) return;
    const d = poseDistance(state.robot.fkine(state.q), goal.T);
    const reached = d.pos <= goal.tol.pos && d.ang <= goal.tol.ang;
    const changed = force || !status || status.reached !== reached;
    status = { reached, pos: d.pos, ang: d.ang };
    for (const fn of listeners) fn(status, { changed });
  }

  state.subscribe((q, { robotChanged }) => {
    if (!goal) return;
    if (robotChanged && goal.q) {
      // The goal arm's joints on the new model: the same joints, a new pose.
      try {
        goal.T = state.robot.fkine(state.robot.checkLimits(goal.q));
        view.setGoal(goal.T);
        ghosts.set('goal', [{ q: Array.from(goal.q), style: 'goal' }]);
      } catch {
        clear();
        return;
      }
    }
    update();
  });

  return {
    set,
    clear,
    /** The goal `{T, q, tol}` (copies), or null. */
    get goal() {
      return goal && { T: goal.T.slice(), q: goal.q && goal.q.slice(), tol: { ...goal.tol } };
    },
    /** `{reached, pos (m), ang (rad)}` of the current pose, or null without a goal. */
    get status() {
      return status && { ...status };
    },
    /** Changes the tolerance of the current goal (m, rad). */
    setTol(tol) {
      if (!goal) return;
      goal.tol = readTol(tol);
      update(true);
    },
    /**
     * `fn(status, {changed})` after every pose change while there is a goal
     * (`changed`: new goal, or reached flipped), `fn(null)` when it is cleared.
     */
    subscribe(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
  };
}

function readTol(tol) {
  const pos = Number(tol?.pos);
  const ang = Number(tol?.ang);
  if (!(pos > 0 && Number.isFinite(pos) && ang > 0 && Number.isFinite(ang))) throw goalError('BadTolerance');
  return { pos, ang };
}

/** A goal error the page words (catalogue `errors.BadGoal`). */
function goalError(problem) {
  const e = new Error(problem === 'BadTolerance'
    ? 'a tolerance needs a position (m) and an angle (rad), both positive'
    : 'a goal needs a pose T, x, y, z with roll, pitch, yaw, or joints q');
  e.kind = 'BadGoal';
  e.problem = problem;
  return e;
}
