// A 4×4 homogeneous transform shown as a real table, so that assistive technology can say
// "row 2, column o": column headers n, o, a, p and row headers, visually hidden (and left out
// of a text selection, so a copy selects only the numbers). The translation column is shown in
// the page's length unit; the 16 cells are in row-major order. Used by the tool-pose readout
// (T = ⁰T₆) and the chain panel (each A_i and ⁰T_i, marked data-matrix="A3", "T03").

import { el } from './dom.js';
import { fmt, setText } from './format.js';
import { t } from '../i18n/index.js';

/**
 * @param {HTMLTableElement} [table] the table to fill (a new one when absent)
 * @param {{label: string, name?: string}} options `label` the accessible name, `name` the
 *   `data-matrix` value
 * @returns {{table: HTMLTableElement, cells: HTMLTableCellElement[], show(T: ArrayLike<number>, lu: object, digits?: number): void}}
 */
export function createMatrix(table = el('table'), { label, name } = {}) {
  table.classList.add('matrix');
  table.setAttribute('aria-label', label);
  if (name) table.dataset.matrix = name;
  const hidden = (tag, text, scope) => el(tag, { className: 'visually-hidden', textContent: text, scope });
  const head = el('thead', {}, el('tr', {}, hidden('td', ''), ...t('readout.matrixCols').map((c) => hidden('th', c, 'col'))));
  const cells = [];
  const body = el('tbody', {}, ...t('readout.matrixRows').map((rowName, r) => el('tr', {},
    hidden('th', rowName, 'row'),
    ...[0, 1, 2, 3].map((c) => {
      const td = el('td', { className: `m-cell num${c === 3 ? ' m-trans' : ''}${r === 3 ? ' m-last' : ''}` });
      cells.push(td);
      return td;
    }))));
  table.replaceChildren(head, body);
  return {
    table,
    cells,
    /** Shows `T` (16 numbers, row-major, m), its translation in the length unit `lu`. */
    show(T, lu, digits = 4) {
      for (let k = 0; k < 16; k++) {
        const translation = k % 4 === 3 && k < 12;
        setText(cells[k], fmt(translation ? lu.fromM(T[k]) : T[k], translation ? lu.digits : digits));
      }
    },
  };
}
