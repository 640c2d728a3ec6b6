// The pendant's side of the host-page protocol (README "Course pages"): an
// embedded pendant answers messages from the page that embeds it and tells
// it about every pose. Messages are plain objects `{pendant: 1, type, id?}`.
//
// Host → pendant: set {q, unit}, get {}, goal {T | q, tol}, clearGoal {},
// config {lang, unit, panels, lock}, load {program}, run {}, stop {}.
// Pendant → host: ready {version, dof} once, pose {q, T, config,
// withinLimits} after changes (at most one a frame), reply {id, ok, error?}
// to each request with an id, goal {reached, pos, ang} when it changes,
// error {kind, message} for a bad request without an id.
//
// Security: only messages whose source is `window.parent` are read; with
// `?origin=` only from that origin, and everything is posted to it alone.
// Without it, messages are posted to "*" and so carry nothing but ready,
// poses and replies. A bad request changes nothing and is answered with an
// error. Numbers are SI: q in rad (unless `unit: "deg"`), T in m, row-major.

import { describeError, language } from '../i18n/index.js';
import { DEG_PER_RAD } from '../core/format.js';
import { readProgram } from '../program/storage.js';
import { models, jointKinds } from '../core/models.js';
import { Robot } from '../pkg/puma560.js';

/** The protocol's version: the `pendant` field of every message. */
export const PROTOCOL = 1;
/** A message larger than this (JSON characters) is refused: a program of 1000 points is about 100 kB. */
export const MAX_MESSAGE_CHARS = 4 * 1024 * 1024;
/** A message nested deeper than this (objects and arrays) is refused: a program is 4 deep. */
export const MAX_MESSAGE_DEPTH = 32;

/**
 * Starts answering the parent page, if there is one (a page that is not in
 * a frame has no host and nothing happens). Returns a `stop` function.
 *
 * @param {object} ctx {state, prefs, goal, layout: {apply(panels), parse(raw)}, store, presets,
 *   program: {check(), runner}, version, origin (from ?origin=, or null),
 *   relaunch(changes) (reloads the page with changed URL state, for `lang`)}
 */
