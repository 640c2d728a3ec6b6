// The page fits its screen (issue 9 §1): `?embed=1` fills a 640×480 frame
// without scrolling (degrees, radians, with the readout), `panels=` picks
// the parts, the full page from 360×640 to 2560×1440 keeps the view in sight
// while the sliders, jog buttons and playback are used, nothing overflows
// its panel and phone controls are at least 40 px tall; in an embed the
// wheel scrolls the host page unless the view has focus or Ctrl is held.
//
// PENDANT_SCREENSHOTS=1 also writes docs/screenshots/{embed-640x480,
// phone-390x844,desktop-1280x800}-{en,zh}.png and the embed with the readout
// (committed; the README shows them).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';

import { launchBrowser, pendantUrl } from './support/browser.mjs';
import { pageRunner, ready } from './support/pendant.mjs';
import { PANELS, parsePanels, defaultPanels } from '../web/core/layout.js';

const DOCS = fileURLToPath(new URL('../docs/screenshots/', import.meta.url));
const SAVE = process.env.PENDANT_SCREENSHOTS === '1';

let browser;
before(async () => {
  browser = await launchBrowser();
  if (SAVE) await mkdir(DOCS, { recursive: true });
});
after(async () => {
  await browser?.close();
});

const withPage = pageRunner(() => browser, 'fit');
const EMBED = { width: 640, height: 480 };
const PHONE = { viewport: { width: 390, height: 844 }, context: { hasTouch: true, isMobile: true } };
const README_IFRAME = '/?embed=1&q=90,0,-90,0,0,0';

async function shot(page, name) {
  if (!SAVE) return;
  // Two frames, so that a panel just scrolled on screen (content-visibility) is painted.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.screenshot({ path: `${DOCS}${name}.png` });
}

test('parsePanels: names in any order and case, unknown ones reported, never throws', () => {
  assert.deepEqual(Object.keys(PANELS).sort(), ['chain', 'exercise', 'ik', 'jog', 'joints', 'plots', 'program', 'readout', 'view']);
  assert.deepEqual(parsePanels(null), { panels: null, problems: [] });
  assert.deepEqual(parsePanels('readout,VIEW, joints'), { panels: ['view', 'joints', 'readout'], problems: [] });
  assert.deepEqual(parsePanels('joints,joints'), { panels: ['joints'], problems: [] });
  const odd = parsePanels('view,sliders,,ik,Plots');
  assert.deepEqual(odd.panels, ['view', 'ik', 'plots']);
  assert.deepEqual(odd.problems.map((p) => [p.key, p.params.given]), [['layout.unknownPanels', ['sliders']]]);
  const none = parsePanels('nothing');
  assert.equal(none.panels, null, 'no known name: the defaults');
  assert.deepEqual(none.problems.map((p) => p.key), ['layout.unknownPanels', 'layout.noPanels']);
  assert.deepEqual(parsePanels('').panels, null);
  for (const raw of [undefined, 42, {}, 'x'.repeat(5000), '\u0000,view']) assert.doesNotThrow(() => parsePanels(raw));
  assert.deepEqual(defaultPanels(true), ['view', 'joints']);
  assert.deepEqual(defaultPanels(false), Object.keys(PANELS));
});

/** Scroll sizes, and the six sliders' rects, in the page. */
const fitReport = (page) =>
  page.evaluate(() => {
    const d = document.documentElement;
    const W = innerWidth;
    const H = innerHeight;
    const out = (r) => r.width < 1 || r.height < 1 || r.left < 0 || r.top < 0 || r.right > W || r.bottom > H;
    const sliders = [...document.querySelectorAll('.joint-slider')].map((s) => s.getBoundingClientRect());
    const canvas = document.getElementById('view').getBoundingClientRect();
    return {
      scroll: [d.scrollWidth, d.scrollHeight, document.body.scrollHeight],
      size: [W, H],
      slidersOut: sliders.map((r, i) => (out(r) ? `J${i + 1} ${JSON.stringify(r)}` : null)).filter(Boolean),
      sliders: sliders.length,
      canvas: [canvas.width, canvas.height, out(canvas)],
    };
  });

