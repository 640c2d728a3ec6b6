// The DH chain (`panels=chain`): the paper's equation (1) link by link. For the current joint
// values each link shows its DH row with the joint variable substituted (θ_i = q_i + offset, or
// d_i for a prismatic joint), the product equation (1) makes of it, A_i (robot.A) and ⁰T_i
// (robot.fkineAll), all from the module and updated with every change of q. Hovering or
// focusing link i marks frames i − 1 and i in the view, labelled with their numbers; a toggle
// shows every link frame. Each matrix is a table marked data-matrix="A3" / "T03" holding its
// 16 numbers row by row, the translation in the page's length unit.

import { el } from '../core/dom.js';
import { ANGLE, LENGTH, fmt, setText } from '../core/format.js';
import { createMatrix } from '../core/matrix.js';
import { t } from '../i18n/index.js';
import { jointKinds } from '../core/models.js';

/** `name` with subscript `index` (and superscript `sup` before it): ⁰T₃, A₃, θ₃. */
function symbol(name, index, sup) {
  return el('span', { className: 'sym' }, sup === undefined ? null : el('sup', { textContent: String(sup) }), name,
    el('sub', { textContent: String(index) }));
}

/**
 * @param {HTMLElement} root the panel's section
 * @param {object} deps {state, prefs, view}
 */
