// Messages that tell the truth (issue 16 §4): the numbers a TooFast, a
// singular jog, an out-of-reach target and a joint-limit stop carry (the
// real module in Node, each checked against a computation of its own), and
// the sentences the page words them in, in English and Chinese, after real
// clicks in Chromium.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { launchWithOracle, closeOracle, pageRunner, DEG } from './support/pendant.mjs';
import { describeError, setLanguage } from '../web/i18n/index.js';
import { packProgram } from '../web/program/packing.js';

let browser;
let robot;
before(async () => ({ browser, robot } = await launchWithOracle()));
after(() => closeOracle({ browser, robot }));

const withPage = pageRunner(() => browser, 'messages');
const UNITS = { angle: 'deg', length: 'm' };
const reason = (page) => page.locator('#jog-reason').textContent();

/** describeError in `lang`. */
function say(err, lang, units = UNITS) {
  setLanguage(lang);
  try {
    return describeError(err, units);
  } finally {
    setLanguage('en');
  }
}

// --- TooFast ------------------------------------------------------------------------------

const A = [0, -45, -30, 0, 45, 0];
const B = [40, -45, -30, 0, 45, 0];
const LIMIT = 30 / DEG; // rad/s

/** One MoveJ of 40° on J1 from A to B lasting `duration` s. */
const fortyDegrees = (duration) => ({
  format: 'puma-pendant-program',
  version: 1,
  robot: 'puma560',
  points: [{ name: 'A', q: A.map((x) => x / DEG) }, { name: 'B', q: B.map((x) => x / DEG) }],
  start: 'A',
  moves: [{ type: 'MoveJ', to: 'B', duration }],
});

const tooFast = (duration) => robot.checkProgram(fortyDegrees(duration), { qdmax: Array(6).fill(LIMIT) })
  .problems.find((p) => p.kind === 'TooFast');

test('TooFast carries the move\u2019s peak and the shortest duration that keeps it within the limit', () => {
  const p = tooFast(2);
  // The quintic's peak: 15/8 · Δ/T; the shortest move: 15/8 · Δ/limit = 2.5 s.
  const delta = 40 / DEG;
  const peak = (15 / 8) * delta / 2;
  assert.equal(p.joint, 1);
  assert.ok(Math.abs(p.value - peak) <= 1e-15, `${p.value} vs ${peak}`);
  assert.equal((p.value * DEG).toFixed(1), '37.5');
  assert.equal(p.limit, LIMIT);
  assert.ok(Math.abs(p.minDuration - (15 / 8) * delta / LIMIT) <= 1e-12, `${p.minDuration}`);
  assert.equal(say(p, 'en'), 'J1: peak 37.5°/s over the limit 30.0°/s; make this move at least 2.5 s.');
  assert.equal(say(p, 'zh'), 'J1：峰值速度 37.5°/s 超过限值 30.0°/s；此运动至少需要 2.5 s。');
  // Lengthened to what it says, the move passes; a little less does not.
  assert.equal(tooFast(2.5), undefined);
  assert.equal(tooFast(p.minDuration), undefined);
  assert.notEqual(tooFast(2.45), undefined);
});

// --- jogs ---------------------------------------------------------------------------------

/** 3×3 product of row-major a (3×3) and the rotation part of row-major T (4×4). */
function rotate(a, T) {
  const out = Array.from(T);
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) out[4 * i + j] = a[3 * i] * T[j] + a[3 * i + 1] * T[4 + j] + a[3 * i + 2] * T[8 + j];
  }
  return out;
}
const rotY = (t) => [Math.cos(t), 0, Math.sin(t), 0, 1, 0, -Math.sin(t), 0, Math.cos(t)];
const d2 = (a, b) => a.reduce((s, x, i) => s + (x - b[i]) ** 2, 0);
const nearestOf = (list, q) => list.reduce((best, s) => (d2(s.q, q) < d2(best.q, q) ? s : best));

const SINGULAR_Q = [0, -45, -30, 0, 5, 0];

test('a singular jog carries the joints that would jump, from the eight solutions', () => {
  const q = SINGULAR_Q.map((x) => x / DEG);
  const jog = robot.jog(q, [0, 0, 0, 0, -10 / DEG, 0], 'world');
  assert.equal(jog.moved, false);
  const e = jog.stoppedBy;
  assert.equal(e.kind, 'Singular');
  // Independently: the stepped pose (turned −10° about world y through the tool point), its
  // eight solutions, the one in q's configuration nearest q and the nearest of all.
  const T = rotate(rotY(-10 / DEG), robot.fkine(q));
  const solutions = robot.ikine(T, q);
  const nearest = nearestOf(solutions, q);
  const kept = nearestOf(solutions.filter((s) => s.config === robot.configuration(q)), q);
  assert.ok(Math.abs(nearest.q[4] * DEG + 5) < 1e-9, 'the nearest solution takes J5 to −5°');
  assert.ok(Math.abs(kept.q[4] - q[4]) < 1e-9, 'the kept one leaves J5 at 5°');
  assert.equal(e.jumps.length, 2);
  for (const [k, j] of [[0, 3], [1, 5]]) {
    assert.equal(e.jumps[k].joint, j + 1);
    assert.ok(Math.abs(e.jumps[k].by - (kept.q[j] - q[j])) < 1e-12, `J${j + 1}: ${e.jumps[k].by}`);
    assert.ok(Math.abs(Math.abs(e.jumps[k].by) * DEG - 180) < 1e-7);
  }
  assert.match(e.message, /would turn joint 4 by 180\.00°, joint 6 by -180\.00° at once/);
  assert.doesNotMatch(say(e, 'en'), /without bound/);
});

