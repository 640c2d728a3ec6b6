// The joint panel: for each joint of the model (1 to 12) a slider over its limits, a number
// box and the unit (the angle unit, or the length unit for a prismatic joint). Values go
// through the state module, which clamps them; the panel only converts units and reports what
// was clamped. A model of other joints rebuilds the rows.
//
// A range input snaps its value to min + k·step, so a slider over
// −160°…160° in steps of 0.002 rad could not reach +160°, and stepping
// through that grid could not come back to π/2. So each slider is an
// integer index 0…n over the limits, mapped to q here with exact ends
// (k = 0 is the lower limit, k = n the upper one), and its keys step q
// itself: a step followed by the opposite step restores the value from
// before it exactly.

import { ANGLE, LENGTH, fmt, fmtInput, jointUnit, parseNumber, setText } from '../core/format.js';
import { JOINT_COLORS } from '../core/palette.js';
import { describeClamps } from './presets.js';
import { t, describeError, armWords } from '../i18n/index.js';
import { jointKinds } from '../core/models.js';

/** Pairs named in the collision line; more are counted. */
const MAX_PAIRS = 3;

/** Steps remembered per joint for exact reversal. */
const MAX_UNDO = 1000;

/** q (rad or m) of slider index k over `grid` {lo, hi, n}: the ends are the limits exactly. */
function fromIndex(grid, k) {
  if (!(k > 0)) return grid.lo;
  if (k >= grid.n) return grid.hi;
  return grid.lo + ((grid.hi - grid.lo) * k) / grid.n;
}

/** The slider index nearest to q (rad or m). */
function toIndex(grid, q) {
  if (!(grid.hi > grid.lo)) return 0;
  const k = Math.round(((q - grid.lo) / (grid.hi - grid.lo)) * grid.n);
  return Math.max(0, Math.min(grid.n, k));
}

/**
 * @param {HTMLElement} root container for the rows
 * @param {object} deps
 * @param {ReturnType<import('../core/state.js').createState>} deps.state
 * @param {ReturnType<import('../core/state.js').createPrefs>} deps.prefs
 * @param {ReturnType<import('../core/notices.js').createNotices>} deps.notices
 * @param {() => boolean} deps.flush draws the view now (after a key or a typed value)
 * @param {(change: () => void) => boolean} deps.drawWith makes a change and draws it before
 *   the panels update (a slider input)
 */
