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

import { describeError, t } from '../i18n/index.js';
import { webStorage } from '../core/webStorage.js';
import { programRobotLabel } from '../core/models.js';

/** The localStorage entry holding the current points and program (program JSON). */
export const STORAGE_KEY = 'puma560-pendant.program';

/** The storage key of the program taught on arm `robot` (a program's `robot`): one per arm. */
export function storageKey(robot) {
  return robot === 'puma560' ? STORAGE_KEY : `${STORAGE_KEY}.${robot}`;
}
/** The largest program file read, in bytes (a program of 1000 points and 10 000 moves is about 1 MB). */
export const MAX_FILE_BYTES = 4 * 1024 * 1024;
const SAVE_DELAY_MS = 300;

/**
 * Reads program JSON `text` with the wasm module: `{program}`, the parsed
 * value, or `{problem}`, the first InvalidProgram problem (a plain object
 * describeError words). `allowNoMoves` accepts a program without moves
 * (taught points only: what the page saves before there is a program).
 */
export function readProgram(robot, text, { allowNoMoves = false, robotName = null } = {}) {
  // A program of another arm first: its points are that arm's joints, not this one's.
  let program = null;
  try {
    program = JSON.parse(text);
  } catch {
    program = null; // validateProgram words it
  }
  if (robotName && program && typeof program === 'object' && typeof program.robot === 'string' && program.robot !== robotName) {
    return { problem: { kind: 'OtherRobot', message: t('program.otherRobot', { program: programRobotLabel(program.robot), robot: programRobotLabel(robotName) }) } };
  }
  // Only the program's form (its motion is checked when it is run or checked).
  const { problems } = robot.validateProgram(text);
  const invalid = problems.filter((p) => p.kind === 'InvalidProgram' && !(allowNoMoves && p.problem === 'NoMoves'));
  if (invalid.length > 0) return { problem: invalid[0] };
  return { program };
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
  let savedFor = store.robot; // the arm whose entry the store's content belongs to

  function unavailable(e) {
    if (!broken) notices.warn(t('program.storageUnavailable', { detail: describeError(e) }));
    broken = true;
  }

  function save() {
    clearTimeout(timer);
    timer = null;
    if (!storage) return;
    try {
      const key = storageKey(savedFor);
      if (store.empty) storage.removeItem(key);
      else storage.setItem(key, JSON.stringify(store.toProgram(savedFor)));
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
      text = storage.getItem(storageKey(store.robot));
    } catch (e) {
      unavailable(e);
      return false;
    }
    if (text === null) return false;
    let read;
    try {
      read = readProgram(robot(), text, { allowNoMoves: true, robotName: store.robot });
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

  /**
   * After the page's arm changed: the points and program of the arm before are kept under its
   * own entry, and the new arm's own (if it has one saved) come back; another table of the
   * same arm (the paper's two) keeps them. Framed: the store only empties for another arm.
   */
  function switchArm() {
    if (store.robot === savedFor) return;
    if (!framed) save();
    savedFor = store.robot;
    store.replace({ points: [], moves: [], start: '' }, 'restore');
    if (!framed) restore();
  }

  store.subscribe(changed);
  const flush = () => timer !== null && save();
  addEventListener('pagehide', flush);
  document.addEventListener('visibilitychange', () => document.visibilityState === 'hidden' && flush());

  return { restore, save, flush, switchArm };
}
