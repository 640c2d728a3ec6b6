// Browser tests of the jog panel: real clicks, pointer holds and keys in
// headless Chromium; the expected numbers come from the same wasm module in
// Node (robot.jog, fkine, tr2rpy), compared with the digits the readout shows.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { launchBrowser, openPage } from './support/browser.mjs';
import { loadWasm, DEG, num, shown, ready, readout, brokenText, pageRunner, frames } from './support/pendant.mjs';

const SHOTS = join(dirname(fileURLToPath(import.meta.url)), 'screenshots');
/** A pose clear of every singularity, with roll, pitch and yaw away from ±180°. */
const GENERIC = '20,-40,-40,10,30,20';
/** The hold speed at 100 % (m/s), as the panel's default. */
const LINEAR_SPEED = 0.05;

let browser;
let P;
let robot;
before(async () => {
  [browser, P] = await Promise.all([launchBrowser(), loadWasm()]);
  robot = P.Robot.puma560();
  await mkdir(SHOTS, { recursive: true });
});
after(async () => {
  robot?.free();
  await browser?.close();
});

const withPage = pageRunner(() => browser, 'jog');

const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));
const reason = (page) => page.locator('#jog-reason').textContent();
const orientation = (page) => page.$$eval('[id^="orient-value-"]', (els) => els.map((e) => e.textContent));
/** The centre of a button, scrolled into view (a mouse gesture does not scroll by itself). */
async function centre(page, selector) {
  await page.locator(selector).scrollIntoViewIfNeeded();
  const b = await page.locator(selector).boundingBox();
  return { x: b.x + b.width / 2, y: b.y + b.height / 2, box: b };
}

/**
 * Starts recording a hold: the page's press and release times (event
 * timeStamps, so Playwright's round trips do not count) and its jog frames.
 */
const watchHold = (page) =>
  page.evaluate(() => {
    performance.clearMeasures('pendant:jog-frame');
    window.__press = [];
    for (const type of ['pointerdown', 'pointerup', 'keydown', 'keyup']) {
      document.addEventListener(type, (e) => window.__press.push(e.timeStamp), { capture: true });
    }
  });

/**
 * The hold recorded since watchHold: how long the input was down (s), and
 * the frame intervals (s, each capped at 50 ms) of the frames that moved.
 */
const heldFor = (page) =>
  page.evaluate(() => ({
    pressed: (window.__press.at(-1) - window.__press[0]) / 1000,
    dts: performance.getEntriesByName('pendant:jog-frame').filter((e) => e.detail.moved).map((e) => e.detail.dt),
  }));

/**
 * Waits until the hold recorded since watchHold has moved for `seconds` of
 * its own frame time (the sum of its moved frames' intervals): the hold has
 * run that long, however slow the machine's frames.
 */
const holdFor = (page, seconds) =>
  page.waitForFunction(
    (s) => performance.getEntriesByName('pendant:jog-frame')
      .filter((e) => e.detail.moved)
      .reduce((sum, e) => sum + e.detail.dt, 0) >= s,
    seconds,
    { polling: 'raf', timeout: 10_000 },
  );

/**
 * A running hold moves on every animation frame: after a few frames with q
 * unchanged, nothing is moving it.
 */
const STILL_FRAMES = 3;

/**
 * A hold moved speed × the sum of its frame intervals, every interval at most
 * 50 ms; "roughly speed × time": the frames cover most of the time held (on a
 * loaded machine a frame that takes longer than 50 ms moves only 50 ms' worth).
 */
function assertHold({ pressed, dts }, moved, speed, what) {
  const sum = dts.reduce((a, b) => a + b, 0);
  assert.ok(dts.length >= 5, `${what}: ${dts.length} frames`);
  assert.ok(dts.every((dt) => dt > 0 && dt <= 0.05), `${what}: intervals ${dts}`);
  assert.ok(Math.abs(moved - speed * sum) < 1e-9, `${what}: moved ${moved}, speed × Σdt = ${speed * sum}`);
  assert.ok(sum <= pressed + 0.02, `${what}: frames ${sum} s within the ${pressed} s held`);
  assert.ok(sum >= 0.25 * pressed, `${what}: frames ${sum} s cover the ${pressed} s held`);
}

