// A module worker that checks and plans long programs off the page's thread
// (programRun.js sends it the ones whose samples would block the page), with
// its own instance of the page's wasm module, loaded from the page's own
// files (so the page's CSP, script-src 'self' 'wasm-unsafe-eval', covers it).
//
// Message in: {id, model (the robot's model JSON, robot.toJson()), program,
// options {dt, qdmax}, here (the arm's joints, for the approach)}. Message out: {id, ...checkAndPlan's result}, its
// typed arrays transferred. A worker that cannot load its module answers
// {id, failed: message}; the page then checks in place.

import init, { Robot } from '../pkg/puma560.js';
import { checkAndPlan, buffersOf } from './check.js';

const loaded = init();
let model = null; // the JSON text `robot` was made from
let robot = null;

self.addEventListener('message', async ({ data }) => {
  const { id } = data;
  try {
    await loaded;
    if (data.model !== model) {
      robot?.free();
      robot = null;
      robot = Robot.fromJson(data.model);
      model = data.model;
    }
  } catch (e) {
    model = null;
    self.postMessage({ id, failed: String(e) });
    return;
  }
  const out = checkAndPlan(robot, data.program, data.options, data.here);
  self.postMessage({ id, ...out }, buffersOf(out));
});
