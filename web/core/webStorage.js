// The browser's Web Storage, where the page is allowed it. Merely reading
// `localStorage` or `sessionStorage` throws (a SecurityError, "Access is
// denied") where the browser refuses the page its storage: a frame on
// another site when third-party storage is blocked (a course page framing
// the pendant), a sandboxed frame, a site whose data the user blocked.
// Every use of storage in the page goes through `webStorage`, so a refusal
// is an answer, never an uncaught error that stops the page starting.

/**
 * The Storage `name` names (`'localStorage'` or `'sessionStorage'`):
 * `{storage, error: null}`, or `{storage: null, error}` when the browser
 * refuses it (`error` is what it threw). Its items may still throw (quota,
 * a refusal later on): wrap `getItem`/`setItem` too.
 */
export function webStorage(name) {
  try {
    const storage = globalThis[name];
    if (storage) return { storage, error: null };
    return { storage: null, error: new Error(`${name} is not available`) };
  } catch (error) {
    return { storage: null, error };
  }
}

/**
 * Whether the page is in a frame (a course page's embed). A framed pendant's
 * program is the frame's, not the student's: it neither restores nor
 * overwrites what the student saved by visiting the pendant itself.
 */
export function isFramed() {
  try {
    return window.parent !== window;
  } catch {
    return true;
  }
}
