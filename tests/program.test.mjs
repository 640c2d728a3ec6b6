// Browser tests of the taught points and program panels (the issue's
// done-when: teach three points; build a MoveJ/MoveL program; Check flags
// a point outside the limits and a MoveL through a singularity; Run ends
// at the last point; export, reload, import). Real clicks, typing and file
// choosers in headless Chromium; the expected numbers and words come from
// the same wasm module and message catalogue loaded in Node.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir, mkdtemp, readFile, writeFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { launchBrowser, openPage } from './support/browser.mjs';
import { loadWasm, DEG, shown, shownInput, ready, jointBoxes, readout, noticeTexts, brokenText, pageRunner } from './support/pendant.mjs';
import { describeError } from '../web/i18n/index.js';

const SHOTS = join(dirname(fileURLToPath(import.meta.url)), 'screenshots');
const STORAGE_KEY = 'puma560-pendant.program';
const UNITS = { angle: 'deg', length: 'm' };

let browser;
let P;
let robot;
let files;
before(async () => {
  [browser, P] = await Promise.all([launchBrowser(), loadWasm()]);
  robot = P.Robot.puma560();
  await mkdir(SHOTS, { recursive: true });
  files = await mkdtemp(join(tmpdir(), 'pendant-program-'));
});
after(async () => {
  robot?.free();
  await browser?.close();
  if (files) await rm(files, { recursive: true, force: true });
});

const withPage = pageRunner(() => browser, 'program', { fullPage: true });

const program = (points, moves, start = points[0].name) => ({
  format: 'puma-pendant-program', version: 1, robot: 'puma560', points, start, moves,
});
const rad = (deg) => deg.map((v) => v / DEG);

/** The paper-style poses of the first test: P1 from the link, P2 typed, P3 from slider keys. */
const P1 = [0, -45, -30, 0, 45, 0];
const P2 = [20, -30, -60, 10, 40, 0];
const P3 = [30, -30, -60, 10, 50, 20];

/** A MoveL through the wrist singularity (q5 from +20° to −20°) and a MoveJ to a point with J2 = 1.2 rad. */
const WRIST_A = [0.3, -0.5, -1.0, 0.4, 0.349, 0.2];
const WRIST_B = [0.3, -0.5, -1.0, 0.4, -0.349, 0.2];
const HIGH_J2 = [0, 1.2, -1, 0, 0.5, 0];
const badProgram = () => program(
  [{ name: 'A', q: WRIST_A }, { name: 'B', q: WRIST_B }, { name: 'C', q: HIGH_J2 }],
  [{ type: 'MoveL', to: 'B', duration: 2 }, { type: 'MoveJ', to: 'C', duration: 2 }],
  'A',
);

const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));
const pageProgram = (page) => page.evaluate(() => window.pendant.program());
const pointNames = (page) => page.$$eval('#point-list .point-name', (els) => els.map((e) => e.value));
const moveStatuses = (page) => page.$$eval('#move-list .move-row:not(.move-approach)', (lis) => lis.map((li) => li.dataset.status));
const status = (page) => page.locator('#program-status').textContent();

async function typeJoint(page, joint, value) {
  const box = page.locator(`#joint-${joint}-value`);
  await box.fill(String(value));
  await box.press('Enter');
}

/** Waits for the check that an edit started to have run. */
async function checked(page) {
  await page.waitForFunction(() => !/Checking/.test(document.querySelector('#program-status').textContent));
}

/** Plays with the Run button until it says Run again. */
async function runToEnd(page) {
  await page.click('#program-run');
  await page.waitForFunction(() => document.querySelector('#program-run').textContent.includes('Pause'));
  await page.waitForFunction(() => document.querySelector('#program-run').textContent.includes('Run'), null, { timeout: 20_000 });
}

/** Writes `text` to a file and imports it through the file chooser. */
async function importFile(page, name, text) {
  const path = join(files, name);
  await writeFile(path, text);
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('label[for="program-import-file"]')]);
  await chooser.setFiles(path);
}

