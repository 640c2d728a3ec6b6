// The JS side of the boundary: every argument the module receives is read
// here, inside try/catch, into a fresh Float64Array before any Rust code
// holds a borrow; and every error the module throws is built here, as an
// `Error` with `kind`, its data fields and an English message rendered from
// the Rust error's template. Rust imports these with `catch`, so nothing a
// caller passes (getters that throw, detached buffers, proxies, BigInts) can
// unwind through wasm frames and leave the module poisoned.
//
// Rendering messages here keeps Rust's float formatting (~20 KB of wasm)
// out of the module. And results are built here from typed arrays with
// literal keys: every &str that crosses from Rust is decoded by a
// TextDecoder (~0.4 µs each in V8), which made eight IK solutions built
// with Reflect.set cost 18 µs; built here, they cost ~3 µs.

// Typed arrays are read through %TypedArray%.prototype's own getters, never
// through the value's `length`, `buffer` or Symbol.toStringTag, which a
// caller can redefine: a Float64Array(64) claiming length 6 once made a copy
// into wasm memory throw a RangeError through Rust and poison the module.
const TYPED_ARRAY = Object.getPrototypeOf(Uint8Array.prototype);
const intrinsic = (key) => Object.getOwnPropertyDescriptor(TYPED_ARRAY, key).get;
const TA_TAG = intrinsic(Symbol.toStringTag);
const TA_LENGTH = intrinsic('length');
const TA_BUFFER = intrinsic('buffer');
const TA_OFFSET = intrinsic('byteOffset');

/** The element type of a genuine typed array ("Float64Array", …), or undefined. */
function typedTag(value) {
  return TA_TAG.call(value); // undefined for anything but a typed array; never throws
}

/**
 * A fresh Float64Array view over a genuine Float64Array's own elements: its
 * length, prototype and properties are the engine's, whatever the original
 * had redefined. Throws (a TypeError) for a detached buffer.
 */
function trueView(value) {
  return new Float64Array(TA_BUFFER.call(value), TA_OFFSET.call(value), TA_LENGTH.call(value));
}

/**
 * Whether `value` is a string of well-formed UTF-16: no lone surrogate, which
 * Rust would read as U+FFFD. Never throws.
 */
export function wellFormed(value) {
  return typeof value === 'string' && value.isWellFormed();
}

/** A short name for a value's type, for messages ("a string", "null"). */
export function typeName(value) {
  const t = typeof value;
  if (value === null || t === 'undefined') return String(value);
  if (t !== 'object') return `a ${t}`;
  try {
    if (Array.isArray(value)) return 'an array';
    const tag = Object.prototype.toString.call(value).slice(8, -1);
    return tag === 'Object' ? 'an object' : `a ${tag}`;
  } catch {
    return 'an object that cannot be inspected';
  }
}

/** Formats a number as the placeholder's format asks. */
function formatNumber(x, format) {
  if (typeof x !== 'number') return String(x);
  switch (format) {
    case 'deg': return `${(x * 180 / Math.PI).toFixed(2)}°`;
    case 'rad': return x.toFixed(4);
    case 'mm': return (x * 1000).toFixed(1);
    default: return String(x);
  }
}

/**
 * Renders `{name}` / `{name:deg|rad|mm}` placeholders of `template` from
 * `fields` (an object); lists are joined with ", ", a list of jumps
 * (`{joint, by}`) as "joint J by B" each, B with the unit. Same grammar as
 * the Rust `render` in puma-kinematics' error.rs.
 */
function render(template, fields) {
  return template.replace(/\{(\w+)(?::(\w+))?\}/g, (whole, name, format) => {
    if (!(name in fields)) return whole;
    const v = fields[name];
    if (!Array.isArray(v)) return formatNumber(v, format);
    return v.map((x) => (x !== null && typeof x === 'object' ? `joint ${x.joint} by ${formatNumber(x.by, format)}` : x)).join(', ');
  });
}

/**
 * Every error kinError made: asking this runs none of a thrown value's code,
 * where `e instanceof Error` runs a Proxy's getPrototypeOf (which may throw).
 */
