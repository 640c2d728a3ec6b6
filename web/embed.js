// Embeds a PUMA560 teach pendant in a host page and drives it through its
// message protocol (README "Course pages"). One ES module, no dependencies:
//
//   import { embedPendant } from 'https://…/embed.js';
//   const p = await embedPendant(document.getElementById('arm'), {
//     src: 'https://…/index.html', q: [0, -45, -30, 0, 45, 0], unit: 'deg', lang: 'zh',
//     panels: ['view', 'joints', 'readout'] });
//   await p.set([0, 0, 0, 0, 0, 0]);        // rad unless {unit: 'deg'}
//   p.on('pose', ({ q, T }) => …);          // after every change, q in rad, T row-major 16
//   await p.goal({ q: [90, 0, -90, 0, 0, 0], unit: 'deg', tol: { pos: 0.005, ang: 0.035 } });
//                                            // qB; tol in m and rad whatever the unit (the link's tol= is in the page's units)
//   await p.load(program); await p.run();   // run rejects with NotRunnable when the program cannot run
//
// The pendant's server must send this module with `Access-Control-Allow-Origin`
// for a page on another origin to import it (`cargo xtask serve` does).
//
// Every request returns a promise that settles with the pendant's reply: it
// resolves with the reply's fields and rejects with an Error whose `kind`
// and fields are the pendant's. The pendant is told the host's origin
// (`origin=`), so it accepts messages from this page only and posts to it
// alone.

/** The protocol version this module speaks. */
export const PROTOCOL = 1;

/**
 * Puts a pendant into `element` (an iframe is appended) and resolves once
 * it is ready. `options`: `src` (the pendant's page URL, required), `q` (in
 * `unit`), `unit` ('deg' | 'rad'), `lang`, `panels` (names or a comma
 * list), `goal` ({q} or {T}, `tol`), `lock` (joint numbers), `width`,
 * `height` (CSS, default 640 × 480), `title`, `timeout` (ms for `ready`,
 * default 20 000).
 */