function assertFits(r, what) {
  assert.ok(r.scroll[0] <= r.size[0] && r.scroll[1] <= r.size[1] && r.scroll[2] <= r.size[1],
    `${what}: scroll ${r.scroll} in ${r.size}`);
  assert.equal(r.sliders, 6, what);
  assert.deepEqual(r.slidersOut, [], `${what}: sliders outside the frame`);
  assert.equal(r.canvas[2], false, `${what}: the canvas is inside the frame`);
}

for (const [name, path] of [
  ['deg', README_IFRAME],
  ['rad', '/?embed=1&unit=rad&q=1.5708,0,-1.5708,0,0,0'],
  ['readout', `${README_IFRAME}&panels=view,joints,readout`],
  ['readout, rad, zh', '/?embed=1&unit=rad&lang=zh&panels=readout,joints,view'],
]) {
  test(`?embed=1 (${name}) fits 640×480 without scrolling`, async () => {
    await withPage(path, async ({ page }) => {
      const r = await fitReport(page);
      assertFits(r, name);
      // The view takes the frame's height beside the sliders.
      assert.ok(r.canvas[1] >= 0.9 * EMBED.height && r.canvas[0] >= 300, `canvas ${r.canvas}`);
      const visible = async (sel) => page.locator(sel).isVisible();
      assert.equal(await visible('#readout-panel'), name.startsWith('readout'));
      for (const sel of ['.topbar', '#jog-panel', '#ik-panel', '#traj-panel', '#points-panel', '#model-panel']) {
        assert.equal(await visible(sel), false, `${sel} is hidden`);
      }
      if (name.startsWith('readout')) {
        // x, y, z and roll, pitch, yaw, inside the frame; no matrix.
        for (const id of ['pose-x', 'pose-y', 'pose-z', 'orient-value-0', 'orient-value-1', 'orient-value-2']) {
          const b = await page.locator(`#${id}`).boundingBox();
          assert.ok(b && b.y + b.height <= EMBED.height && b.x + b.width <= EMBED.width, `${id} ${JSON.stringify(b)}`);
        }
        assert.equal(await visible('#pose-matrix'), false);
      }
      if (name === 'readout') await shot(page, 'embed-640x480-readout-en');
      if (name === 'readout, rad, zh') await shot(page, 'embed-640x480-readout-rad-zh');
      if (name === 'deg') {
        await shot(page, 'embed-640x480-en');
        assert.deepEqual(await page.evaluate(() => document.body.dataset.panels), 'view joints');
      }
    }, { viewport: EMBED });
  });
}

test('applyPanels can be called again: the frame still fits, the chosen panels show', async () => {
  await withPage(`${README_IFRAME}&lang=zh`, async ({ page }) => {
    await shot(page, 'embed-640x480-zh');
    const apply = (panels) => page.evaluate(async (p) => (await import('./core/layout.js')).applyPanels(p, { embed: true }), panels);
    assert.deepEqual(await apply(['readout', 'joints', 'view']), ['view', 'joints', 'readout']);
    assertFits(await fitReport(page), 'again, with the readout');
    assert.ok(await page.locator('#pose-x').isVisible());
    // More than fits: the panels' column scrolls, never the frame.
    await apply(['view', 'joints', 'readout', 'jog', 'ik']);
    const r = await fitReport(page);
    assert.ok(r.scroll[1] <= r.size[1], `scroll ${r.scroll}`);
    assert.ok(await page.locator('#jog-panel').isVisible());
    // Only the view; then the defaults (null).
    assert.deepEqual(await apply(['view']), ['view']);
    const c = await page.locator('#view').boundingBox();
    assert.ok(c.width >= 0.95 * EMBED.width, `view only: ${c.width} px wide`);
    assert.deepEqual(await apply(null), ['view', 'joints']);
    assertFits(await fitReport(page), 'back to the defaults');
  }, { viewport: EMBED });
});

test('an unknown panels= name is a notice in the page\u2019s language, and the rest applies', async () => {
  await withPage('/?panels=view,joints,sliders', async ({ page }) => {
    const notes = await page.$$eval('.notice .notice-text', (els) => els.map((e) => e.textContent));
    assert.ok(notes.some((n) => n.includes('“sliders”')), JSON.stringify(notes));
    assert.equal(await page.locator('#ik-panel').isVisible(), false);
    assert.ok(await page.locator('#joints-panel').isVisible());
  });
});

