// The Viewer in a real Chromium: hostile arguments to its methods leave it
// (and the module) healthy, as tests/js-api.test.mjs shows for Robot in Node.

import { test, after, before } from 'node:test';
import assert from 'node:assert/strict';

import { launchBrowser, openPage } from './support/browser.mjs';
import { ready } from './support/pendant.mjs';

let browser;
before(async () => {
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

test('a Viewer survives throwing, detached and wrong-typed arguments, and a freed robot is a Freed error', async () => {
  const { page, context, errors } = await openPage(browser, '/');
  await ready(page, errors);
  const result = await page.evaluate(async () => {
    const api = await import('./pkg/puma560.js');
    const canvas = document.createElement('canvas');
    canvas.width = 200;
    canvas.height = 150;
    document.body.append(canvas);
    const robot = api.Robot.puma560();
    const viewer = new api.Viewer(canvas, 1);
    const kinds = new Set();
    const bad = () => {
      const a = [0, 0, 0, 0, 0, 0];
      Object.defineProperty(a, 3, { get() { throw new Error('x'); } });
      return a;
    };
    const detached = () => {
      const a = new Float64Array(6);
      structuredClone(a.buffer, { transfer: [a.buffer] });
      return a;
    };
    const attempt = (f) => {
      try {
        f();
        return 'ok';
      } catch (e) {
        kinds.add(e.kind ?? `no kind: ${e.message}`);
        return e.kind;
      }
    };
    // Each call's outcome, by name: every one must be refused with its kind.
    const got = {};
    const each = (name, f) => { const k = attempt(f); got[name] = got[name] === undefined || got[name] === k ? k : 'mixed'; };
    for (let i = 0; i < 3000; i++) {
      each('setPose throwing', () => viewer.setPose(robot, bad()));
      each('setPose detached', () => viewer.setPose(robot, detached()));
      each('setTrail throwing', () => viewer.setTrail(bad()));
      each('setGhost detached', () => viewer.setGhost(detached()));
    }
    each('setVisible 5', () => viewer.setVisible(5, true));
    each('setVisible "yes"', () => viewer.setVisible('trail', 'yes'));
    each('setSingularityNames 5', () => viewer.setSingularityNames('wrist', 5, 'shoulder'));
    each('setPose {}', () => viewer.setPose({}, [0, 0, 0, 0, 0, 0]));
    each('new Viewer({})', () => new api.Viewer({}, 1));
    // Wrong-typed gestures and sizes are ignored, and change nothing.
    viewer.setPose(robot, robot.named('qB'));
    viewer.draw();
    const clean = !viewer.needsRedraw();
    each('orbit', () => viewer.orbit('a', Symbol('b')));
    each('zoom', () => viewer.zoom(10n));
    each('resize', () => viewer.resize(NaN, {}, undefined));
    const unchanged = !viewer.needsRedraw();
    const other = api.Robot.puma560();
    other.free();
    const freed = attempt(() => viewer.setPose(other, [0, 0, 0, 0, 0, 0]));
    viewer.setPose(robot, robot.named('qA'));
    const drew = viewer.draw();
    viewer.free();
    robot.free();
    return { kinds: [...kinds].sort(), got, freed, drew, unchanged, clean };
  });
  assert.deepEqual(result.kinds, ['Freed', 'Unreadable', 'WrongThis', 'WrongType']);
  assert.deepEqual(result.got, {
    'setPose throwing': 'Unreadable',
    'setPose detached': 'Unreadable',
    'setTrail throwing': 'Unreadable',
    'setGhost detached': 'Unreadable',
    'setVisible 5': 'WrongType',
    'setVisible "yes"': 'WrongType',
    'setSingularityNames 5': 'WrongType',
    'setPose {}': 'WrongThis',
    'new Viewer({})': 'WrongType',
    orbit: 'ok',
    zoom: 'ok',
    resize: 'ok',
  });
  assert.equal(result.clean, true, 'drawn: nothing left to redraw');
  assert.equal(result.unchanged, true, 'ignored gestures do not change the view');
  assert.equal(result.freed, 'Freed');
  assert.equal(result.drew, true, 'the viewer still draws');
  assert.deepEqual(errors, []);
  await context.close();
});