export function startHost(ctx) {
  const parent = window.parent;
  if (!parent || parent === window) return () => {};
  const { state, goal, origin } = ctx;
  const loadModel = (model) => loadModelInto(ctx, model);
  const target = origin ?? '*';

  function post(msg) {
    // Without a known origin, only what any page may see: ready, poses and replies.
    if (!origin && !['ready', 'pose', 'reply'].includes(msg.type)) return;
    try {
      parent.postMessage({ pendant: PROTOCOL, ...msg }, target);
    } catch {
      /* the host has gone, or a value could not be cloned: nothing to tell it */
    }
  }

  // --- poses, at most one a frame ------------------------------------------
  let posePending = false;
  function pose() {
    const q = state.q;
    const robot = state.robot;
    return {
      q: Array.from(q),
      T: Array.from(robot.fkine(q)),
      config: robot.configuration(q),
      withinLimits: robot.withinLimits(q),
    };
  }
  function schedulePose() {
    if (posePending) return;
    posePending = true;
    const send = () => {
      if (!posePending) return;
      posePending = false;
      post({ type: 'pose', ...pose() });
    };
    // A hidden frame gets no animation frames; the timer is the fallback.
    requestAnimationFrame(send);
    setTimeout(send, 100);
  }
  const unsubscribePose = state.subscribe(schedulePose);
  const unsubscribeGoal = goal.subscribe((status, info) => {
    if (status === null) post({ type: 'goal', reached: false, pos: null, ang: null, cleared: true });
    else if (info.changed) post({ type: 'goal', reached: status.reached, pos: status.pos, ang: status.ang });
  });

  // --- requests --------------------------------------------------------------
  const handlers = {
    set(msg) {
      const q = joints(state.robot, msg.q, msg.unit);
      state.robot.checkLimits(q); // OutOfLimits: nothing moves
      state.set(q, 'host');
      return { q: Array.from(state.q) };
    },
    get() {
      return { ...pose(), goal: goal.status };
    },
    goal(msg) {
      const tol = msg.tol === undefined ? undefined : tolerance(msg.tol);
      if (msg.q !== undefined) goal.set({ q: joints(state.robot, msg.q, msg.unit), tol });
      else if (msg.T !== undefined) goal.set({ T: numbers(msg.T, 16, 'T'), tol });
      else throw bad(`goal needs T (16 numbers) or q (${state.robot.dof} joint values)`, 'MissingField', 'T');
      return goal.status;
    },
    clearGoal() {
      goal.clear();
      return {};
    },
    config(msg) {
      // Every field is read before anything changes.
      const changes = {};
      if (msg.unit !== undefined) {
        if (msg.unit !== 'deg' && msg.unit !== 'rad') throw bad('unit must be "deg" or "rad"', 'BadValue', 'unit');
        changes.unit = msg.unit;
      }
      if (msg.panels !== undefined) {
        const raw = Array.isArray(msg.panels) ? msg.panels.join(',') : msg.panels;
        if (typeof raw !== 'string') throw bad('panels must be a list of panel names', 'BadValue', 'panels');
        const parsed = ctx.layout.parse(raw);
        if (parsed.problems.length > 0 || !parsed.panels) throw bad(`panels: ${raw} names an unknown panel`, 'BadValue', 'panels');
        changes.panels = parsed.panels;
      }
      if (msg.lock !== undefined) {
        if (!Array.isArray(msg.lock) || !msg.lock.every((j) => Number.isInteger(j) && j >= 1 && j <= state.robot.dof)) {
          throw bad(`lock must be a list of joint numbers 1 to ${state.robot.dof}`, 'BadValue', 'lock');
        }
        changes.lock = msg.lock.map((j) => j - 1);
      }
      if (msg.lang !== undefined) {
        if (!ctx.languages.includes(msg.lang)) throw bad(`lang must be one of ${ctx.languages.join(', ')}`, 'BadValue', 'lang');
        changes.lang = msg.lang;
      }
      if (changes.unit) ctx.prefs.set('angle', changes.unit);
      if (changes.panels) ctx.layout.apply(changes.panels);
      if (changes.lock) state.lock(changes.lock);
      // A new language reloads the frame with its state; the host hears `ready` again.
      const relaunch = changes.lang && changes.lang !== language();
      if (relaunch) setTimeout(() => ctx.relaunch({ lang: changes.lang }), 0);
      return { reloading: Boolean(relaunch) };
    },
    load(msg) {
      // `model` first (a bundled arm's name, or a model object or JSON text: an edited table),
      // then the `program` taught on it; either may come alone.
      if (msg.model === undefined && msg.program === undefined) {
        throw bad('load needs a model (a bundled arm\'s name or a model) or a program (an object or JSON text)', 'MissingField', 'program');
      }
      if (msg.model !== undefined) loadModel(msg.model);
      if (msg.program === undefined) return { dof: state.robot.dof };
      let text = msg.program;
      if (text !== null && typeof text === 'object') text = JSON.stringify(text);
      if (typeof text !== 'string') throw bad('load needs a program (an object or JSON text)', 'MissingField', 'program');
      const read = readProgram(state.robot, text, { robotName: ctx.store.robot });
      if (read.problem) throw read.problem;
      ctx.store.replace(read.program, 'host');
      return { dof: state.robot.dof };
    },
    run() {
      const go = (result) => {
        if (!ctx.program.runner.runnable()) {
          // NotRunnable: `problem` is the first problem's kind ("Collision", …, or "NoProgram"), `move` its move.
          const first = result?.problems?.find((p) => p.kind !== 'TooFast') ?? null;
          const e = new Error(first ? describeError(first.error ?? first, ctx.prefs) : 'there is no program to run');
          Object.assign(e, { kind: 'NotRunnable', problem: first ? first.kind : 'NoProgram' });
          if (first && Number.isInteger(first.move)) e.move = first.move;
          throw e;
        }
        ctx.program.runner.run();
        return {};
      };
      // A long program is checked in a worker: the reply waits for it.
      const checked = ctx.program.check();
      return typeof checked?.then === 'function' ? checked.then(go) : go(checked);
    },
    stop() {
      ctx.program.runner.pause();
      return {};
    },
  };

  function onMessage(event) {
    if (event.source !== parent) return;
    if (origin && event.origin !== origin) return;
    const msg = event.data;
    // Not addressed to a pendant (another script of the host talking to its frames): not ours to answer.
    if (msg === null || typeof msg !== 'object' || !Object.hasOwn(msg, 'pendant')) return;
    const id = typeof msg.id === 'string' || Number.isFinite(msg.id) ? msg.id : undefined;
    const fail = (err) => {
      const error = errorValue(err, ctx.prefs);
      if (id !== undefined) post({ type: 'reply', id, ok: false, error });
      else post({ type: 'error', ...error });
    };
    const done = (result) => {
      if (id !== undefined) post({ type: 'reply', id, ok: true, ...result });
    };
    let result;
    try {
      if (msg.pendant !== PROTOCOL) throw bad(`this pendant speaks protocol ${PROTOCOL}, not ${String(msg.pendant)}`, 'BadVersion', 'pendant');
      if (typeof msg.type !== 'string' || !Object.hasOwn(handlers, msg.type)) {
        throw bad(`unknown message type ${JSON.stringify(String(msg.type)).slice(0, 40)}; known: ${Object.keys(handlers).join(', ')}`, 'UnknownType', 'type');
      }
      checkShape(msg);
      result = handlers[msg.type](msg);
    } catch (err) {
      fail(err);
      return;
    }
    // A handler that waits (run on a long program) answers when it is done.
    if (typeof result?.then === 'function') result.then(done, fail);
    else done(result);
  }

  window.addEventListener('message', onMessage);
  post({ type: 'ready', version: ctx.version, dof: state.robot.dof, lang: language() });
  post({ type: 'pose', ...pose() });

  return () => {
    window.removeEventListener('message', onMessage);
    unsubscribePose();
    unsubscribeGoal();
  };
}

