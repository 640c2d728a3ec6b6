// programToScript: a taught program as a script for the Robotics Toolbox,
// so that a student can check the pendant's plan against the toolbox itself
// (Python: roboticstoolbox-python; MATLAB: RTB 10).
//
// The script rebuilds the robot from its model (`robot.toJson()`: DH table,
// offsets, limits, base, tool), defines the program's points by name and
// computes the same samples as `robot.planProgram(program, { dt })`:
//
// - the plan starts at time 0 at the start point; each move's local times
//   are 0, dt, 2·dt, … strictly before its duration D, then D itself (a
//   last step shorter than max(1e-9·D, 1e-9) s is merged into the one before);
//   the local time 0 is the previous move's end and is not repeated;
// - MoveJ: the toolbox's quintic `jtraj` from the previous end to the point,
//   time scaled by D;
// - MoveL: the tool pose by the toolbox's `ctraj` (straight line, shortest-
//   arc quaternion slerp, trapezoidal path fraction with blends of D/3), each
//   sample solved by the toolbox's numerical IK (ikine_LM / ikine) seeded
//   with the previous sample and polished by Newton steps on its jacob0, then
//   put on the branch the planner's step takes: the wrist configuration kept
//   (free on the wrist singularity), q4 kept where only q4 + q6 is
//   determined, each joint shifted by 2π into its limits nearest the
//   previous sample, and at the end joints within 1e-9 of the point snapped
//   to it. The shoulder and elbow stay on the numerical IK's branch, which
//   from the previous sample is the planner's; but after a stretch of the
//   line out of reach (an `Unreachable` problem) the IK may come back on the
//   other arm where the planner keeps its configuration (in random programs
//   every mismatch found was there);
// - Wait: holds the previous end.
//
// It prints one line of JSON, `{"t": [...], "q": [[q1, …, q6], ...]}`.
//
// Every piece of user text (point names, the robot's name) is written as a
// string literal that only contains printable ASCII: quotes, backslashes,
// newlines and anything else are escaped, so no name can end its string or
// its comment line. Every number is written as JS `String(x)` writes it: the
// shortest digits that read back as the same double, in Python and MATLAB
// as in JS (Python's own `repr` prints the results the same way).

import { Robot, readModel, __makeError, __programText } from './puma560_bindings.js';

/** The languages `programToScript` writes. */
export const SCRIPT_LANGUAGES = Object.freeze(['python', 'matlab']);

/** The sample step planProgram uses when none is given, s. */
const DEFAULT_DT = 0.01;

/** The paper's PUMA twists α1…α5 in modified DH (see ik.rs's CANONICAL_TWIST). */
const CANONICAL_TWIST = [-Math.PI / 2, 0, -Math.PI / 2, Math.PI / 2, -Math.PI / 2];

const TAU = 2 * Math.PI;

/** "a number", "an object", "null", … (never runs the value's own code). */
function typeName(value) {
  const t = typeof value;
  if (value === null || t === 'undefined') return String(value);
  if (t === 'object') {
    try {
      return Array.isArray(value) ? 'an array' : 'an object';
    } catch {
      return 'an object';
    }
  }
  return `a ${t}`;
}

/** What was given for the language: the string itself, a primitive's text, else its type. */
function given(value) {
  const t = typeof value;
  if (t === 'string') return value;
  return t === 'number' || t === 'boolean' || t === 'bigint' ? String(value) : typeName(value);
}

/** Reads a property inside try/catch: a throwing getter is an `Unreadable` error. */
function read(obj, key, what) {
  try {
    return obj[key];
  } catch (cause) {
    const err = __makeError('Unreadable', '{what} could not be read', ['what', what]);
    err.cause = cause;
    throw err;
  }
}

/** Whether `value` is a Robot: false, not a throw, for a Proxy whose getPrototypeOf throws. */
function isRobot(value) {
  try {
    return value instanceof Robot;
  } catch {
    return false;
  }
}

/**
 * The third argument: a Robot, or `{ robot, dt }` (both optional), or
 * nothing. Returns `{ robot, dt }`, each read once.
 */
function readOptions(options) {
  if (options === undefined || options === null) return { robot: undefined, dt: undefined };
  if (isRobot(options)) return { robot: options, dt: undefined };
  if (typeof options !== 'object') {
    throw __makeError('WrongType', '{what} must be {expected}, not {got}',
      ['what', 'programToScript options', 'expected', 'a Robot or an object { robot, dt }', 'got', typeName(options)]);
  }
  const robot = read(options, 'robot', 'options.robot');
  const dt = read(options, 'dt', 'options.dt');
  if (robot !== undefined && !isRobot(robot)) {
    throw __makeError('WrongThis', '{what} must be a {className} (made by {className}.…), not another object',
      ['what', 'options.robot of programToScript', 'className', 'Robot']);
  }
  // dt itself is planProgram's to check (and to refuse with its own error).
  return { robot, dt };
}

/**
 * The program as plain data, validated by planProgram. planProgram reads an
 * object through a JSON copy of it, so the script is written from one such
 * copy, and that text is what planProgram checks: whatever getters the
 * caller's object has, the script is made of exactly what was checked, and a
 * refusal is planProgram's own error (`InvalidProgram`, …), unchanged.
 */
