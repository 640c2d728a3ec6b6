// Which of the page's parts show: `?panels=view,joints,readout` (any order,
// any case) or the defaults (an embed: the view and the sliders; the full
// page: everything). applyPanels shows and hides the sections and puts one
// `with-<name>` class per shown part on <body> (and `view-only` or
// `no-view`), so that style.css lays out, say, "the view and the sliders"
// on its own. It may be called again at any time (a host page's message).

/** Each part's name and the sections it shows, in the page's order. */
export const PANELS = Object.freeze({
  view: Object.freeze(['.stage']),
  joints: Object.freeze(['#joints-panel']),
  jog: Object.freeze(['#jog-panel']),
  readout: Object.freeze(['#readout-panel']),
  chain: Object.freeze(['#chain-panel']),
  ik: Object.freeze(['#ik-panel']),
  plots: Object.freeze(['#traj-panel']),
  program: Object.freeze(['#points-panel', '#program-panel']),
  exercise: Object.freeze(['#exercise-panel']),
});

const NAMES = Object.keys(PANELS);

/** The parts shown when `panels=` does not say: an embed shows the view and the sliders. */
export function defaultPanels(embed) {
  return embed ? ['view', 'joints'] : [...NAMES];
}

/**
 * Reads a `panels=` value: names separated by commas (or spaces, `+`, `;`,
 * `|`), in any order and case, each once. Never throws.
 *
 * @param {string|null|undefined} raw
 * @returns {{panels: string[]|null, problems: {key: string, params: object}[]}}
 *   `panels` in the page's order, or null when absent or when it names no
 *   part (then the defaults apply); `problems` for the catalogue's `t`.
 */
export function parsePanels(raw) {
  if (raw === null || raw === undefined) return { panels: null, problems: [] };
  const text = String(raw);
  const problems = [];
  const chosen = new Set();
  const unknown = [];
  for (const word of text.split(/[\s,;+|]+/)) {
    const name = word.trim().toLowerCase();
    if (name === '') continue;
    if (Object.hasOwn(PANELS, name)) chosen.add(name);
    else if (!unknown.includes(word)) unknown.push(word);
  }
  const known = NAMES.join(', ');
  if (unknown.length > 0) problems.push({ key: 'layout.unknownPanels', params: { given: unknown.map(clip), known } });
  if (chosen.size === 0) {
    problems.push({ key: 'layout.noPanels', params: { given: clip(text), known } });
    return { panels: null, problems };
  }
  return { panels: NAMES.filter((n) => chosen.has(n)), problems };
}

/**
 * Shows the parts named in `panels` (null or undefined: the defaults) and
 * hides the rest; unknown names are ignored. Returns the parts now shown.
 *
 * @param {string[]|null|undefined} panels
 * @param {{embed?: boolean, root?: Document}} [options]
 */
export function applyPanels(panels, { embed = false, root = document } = {}) {
  const wanted = new Set(
    Array.isArray(panels) ? panels.map((p) => String(p).toLowerCase()).filter((p) => Object.hasOwn(PANELS, p)) : defaultPanels(embed),
  );
  const body = root.body;
  for (const name of NAMES) {
    const on = wanted.has(name);
    for (const sel of PANELS[name]) {
      for (const el of root.querySelectorAll(sel)) el.hidden = !on;
    }
    body.classList.toggle(`with-${name}`, on);
  }
  const shown = NAMES.filter((n) => wanted.has(n));
  const sides = shown.filter((n) => n !== 'view');
  body.classList.toggle('view-only', shown.length === 1 && shown[0] === 'view');
  body.classList.toggle('no-view', !wanted.has('view'));
  body.classList.toggle('no-panels', sides.length === 0);
  body.dataset.panels = shown.join(' ');
  return shown;
}

/** At most 40 characters of user text, for a message. */
function clip(text) {
  const s = String(text);
  return s.length > 40 ? `${s.slice(0, 39)}…` : s;
}
