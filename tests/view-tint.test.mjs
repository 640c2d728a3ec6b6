// "Before it happens" in the page: the joints typed to their lower limits put
// the forearm against the pedestal, and the joint panel says so under the
// sliders (#joints-collision, from robot.selfCollisions) while the view tints
// every body at its limit red; a pose inside the limits with the wrist in the
// pedestal is worded as a collision; pose A clears the line. In Chinese the
// bodies are worded from the Chinese catalogue. Screenshots of each go to
// tests/screenshots/ (view-tint-*.png).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';

import { launchBrowser } from './support/browser.mjs';
import { loadWasm, DEG, pageRunner, SCREENSHOTS } from './support/pendant.mjs';

let browser;
let P;
before(async () => {
  [browser, P] = await Promise.all([launchBrowser(), loadWasm()]);
  await mkdir(SCREENSHOTS, { recursive: true });
});
after(async () => {
  await browser?.close();
});

const withPage = pageRunner(() => browser, 'view-tint');

function lowerLimitsDeg() {
  const robot = P.Robot.puma560();
  try {
    const qlim = Array.from(robot.qlim());
    return [0, 1, 2, 3, 4, 5].map((i) => qlim[2 * i] * DEG);
  } finally {
    robot.free();
  }
}

/** The collision line: shown?, its text and kind. */
const line = (page) => page.$eval('#joints-collision', (el) => ({
  hidden: el.hidden || getComputedStyle(el).display === 'none',
  text: el.textContent,
  kind: el.dataset.kind,
  role: el.getAttribute('role'),
}));

/** How many canvas pixels are the view's red (limit or contact), not the triads' thin x axes. */
const redPixels = (page) => page.$eval('#view', (canvas) => {
  const ctx = canvas.getContext('2d');
  const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
  let n = 0;
  for (let i = 0; i < data.length; i += 4) {
    const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
    if (r > 120 && r > 2.2 * g && r > 2.2 * b) n++;
  }
  return n;
});

/** The whole view and, beside it, the joint panel with its line. */
async function shot(page, name) {
  await page.locator('#view').screenshot({ path: join(SCREENSHOTS, `view-tint-${name}.png`) });
  await page.locator('#joints-panel').screenshot({ path: join(SCREENSHOTS, `view-tint-${name}-joints.png`) });
}

test('the lower limits: the joint panel warns of the forearm at the pedestal, the view turns red', async () => {
  await withPage('/', async ({ page }) => {
    const a = await line(page);
    assert.equal(a.hidden, true, 'nothing near at the start pose');
    assert.equal(a.role, 'status');
    const redAtStart = await redPixels(page);

    // Through the URL (typed one by one, the joints now stop at the floor on the way there).
    await page.goto(new URL(`/?q=${lowerLimitsDeg().join(',')}`, page.url()).href);
    await page.waitForFunction(() => performance.getEntriesByName('first-frame').length > 0);
    const l = await line(page);
    assert.equal(l.hidden, false);
    assert.equal(l.kind, 'near');
    assert.match(l.text, /^Close to a collision: forearm \(link 3\) is 0\.019 m from the pedestal/);
    const red = await redPixels(page);
    assert.ok(red > redAtStart + 2000, `every body at its limit is red: ${redAtStart} → ${red} px`);
    await shot(page, 'lower-limits');

    // millimetres when the page is in millimetres
    await page.click('label[for="unit-mm"]');
    assert.match((await line(page)).text, /forearm \(link 3\) is 19 mm from the pedestal/);

    // inside the limits, the wrist bent down into the pedestal: a collision (put there by a
    // link: a typed joint now stops at the contact instead)
    const goPose = async (q) => {
      await page.goto(new URL(`/?length=mm&q=${q.join(',')}`, page.url()).href);
      await page.waitForFunction(() => performance.getEntriesByName('first-frame').length > 0);
    };
    await goPose([-150, 30, 25, 0, -70, 0]);
    const c = await line(page);
    assert.equal(c.kind, 'contact');
    assert.equal(c.text, 'Collision: wrist (link 5) hits the pedestal (30 mm deep).');
    await shot(page, 'wrist-in-pedestal');

    // the forearm and wrist through the floor: several pairs, counted past three
    await goPose([0, 45, -60, 0, 0, 0]);
    const f = await line(page);
    assert.equal(f.kind, 'contact');
    assert.match(f.text, /^Collision: wrist \(link 4\) hits the floor \(\d+ mm deep\); .*; 1 more\.$/);
    await shot(page, 'through-the-floor');

    // pose A (a preset button) clears it
    await page.click('#presets .preset >> text="A"');
    assert.equal((await line(page)).hidden, true);
  });
});

