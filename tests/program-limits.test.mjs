// A program at the limits (MAX_POINTS points, MAX_MOVES moves) arriving as
// a `?prog=` link, checked and run, and restored from localStorage on a
// reload: the page keeps answering throughout. Measured inside the page
// with performance.now(): a slider's keyboard step is handled within
// ANSWER_MS of the key, no long task (PerformanceObserver 'longtask') after
// the first frame lasts ANSWER_MS or more, and `window.pendant.getQ()`
// answers a caller within ANSWER_MS. Real Chromium, real keys and clicks; the link is packed by
// the page's own programLink.js.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { launchBrowser, openPage } from './support/browser.mjs';
import { ready, loadWasm } from './support/pendant.mjs';
import { packProgram } from '../web/program/packing.js';
import { MAX_POINTS, MAX_MOVES, programAtLimits, watch, longTasksSinceFirstFrame as longTasks } from './support/limits.mjs';

/** The longest the page may leave a caller waiting, ms: a guard against a return to seconds. */
// The 100 ms the page keeps to is measured by `cargo xtask bench` (tests/bench-page.mjs: the
// longest task and key delay over five runs of this scenario), not here: a timed test on a
// loaded CI machine fails for the machine's sake. The page now reads a link's program for its
// form only and lists it in a task of its own, checks it in a worker, builds its lists in
// chunks of 20 rows and its three plots one per task; on this 2-core machine, quiet, the
// longest task after the first frame is 60–90 ms and a round trip from the test 60–100 ms.
// The log line gives the figures.
const ANSWER_MS = 1000;

