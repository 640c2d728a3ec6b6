//! Dragging the arm in the view: what a press grabs ([`Grab`]: a tool axis handle, a rotation
//! ring, the tool itself, or a link) and what a pointer move of the grab asks for
//! ([`DragStep`]: a world translation of the tool, a world rotation about one of its axes, or a
//! turn of one joint). Only geometry: the page hands the step to the kinematics (a jog on the
//! arm's own configuration, or a joint move), which decides whether it can be made.
//!
//! Conventions: screen points in **CSS** px (origin top-left, y down), as pointer events give
//! them; world metres and radians; the tool's axes are the columns of the world pose of frame 6.
//! The rotation rings are drawn (part [`Part::DragRing`]) around the tool origin, one in the
//! plane square to each tool axis, of radius [`RING_SCALE`] × the triad length.

use nalgebra::{Matrix4, Vector3};

use crate::arm::{collect_solids, perpendiculars, Look};
use crate::color::Rgba;
use crate::display::{DisplayList, Part, Primitive, ScreenPoint};
use crate::scene::{translation, Builder};
use crate::state::ViewState;

/// A ring's radius as a fraction of `SceneOptions::triad_length`.
pub const RING_SCALE: f64 = 0.7;
/// How near (CSS px) a press must be to an axis handle or a ring to grab it.
pub const GRAB_PX: f64 = 7.0;
/// How near (CSS px) to the tool origin a press grabs the tool (besides its drawn parts).
pub const TOOL_GRAB_PX: f64 = 14.0;
/// The farthest a pointer position may be from the canvas origin, CSS px (10⁶, a thousand
/// screens): [`ViewState::drag_step`] ignores a drag from or to beyond it, whose products with
/// the view's scales would overflow to infinity and NaN.
pub const MAX_POINTER_PX: f64 = 1e6;

/// Segments of a drawn ring.
const RING_SEGMENTS: usize = 32;
/// The least size (CSS px, across) of every grab target of a finger ([`Pointer::Touch`]): the
/// tool's target is the square of this side centred on the tool point, a link's every point
/// within half of it of the link's drawn outline.
pub const TOUCH_TARGET_PX: f64 = 44.0;
/// The grid step (CSS px) over which a link's own touch region is measured.
const AREA_STEP_PX: f64 = 4.0;
/// A link is a finger's target when its own region, measured without the drawn order's
/// tie-breaks, is this many times a [`TOUCH_TARGET_PX`] square (so that with them it is still
/// one; `tests/touch.rs` measures the real regions).
const AREA_MARGIN: f64 = 1.25;

/// What presses: a mouse or pen grabs what is drawn under its tip (within [`GRAB_PX`] of a handle,
/// [`TOOL_GRAB_PX`] of the tool point); a finger grabs targets of at least
/// [`TOUCH_TARGET_PX`] across (see [`ViewState::grab_at_with`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Pointer {
    /// A mouse or pen: fine targets.
    #[default]
    Mouse,
    /// A finger: coarse targets.
    Touch,
}

/// What a press on the view takes hold of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Grab {
    /// The tool's axis `0..=2` (x, y, z of frame 6): a drag moves the tool along it.
    Axis(u8),
    /// The ring around the tool's axis `0..=2`: a drag turns the tool about it.
    Ring(u8),
    /// The tool (flange, wrist or the tool frame's origin): a drag moves it in the plane facing
    /// the camera.
    Tool,
    /// A link or joint body moved by joint `1..n` (the last joint's body is the tool's; `1..=5`
    /// of the PUMA560): a drag turns that joint.
    Link(u8),
}

/// What a drag from one pointer position to the next asks of the arm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DragStep {
    /// Move the tool origin by this world vector, m (orientation kept).
    Translate(Vector3<f64>),
    /// Turn the tool about its origin by this world rotation vector (axis × angle, rad).
    Rotate(Vector3<f64>),
    /// Move joint `joint` (1–n) by `angle`: a turn (rad), or for a sliding joint
    /// ([`crate::ArmPose::sliding`]) a slide along its axis (m).
    Joint {
        /// The joint, 1-based.
        joint: u8,
        /// The change of its value: rad, or m for a sliding joint.
        angle: f64,
    },
}

fn axis(m: &Matrix4<f64>, c: usize) -> Vector3<f64> {
    Vector3::new(m[(0, c)], m[(1, c)], m[(2, c)])
}

/// Distance from `p` to the segment `a`–`b` (2D).
fn segment_distance(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dy).powi(2)).sqrt()
}