/** Clicks the label of a radio (the segmented controls hide the input itself). */
const pick = (page, id) => page.click(`label[for="${id}"]`);

/** What the readout shows for q: x, y, z (m, 4 decimals), the 16 cells, RPY zyx in degrees. */
function expected(q) {
  const T = robot.fkine(Float64Array.from(q));
  const rpy = P.tr2rpy(T, 'zyx');
  return {
    xyz: [T[3], T[7], T[11]].map((v) => shown(v, 4)),
    T: Array.from(T, (v) => shown(v, 4)),
    rpy: Array.from(rpy, (v) => `${shown(v * DEG, 2)}°`),
  };
}

async function shownPose(page) {
  return { ...(await readout(page)), rpy: await orientation(page) };
}

const close = (a, b, tol, what) =>
  a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) <= tol, `${what}[${i}]: ${v} vs ${b[i]}`));

test('jog +x by 10 mm in the world and the tool frame: the readout is fkine of robot.jog', async () => {
  await withPage(`/?q=${GENERIC}`, async ({ page }) => {
    const q0 = await getQ(page);
    const before = await shownPose(page);
    assert.deepEqual(before, expected(q0));

    await pick(page, 'jog-inc-1'); // 1 mm first, then the 10 mm the test is about
    await pick(page, 'jog-inc-2');
    await pick(page, 'jog-frame-world');
    await page.click('#jog-x-plus');
    const q1 = await getQ(page);
    const world = robot.jog(Float64Array.from(q0), [0.01, 0, 0, 0, 0, 0], 'world');
    assert.equal(world.moved, true);
    close(q1, world.q, 1e-12, 'q after the world jog');
    const after = await shownPose(page);
    assert.deepEqual(after, expected(world.q));
    // x grew by exactly 10 mm at the displayed digits; y, z and the orientation did not move.
    assert.equal(after.xyz[0], shown(num(before.xyz[0]) + 0.01, 4));
    assert.deepEqual(after.xyz.slice(1), before.xyz.slice(1));
    assert.deepEqual(after.rpy, before.rpy);
    assert.equal(await reason(page), '');

    // The tool frame: T' = T·Trans(10 mm along the tool's x).
    await pick(page, 'jog-frame-tool');
    assert.equal(await page.locator('#jog-cart-title').textContent(), 'Tool · tool axes');
    await page.click('#jog-x-plus');
    const q2 = await getQ(page);
    const tool = robot.jog(Float64Array.from(q1), [0.01, 0, 0, 0, 0, 0], 'tool');
    assert.equal(tool.moved, true);
    close(q2, tool.q, 1e-12, 'q after the tool jog');
    const afterTool = await shownPose(page);
    assert.deepEqual(afterTool, expected(tool.q));
    assert.deepEqual(afterTool.rpy, after.rpy, 'a translation keeps the orientation');
    // The tool point moved 10 mm along the tool's x axis (the first column of R).
    const T1 = robot.fkine(Float64Array.from(q1));
    const T2 = robot.fkine(tool.q);
    [0, 1, 2].forEach((r) => assert.ok(Math.abs(T2[4 * r + 3] - T1[4 * r + 3] - 0.01 * T1[4 * r]) < 1e-12));
    assert.notDeepEqual(afterTool.xyz, after.xyz);
  });
});

