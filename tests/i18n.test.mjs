// The message catalogue and describeError, in Node: every error kind of the
// wasm module has a text in every catalogue, the texts use the page's
// units, and an error without the fields (today's module, or the page's
// own) falls back to its message. The page's modules show errors only
// through describeError.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdir, readFile } from 'node:fs/promises';

import { CATALOGUES, ERROR_FIELDS, describeError, setLanguage, t } from '../web/i18n/index.js';
import en from '../web/i18n/en.js';

/** An Error as the wasm module throws it: name, kind, message and fields. */
function kinematicsError(kind, fields, message = `english ${kind} message`) {
  return Object.assign(new Error(message), { name: 'KinematicsError', kind, ...fields });
}

const DEG = { angle: 'deg', length: 'm' };

test('every catalogue has a text for every error kind and every page string of English', () => {
  for (const [code, cat] of Object.entries(CATALOGUES)) {
    assert.equal(cat.lang, code);
    assert.deepEqual(Object.keys(cat.errors).sort(), Object.keys(ERROR_FIELDS).sort(), `${code} errors`);
    assert.deepEqual(Object.keys(cat.text).sort(), Object.keys(en.text).sort(), `${code} text`);
    // The same shape: a function where English has one, lists of the same length, maps with the same keys.
    for (const [key, value] of Object.entries(en.text)) {
      const other = cat.text[key];
      const shape = (v) => (Array.isArray(v) ? `array ${v.length}` : typeof v === 'object' ? `object ${Object.keys(v).sort()}` : typeof v);
      assert.equal(shape(other), shape(value), `${code} ${key}`);
    }
  }
});

test('in Chinese the errors and page strings are Chinese sentences, in the page’s units', () => {
  try {
    assert.equal(setLanguage('zh'), 'zh');
    const e = kinematicsError('Unreachable', { reason: 'TooFar', by: 1.14159 });
    assert.equal(describeError(e, { angle: 'deg', length: 'mm' }), '目标不可达：腕心离肩部比手臂伸直时所能到达的更远，在工作空间之外 1141.6 mm。');
    const lim = kinematicsError('OutOfLimits', { joint: 3, value: 1.2, min: -225 / 57.29577951308232, max: Math.PI / 4 });
    assert.equal(describeError(lim, DEG), 'J3 为 68.75°，超出其关节限位 −225.0° … 45.0°。');
    assert.equal(describeError(kinematicsError('InvalidProgram', { problem: 'NoMoves', path: '' }), DEG), '程序无效：它没有任何运动指令。');
    // A message the catalogue cannot word still ends as a sentence.
    assert.equal(describeError(new Error('plain'), DEG), 'Plain。');
    assert.equal(t('ik.title'), '逆运动学');
    assert.equal(t('traj.title'), '轨迹 A → B');
    assert.equal(t('points.teach'), '示教');
    assert.equal(t('plots.jointAngle', { unit: '°' }), '关节角 (°)');
    assert.equal(setLanguage('xx'), 'zh', 'an unknown code keeps the language');
  } finally {
    setLanguage('en');
  }
});

test('Unreachable says "by" in the page\u2019s length unit', () => {
  const e = kinematicsError('Unreachable', { reason: 'TooFar', by: 1.14159 }, 'target is out of reach: …, by 1141.6 mm');
  assert.equal(describeError(e, { angle: 'deg', length: 'm' }),
    'The target is out of reach: the wrist centre is farther from the shoulder than the stretched arm reaches; it is 1.1416 m outside the workspace.');
  assert.match(describeError(e, { angle: 'deg', length: 'mm' }), /; it is 1141\.6 mm outside the workspace\.$/);
  assert.match(describeError(kinematicsError('Unreachable', { reason: 'TooClose', by: 0.01 }), DEG), /closer to the shoulder/);
  assert.match(describeError(kinematicsError('Unreachable', { reason: 'InsideShoulderOffset', by: 0.01 }), DEG),
    /inside the circle swept by the shoulder offset/);
});

