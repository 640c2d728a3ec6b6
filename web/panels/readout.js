// The pose readout: tool position, orientation (RPY zyx/xyz, ZYZ Euler or
// the n, o, a vectors), the full 4×4 T with a Copy button, manipulability
// and singularity warnings. Every number comes from the wasm module
// (fkine, tr2rpy, tr2eul, manipulability, singularities); this file only
// formats them.

import { tr2rpy, tr2eul } from '../pkg/puma560.js';
import { ANGLE, LENGTH, fmt, fmtAngle, fmtSig, matrixText, setText } from '../core/format.js';
import { createMatrix } from '../core/matrix.js';
import { t } from '../i18n/index.js';

/** Manipulability below this is rounding noise: shown as 0 and flagged singular. */
export const SINGULAR_MANIP = 1e-12;

// The labels and notes of each orientation form (in the catalogue: readout.orient.<form>).
const ORIENTATIONS = {
  'rpy-zyx': { labels: () => t('readout.rpyLabels') },
  'rpy-xyz': { labels: () => t('readout.rpyLabels') },
  eul: { labels: () => ['φ', 'θ', 'ψ'] },
  noa: { labels: () => ['n', 'o', 'a'] },
};

/**
 * @param {HTMLElement} root the readout panel (holds the elements by id)
 * @param {object} deps {state, prefs, notices}
 */
