// The monkey test on the embed: STEPS random real gestures a page (see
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

test(`monkey: ${STEPS} random gestures on the embed in English`, () => monkey(oracle, '/?embed=1&lang=en', 2));
test(`monkey: ${STEPS} random gestures on the embed in Chinese with every panel`, () =>
  monkey(oracle, '/?embed=1&lang=zh&panels=view,joints,readout,jog,ik,program,plots,exercise', 3));
