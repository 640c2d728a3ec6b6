// The JS side of the boundary: every argument the module receives is read
// here, inside try/catch, into a fresh Float64Array before any Rust code
// holds a borrow; and every error the module throws is built here, as an
// `Error` with `kind`, its data fields and an English message rendered from
// the Rust error's template. Rust imports these with `catch`, so nothing a
// caller passes (getters that throw, detached buffers, proxies, BigInts) can
// unwind through wasm frames and leave the module poisoned.
//
// Rendering messages here keeps Rust's float formatting (~20 KB of wasm)
// out of the module.

const TYPED = /^\[object (Float(32|64)|(Ui|I)nt(8|16|32)|Uint8Clamped)Array\]$/;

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
 * `fields` (an object); lists are joined with ", ". Same grammar as the Rust
 * `render` in puma-kinematics' error.rs.
 */
export function render(template, fields) {
  return template.replace(/\{(\w+)(?::(\w+))?\}/g, (whole, name, format) => {
    if (!(name in fields)) return whole;
    const v = fields[name];
    return Array.isArray(v) ? v.join(', ') : formatNumber(v, format);
  });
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
  err.name = 'KinematicsError';
  err.kind = kind;
  for (const key of Object.keys(fields)) {
    if (key !== 'message' && key !== 'name' && key !== 'stack') err[key] = fields[key];
  }
  return err;
}

function wrongType(what, got, expected) {
  return kinError('WrongType', '{what} must be {expected}, not {got}',
    ['what', what, 'expected', expected, 'got', got]);
}

/**
 * Reads a list of numbers into a new Float64Array: a Float64Array or any
 * other typed array of numbers, or a plain array whose elements are numbers.
 * `expected` > 0 demands that length; otherwise the length must be a multiple
 * of `multiple` and at most `max`. Finiteness is the kinematics' to check.
 * Throws a `WrongType`, `WrongLength` or `Unreadable` error.
 */
export function readNumbers(value, what, expected, multiple, max) {
  try {
    return readNumbersUnguarded(value, what, expected, multiple, max);
  } catch (cause) {
    if (cause instanceof Error && typeof cause.kind === 'string') throw cause;
    throw unreadable(what, cause);
  }
}

function readNumbersUnguarded(value, what, expected, multiple, max) {
  const typed = value !== null && typeof value === 'object' && TYPED.test(Object.prototype.toString.call(value));
  if (!typed && !Array.isArray(value)) {
    throw wrongType(what, typeName(value), 'an array of numbers (a Float64Array or a plain array)');
  }
  let length;
  try {
    length = value.length;
    // A detached typed array reads as empty; say what happened instead.
    if (typed && length === 0) new Uint8Array(value.buffer, 0, 0);
  } catch (cause) {
    throw unreadable(what, cause);
  }
  if (typeof length !== 'number' || !(length >= 0)) throw unreadable(what, undefined);
  if (expected > 0 ? length !== expected : length % multiple !== 0 || length > max) {
    throw expected > 0
      ? kinError('WrongLength', '{what} must have {expected} elements, but has {length}',
        ['what', what, 'expected', expected, 'length', length])
      : kinError('WrongLength', '{what} must hold a multiple of {multiple} numbers, at most {max}, but has {length}',
        ['what', what, 'multiple', multiple, 'max', max, 'length', length]);
  }
  const out = new Float64Array(length);
  try {
    if (typed) {
      out.set(value);
      if (value.length !== length) throw new TypeError('detached');
      return out;
    }
    for (let i = 0; i < length; i++) {
      const x = value[i];
      if (typeof x !== 'number') {
        throw kinError('WrongType', '{what} element {index} must be a number, not {got}',
          ['what', what, 'index', i + 1, 'expected', 'a number', 'got', typeName(x)]);
      }
      out[i] = x;
    }
  } catch (cause) {
    if (cause instanceof Error && typeof cause.kind === 'string') throw cause;
    throw unreadable(what, cause);
  }
  return out;
}

function unreadable(what, cause) {
  const err = kinError('Unreadable', '{what} could not be read (reading it threw, or its buffer was detached)', ['what', what]);
  err.cause = cause;
  return err;
}
