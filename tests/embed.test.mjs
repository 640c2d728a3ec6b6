// The host-page protocol across origins: a course page served from a second
// local server (another port, so another origin) embeds two pendants at
// 640 × 480 and drives them only through embed.js and raw messages. The
// expected numbers come from the wasm module in Node.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';

import { launchBrowser, pendantUrl } from './support/browser.mjs';
import { loadWasm, DEG } from './support/pendant.mjs';

const FILES = {
  '/': ['tests/host/index.html', 'text/html'],
  '/course.js': ['tests/host/course.js', 'text/javascript'],
  '/embed.js': ['web/embed.js', 'text/javascript'],
  '/blank.html': ['tests/host/blank.html', 'text/html'],
};
const root = new URL('../', import.meta.url);

let browser;
let P;
let robot;
let host; // the course page's server
let hostUrl;
before(async () => {
  [browser, P] = await Promise.all([launchBrowser(), loadWasm()]);
  robot = P.Robot.puma560();
  host = createServer(async (req, res) => {
    const file = FILES[new URL(req.url, 'http://x').pathname];
    if (!file) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': file[1], 'cache-control': 'no-store' });
    res.end(await readFile(new URL(file[0], root)));
  });
  await new Promise((resolve) => host.listen(0, '127.0.0.1', resolve));
  hostUrl = `http://127.0.0.1:${host.address().port}/`;
});
after(async () => {
  robot?.free();
  await browser?.close();
  await new Promise((resolve) => host?.close(resolve));
});

/** Opens the course page with its two pendants ready; `fn({page, frames})`, then checks for errors. */
async function withCourse(fn, { lang } = {}) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 1100 } });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(`${m.text()} (${m.location()?.url})`));
  page.on('pageerror', (e) => errors.push(e.stack || e.message));
  try {
    const url = new URL(hostUrl);
    url.searchParams.set('pendant', new URL('index.html', pendantUrl()).href);
    if (lang) url.searchParams.set('lang', lang);
    await page.goto(url.href);
    const info = await page.evaluate(() => window.course.ready);
    assert.equal(info.length, 2);
    const frames = await Promise.all((await page.$$('iframe')).map((h) => h.contentFrame()));
    assert.equal(frames.length, 2, 'two pendant frames');
    await fn({ page, frames, info });
    assert.deepEqual(errors, [], 'no console or page errors');
  } finally {
    await context.close();
  }
}

const call = (page, i, method, ...args) => page.evaluate(
  async ([k, m, a]) => {
    try {
      return { ok: true, value: await window.course.pendants[k][m](...a) };
    } catch (e) {
      return { ok: false, error: { ...e, message: e.message, kind: e.kind } };
    }
  },
  [i, method, args],
);
const events = (page, i, type) => page.evaluate(([k, t]) => window.course.events[k].filter((m) => m.type === t), [i, type]);
const maxDiff = (a, b) => Math.max(...a.map((v, k) => Math.abs(v - b[k])));

test('two pendants on another origin: set qB and read T = TB to 1e-9, independently', async () => {
  const qB = Array.from(robot.named('qB'));
  const TB = Array.from(robot.fkine(qB));
  await withCourse(async ({ page, info }) => {
    assert.equal(info[0].dof, 6);
    assert.match(info[0].version, /^\d+\.\d+\.\d+/);
    // The pendant's frame is 640 × 480, as embedPendant makes it.
    const box = await page.locator('iframe').first().boundingBox();
    assert.deepEqual([Math.round(box.width), Math.round(box.height)], [640, 480]);

    const set = await call(page, 0, 'set', qB);
    assert.ok(set.ok, JSON.stringify(set.error));
    const got = await call(page, 0, 'get');
    assert.ok(got.ok);
    assert.ok(maxDiff(got.value.T, TB) <= 1e-9, `T = TB: ${maxDiff(got.value.T, TB)}`);
    assert.ok(maxDiff(got.value.q, qB) <= 1e-12);
    assert.equal(got.value.config, robot.configuration(qB));
    assert.equal(got.value.withinLimits, true);
    // The second pendant is where its link put it: q = (90, 0, −90, 0, 0, 0)°.
    const other = await call(page, 1, 'get');
    assert.ok(maxDiff(other.value.q, [90, 0, -90, 0, 0, 0].map((v) => v / DEG)) <= 1e-12);
    // The set reached the host as a pose too (q in rad, T row-major).
    await page.waitForFunction(() => window.course.events[0].filter((m) => m.type === 'pose').length > 0);
    const poses = await events(page, 0, 'pose');
    const last = poses.at(-1);
    assert.ok(maxDiff(last.q, qB) <= 1e-12 && maxDiff(last.T, TB) <= 1e-9);
    // Degrees work too.
    const deg = await call(page, 1, 'set', [10, -20, 30, 0, 45, 0], { unit: 'deg' });
    assert.ok(deg.ok);
    assert.ok(maxDiff(deg.value.q, [10, -20, 30, 0, 45, 0].map((v) => v / DEG)) <= 1e-12);
    assert.ok(maxDiff((await call(page, 0, 'get')).value.q, qB) <= 1e-12, 'the first pendant did not move');
  });
});