/** Expected joint boxes (deg, 2 decimals) and readout (4 decimals) for q (rad). */
function expectedAt(q) {
  const T = robot.fkine(Float64Array.from(q));
  return {
    boxes: q.map((v) => shownInput(v * DEG, 2)),
    xyz: [T[3], T[7], T[11]].map((v) => shown(v, 4)),
    T: Array.from(T, (v) => shown(v, 4)),
  };
}

/** The status the page should give each move of `p`: ok, warn (TooFast only) or bad, from the oracle's check. */
function expectedStatuses(p, options = {}) {
  const { problems } = robot.checkProgram(p, options);
  return p.moves.map((_, i) => {
    const mine = problems.filter((x) => x.move === i);
    if (mine.length === 0) return 'ok';
    return mine.every((x) => x.kind === 'TooFast') ? 'warn' : 'bad';
  });
}

/** Pixels of the move-boundary grey (#8792a2) in a canvas. */
const boundaryPixels = (locator) => locator.evaluate((c) => {
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i] === 0x87 && d[i + 1] === 0x92 && d[i + 2] === 0xa2) n++;
  return n;
});

test('teach three points, build MoveJ/MoveL/Wait, Check is green, Run and Step end at the taught points', async () => {
  await withPage(`/?q=${P1.join(',')}`, async ({ page }) => {
    // Nothing taught: Teach is there, the program cannot run.
    assert.match(await page.locator('#points-empty').textContent(), /No points yet/);
    assert.equal(await page.locator('#program-run').isDisabled(), true);
    assert.equal(await page.locator('#program-add-movej').isDisabled(), true);

    await page.click('#points-teach');
    for (let j = 1; j <= 6; j++) await typeJoint(page, j, P2[j - 1]);
    await page.click('#points-teach');
    // P3: slider keys from P2 (PageUp is +10°).
    for (const [j, presses] of [[1, 1], [5, 1], [6, 2]]) {
      await page.locator(`#joint-${j}-slider`).focus();
      for (let i = 0; i < presses; i++) await page.keyboard.press('PageUp');
    }
    assert.deepEqual(await jointBoxes(page), P3.map((v) => shownInput(v, 2)));
    await page.click('#points-teach');

    assert.deepEqual(await pointNames(page), ['P1', 'P2', 'P3']);
    const taught = (await pageProgram(page)).points;
    taught.forEach((p, i) => [P1, P2, P3][i].forEach((v, j) => assert.ok(Math.abs(p.q[j] * DEG - v) < 1e-9, `${p.name} q${j + 1}`)));
    // Each row says what the module says about its point.
    const rows = page.locator('#point-list .point-row');
    for (let i = 0; i < 3; i++) {
      const q = taught[i].q;
      const row = rows.nth(i);
      assert.equal(await row.locator('.point-config').textContent(), robot.configuration(q));
      assert.equal(robot.withinLimits(q), true);
      assert.equal(await row.locator('.badge-ok', { hasText: 'in limits' }).count(), 1);
      const sing = robot.singularities(q);
      assert.equal(await row.locator('.badge-warn').count(), sing.nearWrist || sing.nearElbow || sing.nearShoulder ? 1 : 0);
    }
    assert.equal(await page.locator('#program-start').inputValue(), 'P1');

    // The moves: MoveJ → P2, MoveL → P3 (each defaults to the next point), Wait.
    await page.click('#program-add-movej');
    await page.click('#program-add-movel');
    await page.click('#program-add-wait');
    const targets = await page.$$eval('#move-list .move-target', (els) => els.map((e) => e.value ?? e.textContent));
    assert.deepEqual(targets.slice(0, 2), ['P2', 'P3']);
    const duration1 = page.locator('#move-list .move-row:not(.move-approach)').nth(0).locator('.move-duration');
    await duration1.fill('1.5');
    await duration1.press('Enter');
    // A bad duration is refused with a notice and the box reverts.
    const duration3 = page.locator('#move-list .move-row:not(.move-approach)').nth(2).locator('.move-duration');
    await duration3.fill('-2');
    await duration3.press('Enter');
    assert.equal(await duration3.inputValue(), '1');
    assert.ok((await noticeTexts(page)).some((t) => t.startsWith('Move 3: “-2” is not a duration')));

    assert.match(await status(page), /Not checked/);
    assert.equal(await page.locator('#program-run').isDisabled(), true, 'nothing runs before it is checked');
    const expectedProgram = program(taught, [
      { type: 'MoveJ', to: 'P2', duration: 1.5 }, { type: 'MoveL', to: 'P3', duration: 2 }, { type: 'Wait', duration: 1 },
    ], 'P1');
    assert.deepEqual(await pageProgram(page), expectedProgram);
    assert.deepEqual(robot.checkProgram(expectedProgram).problems, [], 'the oracle finds nothing wrong either');

    await page.click('#program-check');
    assert.deepEqual(await moveStatuses(page), ['ok', 'ok', 'ok']);
    assert.equal(await status(page), 'Checked: 3 moves, 4.50 s, no problems. Ready to run.');
    assert.equal(await page.locator('#program-run').isEnabled(), true);

    // Figures 5–7 of the whole program, with the two inner move boundaries drawn.
    await page.waitForFunction(() => document.querySelectorAll('#program-plots .plot-host canvas').length === 3);
    for (const c of await page.locator('#program-plots .plot-host canvas').all()) {
      assert.ok((await boundaryPixels(c)) > 100, 'boundary lines drawn');
    }
    assert.equal(await boundaryPixels(page.locator('#fig5-plot canvas')), 0, 'the A→B plots have no boundaries');

    // Run (2×) ends at P3: the joint boxes and the readout are P3's.
    await page.selectOption('#program-speed-factor', '2');
    await runToEnd(page);
    const atP3 = expectedAt(taught[2].q);
    assert.deepEqual(await jointBoxes(page), atP3.boxes);
    assert.deepEqual(await readout(page), { xyz: atP3.xyz, T: atP3.T });
    assert.equal(await page.locator('#program-time').textContent(), 't = 4.50 s of 4.50 s · move 3 of 3');

    // Stop goes back to the start; Step plays one move at a time.
    await page.click('#program-stop');
    assert.deepEqual(await jointBoxes(page), expectedAt(taught[0].q).boxes);
    await page.click('#program-step');
    await page.waitForFunction(() => /^t = 1\.50 s/.test(document.querySelector('#program-time').textContent), null, { timeout: 10_000 });
    await page.waitForFunction(() => document.querySelector('#program-run').textContent.includes('Run'));
    assert.deepEqual(await jointBoxes(page), expectedAt(taught[1].q).boxes);
    assert.match(await page.locator('#program-time').textContent(), /move 1 of 3$/);
    await page.click('#program-step');
    await page.waitForFunction(() => /^t = 3\.50 s/.test(document.querySelector('#program-time').textContent), null, { timeout: 10_000 });
    assert.deepEqual(await readout(page), { xyz: atP3.xyz, T: atP3.T });

    // A joint speed limit of 30°/s: the MoveJ is amber (TooFast), the program can still run.
    await page.fill('#program-speed', '30');
    await page.locator('#program-speed').press('Enter');
    await checked(page);
    assert.deepEqual(await moveStatuses(page), ['warn', 'ok', 'ok']);
    const fast = robot.checkProgram(expectedProgram, { qdmax: Array(6).fill(30 / DEG) }).problems;
    assert.equal(fast.length, 1);
    assert.equal(await page.locator('#move-list .move-row:not(.move-approach)').nth(0).locator('.problem-text').textContent(), describeError(fast[0], UNITS));
    assert.match(await status(page), /1 warning\. It can run\./);
    assert.equal(await page.locator('#program-run').isEnabled(), true);
    await page.fill('#program-speed', '');
    await page.locator('#program-speed').press('Enter');
    await checked(page);
    assert.deepEqual(await moveStatuses(page), ['ok', 'ok', 'ok']);

    // Go to P1: a joint move through the same transport, ending at P1.
    await page.locator('#point-list .point-row').nth(0).getByRole('button', { name: 'Go to P1' }).click();
    await page.waitForFunction(() => /^Going to P1/.test(document.querySelector('#program-time').textContent));
    await page.waitForFunction(() => document.querySelector('#program-run').textContent.includes('Run'), null, { timeout: 10_000 });
    assert.deepEqual(await jointBoxes(page), expectedAt(taught[0].q).boxes);
    assert.match(await page.locator('#program-time').textContent(), /^t = 0\.00 s of 4\.50 s/, 'the program is back in the transport');

    // Editing after a Check checks again: a MoveL back to P1 from the Wait is fine too.
    await page.click('#program-add-movel');
    await checked(page);
    assert.equal((await moveStatuses(page)).length, 4);
    assert.deepEqual(await brokenText(page), []);
  });
});

