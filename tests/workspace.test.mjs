// The workspace in the page (issue 10 §5): the view toolbar's Workspace box
// draws the shell (a real click, compared as canvas screenshots), and the IK
// panel says how far outside the workspace a typed target is, in the page's
// length unit and language. Screenshots go to tests/screenshots/.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';

import { launchWithOracle, closeOracle, pageRunner, SCREENSHOTS } from './support/pendant.mjs';

let browser;
let P;
let robot;
before(async () => ({ browser, P, robot } = await launchWithOracle()));
after(() => closeOracle({ browser, robot }));

const withPage = pageRunner(() => browser, 'workspace');
const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

test('the Workspace box draws the shell and hides it again', async () => {
  await withPage('/?q=0,-45,-30,0,45,0', async ({ page }) => {
    const box = page.locator('#show-workspace');
    assert.equal(await box.isChecked(), false, 'off by default');
    const view = page.locator('#view');
    await view.scrollIntoViewIfNeeded();
    const before = await view.screenshot({ path: join(SCREENSHOTS, 'workspace-off.png') });
    await box.click();
    assert.equal(await box.isChecked(), true);
    await frame(page);
    const on = await view.screenshot({ path: join(SCREENSHOTS, 'workspace-on.png') });
    assert.notDeepEqual(on, before, 'the shell changes the drawn view');
    await box.click();
    await frame(page);
    const off = await view.screenshot();
    assert.notDeepEqual(off, on, 'unticked, the shell is gone');
  });
});

async function solveFar(page) {
  for (const [id, v] of [['ik-x', '1200'], ['ik-y', '0'], ['ik-z', '300'], ['ik-roll', '0'], ['ik-pitch', '0'], ['ik-yaw', '0']]) {
    await page.locator(`#${id}`).scrollIntoViewIfNeeded();
    await page.fill(`#${id}`, v);
  }
  await page.click('#ik-solve');
  const message = page.locator('#ik-message');
  await message.waitFor({ state: 'visible' });
  await page.screenshot({ path: join(SCREENSHOTS, `workspace-ik-${await page.evaluate(() => document.documentElement.lang)}.png`) });
  return message.textContent();
}

test('the IK panel says how far outside the workspace a typed target is (mm, English and Chinese)', async () => {
  const d = robot.workspaceDistance([1.2, 0, 0.3]);
  const shown = `${(d * 1000).toFixed(1)} mm`;
  await withPage('/?length=mm&lang=en', async ({ page }) => {
    const text = await solveFar(page);
    assert.match(text, /outside the workspace/, text);
    assert.ok(text.includes(shown), `${text} has ${shown}`);
  });
  await withPage('/?length=mm&lang=zh', async ({ page }) => {
    const text = await solveFar(page);
    assert.ok(text.includes('工作空间之外') && text.includes(shown), text);
  });
  // In metres the same distance in metres.
  await withPage('/?lang=en', async ({ page }) => {
    for (const [id, v] of [['ik-x', '1.2'], ['ik-y', '0'], ['ik-z', '0.3'], ['ik-roll', '0'], ['ik-pitch', '0'], ['ik-yaw', '0']]) {
      await page.locator(`#${id}`).scrollIntoViewIfNeeded();
      await page.fill(`#${id}`, v);
    }
    await page.click('#ik-solve');
    const text = await page.locator('#ik-message').textContent();
    assert.match(text, /0\.\d+ m outside the workspace\b/, text);
  });
});