const LIMIT_Q = [0, -45, 44, 0, 45, 0];
/** The first world step of 10 mm from LIMIT_Q that would take J3 past its limit: [button, delta]. */
function limitStep() {
  const q = LIMIT_Q.map((x) => x / DEG);
  for (const [axis, i] of [['x', 0], ['y', 1], ['z', 2]]) {
    for (const [sign, s] of [['plus', 1], ['minus', -1]]) {
      const delta = [0, 0, 0, 0, 0, 0];
      delta[i] = 0.01 * s;
      const jog = robot.jog(q, delta, 'world');
      if (jog.stoppedBy?.kind === 'OutOfLimits' && jog.stoppedBy.joint === 3) return { button: `#jog-${axis}-${sign}`, q, jog };
    }
  }
  throw new Error('no step takes J3 past 45°');
}

test('a joint-limit stop carries where the joint would go and where it is', () => {
  const { q, jog } = limitStep();
  const e = jog.stoppedBy;
  const kept = nearestOf(robot.ikine(jog.target, q).filter((s) => s.config === robot.configuration(q)), q);
  assert.equal(e.value, kept.q[2]);
  assert.ok(e.value > e.max);
  assert.equal(e.current, q[2]);
  assert.match(say(e, 'en'), /^J3 would reach 45\.\d\d°, beyond its limit 45\.0°; it is at 44\.00°\.$/);
  // A joint vector checked as it is has no current value, and is worded as before.
  let checked;
  try { robot.checkLimits([0, 0, 50 / DEG, 0, 0, 0]); } catch (err) { checked = err; }
  assert.equal(checked.kind, 'OutOfLimits');
  assert.equal('current' in checked, false);
  assert.match(say(checked, 'en'), /^J3 at 50\.00° is outside its limits/);
});

test('out of reach, every report gives the one distance: the workspace\u2019s', () => {
  const q = robot.named('qs');
  const jog = robot.jog(q, [0.01, 0, 0, 0, 0, 0], 'world');
  const e = jog.stoppedBy;
  assert.equal(e.kind, 'Unreachable');
  const d = robot.workspaceDistance(jog.target);
  assert.ok(d > 0);
  assert.equal(e.by, d);
  assert.equal(jog.outsideWorkspace, d);
  let ik;
  try { robot.ikine(jog.target, q); } catch (err) { ik = err; }
  assert.equal(ik.kind, 'Unreachable');
  assert.equal(ik.by, d);
  // The target, 0.85 m out.
  const far = [1, 0, 0, 1.7, 0, 1, 0, 0.2, 0, 0, 1, 0.5, 0, 0, 0, 1];
  try { robot.ikine(far, q); } catch (err) { ik = err; }
  assert.equal(ik.by, robot.workspaceDistance(far));
});

// --- the page ------------------------------------------------------------------------------

const one = (text, re) => (text.match(re) ?? []).length;

test('the jog panel words a singular stop by the joints that would jump (English, Chinese)', async () => {
  for (const lang of ['en', 'zh']) {
    await withPage(`/?q=${SINGULAR_Q.join(',')}&lang=${lang}`, async ({ page }) => {
      const q0 = await page.evaluate(() => Array.from(window.pendant.getQ()));
      await page.locator('#jog-pitch-minus').scrollIntoViewIfNeeded();
      await page.click('#jog-pitch-minus');
      await page.waitForFunction(() => document.querySelector('#jog-reason').textContent !== '');
      const text = await reason(page);
      const want = say(robot.jog(q0, [0, 0, 0, 0, -10 / DEG, 0], 'world').stoppedBy, lang);
      assert.ok(text.endsWith(want), `${text}\n${want}`);
      if (lang === 'en') {
        assert.match(text, /^Jog −pitch stopped\. The wrist singularity \(joints 4 and 6 aligned\) is in the way: to keep the configuration, J4 would jump by 180\.0° and J6 by −180\.0° at once\.$/);
      } else {
        assert.match(text, /J4 将突然转动 180\.0°，J6 将突然转动 −180\.0°。$/);
      }
      assert.doesNotMatch(text, /J5|without bound|无限制/);
      assert.deepEqual(await page.evaluate(() => Array.from(window.pendant.getQ())), q0, 'q unchanged');
    });
  }
});

