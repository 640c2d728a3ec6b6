// Any arm's model through the JS API, in Node against the built module: the
// toolbox's 24 DH models (crates/kinematics/models/*.json) read by readModel,
// malformed ones refused naming the field; robot.dof and robot.joints(); and
// modelToScript: the Python it writes, run with roboticstoolbox-python,
// reproduces the toolbox's own fkine of every model (tests/fixtures/dh-zoo.json)
// to 1e-12; the MATLAB has every link with its kind and flip.
//
// The Python runs need an interpreter that can `import roboticstoolbox`
// (tests/support/toolbox.mjs: PUMA_PYTHON, else python3); without one they are
// skipped, saying so, and everything else still runs.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { throwsKind } from './support/errors.mjs';
import { findToolbox } from './support/toolbox.mjs';

const root = new URL('../', import.meta.url);
const api = await import(new URL('web/pkg/puma560.js', root).href);
await api.default({
  module_or_path: readFileSync(fileURLToPath(new URL('web/pkg/puma560_bg.wasm', root))),
});
const { Robot, readModel } = api;
const { modelToScript } = await import(new URL('web/pkg/script.js', root).href);

const MODELS = fileURLToPath(new URL('crates/kinematics/models/', root));
const models = Object.fromEntries(readdirSync(MODELS).filter((f) => f.endsWith('.json'))
  .map((f) => [f.slice(0, -5), readFileSync(join(MODELS, f), 'utf8')]));
const zoo = JSON.parse(readFileSync(fileURLToPath(new URL('tests/fixtures/dh-zoo.json', root)), 'utf8'));

test('the 24 bundled models read, and read back the same', () => {
  assert.equal(Object.keys(models).length, 24);
  for (const [name, text] of Object.entries(models)) {
    const read = JSON.parse(readModel(text));
    const given = JSON.parse(text);
    assert.equal(read.links.length, zoo.models[name].n, name);
    assert.deepEqual(read.links.map((l) => l.kind ?? 'revolute'), given.links.map((l) => l.kind ?? 'revolute'), name);
    assert.deepEqual(read.links.map((l) => l.flip ?? false), given.links.map((l) => l.flip ?? false), name);
    assert.deepEqual(JSON.parse(readModel(JSON.stringify(read))), read, `${name} round-trips`);
  }
});

test('a malformed model is refused, naming the field', () => {
  const stanford = JSON.parse(models.stanford);
  const withLink = (i, change) => {
    const m = structuredClone(stanford);
    m.links[i] = change(m.links[i]);
    return JSON.stringify(m);
  };
  let e = throwsKind(() => readModel(withLink(2, (l) => ({ ...l, d: 0.1 }))), 'Json');
  assert.match(e.message, /links\[2\]\.d is not a field of a prismatic link/);
  e = throwsKind(() => readModel(withLink(0, (l) => ({ ...l, theta: 0.1 }))), 'Json');
  assert.match(e.message, /links\[0\]\.theta is not a field of a revolute link/);
  e = throwsKind(() => readModel(withLink(1, (l) => ({ ...l, kind: 'spherical' }))), 'Json');
  assert.match(e.message, /links\[1\]\.kind must be "revolute" or "prismatic"/);
  e = throwsKind(() => readModel(withLink(1, (l) => ({ ...l, flip: 'yes' }))), 'Json');
  assert.match(e.message, /links\[1\]\.flip must be true or false/);
  const thirteen = { ...stanford, named: [], links: Array(13).fill(stanford.links[0]) };
  e = throwsKind(() => readModel(JSON.stringify(thirteen)), 'InvalidModel');
  assert.deepEqual([e.problem, e.value, e.limit], ['WrongLinkCount', 13, 12]);
  e = throwsKind(() => readModel(JSON.stringify({ ...stanford, named: [{ name: 'q', q: [0, 0] }] })), 'InvalidModel');
  assert.deepEqual([e.problem, e.field], ['WrongPoseLength', 'named[0].q']);
  // a Robot takes any valid chain: the Stanford arm's prismatic joint 3 too
  const robot = Robot.fromJson(models.stanford);
  assert.deepEqual([robot.dof, robot.joints()[2].kind, robot.ikSolver], [6, 'prismatic', 'numeric']);
  throwsKind(() => readModel(42), 'WrongType');
});

