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
    each('markFrames "x"', () => viewer.markFrames('x'));
    each('markFrames [7]', () => viewer.markFrames([7]));
    each('markFrames [1.5]', () => viewer.markFrames([1.5]));
    each('markFrames [NaN]', () => viewer.markFrames([NaN]));
    each('markFrames ×14', () => viewer.markFrames(new Array(14).fill(1)));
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
  assert.deepEqual(result.kinds, ['BadJointIndex', 'Freed', 'Unreadable', 'WrongLength', 'WrongThis', 'WrongType']);
  assert.deepEqual(result.got, {
    'setPose throwing': 'Unreadable',
    'setPose detached': 'Unreadable',
    'setTrail throwing': 'Unreadable',
    'setGhost detached': 'Unreadable',
    'setVisible 5': 'WrongType',
    'setVisible "yes"': 'WrongType',
    'markFrames "x"': 'WrongType',
    'markFrames [7]': 'BadJointIndex',
    'markFrames [1.5]': 'BadJointIndex',
    'markFrames [NaN]': 'BadJointIndex',
    'markFrames ×14': 'WrongLength',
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

test('every Viewer method returns finite values or a kinded Error, whatever the numbers or the receiver', async () => {
  const { page, context, errors } = await openPage(browser, '/');
  await ready(page, errors);
  const result = await page.evaluate(async () => {
    const api = await import('./pkg/puma560.js');
    const canvas = document.createElement('canvas');
    canvas.style.width = '200px';
    canvas.style.height = '150px';
    document.body.append(canvas);
    const robot = api.Robot.puma560();
    const viewer = new api.Viewer(canvas, 1);
    viewer.setPose(robot, robot.named('qn'));
    viewer.draw();
    const bad = [];
    const finite = (value, what) => {
      const walk = (v, path) => {
        if (typeof v === 'number') {
          if (!Number.isFinite(v)) bad.push(`${what}${path} = ${v}`);
        } else if (v && typeof v === 'object') {
          for (const [k, x] of Object.entries(v)) walk(x, `${path}.${k}`);
        }
      };
      walk(value, '');
    };
    const huge = [1e308, -1e308, 1e300, 1e20, -1e20, 5e-324, Number.MAX_VALUE];
    // Once d = [NaN, NaN, NaN].
    for (const kind of ['axis', 'ring', 'tool', 'link']) {
      for (const index of [0, 1, 2, 3]) {
        for (const h of huge) {
          finite(viewer.dragStep(kind, index, 200, 150, h, h), `dragStep ${kind} ${index} ${h}`);
          finite(viewer.dragStep(kind, index, h, 0, 100, 75), `dragStep ${kind} ${index} from ${h}`);
        }
      }
    }
    for (const h of huge) finite(viewer.grabAt(h, h), `grabAt ${h}`);
    // Once width Infinity.
    viewer.zoom(1e308);
    viewer.pan(1e308, 0);
    viewer.draw();
    const panned = viewer.armBounds();
    finite(panned, 'armBounds after zoom(1e308) and pan(1e308, 0)');
    for (const h of huge) {
      viewer.pan(h, -h);
      viewer.zoom(h);
      viewer.zoom(1 / h);
      viewer.orbit(h, h);
      viewer.draw();
      finite(viewer.armBounds(), `armBounds after ${h}`);
      finite(viewer.dragStep('tool', 0, 100, 75, 120, 80), `dragStep after ${h}`);
    }
    viewer.resetView();
    viewer.draw();
    const reset = viewer.armBounds();
    finite(reset, 'armBounds after resetView');
    // Hostile receivers and arguments: kinded errors only.
    const kinds = {};
    const attempt = (name, f) => {
      try {
        f();
        kinds[name] = 'ok';
      } catch (e) {
        kinds[name] = typeof e?.kind === 'string' ? e.kind : `no kind: ${e}`;
      }
    };
    const hostile = new Proxy({}, { getPrototypeOf() { throw new Error('no prototype'); } });
    attempt('zoom on a hostile this', () => api.Viewer.prototype.zoom.call(hostile, 2));
    attempt('armBounds on a hostile this', () => api.Viewer.prototype.armBounds.call(hostile));
    attempt('setPose with a hostile robot', () => viewer.setPose(hostile, robot.named('qn')));
    attempt('setGhostArms with a hostile list', () => viewer.setGhostArms(robot, hostile));
    attempt('setGhostArms with a hostile entry', () => viewer.setGhostArms(robot, [hostile]));
    attempt('setTrail with a hostile list', () => viewer.setTrail(hostile));
    attempt('new Viewer(a proxy of a canvas)', () => new api.Viewer(new Proxy(canvas, {}), 1));
    attempt('new Viewer(a hostile proxy)', () => new api.Viewer(hostile, 1));
    viewer.free();
    robot.free();
    return { bad, kinds, panned: panned !== undefined, reset };
  });
  assert.deepEqual(result.bad, []);
  assert.deepEqual(result.kinds, {
    'zoom on a hostile this': 'WrongThis',
    'armBounds on a hostile this': 'WrongThis',
    'setPose with a hostile robot': 'WrongThis',
    'setGhostArms with a hostile list': 'WrongType',
    'setGhostArms with a hostile entry': 'WrongType',
    'setTrail with a hostile list': 'WrongType',
    'new Viewer(a proxy of a canvas)': 'WrongType',
    'new Viewer(a hostile proxy)': 'WrongType',
  });
  assert.ok(result.reset && result.reset.width > 10, 'the reset view frames the arm again');
  assert.deepEqual(errors, []);
  await context.close();
});