const OURS = new WeakSet();

/** Whether `e` is one of the module's own errors (never throws). */
function ours(e) {
  return OURS.has(e);
}

/**
 * The module's one error constructor: `kind` names the error, `pairs` is a
 * flat [name, value, name, value, …] list of its data fields (SI units),
 * which become properties of the Error; the message is `template` rendered
 * with them.
 */
export function kinError(kind, template, pairs) {
  const fields = {};
  for (let i = 0; i + 1 < pairs.length; i += 2) fields[pairs[i]] = pairs[i + 1];
  const err = new Error(render(template, fields));
  OURS.add(err);
  err.name = 'KinematicsError';
  err.kind = kind;
  for (const key of Object.keys(fields)) {
    if (key !== 'message' && key !== 'name' && key !== 'stack') err[key] = fields[key];
  }
  return err;
}

function wrongType(got, expected) {
  return pending('WrongType', '{what} must be {expected}, not {got}', ['expected', expected, 'got', got]);
}

/** Errors thrown by readNumbers before they know what was read, with their template and fields. */
const unnamed = new WeakMap();

/** An error whose message will name `what` once `nameError` is told it. */
function pending(kind, template, pairs) {
  const err = kinError(kind, template, pairs);
  unnamed.set(err, { template, pairs });
  return err;
}

/**
 * Completes an error from readNumbers with what was being read ("joint
 * vector q"): readNumbers is called without it, so that the hot path passes
 * no string across the boundary.
 */
export function nameError(err, what) {
  const p = unnamed.get(err);
  if (!p) return err;
  unnamed.delete(err);
  const named = kinError(err.kind, p.template, ['what', what, ...p.pairs]);
  if ('cause' in err) named.cause = err.cause;
  return named;
}

/**
 * Reads a list of numbers: a Float64Array or any other typed array of
 * numbers, or a plain array whose elements are numbers, as a Float64Array
 * (the argument itself when it is a genuine Float64Array, since reading one
 * cannot throw). `expected` > 0 demands that length; otherwise the length
 * must be a multiple of `multiple` and at most `max`. Finiteness is the
 * kinematics' to check. Throws a `WrongType`, `WrongLength` or `Unreadable`
 * error, to be completed by `nameError`.
 */
export function readNumbers(value, expected, multiple, max) {
  try {
    return readNumbersUnguarded(value, expected, multiple, max);
  } catch (cause) {
    if (unnamed.has(cause)) throw cause;
    throw unreadable(cause);
  }
}

function readNumbersUnguarded(value, expected, multiple, max) {
  const tag = typedTag(value);
  const lengthOk = (n) => (expected > 0 ? n === expected : n % multiple === 0 && n <= max);
  if (tag === 'Float64Array') {
    // No copy: a view the caller cannot tamper with, read by Rust at once.
    const view = trueView(value);
    if (view.length > 0 && lengthOk(view.length)) return view;
  }
  const typed = tag !== undefined && tag !== 'BigInt64Array' && tag !== 'BigUint64Array';
  if (!typed && !Array.isArray(value)) {
    throw wrongType(typeName(value), 'an array of numbers (a Float64Array or a plain array)');
  }
  let length;
  try {
    length = typed ? TA_LENGTH.call(value) : value.length;
    // A detached typed array reads as empty; say what happened instead.
    if (typed && length === 0) new Uint8Array(TA_BUFFER.call(value), 0, 0);
  } catch (cause) {
    throw unreadable(cause);
  }
  if (typeof length !== 'number' || !(length >= 0)) throw unreadable(undefined);
  if (!lengthOk(length)) {
    throw expected > 0
      ? pending('WrongLength', '{what} must have {expected} elements, but has {length}',
        ['expected', expected, 'length', length])
      : pending('WrongLength', '{what} must hold a multiple of {multiple} numbers, at most {max}, but has {length}',
        ['multiple', multiple, 'max', max, 'length', length]);
  }
  const out = new Float64Array(length);
  try {
    if (typed) {
      out.set(value); // reads the source's internal slots, not its properties
      return out;
    }
    for (let i = 0; i < length; i++) {
      const x = value[i];
      if (typeof x !== 'number') {
        throw pending('WrongType', '{what} element {index} must be a number, not {got}',
          ['index', i + 1, 'expected', 'a number', 'got', typeName(x)]);
      }
      out[i] = x;
    }
  } catch (cause) {
    if (unnamed.has(cause)) throw cause;
    throw unreadable(cause);
  }
  return out;
}

