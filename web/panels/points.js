// The taught points panel (the issue's §2): "Teach" records the current
// joint vector as the next point (P1, P2, …), "Add qA, qB" the paper's
// poses. Each row shows the point's name (an inline box to rename it), its
// joint values, its configuration label (robot.configuration), whether it
// is inside the limits (robot.withinLimits, robot.clamp) and near a
// singularity (robot.singularities), and buttons to go to it (a MoveJ
// played through the program's transport), move it up or down, delete it.
// The points live in the program store, shared with the program panel.

import { ANGLE, fmt } from '../core/format.js';
import { el, button, rebuild, windowedList, focusedKey } from '../core/dom.js';
import { t, describeError } from '../i18n/index.js';
import { jointKinds } from '../core/models.js';

const SINGULARITIES = [
  ['nearWrist', 'points.singWrist'],
  ['nearElbow', 'points.singElbow'],
  ['nearShoulder', 'points.singShoulder'],
];

/** What the wasm module says about q: configuration, limits, singularities (each null when it refuses). */
function describePoint(robot, q) {
  const tryOr = (fn) => {
    try {
      return fn();
    } catch {
      return null;
    }
  };
  const config = tryOr(() => robot.configuration(q));
  const within = tryOr(() => robot.withinLimits(q));
  const outside = within === false ? tryOr(() => robot.clamp(q).clamped.map((c) => c.joint)) ?? [] : [];
  const sing = tryOr(() => robot.singularities(q));
  const near = sing ? SINGULARITIES.filter(([k]) => sing[k]).map(([, key]) => t(key)) : [];
  return { config, within, outside, near };
}

const badge = (kind, text, title) => el('span', { className: `badge badge-${kind}`, textContent: text, title });

/**
 * @param {HTMLElement} root the `#points-panel` section (filled here)
 * @param {object} ctx {state, prefs, notices, flush, store, goTo(name), ghosts (the view's ghost arms: a hovered point shows as one)}
 */
