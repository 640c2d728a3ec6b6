// Builds the page once the wasm module is ready: the state, then each panel
// around it. Panels talk to each other only through the state (q, model)
// and the display preferences.

import { createState, createPrefs } from './core/state.js';
import { createNotices } from './core/notices.js';
import { parseQuery, jointValues } from './core/url.js';
import { ANGLE, LENGTH, fmtAngle, setText } from './core/format.js';
import { createView } from './view/view.js';
import { createJointPanel } from './panels/joints.js';
import { createJogPanel } from './panels/jog.js';
import { createReadout } from './panels/readout.js';
import { createChainPanel } from './panels/chain.js';
import { createDhEditor } from './panels/dhEditor.js';
import { createPresets, describeClamps } from './panels/presets.js';
import { models, makeRobot, modelInfo, programRobot, jointKinds } from './core/models.js';
import { Robot } from './pkg/puma560.js';
import { createIkPanel } from './panels/ik.js';
import { createPlayback } from './panels/playback.js';
import { createPlots } from './panels/plots.js';
import { createProgramStore } from './program/store.js';
import { createProgramStorage } from './program/storage.js';
import { isFramed } from './core/webStorage.js';
import { createPointsPanel } from './panels/points.js';
import { createProgramPanel } from './panels/program.js';
import { createGoal } from './course/goal.js';
import { createGhosts } from './view/ghosts.js';
import { createDrag } from './view/drag.js';
import { createExercisePanel } from './panels/exercise.js';
import { createLink, isOwnProgram } from './course/link.js';
import { startHost } from './course/host.js';
import { readProgram } from './program/storage.js';
import { unpackProgram } from './program/packing.js';
import { parsePanels, defaultPanels, applyPanels } from './core/layout.js';
import { CATALOGUES, t, describeError, setArmWords } from './i18n/index.js';
import { startLanguage, wireLanguageSwitch } from './i18n/dom.js';