/**
 * The caller's output array for `fkineInto`: a view of a genuine
 * Float64Array of exactly `n` elements, to be written by Rust. Throws a
 * `WrongType` or `WrongLength` error for `nameError` to complete.
 */
export function outputF64(value, n) {
  if (typedTag(value) !== 'Float64Array') throw wrongType(typeName(value), `a Float64Array of ${n} elements`);
  let view;
  try {
    view = trueView(value);
  } catch (cause) {
    throw unreadable(cause);
  }
  if (view.length !== n) {
    throw pending('WrongLength', '{what} must have {expected} elements, but has {length}', ['expected', n, 'length', view.length]);
  }
  return view;
}

function unreadable(cause) {
  const err = pending('Unreadable', '{what} could not be read (reading it threw, or its buffer was detached)', []);
  err.cause = cause;
  return err;
}

// --- Results as plain values ----------------------------------------------
// Rust passes slices, which arrive as views into wasm memory valid only
// during the call: every array kept is a copy. The arrays of one result
// share one new buffer: V8 spends ~1 µs allocating each typed array's
// backing store, which made four separate copies 45% of a jtraj call.
function copies(...views) {
  let n = 0;
  for (const v of views) n += v.length;
  const all = new Float64Array(n);
  const out = [];
  let at = 0;
  for (const v of views) {
    all.set(v, at);
    out.push(all.subarray(at, at + v.length));
    at += v.length;
  }
  return out;
}

/** A copy of a view into wasm memory (every Float64Array result). */
export function copyF64s(view) {
  const out = new Float64Array(view.length);
  out.set(view);
  return out;
}

export function ikSolutions(data, configs, dof) {
  const out = [];
  const stride = dof + 1;
  for (let k = 0; stride * k < data.length; k++) {
    const flags = data[stride * k + dof];
    const config = configs.slice(3 * k, 3 * k + 3);
    out.push({
      // three spaces: a numeric solution, which has no configuration
      config: config === '   ' ? null : config,
      withinLimits: (flags & 1) !== 0,
      wristSingular: (flags & 2) !== 0,
      q: data.slice(stride * k, stride * k + dof),
    });
  }
  return out;
}

/** A joint trajectory `{n, t, q, qd, qdd}` (q, qd, qdd n×dof, flattened). */
export function jointTrajectory(t, q, qd, qdd) {
  const [tc, qc, qdc, qddc] = copies(t, q, qd, qdd);
  return { n: t.length, t: tc, q: qc, qd: qdc, qdd: qddc };
}

/** A Cartesian trajectory `{n, t, T, s, velocity, acceleration}`. */
export function cartesianTrajectory(t, T, s, velocity, acceleration) {
  const [tc, Tc, sc, v, a] = copies(t, T, s, velocity, acceleration);
  return { n: t.length, t: tc, T: Tc, s: sc, velocity: v, acceleration: a };
}

/** Distances from the singularities (rad, rad, m) and which are near (flags 1, 2, 4). */
export function singularities(wrist, elbow, shoulder, near) {
  return {
    wrist, elbow, shoulder,
    nearWrist: (near & 1) !== 0, nearElbow: (near & 2) !== 0, nearShoulder: (near & 4) !== 0,
  };
}

/** Robot.clamp's result: `applied` holds [joint (1-based), 1 = max / 0 = min, limit] per clamped joint. */
export function clampResult(q, applied) {
  const clamped = [];
  for (let i = 0; i + 2 < applied.length; i += 3) {
    clamped.push({ joint: applied[i], bound: applied[i + 1] ? 'max' : 'min', limit: applied[i + 2] });
  }
  return { q: copies(q)[0], clamped };
}

