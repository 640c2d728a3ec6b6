// The monkey tests' gestures (tests/monkey-*.test.mjs): thousands of random real gestures — clicks, keys, slider
// and canvas drags, text typed into every field, unit and language switches,
// panel toggles — on the full page and the embed, in English and Chinese, in
// Chromium. Through all of it: no uncaught error, no console error, and the
// joints always inside their limits.
//
// The gestures come from a seeded generator (MONKEY_SEED to replay one run,
// MONKEY_STEPS for a longer one); a failure prints the seed and the last
// gestures, so it can be replayed exactly.

import assert from 'node:assert/strict';

import { openPage } from './browser.mjs';
import { ready } from './pendant.mjs';

/** Gestures per page (MONKEY_STEPS to change). */
export const STEPS = Number(process.env.MONKEY_STEPS) || 350;
const SEED = Number(process.env.MONKEY_SEED) || 20261221;

/** SplitMix32-style generator: the same gestures for the same seed. */
function generator(seed) {
  let s = seed >>> 0;
  const next = () => {
    s = (s + 0x9e3779b9) >>> 0;
    let z = s;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b) >>> 0;
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35) >>> 0;
    return ((z ^ (z >>> 16)) >>> 0) / 2 ** 32;
  };
  return {
    next,
    int: (n) => Math.floor(next() * n),
    pick: (list) => list[Math.floor(next() * list.length)],
  };
}

/** Text a student (or a cat on the keyboard) might type into a field. */
const TEXTS = [
  '0', '1', '-1', '45', '-225', '1e3', '-1e308', '1e309', 'NaN', 'Infinity', '0.5', '3,5', '１２', '٣', '',
  ' ', 'abc', '1 2 3', '[1 0 0 0.3; 0 1 0 0.1; 0 0 1 0.2; 0 0 0 1]', '2 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1',
  '0.001', '3600', '3601', '\u2212 12', '<b>x</b>', '"); alert(1); //', '\uD800', '😀', 'P1', 'here',
];
const KEYS = [
  'ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight', 'PageUp', 'PageDown', 'Home', 'End', 'Enter', 'Escape',
  'Tab', 'Shift+Tab', 'Space', 'q', 'a', 'w', 's', 'e', 'd', 'r', 'f', 't', 'g', 'y', 'h', 'Delete', 'Backspace',
];

/** Everything a gesture may touch. */
const CONTROLS = 'button, input, select, textarea, summary, label[for], canvas, [tabindex]';

/**
 * The page's visible, enabled controls, each as a selector-free handle: an
 * index into the list the page computes, with its kind and centre.
 */
function controls(page) {
  return page.evaluate((q) => {
    const out = [];
    const all = document.querySelectorAll(q);
    for (const [i, el] of all.entries()) {
      if (el.disabled || el.closest('[hidden]') || el.closest('[inert]')) continue;
      const r = el.getBoundingClientRect();
      if (r.width < 2 || r.height < 2 || r.bottom < 0 || r.right < 0) continue;
      if (r.top > innerHeight * 3) continue; // far below: the monkey scrolls there by focusing
      const style = getComputedStyle(el);
      if (style.visibility === 'hidden' || style.display === 'none') continue;
      let kind = el.tagName.toLowerCase();
      if (kind === 'input') kind = el.type;
      // Never leave the page: no downloads of the exports, no file dialogs.
      if (kind === 'file' || el.download || el.dataset.noMonkey !== undefined) continue;
      out.push({ i, kind, id: el.id, x: r.left + r.width / 2, y: r.top + r.height / 2, w: r.width, h: r.height });
    }
    return out;
  }, CONTROLS);
}

/**
 * Does `op` in the page to the control at index `i` of the same query (no
 * eval: the page's CSP forbids it): focus, scroll (returning its box), or
 * count its options.
 */
const onControl = (page, i, op) =>
  page.evaluate(
    ([i, op, q]) => {
      const el = document.querySelectorAll(q)[i];
      if (!el) return null;
      const box = () => {
        const r = el.getBoundingClientRect();
        return { x: r.left, y: r.top, w: r.width, h: r.height };
      };
      switch (op) {
        case 'focus':
          el.focus();
          el.select?.();
          return true;
        case 'scroll':
          el.scrollIntoView({ block: 'nearest' });
          return box();
        case 'options':
          return el.options?.length ?? 0;
        default:
          return null;
      }
    },
    [i, op, CONTROLS],
  );