function snapshot(program, robot, planOptions) {
  let text = program;
  if (typeof program !== 'string') {
    // The text planProgram itself reads (boundary.js's programText, bounded): a plain
    // JSON.stringify of a Float64Array of 6·10⁶ numbers took 4.4 s.
    text = __programText(program);
    if (text === undefined) {
      // No JSON copy (a cycle, a throwing getter, undefined): planProgram says why.
      robot.planProgram(program, planOptions);
      throw __makeError('Unreadable', '{what} could not be read', ['what', 'program']);
    }
  }
  robot.planProgram(text, planOptions);
  return JSON.parse(text);
}

// ---------------------------------------------------------------------------
// Literals

/** A number as a literal that reads back as the same double. */
function num(x, language) {
  if (Object.is(x, -0)) return language === 'python' ? '-0.0' : '-0';
  const s = String(x);
  if (language === 'python' && /^-?\d+$/.test(s)) return `${s}.0`;
  return s;
}

function hex(n, width) {
  return n.toString(16).padStart(width, '0');
}

/**
 * A Python string literal of `text` in printable ASCII: `"` and `\` escaped,
 * everything outside U+0020…U+007E as \xHH, \uHHHH or \UHHHHHHHH (a lone
 * surrogate as its own \uHHHH, which Python accepts in a str literal).
 */
function pythonString(text) {
  let out = '"';
  for (const ch of text) {
    const cp = ch.codePointAt(0);
    if (ch === '"' || ch === '\\') out += `\\${ch}`;
    else if (cp >= 0x20 && cp <= 0x7e) out += ch;
    else if (cp < 0x100) out += `\\x${hex(cp, 2)}`;
    else if (cp < 0x10000) out += `\\u${hex(cp, 4)}`;
    else out += `\\U${hex(cp, 8)}`;
  }
  return `${out}"`;
}

/**
 * A MATLAB char-array expression of `text` in printable ASCII: runs of
 * printable characters in '…' (a quote doubled), every other UTF-16 code unit
 * as char(N), concatenated in brackets. MATLAB char literals have no escapes,
 * so a newline cannot be written inside one.
 */
function matlabString(text) {
  const parts = [];
  let run = '';
  for (let i = 0; i < text.length; i++) {
    const unit = text.charCodeAt(i);
    if (unit >= 0x20 && unit <= 0x7e) {
      run += unit === 0x27 ? "''" : text[i];
    } else {
      if (run) parts.push(`'${run}'`);
      run = '';
      parts.push(`char(${unit})`);
    }
  }
  if (run || parts.length === 0) parts.push(`'${run}'`);
  return parts.length === 1 ? parts[0] : `[${parts.join(', ')}]`;
}

// ---------------------------------------------------------------------------
// The robot

/** `angle` reduced to (−π, π]. */
function wrapPi(angle) {
  let a = angle % TAU;
  if (a < 0) a += TAU;
  return a > Math.PI ? a - TAU : a;
}

/**
 * The signs and offsets of the pendant's canonical wrist angles,
 * θi = sign_i·(q_i + offset_i) for joints 4, 5, 6 (ik.rs, PumaGeometry::of):
 * a twist that is the canonical one plus π flips the sign of every later
 * joint. The wrist configuration is the sign of θ5; θ4 + θ6 is what the
 * wrist singularity determines.
 */
function wristCanonical(model) {
  const links = model.links;
  const standard = model.convention === 'standard';
  const sign = [1, 1, 1, 1, 1, 1];
  let flipped = false;
  for (let i = 1; i < 6; i++) {
    const alpha = standard ? links[i - 1].alpha : links[i].alpha;
    if (Math.abs(wrapPi(alpha - CANONICAL_TWIST[i - 1] - Math.PI)) < 1e-9) flipped = !flipped;
    sign[i] = flipped ? -1 : 1;
  }
  return {
    sign: sign.slice(3),
    offset: [3, 4, 5].map((i) => links[i].offset ?? 0),
  };
}

/** What the comments call the robot. */
function robotTitle(robot, model) {
  const same = (other) => {
    try {
      return other.toJson() === robot.toJson();
    } finally {
      other.free();
    }
  };
  if (same(Robot.puma560())) {
    return ["the paper's Table 1 (modified DH, Craig), with the README's errata:",
      'd5 = 0 (the printed A5 has 0.1491), joint 3 limits -225..45 deg (printed -45..225)'];
  }
  if (same(Robot.puma560AsPrinted())) {
    return ["the paper's Table 1 exactly as printed (modified DH, Craig), joint 3 limits -45..225 deg"];
  }
  return [`a robot model in ${model.convention} DH`];
}

const deg = (rad) => (rad * 180 / Math.PI).toFixed(1);

// ---------------------------------------------------------------------------
// The robot: its links as the toolbox's constructors (shared by both scripts)

/** The range of a link's limits for a comment: degrees, or metres for a prismatic joint. */
function rangeNote(l) {
  const [lo, hi] = l.qlim;
  return l.kind === 'prismatic' ? `${lo.toFixed(4)}..${hi.toFixed(4)} m` : `${deg(lo)}..${deg(hi)} deg`;
}

/** The links as `rtb.RevoluteDH(…)` / `rtb.PrismaticMDH(…)` lines of a Python list. */
function pythonLinks(model) {
  const n = (x) => num(x, 'python');
  const mdh = model.convention !== 'standard';
  return model.links.map((l, i) => {
    const prismatic = l.kind === 'prismatic';
    const cls = `${prismatic ? 'Prismatic' : 'Revolute'}${mdh ? 'MDH' : 'DH'}`;
    const fixed = prismatic ? `theta=${n(l.theta)}` : `d=${n(l.d)}`;
    const [lo, hi] = l.qlim;
    return `        rtb.${cls}(a=${n(l.a)}, alpha=${n(l.alpha)}, ${fixed}, `
      + `offset=${n(l.offset ?? 0)}, qlim=[${n(lo)}, ${n(hi)}]${l.flip ? ', flip=True' : ''}),  `
      + `# joint ${i + 1}: ${rangeNote(l)}`;
  });
}