/** The longest program text accepted, in UTF-16 units (1 Mi). */
const MAX_PROGRAM_TEXT = 1 << 20;

const tooLong = () => new RangeError(`longer than ${MAX_PROGRAM_TEXT} characters`);

/**
 * A program's JSON text: the text itself, or a value's `JSON.stringify` —
 * with a replacer that counts at least one character a value (a string its
 * length, a typed array one an element) and stops past MAX_PROGRAM_TEXT,
 * before JSON.stringify lists the keys of a typed array or walks a long
 * array (a Float64Array of 10⁷ elements once took 8 s to refuse). Throws
 * (a SyntaxError, TypeError or RangeError) when it cannot; the adapter
 * words that as InvalidProgram/NotJson.
 */
export function programText(value) {
  if (typeof value === 'string') {
    if (value.length > MAX_PROGRAM_TEXT) throw tooLong();
    return value;
  }
  let left = MAX_PROGRAM_TEXT;
  const text = JSON.stringify(value, (key, v) => {
    left -= 1 + (typeof v === 'string' ? v.length : 0) + (typedTag(v) === undefined ? 0 : TA_LENGTH.call(v));
    if (left < 0) throw tooLong();
    return v;
  });
  if (text === undefined) throw new TypeError(`a program must be an object or JSON text, not ${typeName(value)}`);
  if (text.length > MAX_PROGRAM_TEXT) throw tooLong();
  return text;
}

/**
 * A program as a fresh plain value: its programText parsed (so that no
 * getter, proxy or cycle of the caller's runs while Rust reads it). Throws
 * as programText, or a SyntaxError for text that is not JSON.
 */
export function programValue(value) {
  return JSON.parse(programText(value));
}

/**
 * Plan options `{dt, qdmax}` copied to a plain object, qdmax read by
 * readNumbers (its length checked before anything is copied: `Array.from`
 * of `{ length: 1e9 }` once ran the process out of memory); anything
 * unreadable is `Unreadable`.
 */
export function optionsValue(value) {
  let dt, qdmax;
  try {
    if (typeof value !== 'object') throw wrongType(typeName(value), 'an object {dt, qdmax}');
    dt = value.dt;
    qdmax = value.qdmax;
  } catch (e) {
    throw nameError(ours(e) ? e : unreadable(e), 'plan options');
  }
  try {
    // any length here: the core checks it against the arm's joints
    return { dt, qdmax: qdmax == null ? qdmax : readNumbers(qdmax, 0, 1, 12) };
  } catch (e) {
    throw nameError(e, 'joint speed limits qdmax');
  }
}

/** A problem (of a program, or why a jog stopped) as a plain object. */
export function planProblem(move, point, t, kind, template, pairs) {
  const fields = {};
  for (let i = 0; i + 1 < pairs.length; i += 2) fields[pairs[i]] = pairs[i + 1];
  const out = { kind, joint: null, message: render(template, fields), move, point, t };
  for (const key of Object.keys(fields)) {
    if (!(key in out) || key === 'joint') out[key] = fields[key];
  }
  return out;
}

/** `{q, moved, stoppedBy, target, outsideWorkspace}`. */
export function jogResult(q, moved, stoppedBy, target, outsideWorkspace) {
  return { q: new Float64Array(q), moved, stoppedBy, target: new Float64Array(target), outsideWorkspace };
}

/**
 * A program as the plain value of the program format (Robot.withApproach):
 * `names[i]` with joints `q[n·i … n·i + n − 1]` (n the arm's joints, q.length / names.length),
 * and move `k` of `types[k]` to `tos[k]` (null for a Wait) lasting `durations[k]` s.
 */
export function programOut(format, version, robot, names, q, start, types, tos, durations) {
  const n = names.length === 0 ? 0 : q.length / names.length;
  const points = names.map((name, i) => ({ name, q: Array.from(q.subarray(n * i, n * i + n)) }));
  const moves = types.map((type, k) => (tos[k] === null ? { type, duration: durations[k] } : { type, to: tos[k], duration: durations[k] }));
  return { format, version, robot, points, start, moves };
}