test('a slider drag in the iframe reaches the host as pose messages, at most one a frame', async () => {
  await withCourse(async ({ page, frames }) => {
    const before = (await events(page, 0, 'pose')).length;
    const slider = frames[0].locator('#joint-1-slider');
    const box = await slider.boundingBox(); // page coordinates
    assert.ok(box, 'J1 slider visible in the 640 × 480 frame');
    const y = box.y + box.height / 2;
    await page.mouse.move(box.x + box.width / 2, y);
    await page.mouse.down();
    for (let k = 1; k <= 10; k++) await page.mouse.move(box.x + box.width / 2 + k * 15, y);
    await page.mouse.up();
    const q = await frames[0].evaluate(() => Array.from(window.pendant.getQ()));
    assert.ok(q[0] > 0.05, `J1 moved: ${q[0]}`);
    await page.waitForFunction(([n, q0]) => {
      const p = window.course.events[0].filter((m) => m.type === 'pose');
      return p.length > n && Math.abs(p.at(-1).q[0] - q0) < 1e-12;
    }, [before, q[0]]);
    const poses = (await events(page, 0, 'pose')).slice(before);
    assert.ok(poses.length >= 2 && poses.length <= 11, `pose messages: ${poses.length} for 10 moves`);
    const T = Array.from(robot.fkine(q));
    assert.ok(maxDiff(poses.at(-1).T, T) <= 1e-12);
    assert.equal((await events(page, 1, 'pose')).length, 1, 'the other pendant sent only its first pose');
  });
});

test('a goal is reported reached only within its tolerance', async () => {
  const qB = Array.from(robot.named('qB'));
  const TB = Array.from(robot.fkine(qB));
  const tol = { pos: 0.005, ang: 2 / DEG };
  await withCourse(async ({ page, frames }) => {
    const g = await call(page, 0, 'goal', { q: qB, tol });
    assert.ok(g.ok, JSON.stringify(g.error));
    assert.equal(g.value.reached, false);
    await page.waitForFunction(() => window.course.events[0].some((m) => m.type === 'goal'));
    assert.equal((await events(page, 0, 'goal')).at(-1).reached, false);
    assert.equal(await frames[0].locator('#goal-status').isVisible(), true, 'the status shows over the view');

    // Poses near qB: reached exactly when the Node oracle's distance is within the tolerance.
    const tries = [
      [0, 0, 0, 0, 0, 0],
      [0.001, 0, 0, 0, 0, 0], // J1 by 1 mrad: the tool moves about 0.5 mm
      [0, 0, 0, 0, 0, 0.03], // J6 by 1.7°: inside 2°
      [0, 0, 0, 0, 0, 0.04], // 2.3°: outside
      [0.02, 0, 0, 0, 0, 0], // the tool moves about 9 mm: outside
    ];
    let sawBoth = new Set();
    for (const d of tries) {
      const q = qB.map((v, i) => v + d[i]);
      const dist = P.poseDistance(robot.fkine(q), TB);
      const expected = dist.pos <= tol.pos && dist.ang <= tol.ang;
      sawBoth.add(expected);
      assert.ok((await call(page, 0, 'set', q)).ok);
      const got = await call(page, 0, 'get');
      assert.equal(got.value.goal.reached, expected, `${d}: ${JSON.stringify(dist)}`);
      assert.ok(Math.abs(got.value.goal.pos - dist.pos) < 1e-12 && Math.abs(got.value.goal.ang - dist.ang) < 1e-12);
      await page.waitForFunction((e) => window.course.events[0].filter((m) => m.type === 'goal').at(-1).reached === e, expected);
    }
    assert.deepEqual([...sawBoth].sort(), [false, true]);
    // A goal as a pose, with the default tolerance (5 mm, 2°), reached at qB.
    assert.ok((await call(page, 1, 'goal', { T: TB })).ok);
    assert.ok((await call(page, 1, 'set', qB)).ok);
    assert.equal((await call(page, 1, 'get')).value.goal.reached, true);
    assert.ok((await call(page, 1, 'clearGoal')).ok);
    assert.equal((await call(page, 1, 'get')).value.goal, null);
  });
});

