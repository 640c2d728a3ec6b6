// The program panel (the issue's §3 and §4): the move list built from the
// taught points (MoveJ/MoveL to a point, Wait; a duration in s; reorder,
// delete), the start point, "Check" (robot.checkProgram: each move green,
// amber for a warning, red for an error, with its first problem, when it
// happens and a button that shows the arm there), and Run, Step, Pause,
// Stop and Loop through the shared transport (programRun.js). Run stays
// disabled until the current program has been checked without errors;
// after the first Check every edit is checked again at once. Files (save,
// import, export) are programFiles.js's.

import { ANGLE, fmt, parseNumber, fmtInput } from '../core/format.js';
import { el, button, rebuild, windowedList, focusedKey } from '../core/dom.js';
import { MOVE_TYPES } from '../program/store.js';
import { createProgramRunner } from '../program/run.js';
import { ordered, severity } from '../core/problems.js';
import { createProgramFiles } from '../program/files.js';
import { t, describeError } from '../i18n/index.js';

/** The longest move duration, s (the core's MAX_MOVE_DURATION), and the shortest this panel takes. */
const MAX_DURATION = 3600;
const MIN_DURATION = 0.001;

const option = (value, text) => el('option', { value, textContent: text });

/**
 * @param {HTMLElement} root the `#program-panel` section (filled here)
 * @param {object} ctx {state, prefs, notices, view, store, storage}
 * @returns {{goTo(name): void, check(): void, runner}}
 */