/** The links as `L(i) = Link('revolute', …)` lines (RTB 10). */
function matlabLinks(model) {
  const n = (x) => num(x, 'matlab');
  const mdh = model.convention !== 'standard';
  return model.links.map((l, i) => {
    const prismatic = l.kind === 'prismatic';
    const fixed = prismatic ? `'theta', ${n(l.theta)}` : `'d', ${n(l.d)}`;
    const [lo, hi] = l.qlim;
    return `L(${i + 1}) = Link('${prismatic ? 'prismatic' : 'revolute'}', ${fixed}, 'a', ${n(l.a)}, 'alpha', ${n(l.alpha)}, `
      + `'offset', ${n(l.offset ?? 0)}, 'qlim', [${n(lo)} ${n(hi)}]${l.flip ? ", 'flip', true" : ''}${mdh ? ", 'modified'" : ''});  `
      + `% joint ${i + 1}: ${rangeNote(l)}`;
  });
}

/** The comment lines that say what a link's constructor means, in `language`. */
function linkMeaning(model, language) {
  const mdh = model.convention !== 'standard';
  const comment = language === 'python' ? '#' : '%';
  const lines = language === 'python'
    ? [mdh
      ? 'RevoluteMDH(a=a_{i-1}, alpha=alpha_{i-1}, d=d_i): A_i = Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i) Rz(q_i + offset_i).'
      : 'RevoluteDH(a=a_i, alpha=alpha_i, d=d_i): A_i = Rz(q_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i).']
    : [mdh
      ? "Link(..., 'modified'): A_i = Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i) Rz(q_i + offset_i)."
      : 'Link(...): A_i = Rz(q_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i).'];
  if (model.links.some((l) => l.kind === 'prismatic')) lines.push('A prismatic link has theta fixed and d = q_i + offset_i.');
  if (model.links.some((l) => l.flip)) lines.push('A flipped joint turns (or slides) the other way: q_i enters as -q_i.');
  return lines.map((t) => `${comment} ${t}`);
}

// ---------------------------------------------------------------------------
// The program

function describeMove(m, i, str, language) {
  const d = `${num(m.duration, language)} s`;
  switch (m.type) {
    case 'MoveJ': return `move ${i + 1}: MoveJ to ${str(m.to)} in ${d} (quintic jtraj in joint space)`;
    case 'MoveL': return `move ${i + 1}: MoveL to ${str(m.to)} in ${d} (straight line of the tool, ctraj + IK)`;
    case 'Wait': return `move ${i + 1}: Wait ${d} (hold the joints)`;
    // planProgram refuses any other type (UnknownMoveType).
    default: throw new Error(`programToScript cannot write a move of type ${JSON.stringify(m.type)}`);
  }
}

// ---------------------------------------------------------------------------
// Python