test('Check flags a MoveL through the wrist singularity and a point outside the limits; Show moves the arm there', async () => {
  const bad = badProgram();
  const dt = 0.01;
  const { problems } = robot.checkProgram(bad, { dt });
  const plan = robot.planProgram(bad, { dt });
  const kinds = problems.map((p) => `${p.move}:${p.kind}`);
  assert.ok(kinds.includes('0:Singular') && kinds.includes('1:OutOfLimits'), kinds.join(' '));
  await withPage('/', async ({ page }) => {
    await importFile(page, 'bad.json', JSON.stringify(bad));
    await page.waitForFunction(() => document.querySelectorAll('#point-list .point-row').length === 3);
    assert.ok((await noticeTexts(page)).some((t) => t === 'Imported bad.json: 3 points, 2 moves.'));
    // The point rows: A and B on either side of the wrist singularity, C outside the limits at J2.
    const rows = page.locator('#point-list .point-row');
    assert.equal(await rows.nth(0).locator('.point-config').textContent(), robot.configuration(WRIST_A));
    assert.equal(await rows.nth(1).locator('.point-config').textContent(), robot.configuration(WRIST_B));
    assert.notEqual(robot.configuration(WRIST_A), robot.configuration(WRIST_B));
    assert.equal(await rows.nth(2).locator('.badge-bad').textContent(), 'outside: J2');

    await page.click('#program-check');
    assert.deepEqual(await moveStatuses(page), ['bad', 'bad']);
    assert.equal(await page.locator('#program-run').isDisabled(), true, 'red problems: it cannot run');
    assert.equal(await page.locator('#program-step').isDisabled(), true);
    // (C, leaning forward beyond J2's limit, also puts the wrist into the floor: a Collision.)
    assert.ok(kinds.includes('1:Collision'), kinds.join(' '));
    assert.match(await status(page), /^Checked: 4 errors in 2 of 2 moves\. Fix them before it can run\.$/);

    // Each move shows its problems worded by the catalogue, errors first, with their times.
    const moveProblems = (i) => page.locator('#move-list .move-row:not(.move-approach)').nth(i).locator('.problem');
    for (const i of [0, 1]) {
      const mine = problems.filter((p) => p.move === i);
      const texts = await moveProblems(i).locator('.problem-text').allTextContents();
      assert.deepEqual(texts, mine.map((p) => describeError(p, UNITS)));
      const times = await moveProblems(i).locator('.problem-time').allTextContents();
      assert.deepEqual(times, mine.map((p) => `at t = ${p.t.toFixed(2)} s`));
    }
    const limits = problems.find((p) => p.kind === 'OutOfLimits');
    assert.match(describeError(limits, UNITS), /^J2 at 45\.\d\d° is outside its limits −225\.0° … 45\.0°\.$/);
    const singular = problems.find((p) => p.kind === 'Singular');
    assert.match(describeError(singular, UNITS), /wrist singularity/);

    // Show: the arm goes to the plan's q where the singularity is met.
    const sampleAt = (t) => {
      let k = 0;
      while (k + 1 < plan.n && plan.t[k + 1] <= t + 1e-12) k++;
      return Array.from(plan.q.subarray(6 * k, 6 * k + 6));
    };
    const singularLine = moveProblems(0).filter({ hasText: 'wrist singularity' });
    if (!(await singularLine.isVisible())) await page.locator('#move-list .move-row:not(.move-approach)').nth(0).locator('summary').click();
    await singularLine.getByRole('button', { name: /^Show the arm at t = / }).click();
    const qs = await getQ(page);
    sampleAt(singular.t).forEach((v, j) => assert.ok(Math.abs(qs[j] - v) < 1e-12, `q${j + 1} at the singularity`));
    assert.notDeepEqual(qs, [0, 0, 0, 0, 0, 0]);
    // … and where J2 leaves its limits: the state holds it at the limit, and says so.
    const limitLine = moveProblems(1).filter({ hasText: 'outside its limits' });
    if (!(await limitLine.isVisible())) await page.locator('#move-list .move-row:not(.move-approach)').nth(1).locator('summary').click();
    await limitLine.getByRole('button', { name: /^Show/ }).click();
    const ql = await getQ(page);
    const expected = Array.from(robot.clamp(Float64Array.from(sampleAt(limits.t))).q);
    expected.forEach((v, j) => assert.ok(Math.abs(ql[j] - v) < 1e-12, `q${j + 1} at the limit`));
    assert.ok(Math.abs(ql[1] - 45 / DEG) < 1e-12, 'J2 held at 45°');
    assert.ok((await noticeTexts(page)).some((t) => /the arm is shown at the limit \(J2 clamped to 45\.0° \(its upper limit\)\)/.test(t)));
    assert.match(await page.locator('#program-time').textContent(), new RegExp(`^t = ${limits.t.toFixed(2)} s of 4\\.00 s · move 2 of 2$`));

    // Fixing the program by gestures: C's move becomes a Wait, the MoveL a MoveJ — all green.
    await page.locator('#move-list .move-row:not(.move-approach)').nth(1).locator('.move-type').selectOption('Wait');
    await checked(page);
    await page.locator('#move-list .move-row:not(.move-approach)').nth(0).locator('.move-type').selectOption('MoveJ');
    await checked(page);
    // C is in no move now but still outside the limits (and the wrist in the floor): the program as a whole says so.
    const whole = robot.checkProgram(await pageProgram(page)).problems;
    assert.deepEqual(whole.map((p) => [p.move, p.kind, p.point]), [[null, 'OutOfLimits', 'C'], [null, 'Collision', 'C']]);
    assert.deepEqual(await page.locator('#program-problems li .problem-text').allTextContents(), whole.map((p) => describeError(p, UNITS)));
    // Deleting C (no move goes to it) clears that.
    await page.getByRole('button', { name: 'Delete C' }).click();
    await checked(page);
    assert.deepEqual(await moveStatuses(page), ['ok', 'ok']);
    assert.equal(await page.locator('#program-problems').isVisible(), false);
    assert.equal(await page.locator('#program-run').isEnabled(), true);
  });
});