export function createChainPanel(root, { state, prefs, view }) {
  root.setAttribute('aria-labelledby', 'chain-title');
  const subtitle = el('span', { className: 'muted' });
  const equation = el('p', { className: 'note chain-equation' });
  const allFrames = el('input', { type: 'checkbox', id: 'chain-all-frames' });
  allFrames.addEventListener('change', () => view.setVisible('linkFrames', allFrames.checked));
  const list = el('ol', { className: 'chain-list', id: 'chain-list' });
  root.replaceChildren(
    el('div', { className: 'panel-head' },
      el('h2', { id: 'chain-title' }, t('chain.title'), ' ', subtitle),
      el('label', { className: 'check' }, allFrames, ' ', t('chain.allFrames'))),
    equation,
    // The editable DH table (dhEditor.js, mounted by app.js).
    el('div', { className: 'dh-editor', id: 'dh-editor' }),
    el('p', { className: 'note', textContent: t('chain.note') }),
    list,
  );

  let links = []; // per link: {li, variable, factors, a, t}
  let shape = ''; // the model the rows were built for (its DH table and convention)

  const angleUnit = () => ANGLE[prefs.get('angle')];
  const lengthUnit = () => LENGTH[prefs.get('length')] ?? LENGTH.m;
  const angle = (rad) => `${fmt(angleUnit().fromRad(rad), angleUnit().id === 'deg' ? 2 : 4)}${angleUnit().id === 'deg' ? '°' : ' rad'}`;
  const length = (m) => `${fmt(lengthUnit().fromM(m), lengthUnit().digits)} ${lengthUnit().symbol}`;

  /** Marks frames i − 1 and i in the view (link i, 1-based), or none. */
  function mark(i) {
    view.markFrames(i ? [i - 1, i] : []);
    for (const l of links) l.li.classList.toggle('is-marked', l.index === i);
  }

  /** One list item per link of the current model. */
  function build() {
    const rows = state.robot.dhTable();
    const modified = state.robot.convention === 'modified';
    setText(subtitle, t(modified ? 'chain.modified' : 'chain.standard'));
    setText(equation, t(modified ? 'chain.eqModified' : 'chain.eqStandard'));
    links = rows.map((row, k) => {
      const i = k + 1;
      const prismatic = row.kind === 'prismatic';
      // Equation (1), modified DH: A_i = Rot(x, α_{i−1}) Trans(x, a_{i−1}) Rot(z, θ_i) Trans(z, d_i);
      // standard DH: A_i = Rot(z, θ_i) Trans(z, d_i) Trans(x, a_i) Rot(x, α_i).
      const p = modified ? i - 1 : i;
      const terms = modified
        ? [['Rot', 'x', symbol('α', p)], ['Trans', 'x', symbol('a', p)], ['Rot', 'z', symbol('θ', i)], ['Trans', 'z', symbol('d', i)]]
        : [['Rot', 'z', symbol('θ', i)], ['Trans', 'z', symbol('d', i)], ['Trans', 'x', symbol('a', i)], ['Rot', 'x', symbol('α', i)]];
      const factor = ([op, ax, sym]) => el('span', { className: 'factor' }, `${op}(${ax}, `, sym, ')');
      const values = terms.map(() => el('span', { className: 'num' }));
      const product = (parts) => parts.flatMap((part, n) => (n === 0 ? [part] : [' · ', part]));
      const variable = el('span', { className: 'num chain-variable' });
      const a = createMatrix(undefined, { label: t('chain.aLabel', { i }), name: `A${i}` });
      const T = createMatrix(undefined, { label: t('chain.tLabel', { i }), name: `T0${i}` });
      const li = el('li', { className: 'chain-link', tabIndex: 0, dataset: { link: i } },
        el('p', { className: 'chain-head' },
          el('b', { textContent: t('chain.link', { i }) }), ' ',
          el('span', { className: 'muted', textContent: t(prismatic ? 'chain.prismatic' : 'chain.revolute') }), ' · ',
          prismatic ? symbol('d', i) : symbol('θ', i), ' = ', symbol('q', i), ' + ', t('chain.offset'), ' = ', variable),
        el('p', { className: 'chain-eq' }, symbol('A', i), ' = ', ...product(terms.map(factor))),
        el('p', { className: 'chain-eq chain-values' }, '= ', ...product(terms.map(([op, ax], n) => el('span', { className: 'factor' }, `${op}(${ax}, `, values[n], ')')))),
        el('div', { className: 'chain-matrices' },
          el('figure', {}, el('figcaption', {}, symbol('A', i)), a.table),
          el('figure', {}, el('figcaption', {}, symbol('T', i, 0), ' = ', ...(i === 1 ? [symbol('A', 1)] : [symbol('T', i - 1, 0), symbol('A', i)])), T.table)));
      li.addEventListener('pointerenter', () => mark(i));
      li.addEventListener('focus', () => mark(i));
      li.addEventListener('pointerleave', () => document.activeElement !== li && mark(0));
      li.addEventListener('blur', () => mark(0));
      return { index: i, li, prismatic, modified, variable, values, a, T };
    });
    list.replaceChildren(...links.map((l) => l.li));
  }

  /** The joint values into every row, A_i and ⁰T_i (when the panel shows; else once it does). */
  let stale = false;
  function update() {
    if (root.hidden) {
      stale = true;
      return;
    }
    stale = false;
    const robot = state.robot;
    const q = state.q;
    const frames = robot.fkineAll(q);
    const lu = lengthUnit();
    // The rows as the model has them now: an edited table changes their numbers in place.
    const rows = robot.dhTable();
    for (const l of links) {
      const k = l.index - 1;
      const row = rows[k];
      const s = row.flip ? -1 : 1;
      const v = s * q[k] + row.offset; // θ_i (rad) or d_i (m): what A(i, q_i) substitutes
      setText(l.variable, l.prismatic ? length(v) : angle(v));
      const theta = l.prismatic ? row.theta : v;
      const d = l.prismatic ? v : row.d;
      const shown = l.modified ? [angle(row.alpha), length(row.a), angle(theta), length(d)] : [angle(theta), length(d), length(row.a), angle(row.alpha)];
      shown.forEach((text, n) => setText(l.values[n], text));
      l.a.show(robot.A(l.index, q[k]), lu);
      l.T.show(frames.subarray(16 * k, 16 * k + 16), lu);
    }
  }

  /** New items only for a chain of another shape (joints, kinds, convention); numbers change in place. */
  function rebuildIfNeeded() {
    const next = `${state.robot.convention} ${jointKinds(state.robot).join()}`;
    if (next !== shape) {
      shape = next;
      build();
    }
  }

  state.subscribe((_, { robotChanged }) => {
    if (robotChanged) rebuildIfNeeded();
    update();
  });
  prefs.subscribe((key) => (key === 'angle' || key === 'length') && update());
  // Shown again (panels= or a host's config): brought up to date.
  new MutationObserver(() => stale && update()).observe(root, { attributes: true, attributeFilter: ['hidden'] });
  rebuildIfNeeded();
  update();
}
