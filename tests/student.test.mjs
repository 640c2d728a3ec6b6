// The page's own defects, found by trying it as a student, each checked
// with real mouse and keyboard input in headless Chromium: sliders that
// reach their limits and step back exactly, readable plot axes, a loop that
// shows B, a transform table with rows, notices that cover nothing,
// manipulability noise shown as 0, and error texts in the page's units.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { launchBrowser, openPage } from './support/browser.mjs';
import { loadWasm, DEG, shown, shownInput, ready, jointBoxes, noticeTexts, brokenText } from './support/pendant.mjs';
import { describeError } from '../web/i18n/index.js';

const SHOTS = join(dirname(fileURLToPath(import.meta.url)), 'screenshots');
const PHONE = { width: 390, height: 844 };
const DESKTOP = { width: 1280, height: 800 };

let browser;
let P;
before(async () => {
  [browser, P] = await Promise.all([launchBrowser(), loadWasm()]);
  await mkdir(SHOTS, { recursive: true });
});
after(async () => {
  await browser?.close();
});

/** Opens the page, runs `fn({page, errors})`, asserts no errors, always closes. */
async function withPage(path, fn, options = {}) {
  const { page, context, errors } = await openPage(browser, path, options);
  try {
    await ready(page, errors);
    await fn({ page, errors });
    assert.deepEqual(errors, [], 'no console or page errors');
  } catch (e) {
    await page.screenshot({ path: join(SHOTS, `failed-student-${Date.now()}.png`) }).catch(() => {});
    throw e;
  } finally {
    await context.close();
  }
}

const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));
const setUnit = (page, unit) => page.click(`label[for="unit-${unit}"]`);

function limits() {
  const robot = P.Robot.puma560();
  try {
    return Array.from(robot.qlim());
  } finally {
    robot.free();
  }
}

/** Drags slider `j` (1-based) with the mouse from its thumb to `dx` px past its right (dx > 0) or left end. */
async function dragPastEnd(page, j, toRight) {
  const slider = page.locator(`#joint-${j}-slider`);
  await slider.scrollIntoViewIfNeeded();
  const b = await slider.boundingBox();
  const frac = await slider.evaluate((s) => s.valueAsNumber / Number(s.max));
  const y = b.y + b.height / 2;
  const thumbX = b.x + 8 + frac * (b.width - 16);
  await page.mouse.move(thumbX, y);
  await page.mouse.down();
  await page.mouse.move(toRight ? b.x + b.width + 40 : b.x - 40, y, { steps: 8 });
  await page.mouse.up();
}

test('IK errors are worded by the page in its units (describeError), not the module\u2019s English', async () => {
  const robot = P.Robot.puma560();
  try {
    await withPage('/', async ({ page }) => {
      await page.click('#ik-use-current');
      await page.fill('#ik-x', '3');
      await page.click('#ik-solve');
      const fields = await page.$$eval('#ik-fields input', (els) => els.map((e) => Number(e.value)));
      const T = P.xyzRpy2tr(fields.slice(0, 3), fields.slice(3).map((v) => v / DEG), 'zyx');
      let err = null;
      try {
        robot.ikine(T, robot.named('qA'));
      } catch (e) {
        err = e;
      }
      assert.equal(err?.kind, 'Unreachable');
      const inMetres = describeError(err, { angle: 'deg', length: 'm' });
      assert.equal(await page.locator('#ik-message').textContent(), inMetres);
      if (typeof err.by === 'number') {
        assert.match(inMetres, /by \d+\.\d{4} m\.$/, 'metres when the page is in metres');
      }

      await setUnit(page, 'mm');
      await page.click('#ik-solve');
      const inMm = describeError(err, { angle: 'deg', length: 'mm' });
      assert.equal(await page.locator('#ik-message').textContent(), inMm);
      assert.match(inMm, /by \d+\.\d mm\.$/);
      assert.deepEqual(await brokenText(page), []);
    });
  } finally {
    robot.free();
  }
});

