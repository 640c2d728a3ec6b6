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
import { loadWasm, DEG, shown, shownInput, ready, jointBoxes, noticeTexts, brokenText, pageRunner } from './support/pendant.mjs';
import { describeError } from '../web/i18n/index.js';
import { LIFETIME_MS } from '../web/core/notices.js';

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

const withPage = pageRunner(() => browser, 'student');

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

for (const unit of ['rad', 'deg']) {
  test(`sliders reach both limits exactly, by mouse and by Home/End (${unit})`, async () => {
    const qlim = limits();
    await withPage('/', async ({ page }) => {
      await setUnit(page, unit);
      for (let j = 1; j <= 6; j++) {
        const lo = qlim[2 * j - 2];
        const hi = qlim[2 * j - 1];
        // A joint goes to its limit exactly, or stops at contact and says so (issue 16 §2:
        // at qA, J2 and J3 bring the forearm to the floor before their limits).
        const at = async (limit, what) => {
          const v = (await getQ(page))[j - 1];
          if (v === limit) return true;
          // J1 turns the arm about the pedestal's axis and J6 body 6 about its own: neither
          // changes any distance between bodies, so those two must reach every limit.
          assert.ok(j !== 1 && j !== 6, `${what}: J${j} at ${v}, not at ${limit}`);
          assert.equal(await page.locator('#joints-stop').isVisible(), true, `${what}: at ${v}, neither the limit ${limit} nor stopped at contact`);
          return false;
        };
        await dragPastEnd(page, j, true);
        await at(hi, `J${j} dragged to its upper limit`);
        await dragPastEnd(page, j, false);
        await at(lo, `J${j} dragged to its lower limit`);
        const slider = page.locator(`#joint-${j}-slider`);
        await slider.focus();
        await page.keyboard.press('End');
        if (await at(hi, `J${j} End`)) {
          const u = unit === 'deg' ? DEG : 1;
          assert.equal((await jointBoxes(page))[j - 1], shownInput(hi * u, unit === 'deg' ? 2 : 4));
          // The native track tint follows: the thumb is at the right end.
          assert.equal(await slider.evaluate((s) => s.value === s.max), true);
        }
        await page.keyboard.press('Home');
        if (await at(lo, `J${j} Home`)) assert.equal(await slider.evaluate((s) => s.value === s.min), true);
      }
      // J1, J4, J6 were the ones that could not reach their upper limit in radians.
      assert.deepEqual(await brokenText(page), []);
    });
  });

  test(`a step and its reverse restore q exactly, on sliders and boxes (${unit})`, async () => {
    const qlim = limits();
    await withPage('/', async ({ page }) => {
      await setUnit(page, unit);
      await page.click('button[data-pose="qB"]');
      const qB = await getQ(page);
      assert.equal(qB[0], Math.PI / 2);
      const step = unit === 'deg' ? 0.1 / DEG : 0.002;

      const slider = page.locator('#joint-1-slider');
      await slider.focus();
      await page.keyboard.press('ArrowRight');
      const stepped = (await getQ(page))[0];
      assert.ok(Math.abs(stepped - (Math.PI / 2 + step)) < 1e-12, `one step right: ${stepped}`);
      await page.keyboard.press('ArrowLeft');
      assert.equal((await getQ(page))[0], Math.PI / 2, 'ArrowRight then ArrowLeft returns to π/2');

      // Several steps, mixed sizes, undone in reverse order.
      const keys = ['ArrowRight', 'ArrowRight', 'Shift+ArrowUp', 'PageUp', 'ArrowUp'];
      const back = { ArrowRight: 'ArrowLeft', ArrowUp: 'ArrowDown', 'Shift+ArrowUp': 'Shift+ArrowDown', PageUp: 'PageDown' };
      for (const k of keys) await page.keyboard.press(k);
      assert.notEqual((await getQ(page))[0], Math.PI / 2);
      for (const k of [...keys].reverse()) await page.keyboard.press(back[k]);
      assert.deepEqual(await getQ(page), qB, 'back at qB exactly');

      // At a limit the step that was clamped is undone to where it started.
      await page.locator('#joint-6-slider').focus();
      await page.keyboard.press('End');
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowRight');
      assert.equal((await getQ(page))[5], qlim[11]);
      await page.keyboard.press('ArrowRight'); // clamped: no move
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowRight');
      assert.equal((await getQ(page))[5], qlim[11]);

      // The number box's arrow keys step the same way.
      const box = page.locator('#joint-3-value');
      await box.focus();
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('ArrowUp');
      assert.ok(Math.abs((await getQ(page))[2] - (-Math.PI / 2 + 2 * step)) < 1e-12);
      await page.keyboard.press('ArrowDown');
      await page.keyboard.press('ArrowDown');
      assert.equal((await getQ(page))[2], -Math.PI / 2, 'box ArrowUp ×2, ArrowDown ×2 returns exactly');
      assert.equal((await jointBoxes(page))[2], unit === 'deg' ? '-90.00' : '-1.5708');
      // A typed value is stepped from what was typed.
      await box.fill(unit === 'deg' ? '10' : '0.5');
      await page.keyboard.press('ArrowUp');
      assert.equal((await jointBoxes(page))[2], unit === 'deg' ? '10.10' : '0.5020');
      assert.deepEqual(await brokenText(page), []);
    });
  });
}

