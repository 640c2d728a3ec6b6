// Checking and running the taught program: robot.checkProgram for the
// problems, robot.planProgram for the motion, which goes to the same
// transport (transport.js) and plots (plots.js, with the move boundaries)
// as the A→B trajectory, and to the 3D view's tip path. Also "go to" a
// point (a one-move MoveJ program from the current pose, played through
// the same transport) and the jump to where a problem happens. Every q and
// every time comes from the wasm module.

import { createTransport, lastAtOrBefore, thinTipPath } from './transport.js';
import { createPlots } from './plots.js';
import { ANGLE, fmt } from './format.js';
import { describeClamps } from './presets.js';
import { el } from './dom.js';
import { t, describeError } from './i18n/index.js';
import { severity } from './problems.js';
import { planApproach, sameQ } from './approach.js';

/** The sample step of a checked program, s (the module's default). */
export const PLAN_DT = 0.01;
/** Few enough samples for the plots and the scrubber: a longer program is sampled more coarsely. */
const MAX_PLAN_SAMPLES = 100_000;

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
  const qdmax = (limit) => (limit === null ? null : Array(6).fill(limit));

  /** The check's options: the step (coarser for a long program) and the joint speed limit. */
  function options(limit) {
    const total = store.moves.reduce((s, m) => s + m.duration, 0);
    const dt = Math.max(PLAN_DT, total / MAX_PLAN_SAMPLES);
    return { total, dt, qdmax: qdmax(limit) };
  }

  /**
   * The problems of the store's `program` as run from where the arm is
   * (`here`): checked with the approach as move 0 (robot.withApproach)
   * unless the arm is at the start point, and given back numbered by the
   * store's moves (the approach's as move -1) and timed on the program's own
   * motion (the approach's on its own). `approach` is move 0's duration, s,
   * or null. A program the module refuses is checked as it is (and says why).
   */
  function checkFrom(robot, program, here, options) {
    let run = null;
    try {
      run = robot.withApproach(program, here, { qdmax: options.qdmax });
    } catch {
      /* an ill-formed program: its check says why */
    }
    const { problems } = robot.checkProgram(run ?? program, options);
    if (!run) return { problems, approach: null };
    const approach = run.moves[0].duration;
    const mine = (p) => (p.move === null ? p : { ...p, move: p.move - 1, t: p.move === 0 ? p.t : p.t - approach });
    return { problems: problems.map(mine), approach };
  }

  /**
   * Checks the store's program (speed limit in rad/s, or null) as run from
   * the arm's pose and plans it: the problems (robot.checkProgram) and,
   * unless it is malformed, the motion (robot.planProgram), loaded into the
   * transport and the plots.
   */
  function check(limit) {
    speedLimit = limit;
    const robot = state.robot;
    const here = state.q;
    const program = store.toProgram();
    const { total, dt, qdmax } = options(limit);
    let problems;
    let approach = null;
    let plan = null;
    try {
      ({ problems, approach } = checkFrom(robot, program, here, { dt, qdmax }));
      if (!problems.some((p) => p.kind === 'InvalidProgram')) plan = robot.planProgram(program, { dt, qdmax });
    } catch (e) {
      // Options the module refuses (too many samples): one problem for the whole program.
      problems = [{ kind: e.kind ?? 'Error', move: null, point: null, t: 0, joint: null, message: describeError(e, prefs), error: e }];
      plan = null;
    }
    let motion = null;
    if (plan && plan.n > 1) {
      motion = { ...plan, tmax: plan.t[plan.n - 1] };
      const p = plots.get();
      p.setTrajectory(plan, robot.tipPositions(plan.q), { ends: plan.ends });
      p.load();
      view.setTrail(thinTipPath(robot, plan.q));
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
    if (!result) return;
    result = null;
    loadProgram();
    plots.hide();
    onResult?.(null);
  }

  /** Whether the last check found no errors and there is a motion to run. */
  const runnable = () => Boolean(result?.motion) && !result.problems.some((p) => severity(p) === 'bad');

  /**
   * Before a run or a step from the program's start: checked again from
   * where the arm is now, when it moved since the check (its approach is
   * another move). Whether it can run.
   */
  function readyToRun() {
    if (!runnable()) return false;
    const atStart = transport.motion !== result.motion || transport.time === 0 || transport.time >= result.motion.tmax - 1e-12;
    if (atStart && !sameQ(state.q, result.from)) check(speedLimit);
    if (transport.motion !== result.motion) loadProgram();
    return runnable();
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
    get playing() {
      return transport.playing;
    },
    /** Whether a motion (the program's or a "go to") is loaded. */
    get loaded() {
      return transport.motion !== null;
    },
  };
}
