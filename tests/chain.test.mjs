// The DH chain panel (panels=chain, web/chain.js) in Chromium: for the current q every link's
// A_i and ⁰T_i (tables marked data-matrix="A3" / "T03", 16 numbers row by row) equal the
// module's robot.A(i, q_i) and fkineAll(q) in Node, also after a real slider drag and in
// millimetres; each link's joint variable is q_i + offset; pointing at link i marks frames
// i − 1 and i in the view and leaving it clears them; the panel speaks Chinese with the page.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';

import { openPage } from './support/browser.mjs';
import { launchWithOracle, closeOracle, ready, num, shown, DEG, pageRunner } from './support/pendant.mjs';

let browser;
let P;
let robot;
before(async () => ({ browser, P, robot } = await launchWithOracle()));
after(() => closeOracle({ browser, robot }));

const DOCS = fileURLToPath(new URL('../docs/screenshots/', import.meta.url));
const SAVE = process.env.PENDANT_SCREENSHOTS === '1';

const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));

/** The 16 numbers of the table marked `name`, as displayed. */
const matrix = (page, name) => page.$$eval(`[data-matrix="${name}"] td.m-cell`, (cells) => cells.map((c) => c.textContent));

/** Every link's A_i and ⁰T_i are the module's for the page's q, shown with 4 decimals (translation in `unit`). */
async function assertChain(page, { scale = 1, digits = 4 } = {}) {
  const q = await getQ(page);
  const frames = robot.fkineAll(q);
  for (let i = 1; i <= 6; i++) {
    const A = robot.A(i, q[i - 1]);
    const T = frames.subarray(16 * (i - 1), 16 * i);
    const expect = (M) => Array.from(M, (x, k) => (k % 4 === 3 && k < 12 ? shown(x * scale, digits) : shown(x, 4)));
    assert.deepEqual(await matrix(page, `A${i}`), expect(A), `A${i}`);
    assert.deepEqual(await matrix(page, `T0${i}`), expect(T), `0T${i}`);
    const variable = num(await page.locator(`#chain-list li[data-link="${i}"] .chain-variable`).textContent());
    const offset = robot.dhTable()[i - 1].offset;
    assert.ok(Math.abs(variable - (q[i - 1] + offset) * DEG) < 0.006, `θ${i} = q${i} + offset: ${variable}`);
  }
  return q;
}

test('each A_i and 0T_i are the module\'s at the page\'s pose, after a slider drag and in mm; 0T6 is the readout\'s T', async () => {
  const { page, context, errors } = await openPage(browser, '/?panels=view,joints,chain,readout&q=10,-40,-30,20,45,60');
  try {
    await ready(page, errors);
    assert.equal(await page.locator('#chain-list > li').count(), 6);
    await assertChain(page);

    // A real drag of joint 2's slider: every matrix from link 2 on follows.
    const before = await matrix(page, 'T06');
    const slider = page.locator('#joint-2-slider');
    const box = await slider.boundingBox();
    const y = box.y + box.height / 2;
    const x0 = box.x + box.width * 0.55;
    await page.mouse.move(x0, y);
    await page.mouse.down();
    for (let k = 1; k <= 8; k++) await page.mouse.move(x0 + 6 * k, y);
    await page.mouse.up();
    const q = await assertChain(page);
    assert.notDeepEqual(await matrix(page, 'T06'), before, 'the drag moved the tool');
    assert.deepEqual(await matrix(page, 'T06'), await page.$$eval('#pose-matrix td.m-cell', (c) => c.map((x) => x.textContent)),
      '0T6 is the tool pose T');
    assert.ok(Math.abs(q[1] * DEG + 40) > 0.5, 'joint 2 moved');

    // Millimetres: the translation column in mm, one decimal.
    await page.check('input[name="length-unit"][value="mm"]');
    await assertChain(page, { scale: 1000, digits: 1 });
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('pointing at a link marks its two frames in the view, and leaving it clears them', async () => {
  const { page, context, errors } = await openPage(browser, '/?panels=view,chain');
  try {
    await ready(page, errors);
    for (const i of [1, 3, 6]) {
      await page.locator(`#chain-list li[data-link="${i}"]`).hover();
      assert.deepEqual(await page.evaluate(() => window.pendant.markedFrames()), [i - 1, i], `link ${i}`);
      assert.equal(await page.locator('#chain-list li.is-marked').getAttribute('data-link'), String(i));
    }
    await page.mouse.move(5, 5);
    assert.deepEqual(await page.evaluate(() => window.pendant.markedFrames()), []);
    // The keyboard: Tab onto a link marks it too.
    await page.locator('#chain-list li[data-link="2"]').focus();
    assert.deepEqual(await page.evaluate(() => window.pendant.markedFrames()), [1, 2], 'focus on link 2');
    await page.keyboard.press('Shift+Tab');
    assert.deepEqual(await page.evaluate(() => window.pendant.markedFrames()), [0, 1], 'Shift+Tab onto link 1');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('the chain panel in Chinese and English (the README\'s screenshot)', async () => {
  const run = pageRunner(() => browser, 'chain');
  await run('/?panels=view,chain&lang=zh&q=10,-40,-30,20,45,60', async ({ page }) => {
    assert.equal(await page.locator('#chain-title').textContent(), 'D-H 连杆链 改进 D-H（Craig）');
    assert.equal(await page.locator('#chain-list li[data-link="2"] .chain-head b').textContent(), '连杆 2');
  });
  await run('/?panels=view,joints,chain&q=10,-40,-30,20,45,60', async ({ page }) => {
    assert.equal(await page.locator('#chain-title').textContent(), 'The DH chain modified DH (Craig)');
    await page.locator('#chain-list li[data-link="3"]').hover();
    if (SAVE) {
      await mkdir(DOCS, { recursive: true });
      await page.screenshot({ path: `${DOCS}chain-en.png` });
    }
  }, { viewport: { width: 1280, height: 800 } });
});

test('a course page\'s 640×480 embed with panels=view,joints,chain: the chain panel shows and nothing leaves it', async () => {
  const { page, context, errors } = await openPage(browser, '/?embed=1&panels=view,joints,chain', { viewport: { width: 640, height: 480 } });
  try {
    await ready(page, errors);
    assert.ok(await page.locator('#chain-panel').isVisible());
    assert.ok(await page.locator('#dh-edit').isVisible());
    const out = await page.evaluate(() => {
      const panel = document.getElementById('chain-panel').getBoundingClientRect();
      const bad = [...document.querySelectorAll('#chain-panel *')].filter((el) => {
        if (el.closest('.visually-hidden')) return false;
        const r = el.getBoundingClientRect();
        return (r.width > 0 || r.height > 0) && (r.left < panel.left - 0.5 || r.right > panel.right + 0.5);
      }).map((el) => el.tagName);
      return { bad, overflow: document.documentElement.scrollWidth - innerWidth };
    });
    assert.deepEqual(out, { bad: [], overflow: 0 });
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