test('yaw +10° in the world frame turns the RPY yaw by 10°, roll and pitch unchanged', async () => {
  await withPage(`/?q=${GENERIC}`, async ({ page }) => {
    const q0 = await getQ(page);
    const before = await orientation(page);
    await page.click('#jog-yaw-plus');
    const after = await orientation(page);
    const want = robot.jog(Float64Array.from(q0), [0, 0, 0, 0, 0, 10 / DEG], 'world');
    close(await getQ(page), want.q, 1e-12, 'q');
    assert.deepEqual(after, expected(want.q).rpy);
    assert.deepEqual(after.slice(0, 2), before.slice(0, 2));
    assert.equal(after[2], `${shown(num(before[2]) + 10, 2)}°`);
    assert.deepEqual((await readout(page)).xyz, expected(q0).xyz, 'a rotation about the tool point keeps it');
    // The tooltip says what yaw is.
    assert.match(await page.locator('#jog-yaw-plus').getAttribute('title'), /turn the tool 10° about \+z of the world frame, through the tool point/);
    await pick(page, 'jog-frame-tool');
    assert.match(await page.locator('#jog-roll-minus').getAttribute('title'), /about −x of the tool frame/);
  });
});

test('hold-to-jog moves continuously at about the speed and stops on release', async () => {
  await withPage('/', async ({ page }) => {
    await pick(page, 'jog-mode-hold');
    assert.equal(await page.locator('#jog-speed').textContent(), '0.05 m/s · 20°/s');
    const q0 = await getQ(page);
    const yz0 = (await readout(page)).xyz.slice(1);
    const { x, y, box } = await centre(page, '#jog-x-plus');
    await page.mouse.move(x, y);
    await watchHold(page);
    await page.mouse.down();
    await holdFor(page, 0.25);
    assert.match(await page.locator('#jog-x-plus').getAttribute('class'), /jog-active/);
    const qMid = await getQ(page);
    await holdFor(page, 0.5);
    await page.mouse.up();
    const q1 = await getQ(page);
    const tipX = (q) => robot.fkine(Float64Array.from(q))[3];
    assert.ok(tipX(qMid) > tipX(q0) && tipX(q1) > tipX(qMid), 'moving continuously');
    const held = await heldFor(page);
    assert.ok(held.pressed > 0.45, `held ${held.pressed} s`);
    assertHold(held, tipX(q1) - tipX(q0), LINEAR_SPEED, '+x held');
    assert.deepEqual((await readout(page)).xyz.slice(1), yz0, 'only x moves');
    assert.doesNotMatch(await page.locator('#jog-x-plus').getAttribute('class'), /jog-active/);
    await frames(page, STILL_FRAMES);
    assert.deepEqual(await getQ(page), q1, 'nothing moves after the release');

    // Leaving the button ends the hold too.
    await page.mouse.move(x, y);
    await watchHold(page);
    await page.mouse.down();
    await holdFor(page, 0.15);
    await page.mouse.move(box.x - 200, box.y - 200);
    const q2 = await getQ(page);
    await frames(page, STILL_FRAMES);
    assert.deepEqual(await getQ(page), q2, 'nothing moves once the pointer has left');
    await page.mouse.up();
    assert.ok(q2[0] !== q1[0] || q2[1] !== q1[1], 'the second hold moved');

    // At 10 % override it is ten times slower.
    await page.locator('#jog-override').fill('10');
    assert.equal(await page.locator('#jog-speed').textContent(), '0.005 m/s · 2°/s');
    assert.equal(await page.locator('.jog-override-value').textContent(), '10 %');
    const q3 = await getQ(page);
    await page.mouse.move(x, y);
    await watchHold(page);
    await page.mouse.down();
    await holdFor(page, 0.3);
    await page.mouse.up();
    assertHold(await heldFor(page), tipX(await getQ(page)) - tipX(q3), LINEAR_SPEED / 10, '+x held at 10 %');
  });
});