/** Elements inside a visible panel that stick out of it sideways. */
const overflowing = (page) =>
  page.evaluate(() => {
    const bad = [];
    for (const panel of document.querySelectorAll('.panel')) {
      if (panel.getClientRects().length === 0) continue;
      const p = panel.getBoundingClientRect();
      for (const el of panel.querySelectorAll('*')) {
        if (el.closest('.visually-hidden')) continue;
        const r = el.getBoundingClientRect();
        if (r.width === 0 && r.height === 0) continue;
        if (r.left < p.left - 0.5 || r.right > p.right + 0.5) {
          const name = `${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''}${el.className && typeof el.className === 'string' ? `.${el.className.trim().split(/\s+/).join('.')}` : ''}`;
          bad.push(`#${panel.id}: ${name} ${Math.round(r.left - p.left)}…${Math.round(r.right - p.left)} of ${Math.round(p.width)}`);
        }
      }
    }
    return bad;
  });

/**
 * Scrolls `sel` into view as the browser does for focus, then says whether
 * the control is uncovered and how much of the view's canvas is on screen.
 */
const useAndLook = (page, sel) =>
  page.evaluate((s) => {
    const el = document.querySelector(s);
    el.scrollIntoView({ block: 'nearest' });
    const r = el.getBoundingClientRect();
    const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
    const c = document.getElementById('view').getBoundingClientRect();
    const visH = Math.max(0, Math.min(c.bottom, innerHeight) - Math.max(c.top, 0));
    const visW = Math.max(0, Math.min(c.right, innerWidth) - Math.max(c.left, 0));
    return {
      covered: !(hit && (hit === el || el.contains(hit))),
      hit: hit ? `${hit.tagName}#${hit.id}` : null,
      canvas: [Math.round(c.width), Math.round(c.height)],
      visible: (visH * visW) / Math.max(1, c.width * c.height),
    };
  }, sel);

/** Fills the panels: IK results, the paper's trajectory planned, points and a checked program. */
async function fill(page) {
  await page.click('#ik-use-current');
  await page.click('#ik-solve');
  await page.locator('#ik-results').waitFor();
  await page.click('#traj-paper');
  await page.click('#points-add-paper');
  await page.click('#program-add-movej');
  await page.click('#program-add-movel');
  await page.click('#program-check');
  await page.waitForFunction(() => document.querySelectorAll('.plot-host canvas').length >= 3);
}

const TARGETS = ['#joint-1-slider', '#joint-6-slider', '#jog-x-plus', '#jog-j6-minus', '#traj-play', '#traj-scrub', '#program-run', '#program-scrub'];

for (const [w, h] of [[360, 640], [390, 844], [768, 1024], [1280, 800], [1920, 1080], [2560, 1440]]) {
  test(`the full page at ${w}×${h}: nothing overflows a panel, the view stays in sight`, async () => {
    const phone = w < 500;
    await withPage('/', async ({ page }) => {
      await fill(page);
      const sw = await page.evaluate(() => document.documentElement.scrollWidth - innerWidth);
      assert.ok(sw <= 0, `horizontal page overflow ${sw}px`);
      assert.deepEqual(await overflowing(page), [], 'elements outside their panel');
      const problems = [];
      for (const sel of TARGETS) {
        if ((await page.locator(sel).count()) === 0) {
          problems.push(`${sel} missing`);
          continue;
        }
        const r = await useAndLook(page, sel);
        if (r.covered) problems.push(`${sel} is covered by ${r.hit}`);
        if (r.canvas[0] < 200 || r.canvas[1] < 180) problems.push(`${sel}: the canvas is ${r.canvas}`);
        if (r.visible < 0.6) problems.push(`${sel}: ${Math.round(r.visible * 100)}% of the canvas on screen`);
      }
      assert.deepEqual(problems, []);
      if (w === 1280) {
        await page.evaluate(() => scrollTo(0, 0));
        await page.locator('#traj-scrub').evaluate((s) => { s.value = '18'; s.dispatchEvent(new Event('input', { bubbles: true })); });
        await shot(page, 'desktop-1280x800-en');
      }
    }, phone ? { ...PHONE, viewport: { width: w, height: h } } : { viewport: { width: w, height: h } });
  });
}

