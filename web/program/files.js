// The program as files: "Export" downloads it as program JSON, "Import"
// reads one (a wrong file — not JSON, another format, an invalid program —
// is refused with the module's reason and changes nothing), "Export as
// Python" / "Export as MATLAB" write a Robotics Toolbox script of it with
// programToScript (when the module has it), and "Clear" (pressed twice)
// starts over.

import { el, button } from '../core/dom.js';
import { download } from '../core/files.js';
import { MAX_FILE_BYTES, readProgram } from './storage.js';
import { PLAN_DT } from './run.js';
import { t, describeError } from '../i18n/index.js';

const SCRIPTS = {
  python: { file: 'puma560_program.py', type: 'text/x-python', key: 'program.exportPython' },
  matlab: { file: 'puma560_program.m', type: 'text/plain', key: 'program.exportMatlab' },
};
const CLEAR_ARMED_MS = 4000;

/**
 * @param {HTMLElement} box where the buttons go
 * @param {object} ctx {state, prefs, notices, store}
 * @returns {{update(): void}} update enables the buttons for the store's content
 */
export function createProgramFiles(box, { state, prefs, notices, store }) {
  const exportBtn = button(t('program.export'), { title: t('program.exportTitle'), onClick: exportJson });
  exportBtn.id = 'program-export';
  const fileInput = el('input', { type: 'file', id: 'program-import-file', className: 'file-input', accept: '.json,application/json' });
  const importLabel = el('label', { htmlFor: 'program-import-file', className: 'file-button', textContent: t('program.import'), title: t('program.importTitle') });
  const scripts = Object.entries(SCRIPTS).map(([language, s]) => {
    const b = button(t(s.key), { onClick: () => exportScript(language) });
    b.id = `program-export-${language}`;
    return b;
  });
  const clearBtn = button(t('program.clear'), { className: 'danger-outline', onClick: clear });
  clearBtn.id = 'program-clear';
  box.append(exportBtn, fileInput, importLabel, ...scripts, clearBtn);


  function exportJson() {
    if (store.empty) return;
    const text = `${JSON.stringify(store.toProgram(), null, 2)}\n`;
    download('puma560-program.json', text, 'application/json');
    notices.info(t('program.exported', { file: 'puma560-program.json', points: store.points.length, moves: store.moves.length }));
  }

  async function importFile(file) {
    if (file.size > MAX_FILE_BYTES) {
      notices.error(t('program.importTooBig', { file: file.name, max: MAX_FILE_BYTES / (1024 * 1024) }));
      return;
    }
    let read;
    try {
      read = readProgram(state.robot, await file.text(), { allowNoMoves: true, robotName: store.robot });
    } catch (e) {
      read = { problem: e };
    }
    if (read.problem) {
      notices.error(t('program.importFailed', { file: file.name, detail: describeError(read.problem, prefs) }));
      return;
    }
    store.replace(read.program, 'replace');
    notices.info(t('program.imported', { file: file.name, points: read.program.points.length, moves: read.program.moves.length }));
  }

  async function exportScript(language) {
    const s = SCRIPTS[language];
    try {
      // Loaded on first use: most visits never export a script.
      const { programToScript } = await import('../pkg/script.js');
      const text = programToScript(store.toProgram(), language, { robot: state.robot, dt: PLAN_DT });
      download(s.file, text, s.type);
      notices.info(t('program.exportedScript', { file: s.file }));
    } catch (e) {
      notices.error(t('program.scriptFailed', { detail: describeError(e, prefs) }));
    }
  }

  let armed = 0;
  function disarm() {
    clearTimeout(armed);
    armed = 0;
    clearBtn.textContent = t('program.clear');
    clearBtn.classList.remove('is-armed');
  }
  function clear() {
    if (!armed) {
      armed = setTimeout(disarm, CLEAR_ARMED_MS);
      clearBtn.textContent = t('program.clearConfirm');
      clearBtn.classList.add('is-armed');
      return;
    }
    disarm();
    store.clear();
    notices.info(t('program.cleared'));
  }
  clearBtn.addEventListener('blur', () => armed && disarm());

  fileInput.addEventListener('change', () => {
    const file = fileInput.files?.[0];
    fileInput.value = ''; // the same file again is a new choice
    if (file) importFile(file);
  });

  function update() {
    exportBtn.disabled = store.empty;
    clearBtn.disabled = store.empty && !armed;
    const noMoves = store.moves.length === 0;
    for (const b of scripts) {
      b.disabled = noMoves;
      b.title = noMoves ? t('program.runNeedsMoves') : t('program.scriptTitle');
    }
  }
  update();
  return { update };
}
