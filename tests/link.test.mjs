// Links that keep their state, and exercises: the address bar follows the
// page (pose, units, model, goal, locks, the program, packed), opening the
// link restores exactly that state, a malformed link restores what it can
// and says what it ignored, and "Share as exercise" makes an embed link
// with the goal. Real gestures in headless Chromium; numbers from the wasm
// module in Node.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { launchWithOracle, closeOracle, DEG, jointBoxes, readout, noticeTexts, brokenText, pageRunner, frames } from './support/pendant.mjs';
import { unpackProgram } from '../web/program/packing.js';

let browser;
let P;
let robot;
before(async () => ({ browser, P, robot } = await launchWithOracle()));
after(() => closeOracle({ browser, robot }));

const withPage = pageRunner(() => browser, 'link');
const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));
/**
 * The page's address once it has caught up with the state. The writes are
 * throttled (link.js), so this looks frame by frame until the address bar
 * carries the program as the page has it now: the program is the last thing
 * the test changes, and every write takes the whole state as it is then.
 */
async function settledUrl(page) {
  const want = await page.evaluate(() => JSON.stringify(window.pendant.program()));
  for (let tries = 0; ; tries++) {
    const href = await page.evaluate(() => location.href);
    const prog = new URL(href).searchParams.get('prog');
    if (prog !== null && (await unpackProgram(prog).catch(() => null)) === want) return href;
    // 600 frames: 10 s at 60 Hz, far past the 250 ms throttle.
    assert.ok(tries < 600, `the address bar never caught up with the program: ${href}`);
    await frames(page, 1);
  }
}

test('the address bar follows the pose, units and program; the link restores exactly that state', async () => {
  await withPage('/?q=10,-20,-30,40,50,60', async ({ page, context }) => {
    // Drag J2's slider, switch to radians and millimetres, teach two points and a move.
    const slider = page.locator('#joint-2-slider');
    await slider.scrollIntoViewIfNeeded();
    const box = await slider.boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.63, box.y + box.height / 2, { steps: 6 });
    await page.mouse.up();
    await page.click('label[for="unit-rad"]');
    await page.click('label[for="unit-mm"]');
    await page.click('#points-teach');
    await page.click('#points-add-paper');
    await page.click('#program-add-movej');
    const url = await settledUrl(page);
    const params = new URL(url).searchParams;
    assert.equal(params.get('unit'), 'rad');
    assert.equal(params.get('length'), 'mm');
    assert.ok(params.get('prog')?.length > 20, 'the program is in the link');
    const q = await getQ(page);
    const inLink = params.get('q').split(',').map(Number);
    assert.ok(q.every((v, i) => Math.abs(v - inLink[i]) <= 1e-12), `q in the link (rad): ${params.get('q')}`);
    const shown = { boxes: await jointBoxes(page), readout: await readout(page), program: await page.evaluate(() => window.pendant.program()) };

    // Open the link in a fresh context (no localStorage): the same state.
    const fresh = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    try {
      const again = await fresh.newPage();
      await again.goto(url);
      await again.waitForFunction(() => performance.getEntriesByName('first-frame').length > 0);
      await again.waitForFunction(() => window.pendant.program().points.length > 0);
      const q2 = await getQ(again);
      assert.ok(q2.every((v, i) => Math.abs(v - q[i]) <= 1e-12), `restored q ${q2} vs ${q}`);
      assert.deepEqual(await jointBoxes(again), shown.boxes);
      assert.deepEqual(await readout(again), shown.readout);
      assert.deepEqual(await again.evaluate(() => window.pendant.program()), shown.program);
      assert.deepEqual(await noticeTexts(again), [], 'a good link raises no notice');
      assert.equal(await again.locator('#unit-rad').isChecked(), true);
    } finally {
      await fresh.close();
    }
    void context;
  });
});

