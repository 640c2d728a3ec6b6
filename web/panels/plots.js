// Figures 5–7 of the paper drawn with uPlot: joint positions, joint
// velocities and the tip's X, Y, Z against time, each with axes, units, a
// legend and a playhead line that follows playback and scrubbing. Clicking
// a plot scrubs to the sample under the cursor. A motion made of moves (a
// taught program) has its move boundaries drawn as vertical lines, through
// uPlot's draw hook. uPlot is loaded lazily (after the first frame of the
// 3D view, or when a set of plots is first needed) so it never delays the
// arm; every set of plots on the page shares the one copy. The numbers
// plotted come from the wasm module (jtraj/trapezoidal, planProgram,
// tipPositions); this file only converts units for display.

import { ANGLE, LENGTH, fmt, DASH } from '../core/format.js';
import { JOINT_COLORS, XYZ_COLORS } from '../core/palette.js';
import { t as msg, describeError } from '../i18n/index.js';

const HEIGHT = 190;

/**
 * The least spacing (CSS px) between tick labels along an axis of `dim`
 * px: uPlot's own (30 px up the side, 50 px along time) unless that leaves
 * fewer than three ticks. uPlot picks the smallest increment from 1, 2,
 * 2.5, 5 × 10ⁿ that keeps this spacing; the next one up is at most twice
 * the last, so a spacing of dim/6 gives an increment of at most a third
 * of the range, hence at least three labelled ticks.
 */
const tickSpace = (preferred) => (_u, _axis, _min, _max, dim) => Math.min(preferred, dim / 6);

// uPlot's own minified build (an IIFE defining the global `uPlot`): half
// the bytes of its unminified ES module, and a plain script element is
// allowed by the page's script-src 'self'.
/** The canvas font stack: the page's, with common CJK fonts for the Chinese axis labels. */
const FONTS = "system-ui, 'PingFang SC', 'Hiragino Sans GB', 'Microsoft YaHei', 'Noto Sans CJK SC', 'Source Han Sans SC', 'WenQuanYi Micro Hei', sans-serif";
const UPLOT_SRC = './vendor/uplot/uPlot.iife.min.js';

let uPlotScript = null;
/** The one uPlot of the page, fetched on first use. */
function loadUPlot() {
  uPlotScript ??= new Promise((resolve, reject) => {
    const el = document.createElement('script');
    el.src = UPLOT_SRC;
    el.onload = () => (globalThis.uPlot ? resolve(globalThis.uPlot) : reject(new Error('uPlot did not define itself')));
    el.onerror = () => reject(new Error('the file could not be fetched'));
    document.head.append(el);
  });
  return uPlotScript;
}

/** The move boundaries (times, s) as dashed vertical lines over the plotting area. */
function boundaryHook(times) {
  return (u) => {
    const { ctx } = u;
    const { left, top, width, height } = u.bbox;
    const dpr = globalThis.uPlot?.pxRatio ?? 1;
    ctx.save();
    ctx.strokeStyle = '#8792a2';
    ctx.lineWidth = Math.max(1, Math.round(dpr));
    ctx.setLineDash([4 * dpr, 3 * dpr]);
    ctx.beginPath();
    for (const t of times) {
      const x = Math.round(u.valToPos(t, 'x', true)) + 0.5;
      if (x <= left + 1 || x >= left + width - 1) continue; // the axis ends need no line
      ctx.moveTo(x, top);
      ctx.lineTo(x, top + height);
    }
    ctx.stroke();
    ctx.restore();
  };
}

/**
 * @param {HTMLElement} root contains the three `.plot-host` elements, marked
 *   `data-plot="q"`, `"qd"` and `"xyz"` (Figures 5, 6 and 7)
 * @param {object} deps {prefs, onScrub(k)}
 */