test('points: rename (unique, 1–64 characters, shown as text), reorder, delete, the paper poses', async () => {
  await withPage('/', async ({ page }) => {
    await page.click('#points-add-paper');
    await page.click('#points-teach');
    assert.deepEqual(await pointNames(page), ['qA', 'qB', 'P1']);
    const qB = robot.named('qB');
    assert.equal(await page.locator('#point-list .point-row').nth(1).locator('.point-config').textContent(), robot.configuration(qB));
    assert.match(await page.locator('#point-list .point-row').nth(1).locator('.badge-warn').textContent(), /^near wrist, elbow$/);

    await page.click('#program-add-movej'); // → qB (after the start, qA)
    const name = (i) => page.locator('#point-list .point-name').nth(i);
    // A taken name, an empty one and a 65-character one are refused; the box keeps the old name.
    for (const [typed, message] of [['qA', 'There is already a point called “qA”; names must be unique.'],
      ['   ', 'A point needs a name of at least one character.'],
      ['x'.repeat(65), 'A point name may have at most 64 characters.']]) {
      await name(2).fill(typed);
      await name(2).press('Enter');
      assert.equal(await name(2).inputValue(), 'P1');
      assert.ok((await noticeTexts(page)).includes(message), message);
    }
    // Markup in a name is text: no element is made from it.
    await name(1).fill('<b>home</b>');
    await name(1).press('Enter');
    assert.deepEqual(await pointNames(page), ['qA', '<b>home</b>', 'P1']);
    assert.equal(await page.locator('#points-panel b, #program-panel b:not(figcaption b)').count(), 0);
    assert.equal(await page.locator('#move-list .move-target').inputValue(), '<b>home</b>', 'the move follows the rename');
    assert.equal(await name(1).evaluate((e) => document.activeElement === e), true, 'focus stays on the renamed box');
    await name(1).fill('x'.repeat(64));
    await name(1).press('Enter');
    assert.equal((await pointNames(page))[1], 'x'.repeat(64));

    // Reorder: P1 up twice; the arrow at the top is disabled.
    await page.getByRole('button', { name: 'Move P1 up' }).click();
    await page.getByRole('button', { name: 'Move P1 up' }).click();
    assert.deepEqual(await pointNames(page), ['P1', 'qA', 'x'.repeat(64)]);
    assert.equal(await page.getByRole('button', { name: 'Move P1 up' }).isDisabled(), true);
    // A point a move goes to is not deleted; the start point moves on when it is.
    await page.getByRole('button', { name: `Delete ${'x'.repeat(64)}` }).click();
    assert.ok((await noticeTexts(page)).some((t) => t.endsWith('is the target of move 1; change or delete that move first.')));
    assert.equal((await pointNames(page)).length, 3);
    await page.getByRole('button', { name: 'Delete qA' }).click(); // the start
    assert.deepEqual(await pointNames(page), ['P1', 'x'.repeat(64)]);
    assert.equal(await page.locator('#program-start').inputValue(), 'P1');
    assert.ok((await noticeTexts(page)).includes('Deleted qA; the program now starts at P1.'));
    // The next taught point is P2, never a name in use.
    await page.click('#points-teach');
    assert.deepEqual(await pointNames(page), ['P1', 'x'.repeat(64), 'P2']);

    // Under "Table 1 as printed" qB is outside J3's printed limits, and its row says so.
    await page.click('#points-add-paper');
    await page.selectOption('#model', 'printed');
    const qBrow = page.locator('#point-list .point-row[data-name="qB"]');
    assert.equal(await qBrow.locator('.badge-bad').textContent(), 'outside: J3');
    await page.selectOption('#model', 'used');
    assert.equal(await qBrow.locator('.badge-bad').count(), 0);
  });
});