test('a locked joint cannot be moved by the student; the host still can', async () => {
  await withCourse(async ({ page, frames }) => {
    assert.ok((await call(page, 0, 'config', { lock: [1, 4] })).ok);
    const q0 = await frames[0].evaluate(() => Array.from(window.pendant.getQ()));
    const slider = frames[0].locator('#joint-1-slider');
    assert.equal(await slider.isDisabled(), true);
    const box = await slider.boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.9, box.y + box.height / 2, { steps: 5 });
    await page.mouse.up();
    await frames[0].locator('#joint-1-value').press('ArrowUp').catch(() => {});
    const q1 = await frames[0].evaluate(() => Array.from(window.pendant.getQ()));
    assert.equal(q1[0], q0[0], 'J1 did not move');
    // An unlocked joint still moves.
    const b2 = await frames[0].locator('#joint-2-slider').boundingBox();
    await page.mouse.move(b2.x + b2.width / 2, b2.y + b2.height / 2);
    await page.mouse.down();
    await page.mouse.move(b2.x + b2.width * 0.7, b2.y + b2.height / 2, { steps: 5 });
    await page.mouse.up();
    const q2 = await frames[0].evaluate(() => Array.from(window.pendant.getQ()));
    assert.notEqual(q2[1], q0[1], 'J2 moved');
    assert.equal(q2[0], q0[0]);
    // The teacher's set moves it.
    assert.ok((await call(page, 0, 'set', [0.5, 0, 0, 0, 0, 0])).ok);
    assert.equal((await call(page, 0, 'get')).value.q[0], 0.5);
    assert.ok((await call(page, 0, 'config', { lock: [] })).ok);
    assert.equal(await slider.isDisabled(), false);
  });
});

test('bad messages are answered with an error and change nothing', async () => {
  await withCourse(async ({ page, frames }) => {
    const q0 = (await call(page, 0, 'get')).value.q;
    const bad = [
      [['set', [1, 2]], 'BadMessage'],
      [['set', [0, 0, 0, 0, 0, Number.NaN]], 'BadMessage'],
      [['goal', { T: [1, 2, 3] }], null],
      [['goal', { q: [0, 0, 0, 0, 0, 0], tol: { pos: -1, ang: 0.1 } }], 'BadMessage'],
      [['config', { unit: 'grad' }], 'BadMessage'],
      [['config', { panels: ['view', 'teapot'] }], 'BadMessage'],
      [['config', { lock: [7] }], 'BadMessage'],
      [['load', { format: 'nope' }], 'InvalidProgram'],
      [['load', 42], 'BadMessage'],
      [['run'], 'BadMessage'],
    ];
    for (const [[method, ...args], kind] of bad) {
      const r = await call(page, 0, method, ...args);
      assert.equal(r.ok, false, `${method} ${JSON.stringify(args)} refused`);
      if (kind) assert.equal(r.error.kind, kind, `${method} ${JSON.stringify(args)}: ${JSON.stringify(r.error)}`);
      assert.ok(typeof r.error.message === 'string' && r.error.message.length > 10 && !/undefined|NaN/.test(r.error.message), r.error.message);
    }
    const out = await call(page, 0, 'set', [3.5, 0, 0, 0, 0, 0]); // J1 beyond 160°
    assert.equal(out.ok, false);
    assert.equal(out.error.kind, 'OutOfLimits');
    assert.equal(out.error.joint, 1);
    assert.deepEqual((await call(page, 0, 'get')).value.q, q0, 'nothing moved');
    assert.equal((await call(page, 0, 'get')).value.goal, null, 'no goal was set');

    // Raw messages: an unknown type, a wrong version, and no id (answered by an `error` message).
    const replies = await page.evaluate(async () => {
      const frame = document.querySelectorAll('iframe')[0];
      const origin = new URL(frame.src).origin;
      const got = [];
      const listen = (e) => e.source === frame.contentWindow && got.push(e.data);
      window.addEventListener('message', listen);
      frame.contentWindow.postMessage({ pendant: 1, type: 'teleport', id: 'a' }, origin);
      frame.contentWindow.postMessage({ pendant: 2, type: 'get', id: 'b' }, origin);
      frame.contentWindow.postMessage({ pendant: 1, type: 'set', q: 'up' }, origin);
      frame.contentWindow.postMessage({ hello: 'not for a pendant', id: 'c' }, origin);
      frame.contentWindow.postMessage('a string', origin);
      frame.contentWindow.postMessage({ pendant: 1, type: 'get', id: 'd' }, origin);
      await new Promise((r) => setTimeout(r, 500));
      window.removeEventListener('message', listen);
      return got.filter((m) => m.type === 'reply' || m.type === 'error');
    });
    const byId = Object.fromEntries(replies.filter((m) => m.id).map((m) => [m.id, m]));
    assert.equal(byId.a.ok, false);
    assert.equal(byId.a.error.problem, 'UnknownType');
    assert.equal(byId.b.error.problem, 'BadVersion');
    assert.equal(byId.c, undefined, 'a message not addressed to a pendant is not answered');
    assert.equal(byId.d.ok, true);
    const unsolicited = replies.filter((m) => m.type === 'error');
    assert.equal(unsolicited.length, 1);
    assert.equal(unsolicited[0].kind, 'BadMessage');
    assert.deepEqual((await call(page, 0, 'get')).value.q, q0);
    // The pendant keeps no writable handle: window.pendant copies out only.
    const handle = await frames[0].evaluate(() => ({ keys: Object.keys(window.pendant), frozen: Object.isFrozen(window.pendant) }));
    assert.ok(handle.frozen);
    assert.ok(!handle.keys.includes('state') && !handle.keys.includes('robot'), handle.keys.join());
  });
});

