// programToScript, in Node against the built module (web/pkg/puma560.js):
// the Python script it writes, run with roboticstoolbox-python, computes the
// samples of robot.planProgram to 1e-6 (every sample, every joint); the
// MATLAB script has every point and move; point and robot names, which are
// user text, stay inside their string literals in both languages; an unknown
// language is BadLanguage and a malformed program planProgram's own error.
//
// The Python runs need an interpreter that can `import roboticstoolbox`:
// PUMA_PYTHON names one (it must work: a PUMA_PYTHON that cannot import the
// toolbox fails the test), else `python3` is used when it can. Without one
// the comparisons are skipped, saying so; everything else still runs.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { throwsKind } from './support/errors.mjs';
import { findToolbox, findPython } from './support/toolbox.mjs';

const root = new URL('../', import.meta.url);
const api = await import(new URL('web/pkg/puma560.js', root).href);
await api.default({
  module_or_path: readFileSync(fileURLToPath(new URL('web/pkg/puma560_bg.wasm', root))),
});
const { Robot } = api;
const { programToScript, SCRIPT_LANGUAGES } = await import(new URL('web/pkg/script.js', root).href);

const TOLERANCE = 1e-6;
const QB = [Math.PI / 2, 0, -Math.PI / 2, 0, 0, 0];

const program = (points, start, moves) => ({
  format: 'puma-pendant-program', version: 1, robot: 'puma560', points, start, moves,
});

/** The example: MoveJ, MoveL back (wrist-singular at both ends), Wait. */
const example = () => program(
  [{ name: 'P1', q: [0, 0, 0, 0, 0, 0] }, { name: 'P2', q: [1.5708, 0, -1.5708, 0, 0, 0] }],
  'P1',
  [{ type: 'MoveJ', to: 'P2', duration: 1.96 },
    { type: 'MoveL', to: 'P1', duration: 2.5 },
    { type: 'Wait', duration: 0.5 }],
);

/** Three MoveL between Waits, away from singularities; durations not multiples of dt. */
const threeLines = () => program(
  [{ name: 'home', q: [0, -0.785, -0.5236, 0, 0.785, 0] },
    { name: 'a', q: [0.5, -0.6, -0.8, 0.3, 0.9, -0.2] },
    { name: 'b', q: [-0.4, -0.9, -0.3, -0.5, 0.6, 0.4] }],
  'home',
  [{ type: 'MoveL', to: 'a', duration: 1.5 }, { type: 'Wait', duration: 0.25 },
    { type: 'MoveL', to: 'b', duration: 2 }, { type: 'Wait', duration: 0.3 },
    { type: 'MoveL', to: 'home', duration: 1.234 }],
);

/** The paper's run: qA → qB by jtraj, MATLAB's t = 0:0.056:2 (36 samples, the last at 1.96 s). */
const paper = () => program(
  [{ name: 'qA', q: [0, 0, 0, 0, 0, 0] }, { name: 'qB', q: QB }],
  'qA',
  [{ type: 'MoveJ', to: 'qB', duration: 1.96 }],
);

/** A MoveL that starts on the wrist singularity and crosses it, and one in the flipped wrist. */
const wrist = () => program(
  [{ name: 'a', q: [0.3, -0.6, -0.7, 0.5, 0, 0.2] },
    { name: 'b', q: [-0.2, -0.8, -0.5, 0.5, 0, 0.7] },
    { name: 'c', q: [0.1, -0.6, -0.7, 0.5, -0.6, 0.2] },
    { name: 'd', q: [-0.3, -0.9, -0.4, 0.2, -0.4, -0.5] }],
  'a',
  [{ type: 'MoveL', to: 'b', duration: 1 }, { type: 'MoveJ', to: 'c', duration: 0.005 },
    { type: 'MoveL', to: 'd', duration: 1.7 }],
);

/**
 * MoveL past joint 5's limit in the flipped wrist, from a random program: the numerical IK
 * returns q5 a turn away from the closed form's, whose wrist must still read "flipped".
 */
