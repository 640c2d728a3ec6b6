// Non-blocking notices (never alert()), shown inline in the page: each
// panel has its own notice area below its controls, and the page one under
// the header takes what belongs to no panel (a bad link). A notice never
// floats over a control, so it cannot hide the row just edited or the
// singularity chips. Each is announced through its area's aria-live
// region, can be dismissed, stays while the pointer or focus is on it and
// otherwise goes after a few seconds. Repeating a message refreshes it
// instead of stacking a copy.

import { t } from '../i18n/index.js';

export const LIFETIME_MS = { info: 4000, warn: 6000, error: 8000 };
const MAX_VISIBLE = 3;

/** @param {HTMLElement} pageArea the page-wide area (an element with aria-live="polite") */
export function createNotices(pageArea) {
  const areas = new Map(); // element -> notifier

  function area(root) {
    const live = new Map(); // text -> { el, timer, kind }

    function arm(text) {
      const entry = live.get(text);
      clearTimeout(entry.timer);
      entry.timer = entry.held ? null : setTimeout(() => dismiss(text), LIFETIME_MS[entry.kind]);
    }

    function show(kind, text) {
      const existing = live.get(text);
      if (existing) {
        existing.kind = kind;
        arm(text);
        root.append(existing.el); // most recent last
        existing.el.classList.remove('notice-flash');
        void existing.el.offsetWidth; // restart the flash animation
        existing.el.classList.add('notice-flash');
        return;
      }
      const el = document.createElement('div');
      el.className = `notice notice-${kind}`;
      el.setAttribute('role', kind === 'error' ? 'alert' : 'status');
      el.dataset.kind = kind;
      const icon = document.createElement('span');
      icon.className = 'notice-icon';
      icon.setAttribute('aria-hidden', 'true');
      icon.textContent = kind === 'info' ? 'i' : '!';
      const msg = document.createElement('span');
      msg.className = 'notice-text';
      msg.textContent = text;
      const close = document.createElement('button');
      close.type = 'button';
      close.className = 'notice-close';
      close.setAttribute('aria-label', t('notice.dismiss'));
      close.textContent = '\u00d7';
      close.addEventListener('click', () => dismiss(text));
      el.append(icon, msg, close);
      const entry = { el, timer: null, kind, held: false };
      // Reading it (pointer over it, or focus in it) keeps it.
      const hold = (held) => () => {
        entry.held = held;
        if (live.get(text) === entry) arm(text);
      };
      el.addEventListener('pointerenter', hold(true));
      el.addEventListener('pointerleave', hold(false));
      el.addEventListener('focusin', hold(true));
      el.addEventListener('focusout', hold(false));
      root.append(el);
      live.set(text, entry);
      arm(text);
      while (live.size > MAX_VISIBLE) dismiss(live.keys().next().value);
    }

    function dismiss(text) {
      const entry = live.get(text);
      if (!entry) return;
      clearTimeout(entry.timer);
      live.delete(text);
      entry.el.remove();
    }

    return {
      info: (text) => show('info', text),
      warn: (text) => show('warn', text),
      error: (text) => show('error', text),
      clear: () => [...live.keys()].forEach(dismiss),
    };
  }

  const page = area(pageArea);
  areas.set(pageArea, page);
  return {
    ...page,
    /** The notifier of the area `el` (a panel's own notice area). */
    at(el) {
      if (!el) return page;
      if (!areas.has(el)) areas.set(el, area(el));
      return areas.get(el);
    },
    clear: () => [...areas.values()].forEach((a) => a.clear()),
  };
}