export function createReadout(root, { state, prefs, notices }) {
  const $ = (id) => root.querySelector(`#${id}`);
  const pos = ['x', 'y', 'z'].map((c) => $(`pose-${c}`));
  const posUnit = root.querySelectorAll('.pos-unit');
  const orientSelect = $('orientation');
  const orientEuler = $('orient-angles');
  const orientLabels = [0, 1, 2].map((i) => $(`orient-label-${i}`));
  const orientValues = [0, 1, 2].map((i) => $(`orient-value-${i}`));
  const orientVectors = $('orient-vectors');
  const noaCells = [];
  const noaBody = $('noa-body');
  for (let r = 0; r < 3; r++) {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = 'xyz'[r];
    tr.append(th);
    const cells = [];
    for (let c = 0; c < 3; c++) {
      const td = document.createElement('td');
      td.className = 'num';
      tr.append(td);
      cells.push(td);
    }
    noaBody.append(tr);
    noaCells.push(cells);
  }
  const orientNote = $('orient-note');
  // T (always in metres: the numbers of the paper's equations; a copy pastes them as they are).
  const matrix = createMatrix($('pose-matrix'), { label: t('readout.matrixLabel') });
  const manip = $('manipulability');
  const manipFlag = $('manip-singular');
  setText(manipFlag, t('readout.singular'));
  manipFlag.title = t('readout.singularTitle');
  const sing = {
    wrist: $('sing-wrist'),
    elbow: $('sing-elbow'),
    shoulder: $('sing-shoulder'),
  };
  const copyBtn = $('copy-matrix');

  let lastT = null;

  function update() {
    const robot = state.robot;
    const q = state.q;
    const T = robot.fkine(q);
    lastT = T;
    const au = ANGLE[prefs.get('angle')];
    const lu = LENGTH[prefs.get('length')];

    pos.forEach((el, i) => setText(el, fmt(lu.fromM(T[4 * i + 3]), lu.digits)));

    const form = prefs.get('orientation');
    const isVectors = form === 'noa';
    orientEuler.hidden = isVectors;
    orientVectors.hidden = !isVectors;
    if (isVectors) {
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) setText(noaCells[r][c], fmt(T[4 * r + c], 4));
    } else {
      const ang = form === 'eul' ? tr2eul(T) : tr2rpy(T, form === 'rpy-xyz' ? 'xyz' : 'zyx');
      ORIENTATIONS[form].labels().forEach((l, i) => setText(orientLabels[i], l));
      orientValues.forEach((el, i) => setText(el, fmtAngle(ang[i], au)));
    }
    setText(orientNote, t(`readout.orient.${form}`));

    matrix.show(T, LENGTH.m);

    // |det J| of a singular pose comes out as rounding noise (3.8e-20 at
    // q5 = 0): below SINGULAR_MANIP it is shown as 0, flagged singular.
    const m = robot.manipulability(q);
    const singular = Math.abs(m) < SINGULAR_MANIP;
    setText(manip, singular ? '0' : fmtSig(m, 3));
    manipFlag.hidden = !singular;
    showSingularities(robot.singularities(q), au, lu);
  }

  /**
   * The three chips from robot.singularities(q): wrist = |θ5| from the
   * nearest of θ5 = 0, ±180° (rad); elbow = angle from the nearest of the
   * stretched and the folded arm (rad); shoulder = horizontal distance of
   * the wrist centre from the shoulder plane, the vertical plane through
   * the J1 axis along the shoulder offset (m).
   */
  function showSingularities(s, au, lu) {
    // An arm whose geometry names no singularities (any but the PUMA family's): no chips;
    // its measure is the manipulability above.
    const chips = sing.wrist.parentElement;
    chips.hidden = s === null;
    if (s === null) return;
    const angle = (x) => fmtAngle(Math.abs(x), au, au.id === 'deg' ? 1 : 3);
    chip(sing.wrist, 'wrist', s.nearWrist, t('readout.wristDetail', { angle: angle(s.wrist), near: s.nearWrist }));
    chip(sing.elbow, 'elbow', s.nearElbow, t('readout.elbowDetail', { angle: angle(s.elbow) }));
    chip(sing.shoulder, 'shoulder', s.nearShoulder,
      t('readout.shoulderDetail', { distance: `${fmt(lu.fromM(s.shoulder), lu.id === 'm' ? 3 : 0)} ${lu.symbol}` }));
  }

  function chip(el, which, near, detail) {
    el.classList.toggle('near', near);
    const word = t(near ? 'readout.near' : 'readout.clear');
    const name = t(`readout.sing.${which}`);
    setText(el.querySelector('b'), name);
    const label = t('readout.chipLabel', { name, word, detail });
    if (el.getAttribute('aria-label') !== label) el.setAttribute('aria-label', label);
    const title = t(near ? 'readout.chipNear' : 'readout.chipClear', { which, why: t(`readout.why.${which}`) });
    if (el.title !== title) el.title = title;
    setText(el.querySelector('.chip-state'), word);
    setText(el.querySelector('.chip-detail'), detail);
  }

  function unitsChanged() {
    const lu = LENGTH[prefs.get('length')];
    posUnit.forEach((el) => setText(el, lu.symbol));
    if (orientSelect.value !== prefs.get('orientation')) orientSelect.value = prefs.get('orientation');
    update();
  }

  orientSelect.addEventListener('change', () => prefs.set('orientation', orientSelect.value));

  copyBtn.addEventListener('click', async () => {
    if (!lastT) return;
    const text = matrixText(lastT);
    try {
      if (!navigator.clipboard?.writeText) throw new Error('no clipboard access');
      await navigator.clipboard.writeText(text);
      notices.info(t('readout.copied'));
    } catch {
      const sel = window.getSelection();
      const range = document.createRange();
      range.selectNodeContents(matrix.table);
      sel.removeAllRanges();
      sel.addRange(range);
      notices.warn(t('readout.copyRefused'));
    }
  });

  // The tool frame is frame n, the arm's last (6 for the PUMA560, 7 for the Panda).
  function showFrame() {
    setText($('readout-subtitle'), t('readout.subtitle', { n: state.robot.dof }));
    setText($('readout-n'), String(state.robot.dof));
  }
  showFrame();
  state.subscribe((_, { robotChanged } = {}) => robotChanged && showFrame());
  state.subscribe(update);
  prefs.subscribe(unitsChanged);
  unitsChanged();
}
