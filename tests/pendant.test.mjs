// Browser tests of the teach pendant page: real mouse and keyboard input in
// headless Chromium, expected numbers from the same wasm module loaded in
// Node and from the toolbox fixtures. Every test also asserts that the page
// logged no console or page errors.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { readFile } from 'node:fs/promises';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { launchBrowser, openPage } from './support/browser.mjs';
import {
  loadWasm, fixture, DEG, num, shown, shownInput, ready, jointBoxes, readout, noticeTexts, brokenText, pageRunner } from './support/pendant.mjs';

const SHOTS = join(dirname(fileURLToPath(import.meta.url)), 'screenshots');
const LIMITS_DEG = [-160, 160, -225, 45, -225, 45, -110, 170, -100, 100, -266, 266];

let browser;
let P;
before(async () => {
  [browser, P] = await Promise.all([launchBrowser(), loadWasm()]);
  await mkdir(SHOTS, { recursive: true });
});
after(async () => {
  await browser?.close();
});

const withPage = pageRunner(() => browser, 'pendant');

/** Pixels of the view in the joints' orange: grows when the camera zooms in. */
const orangePixels = (page) =>
  page.locator('#view').evaluate((c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 180 && d[i + 1] > 80 && d[i + 1] < 170 && d[i + 2] < 90) n++;
    return n;
  });

const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));

/** Expected readout texts (x, y, z in m and the 16 cells, 4 decimals) for q. */
function expectedReadout(q) {
  const robot = P.Robot.puma560();
  try {
    const T = robot.fkine(Float64Array.from(q));
    return { xyz: [T[3], T[7], T[11]].map((v) => shown(v, 4)), T: Array.from(T, (v) => shown(v, 4)) };
  } finally {
    robot.free();
  }
}

test('loads under the CSP with six sliders spanning the model limits', async () => {
  await withPage('/', async ({ page, response }) => {
    const csp = response.headers()['content-security-policy'];
    assert.match(csp, /default-src 'self'/);
    assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'/);
    assert.match(csp, /style-src 'self'/);
    assert.equal(await page.title(), 'PUMA560 teach pendant');

    // Each slider is an index over its joint's limits, one step per 0.1° (its ends are the limits).
    const sliders = await page.$$eval('input[type=range].joint-slider', (els) =>
      els.map((e) => ({ min: Number(e.min), max: Number(e.max), step: e.step, label: e.labels[0]?.textContent })),
    );
    assert.equal(sliders.length, 6);
    const robot = P.Robot.puma560();
    const qlim = Array.from(robot.qlim(), (v) => v * DEG);
    robot.free();
    sliders.forEach((s, i) => {
      assert.ok(Math.abs(qlim[2 * i] - LIMITS_DEG[2 * i]) < 1e-9 && Math.abs(qlim[2 * i + 1] - LIMITS_DEG[2 * i + 1]) < 1e-9);
      assert.equal(s.min, 0);
      assert.equal(s.max, Math.round((LIMITS_DEG[2 * i + 1] - LIMITS_DEG[2 * i]) / 0.1), `J${i + 1} steps`);
      assert.equal(s.step, '1');
      assert.match(s.label, new RegExp(`J${i + 1}`));
      assert.ok(s.label.endsWith(`${shown(LIMITS_DEG[2 * i], 0)} … ${shown(LIMITS_DEG[2 * i + 1], 0)}°`), s.label);
    });
    // The initial pose is the paper's pose A, and the readout says so.
    assert.deepEqual(await readout(page), expectedReadout([0, 0, 0, 0, 0, 0]));
    assert.deepEqual((await readout(page)).xyz, ['0.4115', '0.1491', '\u22120.4331']);
    assert.deepEqual(await brokenText(page), []);
  });
});

