// Issue 16 §4, touch, with real gestures in Chromium: on a 390 × 844 phone a
// finger grabs the tool within a 44 × 44 CSS px square (the mouse's hit test
// left it 0 px² there), and the hint under the view speaks of fingers, not of
// a wheel or a right button, in both languages. (Ghost arms: ghosts.test.mjs.)

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { launchWithOracle, closeOracle, pageRunner, SCREENSHOTS } from './support/pendant.mjs';

let browser;
let robot;
before(async () => ({ browser, robot } = await launchWithOracle()));
after(() => closeOracle({ browser, robot }));

const withPage = pageRunner(() => browser, 'touch');
const PHONE = { viewport: { width: 390, height: 844 }, context: { hasTouch: true, isMobile: true } };
const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));

/** The centre of the region where a finger grabs the tool (the Viewer's touch hit test), page px. */
async function toolTarget(page) {
  return page.evaluate(() => {
    const c = document.getElementById('view');
    const r = c.getBoundingClientRect();
    // Around the drawn arm only (a target reaches at most 22 px beyond it), every 2 px.
    const b = window.pendant.armBounds();
    const [x0, x1] = [Math.max(0, b.x - 40), Math.min(r.width, b.x + b.width + 40)];
    const [y0, y1] = [Math.max(0, b.y - 40), Math.min(r.height, b.y + b.height + 40)];
    let n = 0;
    let sx = 0;
    let sy = 0;
    for (let y = y0; y < y1; y += 2) {
      for (let x = x0; x < x1; x += 2) {
        if (window.pendant.grabAt(x, y, true)?.kind === 'tool') {
          n += 1;
          sx += x;
          sy += y;
        }
      }
    }
    return n === 0 ? null : { area: n * 4, x: r.left + sx / n, y: r.top + sy / n };
  });
}

for (const [pose, q] of [['qA', [0, 0, 0, 0, 0, 0]], ['qB', [90, 0, -90, 0, 0, 0]], ['qn', [0, -45, -30, 0, 45, 0]]]) {
  test(`on a 390 px phone at ${pose} a finger 15 px beside the tool point drags the tool`, async () => {
    await withPage(`/?q=${q.join(',')}`, async ({ page }) => {
      const cdp = await page.context().newCDPSession(page);
      const touch = (type, points) =>
        cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
      await page.locator('#view').scrollIntoViewIfNeeded();
      const target = await toolTarget(page);
      assert.ok(target && target.area >= 44 * 44, `the tool's touch target ${target?.area} px² ≥ 44 × 44`);
      const q0 = await getQ(page);
      const p0 = robot.fkine(Float64Array.from(q0));
      // A finger lands 15 px right of the target's centre (outside the mouse's 14 px) and drags up.
      const [x, y] = [target.x + 15, target.y];
      await touch('touchStart', [[x, y]]);
      for (let i = 1; i <= 5; i++) await touch('touchMove', [[x, y - 4 * i]]);
      await touch('touchEnd', []);
      const q1 = await getQ(page);
      const p1 = robot.fkine(Float64Array.from(q1));
      const moved = Math.hypot(p1[3] - p0[3], p1[7] - p0[7], p1[11] - p0[11]);
      // qB is the stretched arm: a grabbed tool cannot go up there, and the drag says why
      const stopped = await page.locator('#drag-reason').isVisible();
      assert.ok(moved > 0.02 || stopped, `the tool moved with the finger (${(moved * 1000).toFixed(1)} mm) or said why not`);
      if (!stopped) assert.ok(p1[11] > p0[11], 'up, as the finger went');
      if (pose === 'qA') await page.screenshot({ path: `${SCREENSHOTS}phone-touch-qA.png` });
    }, PHONE);
  });
}

for (const lang of ['en', 'zh']) {
  test(`the phone's hint speaks of fingers, not a wheel or a right button (${lang})`, async () => {
    await withPage(`/?lang=${lang}`, async ({ page }) => {
      const hints = await page.$$eval('.view-hint', (els) => els.filter((e) => e.checkVisibility()).map((e) => e.textContent));
      assert.equal(hints.length, 1, `one hint shown: ${hints}`);
      assert.doesNotMatch(hints[0], /wheel|right|滚轮|右键/i);
      assert.match(hints[0], lang === 'en' ? /pinch/ : /捏合/);
    }, PHONE);
    // and a desktop keeps the mouse's words
    await withPage(`/?lang=${lang}`, async ({ page }) => {
      const hints = await page.$$eval('.view-hint', (els) => els.filter((e) => e.checkVisibility()).map((e) => e.textContent));
      assert.equal(hints.length, 1);
      assert.match(hints[0], lang === 'en' ? /wheel/ : /滚轮/);
    });
  });
}
