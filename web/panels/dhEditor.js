// The DH table you can edit (in the chain panel): per joint its kind, α, a, d or θ, offset and
// limits, each cell an <input> (or <select>) marked data-link (1-based) and data-param; the
// convention; add and remove a joint (1 to 12); undo; "reset to Table 1" and "Table 1 as
// printed"; and copying the table as the toolbox's Python (DHRobot) or MATLAB (SerialLink).
// Every edit rebuilds the robot at once through the module (Robot.fromJson: there is no Apply
// button) and the page follows (presets.setEdited); a cell the module refuses (not a number,
// limits reversed, a prismatic joint's d) is marked with the module's worded error, in the
// page's language, and changes nothing. Angles are in the page's angle unit, lengths (a, d, a
// prismatic joint's offset and limits) in its length unit.

import { Robot } from '../pkg/puma560.js';
import { el, button } from '../core/dom.js';
import { ANGLE, LENGTH, fmtInput, parseNumber, setText } from '../core/format.js';
import { t, describeError } from '../i18n/index.js';

/** The most joints a model may have (the module's MAX_LINKS). */
export const MAX_JOINTS = 12;
/** Below this width (CSS px) the table's rows wrap (`.dh-narrow`). */
const NARROW_PX = 500;
/** Edits remembered for Undo. */
const MAX_UNDO = 100;

/** The cells of a row, in order: each link's `param` and whether it is an angle (else a length) for its kind. */
const PARAMS = ['kind', 'alpha', 'a', 'd', 'theta', 'offset', 'min', 'max'];

/** A cell's parameter in words, for its accessible name. */
function paramName(param) {
  return { alpha: 'α', a: 'a', d: 'd', theta: 'θ', offset: t('dh.editOffset'), min: t('dh.min'), max: t('dh.max'), kind: t('dh.kind') }[param];
}

/** Whether `param` of a link of `kind` is an angle (else a length; `kind` is neither). */
function isAngle(param, kind) {
  if (param === 'alpha' || param === 'theta') return true;
  if (param === 'offset' || param === 'min' || param === 'max') return kind !== 'prismatic';
  return false;
}

/**
 * @param {HTMLElement} root where the editor goes (the chain panel)
 * @param {object} deps {state, prefs, presets: {setEdited(robot, model), model}, notices}
 */
