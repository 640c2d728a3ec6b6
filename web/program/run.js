// Checking and running the taught program: robot.checkProgram for the
// problems, robot.planProgram for the motion, which goes to the same
// transport (transport.js) and plots (plots.js, with the move boundaries)
// as the A→B trajectory, and to the 3D view's tip path. Also "go to" a
// point (a one-move MoveJ program from the current pose, played through
// the same transport) and the jump to where a problem happens. Every q and
// every time comes from the wasm module.

import { createTransport, lastAtOrBefore } from '../motion/transport.js';
import { createPlots } from '../panels/plots.js';
import { ANGLE, fmt } from '../core/format.js';
import { describeClamps } from '../panels/presets.js';
import { el } from '../core/dom.js';
import { checkAndPlan, sampleCount } from './check.js';
import { t, describeError } from '../i18n/index.js';
import { severity } from '../core/problems.js';
import { planApproach, sameQ } from '../motion/approach.js';
import { jointKinds } from '../core/models.js';

/** The sample step of a checked program, s (the module's default). */
export const PLAN_DT = 0.01;
/**
 * Few enough samples for the plots and the scrubber: a longer program is
 * sampled more coarsely. Drawing the plan's plots is on the page's thread:
 * 100,000 samples took 3.3 s there (plots.js build + uPlot, profiled with a
 * 100-point, 1000-move program), so 20,000.
 */
const MAX_PLAN_SAMPLES = 20_000;
/**
 * The most samples checked on the page's own thread; a longer program goes
 * to the worker (programWorker.js). checkProgram + planProgram cost about
 * 7 + 7 µs a sample in Node here (10,000 samples: 72 + 72 ms), so this is
 * about 15 ms, and an edit of a short program shows its check at once.
 */
export const INLINE_SAMPLES = 1000;

/** The plots of the program, built in `host` the first time there is a plan. */
function programPlots(host, { prefs, onScrub }) {
  let plots = null;
  return {
    get() {
      if (!plots) {
        const figure = (n, key, caption) => el('figure', {},
          el('figcaption', {}, el('b', { textContent: t('program.figure', { n }) }), ` ${caption}`),
          el('div', { className: 'plot-host', dataset: { plot: key } }));
        const grid = el('div', { className: 'plots' },
          figure(5, 'q', t('program.fig5')),
          figure(6, 'qd', t('program.fig6')),
          figure(7, 'xyz', t('program.fig7')));
        host.append(grid, el('p', { className: 'note', textContent: t('program.fig8') }));
        plots = createPlots(grid, { prefs, onScrub });
      }
      host.hidden = false;
      return plots;
    },
    hide() {
      host.hidden = true;
    },
  };
}

/**
 * @param {object} els {playBtn, stepBtn, stopBtn, speedSelect, loopBox, scrub, timeOut, plotsHost}
 * @param {object} ctx {state, prefs, view, store, notices, onResult(result), onPlaying(playing), onShowMove(index|null)}
 */
