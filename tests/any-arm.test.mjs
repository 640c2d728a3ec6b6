// Every bundled arm in the page (web/models.js): picked from the model list with a real
// choice, each gets one slider per joint (a prismatic one in the length unit), the readout's
// T and the chain's ⁰Tₙ equal the module's fkine for the page's q (in Node), a real slider drag
// and a joint jog move it, the IK panel lists the numeric solutions with one column per joint,
// and a link with model= and q= of the arm's length opens it. No page errors, in English and
// Chinese.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';

import { launchWithOracle, closeOracle, pageRunner, readout, shown, DEG } from './support/pendant.mjs';

let browser;
let P;
let robot;
before(async () => ({ browser, P, robot } = await launchWithOracle()));
after(() => closeOracle({ browser, robot }));

const withPage = pageRunner(() => browser, 'any-arm');
const DOCS = fileURLToPath(new URL('../docs/screenshots/', import.meta.url));
const SAVE = process.env.PENDANT_SCREENSHOTS === '1';
const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));

/** The readout's T is the module's fkine of the page's q for `model` (a Robot.models() name). */
async function assertPose(page, model) {
  const arm = P.Robot.model(model);
  try {
    const q = await getQ(page);
    assert.equal(q.length, arm.dof, `${model}: q has the arm's ${arm.dof} values`);
    const T = arm.fkine(q);
    assert.deepEqual((await readout(page)).T, Array.from(T, (x) => shown(x, 4)), `${model}: T`);
    if (await page.locator('#chain-panel').isVisible()) {
      // ⁰Tₙ, the last link frame: T itself without the model's tool (the Panda's flange has one).
      const frames = arm.fkineAll(q);
      const last = await page.$$eval(`[data-matrix="T0${arm.dof}"] td.m-cell`, (c) => c.map((x) => x.textContent));
      assert.deepEqual(last, Array.from(frames.subarray(16 * (arm.dof - 1)), (x) => shown(x, 4)), `${model}: the chain's 0T${arm.dof}`);
    }
    return q;
  } finally {
    arm.free();
  }
}

/** Drags slider `j` (1-based) a few steps to the right with the mouse. */
async function dragSlider(page, j) {
  await page.locator(`#joint-${j}-slider`).scrollIntoViewIfNeeded();
  const box = await page.locator(`#joint-${j}-slider`).boundingBox();
  const y = box.y + box.height / 2;
  const x0 = box.x + box.width * 0.4;
  await page.mouse.move(x0, y);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(x0 + 5 * k, y);
  await page.mouse.up();
}

test('the model list offers the paper\'s two tables first, then the toolbox\'s 24 arms', async () => {
  await withPage('/', async ({ page }) => {
    const groups = await page.$$eval('#model optgroup', (gs) => gs.map((g) => [g.label, [...g.children].map((o) => o.value)]));
    assert.equal(groups.length, 2);
    assert.deepEqual(groups[0][1], ['used', 'printed']);
    const names = P.Robot.models().slice(2);
    assert.deepEqual(groups[1][1], names);
    assert.equal(await page.locator('#model option[value="ur5"]').textContent(), 'UR5 (6 joints)');
  });
});

test('UR5, Panda (seven sliders) and Stanford (joint 3 a length) picked from the list and driven', async () => {
  await withPage('/?panels=view,joints,jog,readout,chain', async ({ page }) => {
    for (const [model, dof] of [['ur5', 6], ['panda', 7], ['stanford', 6]]) {
      await page.selectOption('#model', model);
      assert.equal(await page.locator('.joint-slider').count(), dof, `${model}: one slider per joint`);
      assert.equal(await page.locator('#jog-panel .jog-row button[id^="jog-j"]').count(), 2 * dof, `${model}: ± per joint`);
      const start = await assertPose(page, model);
      const arm = P.Robot.model(model);
      // (clamped: the Stanford arm's qr has d3 = 0, below its limit)
      assert.deepEqual(start, Array.from(arm.clamp(arm.namedPoses()[0].q).q), `${model} starts at its first named pose`);
      arm.free();
      await dragSlider(page, 2);
      const dragged = await assertPose(page, model);
      assert.notEqual(dragged[1], start[1], `${model}: the drag moved joint 2`);
      // A joint jog of the last joint: one click of +.
      await page.click(`#jog-j${dof}-plus`);
      const jogged = await assertPose(page, model);
      assert.ok(jogged[dof - 1] > dragged[dof - 1], `${model}: J${dof}+ moved it`);
    }
  });
});

test('a prismatic joint is a length: its slider, box and limits in m or mm', async () => {
  await withPage('/?model=stanford&panels=view,joints,readout', async ({ page }) => {
    assert.equal(await page.locator('#joint-3-slider').locator('xpath=..').locator('.joint-unit').textContent(), 'm');
    assert.match(await page.locator('#joint-3-slider').locator('xpath=..').locator('.joint-limits').textContent(), /^0\.305 … 1\.270 m$/);
    await page.fill('#joint-3-value', '0.5');
    await page.press('#joint-3-value', 'Enter');
    assert.equal((await getQ(page))[2], 0.5);
    await page.check('input[name="length-unit"][value="mm"]');
    assert.equal(await page.inputValue('#joint-3-value'), '500.0');
    assert.equal(await page.locator('#joint-3-slider').locator('xpath=..').locator('.joint-unit').textContent(), 'mm');
    await page.fill('#joint-3-value', '750');
    await page.press('#joint-3-value', 'Enter');
    assert.ok(Math.abs((await getQ(page))[2] - 0.75) < 1e-12);
    // The other joints stay angles.
    assert.equal(await page.locator('#joint-2-slider').locator('xpath=..').locator('.joint-unit').textContent(), '°');
    await assertPose(page, 'stanford');
  });
});

