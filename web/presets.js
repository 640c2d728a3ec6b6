// Named poses (from robot.namedPoses), the model choice ("Table 1 (limits
// we use)" / "Table 1 as printed") and the DH table with the errata note.

import { Robot } from './pkg/puma560.js';
import { ANGLE, fmt, fmtAngle, setText } from './format.js';
import { t } from './i18n/index.js';

/** Button labels for the named poses, in display order. */
export const PRESETS = [
  { name: 'qA', label: 'A', hint: 'paper' },
  { name: 'qB', label: 'B', hint: 'paper' },
  { name: 'qz', label: 'Zero' },
  { name: 'qr', label: 'Ready' },
  { name: 'qs', label: 'Stretched' },
  { name: 'qn', label: 'Nominal' },
];

export const MODELS = {
  used: { label: 'Table 1 (limits we use)', make: () => Robot.puma560() },
  printed: { label: 'Table 1 as printed', make: () => Robot.puma560AsPrinted() },
};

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
    const desc = descriptions.get(p.name) ?? p.label;
    b.title = `${p.name}: ${desc}`;
    b.setAttribute('aria-label', `Pose ${p.name}: ${desc}`);
    b.addEventListener('click', () => {
      const clamped = state.set(state.robot.named(p.name), 'preset');
      if (clamped.length > 0) {
        notices.warn(`${p.name} is outside the limits of “${MODELS[modelSelect.value].label}”: ${describeClamps(clamped, unit())}.`);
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
  modelSelect.addEventListener('change', () => {
    const next = MODELS[modelSelect.value].make();
    const old = state.robot;
    const clamped = state.setRobot(next);
    old.free();
    if (clamped.length > 0) {
      notices.warn(`Switched to “${MODELS[modelSelect.value].label}”: the pose was outside its limits, ${describeClamps(clamped, unit())}.`);
    } else {
      notices.info(`Switched to “${MODELS[modelSelect.value].label}”.`);
    }
    flush();
  });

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
}
