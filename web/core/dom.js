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

/** The `data-focus` key of the control holding focus inside `root`, or undefined. */
export function focusedKey(root) {
  const active = document.activeElement;
  return active && root.contains(active) ? active.dataset.focus : undefined;
}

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
    const key = focusedKey(root);
    const active = document.activeElement;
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

/** Rows per chunk of a windowed list: built together, or stood for by one gap. */
export const CHUNK_ROWS = 20;
/** How far outside the viewport a chunk is built ahead of the scroll. */
const AHEAD_PX = 800;

/**
 * A long list whose rows are built only as they come near the viewport: in
 * chunks of CHUNK_ROWS, each chunk not yet needed one empty `li.list-gap`
 * (aria-hidden) of the rows' estimated height, which an IntersectionObserver
 * replaces by the chunk's rows when it scrolls within AHEAD_PX of the view.
 * So a list of any length costs the page a few chunks of rows, not all of
 * them, and each chunk built is a short task.
 *
 * `rows(count, buildRow, keep)` returns the nodes for `root` (to give to
 * `rebuild`): the first chunk, the chunks that were built and are near the
 * view, and those of the rows in `keep` (indices: the one holding focus),
 * are built at once; row i gets aria-posinset and aria-setsize.
 */
export function windowedList(root) {
  let count = 0;
  let buildRow = null;
  let built = new Map(); // chunk → its rows
  let rowHeight = 48; // px, measured from built chunks
  let measure = null; // the rows last built, whose height is read before the next fill
  const observer = new IntersectionObserver((entries) => {
    // Read the height while the layout is clean, before this callback changes it: read after
    // replaceWith, getBoundingClientRect forced a layout of the whole page (100 ms with a
    // program's 1000 moves listed, measured in Chromium).
    if (measure?.[0].isConnected) {
      const span = measure.at(-1).getBoundingClientRect().bottom - measure[0].getBoundingClientRect().top;
      if (span > 0) rowHeight = span / measure.length;
    }
    measure = null;
    for (const e of entries) if (e.isIntersecting) fill(e.target);
  }, { rootMargin: `${AHEAD_PX}px 0px` });

  const size = (c) => Math.min(count, (c + 1) * CHUNK_ROWS) - c * CHUNK_ROWS;

  function make(c) {
    const rows = [];
    for (let i = c * CHUNK_ROWS; i < c * CHUNK_ROWS + size(c); i++) {
      const row = buildRow(i);
      row.setAttribute('aria-posinset', String(i + 1));
      row.setAttribute('aria-setsize', String(count));
      rows.push(row);
    }
    built.set(c, rows);
    return rows;
  }

  function gap(c) {
    const li = el('li', { className: 'list-gap', dataset: { chunk: c }, attrs: { 'aria-hidden': 'true' } });
    li.style.height = `${size(c) * rowHeight}px`;
    observer.observe(li);
    return li;
  }

  function fill(li) {
    observer.unobserve(li);
    if (!li.isConnected || li.parentNode !== root) return;
    const rows = make(Number(li.dataset.chunk));
    li.replaceWith(...rows);
    measure = rows;
  }

  /** Whether a built chunk is within AHEAD_PX of the viewport. */
  function near(rows) {
    if (!rows[0].isConnected) return false;
    const top = rows[0].getBoundingClientRect().top;
    const bottom = rows.at(-1).getBoundingClientRect().bottom;
    return top < innerHeight + AHEAD_PX && bottom > -AHEAD_PX;
  }

  return {
    rows(n, build, keep = []) {
      const wanted = new Set([0, ...keep.filter((i) => i >= 0).map((i) => Math.floor(i / CHUNK_ROWS))]);
      for (const [c, rows] of built) if (near(rows)) wanted.add(c);
      observer.disconnect();
      count = n;
      buildRow = build;
      built = new Map();
      const nodes = [];
      for (let c = 0; c * CHUNK_ROWS < n; c++) {
        if (wanted.has(c)) nodes.push(...make(c));
        else nodes.push(gap(c));
      }
      return nodes;
    },
  };
}
