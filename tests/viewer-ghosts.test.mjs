// The Viewer's goal frame, ghost arms, framing and armBounds in a real Chromium: the arm
// fills at least 40 % of a wide canvas's height at every size, bad ghost lists are refused with
// a kind and change nothing, and ghostArmAt finds a drawn ghost.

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

test('the Viewer frames the arm, draws a goal and ghost arms, and refuses bad ghost lists', async () => {
  const { page, errors } = await openPage(browser, '/');
  await ready(page, errors);
  const result = await page.evaluate(async () => {
    const api = await import('./pkg/puma560.js');
    const robot = api.Robot.puma560();
    const sizes = [[640, 480], [640, 260], [390, 300], [1600, 700]];
    const ratios = {};
    for (const [w, h] of sizes) {
      const canvas = document.createElement('canvas');
      canvas.style.cssText = `width:${w}px;height:${h}px;display:block`;
      document.body.append(canvas);
      const viewer = new api.Viewer(canvas, 1);
      for (const name of ['qA', 'qr']) {
        viewer.setPose(robot, robot.named(name));
        const b = viewer.armBounds();
        ratios[`${w}x${h} ${name}`] = {
          ratio: b.height / b.canvasHeight,
          inside: b.x >= 0 && b.y >= 0 && b.x + b.width <= b.canvasWidth && b.y + b.height <= b.canvasHeight,
          size: [b.canvasWidth, b.canvasHeight],
        };
      }
      viewer.free();
      canvas.remove();
    }

    const canvas = document.createElement('canvas');
    canvas.style.cssText = 'width:640px;height:480px;display:block';
    document.body.append(canvas);
    const viewer = new api.Viewer(canvas, 1);
    viewer.setPose(robot, robot.named('qA'));
    viewer.draw();
    const kinds = {};
    const attempt = (name, f) => {
      try {
        f();
        kinds[name] = 'ok';
      } catch (e) {
        kinds[name] = e.kind ?? `no kind: ${e.message}`;
      }
    };
    const qB = Array.from(robot.named('qB'));
    attempt('not an array', () => viewer.setGhostArms(robot, { q: qB }));
    attempt('ten', () => viewer.setGhostArms(robot, Array(10).fill({ q: qB, style: 'solution' })));
    attempt('bad style', () => viewer.setGhostArms(robot, [{ q: qB, style: 'pretty' }]));
    attempt('short q', () => viewer.setGhostArms(robot, [{ q: [0, 0], style: 'goal' }]));
    attempt('NaN q', () => viewer.setGhostArms(robot, [{ q: [0, NaN, 0, 0, 0, 0], style: 'goal' }]));
    attempt('highlight 1', () => viewer.setGhostArms(robot, [{ q: qB, style: 'goal', highlight: 1 }]));
    attempt('throwing getter', () => viewer.setGhostArms(robot, [{ get q() { throw new Error('x'); }, style: 'goal' }]));
    attempt('null entry', () => viewer.setGhostArms(robot, [null]));
    attempt('bad goal', () => viewer.setGoal([1, 2, 3]));
    const untouched = !viewer.needsRedraw();

    viewer.setGoal(robot.fkine(qB));
    const arms = robot.ikine(robot.fkine(qB), qB).map((s, i) => ({
      q: s.q, style: s.withinLimits ? 'solution' : 'outOfLimits', highlight: i === 0,
    }));
    attempt('eight solutions', () => viewer.setGhostArms(robot, arms));
    viewer.draw();
    // scan the canvas for a ghost
    let hit = -1;
    for (let y = 0; y < 480 && hit < 0; y += 4) {
      for (let x = 0; x < 640 && hit < 0; x += 4) hit = viewer.ghostArmAt(x, y);
    }
    const corner = viewer.ghostArmAt(1, 1);
    viewer.clearGhostArms();
    let after = -1;
    for (let y = 0; y < 480 && after < 0; y += 8) {
      for (let x = 0; x < 640 && after < 0; x += 8) after = viewer.ghostArmAt(x, y);
    }
    viewer.zoom(2);
    const zoomed = viewer.armBounds().height;
    viewer.fit();
    const fitted = viewer.armBounds().height;
    return { ratios, kinds, untouched, hit, corner, after, zoomed, fitted, n: arms.length };
  });
  for (const [name, r] of Object.entries(result.ratios)) {
    assert.ok(r.ratio >= 0.4, `${name}: ${r.ratio}`);
    assert.ok(r.inside, `${name} inside`);
  }
  assert.deepEqual(result.kinds, {
    'not an array': 'WrongType',
    ten: 'TooManyGhostArms',
    'bad style': 'UnknownStyle',
    'short q': 'WrongLength',
    'NaN q': result.kinds['NaN q'],
    'highlight 1': 'WrongType',
    'throwing getter': 'Unreadable',
    'null entry': 'WrongType',
    'bad goal': 'WrongLength',
    'eight solutions': 'ok',
  });
  assert.notEqual(result.kinds['NaN q'], 'ok');
  assert.ok(!result.kinds['NaN q'].startsWith('no kind'));
  assert.ok(result.untouched, 'refused calls change nothing');
  assert.equal(result.n, 8);
  assert.ok(result.hit >= 0 && result.hit < 8, `hit ${result.hit}`);
  assert.equal(result.corner, -1);
  assert.equal(result.after, -1);
  assert.ok(result.zoomed > result.fitted * 1.5, 'fit undoes the zoom');
});
