// The host-page protocol across origins: a course page served from a second
// local server (another port, so another origin) embeds two pendants at
// 640 × 480 and drives them only through embed.js and raw messages. The
// expected numbers come from the wasm module in Node.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { launchBrowser, pendantUrl } from './support/browser.mjs';
import { startCourseServer, withCourse as openCourse, call, events, maxDiff } from './support/course.mjs';
import { loadWasm, DEG } from './support/pendant.mjs';

let browser;
let P;
let robot;
let host; // the course page's server
let hostUrl;
before(async () => {
  [browser, P, host] = await Promise.all([launchBrowser(), loadWasm(), startCourseServer()]);
  robot = P.Robot.puma560();
  hostUrl = host.url;
});
after(async () => {
  robot?.free();
  await browser?.close();
  await host?.close();
});

/** Opens the course page with its two pendants ready; `fn({page, frames})`, then checks for errors. */
const withCourse = (fn, { lang } = {}) => openCourse(browser, hostUrl, fn, { query: { lang } });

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
      [['run'], 'NotRunnable'],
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
      const last = new Promise((resolve) => window.addEventListener('message', function done(e) {
        if (e.source === frame.contentWindow && e.data?.id === 'd') resolve(window.removeEventListener('message', done));
      }));
      frame.contentWindow.postMessage({ pendant: 1, type: 'get', id: 'd' }, origin);
      // Messages are answered in order: once `d` is, every earlier one has been (or never will be).
      await last;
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
  await withCourse(async ({ page, frames }) => {
    assert.ok((await call(page, 1, 'load', program)).ok);
    const before = (await events(page, 1, 'pose')).length;
    const run = await call(page, 1, 'run');
    assert.ok(run.ok, JSON.stringify(run.error));
    // The run's end: the pendant's Run button stops showing that it plays (its program panel is
    // hidden in the embed, but there); then its last pose is B's, sent within a frame.
    const frame = frames[1];
    assert.equal(await frame.evaluate(() => document.querySelector('#program-panel .is-playing') !== null), true, 'playing');
    await frame.waitForFunction(() => document.querySelector('#program-panel .is-playing') === null, null, { timeout: 10_000 });
    await page.waitForFunction(([n, b]) => {
      const p = window.course.events[1].filter((m) => m.type === 'pose');
      return p.length > n && p.at(-1).q.every((v, i) => Math.abs(v - b[i]) < 1e-12);
    }, [before, qB]);
    const poses = (await events(page, 1, 'pose')).slice(before);
    // As many as the frame drew (one a frame): a handful on a loaded machine.
    assert.ok(poses.length >= 3, `the run streamed ${poses.length} poses`);
    assert.ok(maxDiff(poses.at(-1).T, Array.from(robot.fkine(qB))) <= 1e-12);
    assert.ok((await call(page, 1, 'stop')).ok);
  });
});

test('a pendant told another host origin ignores this page', async () => {
  const context = await browser.newContext();
  const page = await context.newPage();
  try {
    await page.goto(`${hostUrl}blank.html`);
    await page.evaluate((src) => {
      const frame = document.createElement('iframe');
      frame.src = src;
      document.body.append(frame);
      window.got = [];
      window.addEventListener('message', (e) => window.got.push(e.data));
    }, new URL('index.html?embed=1&origin=https://course.example', pendantUrl()).href);
    const frame = await (await page.waitForSelector('iframe')).contentFrame();
    // Started: the pendant has posted its ready and first pose (to course.example alone).
    await frame.waitForFunction(() => window.pendant !== undefined);
    // A listener added after the pendant's runs after it: when it has seen the set, the pendant has too;
    // its marker, posted after anything the pendant could have posted, ends what this page receives.
    await frame.evaluate(() => {
      window.seen = new Promise((resolve) => addEventListener('message', () => {
        parent.postMessage('marker', '*');
        resolve();
      }, { once: true }));
    });
    await page.evaluate(() => document.querySelector('iframe').contentWindow.postMessage({ pendant: 1, type: 'set', id: 1, q: [0.5, 0, 0, 0, 0, 0] }, '*'));
    await frame.evaluate(() => window.seen);
    await page.waitForFunction(() => window.got.includes('marker'));
    const answered = await page.evaluate(() => window.got);
    assert.deepEqual(answered, ['marker'], 'nothing posted to, and nothing taken from, a page that is not the named origin');
    const q = await frame.evaluate(() => Array.from(window.pendant.getQ()));
    assert.notEqual(q[0], 0.5);
  } finally {
    await context.close();
  }
});

