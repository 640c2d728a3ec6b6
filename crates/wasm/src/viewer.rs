//! The `Viewer` class: a canvas, the view state and the Rust renderer.
//! The page forwards pointer gestures and sizes; all geometry is Rust.

use js_sys::Float64Array;
use puma_kinematics::nalgebra::Vector3;
use puma_kinematics::MAX_LINKS;
use puma_kinematics::{Body, Singularities};
use puma_view::{
    canvas, ArmPose, ArmStatus, BodyShapes, DragStep, FrameConvention, GhostArm, GhostArmError,
    GhostStyle, Grab, Pointer, SingularityDistance, SingularityStatus, ViewState, WorkspaceShell,
    MAX_GHOST_ARMS,
};
use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use crate::convert::{
    boolean, error, f64s, joints, numbers, string, transform, wrong_type, IntoJs, JsResult, Len,
    Obj, MAX_NUMBERS,
};
use crate::robot::Robot;

#[wasm_bindgen(module = "/js/boundary.js")]
extern "C" {
    #[wasm_bindgen(catch, js_name = ghostArmsValue)]
    fn ghost_arms_value(list: &JsValue, max: u32, slots: u32) -> Result<Float64Array, JsValue>;

    #[wasm_bindgen(js_name = armBounds)]
    fn arm_bounds_obj(x: f64, y: f64, w: f64, h: f64, canvas_w: f64, canvas_h: f64) -> JsValue;
}

/// The style names of `js/boundary.js`' codes, in order.
const GHOST_STYLES: [&str; 3] = ["goal", "solution", "outOfLimits"];