let browser;
before(async () => {
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

test('the page\'s limits are the core\'s: one point or move more is TooMany, worded with the limit', async () => {
  const P = await loadWasm();
  const robot = P.Robot.puma560();
  try {
    const full = programAtLimits();
    assert.equal(robot.checkProgram(full, { dt: 3600 }).problems.filter((p) => p.kind === 'InvalidProgram').length, 0);
    const points = { ...full, points: [...full.points, { name: 'extra', q: [0, 0, 0, 0, 0, 0] }] };
    const moves = { ...full, moves: [...full.moves, { type: 'Wait', duration: 1 }] };
    for (const [p, path, limit] of [[points, 'points', MAX_POINTS], [moves, 'moves', MAX_MOVES]]) {
      const [e] = robot.checkProgram(p, { dt: 3600 }).problems;
      assert.deepEqual([e.kind, e.problem, e.path, e.value, e.limit], ['InvalidProgram', 'TooMany', path, limit + 1, limit]);
    }
  } finally {
    robot.free();
  }
});

/** How long (ms, measured here) `window.pendant.getQ()` takes to answer, every few ms while `until` is false. */
async function answersWhile(page, until) {
  const waits = [];
  for (;;) {
    const t0 = performance.now();
    await page.evaluate(() => window.pendant.getQ());
    waits.push(performance.now() - t0);
    if (await page.evaluate(until)) return waits;
  }
}

/** A slider keyboard step now; resolves once it has been handled. */
async function sliderStep(page) {
  const n = await page.evaluate(() => window.__watch.keys.length);
  await page.locator('#joint-1-slider').press('ArrowRight');
  await page.waitForFunction((k) => window.__watch.keys.length > k, n);
}

test(`a program at the limits (${MAX_POINTS} points, ${MAX_MOVES} moves) by link, checked, run and reloaded: the page answers within ${ANSWER_MS} ms`, async () => {
  const text = JSON.stringify(programAtLimits());
  const prog = await packProgram(text);
  const { page, context, errors } = await openPage(browser, `/?prog=${prog}`, { beforeGoto: (p) => p.addInitScript(watch) });
  const times = {};
  try {
    const t0 = performance.now();
    await ready(page, errors);
    const loading = await answersWhile(page, () => document.getElementById('program-empty').hidden);
    times.load = performance.now() - t0;
    await sliderStep(page);

    // Check: the whole program, in the worker; a key and a get meanwhile.
    const t1 = performance.now();
    await page.click('#program-check');
    await sliderStep(page);
    const checking = await answersWhile(page, () => /^Checked/.test(document.getElementById('program-status').textContent));
    times.check = performance.now() - t1;
    assert.match(await page.locator('#program-status').textContent(), /^Checked: .*(no problems\. Ready to run|It can run)\./);

    // Run: it starts, and the page answers while it plays.
    const t2 = performance.now();
    // (from wherever the arm is: the approach is a point and a move beyond the limits)
    assert.ok(await page.locator('#program-run').isEnabled(), 'a program at the limits can run');
    await page.click('#program-run');
    await page.waitForFunction(() => document.querySelector('#program-run').textContent.includes('Pause'));
    times.run = performance.now() - t2;
    await answersWhile(page, () => performance.now() > (window.__played ??= performance.now() + 500));
    await page.click('#program-run');

    const keys = await page.evaluate(() => window.__watch.keys);
    const long = await longTasks(page);
    console.log(`limits: load ${times.load.toFixed(0)} ms, check ${times.check.toFixed(0)} ms, run starts ${times.run?.toFixed(0)} ms;`
      + ` slowest get ${Math.max(...loading, ...checking).toFixed(0)} ms, slider keys ${keys.map((k) => k.toFixed(0)).join('/')} ms, long tasks ${JSON.stringify(long)}`);
    assert.ok(Math.max(...loading, ...checking) < ANSWER_MS, `get answered in ${Math.max(...loading, ...checking).toFixed(0)} ms`);
    for (const k of keys) assert.ok(k < ANSWER_MS, `a slider key took ${k.toFixed(0)} ms`);
    for (const d of long) assert.ok(d < ANSWER_MS, `a long task of ${d} ms`);

    // The saved entry restores on a reload without hanging it.
    await page.waitForFunction((n) => (localStorage.getItem('puma560-pendant.program') ?? '').length >= n, text.length);
    const t3 = performance.now();
    await page.reload();
    await ready(page, errors);
    await answersWhile(page, () => document.getElementById('program-empty').hidden);
    times.reload = performance.now() - t3;
    await sliderStep(page);
    const after = await page.evaluate(() => ({ keys: window.__watch.keys, n: window.pendant.program().moves.length }));
    assert.equal(after.n, MAX_MOVES, 'restored');
    const relong = await longTasks(page);
    console.log(`reload ${times.reload.toFixed(0)} ms, slider key ${after.keys.at(-1).toFixed(0)} ms, long tasks ${JSON.stringify(relong)}`);
    for (const d of relong) assert.ok(d < ANSWER_MS, `a long task of ${d} ms after the reload`);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a long list is built as it scrolls into view: the last move and point rows exist once scrolled to, each labelled with its place', async () => {
  const prog = await packProgram(JSON.stringify(programAtLimits()));
  const { page, context, errors } = await openPage(browser, `/?prog=${prog}`);
  try {
    await ready(page, errors);
    await page.waitForFunction(() => document.getElementById('program-empty').hidden);
    for (const [list, count] of [['#move-list', MAX_MOVES], ['#point-list', MAX_POINTS]]) {
      const built = () => page.$$eval(`${list} > li:not(.list-gap)`, (rows) => rows.map((r) => Number(r.getAttribute('aria-posinset'))));
      const first = await built();
      assert.ok(first.length < count, `${list}: ${first.length} of ${count} rows built before any scroll`);
      assert.deepEqual(first.slice(0, 5), [1, 2, 3, 4, 5].slice(0, Math.min(5, first.length)));
      const sizes = await page.$$eval(`${list} > li:not(.list-gap)`, (rows) => [...new Set(rows.map((r) => r.getAttribute('aria-setsize')))]);
      assert.deepEqual(sizes, [String(count)]);
      // Scroll, as a student's wheel does, until the last row is built.
      for (let i = 0; i < 200 && !(await built()).includes(count); i++) {
        await page.locator(`${list} > li`).last().scrollIntoViewIfNeeded();
        await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      }
      const rows = await built();
      assert.ok(rows.includes(count), `${list}: row ${count} built after scrolling`);
      assert.equal(new Set(rows).size, rows.length, 'no row built twice');
    }
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
