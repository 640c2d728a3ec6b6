// Course pages on another site (README "Putting it in a course page"): the
// course page is served from `localhost`, the pendant from `127.0.0.1` —
// two sites, as a school's page framing the pendant's host — in a Chromium
// that blocks third-party storage, so the frame's `localStorage` throws as it
// does there. And the student's own program: no frame replaces it, and a
// browser that refuses the page its storage altogether still runs it.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtemp, mkdir, writeFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

import { CHROMIUM_ARGS, launchBrowser, openPage, pendantUrl } from './support/browser.mjs';
import { startCourseServer, withCourse, call, maxDiff } from './support/course.mjs';
import { loadWasm } from './support/pendant.mjs';
import { STORAGE_KEY } from '../web/program/storage.js';
import en from '../web/i18n/en.js';

const executablePath = process.env.CHROMIUM_PATH || '/usr/bin/chromium';

let browser; // blocks third-party cookies and storage, as Chromium is phasing in
let plain; // the test's usual Chromium
let P;
let robot;
let host;
before(async () => {
  [browser, plain, P, host] = await Promise.all([
    chromium.launch({ executablePath, args: [...CHROMIUM_ARGS, '--test-third-party-cookie-phaseout'] }),
    launchBrowser(),
    loadWasm(),
    startCourseServer('localhost'),
  ]);
  robot = P.Robot.puma560();
});
after(async () => {
  robot?.free();
  await Promise.all([browser?.close(), plain?.close(), host?.close()]);
});

/** What reading `localStorage` does in `frame`: 'allowed', or the name of what it throws. */
const storageIn = (frame) => frame.evaluate(() => {
  try {
    return localStorage && 'allowed';
  } catch (e) {
    return e.name;
  }
});

test('on another site with its storage blocked the pendant starts, says it does not save, and is driven', async () => {
  const qB = Array.from(robot.named('qB'));
  const TB = Array.from(robot.fkine(qB));
  await withCourse(browser, host.url, async ({ page, frames, info }) => {
    assert.ok(new URL(host.url).hostname !== new URL(pendantUrl()).hostname, 'two sites');
    // What a school's page meets: the frame is refused its storage (the page did not start at all then).
    assert.equal(await storageIn(frames[0]), 'SecurityError');
    assert.equal(info[0].dof, 6, 'ready arrived');

    // Driven by the host...
    assert.ok((await call(page, 0, 'set', qB)).ok);
    const got = await call(page, 0, 'get');
    assert.ok(maxDiff(got.value.T, TB) <= 1e-9);
    // ... and by the student: a slider drag and a taught point.
    const slider = frames[1].locator('#joint-1-slider');
    const box = await slider.boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 4 });
    await page.mouse.up();
    const q = await frames[1].evaluate(() => Array.from(window.pendant.getQ()));
    assert.ok(Math.abs(q[0] - Math.PI / 2) > 0.05, `J1 moved from 90°: ${q[0]}`);
    await frames[1].locator('#points-teach').click();
    assert.deepEqual(await frames[1].evaluate(() => window.pendant.program().points.map((p) => p.name)), ['P1']);
    // The notice says the program is not saved, in the page's words.
    const notice = frames[1].locator('.notice-text', { hasText: en.text['program.framedNotSaved'] });
    await notice.waitFor({ state: 'visible' });
  }, { query: { panels: 'view,joints,program' } });
});

test('embed.js and the kinematics module import from the pendant\u2019s server into a page on another site', async () => {
  // The course page imports embed.js from the pendant's server (tests/host/course.js): it started, so that
  // worked; the wasm module (its .wasm fetched from there too) does as well.
  const qB = Array.from(robot.named('qB'));
  await withCourse(plain, host.url, async ({ page }) => {
    const T = await page.evaluate(async ([base, q]) => {
      const pkg = await import(new URL('pkg/puma560.js', base).href);
      await pkg.default();
      const r = pkg.Robot.puma560();
      return Array.from(r.fkine(q));
    }, [pendantUrl(), qB]);
    assert.ok(maxDiff(T, Array.from(robot.fkine(qB))) <= 1e-15);
  });
});

