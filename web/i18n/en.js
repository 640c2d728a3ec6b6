// English. Every catalogue has the same keys: `errors` (one function per
// error kind of the wasm module, see ERROR_FIELDS in index.js) and `text`
// (the page's own strings). Error functions get the Error's fields (SI
// units: rad, m) and the unit preferences {angle: 'deg'|'rad', length:
// 'm'|'mm'} and return the text; a function that throws, or returns '',
// makes describeError fall back to the Error's message.

import { angle, length, int, str, numbers, secondsUp, nearLimit, arm } from './words.js';

const { nonFinite, num } = numbers({ infinite: 'infinite', minusInfinite: 'minus infinity', notANumber: 'not a number' });

/**
 * The `problem` codes of InvalidModel, InvalidTime, NotATransform and
 * UnsupportedGeometry, each worded from the error's fields (`value`,
 * `limit`, `index`, `required`, `field`, `parameter`) in the page's units.
 */
const PROBLEMS = {
  // InvalidModel
  WrongLinkCount: (e) => `a robot has 1 to ${num(e.limit)} links, this model has ${num(e.value)}`,
  NotSixRevolute: (e) => `${str(e.field)}: this arm type needs exactly ${num(e.limit)} revolute, unflipped joints (the model has ${num(e.value)} links)`,
  WrongPoseLength: (e) => `the named pose ${str(e.field)} has ${num(e.value)} values; it needs one per joint, ${num(e.limit)}`,
  NotFinite: (e) => (e.field ? `${str(e.field)} is ${nonFinite(e.value)}; it must be a finite number`
    : `element ${int(e.index)} is ${nonFinite(e.value)}; every element must be a finite number`),
  TooLarge: (e) => `${str(e.field)} is ${num(e.value)}, but its magnitude may be at most ${num(e.limit)}`,
  ReversedLimits: (e, p) => `the joint limits ${str(e.field)} must have min below max, but are ${angle(e.value, p)} … ${angle(e.limit, p)}`,
  LimitSpanTooLarge: (e, p) => `the joint limits ${str(e.field)} span ${angle(e.value, p)}, more than three full turns (${angle(e.limit, p)})`,
  BadLastRow: (e) => `the last row of a transform must be 0, 0, 0, 1 (${e.field ?? `element ${int(e.index)}`} is ${num(e.value)})`,
  NotOrthonormal: () => 'its rotation part is not orthonormal',
  Reflection: () => 'its rotation part is a mirror image (determinant −1)',
  // InvalidTime
  TooFewSamples: (e) => `a trajectory needs at least ${num(e.limit)} samples, not ${num(e.value)}`,
  TooManySamples: (e) => `${num(e.value)} samples are too many; at most ${num(e.limit)}`,
  StepTooSmall: (e) => `a step of ${num(e.value)} s makes too many samples; use at least ${num(e.limit)} s`,
  Negative: (e) => `sample ${int(e.index)} is at ${num(e.value)} s; times must not be negative`,
  NotIncreasing: (e) => `sample ${int(e.index)} (${num(e.value)} s) is not after the one before it (${num(e.limit)} s)`,
  SamplesTooClose: (e) => `sample ${int(e.index)} comes only ${num(e.value)} s after the one before it; at least ${num(e.limit)} s`,
  TooShort: (e) => `the motion lasts ${num(e.value)} s; it must last at least ${num(e.limit)} s`,
  TooLong: (e) => `the motion lasts ${num(e.value)} s; it may last at most ${num(e.limit)} s`,
  BadStep: (e) => `the step must be at least ${num(e.limit)} s, not ${num(e.value)}`,
  BadDuration: (e) => `the duration must be a finite number of seconds, at least the step (${num(e.limit)} s), not ${num(e.value)}`,
  BadSampleCount: (e) => `a sample count must be a whole number, not ${num(e.value)}`,
  // NotATransform
  TooFar: (e, p) => `its translation (element ${int(e.index)}) is ${length(e.value, p)}, farther than ${length(e.limit, p)}`,
  // UnsupportedGeometry
  WrongTwist: (e, p) => `the twist ${str(e.parameter)} is ${angle(e.value, p)} but must be ${angle(e.required, p)} (or 180° from it)`,
  AxesDoNotIntersect: (e, p) => `the link length ${str(e.parameter)} is ${length(e.value, p)} but must be 0 so that the axes meet`,
  WristOffset: (e, p) => `the wrist offset ${str(e.parameter)} is ${length(e.value, p)} but must be 0 for the wrist axes to meet`,
  ZeroUpperArm: (e, p) => `the upper arm ${str(e.parameter)} is ${length(e.value, p)}, too short`,
  ZeroForearm: (e, p) => `the forearm from ${str(e.parameter)} is ${length(e.value, p)}, too short`,
};
const problem = (e, p) => {
  if (Object.hasOwn(PROBLEMS, e.problem)) return PROBLEMS[e.problem](e, p);
  throw new Error(`no text for problem ${e.problem}`);
};

/** InvalidProgram's `problem` codes, from `path`, `detail`, `value`, `limit`. */
const PROGRAM = {
  NotJson: (e) => `it is not JSON (${str(e.detail)})`,
  WrongType: (e) => `${str(e.path) || 'the program'} must be ${typeName(e.detail)}`,
  Missing: (e) => `${str(e.path)} is missing`,
  UnknownField: (e) => `${str(e.path) || 'the program'} has a field “${str(e.detail)}” that programs do not have`,
  BadFormat: (e) => `its format is “${str(e.detail)}”, not “puma-pendant-program”`,
  BadVersion: (e) => `it is version ${num(e.value)}; this pendant reads version ${num(e.limit)}`,
  BadName: (e) => `the point name “${str(e.detail)}” must have 1 to ${num(e.limit)} characters`,
  DuplicateName: (e) => `two points are called “${str(e.detail)}”`,
  UnknownPoint: (e) => `${str(e.path)} names “${str(e.detail)}”, which is not one of its points`,
  UnknownMoveType: (e) => `${str(e.path)} is “${str(e.detail)}”; a move is MoveJ, MoveL or Wait`,
  BadDuration: (e) => `${str(e.path)} is ${num(e.value)} s; a duration must be positive and at most ${num(e.limit)} s`,
  TooMany: (e) => `${str(e.path)} has ${num(e.value)} entries, more than the ${num(e.limit)} allowed`,
  NoMoves: () => 'it has no moves',
  NotUnicode: (e) => `${str(e.path)} is not valid Unicode text (it holds half of a UTF-16 surrogate pair)`,
  BadJoints: (e, p) => `${str(e.path)} is ${Number.isFinite(e.value) ? angle(e.value, p) : nonFinite(e.value)}; a joint angle must be finite and within ±${angle(e.limit, p)}`,
};
/** The module's type names ("array of 6 numbers", "array of 1 to 12 numbers") in words. */
const typeName = (detail) => {
  const count = /^array of ([0-9]+(?: to [0-9]+)?) numbers$/.exec(String(detail));
  return count ? `a list of ${count[1]} numbers` : TYPES[detail] ?? str(detail);
};
const TYPES = {
  object: 'an object', array: 'a list', string: 'text', number: 'a number',
};