/** The Python helpers: the plan's time grid and its MoveL step, as functions. */
const PYTHON_HELPERS = String.raw`
def local_times(duration):
    """A move's own sample times: 0, DT, 2 DT, ... strictly before the duration less a
    remainder of max(1e-9 duration, 1e-9) s, then the duration itself (so a last step
    shorter than that is stretched to end exactly at the duration)."""
    tol = max(1e-9 * duration, 1e-9)
    times = [0.0]
    k = 1.0
    while k * DT < duration - tol:
        times.append(k * DT)
        k += 1.0
    times.append(duration)
    return np.array(times)


def wrap_pi(angle):
    """angle reduced to (-pi, pi]."""
    a = math.fmod(angle, 2 * math.pi)
    if a < 0:
        a += 2 * math.pi
    return a - 2 * math.pi if a > math.pi else a


def into_limits(q, q_ref):
    """Each joint shifted by a multiple of 2 pi into its limits, nearest q_ref where two
    shifts fit (joint 6's +-266 deg); one that no shift brings inside goes nearest its range."""
    out = np.array(q, dtype=float)
    for i, (lo, hi) in enumerate(QLIM):
        if hi - lo < 2 * math.pi and lo <= out[i] <= hi:
            continue
        k_low = -math.floor((out[i] - lo) / (2 * math.pi))
        best = None
        k = k_low
        while out[i] + k * 2 * math.pi <= hi + 1e-12:
            c = min(out[i] + k * 2 * math.pi, hi)
            if best is None or abs(c - q_ref[i]) < abs(best - q_ref[i]):
                best = c
            k += 1
        if best is None:
            base = out[i] + k_low * 2 * math.pi
            best = base if base - hi <= lo + 2 * math.pi - base else base - 2 * math.pi
        out[i] = best
    return out


def wrist_angles(q):
    """The canonical wrist angles theta4, theta5, theta6 of q."""
    return [WRIST_SIGN[k] * (q[3 + k] + WRIST_OFFSET[k]) for k in range(3)]


def with_wrist(q, theta):
    """q with the wrist joints of the canonical angles theta."""
    out = np.array(q, dtype=float)
    for k in range(3):
        out[3 + k] = WRIST_SIGN[k] * theta[k] - WRIST_OFFSET[k]
    return out


def on_wrist_singularity(q):
    """Whether q is on the wrist singularity (|sin theta5| < 1e-9): the wrist group is
    free to change in the step from it."""
    return abs(math.sin(wrist_angles(q)[1])) < 1e-9


def wrist_of(q):
    """The wrist configuration of q: "n" (no flip) when the DH angle q5 + offset5, taken
    in (-pi, pi], is positive, "f" when negative; on the singularity "n" (the branch that
    keeps q4). None for an arm the pendant solves numerically (it has no configurations)."""
    if NUMERIC:
        return None
    if abs(math.sin(wrist_angles(q)[1])) < 1e-10 or math.sin(q[4] + WRIST_OFFSET[1]) > 0:
        return "n"
    return "f"


def pose_error(pose, q):
    """The tool's error at q from pose: translation (m) and small rotation (rad), world frame."""
    T, F = pose.A, robot.fkine(q).A
    R = T[:3, :3] @ F[:3, :3].T
    w = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return np.concatenate([T[:3, 3] - F[:3, 3], w])


def ikine(pose, q_prev):
    """The toolbox's numerical IK (Levenberg-Marquardt) seeded with the previous sample,
    polished by Newton steps on the toolbox's jacob0: LM stops at its tolerance (next to the
    wrist singularity ~1e-9 rad from the exact solution), the Newton steps go on to rounding
    and tell an exact solution from an unreachable pose; None for that (out of reach)."""
    sol = robot.ikine_LM(pose, q0=q_prev, ilimit=500, slimit=1, tol=1e-20, joint_limits=False)
    q = np.array(sol.q, dtype=float)
    for _ in range(30):
        step = np.linalg.lstsq(robot.jacob0(q), pose_error(pose, q), rcond=None)[0]
        q = q + step
        if np.max(np.abs(step)) < 1e-14:
            break
    if np.max(np.abs(pose_error(pose, q))) > 1e-12:
        return None
    return q


def wrist_solutions(q, q_prev):
    """The pose's two solutions on q's arm (shoulder and elbow), one per wrist
    configuration, as (joints, wrist) in the pendant's closed-form order. On the wrist
    singularity (|sin theta5| < 1e-10) only theta4 + theta6 is determined: q4 keeps the
    previous sample's (no-flip) or that plus pi (flip), q6 takes the rest."""
    t4, t5, t6 = wrist_angles(q)
    if abs(math.sin(t5)) < 1e-10:
        keep = wrist_angles(q_prev)[0]
        keep = wrap_pi(keep) if abs(keep) > math.pi else keep
        first = (keep, math.atan2(abs(math.sin(t5)), math.cos(t5)), t4 + t6 - keep)
        labels = ("n", "f")
    else:
        first = (t4, t5, t6)
        labels = ("n", "f") if math.sin(q[4] + WRIST_OFFSET[1]) > 0 else ("f", "n")
    twin = (first[0] + math.pi, -first[1], first[2] + math.pi)
    return [(into_limits(with_wrist(q, first), q_prev), labels[0]),
            (into_limits(with_wrist(q, twin), q_prev), labels[1])]


def step_to(pose, q_prev, wrist):
    """One MoveL sample as the pendant's planner takes it: the solution in the current
    wrist configuration nearest the previous sample (either configuration when the
    previous sample is on the wrist singularity; the other one when it is nearer and on
    the singularity itself). Returns (joints, wrist); an unreachable pose repeats q_prev."""
    q = ikine(pose, q_prev)
    if q is None:
        print(f"warning: a MoveL pose is out of reach; the sample repeats {list(q_prev)}",
              file=sys.stderr)
        return q_prev, wrist
    if NUMERIC:
        # The pendant's numeric IK from the previous sample: the continuous motion.
        return q, wrist
    solutions = wrist_solutions(q, q_prev)
    dist = [float(np.sum((s - q_prev) ** 2)) for s, _ in solutions]
    nearest = min(range(2), key=lambda i: dist[i])
    if on_wrist_singularity(q_prev):
        kept = nearest
    else:
        kept = next(i for i in range(2) if solutions[i][1] == wrist)
        if dist[nearest] < dist[kept] and on_wrist_singularity(solutions[nearest][0]):
            kept = nearest
    return solutions[kept]


def move_j(target, duration):
    """MoveJ: the toolbox's quintic jtraj from the previous end (time scaled by max(t),
    the duration; zero velocity and acceleration at both ends)."""
    times = local_times(duration)
    start = t[-1]
    path = rtb.jtraj(q[-1], target, times).q
    for k in range(1, len(times)):
        t.append(start + times[k])
        q.append(np.array(path[k], dtype=float))


def move_l(target, duration):
    """MoveL: the tool on a straight line by the toolbox's ctraj (trapezoidal path
    fraction with blends of duration/3, position on the line, orientation by shortest-arc
    quaternion slerp), each sample by step_to; the last sample takes the point's own
    value for every joint within 1e-9 rad of it."""
    times = local_times(duration)
    start = t[-1]
    q_prev = q[-1]
    poses = rtb.ctraj(robot.fkine(q_prev), robot.fkine(target), times)
    wrist = wrist_of(q_prev)
    for k in range(1, len(times)):
        q_prev, wrist = step_to(poses[k], q_prev, wrist)
        if k == len(times) - 1:
            q_prev = np.where(np.abs(q_prev - target) < 1e-9, target, q_prev)
        t.append(start + times[k])
        q.append(q_prev)


def wait(duration):
    """Wait: the joints held at the previous end."""
    times = local_times(duration)
    start = t[-1]
    for k in range(1, len(times)):
        t.append(start + times[k])
        q.append(q[-1].copy())
`;