/// A 3D view of the arm drawn on a 2D canvas. Redraws only when something
/// changed: call `draw()` from `requestAnimationFrame`, it returns whether
/// it drew.
#[wasm_bindgen]
pub struct Viewer {
    canvas: HtmlCanvasElement,
    painter: canvas::Painter,
    state: ViewState,
    /// The model of the last pose, and the one the workspace shell was built for.
    model: Option<puma_kinematics::Robot>,
    shell_model: Option<puma_kinematics::Robot>,
    /// That model's workspace, for the shell's shift with the tool's orientation.
    workspace: Option<puma_kinematics::Workspace>,
    /// The joints of the last pose.
    q: Option<Vec<f64>>,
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
        let no_context = || {
            error(
                "Canvas",
                "this browser gave no 2D drawing context for the canvas",
                &[],
            )
        };
        // getContext throws for an object that only looks like a canvas (a
        // Proxy of one passes instanceof): that is not a canvas either.
        let ctx = canvas
            .get_context("2d")
            .map_err(|_| {
                error(
                    "WrongType",
                    "{what} must be {expected}, not {got}",
                    &[
                        ("what", "the canvas".into()),
                        ("expected", "a <canvas> element".into()),
                        ("got", "an object that only looks like one".into()),
                    ],
                )
            })?
            .ok_or_else(no_context)?
            .dyn_into::<CanvasRenderingContext2d>()
            .map_err(|_| no_context())?;
        let (w, h) = (
            canvas.client_width().max(1) as f64,
            canvas.client_height().max(1) as f64,
        );
        let state = ViewState::new(w, h, sane_dpr(dpr));
        Ok(Viewer {
            canvas,
            painter: canvas::Painter::new(ctx),
            state,
            model: None,
            shell_model: None,
            workspace: None,
            q: None,
        })
    }

    /// Shows `robot` at joint vector `q` (rad).
    #[wasm_bindgen(js_name = setPose)]
    pub fn set_pose(
        &mut self,
        robot: &Robot,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<()> {
        let core = robot.core();
        let q = joints("joint vector q", &q, core.dof())?;
        let frames = core.link_frames(&q).js()?;
        let new_model = self.model.as_ref() != Some(core);
        if new_model {
            // the bodies first, so that the new pose is framed with them
            self.set_bodies(core);
        }
        self.state.set_pose(ArmPose {
            base: *core.base(),
            frames,
            convention: frame_convention(core),
            sliding: sliding_joints(core),
        });
        if new_model {
            self.model = Some(core.clone());
            self.refresh_shell();
        }
        // link_frames has checked the length
        self.state.set_status(arm_status(core, &q));
        self.q = Some(q);
        self.shift_shell();
        Ok(())
    }

    /// The words of the singularity labels drawn near joints 5, 3 and 1
    /// (default `"wrist"`, `"elbow"`, `"shoulder"`): the page's language.
    #[wasm_bindgen(js_name = setSingularityNames)]
    pub fn set_singularity_names(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] wrist: JsValue,
        #[wasm_bindgen(unchecked_param_type = "string")] elbow: JsValue,
        #[wasm_bindgen(unchecked_param_type = "string")] shoulder: JsValue,
    ) -> JsResult<()> {
        let names = [
            string("wrist label", &wrist)?,
            string("elbow label", &elbow)?,
            string("shoulder label", &shoulder)?,
        ];
        self.state.set_singularity_names(names);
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

    /// Shows the goal frame (16 numbers, row-major, relative to frame 0), or none for `null`;
    /// independent of the IK ghost of `setGhost`.
    #[wasm_bindgen(js_name = setGoal)]
    pub fn set_goal(
        &mut self,
        #[wasm_bindgen(js_name = T, unchecked_param_type = "Numbers | null")] t: JsValue,
    ) -> JsResult<()> {
        let goal = if t.is_null() || t.is_undefined() {
            None
        } else {
            Some(transform("goal pose T", &t)?)
        };
        self.state.set_goal(goal);
        Ok(())
    }

    /// Shows translucent whole arms of `robot` at the joint vectors of `list`
    /// (`[{ q, style: "goal" | "solution" | "outOfLimits", highlight? }]`, at
    /// most 9), replacing the ones shown. A bad entry throws and changes nothing.
    #[wasm_bindgen(js_name = setGhostArms)]
    pub fn set_ghost_arms(
        &mut self,
        robot: &Robot,
        #[wasm_bindgen(unchecked_param_type = "GhostArmSpec[]")] list: JsValue,
    ) -> JsResult<()> {
        let flat = ghost_arms_value(&list, MAX_GHOST_ARMS as u32, MAX_LINKS as u32)?.to_vec();
        let core = robot.core();
        // [joints n, q (MAX_LINKS slots), style, highlight] per arm (boundary.js's ghostArmsValue)
        let mut arms = Vec::with_capacity(flat.len() / GHOST_STRIDE);
        for entry in flat.chunks_exact(GHOST_STRIDE) {
            let n = (entry[0] as usize).min(MAX_LINKS);
            let frames = core.link_frames(&entry[1..1 + n]).js()?;
            let style = GHOST_STYLES
                .get(entry[1 + MAX_LINKS] as usize)
                .and_then(|name| GhostStyle::from_name(name))
                .unwrap_or_default();
            arms.push(GhostArm {
                pose: ArmPose {
                    base: *core.base(),
                    frames,
                    convention: frame_convention(core),
                    sliding: sliding_joints(core),
                },
                style,
                highlight: entry[2 + MAX_LINKS] != 0.0,
            });
        }
        self.state.set_ghost_arms(arms).map_err(|e| match e {
            GhostArmError::TooMany { count, max } => error(
                "TooManyGhostArms",
                "{count} ghost arms given, at most {max} are drawn",
                &[
                    ("count", (count as f64).into()),
                    ("max", (max as f64).into()),
                ],
            ),
            GhostArmError::NotFinite { index } => error(
                "NotFinite",
                "ghost arm {index} has a non-finite frame",
                &[("index", (index as f64).into())],
            ),
        })
    }

    /// Removes every ghost arm.
    #[wasm_bindgen(js_name = clearGhostArms)]
    pub fn clear_ghost_arms(&mut self) {
        self.state.clear_ghost_arms();
    }

    /// Index (in the last `setGhostArms` list) of the topmost ghost arm drawn
    /// under the CSS pixel (`x`, `y`) of the canvas (origin top-left), or -1.
    #[wasm_bindgen(js_name = ghostArmAt)]
    pub fn ghost_arm_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
    ) -> i32 {
        let (Some(x), Some(y)) = (x.as_f64(), y.as_f64()) else {
            return -1;
        };
        self.state.ghost_arm_at(x, y).map_or(-1, |i| i as i32)
    }

    /// What a press at CSS pixel (`x`, `y`) takes hold of: `{ kind: "axis" |
    /// "ring", axis: 0 | 1 | 2 }` (a handle or rotation ring of the tool
    /// frame), `{ kind: "tool" }`, `{ kind: "link", joint: 1…6 }` (a body
    /// joint `joint` moves), or null (empty space: the camera's). `touch`
    /// (`true` for a finger; anything else is a mouse or pen): every target is
    /// at least 44 × 44 CSS px (`TOUCH_TARGET_PX` of puma-view's drag module).
    #[wasm_bindgen(js_name = grabAt, unchecked_return_type = "Grab | null")]
    pub fn grab_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
        #[wasm_bindgen(unchecked_param_type = "boolean | undefined")] touch: JsValue,
    ) -> JsValue {
        let (Some(x), Some(y)) = (x.as_f64(), y.as_f64()) else {
            return JsValue::NULL;
        };
        let pointer = if touch.as_bool() == Some(true) {
            Pointer::Touch
        } else {
            Pointer::Mouse
        };
        match self.state.grab_at_with(x, y, pointer) {
            None => JsValue::NULL,
            Some(Grab::Axis(a)) => Obj::new().set("kind", "axis").set("axis", a).build(),
            Some(Grab::Ring(a)) => Obj::new().set("kind", "ring").set("axis", a).build(),
            Some(Grab::Tool) => Obj::new().set("kind", "tool").build(),
            Some(Grab::Link(k)) => Obj::new().set("kind", "link").set("joint", k).build(),
        }
    }

    /// What dragging a grab (`kind` and `index`: the axis 0–2 or the joint
    /// 1–6, as `grabAt` gave them) from CSS pixel (`x0`, `y0`) to (`x1`,
    /// `y1`) asks of the arm: `{ kind: "translate", d: [x, y, z] }` (m, world),
    /// `{ kind: "rotate", r: [x, y, z] }` (a world rotation vector, rad, about
    /// the tool origin), `{ kind: "joint", joint, angle }` (rad), or null when
    /// the move says nothing. Feed the first two to `robot.jog(q, [...d, 0, 0,
    /// 0] or [0, 0, 0, ...r], "world")`.
    #[wasm_bindgen(js_name = dragStep, unchecked_return_type = "DragStep | null")]
    #[allow(clippy::too_many_arguments)]
    pub fn drag_step(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] kind: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] index: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] x0: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y0: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] x1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y1: JsValue,
    ) -> JsValue {
        let index = index.as_f64().unwrap_or(0.0);
        let small =
            |hi: f64| (index.is_finite() && index >= 0.0 && index <= hi).then_some(index as u8);
        let grab = match kind.as_string().as_deref() {
            Some("axis") => small(2.0).map(Grab::Axis),
            Some("ring") => small(2.0).map(Grab::Ring),
            Some("tool") => Some(Grab::Tool),
            Some("link") => small(puma_kinematics::MAX_LINKS as f64)
                .filter(|k| *k >= 1)
                .map(Grab::Link),
            _ => None,
        };
        let pts: Option<Vec<f64>> = [x0, y0, x1, y1].iter().map(JsValue::as_f64).collect();
        let (Some(grab), Some(p)) = (grab, pts) else {
            return JsValue::NULL;
        };
        match self.state.drag_step(grab, (p[0], p[1]), (p[2], p[3])) {
            None => JsValue::NULL,
            Some(DragStep::Translate(d)) => Obj::new()
                .set("kind", "translate")
                .set("d", f64s(&[d.x, d.y, d.z]))
                .build(),
            Some(DragStep::Rotate(r)) => Obj::new()
                .set("kind", "rotate")
                .set("r", f64s(&[r.x, r.y, r.z]))
                .build(),
            Some(DragStep::Joint { joint, angle }) => Obj::new()
                .set("kind", "joint")
                .set("joint", joint)
                .set("angle", angle)
                .build(),
        }
    }

    /// Re-frames the arm's reach in the canvas (the default view; same as
    /// `resetView`). The view then follows canvas resizes until the user
    /// orbits, pans or zooms.
    pub fn fit(&mut self) {
        self.state.fit();
    }

    /// The bounding box of the arm as drawn (pedestal, links and joints; not
    /// the floor, grid, trail, frames, labels or ghosts) and the canvas size,
    /// all CSS px: `{ x, y, width, height, canvasWidth, canvasHeight }`, or
    /// null when no part of the arm is drawn.
    #[wasm_bindgen(js_name = armBounds, unchecked_return_type = "ArmBounds | null")]
    pub fn arm_bounds(&self) -> JsValue {
        let cam = self.state.camera();
        match self.state.arm_bounds() {
            Some(b) => arm_bounds_obj(
                b.x,
                b.y,
                b.width,
                b.height,
                cam.css_width(),
                cam.css_height(),
            ),
            None => JsValue::NULL,
        }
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
    /// `"toolFrame"`, `"linkFrames"` (the triads of frames 1–5), `"labels"`
    /// (every axis label), `"allLabels"` (labels on every frame drawn, not
    /// only frames 0 and 6), `"dragRings"` (the tool's rotation rings),
    /// `"workspace"` (the workspace shell, default off), `"trailAxes"` (x, y,
    /// z axes in metres around the trail, shown with it; default on),
    /// `"singularities"` (the wrist, elbow and shoulder
    /// distance labels), `"limits"` (each body tinted amber within 10 % of
    /// its joint's range from a limit, red at it), `"collisions"` (bodies in
    /// contact red and outlined, near ones outlined faintly). The last three
    /// are on by default.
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
            "linkFrames" => &mut options.show_link_triads,
            "allLabels" => &mut options.label_all_frames,
            "dragRings" => &mut options.show_drag_rings,
            "workspace" => &mut options.show_workspace,
            "trailAxes" => &mut options.show_trail_axes,
            "singularities" => &mut options.show_singularities,
            "limits" => &mut options.show_limit_tint,
            "collisions" => &mut options.show_contacts,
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
        self.refresh_shell();
        self.shift_shell();
        Ok(())
    }

    /// Marks frames `frames` (numbers 0, the base, to n, the tool): each is drawn, thicker, and
    /// labelled with its number (`x₃ y₃ z₃`) whatever `setVisible` says of the triads. What the
    /// chain panel shows for a hovered link: frames i − 1 and i. `[]` clears the marks. Throws
    /// `WrongType` for what is not an array of numbers and `BadJointIndex` for a number that
    /// is not a frame of the current arm.
    #[wasm_bindgen(js_name = markFrames)]
    pub fn mark_frames(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number[]")] frames: JsValue,
    ) -> JsResult<()> {
        let values = numbers("frames", &frames, Len::Multiple(1, 1 + MAX_LINKS as u32))?;
        let n = self.state.pose().joints();
        let mut bits = 0u16;
        for &f in &values {
            if !(f >= 0.0 && f <= n as f64 && f.fract() == 0.0) {
                return Err(error(
                    "BadJointIndex",
                    "frame {index} does not exist: the arm has frames 0 to {dof}",
                    &[("index", f.into()), ("dof", (n as f64).into())],
                ));
            }
            bits |= 1 << (f as u16);
        }
        let mut options = self.state.options().clone();
        if options.marked_frames != bits {
            options.marked_frames = bits;
            self.state.set_options(options);
        }
        Ok(())
    }

    /// The frames `markFrames` marked, in increasing order.
    #[wasm_bindgen(js_name = markedFrames)]
    pub fn marked_frames(&self) -> Vec<u32> {
        let bits = self.state.options().marked_frames;
        (0..16).filter(|i| bits & (1 << i) != 0).collect()
    }

    /// Whether the next `draw()` would draw.
    #[wasm_bindgen(js_name = needsRedraw)]
    pub fn needs_redraw(&self) -> bool {
        self.state.needs_redraw()
    }

    /// Draws if anything changed since the last draw; returns whether it drew.
    pub fn draw(&mut self) -> bool {
        canvas::redraw_if_needed(&self.canvas, &mut self.painter, &mut self.state)
    }
}