test('dragging slider 1 with the mouse moves J1 and the readout shows fkine of the new q', async () => {
  await withPage('/', async ({ page }) => {
    const slider = page.locator('#joint-1-slider');
    const box = await slider.boundingBox();
    const y = box.y + box.height / 2;
    // J1 starts at 0, the middle of −160…160: grab the thumb there, drag right.
    await page.mouse.move(box.x + box.width / 2, y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(box.x + box.width * (0.5 + 0.025 * i), y);
    await page.mouse.up();

    const q = await getQ(page);
    assert.ok(q[0] * DEG > 40 && q[0] * DEG < 120, `q1 moved right, to ${q[0] * DEG}°`);
    assert.deepEqual(q.slice(1), [0, 0, 0, 0, 0]);
    assert.equal((await jointBoxes(page))[0], shownInput(q[0] * DEG, 2));
    assert.deepEqual(await readout(page), expectedReadout(q));
  });
});

test('a typed value outside the limits is clamped with a notice; bad text reverts', async () => {
  await withPage('/', async ({ page }) => {
    const j1 = page.locator('#joint-1-value');
    await j1.fill('500');
    await j1.press('Enter');
    assert.equal(await j1.inputValue(), '160.00');
    const q = await getQ(page);
    assert.ok(Math.abs(q[0] * DEG - 160) < 1e-9);
    const notes = await noticeTexts(page);
    assert.ok(notes.some((t) => /J1 clamped to 160\.0° \(its upper limit\)/.test(t)), JSON.stringify(notes));

    const j3 = page.locator('#joint-3-value');
    await j3.fill('-1000');
    await j3.press('Enter');
    assert.equal(await j3.inputValue(), '-225.00');
    assert.ok((await noticeTexts(page)).some((t) => t.includes('J3 clamped to \u2212225.0° (its lower limit)')));

    const j2 = page.locator('#joint-2-value');
    await j2.fill('abc');
    await j2.press('Enter');
    assert.equal(await j2.inputValue(), '0.00', 'the box reverts');
    assert.ok((await noticeTexts(page)).some((t) => /J2: “abc” is not a number/.test(t)));
    await j2.fill('');
    await j2.press('Enter');
    assert.equal(await j2.inputValue(), '0.00');
    assert.deepEqual(await brokenText(page), []);

    // Arrow keys on a slider step the joint by 0.1°.
    await page.locator('#joint-5-slider').focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    assert.equal(await page.locator('#joint-5-value').inputValue(), '0.20');
    await page.keyboard.press('PageUp');
    assert.equal(await page.locator('#joint-5-value').inputValue(), '10.20');
  });
});

test('the qB preset shows the paper\u2019s TB', async () => {
  await withPage('/', async ({ page }) => {
    await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
    await page.click('button[data-pose="qB"]');
    const TB = [0, 1, 0, -0.1491, 0, 0, 1, 0.8649, 1, 0, 0, -0.0203, 0, 0, 0, 1];
    const { T, xyz } = await readout(page);
    assert.deepEqual(T, TB.map((v) => shown(v, 4)));
    assert.ok(!T.some((t) => t.startsWith('\u22120.0000')), 'no negative zero');
    assert.deepEqual(xyz, ['\u22120.1491', '0.8649', '\u22120.0203']);
    assert.deepEqual(await jointBoxes(page), ['90.00', '0.00', '-90.00', '0.00', '0.00', '0.00']);
    // Both paper poses are wrist-singular, and qB is close to the elbow stretch.
    assert.match(await page.locator('#sing-wrist').getAttribute('class'), /near/);
    assert.match(await page.locator('#sing-elbow').getAttribute('class'), /near/);
    // Copy puts the full-precision matrix on the clipboard, row by row.
    await page.click('#copy-matrix');
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    const values = copied.trim().split(/\s+/).map(Number);
    assert.equal(copied.trim().split('\n').length, 4);
    values.forEach((v, k) => assert.ok(Math.abs(v - TB[k]) < 1e-12, `T[${k}] = ${v}`));
    assert.ok((await noticeTexts(page)).some((t) => t.startsWith('Copied T')));
  });
});

test('the singularity chips say what robot.singularities measures', async () => {
  const robot = P.Robot.puma560();
  const sing = (q) => robot.singularities(Float64Array.from(q));
  const chips = (page) =>
    page.$$eval('#sing-wrist, #sing-elbow, #sing-shoulder', (els) =>
      els.map((e) => ({ text: e.textContent.replace(/\s+/g, ' ').trim(), title: e.title, near: e.classList.contains('near') })));
  try {
    await withPage('/', async ({ page }) => {
      // qn: clear of all three. The numbers are robot.singularities(qn), labelled as what they are.
      await page.click('button[data-pose="qn"]');
      const s = sing(robot.named('qn'));
      let [wrist, elbow, shoulder] = await chips(page);
      assert.equal(wrist.text, `Wrist clear \u2014 \u03b85 is ${shown(s.wrist * DEG, 1)}° from a singularity`);
      assert.equal(wrist.text, 'Wrist clear \u2014 \u03b85 is 45.0° from a singularity');
      assert.equal(elbow.text, `Elbow clear \u2014 ${shown(s.elbow * DEG, 1)}° from stretched/folded`);
      assert.equal(shoulder.text, `Shoulder clear \u2014 wrist centre ${shown(s.shoulder, 3)} m from the shoulder plane`);
      assert.ok(!wrist.near && !elbow.near && !shoulder.near);
      assert.match(wrist.title, /^Clear of the wrist singularity\. .*θ5 = 0 or ±180°.*J4 and J6/);
      assert.match(elbow.title, /stretched out.*folded back/);
      assert.match(shoulder.title, /vertical plane through the J1 axis along the shoulder offset.*not from the J1 axis/);
      assert.equal(await page.locator('#sing-wrist').getAttribute('aria-label'),
        'Wrist clear: \u03b85 is 45.0° from a singularity');

      // q5 = 95°: the nearest wrist singularity is θ5 = 180°, 85° away.
      await page.locator('#joint-5-value').fill('95');
      await page.locator('#joint-5-value').press('Enter');
      [wrist] = await chips(page);
      assert.equal(wrist.text, 'Wrist clear \u2014 \u03b85 is 85.0° from a singularity');

      // qB: wrist-singular and nearly stretched.
      await page.click('button[data-pose="qB"]');
      const sB = sing(robot.named('qB'));
      [wrist, elbow, shoulder] = await chips(page);
      assert.equal(wrist.text, 'Wrist near \u2014 \u03b85 is 0.0° from a singularity (q4, q6 aligned)');
      assert.match(wrist.title, /^Near the wrist singularity\. /);
      assert.ok(wrist.near && elbow.near && !shoulder.near);
      assert.equal(elbow.text, `Elbow near \u2014 ${shown(sB.elbow * DEG, 1)}° from stretched/folded`);
      // In radians and millimetres.
      await page.click('label[for="unit-rad"]');
      await page.click('label[for="unit-mm"]');
      [wrist, elbow, shoulder] = await chips(page);
      assert.equal(elbow.text, `Elbow near \u2014 ${shown(sB.elbow, 3)} rad from stretched/folded`);
      assert.equal(shoulder.text, `Shoulder clear \u2014 wrist centre ${shown(sB.shoulder * 1000, 0)} mm from the shoulder plane`);
    });
  } finally {
    robot.free();
  }
});

test('inverse kinematics lists the solutions of the current pose; Apply reproduces it', async () => {
  await withPage('/', async ({ page }) => {
    await page.click('button[data-pose="qn"]');
    const before = await readout(page);
    const q0 = await getQ(page);
    await page.click('#ik-use-current');
    await page.click('#ik-solve');
    const rows = page.locator('#ik-tbody tr');
    await rows.first().waitFor();
    const n = await rows.count();
    assert.ok(n >= 2 && n <= 8, `${n} solutions`);
    assert.match(await page.locator('#ik-message').textContent(), /solutions?, \d+ inside the joint limits/);
    const configs = await rows.evaluateAll((trs) => trs.map((tr) => tr.dataset.config));
    assert.equal(new Set(configs).size, n, 'each configuration once');
    assert.match(await rows.first().textContent(), /shoulder (left|right), elbow (up|down)/);
    // The current pose is among the solutions (marked), and sorted first.
    assert.match(await rows.first().getAttribute('class'), /current/);

    // Apply another in-limit solution: a different q, the same pose.
    let applied = false;
    for (let i = 1; i < n; i++) {
      const btn = rows.nth(i).getByRole('button', { name: /Apply/ });
      if (await btn.isEnabled()) {
        await btn.click();
        applied = true;
        break;
      }
    }
    assert.ok(applied, 'some other solution is inside the limits');
    const q1 = await getQ(page);
    assert.ok(q1.some((v, i) => Math.abs(v - q0[i]) > 1e-3), 'a different joint vector');
    assert.deepEqual(await readout(page), before, 'the same pose readout');
    assert.deepEqual(await readout(page), expectedReadout(q1));

    // A target out of reach reports the reason in the panel.
    await page.fill('#ik-x', '3');
    await page.click('#ik-solve');
    assert.match(await page.locator('#ik-message').textContent(), /out of reach/i);
    assert.equal(await rows.count(), 0);

    // A pasted matrix is validated.
    await page.click('label[for="ik-mode-matrix"]');
    await page.fill('#ik-matrix', '1 2 3');
    await page.click('#ik-solve');
    assert.match(await page.locator('#ik-message').textContent(), /16 numbers.*has 3/);
    await page.fill('#ik-matrix', '[0 1 0 -0.1491; 0 0 1 0.8649; 1 0 0 -0.0203; 0 0 0 1]');
    await page.click('#ik-solve');
    await rows.first().waitFor();
    assert.ok((await rows.count()) >= 4);
  });
});

test('IK: the wrist-singular notes, a model switch solves again, a unit switch keeps a pasted T', async () => {
  await withPage('/', async ({ page }) => {
    await page.click('button[data-pose="qB"]');
    await page.click('#ik-use-current');
    await page.click('#ik-solve');
    const row = (config) => page.locator(`#ik-tbody tr[data-config="${config}"]`);
    await row('lun').waitFor();
    // Both wrist-singular rows say how q4 was chosen: kept, or kept + 180° on the flipped wrist.
    assert.match(await row('lun').locator('.badge-warn').getAttribute('title'), /q4 was kept at the current value/);
    const flipped = await row('luf').locator('.badge-warn').getAttribute('title');
    assert.match(flipped, /flipped wrist, so q4 is the current value \+ 180°/);
    assert.doesNotMatch(flipped, /was kept/);
    assert.match(await row('lun').locator('.badge').first().textContent(), /in limits/);
    assert.ok(await row('lun').getByRole('button', { name: /Apply/ }).isEnabled());

    // "Table 1 as printed" puts joint 3 at −45…225°: qB's solutions are outside it now.
    await page.selectOption('#model', 'printed');
    assert.match(await page.locator('#ik-message').textContent(),
      /^Solved again for “PUMA560 \(Table 1 as printed\)”: \d+ solutions, 0 inside the joint limits/);
    assert.match(await row('lun').locator('.badge-bad').textContent(), /outside: J3/);
    assert.equal(await row('lun').getByRole('button', { name: /Apply/ }).isDisabled(), true);
    assert.equal(await page.locator('#ik-tbody button:enabled').count(), 0, 'no stale Apply button');
    await page.selectOption('#model', 'used');
    assert.match(await page.locator('#ik-message').textContent(), /inside the joint limits/);
    assert.ok(await row('lun').getByRole('button', { name: /Apply/ }).isEnabled());

    // A T pasted in matrix mode survives a unit switch, and Solve uses it.
    await page.click('button[data-pose="qA"]');
    await page.click('label[for="ik-mode-matrix"]');
    await page.fill('#ik-matrix', '[0 1 0 -0.1491; 0 0 1 0.8649; 1 0 0 -0.0203; 0 0 0 1]');
    await page.click('label[for="unit-mm"]');
    assert.equal(await page.locator('#ik-x').inputValue(), '-149.100');
    await page.click('#ik-solve');
    await row('lun').waitFor();
    const cells = await row('lun').locator('td.num').allTextContents();
    assert.deepEqual(cells, ['90.0', '0.0', '\u221290.0', '0.0', '0.0', '0.0']);
  });
});

test('Paper A→B plays to qB, draws Figures 5–7 and scrubs to the fixture samples', async () => {
  const paper = fixture('traj.json').paper_A_to_B;
  await withPage('/', async ({ page }) => {
    await page.click('#traj-paper');
    assert.match(await page.locator('#traj-summary').textContent(), /36 samples.*1\.960 s/);
    await page.selectOption('#traj-speed', '2');
    await page.click('#traj-play');
    await page.waitForFunction(() => document.querySelector('#traj-play').textContent.includes('Pause'));
    // 1.96 s at 2× takes about a second.
    await page.waitForFunction(() => document.querySelector('#traj-play').textContent.includes('Play'), null, {
      timeout: 10_000,
    });
    assert.deepEqual(await jointBoxes(page), ['90.00', '0.00', '-90.00', '0.00', '0.00', '0.00']);
    assert.match(await page.locator('#traj-time-readout').textContent(), /t = 1\.960 s of 1\.960 s · sample 36 of 36/);

    // The three plots are drawn: uPlot canvases with non-blank pixels.
    await page.waitForFunction(() => document.querySelectorAll('.plot-host canvas').length === 3);
    const inked = await page.$$eval('.plot-host canvas', (cs) =>
      cs.map((c) => {
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++;
        return n;
      }),
    );
    assert.equal(inked.length, 3);
    for (const n of inked) assert.ok(n > 500, `plot has ink (${n} pixels)`);

    // Scrub with the keyboard to sample 18 (t = 1.008 s).
    await page.locator('#traj-scrub').focus();
    await page.keyboard.press('Home');
    for (let i = 0; i < 18; i++) await page.keyboard.press('ArrowRight');
    assert.match(await page.locator('#traj-time-readout').textContent(), /t = 1\.008 s .* sample 19 of 36/);
    const boxes = await jointBoxes(page);
    assert.deepEqual(boxes, paper.q[18].map((v) => shownInput(v * DEG, 2)));
    // The legends follow the scrubber: Figure 5 shows q1 at that sample.
    const legend = await page.locator('#fig5-plot .u-legend').textContent();
    assert.ok(legend.includes(shown(paper.q[18][0] * DEG, 2)), legend);
    // And the readout is fkine of that sample.
    const q = await getQ(page);
    paper.q[18].forEach((v, i) => assert.ok(Math.abs(q[i] - v) < 1e-9, `q${i + 1} vs fixture`));
    assert.deepEqual((await readout(page)).xyz, paper.tip_xyz[18].map((v) => shown(v, 4)));

    // Clicking a plot jumps to the sample under the cursor.
    await page.locator('#fig6-plot').scrollIntoViewIfNeeded();
    const plot = await page.locator('#fig6-plot .u-over').boundingBox();
    await page.mouse.click(plot.x + plot.width * 0.3, plot.y + plot.height / 2);
    const m = (await page.locator('#traj-time-readout').textContent()).match(/sample (\d+) of 36/);
    const k = Number(m[1]) - 1;
    assert.ok(k > 5 && k < 16, `clicked near 30 % of the time axis: sample ${k}`);
    assert.deepEqual(await jointBoxes(page), paper.q[k].map((v) => shownInput(v * DEG, 2)));

    // Sample 10 via the scrubber's End/ArrowLeft keys too.
    await page.locator('#traj-scrub').focus();
    await page.keyboard.press('End');
    for (let i = 0; i < 25; i++) await page.keyboard.press('ArrowLeft');
    assert.deepEqual(await jointBoxes(page), paper.q[10].map((v) => shownInput(v * DEG, 2)));
    assert.deepEqual(await brokenText(page), []);
  });
});

test('loop keeps playing past B; Stop returns to A; a slider grab pauses', async () => {
  await withPage('/', async ({ page }) => {
    await page.click('#traj-paper');
    await page.selectOption('#traj-speed', '2');
    await page.check('#traj-loop');
    await page.click('#traj-play');
    await page.waitForTimeout(1600); // longer than one pass at 2×
    assert.match(await page.locator('#traj-play').textContent(), /Pause/);
    // Taking over with the keyboard on a slider pauses playback.
    await page.locator('#joint-6-slider').focus();
    await page.keyboard.press('ArrowRight');
    assert.match(await page.locator('#traj-play').textContent(), /Play/);
    await page.click('#traj-stop');
    assert.deepEqual(await jointBoxes(page), ['0.00', '0.00', '0.00', '0.00', '0.00', '0.00']);
    assert.match(await page.locator('#traj-time-readout').textContent(), /t = 0\.000 s .* sample 1 of 36/);
  });
});

test('Export CSV downloads every sample with t, q, qd, qdd and the tip position', async () => {
  const paper = fixture('traj.json').paper_A_to_B;
  await withPage('/', async ({ page }) => {
    await page.click('#traj-paper');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#traj-export')]);
    const text = await readFile(await download.path(), 'utf8');
    const lines = text.trim().split('\n');
    const head = lines[0].split(',');
    assert.equal(head.length, 1 + 18 + 3);
    assert.deepEqual(head.slice(0, 2), ['t', 'q1']);
    assert.deepEqual(head.slice(-3), ['x', 'y', 'z']);
    assert.equal(lines.length, 37);
    const row = lines[19].split(',').map(Number);
    assert.ok(Math.abs(row[0] - paper.t[18]) < 1e-12);
    for (let j = 0; j < 6; j++) {
      assert.ok(Math.abs(row[1 + j] - paper.q[18][j]) < 1e-9);
      assert.ok(Math.abs(row[7 + j] - paper.qd[18][j]) < 1e-9);
      assert.ok(Math.abs(row[13 + j] - paper.qdd[18][j]) < 1e-9);
    }
    for (let c = 0; c < 3; c++) assert.ok(Math.abs(row[19 + c] - paper.tip_xyz[18][c]) < 1e-9);

    // The line under the timing fields names the active sample mode.
    const summary = () => page.locator('#traj-summary').textContent();
    assert.equal(await summary(), "36 samples at MATLAB's 0:0.056:2, quintic (jtraj); the arm arrives at B at t = 1.960 s"
      + ' \u2014 the colon range stops short of 2 s, and the toolbox scales the motion to max(t).');
    await page.selectOption('#traj-time', 'exact');
    assert.equal(await summary(),
      '37 samples ending exactly at T = 2 s (every 0.056 s, the last step 0.040 s), quintic (jtraj); the arm arrives at B at t = 2.000 s.');
    await page.fill('#traj-step', '0.05');
    await page.locator('#traj-step').press('Enter');
    assert.match(await summary(), /^41 samples ending exactly at T = 2 s \(every 0\.05 s\),/);
    await page.selectOption('#traj-time', 'colon');
    assert.equal(await summary(), "41 samples at MATLAB's 0:0.05:2, quintic (jtraj); the arm arrives at B at t = 2.000 s.");
    // A long motion: 12 000 dense samples, the tip path sent to the view is thinned.
    await page.fill('#traj-duration', '100');
    await page.locator('#traj-duration').press('Enter');
    assert.match(await summary(), /^2001 samples at MATLAB's 0:0\.05:100/);
  });
});

test('the tip path for the view is thinned evenly to the Viewer\u2019s 2000 points, ends kept', async () => {
  const { thinTipPath, MAX_TRAIL } = await import('../web/panels/playback.js');
  assert.equal(MAX_TRAIL, 2000);
  const robot = P.Robot.puma560();
  try {
    const dense = P.jtraj(robot.named('qA'), robot.named('qB'), P.timeVector(100, 1 / 120), undefined, undefined);
    const n = dense.n;
    assert.ok(n > 12000, `${n} dense samples`);
    const q = dense.q;
    const full = robot.tipPositions(q);
    const trail = thinTipPath(robot, q);
    assert.equal(trail.length, 2000 * 3);
    assert.deepEqual(Array.from(trail.slice(0, 3)), Array.from(full.slice(0, 3)));
    assert.deepEqual(Array.from(trail.slice(-3)), Array.from(full.slice(-3)));
    // Point 1000 of 2000 is dense sample round(1000 · (n − 1) / 1999).
    const k = Math.round((1000 * (n - 1)) / 1999);
    assert.deepEqual(Array.from(trail.slice(3000, 3003)), Array.from(full.slice(3 * k, 3 * k + 3)));
    // A short path is sent whole.
    const short = q.subarray(0, 6 * 236);
    assert.deepEqual(Array.from(thinTipPath(robot, short)), Array.from(robot.tipPositions(short)));
  } finally {
    robot.free();
  }
});

test('?q= opens that pose (clamped with a notice); ?embed=1 shows only the view and sliders', async () => {
  await withPage('/?q=0,-45,-30,0,45,0', async ({ page }) => {
    assert.deepEqual(await jointBoxes(page), ['0.00', '-45.00', '-30.00', '0.00', '45.00', '0.00']);
    assert.deepEqual(await readout(page), expectedReadout([0, -45, -30, 0, 45, 0].map((v) => v / DEG)));
  });
  await withPage('/?q=0,-1.5708,-1.5708,0,0,0&unit=rad', async ({ page }) => {
    assert.deepEqual(await jointBoxes(page), ['0.0000', '-1.5708', '-1.5708', '0.0000', '0.0000', '0.0000']);
    // In radians a slider step is about 0.002 rad.
    assert.equal(await page.locator('#joint-1-slider').getAttribute('max'), String(Math.round((320 / DEG) / 0.002)));
  });
  await withPage('/?q=200,0,0,0,0,0', async ({ page }) => {
    assert.equal((await jointBoxes(page))[0], '160.00');
    assert.ok((await noticeTexts(page)).some((t) => t.includes('J1 clamped to 160.0° (its upper limit)')));
  });
  await withPage('/?embed=1&q=10,0,0,0,0,0', async ({ page }) => {
    assert.ok(await page.locator('#view').isVisible());
    assert.equal(await page.locator('input[type=range].joint-slider:visible').count(), 6);
    for (const sel of ['header', '#readout-panel', '#ik-panel', '#traj-panel', '#model-panel', '.presets']) {
      assert.equal(await page.locator(sel).isVisible(), false, `${sel} is hidden`);
    }
    assert.equal((await jointBoxes(page))[0], '10.00');
    await page.screenshot({ path: join(SHOTS, 'embed-800x500.png') });
  }, { viewport: { width: 800, height: 500 } });
});

test('a malformed ?q= shows a notice, the default pose, and no NaN anywhere', async () => {
  for (const q of ['abc', '1,2,3', '0,0,0,0,0,NaN', ',,,,,']) {
    await withPage(`/?q=${encodeURIComponent(q)}`, async ({ page }) => {
      const notes = await noticeTexts(page);
      assert.ok(notes.some((t) => t.startsWith('Ignored q=')), `${q}: ${JSON.stringify(notes)}`);
      assert.deepEqual(await jointBoxes(page), ['0.00', '0.00', '0.00', '0.00', '0.00', '0.00']);
      // A notice may quote the offending text ("NaN"); nothing else may show it.
      assert.deepEqual(await brokenText(page, { exceptNotices: q.includes('NaN') }), []);
    });
  }
});

test('the model selector rebuilds the sliders with the printed limits and clamps qB', async () => {
  await withPage('/', async ({ page }) => {
    await page.click('button[data-pose="qB"]');
    await page.selectOption('#model', 'printed');
    const j3 = await page.$eval('#joint-3-slider', (e) => [Number(e.max), e.labels[0].textContent]);
    assert.equal(j3[0], 2700);
    assert.ok(j3[1].endsWith('\u221245 … 225°'), j3[1]);
    await page.locator('#joint-3-slider').focus();
    await page.keyboard.press('End');
    // Towards 225° the forearm meets the floor first: the slider stops there and says so.
    const j3End = (await jointBoxes(page))[2];
    if (j3End !== '225.00') assert.match(await page.locator('#joints-stop').textContent(), /^J3 stopped at contact/, j3End);
    assert.ok(Number(j3End) > 45, `J3 went past the used limit: ${j3End}`);
    await page.click('button[data-pose="qB"]');
    assert.equal((await jointBoxes(page))[2], '-45.00');
    assert.ok((await noticeTexts(page)).some((t) => t.includes('J3 clamped to \u221245.0° (its lower limit)')));
    // The trajectory panel flags that the paper's motion leaves these limits.
    assert.match(await page.locator('#traj-warning').textContent(), /outside the joint limits of this model at J3/);
    await page.locator('#model-panel summary').click();
    assert.match(await page.locator('table.dh tbody tr:nth-child(3)').textContent(), /−45 … 225$/);
    const dhHead = () => page.$$eval('table.dh thead th', (ths) => ths.map((th) => th.textContent));
    assert.deepEqual(await dhHead(), ['i', 'αi−1 (°)', 'ai−1 (m)', 'di (m)', 'θ offset (°)', 'limits (°)']);
    await page.click('label[for="unit-rad"]');
    assert.deepEqual(await dhHead(), ['i', 'αi−1 (rad)', 'ai−1 (m)', 'di (m)', 'θ offset (rad)', 'limits (rad)']);
    assert.match(await page.locator('table.dh tbody tr:nth-child(3)').textContent(), /−0\.7854 … 3\.9270$/);
    await page.click('label[for="unit-deg"]');
    assert.match(await page.locator('.errata').textContent(), /0\.1491/);

    await page.selectOption('#model', 'used');
    await page.click('button[data-pose="qB"]');
    assert.equal((await jointBoxes(page))[2], '-90.00');
  });
});

test('units: radians and millimetres', async () => {
  await withPage('/', async ({ page }) => {
    await page.click('button[data-pose="qB"]');
    await page.click('label[for="unit-rad"]');
    const s1 = await page.$eval('#joint-1-slider', (e) => [Number(e.min), Number(e.max), e.labels[0].textContent]);
    assert.deepEqual(s1.slice(0, 2), [0, Math.round((320 / DEG) / 0.002)]);
    assert.ok(s1[2].endsWith('\u22122.793 … 2.793 rad'), s1[2]);
    assert.deepEqual(await jointBoxes(page), ['1.5708', '0.0000', '-1.5708', '0.0000', '0.0000', '0.0000']);
    assert.match(await page.locator('#orient-value-1').textContent(), /^−1\.5708 rad$/);
    await page.click('label[for="unit-mm"]');
    assert.deepEqual((await readout(page)).xyz, ['\u2212149.1', '864.9', '\u221220.3']);
    await page.selectOption('#orientation', 'noa');
    assert.ok(await page.locator('#orient-vectors').isVisible());
    assert.deepEqual(await brokenText(page), []);
  });
});

test('the 3D view orbits, pans and zooms with the mouse and resets', async () => {
  await withPage('/', async ({ page }) => {
    const canvas = page.locator('#view');
    const snap = () => canvas.evaluate((c) => c.toDataURL());
    const b = await canvas.boundingBox();
    const dpr = await page.evaluate(() => devicePixelRatio);
    assert.equal(await canvas.evaluate((c) => c.width), Math.round(b.width * dpr), 'backing store matches CSS size × dpr');
    const initial = await snap();
    const cx = b.x + b.width / 2;
    const cy = b.y + b.height / 2;
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 80, cy + 20, { steps: 5 });
    await page.mouse.up();
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const orbited = await snap();
    assert.notEqual(orbited, initial, 'left-drag orbits');
    const before = await orangePixels(page);
    await page.mouse.move(cx, cy);
    await page.mouse.wheel(0, -300);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    assert.notEqual(await snap(), orbited, 'wheel changes the view');
    const after = await orangePixels(page);
    assert.ok(after > 1.2 * before, `wheel up zooms in (${before} → ${after} orange pixels)`);
    // Right-drag pans: the picture moves, the orange area stays about the same.
    const zoomed = await snap();
    await page.mouse.move(cx, cy);
    await page.mouse.down({ button: 'right' });
    await page.mouse.move(cx + 60, cy + 30, { steps: 4 });
    await page.mouse.up({ button: 'right' });
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    assert.notEqual(await snap(), zoomed, 'right-drag pans');
    await page.click('#reset-view');
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    assert.equal(await snap(), initial, 'reset view restores the default camera');
    // The joint axes are off at first (an uncluttered first view); showing them redraws.
    assert.equal(await page.isChecked('#show-jointAxes'), false);
    await page.check('#show-jointAxes');
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    assert.notEqual(await snap(), initial, 'showing the joint axes redraws');
  });
});

test('touch: one finger orbits, two fingers pinch-zoom', async () => {
  await withPage('/', async ({ page }) => {
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 2 });
    const canvas = page.locator('#view');
    const snap = () => canvas.evaluate((c) => c.toDataURL());
    const frame = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const b = await canvas.boundingBox();
    const cx = b.x + b.width / 2;
    const cy = b.y + b.height / 2;
    const touch = (type, points) =>
      cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
    const initial = await snap();

    await touch('touchStart', [[cx, cy]]);
    for (let i = 1; i <= 6; i++) await touch('touchMove', [[cx + 12 * i, cy]]);
    await touch('touchEnd', []);
    await frame();
    const orbited = await snap();
    assert.notEqual(orbited, initial, 'one-finger drag orbits');
    const before = await orangePixels(page);

    await touch('touchStart', [[cx - 40, cy], [cx + 40, cy]]);
    for (let i = 1; i <= 6; i++) await touch('touchMove', [[cx - 40 - 10 * i, cy], [cx + 40 + 10 * i, cy]]);
    await touch('touchEnd', []);
    await frame();
    assert.notEqual(await snap(), orbited, 'pinch changes the view');
    const after = await orangePixels(page);
    assert.ok(after > 1.5 * before, `pinching out zooms in (${before} → ${after} orange pixels)`);
    // The page itself did not scroll or zoom.
    assert.equal(await page.evaluate(() => window.scrollY), 0);
  });
});

