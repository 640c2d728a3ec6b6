// The inverse-kinematics panel (paper step 4). The target is the current
// pose, or typed as x, y, z and RPY (zyx), or pasted as a full 4×4 T. The
// wasm module builds the pose (xyzRpy2tr), validates the matrix and solves
// (robot.ikine); this file reads fields, lists solutions and applies one
// through the state module.

import { tr2rpy, xyzRpy2tr } from '../pkg/puma560.js';
import { ANGLE, LENGTH, fmt, fmtInput, jointUnit, matrixText, parseNumber, parseNumberList, setText } from '../core/format.js';
import { el } from '../core/dom.js';
import { describeClamps } from './presets.js';
import { t, describeError, describeStop, outsideWorkspace } from '../i18n/index.js';

const FIELD_NAMES = ['x', 'y', 'z', 'roll', 'pitch', 'yaw'];

/** "lun" → "shoulder left, elbow up, no flip" (in the page's language). */
export function configLabel(config) {
  if (!config) return t('ik.numericLabel'); // an arm without the closed form's labels
  const words = t('ik.configWords');
  const [s, e, w] = config;
  return [words[s], words[e], words[w]].filter(Boolean).join(t('list.sep'));
}

// --- form parsing ---------------------------------------------------------------

/** T from a pasted matrix (16 numbers row by row), or throws an Error for the panel. */
function parseMatrixTarget(text) {
  const { values, bad } = parseNumberList(text);
  if (bad !== null) throw new Error(t('ik.matrixNotNumber', { bad: bad.slice(0, 20) }));
  if (values.length !== 16) throw new Error(t('ik.matrixCount', { count: values.length }));
  return Float64Array.from(values);
}

/**
 * T from the six fields x, y, z (length unit `lu`) and roll, pitch, yaw
 * (zyx, angle unit `au`), or throws an Error naming the bad field.
 */
function parseFieldsTarget(fields, au, lu) {
  const v = fields.map((f, i) => {
    const x = parseNumber(f.value);
    if (Number.isNaN(x)) throw new Error(t('ik.fieldNotNumber', { field: t(`ik.field.${FIELD_NAMES[i]}`), typed: f.value.trim().slice(0, 20) }));
    return x;
  });
  return xyzRpy2tr(v.slice(0, 3).map((x) => lu.toM(x)), v.slice(3).map((x) => au.toRad(x)), 'zyx');
}

/** The panel width (CSS px) at and below which the solution table takes two lines a row. */
const NARROW_PX = 470;

// --- solution table ---------------------------------------------------------------

function badge(kind, text, title = '') {
  const el = document.createElement('span');
  el.className = `badge badge-${kind}`;
  el.textContent = text;
  if (title) el.title = title;
  return el;
}

/**
 * Why q4 has the value shown at the wrist singularity: ikine keeps q4 at
 * the reference (the current q4) on the no-flip solution; the flipped
 * solution turns the wrist half a turn from there.
 */
function wristSingularNote(config) {
  return t(config[2] === 'n' ? 'ik.wristNoteNoFlip' : 'ik.wristNoteFlip');
}

/**
 * One row of the solution table.
 * @param {import('../pkg/puma560.js').IkSolution} s
 * @param {object} o {index, unit, current, outside (joints outside the limits), onApply}
 */
function solutionRow(s, { index, units, current, outside, onApply }) {
  const tr = document.createElement('tr');
  // A numeric solution has no configuration: it is named by its number.
  const name = s.config ?? `#${index + 1}`;
  tr.dataset.config = name;
  if (current) tr.classList.add('current');

  const cfg = document.createElement('th');
  cfg.scope = 'row';
  const code = document.createElement('code');
  code.textContent = name;
  const lbl = document.createElement('span');
  lbl.className = 'cfg-label';
  lbl.textContent = configLabel(s.config);
  const badges = document.createElement('span');
  badges.className = 'cfg-badges';
  if (s.withinLimits) {
    badges.append(badge('ok', t('ik.inLimits')));
  } else {
    const out = outside.map((j) => `J${j}`).join(' ');
    badges.append(badge('bad', t('ik.outside', { joints: out }), t('ik.outsideTitle', { joints: out })));
  }
  if (s.wristSingular) badges.append(badge('warn', t('ik.wristSingular'), wristSingularNote(s.config)));
  if (current) badges.append(badge('current', t('ik.current')));
  cfg.append(code, lbl, badges);
  tr.append(cfg);

  s.q.forEach((v, i) => {
    const td = document.createElement('td');
    td.className = 'num';
    const u = units[i];
    td.textContent = fmt(u.from(v), u.id === 'deg' || u.id === 'mm' ? 1 : 3);
    tr.append(td);
  });

  const act = document.createElement('td');
  const btn = document.createElement('button');
  btn.type = 'button';
  btn.className = 'small';
  btn.textContent = t('ik.apply');
  btn.disabled = !s.withinLimits;
  btn.setAttribute('aria-label', t('ik.applyLabel', { n: index + 1, config: name, label: configLabel(s.config) }));
  btn.addEventListener('click', onApply);
  act.append(btn);
  tr.append(act);
  return tr;
}

