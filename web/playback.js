// The A→B trajectory (paper step 5): endpoints, timing, profile, transport
// (play/pause, stop, scrubber, speed, loop), the limit check of the planned
// motion, the plots, the tip path in the 3D view (Figure 8) and CSV export.
//
// Every sample comes from the wasm module: jtraj/trapezoidal over the time
// vector the user chose (MATLAB's 0:step:T, colon(step, T), as the toolbox
// and the paper do, or timeVector(T, step), which ends exactly at T), plus a
// denser trajectory over the same span for smooth animation. Nothing is
// interpolated here: playback shows the last dense sample with t ≤ elapsed
// time.

import { colon, jtraj, trapezoidal, timeVector } from './pkg/puma560.js';
import { ANGLE, fmt, parseNumber, setText } from './format.js';
import { PRESETS } from './presets.js';
import { t as msg, describeError } from './i18n/index.js';

const DENSE_RATE_HZ = 120;
const MAX_SAMPLES = 5000;
const MAX_DENSE = 20000;
/** How long a looping playback stays at B before it starts again from A (ms of wall time). */
const LOOP_HOLD_MS = 400;
/** The Viewer keeps at most this many trail points. */
export const MAX_TRAIL = 2000;

export const PAPER = { a: 'qA', b: 'qB', duration: 2, step: 0.056, time: 'colon', profile: 'quintic' };

const PROFILES = {
  quintic: { gen: jtraj, label: 'quintic (jtraj)' },
  trapezoidal: { gen: trapezoidal, label: 'trapezoidal (mtraj)' },
};

// --- planning ---------------------------------------------------------------------

/** Duration and step (s) from the two boxes, or throws an Error for the panel. */
function parseTiming(durationText, stepText) {
  const duration = parseNumber(durationText);
  const step = parseNumber(stepText);
  if (!(duration > 0)) throw new Error(msg('traj.durationPositive'));
  if (!(step > 0)) throw new Error(msg('traj.stepPositive'));
  if (step > duration) throw new Error(msg('traj.stepTooLong'));
  if (duration / step > MAX_SAMPLES) throw new Error(msg('traj.tooMany', { max: MAX_SAMPLES }));
  return { duration, step };
}

/**
 * The tool path through the joint vectors `qs` (n×6) as at most `max`
 * points (n×3, m), sampled evenly over the n vectors, first and last kept.
 */
export function thinTipPath(robot, qs, max = MAX_TRAIL) {
  const n = qs.length / 6;
  if (n <= max) return robot.tipPositions(qs);
  const m = Math.max(2, max);
  const picked = new Float64Array(m * 6);
  for (let i = 0; i < m; i++) {
    const k = Math.round((i * (n - 1)) / (m - 1));
    picked.set(qs.subarray(k * 6, k * 6 + 6), i * 6);
  }
  return robot.tipPositions(picked);
}

/**
 * Plans the motion from `qa` to `qb`: the coarse samples the user asked
 * for (plots, scrubber, CSV) and a dense trajectory over the same span
 * (playback, tip path). Throws an Error when the wasm module refuses.
 */
function planMotion(robot, { qa, qb, duration, step, time, profile }, prefs) {
  const { gen } = PROFILES[profile];
  let coarse;
  let dense;
  try {
    const t = time === 'colon' ? colon(step, duration) : timeVector(duration, step);
    coarse = gen(qa, qb, t, undefined, undefined);
    const tmax = t[t.length - 1];
    const denseStep = Math.max(tmax / MAX_DENSE, Math.min(1 / DENSE_RATE_HZ, tmax));
    dense = gen(qa, qb, timeVector(tmax, denseStep), undefined, undefined);
  } catch (e) {
    throw new Error(msg('traj.planFailed', { detail: describeError(e, prefs) }));
  }
  const q = coarse.q;
  const t = coarse.t;
  const denseQ = dense.q;
  return {
    n: coarse.n,
    t,
    q,
    qd: coarse.qd,
    qdd: coarse.qdd,
    tip: robot.tipPositions(q),
    trail: thinTipPath(robot, denseQ),
    denseT: dense.t,
    denseQ,
    tmax: t[coarse.n - 1],
    duration,
    step,
    time,
    profile,
  };
}