/**
 * Counts the tick labels uPlot drew on each axis of each figure, from the
 * canvas pixels: runs of dark (text-coloured) pixels beside the plot area,
 * separated by gaps, along the axis. Returns [{x, y}] per figure.
 */
function countTickLabels(page) {
  return page.$$eval('.plot-host', (hosts) =>
    hosts.map((host) => {
      const canvas = host.querySelector('canvas');
      const over = host.querySelector('.u-over');
      const cr = canvas.getBoundingClientRect();
      const or = over.getBoundingClientRect();
      const sx = canvas.width / cr.width;
      const sy = canvas.height / cr.height;
      const ctx = canvas.getContext('2d');
      const dark = (d, i) => d[i + 3] > 128 && d[i] < 150 && d[i + 1] < 150 && d[i + 2] < 150;
      /** Clusters of inked lines along one direction of a rectangle (canvas px). */
      function clusters(x0, y0, w, h, alongY, minGap) {
        const img = ctx.getImageData(x0, y0, w, h).data;
        const len = alongY ? h : w;
        const other = alongY ? w : h;
        let n = 0;
        let gap = Infinity;
        for (let a = 0; a < len; a++) {
          let ink = false;
          for (let b = 0; b < other && !ink; b++) {
            const px = alongY ? b : a;
            const py = alongY ? a : b;
            ink = dark(img, (py * w + px) * 4);
          }
          if (ink) {
            if (gap >= minGap) n++;
            gap = 0;
          } else gap++;
        }
        return n;
      }
      const left = Math.round((or.left - cr.left) * sx);
      const top = Math.round((or.top - cr.top) * sy);
      const right = Math.round((or.right - cr.left) * sx);
      const bottom = Math.round((or.bottom - cr.top) * sy);
      const label = Math.round(20 * sx); // the rotated axis label's strip on the left, the x label at the bottom
      const pad = Math.round(8 * sy);
      const y = clusters(label, Math.max(0, top - pad), left - label, bottom - top + 2 * pad, true, Math.round(4 * sy));
      const x = clusters(Math.max(0, left - Math.round(15 * sx)), bottom + 1,
        right - left + Math.round(30 * sx), canvas.height - bottom - label - 1, false, Math.round(8 * sx));
      return { x, y };
    }));
}

for (const [unit, length] of [['deg', 'm'], ['rad', 'm'], ['rad', 'mm'], ['deg', 'mm']]) {
  test(`every axis of Figures 5–7 has at least three tick labels (${unit}, ${length})`, async () => {
    for (const viewport of [DESKTOP, PHONE]) {
      await withPage('/', async ({ page }) => {
        await page.click('#traj-paper');
        await page.waitForFunction(() => document.querySelectorAll('.plot-host canvas').length === 3);
        await setUnit(page, unit);
        await setUnit(page, length);
        await page.locator('#fig7-plot').scrollIntoViewIfNeeded();
        await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
        const counts = await countTickLabels(page);
        assert.equal(counts.length, 3);
        counts.forEach(({ x, y }, i) => {
          assert.ok(y >= 3, `Figure ${5 + i} y axis: ${y} tick labels (${unit}, ${length}, ${viewport.width}px)`);
          assert.ok(x >= 3, `Figure ${5 + i} time axis: ${x} tick labels (${unit}, ${length}, ${viewport.width}px)`);
        });
        if (viewport === DESKTOP && length === 'm') {
          await page.locator('#plots').screenshot({ path: join(SHOTS, `plots-${unit}.png`) });
        }
      }, { viewport });
    }
  });
}