export function embedPendant(element, options = {}) {
  if (!element || typeof element.append !== 'function') return Promise.reject(new TypeError('embedPendant needs an element to put the pendant in'));
  if (typeof options.src !== 'string' || options.src === '') return Promise.reject(new TypeError('embedPendant needs options.src, the pendant page URL'));
  const url = new URL(options.src, document.baseURI);
  const params = url.searchParams;
  params.set('embed', '1');
  params.set('origin', window.location.origin);
  if (options.q !== undefined) params.set('q', Array.from(options.q).join(','));
  if (options.unit !== undefined) params.set('unit', options.unit);
  if (options.lang !== undefined) params.set('lang', options.lang);
  if (options.panels !== undefined) params.set('panels', [].concat(options.panels).join(','));
  if (options.lock !== undefined) params.set('lock', [].concat(options.lock).join(','));

  const frame = document.createElement('iframe');
  frame.src = url.href;
  frame.title = options.title ?? 'PUMA560 teach pendant';
  frame.style.width = cssSize(options.width, '640px');
  frame.style.height = cssSize(options.height, '480px');
  frame.style.border = '0';
  frame.style.display = 'block';
  frame.style.maxWidth = '100%';
  const pendantOrigin = url.origin;

  const listeners = new Map();
  const waiting = new Map();
  let nextId = 1;
  let ready = null;
  let destroyed = false;

  function emit(type, msg) {
    for (const fn of listeners.get(type) ?? []) {
      try {
        fn(msg);
      } catch (err) {
        setTimeout(() => {
          throw err;
        }); // the host's bug, reported as an uncaught error, not swallowed
      }
    }
  }

  function onMessage(event) {
    if (event.source !== frame.contentWindow || event.origin !== pendantOrigin) return;
    const msg = event.data;
    if (msg === null || typeof msg !== 'object' || msg.pendant !== PROTOCOL || typeof msg.type !== 'string') return;
    if (msg.type === 'reply') {
      const w = waiting.get(msg.id);
      if (!w) return;
      waiting.delete(msg.id);
      clearTimeout(w.timer);
      const { pendant, type, id, ok, error, ...fields } = msg;
      if (ok) w.resolve(fields);
      else w.reject(Object.assign(new Error(error?.message ?? 'the pendant refused the request'), error ?? {}));
      return;
    }
    if (msg.type === 'ready') {
      ready = { version: msg.version, dof: msg.dof, lang: msg.lang };
      readyResolve?.(api);
      readyResolve = null;
    }
    emit(msg.type, msg);
  }

  function request(type, fields = {}, timeout = 10_000) {
    if (destroyed) return Promise.reject(new Error('this pendant has been removed'));
    const id = nextId++;
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => {
        waiting.delete(id);
        reject(Object.assign(new Error(`the pendant did not answer "${type}" within ${timeout} ms`), { kind: 'Timeout' }));
      }, timeout);
      waiting.set(id, { resolve, reject, timer });
      try {
        frame.contentWindow.postMessage({ ...fields, pendant: PROTOCOL, type, id }, pendantOrigin);
      } catch (err) {
        // A value the browser cannot copy to the frame (a function, a DOM node): refused here, as the pendant would.
        clearTimeout(timer);
        waiting.delete(id);
        reject(badMessage(`the message cannot be sent (${err})`));
      }
    });
  }

  const api = {
    /** The iframe. */
    iframe: frame,
    /** {version, dof, lang} of the pendant, from its `ready`. */
    get info() {
      return ready && { ...ready };
    },
    /** Moves to `q` (6 numbers; rad, or `{unit: 'deg'}`). Rejects with OutOfLimits and moves nothing when a joint is outside. */
    set: (q, { unit = 'rad' } = {}) => request('set', { q: Array.from(q), unit }),
    /** The current `{q, T, config, withinLimits, goal}`. */
    get: () => request('get'),
    /**
     * Sets the exercise goal: `{q}` (joints, rad or `unit: 'deg'`) or `{T}` (16 numbers, m), `tol: {pos (m), ang (rad)}`.
     * `tol` is always in m and rad, whatever `unit` says (the link's `tol=` is in the page's units instead).
     */
    goal: (spec) => request('goal', toPlain(spec)),
    clearGoal: () => request('clearGoal'),
    /** Changes `{lang, unit, panels, lock}` (a new language reloads the frame; `ready` comes again). */
    config: (changes) => request('config', toPlain(changes)),
    /** Replaces the taught points and program (program JSON: an object or text). */
    load(program) {
      let value = program;
      try {
        if (typeof program !== 'string') value = JSON.parse(JSON.stringify(program));
      } catch (err) {
        return Promise.reject(badMessage(`the program is not JSON data (${err})`, 'program'));
      }
      return request('load', { program: value });
    },
    /**
     * Changes the arm: a bundled arm's name (`"ur5"`, `"panda"`, `"used"` for Table 1, …) or a
     * model (an object or JSON text, the form `Robot.toJson` writes: an edited DH table).
     * Resolves to `{dof}`.
     */
    model(model) {
      let value = model;
      try {
        if (typeof model !== 'string') value = JSON.parse(JSON.stringify(model));
      } catch (err) {
        return Promise.reject(badMessage(`the model is not JSON data (${err})`, 'model'));
      }
      return request('load', { model: value });
    },
    /**
     * Checks and runs the loaded program. When it cannot run, rejects with kind `NotRunnable`: `problem` is the
     * first problem's kind (`Collision`, `OutOfLimits`, …, or `NoProgram`), `move` its move, `message` its words.
     */
    run: () => request('run'),
    /** Pauses whatever the pendant is playing. */
    stop: () => request('stop'),
    /** `fn(msg)` for each `pose`, `goal`, `error` or `ready` message; returns a function that removes it. */
    on(type, fn) {
      if (!listeners.has(type)) listeners.set(type, new Set());
      listeners.get(type).add(fn);
      return () => listeners.get(type)?.delete(fn);
    },
    /** Removes the iframe and stops listening; pending requests reject. */
    destroy() {
      destroyed = true;
      window.removeEventListener('message', onMessage);
      for (const w of waiting.values()) {
        clearTimeout(w.timer);
        w.reject(new Error('this pendant has been removed'));
      }
      waiting.clear();
      frame.remove();
    },
  };

  let readyResolve = null;
  const whenReady = new Promise((resolve, reject) => {
    readyResolve = resolve;
    const ms = options.timeout ?? 20_000;
    setTimeout(() => {
      if (readyResolve) {
        readyResolve = null;
        reject(Object.assign(new Error(`the pendant at ${url.origin} did not say it was ready within ${ms} ms`), { kind: 'Timeout' }));
      }
    }, ms);
  });
  window.addEventListener('message', onMessage);
  element.append(frame);

  if (options.goal === undefined) return whenReady;
  return whenReady.then(async (p) => {
    await p.goal(options.goal);
    return p;
  });
}

/** A request refused before it was sent, as the pendant refuses one: kind BadMessage, problem BadValue. */
function badMessage(message, field) {
  return Object.assign(new Error(message), { kind: 'BadMessage', problem: 'BadValue', ...(field && { field }) });
}

function cssSize(v, fallback) {
  if (v === undefined) return fallback;
  return typeof v === 'number' ? `${v}px` : String(v);
}

function toPlain(v) {
  if (v === null || typeof v !== 'object') return {};
  const out = {};
  for (const [k, x] of Object.entries(v)) out[k] = ArrayBuffer.isView(x) ? Array.from(x) : x;
  return out;
}