const wristBeyond = () => program(
  [{ name: 'p0', q: [1.7589, -1.5132, -2.6429, 1.3919, -1.1225, -2.9757] },
    { name: 'p1', q: [-0.5485, -0.9501, -0.5478, -0.756, 0.1924, 0.6874] },
    { name: 'p2', q: [0.1895, -2.7, -1.5888, 0.0868, -0.8446, 1.0676] }],
  'p0',
  [{ type: 'Wait', duration: 0.4908 }, { type: 'Wait', duration: 0.8877 },
    { type: 'MoveL', to: 'p2', duration: 0.3472 }, { type: 'MoveL', to: 'p1', duration: 0.4536 },
    { type: 'Wait', duration: 1.2237 }],
);

/** Point names no string literal may let out. */
const HOSTILE = [
  "'); system('rm -rf /",
  '"]; import os; os.system("rm -rf /"); x = ["',
  'it\'s a "quote" \\ and a backslash\\',
  'line one\nline two % not a comment\r\n# nor this',
  '%{ block\n%}',
  'tab\there, nul \u0000, bell \u0007, del \u007f',
  'é漢😀 \u2028\u2029\u0085 ${x} `tick`',
  "''",
];

const hostile = () => program(
  HOSTILE.map((name, i) => ({ name, q: [0.1 * i, -0.6, -0.7, 0.2, 0.5, 0.1 * i] })),
  HOSTILE[0],
  [...HOSTILE.slice(1).map((to, i) => ({ type: i % 2 ? 'MoveL' : 'MoveJ', to, duration: 0.2 })),
    { type: 'Wait', duration: 0.1 }],
);

/** Table 1 with joint offsets, a rotated base and a tool: the script must rebuild all of them. */
function customRobot() {
  const model = JSON.parse(Robot.puma560().toJson());
  const offsets = [0.1, -0.2, 0.15, 0.3, 0.25, -0.4];
  model.name = 'custom "robot"\nwith offsets';
  model.links.forEach((l, i) => { l.offset = offsets[i]; });
  model.links[1].qlim = [-4, 1];
  model.links[2].qlim = [-4, 1];
  model.links[4].qlim = [-2, 1.5];
  model.links[5].d = 0.05;
  model.base = [[0, -1, 0, 0.1], [1, 0, 0, 0.2], [0, 0, 1, 0.6], [0, 0, 0, 1]];
  model.tool = [[1, 0, 0, 0], [0, 0, -1, 0.02], [0, 1, 0, 0.1], [0, 0, 0, 1]];
  return Robot.fromJson(JSON.stringify(model));
}

/** The classic PUMA 560 in standard DH (twists of the other sign: every later joint's sign flips). */
function standardRobot() {
  const l = (alpha, a, d, qlim) => ({ alpha, a, d, offset: 0, qlim });
  return Robot.fromJson(JSON.stringify({
    name: 'PUMA 560, standard DH',
    convention: 'standard',
    links: [l(Math.PI / 2, 0, 0.6718, [-2.79, 2.79]), l(0, 0.4318, 0, [-3.93, 0.79]),
      l(-Math.PI / 2, 0.0203, 0.15005, [-3.93, 3.93]), l(Math.PI / 2, 0, 0.4318, [-1.92, 2.97]),
      l(-Math.PI / 2, 0, 0, [-1.75, 1.75]), l(0, 0, 0, [-4.64, 4.64])],
  }));
}

/**
 * A program of a bundled arm the pendant solves numerically: from the zoo fixture's first pose
 * a MoveJ to its second and back, then a short MoveL away (each joint moved by `step`) and back,
 * and a Wait (the MoveL last: a redundant arm ends a line in joints of its own choosing).
 */