test('export, reload (restored from localStorage), clear, import the file: the same program; a wrong file changes nothing', async () => {
  await withPage('/', async ({ page, context }) => {
    await page.click('#points-add-paper');
    await typeJoint(page, 2, -60);
    await page.click('#points-teach');
    await page.click('#program-add-movej');
    await page.click('#program-add-movel');
    await page.click('#program-add-wait');
    await page.getByRole('button', { name: 'Move move 3 up' }).click();
    // A target's options are built when it is focused (a click, a tap or Tab does that first).
    const target1 = page.locator('#move-list .move-row:not(.move-approach)').nth(0).locator('.move-target');
    await target1.focus();
    await target1.selectOption('P1');
    const made = await pageProgram(page);
    assert.deepEqual(made.moves.map((m) => m.type), ['MoveJ', 'Wait', 'MoveL']);

    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#program-export')]);
    assert.equal(download.suggestedFilename(), 'puma560-program.json');
    const exported = await readFile(await download.path(), 'utf8');
    assert.deepEqual(JSON.parse(exported), made);
    assert.deepEqual(robot.checkProgram(exported).problems.filter((p) => p.kind === 'InvalidProgram'), [], 'the module reads the file');

    // Reload: the points and program come back from localStorage. First the
    // whole program must be saved, and seen by a second tab of the same
    // browser: Chromium hands a page's storage writes to the browser process
    // asynchronously, and a reload sent the moment the page's own view of
    // the entry changed can overtake them (seen once in CI, under load).
    const saved = JSON.stringify(made);
    await page.waitForFunction(([key, text]) => localStorage.getItem(key) === text, [STORAGE_KEY, saved]);
    const other = await context.newPage();
    await other.goto(new URL('favicon.svg', page.url()).href);
    await other.waitForFunction(([key, text]) => localStorage.getItem(key) === text, [STORAGE_KEY, saved]);
    await other.close();
    await page.reload();
    await ready(page);
    // (A link the tab wrote itself and a saved program agree; either way the store fills before a student can act.)
    await page.waitForFunction(() => document.querySelectorAll('#point-list .point-row').length === 3);
    assert.deepEqual(await pageProgram(page), made);
    assert.deepEqual(await pointNames(page), ['qA', 'qB', 'P1']);
    assert.match(await status(page), /Not checked/);

    // Clear asks for a second click.
    await page.click('#program-clear');
    assert.equal((await pointNames(page)).length, 3);
    assert.equal(await page.locator('#program-clear').textContent(), 'Clear all? Click again');
    await page.click('#program-clear');
    assert.deepEqual(await pointNames(page), []);
    assert.equal(await page.locator('#move-list .move-row:not(.move-approach)').count(), 0);
    await page.waitForFunction((key) => localStorage.getItem(key) === null, STORAGE_KEY);

    await importFile(page, 'puma560-program.json', exported);
    await page.waitForFunction(() => document.querySelectorAll('#point-list .point-row').length === 3);
    assert.deepEqual(await pageProgram(page), made);
    await page.click('#program-check');
    const statuses = expectedStatuses(made);
    assert.deepEqual(await moveStatuses(page), statuses);

    // Wrong files: not JSON, another format, an invalid program. Each is refused with the module's reason.
    const wrong = {
      'notes.json': 'this is not JSON',
      'model.json': JSON.stringify({ ...made, format: 'puma-robot-model' }),
      'dangling.json': JSON.stringify({ ...made, moves: [{ type: 'MoveJ', to: 'nowhere', duration: 1 }] }),
      'short.json': JSON.stringify({ ...made, points: [{ name: 'P1', q: [0, 0, 0] }], start: 'P1', moves: [] }),
    };
    for (const [file, text] of Object.entries(wrong)) {
      const problem = robot.checkProgram(text, { dt: 3600 }).problems.find((p) => p.kind === 'InvalidProgram');
      const expected = `Could not import ${file}, nothing was changed: ${describeError(problem, UNITS)}`;
      assert.match(expected, {
        'notes.json': /: The program is not valid: it is not JSON \(/,
        'model.json': /: The program is not valid: its format is “puma-robot-model”, not “puma-pendant-program”\.$/,
        'dangling.json': /: The program is not valid: moves\[0\]\.to names “nowhere”, which is not one of its points\.$/,
        'short.json': /: The program is not valid: points\[0\]\.q must be a list of 6 numbers\.$/,
      }[file]);
      await importFile(page, file, text);
      await page.waitForFunction((t) => [...document.querySelectorAll('.notice-text')].some((e) => e.textContent === t), expected);
      assert.deepEqual(await pageProgram(page), made, `${file} changed nothing`);
    }
    assert.deepEqual(await moveStatuses(page), statuses, 'the check still stands');
  });
});

test('malformed localStorage content is ignored with a notice; the page works', async () => {
  for (const junk of ['{not json', JSON.stringify({ format: 'puma-pendant-program', version: 9 }), '[]']) {
    await withPage('/', async ({ page }) => {
      const notes = await noticeTexts(page);
      assert.ok(notes.some((t) => t.startsWith('The program saved in this browser could not be read and was ignored: ')), JSON.stringify(notes));
      assert.deepEqual(await pointNames(page), []);
      await page.click('#points-teach');
      assert.deepEqual(await pointNames(page), ['P1']);
      // The first edit replaces the bad entry.
      await page.waitForFunction((key) => localStorage.getItem(key)?.includes('"P1"'), STORAGE_KEY);
      assert.deepEqual(await brokenText(page, { exceptNotices: true }), []);
    }, { beforeGoto: (p) => p.addInitScript(([key, value]) => {
      if (!sessionStorage.getItem('seeded')) {
        localStorage.setItem(key, value);
        sessionStorage.setItem('seeded', '1');
      }
    }, [STORAGE_KEY, junk]) });
  }
});

test('Export as Python / MATLAB download exactly what programToScript writes', async () => {
  // pkg/script.js, loaded by the page on the first export, and here in Node.
  const { programToScript } = await import(new URL('../web/pkg/script.js', import.meta.url).href);
  await withPage('/', async ({ page }) => {
    await page.click('#points-add-paper');
    assert.equal(await page.locator('#program-export-python').isDisabled(), true, 'no moves yet');
    await page.click('#program-add-movej');
    for (const [id, file, language] of [['#program-export-python', 'puma560_program.py', 'python'], ['#program-export-matlab', 'puma560_program.m', 'matlab']]) {
      const [download] = await Promise.all([page.waitForEvent('download'), page.click(id)]);
      assert.equal(download.suggestedFilename(), file);
      const text = await readFile(await download.path(), 'utf8');
      assert.equal(text, programToScript(await pageProgram(page), language, { robot, dt: 0.01 }), `${language} script`);
    }
  });
});

test('screenshots at 1280×800 and 390×844: the panels fit, touch targets are 40 px on the phone', async () => {
  for (const [w, h] of [[1280, 800], [390, 844]]) {
    await withPage('/', async ({ page }) => {
      await importFile(page, 'bad.json', JSON.stringify(badProgram()));
      await page.waitForFunction(() => document.querySelectorAll('#point-list .point-row').length === 3);
      await page.click('#program-add-wait');
      await page.click('#program-check');
      await page.waitForFunction(() => document.querySelectorAll('#program-plots .plot-host canvas').length === 3);
      await page.locator('#move-list .move-row:not(.move-approach)').nth(0).locator('.problem-jump').first().click();
      await page.locator('#points-panel').scrollIntoViewIfNeeded();
      await page.screenshot({ path: join(SHOTS, `program-${w}x${h}.png`) });
      await page.locator('#program-panel').scrollIntoViewIfNeeded();
      await page.screenshot({ path: join(SHOTS, `program-${w}x${h}-moves.png`) });
      await page.screenshot({ path: join(SHOTS, `program-${w}x${h}-full.png`), fullPage: true });
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      assert.ok(overflow <= 0, `horizontal overflow ${overflow}px`);
      if (w < 500) {
        const small = await page.$$eval(
          '#points-panel :is(button, select, input[type=text], .file-button, summary), #program-panel :is(button, select, input[type=text], .file-button, summary, label.check)',
          (els) => els.filter((e) => e.offsetParent !== null).map((e) => ({ what: e.id || e.className || e.textContent, ...e.getBoundingClientRect().toJSON() }))
            .filter((r) => r.height < 40 || r.width < 40).map((r) => `${r.what}: ${Math.round(r.width)}×${Math.round(r.height)}`),
        );
        assert.deepEqual(small, []);
      }
    }, { viewport: { width: w, height: h } });
  }
});