/// The world points of the ring about `axis` (unit) centred at `o`, radius `r`.
fn ring_points(o: &Vector3<f64>, axis: &Vector3<f64>, r: f64) -> [Vector3<f64>; RING_SEGMENTS] {
    // (sin, cos) of the ring's angles, computed once: three rings a frame.
    static TURNS: std::sync::OnceLock<[(f64, f64); RING_SEGMENTS]> = std::sync::OnceLock::new();
    let turns = TURNS.get_or_init(|| {
        core::array::from_fn(|k| {
            (k as f64 * core::f64::consts::TAU / RING_SEGMENTS as f64).sin_cos()
        })
    });
    let (u, v) = perpendiculars(axis);
    core::array::from_fn(|k| {
        let (s, c) = turns[k];
        o + (u * c + v * s) * r
    })
}

impl Builder<'_> {
    /// The three rotation rings around the tool origin (part [`Part::DragRing`]), drawn in the
    /// axis colours, thin and translucent, as closed polylines.
    pub(crate) fn drag_rings(&mut self, tool: &Matrix4<f64>) {
        let o = translation(tool);
        let r = self.opt.triad_length * RING_SCALE;
        let pal = self.opt.palette;
        let colors = [pal.axis_x, pal.axis_y, pal.axis_z];
        let width = self.px(self.opt.line_width * 0.75);
        for (c, color) in colors.iter().enumerate() {
            let world = ring_points(&o, &axis(tool, c), r);
            let mut points = Vec::with_capacity(RING_SEGMENTS + 1);
            let mut depth = 0.0;
            for p in world.iter().chain(core::iter::once(&world[0])) {
                match self.view.project(p) {
                    Some((x, y, d)) => {
                        points.push(ScreenPoint::new(x, y));
                        depth += d;
                    }
                    None => return, // behind the eye: no rings this frame
                }
            }
            let depth = depth / points.len() as f64;
            let layer = self.annotation_layer();
            self.list.push(
                layer,
                Part::DragRing(c as u8),
                depth,
                Primitive::Polyline {
                    points,
                    width,
                    color: color.with_alpha(150),
                },
            );
        }
    }
}

impl ViewState {
    /// What a press at CSS px `(x, y)` grabs, or `None` (empty space: the camera's). In order:
    /// an axis handle of the tool frame (its outer three quarters) or a ring, when the tool
    /// frame is shown; the tool (within [`TOOL_GRAB_PX`] of its origin, or its last two links);
    /// a link or joint body of joints 1–6, the topmost drawn there. The mouse's
    /// [`ViewState::grab_at_with`].
    #[must_use]
    pub fn grab_at(&self, x: f64, y: f64) -> Option<Grab> {
        self.grab_at_with(x, y, Pointer::Mouse)
    }