test('a link opens an arm at its own pose (q= of its length, a prismatic value in the length unit)', async () => {
  await withPage('/?model=panda&q=10,-20,30,-120,40,90,45&panels=view,joints,readout,chain', async ({ page }) => {
    const q = await assertPose(page, 'panda');
    assert.deepEqual(q.map((v) => Math.round(v * DEG)), [10, -20, 30, -120, 40, 90, 45]);
    assert.equal(await page.inputValue('#model'), 'panda');
    if (SAVE) {
      await mkdir(DOCS, { recursive: true });
      await page.screenshot({ path: `${DOCS}any-arm-panda.png` });
    }
  }, { viewport: { width: 1280, height: 800 } });
  // At its qr the Panda's hand is near its link 5: another arm's links are numbered, not named
  // as the PUMA560's (its link 5 is no "wrist").
  await withPage('/?model=panda&panels=view,joints', async ({ page }) => {
    const near = await page.locator('#joints-collision').textContent();
    assert.match(near, /Link 7 is [\d.]+ m from Link 5/);
    assert.doesNotMatch(near, /wrist|waist|forearm/);
  });
  await withPage('/?model=stanford&length=mm&q=0,10,500,0,20,0', async ({ page }) => {
    const q = await getQ(page);
    assert.ok(Math.abs(q[2] - 0.5) < 1e-12, `d3 = 500 mm: ${q[2]}`);
    assert.ok(Math.abs(q[1] * DEG - 10) < 1e-9);
  });
  // A q= of the wrong length for the arm is refused, and says how many values it needs.
  await withPage('/?model=panda&q=0,0,0,0,0,0', async ({ page }) => {
    assert.match(await page.locator('#notices').textContent(), /expected 7 joint values, got 6/);
  });
});

test('the IK panel solves a numeric arm: its solutions with one column per joint, applied with a click', async () => {
  await withPage('/?model=panda&panels=view,joints,ik', async ({ page }) => {
    assert.equal(await page.locator('.ik-table thead th.q-col').count(), 7);
    const before = await getQ(page);
    await page.click('#ik-use-current');
    // A target nearby: 3 cm along x.
    const x = page.locator('#ik-x');
    await x.fill(String(Number(await x.inputValue()) + 0.03));
    await page.click('#ik-solve');
    const rows = page.locator('#ik-tbody tr');
    assert.ok((await rows.count()) >= 1);
    assert.equal(await rows.first().locator('td.num').count(), 7);
    assert.equal(await rows.first().locator('code').textContent(), '#1');
    await rows.first().locator('button').click();
    const after = await getQ(page);
    assert.notDeepEqual(after, before);
    const arm = P.Robot.model('panda');
    const T = arm.fkine(after);
    const T0 = arm.fkine(before);
    arm.free();
    assert.ok(Math.abs(T[3] - T0[3] - 0.03) < 1e-6 && Math.abs(T[7] - T0[7]) < 1e-6, 'the tool moved 3 cm along x');
  });
});

test('the any-arm page in Chinese: the model groups and a prismatic joint\'s words', async () => {
  await withPage('/?model=stanford&lang=zh&panels=view,joints', async ({ page }) => {
    const labels = await page.$$eval('#model optgroup', (gs) => gs.map((g) => g.label));
    assert.deepEqual(labels, ['论文中的 PUMA560', 'Robotics Toolbox 模型']);
    assert.match(await page.locator('#joint-rows .joint-row').nth(2).textContent(), /J3 移动关节/);
    assert.equal(await page.locator('#model option[value="panda"]').textContent(), 'Panda（7 个关节）');
  });
});

test('each arm keeps its own taught points; a program of another arm is refused, saying which', async () => {
  await withPage('/?panels=view,joints,program', async ({ page }) => {
    const names = () => page.$$eval('#point-list li:not(.list-gap)', (rows) => rows.map((r) => r.dataset.name ?? r.querySelector('input')?.value));
    await page.click('#points-teach');
    await page.click('#points-teach');
    assert.equal((await names()).length, 2, 'two points on Table 1');
    await page.selectOption('#model', 'ur5');
    assert.equal((await names()).length, 0, 'the UR5 has none of its own');
    await page.click('#points-teach');
    assert.equal((await names()).length, 1);
    await page.selectOption('#model', 'used');
    assert.equal((await names()).length, 2, 'Table 1\'s two are back');
    await page.selectOption('#model', 'ur5');
    assert.equal((await names()).length, 1, 'and the UR5\'s one');
  });
  // A Table 1 program in a link, opened on the UR5: refused with the reason, nothing loaded.
  const { packProgram } = await import('../web/program/packing.js');
  const program = { format: 'puma-pendant-program', version: 1, robot: 'puma560', points: [{ name: 'P1', q: [0, 0, 0, 0, 0, 0] }], start: 'P1', moves: [] };
  const prog = await packProgram(JSON.stringify(program));
  await withPage(`/?model=ur5&prog=${prog}`, async ({ page }) => {
    await page.waitForFunction(() => document.querySelector('#notices')?.textContent.includes('taught on'));
    assert.match(await page.locator('#notices').textContent(), /taught on Table 1 \(limits we use\), and the pendant drives UR5 \(6 joints\)/);
  });
});
