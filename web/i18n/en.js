// English. Every catalogue has the same keys: `errors` (one function per
// error kind of the wasm module, see ERROR_FIELDS in index.js) and `text`
// (the page's own strings). Error functions get the Error's fields (SI
// units: rad, m) and the unit preferences {angle: 'deg'|'rad', length:
// 'm'|'mm'} and return the text; a function that throws, or returns '',
// makes describeError fall back to the Error's message.

import { ANGLE, LENGTH, fmt, fmtAngle } from '../format.js';

/** An angle (rad) in the page's unit: "160.0°", "2.793 rad". */
const angle = (rad, p, degDigits = 1, radDigits = 3) =>
  fmtAngle(rad, ANGLE[p.angle], p.angle === 'deg' ? degDigits : radDigits);

/** A length (m) in the page's unit: "1.1416 m", "1141.6 mm". */
const length = (m, p) => {
  const u = LENGTH[p.length];
  return `${fmt(u.fromM(m), u.digits)} ${u.symbol}`;
};

/** A value that is not finite, in words (never "NaN"). */
const nonFinite = (v) => {
  if (v === Infinity) return 'infinite';
  if (v === -Infinity) return 'minus infinity';
  if (Number.isNaN(v)) return 'not a number';
  return fmt(v, 4);
};

/** Problems reported as codes; a problem given as a sentence is shown as it is. */
const PROBLEMS = {};
const problem = (code) => {
  if (Object.hasOwn(PROBLEMS, code)) return PROBLEMS[code];
  if (/\s/.test(code)) return code;
  throw new Error(`no text for problem ${code}`);
};

const REACH = {
  TooFar: 'farther from the shoulder than the stretched arm reaches',
  TooClose: 'closer to the shoulder than the folded arm allows',
  InsideShoulderOffset: 'inside the circle swept by the shoulder offset around the waist axis',
};

const errors = {
  WrongLength: (e) => `${e.what} needs ${e.expected} values, but has ${e.length}`,
  NotFinite: (e) => `${e.what}: value ${e.index} is ${nonFinite(e.value)}; every value must be a finite number`,
  OutOfLimits: (e, p) =>
    `J${e.joint} at ${angle(e.value, p, 2, 4)} is outside its limits ${angle(e.min, p)} … ${angle(e.max, p)}`,
  Unreachable: (e, p) => {
    if (!Object.hasOwn(REACH, e.reason)) throw new Error(`no text for ${e.reason}`);
    return `The target is out of reach: the wrist centre is ${REACH[e.reason]}, by ${length(e.by, p)}`;
  },
  NoSuchConfiguration: (e) => `No inverse-kinematics solution has configuration “${e.config}” for this target`,
  BadConfiguration: (e) =>
    `Configuration “${e.given}” not understood: use l/r (shoulder left/right), u/d (elbow up/down) `
    + 'and n/f (wrist no flip/flipped), e.g. “lun”',
  UnknownPose: (e) => `There is no pose named “${e.name}”; the known poses are ${e.known.join(', ')}`,
  BadJointIndex: (e) => `There is no joint ${e.index}: the joints are numbered 1 to 6`,
  Json: (e) => `The robot model’s JSON could not be read: ${e.message}`,
  InvalidModel: (e) => `The robot model is not valid: ${e.field} ${problem(e.problem)}`,
  InvalidTime: (e) => {
    const at = Number.isFinite(e.value) ? ` (t = ${fmt(e.value, 3)} s)` : '';
    return `The time vector is not usable: ${problem(e.problem)}${at}`;
  },
  NotATransform: (e) => `That matrix is not a rigid-body transform: ${problem(e.problem)}`,
  UnsupportedGeometry: (e) =>
    `Closed-form inverse kinematics needs a PUMA-type arm: ${e.parameter} ${problem(e.problem)}`,
  WrongType: (e) => `${e.what} must be ${e.expected}, not ${e.got}`,
};

const text = {
  'error.unknown': 'Something went wrong',

  // notices
  'notice.dismiss': 'Dismiss notice',
  'notices.label': 'Notices',

  // the page's link (?q=)
  'url.clamped': ({ list }) => `The pose in the link was outside the joint limits: ${list}.`,

  // joints panel
  'joints.clamped': ({ joint, limit, bound }) => `J${joint} clamped to ${limit} (its ${bound === 'min' ? 'lower' : 'upper'} limit)`,
  'joints.notNumber': ({ joint, typed, kept }) =>
    `J${joint}: ${typed === '' ? 'an empty box' : `“${typed}”`} is not a number; kept ${kept}.`,
  'joints.boxLabel': ({ joint, name, unit }) => `J${joint} ${name} value in ${unit}`,
  'joints.sliderLabel': ({ joint, name, unit }) => `J${joint} ${name} (${unit})`,
  'joints.clampedNotice': ({ list }) => `${list}.`,

  // readout
  'readout.matrixLabel': 'Homogeneous transform T, 4 by 4, row by row',
  'readout.matrixRows': ['row 1 (x)', 'row 2 (y)', 'row 3 (z)', 'row 4'],
  'readout.matrixCols': ['n', 'o', 'a', 'p'],
  'readout.singular': 'singular',
  'readout.singularTitle': 'The Jacobian has lost rank here (|det J| below 1e-12): the arm cannot move its tool in some direction.',

  // plots
  'plots.time': 'time (s)',
  'plots.jointAngle': ({ unit }) => `joint angle (${unit})`,
  'plots.jointVelocity': ({ unit }) => `joint velocity (${unit}/s)`,
  'plots.tip': ({ unit }) => `tip position (${unit})`,
  'plots.loadFailed': ({ file, detail }) => `Could not load the plot library (${file}): ${detail}`,
  'plots.drawFailed': ({ detail }) => `Could not draw the plots: ${detail}`,

  // trajectory
  'traj.durationPositive': 'Duration must be a positive number of seconds.',
  'traj.stepPositive': 'Step must be a positive number of seconds.',
  'traj.stepTooLong': 'Step must not be longer than the duration.',
  'traj.tooMany': ({ max }) => `That is more than ${max} samples; use a longer step.`,
  'traj.planFailed': ({ detail }) => `Could not plan the motion: ${detail}`,

  // inverse kinematics
  'ik.notTransformHint': 'Rotation entries need about 7 significant digits; or type x, y, z and RPY instead.',
};

export default { lang: 'en', errors, text };