/** One random gesture on the page; returns a line for the log. */
async function gesture(page, rng) {
  const list = await controls(page);
  if (list.length === 0) return 'nothing to touch';
  const c = rng.pick(list);
  const what = `${c.kind}#${c.id || c.i}`;
  const roll = rng.next();
  switch (c.kind) {
    case 'range': {
      // A real drag of the slider's thumb region, or keys on it.
      if (roll < 0.6) {
        const box = await onControl(page, c.i, 'scroll');
        if (!box) return `gone ${what}`;
        const y = box.y + box.h / 2;
        const x0 = box.x + rng.next() * box.w;
        const x1 = box.x + rng.next() * box.w;
        await page.mouse.move(x0, y);
        await page.mouse.down();
        for (let k = 1; k <= 5; k++) await page.mouse.move(x0 + ((x1 - x0) * k) / 5, y);
        await page.mouse.up();
        return `drag ${what}`;
      }
      await onControl(page, c.i, 'focus');
      const key = rng.pick(KEYS.slice(0, 8));
      await page.keyboard.press(key);
      return `${key} on ${what}`;
    }
    case 'text':
    case 'textarea':
    case 'number': {
      await onControl(page, c.i, 'focus');
      const text = rng.pick(TEXTS);
      await page.keyboard.press('Control+A');
      if (text) await page.keyboard.insertText(text);
      const end = rng.pick(['Enter', 'Tab', 'Escape', 'ArrowUp', 'ArrowDown', null]);
      if (end) await page.keyboard.press(end);
      return `type ${JSON.stringify(text)} + ${end} in ${what}`;
    }
    case 'select-one':
    case 'select': {
      const n = await onControl(page, c.i, 'options');
      if (!n) return `empty ${what}`;
      // The language switch reloads the page: rarely.
      if (c.id === 'lang' && roll > 0.1) return `skip ${what}`;
      await page.locator(CONTROLS).nth(c.i).selectOption({ index: rng.int(n) }, { timeout: 2000 }).catch(() => {});
      return `select ${what}`;
    }
    case 'canvas': {
      const r = await onControl(page, c.i, 'scroll');
      if (!r) return `gone ${what}`;
      const p = () => ({ x: r.x + rng.next() * r.w, y: r.y + rng.next() * r.h });
      const a = p();
      const b = p();
      if (roll < 0.2) {
        await page.mouse.move(a.x, a.y);
        await page.mouse.wheel(0, (rng.next() - 0.5) * 600);
        return `wheel on ${what}`;
      }
      await page.mouse.move(a.x, a.y);
      await page.mouse.down({ button: roll < 0.3 ? 'right' : 'left' });
      for (let k = 1; k <= 8; k++) await page.mouse.move(a.x + ((b.x - a.x) * k) / 8, a.y + ((b.y - a.y) * k) / 8);
      await page.mouse.up({ button: roll < 0.3 ? 'right' : 'left' });
      return `drag on ${what}`;
    }
    default: {
      // Buttons, checkboxes, radios, labels, summaries: a real click (or a
      // press-and-hold for the hold-to-jog buttons), sometimes a key.
      if (roll < 0.15) {
        await onControl(page, c.i, 'focus');
        const key = rng.pick(KEYS);
        await page.keyboard.press(key);
        return `${key} on ${what}`;
      }
      if (c.id === 'lang') return `skip ${what}`;
      const r = await onControl(page, c.i, 'scroll');
      if (!r) return `gone ${what}`;
      await page.mouse.move(r.x + r.w / 2, r.y + r.h / 2);
      await page.mouse.down();
      if (roll > 0.9) await page.evaluate(() => new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res))));
      await page.mouse.up();
      return `click ${what}`;
    }
  }
}

/**
 * q from the page, and whether each joint is inside the limits of the arm the page drives now
 * (the model list and the DH table change it: its model is read from the page and its limits
 * computed here, by the module in Node).
 */
async function checkLimits(page, P) {
  const [q, json] = await page.evaluate(() => [Array.from(window.pendant.getQ()), window.pendant.model()]);
  const arm = P.Robot.fromJson(json);
  const qlim = Array.from(arm.qlim());
  const dof = arm.dof;
  arm.free();
  assert.equal(q.length, dof);
  q.forEach((v, j) => {
    assert.ok(Number.isFinite(v), `J${j + 1} is ${v}`);
    assert.ok(v >= qlim[2 * j] && v <= qlim[2 * j + 1], `J${j + 1} = ${v} outside [${qlim[2 * j]}, ${qlim[2 * j + 1]}]`);
  });
}

/**
 * `STEPS` seeded random gestures on `path` (at `viewport`, default 1280×800) in a
 * fresh context of the oracle's browser, checking the limits every ten and the errors after each.
 */
export async function monkey(oracle, path, seedOffset, { viewport } = {}) {
  const seed = SEED + seedOffset;
  const rng = generator(seed);
  const { page, context, errors } = await openPage(oracle.browser, path, {
    viewport,
    context: { permissions: ['clipboard-read', 'clipboard-write'] },
  });
  page.on('dialog', (d) => d.dismiss().catch(() => {}));
  const log = [];
  try {
    await ready(page, errors);
    for (let step = 0; step < STEPS; step++) {
      // A reload (language switch, a link) is waited for before the next gesture.
      await page.waitForFunction(() => window.pendant && performance.getEntriesByName('first-frame').length > 0, null, { timeout: 20_000 });
      log.push(`${step}: ${await gesture(page, rng)}`);
      if (step % 10 === 9) await checkLimits(page, oracle.P);
      assert.deepEqual(errors, [], 'no page or console error');
    }
    await checkLimits(page, oracle.P);
    assert.deepEqual(errors, []);
  } catch (e) {
    e.message += `\nseed ${seed}; last gestures:\n${log.slice(-15).join('\n')}\nerrors: ${JSON.stringify(errors.slice(0, 5))}`;
    throw e;
  } finally {
    await context.close();
  }
}
