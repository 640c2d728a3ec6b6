// Browser tests of what a student does that broke under real use (issue 16):
// editing a typed IK matrix across a unit switch, typing a move's duration
// and pressing Enter — each with real gestures in Chromium, and no page or
// console error (pageRunner fails the test on any).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { launchWithOracle, closeOracle, ready, pageRunner, noticeTexts } from './support/pendant.mjs';

let oracle = {};
before(async () => {
  oracle = await launchWithOracle();
});
after(() => closeOracle(oracle));

const withPage = pageRunner(() => oracle.browser, 'real-use');

test('a typed matrix that is not a rigid transform survives a degrees → radians switch', async () => {
  await withPage('/', async ({ page, errors }) => {
    await ready(page, errors);
    await page.click('label[for="ik-mode-matrix"]');
    const typed = '[2 0 0 0.3; 0 1 0 0.1; 0 0 1 0.2; 0 0 0 1]';
    await page.locator('#ik-matrix').fill(typed);
    await page.click('label[for="unit-rad"]');
    await page.click('label[for="unit-deg"]');
    // Left as typed (no roll, pitch, yaw exist for it), and Solve says why.
    assert.equal(await page.locator('#ik-matrix').inputValue(), typed);
    await page.click('#ik-solve');
    assert.match(await page.locator('#ik-message').textContent(), /rigid/);
    assert.deepEqual(errors, []);
  });
});

test('typing a move duration and pressing Enter re-renders the list without an error', async () => {
  await withPage('/', async ({ page, errors }) => {
    await ready(page, errors);
    await page.click('#points-teach');
    await page.click('button[data-pose="qB"]');
    await page.click('#points-teach');
    await page.click('#program-add-movej');
    const box = page.locator('.move-duration').first();
    await box.click();
    await box.press('Control+A');
    await page.keyboard.type('3.5');
    await page.keyboard.press('Enter');
    assert.equal(await page.locator('.move-duration').first().inputValue(), '3.5');
    // Focus stays on the same move's duration, so Tab continues from it.
    assert.equal(await page.evaluate(() => document.activeElement?.classList.contains('move-duration')), true);
    // Typed again and left with Tab (a change event on blur) — the same path.
    await page.keyboard.press('Control+A');
    await page.keyboard.type('4');
    await page.keyboard.press('Tab');
    assert.equal(await page.locator('.move-duration').first().inputValue(), '4');
    assert.deepEqual(errors, []);
  });
});

// --- nothing passes through the pedestal (issue 16 §2) ------------------------------------

/** The start: clear of everything, the wrist above the pedestal's side. */
const CLEAR = '0,-220,-225,0,0,0';
const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));
/** The deepest overlap at q by the Node oracle (m, < 0), or 0 when every pair is clear. */
const deepest = (q) => Math.min(0, ...Array.from(oracle.robot.selfCollisions(Float64Array.from(q)), (c) => c.distance));

test('eight presses of J3+ stop at the pedestal and say so; a press back moves out', async () => {
  await withPage(`/?q=${CLEAR}`, async ({ page, errors }) => {
    await ready(page, errors);
    const q0 = await getQ(page);
    assert.equal(deepest(q0), 0, 'the start is clear');
    await page.click('label[for="jog-inc-2"]'); // 10° a press
    let stoppedAt = -1;
    for (let k = 0; k < 8; k++) {
      await page.click('#jog-j3-plus');
      const reason = await page.locator('#jog-reason').textContent();
      if (reason !== '') {
        stoppedAt = k;
        assert.match(reason, /^Jog \+J3 stopped\. .* would hit (the )?(pedestal|floor)/i, reason);
        break;
      }
    }
    assert.ok(stoppedAt >= 0, 'a press was stopped');
    const q = await getQ(page);
    assert.equal(deepest(q), 0, 'stopped clear of the contact');
    assert.ok(q[2] > q0[2] && q[2] < q0[2] + (10 * (stoppedAt + 1) * Math.PI) / 180, 'J3 moved up to the contact');
    q.forEach((v, j) => j === 2 || assert.equal(v, q0[j]));
    // Within 0.1 mm of it: the next press does not move J3 by more than a hair.
    await page.click('#jog-j3-plus');
    const q2 = await getQ(page);
    assert.ok(Math.abs(q2[2] - q[2]) < 1e-3, `${q2[2]} vs ${q[2]}`);
    // Out of the contact is free (1°: 10° would pass J3's lower limit).
    await page.click('label[for="jog-inc-1"]');
    await page.click('#jog-j3-minus');
    assert.equal(await page.locator('#jog-reason').textContent(), '');
    assert.ok((await getQ(page))[2] < q[2]);
  });
});

