// The taught points and the program built from them, shared by the points
// and program panels: points (name, q in rad), moves (MoveJ/MoveL to a
// point, Wait; duration in s), the start point, and subscribers told after
// every change. It keeps the program well formed as it is edited: names
// are 1 to 64 characters and unique, a renamed point is renamed in the
// moves and the start, a point a move goes to is not deleted. As a value it
// is the program format ("puma-pendant-program", version 1, SI units) that
// the wasm module plans and checks.

import { t } from '../i18n/index.js';

export const PROGRAM_FORMAT = 'puma-pendant-program';
export const PROGRAM_VERSION = 1;
/** The longest point name, in characters (the core's MAX_NAME). */
export const MAX_NAME = 64;
/** The most points and moves a program may have (the core's MAX_POINTS, MAX_MOVES). */
export const MAX_POINTS = 100;
export const MAX_MOVES = 1000;
/** Default durations of a new move, s. */
export const DEFAULT_DURATION = { MoveJ: 2, MoveL: 2, Wait: 1 };
export const MOVE_TYPES = ['MoveJ', 'MoveL', 'Wait'];

/** An Error with a message for the page (the panels show `message`). */
function refuse(message) {
  return Object.assign(new Error(message), { kind: 'Refused' });
}

/** Characters of `name` as the core counts them (Unicode scalar values). */
const length = (name) => [...name].length;

/**
 * @param {{robot?: () => string}} [options] `robot`: the name a program of this store is taught
 *   on (its `robot` field: models.js's programRobot of the page's arm; "puma560" by default)
 */