const onArm = (name, step) => () => {
  const zoo = JSON.parse(readFileSync(fileURLToPath(new URL('fixtures/dh-zoo.json', import.meta.url)), 'utf8'));
  const [first, second] = zoo.models[name].cases;
  const near = first.q.map((v) => v + step);
  return program(
    [{ name: 'P1', q: first.q }, { name: 'P2', q: near }, { name: 'P3', q: second.q }],
    'P1',
    [{ type: 'MoveJ', to: 'P3', duration: 1 }, { type: 'MoveJ', to: 'P1', duration: 0.8 },
      { type: 'MoveL', to: 'P2', duration: 0.6 }, { type: 'MoveL', to: 'P1', duration: 0.5 },
      { type: 'Wait', duration: 0.2 }],
  );
};

/** The cases compared with planProgram: [name, program, dt, robot maker]. */
const CASES = [
  ['the issue\u2019s example (MoveJ, MoveL, Wait)', example, 0.01, () => Robot.puma560()],
  ['three MoveL with Waits', threeLines, 0.01, () => Robot.puma560()],
  ['the paper\u2019s run, MoveJ qA\u2192qB in 1.96 s, dt 0.056', paper, 0.056, () => Robot.puma560()],
  ['MoveL on and across the wrist singularity, and in the flipped wrist', wrist, 0.013, () => Robot.puma560()],
  ['MoveL past joint 5\u2019s limit in the flipped wrist', wristBeyond, 0.0118, () => Robot.puma560()],
  ['hostile point names', hostile, 0.01, () => Robot.puma560()],
  ['the example on a robot with offsets, base and tool', example, 0.01, customRobot],
  ['three MoveL on a standard-DH PUMA', threeLines, 0.02, standardRobot],
  ['MoveL on the UR5, solved numerically', onArm('ur5', 0.05), 0.02, () => Robot.model('ur5')],
  ['MoveL on the Stanford arm (a prismatic joint)', onArm('stanford', 0.03), 0.02, () => Robot.model('stanford')],
  ['MoveL on the Panda (seven joints: the same tool poses)', onArm('panda', 0.04), 0.02, () => Robot.model('panda')],
  ['MoveL on the three-joint planar arm (fewer than six joints)', onArm('planar3', 0.05), 0.02, () => Robot.model('planar3')],
  ['MoveL on the five-joint AL5D', onArm('al5d', 0.03), 0.02, () => Robot.model('al5d')],
];

// ---------------------------------------------------------------------------
// Python

const TOOLBOX = findToolbox();
const PYTHON = findPython();
const work = mkdtempSync(join(tmpdir(), 'program-script-'));
process.on('exit', () => rmSync(work, { recursive: true, force: true }));

let scripts = 0;
/** Runs a Python script; its stdout. */
function runPython(python, script, args = []) {
  const file = join(work, `script${scripts++}.py`);
  writeFileSync(file, script);
  const r = spawnSync(python, [file, ...args], { encoding: 'utf8', timeout: 600_000, maxBuffer: 1 << 28 });
  assert.equal(r.status, 0, `the script failed:\n${r.stderr}`);
  return r.stdout;
}

// ---------------------------------------------------------------------------
// Reading the literals back: each script line is printable ASCII, and each
// name's literal, read by the language's own rules, is the name.

/** Python: a "…" literal at `at` (the escapes pythonString writes); its value and end. */
function readPython(src, at) {
  assert.equal(src[at], '"', `a Python string at ${src.slice(at, at + 20)}`);
  let value = '';
  let i = at + 1;
  for (;;) {
    const c = src[i];
    assert.ok(c !== undefined && c !== '\n', 'the literal ends on its line');
    if (c === '"') return { value, end: i + 1 };
    if (c !== '\\') {
      value += c;
      i += 1;
      continue;
    }
    const e = src[i + 1];
    const hexLength = { x: 2, u: 4, U: 8 }[e];
    if (hexLength) {
      const cp = parseInt(src.slice(i + 2, i + 2 + hexLength), 16);
      value += cp >= 0xd800 && cp < 0xe000 ? String.fromCharCode(cp) : String.fromCodePoint(cp);
      i += 2 + hexLength;
    } else {
      assert.ok(e === '"' || e === '\\', `escape \\${e}`);
      value += e;
      i += 2;
    }
  }
}