test('the loop shows B (the last sample), goes back to A by an approach and starts again from A', async () => {
  await withPage('/', async ({ page }) => {
    await page.click('#traj-paper');
    await page.evaluate(() => {
      window.__shown = [];
      const out = document.getElementById('traj-time-readout');
      new MutationObserver(() => {
        window.__shown.push({ text: out.textContent, q: Array.from(window.pendant.getQ()),
          playing: document.querySelector('#traj-play').textContent.includes('Pause') });
      }).observe(out, { childList: true, characterData: true, subtree: true });
    });
    await page.selectOption('#traj-speed', '2');
    await page.check('#traj-loop');
    await page.click('#traj-play');
    // One pass at 2× is about 1 s; wait for the wrap after B.
    await page.waitForFunction(() => {
      const s = window.__shown;
      const atB = s.findIndex((e) => e.text.includes('sample 36 of 36'));
      return atB >= 0 && s.slice(atB + 1).some((e) => /sample [12] of 36/.test(e.text));
    }, null, { timeout: 10_000 });
    const shownStates = await page.evaluate(() => window.__shown);
    const atB = shownStates.find((e) => e.text.includes('sample 36 of 36'));
    assert.match(atB.text, /^t = 1\.960 s of 1\.960 s/);
    assert.ok(atB.playing, 'still playing when B is shown');
    const robot = P.Robot.puma560();
    const qB = Array.from(robot.named('qB'));
    robot.free();
    atB.q.forEach((v, i) => assert.ok(Math.abs(v - qB[i]) < 1e-12, `q${i + 1} at B: ${v}`));
    // After B the arm goes back to A by an approach (issue 16 §3: no jump), and the loop
    // restarts at the start, not at one step in.
    const rest = shownStates.slice(shownStates.indexOf(atB) + 1);
    assert.match(rest[0].text, /^Approaching the start/);
    const again = rest.find((e) => /^t = /.test(e.text));
    assert.match(again.text, /^t = 0\.0\d\d s .* sample 1 of 36/);
    assert.match(await page.locator('#traj-play').textContent(), /Pause/);
  });
});

test('T is a table of four rows, each with a row header and four cells', async () => {
  await withPage('/', async ({ page }) => {
    await page.click('button[data-pose="qB"]');
    const table = page.getByRole('table', { name: 'Homogeneous transform T, 4 by 4, row by row' });
    const rows = table.getByRole('row');
    assert.equal(await rows.count(), 5, 'a header row and four matrix rows');
    assert.deepEqual(await table.getByRole('columnheader').allTextContents(), ['n', 'o', 'a', 'p']);
    const TB = [0, 1, 0, -0.1491, 0, 0, 1, 0.8649, 1, 0, 0, -0.0203, 0, 0, 0, 1];
    for (let r = 0; r < 4; r++) {
      const row = rows.nth(r + 1);
      assert.equal(await row.getByRole('rowheader').count(), 1);
      assert.deepEqual(await row.getByRole('cell').allTextContents(), TB.slice(4 * r, 4 * r + 4).map((v) => shown(v, 4)));
    }
    // Chromium's own accessibility tree agrees.
    const cdp = await page.context().newCDPSession(page);
    const { root } = await cdp.send('DOM.getDocument', { depth: 0 });
    const { nodeId } = await cdp.send('DOM.querySelector', { nodeId: root.nodeId, selector: '#pose-matrix' });
    const count = async (role) => (await cdp.send('Accessibility.queryAXTree', { nodeId, role })).nodes.length;
    assert.equal(await count('row'), 5);
    assert.equal(await count('rowheader'), 4);
    assert.equal(await count('columnheader'), 4);
    assert.equal(await count('cell'), 17, 'the 16 numbers and the empty corner above the row headers');
    // The headers are for assistive technology: on screen the matrix looks as before.
    for (const size of await page.$$eval('#pose-matrix th', (ths) => ths.map((th) => th.getBoundingClientRect().width))) {
      assert.ok(size <= 1, `a header ${size}px wide`);
    }
  });
});

