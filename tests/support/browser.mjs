// Shared helpers for the browser tests and the page benchmark.
//
// Chromium is Debian's (/usr/bin/chromium, or $CHROMIUM_PATH) driven by
// playwright-core; `cargo xtask test` installs it and serves the page,
// passing its URL as $PENDANT_URL.

import { chromium } from 'playwright-core';

/** Flags that make Chromium run headless as root, offline and quietly. */
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/** The served page's base URL, from $PENDANT_URL (set by `cargo xtask test`). */
export function pendantUrl() {
  const url = process.env.PENDANT_URL;
  if (!url) {
    throw new Error('PENDANT_URL is not set: run the browser tests through `cargo xtask test`');
  }
  return url;
}

/**
 * Launches headless Chromium. Each launch gets a fresh, empty profile:
 * Playwright creates it with mkdtemp (playwright_chromiumdev_profile-*) and
 * deletes it on close; it refuses a --user-data-dir in `args`.
 */
export async function launchBrowser() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
    args: CHROMIUM_ARGS,
  });
}

/**
 * Opens `path` (relative to PENDANT_URL) in a new, isolated context.
 * Console errors and uncaught page errors are collected into `errors`
 * (strings) from before the first request, so tests can assert there are none.
 * `beforeGoto(page)` may attach more listeners before navigation starts;
 * `context` holds more options for the browser context (e.g. `locale`).
 *
 * @returns {Promise<{page: import('playwright-core').Page,
 *   context: import('playwright-core').BrowserContext,
 *   response: import('playwright-core').Response | null,
 *   errors: string[]}>}
 */
export async function openPage(browser, path = '/', { waitUntil = 'load', viewport, beforeGoto, context: contextOptions } = {}) {
  const context = await browser.newContext({ viewport: viewport ?? { width: 1280, height: 800 }, ...contextOptions });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') {
      const where = msg.location()?.url ? ` (${msg.location().url})` : '';
      errors.push(`console.error: ${msg.text()}${where}`);
    }
  });
  page.on('pageerror', (err) => errors.push(`page error: ${err.stack || err.message}`));
  await beforeGoto?.(page);
  const response = await page.goto(new URL(path, pendantUrl()).href, { waitUntil });
  return { page, context, response, errors };
}