test('OutOfLimits shows the value and the limits in the page\u2019s angle unit; joints are 1-based', () => {
  const e = kinematicsError('OutOfLimits', { joint: 3, value: 1.2, min: -225 / 57.29577951308232, max: Math.PI / 4 });
  assert.equal(describeError(e, { angle: 'deg', length: 'm' }), 'J3 at 68.75° is outside its limits \u2212225.0° … 45.0°.');
  assert.equal(describeError(e, { angle: 'rad', length: 'm' }), 'J3 at 1.2000 rad is outside its limits \u22123.927 rad … 0.785 rad.');
});

test('NotFinite says the value in words, never NaN; index is 1-based as given', () => {
  const nan = describeError(kinematicsError('NotFinite', { what: 'joint vector q', index: 6, value: NaN }), DEG);
  assert.equal(nan, 'Joint vector q: value 6 is not a number; every value must be a finite number.');
  const inf = describeError(kinematicsError('NotFinite', { what: 'T', index: 1, value: -Infinity }), DEG);
  assert.match(inf, /value 1 is minus infinity/);
  assert.doesNotMatch(nan + inf, /NaN|Infinity/);
});

test('the other kinds', () => {
  const say = (kind, fields) => describeError(kinematicsError(kind, fields), DEG);
  assert.equal(say('WrongLength', { what: 'joint vector q', expected: 6, length: 5 }), 'Joint vector q needs 6 values, but has 5.');
  assert.match(say('NoSuchConfiguration', { config: 'rdf' }), /configuration “rdf”/);
  assert.match(say('BadConfiguration', { given: 'xyz' }), /“xyz” not understood/);
  assert.equal(say('UnknownPose', { pose: 'qq', known: ['qA', 'qB'] }), 'There is no pose named “qq”; the known poses are qA, qB.');
  assert.equal(say('BadJointIndex', { index: 7, dof: 6 }), 'There is no joint 7: the joints are numbered 1 to 6.');
  assert.equal(say('NotSolved', { seeds: 101 }), 'No joint values inside the limits reach this target: the numeric inverse kinematics tried 101 starting points.');
  assert.match(say('Json', { detail: 'expected value at line 1' }), /JSON could not be read: expected value at line 1\.$/);
  assert.match(say('InvalidModel', { field: 'links[1].qlim', problem: 'ReversedLimits', value: 1, limit: 0 }),
    /not valid: the joint limits links\[1\]\.qlim must have min below max, but are 57\.3° … 0\.0°\.$/);
  assert.match(say('InvalidTime', { problem: 'NotIncreasing', index: 3, value: 0.1, limit: 0.2 }),
    /not usable: sample 3 \(0\.1 s\) is not after the one before it \(0\.2 s\)\.$/);
  assert.match(say('NotATransform', { problem: 'NotOrthonormal', index: 0, value: 0.1 }), /not a rigid-body transform: its rotation/);
  assert.match(say('UnsupportedGeometry', { parameter: 'links[3].alpha', problem: 'WrongTwist', value: 0.5, required: 0 }),
    /PUMA-type arm: the twist links\[3\]\.alpha is 28\.6° but must be 0\.0°/);
  assert.equal(say('WrongLength', { what: 'joint vectors qs', multiple: 6, max: 6000000, length: 7 }),
    'Joint vectors qs needs a multiple of 6 values, at most 6000000, but has 7.');
  assert.equal(say('UnknownPart', { part: 'sky' }), 'The 3D view has no part called “sky”.');
  assert.equal(say('Canvas', {}), 'This browser gave no 2D drawing context for the 3D view.');
  assert.equal(say('WrongType', { what: 'q', expected: 'an array of numbers', got: 'a string' }), 'Q must be an array of numbers, not a string.');
});