test('a malformed link restores what it can and says what it ignored', async () => {
  const path = '/?q=0,-45,-30,0,45,0&goal=1,2,3&tol=-1,2&lock=2,9&model=bogus&length=ft&prog=%%%not-a-program&origin=javascript:alert(1)';
  await withPage(path, async ({ page }) => {
    const q = await getQ(page);
    assert.ok([0, -45, -30, 0, 45, 0].every((v, i) => Math.abs(q[i] - v / DEG) < 1e-12), 'q applied');
    await page.waitForFunction(() => [...document.querySelectorAll('.notice-text')].some((e) => e.textContent.includes('program')));
    const notes = (await noticeTexts(page)).join('\n');
    for (const name of ['goal=', 'tol=', 'lock=', 'model=', 'length=', 'origin=', 'program']) {
      assert.ok(notes.includes(name), `says it ignored ${name}:\n${notes}`);
    }
    assert.deepEqual(await brokenText(page, { exceptNotices: false }), []);
    assert.equal(await page.locator('#goal-status').isVisible(), false, 'no goal');
    assert.equal(await page.locator('#joint-2-slider').isDisabled(), false, 'no lock from a bad list');
  });
});

test('an exercise link: goal status, locked joints, reached when the student gets there', async () => {
  const qB = Array.from(robot.named('qB'));
  const goalq = qB.map((v) => +(v * DEG).toFixed(10)).join(',');
  // Start at qB with J1 off by 3°: J1 is free, J2 and J3 locked.
  const start = qB.map((v, i) => (i === 0 ? v * DEG - 3 : v * DEG)).join(',');
  await withPage(`/?q=${start}&goalq=${goalq}&lock=2,3&tol=5,2&length=mm`, async ({ page }) => {
    const status = page.locator('#goal-status');
    await status.waitFor();
    assert.match(await status.textContent(), /away/);
    assert.equal(await page.locator('#joint-2-slider').isDisabled(), true);
    assert.equal(await page.locator('#joint-3-slider').isDisabled(), true);
    // Type J1's goal value in its box, as a student would.
    const box = page.locator('#joint-1-value');
    await box.fill((qB[0] * DEG).toFixed(2));
    await box.press('Enter');
    await page.waitForFunction(() => document.getElementById('goal-status').classList.contains('goal-reached'));
    const q = await getQ(page);
    const d = P.poseDistance(robot.fkine(q), robot.fkine(qB));
    assert.ok(d.pos <= 0.005 && d.ang <= 2 / DEG, JSON.stringify(d));
    assert.match(await page.locator('#goal-text').textContent(), /reached/i);
    // A preset that would turn J2 is refused, with the reason.
    await page.click('#presets button >> nth=0');
    assert.ok((await noticeTexts(page)).some((n) => /J[23] is locked/.test(n)), (await noticeTexts(page)).join('\n'));
    assert.ok(Math.abs((await getQ(page))[1] - qB[1]) < 1e-12);
  });
});

test('"Share as exercise" gives an embed link that opens at this pose with the goal', async () => {
  await withPage('/?q=0,-45,-30,0,45,0', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await page.locator('#goal-set-joints').scrollIntoViewIfNeeded();
    await page.click('#goal-set-joints'); // the goal: this pose, as joints
    assert.match(await page.locator('#goal-text').textContent(), /reached/i);
    // Move to a start pose and lock J4.
    await page.locator('#joint-1-value').fill('30');
    await page.locator('#joint-1-value').press('Enter');
    await page.check('#lock-4');
    await page.click('#share-exercise');
    const link = await page.locator('#share-url').inputValue();
    assert.equal(await page.evaluate(() => navigator.clipboard.readText()), link);
    const p = new URL(link).searchParams;
    assert.equal(p.get('embed'), '1');
    assert.equal(p.get('lock'), '4');
    assert.equal(p.get('panels'), 'view,joints,readout');
    assert.ok(p.get('goalq'));
    const embed = await context.newPage();
    await embed.setViewportSize({ width: 640, height: 480 });
    await embed.goto(link);
    await embed.locator('#goal-status').waitFor();
    assert.match(await embed.locator('#goal-status').textContent(), /away/);
    assert.equal(await embed.locator('#joint-4-slider').isDisabled(), true);
    const q = await getQ(embed);
    assert.ok(Math.abs(q[0] - 30 / DEG) < 1e-12);
  });
});