export function createProgramRunner(els, { state, prefs, view, store, notices, onResult, onPlaying, onShowMove }) {
  // {problems, plan, motion, total, approach, from} of the last check, or null. `approach`
  // is the duration (s) of move 0, the approach from `from` (the arm's pose when it was
  // checked) to the start, or null when the arm was at the start. Problems are numbered
  // by the store's moves (0-based; the approach's are move -1) and timed on the motion,
  // which is the program's own: the transport plays the approach first (transport.js).
  let result = null;
  let shownMove = null;
  let speedLimit = null; // rad/s of the last check, or null

  const transport = createTransport(els, { state, view }, {
    label: (playing) => t(playing ? 'program.pause' : 'program.run'),
    describe: (time, k, m) => (m.goTo
      ? t('program.goToTime', { name: m.goTo, t: fmt(time, 2), of: fmt(m.tmax, 2) })
      : t('program.time', { t: fmt(time, 2), of: fmt(m.tmax, 2), move: m.move[k] + 1, moves: m.ends.length })),
    // Move 0 of the check: the same MoveJ from the same pose at the same pace.
    approach: (from, to) => planApproach(state.robot, from, to, { qdmax: qdmax(speedLimit) }),
    onRefuse: (problem) => notices.warn(t('transport.refused', { reason: describeError(problem, prefs) })),
    onShow: (_, k, m) => {
      const i = m && !m.goTo && k !== null ? m.move[k] : null;
      if (i !== shownMove) {
        shownMove = i;
        onShowMove?.(i);
      }
    },
    onPlaying: (playing) => {
      // A finished (or paused) "go to" gives the transport back to the program; the arm stays.
      if (!playing && transport.motion?.goTo) loadProgram();
      onPlaying?.(playing);
    },
  });
  const plots = programPlots(els.plotsHost, { prefs, onScrub: (k) => showSample(k) });

  function loadProgram() {
    if (result?.motion) transport.load(result.motion, { plots: plots.get() });
    else transport.unload();
  }

  function showSample(k) {
    if (!result?.motion) return [];
    if (transport.motion !== result.motion) loadProgram();
    return transport.scrubTo(k);
  }

  /** The joint speed limits (rad/s, six) of a speed limit (rad/s, or null). */
  const qdmax = (limit) => (limit === null ? null : Array(state.robot.dof).fill(limit));

  /** The check's options: the step (coarser for a long program) and the joint speed limit. */
  function options(limit) {
    const total = store.moves.reduce((s, m) => s + m.duration, 0);
    const dt = Math.max(PLAN_DT, total / MAX_PLAN_SAMPLES);
    return { total, dt, qdmax: qdmax(limit) };
  }

  /** The worker that checks long programs (made on the first one), or null once it failed. */
  let worker;
  let lastId = 0; // the newest check; an older answer is dropped
  const waiting = new Map(); // id → resolve, for the worker's answers
  let checking = false; // a check is running in the worker

  function checker() {
    if (worker !== undefined) return worker;
    try {
      worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    } catch {
      worker = null;
      return worker;
    }
    const failed = () => {
      worker?.terminate();
      worker = null;
      for (const resolve of waiting.values()) resolve({ failed: true });
      waiting.clear();
    };
    worker.addEventListener('error', failed);
    worker.addEventListener('messageerror', failed);
    worker.addEventListener('message', ({ data }) => {
      const resolve = waiting.get(data.id);
      waiting.delete(data.id);
      if (data.failed) failed();
      resolve?.(data);
    });
    return worker;
  }

  /** checkAndPlan in the worker; resolves to its result, or to {failed} when the worker cannot. */
  function inWorker(w, program, opts, here) {
    const id = lastId;
    return new Promise((resolve) => {
      waiting.set(id, resolve);
      w.postMessage({ id, model: state.robot.toJson(), program, options: opts, here: Array.from(here) });
    });
  }

  /**
   * Checks the store's program (speed limit in rad/s, or null) as run from
   * the arm's pose and plans it: the problems (robot.checkProgram, with the
   * approach as move 0: programCheck.js) and, unless it is malformed, the
   * motion (robot.planProgram), loaded into the transport and the plots.
   * A program of at most INLINE_SAMPLES samples is checked at once and its
   * result returned; a longer one in the worker, so that the page keeps
   * answering: then a Promise of the result (null when a newer check or an
   * edit overtook it), and `checking` is true until it arrives.
   */
  function check(limit) {
    speedLimit = limit;
    const here = state.q;
    const program = store.toProgram();
    const { total, dt, qdmax } = options(limit);
    const opts = { dt, qdmax };
    const id = ++lastId;
    const w = sampleCount(program.moves, dt) > INLINE_SAMPLES ? checker() : null;
    if (!w) return apply(checkAndPlan(state.robot, program, opts, here), total, here);
    checking = true;
    return inWorker(w, program, opts, here).then((out) => {
      if (id !== lastId) return null;
      checking = false;
      // A worker that could not start: the page checks in place (blocking, but right).
      return apply(out.failed ? checkAndPlan(state.robot, program, opts, here) : out, total, here);
    });
  }

  /** Takes a checkAndPlan result (of the arm at `here`) as the current check: the transport, the plots, the trail. */
  function apply(out, total, here) {
    let { problems, plan } = out;
    const approach = out.approach ?? null;
    if (out.error) {
      // Options the module refuses (too many samples): one problem for the whole program.
      const e = out.error;
      problems = [{ kind: e.kind, move: null, point: null, t: 0, joint: null, message: describeError(e, prefs), error: e }];
      plan = null;
    }
    let motion = null;
    if (plan && plan.n > 1) {
      motion = { ...plan, tmax: plan.t[plan.n - 1] };
      const p = plots.get();
      p.setTrajectory(plan, out.tips, { ends: plan.ends, kinds: jointKinds(state.robot) });
      p.load();
      view.setTrail(out.trail);
    } else {
      plots.hide();
    }
    result = { problems, plan, motion, total, approach, from: here };
    loadProgram();
    onResult?.(result);
    return result;
  }

  /** Forgets the last check (the program changed and is not being checked). */
  function forget() {
    lastId++; // a check still running in the worker is for the old program
    checking = false;
    if (!result) return;
    result = null;
    loadProgram();
    plots.hide();
    onResult?.(null);
  }

  /** Whether the last check found no errors and there is a motion to run. */
  // (The approach's own problems, move -1, do not: they depend on where the arm is, and Run
  // checks them again from there and refuses with the reason.)
  const runnable = () => Boolean(result?.motion) && !result.problems.some((p) => p.move !== -1 && severity(p) === 'bad');

  /**
   * Before a run or a step from the program's start: checked again from
   * where the arm is now, when it moved since the check (its approach is
   * another move). Whether it can run.
   */
  function readyToRun() {
    if (!runnable()) return false;
    const atStart = transport.motion !== result.motion || transport.time === 0 || transport.time >= result.motion.tmax - 1e-12;
    if (atStart && !sameQ(state.q, result.from)) check(speedLimit);
    if (!runnable()) return false;
    const blocked = atStart && result.problems.find((p) => p.move === -1 && severity(p) === 'bad');
    if (blocked) {
      notices.warn(t('transport.refused', { reason: describeError(blocked, prefs) }));
      return false;
    }
    if (transport.motion !== result.motion) loadProgram();
    return true;
  }

  function run() {
    if (!readyToRun()) return;
    transport.play();
  }

  /** Plays from where it is to the end of the current move (from the start at the end). */
  function step() {
    transport.pause();
    if (!readyToRun()) return;
    const { ends, tmax } = result.motion;
    const now = transport.time;
    const until = now >= tmax - 1e-12 ? ends[0] : ends.find((e) => e > now + 1e-9) ?? tmax;
    transport.play({ until });
  }

  /** Shows the arm where `problem` happens in the last check's plan (the state clamps into the limits). */
  function jumpTo(problem) {
    if (!result?.motion) return;
    const k = lastAtOrBefore(result.motion.t, problem.t);
    const clamped = showSample(k);
    const u = ANGLE[prefs.get('angle')];
    if (clamped.length > 0) notices.info(t('program.jumpedClamped', { t: fmt(result.motion.t[k], 2), list: describeClamps(clamped, u) }));
  }

  /** A MoveJ from the current pose to the point `name`, played through the transport. */
  function goTo(name, say = notices) {
    const point = store.point(name);
    if (!point) return;
    const here = state.q;
    const robot = state.robot;
    const u = ANGLE[prefs.get('angle')];
    let outside = [];
    try {
      if (!robot.withinLimits(point.q)) outside = robot.clamp(point.q).clamped;
    } catch {
      /* the plan below says why */
    }
    if (outside.length === 0 && point.q.every((v, i) => v === here[i])) {
      say.info(t('points.alreadyThere', { name }));
      return;
    }
    let approach;
    try {
      approach = planApproach(robot, here, robot.clamp(point.q).q, { qdmax: qdmax(speedLimit) });
    } catch (e) {
      say.warn(describeError(e, prefs));
      return;
    }
    if (approach.problem) {
      say.warn(t('points.goToBlocked', { name, reason: describeError(approach.problem, prefs) }));
      return;
    }
    if (outside.length > 0) say.warn(t('points.goToOutside', { name, list: describeClamps(outside, u) }));
    if (!approach.motion) return;
    transport.load({ ...approach.motion, goTo: name }, { plots: null });
    transport.play();
  }

  return {
    check,
    forget,
    run,
    step,
    jumpTo,
    goTo,
    pause: transport.pause,
    runnable,
    get result() {
      return result;
    },
    /** Whether a check is running in the worker (its result not there yet). */
    get checking() {
      return checking;
    },
    get playing() {
      return transport.playing;
    },
    /** Whether a motion (the program's or a "go to") is loaded. */
    get loaded() {
      return transport.motion !== null;
    },
  };
}