export function createProgramStore({ robot: robotName = () => 'puma560' } = {}) {
  let points = []; // {name, q: number[dof]}
  let moves = []; // {id, type, to?, duration}
  let start = null; // a point name, or null when there are no points
  let nextId = 1;
  const listeners = new Set();

  function changed(reason) {
    for (const fn of listeners) fn({ reason });
  }

  const index = (name) => points.findIndex((p) => p.name === name);
  const move = (m) => ({ id: nextId++, ...m });

  /** The name the point `name` may be given, trimmed, or throws an Error saying why not. */
  function checkName(name, except = null) {
    const s = String(name ?? '').trim();
    if (s === '') throw refuse(t('points.nameEmpty'));
    if (length(s) > MAX_NAME) throw refuse(t('points.nameTooLong', { max: MAX_NAME }));
    if (s !== except && index(s) >= 0) throw refuse(t('points.nameTaken', { name: s }));
    return s;
  }

  /** "base", or "base 2", "base 3" … when taken. */
  function freeName(base) {
    if (index(base) < 0) return base;
    for (let k = 2; ; k++) if (index(`${base} ${k}`) < 0) return `${base} ${k}`;
  }

  /** P(n+1) for the largest Pn there is (P1 first): a deleted name is not reused. */
  function nextName() {
    let n = 0;
    for (const p of points) {
      const m = /^P(\d{1,6})$/.exec(p.name);
      if (m) n = Math.max(n, Number(m[1]));
    }
    return freeName(`P${n + 1}`);
  }

  /** The moves (1-based numbers) that go to `name`. */
  const usedBy = (name) => moves.flatMap((m, i) => (m.to === name ? [i + 1] : []));

  return {
    /** Copies of the points, in order. */
    get points() {
      return points.map((p) => ({ name: p.name, q: p.q.slice() }));
    },
    /** Copies of the moves, in order (each with a stable `id`). */
    get moves() {
      return moves.map((m) => ({ ...m }));
    },
    get start() {
      return start;
    },
    /** The point called `name` (a copy), or null. */
    point(name) {
      const i = index(name);
      return i < 0 ? null : { name: points[i].name, q: points[i].q.slice() };
    },
    /** Whether nothing has been taught or programmed. */
    get empty() {
      return points.length === 0 && moves.length === 0;
    },

    /** Adds a point at q (rad) named `name` (default the next Pn); returns its name. */
    addPoint(q, name = null) {
      if (points.length >= MAX_POINTS) throw refuse(t('points.tooMany', { max: MAX_POINTS }));
      const n = name === null ? nextName() : freeName(checkName(name));
      points.push({ name: n, q: Array.from(q, Number) });
      start ??= n;
      changed('points');
      return n;
    },
    /** Renames a point (in the moves and the start too); returns the new name, or throws an Error saying why not. */
    renamePoint(from, to) {
      const i = index(from);
      if (i < 0) return from;
      const name = checkName(to, from);
      if (name === from) return from;
      points[i].name = name;
      for (const m of moves) if (m.to === from) m.to = name;
      if (start === from) start = name;
      changed('points');
      return name;
    },
    /**
     * Deletes a point; refuses (throws) when a move goes to it. Deleting the
     * start point moves the start to the first point left. Returns the new
     * start when it moved, else null.
     */
    deletePoint(name) {
      const i = index(name);
      if (i < 0) return null;
      const used = usedBy(name);
      if (used.length > 0) throw refuse(t('points.inUse', { name, moves: used }));
      points.splice(i, 1);
      let moved = null;
      if (start === name) {
        start = points[0]?.name ?? null;
        moved = start;
      }
      changed('points');
      return moved;
    },
    /** Moves a point `by` places (−1 up, +1 down) in the list. */
    shiftPoint(name, by) {
      const i = index(name);
      const j = i + by;
      if (i < 0 || j < 0 || j >= points.length) return;
      [points[i], points[j]] = [points[j], points[i]];
      changed('points');
    },
    setStart(name) {
      if (index(name) < 0 || name === start) return;
      start = name;
      changed('moves');
    },

    /**
     * Appends a move of `type`; a MoveJ/MoveL goes to `to` (default: the
     * point after the last move's target, or after the start). Returns its index.
     */
    addMove(type, to = null) {
      if (!MOVE_TYPES.includes(type)) throw new Error(`no move type ${type}`);
      if (moves.length >= MAX_MOVES) throw refuse(t('program.tooMany', { max: MAX_MOVES }));
      const m = { type, duration: DEFAULT_DURATION[type] };
      if (type !== 'Wait') {
        if (points.length === 0) throw refuse(t('program.needPoint'));
        if (to === null) {
          const last = [...moves].reverse().find((x) => x.to !== undefined)?.to ?? start;
          to = points[(index(last) + 1) % points.length].name;
        }
        if (index(to) < 0) throw new Error(`no point ${to}`);
        m.to = to;
      }
      moves.push(move(m));
      changed('moves');
      return moves.length - 1;
    },
    /** Changes move i: `{type, to, duration}` (any of them). A Wait has no target; a move given one gets the start's. */
    updateMove(i, { type, to, duration }) {
      const m = moves[i];
      if (!m) return;
      if (type !== undefined && type !== m.type) {
        if (!MOVE_TYPES.includes(type)) throw new Error(`no move type ${type}`);
        if (type === 'Wait') delete m.to;
        else if (m.to === undefined) {
          if (points.length === 0) throw refuse(t('program.needPoint'));
          m.to = start;
        }
        m.type = type;
      }
      if (to !== undefined && m.type !== 'Wait') {
        if (index(to) < 0) throw new Error(`no point ${to}`);
        m.to = to;
      }
      if (duration !== undefined) m.duration = duration;
      changed('moves');
    },
    deleteMove(i) {
      if (!moves[i]) return;
      moves.splice(i, 1);
      changed('moves');
    },
    shiftMove(i, by) {
      const j = i + by;
      if (!moves[i] || j < 0 || j >= moves.length) return;
      [moves[i], moves[j]] = [moves[j], moves[i]];
      changed('moves');
    },

    /** Everything at once, from a program value the wasm module has read (import, restore). */
    replace(program, reason = 'replace') {
      points = program.points.map((p) => ({ name: p.name, q: Array.from(p.q, Number) }));
      moves = program.moves.map((m) => move(m.type === 'Wait'
        ? { type: 'Wait', duration: m.duration }
        : { type: m.type, to: m.to, duration: m.duration }));
      start = points.length > 0 ? (index(program.start) >= 0 ? program.start : points[0].name) : null;
      changed(reason);
    },
    clear() {
      points = [];
      moves = [];
      start = null;
      changed('clear');
    },

    /** The program as a plain value of the program format (what is checked, planned, saved and exported). */
    /** The `robot` this store's programs name (the page's arm). */
    get robot() {
      return robotName();
    },
    toProgram(robot = robotName()) {
      return {
        format: PROGRAM_FORMAT,
        version: PROGRAM_VERSION,
        robot,
        points: points.map((p) => ({ name: p.name, q: p.q.slice() })),
        start: start ?? '',
        moves: moves.map((m) => (m.type === 'Wait'
          ? { type: 'Wait', duration: m.duration }
          : { type: m.type, to: m.to, duration: m.duration })),
      };
    },

    /** `fn({reason})` after every change ('points', 'moves', 'replace', 'restore', 'clear'); returns an unsubscribe function. */
    subscribe(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
  };
}