test('without the fields, an unknown kind or an unknown code: the message, as a sentence', () => {
  // Today's module: kind and message, no fields.
  const today = kinematicsError('Unreachable', {}, 'target is out of reach: the wrist centre is …, by 1141.6 mm');
  assert.equal(describeError(today, DEG), 'Target is out of reach: the wrist centre is …, by 1141.6 mm.');
  assert.equal(describeError(kinematicsError('Unreachable', { reason: 'Elsewhere', by: 1 }, 'msg'), DEG), 'Msg.');
  assert.equal(describeError(kinematicsError('Unreachable', { reason: 'TooFar', by: '1' }, 'msg'), DEG), 'Msg.');
  assert.equal(describeError(kinematicsError('SomethingNew', { x: 1 }, 'new thing happened'), DEG), 'New thing happened.');
  assert.equal(describeError(kinematicsError('InvalidTime', { problem: 'NotIncreasing' }, 'invalid time: not increasing'), DEG),
    'Invalid time: not increasing.');
  assert.equal(describeError(new Error('Step must be a positive number of seconds.'), DEG), 'Step must be a positive number of seconds.');
  assert.equal(describeError('plain text', DEG), 'Plain text.');
  assert.equal(describeError(undefined, DEG), `${t('error.unknown')}.`);
  // The page's prefs store works as well as a plain object.
  const store = { get: (k) => ({ angle: 'rad', length: 'mm' })[k] };
  assert.match(describeError(kinematicsError('Unreachable', { reason: 'TooFar', by: 0.5 }), store), /500\.0 mm outside the workspace\.$/);
});

