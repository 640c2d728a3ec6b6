// Times the page in headless Chromium (run by `cargo xtask bench`, which
// serves the page and sets PENDANT_URL; or `node tests/bench-page.mjs`
// against a running `cargo xtask serve`):
//
//  - time to the first drawn frame of the 3D view (the page's
//    `performance.mark('first-frame')`), over BENCH_RUNS cold loads;
//  - main-thread time from a slider 'input' event to the drawn frame, during
//    a real mouse drag (the page measures `pendant:input-to-frame` from a mark
//    at the start of the input handler to just after viewer.draw()), pooled
//    over BENCH_DRAG_PAGES fresh pages;
//  - frame intervals, per-frame main-thread work (`pendant:frame`) and long
//    tasks (PerformanceObserver 'longtask') during the paper's A→B playback;
//  - frame intervals, the jog panel's per-frame work (`pendant:jog-frame`) and
//    long tasks during 3 s of hold-to-jog (the mouse held on the +x button in
//    hold mode, from pose A, which leaves the arm inside its reach);
//  - a taught program at the page's limits (tests/support/limits.mjs) opened by a `?prog=`
//    link, checked and run for half a second: the longest task after the first frame and the
//    slowest slider key (ms from the key to its handling) of each of BENCH_RUNS fresh pages;
//  - the bytes the page transfers, raw and gzip-compressed (node:zlib, default
//    level — what a typical server sends), including the lazily loaded uPlot.
//
// Prints a table against the budgets and writes tests/results/bench-page.json.

import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

import { launchBrowser, openPage } from './support/browser.mjs';
import { programAtLimits, watch, longTasksSinceFirstFrame } from './support/limits.mjs';
import { packProgram } from '../web/program/packing.js';

const RUNS = Number(process.env.BENCH_RUNS || 5);
const DRAG_MOVES = Number(process.env.BENCH_DRAG_MOVES || 240);
// Drags pooled over this many fresh pages: one page's p95 is its 12th-worst step, which a
// virtual machine's stolen CPU moves by ±1.5 ms from run to run.
const DRAG_PAGES = Number(process.env.BENCH_DRAG_PAGES || 3);
const RESULTS = join(dirname(fileURLToPath(import.meta.url)), 'results', 'bench-page.json');

const JOG_MS = Number(process.env.BENCH_JOG_MS || 3000);
const BUDGET = { firstFrameMs: 500, inputP95Ms: 4, longTasks: 0, gzipKiB: 150, jogIntervalP95Ms: 20, limitsAnswerMs: 100, dhEditMs: 16 };

const waitFirstFrame = (page) =>
  page.waitForFunction(() => performance.getEntriesByName('first-frame').length > 0, null, { timeout: 30_000 });

/** One cold load in a fresh context: first-frame time and fetched files. */
async function loadOnce(browser) {
  const fetched = [];
  const watch = (page) =>
    page.on('response', (response) => {
      fetched.push(
        response
          .body()
          .then((body) => ({
            url: new URL(response.url()).pathname,
            status: response.status(),
            bytes: body.length,
            gzip_bytes: gzipSync(body).length,
          }))
          .catch(() => null), // redirects and aborted loads have no body
      );
    });
  const { page, context, errors } = await openPage(browser, '/', { beforeGoto: watch });
  try {
    await waitFirstFrame(page);
    const firstFrameMs = await page.evaluate(() => performance.getEntriesByName('first-frame')[0].startTime);
    // uPlot arrives after the first frame; wait for the plots so it is counted.
    await page.waitForFunction(() => document.querySelectorAll('.plot-host canvas').length === 3, null, {
      timeout: 30_000,
    });
    await page.waitForLoadState('networkidle');
    const files = (await Promise.all(fetched)).filter(Boolean);
    return { firstFrameMs, files, errors };
  } finally {
    await context.close();
  }
}

/**
 * Issue 10's load on the view: the IK panel's solutions as ghost arms (seven, the arm's own
 * is not drawn), the workspace shell, and the limit, contact and singularity marks (always on).
 */
async function everythingOn(page) {
  await page.click('#ik-use-current');
  await page.click('#ik-solve');
  await page.check('#show-workspace');
  await page.locator('#joint-1-slider').scrollIntoViewIfNeeded();
}