/**
 * Makes `model` the pendant's arm: a name of models.js's list ("ur5", "used", …), or a model
 * (an object or JSON text, the form Robot.toJson writes) which becomes the edited table. The
 * module's own error (Json, InvalidModel) for a model it cannot build; BadValue for a name.
 */
function loadModelInto(ctx, model) {
  if (typeof model === 'string' && !model.trimStart().startsWith('{')) {
    if (!ctx.presets.setModel(model)) {
      throw bad(`model must be one of ${models().map((m) => m.id).join(', ')}, or a model object`, 'BadValue', 'model');
    }
    return;
  }
  let text = model;
  if (model !== null && typeof model === 'object') text = JSON.stringify(model);
  if (typeof text !== 'string') throw bad('model must be a name or a model (an object or JSON text)', 'BadValue', 'model');
  ctx.presets.setEdited(Robot.fromJson(text));
}

/**
 * A joint vector of `robot` from a message: its dof finite numbers, in rad (or deg with
 * `unit: "deg"`; a prismatic joint's value is in m either way).
 */
function joints(robot, value, unit = 'rad') {
  if (unit !== 'rad' && unit !== 'deg') throw bad('unit must be "deg" or "rad"', 'BadValue', 'unit');
  const q = numbers(value, robot.dof, 'q');
  const kinds = jointKinds(robot);
  return unit === 'deg' ? q.map((v, i) => (kinds[i] === 'prismatic' ? v : v / DEG_PER_RAD)) : q;
}