/** `{q, reached, stoppedBy}` (Robot.moveJoints). */
export function jointMoveResult(q, reached, stoppedBy) {
  return { q: new Float64Array(q), reached, stoppedBy };
}

/** `{n, t, q, qd, qdd, move, ends, problems}`. */
export function programPlan(t, q, qd, qdd, moves, ends, problems) {
  const [tc, qc, qdc, qddc, endsc] = copies(t, q, qd, qdd, ends);
  return { n: t.length, t: tc, q: qc, qd: qdc, qdd: qddc, move: new Int32Array(moves), ends: endsc, problems };
}

/** `{ok, problems}`. */
export function programCheck(problems) {
  return { ok: problems.length === 0, problems };
}

/** Ghost arm styles in the order of their codes (Rust: GhostStyle via from_name). */
const GHOST_STYLES = ['goal', 'solution', 'outOfLimits'];

/**
 * Viewer.setGhostArms' list `[{ q, style, highlight? }, …]` (at most `max`) read into one
 * Float64Array of `slots + 3` numbers an arm (viewer.rs reads that layout, and gives `slots`,
 * the most joints an arm has): its number of joints, q in `slots` places (rad or m;
 * finiteness and length are the kinematics' to check), the style's code (index into
 * GHOST_STYLES) and 1/0 for highlight. Throws a named `WrongType`, `WrongLength`,
 * `TooManyGhostArms`, `UnknownStyle` or `Unreadable` error; then nothing was read.
 */
export function ghostArmsValue(list, max, slots) {
  const stride = slots + 3;
  const what = 'the ghost arm list';
  if (!Array.isArray(list)) {
    throw kinError('WrongType', '{what} must be {expected}, not {got}',
      ['what', what, 'expected', 'an array of {q, style, highlight}', 'got', typeName(list)]);
  }
  let n;
  try {
    n = list.length;
  } catch (cause) {
    throw nameError(unreadable(cause), what);
  }
  if (n > max) {
    throw kinError('TooManyGhostArms', '{count} ghost arms given, at most {max} are drawn', ['count', n, 'max', max]);
  }
  const out = new Float64Array(stride * n);
  for (let i = 0; i < n; i++) {
    const entry = `ghost arm ${i}`;
    let item, q, style, highlight;
    try {
      item = list[i];
      if (item === null || typeof item !== 'object') {
        throw kinError('WrongType', '{what} must be {expected}, not {got}',
          ['what', entry, 'expected', 'an object {q, style, highlight}', 'got', typeName(item), 'index', i]);
      }
      ({ q, style, highlight } = item);
    } catch (cause) {
      throw ours(cause) ? cause : nameError(unreadable(cause), entry);
    }
    let joints;
    try {
      // any length here: the Viewer checks it against the robot's joints
      joints = readNumbers(q, 0, 1, slots);
    } catch (e) {
      throw nameError(e, `${entry} q`);
    }
    const code = typeof style === 'string' ? GHOST_STYLES.indexOf(style) : -1;
    if (code < 0) {
      throw kinError('UnknownStyle', '{what} style must be one of {styles}, not {style}',
        ['what', entry, 'styles', GHOST_STYLES, 'style', typeof style === 'string' ? style : typeName(style), 'index', i]);
    }
    if (highlight !== undefined && typeof highlight !== 'boolean') {
      throw kinError('WrongType', '{what} must be {expected}, not {got}',
        ['what', `${entry} highlight`, 'expected', 'true, false or absent', 'got', typeName(highlight), 'index', i]);
    }
    out[stride * i] = joints.length;
    out.set(joints, stride * i + 1);
    out[stride * i + 1 + slots] = code;
    out[stride * i + 2 + slots] = highlight ? 1 : 0;
  }
  return out;
}

/** Viewer.armBounds' result, CSS px. */
export function armBounds(x, y, width, height, canvasWidth, canvasHeight) {
  return { x, y, width, height, canvasWidth, canvasHeight };
}
