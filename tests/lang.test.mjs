// The page in 简体中文: ?lang=zh shows every string from the Chinese
// catalogue (no English word left in any text node or title, aria-label or
// placeholder, once every panel has content and the details are open), the
// header switch changes the language and <html lang>, and without ?lang the
// browser's language decides. Screenshots in Chinese go to tests/screenshots.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { launchBrowser, openPage } from './support/browser.mjs';

const SHOTS = fileURLToPath(new URL('./screenshots/', import.meta.url));

let browser;
before(async () => {
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

async function ready(page) {
  await page.waitForSelector('#app:not([hidden])');
  await page.waitForFunction(() => window.pendant !== undefined);
}

/**
 * Latin words that stay Latin in Chinese technical text: unit symbols,
 * toolbox and file-format names, move types, the paper's pose names, key
 * names and code-like tokens. Everything else of 3+ ASCII letters fails.
 */
const ALLOWED = new Set([
  'mm', 'rad', 'deg', 'PUMA', 'PUMA560', 'MoveJ', 'MoveL', 'Wait', 'JSON', 'Python', 'MATLAB', 'CSV', 'RPY',
  'ZYX', 'XYZ', 'ZYZ', 'zyx', 'xyz', 'zyz', 'qA', 'qB', 'Rust', 'WebAssembly', 'jtraj', 'mtraj', 'Craig',
  'Robotics', 'Toolbox', 'Trans', 'Rot', 'det', 'max', 'Esc', 'Ctrl', 'Shift', 'lang', 'unit', 'embed',
  // The toolbox's arms by their own names (the model list).
  'Puma', 'Stanford', 'IRB', 'Panda', 'LWR', 'Sawyer', 'Baxter', 'Jaco', 'Mico', 'Cobra', 'Orion', 'Planar',
  'TwoLink', 'Hyper', 'Coil', 'Ball', 'DHRobot', 'SerialLink',
]);
/** Configuration labels (lun, rdf, …) and file names (puma560-qA-to-qB-quintic.csv). */
const ALLOWED_RE = [/^[lr][ud][nf]$/];
const FILE_RE = /[\w.-]*\.(csv|json|py|m|js|wasm)\b/g;

function englishWords(text) {
  const words = text.replace(FILE_RE, ' ').match(/[A-Za-z]{3,}/g) ?? [];
  return words.filter((w) => !ALLOWED.has(w) && !ALLOWED_RE.some((re) => re.test(w)));
}

/** Every text node of the body (outside <noscript>, <script>, <style>) and every title/aria-label/placeholder. */
function pageTexts() {
  const out = [];
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    if (n.parentElement.closest('noscript, script, style')) continue;
    // Marked as English on purpose (the language switch names itself in both scripts).
    if (n.parentElement.closest('[lang]') !== document.documentElement) continue;
    const s = n.nodeValue.trim();
    if (s) out.push({ where: `text in <${n.parentElement.tagName.toLowerCase()}${n.parentElement.id ? `#${n.parentElement.id}` : ''}>`, s });
  }
  for (const el of document.querySelectorAll('[title], [aria-label], [placeholder]')) {
    for (const a of ['title', 'aria-label', 'placeholder']) {
      const v = el.getAttribute(a);
      if (v) out.push({ where: `${a} of <${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''}>`, s: v });
    }
  }
  for (const o of document.querySelectorAll('option:not([lang])')) out.push({ where: `option ${o.value}`, s: o.textContent });
  out.push({ where: 'document.title', s: document.title });
  return out;
}

/** Gives every panel content: an IK solution table, a planned trajectory, taught points, a checked program, open details. */
async function fillPanels(page) {
  await page.click('#ik-solve');
  await page.waitForSelector('#ik-results:not([hidden])');
  await page.click('#traj-paper');
  await page.click('#points-add-paper');
  await page.click('#points-teach');
  await page.click('#program-add-movej');
  await page.click('#program-add-movel');
  await page.click('#program-add-wait');
  await page.click('#program-check');
  await page.waitForFunction(() => !/…$/.test(document.querySelector('#program-status').textContent));
  await page.evaluate(() => document.querySelectorAll('details').forEach((d) => { d.open = true; }));
  await page.waitForFunction(() => document.querySelectorAll('#plots .u-wrap').length === 3, null, { timeout: 10000 });
}

test('?lang=zh: no English word left on the page, <html lang="zh-Hans">', async () => {
  const { page, context, errors } = await openPage(browser, '/?lang=zh');
  try {
    await ready(page);
    await fillPanels(page);
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'zh-Hans');
    assert.equal(await page.title(), 'PUMA560 示教器');
    const bad = (await page.evaluate(pageTexts))
      .map(({ where, s }) => ({ where, s, words: englishWords(s) }))
      .filter((x) => x.words.length > 0);
    assert.deepEqual(bad.map(({ where, s, words }) => `${where}: ${words.join(' ')} — ${s}`), []);
    assert.match(await page.locator('#joints-title').textContent(), /^关节$/);
    assert.match(await page.locator('#ik-message').textContent(), /个解，其中 \d 个在关节限位内/);
    assert.equal(await page.locator('#traj-play .btn-label').textContent(), '播放');
    mkdirSync(SHOTS, { recursive: true });
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.screenshot({ path: `${SHOTS}zh-1280x800.png` });
    await page.screenshot({ path: `${SHOTS}zh-1280x800-full.png`, fullPage: true });
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('the phone layout in Chinese', async () => {
  const { page, context, errors } = await openPage(browser, '/?lang=zh', { viewport: { width: 390, height: 844 } });
  try {
    await ready(page);
    const box = await page.locator('#lang').boundingBox();
    assert.ok(box.height >= 40 && box.width >= 40, `the language switch is ${box.width}×${box.height}`);
    await page.screenshot({ path: `${SHOTS}zh-390x844.png` });
    await page.screenshot({ path: `${SHOTS}zh-390x844-full.png`, fullPage: true });
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('the header switch changes the language and keeps the pose', async () => {
  const { page, context, errors } = await openPage(browser, '/?q=10,-20,-30,0,45,0');
  try {
    await ready(page);
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'en');
    assert.equal(await page.locator('#joints-title').textContent(), 'Joints');
    const before = await page.evaluate(() => window.pendant.describe());
    await Promise.all([page.waitForEvent('load'), page.selectOption('#lang', 'zh')]);
    await ready(page);
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'zh-Hans');
    assert.equal(await page.locator('#joints-title').textContent(), '关节');
    assert.equal(await page.locator('#ik-solve').textContent(), '求解');
    assert.equal(await page.locator('#lang').inputValue(), 'zh');
    assert.match(page.url(), /[?&]lang=zh\b/);
    assert.equal(await page.evaluate(() => window.pendant.describe()), before, 'the pose is kept');
    await Promise.all([page.waitForEvent('load'), page.selectOption('#lang', 'en')]);
    await ready(page);
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'en');
    assert.equal(await page.locator('#ik-solve').textContent(), 'Solve');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('without ?lang the browser\u2019s language decides; ?lang=en wins over it; an unknown one is a link notice', async () => {
  for (const [path, locale, lang, title] of [
    ['/', 'zh-CN', 'zh-Hans', '关节'],
    ['/?lang=en', 'zh-CN', 'en', 'Joints'],
    ['/', 'en-US', 'en', 'Joints'],
    ['/?lang=zh', 'en-US', 'zh-Hans', '关节'],
  ]) {
    const { page, context, errors } = await openPage(browser, path, { context: { locale } });
    try {
      await ready(page);
      assert.equal(await page.evaluate(() => document.documentElement.lang), lang, `${path} in ${locale}`);
      assert.equal(await page.locator('#joints-title').textContent(), title, `${path} in ${locale}`);
      assert.deepEqual(errors, []);
    } finally {
      await context.close();
    }
  }
  const { page, context } = await openPage(browser, '/?lang=fr', { context: { locale: 'en-US' } });
  try {
    await ready(page);
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'en');
    assert.match(await page.locator('#notices').textContent(), /Ignored lang=fr: use lang=en or lang=zh\./);
  } finally {
    await context.close();
  }
});
