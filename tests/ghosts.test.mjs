// Issue 16 §4, ghost arms, with real gestures in Chromium: the IK panel's
// ghosts belong to the arm it solved for — a slider, a playback (anything but
// the panel's own Apply) clears them; the mouse over a ghost shows a pointer
// (a click applies it), not the camera's grab; the hovered row's ghost is
// drawn over the others. (Touch targets: touch.test.mjs.)

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { launchWithOracle, closeOracle, pageRunner, SCREENSHOTS } from './support/pendant.mjs';

let browser;
let robot;
before(async () => ({ browser, robot } = await launchWithOracle()));
after(() => closeOracle({ browser, robot }));

const withPage = pageRunner(() => browser, 'ghosts');
const GENERIC = [20, -40, -40, 10, 30, 20];
const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));
/** Two animation frames: the view tests what the mouse is over once a frame, and draws in the next. */
const frames = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

async function solveHere(page) {
  await page.locator('#ik-use-current').scrollIntoViewIfNeeded();
  await page.click('#ik-use-current');
  await page.click('#ik-solve');
  assert.equal(await page.locator('#ik-tbody tr').count(), 8);
  await page.locator('#view').scrollIntoViewIfNeeded();
}

/** Moves the mouse over the view on a grid until it is over a ghost; the point, or null. */
async function findGhost(page) {
  const box = await page.locator('#view').boundingBox();
  for (let gy = 0.15; gy < 0.95; gy += 0.06) {
    for (let gx = 0.1; gx < 0.95; gx += 0.05) {
      const x = box.x + gx * box.width;
      const y = box.y + gy * box.height;
      await page.mouse.move(x, y);
      await frames(page);
      if (await overGhost(page)) return { x, y };
    }
  }
  return null;
}
const overGhost = (page) => page.locator('#view').evaluate((c) => c.classList.contains('over-ghost'));
const cursor = (page) => page.locator('#view').evaluate((c) => getComputedStyle(c).cursor);

test('the mouse over a ghost shows a pointer; a slider moving the arm clears the ghosts', async () => {
  await withPage(`/?q=${GENERIC.join(',')}`, async ({ page }) => {
    await solveHere(page);
    const hit = await findGhost(page);
    assert.ok(hit, 'a ghost under the mouse somewhere');
    assert.equal(await cursor(page), 'pointer', 'a ghost is a click target');
    // away from everything: the camera's grab
    const box = await page.locator('#view').boundingBox();
    await page.mouse.move(box.x + 4, box.y + 4);
    await frames(page);
    assert.equal(await cursor(page), 'grab');

    // A slider step (keyboard on the J1 slider) moves the arm: the ghosts go.
    const q0 = await getQ(page);
    await page.locator('.joint-slider').first().focus();
    await page.keyboard.press('ArrowRight');
    assert.notDeepEqual(await getQ(page), q0, 'the arm moved');
    await page.mouse.move(hit.x, hit.y);
    await frames(page);
    assert.equal(await overGhost(page), false, 'no ghost where one was');
    assert.equal(await findGhost(page), null, 'no ghost anywhere');
    assert.match(await page.locator('#ik-message').textContent(), /solve again/);
    // Solving again draws them again.
    await solveHere(page);
    assert.ok(await findGhost(page), 'ghosts after a new Solve');
    await page.screenshot({ path: `${SCREENSHOTS}ghost-pointer.png` });
  });
});

test('a playback clears the ghosts; applying a solution keeps the others', async () => {
  await withPage(`/?q=${GENERIC.join(',')}`, async ({ page }) => {
    await solveHere(page);
    // Apply one of the other solutions inside the limits: the ghosts stay (the arm is at one).
    const rows = page.locator('#ik-tbody tr');
    const q0 = await getQ(page);
    for (let i = 0; i < 8; i++) {
      const btn = rows.nth(i).locator('button');
      if (!(await btn.isEnabled()) || (await rows.nth(i).evaluate((tr) => tr.classList.contains('current')))) continue;
      await btn.click();
      break;
    }
    assert.notDeepEqual(await getQ(page), q0, 'a solution applied');
    await page.locator('#view').scrollIntoViewIfNeeded();
    assert.ok(await findGhost(page), 'the other solutions still shown');

    // The paper's A→B playback moves the arm: the ghosts go.
    await page.locator('#traj-paper').scrollIntoViewIfNeeded();
    await page.click('#traj-paper');
    await page.click('#traj-play');
    await page.waitForFunction(() => document.getElementById('traj-play').getAttribute('aria-pressed') !== 'true'
      && window.pendant.getQ()[0] > 1.5, null, { timeout: 20_000 });
    await page.locator('#view').scrollIntoViewIfNeeded();
    assert.equal(await findGhost(page), null, 'no ghost after the playback');
  });
});

test('at pose B the hovered row’s ghost is drawn over the others', async () => {
  await withPage('/?q=90,0,-90,0,0,0', async ({ page }) => {
    await solveHere(page);
    const canvas = page.locator('#view');
    const rows = page.locator('#ik-tbody tr');
    const shots = [];
    for (const i of [1, 4]) {
      await rows.nth(i).hover();
      await frames(page);
      shots.push(await canvas.screenshot({ path: `${SCREENSHOTS}ghosts-qB-row${i}.png` }));
    }
    assert.notDeepEqual(shots[0], shots[1], 'each hovered row shows its own ghost');
  });
});
