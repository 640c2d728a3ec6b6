// The exercise panel (a teacher's tools) and the goal status on the view:
// set the goal at the current pose or joints, the tolerance, the locked
// joints, and the links — "Copy link" (this page as it is) and "Share as
// exercise" (an embed that starts at this pose with the goal, for a course
// page). The status over the view says how far the tool is from the goal,
// in the page's units, in every layout (an embed too).

import { ANGLE, LENGTH, parseNumber, setText } from '../core/format.js';
import { el, button } from '../core/dom.js';
import { angle, length } from '../i18n/words.js';
import { t, describeError } from '../i18n/index.js';

/** The panels an exercise link shows: the arm, the sliders and the pose, as the toolbox's teach panel. */
export const EXERCISE_PANELS = ['view', 'joints', 'readout'];

/**
 * @param {HTMLElement} root the `#exercise-panel` section (filled here)
 * @param {HTMLElement} overlay the goal status over the view
 * @param {object} ctx {state, prefs, goal, link, notices}
 */
export function createExercisePanel(root, overlay, { state, prefs, goal, link, notices }) {
  const units = () => ({ angle: prefs.get('angle'), length: prefs.get('length') });

  const status = el('p', { className: 'message', id: 'goal-text', attrs: { role: 'status' } });
  const setPose = button(t('exercise.setPose'), { title: t('exercise.setPoseTitle'), onClick: () => setGoal(false) });
  setPose.id = 'goal-set-pose';
  const setJoints = button(t('exercise.setJoints'), { title: t('exercise.setJointsTitle'), onClick: () => setGoal(true) });
  setJoints.id = 'goal-set-joints';
  const clear = button(t('exercise.clear'), { onClick: () => goal.clear() });
  clear.id = 'goal-clear';

  const tolPos = el('input', { type: 'text', id: 'goal-tol-pos', className: 'num', inputMode: 'decimal', autocomplete: 'off', attrs: { 'aria-label': t('exercise.tolPosLabel') } });
  const tolPosUnit = el('span', { className: 'unit' });
  const tolAng = el('input', { type: 'text', id: 'goal-tol-ang', className: 'num', inputMode: 'decimal', autocomplete: 'off', attrs: { 'aria-label': t('exercise.tolAngLabel') } });
  const tolAngUnit = el('span', { className: 'unit' });
  for (const box of [tolPos, tolAng]) box.addEventListener('change', readTolerance);

  // One lock box per joint of the arm (rebuilt for an arm of other joints).
  let locks = [];
  const lockRow = el('fieldset', { className: 'lock-row' });
  function buildLocks() {
    locks = Array.from({ length: state.dof }, (_, k) => {
      const j = k + 1;
      const box = el('input', { type: 'checkbox', id: `lock-${j}`, on: { change: readLocks } });
      return { box, label: el('label', { className: 'check', htmlFor: `lock-${j}`, title: t('exercise.lockTitle', { joint: j }) }, box, ` J${j}`) };
    });
    lockRow.replaceChildren(el('legend', { textContent: t('exercise.lock') }), ...locks.map((l) => l.label));
  }
  buildLocks();

  const copy = button(t('exercise.copyLink'), { title: t('exercise.copyLinkTitle'), onClick: () => share(false) });
  copy.id = 'copy-link';
  const shareBtn = button(t('exercise.share'), { className: 'primary', title: t('exercise.shareTitle'), onClick: () => share(true) });
  shareBtn.id = 'share-exercise';
  const linkBox = el('input', { type: 'text', id: 'share-url', className: 'share-url', readOnly: true, attrs: { 'aria-label': t('exercise.linkLabel') } });
  const linkRow = el('div', { className: 'share-row', hidden: true }, linkBox);
  const noticeArea = el('div', { className: 'notices', id: 'exercise-notices', attrs: { 'aria-live': 'polite' } });
  const say = notices.at(noticeArea);

  root.append(
    el('div', { className: 'panel-head' }, el('h2', { id: 'exercise-title', textContent: t('exercise.title') })),
    status,
    el('div', { className: 'button-row' }, setPose, setJoints, clear),
    el('div', { className: 'button-row' },
      el('span', { className: 'inline-field', textContent: t('exercise.tolerance') }),
      tolPos, tolPosUnit, tolAng, tolAngUnit),
    lockRow,
    el('div', { className: 'button-row' }, copy, shareBtn),
    linkRow,
    noticeArea,
  );
  root.setAttribute('aria-labelledby', 'exercise-title');

  function setGoal(asJoints) {
    try {
      if (asJoints) goal.set({ q: state.q });
      else goal.set({ T: state.robot.fkine(state.q) });
    } catch (e) {
      say.error(describeError(e, prefs));
    }
  }

  function readTolerance() {
    const lu = LENGTH[prefs.get('length')];
    const au = ANGLE[prefs.get('angle')];
    const pos = parseNumber(tolPos.value);
    const ang = parseNumber(tolAng.value);
    if (!(pos > 0 && ang > 0 && Number.isFinite(pos) && Number.isFinite(ang))) {
      say.warn(t('exercise.badTol'));
      render();
      return;
    }
    pendingTol = { pos: lu.toM(pos), ang: au.toRad(ang) };
    goal.setTol(pendingTol);
    render();
  }
  let pendingTol = null; // a tolerance typed before there is a goal

  function readLocks() {
    state.lock(locks.flatMap((l, i) => (l.box.checked ? [i] : [])));
  }

  async function share(exercise) {
    const url = await link.href(exercise ? { embed: true, panels: EXERCISE_PANELS, origin: false } : undefined);
    linkBox.value = url;
    linkRow.hidden = false;
    try {
      await navigator.clipboard.writeText(url);
      say.info(t(exercise ? 'exercise.sharedCopied' : 'exercise.copied'));
    } catch {
      linkBox.focus();
      linkBox.select();
      say.info(t('exercise.copyFailed'));
    }
  }

  function render() {
    const s = goal.status;
    const g = goal.goal;
    const p = units();
    const tol = g?.tol ?? pendingTol;
    const lu = LENGTH[p.length];
    const au = ANGLE[p.angle];
    if (tol && document.activeElement !== tolPos && document.activeElement !== tolAng) {
      tolPos.value = String(Number(lu.fromM(tol.pos).toFixed(6)));
      tolAng.value = String(Number(au.fromRad(tol.ang).toFixed(6)));
    }
    setText(tolPosUnit, lu.symbol);
    setText(tolAngUnit, au.symbol);
    clear.disabled = !g;
    tolPos.disabled = !g;
    tolAng.disabled = !g;
    if (!s) {
      setText(status, t('exercise.none'));
      status.dataset.kind = 'info';
      overlay.hidden = true;
      return;
    }
    const words = { pos: length(s.pos, p), ang: angle(s.ang, p), tolPos: length(g.tol.pos, p), tolAng: angle(g.tol.ang, p) };
    setText(status, t(s.reached ? 'exercise.reached' : 'exercise.away', words));
    status.dataset.kind = s.reached ? 'ok' : 'info';
    overlay.hidden = false;
    overlay.classList.toggle('goal-reached', s.reached);
    setText(overlay, t(s.reached ? 'exercise.reachedShort' : 'exercise.awayShort', words));
  }

  function renderLocks() {
    const locked = new Set(state.locked);
    locks.forEach((l, i) => {
      l.box.checked = locked.has(i);
    });
  }

  goal.subscribe(render);
  prefs.subscribe(render);
  state.subscribe((_, { source, robotChanged }) => {
    if (robotChanged && locks.length !== state.dof) buildLocks();
    if (source === 'lock' || robotChanged) renderLocks();
  });
  render();
  renderLocks();
}
