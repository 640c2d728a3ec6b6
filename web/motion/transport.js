// The transport of any planned motion — the A→B trajectory, a taught
// program, a "go to" move: play/pause, stop, speed, loop, the scrubber and
// the time readout, driving the state (and so the 3D view) and the plots'
// playhead. A motion is `{n, t, q, tmax}` (coarse samples: scrubber, plots)
// and optionally `{denseT, denseQ}` (smoother samples for playback); every
// sample comes from the wasm module. Nothing is interpolated here: playback
// shows the last sample with t ≤ the elapsed time. Nothing jumps either: a
// playback started where the arm is not, or a loop whose end is not its
// start, first plays the approach `options.approach` plans (approach.js),
// or does not start and says why (`options.onRefuse`).

import { fmt, setText } from '../core/format.js';
import { t } from '../i18n/index.js';
import { sameQ } from './approach.js';

/** How long a looping playback stays at the end before it starts again (ms of wall time). */
export const LOOP_HOLD_MS = 400;
/** The Viewer keeps at most this many trail points. */
export const MAX_TRAIL = 2000;

/** Last index with times[i] ≤ t (binary search over sample times). */
export function lastAtOrBefore(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  if (t >= times[hi]) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= t + 1e-12) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/** Joint vector `k` of `qs`, the n×dof samples of a motion with `count` samples (a view, not a copy). */
export function sampleRow(qs, count, k) {
  const dof = qs.length / count;
  return qs.subarray(k * dof, k * dof + dof);
}

/**
 * The tool path through the joint vectors `qs` (n×dof) as at most `max`
 * points (n×3, m), sampled evenly over the n vectors, first and last kept.
 */
export function thinTipPath(robot, qs, max = MAX_TRAIL) {
  const dof = robot.dof;
  const n = qs.length / dof;
  if (n <= max) return robot.tipPositions(qs);
  const m = Math.max(2, max);
  const picked = new Float64Array(m * dof);
  for (let i = 0; i < m; i++) {
    const k = Math.round((i * (n - 1)) / (m - 1));
    picked.set(qs.subarray(k * dof, k * dof + dof), i * dof);
  }
  return robot.tipPositions(picked);
}

/**
 * Play/pause, stop, speed, loop and the scrubber over one motion at a time.
 * Any change of the state that this transport did not make (a slider, a
 * preset, another transport) pauses it: the user took over.
 *
 * @param {object} els {playBtn, stopBtn, speedSelect, loopBox, scrub, timeOut}
 * @param {object} deps {state, view}
 * @param {object} [options]
 * @param {(playing: boolean) => string} [options.label] the play button's text
 * @param {(t: number, k: number, motion: object) => string} [options.describe] the time readout
 * @param {(t: number|null, k: number|null, motion: object|null) => void} [options.onShow] after each shown sample
 * @param {(playing: boolean) => void} [options.onPlaying] when playback starts or stops
 * @param {(from: Float64Array, to: Float64Array) => ({motion: object|null}|{problem: object})} [options.approach]
 *   the move from where the arm is to where the motion goes on (approach.js's planApproach)
 * @param {(problem: object) => void} [options.onRefuse] when an approach cannot be made (playback does not start)
 */