/** Drags slider 1 back and forth with the mouse; returns input→frame durations (ms). */
async function dragSamples(browser, { full = false } = {}) {
  const { page, context, errors } = await openPage(browser, '/');
  try {
    await waitFirstFrame(page);
    if (full) await everythingOn(page);
    await page.evaluate(() => {
      window.__inputToFrame = [];
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) {
          if (e.name === 'pendant:input-to-frame') window.__inputToFrame.push(e.duration);
        }
      }).observe({ type: 'measure' });
    });
    const box = await page.locator('#joint-1-slider').boundingBox();
    const y = box.y + box.height / 2;
    const at = (f) => box.x + box.width * f;
    await page.mouse.move(at(0.5), y);
    await page.mouse.down();
    // Back and forth over 10 %…90 % of the track, a few pixels per move.
    for (let i = 1; i <= DRAG_MOVES; i++) {
      await page.mouse.move(at(0.5 + 0.4 * Math.sin((2 * Math.PI * i) / 80)), y);
    }
    await page.mouse.up();
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 50))));
    const samples = await page.evaluate(() => window.__inputToFrame);
    return { samples, errors };
  } finally {
    await context.close();
  }
}

/** dragSamples over DRAG_PAGES fresh pages, pooled. */
async function pooledDragSamples(browser, options) {
  const samples = [];
  const errors = [];
  for (let i = 0; i < DRAG_PAGES; i++) {
    const run = await dragSamples(browser, options);
    samples.push(...run.samples);
    errors.push(...run.errors);
  }
  return { samples, errors };
}

/**
 * The share of CPU time the hypervisor took from this machine between two readings of
 * /proc/stat (the `steal` column), or null where there is none.
 */
function cpuTimes() {
  try {
    const fields = readFileSync('/proc/stat', 'utf8').split('\n')[0].trim().split(/\s+/).slice(1).map(Number);
    return { total: fields.reduce((a, b) => a + b, 0), steal: fields[7] ?? 0 };
  } catch {
    return null;
  }
}
const stolenShare = (a, b) => (a && b && b.total > a.total ? (b.steal - a.steal) / (b.total - a.total) : null);

/** Plays the paper's A→B at 1× and records frames and long tasks. */
async function playbackStats(browser, { full = false } = {}) {
  const { page, context, errors } = await openPage(browser, '/');
  try {
    await waitFirstFrame(page);
    await page.waitForFunction(() => document.querySelectorAll('.plot-host canvas').length === 3, null, {
      timeout: 30_000,
    });
    if (full) await everythingOn(page);
    await page.click('#traj-paper');
    await page.evaluate(() => {
      window.__play = { longTasks: [], work: [], intervals: [], last: 0, on: true };
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) window.__play.longTasks.push({ start: e.startTime, duration: e.duration });
      }).observe({ type: 'longtask' });
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) if (e.name === 'pendant:frame') window.__play.work.push(e.duration);
      }).observe({ type: 'measure' });
      const loop = (now) => {
        const p = window.__play;
        if (!p.on) return;
        if (p.last) p.intervals.push(now - p.last);
        p.last = now;
        requestAnimationFrame(loop);
      };
      requestAnimationFrame(loop);
    });
    await page.selectOption('#traj-speed', '1');
    await page.click('#traj-play');
    await page.waitForFunction(() => document.querySelector('#traj-play').textContent.includes('Pause'));
    await page.waitForFunction(() => document.querySelector('#traj-play').textContent.includes('Play'), null, {
      timeout: 20_000,
    });
    await page.evaluate(() => new Promise((r) => setTimeout(r, 100)));
    const stats = await page.evaluate(() => {
      window.__play.on = false;
      const { longTasks, work, intervals } = window.__play;
      return { longTasks, work, intervals };
    });
    return { ...stats, errors };
  } finally {
    await context.close();
  }
}

