// The DH table you can edit (web/dhEditor.js, in the chain panel), in Chromium with real
// typing and clicks: an edited cell rebuilds the robot at once and ⁰T₆ (the chain's and the
// readout's T) becomes the module's fkine of the edited model, computed here in Node; a cell
// the module refuses (not a number, limits reversed, a prismatic joint's d) is marked with the
// worded error, in English and Chinese, and changes nothing; a joint can be added (a seventh
// slider) and removed, edits undone, and the table reset to the paper's Table 1.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';

import { launchWithOracle, closeOracle, pageRunner, readout, shown } from './support/pendant.mjs';

let browser;
let P;
let robot;
before(async () => ({ browser, P, robot } = await launchWithOracle()));
after(() => closeOracle({ browser, robot }));

const withPage = pageRunner(() => browser, 'dh-editor');
const DOCS = fileURLToPath(new URL('../docs/screenshots/', import.meta.url));
const SAVE = process.env.PENDANT_SCREENSHOTS === '1';
const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));
const cell = (page, link, param) => page.locator(`#dh-edit [data-link="${link}"][data-param="${param}"]`);
const T06 = (page) => page.$$eval('[data-matrix="T06"] td.m-cell', (c) => c.map((x) => x.textContent));

/** Table 1 with `change(model)` made, as a Robot in Node. */
function table1With(change) {
  const model = JSON.parse(P.Robot.modelJson('table1'));
  change(model);
  return P.Robot.fromJson(JSON.stringify(model));
}

/** The page's T and ⁰T₆ are `arm`'s fkine at the page's q (the chain's translation in mm with `mm`). */
async function assertPose(page, arm, { mm = false } = {}) {
  const q = await getQ(page);
  const T = arm.fkine(q);
  assert.deepEqual((await readout(page)).T, Array.from(T, (x) => shown(x, 4)), 'the readout\'s T');
  const chain = Array.from(T, (x, k) => (mm && k % 4 === 3 && k < 12 ? shown(x * 1000, 1) : shown(x, 4)));
  assert.deepEqual(await T06(page), chain, 'the chain\'s 0T6');
}

test('typing a of link 2 rebuilds the arm at once: 0T6 is the edited model\'s fkine', async () => {
  await withPage('/?panels=view,joints,readout,chain&q=10,-40,-30,20,45,60', async ({ page }) => {
    assert.equal(await cell(page, 2, 'a').inputValue(), '0');
    const before = await T06(page);
    await cell(page, 2, 'a').fill('');
    await cell(page, 2, 'a').pressSequentially('0.1');
    const edited = table1With((m) => { m.links[1].a = 0.1; });
    await assertPose(page, edited);
    assert.notDeepEqual(await T06(page), before);
    assert.equal(await page.inputValue('#model'), 'edited');
    assert.match(await page.locator('#model option[value="edited"]').textContent(), /^Edited table: /);
    // In millimetres the cell reads 100 and typing 250 makes a = 0.25 m.
    await page.check('input[name="length-unit"][value="mm"]');
    assert.equal(await cell(page, 2, 'a').inputValue(), '100');
    await cell(page, 2, 'a').fill('250');
    await assertPose(page, table1With((m) => { m.links[1].a = 0.25; }), { mm: true });
    edited.free();
  });
});

