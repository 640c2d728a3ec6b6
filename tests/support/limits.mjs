// A taught program at the page's limits, shared by tests/program-limits.test.mjs and the page
// benchmark (tests/bench-page.mjs): the largest input the page promises to keep answering with.

import { MAX_POINTS, MAX_MOVES } from '../../web/program/store.js';

export { MAX_POINTS, MAX_MOVES };

/**
 * A program of MAX_POINTS points around (0, −45, −30, 0, 45, 0)° and
 * MAX_MOVES moves through them (two MoveJ, then a Wait, 2 s each) that
 * checks clean, so that it runs: as many samples as the page plans (its
 * MAX_PLAN_SAMPLES) and the targets every point in turn.
 */
export function programAtLimits() {
  const qA = [0, -Math.PI / 4, -Math.PI / 6, 0, Math.PI / 4, 0];
  const points = Array.from({ length: MAX_POINTS }, (_, i) => ({
    name: `P${i + 1}`,
    q: qA.map((v, j) => Number((v + 0.2 * Math.sin(i * 0.7 + j)).toFixed(4))),
  }));
  const moves = Array.from({ length: MAX_MOVES }, (_, i) => (i % 3 === 2
    ? { type: 'Wait', duration: 2 }
    : { type: 'MoveJ', to: points[(i * 7 + 1) % MAX_POINTS].name, duration: 2 }));
  return { format: 'puma-pendant-program', version: 1, robot: 'puma560', points, start: 'P1', moves };
}

/**
 * An init script (page.addInitScript) recording, from before the page's own scripts, every
 * long task (`window.__watch.long`: {start, duration} ms) and each slider key's delay
 * (`window.__watch.keys`: ms from the key event to the end of its handling).
 */
export function watch() {
  window.__watch = { long: [], keys: [] };
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__watch.long.push({ start: e.startTime, duration: e.duration });
  }).observe({ type: 'longtask', buffered: true });
  // Bubbling to the window: after the slider's own handler has stepped the joint.
  addEventListener('keydown', (e) => {
    if (e.target.classList?.contains('joint-slider')) window.__watch.keys.push(performance.now() - e.timeStamp);
  });
}

/** The long tasks (ms) recorded by `watch` since the page's first drawn frame. */
export const longTasksSinceFirstFrame = (page) => page.evaluate(() => {
  const first = performance.getEntriesByName('first-frame')[0]?.startTime ?? 0;
  return window.__watch.long.filter((e) => e.start >= first).map((e) => Math.round(e.duration));
});
