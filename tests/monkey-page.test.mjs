// The monkey test on the full page: STEPS random real gestures a page (see
// support/monkey.mjs), in English and Chinese — no uncaught error, no console
// error, the joints inside their limits throughout.

import { test, before, after } from 'node:test';

import { launchWithOracle, closeOracle } from './support/pendant.mjs';
import { monkey, STEPS } from './support/monkey.mjs';

let oracle = {};
before(async () => {
  oracle = await launchWithOracle();
});
after(() => closeOracle(oracle));

test(`monkey: ${STEPS} random gestures on the full page in English`, () => monkey(oracle, '/?lang=en', 0));
test(`monkey: ${STEPS} random gestures on the full page in Chinese`, () => monkey(oracle, '/?lang=zh', 1));