/** Rectangles of the visible controls outside the notices, and of the notices. */
function layout(page) {
  return page.evaluate(() => {
    const box = (el) => {
      const r = el.getBoundingClientRect();
      return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, what: el.id || el.className || el.tagName };
    };
    const visible = (el) => {
      const r = el.getBoundingClientRect();
      return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden';
    };
    const controls = [...document.querySelectorAll('input, select, button, textarea, canvas, .chip, .m-cell, summary')]
      .filter((el) => !el.closest('.notice') && visible(el) && !el.closest('.segmented input'));
    return {
      controls: controls.map(box),
      notices: [...document.querySelectorAll('.notice')].filter(visible).map(box),
      // The notices on top where they are: one scrolled under the phone's sticky view covers nothing.
      onTop: [...document.querySelectorAll('.notice')].filter(visible).filter((n) => {
        const r = n.getBoundingClientRect();
        const x = r.left + r.width / 2;
        const y = r.top + r.height / 2;
        if (x < 0 || y < 0 || x >= innerWidth || y >= innerHeight) return true;
        return document.elementFromPoint(x, y)?.closest('.notice') === n;
      }).map(box),
      // Each control's centre is not under something else (a notice).
      covered: controls
        .filter((el) => {
          const r = el.getBoundingClientRect();
          const x = r.left + r.width / 2;
          const y = r.top + r.height / 2;
          if (x < 0 || y < 0 || x >= innerWidth || y >= innerHeight) return false;
          const hit = document.elementFromPoint(x, y);
          return hit && hit.closest('.notice');
        })
        .map((el) => el.id || el.className),
    };
  });
}

const overlaps = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

for (const viewport of [DESKTOP, PHONE]) {
  test(`notices cover no control, go by themselves and can be dismissed (${viewport.width}×${viewport.height})`, async () => {
    await withPage('/', async ({ page }) => {
      await page.click('button[data-pose="qB"]');
      const j1 = page.locator('#joint-1-value');
      await j1.scrollIntoViewIfNeeded();
      await j1.fill('500');
      await j1.press('Enter');
      const j2 = page.locator('#joint-2-value');
      await j2.fill('abc');
      await j2.press('Enter');
      await page.click('#copy-matrix'); // a notice in the readout panel (copied, or refused)
      await page.waitForFunction(() => document.querySelectorAll('#readout-notices .notice').length === 1);
      const notes = await noticeTexts(page);
      assert.ok(notes.some((t) => t.includes('J1 clamped to 160.0° (its upper limit)')), JSON.stringify(notes));
      assert.ok(notes.some((t) => t.startsWith('J2: “abc” is not a number')));
      assert.ok(notes.length >= 3);

      for (const scroll of [false, true]) {
        if (scroll) await page.locator('#sing-wrist').scrollIntoViewIfNeeded();
        const { controls, notices, onTop, covered } = await layout(page);
        assert.ok(notices.length >= 3);
        for (const n of onTop) {
          for (const c of controls) assert.ok(!overlaps(n, c), `a notice overlaps ${c.what}`);
        }
        assert.deepEqual(covered, []);
      }
      // The rows just edited and the singularity chips are on screen, uncovered.
      await j1.scrollIntoViewIfNeeded();
      for (const sel of ['#joint-1-value', '#joint-2-value', '#joint-1-slider']) {
        const hit = await page.locator(sel).evaluate((el) => {
          const r = el.getBoundingClientRect();
          return document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2) === el;
        });
        assert.ok(hit, `${sel} is not covered`);
      }
      if (viewport === PHONE) await page.screenshot({ path: join(SHOTS, 'notices-390x844.png') });
      else await page.screenshot({ path: join(SHOTS, 'notices-1280x800.png') });

      // × dismisses one; the rest go by themselves within their lifetime.
      const count = await page.locator('.notice').count();
      await page.locator('.notice').first().getByRole('button', { name: 'Dismiss notice' }).click();
      assert.equal(await page.locator('.notice').count(), count - 1);
      await page.mouse.move(0, 0);
      await page.waitForFunction(() => document.querySelectorAll('.notice').length === 0, null,
        { timeout: Math.max(...Object.values(LIFETIME_MS)) + 1000 });
      // An empty area takes no room.
      assert.equal(await page.locator('#joints-notices').evaluate((el) => el.getBoundingClientRect().height), 0);
    }, { viewport });
  });
}

