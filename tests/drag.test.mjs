// Dragging the arm in the view (issue 10 §1) with real mouse gestures in
// headless Chromium: the tool's x handle 10 cm along x (read on the
// readout), a rotation ring, a link, a drag the arm cannot follow, and
// empty space still orbiting. Where to press comes from the page's own
// grab test (window.pendant.grabAt, the Viewer's hit test); the expected
// poses from the wasm module in Node.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { launchWithOracle, closeOracle, DEG, num, readout, pageRunner } from './support/pendant.mjs';

let browser;
let P;
let robot;
before(async () => ({ browser, P, robot } = await launchWithOracle()));
after(() => closeOracle({ browser, robot }));

const withPage = pageRunner(() => browser, 'drag');
const getQ = (page) => page.evaluate(() => Array.from(window.pendant.getQ()));

/** Canvas points (page px) where a press grabs `want` ({kind, axis?, joint?}), from a scan of the view. */
async function grabPoints(page, want) {
  const box = await page.locator('#view').boundingBox();
  const pts = await page.evaluate((w) => {
    // Around the drawn arm only (the handles and rings stick out of it by less than 60 px).
    const b = window.pendant.armBounds();
    const out = [];
    const [x0, x1] = [Math.max(0, b.x - 60), Math.min(b.canvasWidth, b.x + b.width + 60)];
    const [y0, y1] = [Math.max(0, b.y - 60), Math.min(b.canvasHeight, b.y + b.height + 60)];
    for (let y = y0; y < y1; y += 3) {
      for (let x = x0; x < x1; x += 3) {
        const g = window.pendant.grabAt(x, y);
        if (g && g.kind === w.kind && (w.axis === undefined || g.axis === w.axis) && (w.joint === undefined || g.joint === w.joint)) out.push([x, y]);
      }
    }
    return out;
  }, want);
  return pts.map(([x, y]) => ({ x: box.x + x, y: box.y + y }));
}
const centroid = (pts) => ({ x: pts.reduce((s, p) => s + p.x, 0) / pts.length, y: pts.reduce((s, p) => s + p.y, 0) / pts.length });

test('drag the tool’s x handle 10 cm along x: the readout’s x grows by 0.1 m, y, z and the orientation stay', async () => {
  await withPage('/', async ({ page }) => {
    await page.locator('#view').scrollIntoViewIfNeeded();
    const q0 = await getQ(page);
    const T0 = robot.fkine(q0);
    assert.ok(Math.abs(T0[0] - 1) < 1e-12, 'at qA the tool x axis is the world x axis');
    const tool = centroid(await grabPoints(page, { kind: 'tool' }));
    const handle = await grabPoints(page, { kind: 'axis', axis: 0 });
    assert.ok(handle.length > 3, 'the x handle is under the mouse somewhere');
    // Press on the handle point farthest from the tool origin, then move outwards along it.
    const far = handle.reduce((a, b) => (Math.hypot(b.x - tool.x, b.y - tool.y) > Math.hypot(a.x - tool.x, a.y - tool.y) ? b : a));
    const dir = { x: far.x - tool.x, y: far.y - tool.y };
    const n = Math.hypot(dir.x, dir.y);
    await page.mouse.move(far.x, far.y);
    await page.mouse.down();
    let x = num((await readout(page)).xyz[0]);
    const x0 = x;
    let k = 0;
    while (x < x0 + 0.1 && k < 400) {
      k += 1;
      await page.mouse.move(far.x + (dir.x / n) * k, far.y + (dir.y / n) * k);
      x = num((await readout(page)).xyz[0]);
    }
    await page.mouse.up();
    assert.ok(x >= x0 + 0.1 && x <= x0 + 0.1 + 0.01, `readout x ${x0} → ${x} after ${k} px`);
    const q = await getQ(page);
    const T = robot.fkine(q);
    assert.ok(Math.abs(T[3] - T0[3] - (x - x0)) < 6e-5, 'the readout shows the pose');
    for (const i of [7, 11]) assert.ok(Math.abs(T[i] - T0[i]) < 1e-9, `y and z kept: ${T[i]} vs ${T0[i]}`);
    for (const i of [0, 1, 2, 4, 5, 6, 8, 9, 10]) assert.ok(Math.abs(T[i] - T0[i]) < 1e-9, 'orientation kept');
    assert.equal(robot.configuration(q), robot.configuration(q0), 'the same configuration');
    assert.equal(await page.locator('#drag-reason').isVisible(), false);
    await page.screenshot({ path: 'tests/screenshots/drag-x.png' });
  });
});