test('a slider drag and a typed value stop at contact, the slider where the arm is', async () => {
  await withPage(`/?q=${CLEAR}`, async ({ page, errors }) => {
    await ready(page, errors);
    // The drag: J3 −225° → −134°, through the pedestal and into the floor.
    const slider = page.locator('#joint-3-slider');
    await slider.scrollIntoViewIfNeeded();
    const box = await slider.boundingBox();
    const [lo, hi] = [-225, 45];
    const xAt = (deg) => box.x + 8 + ((deg - lo) / (hi - lo)) * (box.width - 16);
    await page.mouse.move(xAt(-225), box.y + box.height / 2);
    await page.mouse.down();
    for (let k = 1; k <= 20; k++) await page.mouse.move(xAt(-225 + (91 * k) / 20), box.y + box.height / 2);
    await page.mouse.up();
    const q = await getQ(page);
    assert.equal(deepest(q), 0, 'the drag stopped clear');
    assert.ok(q[2] * (180 / Math.PI) < -150, `J3 at ${q[2] * (180 / Math.PI)}°`);
    const stop = page.locator('#joints-stop');
    assert.equal(await stop.isVisible(), true);
    assert.match(await stop.textContent(), /^J3 stopped at contact: .*would hit/);
    // The slider shows the arm's J3, not the pointer's.
    const shownDeg = Number(await page.locator('#joint-3-value').inputValue());
    assert.ok(Math.abs(shownDeg - q[2] * (180 / Math.PI)) < 0.01, `${shownDeg}`);
    const max = Number(await slider.getAttribute('max'));
    const index = Number(await slider.inputValue());
    assert.ok(Math.abs(lo + ((hi - lo) * index) / max - q[2] * (180 / Math.PI)) <= (hi - lo) / max, 'the thumb is at the arm');

    // A typed value into the floor stops the same way.
    await page.goto(new URL(`/?q=${CLEAR}`, page.url()).href);
    await ready(page, errors);
    await page.locator('#joint-3-value').fill('-134');
    await page.locator('#joint-3-value').press('Enter');
    const q2 = await getQ(page);
    assert.equal(deepest(q2), 0);
    assert.ok(q2[2] * (180 / Math.PI) < -150);
    assert.match(await page.locator('#joints-stop').textContent(), /^J3 stopped at contact/);
    assert.equal(await page.locator('#joint-3-value').inputValue(), (q2[2] * (180 / Math.PI)).toFixed(2));
    // Any other move clears the line.
    await page.locator('#joint-1-value').fill('10');
    await page.locator('#joint-1-value').press('Enter');
    assert.equal(await page.locator('#joints-stop').isVisible(), false);
  });
});

test('in Chinese the stop says so in Chinese', async () => {
  await withPage(`/?q=${CLEAR}&lang=zh`, async ({ page, errors }) => {
    await ready(page, errors);
    await page.locator('#joint-3-value').fill('-134');
    await page.locator('#joint-3-value').press('Enter');
    assert.match(await page.locator('#joints-stop').textContent(), /^J3 在接触处停止：/);
  });
});

// --- a run starts where the arm is (issue 16 §3) -------------------------------------------

/** Starts recording, every animation frame, the time (ms) and the arm's q (rad). */
const recordFrames = (page) =>
  page.evaluate(() => {
    window.__frames = [];
    const tick = (now) => {
      window.__frames.push([now, ...window.pendant.getQ()]);
      window.__recording = requestAnimationFrame(tick);
    };
    window.__recording = requestAnimationFrame(tick);
  });
/** Stops recording; the frames recorded. */
const stopFrames = (page) =>
  page.evaluate(() => {
    cancelAnimationFrame(window.__recording);
    return window.__frames;
  });

/**
 * The largest step of any joint between two drawn frames, against what the
 * fastest joint speed `vmax` (rad/s) allows over that frame's interval and
 * the one before (this recorder's frame callback may run before or after
 * the transport's in a frame, so one recorded step can hold two of its
 * ticks) plus one sample step `dt` (the transport shows the last sample at
 * or before the time): {worst, allowed} of the frame with the largest ratio.
 */
function largestStep(frames, vmax, dt) {
  let worst = { ratio: 0, step: 0, allowed: 0 };
  for (let k = 1; k < frames.length; k++) {
    const step = Math.max(...frames[k].slice(1).map((v, j) => Math.abs(v - frames[k - 1][1 + j])));
    const span = (frames[k][0] - frames[Math.max(0, k - 2)][0]) / 1000;
    const allowed = vmax * (span + dt) + 1e-9;
    if (step / allowed > worst.ratio) worst = { ratio: step / allowed, step, allowed };
  }
  return worst;
}

