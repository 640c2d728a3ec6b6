// The jog panel: ± buttons for the tool (x, y, z, roll, pitch, yaw in the
// world or the tool frame) and for each joint, by increments (0.1, 1, 10 mm
// or degrees) or continuously while a button or key is held (speed ×
// override × the real frame interval). Every new q comes from robot.jog
// (the closed-form IK on q's own configuration, Rust) or from the state's
// set/setJoint (which clamp to the limits); this file only turns presses
// into steps and says why a jog stopped.
//
// Keys (when no text box, list or slider has the focus): Q/A ±x, W/S ±y,
// E/D ±z, R/F ±roll, T/G ±pitch, Y/H ±yaw; Esc ends a hold. In step mode a
// key press is one step (auto-repeat is ignored); in hold mode the key jogs
// until it is released.

import { ANGLE, LENGTH, fmtAngle, setText } from '../core/format.js';
import { JOINT_COLORS } from '../core/palette.js';
import { describeError, describeStop, t } from '../i18n/index.js';
import { jointKinds } from '../core/models.js';

/** The increments, in mm for lengths and degrees for angles. */
export const INCREMENTS = [0.1, 1, 10];
/** Hold-to-jog speeds at 100 % override: m/s and rad/s. */
export const DEFAULT_SPEED = { linear: 0.05, angular: (20 * Math.PI) / 180 };
/** A frame interval longer than this (a stalled tab, a long task) moves only this far (s). */
export const MAX_DT = 0.05;

const PLUS = '+';
const MINUS = '\u2212';

/** The Cartesian axes: index into robot.jog's delta, kind, keys (+, −). */
const AXES = [
  { id: 'x', index: 0, angular: false, keys: ['q', 'a'] },
  { id: 'y', index: 1, angular: false, keys: ['w', 's'] },
  { id: 'z', index: 2, angular: false, keys: ['e', 'd'] },
  { id: 'roll', index: 3, angular: true, about: 'x', keys: ['r', 'f'] },
  { id: 'pitch', index: 4, angular: true, about: 'y', keys: ['t', 'g'] },
  { id: 'yaw', index: 5, angular: true, about: 'z', keys: ['y', 'h'] },
];

/** Input types whose keys are their own: letters typed into text, arrows on a slider. */
const KEYLESS_INPUTS = new Set(['checkbox', 'radio', 'button', 'submit', 'reset', 'image']);

/** Whether `el` uses letter keys itself (text entry, lists, sliders): the jog keys leave it alone. */
function ownsKeys(el) {
  if (!(el instanceof Element)) return false;
  if (el.isContentEditable) return true;
  const tag = el.tagName;
  if (tag === 'TEXTAREA' || tag === 'SELECT') return true;
  return tag === 'INPUT' && !KEYLESS_INPUTS.has(el.type);
}

/** A short number for a label: 3 significant digits, no trailing zeros ("0.0001", "0.175", "50"). */
const short = (x) => String(Number(x.toPrecision(3)));

function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

/**
 * A segmented radio group (the page's .segmented style) named by `label`
 * or by the element with id `labelledBy`; the labels' words are set later.
 * @returns {{root: HTMLElement, inputs: {input: HTMLInputElement, label: HTMLLabelElement}[]}}
 */
function segmented(name, values, { label, labelledBy }) {
  const root = el('div', 'segmented jog-seg');
  root.setAttribute('role', 'radiogroup');
  if (labelledBy) root.setAttribute('aria-labelledby', labelledBy);
  else root.setAttribute('aria-label', label);
  const inputs = values.map((value) => {
    const input = document.createElement('input');
    input.type = 'radio';
    input.name = name;
    input.id = `${name}-${value}`;
    input.value = value;
    const lab = document.createElement('label');
    lab.htmlFor = input.id;
    root.append(input, lab);
    return { input, label: lab };
  });
  return { root, inputs };
}