test('in Chinese the bodies are worded from the Chinese catalogue', async () => {
  await withPage(`/?lang=zh&q=${lowerLimitsDeg().join(',')}`, async ({ page }) => {
    const l = await line(page);
    assert.equal(l.hidden, false);
    assert.match(l.text, /^接近碰撞：前臂（连杆 3）距底座仅 0\.019 m/);
    assert.doesNotMatch(l.text, /forearm|pedestal|link/);
    await shot(page, 'lower-limits-zh');
  });
});

test('the singularity labels and the tints follow their setVisible parts', async () => {
  await withPage('/', async ({ page }) => {
    const r = await page.evaluate(async () => {
      const api = await import('./pkg/puma560.js');
      const canvas = document.createElement('canvas');
      canvas.style.cssText = 'width: 400px; height: 300px; position: fixed; left: 0; top: 0';
      document.body.append(canvas);
      const viewer = new api.Viewer(canvas, 1);
      const robot = api.Robot.puma560();
      const frame = () => {
        viewer.draw();
        const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
        let h = 0;
        for (let i = 0; i < data.length; i += 7) h = (h * 31 + data[i]) >>> 0;
        return h;
      };
      viewer.setPose(robot, robot.named('qA')); // wrist-singular: the wrist label shows
      const on = frame();
      const out = {};
      for (const part of ['singularities', 'limits', 'collisions']) {
        viewer.setVisible(part, false);
        out[part] = { redraw: viewer.needsRedraw(), off: frame() };
        viewer.setVisible(part, true);
        out[part].back = frame();
      }
      viewer.setSingularityNames('腕部', '肘部', '肩部');
      out.renamed = frame();
      viewer.free();
      robot.free();
      return { on, ...out };
    });
    assert.equal(r.singularities.redraw, true);
    assert.notEqual(r.singularities.off, r.on, 'the wrist label goes');
    assert.equal(r.singularities.back, r.on, 'and comes back');
    // at qA no joint is near a limit and nothing is near contact: those parts change nothing
    assert.equal(r.limits.off, r.on);
    assert.equal(r.collisions.off, r.on);
    assert.notEqual(r.renamed, r.on, 'the label in other words');
  });
});

test('the Singularities box hides the singularity labels and brings them back', async () => {
  // Pose A has θ5 = 0: the wrist label shows beside joint 5, in the palette's "near" colour
  // (#9A5B00, its text, plate edge and ring); nothing else in the view is drawn in it.
  await withPage('/', async ({ page }) => {
    const box = page.locator('#show-singularities');
    assert.equal(await box.isChecked(), true, 'on by default');
    await page.locator('#view').scrollIntoViewIfNeeded();
    const nearPixels = () => page.$eval('#view', async (canvas) => {
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
      let n = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (Math.abs(data[i] - 0x9a) < 8 && Math.abs(data[i + 1] - 0x5b) < 8 && data[i + 2] < 8) n++;
      }
      return n;
    });
    const on = await nearPixels();
    assert.ok(on > 50, `the label and ring are drawn: ${on} px`);
    await box.click();
    const off = await nearPixels();
    await page.locator('#view').screenshot({ path: join(SCREENSHOTS, 'view-tint-singularities-off.png') });
    assert.ok(off < on / 10, `unticked, they are gone: ${on} → ${off} px`);
    await box.click();
    assert.equal(await nearPixels(), on, 'ticked again, drawn as before');
  });
});