test('a rotation ring turns the tool about its origin; a link turns its joint; empty space orbits', async () => {
  await withPage('/?q=20,-40,-40,10,30,20', async ({ page }) => {
    await page.locator('#view').scrollIntoViewIfNeeded();
    const q0 = await getQ(page);
    const T0 = robot.fkine(q0);
    const tool = centroid(await grabPoints(page, { kind: 'tool' }));
    const ring = await grabPoints(page, { kind: 'ring', axis: 2 });
    assert.ok(ring.length > 3, 'the z ring is under the mouse somewhere');
    const start = ring[0];
    // Turn about the tool origin's screen point by ~20°.
    const r = Math.hypot(start.x - tool.x, start.y - tool.y);
    const a0 = Math.atan2(start.y - tool.y, start.x - tool.x);
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    for (let s = 1; s <= 10; s++) {
      const a = a0 - (s * 2 * Math.PI) / 180;
      await page.mouse.move(tool.x + r * Math.cos(a), tool.y + r * Math.sin(a));
    }
    await page.mouse.up();
    const q1 = await getQ(page);
    const T1 = robot.fkine(q1);
    for (const i of [3, 7, 11]) assert.ok(Math.abs(T1[i] - T0[i]) < 1e-9, 'the tool origin stays');
    const d = P.poseDistance(T0, T1);
    assert.ok(d.ang > 10 / DEG && d.ang < 30 / DEG, `turned ${d.ang * DEG}°`);
    // The tool z axis is the axis of the turn: it stays.
    for (const i of [2, 6, 10]) assert.ok(Math.abs(T1[i] - T0[i]) < 1e-9, 'about tool z');

    // The upper arm (link 2): only J2 turns.
    const link = centroid(await grabPoints(page, { kind: 'link', joint: 2 }));
    await page.mouse.move(link.x, link.y);
    await page.mouse.down();
    await page.mouse.move(link.x + 15, link.y + 25, { steps: 5 });
    await page.mouse.up();
    const q2 = await getQ(page);
    assert.ok(Math.abs(q2[1] - q1[1]) > 0.01, `J2 turned: ${q1[1]} → ${q2[1]}`);
    for (const i of [0, 2, 3, 4, 5]) assert.equal(q2[i], q1[i], `J${i + 1} did not move`);

    // Empty space: the camera orbits, the arm stays.
    const box = await page.locator('#view').boundingBox();
    const before = await page.locator('#view').screenshot();
    await page.mouse.move(box.x + 20, box.y + 20);
    await page.mouse.down();
    await page.mouse.move(box.x + 80, box.y + 30, { steps: 5 });
    await page.mouse.up();
    assert.deepEqual(await getQ(page), q2);
    assert.notDeepEqual(await page.locator('#view').screenshot(), before, 'the view orbited');
  });
});

test('a drag the arm cannot follow stops with the reason over the view', async () => {
  await withPage('/?q=0,-90,0,0,0,0', async ({ page }) => {
    // J2 at −90°, J3 at 0: the arm stretched up, at the edge of its reach.
    await page.locator('#view').scrollIntoViewIfNeeded();
    const tool = centroid(await grabPoints(page, { kind: 'tool' }));
    await page.mouse.move(tool.x, tool.y);
    await page.mouse.down();
    await page.mouse.move(tool.x, tool.y - 200, { steps: 20 }); // up, out of reach
    await page.mouse.up();
    const reason = page.locator('#drag-reason');
    assert.equal(await reason.isVisible(), true);
    assert.match(await reason.textContent(), /^Drag stopped: The target is out of reach: [^.]*; it is \d\.\d{4} m outside the workspace\.$/);
    const q = await getQ(page);
    assert.ok(robot.withinLimits(q));
  });
});
