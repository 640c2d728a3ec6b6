// Reads the page's query string: ?q=0,-45,-30,0,45,0 (degrees unless
// &unit=rad), ?embed=1, ?panels=view,joints,readout (layout.js), ?lang=zh|en.
// Never throws; a malformed value is
// reported in `problems` (shown as notices, in the page's language) and
// ignored.

import { parseNumberList, DEG_PER_RAD } from './format.js';
import { CATALOGUES, t } from './i18n/index.js';
import { parsePanels } from './layout.js';

/** The language `?lang=` names ("zh", "en"; "zh-CN", "EN" too), or null when absent or unknown. */
export function queryLanguage(search) {
  const raw = new URLSearchParams(search).get('lang');
  if (raw === null) return null;
  const code = raw.trim().toLowerCase().split(/[-_]/)[0];
  return Object.hasOwn(CATALOGUES, code) ? code : null;
}

const TRUE = new Set(['', '1', 'true', 'yes', 'on']);
const FALSE = new Set(['0', 'false', 'no', 'off']);

/**
 * @param {string} search location.search
 * @returns {{q: Float64Array|null, unit: 'deg'|'rad', embed: boolean, panels: string[]|null,
 *   lang: string|null, problems: string[]}} `panels` null: the defaults for `embed`
 */
export function parseQuery(search) {
  const params = new URLSearchParams(search);
  const problems = [];

  let unit = 'deg';
  const rawUnit = params.get('unit');
  if (rawUnit !== null) {
    const u = rawUnit.trim().toLowerCase();
    if (u === 'rad' || u === 'radian' || u === 'radians') unit = 'rad';
    else if (u === 'deg' || u === 'degree' || u === 'degrees' || u === '') unit = 'deg';
    else problems.push(t('url.badUnit', { given: clip(rawUnit) }));
  }

  let q = null;
  const rawQ = params.get('q');
  if (rawQ !== null) {
    const { values, bad } = parseNumberList(rawQ);
    if (bad !== null) {
      problems.push(t('url.qNotNumber', { given: clip(rawQ), bad: clip(bad), unit: t(`unit.${unit}`) }));
    } else if (values.length !== 6) {
      problems.push(t('url.qCount', { given: clip(rawQ), count: values.length }));
    } else {
      q = Float64Array.from(values, (v) => (unit === 'rad' ? v : v / DEG_PER_RAD));
    }
  }

  let embed = false;
  const rawEmbed = params.get('embed');
  if (rawEmbed !== null) {
    const e = rawEmbed.trim().toLowerCase();
    if (TRUE.has(e)) embed = true;
    else if (!FALSE.has(e)) problems.push(t('url.badEmbed', { given: clip(rawEmbed) }));
  }

  const { panels, problems: panelProblems } = parsePanels(params.get('panels'));
  for (const p of panelProblems) problems.push(t(p.key, p.params));

  const rawLang = params.get('lang');
  const lang = queryLanguage(search);
  if (rawLang !== null && lang === null) {
    problems.push(t('url.badLang', { given: clip(rawLang), known: Object.keys(CATALOGUES).map((c) => `lang=${c}`) }));
  }

  return { q, unit, embed, panels, lang, problems };
}

/** At most 40 characters of user text, for a message. */
function clip(text) {
  const s = String(text);
  return s.length > 40 ? `${s.slice(0, 39)}…` : s;
}