test('a hold into the edge of the workspace stops there and says why', async () => {
  await withPage('/?q=0,-10,-80,0,0,0', async ({ page }) => {
    await pick(page, 'jog-mode-hold');
    const q0 = await getQ(page);
    const { x, y } = await centre(page, '#jog-x-plus');
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.waitForFunction(() => document.querySelector('#jog-reason').textContent !== '', null, { timeout: 3000 });
    const q1 = await getQ(page);
    await frames(page, STILL_FRAMES);
    assert.deepEqual(await getQ(page), q1, 'the hold stopped while the button is still down');
    await page.mouse.up();
    assert.notDeepEqual(q1, q0, 'it moved up to the edge first');
    assert.match(await reason(page), /^Jog \+x stopped\. The target is out of reach: the wrist centre is farther from the shoulder than the stretched arm reaches; it is \d\.\d{4} m outside the workspace\.$/);
    assert.match(await page.locator('#jog-x-plus').getAttribute('class'), /jog-blocked/);
    // The last step (speed × at most 50 ms) was too far: from q1 the module refuses one that long too.
    const step = robot.jog(Float64Array.from(q1), [LINEAR_SPEED * 0.05, 0, 0, 0, 0, 0], 'world');
    assert.equal(step.moved, false);
    assert.equal(step.stoppedBy.kind, 'Unreachable');
  });
});

test('a jog that would take J1 past its limit is refused: the reason names J1, q is unchanged', async () => {
  await withPage('/?q=159.5,-45,-30,0,45,0', async ({ page }) => {
    const q0 = await getQ(page);
    const pose0 = await readout(page);
    const want = robot.jog(Float64Array.from(q0), [0, -0.01, 0, 0, 0, 0], 'world');
    assert.equal(want.moved, false);
    assert.equal(want.stoppedBy.kind, 'OutOfLimits');
    await page.click('#jog-y-minus');
    assert.deepEqual(await getQ(page), q0, 'q unchanged');
    assert.deepEqual(await readout(page), pose0);
    const text = await reason(page);
    assert.match(text, /^Jog −y stopped\. J1 would reach 160\.\d\d°, beyond its limit 160\.0°; it is at 159\.50°\.$/);
    assert.equal(await page.locator('#jog-reason').getAttribute('aria-live'), 'polite');
    assert.match(await page.locator('#jog-y-minus').getAttribute('class'), /jog-blocked/);
    // The next jog that can be made clears the reason and the mark.
    await page.click('#jog-y-plus');
    assert.equal(await reason(page), '');
    assert.doesNotMatch(await page.locator('#jog-y-minus').getAttribute('class'), /jog-blocked/);
    close(await getQ(page), robot.jog(Float64Array.from(q0), [0, 0.01, 0, 0, 0, 0], 'world').q, 1e-12, 'q');

    // Out of reach, in millimetres.
    await page.goto(new URL('/?q=0,-10,-80,0,0,0', process.env.PENDANT_URL).href);
    await ready(page);
    await pick(page, 'unit-mm');
    await page.click('#jog-x-plus');
    // and how far outside the workspace the target is: the module's distance, in mm
    const far = robot.jog(Float64Array.from(await getQ(page)), [0.01, 0, 0, 0, 0, 0], 'world');
    assert.ok(far.outsideWorkspace > 0.004 && far.outsideWorkspace < 0.005, `${far.outsideWorkspace}`);
    const mm = (1000 * far.outsideWorkspace).toFixed(1);
    assert.match(await reason(page), new RegExp(`^Jog \\+x stopped\\. The target is out of reach: [^.]*; it is ${mm.replace('.', '\\.')} mm outside the workspace\\.$`));
  });
});