/** Visible controls shorter than 40 px: a checkbox or radio counts by its label. */
const smallTargets = (page) =>
  page.evaluate(() => {
    const small = [];
    const seen = new Set();
    for (const el of document.querySelectorAll('button, input, select, textarea, summary, .file-button')) {
      let target = el;
      if (el.matches('input[type=checkbox], input[type=radio], input[type=file]')) {
        target = el.closest('label') ?? el.labels?.[0] ?? el;
      }
      if (seen.has(target) || target.closest('.visually-hidden')) continue;
      seen.add(target);
      if (target.getClientRects().length === 0) continue;
      const r = target.getBoundingClientRect();
      if (r.width <= 1 || r.height <= 1) continue;
      if (r.height < 40 - 0.5) small.push(`${target.tagName.toLowerCase()}${target.id ? `#${target.id}` : ''}${target.htmlFor ? `[for=${target.htmlFor}]` : ''} ${Math.round(r.width)}×${Math.round(r.height)}`);
    }
    return small;
  });

for (const lang of ['en', 'zh']) {
  test(`on a 390×844 phone (${lang}) every control is at least 40 px tall`, async () => {
    await withPage(`/?lang=${lang}`, async ({ page }) => {
      await fill(page);
      await page.evaluate(() => {
        for (const d of document.querySelectorAll('details')) d.open = true;
      });
      const small = await smallTargets(page);
      assert.deepEqual(small, [], `controls under 40 px: ${small.join(', ')}`);
      // The scrubber is wide enough to use.
      const scrub = await page.locator('#traj-scrub').boundingBox();
      assert.ok(scrub.width >= 200, `the scrubber is ${scrub.width} px wide`);
      await page.evaluate(() => {
        for (const d of document.querySelectorAll('details')) d.open = false;
      });
      await page.evaluate(() => document.getElementById('joints-panel').scrollIntoView({ block: 'nearest' }));
      await shot(page, `phone-390x844-${lang}`);
    }, PHONE);
  });
}

test('1280×800 in Chinese (screenshot)', { skip: !SAVE }, async () => {
  await withPage('/?lang=zh', async ({ page }) => {
    await fill(page);
    await page.evaluate(() => scrollTo(0, 0));
    await page.locator('#traj-scrub').evaluate((s) => { s.value = '18'; s.dispatchEvent(new Event('input', { bubbles: true })); });
    await shot(page, 'desktop-1280x800-zh');
  }, { viewport: { width: 1280, height: 800 } });
});

/** A fingerprint of the view's pixels: changes when the camera zooms. */
const viewPixels = (page) =>
  page.locator('#view').evaluate((c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let h = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] < 600) h++;
    return h;
  });

