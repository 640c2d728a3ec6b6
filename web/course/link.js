// The address bar follows the page's state (history.replaceState, at most
// every LINK_DELAY_MS): the pose, the units, the model, the language, the
// panels, the exercise (goal, tolerance, locked joints) and, packed, the
// taught program. Opening the link restores exactly that state (url.js
// reads it). Every number is written in the page's units, with enough
// digits that reading it back gives the same joint values to 1e-14 rad.

import { tr2rpy } from '../pkg/puma560.js';
import { ANGLE, LENGTH } from '../core/format.js';
import { language } from '../i18n/index.js';
import { packProgram } from '../program/packing.js';
import { DEFAULT_TOL } from './goal.js';
import { webStorage } from '../core/webStorage.js';
import { jointKinds } from '../core/models.js';

/**
 * The `prog=` this tab last wrote into its address bar (sessionStorage, per
 * tab). A reload finds it equal to the link's: the link is the page's own and
 * may lag the program by a write, so the program this browser saved
 * (localStorage, saved at once on leaving) is the newer one. A link opened
 * from elsewhere has another `prog=` (or the tab none), and its program wins.
 * A framed pendant saves no program, so it neither writes nor asks this.
 */
const OWN_PROGRAM_KEY = 'puma560-pendant.link-prog';

function rememberProgram(value) {
  const { storage } = webStorage('sessionStorage');
  try {
    storage?.setItem(OWN_PROGRAM_KEY, value ?? '');
  } catch {
    /* storage refused (a sandboxed or third-party frame): a reload then takes the link's program */
  }
}

/** Whether `prog` (the link's prog= value) is the one this tab wrote itself. */
export function isOwnProgram(prog) {
  const { storage } = webStorage('sessionStorage');
  try {
    return prog !== null && storage !== null && storage.getItem(OWN_PROGRAM_KEY) === prog;
  } catch {
    return false;
  }
}

/** The address bar is rewritten at most this often (ms): Chromium refuses more than 200 history changes in 10 s. */
export const LINK_DELAY_MS = 250;

/**
 * `x` for a link: 15 significant digits, which reads back within 1e-15 of
 * `x` relative and drops the noise of a unit conversion (12.300000000000001
 * is written 12.3); never "-0".
 */
export function linkNumber(x) {
  const v = Number(x.toPrecision(15));
  return Object.is(v, -0) ? '0' : String(v);
}

const list = (values) => values.map(linkNumber).join(',');

/**
 * @param {object} ctx {state, prefs, goal, store, presets, layout: {current, isDefault()},
 *   keep: {embed, origin} (carried over from the opening link), framed (the page is in a frame)}
 */