test('run of a program that cannot run rejects with NotRunnable, the first problem\u2019s kind and move', async () => {
  // A MoveJ through the pedestal (program-api.test.mjs checks the module says Collision at move 1).
  const program = {
    format: 'puma-pendant-program', version: 1, robot: 'puma560', start: 'A',
    points: [{ name: 'A', q: [0.02, -3.4, -3.77, 0.22, 0.56, 0] }, { name: 'B', q: [-0.42, -3.86, -3.77, -0.26, -0.24, 0] }],
    moves: [{ type: 'Wait', duration: 0.5 }, { type: 'MoveJ', to: 'B', duration: 1 }],
  };
  await withCourse(async ({ page }) => {
    const q0 = (await call(page, 0, 'get')).value.q;
    assert.ok((await call(page, 0, 'load', program)).ok);
    const run = await call(page, 0, 'run');
    assert.equal(run.ok, false);
    assert.equal(run.error.kind, 'NotRunnable', JSON.stringify(run.error));
    assert.equal(run.error.problem, 'Collision');
    assert.equal(run.error.move, 1);
    assert.match(run.error.message, /^The program cannot run: .*pedestal/);
    assert.deepEqual((await call(page, 0, 'get')).value.q, q0, 'nothing moved');
  });
});

test('a message JSON cannot carry, or a huge one, is refused at once with BadMessage naming its field', async () => {
  await withCourse(async ({ page, frames }) => {
    const q0 = (await call(page, 0, 'get')).value.q;
    // The pendant's own time for each: from the message's arrival, its data read (the browser's copy of
    // it, which no page can shorten), to the end of the pendant's listener (registered before these).
    await frames[0].evaluate(() => {
      window.handled = {};
      addEventListener('message', (e) => {
        void e.data;
        window.arrived = performance.now();
      }, { capture: true });
      addEventListener('message', (e) => {
        window.handled[e.data?.id] = performance.now() - window.arrived;
      });
    });
    const replies = await page.evaluate(async () => {
      const frame = document.querySelectorAll('iframe')[0];
      const origin = new URL(frame.src).origin;
      // One request, answered by its reply: the reply and the time (ms) from posting it.
      const ask = (msg) => new Promise((resolve) => {
        window.addEventListener('message', function reply(e) {
          if (e.source !== frame.contentWindow || e.data?.id !== msg.id) return;
          window.removeEventListener('message', reply);
          resolve({ ...e.data, ms: performance.now() - t0 });
        });
        const t0 = performance.now();
        frame.contentWindow.postMessage({ pendant: 1, ...msg }, origin);
      });
      const tol = { pos: 0.005, ang: 0.03 };
      tol.self = tol;
      const ring = [0, 0, 0, 0, 0];
      ring.push(ring);
      const out = {};
      out.cyclicTol = await ask({ type: 'goal', id: 'cyclicTol', q: [0, 0, 0, 0, 0, 0], tol });
      out.cyclicQ = await ask({ type: 'set', id: 'cyclicQ', q: ring });
      out.bigint = await ask({ type: 'set', id: 'bigint', q: [0n, 0, 0, 0, 0, 0] });
      out.bigintProgram = await ask({ type: 'load', id: 'bigintProgram', program: { format: 'puma-pendant-program', version: 1n } });
      out.huge = await ask({ type: 'set', id: 'huge', q: new Array(1e7).fill(0) });
      out.hugeTyped = await ask({ type: 'goal', id: 'hugeTyped', T: new Float64Array(1e7) });
      out.long = await ask({ type: 'set', id: 'long', q: new Array(1e6).fill(0) }); // under the size limit
      // Through embed.js: a cyclic program is refused before it is sent, a BigInt by the pendant.
      const refusal = (promise) => promise.then(() => ({ ok: true }), (e) => ({ ok: false, error: { kind: e.kind, field: e.field, problem: e.problem, message: e.message } }));
      out.embedLoad = await refusal(window.course.pendants[0].load(tol));
      out.embedSet = await refusal(window.course.pendants[0].set([0, 0, 0, 0, 0, 1n]));
      return out;
    });
    const expect = {
      cyclicTol: ['tol', 'BadValue', /refers to itself/],
      cyclicQ: ['q', 'BadValue', /refers to itself/],
      bigint: ['q', 'BadValue', /BigInt/],
      bigintProgram: ['program', 'BadValue', /BigInt/],
      huge: ['q', 'TooLarge', /too large/],
      hugeTyped: ['T', 'TooLarge', /too large/],
      long: ['q', 'BadValue', /6 finite numbers, not 1000000/],
      embedLoad: ['program', 'BadValue', /not JSON data/],
      embedSet: ['q', 'BadValue', /BigInt/],
    };
    for (const [name, [field, problem, words]] of Object.entries(expect)) {
      const r = replies[name];
      assert.equal(r.ok, false, name);
      assert.deepEqual([r.error.kind, r.error.field, r.error.problem], ['BadMessage', field, problem], `${name}: ${JSON.stringify(r.error)}`);
      assert.match(r.error.message, words, name);
    }
    // Refused before the elements are read (it took 3 s when the whole message was turned into JSON first).
    const handled = await frames[0].evaluate(() => window.handled);
    for (const name of ['huge', 'hugeTyped', 'long']) {
      assert.ok(handled[name] < 100, `${name}: ${handled[name].toFixed(1)} ms in the pendant (${replies[name].ms.toFixed(0)} ms with the copy)`);
    }
    assert.deepEqual((await call(page, 0, 'get')).value.q, q0, 'nothing moved');
    assert.equal((await call(page, 0, 'get')).value.goal, null, 'no goal was set');
  });
});