function pythonScript(data, model, title, wrist, dt) {
  const n = (x) => num(x, 'python');
  const vec = (v) => `[${Array.from(v, n).join(', ')}]`;
  const str = pythonString;
  const matrix = (m) => `np.array([${m.map(vec).join(', ')}])`;
  const moves = data.moves;
  const links = pythonLinks(model);
  const calls = moves.flatMap((m, i) => [
    `# ${describeMove(m, i, str, 'python')}`,
    m.type === 'Wait' ? `wait(${n(m.duration)})`
      : `move_${m.type === 'MoveJ' ? 'j' : 'l'}(points[${str(m.to)}], ${n(m.duration)})`,
  ]);
  return [
    '#!/usr/bin/env python3',
    `# A ${wrist === null ? '' : 'PUMA560 '}teach-pendant program (${moves.length} moves) for the Robotics Toolbox for Python.`,
    "# Written by the pendant's programToScript. It computes the samples of the pendant's",
    `# robot.planProgram(program, { dt: ${n(dt)} }) and prints them as one line of JSON:`,
    `#   {"t": [t0, t1, ...], "q": [[q1, ..., q${model.links.length}], ...]}   (s, rad or m)`,
    '# Needs: pip install roboticstoolbox-python (numpy and spatialmath come with it).',
    '',
    'import json',
    'import math',
    'import sys',
    '',
    'import numpy as np',
    'import roboticstoolbox as rtb',
    'from spatialmath import SE3',
    '',
    `# The robot, ${str(model.name)}: ${title[0]}`,
    ...title.slice(1).map((t) => `# ${t}`),
    ...linkMeaning(model, 'python'),
    '# Lengths in m, angles and limits in rad.',
    'robot = rtb.DHRobot(',
    '    [',
    ...links,
    '    ],',
    `    name=${str(model.name)},`,
    ')',
    `robot.base = SE3(${matrix(model.base)}, check=False)`,
    `robot.tool = SE3(${matrix(model.tool)}, check=False)`,
    'QLIM = np.array([link.qlim for link in robot.links])',
    '',
    ...(wrist === null
      ? ["# The pendant solves this arm's MoveL numerically, each sample from the one before.",
        'NUMERIC = True',
        'WRIST_SIGN = [1.0, 1.0, 1.0]',
        'WRIST_OFFSET = [0.0, 0.0, 0.0]']
      : ["# The pendant's closed-form IK labels the wrist by the canonical angles",
        '# theta_i = WRIST_SIGN[k] * (q_i + WRIST_OFFSET[k]) of joints 4, 5, 6 (k = 0, 1, 2).',
        'NUMERIC = False',
        `WRIST_SIGN = ${vec(wrist.sign)}`,
        `WRIST_OFFSET = ${vec(wrist.offset)}`]),
    '',
    `# The taught points, by name: joint values q1..q${model.links.length} (rad, or m for a prismatic joint).`,
    'points = {',
    ...data.points.map((p) => `    ${str(p.name)}: np.array(${vec(p.q)}),`),
    '}',
    '',
    `DT = ${n(dt)}  # sample step, s`,
    '',
    PYTHON_HELPERS,
    '# The plan: samples t (s) and q (rad), starting at time 0 at the start point.',
    't = [0.0]',
    `q = [points[${str(data.start)}].copy()]`,
    '',
    '# The moves, in order.',
    ...calls,
    '',
    '# One line of JSON (repr of each float, so every number reads back exactly).',
    'print(json.dumps({"t": [float(x) for x in t], "q": [[float(x) for x in row] for row in q]}))',
    '',
  ].join('\n');
}

// ---------------------------------------------------------------------------
// MATLAB