    /// What a press of `pointer` at CSS px `(x, y)` grabs, or `None` (the camera's).
    ///
    /// [`Pointer::Mouse`]: as [`ViewState::grab_at`] says. [`Pointer::Touch`]: every target is
    /// at least [`TOUCH_TARGET_PX`] across, and where targets that large overlap, in order:
    /// 1. an axis handle or a ring within half of it, only when the rings are drawn at least
    ///    1.5 × [`TOUCH_TARGET_PX`] in radius (a finger cannot tell them apart from the tool
    ///    otherwise: a phone's default view draws them 20 px across) and outside the tool's
    ///    square;
    /// 2. the tool: the [`TOUCH_TARGET_PX`] square centred on the tool point (the wrist bodies
    ///    drawn inside it are the tool's too: on a phone's default view the wrist is a 20 px
    ///    blob, and moving the tool is what a finger there means);
    /// 3. the link (joint 1–5 body; the flange is the tool's) whose drawn outline is nearest,
    ///    within half of [`TOUCH_TARGET_PX`]; on its outline (two links drawn there), the
    ///    topmost drawn. A link whose own region there is smaller than a [`TOUCH_TARGET_PX`]
    ///    square is no target for a finger (its neighbours take its place): on a phone's
    ///    default view that is links 4 and 5, whose bodies are drawn inside the tool's square
    ///    (their joints are still the sliders' and the joint jog's).
    #[must_use]
    pub fn grab_at_with(&self, x: f64, y: f64, pointer: Pointer) -> Option<Grab> {
        if !(x.is_finite() && y.is_finite() && self.pose().is_finite()) {
            return None;
        }
        if pointer == Pointer::Touch {
            return self.touch_grab_at(x, y);
        }
        let dpr = self.camera().dpr();
        let view = self.camera().view();
        let css = |p: &Vector3<f64>| view.project(p).map(|(px, py, _)| (px / dpr, py / dpr));
        let tool = self.pose().tool();
        let o = translation(&tool);
        let here = (x, y);
        let opt = self.options();
        if opt.show_tool_triad {
            let len = opt.triad_length;
            let mut best: Option<(f64, Grab)> = None;
            for c in 0..3 {
                let a = axis(&tool, c);
                if let (Some(p0), Some(p1)) = (css(&(o + a * (0.25 * len))), css(&(o + a * len))) {
                    let d = segment_distance(here, p0, p1);
                    if d <= GRAB_PX && best.is_none_or(|(b, _)| d < b) {
                        best = Some((d, Grab::Axis(c as u8)));
                    }
                }
            }
            if opt.show_drag_rings {
                for c in 0..3 {
                    let pts = ring_points(&o, &axis(&tool, c), len * RING_SCALE);
                    for k in 0..RING_SEGMENTS {
                        let (Some(p0), Some(p1)) =
                            (css(&pts[k]), css(&pts[(k + 1) % RING_SEGMENTS]))
                        else {
                            continue;
                        };
                        let d = segment_distance(here, p0, p1);
                        if d <= GRAB_PX && best.is_none_or(|(b, _)| d < b) {
                            best = Some((d, Grab::Ring(c as u8)));
                        }
                    }
                }
            }
            if let Some((_, g)) = best {
                return Some(g);
            }
        }
        if let Some(p) = css(&o) {
            if ((p.0 - x).powi(2) + (p.1 - y).powi(2)).sqrt() <= TOOL_GRAB_PX {
                return Some(Grab::Tool);
            }
        }
        let dpr = self.camera().dpr();
        let last = self.last_joint();
        match self.scene_part_at(x * dpr, y * dpr)? {
            // the flange and the last hub (joint 6 of the PUMA560) are the tool's
            Part::Link(k) | Part::Joint(k) if k == last => Some(Grab::Tool),
            Part::Link(k) | Part::Joint(k) if (1..last).contains(&k) => Some(Grab::Link(k)),
            _ => None,
        }
    }

    /// The last joint, 1-based (6 for the PUMA560): its body is the tool's.
    fn last_joint(&self) -> u8 {
        u8::try_from(self.pose().joints()).unwrap_or(u8::MAX)
    }