test('manipulability below 1e-12 is shown as 0 and flagged singular', async () => {
  const robot = P.Robot.puma560();
  const q = [1.2, -225 / DEG, 0, 0, 0, 0];
  const m = robot.manipulability(Float64Array.from(q));
  const mn = robot.manipulability(robot.named('qn'));
  robot.free();
  assert.ok(m > 0 && m < 1e-12, `the case is rounding noise: ${m}`);
  await withPage('/', async ({ page }) => {
    // J1 typed in radians, J2 in degrees, as a student switching units would.
    await setUnit(page, 'rad');
    await page.locator('#joint-1-value').fill('1.2');
    await page.locator('#joint-1-value').press('Enter');
    await setUnit(page, 'deg');
    await page.locator('#joint-2-value').fill('-225');
    await page.locator('#joint-2-value').press('Enter');
    const got = await getQ(page);
    q.forEach((v, i) => assert.ok(Math.abs(got[i] - v) < 1e-12, `q${i + 1}`));
    assert.equal(await page.locator('#manipulability').textContent(), '0');
    const flag = page.locator('#manip-singular');
    assert.ok(await flag.isVisible());
    assert.equal(await flag.textContent(), 'singular');
    assert.doesNotMatch(await page.locator('.manip').textContent(), /10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]/);

    // A pose clear of every singularity shows the value, without the flag.
    await page.click('button[data-pose="qn"]');
    assert.equal(await page.locator('#manipulability').textContent(), mn.toFixed(Math.max(0, 2 - Math.floor(Math.log10(mn)))));
    assert.equal(await flag.isVisible(), false);
    // qA is exactly singular: 0 and flagged too.
    await page.click('button[data-pose="qA"]');
    assert.equal(await page.locator('#manipulability').textContent(), '0');
    assert.ok(await flag.isVisible());
  });
});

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
      // One distance: the error's is how far outside the workspace the target is (the module's workspaceDistance).
      const outside = robot.workspaceDistance(T);
      assert.ok(outside > 0);
      assert.equal(err.by, outside, 'the error carries the workspace distance');
      assert.equal(await page.locator('#ik-message').textContent(), inMetres);
      assert.match(inMetres, /it is \d+\.\d{4} m outside the workspace\.$/, 'metres when the page is in metres');

      await setUnit(page, 'mm');
      await page.click('#ik-solve');
      const inMm = describeError(err, { angle: 'deg', length: 'mm' });
      assert.equal(await page.locator('#ik-message').textContent(), inMm);
      assert.match(inMm, new RegExp(`it is ${(outside * 1000).toFixed(1).replace('.', '\\.')} mm outside the workspace\\.$`));
      assert.deepEqual(await brokenText(page), []);
    });
  } finally {
    robot.free();
  }
});

test('screenshots in both units at 1280×800 and 390×844', async () => {
  for (const viewport of [DESKTOP, PHONE]) {
    for (const unit of ['deg', 'rad']) {
      await withPage('/', async ({ page }) => {
        await setUnit(page, unit);
        await page.click('#traj-paper');
        await page.waitForFunction(() => document.querySelectorAll('.plot-host canvas').length === 3);
        await page.locator('#traj-scrub').focus();
        await page.keyboard.press('Home');
        for (let i = 0; i < 18; i++) await page.keyboard.press('ArrowRight');
        await page.locator('#traj-scrub').blur();
        const name = `student-${viewport.width}x${viewport.height}-${unit}`;
        await page.screenshot({ path: join(SHOTS, `${name}.png`) });
        await page.screenshot({ path: join(SHOTS, `${name}-full.png`), fullPage: true });
        const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
        assert.ok(overflow <= 0, `horizontal overflow ${overflow}px`);
      }, { viewport });
    }
  }
});