export function start(pkg, status) {
  const $ = (id) => document.getElementById(id);
  startLanguage(); // before anything builds its words
  const notices = createNotices($('notices'));
  const query = parseQuery(location.search, { models: models() });

  if (query.embed) {
    document.body.classList.add('embed');
    $('show-trail').checked = false; // no trajectory panel, so no planned path
  }
  applyPanels(query.panels, { embed: query.embed });
  $('app').hidden = false;
  status.hidden = true;

  // The arm the link names (the paper's Table 1 by default), at the paper's pose A or the arm's first named pose.
  const modelId = query.model ?? 'used';
  const robot = makeRobot(modelId);
  setArmWords({ paper: modelInfo(modelId)?.group === 'paper' }); // before any panel words the arm
  const prefs = createPrefs({ angle: query.unit, length: query.length });
  const poses = robot.namedPoses();
  const state = createState(robot, (poses.find((p) => p.name === 'qA') ?? poses[0])?.q ?? new Float64Array(robot.dof));

  const view = createView($('view'), state);
  const flush = view.flush;
  createDrag(view, $('drag-reason'), { state, prefs, flush });

  // Each panel's notices appear in its own area, below its controls.
  const jointNotices = notices.at($('joints-notices'));
  createJointPanel($('joint-rows'), { state, prefs, notices: jointNotices, flush, drawWith: view.drawWith });
  createJogPanel($('jog-panel'), { state, prefs, notices, flush, drawWith: view.drawWith });
  const presets = createPresets({ buttons: $('presets'), modelSelect: $('model'), dhBody: $('dh-body') }, { state, prefs, notices: jointNotices, flush, drawWith: view.drawWith, model: modelId });
  createReadout($('readout-panel'), { state, prefs, notices: notices.at($('readout-notices')) });
  createChainPanel($('chain-panel'), { state, prefs, view });
  createDhEditor($('dh-editor'), { state, prefs, presets, notices });
  const ghosts = createGhosts(view);
  createIkPanel($('ik-panel'), { state, prefs, notices: notices.at($('ik-notices')), flush, view, ghosts });

  let playback = null;
  const plots = createPlots($('plots'), { prefs, onScrub: (k) => playback?.scrubTo(k) });
  playback = createPlayback($('traj-panel'), { state, prefs, notices: notices.at($('traj-notices')), view, plots });

  // Taught points and the program built from them, kept in this browser.
  const store = createProgramStore({ robot: () => programRobot(presets.model) });
  const program = createProgramPanel($('program-panel'), { state, prefs, notices, flush, view, store });
  createPointsPanel($('points-panel'), { state, prefs, notices, flush, view, store, goTo: program.goTo, ghosts });
  // A framed pendant (a course page's embed) keeps its program in the frame: it
  // neither restores nor overwrites the one the student saved here (programStorage.js).
  const framed = isFramed();
  const storage = createProgramStorage({ store, robot: () => state.robot, notices: notices.at($('program-notices')), framed });
  // A program in a link from elsewhere wins over the one this browser kept;
  // on a reload of the page's own link the kept one is the newer.
  const linkProgram = query.prog !== null && (framed || !isOwnProgram(query.prog));
  if (!linkProgram) storage.restore();
  // Each arm keeps its own taught points and program (programStorage.js).
  state.subscribe((_, { robotChanged }) => robotChanged && storage.switchArm());

  // Which panels show (?panels=, or the host's config).
  let panels = query.panels ?? defaultPanels(query.embed);
  let link = null; // the address bar's writer, made once the goal exists
  const layout = {
    parse: parsePanels,
    apply(next) {
      panels = next.slice();
      applyPanels(panels, { embed: query.embed });
      link?.schedule();
    },
    get current() {
      return panels.slice();
    },
    isDefault: (embed) => sameSet(panels, defaultPanels(embed)),
  };
  layout.apply(panels);

  // The exercise: its goal, the status over the view, the teacher's panel, the link.
  const goal = createGoal({ state, view, ghosts });
  link = createLink({ state, prefs, goal, store, presets, layout, keep: { embed: query.embed, origin: query.origin }, framed });
  createExercisePanel($('exercise-panel'), $('goal-status'), { state, prefs, goal, link, notices });

  // The language switch reloads the page in the other language with the same state.
  const relaunch = async (changes) => {
    location.replace(await link.href(changes));
  };
  wireLanguageSwitch($('lang'), (code) => relaunch({ lang: code }));

  // View options and reset.
  for (const box of document.querySelectorAll('.view-toolbar input[data-part]')) {
    view.setVisible(box.dataset.part, box.checked);
    box.addEventListener('change', () => view.setVisible(box.dataset.part, box.checked));
  }
  $('reset-view').addEventListener('click', () => view.resetView());

  // Unit toggles.
  for (const r of document.querySelectorAll('input[name="angle-unit"]')) {
    r.checked = r.value === prefs.get('angle');
    r.addEventListener('change', () => r.checked && prefs.set('angle', r.value));
  }
  for (const r of document.querySelectorAll('input[name="length-unit"]')) {
    r.checked = r.value === prefs.get('length');
    r.addEventListener('change', () => r.checked && prefs.set('length', r.value));
  }
  const unitNames = () => {
    for (const el of document.querySelectorAll('.angle-unit-name')) setText(el, t(`unit.${prefs.get('angle')}`));
  };
  prefs.subscribe(unitNames);
  unitNames();

  // The state in the URL: model, pose (clamped into the limits), exercise, program.
  // One notice for all of the link's problems (the page shows three notices at most).
  if (query.problems.length > 0) notices.warn(query.problems.join(' '));
  if (query.q) {
    const clamped = state.set(query.q, 'url');
    if (clamped.length > 0) notices.warn(t('url.clamped', { list: describeClamps(clamped, ANGLE[prefs.get('angle')], { robot: state.robot, length: LENGTH[prefs.get('length')] }) }));
  }
  if (query.goal) {
    try {
      goal.set({ ...query.goal, tol: query.tol ?? undefined });
    } catch (e) {
      notices.warn(t('url.goalRefused', { detail: describeError(e, prefs) }));
    }
  }
  if (query.lock.length > 0) state.lock(query.lock);
  // An edited DH table in the link (dh=): the arm first, then its pose (q= of its joints), then its program.
  const armReady = query.dh === null ? Promise.resolve() : unpackProgram(query.dh).then((text) => {
    presets.setEdited(Robot.fromJson(text));
    if (query.rawQ !== null) {
      const read = jointValues(query.rawQ, jointKinds(state.robot), { unit: query.unit, length: query.length });
      if (read.problem) notices.warn(read.problem);
      else state.set(read.q, 'url');
    }
    flush();
  }).catch((e) => notices.warn(t('url.dhIgnored', { detail: describeError(e, prefs) })));
  if (linkProgram) {
    armReady.then(() => unpackProgram(query.prog)).then((text) => {
      const read = readProgram(state.robot, text, { allowNoMoves: true, robotName: store.robot });
      if (read.problem) throw read.problem;
      // Listed in a task of its own: reading a program at the limits takes 25 ms, listing it
      // 60, and in one task they kept a caller waiting past 100 ms (tests/program-limits).
      return new Promise((listed) => setTimeout(listed, 0)).then(() => store.replace(read.program, 'link'));
    }).catch((e) => notices.warn(t('url.programIgnored', { detail: describeError(e, prefs) })));
  }
  flush();

  // A host page (the embedding course page) may drive the pendant through messages.
  startHost({
    state, prefs, goal, layout, store, program, presets, version: pkg.version(), origin: query.origin,
    languages: Object.keys(CATALOGUES), relaunch,
  });

  // uPlot is only needed for the plots: fetch it once the arm is on screen.
  requestAnimationFrame(() => setTimeout(() => plots.load(), 0));

  // A read-only handle for tests and the console: copies out, nothing in
  // (a host page drives the pendant through its messages, host.js).
  Object.defineProperty(window, 'pendant', {
    value: Object.freeze({
      getQ: () => state.q,
      /** The model the page drives now, as JSON text (Robot.toJson's form): a copy. */
      model: () => state.robot.toJson(),
      /** The drawn arm's box in the canvas (CSS px) and the canvas size: how big the arm shows. */
      armBounds: () => view.armBounds(),
      /** The frames the view marks (the chain panel's hovered link: i − 1 and i). */
      markedFrames: () => view.markedFrames(),
      /** What a press at CSS px (x, y) of the canvas would grab (`touch`: a finger's; a plain value), or null. */
      grabAt: (x, y, touch = false) => view.grabAt(x, y, touch === true),
      /** The taught points and program as program JSON (a copy). */
      program: () => store.toProgram(),
      version: pkg.version(),
      describe: () => Array.from(state.q, (v) => fmtAngle(v, ANGLE.deg)).join(', '),
    }),
  });
}

/** Whether two lists of names hold the same names. */
function sameSet(a, b) {
  return a.length === b.length && a.every((x) => b.includes(x));
}