export function createProgramPanel(root, ctx) {
  const { state, prefs, notices, store } = ctx;
  const unit = () => ANGLE[prefs.get('angle')];

  // --- the skeleton ---------------------------------------------------------------
  const startSelect = el('select', { id: 'program-start' });
  const head = el('div', { className: 'panel-head' },
    el('h2', { id: 'program-title' }, t('program.title'), el('span', { className: 'muted', textContent: t('program.subtitle') })),
    el('label', { className: 'inline-field', htmlFor: 'program-start' }, el('span', { textContent: t('program.start') }), startSelect));
  const list = el('ol', { className: 'move-list', id: 'move-list', attrs: { 'aria-label': t('program.listLabel') } });
  const empty = el('p', { className: 'note', id: 'program-empty', textContent: t('program.empty') });
  const rows = windowedList(list); // a long program's rows are built as they scroll into view
  const add = (type) => {
    const b = button(t(`program.add${type}`), { className: 'small', title: t(`program.add${type}Title`), onClick: () => addMove(type) });
    b.id = `program-add-${type.toLowerCase()}`;
    return b;
  };
  const addButtons = MOVE_TYPES.map(add);

  const checkBtn = button(t('program.check'), { className: 'primary', title: t('program.checkTitle'), onClick: () => checkNow() });
  checkBtn.id = 'program-check';
  const speedBox = el('input', {
    type: 'text', id: 'program-speed', className: 'num', inputMode: 'decimal', autocomplete: 'off', placeholder: t('program.speedOff'),
  });
  const speedText = el('span');
  const speedLabel = el('label', { htmlFor: 'program-speed', className: 'inline-field' }, speedText, speedBox);
  const status = el('p', { className: 'message', id: 'program-status', attrs: { role: 'status' } });
  const overall = el('ul', { className: 'program-problems', id: 'program-problems', hidden: true });

  const playBtn = el('button', { type: 'button', id: 'program-run', className: 'primary' },
    el('span', { className: 'icon', attrs: { 'aria-hidden': 'true' } }), el('span', { className: 'btn-label' }));
  const stepBtn = button(t('program.step'), { title: t('program.stepTitle'), onClick: () => runner.step() });
  stepBtn.id = 'program-step';
  const stopBtn = button(t('program.stop'), { title: t('program.stopTitle') });
  stopBtn.id = 'program-stop';
  const speedSelect = el('select', { id: 'program-speed-factor', title: t('program.speedFactor'), attrs: { 'aria-label': t('program.speedFactor') } },
    ...['0.25', '0.5', '1', '2'].map((v) => option(v, `${v}×`)));
  speedSelect.value = '1';
  const loopBox = el('input', { type: 'checkbox', id: 'program-loop' });
  const scrub = el('input', { type: 'range', id: 'program-scrub', min: '0', max: '0', step: '1', value: '0', attrs: { 'aria-label': t('program.scrubLabel') } });
  const timeOut = el('output', { className: 'num', id: 'program-time', attrs: { for: 'program-scrub' } });
  const plotsHost = el('div', { className: 'program-plots', id: 'program-plots', hidden: true });
  const filesBox = el('div', { className: 'actions program-files' });
  const noticeArea = el('div', { className: 'notices', id: 'program-notices', attrs: { 'aria-live': 'polite', 'aria-label': t('program.notices') } });

  root.append(
    head,
    empty,
    list,
    el('div', { className: 'actions program-add', attrs: { role: 'group', 'aria-label': t('program.addLabel') } }, ...addButtons),
    el('div', { className: 'actions program-check' }, checkBtn, speedLabel),
    status,
    overall,
    el('div', { className: 'transport' }, playBtn, stepBtn, stopBtn, speedSelect,
      el('label', { className: 'check' }, loopBox, ` ${t('program.loop')}`)),
    el('div', { className: 'scrub' }, scrub, timeOut),
    plotsHost,
    filesBox,
    noticeArea,
  );
  root.setAttribute('aria-labelledby', 'program-title');
  const say = notices.at(noticeArea);

  // --- checking ---------------------------------------------------------------------
  let checking = false; // after a Check, every edit is checked again
  let speedLimit = null; // rad/s, or null: speeds are not checked
  let pending = 0;
  let playingMove = null;

  const runner = createProgramRunner(
    { playBtn, stopBtn, speedSelect, loopBox, scrub, timeOut, plotsHost },
    {
      ...ctx,
      notices: say,
      onResult: () => render(),
      onPlaying: () => updateButtons(),
      onShowMove: (i) => {
        playingMove = i;
        for (const li of list.children) li.classList.toggle('is-current', Number(li.dataset.index) - 1 === i);
      },
    },
  );

  function checkNow() {
    clearTimeout(pending);
    pending = 0;
    if (store.moves.length === 0 && store.points.length === 0) {
      say.info(t('program.nothingToCheck'));
      return;
    }
    checking = true;
    return startCheck();
  }

  /** Checks now: at once for a short program, else in the worker (the status says "Checking…" until it is back). */
  function startCheck() {
    const out = runner.check(speedLimit);
    if (runner.checking) render();
    return out;
  }

  /** Whether a check is waiting to run or running: its result is not shown yet and Run waits for it. */
  const busy = () => pending !== 0 || runner.checking;

  /** After an edit: checked again (coalesced) once Check was pressed, else the old result is dropped. */
  function edited() {
    runner.pause();
    if (!checking) {
      runner.forget();
      render();
      return;
    }
    if (!pending) {
      pending = setTimeout(() => {
        pending = 0;
        startCheck();
      }, 0);
    }
    render(); // Run is disabled until the check has run
  }

  // --- editing ----------------------------------------------------------------------
  function addMove(type) {
    try {
      store.addMove(type);
    } catch (e) {
      say.warn(describeError(e, prefs));
    }
  }

  function setDuration(box, i, old) {
    const v = parseNumber(box.value);
    if (!(v >= MIN_DURATION && v <= MAX_DURATION)) {
      say.warn(t('program.badDuration', { move: i + 1, typed: box.value.trim().slice(0, 24), min: MIN_DURATION, max: MAX_DURATION }));
      box.value = String(old);
      return;
    }
    if (v !== old) store.updateMove(i, { duration: v });
  }

  function setSpeedLimit() {
    const text = speedBox.value.trim();
    if (text === '') {
      speedLimit = null;
    } else {
      const v = parseNumber(text);
      if (!(v > 0)) {
        say.warn(t('program.badSpeed', { typed: text.slice(0, 24) }));
        showSpeed();
        return;
      }
      speedLimit = unit().toRad(v);
    }
    showSpeed();
    if (checking) edited();
  }

  function showSpeed() {
    const u = unit();
    speedText.textContent = t('program.speed', { unit: u.id === 'deg' ? '°/s' : 'rad/s' });
    speedBox.value = speedLimit === null ? '' : fmtInput(u.fromRad(speedLimit), u.id === 'deg' ? 1 : 3);
  }

  // --- rendering --------------------------------------------------------------------
  /** The problem's line: the worded problem, when it happens, a button that shows the arm there. */
  function problemLine(p, { jump = true, tag = 'div' } = {}) {
    const kind = severity(p);
    const parts = [
      el('span', { className: 'problem-text', textContent: describeError(p, prefs) }),
      el('span', { className: 'problem-time num', textContent: t('program.at', { t: fmt(p.t, 2) }) }),
    ];
    if (jump && runner.result?.motion) {
      parts.push(button(t('program.jump'), {
        className: 'small problem-jump', label: t('program.jumpLabel', { t: fmt(p.t, 2) }), onClick: () => runner.jumpTo(p),
      }));
    }
    return el(tag, { className: `problem problem-${kind}`, dataset: { kind: p.kind } }, ...parts);
  }

  function moveStatus(problems) {
    if (problems.length === 0) return el('div', { className: 'move-status', textContent: t('program.moveOk') });
    const [first, ...rest] = ordered(problems);
    const box = el('div', { className: 'move-status' }, problemLine(first));
    if (rest.length > 0) {
      box.append(el('details', { className: 'more-problems' },
        el('summary', { textContent: t('program.more', { n: rest.length }) }),
        ...rest.map((p) => problemLine(p))));
    }
    return box;
  }

  /**
   * A move's target: a select that holds only the current point until it is
   * focused or pressed (the user's click, tap or Tab), then every point. A
   * list of n moves over p points is n options on the page, not n × p.
   */
  function targetSelect(m, n, points) {
    const select = el('select', { className: 'move-target', dataset: { focus: `to:${m.id}` }, attrs: { 'aria-label': t('program.targetLabel', { move: n }) } },
      option(m.to, m.to));
    let full = false;
    const fill = () => {
      if (full) return;
      full = true;
      select.replaceChildren(...points.map((p) => option(p.name, p.name)));
      select.value = m.to;
    };
    for (const type of ['focus', 'pointerdown', 'mousedown', 'keydown']) select.addEventListener(type, fill);
    return select;
  }

  function moveRow(m, i, count, points, mine) {
    const n = i + 1;
    const type = el('select', { className: 'move-type', dataset: { focus: `type:${m.id}` }, attrs: { 'aria-label': t('program.typeLabel', { move: n }) } },
      ...MOVE_TYPES.map((ty) => option(ty, t(`program.type${ty}`))));
    type.value = m.type;
    type.addEventListener('change', () => {
      try {
        store.updateMove(i, { type: type.value });
      } catch (e) {
        say.warn(describeError(e, prefs));
        type.value = m.type;
      }
    });

    let target;
    if (m.type === 'Wait') {
      target = el('span', { className: 'move-target move-hold', textContent: t('program.hold') });
    } else {
      target = targetSelect(m, n, points);
      target.addEventListener('change', () => store.updateMove(i, { to: target.value }));
    }

    const duration = el('input', {
      type: 'text', className: 'move-duration num', inputMode: 'decimal', autocomplete: 'off', value: String(m.duration),
      dataset: { focus: `duration:${m.id}` }, attrs: { 'aria-label': t('program.durationLabel', { move: n }) },
    });
    duration.addEventListener('change', () => setDuration(duration, i, m.duration));
    duration.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') {
        e.preventDefault();
        setDuration(duration, i, m.duration);
      } else if (e.key === 'Escape') {
        duration.value = String(m.duration);
      }
    });

    const actions = el('span', { className: 'row-actions' },
      button('\u2191', { className: 'icon-btn', label: t('program.up', { move: n }), disabled: i === 0, dataset: { focus: `up:${m.id}` }, onClick: () => store.shiftMove(i, -1) }),
      button('\u2193', { className: 'icon-btn', label: t('program.down', { move: n }), disabled: i === count - 1, dataset: { focus: `down:${m.id}` }, onClick: () => store.shiftMove(i, 1) }),
      button('\u00d7', { className: 'icon-btn danger', label: t('program.delete', { move: n }), dataset: { focus: `delete:${m.id}` }, onClick: () => store.deleteMove(i) }));

    let state = 'unchecked';
    let statusEl = null;
    if (mine) {
      state = mine.length === 0 ? 'ok' : mine.some((p) => severity(p) === 'bad') ? 'bad' : 'warn';
      statusEl = moveStatus(mine);
    }
    const li = el('li', { className: `move-row status-${state}${playingMove === i ? ' is-current' : ''}`, dataset: { index: n, status: state } },
      el('span', { className: 'row-index', textContent: String(n), attrs: { 'aria-hidden': 'true' } }),
      type,
      target,
      el('span', { className: 'move-time' }, duration, el('span', { className: 'unit', textContent: t('program.seconds'), attrs: { 'aria-hidden': 'true' } })),
      actions,
      statusEl);
    return li;
  }

  /**
   * Move 0: the approach a run makes first, from where the arm was when the
   * program was checked to its start point (not editable; it follows the arm).
   */
  function approachRow(result) {
    const mine = result.problems.filter((p) => p.move === -1);
    const state = mine.length === 0 ? 'ok' : mine.some((p) => severity(p) === 'bad') ? 'bad' : 'warn';
    return el('li', { className: `move-row move-approach status-${state}${playingMove === -1 ? ' is-current' : ''}`, dataset: { index: 0, status: state } },
      el('span', { className: 'row-index', textContent: '0', attrs: { 'aria-hidden': 'true' } }),
      el('span', { className: 'move-approach-text', textContent: t('program.approach', { to: store.start ?? '', duration: fmt(result.approach, 2) }) }),
      moveStatus(mine));
  }

  function statusText(result, moves) {
    if (moves.length === 0) return { kind: 'info', text: t('program.statusEmpty') };
    if (busy()) return { kind: 'info', text: t('program.statusChecking') };
    if (!result) return { kind: 'info', text: t('program.statusUnchecked') };
    const bad = result.problems.filter((p) => severity(p) === 'bad');
    const warn = result.problems.filter((p) => severity(p) === 'warn');
    const total = fmt(result.total, 2);
    if (bad.length > 0) {
      const badMoves = new Set(bad.filter((p) => p.move !== null).map((p) => p.move)).size;
      return { kind: 'error', text: t('program.statusBad', { errors: bad.length, moves: badMoves, count: moves.length }) };
    }
    if (warn.length > 0) return { kind: 'warn', text: t('program.statusWarn', { warnings: warn.length, count: moves.length, total }) };
    return { kind: 'ok', text: t('program.statusOk', { count: moves.length, total }) };
  }

  function updateButtons() {
    const runnable = runner.runnable() && !busy();
    playBtn.disabled = !runnable && !runner.playing;
    stepBtn.disabled = !runnable;
    stopBtn.disabled = !runner.loaded;
    scrub.disabled = !runner.loaded;
    const why = runnable ? '' : t(store.moves.length === 0 ? 'program.runNeedsMoves' : 'program.runNeedsCheck');
    playBtn.title = why;
    stepBtn.title = why || t('program.stepTitle');
    const noPoints = store.points.length === 0;
    for (const b of addButtons.slice(0, 2)) {
      b.disabled = noPoints;
      b.title = noPoints ? t('program.needPoint') : t(`program.add${b.id.endsWith('movej') ? 'MoveJ' : 'MoveL'}Title`);
    }
    files.update();
  }

  function render() {
    const points = store.points;
    const moves = store.moves;
    const result = busy() ? null : runner.result;

    // The start point.
    const start = store.start;
    startSelect.replaceChildren(...points.map((p) => option(p.name, p.name)));
    startSelect.disabled = points.length === 0;
    if (points.length === 0) startSelect.append(option('', t('program.noPoints')));
    startSelect.value = start ?? '';

    empty.hidden = moves.length > 0;
    list.hidden = moves.length === 0;
    // Each move's problems, grouped once (not one pass over every problem per move).
    const byMove = result ? Map.groupBy(result.problems, (p) => p.move) : null;
    const focused = Number(focusedKey(list)?.split(':')[1]);
    const keep = [moves.findIndex((m) => m.id === focused)];
    rebuild(list, () => [
      ...(result && result.approach !== null ? [approachRow(result)] : []),
      ...rows.rows(moves.length, (i) => moveRow(moves[i], i, moves.length, points, byMove ? byMove.get(i) ?? [] : null), keep),
    ]);

    const s = statusText(result, moves);
    status.textContent = s.text;
    status.dataset.kind = s.kind;

    const whole = result ? ordered(result.problems.filter((p) => p.move === null)) : [];
    overall.hidden = whole.length === 0;
    overall.replaceChildren(...whole.map((p) => problemLine(p, { jump: false, tag: 'li' })));
    updateButtons();
  }

  // --- wiring -------------------------------------------------------------------------
  const files = createProgramFiles(filesBox, { ...ctx, notices: say });

  startSelect.addEventListener('change', () => store.setStart(startSelect.value));
  speedBox.addEventListener('change', setSpeedLimit);
  speedBox.addEventListener('keydown', (e) => e.key === 'Enter' && setSpeedLimit());
  store.subscribe(({ reason }) => {
    if (reason === 'replace' || reason === 'restore' || reason === 'clear') checking = false;
    edited();
  });
  state.subscribe((_, { robotChanged }) => robotChanged && edited());
  prefs.subscribe((key) => {
    if (key === 'angle') showSpeed();
    if (key === 'angle' || key === 'length') render();
  });

  showSpeed();
  render();

  return {
    goTo: (name, where) => runner.goTo(name, where),
    check: checkNow,
    runner,
  };
}
