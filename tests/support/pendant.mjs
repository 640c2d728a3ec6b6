// Helpers for the pendant's browser tests: the wasm module loaded in Node
// (the oracle for expected numbers), reading numbers as the page displays
// them, and small page utilities.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { join } from 'node:path';

import { openPage, launchBrowser } from './browser.mjs';

const root = new URL('../../', import.meta.url);

let wasm = null;
/** The page's own wasm module, initialised in Node. */
export async function loadWasm() {
  if (!wasm) {
    const mod = await import(new URL('web/pkg/puma560.js', root).href);
    await mod.default({ module_or_path: readFileSync(fileURLToPath(new URL('web/pkg/puma560_bg.wasm', root))) });
    wasm = mod;
  }
  return wasm;
}

/**
 * What a browser test file needs: Chromium, and the Node oracle — the wasm
 * module `P` and a PUMA560 `robot` — for the expected numbers:
 * `before(async () => ({ browser, P, robot } = await launchWithOracle()))`.
 */
export async function launchWithOracle() {
  const [browser, P] = await Promise.all([launchBrowser(), loadWasm()]);
  return { browser, P, robot: P.Robot.puma560() };
}

/** Undoes launchWithOracle: `after(() => closeOracle({ browser, robot }))`. */
export async function closeOracle({ browser, robot }) {
  robot?.free();
  await browser?.close();
}

/** The toolbox fixtures kept in the repository (tests/fixtures, see its README). */
export function fixture(name) {
  return JSON.parse(readFileSync(fileURLToPath(new URL(`../fixtures/${name}`, import.meta.url)), 'utf8'));
}

export const DEG = 180 / Math.PI;

/** A displayed number ("−0.1491", "160.00") as a JS number; NaN if it is not one. */
export function num(text) {
  const s = String(text).trim().replace(/\u2212/g, '-').replace(/[°a-z\s]+$/i, '');
  return s === '' ? NaN : Number(s);
}

/** How the page formats a number: fixed decimals, no "-0", typographic minus. */
export function shown(x, digits) {
  let s = x.toFixed(digits);
  if (s.startsWith('-') && Number(s) === 0) s = s.slice(1);
  return s.replace('-', '\u2212');
}

/** Like `shown` but with an ASCII minus, as in the editable boxes. */
export function shownInput(x, digits) {
  return shown(x, digits).replace('\u2212', '-');
}

/** Waits for the page's first drawn frame. */
export async function ready(page, errors = []) {
  await page
    .waitForFunction(() => performance.getEntriesByName('first-frame').length > 0, null, { timeout: 20_000 })
    .catch((cause) => {
      throw new Error(`no first frame within 20 s; errors: ${JSON.stringify(errors)}`, { cause });
    });
}

/**
 * Waits for `n` of the page's animation frames. Whatever the page had asked
 * a frame for before this call (a hold's step, the view's draw) has then run
 * `n` times over: the wait for "the next frames", not for a guessed time.
 */
export async function frames(page, n = 2) {
  await page.evaluate((count) => new Promise((resolve) => {
    const next = () => (--count <= 0 ? resolve() : requestAnimationFrame(next));
    requestAnimationFrame(next);
  }), n);
}

/** The six joint number boxes' values. */
export async function jointBoxes(page) {
  return page.$$eval('.joint-value', (els) => els.map((e) => e.value));
}

/** The readout's x, y, z text and the 16 matrix cells. */
export async function readout(page) {
  return page.evaluate(() => ({
    xyz: ['x', 'y', 'z'].map((c) => document.getElementById(`pose-${c}`).textContent),
    T: [...document.querySelectorAll('#pose-matrix .m-cell')].map((e) => e.textContent),
  }));
}

/** Texts of the notices on screen (the page's area and the panels'). */
export async function noticeTexts(page) {
  return page.$$eval('.notice .notice-text', (els) => els.map((e) => e.textContent));
}

/** Visible text of the page that looks like a broken number. */
export async function brokenText(page, { exceptNotices = false } = {}) {
  const text = await page.evaluate((skip) => {
    if (!skip) return document.body.innerText;
    const areas = [...document.querySelectorAll('.notices')];
    const saved = areas.map((a) => a.hidden);
    areas.forEach((a) => (a.hidden = true));
    const t = document.body.innerText;
    areas.forEach((a, i) => (a.hidden = saved[i]));
    return t;
  }, exceptNotices);
  return text.match(/.{0,30}\b(NaN|undefined|null|Infinity)\b.{0,30}/g) ?? [];
}

/** Where the browser tests save their screenshots (gitignored). */
export const SCREENSHOTS = fileURLToPath(new URL('../screenshots/', import.meta.url));

/**
 * A browser test's `withPage(path, fn, options)`: opens `path` in a fresh
 * context of `browser()`, waits until the pendant has drawn, runs
 * `fn({page, context, errors, response})`, demands no console or page errors,
 * saves `failed-<name>-<time>.png` when anything fails, and always closes.
 * `options` go to openPage.
 */
export function pageRunner(browser, name, { fullPage = false } = {}) {
  return async function withPage(path, fn, options = {}) {
    const { page, context, response, errors } = await openPage(browser(), path, options);
    try {
      await ready(page, errors);
      await fn({ page, context, errors, response });
      assert.deepEqual(errors, [], 'no console or page errors');
    } catch (e) {
      const shot = join(SCREENSHOTS, `failed-${name}-${Date.now()}.png`);
      await page.screenshot({ path: shot, fullPage }).catch(() => {});
      throw e;
    } finally {
      await context.close();
    }
  };
}