/** Which samples of `plan` are outside the limits of `robot`: {count, first, joints}. */
function limitViolations(robot, plan) {
  let first = -1;
  let count = 0;
  const joints = new Set();
  for (let k = 0; k < plan.n; k++) {
    const qk = plan.q.subarray(k * 6, k * 6 + 6);
    if (!robot.withinLimits(qk)) {
      if (first < 0) first = k;
      count++;
      for (const c of robot.clamp(qk).clamped) joints.add(c.joint);
    }
  }
  return { count, first, joints: [...joints].sort() };
}

/** The line under the timing fields: which sample mode is active and what it gives. */
function summaryText(plan) {
  const { n, tmax, duration, step } = plan;
  const profile = PROFILES[plan.profile].label;
  const arrives = `the arm arrives at B at t = ${fmt(tmax, 3)} s`;
  if (plan.time === 'colon') {
    const range = `MATLAB's 0:${step}:${duration}`;
    const short = tmax < duration - 1e-9
      ? ` — the colon range stops short of ${duration} s, and the toolbox scales the motion to max(t)`
      : '';
    return `${n} samples at ${range}, ${profile}; ${arrives}${short}.`;
  }
  const last = plan.t[n - 1] - plan.t[n - 2];
  const steps = Math.abs(last - step) > 1e-9 ? `every ${step} s, the last step ${fmt(last, 3)} s` : `every ${step} s`;
  return `${n} samples ending exactly at T = ${duration} s (${steps}), ${profile}; ${arrives}.`;
}

// --- CSV export -------------------------------------------------------------------

/** The plan as CSV: t, q1…q6, qd1…qd6, qdd1…qdd6, x, y, z (SI units), one row per sample. */
function planCsv(plan) {
  const head = ['t'];
  for (const p of ['q', 'qd', 'qdd']) for (let j = 1; j <= 6; j++) head.push(`${p}${j}`);
  head.push('x', 'y', 'z');
  const lines = [head.join(',')];
  for (let k = 0; k < plan.n; k++) {
    const row = [plan.t[k]];
    for (const arr of [plan.q, plan.qd, plan.qdd]) for (let j = 0; j < 6; j++) row.push(arr[k * 6 + j]);
    for (let c = 0; c < 3; c++) row.push(plan.tip[k * 3 + c]);
    lines.push(row.map((v) => String(v)).join(','));
  }
  return `${lines.join('\n')}\n`;
}