test('Run from elsewhere first makes a checked approach (move 0) and never jumps', async () => {
  await withPage('/?q=0,0,0,0,0,0', async ({ page, errors }) => {
    await ready(page, errors);
    await page.click('#points-teach'); // P1 = qA
    await page.click('button[data-pose="qB"]');
    await page.click('#points-teach'); // P2 = qB
    await page.click('#program-add-movej');
    // The arm at (0, −45, −30, 0, 45, 0)°, the program starting at qA.
    for (const [j, v] of [[1, 0], [2, -45], [3, -30], [4, 0], [5, 45], [6, 0]]) {
      await page.locator(`#joint-${j}-value`).fill(String(v));
      await page.locator(`#joint-${j}-value`).press('Enter');
    }
    const here = await getQ(page);
    await page.click('#program-check');
    const approach = page.locator('#move-list .move-approach');
    assert.equal(await approach.count(), 1, 'move 0 is shown');
    assert.match(await approach.textContent(), /MoveJ from where the arm is to P1, 2\.95 s/);
    assert.equal(await approach.getAttribute('data-status'), 'ok');
    // The oracle: the same approach, checked.
    const program = await page.evaluate(() => window.pendant.program());
    const run = oracle.robot.withApproach(program, Float64Array.from(here));
    assert.equal(run.moves[0].duration, 2.95);
    assert.deepEqual(oracle.robot.checkProgram(run).problems, []);

    const plan = oracle.robot.planProgram(run, { dt: 1 / 120 });
    const vmax = Math.max(...Array.from(plan.qd, Math.abs));
    await recordFrames(page);
    await page.click('#program-run');
    await page.waitForFunction(() => document.querySelector('#program-run').textContent.includes('Pause'));
    await page.waitForFunction(() => document.querySelector('#program-run').textContent.includes('Run'), null, { timeout: 20_000 });
    const frames = await stopFrames(page);
    assert.deepEqual(frames[0].slice(1), here, 'it starts where the arm is');
    const end = await getQ(page);
    assert.deepEqual(end, program.points[1].q, 'it ends at P2');
    const worst = largestStep(frames, vmax, 1 / 100);
    assert.ok(worst.ratio <= 1, `a joint stepped ${worst.step} rad between frames, ${worst.allowed} allowed`);
    assert.ok(frames.length > 60, `${frames.length} frames`);
  });
});

test('an approach that would pass through the pedestal is move 0’s problem and Run refuses', async () => {
  await withPage('/?q=0,0,0,0,0,0', async ({ page, errors }) => {
    await ready(page, errors);
    await page.click('#points-teach'); // P1 = qA
    await page.click('button[data-pose="qB"]');
    await page.click('#points-teach');
    await page.click('#program-add-movej');
    // The arm by the pedestal on the far side: the straight joint move to qA sweeps through it.
    await page.goto(new URL(`/?q=${CLEAR}`, page.url()).href);
    await ready(page, errors);
    const here = await getQ(page);
    const program = await page.evaluate(() => window.pendant.program());
    const run = oracle.robot.withApproach(program, Float64Array.from(here));
    const expected = oracle.robot.checkProgram(run).problems.filter((p) => p.move === 0);
    await page.click('#program-check');
    const approach = page.locator('#move-list .move-approach');
    if (expected.length === 0) {
      assert.equal(await approach.getAttribute('data-status'), 'ok');
      return;
    }
    assert.equal(await approach.getAttribute('data-status'), 'bad');
    // The program itself is fine, so Run is offered; pressed, it refuses and says why.
    await page.click('#program-run');
    assert.ok((await noticeTexts(page)).some((t) => t.startsWith('The arm cannot move there from where it is:')));
    assert.deepEqual(await getQ(page), here, 'the arm did not move');
  });
});

test('an A→B loop goes back to A by an approach, never by a jump', async () => {
  await withPage('/', async ({ page, errors }) => {
    await ready(page, errors);
    await page.click('#traj-paper');
    await page.selectOption('#traj-speed', '2');
    await page.check('#traj-loop');
    // Wall-clock joint speed at 2×: the paper's A→B peaks at 15/8 · 90° / 1.96 s = 1.50 rad/s
    // (3.0 at 2×), the approach at 0.5 rad/s (1.0); its samples are 0.056 s apart (0.028 s of
    // wall time at 2×). A jump from B back to A would be 90° (1.57 rad) in one frame.
    const vmax = 3.2;
    await recordFrames(page);
    await page.click('#traj-play');
    // Through one end, the hold, the approach back to A and into the second pass.
    await page.waitForFunction(() => /^Approaching/.test(document.querySelector('#traj-time-readout').textContent), null, { timeout: 15_000 });
    await page.waitForFunction(() => /^t = /.test(document.querySelector('#traj-time-readout').textContent), null, { timeout: 15_000 });
    const frames = await stopFrames(page);
    await page.click('#traj-play');
    const worst = largestStep(frames, vmax, 0.03);
    assert.ok(worst.ratio <= 1, `a joint stepped ${worst.step} rad between frames, ${worst.allowed} allowed`);
  });
});