test('a program loaded and run through the host ends at its last point', async () => {
  const qA = Array.from(robot.named('qA'));
  const qB = Array.from(robot.named('qB'));
  const program = {
    format: 'puma-pendant-program', version: 1, robot: 'puma560',
    points: [{ name: 'A', q: qA }, { name: 'B', q: qB }],
    start: 'A',
    moves: [{ type: 'MoveJ', to: 'B', duration: 0.5 }, { type: 'MoveJ', to: 'A', duration: 0.5 }, { type: 'MoveJ', to: 'B', duration: 0.5 }],
  };
  await withCourse(async ({ page }) => {
    assert.ok((await call(page, 1, 'load', program)).ok);
    const before = (await events(page, 1, 'pose')).length;
    const run = await call(page, 1, 'run');
    assert.ok(run.ok, JSON.stringify(run.error));
    // The run lasts 1.5 s and passes B at 0.5 s: wait for its end.
    await page.waitForTimeout(1600);
    await page.waitForFunction(([n, b]) => {
      const p = window.course.events[1].filter((m) => m.type === 'pose');
      return p.length > n + 5 && p.at(-1).q.every((v, i) => Math.abs(v - b[i]) < 1e-12);
    }, [before, qB], { timeout: 10_000 });
    const poses = (await events(page, 1, 'pose')).slice(before);
    assert.ok(poses.length > 20, `the run streamed ${poses.length} poses`);
    assert.ok(maxDiff(poses.at(-1).T, Array.from(robot.fkine(qB))) <= 1e-12);
    assert.ok((await call(page, 1, 'stop')).ok);
  });
});

test('a pendant told another host origin ignores this page', async () => {
  const context = await browser.newContext();
  const page = await context.newPage();
  try {
    await page.goto(`${hostUrl}blank.html`);
    const answered = await page.evaluate(async (src) => {
      const frame = document.createElement('iframe');
      frame.src = src;
      document.body.append(frame);
      const got = [];
      window.addEventListener('message', (e) => got.push(e.data));
      await new Promise((r) => frame.addEventListener('load', r));
      await new Promise((r) => setTimeout(r, 1500));
      frame.contentWindow.postMessage({ pendant: 1, type: 'set', id: 1, q: [0.5, 0, 0, 0, 0, 0] }, '*');
      await new Promise((r) => setTimeout(r, 500));
      return got;
    }, new URL('index.html?embed=1&origin=https://course.example', pendantUrl()).href);
    assert.deepEqual(answered, [], 'nothing posted to, and nothing taken from, a page that is not the named origin');
    const frame = page.frames().find((f) => f !== page.mainFrame());
    const q = await frame.evaluate(() => Array.from(window.pendant.getQ()));
    assert.notEqual(q[0], 0.5);
  } finally {
    await context.close();
  }
});