test('a cell the module refuses is marked with its words and changes nothing', async () => {
  await withPage('/?panels=view,joints,readout,chain', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 800 });
    const before = await T06(page);
    const q = await getQ(page);
    await cell(page, 3, 'a').fill('abc');
    assert.equal(await cell(page, 3, 'a').getAttribute('aria-invalid'), 'true');
    assert.equal(await page.locator('#dh-error').textContent(), '“abc” is not a number.');
    // Limits reversed: the module's InvalidModel, in the page's words.
    await cell(page, 3, 'a').press('Tab'); // left: the refused text goes back to the model's value
    assert.equal(await cell(page, 3, 'a').inputValue(), '0.4318');
    await cell(page, 3, 'min').fill('100');
    assert.equal(await cell(page, 3, 'min').getAttribute('aria-invalid'), 'true');
    if (SAVE) {
      await mkdir(DOCS, { recursive: true });
      await page.locator('#chain-panel').scrollIntoViewIfNeeded();
      await page.screenshot({ path: `${DOCS}dh-editor-en.png` });
    }
    const reversed = await page.locator('#dh-error').textContent();
    assert.match(reversed, /limit/i);
    assert.ok(!/undefined|NaN|\{/.test(reversed), reversed);
    assert.deepEqual(await T06(page), before, 'nothing changed');
    assert.deepEqual(await getQ(page), q);
    assert.equal(await page.inputValue('#model'), 'used');
    // A prismatic joint's d is its variable: a number there is the module's error.
    await cell(page, 3, 'min').press('Tab');
    await cell(page, 4, 'kind').selectOption('prismatic');
    assert.equal(await page.locator('#joint-4-slider').locator('xpath=..').locator('.joint-unit').textContent(), 'm');
    await cell(page, 4, 'd').fill('0.2');
    assert.equal(await cell(page, 4, 'd').getAttribute('aria-invalid'), 'true');
    assert.match(await page.locator('#dh-error').textContent(), /d/);
  });
});

test('a joint added is a seventh slider, removed again, undone; reset gives Table 1 back', async () => {
  await withPage('/?panels=view,joints,readout,chain', async ({ page }) => {
    await page.click('#dh-add');
    assert.equal(await page.locator('.joint-slider').count(), 7);
    assert.equal(await page.locator('#chain-list > li').count(), 7);
    await page.click('#dh-remove');
    await page.click('#dh-remove');
    assert.equal(await page.locator('.joint-slider').count(), 5);
    await page.click('#dh-undo');
    assert.equal(await page.locator('.joint-slider').count(), 6);
    await cell(page, 2, 'alpha').fill('-45');
    await assertPose(page, table1With((m) => { m.links[1].alpha = -Math.PI / 4; }));
    await page.click('#dh-reset');
    await assertPose(page, robot);
    assert.equal(await cell(page, 2, 'alpha').inputValue(), '-90');
  });
});

test('the refused cell\'s words in Chinese', async () => {
  await withPage('/?panels=view,chain&lang=zh', async ({ page }) => {
    await cell(page, 1, 'offset').fill('x1');
    assert.equal(await page.locator('#dh-error').textContent(), '“x1”不是数。');
  });
});

test('an edited table travels in the link (dh=) and opens as it was, at the same pose', async () => {
  let url;
  await withPage('/?panels=view,joints,readout,chain&q=5,-30,-40,10,30,20', async ({ page }) => {
    await cell(page, 3, 'a').fill('0.5');
    await cell(page, 1, 'kind').selectOption('prismatic');
    await cell(page, 1, 'max').fill('0.8');
    await page.waitForFunction(() => /[?&]dh=/.test(location.search) && !/[?&]model=/.test(location.search));
    // The address bar is written a moment after the last change.
    await page.waitForFunction((t) => new URLSearchParams(location.search).get('q') !== null && performance.now() > t, await page.evaluate(() => performance.now() + 400));
    url = await page.evaluate(() => location.pathname + location.search);
  });
  await withPage(url, async ({ page }) => {
    await page.waitForFunction(() => document.getElementById('model').value === 'edited');
    const edited = table1With((m) => {
      m.links[2].a = 0.5;
      Object.assign(m.links[0], { kind: 'prismatic', theta: 0, offset: 0, qlim: [0, 0.8] });
      delete m.links[0].d;
    });
    assert.equal(await cell(page, 1, 'kind').inputValue(), 'prismatic');
    assert.equal(await cell(page, 3, 'a').inputValue(), '0.5');
    await assertPose(page, edited);
    edited.free();
  });
});
