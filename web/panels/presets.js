// Named poses (the model's own, robot.namedPoses), the model choice (the paper's two tables,
// then every Robotics Toolbox arm the module bundles: models.js) and the DH table with the
// errata note.

import { ANGLE, LENGTH, fmt, fmtAngle, setText } from '../core/format.js';
import { models, modelInfo, makeRobot, setEditedModel, jointKinds } from '../core/models.js';
import { t, setArmWords } from '../i18n/index.js';

/** Button labels for the paper's named poses, in display order (another arm's are its own). */
// Labels, hints and descriptions are looked up in the catalogue (presets.label.<name>, …) when shown.
export const PRESETS = [
  { name: 'qA', get label() { return 'A'; }, get hint() { return t('presets.paper'); } },
  { name: 'qB', get label() { return 'B'; }, get hint() { return t('presets.paper'); } },
  { name: 'qz', get label() { return t('presets.label.qz'); } },
  { name: 'qr', get label() { return t('presets.label.qr'); } },
  { name: 'qs', get label() { return t('presets.label.qs'); } },
  { name: 'qn', get label() { return t('presets.label.qn'); } },
];

/** A named pose's description in the page's language (the module's English one for an unknown pose). */
export function poseDescription(name, fallback) {
  return t('presets.desc')[name] ?? fallback ?? name;
}

/**
 * Explains each clamped joint: "J3 clamped to −45.0° (its lower limit)". `unit` the angle
 * unit; `robot` (optional) says which joints are prismatic, whose limits are lengths (shown in
 * `length`, metres by default).
 */
export function describeClamps(clamped, unit, { robot = null, length = LENGTH.m } = {}) {
  const prismatic = robot ? robot.joints().map((j) => j.kind === 'prismatic') : [];
  return clamped
    .map((c) => t('joints.clamped', {
      joint: c.joint,
      limit: prismatic[c.joint - 1] ? `${fmt(length.fromM(c.limit), length.digits)} ${length.symbol}` : fmtAngle(c.limit, unit, unit.id === 'deg' ? 1 : 3),
      bound: c.bound,
    }))
    .join(', ');
}

/**
 * @param {object} els {buttons, modelSelect, dhBody}
 * @param {object} deps {state, prefs, notices, flush}
 */
