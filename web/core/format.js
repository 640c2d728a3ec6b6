// Number formatting and parsing for everything the page shows or reads.
// Display text never says NaN or undefined: a missing or non-finite value is
// shown as an em dash. Negative numbers use the typographic minus (U+2212);
// values put into editable boxes use the ASCII hyphen so they can be edited
// and pasted anywhere. A value that rounds to zero is shown without a sign.

export const MINUS = '\u2212';
export const DASH = '\u2014';
export const DEG_PER_RAD = 180 / Math.PI;

/** `x` with `digits` decimals for display ("—" if not a finite number). */
export function fmt(x, digits = 4) {
  return fixed(x, digits).replace('-', MINUS);
}

/** Like `fmt` but with an ASCII minus, for the value of an editable box. */
export function fmtInput(x, digits = 4) {
  const s = fixed(x, digits);
  return s === DASH ? '' : s;
}

function fixed(x, digits) {
  if (typeof x !== 'number' || !Number.isFinite(x)) return DASH;
  let s = x.toFixed(digits);
  if (s.startsWith('-') && Number(s) === 0) s = s.slice(1);
  return s;
}

/** A number in exponent-free or scientific form, for tiny/huge values. */
export function fmtSig(x, sig = 3) {
  if (typeof x !== 'number' || !Number.isFinite(x)) return DASH;
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e-3 && a < 1e5) return fmt(x, Math.max(0, sig - 1 - Math.floor(Math.log10(a))));
  const [m, e] = x.toExponential(sig - 1).split('e');
  return `${m.replace('-', MINUS)}\u00d710${superscript(e)}`;
}

function superscript(exp) {
  const map = { '-': '\u207b', '+': '', 0: '\u2070', 1: '\u00b9', 2: '\u00b2', 3: '\u00b3', 4: '\u2074',
    5: '\u2075', 6: '\u2076', 7: '\u2077', 8: '\u2078', 9: '\u2079' };
  return [...exp].map((c) => map[c] ?? '').join('');
}

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/**
 * Parses one number typed by a person: accepts a leading + or -, the
 * typographic minus and en dash, surrounding spaces. Returns NaN for
 * anything else (empty text, "abc", "1.2.3", "Infinity").
 */
export function parseNumber(text) {
  if (typeof text !== 'string') return NaN;
  const s = text.trim().replace(/^[\u2212\u2013]/, '-');
  if (!NUMBER.test(s)) return NaN;
  const x = Number(s);
  return Number.isFinite(x) ? x : NaN;
}

/**
 * Splits a list of numbers separated by commas, semicolons, spaces or
 * line breaks, ignoring brackets ("[1 2; 3 4]" → [1, 2, 3, 4]). Returns
 * `{ values, bad }` where `bad` is the first token that is not a number.
 */
export function parseNumberList(text) {
  const tokens = String(text ?? '')
    .replace(/[[\]()]/g, ' ')
    .split(/[\s,;]+/)
    .filter((t) => t !== '');
  const values = [];
  for (const t of tokens) {
    const x = parseNumber(t);
    if (Number.isNaN(x)) return { values, bad: t };
    values.push(x);
  }
  return { values, bad: null };
}

/** The angle unit the page shows: degrees or radians. */
export const ANGLE = {
  deg: { id: 'deg', symbol: '°', name: 'degrees', digits: 2, step: 0.1, bigStep: 10, fineStep: 1,
    fromRad: (x) => x * DEG_PER_RAD, toRad: (x) => x / DEG_PER_RAD },
  rad: { id: 'rad', symbol: 'rad', name: 'radians', digits: 4, step: 0.002, bigStep: 0.2, fineStep: 0.02,
    fromRad: (x) => x, toRad: (x) => x },
};

/** The length unit of the pose readout: metres or millimetres. */
export const LENGTH = {
  m: { id: 'm', symbol: 'm', digits: 4, fromM: (x) => x, toM: (x) => x },
  mm: { id: 'mm', symbol: 'mm', digits: 1, fromM: (x) => x * 1000, toM: (x) => x / 1000 },
};

/**
 * The unit a joint's value is shown in: its angle unit for a revolute joint, its length unit
 * for a prismatic one, as one shape — `from(q)` and `to(v)` between the joint's SI value (rad
 * or m) and the shown one, `format(q)` with the symbol, the key steps of a slider (`step`, and
 * `fineStep` with Shift, `bigStep` with Page Up/Down: in the shown unit) and `digits`.
 */
export function jointUnit(kind, angle, length) {
  if (kind === 'prismatic') {
    const u = LENGTH[length] ?? LENGTH.m;
    const k = u.id === 'mm' ? 1000 : 1;
    return { id: u.id, symbol: u.symbol, digits: u.id === 'mm' ? 1 : 4, step: 0.001 * k, fineStep: 0.01 * k, bigStep: 0.1 * k,
      from: u.fromM, to: u.toM, format: (q) => `${fmt(u.fromM(q), u.id === 'mm' ? 1 : 4)} ${u.symbol}` };
  }
  const a = ANGLE[angle] ?? ANGLE.deg;
  return { id: a.id, symbol: a.symbol, digits: a.digits, step: a.step, fineStep: a.fineStep, bigStep: a.bigStep,
    from: a.fromRad, to: a.toRad, format: (q) => fmtAngle(q, a) };
}

/** An angle (rad) for display in `unit`, with its symbol: "−225.0°", "1.5708 rad". */
export function fmtAngle(rad, unit, digits = unit.digits) {
  const v = fmt(unit.fromRad(rad), digits);
  return unit.id === 'deg' ? `${v}°` : `${v} rad`;
}

/** Sets `el.textContent` only when it changes (keeps redraws and a11y calm). */
export function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

/**
 * A 4×4 T (16 numbers, row-major) as full-precision text, one row a line,
 * two spaces between entries and |v| < 1e-12 written as 0 (the readout's
 * Copy and the IK panel's matrix box; parseNumberList reads it back).
 */
export function matrixText(T) {
  const rows = [];
  for (let r = 0; r < 4; r++) {
    rows.push(Array.from(T.slice(4 * r, 4 * r + 4), (v) => String(Math.abs(v) < 1e-12 ? 0 : v)).join('  '));
  }
  return rows.join('\n');
}