/** Offers `text` as a download named `filename`. */
function download(filename, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

// --- transport --------------------------------------------------------------------

/** Last index with times[i] ≤ t (binary search over sample times). */
function lastAtOrBefore(times, t) {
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

/**
 * Play/pause, stop, speed, loop and the scrubber over one plan at a time.
 * @param {object} els {playBtn, stopBtn, speedSelect, loopBox, scrub, timeOut}
 * @param {object} deps {state, view, plots}
 */
function createTransport({ playBtn, stopBtn, speedSelect, loopBox, scrub, timeOut }, { state, view, plots }) {
  let plan = null;
  let playing = false;
  let shownT = 0;
  let anchor = null; // {wall, t} while playing
  let removeTicker = null;
  let holdUntil = null; // wall time (ms) until which a loop stays at B

  function showTime(t, k) {
    setText(timeOut, `t = ${fmt(t, 3)} s of ${fmt(plan?.tmax, 3)} s · sample ${k + 1} of ${plan?.n ?? 0}`);
  }

  /** Shows the trajectory at time t during playback (dense samples). */
  function showAt(t) {
    const k = lastAtOrBefore(plan.t, t);
    if (t >= plan.tmax) {
      state.set(plan.q.subarray((plan.n - 1) * 6, plan.n * 6), 'playback');
    } else {
      const d = lastAtOrBefore(plan.denseT, t);
      state.set(plan.denseQ.subarray(d * 6, d * 6 + 6), 'playback');
    }
    shownT = t;
    if (scrub.valueAsNumber !== k) scrub.value = String(k);
    showTime(t, k);
    plots.setTime(t, k);
  }

  /** Shows coarse sample k exactly (scrubber, plot click, stop). */
  function showSample(k) {
    if (!plan) return;
    const kk = Math.max(0, Math.min(plan.n - 1, k));
    state.set(plan.q.subarray(kk * 6, kk * 6 + 6), 'playback');
    shownT = plan.t[kk];
    scrub.value = String(kk);
    showTime(shownT, kk);
    plots.setTime(shownT, kk);
    view.flush();
  }

  function tick(now) {
    if (!playing) return;
    if (!anchor.wall) anchor.wall = now;
    if (holdUntil !== null) {
      // At B in loop mode: hold the last sample, then start over from A.
      if (now < holdUntil) return;
      holdUntil = null;
      if (!loopBox.checked) {
        pause();
        return;
      }
      anchor = { wall: now, t: 0 };
    }
    const speed = Number(speedSelect.value) || 1;
    const t = anchor.t + Math.max(0, now - anchor.wall) / 1000 * speed;
    if (t >= plan.tmax) {
      // The last sample is always shown, looping or not: it is B.
      showAt(plan.tmax);
      if (loopBox.checked) holdUntil = now + LOOP_HOLD_MS;
      else pause();
      return;
    }
    showAt(t);
  }

  function play() {
    if (!plan) return;
    if (shownT >= plan.tmax - 1e-12) shownT = 0;
    playing = true;
    holdUntil = null;
    anchor = { wall: 0, t: shownT };
    setPlayButton();
    removeTicker = view.addTicker(tick);
  }

  function pause() {
    if (!playing) return;
    playing = false;
    removeTicker?.();
    removeTicker = null;
    setPlayButton();
  }

  function setPlayButton() {
    setText(playBtn.querySelector('.btn-label'), playing ? 'Pause' : 'Play');
    playBtn.classList.toggle('is-playing', playing);
  }

  /** Pauses and shows sample k (the scrubber, a plot click, Stop). */
  function scrubTo(k) {
    pause();
    showSample(k);
  }

  playBtn.addEventListener('click', () => (playing ? pause() : play()));
  stopBtn.addEventListener('click', () => scrubTo(0));
  speedSelect.addEventListener('change', () => {
    if (playing) anchor = { wall: 0, t: shownT };
  });
  scrub.addEventListener('input', () => scrubTo(scrub.valueAsNumber));

  return {
    /** A new plan, stopped at its start (the arm stays where it is). */
    load(next) {
      pause();
      plan = next;
      scrub.max = String(plan.n - 1);
      scrub.value = '0';
      shownT = 0;
      showTime(0, 0);
      plots.setTime(null, null);
    },
    pause,
    scrubTo,
    get playing() {
      return playing;
    },
  };
}

// --- the panel --------------------------------------------------------------------

/** Fills an endpoint select with the named poses and a hidden "captured pose" option. */
function endpointOptions(select) {
  for (const p of PRESETS) {
    const o = document.createElement('option');
    o.value = p.name;
    o.textContent = `${p.name} — ${p.label}${p.hint ? ` (${p.hint})` : ''}`;
    select.append(o);
  }
  const o = document.createElement('option');
  o.value = 'custom';
  o.textContent = 'captured pose';
  o.hidden = true;
  o.disabled = true;
  select.append(o);
  return o;
}

/**
 * @param {HTMLElement} root the trajectory panel
 * @param {object} deps {state, prefs, notices, view, plots}
 */
export function createPlayback(root, { state, prefs, notices, view, plots }) {
  const $ = (id) => root.querySelector(`#${id}`);
  const ends = {
    a: { select: $('traj-a'), capture: $('traj-a-current'), values: $('traj-a-values'), custom: null },
    b: { select: $('traj-b'), capture: $('traj-b-current'), values: $('traj-b-values'), custom: null },
  };
  const durationBox = $('traj-duration');
  const stepBox = $('traj-step');
  const timeSelect = $('traj-time');
  const profileSelect = $('traj-profile');
  const summary = $('traj-summary');
  const warning = $('traj-warning');
  const transport = createTransport(
    {
      playBtn: $('traj-play'),
      stopBtn: $('traj-stop'),
      speedSelect: $('traj-speed'),
      loopBox: $('traj-loop'),
      scrub: $('traj-scrub'),
      timeOut: $('traj-time-readout'),
    },
    { state, view, plots },
  );

  const au = () => ANGLE[prefs.get('angle')];
  for (const end of Object.values(ends)) end.customOption = endpointOptions(end.select);

  let plan = null; // see planMotion, plus a label for the CSV file name

  function endpoint(which) {
    const end = ends[which];
    if (end.select.value === 'custom' && end.custom) return end.custom;
    return state.robot.named(end.select.value);
  }

  function showEndpointValues() {
    const u = au();
    for (const which of ['a', 'b']) {
      const q = endpoint(which);
      setText(ends[which].values, `[${Array.from(q, (v) => fmt(u.fromRad(v), u.id === 'deg' ? 1 : 3)).join(', ')}]${u.id === 'deg' ? '°' : ' rad'}`);
    }
  }

  function setWarning(text) {
    setText(warning, text);
    warning.hidden = text === '';
  }

  /** Reports samples of the plan outside the model's limits (off-line program check). */
  function checkLimits() {
    const { count, first, joints } = limitViolations(state.robot, plan);
    if (count === 0) {
      setWarning('');
      return;
    }
    setWarning(
      `${count} of ${plan.n} samples (from t = ${fmt(plan.t[first], 3)} s) are outside the joint limits of this model at ${joints.map((j) => `J${j}`).join(', ')}; the arm stops at the limit there.`,
    );
  }

  /** Plans from the form and shows the result; false (with a warning) if it cannot. */
  function replan() {
    transport.pause();
    let next;
    try {
      const timing = parseTiming(durationBox.value, stepBox.value);
      next = planMotion(state.robot, {
        qa: endpoint('a'),
        qb: endpoint('b'),
        ...timing,
        time: timeSelect.value,
        profile: profileSelect.value === 'trapezoidal' ? 'trapezoidal' : 'quintic',
      }, prefs);
    } catch (e) {
      setWarning(describeError(e, prefs));
      return false;
    }
    const name = (which) => (ends[which].select.value === 'custom' ? which.toUpperCase() : ends[which].select.value);
    plan = { ...next, label: `${name('a')}-to-${name('b')}` };
    view.setTrail(plan.trail);
    plots.setTrajectory(plan, plan.tip);
    transport.load(plan);
    checkLimits();
    setText(summary, summaryText(plan));
    showEndpointValues();
    return true;
  }

  function exportCsv() {
    if (!plan) return;
    const filename = `puma560-${plan.label}-${plan.profile}.csv`;
    download(filename, planCsv(plan), 'text/csv');
    notices.info(`Exported ${plan.n} samples as ${filename} (SI units: s, rad, rad/s, rad/s², m).`);
  }

  function setForm(p) {
    ends.a.select.value = p.a;
    ends.b.select.value = p.b;
    durationBox.value = String(p.duration);
    stepBox.value = String(p.step);
    timeSelect.value = p.time;
    profileSelect.value = p.profile;
  }

  function capture(which) {
    const end = ends[which];
    end.custom = state.q;
    end.customOption.hidden = false;
    end.customOption.disabled = false;
    end.customOption.textContent = `captured pose (${which.toUpperCase()})`;
    end.select.value = 'custom';
    replan();
    notices.info(`${which.toUpperCase()} set to the current pose.`);
  }

  // --- wiring -----------------------------------------------------------------------
  for (const [which, end] of Object.entries(ends)) {
    end.select.addEventListener('change', () => replan());
    end.capture.addEventListener('click', () => capture(which));
  }
  for (const el of [durationBox, stepBox, timeSelect, profileSelect]) el.addEventListener('change', () => replan());
  $('traj-paper').addEventListener('click', () => {
    setForm(PAPER);
    if (replan()) transport.scrubTo(0);
  });
  $('traj-export').addEventListener('click', exportCsv);

  state.subscribe((_, { source, robotChanged }) => {
    if (robotChanged) replan();
    else if (source !== 'playback') transport.pause(); // the user took over
  });
  prefs.subscribe((key) => key === 'angle' && showEndpointValues());

  setForm(PAPER);
  replan();

  return {
    scrubTo: transport.scrubTo,
    get playing() {
      return transport.playing;
    },
    get plan() {
      return plan;
    },
  };
}