/** MATLAB: a '…' literal or [part, …] of '…' and char(N); its value and end. */
function readMatlab(src, at) {
  const quoted = (i) => {
    assert.equal(src[i], "'");
    let value = '';
    let j = i + 1;
    for (;;) {
      assert.ok(src[j] !== undefined && src[j] !== '\n', 'the literal ends on its line');
      if (src[j] === "'" && src[j + 1] === "'") { value += "'"; j += 2; continue; }
      if (src[j] === "'") return { value, end: j + 1 };
      value += src[j];
      j += 1;
    }
  };
  const part = (i) => {
    if (src[i] === "'") return quoted(i);
    const m = /^char\((\d+)\)/.exec(src.slice(i));
    assert.ok(m, `a char(N) at ${src.slice(i, i + 20)}`);
    return { value: String.fromCharCode(Number(m[1])), end: i + m[0].length };
  };
  if (src[at] === "'") return quoted(at);
  assert.equal(src[at], '[');
  let value = '';
  let i = at + 1;
  for (;;) {
    const p = part(i);
    value += p.value;
    i = p.end;
    if (src[i] === ']') return { value, end: i + 1 };
    assert.equal(src.slice(i, i + 2), ', ');
    i += 2;
  }
}

/** Every literal that follows `prefix` in `script`, read by `reader`, with the text after it. */
function literalsAfter(script, prefix, reader) {
  const out = [];
  for (let at = script.indexOf(prefix); at >= 0; at = script.indexOf(prefix, at + 1)) {
    const { value, end } = reader(script, at + prefix.length);
    out.push({ value, rest: script.slice(end, script.indexOf('\n', end)) });
  }
  return out;
}

function assertPrintableAscii(script, what) {
  script.split('\n').forEach((line, i) => {
    assert.match(line, /^[\x20-\x7e]*$/, `${what} line ${i + 1} is printable ASCII: ${JSON.stringify(line)}`);
  });
}

/** Names the moves go to, in order. */
const targets = (p) => p.moves.filter((m) => m.type !== 'Wait').map((m) => m.to);

function checkPythonLiterals(script, p) {
  assertPrintableAscii(script, 'Python');
  const dict = script.slice(script.indexOf('\npoints = {\n'), script.indexOf('\n}\n', script.indexOf('\npoints = {\n')) + 1);
  const points = literalsAfter(dict, '\n    "', (s, at) => readPython(s, at - 1));
  assert.deepEqual(points.map((x) => x.value), p.points.map((x) => x.name), 'the points dict, by name');
  for (const x of points) assert.match(x.rest, /^: np\.array\(\[[-+.0-9e, ]+\]\),$/);
  const moves = literalsAfter(script, '(points[', readPython);
  assert.deepEqual(moves.map((x) => x.value), targets(p), 'each move\u2019s point');
  for (const x of moves) assert.match(x.rest, /^\], [.0-9e+-]+\)$/);
  assert.deepEqual(literalsAfter(script, '\nq = [points[', readPython).map((x) => x.value), [p.start]);
}

function checkMatlabLiterals(script, p) {
  assertPrintableAscii(script, 'MATLAB');
  const points = literalsAfter(script, "points(end+1) = struct('name', ", readMatlab);
  assert.deepEqual(points.map((x) => x.value), p.points.map((x) => x.name), 'the points struct, by name');
  for (const x of points) assert.match(x.rest, /^, 'q', \[[-+.0-9e ]+\]\);$/);
  const moves = literalsAfter(script, '(t, q, point(points, ', readMatlab)
    .concat(literalsAfter(script, '(robot, t, q, point(points, ', readMatlab));
  assert.deepEqual(moves.map((x) => x.value).sort(), targets(p).sort(), 'each move\u2019s point');
  for (const x of moves) assert.match(x.rest, /^\), [.0-9e+-]+, dt(, wrist)?\);$/);
  assert.deepEqual(literalsAfter(script, '\nq = point(points, ', readMatlab).map((x) => x.value), [p.start]);
}