impl Viewer {
    /// Draws the bodies of `core` as its collision check has them (`Robot::body_sizes`: the
    /// PUMA560's for the PUMA family, drawn exactly as the view's defaults, which
    /// `crates/view/tests/bodies.rs` checks; derived from the DH segments for any other arm),
    /// and marks as near the bodies within its clearance.
    fn set_bodies(&mut self, core: &puma_kinematics::Robot) {
        let sizes = core.body_sizes();
        let mut options = self.state.options().clone();
        options.bodies = Some(BodyShapes {
            link_radius: sizes.link_radius.to_vec(),
            hub_radius: sizes.hub_radius.to_vec(),
            hub_length: sizes.hub_length.to_vec(),
            pedestal_radius: sizes.pedestal_radius,
            floor_z: sizes.floor_z,
        });
        options.contact_clearance = sizes.clearance;
        self.state.set_options(options);
    }

    /// Builds the workspace shell of the current model when it is shown and
    /// not yet built for that model (a few ms, once per model).
    fn refresh_shell(&mut self) {
        if !self.state.options().show_workspace || self.shell_model == self.model {
            return;
        }
        let Some(model) = &self.model else { return };
        let workspace = model.workspace().ok(); // a few ms: once
        let shell = workspace.as_ref().map(|ws| {
            std::sync::Arc::new(WorkspaceShell::new(
                &ws.frame(),
                ws.shoulder_offset(),
                ws.theta1_range(),
                ws.loops(),
            ))
        });
        self.state.options_mut().workspace = shell;
        self.workspace = workspace;
        self.shell_model = self.model.clone();
        self.shift_shell();
    }

