// Builds the page once the wasm module is ready: the state, then each panel
// around it. Panels talk to each other only through the state (q, model)
// and the display preferences.

import { Robot } from './pkg/puma560.js';
import { createState, createPrefs } from './state.js';
import { createNotices } from './notices.js';
import { parseQuery } from './url.js';
import { applyPanels } from './layout.js';
import { ANGLE, fmtAngle, setText } from './format.js';
import { createView } from './view.js';
import { createJointPanel } from './joints.js';
import { createJogPanel } from './jog.js';
import { createReadout } from './readout.js';
import { createPresets, describeClamps } from './presets.js';
import { createIkPanel } from './ik.js';
import { createPlayback } from './playback.js';
import { createPlots } from './plots.js';
import { createProgramStore } from './programStore.js';
import { createProgramStorage } from './programStorage.js';
import { createPointsPanel } from './points.js';
import { createProgramPanel } from './program.js';
import { t } from './i18n/index.js';
import { startLanguage, wireLanguageSwitch } from './i18n/dom.js';

export function start(pkg, status) {
  const $ = (id) => document.getElementById(id);
  startLanguage(); // before anything builds its words
  const notices = createNotices($('notices'));
  const query = parseQuery(location.search);

  if (query.embed) {
    document.body.classList.add('embed');
    $('show-trail').checked = false; // no trajectory panel, so no planned path
  }
  applyPanels(query.panels, { embed: query.embed });
  $('app').hidden = false;
  status.hidden = true;

  const robot = Robot.puma560();
  const prefs = createPrefs({ angle: query.unit });
  const state = createState(robot, robot.named('qA'));

  const view = createView($('view'), state);
  const flush = view.flush;

  // Each panel's notices appear in its own area, below its controls.
  const jointNotices = notices.at($('joints-notices'));
  createJointPanel($('joint-rows'), { state, prefs, notices: jointNotices, flush });
  createJogPanel($('jog-panel'), { state, prefs, notices, flush });
  createPresets({ buttons: $('presets'), modelSelect: $('model'), dhBody: $('dh-body') }, { state, prefs, notices: jointNotices, flush });
  createReadout($('readout-panel'), { state, prefs, notices: notices.at($('readout-notices')) });
  createIkPanel($('ik-panel'), { state, prefs, notices: notices.at($('ik-notices')), flush, view });

  let playback = null;
  const plots = createPlots($('plots'), { prefs, onScrub: (k) => playback?.scrubTo(k) });
  playback = createPlayback($('traj-panel'), { state, prefs, notices: notices.at($('traj-notices')), view, plots });

  // Taught points and the program built from them, kept in this browser.
  const store = createProgramStore();
  const program = createProgramPanel($('program-panel'), { state, prefs, notices, flush, view, store });
  createPointsPanel($('points-panel'), { state, prefs, notices, flush, view, store, goTo: program.goTo });
  createProgramStorage({ store, robot: () => state.robot, notices: notices.at($('program-notices')) }).restore();

  // The language switch reloads the page in the other language, at the same pose.
  wireLanguageSwitch($('lang'), () => ({ q: state.q, unit: prefs.get('angle') }));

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

  // The pose from the URL, clamped into the limits.
  for (const p of query.problems) notices.warn(p);
  if (query.q) {
    const clamped = state.set(query.q, 'url');
    if (clamped.length > 0) notices.warn(t('url.clamped', { list: describeClamps(clamped, ANGLE[prefs.get('angle')]) }));
  }
  flush();

  // uPlot is only needed for the plots: fetch it once the arm is on screen.
  requestAnimationFrame(() => setTimeout(() => plots.load(), 0));

  // A read-only handle for tests and the console.
  Object.defineProperty(window, 'pendant', {
    value: Object.freeze({
      getQ: () => state.q,
      get robot() {
        return state.robot;
      },
      state,
      /** The taught points and program as program JSON (a copy). */
      program: () => store.toProgram(),
      version: pkg.version(),
      describe: () => Array.from(state.q, (v) => fmtAngle(v, ANGLE.deg)).join(', '),
    }),
  });
}