/** Holds the mouse on +x in hold mode for JOG_MS; records frames, the jog's work and long tasks. */
async function jogStats(browser) {
  const { page, context, errors } = await openPage(browser, '/');
  try {
    await waitFirstFrame(page);
    await page.waitForFunction(() => document.querySelectorAll('.plot-host canvas').length === 3, null, {
      timeout: 30_000,
    });
    await page.click('label[for="jog-mode-hold"]');
    const button = page.locator('#jog-x-plus');
    await button.scrollIntoViewIfNeeded();
    const box = await button.boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.evaluate(() => {
      // Only what happens between the press and the release counts.
      window.__jog = { longTasks: [], work: [], intervals: [], moved: 0, stopped: 0, last: 0, on: true, down: Infinity, up: Infinity };
      const button = document.querySelector('#jog-x-plus');
      button.addEventListener('pointerdown', (e) => (window.__jog.down = e.timeStamp), { capture: true });
      button.addEventListener('pointerup', (e) => (window.__jog.up = e.timeStamp), { capture: true });
      const held = (start, end) => end > window.__jog.down && start < window.__jog.up;
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) {
          if (held(e.startTime, e.startTime + e.duration)) window.__jog.longTasks.push({ start: e.startTime, duration: e.duration });
        }
      }).observe({ type: 'longtask' });
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) {
          if (e.name !== 'pendant:jog-frame') continue;
          window.__jog.work.push(e.duration);
          if (e.detail?.moved) window.__jog.moved++;
          else window.__jog.stopped++;
        }
      }).observe({ type: 'measure' });
      const loop = (now) => {
        const j = window.__jog;
        if (!j.on) return;
        if (j.last >= j.down && now <= j.up) j.intervals.push(now - j.last);
        j.last = now;
        requestAnimationFrame(loop);
      };
      requestAnimationFrame(loop);
    });
    await page.mouse.down();
    await page.waitForTimeout(JOG_MS);
    await page.mouse.up();
    await page.evaluate(() => new Promise((r) => setTimeout(r, 100)));
    const stats = await page.evaluate(() => {
      window.__jog.on = false;
      const { longTasks, work, intervals, moved, stopped } = window.__jog;
      return { longTasks, work, intervals, moved, stopped, reason: document.querySelector('#jog-reason').textContent };
    });
    return { ...stats, errors };
  } finally {
    await context.close();
  }
}

/**
 * One fresh page with a program at the limits: opened by link, a slider key, Check (in the
 * worker) with a key while it runs, Run for half a second with a key. The longest task after
 * the first frame and the slowest key, ms.
 */
async function limitsOnce(browser, prog) {
  const { page, context, errors } = await openPage(browser, `/?prog=${prog}`, { beforeGoto: (p) => p.addInitScript(watch) });
  const key = async () => {
    const n = await page.evaluate(() => window.__watch.keys.length);
    await page.locator('#joint-1-slider').press('ArrowRight');
    await page.waitForFunction((k) => window.__watch.keys.length > k, n);
  };
  try {
    await waitFirstFrame(page);
    await page.waitForFunction(() => document.getElementById('program-empty').hidden, null, { timeout: 30_000 });
    await key();
    await page.click('#program-check');
    await key();
    await page.waitForFunction(() => /^Checked/.test(document.getElementById('program-status').textContent), null, { timeout: 60_000 });
    await page.click('#program-run');
    await page.waitForFunction(() => document.querySelector('#program-run').textContent.includes('Pause'));
    await key();
    await page.waitForTimeout(500); // playing: what is measured is the page's tasks meanwhile
    await page.click('#program-run');
    const long = await longTasksSinceFirstFrame(page);
    const keys = await page.evaluate(() => window.__watch.keys);
    return { longest: Math.max(0, ...long), slowestKey: Math.max(...keys), errors };
  } finally {
    await context.close();
  }
}

/**
 * The DH table edited by typing (the full page, every panel on): the time from each keystroke
 * in a cell to the drawn frame, the page's `pendant:dh-edit` measure, over a few typed values.
 */
async function dhEditStats(browser) {
  const { page, context, errors } = await openPage(browser, '/');
  try {
    await waitFirstFrame(page);
    const input = page.locator('#dh-edit [data-link="3"][data-param="a"]');
    for (const value of ['0.4', '0.45', '0.5', '0.35', '0.4318']) {
      await input.fill('');
      await input.pressSequentially(value);
    }
    await input.press('Tab');
    const samples = await page.evaluate(() => performance.getEntriesByName('pendant:dh-edit').map((e) => e.duration));
    return { samples, errors };
  } finally {
    await context.close();
  }
}

async function limitsStats(browser) {
  const prog = await packProgram(JSON.stringify(programAtLimits()));
  const runs = [];
  for (let i = 0; i < RUNS; i++) runs.push(await limitsOnce(browser, prog));
  return { longest: runs.map((r) => r.longest), keys: runs.map((r) => r.slowestKey), errors: runs.flatMap((r) => r.errors) };
}