function numbers(value, n, field) {
  if (!Array.isArray(value) && !ArrayBuffer.isView(value)) throw bad(`${field} must be a list of ${n} numbers`, 'MissingField', field);
  // The length first: nothing is copied out of a list of the wrong size.
  if (value.length !== n) throw bad(`${field} must be ${n} finite numbers, not ${value.length}`, 'BadValue', field);
  const v = Array.from(value);
  if (!v.every((x) => typeof x === 'number' && Number.isFinite(x))) {
    throw bad(`${field} must be ${n} finite numbers`, 'BadValue', field);
  }
  return v;
}

/**
 * Refuses, naming the top-level field at fault, a message that JSON could
 * not carry — one that refers to itself, holds a BigInt or nests deeper
 * than MAX_MESSAGE_DEPTH — or whose JSON would be longer than
 * MAX_MESSAGE_CHARS (BadMessage, problem BadValue or TooLarge). It counts
 * about the least JSON the message could be (a character an element and
 * one between elements, a string's and a key's length and quotes), an
 * array's length before any element is read, so a huge message is refused
 * at once, before anything is copied out of it.
 */
function checkShape(msg) {
  let budget = MAX_MESSAGE_CHARS;
  const open = new Set(); // the objects being walked: meeting one again is a cycle
  const spend = (chars, field) => {
    budget -= chars;
    if (budget < 0) throw bad(`${field} is too large: a message is at most ${MAX_MESSAGE_CHARS} characters of JSON`, 'TooLarge', field);
  };
  function walk(v, field, depth) {
    if (typeof v === 'string') spend(v.length + 2, field);
    else if (typeof v === 'bigint') throw bad(`${field} holds a BigInt: numbers must be plain numbers`, 'BadValue', field);
    else if (v !== null && typeof v === 'object') {
      if (depth > MAX_MESSAGE_DEPTH) throw bad(`${field} is nested more than ${MAX_MESSAGE_DEPTH} deep`, 'BadValue', field);
      if (open.has(v)) throw bad(`${field} refers to itself: a message must be plain JSON data`, 'BadValue', field);
      if (ArrayBuffer.isView(v) || v instanceof ArrayBuffer) {
        spend(2 * (v.length ?? v.byteLength), field); // a digit and a comma an element
        return;
      }
      open.add(v);
      if (Array.isArray(v)) {
        spend(v.length + 2, field); // the commas and brackets, before any element is read
        for (let i = 0; i < v.length; i++) walk(v[i], field, depth + 1);
      } else {
        for (const key of Object.keys(v)) {
          spend(key.length + 4, field);
          walk(v[key], field, depth + 1);
        }
      }
      open.delete(v);
    } else spend(1, field);
  }
  for (const key of Object.keys(msg)) {
    spend(key.length + 4, key);
    walk(msg[key], key, 1);
  }
}

function tolerance(tol) {
  const ok = tol !== null && typeof tol === 'object' && [tol.pos, tol.ang].every((x) => typeof x === 'number' && x > 0 && Number.isFinite(x));
  if (!ok) throw bad('tol must be {pos (m), ang (rad)}, both positive', 'BadValue', 'tol');
  return { pos: tol.pos, ang: tol.ang };
}

/** A refused message: kind "BadMessage" with the `problem` and the `field` at fault. */
function bad(message, problem, field) {
  return Object.assign(new Error(message), { kind: 'BadMessage', problem, field });
}

/** An error as a cloneable value: kind, the page's words for it, and its plain data fields. */
function errorValue(err, prefs) {
  const out = { kind: typeof err?.kind === 'string' ? err.kind : 'Error', message: describeError(err, prefs) };
  if (err && typeof err === 'object') {
    for (const [k, v] of Object.entries(err)) {
      if (k === 'kind' || k === 'message' || k === 'error') continue;
      if (v === null || ['string', 'number', 'boolean'].includes(typeof v)) out[k] = v;
      else if (Array.isArray(v) && v.every((x) => typeof x === 'string' || typeof x === 'number')) out[k] = v.slice();
    }
  }
  return out;
}
