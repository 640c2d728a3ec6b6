// What every catalogue needs to put an error's fields into words, whatever
// the language: angles and lengths in the page's units, and the checks that
// make describeError fall back to the message when a field is missing.

import { ANGLE, LENGTH, fmt, fmtAngle } from '../core/format.js';

/**
 * Which arm the words are for: `paper` while it is the paper's PUMA560 (its bodies have names:
 * the waist, the upper arm, …), false for any other arm (its links are numbered). Set by the
 * page when the arm changes (i18n/index.js `setArmWords`).
 */
export const arm = { paper: true };

/** An angle (rad) in the page's unit: "160.0°", "2.793 rad". */
export const angle = (rad, p, degDigits = 1, radDigits = 3) =>
  fmtAngle(rad, ANGLE[p.angle], p.angle === 'deg' ? degDigits : radDigits);

/** A length (m) in the page's unit: "1.1416 m", "1141.6 mm". */
export const length = (m, p) => {
  const u = LENGTH[p.length];
  return `${fmt(u.fromM(m), u.digits)} ${u.symbol}`;
};

/**
 * A language's words for values that are not finite (never "NaN"):
 * `{infinite, minusInfinite, notANumber}` → `nonFinite(v)`, and `num(v)`, a
 * plain number for a message (seconds, counts: "0.056", "1e-7").
 */
export function numbers({ infinite, minusInfinite, notANumber }) {
  const nonFinite = (v) => {
    if (v === Infinity) return infinite;
    if (v === -Infinity) return minusInfinite;
    if (Number.isNaN(v)) return notANumber;
    return fmt(v, 4);
  };
  const num = (v) => {
    if (typeof v !== 'number') throw new Error('missing number');
    return Number.isFinite(v) ? String(v) : nonFinite(v);
  };
  return { nonFinite, num };
}

/**
 * A duration (s) for "at least …": rounded up to the hundredth (after
 * discarding a relative 1e-12 of rounding error), so that a move of the
 * duration shown is never too short: 2.5000000000000004 → "2.5".
 */
export const secondsUp = (s) => {
  if (typeof s !== 'number') throw new Error('missing number');
  return String(Math.ceil(s * 100 * (1 - 1e-12)) / 100);
};

/** The limit a joint value (rad) is beyond: `max` above the range, else `min`. */
export const nearLimit = (e) => (e.value > e.max ? e.max : e.min);

/** A 1-based index; a missing one makes describeError fall back to the message. */
export const int = (v) => {
  if (!Number.isInteger(v)) throw new Error('missing index');
  return String(v);
};

/** A name or path. */
export const str = (v) => {
  if (typeof v !== 'string') throw new Error('missing text');
  return v;
};