export function createPlots(root, { prefs, onScrub }) {
  const hosts = {
    q: root.querySelector('[data-plot="q"]'),
    qd: root.querySelector('[data-plot="qd"]'),
    xyz: root.querySelector('[data-plot="xyz"]'),
  };
  let uPlot = null;
  let loading = null;
  let data = null; // {t, q, qd, tip, n, ends}
  let charts = [];
  let building = 0; // the latest build's number
  let cursorT = null;
  let cursorK = null;

  /** Says in each plot host what went wrong (instead of an unhandled rejection). */
  function report(text) {
    for (const c of charts) c.u.destroy();
    charts = [];
    for (const h of Object.values(hosts)) {
      h.textContent = text;
      h.classList.add('plot-error');
    }
  }

  function load() {
    // One .catch after .then: it sees a failed fetch and an exception in build() alike.
    loading ??= loadUPlot()
      .then((lib) => {
        uPlot = lib;
        build();
      })
      .catch((e) => {
        const detail = describeError(e, prefs);
        report(uPlot ? msg('plots.drawFailed', { detail }) : msg('plots.loadFailed', { file: UPLOT_SRC.slice(2), detail }));
      });
    return loading;
  }

  /** Rebuilds the charts after new data or units, reporting a failure in the hosts. */
  function rebuild() {
    try {
      build();
    } catch (e) {
      report(msg('plots.drawFailed', { detail: describeError(e, prefs) }));
    }
  }

  function columns(flat, n, j, scale) {
    const dof = flat.length / n;
    const out = new Array(n);
    for (let k = 0; k < n; k++) out[k] = flat[k * dof + j] * scale;
    return out;
  }

  function specs() {
    const au = ANGLE[prefs.get('angle')];
    const lu = LENGTH[prefs.get('length')];
    const aScale = au.fromRad(1);
    const { n } = data;
    const t = Array.from(data.t);
    const aUnit = au.id === 'deg' ? '°' : 'rad';
    const aDigits = au.id === 'deg' ? 2 : 4;
    // One curve per joint: an angle in the angle unit, a prismatic joint's length in the length unit.
    const kinds = data.kinds ?? Array(data.q.length / n).fill('revolute');
    const lScale = lu.fromM(1);
    const joints = (flat) => kinds.map((kind, j) => columns(flat, n, j, kind === 'prismatic' ? lScale : aScale));
    const sliding = kinds.includes('prismatic');
    const jointUnit = sliding ? `${aUnit} | ${lu.symbol}` : aUnit;
    const names = (prefix) => kinds.map((_, j) => `${prefix}${j + 1}`);
    const xyz = [0, 1, 2].map((c) => {
      const out = new Array(n);
      for (let k = 0; k < n; k++) out[k] = lu.fromM(data.tip[k * 3 + c]);
      return out;
    });
    return [
      { key: 'q', yLabel: msg('plots.jointAngle', { unit: jointUnit }), names: names('q'),
        colors: JOINT_COLORS, cols: joints(data.q), digits: aDigits },
      { key: 'qd', yLabel: msg('plots.jointVelocity', { unit: jointUnit }), names: names('qd'),
        colors: JOINT_COLORS, cols: joints(data.qd), digits: aDigits },
      { key: 'xyz', yLabel: msg('plots.tip', { unit: lu.symbol }), names: ['x', 'y', 'z'],
        colors: XYZ_COLORS, cols: xyz, digits: lu.digits },
    ].map((s) => ({ ...s, t }));
  }

  /**
   * Builds the three charts, one per task after the caller's: with a program's 20,000 samples
   * one chart takes about 30 ms, the three at once 90 ms, which left the page
   * not answering for longer than the 100 ms it may (measured in Chromium,
   * tests/program-limits.test.mjs). Each chart replaces its old one in place,
   * so the plots never flash empty; a newer build stops an older one.
   */
  function build() {
    if (!uPlot || !data) return;
    const generation = ++building;
    const list = specs();
    const step = (i) => {
      if (generation !== building) return;
      try {
        buildChart(list[i], i);
      } catch (e) {
        report(msg('plots.drawFailed', { detail: describeError(e, prefs) }));
        return;
      }
      if (i + 1 < list.length) setTimeout(() => step(i + 1), 0);
    };
    for (const c of charts.splice(list.length)) c.u.destroy();
    // Not in the caller's task either: it has just changed the page (a program's list), and
    // the chart's size read would force that layout here (40 ms more in one task).
    setTimeout(() => step(0), 0);
  }

  /** Chart `i` from spec `s`, in place of the one before. */
  function buildChart(s, i) {
    charts[i]?.u.destroy();
    const host = hosts[s.key];
    host.replaceChildren();
    host.classList.remove('plot-error');
    const width = Math.max(200, host.clientWidth || 400);
    const axis = { stroke: '#4b5563', grid: { stroke: '#eceef2', width: 1 }, ticks: { stroke: '#d3d7de', width: 1 },
      font: `11px ${FONTS}`, labelFont: `12px ${FONTS}` };
    const u = new uPlot(
      {
        width,
        height: HEIGHT,
        scales: { x: { time: false } },
        axes: [
          { ...axis, label: msg('plots.time'), labelSize: 18, size: 34, space: tickSpace(50) },
          { ...axis, label: s.yLabel, labelSize: 18, size: 52, space: tickSpace(30) },
        ],
        series: [
          { label: 't (s)', value: (_, v) => (v == null ? DASH : fmt(v, 3)) },
          ...s.names.map((name, i) => ({
            label: name,
            stroke: s.colors[i],
            width: 1.75,
            points: { show: false },
            value: (_, v) => (v == null ? DASH : fmt(v, s.digits)),
          })),
        ],
        cursor: { drag: { x: false, y: false, setScale: false }, points: { size: 6 } },
        legend: { live: true },
        hooks: data.ends ? { draw: [boundaryHook(data.ends)] } : {},
      },
      [s.t, ...s.cols],
      host,
    );
    const head = document.createElement('div');
    head.className = 'playhead';
    head.hidden = true;
    u.over.append(head);
    u.over.addEventListener('click', () => {
      const idx = u.cursor.idx;
      if (idx != null) onScrub(idx);
    });
    u.root.querySelector('canvas')?.setAttribute('aria-hidden', 'true');
    charts[i] = { u, head, key: s.key };
    placeHeads();
  }

  function placeHeads() {
    for (const { u, head } of charts) {
      if (cursorT == null) {
        head.hidden = true;
        continue;
      }
      head.hidden = false;
      head.style.transform = `translateX(${u.valToPos(cursorT, 'x')}px)`;
      if (cursorK != null && !(u.cursor.left >= 0)) u.setLegend({ idx: cursorK });
    }
  }

  new ResizeObserver(() => {
    for (const { u, key } of charts) {
      const w = Math.max(200, hosts[key].clientWidth);
      if (Math.abs(w - u.width) > 1) u.setSize({ width: w, height: HEIGHT });
    }
    placeHeads();
  }).observe(root);

  prefs.subscribe((key) => (key === 'angle' || key === 'length') && rebuild());

  return {
    load,
    /**
     * New trajectory: coarse samples `traj` ({n, t, q, qd}, n×dof) and tip
     * positions n×3; `ends` (s), when given, are drawn as move boundaries;
     * `kinds` (one per joint) says which joints are prismatic (plotted in the length unit).
     * Drawn once `load` has loaded uPlot.
     */
    setTrajectory(traj, tip, { ends = null, kinds = null } = {}) {
      data = { n: traj.n, t: traj.t, q: traj.q, qd: traj.qd, tip, ends: ends ? Array.from(ends) : null, kinds };
      rebuild();
    },
    /** Moves the playhead to time `t` (s) and the legend to sample `k`. */
    setTime(t, k) {
      cursorT = t;
      cursorK = k;
      placeHeads();
    },
    get ready() {
      return charts.length > 0;
    },
  };
}