export function createJointPanel(root, { state, prefs, notices, flush, drawWith }) {
  let kinds = [];
  /** The unit joint `i` (0-based) is shown in. */
  const unit = (i) => jointUnit(kinds[i], prefs.get('angle'), prefs.get('length'));
  /** Joint `i`'s word: the paper's name (waist, shoulder, …) for the PUMA560's six, else its kind. */
  const jointName = (i) => (armWords().paper ? t('joints.names')[i] : t(kinds[i] === 'prismatic' ? 'chain.prismatic' : 'chain.revolute'));
  let rows = [];

  /** One row per joint of the current model (all new: the old rows and their handlers go). */
  function buildRows() {
    kinds = jointKinds(state.robot);
    rows = [];
    root.replaceChildren();
    kinds.forEach((_, i) => buildRow(i));
  }

  function buildRow(i) {
    const n = i + 1;
    const row = document.createElement('div');
    row.className = 'joint-row';

    const label = document.createElement('label');
    label.className = 'joint-label';
    label.htmlFor = `joint-${n}-slider`;
    const dot = document.createElement('span');
    dot.className = 'joint-dot';
    dot.style.backgroundColor = JOINT_COLORS[i];
    const name = document.createElement('span');
    name.className = 'joint-name';
    const strong = document.createElement('b');
    strong.textContent = `J${n}`;
    const nameText = document.createTextNode(` ${jointName(i)}`);
    name.append(strong, nameText);
    const limits = document.createElement('span');
    limits.className = 'joint-limits';
    label.append(dot, name, limits);

    const slider = document.createElement('input');
    slider.type = 'range';
    slider.id = `joint-${n}-slider`;
    slider.className = 'joint-slider';
    slider.dataset.joint = String(n);
    slider.min = '0';
    slider.step = '1';

    const box = document.createElement('input');
    box.type = 'text';
    box.inputMode = 'decimal';
    box.autocomplete = 'off';
    box.spellcheck = false;
    box.id = `joint-${n}-value`;
    box.className = 'joint-value num';
    box.dataset.joint = String(n);

    const unitEl = document.createElement('span');
    unitEl.className = 'joint-unit';
    unitEl.setAttribute('aria-hidden', 'true');

    row.append(label, slider, box, unitEl);
    root.append(row);
    const r = { row, slider, box, unitEl, limits, nameText, dirty: false, grid: { lo: 0, hi: 0, n: 1 }, undo: [] };
    rows.push(r);

    slider.addEventListener('input', () => {
      performance.mark('pendant:input');
      r.undo.length = 0;
      let moved;
      const drew = drawWith(() => (moved = state.moveJoint(i, fromIndex(r.grid, slider.valueAsNumber), 'slider')));
      showStop(i, moved.collision);
      if (drew) performance.measure('pendant:input-to-frame', 'pendant:input');
      performance.clearMarks('pendant:input');
      trimMeasures();
    });

    slider.addEventListener('keydown', (e) => {
      const u = unit(i);
      const up = e.key === 'ArrowUp' || e.key === 'ArrowRight';
      const down = e.key === 'ArrowDown' || e.key === 'ArrowLeft';
      if (e.key === 'Home' || e.key === 'End') {
        e.preventDefault();
        r.undo.length = 0;
        showStop(i, state.moveJoint(i, e.key === 'Home' ? r.grid.lo : r.grid.hi, 'slider').collision);
        flush();
        return;
      }
      let delta = 0;
      if (e.key === 'PageUp') delta = u.bigStep;
      else if (e.key === 'PageDown') delta = -u.bigStep;
      else if (up || down) delta = (e.shiftKey ? u.fineStep : u.step) * (up ? 1 : -1);
      if (!delta) return;
      e.preventDefault();
      stepJoint(i, delta);
      flush();
    });

    box.addEventListener('input', () => {
      r.dirty = true;
    });
    box.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') {
        r.dirty = false;
        show(state.q);
        box.select();
      } else if (e.key === 'ArrowUp' || e.key === 'ArrowDown') {
        // Step like the slider: from q while the box shows it, else from the typed value.
        e.preventDefault();
        const u = unit(i);
        const step = (e.shiftKey ? u.fineStep : u.step) * (e.key === 'ArrowUp' ? 1 : -1);
        const typed = parseNumber(box.value);
        if (r.dirty && !Number.isNaN(typed)) {
          commit(i, typed + step);
          return;
        }
        r.dirty = false;
        stepJoint(i, step);
        show(state.q);
        flush();
      }
    });
    box.addEventListener('change', () => {
      const typed = parseNumber(box.value);
      if (Number.isNaN(typed)) {
        notices.warn(t('joints.notNumber', { joint: n, typed: box.value.trim().slice(0, 24), kept: unit(i).format(state.q[i]) }));
        r.dirty = false;
        show(state.q);
        return;
      }
      commit(i, typed);
    });
    box.addEventListener('blur', () => {
      if (r.dirty) return; // 'change' handles edited text
      show(state.q);
    });
  }

  /**
   * Moves joint i by `delta` (in the shown unit) from its current value,
   * clamped into the limits. When the joint's last step was the opposite
   * one and q is still where that step left it, q returns to the value
   * from before that step exactly.
   */
  function stepJoint(i, delta) {
    const r = rows[i];
    const q = state.q[i];
    const last = r.undo[r.undo.length - 1];
    if (last && last.after !== q) r.undo.length = 0; // q was moved some other way since
    if (last && last.after === q && last.delta === -delta) {
      r.undo.pop();
      showStop(i, state.moveJoint(i, last.before, 'slider').collision);
      return;
    }
    showStop(i, state.moveJoint(i, q + unit(i).to(delta), 'slider').collision);
    const after = state.q[i];
    if (after !== q) {
      r.undo.push({ before: q, after, delta });
      if (r.undo.length > MAX_UNDO) r.undo.shift();
    }
  }

  function commit(i, typedInUnit) {
    const u = unit(i);
    rows[i].dirty = false;
    rows[i].undo.length = 0;
    const { clamped, collision } = state.moveJoint(i, u.to(typedInUnit), 'box');
    if (clamped.length > 0) {
      const list = describeClamps(clamped, ANGLE[prefs.get('angle')], { robot: state.robot, length: LENGTH[prefs.get('length')] });
      notices.warn(t('joints.clampedNotice', { list }));
    }
    showStop(i, collision);
    show(state.q); // also when clamping left q unchanged
    flush();
  }

  let measures = 0;
  function trimMeasures() {
    if (++measures % 1000 === 0) performance.clearMeasures('pendant:input-to-frame');
  }

  /** Sets slider grids and unit labels from the model and units (new rows for other joints). */
  function configure() {
    const next = jointKinds(state.robot);
    if (next.join() !== kinds.join()) buildRows();
    const qlim = state.robot.qlim();
    rows.forEach((r, i) => {
      const u = unit(i);
      const lo = qlim[2 * i];
      const hi = qlim[2 * i + 1];
      // About one unit step per index; a whole number of steps when the span is one (0.1° over 320°).
      const n = Math.max(1, Math.round((u.from(hi) - u.from(lo)) / u.step));
      r.grid = { lo, hi, n };
      r.undo.length = 0;
      r.slider.max = String(n);
      setText(r.unitEl, u.symbol);
      const d = u.id === 'deg' || u.id === 'mm' ? 0 : 3;
      setText(r.limits, `${fmt(u.from(lo), d)} … ${fmt(u.from(hi), d)}${u.id === 'deg' ? '°' : ` ${u.symbol}`}`);
      const words = { joint: i + 1, name: jointName(i), unit: t(`unit.${u.id}`) };
      if (r.nameText.data !== ` ${words.name}`) r.nameText.data = ` ${words.name}`;
      r.box.setAttribute('aria-label', t('joints.boxLabel', words));
      r.slider.setAttribute('aria-label', t('joints.sliderLabel', words));
    });
    show(state.q, true);
  }

  /** Shows `q` in sliders and boxes (a box being edited keeps its text). */
  function show(q, force = false) {
    rows.forEach((r, i) => {
      const u = unit(i);
      const k = toIndex(r.grid, q[i]);
      if (force || r.slider.valueAsNumber !== k) r.slider.value = String(k);
      const vt = u.format(q[i]);
      if (r.slider.getAttribute('aria-valuetext') !== vt) r.slider.setAttribute('aria-valuetext', vt);
      const editing = r.dirty && document.activeElement === r.box;
      if (!editing) {
        const text = fmtInput(u.from(q[i]), u.digits);
        if (r.box.value !== text) r.box.value = text;
      }
    });
  }

  /** A locked joint (an exercise's `lock`) has its slider and box disabled, and says why. */
  function showLocks() {
    const locked = new Set(state.locked);
    rows.forEach((r, i) => {
      const on = locked.has(i);
      if (r.slider.disabled === on) return;
      r.slider.disabled = on;
      r.box.disabled = on;
      r.row.classList.toggle('joint-locked', on);
      r.row.title = on ? t('joints.locked', { joint: i + 1 }) : '';
    });
  }

  // The collision line under the sliders: the pairs robot.selfCollisions finds
  // in contact (distance < 0), or else those within its 3 cm clearance.
  const collision = document.createElement('p');
  collision.id = 'joints-collision';
  collision.className = 'joints-collision';
  collision.setAttribute('role', 'status');
  collision.hidden = true;
  root.after(collision);

  // The stop line: why the last slider, key or typed move of a joint ended
  // short of where it was asked to go (two bodies would have touched).
  const stop = document.createElement('p');
  stop.id = 'joints-stop';
  stop.className = 'joints-stop message';
  stop.dataset.kind = 'warn';
  stop.setAttribute('role', 'status');
  stop.hidden = true;
  collision.before(stop);

  /** Shows (or clears) why joint `i`'s move stopped, and puts its slider where the arm is. */
  function showStop(i, problem) {
    const text = problem ? t('joints.stopped', { joint: i + 1, reason: describeError(problem, prefs) }) : '';
    if (problem) show(state.q, true);
    setText(stop, text);
    stop.hidden = text === '';
  }

  function showCollisions() {
    let pairs = [];
    try {
      pairs = state.robot.selfCollisions(state.q);
    } catch {
      pairs = []; // a q the module refuses is the state's business, not this line's
    }
    const contact = pairs.some((p) => p.distance < 0);
    const shown = contact ? pairs.filter((p) => p.distance < 0) : pairs;
    const lu = LENGTH[prefs.get('length')] ?? LENGTH.m;
    const len = (m) => `${fmt(lu.fromM(m), lu.id === 'm' ? 3 : 0)} ${lu.symbol}`;
    const names = t('collision.bodies');
    const list = shown.slice(0, MAX_PAIRS).map(({ a, b, distance }) => {
      // Another arm's links, and links past the PUMA560's six, by their number ("Link 7").
      const numbered = (x) => x.replace(/^link(\d+)$/, (_, i) => t('chain.link', { i }));
      const word = (x) => (armWords().paper || !/^link/.test(x) ? names[x] ?? numbered(x) : numbered(x));
      const words = { a: word(a), b: word(b) };
      return contact
        ? t('collision.contact', { ...words, depth: len(-distance) })
        : t('collision.near', { ...words, gap: len(distance) });
    });
    if (shown.length > MAX_PAIRS) list.push(t('collision.more', { n: shown.length - MAX_PAIRS }));
    const text = list.length === 0 ? '' : t(contact ? 'collision.inContact' : 'collision.nearOnly', { list });
    setText(collision, text);
    collision.hidden = text === '';
    collision.dataset.kind = contact ? 'contact' : 'near';
  }

  state.subscribe((q, { robotChanged, source }) => {
    stop.hidden = true; // a joint move that stops says so again, after this
    if (source === 'lock') showLocks();
    else if (robotChanged) configure();
    else show(q);
    showCollisions();
  });
  prefs.subscribe((key) => {
    if (key === 'angle') configure();
    if (key === 'length') {
      if (kinds.includes('prismatic')) configure();
      showCollisions();
    }
  });
  configure();
  showLocks();
  showCollisions();
}