export function createPointsPanel(root, { state, prefs, notices, store, goTo, ghosts }) {
  const unit = () => ANGLE[prefs.get('angle')];

  const teach = button(t('points.teach'), { className: 'primary', title: t('points.teachTitle'), onClick: teachHere });
  teach.id = 'points-teach';
  const addPaper = button(t('points.addPaper'), { title: t('points.addPaperTitle'), onClick: addPaperPoses });
  addPaper.id = 'points-add-paper';
  const title = el('h2', { id: 'points-title' }, t('points.title'), el('span', { className: 'muted', textContent: t('points.subtitle') }));
  const list = el('ol', { className: 'point-list', id: 'point-list', attrs: { 'aria-label': t('points.listLabel') } });
  const empty = el('p', { className: 'note', id: 'points-empty', textContent: t('points.empty') });
  const rows = windowedList(list); // many points' rows are built as they scroll into view
  const noticeArea = el('div', { className: 'notices', id: 'points-notices', attrs: { 'aria-live': 'polite', 'aria-label': t('points.notices') } });
  root.append(
    el('div', { className: 'panel-head' }, title, el('div', { className: 'panel-actions' }, teach, addPaper)),
    empty,
    list,
    noticeArea,
  );
  root.setAttribute('aria-labelledby', 'points-title');
  const say = notices.at(noticeArea);

  function teachHere() {
    try {
      const name = store.addPoint(state.q);
      say.info(t('points.taught', { name }));
    } catch (e) {
      say.warn(describeError(e, prefs));
    }
  }

  function addPaperPoses() {
    try {
      const names = ['qA', 'qB'].map((pose) => store.addPoint(state.robot.named(pose), pose));
      say.info(t('points.addedPaper', { names }));
    } catch (e) {
      say.warn(describeError(e, prefs));
    }
  }

  function rename(input, from) {
    try {
      const to = store.renamePoint(from, input.value);
      if (to === from) {
        input.value = from;
        return;
      }
      say.info(t('points.renamed', { from, to }));
      // The list was rebuilt: keep typing in the renamed point's box.
      [...list.querySelectorAll('.point-name')].find((n) => n.dataset.focus === `name:${to}`)?.focus();
    } catch (e) {
      say.warn(describeError(e, prefs));
      input.value = from;
    }
  }

  function remove(name) {
    try {
      const start = store.deletePoint(name);
      say.info(start ? t('points.deletedStart', { name, start }) : t('points.deleted', { name }));
    } catch (e) {
      say.warn(describeError(e, prefs));
    }
  }

  function row(p, i, count) {
    const info = describePoint(state.robot, p.q);
    const u = unit();
    const digits = u.id === 'deg' ? 1 : 3;
    const n = i + 1;

    const name = el('input', {
      type: 'text', className: 'point-name', value: p.name, spellcheck: false, autocomplete: 'off',
      dataset: { focus: `name:${p.name}` },
      attrs: { 'aria-label': t('points.nameLabel', { index: n }), maxlength: 200 },
    });
    name.addEventListener('change', () => rename(name, p.name));
    name.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') {
        e.preventDefault();
        rename(name, p.name);
      } else if (e.key === 'Escape') {
        name.value = p.name;
        name.select();
      }
    });

    const badges = el('span', { className: 'point-badges' });
    if (info.config) {
      badges.append(el('code', { className: 'point-config', textContent: info.config, title: t('points.configTitle', { config: info.config }) }));
    }
    if (info.within === true) badges.append(badge('ok', t('points.inLimits'), t('points.inLimitsTitle')));
    else if (info.within === false) {
      badges.append(badge('bad', t('points.outside', { joints: info.outside }), t('points.outsideTitle', { joints: info.outside })));
    }
    if (info.near.length > 0) badges.append(badge('warn', t('points.near', { list: info.near }), t('points.nearTitle', { list: info.near })));
    else if (info.config) badges.append(badge('ok', t('points.clear'), t('points.clearTitle')));

    const values = el('span', {
      className: 'point-q num',
      textContent: `[${p.q.map((v) => fmt(u.fromRad(v), digits)).join(', ')}]${u.id === 'deg' ? '°' : ' rad'}`,
    });

    const actions = el('span', { className: 'row-actions' },
      button(t('points.goTo'), {
        className: 'point-goto', label: t('points.goToLabel', { name: p.name }), title: t('points.goToTitle'),
        dataset: { focus: `goto:${p.name}` }, onClick: () => goTo(p.name, say),
      }),
      button('\u2191', {
        className: 'icon-btn', label: t('points.up', { name: p.name }), disabled: i === 0,
        dataset: { focus: `up:${p.name}` }, onClick: () => store.shiftPoint(p.name, -1),
      }),
      button('\u2193', {
        className: 'icon-btn', label: t('points.down', { name: p.name }), disabled: i === count - 1,
        dataset: { focus: `down:${p.name}` }, onClick: () => store.shiftPoint(p.name, 1),
      }),
      button('\u00d7', {
        className: 'icon-btn danger', label: t('points.delete', { name: p.name }),
        dataset: { focus: `delete:${p.name}` }, onClick: () => remove(p.name),
      }));

    // The mouse over a point shows where it is: its ghost arm in the view.
    const showGhost = () => ghosts?.set('point', [{ q: Array.from(p.q), style: info.within === false ? 'outOfLimits' : 'solution', highlight: true }]);
    const hideGhost = () => ghosts?.clear('point');
    return el('li', {
      className: `point-row${info.within === false ? ' is-outside' : ''}`, dataset: { name: p.name, index: n },
      on: { mouseenter: showGhost, mouseleave: hideGhost, focusin: showGhost, focusout: hideGhost },
    },
      el('span', { className: 'row-index', textContent: String(n), attrs: { 'aria-hidden': 'true' } }),
      el('span', { className: 'point-main' }, name),
      el('span', { className: 'point-info' }, badges, values),
      actions);
  }

  function render() {
    ghosts?.clear('point'); // the rows are rebuilt: a hovered one is gone
    const points = store.points;
    empty.hidden = points.length > 0;
    list.hidden = points.length === 0;
    const key = focusedKey(list);
    const keep = key === undefined ? [] : [points.findIndex((p) => p.name === key.slice(key.indexOf(':') + 1))];
    rebuild(list, () => rows.rows(points.length, (i) => row(points[i], i, points.length), keep), `goto:${points[0]?.name}`);
  }

  // A move's edit changes no point row: only the points' own changes rebuild the list.
  store.subscribe(({ reason }) => reason !== 'moves' && render());
  // The paper's poses A and B are the PUMA560's: another arm has no such button.
  const hasPaperPoses = () => ['qA', 'qB'].every((n) => state.robot.namedPoses().some((p) => p.name === n));
  addPaper.hidden = !hasPaperPoses();
  // The rows show joint values in units of their kinds and badges for the limits: other numbers
  // of the table (an edited a or α) change nothing in them.
  const shape = () => `${jointKinds(state.robot).join()} ${Array.from(state.robot.qlim()).join()}`;
  let shown = shape();
  state.subscribe((_, { robotChanged }) => {
    if (!robotChanged) return;
    addPaper.hidden = !hasPaperPoses();
    const next = shape();
    if (next === shown) return;
    shown = next;
    render();
  });
  prefs.subscribe((key) => key === 'angle' && render());
  render();
}
