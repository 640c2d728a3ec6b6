//! The `Viewer` class: a canvas, the view state and the Rust renderer.
//! The page forwards pointer gestures and sizes; all geometry is Rust.

use puma_kinematics::nalgebra::Vector3;
use puma_view::{canvas, ArmPose, ViewState};
use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use crate::convert::{
    boolean, error, joints, numbers, string, transform, wrong_type, IntoJs, JsResult, Len,
    MAX_NUMBERS,
};
use crate::robot::Robot;

/// A 3D view of the arm drawn on a 2D canvas. Redraws only when something
/// changed: call `draw()` from `requestAnimationFrame`, it returns whether
/// it drew.
#[wasm_bindgen]
pub struct Viewer {
    canvas: HtmlCanvasElement,
    ctx: CanvasRenderingContext2d,
    state: ViewState,
}

#[wasm_bindgen]
impl Viewer {
    /// A viewer drawing on `canvas`, sized from its CSS box and the
    /// device pixel ratio `dpr`.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "HTMLCanvasElement")] canvas: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] dpr: JsValue,
    ) -> JsResult<Viewer> {
        let canvas = canvas
            .dyn_into::<HtmlCanvasElement>()
            .map_err(|v| wrong_type("the canvas", &v, "a <canvas> element"))?;
        let dpr = dpr.as_f64().unwrap_or(1.0);
        let ctx = canvas
            .get_context("2d")?
            .ok_or_else(|| {
                error(
                    "Canvas",
                    "this browser gave no 2D drawing context for the canvas",
                    &[],
                )
            })?
            .dyn_into::<CanvasRenderingContext2d>()?;
        let (w, h) = (
            canvas.client_width().max(1) as f64,
            canvas.client_height().max(1) as f64,
        );
        let state = ViewState::new(w, h, sane_dpr(dpr));
        Ok(Viewer { canvas, ctx, state })
    }

    /// Shows `robot` at joint vector `q` (rad).
    #[wasm_bindgen(js_name = setPose)]
    pub fn set_pose(
        &mut self,
        robot: &Robot,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<()> {
        let core = robot.core();
        let frames = core.link_frames(&joints("joint vector q", &q)?).js()?;
        self.state.set_pose(ArmPose {
            base: *core.base(),
            frames,
        });
        Ok(())
    }

    /// Shows a target tool frame (16 numbers, relative to frame 0), or none for `null`.
    #[wasm_bindgen(js_name = setGhost)]
    pub fn set_ghost(
        &mut self,
        #[wasm_bindgen(js_name = T, unchecked_param_type = "Numbers | null")] t: JsValue,
    ) -> JsResult<()> {
        let ghost = if t.is_null() || t.is_undefined() {
            None
        } else {
            Some(transform("ghost pose T", &t)?)
        };
        self.state.set_ghost(ghost);
        Ok(())
    }

    /// Appends the current tool position to the tip trail.
    #[wasm_bindgen(js_name = recordTip)]
    pub fn record_tip(&mut self) -> bool {
        self.state.record_tip()
    }

    /// Replaces the trail with `points` (n×3 numbers, m, world frame),
    /// thinned evenly to the trail's capacity (2000 points).
    #[wasm_bindgen(js_name = setTrail)]
    pub fn set_trail(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] points: JsValue,
    ) -> JsResult<()> {
        let p = numbers("trail points", &points, Len::Multiple(3, MAX_NUMBERS))?;
        self.state.clear_trail();
        // More points than the trail holds: keep an even selection, ends included,
        // so a long path keeps its start instead of losing it.
        let n = p.len() / 3;
        let keep = n.min(ViewState::DEFAULT_MAX_TRAIL);
        for k in 0..keep {
            // In u64: on wasm32, k·(n − 1) overflows usize past ~2 million points.
            let i = if keep < 2 {
                k
            } else {
                (k as u64 * (n as u64 - 1) / (keep as u64 - 1)) as usize
            };
            self.state
                .push_trail_point(Vector3::new(p[3 * i], p[3 * i + 1], p[3 * i + 2]));
        }
        Ok(())
    }

    /// Forgets the trail.
    #[wasm_bindgen(js_name = clearTrail)]
    pub fn clear_trail(&mut self) {
        self.state.clear_trail();
    }

    /// Turns the camera by a drag of `dx`, `dy` CSS px.
    pub fn orbit(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] dx: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] dy: JsValue,
    ) {
        // Not numbers: ignored, like non-finite ones.
        let (Some(dx), Some(dy)) = (dx.as_f64(), dy.as_f64()) else {
            return;
        };
        if dx.is_finite() && dy.is_finite() {
            self.state.orbit(dx, dy);
        }
    }

    /// Moves the camera's target by a drag of `dx`, `dy` CSS px.
    pub fn pan(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] dx: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] dy: JsValue,
    ) {
        // Not numbers: ignored, like non-finite ones.
        let (Some(dx), Some(dy)) = (dx.as_f64(), dy.as_f64()) else {
            return;
        };
        if dx.is_finite() && dy.is_finite() {
            self.state.pan(dx, dy);
        }
    }

    /// Zooms by `factor` (> 1 moves closer).
    pub fn zoom(&mut self, #[wasm_bindgen(unchecked_param_type = "number")] factor: JsValue) {
        let Some(factor) = factor.as_f64() else {
            return;
        };
        if factor.is_finite() && factor > 0.0 {
            self.state.zoom(factor);
        }
    }

    /// Back to the default view.
    #[wasm_bindgen(js_name = resetView)]
    pub fn reset_view(&mut self) {
        self.state.reset_view();
    }

    /// The canvas's CSS size changed, or the device pixel ratio did.
    pub fn resize(
        &mut self,
        #[wasm_bindgen(js_name = cssWidth, unchecked_param_type = "number")] css_width: JsValue,
        #[wasm_bindgen(js_name = cssHeight, unchecked_param_type = "number")] css_height: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] dpr: JsValue,
    ) {
        let size = |v: &JsValue| v.as_f64().unwrap_or(f64::NAN);
        let (css_width, css_height, dpr) = (size(&css_width), size(&css_height), size(&dpr));
        if css_width.is_finite() && css_height.is_finite() && css_width >= 1.0 && css_height >= 1.0
        {
            self.state.resize(css_width, css_height, sane_dpr(dpr));
        }
    }

    /// Shows or hides a part of the scene: `"jointAxes"`, `"trail"`,
    /// `"shadow"`, `"grid"`, `"floor"`, `"pedestal"`, `"baseFrame"`,
    /// `"toolFrame"`, `"labels"`.
    #[wasm_bindgen(js_name = setVisible)]
    pub fn set_visible(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] part: JsValue,
        #[wasm_bindgen(unchecked_param_type = "boolean")] visible: JsValue,
    ) -> JsResult<()> {
        let part = string("scene part", &part)?;
        let visible = boolean("visible", &visible)?;
        let mut options = self.state.options().clone();
        let flag = match part.as_str() {
            "jointAxes" => &mut options.show_joint_axes,
            "trail" => &mut options.show_trail,
            "shadow" => &mut options.show_shadow,
            "grid" => &mut options.show_grid,
            "floor" => &mut options.show_floor,
            "pedestal" => &mut options.show_pedestal,
            "baseFrame" => &mut options.show_base_triad,
            "toolFrame" => &mut options.show_tool_triad,
            "labels" => &mut options.show_labels,
            _ => {
                return Err(error(
                    "UnknownPart",
                    "no scene part called \"{part}\"",
                    &[("part", part.as_str().into())],
                ))
            }
        };
        *flag = visible;
        self.state.set_options(options);
        Ok(())
    }

    /// Whether the next `draw()` would draw.
    #[wasm_bindgen(js_name = needsRedraw)]
    pub fn needs_redraw(&self) -> bool {
        self.state.needs_redraw()
    }

    /// Draws if anything changed since the last draw; returns whether it drew.
    pub fn draw(&mut self) -> bool {
        canvas::redraw_if_needed(&self.canvas, &self.ctx, &mut self.state)
    }
}

fn sane_dpr(dpr: f64) -> f64 {
    if dpr.is_finite() && dpr > 0.0 {
        // max/min, not f64::clamp, whose panic message formats floats.
        #[allow(clippy::manual_clamp)]
        dpr.max(0.5).min(4.0)
    } else {
        1.0
    }
}