test('the README\u2019s host example runs as written, importing embed.js from the pendant\u2019s server', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(`${m.text()} (${m.location()?.url})`));
  page.on('pageerror', (e) => errors.push(e.stack || e.message));
  try {
    await page.goto(`${hostUrl}readme.html`);
    await page.waitForFunction(() => window.readme?.done || window.readme?.error, null, { timeout: 30_000 });
    const r = await page.evaluate(() => ({ ...window.readme, pendant: undefined }));
    assert.equal(r.error, undefined, JSON.stringify(r.error));
    assert.equal(r.done, true);
    assert.ok(r.poses > 0, 'plot was called with poses');
    // Its last line switched the pendant to English: the frame reloaded and said ready again, in English.
    await page.waitForFunction(() => window.readme.pendant.info?.lang === 'en');
    const got = await page.evaluate(() => window.readme.pendant.get());
    assert.equal(got.withinLimits, true);
    const frame = await (await page.waitForSelector('iframe')).contentFrame();
    assert.equal(await frame.locator('#joint-1-slider').isDisabled(), true, 'J1 locked by the last config');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('the host changes the arm: a bundled name, then a model object (an edited table), each driven at its own length', async () => {
  const panda = P.Robot.model('panda');
  const edited = JSON.parse(P.Robot.modelJson('ur5'));
  edited.links[1].a = -0.5;
  const ur5 = P.Robot.fromJson(JSON.stringify(edited));
  try {
    await withCourse(async ({ page }) => {
      const chosen = await call(page, 0, 'model', 'panda');
      assert.ok(chosen.ok, JSON.stringify(chosen.error));
      assert.deepEqual(chosen.value, { dof: 7 });
      const q = [0.1, -0.4, 0.2, -2.0, 0.3, 1.8, 0.5];
      assert.ok((await call(page, 0, 'set', q)).ok);
      const got = (await call(page, 0, 'get')).value;
      assert.ok(maxDiff(got.T, Array.from(panda.fkine(q))) <= 1e-9, 'the Panda\'s fkine');
      assert.equal(got.q.length, 7);
      // Six values for a seven-joint arm: refused by field.
      const six = await call(page, 0, 'set', [0, 0, 0, 0, 0, 0]);
      assert.equal(six.error.field, 'q');
      // An edited table as an object.
      const table = await call(page, 0, 'model', edited);
      assert.ok(table.ok, JSON.stringify(table.error));
      assert.deepEqual(table.value, { dof: 6 });
      const q6 = [0.2, -1.0, 1.1, -0.5, 0.9, 0.3];
      assert.ok((await call(page, 0, 'set', q6)).ok);
      assert.ok(maxDiff((await call(page, 0, 'get')).value.T, Array.from(ur5.fkine(q6))) <= 1e-9, 'the edited UR5\'s fkine');
      // A name the pendant does not know, and a model the module refuses.
      const unknown = await call(page, 0, 'model', 'ur6');
      assert.deepEqual([unknown.ok, unknown.error.kind, unknown.error.field], [false, 'BadMessage', 'model']);
      const bad = await call(page, 0, 'model', { name: 'x', links: [] });
      assert.equal(bad.ok, false);
      assert.equal(bad.error.kind, 'InvalidModel', JSON.stringify(bad.error));
      // The second pendant is untouched.
      assert.equal((await call(page, 1, 'get')).value.q.length, 6);
    });
  } finally {
    panda.free();
    ur5.free();
  }
});