    /// Shifts the shown shell by the tool point's offset from the wrist centre
    /// for the current tool orientation, so it bounds the tool points reachable
    /// with that orientation (no shift for a model without a tool offset).
    fn shift_shell(&mut self) {
        if !self.state.options().show_workspace {
            return;
        }
        let (Some(ws), Some(model), Some(q)) = (&self.workspace, &self.model, &self.q) else {
            return;
        };
        let offset = model.fkine(q).map_or(Vector3::zeros(), |t| {
            ws.tool_offset(&t.fixed_view::<3, 3>(0, 0).into_owned())
        });
        if self.state.options().workspace_offset != offset {
            self.state.options_mut().workspace_offset = offset;
        }
    }
}

/// Numbers a ghost arm takes in `ghostArmsValue`'s result: its joints' count, `MAX_LINKS`
/// joint values, the style's code and the highlight flag.
const GHOST_STRIDE: usize = MAX_LINKS + 3;

/// How close `q` is to the limits, to self-collision and to the singularities,
/// for the view's tints and labels: the joints' limit margins, each body's
/// nearest contact (`Robot::self_collisions`, the same capsules the view
/// draws) and the singularity distances with the core's "near" thresholds.
fn arm_status(core: &puma_kinematics::Robot, q: &[f64]) -> ArmStatus {
    let mut status = ArmStatus {
        limit_margins: Some(core.limit_margins(q).to_vec()),
        ..ArmStatus::default()
    };
    let index = |b: Body| match b {
        Body::Floor => None,
        Body::Pedestal => Some(0),
        Body::Link(k) => Some(usize::from(k)),
    };
    if let Ok(contacts) = core.self_collisions(q, core.body_sizes()) {
        for c in contacts {
            status.add_contact(index(c.a), index(c.b), c.distance);
        }
    }
    status.singularities = core
        .singularities(q)
        .ok()
        .flatten()
        .map(|s| SingularityStatus {
            wrist: SingularityDistance {
                value: s.wrist,
                near: Singularities::WRIST_NEAR,
            },
            elbow: SingularityDistance {
                value: s.elbow,
                near: Singularities::ELBOW_NEAR,
            },
            shoulder: SingularityDistance {
                value: s.shoulder,
                near: Singularities::SHOULDER_NEAR,
            },
        });
    status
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

/// The view's name for the robot's DH convention (the view does not depend on the kinematics).
fn frame_convention(core: &puma_kinematics::Robot) -> FrameConvention {
    match core.convention() {
        puma_kinematics::DhConvention::Modified => FrameConvention::Modified,
        puma_kinematics::DhConvention::Standard => FrameConvention::Standard,
    }
}

/// The view's mask of `core`'s prismatic joints (bit k − 1 for joint k).
fn sliding_joints(core: &puma_kinematics::Robot) -> u16 {
    core.links()
        .iter()
        .enumerate()
        .filter(|(_, l)| l.kind == puma_kinematics::JointKind::Prismatic)
        .fold(0, |m, (k, _)| m | (1 << k))
}
