// The page's language: which one (?lang=, else the browser's languages,
// else English), the static text of index.html from the catalogue, and the
// switch in the header.
//
// Elements of index.html carry `data-i18n="key"` (their text, set with
// textContent, so only on elements without child elements),
// `data-i18n-title`, `data-i18n-aria-label`, `data-i18n-placeholder` and
// `data-i18n-content` (attributes). The English in the HTML stays as the
// text for a page without JavaScript.

import { CATALOGUES, language, setLanguage, t } from './index.js';
import { queryLanguage } from '../core/url.js';

/** `<html lang>` for each catalogue. */
export const HTML_LANG = { en: 'en', zh: 'zh-Hans' };

/** The first of the browser's languages that has a catalogue ("zh-CN", "zh-TW", "zh" → zh), else "en". */
export function browserLanguage(languages) {
  for (const l of languages ?? []) {
    const code = String(l).trim().toLowerCase().split(/[-_]/)[0];
    if (Object.hasOwn(CATALOGUES, code)) return code;
  }
  return 'en';
}

/** The page's language: `?lang=` when it names a catalogue, else the browser's. */
export function chooseLanguage(search = location.search, languages = navigator.languages ?? [navigator.language]) {
  return queryLanguage(search) ?? browserLanguage(languages);
}

const ATTRS = [
  ['i18nTitle', 'title'],
  ['i18nAriaLabel', 'aria-label'],
  ['i18nPlaceholder', 'placeholder'],
  ['i18nContent', 'content'],
];

/** Puts the current catalogue's words into the document's marked elements and sets `<html lang>`. */
export function applyDocument(doc = document) {
  doc.documentElement.lang = HTML_LANG[language()] ?? language();
  for (const el of doc.querySelectorAll('[data-i18n]')) {
    const text = t(el.dataset.i18n);
    if (el.textContent !== text) el.textContent = text;
  }
  for (const [prop, attr] of ATTRS) {
    const sel = `[data-${prop.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)}]`;
    for (const el of doc.querySelectorAll(sel)) el.setAttribute(attr, t(el.dataset[prop]));
  }
}

/** Chooses the language, applies it to the document; returns its code. Safe to call more than once. */
export function startLanguage() {
  setLanguage(chooseLanguage());
  applyDocument();
  return language();
}

/**
 * The header's language switch: `relaunch(code)` reloads the page in
 * language `code` with its state (the link that keeps it, link.js).
 */
export function wireLanguageSwitch(select, relaunch) {
  select.value = language();
  select.addEventListener('change', () => {
    const code = select.value;
    if (!Object.hasOwn(CATALOGUES, code) || code === language()) return;
    relaunch(code);
  });
}