export function createTransport({ playBtn, stopBtn, speedSelect, loopBox, scrub, timeOut }, { state, view }, options = {}) {
  const label = options.label ?? ((playing) => t(playing ? 'traj.pause' : 'traj.play'));
  const describe = options.describe ?? (() => '');
  let motion = null;
  let plots = null;
  let playing = false;
  let shownT = 0;
  let until = null; // a time (s) at which this playback stops (Step), or null
  let anchor = null; // {wall, t} while playing
  let removeTicker = null;
  let holdUntil = null; // wall time (ms) until which a loop stays at the end
  let leg = null; // {motion, then}: an approach played first, then the motion goes on at `then` (s)
  let writing = false;

  function setState(q) {
    writing = true;
    try {
      return state.set(q, 'playback');
    } finally {
      writing = false;
    }
  }

  function shown(t, k) {
    setText(timeOut, motion ? describe(t, k, motion) : '');
    plots?.setTime(t, k);
    options.onShow?.(t, k, motion);
  }

  /** The joints the motion shows at time t (as showAt). */
  function sampleAt(t) {
    if (t >= motion.tmax) return sampleRow(motion.q, motion.n, motion.n - 1);
    if (motion.denseT) {
      const d = lastAtOrBefore(motion.denseT, t);
      return sampleRow(motion.denseQ, motion.denseT.length, d);
    }
    const k = lastAtOrBefore(motion.t, t);
    return sampleRow(motion.q, motion.n, k);
  }

  /**
   * Before the motion goes on at time t from where the arm is: the
   * approach leg to its sample there, if the arm is elsewhere. Returns
   * false when the approach cannot be made (refused, and said why).
   */
  function approachTo(t) {
    const to = sampleAt(t);
    const here = state.q;
    if (!options.approach || sameQ(here, to)) return true;
    const a = options.approach(here, to);
    if (a.problem) {
      options.onRefuse?.(a.problem);
      return false;
    }
    leg = a.motion ? { motion: a.motion, then: t } : null;
    return true;
  }

  /** Shows the approach leg at its time `time` (s). */
  function showLeg(time) {
    const m = leg.motion;
    const k = lastAtOrBefore(m.t, time);
    setState(sampleRow(m.q, m.t.length, k));
    setText(timeOut, t('transport.approach', { t: fmt(Math.min(time, m.tmax), 2), of: fmt(m.tmax, 2) }));
  }

  /** Shows the motion at time t during playback (dense samples when there are). */
  function showAt(t) {
    const k = lastAtOrBefore(motion.t, t);
    setState(sampleAt(t));
    shownT = t;
    if (scrub.valueAsNumber !== k) scrub.value = String(k);
    shown(t, k);
  }

  /** Shows coarse sample k exactly (scrubber, plot click, stop); returns the limits that applied. */
  function showSample(k) {
    if (!motion) return [];
    const kk = Math.max(0, Math.min(motion.n - 1, k));
    const clamped = setState(sampleRow(motion.q, motion.n, kk));
    shownT = motion.t[kk];
    scrub.value = String(kk);
    shown(shownT, kk);
    view.flush();
    return clamped;
  }

  function tick(now) {
    if (!playing) return;
    if (!anchor.wall) anchor.wall = now;
    if (holdUntil !== null) {
      // At the end in loop mode: hold the last sample, then start over.
      if (now < holdUntil) return;
      holdUntil = null;
      if (!loopBox.checked) {
        pause();
        return;
      }
      if (!approachTo(0)) {
        pause();
        return;
      }
      anchor = { wall: now, t: 0 };
    }
    const speed = Number(speedSelect.value) || 1;
    const t = anchor.t + Math.max(0, now - anchor.wall) / 1000 * speed;
    if (leg) {
      if (t < leg.motion.tmax) {
        showLeg(t);
        return;
      }
      // The approach is made: the arm is where the motion goes on.
      const then = leg.then;
      showLeg(leg.motion.tmax);
      leg = null;
      anchor = { wall: now, t: then };
      showAt(then);
      return;
    }
    if (until !== null && t >= until) {
      showAt(until);
      pause();
      return;
    }
    // (until ≤ tmax, so a step never reaches the loop below.)
    if (t >= motion.tmax) {
      // The last sample is always shown, looping or not: it is where the motion ends.
      showAt(motion.tmax);
      if (loopBox.checked) holdUntil = now + LOOP_HOLD_MS;
      else pause();
      return;
    }
    showAt(t);
  }

  /**
   * Plays from the shown time (from the start when at the end); with
   * `until` (s), stops there instead of at the end (and does not loop).
   */
  function play({ until: stopAt = null } = {}) {
    if (!motion) return;
    if (shownT >= motion.tmax - 1e-12) shownT = 0;
    leg = null;
    if (!approachTo(shownT)) return;
    until = stopAt === null ? null : Math.min(stopAt, motion.tmax);
    playing = true;
    holdUntil = null;
    anchor = { wall: 0, t: leg ? 0 : shownT };
    setPlayButton();
    removeTicker = view.addTicker(tick);
    options.onPlaying?.(true);
  }

  function pause() {
    if (!playing) return;
    playing = false;
    if (leg) shownT = leg.then; // a paused approach goes on from where the arm is, with a new one
    leg = null;
    until = null;
    removeTicker?.();
    removeTicker = null;
    setPlayButton();
    options.onPlaying?.(false);
  }

  function setPlayButton() {
    setText(playBtn.querySelector('.btn-label') ?? playBtn, label(playing));
    playBtn.classList.toggle('is-playing', playing);
  }

  /** Pauses and shows sample k (the scrubber, a plot click, Stop); returns the limits that applied. */
  function scrubTo(k) {
    pause();
    return showSample(k);
  }

  playBtn.addEventListener('click', () => (playing ? pause() : play()));
  stopBtn.addEventListener('click', () => scrubTo(0));
  speedSelect.addEventListener('change', () => {
    if (playing) anchor = { wall: 0, t: shownT };
  });
  scrub.addEventListener('input', () => scrubTo(scrub.valueAsNumber));
  state.subscribe(() => {
    if (!writing) pause();
  });
  setPlayButton();

  return {
    /**
     * A new motion, stopped at its start (the arm stays where it is).
     * `plots` gets its playhead (null: none).
     */
    load(next, { plots: nextPlots = null } = {}) {
      pause();
      plots?.setTime(null, null);
      motion = next;
      plots = nextPlots;
      scrub.max = String(motion.n - 1);
      scrub.value = '0';
      shownT = 0;
      setText(timeOut, describe(0, 0, motion));
      plots?.setTime(null, null);
      options.onShow?.(null, null, motion);
    },
    /** Forgets the motion (nothing to play or scrub). */
    unload() {
      pause();
      plots?.setTime(null, null);
      motion = null;
      plots = null;
      scrub.max = '0';
      scrub.value = '0';
      shownT = 0;
      setText(timeOut, '');
      options.onShow?.(null, null, null);
    },
    play,
    pause,
    scrubTo,
    get playing() {
      return playing;
    },
    /** The loaded motion, or null. */
    get motion() {
      return motion;
    },
    /** The time (s) last shown. */
    get time() {
      return shownT;
    },
  };
}
