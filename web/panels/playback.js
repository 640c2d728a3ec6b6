// The A→B trajectory (paper step 5): endpoints, timing, profile, the limit
// check of the planned motion, the plots, the tip path in the 3D view
// (Figure 8) and CSV export; the transport (play/pause, stop, scrubber,
// speed, loop) is transport.js's, over this panel's plan.
//
// Every sample comes from the wasm module: jtraj/trapezoidal over the time
// vector the user chose (MATLAB's 0:step:T, colon(step, T), as the toolbox
// and the paper do, or timeVector(T, step), which ends exactly at T), plus a
// denser trajectory over the same span for smooth animation. Nothing is
// interpolated here: playback shows the last dense sample with t ≤ elapsed
// time.

import { colon, jtraj, trapezoidal, timeVector } from '../pkg/puma560.js';
import { ANGLE, LENGTH, fmt, parseNumber, setText } from '../core/format.js';
import { PRESETS } from './presets.js';
import { createTransport, sampleRow, thinTipPath } from '../motion/transport.js';
import { planApproach } from '../motion/approach.js';
import { download } from '../core/files.js';
import { t as msg, describeError } from '../i18n/index.js';
import { jointKinds } from '../core/models.js';

const DENSE_RATE_HZ = 120;
const MAX_SAMPLES = 5000;
const MAX_DENSE = 20000;

export { thinTipPath, MAX_TRAIL } from '../motion/transport.js';

export const PAPER = { a: 'qA', b: 'qB', duration: 2, step: 0.056, time: 'colon', profile: 'quintic' };

const PROFILES = {
  quintic: { gen: jtraj, get label() { return msg('traj.profile.quintic'); } },
  trapezoidal: { gen: trapezoidal, get label() { return msg('traj.profile.trapezoidal'); } },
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
    const qk = sampleRow(plan.q, plan.n, k);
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
  const arrives = fmt(tmax, 3);
  if (plan.time === 'colon') {
    return msg('traj.summaryColon', { n, step, duration, profile, arrives, short: tmax < duration - 1e-9 });
  }
  const last = plan.t[n - 1] - plan.t[n - 2];
  const lastStep = Math.abs(last - step) > 1e-9 ? fmt(last, 3) : null;
  return msg('traj.summaryExact', { n, step, duration, profile, arrives, lastStep });
}

// --- CSV export -------------------------------------------------------------------

/** The plan as CSV: t, q1…qn, qd1…qdn, qdd1…qddn, x, y, z (SI units), one row per sample. */
function planCsv(plan) {
  const dof = plan.q.length / plan.n;
  const head = ['t'];
  for (const p of ['q', 'qd', 'qdd']) for (let j = 1; j <= dof; j++) head.push(`${p}${j}`);
  head.push('x', 'y', 'z');
  const lines = [head.join(',')];
  for (let k = 0; k < plan.n; k++) {
    const row = [plan.t[k]];
    for (const arr of [plan.q, plan.qd, plan.qdd]) for (let j = 0; j < dof; j++) row.push(arr[k * dof + j]);
    for (let c = 0; c < 3; c++) row.push(plan.tip[k * 3 + c]);
    lines.push(row.map((v) => String(v)).join(','));
  }
  return `${lines.join('\n')}\n`;
}

// --- the panel --------------------------------------------------------------------

/**
 * Fills an endpoint select with the named poses (the paper's six with their labels, else the
 * arm's own) and a hidden "captured pose" option, which it returns.
 */