test('every control has an accessible name and a visible focus style', async () => {
  await withPage('/', async ({ page }) => {
    await page.click('#ik-use-current');
    await page.click('#ik-solve');
    await page.locator('#ik-tbody tr').first().waitFor();
    const unnamed = await page.evaluate(() =>
      [...document.querySelectorAll('input, select, textarea, button, canvas[tabindex]')]
        .filter((el) => {
          const named =
            (el.labels && el.labels.length > 0 && [...el.labels].some((l) => l.textContent.trim() !== '')) ||
            el.getAttribute('aria-label') ||
            el.getAttribute('aria-labelledby') ||
            (el.tagName === 'BUTTON' && el.textContent.trim() !== '');
          return !named;
        })
        .map((el) => el.outerHTML.slice(0, 80)),
    );
    assert.deepEqual(unnamed, []);
    // Keyboard focus on a slider draws an outline.
    await page.locator('#joint-2-slider').focus();
    await page.keyboard.press('ArrowLeft');
    const outline = await page.$eval('#joint-2-slider', (e) => getComputedStyle(e).outlineStyle);
    assert.notEqual(outline, 'none');
  });
});

test('a plot library that throws is reported in the plots, not as an unhandled rejection', async () => {
  const broken = (p) =>
    p.route(/uPlot\.iife\.min\.js$/, (route) =>
      route.fulfill({ contentType: 'text/javascript', body: 'window.uPlot = function () { throw new Error("broken build"); };' }));
  await withPage('/', async ({ page }) => {
    await page.waitForFunction(() => document.querySelectorAll('.plot-host.plot-error').length === 3);
    for (const text of await page.$$eval('.plot-host', (hs) => hs.map((h) => h.textContent))) {
      assert.equal(text, 'Could not draw the plots: Broken build.');
    }
    // The rest of the page works: the trajectory still plans and plays its samples.
    await page.click('#traj-paper');
    assert.match(await page.locator('#traj-summary').textContent(), /^36 samples/);
  }, { beforeGoto: broken });
});

