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
    for (let i = 0; i < 3000; i++) {
      attempt(() => viewer.setPose(robot, bad()));
      attempt(() => viewer.setPose(robot, detached()));
      attempt(() => viewer.setTrail(bad()));
      attempt(() => viewer.setGhost(detached()));
    }
    attempt(() => viewer.setVisible(5, true));
    attempt(() => viewer.setVisible('trail', 'yes'));
    attempt(() => viewer.setPose({}, [0, 0, 0, 0, 0, 0]));
    attempt(() => new api.Viewer({}, 1));
    viewer.orbit('a', Symbol('b'));
    viewer.zoom(10n);
    viewer.resize(NaN, {}, undefined);
    const other = api.Robot.puma560();
    other.free();
    const freed = attempt(() => viewer.setPose(other, [0, 0, 0, 0, 0, 0]));
    viewer.setPose(robot, robot.named('qB'));
    const drew = viewer.draw();
    viewer.free();
    robot.free();
    return { kinds: [...kinds].sort(), freed, drew };
  });
  assert.deepEqual(result.kinds, ['Freed', 'Unreadable', 'WrongThis', 'WrongType']);
  assert.equal(result.freed, 'Freed');
  assert.equal(result.drew, true, 'the viewer still draws');
  assert.deepEqual(errors, []);
  await context.close();
});
