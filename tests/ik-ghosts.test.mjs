// Every IK solution as a ghost arm (issue 10 §2): solving a pose draws the
// other solutions translucent; the mouse over a ghost highlights its row,
// over a row its ghost; clicking a ghost applies that solution. Real mouse
// gestures in headless Chromium; the solutions come from the wasm module in
// Node.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { launchWithOracle, closeOracle, DEG, pageRunner } from './support/pendant.mjs';

let browser;
let P;
let robot;
before(async () => ({ browser, P, robot } = await launchWithOracle()));
after(() => closeOracle({ browser, robot }));

const withPage = pageRunner(() => browser, 'ik-ghosts');
const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));
/** A generic pose: all eight solutions distinct, several inside the limits. */
const GENERIC = [20, -40, -40, 10, 30, 20];

/** Moves the mouse over the canvas on a grid until it is over a ghost; returns the point and the row it lit. */
async function findGhost(page, skipRows = []) {
  const box = await page.locator('#view').boundingBox();
  for (let gy = 0.15; gy < 0.95; gy += 0.03) {
    for (let gx = 0.1; gx < 0.95; gx += 0.03) {
      const x = box.x + gx * box.width;
      const y = box.y + gy * box.height;
      await page.mouse.move(x, y);
      // the view tests what the mouse is over once an animation frame
      const lit = await page.evaluate(async () => {
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        return {
          over: document.getElementById('view').classList.contains('over-ghost'),
          row: [...document.querySelectorAll('#ik-tbody tr')].findIndex((tr) => tr.classList.contains('hovered')),
        };
      });
      if (lit.over && lit.row >= 0 && !skipRows.includes(lit.row)) return { x, y, row: lit.row };
    }
  }
  return null;
}

test('solving draws the other solutions as ghosts; hover links ghost and row; a click on a ghost applies it', async () => {
  const q0 = GENERIC.map((v) => v / DEG);
  const expected = robot.ikine(robot.fkine(q0), q0);
  await withPage(`/?q=${GENERIC.join(',')}`, async ({ page }) => {
    await page.locator('#ik-use-current').scrollIntoViewIfNeeded();
    await page.click('#ik-use-current');
    await page.click('#ik-solve');
    const rows = page.locator('#ik-tbody tr');
    assert.equal(await rows.count(), 8);
    await page.locator('#view').scrollIntoViewIfNeeded();
    // The view with the ghosts differs from the view without them.
    const withGhosts = await page.locator('#view').screenshot();
    await page.uncheck('#ik-ghost');
    const without = await page.locator('#view').screenshot();
    assert.notDeepEqual(withGhosts, without, 'the ghosts are drawn');
    await page.check('#ik-ghost');

    // Find an applicable ghost by moving the mouse over the view.
    let hit = null;
    const tried = [];
    for (;;) {
      hit = await findGhost(page, tried);
      assert.ok(hit, 'a ghost arm under the mouse somewhere in the view');
      const inside = await rows.nth(hit.row).locator('button').isEnabled();
      if (inside) break;
      tried.push(hit.row);
    }
    // Hovering its row (and leaving) moves the highlight.
    await page.mouse.move(0, 0);
    assert.equal(await page.locator('#ik-tbody tr.hovered').count(), 0);
    await rows.nth(hit.row).hover();
    assert.equal(await page.locator('#ik-tbody tr.hovered').count(), 1);

    // Click the ghost: the arm takes that solution.
    await page.mouse.click(hit.x, hit.y);
    const config = await rows.nth(hit.row).getAttribute('data-config');
    const want = expected.find((s) => s.config === config);
    const q = await getQ(page);
    assert.ok(want.q.every((v, i) => Math.abs(v - q[i]) < 1e-12), `applied ${config}: ${q} vs ${Array.from(want.q)}`);
    assert.notEqual(config, robot.configuration(q0));
    await page.screenshot({ path: 'tests/screenshots/ik-ghosts.png' });
  });
});

test('the mouse over a taught point shows its ghost arm in the view', async () => {
  await withPage('/', async ({ page }) => {
    await page.click('#points-add-paper'); // qA and qB; the arm is at qA
    await page.locator('#view').scrollIntoViewIfNeeded();
    const plain = await page.locator('#view').screenshot();
    const row = page.locator('#point-list .point-row').nth(1); // qB
    await row.hover();
    const over = await page.locator('#view').screenshot();
    assert.notDeepEqual(over, plain, 'the point’s ghost is drawn');
    await page.mouse.move(1, 1);
    assert.deepEqual(await page.locator('#view').screenshot(), plain, 'and gone when the mouse leaves');
  });
});