test('a missing wasm file is reported in the page', async () => {
  const { page, context } = await openPage(browser, '/', {
    beforeGoto: (p) => p.route(/puma560_bg\.wasm$/, (route) => route.abort()),
  });
  try {
    await page.waitForFunction(() => document.querySelector('#status').classList.contains('status-error'));
    assert.match(await page.locator('#status').textContent(), /^Could not load the kinematics module \(puma560_bg\.wasm\): /);
    assert.equal(await page.locator('#app').isVisible(), false);
  } finally {
    await context.close();
  }
});

test('screenshots at 1280×800 and 768×1024', async () => {
  for (const [w, h] of [[1280, 800], [768, 1024]]) {
    await withPage('/', async ({ page }) => {
      await page.click('#traj-paper');
      await page.waitForFunction(() => document.querySelectorAll('.plot-host canvas').length === 3);
      await page.locator('#traj-scrub').focus();
      await page.keyboard.press('Home');
      for (let i = 0; i < 18; i++) await page.keyboard.press('ArrowRight');
      await page.locator('#traj-scrub').blur();
      await page.screenshot({ path: join(SHOTS, `pendant-${w}x${h}.png`) });
      await page.screenshot({ path: join(SHOTS, `pendant-${w}x${h}-full.png`), fullPage: true });
      // Nothing overflows the viewport horizontally.
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      assert.ok(overflow <= 0, `horizontal overflow ${overflow}px`);
    }, { viewport: { width: w, height: h } });
  }
});
