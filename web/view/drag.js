// Dragging the arm in the view (issue 10 §1). The Viewer (Rust) says what a
// press grabbed and what each pointer move asks for; here each step becomes
// the pendant's own motions: a tool translation or rotation is robot.jog in
// the world frame on the arm's configuration (so the arm never jumps to
// another branch), a link drag turns its joint through the state. A step
// that cannot be made is not made, and the reason shows over the view.

import { describeError, describeStop, t } from '../i18n/index.js';
import { setText } from '../core/format.js';

/** A drag step larger than this is made as several jogs (m, rad): the jog's singularity test is for small steps. */
const MAX_LINEAR_STEP = 0.005;
const MAX_ANGULAR_STEP = 0.035;

/**
 * @param {object} view the page's view (setDragHandler)
 * @param {HTMLElement} reasonEl where a stopped drag says why (over the view)
 * @param {object} ctx {state, prefs, flush}
 */
export function createDrag(view, reasonEl, { state, prefs, flush }) {
  let stopped = false;

  function say(text) {
    setText(reasonEl, text);
    reasonEl.hidden = text === '';
  }

  function jog(delta) {
    const size = Math.max(Math.hypot(delta[0], delta[1], delta[2]) / MAX_LINEAR_STEP, Math.hypot(delta[3], delta[4], delta[5]) / MAX_ANGULAR_STEP);
    const n = Math.min(100, Math.max(1, Math.ceil(size)));
    const part = delta.map((v) => v / n);
    for (let k = 0; k < n; k++) {
      let result;
      try {
        result = state.robot.jog(state.q, part, 'world');
      } catch (e) {
        return describeError(e, prefs);
      }
      if (!result.moved) return describeStop(result.stoppedBy, result.outsideWorkspace, prefs);
      const locked = state.lockedChange(result.q);
      if (locked) return t('exercise.lockedReason', { joint: locked });
      state.set(result.q, 'drag');
    }
    return '';
  }

  function turn(joint, angle) {
    if (state.locked.includes(joint - 1)) return t('exercise.lockedReason', { joint });
    const q = state.q;
    const { clamped, collision } = state.moveJoint(joint - 1, q[joint - 1] + angle, 'drag');
    if (collision) return describeError(collision, prefs);
    return clamped.length > 0 ? t('drag.jointLimit', { joint }) : '';
  }

  view.setDragHandler({
    start() {
      stopped = false;
      say('');
    },
    move(step) {
      let why;
      if (step.kind === 'translate') why = jog([step.d[0], step.d[1], step.d[2], 0, 0, 0]);
      else if (step.kind === 'rotate') why = jog([0, 0, 0, step.r[0], step.r[1], step.r[2]]);
      else why = turn(step.joint, step.angle);
      if (why) {
        stopped = true;
        say(t('drag.stopped', { reason: why }));
      } else if (stopped) {
        stopped = false;
        say('');
      }
      flush();
    },
    end() {
      if (!stopped) say('');
    },
  });
}