test('keys: Q/A … Y/H jog by step or while held, never from a text box or slider', async () => {
  await withPage(`/?q=${GENERIC}`, async ({ page }) => {
    const q0 = await getQ(page);
    // Keys work with nothing focused (the page body) and from the panel's own buttons.
    await page.locator('body').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press('q');
    const q1 = await getQ(page);
    close(q1, robot.jog(Float64Array.from(q0), [0.01, 0, 0, 0, 0, 0], 'world').q, 1e-12, '+x by Q');
    await page.keyboard.press('a');
    close(await getQ(page), robot.jog(Float64Array.from(q1), [-0.01, 0, 0, 0, 0, 0], 'world').q, 1e-12, '−x by A');
    await page.keyboard.press('Shift+H'); // Shift does not change the binding
    const q2 = await getQ(page);
    assert.notDeepEqual(q2, q0);

    // A text box keeps its letters; a slider and a list keep their keys.
    await page.locator('#ik-x').fill('');
    await page.keyboard.press('q');
    assert.equal(await page.locator('#ik-x').inputValue(), 'q');
    await page.locator('#joint-2-slider').focus();
    await page.keyboard.press('e');
    await page.locator('#orientation').focus();
    await page.keyboard.press('w');
    assert.deepEqual(await getQ(page), q2, 'no jog from a text box, a slider or a list');
    // Ctrl+key is the browser's.
    await page.locator('#jog-z-plus').focus();
    await page.keyboard.press('Control+e');
    assert.deepEqual(await getQ(page), q2);

    // Held keys in hold mode: W jogs +y until it is released.
    await pick(page, 'jog-mode-hold');
    const y0 = num((await readout(page)).xyz[1]);
    const qBefore = await getQ(page);
    await watchHold(page);
    await page.keyboard.down('w');
    await holdFor(page, 0.3);
    await page.keyboard.up('w');
    const q3 = await getQ(page);
    const tipY = (q) => robot.fkine(Float64Array.from(q))[7];
    assertHold(await heldFor(page), tipY(q3) - tipY(qBefore), LINEAR_SPEED, 'W held');
    assert.ok(num((await readout(page)).xyz[1]) > y0);
    await frames(page, STILL_FRAMES);
    assert.deepEqual(await getQ(page), q3, 'stops on key-up');
    // Esc ends a hold.
    await watchHold(page);
    await page.keyboard.down('e');
    await holdFor(page, 0.1);
    await page.keyboard.press('Escape');
    const q4 = await getQ(page);
    await frames(page, STILL_FRAMES);
    assert.deepEqual(await getQ(page), q4, 'Esc stops');
    await page.keyboard.up('e');

    // The legend and the buttons say which key does what.
    assert.match(await page.locator('#jog-keys').textContent(), /Q\/A ±x, W\/S ±y, E\/D ±z, R\/F ±roll, T\/G ±pitch, Y\/H ±yaw/);
    assert.equal(await page.locator('#jog-x-plus').getAttribute('aria-label'), 'Jog +x (key Q)');
    assert.equal(await page.locator('#jog-x-plus kbd').textContent(), 'Q');
  });
});

test('joint jog ± moves exactly one joint by the increment; a limit stops it and says so', async () => {
  await withPage('/?q=159.5,-45,-30,0,45,0', async ({ page }) => {
    const q0 = await getQ(page);
    await pick(page, 'jog-inc-1');
    await page.click('#jog-j3-plus');
    const q1 = await getQ(page);
    q1.forEach((v, i) => (i === 2 ? assert.ok(Math.abs(v - q0[2] - 1 / DEG) < 1e-12) : assert.equal(v, q0[i])));
    assert.equal(await page.locator('#joint-3-value').inputValue(), '-29.00');
    await pick(page, 'jog-inc-0');
    await page.click('#jog-j5-minus');
    const q2 = await getQ(page);
    q2.forEach((v, i) => (i === 4 ? assert.ok(Math.abs(v - q1[4] + 0.1 / DEG) < 1e-12) : assert.equal(v, q1[i])));

    // J1 is 0.5° from its upper limit: a 1° step stops at it, and says so.
    await pick(page, 'jog-inc-1');
    await page.click('#jog-j1-plus');
    const q3 = await getQ(page);
    assert.ok(Math.abs(q3[0] * DEG - 160) < 1e-9);
    assert.deepEqual(q3.slice(1), q2.slice(1));
    assert.equal(await reason(page), 'Jog +J1 stopped: J1 is at its upper limit, 160.0°.');
    assert.match(await page.locator('#jog-j1-plus').getAttribute('class'), /jog-blocked/);
    await page.click('#jog-j1-plus');
    assert.deepEqual(await getQ(page), q3, 'at the limit, + does nothing');
    await page.click('#jog-j1-minus');
    assert.ok(Math.abs((await getQ(page))[0] * DEG - 159) < 1e-9);
    assert.equal(await reason(page), '');

    // Held, a joint turns at the angular speed until released.
    await pick(page, 'jog-mode-hold');
    const { x, y } = await centre(page, '#jog-j6-plus');
    await page.mouse.move(x, y);
    await watchHold(page);
    await page.mouse.down();
    await holdFor(page, 0.3);
    await page.mouse.up();
    const q4 = await getQ(page);
    assertHold(await heldFor(page), q4[5] - q3[5], 20 / DEG, 'J6 held');
    assert.deepEqual(q4.slice(0, 5).map((v) => v.toFixed(12)), [159 / DEG, ...q3.slice(1, 5)].map((v) => v.toFixed(12)));
  });
});