/** The MATLAB local functions: the plan's time grid, its moves and its MoveL step. */
const MATLAB_HELPERS = String.raw`
function q = point(points, name)
% The joint angles of the taught point called name.
q = points(find(strcmp({points.name}, name), 1)).q;
end

function times = local_times(duration, dt)
% A move's own sample times: 0, dt, 2 dt, ... strictly before the duration less a remainder
% of max(1e-9 duration, 1e-9) s, then the duration itself (so a last step shorter than that
% is stretched to end exactly at the duration).
tol = max(1e-9 * duration, 1e-9);
times = 0;
k = 1;
while k * dt < duration - tol
    times(end+1) = k * dt; %#ok<AGROW>
    k = k + 1;
end
times(end+1) = duration;
end

function [t, q] = move_j(t, q, target, duration, dt)
% MoveJ: the toolbox's quintic jtraj from the previous end (time scaled by max(t), the
% duration; zero velocity and acceleration at both ends).
times = local_times(duration, dt);
path = jtraj(q(end, :), target, times(:));
t = [t, t(end) + times(2:end)];
q = [q; path(2:end, :)];
end

function [t, q] = move_l(robot, t, q, target, duration, dt, wrist)
% MoveL: the tool on a straight line as the toolbox's ctraj computes it (path fraction by
% the trapezoidal lspb with blends of duration/3, position on the line, orientation by
% quaternion slerp), here with the slerp on the shortest arc as the pendant's and the Python
% toolbox's ctraj take it; each sample by step_to. The last sample is the end pose itself and
% takes the point's own value for every joint within 1e-9 rad of it.
times = local_times(duration, dt);
s = lspb(0, 1, times(:));
T0 = robot.fkine(q(end, :));
T1 = robot.fkine(target);
r0 = UnitQuaternion(T0.R);
r1 = UnitQuaternion(T1.R);
q_prev = q(end, :);
w = wrist_of(q_prev, wrist);
start = t(end);
last = numel(times);
for k = 2:last
    if k == last
        pose = T1;
    else
        r = r0.interp(r1, s(k), 'shortest');
        pose = SE3(rt2tr(r.R, (1 - s(k)) * T0.t + s(k) * T1.t));
    end
    [q_prev, w] = step_to(robot, pose, q_prev, w, wrist);
    if k == last
        near = abs(q_prev - target) < 1e-9;
        q_prev(near) = target(near);
    end
    t(end+1) = start + times(k); %#ok<AGROW>
    q(end+1, :) = q_prev; %#ok<AGROW>
end
end

function [t, q] = wait_(t, q, duration, dt)
% Wait: the joints held at the previous end.
times = local_times(duration, dt);
t = [t, t(end) + times(2:end)];
q = [q; repmat(q(end, :), numel(times) - 1, 1)];
end

function a = wrap_pi(angle)
% angle reduced to (-pi, pi].
a = mod(angle, 2 * pi);
if a > pi
    a = a - 2 * pi;
end
end

function out = into_limits(robot, q, q_ref)
% Each joint shifted by a multiple of 2 pi into its limits, nearest q_ref where two shifts
% fit (joint 6's +-266 deg); one that no shift brings inside goes nearest its range.
out = q;
for i = 1:numel(q)
    lo = robot.qlim(i, 1);
    hi = robot.qlim(i, 2);
    if hi - lo < 2 * pi && lo <= out(i) && out(i) <= hi
        continue
    end
    k_low = -floor((out(i) - lo) / (2 * pi));
    best = NaN;
    k = k_low;
    while out(i) + k * 2 * pi <= hi + 1e-12
        c = min(out(i) + k * 2 * pi, hi);
        if isnan(best) || abs(c - q_ref(i)) < abs(best - q_ref(i))
            best = c;
        end
        k = k + 1;
    end
    if isnan(best)
        base = out(i) + k_low * 2 * pi;
        if base - hi <= lo + 2 * pi - base
            best = base;
        else
            best = base - 2 * pi;
        end
    end
    out(i) = best;
end
end

function th = wrist_angles(q, wrist)
% The canonical wrist angles theta4, theta5, theta6 of q.
th = wrist.sign .* (q(4:6) + wrist.offset);
end

function q = with_wrist(q, th, wrist)
% q with the wrist joints of the canonical angles th.
q(4:6) = wrist.sign .* th - wrist.offset;
end

function yes = on_wrist_singularity(q, wrist)
% Whether q is on the wrist singularity (|sin theta5| < 1e-9): the wrist group is free to
% change in the step from it.
th = wrist_angles(q, wrist);
yes = abs(sin(th(2))) < 1e-9;
end

function w = wrist_of(q, wrist)
% The wrist configuration of q: 'n' (no flip) when the DH angle q5 + offset5, taken in
% (-pi, pi], is positive, 'f' when negative; on the singularity 'n' (the branch that keeps q4).
% '' for an arm the pendant solves numerically (it has no configurations).
if wrist.numeric
    w = '';
    return
end
th = wrist_angles(q, wrist);
if abs(sin(th(2))) < 1e-10 || sin(q(5) + wrist.offset(2)) > 0
    w = 'n';
else
    w = 'f';
end
end

function e = pose_error(robot, pose, q)
% The tool's error at q from pose: translation (m) and small rotation (rad), world frame.
T = pose.T;
F = robot.fkine(q);
F = F.T;
R = T(1:3, 1:3) * F(1:3, 1:3)';
e = [T(1:3, 4) - F(1:3, 4); 0.5 * [R(3, 2) - R(2, 3); R(1, 3) - R(3, 1); R(2, 1) - R(1, 2)]];
end

function q = ikine_exact(robot, pose, q_prev)
% The toolbox's numerical ikine (Levenberg-Marquardt) seeded with the previous sample,
% polished by Newton steps on the toolbox's jacob0: LM stops at its tolerance, the Newton steps
% go on to rounding and tell an exact solution from an unreachable pose; [] for that (out of reach).
% An arm of fewer than six joints: SerialLink.ikine would want a 'mask' of the directions it
% can move; the Newton steps, least squares on the whole pose error, need none.
if robot.n < 6
    q = q_prev;
else
    q = robot.ikine(pose, 'q0', q_prev, 'tol', 1e-12, 'ilimit', 1000, 'quiet');
end
if isempty(q) || any(isnan(q))
    q = q_prev;
end
for it = 1:30
    step = (pinv(robot.jacob0(q)) * pose_error(robot, pose, q))';
    q = q + step;
    if max(abs(step)) < 1e-14
        break
    end
end
if max(abs(pose_error(robot, pose, q))) > 1e-12
    q = [];
end
end

function [sols, labels] = wrist_solutions(robot, q, q_prev, wrist)
% The pose's two solutions on q's arm (shoulder and elbow), one per wrist configuration
% (rows, with labels(k) their wrist), in the pendant's closed-form order. On the wrist
% singularity (|sin theta5| < 1e-10) only theta4 + theta6 is determined: q4 keeps the previous
% sample's (no-flip) or that plus pi (flip), q6 takes the rest.
th = wrist_angles(q, wrist);
if abs(sin(th(2))) < 1e-10
    keep = wrist_angles(q_prev, wrist);
    keep = keep(1);
    if abs(keep) > pi
        keep = wrap_pi(keep);
    end
    first = [keep, atan2(abs(sin(th(2))), cos(th(2))), th(1) + th(3) - keep];
    labels = 'nf';
elseif sin(q(5) + wrist.offset(2)) > 0
    first = th;
    labels = 'nf';
else
    first = th;
    labels = 'fn';
end
twin = [first(1) + pi, -first(2), first(3) + pi];
sols = [into_limits(robot, with_wrist(q, first, wrist), q_prev);
        into_limits(robot, with_wrist(q, twin, wrist), q_prev)];
end

function [q, w] = step_to(robot, pose, q_prev, w, wrist)
% One MoveL sample as the pendant's planner takes it: the solution in the current wrist
% configuration w nearest the previous sample (either configuration when the previous sample
% is on the wrist singularity; the other one when it is nearer and on the singularity itself).
% An unreachable pose repeats q_prev.
q = ikine_exact(robot, pose, q_prev);
if isempty(q)
    warning('a MoveL pose is out of reach; the sample repeats the one before');
    q = q_prev;
    return
end
if wrist.numeric
    % The pendant's numeric IK from the previous sample: the continuous motion.
    return
end
[sols, labels] = wrist_solutions(robot, q, q_prev, wrist);
dist = sum((sols - q_prev) .^ 2, 2);
[~, nearest] = min(dist);
if on_wrist_singularity(q_prev, wrist)
    kept = nearest;
else
    kept = find(labels == w, 1);
    if dist(nearest) < dist(kept) && on_wrist_singularity(sols(nearest, :), wrist)
        kept = nearest;
    end
end
q = sols(kept, :);
w = labels(kept);
end
`;

