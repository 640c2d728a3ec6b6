//! Canvas 2D backend (cargo feature `canvas`): draws a [`DisplayList`] on a web-sys
//! `CanvasRenderingContext2d`. No geometry happens here — [`crate::paint::paint`] replays the
//! list through the [`Canvas2d`] implementation below.

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use crate::camera::Camera;
use crate::color::Rgba;
use crate::display::DisplayList;
use crate::paint::{paint, Canvas2d};
use crate::state::ViewState;

#[wasm_bindgen]
extern "C" {
    /// The 2D context seen with integer path coordinates: a wasm `i32` reaches JS as a small
    /// integer, where every `f64` argument of web-sys's `moveTo`/`lineTo` became a new heap
    /// number — 100 KiB of garbage a frame with everything on, and a minor GC every frame or two
    /// in the slider's tail (`tests/bench-page.mjs`, Chromium's heap sampler).
    #[wasm_bindgen(js_name = CanvasRenderingContext2D)]
    type IntPath;
    #[wasm_bindgen(method, js_name = moveTo)]
    fn move_to(this: &IntPath, x: i32, y: i32);
    #[wasm_bindgen(method, js_name = lineTo)]
    fn line_to(this: &IntPath, x: i32, y: i32);
}

/// Path coordinates go to the context in 1/`SUBPIXELS` device px, as integers, under a
/// `1/SUBPIXELS` transform: finer than the rasteriser's own subpixel grid.
const SUBPIXELS: f64 = 16.0;

/// `v` device px in path units, saturating far off the canvas (the near plane keeps drawn
/// points within about 10⁵ px; `i32` holds ±1.3·10⁸ px); `None` for a non-finite `v`, which the
/// canvas would have ignored.
fn units(v: f64) -> Option<i32> {
    v.is_finite().then(|| (v * SUBPIXELS).round() as i32)
}

/// Slots of a [`Painter`]'s colour cache (a power of two): a frame has a few hundred shades.
const COLOR_SLOTS: usize = 1024;

/// Draws display lists on one canvas's 2D context, keeping what outlives a frame: each colour's
/// CSS string as a JS string (a slider step's facets spent 0.4 ms decoding new strings), and the
/// font, caps, joins and text alignment the context already has (Chromium re-resolves a font on
/// every set). Path coordinates are sent as integers (see `IntPath`). The context must be drawn
/// on only through this painter; a reset of its state (resizing the canvas, a lost context) is
/// noticed at the next frame.
pub struct Painter {
    ctx: CanvasRenderingContext2d,
    /// Direct-mapped by a hash of the colour: a `HashMap`'s SipHash was 75 µs a frame in wasm.
    colors: Vec<Option<(Rgba, JsValue)>>,
    font: Option<String>,
    /// Whether the line caps, joins and text alignment are set on the context.
    configured: bool,
    buf: String,
}

impl Painter {
    /// A painter on `ctx`.
    #[must_use]
    pub fn new(ctx: CanvasRenderingContext2d) -> Self {
        Self {
            ctx,
            colors: vec![None; COLOR_SLOTS],
            font: None,
            configured: false,
            buf: String::with_capacity(32),
        }
    }

    /// Clear the canvas to the list's background and draw every item in list order.
    ///
    /// The list is in device pixels (the canvas's `width`/`height` must be the CSS size × DPR:
    /// see [`fit_canvas`]); the context's transform is set to path units (`1/SUBPIXELS`) and
    /// stays so after drawing.
    pub fn draw(&mut self, list: &DisplayList) {
        paint(self, list);
    }

    /// The transform from path units ([`SUBPIXELS`]) to device px.
    fn device_units(&self) {
        let k = 1.0 / SUBPIXELS;
        let _ = self.ctx.set_transform(k, 0.0, 0.0, k, 0.0, 0.0);
    }

    /// Forget the context's state: after the canvas's size was set, which resets it.
    pub fn context_reset(&mut self) {
        self.font = None;
        self.configured = false;
    }
}

/// The JS string of `color` from its slot of `colors`, made (through `buf`) when the slot holds
/// another colour. (Always `Some`.)
fn css<'a>(
    colors: &'a mut [Option<(Rgba, JsValue)>],
    buf: &mut String,
    color: Rgba,
) -> Option<&'a JsValue> {
    let key = u32::from_le_bytes([color.r, color.g, color.b, color.a]);
    // Fibonacci hashing: the top bits of key × 2³²/φ.
    let slot = (key.wrapping_mul(0x9E37_79B9) >> (32 - COLOR_SLOTS.trailing_zeros())) as usize;
    let entry = &mut colors[slot];
    if entry.as_ref().is_none_or(|(c, _)| *c != color) {
        use core::fmt::Write as _;
        buf.clear();
        let _ = write!(buf, "{color}");
        *entry = Some((color, JsValue::from_str(buf)));
    }
    entry.as_ref().map(|(_, value)| value)
}

