// The monkey test on the full page in radians and millimetres: STEPS random real gestures (see
// support/monkey.mjs) — no uncaught error, no console error, the joints
// inside their limits throughout. One page a file, so each file stays well
// inside the browser step's per-file timeout.

import { test, before, after } from 'node:test';

import { launchWithOracle, closeOracle } from './support/pendant.mjs';
import { monkey, STEPS } from './support/monkey.mjs';

let oracle = {};
before(async () => {
  oracle = await launchWithOracle();
});
after(() => closeOracle(oracle));

test(`monkey: ${STEPS} random gestures on the full page in radians and millimetres`, () => monkey(oracle, '/?lang=en&unit=rad&length=mm', 4));