test('the real module\u2019s errors are all worded by the catalogue, none by its fallback', async () => {
  const { readFileSync } = await import('node:fs');
  const api = await import(new URL('../web/pkg/puma560.js', import.meta.url).href);
  await api.default({ module_or_path: readFileSync(new URL('../web/pkg/puma560_bg.wasm', import.meta.url)) });
  const script = await import(new URL('../web/pkg/script.js', import.meta.url).href);
  const r = api.Robot.puma560();
  const far = [1, 0, 0, 2, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  const model = JSON.parse(r.toJson());
  const program = () => ({
    format: 'puma-pendant-program', version: 1, robot: 'puma560', start: 'A',
    points: [{ name: 'A', q: [0, 0, 0, 0, 0, 0] }, { name: 'B', q: [1.5708, 0, -1.5708, 0, 0, 0] }],
    moves: [{ type: 'MoveJ', to: 'B', duration: 1.96 }],
  });
  // A straight line from θ5 = +20° to −20°: through the wrist singularity, into another configuration.
  const line = (q4) => [{
    ...program(),
    points: [{ name: 'A', q: [0.3, -0.5, -1, q4, 0.349, 0.2] }, { name: 'B', q: [0.3, -0.5, -1, q4, -0.349, 0.2] }],
    moves: [{ type: 'MoveL', to: 'B', duration: 2 }],
  }];
  const withModel = (edit) => { const m = structuredClone(model); edit(m); return JSON.stringify(m); };
  const calls = {
    WrongLength: () => r.fkine([0, 0]),
    'WrongLength multiple': () => r.fkineMany([0, 0, 0, 0, 0, 0, 0]),
    NotFinite: () => r.fkine([0, NaN, 0, 0, 0, 0]),
    OutOfLimits: () => r.checkLimits([3, 0, 0, 0, 0, 0]),
    Unreachable: () => r.ikine(far, [0, 0, 0, 0, 0, 0]),
    BadConfiguration: () => r.ikine6s(r.fkine(r.named('qB')), 'xyz'),
    NoSuchConfiguration: () => api.Robot.puma560AsPrinted().ikine6s(r.fkine(r.named('qB')), 'lun'),
    UnknownPose: () => r.named('qX'),
    BadJointIndex: () => r.A(7, 0),
    Json: () => api.Robot.fromJson('{'),
    'Json field': () => api.Robot.fromJson(withModel((m) => { m.links[2].d = 'x'; })),
    InvalidModel: () => api.Robot.fromJson(withModel((m) => { m.links[2].qlim = [1, 0]; })),
    'InvalidModel size': () => api.Robot.fromJson(withModel((m) => { m.links[2].d = 1e200; })),
    UnsupportedGeometry: () => api.Robot.fromJson(withModel((m) => { m.links[4].d = 0.1; })).ikine(far, [0, 0, 0, 0, 0, 0]),
    InvalidTime: () => api.jtraj(r.named('qA'), r.named('qB'), [0, 1, 0.5]),
    'InvalidTime tiny': () => api.trapezoidal(r.named('qA'), r.named('qB'), [0, 1e-160]),
    'InvalidTime count': () => api.jtraj(r.named('qA'), r.named('qB'), 2.5),
    NotATransform: () => r.ikine(new Array(16).fill(0), [0, 0, 0, 0, 0, 0]),
    'NotATransform rotation': () => r.ikine([1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], [0, 0, 0, 0, 0, 0]),
    OutOfRange: () => api.jtraj([0, 0, 0, 0, 0, 1e300], r.named('qB'), 10),
    BadRpyOrder: () => api.rpy2tr([0, 0, 0], 'abc'),
    BadLanguage: () => script.programToScript({}, 'fortran'),
    WrongType: () => r.fkine('0,0,0,0,0,0'),
    Unreadable: () => { const a = [0, 0, 0, 0, 0, 0]; Object.defineProperty(a, 2, { get() { throw 1; } }); r.fkine(a); },
    TooLong: () => api.Robot.fromJson(' '.repeat(2 ** 20 + 1)),
    NotUnicode: () => r.jog([0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], 'world\uD800'),
    'InvalidTime samples': () => r.ctraj(r.fkine(r.named('qn')), r.fkine(r.named('qA')), 1e6),
    WrongThis: () => api.Robot.prototype.fkine.call({}, [0, 0, 0, 0, 0, 0]),
    Freed: () => { const x = api.Robot.puma560(); x.free(); x.fkine([0, 0, 0, 0, 0, 0]); },
    BadJogFrame: () => r.jog([0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], 'base'),
    // Reasons and problems are plain objects with the same fields: thrown here to share the loop.
    'Singular (jog)': () => {
      const q = [0.3, -0.5, -1.0, 0.4, 0.5 * Math.PI / 180, 0.2];
      const f = r.fkineAll(q);
      const k = -Math.PI / 180;
      throw r.jog(q, [0, 0, 0, f[66] * k, f[70] * k, f[74] * k], 'world').stoppedBy;
    },
    'OutOfLimits (jog)': () => {
      // J1 at its upper limit, the arm turned further about the waist axis.
      const q = [r.qlim()[1], 0, -1, 0, 0.5, 0];
      const T = r.fkine(q);
      const [x, y, a] = [T[3], T[7], 0.01];
      const d = [x * Math.cos(a) - y * Math.sin(a) - x, x * Math.sin(a) + y * Math.cos(a) - y, 0, 0, 0, a];
      throw r.jog(q, d, 'world').stoppedBy;
    },
    'Unreachable (jog)': () => { throw r.jog(r.named('qr'), [0, 0, 0.5, 0, 0, 0], 'world').stoppedBy; },
    'Collision (jog)': () => {
      // The wrist jogged towards the pedestal, near the lower limits of joints 2 and 3.
      let q = [0.05, -3.22, -3.67, 0.24, 0.77, 0];
      for (let n = 0; n < 400; n++) {
        const T = r.fkine(q);
        const h = Math.hypot(T[3], T[7]);
        const jog = r.jog(q, [-0.002 * T[3] / h, -0.002 * T[7] / h, 0, 0, 0, 0], 'world');
        if (!jog.moved) throw jog.stoppedBy;
        q = jog.q;
      }
    },
    ...Object.fromEntries(Object.entries({
      ConfigChange: line(0.4),
      Singular: line(0.4),
      TooFast: [program(), { qdmax: [1, 1, 1, 1, 1, 1] }],
      // A MoveJ that swings the wrist through the pedestal.
      Collision: [{
        ...program(),
        points: [{ name: 'A', q: [0.02, -3.4, -3.77, 0.22, 0.56, 0] }, { name: 'B', q: [-0.42, -3.86, -3.77, -0.26, -0.24, 0] }],
        moves: [{ type: 'MoveJ', to: 'B', duration: 1 }],
      }],
      NotJson: ['{'],
      WrongType: [{ ...program(), moves: 3 }],
      Missing: [{ ...program(), start: undefined }],
      UnknownField: [{ ...program(), x: 1 }],
      BadFormat: [{ ...program(), format: 'x' }],
      BadVersion: [{ ...program(), version: 7 }],
      BadName: [{ ...program(), points: [{ name: '', q: [0, 0, 0, 0, 0, 0] }] }],
      DuplicateName: [{ ...program(), points: [...program().points, program().points[0]] }],
      UnknownPoint: [{ ...program(), start: 'Z' }],
      UnknownMoveType: [{ ...program(), moves: [{ type: 'Fly', to: 'A', duration: 1 }] }],
      BadDuration: [{ ...program(), moves: [{ type: 'Wait', duration: 0 }] }],
      TooMany: [{ ...program(), moves: new Array(10001).fill({ type: 'Wait', duration: 1 }) }],
      NoMoves: [{ ...program(), moves: [] }],
      BadJoints: [{ ...program(), points: [{ name: 'A', q: [0, 0, 0, 0, 0, 100] }] }],
      NotUnicode: [{ ...program(), points: [{ name: 'A\uDC00', q: [0, 0, 0, 0, 0, 0] }] }],
    }).map(([name, [prog, options]]) => [`${name} (program)`, () => {
      const found = r.checkProgram(prog, options).problems;
      throw found.find((p) => p.kind === name || p.problem === name) ?? found[0];
    }])),
  };
  for (const [name, call] of Object.entries(calls)) {
    let err;
    try { call(); } catch (e) { err = e; }
    assert.ok(err?.kind, `${name} threw a kind'd error`);
    const want = name.split(' ')[0];
    if (name.endsWith('(program)')) assert.ok(err.kind === want || err.problem === want, `${name}: ${err.kind} ${err.problem}`);
    for (const lang of Object.keys(CATALOGUES)) {
      setLanguage(lang);
      for (const prefs of [DEG, { angle: 'rad', length: 'mm' }]) {
        const text = describeError(err, prefs);
        // The same error with another message: the catalogue does not read it.
        const copy = Object.assign(new Error('FALLBACK'), err);
        assert.equal(describeError(copy, prefs), text, `${lang}: ${name} (${err.kind}) is worded by the catalogue: ${text}`);
        assert.doesNotMatch(text, /undefined|NaN|\{\w+\}/, `${lang}: ${name}: ${text}`);
        if (lang === 'zh') assert.match(text, /[\u4e00-\u9fff]/, `${name} in Chinese: ${text}`);
      }
    }
    setLanguage('en');
  }
  r.free();
});

test('the page shows errors only through describeError (no raw e.message in web/)', async () => {
  const dir = new URL('../web/', import.meta.url);
  const files = (await readdir(dir)).filter((f) => f.endsWith('.js'));
  for (const f of files) {
    const src = await readFile(new URL(f, dir), 'utf8');
    // main.js reports a module that failed to load, before the catalogue exists.
    if (f === 'main.js') continue;
    assert.doesNotMatch(src, /\be(rr)?\??\.message\b/, `${f} shows an error's message directly`);
  }
});