impl Canvas2d for Painter {
    fn reset(&mut self) {
        // Anything that reset the context (a size set to the same value, a lost and restored
        // context) also put textAlign back to "start": then nothing set before is there.
        if self.configured && self.ctx.text_align() != "center" {
            self.context_reset();
        }
        self.device_units();
        self.ctx.set_global_alpha(1.0);
        if !self.configured {
            self.ctx.set_line_cap("round");
            self.ctx.set_line_join("round");
            self.ctx.set_text_align("center");
            self.ctx.set_text_baseline("middle");
            self.configured = true;
        }
    }
    fn clear(&mut self, width: f64, height: f64) {
        self.ctx
            .clear_rect(0.0, 0.0, width * SUBPIXELS, height * SUBPIXELS);
    }
    fn fill_all(&mut self, width: f64, height: f64) {
        self.ctx
            .fill_rect(0.0, 0.0, width * SUBPIXELS, height * SUBPIXELS);
    }
    // web-sys deprecates the `JsValue` style setters in favour of the `&str` ones, which decode
    // a new JS string from wasm memory on every call; these pass the string made once.
    #[allow(deprecated)]
    fn set_fill_style(&mut self, color: Rgba) {
        if let Some(value) = css(&mut self.colors, &mut self.buf, color) {
            self.ctx.set_fill_style(value);
        }
    }
    #[allow(deprecated)]
    fn set_stroke_style(&mut self, color: Rgba) {
        if let Some(value) = css(&mut self.colors, &mut self.buf, color) {
            self.ctx.set_stroke_style(value);
        }
    }
    fn set_line_width(&mut self, width: f64) {
        self.ctx.set_line_width(width * SUBPIXELS);
    }
    fn set_font(&mut self, css: &str) {
        if self.font.as_deref() != Some(css) {
            self.ctx.set_font(css);
            self.font = Some(css.to_owned());
        }
    }
    fn begin_path(&mut self) {
        self.ctx.begin_path();
    }
    fn move_to(&mut self, x: f64, y: f64) {
        if let (Some(x), Some(y)) = (units(x), units(y)) {
            self.ctx.unchecked_ref::<IntPath>().move_to(x, y);
        }
    }
    fn line_to(&mut self, x: f64, y: f64) {
        if let (Some(x), Some(y)) = (units(x), units(y)) {
            self.ctx.unchecked_ref::<IntPath>().line_to(x, y);
        }
    }
    fn close_path(&mut self) {
        self.ctx.close_path();
    }
    fn circle(&mut self, x: f64, y: f64, r: f64) {
        let (x, y, r) = (x * SUBPIXELS, y * SUBPIXELS, r * SUBPIXELS);
        let _ = self.ctx.arc(x, y, r, 0.0, core::f64::consts::TAU);
    }
    fn fill(&mut self) {
        self.ctx.fill();
    }
    fn stroke(&mut self) {
        self.ctx.stroke();
    }
    fn fill_text(&mut self, text: &str, x: f64, y: f64) {
        // In device px: Chromium draws text under a scaling transform far more slowly.
        let _ = self.ctx.set_transform(1.0, 0.0, 0.0, 1.0, 0.0, 0.0);
        let _ = self.ctx.fill_text(text, x, y);
        self.device_units();
    }
}

/// Set the canvas's backing-store size (`width`/`height` attributes) to the camera's viewport in
/// device pixels, if it differs. Returns true when it changed (which also clears the canvas and
/// resets its context's state).
/// The page keeps the canvas's CSS size; call this after [`ViewState::resize`].
pub fn fit_canvas(canvas: &HtmlCanvasElement, camera: &Camera) -> bool {
    let (w, h) = camera.device_size();
    let changed = canvas.width() != w || canvas.height() != h;
    if changed {
        canvas.set_width(w);
        canvas.set_height(h);
    }
    changed
}

/// Redraw-on-change helper for a render loop: if the state is dirty (or the canvas had to be
/// resized), build and draw. Returns whether it drew.
pub fn redraw_if_needed(
    canvas: &HtmlCanvasElement,
    painter: &mut Painter,
    state: &mut ViewState,
) -> bool {
    if fit_canvas(canvas, state.camera()) {
        painter.context_reset();
        state.mark_dirty();
    }
    if !state.needs_redraw() {
        return false;
    }
    let list = state.build();
    painter.draw(&list);
    true
}