export function createLink({ state, prefs, goal, store, presets, layout, keep, framed = false }) {
  let timer = null;
  /**
   * Text packed for the link (programLink.js's deflate + base64url), once per change of the
   * text: `value` the last packed (null: none), `pending` the packing under way; the link is
   * written again when a packing ends. Without CompressionStream the link goes without it.
   */
  function packer() {
    const p = {
      text: null,
      value: null,
      pending: null,
      /** Packs `text` (null: nothing to carry). */
      set(text) {
        if (text === null) {
          Object.assign(p, { text: null, value: null, pending: null });
          return;
        }
        if (text === p.text) return;
        const job = packProgram(text).then((value) => {
          if (p.pending === job) {
            Object.assign(p, { text, value, pending: null });
            schedule();
          }
        }, () => {
          p.pending = null;
        });
        p.pending = job;
      },
    };
    return p;
  }
  const packed = packer(); // the program (prog=)
  const packedModel = packer(); // the edited DH table (dh=)

  /** The query string for the state as it is now (the program as last packed). */
  function query(extra = {}) {
    const au = ANGLE[prefs.get('angle')];
    const lu = LENGTH[prefs.get('length')];
    const p = new URLSearchParams();
    const embed = extra.embed ?? keep.embed;
    if (embed) p.set('embed', '1');
    if (keep.origin && extra.origin !== false) p.set('origin', keep.origin);
    p.set('lang', extra.lang ?? language());
    if (au.id !== 'deg') p.set('unit', au.id);
    if (lu.id !== 'm') p.set('length', lu.id);
    // An edited table goes whole (dh=, packed as prog= is); a listed arm by its name.
    if (presets.model === 'edited') {
      if (packedModel.value !== null) p.set('dh', packedModel.value);
    } else if (presets.model !== 'used') p.set('model', presets.model);
    const panels = extra.panels ?? (layout.isDefault(embed) ? null : layout.current);
    if (panels) p.set('panels', panels.join(','));
    // Each joint in the page's unit for it: an angle, or a prismatic joint's length.
    const kinds = jointKinds(state.robot);
    const joints = (q) => list(Array.from(q, (v, i) => (kinds[i] === 'prismatic' ? lu.fromM(v) : au.fromRad(v))));
    p.set('q', joints(state.q));
    const g = goal.goal;
    if (g) {
      if (g.q) p.set('goalq', joints(g.q));
      else {
        const rpy = tr2rpy(g.T, 'zyx');
        p.set('goal', list([g.T[3], g.T[7], g.T[11]].map(lu.fromM).concat(Array.from(rpy, au.fromRad))));
      }
      if (g.tol.pos !== DEFAULT_TOL.pos || g.tol.ang !== DEFAULT_TOL.ang) p.set('tol', list([lu.fromM(g.tol.pos), au.fromRad(g.tol.ang)]));
    }
    const lock = state.locked;
    if (lock.length > 0) p.set('lock', lock.map((i) => i + 1).join(','));
    if (!store.empty && packed.value !== null && extra.program !== false) p.set('prog', packed.value);
    // Commas and the RPY signs read better unescaped; URLSearchParams escapes commas.
    return p.toString().replace(/%2C/gi, ',');
  }

  function href(extra) {
    return `${location.origin}${location.pathname}?${query(extra)}${location.hash}`;
  }

  function write() {
    timer = null;
    modelChanged(); // when the table changed: packs, then writes again with it
    if (!framed) rememberProgram(packed.value);
    const next = href();
    if (next !== location.href) {
      try {
        history.replaceState(history.state, '', next);
      } catch {
        /* a sandboxed frame may refuse: the link is still built on request */
      }
    }
  }

  function schedule() {
    if (timer === null) timer = setTimeout(write, LINK_DELAY_MS);
  }

  /** Packs the store's program (once per change), then writes the link. */
  function programChanged() {
    packed.set(store.empty ? null : JSON.stringify(store.toProgram()));
    if (store.empty) schedule();
  }

  /**
   * Packs the edited table when the arm is one and it changed since (once per change), then
   * writes the link. Called when the link is written, not at every keystroke of an edit:
   * packing costs about 2 ms.
   */
  let modelStale = true;
  function modelChanged() {
    if (!modelStale) return;
    modelStale = false;
    packedModel.set(presets.model === 'edited' ? state.robot.toJson() : null);
  }

  state.subscribe((_, { robotChanged } = {}) => {
    if (robotChanged) modelStale = true;
  });
  state.subscribe(schedule);
  prefs.subscribe(schedule);
  goal.subscribe((status, info) => (status === null || info?.changed) && schedule());
  store.subscribe(programChanged);
  presets.onChange(schedule);
  programChanged();
  schedule();

  return {
    schedule,
    /** The link to this state now, once the program is packed; `extra` overrides (embed, lang, panels, program: false, origin: false). */
    async href(extra) {
      modelChanged();
      await Promise.all([packed.pending, packedModel.pending]);
      return href(extra);
    },
    /** Writes the address bar now (before a copy or a reload). */
    async flush() {
      modelChanged();
      await Promise.all([packed.pending, packedModel.pending]);
      clearTimeout(timer);
      write();
    },
  };
}
