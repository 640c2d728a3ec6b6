// The one place that owns the joint vector q (rad, or m for a prismatic joint; the model's
// dof values) and the robot model.
// Every source — slider, number box, URL, preset, IK "Apply", playback,
// model switch — goes through `set`/`setJoint`/`setRobot`, which clamp into
// the model's limits with robot.clamp (Rust) and then notify subscribers.
// The sources that move the arm through space joint by joint (slider, box,
// joint jog, link drag) go through `move`/`moveJoint`, which also stop at
// contact (robot.moveJoints).
// An exercise can lock joints (`lock`): a student's source (slider, jog, IK,
// preset, playback) then leaves them where they are; the teacher's sources
// (URL, host page, model switch) still move them.
// Also holds the display preferences (angle and length unit, orientation
// form), which have their own subscribers.

/** Sources that may move a locked joint: the teacher's, not the student's. */
const TEACHER_SOURCES = new Set(['url', 'host', 'model', 'lock']);
/** A locked joint counts as moved beyond this (rad): a jog's exact solution may differ from q in its last bits. */
const LOCK_SLACK = 1e-9;

/**
 * @param {import('../pkg/puma560.js').Robot} robot
 * @param {ArrayLike<number>} q0 initial joint vector (rad), clamped
 */
export function createState(robot, q0) {
  let model = robot;
  let q = Float64Array.from(model.clamp(Float64Array.from(q0)).q);
  const listeners = new Set();
  let locked = new Set(); // 0-based joint indices

  function notify(source, robotChanged = false) {
    for (const fn of listeners) fn(q, { source, robotChanged });
  }

  /** `next` with the locked joints kept (for a student's source), clamped: robot.clamp's `{q, clamped}`. */
  function clampedFor(next, source) {
    const arr = Float64Array.from(next);
    if (arr.length !== model.dof || !arr.every(Number.isFinite)) {
      throw new Error(`a joint vector needs ${model.dof} finite numbers`);
    }
    if (locked.size > 0 && !TEACHER_SOURCES.has(source)) {
      for (const i of locked) arr[i] = q[i];
    }
    return model.clamp(arr);
  }

  /** Makes `next` (inside the limits) the joint vector and notifies when it changed. */
  function moveTo(next, source) {
    let changed = next.length !== q.length;
    for (let i = 0; i < next.length; i++) {
      if (next[i] !== q[i]) changed = true;
    }
    q = Float64Array.from(next);
    if (changed) notify(source);
  }

  return {
    /** The current model (a wasm Robot; do not keep it across setRobot). */
    get robot() {
      return model;
    },
    /** A copy of the current joint vector (rad). */
    get q() {
      return q.slice();
    },
    /**
     * Moves to `next` (dof numbers, rad or m), clamped into the limits. Throws a
     * readable Error for a vector that is not dof finite numbers.
     * @returns {{joint:number,bound:'min'|'max',limit:number}[]} the limits that applied
     */
    set(next, source = 'api') {
      const { q: clamped, clamped: which } = clampedFor(next, source);
      moveTo(clamped, source);
      return which;
    },
    /** Sets one joint (`i` 0-based, rad). Same return as `set`. */
    setJoint(i, value, source = 'api') {
      const next = q.slice();
      next[i] = value;
      return this.set(next, source);
    },
    /**
     * Moves towards `next` (dof numbers, rad or m) as the arm itself would: a
     * slider drag, a typed value, a joint jog, a link drag. Like `set`
     * (clamped, locked joints kept for a student's source), and then along
     * the straight line in joint space only as far as two bodies can go
     * before they touch (robot.moveJoints: within 0.1 mm of the contact; a
     * move out of a contact is made).
     * @returns {{clamped: {joint:number,bound:'min'|'max',limit:number}[], collision: object|null}}
     *   the limits that applied, and the Collision problem that stopped it (or null)
     */
    move(next, source) {
      const { q: clamped, clamped: which } = clampedFor(next, source);
      const { q: reached, stoppedBy } = model.moveJoints(q, clamped);
      moveTo(reached, source);
      return { clamped: which, collision: stoppedBy };
    },
    /** Moves one joint (`i` 0-based, rad) as `move` does. Same return as `move`. */
    moveJoint(i, value, source) {
      const next = q.slice();
      next[i] = value;
      return this.move(next, source);
    },
    /**
     * Replaces the model (e.g. "Table 1 as printed", the UR5) and clamps q into its limits.
     * With `keepQ` false (another arm, not another table of the same one), or for an arm of
     * another number of joints, q starts at the new model's first named pose (else at zero)
     * and the locks are dropped. The caller frees the old model after this returns.
     * @returns the limits that applied to the kept q (none for a new start)
     */
    setRobot(next, source = 'model', { keepQ = true } = {}) {
      const sameJoints = keepQ && next.dof === model.dof;
      model = next;
      let start = q;
      if (!sameJoints) {
        const poses = model.namedPoses();
        start = poses.length > 0 ? poses[0].q : new Float64Array(model.dof);
        locked = new Set();
      }
      const { q: clamped, clamped: which } = model.clamp(start);
      q = Float64Array.from(clamped);
      notify(source, true);
      return sameJoints ? which : [];
    },
    /** The number of joints of the current model. */
    get dof() {
      return model.dof;
    },
    /** The locked joints, 0-based indices in increasing order. */
    get locked() {
      return [...locked].sort((a, b) => a - b);
    },
    /**
     * Locks exactly the joints `indices` (0-based; others unlocked) and
     * notifies with source 'lock'. Throws for an index that is not a joint's (0 … dof − 1).
     */
    lock(indices) {
      const next = new Set();
      for (const i of indices) {
        if (!Number.isInteger(i) || i < 0 || i >= model.dof) throw new Error(`joint ${i + 1} does not exist (joints 1 to ${model.dof})`);
        next.add(i);
      }
      const same = next.size === locked.size && [...next].every((i) => locked.has(i));
      locked = next;
      if (!same) notify('lock');
    },
    /**
     * The first locked joint (1-based) that moving to `next` would turn,
     * or 0: for a panel to refuse the move with a reason before it is made.
     */
    lockedChange(next) {
      for (const i of [...locked].sort((a, b) => a - b)) {
        if (Math.abs(next[i] - q[i]) > LOCK_SLACK) return i + 1;
      }
      return 0;
    },
    /** `fn(q, {source, robotChanged})` after every change; returns an unsubscribe function. */
    subscribe(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
  };
}

/** Display preferences: angle unit, length unit, orientation form. */
export function createPrefs(initial = {}) {
  const values = { angle: 'deg', length: 'm', orientation: 'rpy-zyx', ...initial };
  const listeners = new Set();
  return {
    get(key) {
      return values[key];
    },
    set(key, value) {
      if (values[key] === value) return;
      values[key] = value;
      for (const fn of listeners) fn(key, value);
    },
    subscribe(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
  };
}