/**
 * @param {HTMLElement} root the panel (<section id="jog-panel"> with a .panel-head h2)
 * @param {object} deps
 * @param {ReturnType<import('../core/state.js').createState>} deps.state
 * @param {ReturnType<import('../core/state.js').createPrefs>} deps.prefs
 * @param {ReturnType<import('../core/notices.js').createNotices>} deps.notices the page's notices (the panel takes its own area)
 * @param {() => boolean} deps.flush draws the view now
 * @param {(change: () => void) => boolean} deps.drawWith makes a change and draws it
 *   before the panels update (a hold's frame)
 * @param {{linear:number, angular:number}} [deps.speed] hold speeds at 100 % (m/s, rad/s)
 */
export function createJogPanel(root, { state, prefs, notices, flush, drawWith, speed = DEFAULT_SPEED }) {
  const settings = { mode: 'step', frame: 'world', increment: 2, override: 100 };

  // --- heading and settings ---------------------------------------------------
  const head = root.querySelector('.panel-head') ?? root.appendChild(el('div', 'panel-head'));
  const title = head.querySelector('h2') ?? head.appendChild(el('h2'));
  title.id ||= 'jog-title';
  root.setAttribute('aria-labelledby', title.id);
  title.textContent = t('jog.title');
  title.append(' ', el('span', 'muted', t('jog.subtitle')));

  const mode = segmented('jog-mode', ['step', 'hold'], { label: t('jog.modeLabel') });
  head.append(mode.root);

  const settingsRow = el('div', 'jog-settings');
  const frameField = el('div', 'jog-field');
  const frameName = el('span', 'jog-field-label', t('jog.frameLabel'));
  frameName.id = 'jog-frame-label';
  const frame = segmented('jog-frame', ['world', 'tool'], { labelledBy: frameName.id });
  frameField.append(frameName, frame.root);

  const incField = el('div', 'jog-field');
  const incName = el('span', 'jog-field-label', t('jog.incrementLabel'));
  incName.id = 'jog-increment-label';
  const inc = segmented('jog-inc', INCREMENTS.map((_, i) => String(i)), { labelledBy: incName.id });
  inc.root.classList.add('jog-inc');
  incField.append(incName, inc.root);
  settingsRow.append(frameField, incField);

  const speedRow = el('div', 'jog-speed');
  const overrideLabel = el('label', 'jog-field-label', t('jog.overrideLabel'));
  overrideLabel.htmlFor = 'jog-override';
  const override = document.createElement('input');
  override.type = 'range';
  override.id = 'jog-override';
  override.min = '1';
  override.max = '100';
  override.step = '1';
  override.value = String(settings.override);
  const overrideOut = el('output', 'num jog-override-value');
  overrideOut.htmlFor = override.id;
  const speedText = el('span', 'jog-speed-text num');
  speedText.id = 'jog-speed';
  speedRow.append(overrideLabel, override, overrideOut, speedText);

  // --- the buttons ------------------------------------------------------------------
  const pads = el('div', 'jog-pads');
  const cartPad = el('div', 'jog-pad');
  const cartTitle = el('h3', 'jog-pad-title');
  cartTitle.id = 'jog-cart-title';
  cartPad.setAttribute('role', 'group');
  cartPad.setAttribute('aria-labelledby', cartTitle.id);
  cartPad.append(cartTitle);
  const jointPad = el('div', 'jog-pad');
  const jointTitle = el('h3', 'jog-pad-title', t('jog.jointsTitle'));
  jointTitle.id = 'jog-joint-title';
  jointPad.setAttribute('role', 'group');
  jointPad.setAttribute('aria-labelledby', jointTitle.id);
  jointPad.append(jointTitle);
  pads.append(cartPad, jointPad);

  const reason = el('p', 'jog-reason');
  reason.id = 'jog-reason';
  reason.setAttribute('role', 'status');
  reason.setAttribute('aria-live', 'polite');
  const legend = el('p', 'note jog-keys');
  legend.id = 'jog-keys';
  const area = el('div', 'notices');
  area.setAttribute('aria-live', 'polite');
  area.setAttribute('aria-label', t('jog.noticesLabel'));
  root.append(settingsRow, speedRow, pads, reason, legend, area);
  const panelNotices = typeof notices?.at === 'function' ? notices.at(area) : notices;

  /** Every jog target: {kind: 'cart'|'joint', axis|joint, sign, button, key, labelEl}. */
  const targets = [];
  const byKey = new Map();

  function jogButton(target, pad) {
    const b = el('button', `jog-btn ${target.sign > 0 ? 'jog-plus' : 'jog-minus'}`);
    b.type = 'button';
    b.id = target.kind === 'cart' ? `jog-${target.axis.id}-${target.sign > 0 ? 'plus' : 'minus'}`
      : `jog-j${target.joint}-${target.sign > 0 ? 'plus' : 'minus'}`;
    b.append(el('span', 'jog-sign', target.sign > 0 ? PLUS : MINUS));
    if (target.key) {
      const k = el('kbd', 'jog-key', target.key.toUpperCase());
      k.setAttribute('aria-hidden', 'true');
      b.append(k);
    }
    target.button = b;
    wire(target);
    targets.push(target);
    if (target.key) byKey.set(target.key, target);
    pad.append(b);
    return b;
  }

  for (const axis of AXES) {
    const row = el('div', 'jog-row');
    const name = el('span', 'jog-axis', t(`jog.axis.${axis.id}`));
    row.append(name);
    jogButton({ kind: 'cart', axis, sign: -1, key: axis.keys[1], labelEl: name }, row);
    jogButton({ kind: 'cart', axis, sign: 1, key: axis.keys[0], labelEl: name }, row);
    cartPad.append(row);
  }
  /** Whether joint `j` (1-based) of the current arm slides: it is jogged by the linear step. */
  const slides = (target) => target.kind === 'joint' && state.robot.joints()[target.joint - 1]?.kind === 'prismatic';
  /** The step or rate that applies to `target`: linear for a Cartesian move or a sliding joint. */
  const linear = (target) => (target.kind === 'cart' ? !target.axis.angular : slides(target));

  /** One row of ± buttons per joint of the current arm (rebuilt for an arm of other joints). */
  let jointCount = 0;
  function buildJointRows() {
    if (state.dof === jointCount) return;
    jointCount = state.dof;
    for (let k = targets.length - 1; k >= 0; k--) {
      if (targets[k].kind === 'joint') targets.splice(k, 1);
    }
    jointPad.replaceChildren();
    for (let j = 1; j <= jointCount; j++) {
      const row = el('div', 'jog-row');
      const name = el('span', 'jog-axis');
      const dot = el('span', 'joint-dot');
      dot.style.backgroundColor = JOINT_COLORS[j - 1];
      name.append(dot, t('jog.jointName', { joint: j }));
      row.append(name);
      jogButton({ kind: 'joint', joint: j, sign: -1, labelEl: name }, row);
      jogButton({ kind: 'joint', joint: j, sign: 1, labelEl: name }, row);
      jointPad.append(row);
    }
  }
  buildJointRows();

  // --- units and words ------------------------------------------------------------------
  const au = () => ANGLE[prefs.get('angle')];
  const lu = () => LENGTH[prefs.get('length')];
  const lengthText = (m) => `${short(lu().fromM(m))} ${lu().symbol}`;
  const angleText = (rad) => (au().id === 'deg' ? `${short(au().fromRad(rad))}°` : `${short(rad)} rad`);
  /** The increment in SI: {linear: m, angular: rad}. */
  const stepSize = () => ({ linear: INCREMENTS[settings.increment] / 1000, angular: (INCREMENTS[settings.increment] * Math.PI) / 180 });
  const rate = () => ({ linear: (speed.linear * settings.override) / 100, angular: (speed.angular * settings.override) / 100 });
  const moveName = (target) => (target.kind === 'cart'
    ? `${target.sign > 0 ? PLUS : MINUS}${t(`jog.axis.${target.axis.id}`)}`
    : `${target.sign > 0 ? PLUS : MINUS}${t('jog.jointName', { joint: target.joint })}`);

  function words() {
    const hold = settings.mode === 'hold';
    const frameWord = t(`jog.frameName.${settings.frame}`);
    setText(cartTitle, t(`jog.cartTitle.${settings.frame}`));
    const step = stepSize();
    const v = rate();
    mode.inputs.forEach(({ input, label }) => {
      setText(label, t(`jog.mode.${input.value}`));
      label.title = t(`jog.mode.${input.value}Title`);
      input.checked = input.value === settings.mode;
    });
    frame.inputs.forEach(({ input, label }) => {
      setText(label, t(`jog.frame.${input.value}`));
      label.title = t(`jog.frame.${input.value}Title`);
      input.checked = input.value === settings.frame;
    });
    inc.inputs.forEach(({ input, label }, i) => {
      const size = { linear: INCREMENTS[i] / 1000, angular: (INCREMENTS[i] * Math.PI) / 180 };
      const l = lengthText(size.linear);
      const a = angleText(size.angular);
      label.replaceChildren(el('span', 'jog-inc-len', l), el('span', 'jog-inc-ang', a));
      label.title = t('jog.incrementTitle', { length: l, angle: a });
      input.setAttribute('aria-label', t('jog.incrementTitle', { length: l, angle: a }));
      input.checked = i === settings.increment;
    });
    setText(overrideOut, t('jog.overrideValue', { percent: settings.override }));
    override.setAttribute('aria-valuetext', t('jog.overrideValue', { percent: settings.override }));
    override.title = t('jog.overrideTitle');
    setText(speedText, t('jog.speed', { linear: `${lengthText(v.linear)}/s`, angular: `${angleText(v.angular)}/s` }));
    incField.classList.toggle('jog-inactive', hold);
    speedRow.classList.toggle('jog-inactive', !hold);

    for (const target of targets) {
      const move = moveName(target);
      const key = target.key ? target.key.toUpperCase() : '';
      target.button.setAttribute('aria-label', t('jog.buttonLabel', { move, key }));
      let tip;
      if (target.kind === 'joint') {
        const sliding = slides(target);
        tip = hold
          ? t('jog.tipJointHold', { move, joint: target.joint, rate: `${sliding ? lengthText(v.linear) : angleText(v.angular)}/s` })
          : t('jog.tipJointStep', { move, joint: target.joint, amount: sliding ? lengthText(step.linear) : angleText(step.angular) });
      } else if (target.axis.angular) {
        const args = { move, axis: t(`jog.axis.${target.axis.id}`), about: target.axis.about, frame: frameWord, key, sign: target.sign > 0 ? PLUS : MINUS };
        tip = hold ? t('jog.tipTurnHold', { ...args, rate: `${angleText(v.angular)}/s` })
          : t('jog.tipTurnStep', { ...args, amount: angleText(step.angular) });
      } else {
        const args = { move, axis: target.axis.id, frame: frameWord, key };
        tip = hold ? t('jog.tipMoveHold', { ...args, rate: `${lengthText(v.linear)}/s` })
          : t('jog.tipMoveStep', { ...args, amount: lengthText(step.linear) });
      }
      target.button.title = tip;
    }
    for (const axis of AXES) {
      const name = targets.find((x) => x.kind === 'cart' && x.axis === axis).labelEl;
      name.title = axis.angular ? t('jog.axisTurnTitle', { axis: t(`jog.axis.${axis.id}`), about: axis.about, frame: frameWord })
        : t('jog.axisMoveTitle', { axis: axis.id, frame: frameWord });
    }
    const list = AXES.map((a) => t('jog.keyPair', { plus: a.keys[0].toUpperCase(), minus: a.keys[1].toUpperCase(), axis: t(`jog.axis.${a.id}`) }));
    setText(legend, t('jog.keysLegend', { list: list.join(', ') }));
  }

  // --- moving ------------------------------------------------------------------------
  let blocked = null;

  function clearReason() {
    if (!blocked) return;
    blocked.button.classList.remove('jog-blocked');
    blocked = null;
    setText(reason, '');
  }

  function stopped(target, text) {
    if (blocked && blocked !== target) blocked.button.classList.remove('jog-blocked');
    blocked = target;
    target.button.classList.add('jog-blocked');
    setText(reason, text);
  }

  /**
   * Moves `target` by `amount` (m or rad, ≥ 0; the sign is the target's).
   * Returns whether the whole move was made; otherwise q is unchanged (a
   * Cartesian jog) or at the limit or the contact (a joint) and the reason is shown.
   */
  function move(target, amount) {
    if (target.kind === 'joint') {
      const i = target.joint - 1;
      if (state.locked.includes(i)) {
        stopped(target, t('jog.stopped', { move: moveName(target), reason: t('exercise.lockedReason', { joint: target.joint }) }));
        return false;
      }
      const { clamped, collision } = state.moveJoint(i, state.q[i] + target.sign * amount, 'jog');
      if (collision) {
        stopped(target, t('jog.stopped', { move: moveName(target), reason: describeError(collision, prefs) }));
        return false;
      }
      if (clamped.length === 0) {
        clearReason();
        return true;
      }
      const c = clamped[0];
      // as the joint panel's clamp notices
      const limit = slides(target) ? lengthText(c.limit) : fmtAngle(c.limit, au(), au().id === 'deg' ? 1 : 3);
      stopped(target, t('jog.jointLimit', { move: moveName(target), joint: c.joint, bound: c.bound, limit }));
      return false;
    }
    const delta = [0, 0, 0, 0, 0, 0];
    delta[target.axis.index] = target.sign * amount;
    let result;
    try {
      result = state.robot.jog(state.q, delta, settings.frame);
    } catch (err) {
      // Not a reason to stop but a failure (e.g. an arm the closed form cannot solve).
      stopped(target, t('jog.failed', { move: moveName(target) }));
      panelNotices.error(describeError(err, prefs));
      return false;
    }
    if (!result.moved) {
      const reason = describeStop(result.stoppedBy, result.outsideWorkspace, prefs);
      stopped(target, t('jog.stopped', { move: moveName(target), reason }));
      return false;
    }
    const lockedJoint = state.lockedChange(result.q);
    if (lockedJoint) {
      stopped(target, t('jog.stopped', { move: moveName(target), reason: t('exercise.lockedReason', { joint: lockedJoint }) }));
      return false;
    }
    state.set(result.q, 'jog');
    clearReason();
    return true;
  }

  function step(target) {
    const size = stepSize();
    move(target, linear(target) ? size.linear : size.angular);
    flush();
  }

  // --- hold ---------------------------------------------------------------------------
  /** The running hold: {target, pointerId?, code?, last (ms)}. */
  let hold = null;
  let raf = 0;
  let frames = 0;

  function startHold(target, how) {
    endHold();
    hold = { target, ...how, last: performance.now() };
    target.button.classList.add('jog-active');
    if (!raf) raf = requestAnimationFrame(tick);
  }

  function endHold() {
    if (!hold) return;
    hold.target.button.classList.remove('jog-active');
    hold = null;
    if (raf) cancelAnimationFrame(raf);
    raf = 0;
  }

  function tick(now) {
    raf = 0;
    if (!hold) return;
    const start = performance.now();
    const dt = Math.min(MAX_DT, Math.max(0, (now - hold.last) / 1000));
    hold.last = Math.max(hold.last, now);
    if (dt > 0) {
      const target = hold.target;
      const v = rate();
      let ok = false;
      drawWith(() => {
        ok = move(target, (linear(target) ? v.linear : v.angular) * dt);
      });
      // This frame's work, and how far it moved (read by the tests and the page benchmark).
      performance.measure('pendant:jog-frame', { start, detail: { dt, moved: ok } });
      if (++frames % 1000 === 0) performance.clearMeasures('pendant:jog-frame');
      if (!ok) {
        endHold();
        return;
      }
    }
    raf = requestAnimationFrame(tick);
  }

  function wire(target) {
    const b = () => target.button;
    // A keyboard (or assistive technology) click has detail 0: one step in either mode.
    b().addEventListener('click', (e) => {
      if (settings.mode === 'step' || e.detail === 0) step(target);
    });
    b().addEventListener('pointerdown', (e) => {
      if (settings.mode !== 'hold' || (e.pointerType === 'mouse' && e.button !== 0)) return;
      e.preventDefault(); // no text selection or touch emulation while held
      b().focus({ preventScroll: true });
      startHold(target, { pointerId: e.pointerId });
    });
    const release = (e) => {
      if (hold && hold.pointerId === e.pointerId) endHold();
    };
    b().addEventListener('pointerup', release);
    b().addEventListener('pointercancel', release);
    b().addEventListener('pointerleave', release);
    b().addEventListener('contextmenu', (e) => e.preventDefault()); // a long press is a hold
  }

  // --- keys --------------------------------------------------------------------------
  const shown = () => root.getClientRects().length > 0;
  document.addEventListener('keydown', (e) => {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey || ownsKeys(e.target) || !shown()) return;
    if (e.key === 'Escape') {
      if (hold) {
        endHold();
        e.preventDefault();
      }
      return;
    }
    const target = byKey.get(e.key.length === 1 ? e.key.toLowerCase() : '');
    if (!target) return;
    e.preventDefault();
    if (e.repeat) return;
    if (settings.mode === 'hold') startHold(target, { code: e.code });
    else step(target);
  });
  document.addEventListener('keyup', (e) => {
    if (hold && hold.code !== undefined && hold.code === e.code) endHold();
  });
  // A release the page cannot see (focus elsewhere, tab hidden) must not leave the arm jogging.
  window.addEventListener('blur', endHold);
  document.addEventListener('visibilitychange', () => document.hidden && endHold());

  // --- settings --------------------------------------------------------------------------
  for (const { input } of mode.inputs) {
    input.addEventListener('change', () => {
      if (!input.checked) return;
      endHold();
      settings.mode = input.value;
      words();
    });
  }
  for (const { input } of frame.inputs) {
    input.addEventListener('change', () => {
      if (!input.checked) return;
      settings.frame = input.value;
      words();
    });
  }
  inc.inputs.forEach(({ input }, i) => {
    input.addEventListener('change', () => {
      if (!input.checked) return;
      settings.increment = i;
      words();
    });
  });
  override.addEventListener('input', () => {
    settings.override = Math.min(100, Math.max(1, Math.round(override.valueAsNumber) || 1));
    words();
  });

  // Anything else moving the arm (a slider, a preset, playback) ends a hold.
  let shownKinds = jointKinds(state.robot).join();
  state.subscribe((q, { source, robotChanged }) => {
    if (source !== 'jog') endHold();
    // Other joints (their number or kinds) change the buttons and their words; other numbers do not.
    const kinds = jointKinds(state.robot).join();
    if (robotChanged && kinds !== shownKinds) {
      shownKinds = kinds;
      buildJointRows();
      words();
    }
  });
  prefs.subscribe((key) => (key === 'angle' || key === 'length') && words());
  words();

  return {
    /** Ends a running hold (e.g. when playback starts). */
    stop: endHold,
    /** Whether a hold is running. */
    get holding() {
      return hold !== null;
    },
  };
}