const sorted = (xs) => [...xs].sort((a, b) => a - b);
const quantile = (xs, q) => {
  if (xs.length === 0) return NaN;
  const s = sorted(xs);
  return s[Math.min(s.length - 1, Math.max(0, Math.ceil(q * s.length) - 1))];
};
const median = (xs) => quantile(xs, 0.5);
const kib = (n) => `${(n / 1024).toFixed(1)} KiB`;
const ms = (x) => `${x.toFixed(2)} ms`;

async function main() {
  const browser = await launchBrowser();
  try {
    const runs = [];
    for (let i = 0; i < RUNS; i++) runs.push(await loadOnce(browser));
    const cpu0 = cpuTimes();
    const drag = await pooledDragSamples(browser);
    const play = await playbackStats(browser);
    const jog = await jogStats(browser);
    // The same with seven ghost arms, the workspace shell and the status marks drawn.
    const dragFull = await pooledDragSamples(browser, { full: true });
    const playFull = await playbackStats(browser, { full: true });
    const limits = await limitsStats(browser);
    const dh = await dhEditStats(browser);
    const stolen = stolenShare(cpu0, cpuTimes());
    const errors = [...runs.flatMap((r) => r.errors), ...drag.errors, ...play.errors, ...jog.errors, ...dragFull.errors, ...playFull.errors, ...limits.errors, ...dh.errors];

    const frames = runs.map((r) => r.firstFrameMs);
    const { files } = runs[0];
    const total = files.reduce((sum, f) => sum + f.bytes, 0);
    const totalGzip = files.reduce((sum, f) => sum + f.gzip_bytes, 0);

    console.log('files (first cold load)');
    for (const f of files) {
      console.log(`  ${f.url.padEnd(38)} ${kib(f.bytes).padStart(11)} ${kib(f.gzip_bytes).padStart(11)} gz`);
    }
    console.log(`  ${'total'.padEnd(38)} ${kib(total).padStart(11)} ${kib(totalGzip).padStart(11)} gz`);
    console.log('');

    const rows = [
      ['first frame (median of ' + RUNS + ')', ms(median(frames)), `≤ ${BUDGET.firstFrameMs} ms`,
        median(frames) <= BUDGET.firstFrameMs],
      [`input→frame median (${drag.samples.length} drags)`, ms(median(drag.samples)), '', true],
      ['input→frame p95', ms(quantile(drag.samples, 0.95)), `≤ ${BUDGET.inputP95Ms} ms`,
        quantile(drag.samples, 0.95) <= BUDGET.inputP95Ms],
      ['playback frame interval median / p95 / max',
        `${ms(median(play.intervals))} / ${ms(quantile(play.intervals, 0.95))} / ${ms(Math.max(...play.intervals))}`, '', true],
      ['playback main-thread work per frame p95 / max',
        `${ms(quantile(play.work, 0.95))} / ${ms(Math.max(0, ...play.work))}`, '', true],
      ['long tasks during playback', String(play.longTasks.length), `${BUDGET.longTasks}`,
        play.longTasks.length <= BUDGET.longTasks],
      [`hold-to-jog frame interval median / p95 (${(JOG_MS / 1000).toFixed(0)} s, ${jog.moved} jogs)`,
        `${ms(median(jog.intervals))} / ${ms(quantile(jog.intervals, 0.95))}`, `p95 ≤ ${BUDGET.jogIntervalP95Ms} ms`,
        quantile(jog.intervals, 0.95) <= BUDGET.jogIntervalP95Ms],
      ['hold-to-jog work per frame median / p95 / max',
        `${ms(median(jog.work))} / ${ms(quantile(jog.work, 0.95))} / ${ms(Math.max(0, ...jog.work))}`, '', true],
      ['long tasks during hold-to-jog', String(jog.longTasks.length), `${BUDGET.longTasks}`,
        jog.longTasks.length <= BUDGET.longTasks],
      ['with ghosts + shell + marks: input→frame median / p95', `${ms(median(dragFull.samples))} / ${ms(quantile(dragFull.samples, 0.95))}`,
        `p95 ≤ ${BUDGET.inputP95Ms} ms`, quantile(dragFull.samples, 0.95) <= BUDGET.inputP95Ms],
      ['with ghosts + shell + marks: long tasks during playback; frame interval p95', `${playFull.longTasks.length}; ${ms(quantile(playFull.intervals, 0.95))}`,
        `${BUDGET.longTasks}`, playFull.longTasks.length <= BUDGET.longTasks],
      [`program at the limits: longest task / slowest slider key, median of ${RUNS}`,
        `${ms(median(limits.longest))} / ${ms(median(limits.keys))}`, `≤ ${BUDGET.limitsAnswerMs} ms`,
        median(limits.longest) <= BUDGET.limitsAnswerMs && median(limits.keys) <= BUDGET.limitsAnswerMs],
      [`DH table edit → drawn frame median / p95 (${dh.samples.length} keystrokes, every panel on)`,
        `${ms(median(dh.samples))} / ${ms(quantile(dh.samples, 0.95))}`, `≤ ${BUDGET.dhEditMs} ms`,
        quantile(dh.samples, 0.95) <= BUDGET.dhEditMs],
      ['bytes shipped, gzip', kib(totalGzip), `≤ ${BUDGET.gzipKiB} KiB`, totalGzip / 1024 <= BUDGET.gzipKiB],
      ['CPU stolen by the hypervisor during the timed runs', stolen === null ? 'n/a' : `${(100 * stolen).toFixed(1)} %`, '', true],
    ];
    const w = Math.max(...rows.map((r) => r[0].length));
    console.log(`${'measure'.padEnd(w)}  ${'value'.padStart(30)}  budget`);
    for (const [name, value, budget, ok] of rows) {
      console.log(`${name.padEnd(w)}  ${value.padStart(30)}  ${budget}${budget ? (ok ? '  ok' : '  OVER') : ''}`);
    }

    mkdirSync(dirname(RESULTS), { recursive: true });
    const summary = {
      chromium: browser.version(),
      runs: RUNS,
      first_frame_ms: { median: median(frames), all: frames },
      input_to_frame_ms: {
        samples: drag.samples.length,
        median: median(drag.samples),
        p95: quantile(drag.samples, 0.95),
        max: Math.max(...drag.samples),
      },
      playback: {
        frames: play.intervals.length,
        interval_ms: { median: median(play.intervals), p95: quantile(play.intervals, 0.95), max: Math.max(...play.intervals) },
        work_ms: { median: median(play.work), p95: quantile(play.work, 0.95), max: Math.max(0, ...play.work) },
        long_tasks: play.longTasks,
      },
      jog: {
        held_ms: JOG_MS,
        frames: jog.intervals.length,
        jogs: jog.moved,
        interval_ms: { median: median(jog.intervals), p95: quantile(jog.intervals, 0.95), max: Math.max(...jog.intervals) },
        work_ms: { median: median(jog.work), p95: quantile(jog.work, 0.95), max: Math.max(0, ...jog.work) },
        long_tasks: jog.longTasks,
      },
      everything_on: {
        input_to_frame_ms: { samples: dragFull.samples.length, median: median(dragFull.samples), p95: quantile(dragFull.samples, 0.95) },
        playback: { long_tasks: playFull.longTasks, interval_p95_ms: quantile(playFull.intervals, 0.95) },
      },
      program_at_limits: {
        longest_task_ms: { median: median(limits.longest), all: limits.longest },
        slowest_key_ms: { median: median(limits.keys), all: limits.keys },
      },
      dh_edit_ms: { samples: dh.samples.length, median: median(dh.samples), p95: quantile(dh.samples, 0.95) },
      transfer: { bytes: total, gzip_bytes: totalGzip, files },
      budgets: BUDGET,
      cpu_stolen_share: stolen,
    };
    writeFileSync(RESULTS, JSON.stringify(summary, null, 2) + '\n');
    console.log(`bench-page: wrote ${RESULTS}`);
    if (drag.samples.length < 100) {
      throw new Error(`only ${drag.samples.length} input→frame samples (need ≥ 100)`);
    }
    if (jog.stopped > 0 || jog.moved < JOG_MS / 50) {
      throw new Error(`the hold-to-jog run did not jog all the way (${jog.moved} jogs, stopped: ${jog.reason})`);
    }
    if (errors.length > 0) {
      throw new Error(`the page logged errors:\n${errors.join('\n')}`);
    }
  } finally {
    await browser.close();
  }
}

await main();