/** A program of one point named `name` at `q` (rad) and a wait there. */
const onePoint = (name, q) => ({
  format: 'puma-pendant-program', version: 1, robot: 'puma560', points: [{ name, q }], start: name, moves: [{ type: 'Wait', duration: 1 }],
});

test('a program loaded through a frame does not change what a direct visit restores', async () => {
  // The worst case: a page of the pendant's own origin frames it (one storage for both), without origin=.
  const { page, context, errors } = await openPage(plain, 'index.html');
  try {
    await page.waitForFunction(() => window.pendant !== undefined);
    await page.locator('#points-teach').click();
    await page.waitForFunction((key) => localStorage.getItem(key)?.includes('"P1"'), STORAGE_KEY);
    const saved = await page.evaluate((key) => localStorage.getItem(key), STORAGE_KEY);

    await page.evaluate(() => {
      const frame = document.createElement('iframe');
      frame.src = 'index.html?embed=1&panels=view,joints,program';
      document.body.append(frame);
    });
    const frame = await (await page.waitForSelector('iframe')).contentFrame();
    await frame.waitForFunction(() => window.pendant !== undefined);
    assert.deepEqual(await frame.evaluate(() => window.pendant.program().points), [], 'the frame does not restore the student\u2019s program');
    const reply = await page.evaluate((program) => new Promise((resolve) => {
      const w = document.querySelector('iframe').contentWindow;
      addEventListener('message', function answer(e) {
        if (e.source === w && e.data?.id === 'load') resolve(e.data, removeEventListener('message', answer));
      });
      w.postMessage({ pendant: 1, type: 'load', id: 'load', program }, '*');
    }), onePoint('Z', [0.1, 0, 0, 0, 0, 0]));
    assert.equal(reply.ok, true, JSON.stringify(reply));
    // The student edits it too (the frame's notice says it is not saved).
    await frame.locator('#points-teach').click();
    assert.deepEqual(await frame.evaluate(() => window.pendant.program().points.map((p) => p.name)), ['Z', 'P1']);
    // Leaving the frame is when a pending save would be written.
    await page.evaluate(() => new Promise((resolve) => {
      const f = document.querySelector('iframe');
      f.addEventListener('load', resolve, { once: true });
      f.src = 'about:blank';
    }));
    assert.equal(await page.evaluate((key) => localStorage.getItem(key), STORAGE_KEY), saved, 'the saved program is untouched');

    // The next direct visit restores the student's program.
    await page.goto(new URL('index.html', pendantUrl()).href);
    await page.waitForFunction(() => window.pendant !== undefined);
    assert.deepEqual(await page.evaluate(() => window.pendant.program().points.map((p) => p.name)), ['P1']);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a browser that refuses the page its storage: the page starts, says it cannot save, and works', async () => {
  // A profile that blocks every site's data: even the page visited directly cannot read localStorage.
  const dir = await mkdtemp(join(tmpdir(), 'pendant-nostorage-'));
  await mkdir(join(dir, 'Default'));
  await writeFile(join(dir, 'Default', 'Preferences'), JSON.stringify({ profile: { default_content_setting_values: { cookies: 2 } } }));
  const context = await chromium.launchPersistentContext(dir, { executablePath, args: CHROMIUM_ARGS, viewport: { width: 1280, height: 800 } });
  try {
    const page = context.pages()[0] ?? await context.newPage();
    const errors = [];
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('pageerror', (e) => errors.push(e.stack || e.message));
    await page.goto(new URL('index.html', pendantUrl()).href);
    await page.waitForFunction(() => window.pendant !== undefined);
    assert.equal(await storageIn(page.mainFrame()), 'SecurityError');
    const notice = page.locator('#program-notices .notice-text', { hasText: 'This browser does not let the page keep the program' });
    await notice.waitFor({ state: 'visible' });
    // It works: a slider moves the arm, Teach records a point.
    const q0 = await page.evaluate(() => Array.from(window.pendant.getQ()));
    await page.locator('#joint-1-value').press('ArrowUp');
    assert.notEqual(await page.evaluate(() => window.pendant.getQ()[0]), q0[0]);
    await page.locator('#points-teach').click();
    assert.deepEqual(await page.evaluate(() => window.pendant.program().points.map((p) => p.name)), ['P1']);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
    await rm(dir, { recursive: true, force: true });
  }
});