export function createDhEditor(root, { state, prefs, presets, notices }) {
  const convention = el('select', { id: 'dh-convention', dataset: { param: 'convention' }, attrs: { 'aria-label': t('dh.convention') } },
    el('option', { value: 'modified', textContent: t('chain.modified') }),
    el('option', { value: 'standard', textContent: t('chain.standard') }));
  const add = button(t('dh.addJoint'), { className: 'small', onClick: () => structural((m) => addJoint(m)) });
  add.id = 'dh-add';
  const remove = button(t('dh.removeJoint'), { className: 'small', onClick: () => structural((m) => removeJoint(m)) });
  remove.id = 'dh-remove';
  const undo = button(t('dh.undo'), { className: 'small', onClick: () => undoLast() });
  undo.id = 'dh-undo';
  const reset = button(t('dh.resetTable1'), { className: 'small', onClick: () => replaceWith(Robot.modelJson('table1')) });
  reset.id = 'dh-reset';
  const printed = button(t('dh.resetPrinted'), { className: 'small', onClick: () => replaceWith(Robot.modelJson('table1AsPrinted')) });
  printed.id = 'dh-printed';
  const copyPython = button(t('dh.copyPython'), { className: 'small', onClick: () => copy('python') });
  copyPython.id = 'dh-copy-python';
  const copyMatlab = button(t('dh.copyMatlab'), { className: 'small', onClick: () => copy('matlab') });
  copyMatlab.id = 'dh-copy-matlab';
  const head = el('thead');
  const body = el('tbody', { id: 'dh-edit-body' });
  const error = el('p', { className: 'message dh-error', id: 'dh-error', attrs: { role: 'status' }, hidden: true, dataset: { kind: 'error' } });
  root.replaceChildren(
    el('div', { className: 'dh-tools' }, el('label', {}, t('dh.convention'), ' ', convention), add, remove, undo, reset, printed, copyPython, copyMatlab),
    el('div', { className: 'table-scroll' }, el('table', { className: 'dh-edit', id: 'dh-edit' }, head, body)),
    error,
  );

  // Narrow (a phone): each row's cells wrap under their labels instead of one wide table
  // (style.css `.dh-narrow`), so nothing leaves the panel.
  new ResizeObserver(([entry]) => {
    root.classList.toggle('dh-narrow', entry.contentRect.width < NARROW_PX);
  }).observe(root);

  let model = null; // the model shown (a plain object: robot.toJson()'s form, SI units)
  const history = []; // models before each edit, for Undo
  let editing = false; // the page's robot is changing because of this editor

  const au = () => ANGLE[prefs.get('angle')];
  const lu = () => LENGTH[prefs.get('length')] ?? LENGTH.m;

  /** The value of `param` of link `l` (SI units), shown in the page's units; '' for the joint variable. */
  function shown(l, param) {
    const kind = l.kind ?? 'revolute';
    const v = param === 'min' ? l.qlim[0] : param === 'max' ? l.qlim[1] : l[param];
    if (v === undefined) return '';
    // As many decimals as Table 1 has (0.15005 m, 0.0203 m; whole degrees), trailing zeros dropped.
    const text = isAngle(param, kind) ? fmtInput(au().fromRad(v), au().id === 'deg' ? 3 : 5) : fmtInput(lu().fromM(v), lu().id === 'mm' ? 2 : 5);
    return text.includes('.') ? text.replace(/0+$/, '').replace(/\.$/, '') : text;
  }

  function render() {
    const modified = model.convention !== 'standard';
    convention.value = modified ? 'modified' : 'standard';
    const sub = (name) => [name, el('sub', { textContent: modified ? 'i−1' : 'i' })];
    head.replaceChildren(el('tr', {},
      el('th', { scope: 'col', textContent: 'i' }),
      el('th', { scope: 'col', textContent: t('dh.kind') }),
      el('th', { scope: 'col', className: 'num' }, ...sub('α'), ` (${au().symbol})`),
      el('th', { scope: 'col', className: 'num' }, ...sub('a'), ` (${lu().symbol})`),
      el('th', { scope: 'col', className: 'num' }, 'd', el('sub', { textContent: 'i' }), ` (${lu().symbol})`),
      el('th', { scope: 'col', className: 'num' }, 'θ', el('sub', { textContent: 'i' }), ` (${au().symbol})`),
      el('th', { scope: 'col', className: 'num', textContent: t('dh.editOffset') }),
      el('th', { scope: 'col', className: 'num', textContent: t('dh.min') }),
      el('th', { scope: 'col', className: 'num', textContent: t('dh.max') })));
    body.replaceChildren(...model.links.map((l, k) => {
      const i = k + 1;
      const kind = l.kind ?? 'revolute';
      const cells = PARAMS.map((param) => {
        if (param === 'kind') {
          const select = el('select', { dataset: { link: i, param }, attrs: { 'aria-label': t('dh.cellLabel', { i, param: t('dh.kind') }) } },
            el('option', { value: 'revolute', textContent: t('chain.revolute') }),
            el('option', { value: 'prismatic', textContent: t('chain.prismatic') }));
          select.value = kind;
          select.addEventListener('change', () => structural((m) => setKind(m.links[k], select.value)));
          return el('td', { dataset: { label: paramName(param) } }, select);
        }
        // The joint variable's cell (θ of a revolute joint, d of a prismatic one) holds no number.
        const variable = (param === 'theta' && kind === 'revolute') || (param === 'd' && kind === 'prismatic');
        const input = el('input', {
          type: 'text', className: 'num', inputMode: 'decimal', autocomplete: 'off', spellcheck: false,
          value: shown(l, param), placeholder: variable ? `q${i}` : '',
          dataset: { link: i, param },
          attrs: { 'aria-label': t('dh.cellLabel', { i, param: paramName(param) }) },
        });
        input.addEventListener('input', () => edit(k, param, input));
        input.addEventListener('change', () => settle(input, k, param));
        return el('td', { dataset: { label: paramName(param) } }, input);
      });
      return el('tr', { dataset: { link: i } }, el('th', { scope: 'row', textContent: String(i) }), ...cells);
    }));
    add.disabled = model.links.length >= MAX_JOINTS;
    remove.disabled = model.links.length <= 1;
    undo.disabled = history.length === 0;
  }

  /** The model with link `k`'s `param` set from the text (page units); throws `{cell}` (words) for text that is no value. */
  function edited(k, param, text) {
    const next = structuredClone(model);
    const l = next.links[k];
    const kind = l.kind ?? 'revolute';
    const trimmed = text.trim();
    if (trimmed === '') {
      if (param === 'min' || param === 'max') throw { cell: t('dh.needsNumber') };
      delete l[param]; // a blank d or θ: the model's own default, or the joint variable
      return next;
    }
    const v = parseNumber(trimmed);
    if (Number.isNaN(v)) throw { cell: t('dh.notNumber', { text: trimmed.slice(0, 24) }) };
    const si = isAngle(param, kind) ? au().toRad(v) : lu().toM(v);
    if (param === 'min') l.qlim = [si, l.qlim[1]];
    else if (param === 'max') l.qlim = [l.qlim[0], si];
    else l[param] = si;
    return next;
  }

  /** The robot of `next` and its JSON text, or throws the module's error. */
  function build(next) {
    const json = JSON.stringify(next);
    return { robot: Robot.fromJson(json), json };
  }

  /**
   * An edit of one cell, as it is typed: applied at once when the module takes it. The time
   * from the keystroke to the drawn frame (the arm rebuilt, every panel updated, the view drawn:
   * setEdited flushes it) is measured as `pendant:dh-edit` for the page benchmark.
   */
  function edit(k, param, input) {
    performance.mark('pendant:dh-edit');
    let next;
    let built;
    try {
      next = edited(k, param, input.value);
      built = build(next);
    } catch (e) {
      // The page's own word on the text (not a number), else the module's on the model.
      mark(input, e?.cell ?? describeError(e, prefs));
      return;
    }
    clearMark(input);
    commit(next, built);
    performance.measure('pendant:dh-edit', 'pendant:dh-edit');
    performance.clearMarks('pendant:dh-edit');
  }

  /** When the cell is left: a refused value goes back to the model's. */
  function settle(input, k, param) {
    if (input.getAttribute('aria-invalid') === 'true') {
      input.value = shown(model.links[k], param);
      clearMark(input);
    }
  }

  function mark(input, text) {
    input.setAttribute('aria-invalid', 'true');
    input.title = text;
    setText(error, text);
    error.hidden = false;
  }

  function clearMark(input) {
    input?.removeAttribute('aria-invalid');
    if (input) input.title = '';
    setText(error, '');
    error.hidden = true;
  }

  /** Makes `next` (`built`: its robot and JSON) the page's model; the one before goes on the undo list. */
  function commit(next, { robot, json }) {
    history.push(model);
    if (history.length > MAX_UNDO) history.shift();
    model = next;
    editing = true;
    try {
      presets.setEdited(robot, json);
    } finally {
      editing = false;
    }
    undo.disabled = false;
  }

  /** A change of the table's shape (kind, a joint more or less, the convention): applied and re-shown. */
  function structural(change) {
    const next = structuredClone(model);
    change(next);
    try {
      commit(next, build(next));
    } catch (e) {
      setText(error, describeError(e, prefs));
      error.hidden = false;
      return;
    }
    clearMark(null);
    render();
  }

  function undoLast() {
    const before = history.pop();
    if (!before) return;
    const { robot, json } = build(before);
    model = before;
    editing = true;
    try {
      presets.setEdited(robot, json);
    } finally {
      editing = false;
    }
    clearMark(null);
    render();
  }

  /** The table of model JSON `text` (the paper's Table 1 or as printed), as an edit. */
  function replaceWith(text) {
    const next = JSON.parse(text);
    commit(next, build(next));
    clearMark(null);
    render();
  }

  async function copy(language) {
    try {
      // Loaded on first use, as the program's script export is: most visits never copy one.
      const { modelToScript } = await import('../pkg/script.js');
      const code = modelToScript(JSON.stringify(model), language);
      if (!navigator.clipboard?.writeText) throw new Error(t('dh.noClipboard'));
      await navigator.clipboard.writeText(code);
      notices.info(t('dh.copied', { language: language === 'python' ? 'Python' : 'MATLAB' }));
    } catch (e) {
      notices.warn(describeError(e, prefs));
    }
  }

  convention.addEventListener('change', () => structural((m) => {
    m.convention = convention.value;
  }));

  /** The page's model as the table shows it (a model chosen in the list, a link's `dh=`). */
  function load() {
    model = JSON.parse(state.robot.toJson());
    render();
  }

  state.subscribe((_, { robotChanged }) => {
    if (robotChanged && !editing) {
      history.length = 0;
      load();
    }
  });
  prefs.subscribe((key) => (key === 'angle' || key === 'length') && render());
  load();

  return {
    /** The model shown, as JSON text (robot.toJson()'s form). */
    get json() {
      return JSON.stringify(model);
    },
  };
}

/** Link `l` turned into a joint of `kind`: θ and d swap roles (the variable one is dropped). */
function setKind(l, kind) {
  if ((l.kind ?? 'revolute') === kind) return;
  if (kind === 'prismatic') {
    l.kind = 'prismatic';
    l.theta = 0;
    delete l.d;
    l.offset = 0;
    l.qlim = [0, 0.5];
  } else {
    delete l.kind;
    delete l.theta;
    l.d = 0;
    l.offset = 0;
    l.qlim = [-Math.PI, Math.PI];
  }
}

/** The last joint removed (and its value from every named pose). */
function removeJoint(m) {
  m.links.pop();
  for (const p of m.named ?? []) p.q = p.q.slice(0, m.links.length);
}

/** A revolute joint more at the end: no twist, no length, ±180°. */
function addJoint(m) {
  m.links.push({ alpha: 0, a: 0, d: 0, offset: 0, qlim: [-Math.PI, Math.PI] });
  for (const p of m.named ?? []) p.q = [...p.q, 0];
}
