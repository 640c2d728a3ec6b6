// Named poses (from robot.namedPoses), the model choice ("Table 1 (limits
// we use)" / "Table 1 as printed") and the DH table with the errata note.

import { Robot } from './pkg/puma560.js';
import { ANGLE, fmt, fmtAngle, setText } from './format.js';
import { t } from './i18n/index.js';

/** Button labels for the named poses, in display order. */
// Labels, hints and descriptions are looked up in the catalogue (presets.label.<name>, …) when shown.
export const PRESETS = [
  { name: 'qA', get label() { return 'A'; }, get hint() { return t('presets.paper'); } },
  { name: 'qB', get label() { return 'B'; }, get hint() { return t('presets.paper'); } },
  { name: 'qz', get label() { return t('presets.label.qz'); } },
  { name: 'qr', get label() { return t('presets.label.qr'); } },
  { name: 'qs', get label() { return t('presets.label.qs'); } },
  { name: 'qn', get label() { return t('presets.label.qn'); } },
];

export const MODELS = {
  used: { get label() { return t('presets.model.used'); }, make: () => Robot.puma560() },
  printed: { get label() { return t('presets.model.printed'); }, make: () => Robot.puma560AsPrinted() },
};

/** A named pose's description in the page's language (the module's English one for an unknown pose). */
export function poseDescription(name, fallback) {
  return t('presets.desc')[name] ?? fallback ?? name;
}

/** Explains each clamped joint: "J3 clamped to −45.0° (its lower limit)". */
export function describeClamps(clamped, unit) {
  return clamped
    .map((c) => t('joints.clamped', { joint: c.joint, limit: fmtAngle(c.limit, unit, unit.id === 'deg' ? 1 : 3), bound: c.bound }))
    .join(', ');
}

/**
 * @param {object} els {buttons, modelSelect, dhBody}
 * @param {object} deps {state, prefs, notices, flush}
 */
export function createPresets({ buttons, modelSelect, dhBody }, { state, prefs, notices, flush }) {
  const unit = () => ANGLE[prefs.get('angle')];
  const descriptions = new Map(state.robot.namedPoses().map((p) => [p.name, p.description]));

  for (const p of PRESETS) {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'preset';
    b.dataset.pose = p.name;
    b.textContent = p.label;
    if (p.hint) {
      const s = document.createElement('small');
      s.textContent = p.hint;
      b.append(' ', s);
    }
    const desc = poseDescription(p.name, descriptions.get(p.name) ?? p.label);
    b.title = `${p.name}: ${desc}`;
    b.setAttribute('aria-label', t('presets.poseLabel', { name: p.name, desc }));
    b.addEventListener('click', () => {
      const lockedJoint = state.lockedChange(state.robot.named(p.name));
      if (lockedJoint) {
        notices.warn(t('exercise.lockedRefused', { joint: lockedJoint }));
        return;
      }
      const clamped = state.set(state.robot.named(p.name), 'preset');
      if (clamped.length > 0) {
        notices.warn(t('presets.outside', { name: p.name, model: MODELS[modelSelect.value].label, list: describeClamps(clamped, unit()) }));
      }
      flush();
    });
    buttons.append(b);
  }

  for (const [id, m] of Object.entries(MODELS)) {
    const o = document.createElement('option');
    o.value = id;
    o.textContent = m.label;
    modelSelect.append(o);
  }
  modelSelect.value = 'used';
  modelSelect.addEventListener('change', () => switchModel());

  /** Replaces the model with the one `modelSelect` names, saying what it clamped. */
  function switchModel() {
    const next = MODELS[modelSelect.value].make();
    const old = state.robot;
    const clamped = state.setRobot(next);
    old.free();
    if (clamped.length > 0) {
      notices.warn(t('presets.switchedClamped', { model: MODELS[modelSelect.value].label, list: describeClamps(clamped, unit()) }));
    } else {
      notices.info(t('presets.switched', { model: MODELS[modelSelect.value].label }));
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
      const cells = [
        String(i + 1),
        fmt(u.fromRad(row.alpha), d),
        fmt(row.a, 4),
        fmt(row.d, 4),
        fmt(u.fromRad(row.offset), d),
        `${fmt(u.fromRad(row.qlim[0]), d)} … ${fmt(u.fromRad(row.qlim[1]), d)}`,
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

  state.subscribe((_, { robotChanged }) => robotChanged && renderDh());
  prefs.subscribe((key) => key === 'angle' && renderDh());
  renderDh();

  return {
    /** The model's id in MODELS ("used", "printed"). */
    get model() {
      return modelSelect.value;
    },
    /** Switches to model `id` of MODELS (as the select does); false for an unknown id. */
    setModel(id) {
      if (!Object.hasOwn(MODELS, id)) return false;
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