// --- the panel --------------------------------------------------------------------

/**
 * @param {HTMLElement} root the IK panel
 * @param {object} deps {state, prefs, notices, flush, view, ghosts}
 */
export function createIkPanel(root, { state, prefs, notices, flush, view, ghosts }) {
  const $ = (id) => root.querySelector(`#${id}`);
  const modeRadios = root.querySelectorAll('input[name="ik-mode"]');
  const fields = FIELD_NAMES.map((k) => $(`ik-${k}`));
  const fieldsBox = $('ik-fields');
  const matrixBox = $('ik-matrix-box');
  const matrixInput = $('ik-matrix');
  const useCurrent = $('ik-use-current');
  const message = $('ik-message');
  const results = $('ik-results');
  const tbody = $('ik-tbody');
  const showGhost = $('ik-ghost');

  // The table's two-line layout (style.css `.ik-narrow`) when the panel is at
  // most NARROW_PX wide. A class from a ResizeObserver, not a CSS container
  // query: with a size container on the page every style update must lay the
  // page out first, and the view's fillText updates style, so each slider step
  // paid a forced layout of about 3 ms (tests/bench-page.mjs).
  new ResizeObserver(([entry]) => {
    root.classList.toggle('ik-narrow', entry.contentRect.width <= NARROW_PX);
  }).observe(root);

  // The units the fields are shown in (they change with the page's toggles).
  let shownAngle = prefs.get('angle');
  let shownLength = prefs.get('length');
  const au = () => ANGLE[shownAngle];
  const lu = () => LENGTH[shownLength];

  // The exact target while the fields show it (a captured pose, or a target
  // re-shown in new units); null once a field is edited. The matrix box
  // shows it too while matrixInput.dataset.fromPose is '1'.
  let exactT = null;
  let solutions = [];
  let solved = false; // a list (or an error) from Solve is on screen
  let engaged = false; // the target frame is shown once the user uses the panel
  let currentRow = -1;

  const mode = () => [...modeRadios].find((r) => r.checked)?.value ?? 'fields';

  /** Shows T in the fields (in the shown units) and the matrix box; Solve then uses T itself. */
  function fillFromT(T) {
    const rpy = tr2rpy(T, 'zyx');
    const l = lu();
    const a = au();
    for (let i = 0; i < 3; i++) fields[i].value = fmtInput(l.fromM(T[4 * i + 3]), l.id === 'm' ? 6 : 3);
    for (let i = 0; i < 3; i++) fields[3 + i].value = fmtInput(a.fromRad(rpy[i]), a.id === 'deg' ? 4 : 6);
    matrixInput.value = matrixText(T);
    exactT = T;
    matrixInput.dataset.fromPose = '1';
  }

  function captureCurrent() {
    engaged = true;
    fillFromT(state.robot.fkine(state.q));
    setMessage('');
    updateGhost();
  }

  /** The target T from the inputs, or throws an Error with a message for the panel. */
  function readTarget() {
    if (mode() === 'matrix') {
      return exactT && matrixInput.dataset.fromPose === '1' ? exactT : parseMatrixTarget(matrixInput.value);
    }
    return exactT ?? parseFieldsTarget(fields, au(), lu());
  }

  function setMessage(text, kind = 'error') {
    setText(message, text);
    message.dataset.kind = kind;
    message.hidden = text === '';
  }

  function updateGhost() {
    if (!showGhost.checked || !engaged) {
      view.setGhost(null);
      return;
    }
    try {
      view.setGhost(readTarget());
    } catch {
      view.setGhost(null);
    }
  }

  /** Solves the target with the current model; `why` prefixes the message (e.g. a model change). */
  function solve(why = '') {
    engaged = true;
    solved = true;
    let T;
    try {
      T = readTarget();
    } catch (e) {
      fail(`${why}${describeError(e, prefs)}`);
      return;
    }
    try {
      solutions = state.robot.ikine(T, state.q);
    } catch (e) {
      const hint = e?.kind === 'NotATransform' ? ` ${t('ik.notTransformHint')}` : '';
      fail(`${why}${describeStop(e, () => workspaceDistance(T), prefs)}${hint}`);
      return;
    }
    updateGhost();
    ghostsLive = true;
    const inside = solutions.filter((s) => s.withinLimits).length;
    setMessage(
      `${why}${t('ik.solved', { count: solutions.length, inside })}${inside === 0 ? outsideNote(T) : ''}`,
      inside === 0 && outsideNote(T) ? 'error' : 'ok',
    );
    render();
  }

  /** How far (m) the target's wrist centre is outside the workspace; 0 when that cannot be told. */
  function workspaceDistance(T) {
    try {
      return state.robot.workspaceDistance(T);
    } catch {
      return 0;
    }
  }

  /** " Outside the workspace by 12.3 mm." when the target's wrist centre is outside it, else "". */
  const outsideNote = (T) => outsideWorkspace(workspaceDistance(T), prefs);

  function fail(text) {
    solutions = [];
    render();
    setMessage(text, 'error');
  }

  /** Index of the solution equal to the current q, or −1. */
  function findCurrent() {
    const q = state.q;
    return solutions.findIndex((s) => s.q.every((v, i) => Math.abs(v - q[i]) < 1e-7));
  }

  function apply(s) {
    const lockedJoint = state.lockedChange(s.q);
    if (lockedJoint) {
      notices.warn(t('exercise.lockedRefused', { joint: lockedJoint }));
      return;
    }
    const clamped = state.set(s.q, 'ik');
    if (clamped.length > 0) {
      notices.warn(t('ik.applyClamped', { list: describeClamps(clamped, au()) }));
    }
    flush();
    render();
  }

  // Every solution but the arm's own as a ghost arm; hovering a row or a ghost highlights the
  // other, clicking a ghost applies it.
  // The ghosts belong to the arm as it was solved for: they are drawn from a Solve until the
  // arm is moved by anything but this panel (its Apply and a click on a ghost keep them: the
  // arm is then at one of the solutions). A slider, a jog, a drag, a preset or a playback
  // moving the arm clears them, and the message says so; the next Solve draws them again.
  let hoveredRow = -1;
  let ghostRows = []; // the solution index of each drawn ghost
  let ghostsLive = false;
  function showGhosts() {
    const drawn = showGhost.checked && ghostsLive;
    ghostRows = drawn ? solutions.map((_, i) => i).filter((i) => i !== currentRow) : [];
    ghosts.set('ik', ghostRows.map((i) => ({
      q: Array.from(solutions[i].q),
      style: solutions[i].withinLimits ? 'solution' : 'outOfLimits',
      highlight: i === hoveredRow,
    })), {
      onPick: (g) => pickGhost(ghostRows[g]),
      onHover: (g) => hoverRow(g >= 0 ? ghostRows[g] : -1),
    });
  }
  function hoverRow(i) {
    if (i === hoveredRow) return;
    hoveredRow = i;
    [...tbody.children].forEach((tr, k) => tr.classList.toggle('hovered', k === i));
    showGhosts();
  }
  function pickGhost(i) {
    const s = solutions[i];
    if (!s) return;
    if (!s.withinLimits) {
      const out = state.robot.clamp(s.q).clamped.map((c) => `J${c.joint}`).join(' ');
      notices.warn(t('ik.ghostOutside', { config: s.config ?? `#${i + 1}`, joints: out }));
      return;
    }
    apply(s);
  }

  /** One column per joint of the arm (its angle, or its length for a prismatic joint): their units. */
  function jointColumns() {
    const units = state.robot.joints().map((j) => jointUnit(j.kind, shownAngle, shownLength));
    const head = root.querySelector('.ik-table thead tr');
    const columns = [...head.querySelectorAll('th.q-col')];
    if (columns.length !== units.length) {
      for (const th of columns) th.remove();
      const last = head.lastElementChild;
      for (let j = 1; j <= units.length; j++) head.insertBefore(el('th', { scope: 'col', className: 'num q-col', textContent: `q${j}` }), last);
    }
    return units;
  }

  function render() {
    results.hidden = solutions.length === 0;
    currentRow = findCurrent();
    hoveredRow = -1;
    showGhosts();
    const units = jointColumns();
    tbody.replaceChildren(
      ...solutions.map((s, index) =>
        solutionRow(s, {
          index,
          units,
          current: index === currentRow,
          outside: s.withinLimits ? [] : state.robot.clamp(s.q).clamped.map((c) => c.joint),
          onApply: () => apply(s),
        }),
      ),
    );
    [...tbody.children].forEach((tr, i) => {
      tr.addEventListener('mouseenter', () => hoverRow(i));
      tr.addEventListener('mouseleave', () => hoverRow(-1));
    });
  }

  /**
   * Moves the "current" mark to the row of the arm's own solution, if any, and
   * draws the others as ghosts: what a move of the arm changes, without
   * rebuilding the rows (a slider dragged through a solution's pose).
   */
  function markCurrent() {
    currentRow = findCurrent();
    [...tbody.children].forEach((tr, i) => {
      const current = i === currentRow;
      tr.classList.toggle('current', current);
      const badges = tr.querySelector('.cfg-badges');
      const mark = badges.querySelector('.badge-current');
      if (current && !mark) badges.append(badge('current', t('ik.current')));
      else if (!current) mark?.remove();
    });
    showGhosts();
  }

  /** Re-shows the target in the new units, read with the units it was typed in. */
  function unitsChanged() {
    let T = null;
    try {
      T = readTarget();
    } catch {
      /* leave what the user typed */
    }
    shownAngle = prefs.get('angle');
    shownLength = prefs.get('length');
    try {
      if (T) fillFromT(T);
    } catch {
      /* a typed matrix that is not a rigid transform has no roll, pitch, yaw: leave it as typed (Solve says why) */
    }
    for (const el of root.querySelectorAll('.ik-angle-unit')) setText(el, au().symbol);
    for (const el of root.querySelectorAll('.ik-length-unit')) setText(el, lu().symbol);
    render();
  }

  // --- wiring -----------------------------------------------------------------------
  fields.forEach((f) =>
    f.addEventListener('input', () => {
      engaged = true;
      exactT = null;
      updateGhost();
    }),
  );
  matrixInput.addEventListener('input', () => {
    engaged = true;
    matrixInput.dataset.fromPose = '0';
    updateGhost();
  });
  modeRadios.forEach((r) =>
    r.addEventListener('change', () => {
      fieldsBox.hidden = mode() !== 'fields';
      matrixBox.hidden = mode() !== 'matrix';
      updateGhost();
    }),
  );
  useCurrent.addEventListener('click', captureCurrent);
  root.querySelector('form').addEventListener('submit', (e) => {
    e.preventDefault();
    solve();
  });
  showGhost.addEventListener('change', () => {
    updateGhost();
    showGhosts();
  });
  prefs.subscribe((key) => (key === 'angle' || key === 'length') && unitsChanged());

  state.subscribe((_, { source, robotChanged }) => {
    // A new model has other limits (and clamped q): the listed badges and
    // Apply buttons would be stale, so solve the same target again.
    if (robotChanged) {
      jointColumns();
      // Another arm of other joints: its own target, the old list means nothing for it.
      if (solutions.length > 0 && solutions[0].q.length !== state.dof) {
        solutions = [];
        solved = false;
        render();
        setMessage('', 'info');
        captureCurrent();
        return;
      }
      if (solved) solve(t('ik.solvedAgain', { model: state.robot.name }));
      return;
    }
    if (solutions.length === 0) return;
    // Moved by anything but this panel: the ghosts are no longer the arm's.
    if (source !== 'ik' && ghostsLive) {
      ghostsLive = false;
      showGhosts();
      setMessage(`${message.textContent} ${t('ik.ghostsCleared')}`, message.dataset.kind);
    }
    // Marks the "current" row when the arm moves.
    if (source !== 'playback' && findCurrent() !== currentRow) markCurrent();
  });

  jointColumns();
  captureCurrent();
  engaged = false;
  updateGhost();
}