function matlabScript(data, model, title, wrist, dt) {
  const n = (x) => num(x, 'matlab');
  const vec = (v) => `[${Array.from(v, n).join(' ')}]`;
  const str = matlabString;
  const matrix = (m) => `[${m.map((row) => row.map(n).join(' ')).join('; ')}]`;
  const moves = data.moves;
  const links = matlabLinks(model);
  const calls = moves.flatMap((m, i) => {
    const d = n(m.duration);
    const to = m.type === 'Wait' ? '' : `point(points, ${str(m.to)})`;
    return [
      `% ${describeMove(m, i, str, 'matlab')}`,
      m.type === 'MoveJ' ? `[t, q] = move_j(t, q, ${to}, ${d}, dt);`
        : m.type === 'MoveL' ? `[t, q] = move_l(robot, t, q, ${to}, ${d}, dt, wrist);`
          : `[t, q] = wait_(t, q, ${d}, dt);`,
    ];
  });
  return [
    `% A ${wrist === null ? '' : 'PUMA560 '}teach-pendant program (${moves.length} moves) for the Robotics Toolbox for MATLAB (RTB 10).`,
    "% Written by the pendant's programToScript. It computes the samples of the pendant's",
    `% robot.planProgram(program, { dt: ${n(dt)} }) and prints them as one line of JSON:`,
    `%   {"t": [t0, t1, ...], "q": [[q1, ..., q${model.links.length}], ...]}   (s, rad or m)`,
    '% Run it as a script (R2016b or later: it ends with local functions).',
    '',
    `% The robot, ${str(model.name)}: ${title[0]}`,
    ...title.slice(1).map((t) => `% ${t}`),
    ...linkMeaning(model, 'matlab'),
    '% Lengths in m, angles and limits in rad.',
    'clear L',
    ...links,
    `robot = SerialLink(L, 'name', ${str(model.name)});`,
    `robot.base = SE3(${matrix(model.base)});`,
    `robot.tool = SE3(${matrix(model.tool)});`,
    '',
    ...(wrist === null
      ? ["% The pendant solves this arm's MoveL numerically, each sample from the one before.",
        "wrist = struct('numeric', true, 'sign', [1 1 1], 'offset', [0 0 0]);"]
      : ["% The pendant's closed-form IK labels the wrist by the canonical angles",
        '% theta_i = wrist.sign(k) * (q_i + wrist.offset(k)) of joints 4, 5, 6 (k = 1, 2, 3).',
        `wrist = struct('numeric', false, 'sign', ${vec(wrist.sign)}, 'offset', ${vec(wrist.offset)});`]),
    '',
    `% The taught points, by name: joint values q1..q${model.links.length} (rad, or m for a prismatic joint).`,
    "points = struct('name', {}, 'q', {});",
    ...data.points.map((p) => `points(end+1) = struct('name', ${str(p.name)}, 'q', ${vec(p.q)});`),
    '',
    `dt = ${n(dt)};  % sample step, s`,
    '',
    '% The plan: samples t (s, a row) and q (rad, one row per sample), starting at time 0 at the start point.',
    't = 0;',
    `q = point(points, ${str(data.start)});`,
    '',
    '% The moves, in order.',
    ...calls,
    '',
    '% One line of JSON (jsonencode writes 17 significant digits); the cells keep t an array',
    '% and q an array of rows whatever the number of samples.',
    'out = struct();',
    'out.t = num2cell(t);',
    'out.q = num2cell(q, 2);',
    'disp(jsonencode(out));',
    MATLAB_HELPERS,
  ].join('\n');
}