test('units: millimetres and radians in the increments, speeds, readout and reasons', async () => {
  await withPage('/?q=159.5,-45,-30,0,45,0', async ({ page }) => {
    await pick(page, 'unit-mm');
    await pick(page, 'unit-rad');
    const incs = await page.$$eval('#jog-panel .jog-inc label', (ls) => ls.map((l) => l.textContent));
    assert.deepEqual(incs, ['0.1 mm0.00175 rad', '1 mm0.0175 rad', '10 mm0.175 rad']);
    await pick(page, 'jog-mode-hold');
    assert.equal(await page.locator('#jog-speed').textContent(), '50 mm/s · 0.349 rad/s');
    assert.match(await page.locator('#jog-z-plus').getAttribute('title'), /at 50 mm\/s while held/);
    await pick(page, 'jog-mode-step');
    assert.match(await page.locator('#jog-z-plus').getAttribute('title'), /move the tool point 10 mm along z of the world frame/);

    const z0 = num((await readout(page)).xyz[2]);
    await page.click('#jog-z-plus');
    const z1 = num((await readout(page)).xyz[2]);
    assert.equal(shown(z1, 1), shown(z0 + 10, 1), `z in mm: ${z0} → ${z1}`);

    await page.click('#jog-y-minus');
    assert.match(await reason(page), /^Jog −y stopped\. J1 would reach 2\.79\d\d rad, beyond its limit 2\.793 rad; it is at 2\.7\d{3} rad\.$/);
    // A joint step of 1° shows in radians in the joint box.
    await pick(page, 'jog-inc-1');
    const before = (await getQ(page))[1];
    await page.click('#jog-j2-plus');
    assert.ok(Math.abs((await getQ(page))[1] - before - 1 / DEG) < 1e-12);
    assert.equal(await page.locator('#joint-2-value').inputValue(), (before + 1 / DEG).toFixed(4));
    assert.deepEqual(await brokenText(page), []);
  });
});

test('touch targets, names and the jog panel\u2019s layout at 1280×800 and 390×844 (screenshots)', async () => {
  for (const [w, h] of [[1280, 800], [390, 844]]) {
    await withPage('/?q=159.5,-45,-30,0,45,0', async ({ page }) => {
      const panel = page.locator('#jog-panel');
      await panel.scrollIntoViewIfNeeded();
      // Every button and choice is at least 40 px each way.
      const small = await page.$$eval('#jog-panel button, #jog-panel .segmented label, #jog-override', (els) =>
        els.map((e) => ({ id: e.id || e.htmlFor, r: e.getBoundingClientRect() }))
          .filter(({ r }) => r.width < 40 || r.height < 40)
          .map(({ id, r }) => `${id} ${r.width}×${r.height}`));
      assert.deepEqual(small, []);
      const unnamed = await page.$$eval('#jog-panel button, #jog-panel input', (els) =>
        els.filter((e) => !(e.getAttribute('aria-label') || e.labels?.[0]?.textContent.trim())).map((e) => e.id));
      assert.deepEqual(unnamed, []);
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      assert.ok(overflow <= 0, `horizontal overflow ${overflow}px`);
      // A stopped jog, for the picture.
      await page.click('#jog-y-minus');
      await page.locator('#jog-y-plus').hover();
      await panel.screenshot({ path: join(SHOTS, `jog-panel-${w}x${h}.png`) });
      await page.screenshot({ path: join(SHOTS, `jog-${w}x${h}.png`) });
    }, { viewport: { width: w, height: h } });
  }
});