const BODIES = {
  floor: 'the floor',
  pedestal: 'the pedestal',
  link1: 'the waist (link 1)',
  link2: 'the upper arm (link 2)',
  link3: 'the forearm (link 3)',
  link4: 'the wrist roll (link 4)',
  link5: 'the wrist bend (link 5)',
  link6: 'the flange (link 6)',
};

/** A body of selfCollisions and Collision ("link3", "pedestal", …) in words. */
const body = (name) => {
  // Another arm's links are numbered (the PUMA560's names would be wrong for them), as are links past six.
  const m = /^link(\d{1,2})$/.exec(name);
  if (Object.hasOwn(BODIES, name) && (arm.paper || !m)) return BODIES[name];
  if (!m) throw new Error(`no words for ${name}`);
  return `link ${m[1]}`;
};

const SINGULARITY = {
  Wrist: 'the wrist singularity (joints 4 and 6 aligned)',
  Elbow: 'the elbow singularity (arm stretched or folded)',
  Shoulder: 'the shoulder singularity (wrist centre over the waist axis)',
};

const REACH = {
  TooFar: 'farther from the shoulder than the stretched arm reaches',
  TooClose: 'closer to the shoulder than the folded arm allows',
  InsideShoulderOffset: 'inside the circle swept by the shoulder offset around the waist axis',
};

/** Singular's and ConfigChange's jumps: "J4 would jump by 180.0° and J6 by −180.0°". */
const jumps = (list, p) => {
  const each = list.map((j, i) => `${i === 0 ? `J${int(j.joint)} would jump` : `J${int(j.joint)}`} by ${angle(j.by, p)}`);
  return each.length > 1 ? `${each.slice(0, -1).join(', ')} and ${each.at(-1)}` : each[0];
};

const errors = {
  // the page's own errors (goal.js, host.js, programLink.js)
  BadGoal: (e) => (e.problem === 'BadTolerance'
    ? 'A tolerance needs a position and an angle, both positive'
    : 'A goal needs a pose (T, or x, y, z with roll, pitch, yaw) or six joint angles'),
  BadMessage: (e) => `The message was refused: ${e.message}`,
  // host.js run: `problem` is the first problem's kind, `message` its words
  NotRunnable: (e) => (e.problem === 'NoProgram' ? 'There is no program to run' : `The program cannot run: ${e.message}`),
  BadLink: () => 'The program in the link is damaged (it may have been cut off when it was copied)',
  WrongLength: (e) => (e.expected !== undefined
    ? `${e.what} needs ${int(e.expected)} values, but has ${e.length}`
    : `${e.what} needs a multiple of ${int(e.multiple)} values, at most ${int(e.max)}, but has ${e.length}`),
  NotFinite: (e) => `${e.what}: value ${e.index} is ${nonFinite(e.value)}; every value must be a finite number`,
  OutOfLimits: (e, p) => (typeof e.current === 'number'
    ? `J${e.joint} would reach ${angle(e.value, p, 2, 4)}, beyond its limit ${angle(nearLimit(e), p)}; it is at ${angle(e.current, p, 2, 4)}`
    : `J${e.joint} at ${angle(e.value, p, 2, 4)} is outside its limits ${angle(e.min, p)} … ${angle(e.max, p)}`),
  Unreachable: (e, p) => {
    if (!Object.hasOwn(REACH, e.reason)) throw new Error(`no text for ${e.reason}`);
    return `The target is out of reach: the wrist centre is ${REACH[e.reason]}; it is ${length(e.by, p)} outside the workspace`;
  },
  NoSuchConfiguration: (e) => `No inverse-kinematics solution has configuration “${e.config}” for this target`,
  BadConfiguration: (e) =>
    `Configuration “${e.given}” not understood: use l/r (shoulder left/right), u/d (elbow up/down) `
    + 'and n/f (wrist no flip/flipped), e.g. “lun”',
  UnknownPose: (e) => `There is no pose named “${e.pose}”; the known poses are ${e.known.join(', ')}`,
  UnknownModel: (e) => `There is no bundled arm named “${e.model}”; the bundled arms are ${e.known.join(', ')}`,
  BadJointIndex: (e) => `There is no joint ${e.index}: the joints are numbered 1 to ${int(e.dof)}`,
  NotSolved: (e) => `No joint values inside the limits reach this target: the numeric inverse kinematics tried ${int(e.seeds)} starting points`,
  Json: (e) => `The robot model’s JSON could not be read: ${e.detail}`,
  InvalidModel: (e, p) => `The robot model is not valid: ${problem(e, p)}`,
  InvalidTime: (e, p) => `The times are not usable: ${problem(e, p)}`,
  NotATransform: (e, p) => `That matrix is not a rigid-body transform: ${problem(e, p)}`,
  UnsupportedGeometry: (e, p) => `Closed-form inverse kinematics needs a PUMA-type arm: ${problem(e, p)}`,
  OutOfRange: (e) => `${e.what}: value ${e.index} is ${num(e.value)}, larger than the ${num(e.limit)} allowed`,
  BadRpyOrder: (e) => `Roll-pitch-yaw order “${e.given}” not understood: use “zyx” or “xyz”`,
  BadLanguage: (e) => `There is no script language “${e.given}”; the known languages are ${e.known.join(', ')}`,
  WrongType: (e) => `${e.what} must be ${e.expected}, not ${e.got}`,
  Unreadable: (e) => `${e.what} could not be read`,
  TooLong: (e) => `${e.what} is longer than ${e.max} characters`,
  NotUnicode: (e) => `${e.what} is not valid Unicode text (it holds half of a UTF-16 surrogate pair)`,
  UnknownPart: (e) => `The 3D view has no part called “${e.part}”`,
  Canvas: () => 'This browser gave no 2D drawing context for the 3D view',
  WrongThis: (e) => `${e.what} must be a ${e.className}`,
  Freed: (e) => `${e.what} has been freed and cannot be used any more`,
  BadJogFrame: (e) => `Jog frame “${e.given}” not understood: use “world” or “tool”`,
  Singular: (e, p) => {
    if (!Object.hasOwn(SINGULARITY, e.singularity)) throw new Error(`no text for ${e.singularity}`);
    return e.jumps.length > 0
      ? `${SINGULARITY[e.singularity]} is in the way: to keep the configuration, ${jumps(e.jumps, p)} at once`
      : `The motion meets ${SINGULARITY[e.singularity]}, where the configuration is undecided`;
  },
  ConfigChange: (e, p) => `This needs configuration “${e.to}”, but the arm is in “${e.from}”; a straight-line motion cannot change configuration`
    + (e.jumps.length > 0 ? `, and to keep it, ${jumps(e.jumps, p)} at once` : ''),
  TooFast: (e, p) => `J${int(e.joint)}: peak ${angle(Math.abs(e.value), p)}/s over the limit ${angle(e.limit, p)}/s; `
    + (Number.isFinite(e.minDuration) ? `make this move at least ${secondsUp(e.minDuration)} s` : 'with that limit this joint may not move'),
  Collision: (e, p) => `${body(e.b)} would hit ${body(e.a)}: they would overlap by ${length(Math.max(0, -e.distance), p)}`,
  InvalidProgram: (e, p) => {
    if (!Object.hasOwn(PROGRAM, e.problem)) throw new Error(`no text for ${e.problem}`);
    return `The program is not valid: ${PROGRAM[e.problem](e, p)}`;
  },
};

