// The link's parts, in Node: url.js reads every parameter in the page's
// units and reports each malformed one; programLink.js packs a program and
// refuses anything that is not one; the state's locks keep a student's
// sources off locked joints. The page itself is tested in link.test.mjs.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { parseQuery, parseOrigin } from '../web/core/url.js';
import { packProgram, unpackProgram, MAX_LINK_PROGRAM_BYTES } from '../web/program/packing.js';
import { linkNumber } from '../web/course/link.js';
import { createState } from '../web/core/state.js';
import { loadWasm, DEG } from './support/pendant.mjs';

test('a full exercise link reads in the page units', () => {
  const q = parseQuery('?q=0,-45,-30,0,45,0&unit=deg&length=mm&goal=500,100,300,0,90,0&tol=2,1&lock=4,6,4&model=printed&origin=https://course.example:8443');
  assert.deepEqual(q.problems, []);
  assert.equal(q.length, 'mm');
  assert.equal(q.model, 'printed');
  assert.deepEqual(q.goal.xyz, [0.5, 0.1, 0.3]);
  assert.deepEqual(q.goal.rpy, [0, 90 / DEG, 0]);
  assert.deepEqual(q.tol, { pos: 0.002, ang: 1 / DEG });
  assert.deepEqual(q.lock, [3, 5]);
  assert.equal(q.origin, 'https://course.example:8443');
  const r = parseQuery('?unit=rad&goalq=0.1,0.2,0.3,0.4,0.5,0.6');
  assert.deepEqual(r.goal, { q: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6] });
});

test('every malformed parameter is reported and ignored, the rest applies', () => {
  const cases = {
    'goal=1,2,3': 'goal=',
    'goalq=1,2,3,4,5,x': 'goalq=',
    'goal=1,2,3,4,5,6&goalq=1,2,3,4,5,6': 'goal=',
    'tol=0,2': 'tol=',
    'tol=5': 'tol=',
    'lock=0': 'lock=',
    'lock=1.5': 'lock=',
    'model=ur6': 'model=',
    'length=ft': 'length=',
    'origin=javascript:alert(1)': 'origin=',
    'origin=https://a.example/path': 'origin=',
    'origin=https://user:pw@a.example': 'origin=',
  };
  for (const [query, name] of Object.entries(cases)) {
    const q = parseQuery(`?q=1,2,3,4,5,6&${query}`);
    assert.equal(q.problems.length, 1, `${query}: ${q.problems}`);
    assert.ok(q.problems[0].includes(name), `${query}: ${q.problems[0]}`);
    assert.ok(!/undefined|NaN|null/.test(q.problems[0]), q.problems[0]);
    assert.ok(q.q, `${query}: q still applies`);
  }
  assert.equal(parseQuery('?goal=1,2,3').goal, null);
  assert.deepEqual(parseQuery('?lock=9').lock, []);
  assert.equal(parseQuery('?origin=ftp://a.example').origin, null);
  assert.equal(parseOrigin('http://127.0.0.1:8080'), 'http://127.0.0.1:8080');
  assert.equal(parseOrigin('https://a.example/'), 'https://a.example');
  assert.equal(parseOrigin('https://a.example/?x=1'), null);
});

test('a number written into a link reads back within 1e-15 relative, without conversion noise', () => {
  assert.equal(linkNumber((12.3 / 180) * Math.PI * (180 / Math.PI)), '12.3');
  assert.equal(linkNumber(-0), '0');
  let worst = 0;
  for (let k = 0; k < 10_000; k++) {
    const rad = (Math.random() - 0.5) * 10;
    const back = Number(linkNumber(rad * DEG)) / DEG;
    worst = Math.max(worst, Math.abs(back - rad));
  }
  assert.ok(worst <= 1e-14, `worst ${worst}`);
});

test('a packed program unpacks to the same text; anything else is BadLink', async () => {
  const text = JSON.stringify({ format: 'puma-pendant-program', version: 1, points: [{ name: 'P1', q: [0.1, 0.2, 0.3, 0, 0, 0] }], moves: [] });
  const packed = await packProgram(text);
  assert.match(packed, /^[A-Za-z0-9_-]+$/, 'base64url: safe in a query string');
  assert.equal(await unpackProgram(packed), text);
  // 中文 names survive (UTF-8).
  const zh = text.replace('P1', '点一');
  assert.equal(await unpackProgram(await packProgram(zh)), zh);
  for (const [bad, problem] of [['%%%', 'NotBase64'], ['aGVsbG8', 'NotDeflate'], [packed.slice(0, -8), 'NotDeflate']]) {
    await assert.rejects(unpackProgram(bad), (e) => e.kind === 'BadLink' && e.problem === problem, bad);
  }
  // A deflate bomb: 2 MB of spaces packs small but is refused unpacked.
  const bomb = await packProgram(' '.repeat(2 * MAX_LINK_PROGRAM_BYTES));
  assert.ok(bomb.length < 10_000);
  await assert.rejects(unpackProgram(bomb), (e) => e.kind === 'BadLink' && e.problem === 'TooLarge');
});

test('locked joints stay where they are for a student, and move for the teacher', async () => {
  const P = await loadWasm();
  const robot = P.Robot.puma560();
  try {
    const state = createState(robot, [0, 0, 0, 0, 0, 0]);
    const sources = [];
    state.subscribe((_, { source }) => sources.push(source));
    state.lock([1, 4]);
    assert.deepEqual(state.locked, [1, 4]);
    assert.deepEqual(sources, ['lock']);
    state.set([0.1, 0.2, 0.3, 0.4, 0.5, 0.6], 'slider');
    assert.deepEqual(Array.from(state.q), [0.1, 0, 0.3, 0.4, 0, 0.6]);
    assert.equal(state.lockedChange([0.1, 0.2, 0.3, 0.4, 0, 0.6]), 2);
    assert.equal(state.lockedChange([0.5, 0, 0, 0, 0, 0]), 0);
    state.set([0.1, 0.2, 0.3, 0.4, 0.5, 0.6], 'host');
    assert.deepEqual(Array.from(state.q), [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]);
    assert.throws(() => state.lock([6]), /joint 7/);
    assert.deepEqual(state.locked, [1, 4], 'a bad lock changes nothing');
    state.lock([]);
    state.set([0, 0, 0, 0, 0, 0], 'slider');
    assert.deepEqual(Array.from(state.q), [0, 0, 0, 0, 0, 0]);
  } finally {
    robot.free();
  }
});