// ---------------------------------------------------------------------------

for (const [name, make, dt, makeRobot] of CASES) {
  test(`Python: ${name} matches planProgram to ${TOLERANCE}`, (t) => {
    const robot = makeRobot();
    const p = make();
    const script = programToScript(p, 'python', { robot, dt });
    assert.deepEqual(p, make(), 'the program is not changed');
    checkPythonLiterals(script, p);
    assert.match(script, /^import roboticstoolbox as rtb$/m);
    assert.match(script, new RegExp(`^DT = ${String(dt).replace('.', '\\.')} `, 'm'));
    assert.equal((script.match(/rtb\.(Revolute|Prismatic)(MDH|DH)\(/g) ?? []).length, robot.dof);
    if (!TOOLBOX.python) {
      robot.free();
      t.skip(`roboticstoolbox-python not installed: ${TOOLBOX.reason}`);
      return;
    }
    const out = JSON.parse(runPython(TOOLBOX.python, script));
    const plan = robot.planProgram(p, { dt });
    const dof = robot.dof;
    robot.free();
    assert.equal(out.t.length, plan.n, 'as many samples');
    assert.equal(out.q.length, plan.n);
    let dtMax = 0;
    let dqMax = 0;
    let worst = 0;
    // An arm of more than six joints reaches each pose along a null space of its own: the
    // toolbox's solver and the pendant's take different joint values for the same tool pose, so
    // there the script must reproduce the tool's poses (to 1e-9), the joints only at the points.
    const redundant = dof > 6;
    const check = redundant ? makeRobot() : null;
    for (let i = 0; i < plan.n; i++) {
      dtMax = Math.max(dtMax, Math.abs(out.t[i] - plan.t[i]));
      assert.equal(out.q[i].length, dof);
      const mine = plan.q.slice(i * dof, (i + 1) * dof);
      if (redundant) {
        const a = check.fkine(out.q[i]);
        const b = check.fkine(mine);
        for (let k = 0; k < 16; k++) assert.ok(Math.abs(a[k] - b[k]) <= 1e-9, `pose at sample ${i}`);
        continue;
      }
      for (let j = 0; j < dof; j++) {
        const d = Math.abs(out.q[i][j] - mine[j]);
        if (!(d <= dqMax)) [dqMax, worst] = [d, i];
      }
    }
    check?.free();
    if (redundant) {
      // Until the first MoveL, the joints themselves: the MoveJs from the points.
      const firstLine = Array.from(plan.move).indexOf(p.moves.findIndex((m) => m.type === 'MoveL'));
      for (let i = 0; i < firstLine; i++) {
        for (let j = 0; j < dof; j++) assert.ok(Math.abs(out.q[i][j] - plan.q[i * dof + j]) <= TOLERANCE, `joint ${j + 1} at sample ${i}`);
      }
    }
    t.diagnostic(`${plan.n} samples; max |t - plan.t| = ${dtMax} s, max |q - plan.q| = ${dqMax} rad `
      + `(roboticstoolbox ${TOOLBOX.version})`);
    assert.ok(dtMax <= TOLERANCE, `t differs by ${dtMax}`);
    assert.ok(dqMax <= TOLERANCE,
      `q differs by ${dqMax} at sample ${worst} (t = ${plan.t[worst]}): ${out.q[worst]} vs ${plan.q.slice(worst * dof, worst * dof + dof)}`);
  });
}

test('Python: the hostile names are the dict keys and subscripts Python itself reads', (t) => {
  if (!PYTHON) {
    t.skip('no python3 to parse the script with');
    return;
  }
  const p = hostile();
  const script = programToScript(p, 'python');
  // Parsed, not run: the names as Python's own parser reads them.
  const reader = String.raw`
import ast, json, sys
tree = ast.parse(open(sys.argv[1], encoding="utf-8").read())
keys, subscripts = [], []
for node in ast.walk(tree):
    if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", None) == "points":
        keys = [ast.literal_eval(k) for k in node.value.keys]
    if isinstance(node, ast.Subscript) and getattr(node.value, "id", None) == "points":
        subscripts.append((node.lineno, ast.literal_eval(node.slice)))
subscripts = [name for _, name in sorted(subscripts, key=lambda x: x[0])]
calls = [n.func.id for n in ast.walk(tree) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)]
print(json.dumps({"keys": keys, "subscripts": subscripts, "system": "system" in calls}))
`;
  const file = join(work, 'hostile.py');
  writeFileSync(file, script);
  const out = JSON.parse(runPython(PYTHON, reader, [file]));
  assert.deepEqual(out.keys, p.points.map((x) => x.name));
  assert.deepEqual(out.subscripts, [p.start, ...targets(p)]);
  assert.equal(out.system, false, 'no name became a call');
});

test('MATLAB: the script builds Table 1 with Link/SerialLink and has every point and move', () => {
  for (const [, make, dt, makeRobot] of CASES) {
    const robot = makeRobot();
    const p = make();
    const script = programToScript(p, 'matlab', { robot, dt });
    const modified = robot.convention === 'modified';
    const kinds = robot.joints().map((j) => j.kind);
    robot.free();
    checkMatlabLiterals(script, p);
    const links = script.match(/^L\(\d+\) = Link\('(revolute', 'd'|prismatic', 'theta'), .*$/gm) ?? [];
    assert.equal(links.length, kinds.length);
    assert.equal(links.filter((l) => l.includes("'prismatic'")).length, kinds.filter((k) => k === 'prismatic').length);
    for (const l of links) {
      assert.match(l, /'a', .*'alpha', .*'offset', .*'qlim', \[/);
      assert.equal(l.includes(", 'modified');"), modified);
    }
    assert.match(script, /^robot = SerialLink\(L, 'name', /m);
    assert.match(script, /^robot\.base = SE3\(\[/m);
    assert.match(script, /^robot\.tool = SE3\(\[/m);
    assert.match(script, new RegExp(`^dt = ${String(dt).replace('.', '\\.')};`, 'm'));
    const count = (re) => (script.match(re) ?? []).length;
    const types = (type) => p.moves.filter((m) => m.type === type).length;
    assert.equal(count(/^\[t, q\] = move_j\(/gm), types('MoveJ'));
    assert.equal(count(/^\[t, q\] = move_l\(/gm), types('MoveL'));
    assert.equal(count(/^\[t, q\] = wait_\(/gm), types('Wait'));
    assert.equal(count(/^% move \d+: (MoveJ|MoveL|Wait) /gm), p.moves.length, 'a comment per move');
    for (const call of ['jtraj(', 'lspb(', 'robot.ikine(', 'robot.jacob0(', 'jsonencode(out)']) {
      assert.ok(script.includes(call), `uses ${call}`);
    }
  }
});

test('MATLAB: hostile names stay in their char literals', () => {
  const script = programToScript(hostile(), 'matlab');
  checkMatlabLiterals(script, hostile());
  // Outside the literals nothing of the names is left: no system( call, no line break.
  const code = script.split('\n').map((line) => line.replace(/'(?:[^']|'')*'/g, "''"));
  assert.ok(!code.some((line) => /system\(/.test(line) && !line.trimStart().startsWith('%')));
  assert.ok(script.includes("'''''"), "a name '' as four quotes in a literal");
});

test('the default robot and dt: Robot.puma560() (Table 1 with the errata), dt 0.01', () => {
  const python = programToScript(example(), 'python');
  assert.match(python, /^DT = 0\.01 /m);
  assert.match(python, /paper's Table 1 \(modified DH, Craig\), with the README's errata/);
  assert.match(python, /qlim=\[-3\.9269908169872414, 0\.7853981633974483\]\),  # joint 3: -225\.0\.\.45\.0 deg/);
  // A Robot as the third argument is the same as { robot }.
  const robot = Robot.puma560AsPrinted();
  const printed = programToScript(example(), 'python', robot);
  assert.equal(printed, programToScript(example(), 'python', { robot }));
  assert.match(printed, /Table 1 exactly as printed/);
  assert.equal(programToScript(JSON.stringify(example()), 'matlab', { robot }), programToScript(example(), 'matlab', robot));
  robot.free();
  assert.deepEqual([...SCRIPT_LANGUAGES], ['python', 'matlab']);
});


test('another language is BadLanguage with what was given and the known ones', () => {
  for (const [language, given] of [['fortran', 'fortran'], ['Python', 'Python'], ['', ''],
    [undefined, 'undefined'], [42, '42'], [{ toString() { throw new Error('no'); } }, 'an object']]) {
    const e = throwsKind(() => programToScript(example(), language), 'BadLanguage');
    assert.equal(e.given, given);
    assert.deepEqual(e.known, ['python', 'matlab']);
  }
});

test('a malformed program is planProgram\u2019s own error, passed through', () => {
  const robot = Robot.puma560();
  const getter = example();
  Object.defineProperty(getter, 'moves', { enumerable: true, get() { throw new Error('boom'); } });
  const cases = [
    '{',
    42,
    null,
    { ...example(), extra: 1 },
    { ...example(), start: 'P7' },
    { ...example(), points: [{ name: 'P1', q: [0, 0, 0] }] },
    { ...example(), moves: [{ type: 'MoveJ', to: 'P9', duration: 1 }] },
    { ...example(), moves: [{ type: 'MoveJ', to: 'P2', duration: 0 }] },
    { ...example(), moves: [{ type: 'Jump', to: 'P2', duration: 1 }] },
    { ...example(), points: [{ name: 'P1', q: [0, 0, 0, 0, 0, 0] }, { name: 'P1', q: [0, 0, 0, 0, 0, 0] }] },
    { ...example(), points: [{ name: '', q: [0, 0, 0, 0, 0, 0] }] },
    getter,
  ];
  for (const p of cases) {
    let expected;
    try {
      robot.planProgram(p);
    } catch (e) {
      expected = e;
    }
    assert.ok(expected, `planProgram refuses case ${cases.indexOf(p)}`);
    for (const language of SCRIPT_LANGUAGES) {
      const e = throwsKind(() => programToScript(p, language, robot), expected.kind);
      assert.equal(e.kind, 'InvalidProgram');
      assert.deepEqual({ ...e, message: e.message }, { ...expected, message: expected.message });
    }
  }
  // The options are planProgram's too: its own error for a bad dt.
  for (const dt of [0, -1, 1e-12, NaN, 'fast']) {
    let expected;
    try {
      robot.planProgram(example(), { dt });
    } catch (e) {
      expected = e;
    }
    const e = throwsKind(() => programToScript(example(), 'python', { robot, dt }), expected.kind);
    assert.equal(e.message, expected.message);
  }
  robot.free();
});

test('a bad third argument is a clean error', () => {
  const freed = Robot.puma560();
  freed.free();
  throwsKind(() => programToScript(example(), 'python', freed), 'Freed');
  throwsKind(() => programToScript(example(), 'python', { robot: freed }), 'Freed');
  throwsKind(() => programToScript(example(), 'python', { robot: {} }), 'WrongThis');
  throwsKind(() => programToScript(example(), 'python', 5), 'WrongType');
  throwsKind(() => programToScript(example(), 'python', { get dt() { throw new Error('x'); } }), 'Unreadable');
  // And the module is fine afterwards.
  assert.equal(Robot.puma560().planProgram(example()).n, 497);
});