export function createPresets({ buttons, modelSelect, dhBody }, { state, prefs, notices, flush, drawWith = (change) => change(), model = 'used' }) {
  const unit = () => ANGLE[prefs.get('angle')];
  const clamps = (clamped) => describeClamps(clamped, unit(), { robot: state.robot, length: LENGTH[prefs.get('length')] });
  let current = model; // the page id of state.robot's model
  // The words follow the arm: the paper's PUMA560 has named bodies, another arm numbered links.
  // Set before the state changes, so that every panel words the new arm.
  const wordsFor = (id) => setArmWords({ paper: modelInfo(id)?.group === 'paper' });
  wordsFor(current);
  const label = () => modelInfo(current)?.label ?? current;

  /** One button per named pose of the current model: the paper's six in its order, else the model's own. */
  function renderPoses() {
    const poses = state.robot.namedPoses();
    const descriptions = new Map(poses.map((p) => [p.name, p.description]));
    const paper = modelInfo(current)?.group === 'paper';
    const list = paper ? PRESETS : poses.map((p) => ({ name: p.name, label: p.name }));
    buttons.replaceChildren(...list.map((p) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'preset';
      b.dataset.pose = p.name;
      b.textContent = p.label;
      if (p.hint) {
        const small = document.createElement('small');
        small.textContent = p.hint;
        b.append(' ', small);
      }
      const desc = poseDescription(p.name, descriptions.get(p.name) || p.label);
      b.title = `${p.name}: ${desc}`;
      b.setAttribute('aria-label', t('presets.poseLabel', { name: p.name, desc }));
      b.addEventListener('click', () => {
        const q = state.robot.named(p.name);
        const lockedJoint = state.lockedChange(q);
        if (lockedJoint) {
          notices.warn(t('exercise.lockedRefused', { joint: lockedJoint }));
          return;
        }
        const clamped = state.set(q, 'preset');
        if (clamped.length > 0) notices.warn(t('presets.outside', { name: p.name, model: label(), list: clamps(clamped) }));
        flush();
      });
      return b;
    }));
  }

  // The paper's two tables first, then the toolbox's arms, each group under its heading.
  for (const group of ['paper', 'toolbox']) {
    const og = document.createElement('optgroup');
    og.label = t(`presets.group.${group}`);
    for (const m of models().filter((x) => x.group === group)) {
      const o = document.createElement('option');
      o.value = m.id;
      o.textContent = m.label;
      og.append(o);
    }
    modelSelect.append(og);
  }
  // The edited table (the chain panel's editor), listed first once there is one.
  const editedOption = document.createElement('option');
  editedOption.value = 'edited';
  editedOption.hidden = true;
  modelSelect.prepend(editedOption);
  modelSelect.value = current;
  modelSelect.addEventListener('change', () => switchModel());

  /** Replaces the model with the one `modelSelect` names, saying what it clamped. */
  function switchModel() {
    const id = modelSelect.value;
    const next = makeRobot(id);
    const old = state.robot;
    // The paper's other table keeps the pose (so the two can be compared); another arm starts at its own.
    const keepQ = modelInfo(current)?.group === 'paper' && modelInfo(id)?.group === 'paper';
    current = id;
    wordsFor(id);
    const clamped = state.setRobot(next, 'model', { keepQ });
    old.free();
    if (clamped.length > 0) {
      notices.warn(t('presets.switchedClamped', { model: label(), list: clamps(clamped) }));
    } else {
      notices.info(t('presets.switched', { model: label() }));
    }
    flush();
  }

  // The angle columns say their unit in the header (° or rad), not in each cell.
  const dhUnits = dhBody.closest('table').querySelectorAll('.dh-angle-unit');

  function renderDh() {
    const u = unit();
    const rows = state.robot.dhTable();
    const d = u.id === 'deg' ? 0 : 4;
    for (const el of dhUnits) setText(el, u.symbol);
    dhBody.replaceChildren();
    rows.forEach((row, i) => {
      const tr = document.createElement('tr');
      // A prismatic joint's variable is d (its offset and limits in m); θ is then fixed.
      const prismatic = row.kind === 'prismatic';
      const joint = (v) => (prismatic ? `${fmt(v, 4)} m` : fmt(u.fromRad(v), d));
      const cells = [
        String(i + 1),
        fmt(u.fromRad(row.alpha), d),
        fmt(row.a, 4),
        prismatic ? `q${i + 1} (θ ${fmt(u.fromRad(row.theta), d)})` : fmt(row.d, 4),
        joint(row.offset),
        `${joint(row.qlim[0])} … ${joint(row.qlim[1])}`,
      ];
      cells.forEach((text, k) => {
        const td = document.createElement(k === 0 ? 'th' : 'td');
        if (k === 0) td.scope = 'row';
        else td.className = 'num';
        td.textContent = text;
        tr.append(td);
      });
      dhBody.append(tr);
    });
  }

  let shownPoses = '';
  state.subscribe((_, { robotChanged }) => {
    if (!robotChanged) return;
    renderDh();
    // The buttons only for other poses (an edited table keeps its model's).
    const poses = `${current} ${state.robot.namedPoses().map((p) => p.name).join()}`;
    if (poses !== shownPoses) renderPoses();
    shownPoses = poses;
  });
  prefs.subscribe((key) => (key === 'angle' || key === 'length') && renderDh());
  renderDh();
  renderPoses();

  /**
   * Makes `robot`, built from the edited DH table, the page's arm (id "edited"): the pose is
   * kept (clamped) when the joints are the same, and no notice is given (it happens per key).
   */
  function setEdited(robot, json = robot.toJson()) {
    const info = setEditedModel({ name: robot.name, kinds: jointKinds(robot), json });
    if (editedOption.textContent !== info.label) editedOption.textContent = info.label;
    editedOption.hidden = false;
    current = 'edited';
    wordsFor(current);
    modelSelect.value = 'edited';
    const old = state.robot;
    // Drawn as the state changes, before the panels write their text (view.js's drawWith):
    // what they change in the view after (the trail) follows in the next animation frame.
    drawWith(() => state.setRobot(robot, 'model', { keepQ: true }));
    old.free();
  }

  return {
    setEdited,
    /** The model's page id (models.js: "used", "printed", "ur5", …). */
    get model() {
      return current;
    },
    /** Switches to the model with page id `id` (as the select does); false for an unknown id. */
    setModel(id) {
      if (!modelInfo(id)) return false;
      if (modelSelect.value !== id) {
        modelSelect.value = id;
        switchModel();
      }
      return true;
    },
    /** Listens to the user's model choice. */
    onChange(fn) {
      modelSelect.addEventListener('change', fn);
    },
  };
}