test('in an embed the wheel scrolls the host page, unless the view was clicked or Ctrl is held', async () => {
  const context = await browser.newContext({ viewport: { width: 800, height: 600 } });
  const errors = [];
  try {
    const page = await context.newPage();
    page.on('pageerror', (e) => errors.push(e.message));
    // A course page around the iframe, answered by the test on the pendant's own origin
    // (Chromium's local-network checks keep a page of unknown address from framing a
    // loopback server).
    const host = new URL('course-page.html', pendantUrl()).href;
    await page.route(host, (route) => route.fulfill({ contentType: 'text/html', body: `<!doctype html>
      <body style="margin:0"><p style="height:60px;margin:0">course text</p>
      <iframe id="f" src="${new URL(README_IFRAME, pendantUrl()).href}" width="640" height="480" style="border:0;display:block"></iframe>
      <div style="height:3000px"></div></body>` }));
    await page.goto(host);
    const frame = await (await page.$('#f')).contentFrame();
    await ready(frame, errors);
    await frame.evaluate(() => {
      window.prevented = [];
      window.addEventListener('wheel', (e) => window.prevented.push(e.defaultPrevented));
    });
    // A frame's boundingBox is in the top page's coordinates.
    const box = await frame.locator('#view').boundingBox();
    const cx = box.x + box.width / 2;
    const cy = box.y + box.height / 2;
    const settle = () => page.waitForTimeout(300);

    const before = await viewPixels(frame);
    await page.mouse.move(cx, cy);
    await page.mouse.wheel(0, 200);
    await settle();
    assert.deepEqual(await frame.evaluate(() => window.prevented), [false], 'the view does not take the wheel');
    assert.ok((await page.evaluate(() => scrollY)) > 0, 'the host page scrolled');
    assert.equal(await viewPixels(frame), before, 'no zoom');

    // With Ctrl the view zooms (and the host does not scroll).
    await page.evaluate(() => scrollTo(0, 0));
    await settle();
    const box2 = await frame.locator('#view').boundingBox();
    const x2 = box2.x + box2.width / 2;
    const y2 = box2.y + box2.height / 2;
    await page.mouse.move(x2, y2);
    await page.keyboard.down('Control');
    await page.mouse.wheel(0, -200);
    await page.keyboard.up('Control');
    await settle();
    assert.deepEqual(await frame.evaluate(() => window.prevented), [false, true]);
    const zoomed = await viewPixels(frame);
    assert.notEqual(zoomed, before, 'Ctrl+wheel zooms');
    assert.equal(await page.evaluate(() => scrollY), 0);

    // Clicked, the view keeps the wheel.
    await page.mouse.click(x2, y2);
    assert.equal(await frame.evaluate(() => document.activeElement?.id), 'view');
    await page.mouse.wheel(0, -200);
    await settle();
    assert.deepEqual(await frame.evaluate(() => window.prevented), [false, true, true]);
    assert.notEqual(await viewPixels(frame), zoomed, 'the focused view zooms');
    assert.equal(await page.evaluate(() => scrollY), 0, 'the host page stays');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('on the full page the wheel always zooms the view', async () => {
  await withPage('/', async ({ page }) => {
    await page.evaluate(() => {
      window.prevented = [];
      window.addEventListener('wheel', (e) => window.prevented.push(e.defaultPrevented));
    });
    const b = await page.locator('#view').boundingBox();
    await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
    await page.mouse.wheel(0, -200);
    await page.waitForTimeout(200);
    assert.deepEqual(await page.evaluate(() => window.prevented), [true]);
  });
});

test('the arm is at least 40% of the canvas height at every size, embed included, and stays whole', async () => {
  const cases = [
    ['/?embed=1&q=90,0,-90,0,0,0', { width: 640, height: 480 }],
    ['/?embed=1&unit=rad', { width: 640, height: 480 }],
    ['/?embed=1&panels=view,joints,readout', { width: 640, height: 480 }],
    ['/', { width: 360, height: 640 }],
    ['/', { width: 390, height: 844 }],
    ['/', { width: 768, height: 1024 }],
    ['/', { width: 1280, height: 800 }],
    ['/', { width: 2560, height: 1440 }],
  ];
  for (const [path, viewport] of cases) {
    await withPage(path, async ({ page }) => {
      const b = await page.evaluate(() => window.pendant.armBounds());
      const what = `${path} at ${viewport.width}×${viewport.height}: ${JSON.stringify(b)}`;
      assert.ok(b.height / b.canvasHeight >= 0.4, what);
      assert.ok(b.x >= 0 && b.y >= 0 && b.x + b.width <= b.canvasWidth + 0.5 && b.y + b.height <= b.canvasHeight + 0.5, what);
      // Stretched out sideways (the qs preset, J1 at 90°): still whole, the view widens for it.
      await page.evaluate(() => document.getElementById('joint-1-value').scrollIntoView());
      await page.locator('#joint-1-value').fill('90');
      await page.locator('#joint-1-value').press('Enter');
      await page.locator('#joint-3-value').fill('-90');
      await page.locator('#joint-3-value').press('Enter');
      const s = await page.evaluate(() => window.pendant.armBounds());
      assert.ok(s.x >= -0.5 && s.y >= -0.5 && s.x + s.width <= s.canvasWidth + 0.5 && s.y + s.height <= s.canvasHeight + 0.5, `stretched: ${JSON.stringify(s)}`);
    }, { viewport });
  }
});