test('the jog panel says where a joint would go and where it is (English, Chinese)', async () => {
  const { button } = limitStep();
  for (const lang of ['en', 'zh']) {
    await withPage(`/?q=${LIMIT_Q.join(',')}&lang=${lang}`, async ({ page }) => {
      await page.locator(button).scrollIntoViewIfNeeded();
      await page.click(button);
      await page.waitForFunction(() => document.querySelector('#jog-reason').textContent !== '');
      const text = await reason(page);
      // (and, the limit being J3's, the target outside the workspace: its one distance)
      if (lang === 'en') assert.match(text, /stopped\. J3 would reach 45\.\d\d°, beyond its limit 45\.0°; it is at 44\.00°\. The target is outside the workspace by \d\.\d{4} m\.$/);
      else assert.match(text, /J3 将到达 45\.\d\d°，超出其限位 45\.0°；它现在为 44\.00°。 ?目标在工作空间之外 \d\.\d{4} m。$/);
    });
  }
});

test('an out-of-reach jog and the IK panel give one distance, the workspace\u2019s (English, Chinese)', async () => {
  const qs = Array.from(robot.named('qs'), (x) => x * DEG);
  const d = robot.jog(robot.named('qs'), [0.01, 0, 0, 0, 0, 0], 'world').outsideWorkspace;
  const mm = `${(d * 1000).toFixed(1)} mm`;
  for (const lang of ['en', 'zh']) {
    await withPage(`/?q=${qs.join(',')}&lang=${lang}&length=mm`, async ({ page }) => {
      await page.locator('#jog-x-plus').scrollIntoViewIfNeeded();
      await page.click('#jog-x-plus');
      await page.waitForFunction(() => document.querySelector('#jog-reason').textContent !== '');
      const text = await reason(page);
      assert.equal(one(text, /\d+\.\d mm/g), 1, text);
      assert.ok(text.includes(mm), `${text} has ${mm}`);
      if (lang === 'en') assert.match(text, /; it is \d+\.\d mm outside the workspace\.$/);
      else assert.match(text, /，在工作空间之外 \d+\.\d mm。$/);
    });
  }
  // The IK panel: a typed target 1.2 m out along x.
  const T = [1, 0, 0, 1.2, 0, 1, 0, 0, 0, 0, 1, 0.3, 0, 0, 0, 1];
  const far = `${(robot.workspaceDistance(T) * 1000).toFixed(1)} mm`;
  for (const lang of ['en', 'zh']) {
    await withPage(`/?length=mm&lang=${lang}`, async ({ page }) => {
      for (const [id, v] of [['ik-x', '1200'], ['ik-y', '0'], ['ik-z', '300'], ['ik-roll', '0'], ['ik-pitch', '0'], ['ik-yaw', '0']]) {
        await page.locator(`#${id}`).scrollIntoViewIfNeeded();
        await page.fill(`#${id}`, v);
      }
      await page.click('#ik-solve');
      const message = page.locator('#ik-message');
      await message.waitFor({ state: 'visible' });
      const text = await message.textContent();
      assert.equal(one(text, /\d+\.\d mm/g), 1, text);
      assert.ok(text.includes(far), `${text} has ${far}`);
    });
  }
});

test('the program check words TooFast by its peak and the duration to give the move (English, Chinese)', async () => {
  for (const lang of ['en', 'zh']) {
    const link = await packProgram(JSON.stringify(fortyDegrees(2)));
    await withPage(`/?q=${A.join(',')}&lang=${lang}&prog=${link}`, async ({ page }) => {
      await page.locator('#program-speed').scrollIntoViewIfNeeded();
      await page.fill('#program-speed', '30');
      await page.locator('#program-speed').press('Enter');
      await page.click('#program-check');
      const row = page.locator('#move-list .move-row').filter({ hasText: lang === 'en' ? 'peak' : '峰值' });
      await row.waitFor();
      const text = await row.locator('.problem-text').textContent();
      if (lang === 'en') assert.equal(text, 'J1: peak 37.5°/s over the limit 30.0°/s; make this move at least 2.5 s.');
      else assert.equal(text, 'J1：峰值速度 37.5°/s 超过限值 30.0°/s；此运动至少需要 2.5 s。');
    });
  }
  // The move made as long as it says: no warning.
  const link = await packProgram(JSON.stringify(fortyDegrees(2.5)));
  await withPage(`/?q=${A.join(',')}&prog=${link}`, async ({ page }) => {
    await page.locator('#program-speed').scrollIntoViewIfNeeded();
    await page.fill('#program-speed', '30');
    await page.locator('#program-speed').press('Enter');
    await page.click('#program-check');
    await page.waitForFunction(() => !/Checking/.test(document.querySelector('#program-status').textContent)
      && document.querySelector('#move-list .move-row')?.dataset.status);
    const statuses = await page.$$eval('#move-list .move-row', (rows) => rows.map((r) => r.dataset.status));
    assert.ok(statuses.every((s) => s === 'ok'), statuses.join(' '));
  });
});