const text = {
  // exercises (exercise.js, goal.js) and links (link.js, url.js)
  'exercise.title': 'Exercise',
  'exercise.none': 'No goal. Set one at the pose the student must reach, move the arm to the start, then share the exercise.',
  'exercise.setPose': 'Goal = this pose',
  'exercise.setPoseTitle': 'Make the tool pose as it is now the goal (the goal frame is drawn)',
  'exercise.setJoints': 'Goal = these joints',
  'exercise.setJointsTitle': 'Make the joint angles as they are now the goal (the goal arm is drawn too)',
  'exercise.clear': 'Clear goal',
  'exercise.tolerance': 'Reached within',
  'exercise.tolPosLabel': 'Position tolerance',
  'exercise.tolAngLabel': 'Orientation tolerance',
  'exercise.badTol': 'A tolerance needs two positive numbers; kept the one before.',
  'exercise.lock': 'Lock joints',
  'exercise.lockTitle': ({ joint }) => `Lock J${joint}: the student cannot move it`,
  'exercise.lockedReason': ({ joint }) => `J${joint} is locked in this exercise`,
  'exercise.lockedRefused': ({ joint }) => `Not applied: J${joint} is locked in this exercise.`,
  'exercise.copyLink': 'Copy link',
  'exercise.copyLinkTitle': 'Copy a link to this page as it is now: pose, units, exercise and program',
  'exercise.share': 'Share as exercise',
  'exercise.shareTitle': 'Copy a link to an embeddable exercise that starts at this pose with this goal',
  'exercise.linkLabel': 'Link',
  'exercise.copied': 'Link copied.',
  'exercise.sharedCopied': 'Exercise link copied: paste it as the src of an iframe of 640 × 480 in the course page.',
  'exercise.copyFailed': 'The browser did not allow copying; the link is selected in the box, press Ctrl+C.',
  'exercise.reached': ({ pos, ang }) => `Goal reached: ${pos} and ${ang} away.`,
  'exercise.away': ({ pos, ang, tolPos, tolAng }) => `Goal: ${pos} and ${ang} away; reach it within ${tolPos} and ${tolAng}.`,
  'exercise.reachedShort': '✓ Goal reached',
  'exercise.awayShort': ({ pos, ang }) => `Goal: ${pos} · ${ang} away`,
  'joints.locked': ({ joint }) => `J${joint} is locked in this exercise`,
  'url.badLength': ({ given }) => `Ignored length=${given}: use length=m or length=mm.`,
  'url.dhIgnored': ({ detail }) => `Ignored the DH table in the link (dh=): ${detail}`,
  'url.badModel': ({ given, known }) => `Ignored model=${given}: use one of ${known.join(', ')}.`,
  'url.twoGoals': 'Ignored goal= and goalq=: a link gives the goal one way, as a pose or as joints.',
  'url.badSix': ({ name, given, count }) => `Ignored ${name}=${given}: expected ${count === 6 ? 'six' : count} numbers.`,
  'url.badTol': ({ given }) => `Ignored tol=${given}: expected two positive numbers, position and angle; using 5 mm and 2°.`,
  'url.badLock': ({ given, dof }) => `Ignored lock=${given}: expected joint numbers from 1 to ${dof}.`,
  'url.badOrigin': ({ given }) => `Ignored origin=${given}: expected an origin such as https://course.example; the host page cannot drive this pendant.`,
  'url.goalRefused': ({ detail }) => `Ignored the link's goal: ${detail}`,
  'url.programIgnored': ({ detail }) => `Ignored the link's program: ${detail}`,
  'error.unknown': 'Something went wrong',


  // the page (index.html, main.js, the language switch)
  'page.title': 'PUMA560 teach pendant',
  'page.description': 'Drive a simulated PUMA560 arm in the browser: joint sliders, forward and inverse kinematics, and the A→B trajectory of the paper, computed in Rust/WebAssembly.',
  'page.subtitle': 'Modified DH model of the paper’s Table 1 · kinematics in Rust/WebAssembly',
  'page.settings': 'Display settings',
  'page.model': 'Model',
  'page.angles': 'Angles',
  'page.lengths': 'Lengths',
  'page.loading': 'Loading the kinematics module…',
  'page.loadFailedJs': 'Could not load the kinematics module (pkg/puma560.js)',
  'page.loadFailedWasm': 'Could not load the kinematics module (puma560_bg.wasm)',
  'page.loadFailedScripts': 'Could not load the page scripts',
  'page.startFailed': 'The teach pendant failed to start',
  'list.sep': ', ',
  'unit.deg': 'degrees',
  'unit.rad': 'radians',

  // the page's link (?q=, ?unit=, ?embed=, ?lang=)
  'url.badUnit': ({ given }) => `Ignored unit=${given}: use unit=deg or unit=rad; reading q in degrees.`,
  'url.qNotNumber': ({ given, bad, unit }) => `Ignored q=${given}: “${bad}” is not a number. Expected six comma-separated joint angles in ${unit}; showing the default pose.`,
  'url.qCount': ({ given, count, dof }) => `Ignored q=${given}: expected ${dof === 6 ? 'six' : dof} joint values, got ${count}; showing the default pose.`,
  'url.badEmbed': ({ given }) => `Ignored embed=${given}: use embed=1.`,
  'url.badLang': ({ given, known }) => `Ignored lang=${given}: use ${known.join(' or ')}.`,
  // layout.js: ?panels= (the names are the URL's own words)
  'layout.unknownPanels': ({ given, known }) => `Ignored in panels=: ${given.map((g) => `“${g}”`).join(', ')}; the parts are ${known}.`,
  'layout.noPanels': ({ given, known }) => `Ignored panels=${given}: it names none of ${known}; showing the default parts.`,

  // 3D view
  'view.label': '3D view',
  'view.canvasLabel': '3D view of the arm. Drag the tool, its axis handles or rings to move the tool, a link to turn its joint; drag empty space to orbit, right-drag or shift-drag to pan, wheel or pinch to zoom; arrow keys orbit, plus and minus zoom.',
  'view.reset': 'Reset view',
  'view.resetTitle': 'Reset view (double-click the view)',
  'view.hint': 'drag the tool or a link: move the arm · empty space: orbit · right/shift-drag: pan · wheel: zoom',
  'view.hintTouch': 'drag the tool or a link: move the arm · one finger on empty space: orbit · two-finger drag: pan · pinch: zoom',
  'drag.stopped': ({ reason }) => `Drag stopped: ${reason}`,
  'drag.jointLimit': ({ joint }) => `J${joint} is at its limit`,
  'view.options': 'View options',
  'view.jointAxes': 'Joint axes',
  'view.trail': 'Tip path',
  'view.shadow': 'Shadow',
  'view.toolFrame': 'Tool frame',
  'view.singularities': 'Singularities',
  'view.workspace': 'Workspace',
  'workspace.outsideBy': ({ distance }) => `The target is outside the workspace by ${distance}.`,
  'view.labels': 'Labels',
  // the labels the view draws beside joints 5, 3 and 1 near a singularity ("wrist 3.2°")
  'view.singularityNames': ['wrist', 'elbow', 'shoulder'],

  // named poses and models (web/presets.js)
  'presets.groupLabel': 'Named poses',
  'presets.paper': 'paper',
  'presets.label.qz': 'Zero',
  'presets.label.qr': 'Ready',
  'presets.label.qs': 'Stretched',
  'presets.label.qn': 'Nominal',
  'presets.desc': {
    qA: 'paper pose A: all joints zero, forearm pointing down',
    qB: 'paper pose B: arm stretched horizontally along +y',
    qz: 'zero: all joints zero (same as qA)',
    qr: 'ready: arm straight up',
    qs: 'stretched: arm straight out along +x',
    qn: 'nominal: away from every singularity',
  },
  'presets.poseLabel': ({ name, desc }) => `Pose ${name}: ${desc}`,
  'presets.model.used': 'Table 1 (limits we use)',
  'presets.model.printed': 'Table 1 as printed',
  'presets.model.toolbox': ({ name, n }) => `${name} (${n} joints)`,
  'presets.model.edited': ({ name, n }) => `Edited table: ${name} (${n} joints)`,
  'presets.group.paper': 'The paper’s PUMA560',
  'presets.group.toolbox': 'Robotics Toolbox models',
  'presets.outside': ({ name, model, list }) => `${name} is outside the limits of “${model}”: ${list}.`,
  'presets.switchedClamped': ({ model, list }) => `Switched to “${model}”: the pose was outside its limits, ${list}.`,
  'presets.switched': ({ model }) => `Switched to “${model}”.`,

  // The DH chain panel (chain.js)
  'chain.title': 'The DH chain',
  'chain.modified': 'modified DH (Craig)',
  'chain.standard': 'standard DH',
  'chain.eqModified': 'Equation (1): Aᵢ = Rot(x, αᵢ₋₁) Trans(x, aᵢ₋₁) Rot(z, θᵢ) Trans(z, dᵢ).',
  'chain.eqStandard': 'In standard DH: Aᵢ = Rot(z, θᵢ) Trans(z, dᵢ) Trans(x, aᵢ) Rot(x, αᵢ).',
  'chain.allFrames': 'Show every link frame',
  'chain.note': 'Each link’s transform at the current joint values, and their product from the base: ⁰Tₙ = A₁A₂…Aₙ, the tool pose T (times the model’s tool transform, when it has one). Point at a link to see its frames in the view.',
  'chain.link': ({ i }) => `Link ${i}`,
  'chain.revolute': 'revolute',
  'chain.prismatic': 'prismatic',
  'chain.offset': 'offset',
  'chain.aLabel': ({ i }) => `Link transform A${i}, 4 by 4, row by row`,
  'chain.tLabel': ({ i }) => `Frame ${i} in frame 0, 4 by 4, row by row`,

  // The editable DH table (dhEditor.js)
  'dh.convention': 'Convention',
  'dh.addJoint': '+ joint',
  'dh.removeJoint': '− joint',
  'dh.undo': 'Undo',
  'dh.resetTable1': 'Reset to Table 1',
  'dh.resetPrinted': 'Table 1 as printed',
  'dh.copyPython': 'Copy as Python (DHRobot)',
  'dh.copyMatlab': 'Copy as MATLAB (SerialLink)',
  'dh.kind': 'joint',
  'dh.editOffset': 'offset',
  'dh.min': 'min',
  'dh.max': 'max',
  'dh.cellLabel': ({ i, param }) => `Link ${i}, ${param}`,
  'dh.needsNumber': 'A limit needs a number.',
  'dh.notNumber': ({ text }) => `“${text}” is not a number.`,
  'dh.noClipboard': 'the browser gives this page no clipboard',
  'dh.copied': ({ language }) => `The table is on the clipboard as ${language} code for the Robotics Toolbox.`,
  // DH table
  'dh.title': 'DH parameters',
  'dh.subtitle': 'modified DH (Craig), paper Table 1',
  'dh.offset': 'θ offset',
  'dh.limits': 'limits',
  'dh.errataHead': 'Errata.',
  'dh.errata1': 'The paper prints joint 3’s limits as −45…225°, which exclude its own pose B, so we use −225…45° (pick “Table 1 as printed” to see the difference); its A',
  'dh.errata2': ' shows 0.1491 where Table 1 has d',
  'dh.errata3': ' = 0, and qB is printed without a comma: it is [π/2, 0, −π/2, 0, 0, 0].',

  // notices
  'notice.dismiss': 'Dismiss notice',
  'notices.label': 'Notices',

  // the page's link (?q=)
  'url.clamped': ({ list }) => `The pose in the link was outside the joint limits: ${list}.`,

  // joints panel
  'joints.title': 'Joints',
  'joints.notices': 'Joint notices',
  'joints.names': ['waist', 'shoulder', 'elbow', 'wrist roll', 'wrist bend', 'wrist twist'],
  'joints.clamped': ({ joint, limit, bound }) => `J${joint} clamped to ${limit} (its ${bound === 'min' ? 'lower' : 'upper'} limit)`,
  'joints.notNumber': ({ joint, typed, kept }) =>
    `J${joint}: ${typed === '' ? 'an empty box' : `“${typed}”`} is not a number; kept ${kept}.`,
  'joints.boxLabel': ({ joint, name, unit }) => `J${joint} ${name} value in ${unit}`,
  'joints.sliderLabel': ({ joint, name, unit }) => `J${joint} ${name} (${unit})`,
  'joints.stopped': ({ joint, reason }) => `J${joint} stopped at contact: ${reason}.`,
  'joints.clampedNotice': ({ list }) => `${list}.`,

  // the joint panel's collision line (web/joints.js), from robot.selfCollisions: the bodies by
  // their module names, distances already in the page's length unit
  'collision.bodies': {
    floor: 'the floor', pedestal: 'the pedestal', link1: 'waist (link 1)', link2: 'upper arm (link 2)',
    link3: 'forearm (link 3)', link4: 'wrist (link 4)', link5: 'wrist (link 5)', link6: 'flange (link 6)',
  },
  'collision.contact': ({ a, b, depth }) => `${b} hits ${a} (${depth} deep)`,
  'collision.near': ({ a, b, gap }) => `${b} is ${gap} from ${a}`,
  'collision.more': ({ n }) => `${n} more`,
  'collision.inContact': ({ list }) => `Collision: ${list.join('; ')}.`,
  'collision.nearOnly': ({ list }) => `Close to a collision: ${list.join('; ')}.`,

  // jog panel (web/jog.js): amounts arrive formatted in the page's units ("10 mm", "0.175 rad")
  'jog.title': 'Jog',
  'jog.subtitle': 'tool and joints',
  'jog.modeLabel': 'Jog mode',
  'jog.mode.step': 'Step',
  'jog.mode.hold': 'Hold',
  'jog.mode.stepTitle': 'Step: each click or key press moves one increment',
  'jog.mode.holdTitle': 'Hold: jogs continuously while a button or key is held, at the speed × override',
  'jog.frameLabel': 'Frame',
  'jog.frame.world': 'World',
  'jog.frame.tool': 'Tool',
  'jog.frame.worldTitle': 'World frame: x, y, z move the tool point along the world (base) axes; roll, pitch, yaw turn the tool about world-parallel x, y, z axes through the tool point',
  'jog.frame.toolTitle': 'Tool frame: x, y, z move along the tool’s own axes; roll, pitch, yaw turn it about its own x, y, z axes (T · Trans · Rot)',
  'jog.frameName.world': 'world',
  'jog.frameName.tool': 'tool',
  'jog.incrementLabel': 'Increment',
  'jog.incrementTitle': ({ length, angle }) => `Increment: ${length} along an axis, ${angle} about an axis or at a joint`,
  'jog.overrideLabel': 'Speed override',
  'jog.overrideTitle': 'Scales the hold-to-jog speed, 1 to 100 %',
  'jog.overrideValue': ({ percent }) => `${percent} %`,
  'jog.speed': ({ linear, angular }) => `${linear} · ${angular}`,
  'jog.cartTitle.world': 'Tool · world axes',
  'jog.cartTitle.tool': 'Tool · tool axes',
  'jog.jointsTitle': 'Joints',
  'jog.axis.x': 'x',
  'jog.axis.y': 'y',
  'jog.axis.z': 'z',
  'jog.axis.roll': 'roll',
  'jog.axis.pitch': 'pitch',
  'jog.axis.yaw': 'yaw',
  'jog.jointName': ({ joint }) => `J${joint}`,
  'jog.axisMoveTitle': ({ axis, frame }) => `${axis}: along the ${frame} frame’s ${axis} axis`,
  'jog.axisTurnTitle': ({ axis, about, frame }) => `${axis}: rotation about the ${frame} frame’s ${about} axis, through the tool point`,
  'jog.buttonLabel': ({ move, key }) => (key ? `Jog ${move} (key ${key})` : `Jog ${move}`),
  'jog.tipMoveStep': ({ move, amount, axis, frame, key }) => `${move}: move the tool point ${amount} along ${axis} of the ${frame} frame (key ${key})`,
  'jog.tipMoveHold': ({ move, rate, axis, frame, key }) => `${move}: move the tool point along ${axis} of the ${frame} frame at ${rate} while held (key ${key})`,
  'jog.tipTurnStep': ({ move, amount, sign, about, frame, key }) => `${move}: turn the tool ${amount} about ${sign}${about} of the ${frame} frame, through the tool point (key ${key})`,
  'jog.tipTurnHold': ({ move, rate, sign, about, frame, key }) => `${move}: turn the tool about ${sign}${about} of the ${frame} frame, through the tool point, at ${rate} while held (key ${key})`,
  'jog.tipJointStep': ({ move, joint, amount }) => `${move}: turn joint ${joint} by ${amount}`,
  'jog.tipJointHold': ({ move, joint, rate }) => `${move}: turn joint ${joint} at ${rate} while held`,
  'jog.keyPair': ({ plus, minus, axis }) => `${plus}/${minus} ±${axis}`,
  'jog.keysLegend': ({ list }) => `Keys, unless a text box, list or slider has the focus: ${list}. In Hold mode, hold the key; Esc stops.`,
  'jog.stopped': ({ move, reason }) => `Jog ${move} stopped. ${reason}`,
  'jog.jointLimit': ({ move, joint, bound, limit }) => `Jog ${move} stopped: J${joint} is at its ${bound === 'min' ? 'lower' : 'upper'} limit, ${limit}.`,
  'jog.failed': ({ move }) => `Jog ${move} failed; see the notice below.`,
  'jog.noticesLabel': 'Jog notices',

  // readout
  'readout.title': 'Tool pose',
  'readout.subtitle': ({ n }) => `frame ${n} in frame 0`,
  'readout.orientAs': 'Orientation as',
  'readout.optEul': 'ZYZ Euler',
  'readout.optNoa': 'n, o, a vectors',
  'readout.position': 'Position',
  'readout.orientation': 'Orientation',
  'readout.vectors': 'Orientation vectors',
  'readout.axis': 'axis',
  'readout.copy': 'Copy',
  'readout.manipulability': 'Manipulability',
  'readout.singularities': 'Singularities',
  'readout.notices': 'Tool pose notices',
  'readout.rpyLabels': ['roll', 'pitch', 'yaw'],
  'readout.orient.rpy-zyx': 'RPY, zyx order: R = Rz(yaw)·Ry(pitch)·Rx(roll)',
  'readout.orient.rpy-xyz': 'RPY, xyz order: R = Rx(yaw)·Ry(pitch)·Rz(roll)',
  'readout.orient.eul': 'ZYZ Euler: R = Rz(φ)·Ry(θ)·Rz(ψ)',
  'readout.orient.noa': 'columns of R: normal, orientation (sliding), approach',
  'readout.sing.wrist': 'Wrist',
  'readout.sing.elbow': 'Elbow',
  'readout.sing.shoulder': 'Shoulder',
  'readout.near': 'near',
  'readout.clear': 'clear',
  'readout.chipLabel': ({ name, word, detail }) => `${name} ${word}: ${detail}`,
  'readout.chipNear': ({ which, why }) => `Near the ${which} singularity. ${why}`,
  'readout.chipClear': ({ which, why }) => `Clear of the ${which} singularity. ${why}`,
  'readout.wristDetail': ({ angle, near }) => `θ5 is ${angle} from a singularity${near ? ' (q4, q6 aligned)' : ''}`,
  'readout.elbowDetail': ({ angle }) => `${angle} from stretched/folded`,
  'readout.shoulderDetail': ({ distance }) => `wrist centre ${distance} from the shoulder plane`,
  'readout.why.wrist': 'At θ5 = 0 or ±180° the axes of J4 and J6 line up: only q4 + q6 (or q4 − q6) is determined, and the '
    + 'wrist loses one direction of rotation. The number is |θ5| from the nearer of those angles.',
  'readout.why.elbow': 'With the forearm stretched out along the upper arm, or folded back onto it, the wrist centre is on the '
    + 'boundary of the workspace and cannot move along the arm; elbow up and elbow down meet there. '
    + 'The number is the elbow angle from the nearer of the two.',
  'readout.why.shoulder': 'When the wrist centre is in the shoulder plane (the vertical plane through the J1 axis along the '
    + 'shoulder offset), shoulder left and shoulder right meet and J1 cannot move the wrist centre '
    + 'sideways. The number is the wrist centre\u2019s horizontal distance from that plane (not from the J1 axis).',
  'readout.copied': 'Copied T (full precision, one row per line) to the clipboard.',
  'readout.copyRefused': 'The browser refused clipboard access: the matrix is selected, press Ctrl+C (⌘C) to copy it.',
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
  'traj.title': 'Trajectory A → B',
  'traj.subtitle': 'paper step 5',
  'traj.paper': 'Paper A→B',
  'traj.fromCurrent': 'From current pose',
  'traj.duration': 'Duration',
  'traj.step': 'Step',
  'traj.samples': 'Samples',
  'traj.optColon': '0:step:T (MATLAB)',
  'traj.optExact': 'ending exactly at T',
  'traj.profileLabel': 'Profile',
  'traj.profile.quintic': 'quintic (jtraj)',
  'traj.profile.trapezoidal': 'trapezoidal (mtraj)',
  'traj.play': 'Play',
  'traj.pause': 'Pause',
  'traj.stop': 'Stop',
  'traj.scrubLabel': 'Trajectory sample',
  'traj.figure5': 'Figure 5',
  'traj.figure6': 'Figure 6',
  'traj.figure7': 'Figure 7',
  'traj.exportCsv': 'Export CSV',
  'traj.fig8': 'Figure 8, the tip path, is drawn in the 3D view. Click a plot to jump to that sample.',
  'traj.notices': 'Trajectory notices',
  'traj.summaryColon': ({ n, step, duration, profile, arrives, short }) =>
    `${n} samples at MATLAB's 0:${step}:${duration}, ${profile}; the arm arrives at B at t = ${arrives} s${short
      ? ` — the colon range stops short of ${duration} s, and the toolbox scales the motion to max(t)` : ''}.`,
  'traj.summaryExact': ({ n, step, duration, profile, arrives, lastStep }) =>
    `${n} samples ending exactly at T = ${duration} s (every ${step} s${lastStep ? `, the last step ${lastStep} s` : ''}), ${profile}; the arm arrives at B at t = ${arrives} s.`,
  'traj.poseOption': ({ name, label, hint }) => `${name} — ${label}${hint ? ` (${hint})` : ''}`,
  'traj.captured': 'captured pose',
  'traj.capturedAt': ({ end }) => `captured pose (${end})`,
  'traj.setToCurrent': ({ end }) => `${end} set to the current pose.`,
  'transport.approach': ({ t, of }) => `Approaching the start from where the arm is: t = ${t} s of ${of} s`,
  'transport.refused': ({ reason }) => `The arm cannot move there from where it is: ${reason}`,
  'traj.time': ({ t, of, k, n }) => `t = ${t} s of ${of} s · sample ${k} of ${n}`,
  'traj.exported': ({ n, file }) => `Exported ${n} samples as ${file} (SI units: s, rad, rad/s, rad/s², m).`,
  'traj.outside': ({ count, n, from, joints }) =>
    `${count} of ${n} samples (from t = ${from} s) are outside the joint limits of this model at ${joints}; the arm stops at the limit there.`,
  'traj.durationPositive': 'Duration must be a positive number of seconds.',
  'traj.stepPositive': 'Step must be a positive number of seconds.',
  'traj.stepTooLong': 'Step must not be longer than the duration.',
  'traj.tooMany': ({ max }) => `That is more than ${max} samples; use a longer step.`,
  'traj.planFailed': ({ detail }) => `Could not plan the motion: ${detail}`,

  // inverse kinematics
  'ik.title': 'Inverse kinematics',
  'ik.subtitle': 'paper step 4',
  'ik.modeLabel': 'Target given as',
  'ik.modeFields': 'Position + RPY',
  'ik.modeMatrix': '4×4 matrix',
  'ik.field.x': 'x',
  'ik.field.y': 'y',
  'ik.field.z': 'z',
  'ik.field.roll': 'roll',
  'ik.field.pitch': 'pitch',
  'ik.field.yaw': 'yaw',
  'ik.rpyNote': 'RPY in zyx order, as in the readout: R = Rz(yaw)·Ry(pitch)·Rx(roll).',
  'ik.matrixLabel': 'T, 16 numbers row by row (spaces, commas, semicolons or brackets)',
  'ik.useCurrent': 'Use current pose',
  'ik.solve': 'Solve',
  'ik.ghost': 'Show target and solutions',
  'ik.ghostOutside': ({ config, joints }) => `Solution “${config}” is outside the limits (${joints}); it cannot be applied.`,
  'ik.configuration': 'Configuration',
  'ik.apply': 'Apply',
  'ik.valuesIn': 'Joint values in',
  'ik.valuesNote': '. Every listed solution reproduces the target T.',
  'ik.notices': 'Inverse kinematics notices',
  'ik.numericLabel': 'found by the numerical solver (this arm has no closed form)',
  'ik.configWords': { l: 'shoulder left', r: 'shoulder right', u: 'elbow up', d: 'elbow down', n: 'no flip', f: 'wrist flipped' },
  'ik.matrixNotNumber': ({ bad }) => `The matrix has “${bad}”, which is not a number.`,
  'ik.matrixCount': ({ count }) => `A 4×4 T needs 16 numbers (row by row); this has ${count}.`,
  'ik.fieldNotNumber': ({ field, typed }) => `${field}: “${typed || 'empty'}” is not a number.`,
  'ik.wristNoteNoFlip': 'q5 ≈ 0: only q4 + q6 is determined; q4 was kept at the current value.',
  'ik.wristNoteFlip': 'q5 ≈ 0: only q4 + q6 is determined; this is the flipped wrist, so q4 is the current value + 180°.',
  'ik.inLimits': 'in limits',
  'ik.outside': ({ joints }) => `outside: ${joints}`,
  'ik.outsideTitle': ({ joints }) => `Outside the joint limits at ${joints}`,
  'ik.wristSingular': 'wrist singular',
  'ik.current': 'current',
  'ik.applyLabel': ({ n, config, label }) => `Apply solution ${n}, ${config}: ${label}`,
  'ik.solved': ({ count, inside }) => `${count} solution${count === 1 ? '' : 's'}, ${inside} inside the joint limits (nearest the current pose first).`,
  'ik.solvedAgain': ({ model }) => `Solved again for “${model}”: `,
  'ik.ghostsCleared': 'The arm has moved since: the ghost arms are hidden until you solve again.',
  'ik.applyClamped': ({ list }) => `That solution is outside the limits of this model: ${list}.`,
  'ik.notTransformHint': 'Rotation entries need about 7 significant digits; or type x, y, z and RPY instead.',

  // taught points (web/points.js, web/programStore.js)
  'points.title': 'Taught points',
  'points.subtitle': 'poses to build a program from',
  'points.teach': 'Teach',
  'points.teachTitle': 'Record the current joint angles as the next point (P1, P2, …)',
  'points.addPaper': 'Add qA, qB',
  'points.addPaperTitle': 'Add the paper’s poses A and B as points',
  'points.addedPaper': ({ names }) => `Added ${names.join(' and ')}.`,
  'points.empty': 'No points yet: move the arm, then press Teach.',
  'points.listLabel': 'Taught points',
  'points.notices': 'Taught point notices',
  'points.nameLabel': ({ index }) => `Name of point ${index}`,
  'points.taught': ({ name }) => `Taught ${name} at the current pose.`,
  'points.renamed': ({ from, to }) => `Renamed ${from} to ${to}.`,
  'points.deleted': ({ name }) => `Deleted ${name}.`,
  'points.deletedStart': ({ name, start }) => `Deleted ${name}; the program now starts at ${start}.`,
  'points.nameEmpty': 'A point needs a name of at least one character.',
  'points.nameTooLong': ({ max }) => `A point name may have at most ${max} characters.`,
  'points.nameTaken': ({ name }) => `There is already a point called “${name}”; names must be unique.`,
  'points.tooMany': ({ max }) => `A program may have at most ${max} points.`,
  'points.inUse': ({ name, moves }) =>
    `${name} is the target of move${moves.length > 1 ? 's' : ''} ${moves.join(', ')}; change or delete ${moves.length > 1 ? 'those moves' : 'that move'} first.`,
  'points.configTitle': ({ config }) => {
    const words = { l: 'shoulder left', r: 'shoulder right', u: 'elbow up', d: 'elbow down', n: 'wrist not flipped', f: 'wrist flipped' };
    return `Configuration ${config}: ${[...config].map((c) => words[c] ?? c).join(', ')}`;
  },
  'points.inLimits': 'in limits',
  'points.inLimitsTitle': 'Every joint is inside the limits of this model.',
  'points.outside': ({ joints }) => `outside: ${joints.map((j) => `J${j}`).join(', ')}`,
  'points.outsideTitle': ({ joints }) =>
    `${joints.map((j) => `J${j}`).join(', ')} ${joints.length > 1 ? 'are' : 'is'} outside the limits of this model; the arm cannot reach this point.`,
  'points.singWrist': 'wrist',
  'points.singElbow': 'elbow',
  'points.singShoulder': 'shoulder',
  'points.near': ({ list }) => `near ${list.join(', ')}`,
  'points.nearTitle': ({ list }) => `Near the ${list.join(', ')} singularit${list.length > 1 ? 'ies' : 'y'}: a straight-line move through here may fail.`,
  'points.clear': 'clear',
  'points.clearTitle': 'Clear of the wrist, elbow and shoulder singularities.',
  'points.goTo': 'Go to',
  'points.goToTitle': () => 'Move the arm to this point: a joint move (MoveJ) from the current pose at the program’s speed, checked and played like a program',
  'points.goToBlocked': ({ name, reason }) => `The arm cannot go to ${name} from here: ${reason}`,
  'points.goToLabel': ({ name }) => `Go to ${name}`,
  'points.up': ({ name }) => `Move ${name} up`,
  'points.down': ({ name }) => `Move ${name} down`,
  'points.delete': ({ name }) => `Delete ${name}`,
  'points.alreadyThere': ({ name }) => `The arm is already at ${name}.`,
  'points.goToOutside': ({ name, list }) => `${name} is outside the limits of this model (${list}); the arm stops at the limit.`,

  // program (web/program.js, programRun.js, programFiles.js, programStorage.js)
  'program.title': 'Program',
  'program.subtitle': 'moves between the taught points',
  'program.start': 'Start at',
  'program.noPoints': 'no points',
  'program.listLabel': 'Moves',
  'program.notices': 'Program notices',
  'program.empty': 'No moves yet: add a MoveJ, a MoveL or a Wait.',
  'program.addLabel': 'Add a move',
  'program.addMoveJ': '+ MoveJ',
  'program.addMoveJTitle': 'Add a joint move (quintic jtraj) to a point',
  'program.addMoveL': '+ MoveL',
  'program.addMoveLTitle': 'Add a straight-line move of the tool to a point',
  'program.addWait': '+ Wait',
  'program.addWaitTitle': 'Add a pause where the arm is',
  'program.needPoint': 'Teach a point first.',
  'program.tooMany': ({ max }) => `A program may have at most ${max} moves.`,
  'program.typeMoveJ': 'MoveJ',
  'program.typeMoveL': 'MoveL',
  'program.typeWait': 'Wait',
  'program.typeLabel': ({ move }) => `Type of move ${move}`,
  'program.targetLabel': ({ move }) => `Target point of move ${move}`,
  'program.durationLabel': ({ move }) => `Duration of move ${move} in seconds`,
  'program.hold': 'hold',
  'program.seconds': 's',
  'program.up': ({ move }) => `Move move ${move} up`,
  'program.down': ({ move }) => `Move move ${move} down`,
  'program.delete': ({ move }) => `Delete move ${move}`,
  'program.badDuration': ({ move, typed, min, max }) =>
    `Move ${move}: ${typed === '' ? 'an empty box' : `“${typed}”`} is not a duration; use ${min} to ${max} s.`,
  'program.check': 'Check',
  'program.checkTitle': 'Plan the program and find every problem before it runs; after this, each edit is checked again',
  'program.speed': ({ unit }) => `Joint speed limit (${unit})`,
  'program.speedOff': 'off',
  'program.badSpeed': ({ typed }) => `“${typed}” is not a speed; type a positive number, or leave the box empty to check no speeds.`,
  'program.nothingToCheck': 'There is nothing to check: teach points and add moves first.',
  'program.statusEmpty': 'Add moves, then Check.',
  'program.statusUnchecked': 'Not checked: press Check before it can run.',
  'program.statusChecking': 'Checking…',
  'program.statusOk': ({ count, total }) => `Checked: ${count} move${count === 1 ? '' : 's'}, ${total} s, no problems. Ready to run.`,
  'program.statusWarn': ({ warnings, count, total }) =>
    `Checked: ${count} move${count === 1 ? '' : 's'}, ${total} s, ${warnings} warning${warnings === 1 ? '' : 's'}. It can run.`,
  'program.statusBad': ({ errors, moves, count }) =>
    `Checked: ${errors} error${errors === 1 ? '' : 's'}${moves > 0 ? ` in ${moves} of ${count} moves` : ''}. Fix ${errors === 1 ? 'it' : 'them'} before it can run.`,
  'program.moveOk': 'ok',
  'program.at': ({ t }) => `at t = ${t} s`,
  'program.jump': 'Show',
  'program.jumpLabel': ({ t }) => `Show the arm at t = ${t} s`,
  'program.jumpedClamped': ({ t, list }) => `At t = ${t} s the plan leaves the limits; the arm is shown at the limit (${list}).`,
  'program.otherRobot': ({ program, robot }) => `This program was taught on ${program}, and the pendant drives ${robot}: choose ${program} in the model list first.`,
  'program.more': ({ n }) => `${n} more problem${n === 1 ? '' : 's'}`,
  'program.run': 'Run',
  'program.pause': 'Pause',
  'program.runNeedsMoves': 'Add moves first.',
  'program.runNeedsCheck': 'Check the program; it runs once it has no errors.',
  'program.step': 'Step',
  'program.stepTitle': 'Play to the end of the current move',
  'program.stop': 'Stop',
  'program.stopTitle': 'Stop and go back to the start',
  'program.speedFactor': 'Playback speed',
  'program.loop': 'Loop',
  'program.scrubLabel': 'Program time',
  'program.approach': ({ to, duration }) => `MoveJ from where the arm is to ${to}, ${duration} s (the approach a run makes first)`,
  'program.time': ({ t, of, move, moves }) => `t = ${t} s of ${of} s · move ${move} of ${moves}`,
  'program.goToTime': ({ name, t, of }) => `Going to ${name}: t = ${t} s of ${of} s`,
  'program.figure': ({ n }) => `Figure ${n}`,
  'program.fig5': 'Joint positions',
  'program.fig6': 'Joint velocities',
  'program.fig7': 'Tip position',
  'program.fig8': 'Dashed lines mark where one move ends and the next begins. Figure 8, the tip path, is drawn in the 3D view. Click a plot to show the arm at that time.',
  'program.export': 'Export',
  'program.exportTitle': 'Download the points and moves as a program file (.json)',
  'program.exported': ({ file, points, moves }) => `Exported ${points} point${points === 1 ? '' : 's'} and ${moves} move${moves === 1 ? '' : 's'} as ${file}.`,
  'program.import': 'Import…',
  'program.importTitle': 'Read a program file (.json); it replaces the current points and moves',
  'program.imported': ({ file, points, moves }) => `Imported ${file}: ${points} point${points === 1 ? '' : 's'}, ${moves} move${moves === 1 ? '' : 's'}.`,
  'program.importFailed': ({ file, detail }) => `Could not import ${file}, nothing was changed: ${detail}`,
  'program.importTooBig': ({ file, max }) => `Could not import ${file}: it is larger than ${max} MB.`,
  'program.exportPython': 'Export as Python',
  'program.exportMatlab': 'Export as MATLAB',
  'program.scriptTitle': 'Download a Robotics Toolbox script that computes the same motion',
  'program.exportedScript': ({ file }) => `Exported ${file}.`,
  'program.scriptFailed': ({ detail }) => `Could not write the script: ${detail}`,
  'program.clear': 'Clear',
  'program.clearConfirm': 'Clear all? Click again',
  'program.cleared': 'Cleared the points and the program.',
  'program.restoreIgnored': ({ detail }) => `The program saved in this browser could not be read and was ignored: ${detail}`,
  'program.storageUnavailable': ({ detail }) => `This browser does not let the page keep the program (${detail}); export it to keep it.`,
  'program.saveFailed': ({ detail }) => `The program could not be saved in this browser (${detail}); export it to keep it.`,
  'program.framedNotSaved': 'In a course page the program stays in this frame and is not saved in this browser: export it to keep it.',
};

export default { lang: 'en', errors, text };