    /// [`ViewState::grab_at_with`] for a finger; the point and the pose are finite.
    fn touch_grab_at(&self, x: f64, y: f64) -> Option<Grab> {
        let half = 0.5 * TOUCH_TARGET_PX;
        let dpr = self.camera().dpr();
        let view = self.camera().view();
        let css = |p: &Vector3<f64>| view.project(p).map(|(px, py, d)| (px / dpr, py / dpr, d));
        let tool = self.pose().tool();
        let o = translation(&tool);
        let here = (x, y);
        let Some((ox, oy, od)) = css(&o) else {
            return None; // the tool behind the eye: nothing a finger can reach
        };
        let in_tool_square = (x - ox).abs() <= half && (y - oy).abs() <= half;
        let opt = self.options();
        if opt.show_tool_triad && !in_tool_square {
            let len = opt.triad_length;
            let ring_px = len * RING_SCALE * view.focal_px / od / dpr;
            if ring_px >= 1.5 * TOUCH_TARGET_PX {
                let mut best: Option<(f64, Grab)> = None;
                let mut consider = |d: f64, g: Grab| {
                    if d <= half && best.is_none_or(|(b, _)| d < b) {
                        best = Some((d, g));
                    }
                };
                for c in 0..3 {
                    let a = axis(&tool, c);
                    if let (Some(p0), Some(p1)) =
                        (css(&(o + a * (0.25 * len))), css(&(o + a * len)))
                    {
                        let d = segment_distance(here, (p0.0, p0.1), (p1.0, p1.1));
                        consider(d, Grab::Axis(c as u8));
                    }
                    if opt.show_drag_rings {
                        let pts = ring_points(&o, &a, len * RING_SCALE);
                        for k in 0..RING_SEGMENTS {
                            if let (Some(p0), Some(p1)) =
                                (css(&pts[k]), css(&pts[(k + 1) % RING_SEGMENTS]))
                            {
                                let d = segment_distance(here, (p0.0, p0.1), (p1.0, p1.1));
                                consider(d, Grab::Ring(c as u8));
                            }
                        }
                    }
                }
                if let Some((_, g)) = best {
                    return Some(g);
                }
            }
        }
        if in_tool_square {
            return Some(Grab::Tool);
        }
        // the links: the nearest drawn outline within reach of the finger
        let look = Look {
            link: Rgba::new(0, 0, 0, 255),
            joint: Rgba::new(0, 0, 0, 255),
            pedestal: None,
            part: None,
        };
        let last = self.last_joint();
        let mut solids = Vec::with_capacity(16);
        collect_solids(opt, self.pose(), &look, &mut solids);
        // Each solid drawn: its link's grab, its ends in CSS px and its drawn half-width (at
        // the depth of its nearer end).
        let drawn: Vec<_> = solids
            .iter()
            .filter_map(|s| {
                let grab = match s.part {
                    Part::Link(k) | Part::Joint(k) if k == last => Grab::Tool,
                    Part::Link(k) | Part::Joint(k) if (1..last).contains(&k) => Grab::Link(k),
                    _ => return None,
                };
                let (a, b) = (css(&s.a)?, css(&s.b)?);
                let r = s.radius * view.focal_px / a.2.min(b.2) / dpr;
                Some((grab, (a.0, a.1), (b.0, b.1), r))
            })
            .collect();
        // A link whose own region (where its outline is the nearest, outside the tool's
        // square) is smaller than a finger's target is no target of its own: a press there is
        // its neighbour's. On a phone's default view that is the wrist's links, drawn as a
        // 20 px blob inside the tool's square.
        let owner = |p: (f64, f64)| -> Option<Grab> {
            if (p.0 - ox).abs() <= half && (p.1 - oy).abs() <= half {
                return Some(Grab::Tool);
            }
            let mut best: Option<(f64, Grab)> = None;
            for &(g, a, b, r) in &drawn {
                let d = (segment_distance(p, a, b) - r).max(0.0);
                if d <= half && best.is_none_or(|(e, _)| d < e) {
                    best = Some((d, g));
                }
            }
            best.map(|(_, g)| g)
        };
        let mut offered = vec![true; usize::from(last)];
        for (k, ok) in offered.iter_mut().enumerate().skip(1) {
            let grab = Grab::Link(k as u8);
            let mut b = (
                f64::INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NEG_INFINITY,
            );
            for &(_, p, q, r) in drawn.iter().filter(|d| d.0 == grab) {
                let m = r + half;
                b = (
                    b.0.min(p.0.min(q.0) - m),
                    b.1.min(p.1.min(q.1) - m),
                    b.2.max(p.0.max(q.0) + m),
                    b.3.max(p.1.max(q.1) + m),
                );
            }
            // counted until it is enough (a link drawn long is done in a few rows)
            let enough = AREA_MARGIN * TOUCH_TARGET_PX * TOUCH_TARGET_PX;
            let mut area = 0.0;
            let mut y = b.1 + 0.5 * AREA_STEP_PX;
            'rows: while y < b.3 {
                let mut x = b.0 + 0.5 * AREA_STEP_PX;
                while x < b.2 {
                    if owner((x, y)) == Some(grab) {
                        area += AREA_STEP_PX * AREA_STEP_PX;
                        if area >= enough {
                            break 'rows;
                        }
                    }
                    x += AREA_STEP_PX;
                }
                y += AREA_STEP_PX;
            }
            *ok = area >= enough;
        }
        let offered = |g: Grab| match g {
            Grab::Link(k) => offered[k as usize],
            _ => true,
        };
        let mut best: Option<(f64, Grab)> = None;
        for &(grab, a, b, r) in drawn.iter().filter(|d| offered(d.0)) {
            let d = (segment_distance(here, a, b) - r).max(0.0);
            if d <= half && best.is_none_or(|(e, _)| d < e) {
                best = Some((d, grab));
            }
        }
        let (d, g) = best?;
        if d > 0.0 {
            return Some(g);
        }
        // on the drawn arm: the body drawn there, as a mouse would have it
        Some(match self.scene_part_at(x * dpr, y * dpr) {
            Some(Part::Link(k) | Part::Joint(k)) if k == last => Grab::Tool,
            Some(Part::Link(k) | Part::Joint(k))
                if (1..last).contains(&k) && offered(Grab::Link(k)) =>
            {
                Grab::Link(k)
            }
            _ => g,
        })
    }

    /// What dragging `grab` from CSS px `from` to `to` asks for; `None` when the move says
    /// nothing (no motion, an axis seen end-on, a point behind the eye, a point not finite or
    /// beyond ±10⁶ px).
    ///
    /// - [`Grab::Tool`]: the world vector that moves the tool origin with the pointer in the
    ///   plane through it facing the camera.
    /// - [`Grab::Axis`]: the pointer's motion along the axis's drawn direction, as a world
    ///   vector along that axis (the handle stays under the pointer).
    /// - [`Grab::Ring`] / [`Grab::Link`]: the angle the pointer turned about the projected
    ///   centre (the tool origin, or joint k's origin), signed by which way the axis faces the
    ///   camera — a world rotation vector about the tool axis, or a joint angle.
    #[must_use]
    pub fn drag_step(&self, grab: Grab, from: (f64, f64), to: (f64, f64)) -> Option<DragStep> {
        // !(|v| <= MAX) is also true for NaN
        let sane = [from.0, from.1, to.0, to.1]
            .iter()
            .all(|v| v.abs() <= MAX_POINTER_PX);
        if !sane || from == to || !self.pose().is_finite() {
            return None;
        }
        let dpr = self.camera().dpr();
        let view = self.camera().view();
        // the pointer's motion in device px, and in y-up screen axes
        let (dx, dy) = ((to.0 - from.0) * dpr, (to.1 - from.1) * dpr);
        let tool = self.pose().tool();
        let o = translation(&tool);
        let len = self.options().triad_length;
        // How far (m) the pointer moved along the axis `a` through `o`, as drawn `len` long;
        // None end-on (no direction to drag along).
        let along = |o: &Vector3<f64>, a: &Vector3<f64>| -> Option<f64> {
            let (x0, y0, _) = view.project(o)?;
            let (x1, y1, _) = view.project(&(o + a * len))?;
            let (sx, sy) = (x1 - x0, y1 - y0);
            let s2 = sx * sx + sy * sy;
            (s2 >= 4.0).then(|| (dx * sx + dy * sy) / s2 * len)
        };
        let turn = |centre: &Vector3<f64>, a: &Vector3<f64>| -> Option<f64> {
            let (cx, cy, _) = view.project(centre)?;
            let (ax, ay) = (from.0 * dpr - cx, cy - from.1 * dpr);
            let (bx, by) = (to.0 * dpr - cx, cy - to.1 * dpr);
            if ax.hypot(ay) < 2.0 || bx.hypot(by) < 2.0 {
                return None; // too near the centre to tell a direction
            }
            let seen = (ax * by - ay * bx).atan2(ax * bx + ay * by);
            // an axis pointing at the camera turns anticlockwise on screen with its angle
            let facing = -a.dot(&view.forward);
            Some(if facing >= 0.0 { seen } else { -seen })
        };
        match grab {
            Grab::Tool => {
                let depth = (o - view.eye).dot(&view.forward);
                if depth <= view.near {
                    return None;
                }
                let k = depth / view.focal_px;
                Some(DragStep::Translate((view.right * dx - view.up * dy) * k))
            }
            Grab::Axis(c) => {
                let a = axis(&tool, usize::from(c.min(2)));
                Some(DragStep::Translate(a * along(&o, &a)?))
            }
            Grab::Ring(c) => {
                let a = axis(&tool, usize::from(c.min(2)));
                Some(DragStep::Rotate(a * turn(&o, &a)?))
            }
            Grab::Link(k) => {
                let last = self.last_joint();
                if last == 0 {
                    return None; // no joint to turn
                }
                let k = k.clamp(1, last);
                // About joint k's own axis: frame k's z in modified DH, frame k − 1's in standard.
                let frame = self.pose().joint_frame(usize::from(k));
                let a = axis(&frame, 2);
                // A sliding joint along its axis with the pointer, as a tool handle moves the tool.
                let angle = if self.pose().slides(usize::from(k)) {
                    along(&translation(&frame), &a)?
                } else {
                    turn(&translation(&frame), &a)?
                };
                Some(DragStep::Joint { joint: k, angle })
            }
        }
    }
}

impl DisplayList {
    /// The part of the arm (pedestal, link or joint body) drawn topmost at `(x, y)` in
    /// **device** px, or `None`. The list must be sorted (as [`crate::Scene::build`] returns it).
    #[must_use]
    pub fn arm_part_at(&self, x: f64, y: f64) -> Option<Part> {
        self.topmost_polygon_at(x, y, Part::is_arm)
    }
}
