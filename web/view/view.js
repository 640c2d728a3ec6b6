// The 3D view: one wasm Viewer on a canvas, the one requestAnimationFrame
// loop of the page (it runs only while something needs drawing), mouse,
// wheel, touch and keyboard gestures, and the view options. All geometry
// and projection is done by the Viewer (Rust); this file only forwards
// gestures and asks it to draw.

import { Viewer } from '../pkg/puma560.js';
import { t } from '../i18n/index.js';

const ZOOM_PER_WHEEL_PX = 0.0015;
/** A press that moves less than this (CSS px) is a click or tap, not an orbit. */
const PICK_SLOP_PX = 5;
const KEY_ORBIT_PX = 12;

/**
 * @param {HTMLCanvasElement} canvas
 * @param {ReturnType<import('../core/state.js').createState>} state
 */
export function createView(canvas, state) {
  const dpr = () => window.devicePixelRatio || 1;
  const viewer = new Viewer(canvas, dpr());
  // setPose also tints the bodies near a limit or in contact and labels the
  // singularity distances (computed in Rust from the robot and q).
  viewer.setSingularityNames(...t('view.singularityNames'));
  viewer.setPose(state.robot, state.q);

  // --- the frame loop -------------------------------------------------------
  const tickers = new Set();
  let raf = 0;
  let firstFrame = false;

  function draw() {
    const drew = viewer.draw();
    if (drew && !firstFrame) {
      firstFrame = true;
      performance.mark('first-frame');
    }
    return drew;
  }
  let frameMeasures = 0;
  function run(now) {
    raf = 0;
    const animating = tickers.size > 0;
    const start = animating ? performance.now() : 0;
    for (const tick of [...tickers]) tick(now);
    draw();
    if (animating) {
      // Main-thread work of an animation frame (read by the page benchmark).
      performance.measure('pendant:frame', { start });
      if (++frameMeasures % 1000 === 0) performance.clearMeasures('pendant:frame');
    }
    if (tickers.size > 0) request();
  }
  function request() {
    if (!raf) raf = requestAnimationFrame(run);
  }

  // A change made through drawWith() is drawn by this subscriber, the first
  // one (app.js makes the view before the panels), so the canvas is drawn
  // before the panels write their text: the canvas's fillText brings the
  // page's style up to date, which after those writes cost each slider step
  // about 0.4 ms (tests/bench-page.mjs).
  let during = null; // {drew} while drawWith's change runs
  state.subscribe((q) => {
    viewer.setPose(state.robot, q);
    if (during && !during.drew) during.drew = draw();
    else request();
  });
  /** Runs `change()` (one state change) and draws it at once; returns whether it drew. */
  function drawWith(change) {
    const outer = during;
    const run = (during = { drew: false });
    try {
      change();
    } finally {
      during = outer;
    }
    // What the other subscribers changed in the view (an IK row's ghosts)
    // waits for the next animation frame rather than a second draw now.
    return run.drew || draw();
  }

  // --- size and pixel ratio ---------------------------------------------------
  let lastSize = '';
  function fit() {
    const rect = canvas.getBoundingClientRect();
    const key = `${rect.width}x${rect.height}@${dpr()}`;
    if (key === lastSize || rect.width < 1 || rect.height < 1) return;
    lastSize = key;
    viewer.resize(rect.width, rect.height, dpr());
    draw(); // synchronously, so a resize never shows a stretched frame
  }
  new ResizeObserver(fit).observe(canvas);
  const watchDpr = () => {
    const mq = matchMedia(`(resolution: ${dpr()}dppx)`);
    mq.addEventListener('change', () => { fit(); watchDpr(); }, { once: true });
  };
  watchDpr();

  // --- gestures ------------------------------------------------------------------
  const pointers = new Map(); // pointerId -> {x, y}
  let mode = null; // 'orbit' | 'pan' | 'pinch'
  let pinch = null; // {dist, cx, cy}

  function pinchState() {
    const [a, b] = [...pointers.values()];
    return { dist: Math.hypot(a.x - b.x, a.y - b.y), cx: (a.x + b.x) / 2, cy: (a.y + b.y) / 2 };
  }

  // A click or tap (a press that hardly moved) and the hover of a mouse pick ghost arms.
  const ghostListeners = { pick: new Set(), hover: new Set() };
  let press = null; // {moved (CSS px)} of a one-pointer press
  let hovered = -1;
  const canvasPoint = (e) => {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  function hoverAt(index) {
    if (index === hovered) return;
    hovered = index;
    canvas.classList.toggle('over-ghost', index >= 0);
    for (const fn of ghostListeners.hover) fn(index);
  }

  // Dragging the arm: a press on the tool, one of its handles or rings, or a link hands the
  // moves to the drag handler (drag.js) instead of the camera; Shift, Alt or the right button
  // keep the camera's gestures everywhere.
  let dragHandler = null;
  let grabbed = null; // {grab, x, y} while the arm is being dragged
  const grabIndex = (g) => g.axis ?? g.joint ?? 0;

  canvas.addEventListener('pointerdown', (e) => {
    if (e.pointerType === 'mouse' && e.button !== 0 && e.button !== 2) return;
    press = pointers.size === 0 && e.button === 0 ? { moved: 0 } : null;
    if (dragHandler && pointers.size === 0 && e.button === 0 && !e.shiftKey && !e.altKey) {
      const [x, y] = canvasPoint(e);
      // a finger gets targets of at least 44 × 44 CSS px (the Viewer's touch hit test)
      const grab = viewer.grabAt(x, y, e.pointerType === 'touch');
      if (grab) {
        grabbed = { grab, x, y };
        dragHandler.start(grab);
      }
    }
    canvas.setPointerCapture(e.pointerId);
    // preventDefault below stops the click's own focusing; the wheel needs to know the view was clicked.
    if (document.activeElement !== canvas) canvas.focus({ preventScroll: true });
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (pointers.size === 2) {
      if (grabbed) endDrag(); // a second finger: the camera's pinch
      mode = 'pinch';
      pinch = pinchState();
    } else if (pointers.size === 1) {
      mode = e.button === 2 || e.shiftKey ? 'pan' : 'orbit';
    }
    canvas.classList.add('dragging');
    e.preventDefault();
  });

  // What the mouse is over (a ghost arm, something a press would grab), tested
  // once an animation frame at most: grabAt builds the scene's display list for
  // its link test (about 0.3 ms), and a mouse reports up to a few moves a frame.
  let hoverPoint = null; // {x, y, plain} of the last move without a button
  let hoverFrame = 0;
  function hoverTest() {
    hoverFrame = 0;
    if (!hoverPoint || pointers.size > 0) return;
    const { x, y, plain } = hoverPoint;
    if (ghostListeners.hover.size > 0) hoverAt(viewer.ghostArmAt(x, y));
    if (dragHandler) canvas.classList.toggle('over-grab', plain && viewer.grabAt(x, y) !== null);
  }

  canvas.addEventListener('pointermove', (e) => {
    const p = pointers.get(e.pointerId);
    if (!p) {
      if (pointers.size === 0 && e.pointerType === 'mouse') {
        const [x, y] = canvasPoint(e);
        hoverPoint = { x, y, plain: !e.shiftKey && !e.altKey };
        if (!hoverFrame) hoverFrame = requestAnimationFrame(hoverTest);
      }
      return;
    }
    const dx = e.clientX - p.x;
    const dy = e.clientY - p.y;
    if (press) press.moved += Math.abs(dx) + Math.abs(dy);
    p.x = e.clientX;
    p.y = e.clientY;
    if (grabbed && pointers.size === 1) {
      const [x, y] = canvasPoint(e);
      const step = viewer.dragStep(grabbed.grab.kind, grabIndex(grabbed.grab), grabbed.x, grabbed.y, x, y);
      grabbed.x = x;
      grabbed.y = y;
      if (step) dragHandler.move(step);
    } else if (mode === 'pinch' && pointers.size >= 2) {
      const next = pinchState();
      if (pinch.dist > 0 && next.dist > 0) viewer.zoom(next.dist / pinch.dist);
      viewer.pan(next.cx - pinch.cx, next.cy - pinch.cy);
      pinch = next;
    } else if (grabbed) {
      /* the second finger of a drag ends it above; nothing for the camera until then */
    } else if (mode === 'pan' || (mode === 'orbit' && e.shiftKey)) {
      viewer.pan(dx, dy);
    } else if (mode === 'orbit') {
      viewer.orbit(dx, dy);
    }
    request();
  });

  canvas.addEventListener('pointerleave', () => {
    hoverPoint = null;
    if (pointers.size === 0) hoverAt(-1);
  });

  function endDrag() {
    grabbed = null;
    dragHandler.end();
  }

  function release(e) {
    if (!pointers.delete(e.pointerId)) return;
    // A press that hardly moved is a click, even on the arm: it picks the ghost arm under it.
    if (grabbed && pointers.size === 0) endDrag();
    if (press && pointers.size === 0 && e.type === 'pointerup' && press.moved < PICK_SLOP_PX) {
      const index = viewer.ghostArmAt(...canvasPoint(e));
      if (index >= 0) for (const fn of ghostListeners.pick) fn(index);
    }
    if (pointers.size === 0) press = null;
    if (pointers.size === 1) {
      mode = 'orbit'; // lifting one finger of a pinch continues as an orbit
    } else if (pointers.size === 0) {
      mode = null;
      canvas.classList.remove('dragging');
    }
  }
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());

  // In an embed the wheel scrolls the host page, unless the view has focus
  // (it was clicked or tabbed to) or Ctrl is held (a trackpad's pinch, too).
  canvas.addEventListener(
    'wheel',
    (e) => {
      if (document.body.classList.contains('embed') && !e.ctrlKey && document.activeElement !== canvas) return;
      e.preventDefault();
      const px = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaMode === 2 ? e.deltaY * 400 : e.deltaY;
      viewer.zoom(Math.exp(-px * ZOOM_PER_WHEEL_PX));
      request();
    },
    { passive: false },
  );

  canvas.addEventListener('dblclick', () => {
    viewer.resetView();
    request();
  });

  canvas.addEventListener('keydown', (e) => {
    const k = KEY_ORBIT_PX;
    const moves = { ArrowLeft: [-k, 0], ArrowRight: [k, 0], ArrowUp: [0, -k], ArrowDown: [0, k] };
    if (moves[e.key]) {
      const [dx, dy] = moves[e.key];
      if (e.shiftKey) viewer.pan(dx, dy);
      else viewer.orbit(dx, dy);
    } else if (e.key === '+' || e.key === '=') {
      viewer.zoom(1.15);
    } else if (e.key === '-' || e.key === '_') {
      viewer.zoom(1 / 1.15);
    } else if (e.key === '0' || e.key === 'Home') {
      viewer.resetView();
    } else {
      return;
    }
    e.preventDefault();
    request();
  });

  fit();
  request();

  return {
    /** Draws now if anything changed; returns whether it drew. */
    flush: draw,
    drawWith,
    /** Runs `fn(now)` before every frame until removed (playback). */
    addTicker(fn) {
      tickers.add(fn);
      request();
      return () => tickers.delete(fn);
    },
    resetView() {
      viewer.resetView();
      request();
    },
    /** Marks frames `frames` (0 … n) in the view, labelled with their numbers; `[]` for none. */
    markFrames(frames) {
      viewer.markFrames(frames);
      request();
    },
    /** The frames marked now, in increasing order. */
    markedFrames() {
      return Array.from(viewer.markedFrames());
    },
    setVisible(part, on) {
      viewer.setVisible(part, on);
      request();
    },
    setTrail(points) {
      viewer.setTrail(points);
      request();
    },
    setGhost(T) {
      viewer.setGhost(T);
      request();
    },
    /** The goal frame (16 numbers row-major, relative to frame 0), or null to hide it. */
    setGoal(T) {
      viewer.setGoal(T);
      request();
    },
    /** Translucent arms of the current robot: [{ q, style: 'goal'|'solution'|'outOfLimits', highlight? }]. */
    setGhostArms(list) {
      viewer.setGhostArms(state.robot, list);
      request();
    },
    clearGhostArms() {
      viewer.clearGhostArms();
      request();
    },
    /** Index of the topmost ghost arm under CSS pixel (x, y) of the canvas, or -1. */
    ghostArmAt(x, y) {
      return viewer.ghostArmAt(x, y);
    },
    /**
     * Lets presses on the arm drag it: `handler.start(grab)`, `handler.move(step)` for each
     * pointer move (Viewer.dragStep's plain value), `handler.end()`.
     */
    setDragHandler(handler) {
      dragHandler = handler;
    },
    /** `fn(index)` when a ghost arm is clicked or tapped (its index in the last setGhostArms list). */
    onGhostPick(fn) {
      ghostListeners.pick.add(fn);
    },
    /** `fn(index)` when the mouse comes over a ghost arm, or leaves it (-1). */
    onGhostHover(fn) {
      ghostListeners.hover.add(fn);
    },
    /** What a press at CSS pixel (x, y) of the canvas would grab (`touch`: a finger's): Viewer.grabAt's plain value, or null. */
    grabAt(x, y, touch = false) {
      return viewer.grabAt(x, y, touch);
    },
    /** Re-frames the arm (like a double-click). */
    fit() {
      viewer.fit();
      request();
    },
    /** The drawn arm's box and the canvas size, CSS px: { x, y, width, height, canvasWidth, canvasHeight } or null. */
    armBounds() {
      return viewer.armBounds();
    },
  };
}