function endpointOptions(select, robot) {
  select.replaceChildren();
  const names = new Set(robot.namedPoses().map((p) => p.name));
  const paper = PRESETS.every((p) => names.has(p.name));
  for (const p of paper ? PRESETS : [...names].map((name) => ({ name, label: name }))) {
    const o = document.createElement('option');
    o.value = p.name;
    o.textContent = paper ? msg('traj.poseOption', { name: p.name, label: p.label, hint: p.hint }) : p.name;
    select.append(o);
  }
  const o = document.createElement('option');
  o.value = 'custom';
  o.textContent = msg('traj.captured');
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
    { state, view },
    {
      describe: (t, k, p) => msg('traj.time', { t: fmt(t, 3), of: fmt(p.tmax, 3), k: k + 1, n: p.n }),
      // The planned path is drawn once the motion is first shown (played, stepped, scrubbed):
      // the first view is the arm and its frames, not a path nobody has asked for yet.
      onShow: (t) => {
        if (t === null || trailShown || !plan) return; // (a motion loaded is not yet shown)
        trailShown = true;
        view.setTrail(plan.trail);
      },
      approach: (from, to) => planApproach(state.robot, from, to),
      onRefuse: (problem) => notices.warn(msg('transport.refused', { reason: describeError(problem, prefs) })),
    },
  );

  const au = () => ANGLE[prefs.get('angle')];
  /** The endpoint lists for the current arm; endpoints it has no pose of go to its first and last. */
  function fillEndpoints() {
    const names = state.robot.namedPoses().map((p) => p.name);
    for (const [which, end] of Object.entries(ends)) {
      const was = end.select.value;
      const keep = end.custom && end.custom.length === state.dof; // a captured pose of an arm of these joints
      if (!keep) end.custom = null;
      end.customOption = endpointOptions(end.select, state.robot);
      if (keep) {
        end.customOption.hidden = false;
        end.customOption.disabled = false;
        end.customOption.textContent = msg('traj.capturedAt', { end: which.toUpperCase() });
      }
      end.select.value = (keep && was === 'custom') || names.includes(was) ? was : (which === 'a' ? names[0] : names.at(-1)) ?? 'custom';
      if (end.select.value === 'custom' || end.select.value === '') {
        // An arm without named poses: both ends at the current pose until one is captured.
        end.custom = state.q;
        end.customOption.hidden = false;
        end.customOption.disabled = false;
        end.select.value = 'custom';
      }
    }
  }
  fillEndpoints();

  let plan = null; // see planMotion, plus a label for the CSV file name
  let trailShown = false; // the path is drawn once the motion has been shown

  function endpoint(which) {
    const end = ends[which];
    if (end.select.value === 'custom' && end.custom) return end.custom;
    return state.robot.named(end.select.value);
  }

  function showEndpointValues() {
    const u = au();
    const kinds = jointKinds(state.robot);
    const lu = LENGTH[prefs.get('length')];
    for (const which of ['a', 'b']) {
      const q = endpoint(which);
      // Angles in the angle unit (said once at the end), a prismatic joint's length with its unit.
      const values = Array.from(q, (v, i) => (kinds[i] === 'prismatic' ? `${fmt(lu.fromM(v), lu.digits)} ${lu.symbol}` : fmt(u.fromRad(v), u.id === 'deg' ? 1 : 3)));
      setText(ends[which].values, `[${values.join(', ')}]${u.id === 'deg' ? '°' : ' rad'}`);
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
      msg('traj.outside', { count, n: plan.n, from: fmt(plan.t[first], 3), joints: joints.map((j) => `J${j}`).join(', ') }),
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
    if (trailShown) view.setTrail(plan.trail);
    plots.setTrajectory(plan, plan.tip, { kinds: jointKinds(state.robot) });
    transport.load(plan, { plots });
    checkLimits();
    setText(summary, summaryText(plan));
    showEndpointValues();
    return true;
  }

  function exportCsv() {
    if (!plan) return;
    const filename = `puma560-${plan.label}-${plan.profile}.csv`;
    download(filename, planCsv(plan), 'text/csv');
    notices.info(msg('traj.exported', { n: plan.n, file: filename }));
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
    end.customOption.textContent = msg('traj.capturedAt', { end: which.toUpperCase() });
    end.select.value = 'custom';
    replan();
    notices.info(msg('traj.setToCurrent', { end: which.toUpperCase() }));
  }

  // --- wiring -----------------------------------------------------------------------
  for (const [which, end] of Object.entries(ends)) {
    end.select.addEventListener('change', () => replan());
    end.capture.addEventListener('click', () => capture(which));
  }
  for (const el of [durationBox, stepBox, timeSelect, profileSelect]) el.addEventListener('change', () => replan());
  $('traj-paper').addEventListener('click', () => {
    if (!state.robot.namedPoses().some((p) => p.name === PAPER.a)) return; // the paper's run is the PUMA560's
    setForm(PAPER);
    if (replan()) transport.scrubTo(0);
  });
  $('traj-export').addEventListener('click', exportCsv);

  // (The transport pauses itself when anything else moves the arm.)
  // Another arm (or an edited table, at every keystroke): planned again in a task of its own,
  // once for a burst of changes, so that an edit reaches the screen within a frame (3 ms saved).
  let replanning = 0;
  state.subscribe((_, { robotChanged }) => {
    if (!robotChanged) return;
    transport.pause();
    clearTimeout(replanning);
    replanning = setTimeout(() => {
      fillEndpoints();
      $('traj-paper').disabled = !state.robot.namedPoses().some((p) => p.name === PAPER.a);
      replan();
    }, 0);
  });
  prefs.subscribe((key) => (key === 'angle' || key === 'length') && showEndpointValues());

  if (state.robot.namedPoses().some((p) => p.name === PAPER.a)) setForm(PAPER);
  else $('traj-paper').disabled = true;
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