// ---------------------------------------------------------------------------

/** Throws `BadLanguage` unless `language` is one of SCRIPT_LANGUAGES. */
function checkLanguage(language) {
  if (typeof language !== 'string' || !SCRIPT_LANGUAGES.includes(language)) {
    throw __makeError('BadLanguage', 'there is no script language "{given}"; the known languages are {known}',
      ['given', given(language), 'known', [...SCRIPT_LANGUAGES]]);
  }
}

/**
 * A taught program (`puma-pendant-program` JSON, as an object or as text) as
 * a self-contained Robotics Toolbox script, `language` "python"
 * (roboticstoolbox-python) or "matlab" (RTB 10), that computes the samples
 * of `robot.planProgram(program, { dt })` and prints them as one JSON line
 * `{"t": [...], "q": [[...], ...]}`.
 *
 * The third argument is optional: a Robot (default `Robot.puma560()`), or
 * `{ robot, dt }` (dt: the sample step, s, default 0.01).
 *
 * Throws `BadLanguage` (fields `given`, `known`) for another language, and
 * planProgram's own error (`InvalidProgram`, …) for a program it refuses.
 */
export function programToScript(program, language, options) {
  checkLanguage(language);
  const { robot: theirs, dt } = readOptions(options);
  const robot = theirs ?? Robot.puma560();
  try {
    const data = snapshot(program, robot, dt === undefined ? {} : { dt });
    const model = JSON.parse(robot.toJson());
    const title = robotTitle(robot, model);
    // The closed form's wrist labels, for an arm of the PUMA family; null for a numeric one.
    const wrist = robot.ikSolver === 'closedForm' ? wristCanonical(model) : null;
    const step = dt ?? DEFAULT_DT;
    return language === 'python'
      ? pythonScript(data, model, title, wrist, step)
      : matlabScript(data, model, title, wrist, step);
  } finally {
    if (theirs === undefined) robot.free();
  }
}

/**
 * A robot model (JSON text, or a value of the model's form) of any serial arm as the
 * Robotics Toolbox's code, `language` "python" (`rtb.DHRobot([rtb.RevoluteDH(…),
 * rtb.PrismaticMDH(…), …])`, its base, tool and named configurations) or "matlab" (RTB 10:
 * `SerialLink([Link(…)])`). The model is read and checked by the module (`readModel`) first.
 *
 * Throws `BadLanguage` for another language, and readModel's `Json` / `InvalidModel` (the field
 * named) for a model it refuses.
 */
export function modelToScript(model, language) {
  checkLanguage(language);
  let text = model;
  if (typeof model !== 'string') {
    try {
      text = JSON.stringify(model);
    } catch (cause) {
      const err = __makeError('Unreadable', '{what} could not be read', ['what', 'robot model']);
      err.cause = cause;
      throw err;
    }
  }
  const m = JSON.parse(readModel(text ?? null));
  return language === 'python' ? pythonModel(m) : matlabModel(m);
}

function pythonModel(m) {
  const n = (x) => num(x, 'python');
  const vec = (v) => `[${Array.from(v, n).join(', ')}]`;
  const str = pythonString;
  const matrix = (rows) => `np.array([${rows.map(vec).join(', ')}])`;
  return [
    '#!/usr/bin/env python3',
    `# A robot model for the Robotics Toolbox for Python (${m.links.length} joints, ${m.convention} DH),`,
    "# written by the pendant's modelToScript.",
    '# Needs: pip install roboticstoolbox-python (numpy and spatialmath come with it).',
    '',
    'import numpy as np',
    'import roboticstoolbox as rtb',
    'from spatialmath import SE3',
    '',
    ...linkMeaning(m, 'python'),
    '# Lengths in m, angles and limits in rad (a prismatic joint\'s in m).',
    'robot = rtb.DHRobot(',
    '    [',
    ...pythonLinks(m),
    '    ],',
    `    name=${str(m.name)},`,
    ')',
    `robot.base = SE3(${matrix(m.base)}, check=False)`,
    `robot.tool = SE3(${matrix(m.tool)}, check=False)`,
    ...m.named.map((p) => `robot.addconfiguration(${str(p.name)}, np.array(${vec(p.q)}))`),
    '',
  ].join('\n');
}

function matlabModel(m) {
  const n = (x) => num(x, 'matlab');
  const vec = (v) => `[${Array.from(v, n).join(' ')}]`;
  const str = matlabString;
  const matrix = (rows) => `[${rows.map((row) => row.map(n).join(' ')).join('; ')}]`;
  return [
    `% A robot model for the Robotics Toolbox for MATLAB (RTB 10; ${m.links.length} joints, ${m.convention} DH),`,
    "% written by the pendant's modelToScript.",
    '',
    ...linkMeaning(m, 'matlab'),
    "% Lengths in m, angles and limits in rad (a prismatic joint's in m).",
    'clear L',
    ...matlabLinks(m),
    `robot = SerialLink(L, 'name', ${str(m.name)});`,
    `robot.base = SE3(${matrix(m.base)});`,
    `robot.tool = SE3(${matrix(m.tool)});`,
    '',
    '% The named configurations: joint values (rad, or m).',
    "named = struct('name', {}, 'q', {});",
    ...m.named.map((p) => `named(end+1) = struct('name', ${str(p.name)}, 'q', ${vec(p.q)});`),
    '',
  ].join('\n');
}