test('robot.dof and robot.joints() describe the joints', () => {
  const robot = Robot.puma560();
  try {
    assert.equal(robot.dof, 6);
    const joints = robot.joints();
    assert.deepEqual(joints.map((j) => [j.name, j.kind, j.unit]), [1, 2, 3, 4, 5, 6].map((i) => [`J${i}`, 'revolute', 'rad']));
    const qlim = robot.qlim();
    joints.forEach((j, i) => assert.deepEqual(j.qlim, [qlim[2 * i], qlim[2 * i + 1]]));
  } finally {
    robot.free();
  }
});

test('modelToScript writes every link with its kind and flip; a bad language or model throws', () => {
  for (const [name, text] of Object.entries(models)) {
    const model = JSON.parse(text);
    const python = modelToScript(text, 'python');
    const matlab = modelToScript(model, 'matlab');
    const mdh = model.convention === 'modified' ? 'MDH' : 'DH';
    const kinds = model.links.map((l) => (l.kind === 'prismatic' ? 'Prismatic' : 'Revolute'));
    assert.deepEqual([...python.matchAll(/rtb\.(Revolute|Prismatic)(M?DH)\(/g)].map((m) => m[1]), kinds, name);
    assert.ok([...python.matchAll(/rtb\.\w+?(M?DH)\(/g)].every((m) => m[1] === mdh), name);
    assert.equal((python.match(/flip=True/g) ?? []).length, model.links.filter((l) => l.flip).length, name);
    assert.deepEqual([...matlab.matchAll(/Link\('(revolute|prismatic)'/g)].map((m) => m[1]),
      model.links.map((l) => l.kind ?? 'revolute'), name);
    assert.equal((matlab.match(/'flip', true/g) ?? []).length, model.links.filter((l) => l.flip).length, name);
    for (const line of python.split('\n').concat(matlab.split('\n'))) assert.match(line, /^[\x20-\x7e]*$/, `${name}: printable ASCII`);
  }
  throwsKind(() => modelToScript(models.ur5, 'julia'), 'BadLanguage');
  throwsKind(() => modelToScript('{', 'python'), 'Json');
});

const TOOLBOX = findToolbox();

test('the Python modelToScript writes reproduces the toolbox fkine of every model to 1e-12', (t) => {
  if (!TOOLBOX.python) {
    t.skip(`roboticstoolbox-python not installed: ${TOOLBOX.reason}`);
    return;
  }
  const work = mkdtempSync(join(tmpdir(), 'model-script-'));
  try {
    let worst = 0;
    for (const [name, text] of Object.entries(models)) {
      const cases = zoo.models[name].cases;
      const file = join(work, `${name}.py`);
      writeFileSync(file, `${modelToScript(text, 'python')}
import json
QS = ${JSON.stringify(cases.map((c) => c.q))}
print(json.dumps([robot.fkine(np.array(q)).A.tolist() for q in QS]))
`);
      const r = spawnSync(TOOLBOX.python, [file], { encoding: 'utf8', timeout: 300_000 });
      assert.equal(r.status, 0, `${name}: ${r.stderr}`);
      const got = JSON.parse(r.stdout);
      cases.forEach((c, k) => c.T.forEach((row, i) => row.forEach((v, j) => {
        worst = Math.max(worst, Math.abs(v - got[k][i][j]));
      })));
      assert.ok(worst <= 1e-12, `${name}: fkine off by ${worst}`);
    }
    t.diagnostic(`24 models × 20 poses through roboticstoolbox ${TOOLBOX.version}: fkine within ${worst.toExponential(1)}`);
  } finally {
    rmSync(work, { recursive: true, force: true });
  }
});
