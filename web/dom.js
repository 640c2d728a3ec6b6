// Small DOM helpers for the panels that rebuild lists (taught points,
// program moves): elements from createElement and textContent only (no
// HTML parsing, so user text such as a point's name is always text), and a
// rebuild that keeps keyboard focus on the same control.

/**
 * `<tag>` with `props` (className, textContent, type, title, value, …;
 * `dataset`, `attrs` and `on` as objects) and `children` (nodes or text).
 */
export function el(tag, props = {}, ...children) {
  const node = document.createElement(tag);
  const { dataset, attrs, on, ...rest } = props;
  for (const [k, v] of Object.entries(rest)) if (v !== undefined) node[k] = v;
  if (dataset) for (const [k, v] of Object.entries(dataset)) node.dataset[k] = String(v);
  if (attrs) for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) node.setAttribute(k, String(v));
  if (on) for (const [k, fn] of Object.entries(on)) node.addEventListener(k, fn);
  node.append(...children.filter((c) => c !== null && c !== undefined && c !== false));
  return node;
}

/** A button (`type="button"`) with text, an accessible name and a click handler. */
export function button(text, { className, label, title, disabled, onClick, dataset } = {}) {
  return el('button', {
    type: 'button', className, title, disabled, textContent: text, dataset,
    attrs: { 'aria-label': label }, on: onClick ? { click: onClick } : undefined,
  });
}

/** The roots whose children `rebuild` is replacing right now. */
const rebuilding = new Set();
/** Roots whose rebuild was asked for while they were being rebuilt, with the latest request. */
const again = new Map();

/**
 * Replaces `root`'s children with `build()`'s, keeping focus on the
 * control with the same `data-focus` key when focus was inside `root`
 * (or on the `fallback` key's control when that one is gone).
 *
 * The focused control is blurred before anything is removed, so its
 * `blur`/`change` handlers run while the list is still whole (removing a
 * focused element fires them in Chromium, and a handler that re-renders the
 * list would otherwise remove nodes the outer `replaceChildren` is about to
 * remove: a NotFoundError). A rebuild asked for from inside a rebuild of the
 * same root runs once the outer one is done, with the latest `build`.
 */
export function rebuild(root, build, fallback = null) {
  if (rebuilding.has(root)) {
    again.set(root, { build, fallback });
    return;
  }
  rebuilding.add(root);
  try {
    const active = document.activeElement;
    const key = active && root.contains(active) ? active.dataset.focus : undefined;
    if (active && active !== document.body && root.contains(active)) active.blur();
    root.replaceChildren(...build());
    if (key !== undefined) {
      const find = (k) => (k == null ? null : [...root.querySelectorAll('[data-focus]')].find((n) => n.dataset.focus === k));
      const target = find(key) ?? find(fallback);
      if (target && !target.disabled) target.focus();
    }
  } finally {
    rebuilding.delete(root);
  }
  const next = again.get(root);
  if (next) {
    again.delete(root);
    rebuild(root, next.build, next.fallback);
  }
}
