// Reading programs from text the page did not write itself — the browser's
// localStorage (the current points and program, saved automatically and
// restored on reload) and imported files — and the saving. Only a pendant
// visited directly saves: a framed one (a course page's embed) keeps its
// program in the frame, so no page that frames the pendant can replace
// what the student saved; and where the browser refuses storage (a
// third-party frame, blocked site data) the page works without saving and
// says so. The wasm
// module decides what a well-formed program is (robot.checkProgram reports
// InvalidProgram with its path and problem code); nothing is taken into
// the store before it has passed, so a wrong file or a corrupted entry
// changes nothing.

import { describeError, t } from './i18n/index.js';
import { webStorage } from './webStorage.js';

/** The localStorage entry holding the current points and program (program JSON). */
export const STORAGE_KEY = 'puma560-pendant.program';
/** The largest program file read, in bytes (a program of 1000 points and 10 000 moves is about 1 MB). */
export const MAX_FILE_BYTES = 4 * 1024 * 1024;
const SAVE_DELAY_MS = 300;

/**
 * Reads program JSON `text` with the wasm module: `{program}`, the parsed
 * value, or `{problem}`, the first InvalidProgram problem (a plain object
 * describeError words). `allowNoMoves` accepts a program without moves
 * (taught points only: what the page saves before there is a program).
 */
export function readProgram(robot, text, { allowNoMoves = false } = {}) {
  // Only the program's form (its motion is checked when it is run or checked).
  const { problems } = robot.validateProgram(text);
  const invalid = problems.filter((p) => p.kind === 'InvalidProgram' && !(allowNoMoves && p.problem === 'NoMoves'));
  if (invalid.length > 0) return { problem: invalid[0] };
  return { program: JSON.parse(text) };
}

/**
 * Saves the store in localStorage a moment after each change (and at once
 * when the page is hidden), and restores it on start. `framed` (the page is
 * in a frame): nothing is read or written, and the first change the
 * student makes brings a notice that the program stays in the frame.
 * Storage the browser refuses: the same, with a notice saying why.
 *
 * @param {object} deps {store, robot: () => Robot, notices, framed}
 */
export function createProgramStorage({ store, robot, notices, framed }) {
  const { storage, error: refused } = framed ? { storage: null, error: null } : webStorage('localStorage');
  let timer = null;
  let broken = false; // storage refused once: say so once
  let told = false; // the framed notice, once

  function unavailable(e) {
    if (!broken) notices.warn(t('program.storageUnavailable', { detail: describeError(e) }));
    broken = true;
  }

  function save() {
    clearTimeout(timer);
    timer = null;
    if (!storage) return;
    try {
      if (store.empty) storage.removeItem(STORAGE_KEY);
      else storage.setItem(STORAGE_KEY, JSON.stringify(store.toProgram()));
      broken = false;
    } catch (e) {
      if (!broken) notices.warn(t('program.saveFailed', { detail: describeError(e) }));
      broken = true;
    }
  }

  function changed({ reason } = {}) {
    if (framed) {
      // The host's load and the link's program are the host's: only the student's own edits are news.
      if (!told && !['host', 'link', 'restore'].includes(reason)) {
        told = true;
        notices.info(t('program.framedNotSaved'));
      }
      return;
    }
    if (!storage) {
      unavailable(refused);
      return;
    }
    clearTimeout(timer);
    timer = setTimeout(save, SAVE_DELAY_MS);
  }

  /** Restores the saved points and program; a malformed entry is ignored with a notice. Returns whether it restored. */
  function restore() {
    if (framed) return false;
    let text;
    try {
      if (!storage) throw refused;
      text = storage.getItem(STORAGE_KEY);
    } catch (e) {
      unavailable(e);
      return false;
    }
    if (text === null) return false;
    let read;
    try {
      read = readProgram(robot(), text, { allowNoMoves: true });
    } catch (e) {
      read = { problem: e };
    }
    if (read.problem) {
      notices.warn(t('program.restoreIgnored', { detail: describeError(read.problem) }));
      return false;
    }
    store.replace(read.program, 'restore');
    return true;
  }

  store.subscribe(changed);
  const flush = () => timer !== null && save();
  addEventListener('pagehide', flush);
  document.addEventListener('visibilitychange', () => document.visibilityState === 'hidden' && flush());

  return { restore, save, flush };
}
