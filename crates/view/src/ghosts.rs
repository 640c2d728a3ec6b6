//! Ghost arms: translucent whole arms (an IK solution, the goal pose, a pose outside the limits)
//! drawn with the arm's own shapes, depth-sorted with it, and hit-tested on screen.

use core::fmt;

use nalgebra::Vector3;

use crate::arm::{collect_solids, Look, Solid};
use crate::color::Rgba;
use crate::display::{DisplayList, Layer, Part, Primitive, ScreenPoint, Stroke};
use crate::scene::{ArmPose, Builder};

/// What a ghost arm shows, which sets its colour ([`crate::Palette`]'s `ghost_*` entries).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum GhostStyle {
    /// The arm at the goal pose (green-ish, like the goal frame).
    Goal,
    /// One inverse-kinematics solution inside the joint limits (blue-ish).
    #[default]
    Solution,
    /// A pose with a joint outside its limits: reddish, fainter, every facet outlined, so it reads
    /// as "not allowed" next to the solutions.
    OutOfLimits,
}

impl GhostStyle {
    /// The style named `"goal"`, `"solution"` or `"outOfLimits"` (the JS names), or `None`.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "goal" => Some(Self::Goal),
            "solution" => Some(Self::Solution),
            "outOfLimits" => Some(Self::OutOfLimits),
            _ => None,
        }
    }
}

/// One translucent whole arm: its frames (like the arm's, [`ArmPose`]: world pose of frame 0 and
/// ⁰T₁ … ⁰Tₙ, metres), its style and whether it is highlighted (drawn more opaque and outlined,
/// e.g. the solution under the pointer). No shadow and no pedestal: it shares the arm's base.
#[derive(Debug, Clone, PartialEq)]
pub struct GhostArm {
    /// The ghost's frames.
    pub pose: ArmPose,
    /// What it shows.
    pub style: GhostStyle,
    /// Drawn stronger than the other ghosts.
    pub highlight: bool,
}

/// Why a list of ghost arms was refused ([`crate::ViewState::set_ghost_arms`]); the list in the
/// view is left as it was.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GhostArmError {
    /// More than [`MAX_GHOST_ARMS`] arms.
    TooMany {
        /// How many were given.
        count: usize,
        /// The most allowed.
        max: usize,
    },
    /// Arm `index` (0-based) has a non-finite matrix entry.
    NotFinite {
        /// Which arm.
        index: usize,
    },
}

impl fmt::Display for GhostArmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::TooMany { count, max } => {
                write!(f, "{count} ghost arms given, at most {max} are drawn")
            }
            Self::NotFinite { index } => write!(f, "ghost arm {index} has a non-finite frame"),
        }
    }
}

impl std::error::Error for GhostArmError {}

/// The most ghost arms a view holds: the eight IK solutions and one goal arm.
pub const MAX_GHOST_ARMS: usize = 9;

/// Points around each end of a ghost cylinder whose projections' hull is its outline.
const GHOST_RIM: usize = 8;

/// While one ghost arm is highlighted (the solution under the pointer or its row), every other
/// ghost's fill alpha is scaled by this, so the highlighted one stands out where the solutions
/// overlap on screen (at pose B the eight collapse into two blobs from the default camera).
pub const FADED_GHOST_ALPHA: f64 = 0.4;

impl GhostArm {
    /// Fill colour (alpha included) and facet outline of this ghost under `palette`; `faded`
    /// when another ghost is highlighted ([`FADED_GHOST_ALPHA`]).
    fn finish(&self, palette: &crate::Palette, dpr: f64, faded: bool) -> (Rgba, Option<Stroke>) {
        let base = match self.style {
            GhostStyle::Goal => palette.ghost_goal,
            GhostStyle::Solution => palette.ghost_solution,
            GhostStyle::OutOfLimits => palette.ghost_out_of_limits,
        };
        let fill = if self.highlight {
            base.with_alpha(base.a.saturating_mul(2).max(palette.ghost_highlight_alpha))
        } else if faded {
            // at least 1: a faded ghost is still drawn (and still hit-tested)
            base.with_alpha(((f64::from(base.a) * FADED_GHOST_ALPHA).round() as u8).max(1))
        } else {
            base
        };
        let outline = |alpha: u8, width: f64| Stroke {
            color: base.scaled(0.7).with_alpha(alpha),
            width: width * dpr,
        };
        let stroke = match (self.style, self.highlight) {
            (GhostStyle::OutOfLimits, false) if faded => Some(outline(45, 1.0)),
            (GhostStyle::OutOfLimits, false) => Some(outline(110, 1.0)),
            (_, true) => Some(outline(200, 1.0)),
            _ => None,
        };
        (fill, stroke)
    }
}

impl Builder<'_> {
    /// Draw `SceneOptions::ghost_arms` (at most [`MAX_GHOST_ARMS`]; arms with non-finite frames
    /// are skipped) as translucent cylinders tagged [`Part::GhostArm`] with their index. A
    /// highlighted ghost is drawn in front of everything else in the scene (the arm and the
    /// other ghosts), and while one is, the others are faded ([`FADED_GHOST_ALPHA`]).
    pub(crate) fn ghost_arms(&mut self) {
        let opt = self.opt;
        let mut solids = core::mem::take(&mut self.solids);
        let rim: [(f64, f64); GHOST_RIM] = core::array::from_fn(|k| {
            (k as f64 * core::f64::consts::TAU / GHOST_RIM as f64).sin_cos()
        });
        let arms = &opt.ghost_arms[..opt.ghost_arms.len().min(MAX_GHOST_ARMS)];
        let faded = arms.iter().any(|g| g.highlight && g.pose.is_finite());
        for (i, ghost) in arms.iter().enumerate() {
            if !ghost.pose.is_finite() {
                continue;
            }
            let (fill, stroke) = ghost.finish(&opt.palette, self.view.dpr, faded);
            let look = Look {
                link: fill,
                joint: fill,
                pedestal: None,
                part: Some(Part::GhostArm(i as u8)),
            };
            solids.clear();
            collect_solids(opt, &ghost.pose, &look, &mut solids);
            for s in &solids {
                self.ghost_cylinder(s, stroke, &rim, ghost.highlight);
            }
        }
        self.solids = solids;
    }
}

impl Builder<'_> {
    /// A ghost's cylinder as one translucent polygon: the convex outline of its projection (the
    /// hull of the projected rims of its two end discs), shaded by the Lambert term of its side
    /// facing the eye, under the sort key of the nearest point of its bounding sphere. One
    /// polygon a solid keeps eight ghosts cheap and their alpha even (no facet seams).
    /// `in_front`: sorted after everything else in the scene (a highlighted ghost), keeping
    /// the order of its own solids. Skipped when any of it is behind the near plane.
    fn ghost_cylinder(
        &mut self,
        s: &Solid,
        stroke: Option<Stroke>,
        rim: &[(f64, f64); GHOST_RIM],
        in_front: bool,
    ) {
        let Some((len, w, u, v)) = s.axes() else {
            return;
        };
        let mut pts: Vec<ScreenPoint> = Vec::with_capacity(2 * GHOST_RIM);
        for c in [s.a, s.b] {
            for &(sk, ck) in rim {
                match self.view.project(&(c + (u * ck + v * sk) * s.radius)) {
                    Some((x, y, _)) => pts.push(ScreenPoint::new(x, y)),
                    None => return,
                }
            }
        }
        let hull = convex_hull(pts);
        if hull.len() < 3 {
            return;
        }
        let mid = (s.a + s.b) * 0.5;
        let to_eye = self.view.eye - mid;
        let side: Vector3<f64> = to_eye - w * to_eye.dot(&w);
        let color = self.shade(s.color, &side);
        let bound = (0.25 * len * len + s.radius * s.radius).sqrt();
        let mut key = self.view.to_view(&mid).z - bound;
        if in_front {
            // nearer than anything in front of the eye: after every other item of the scene
            key -= IN_FRONT;
        }
        self.list.push(
            Layer::Scene,
            s.part,
            key,
            Primitive::Polygon {
                points: hull,
                fill: color,
                stroke,
            },
        );
    }
}

/// How much nearer (metres of view depth) a highlighted ghost's solids are sorted than they
/// are: more than any depth a drawn scene spans, so they come after every other scene item.
const IN_FRONT: f64 = 1e6;

/// The convex hull of `pts` (Andrew's monotone chain), counter-clockwise in a y-up frame.
pub(crate) fn convex_hull(mut pts: Vec<ScreenPoint>) -> Vec<ScreenPoint> {
    pts.sort_unstable_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    let cross = |o: ScreenPoint, a: ScreenPoint, b: ScreenPoint| {
        (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
    };
    let mut hull: Vec<ScreenPoint> = Vec::with_capacity(pts.len() + 1);
    let add = |hull: &mut Vec<ScreenPoint>, start: usize, p: ScreenPoint| {
        while hull.len() >= start + 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
        {
            hull.pop();
        }
        hull.push(p);
    };
    for &p in &pts {
        add(&mut hull, 0, p);
    }
    hull.pop();
    let start = hull.len();
    for &p in pts.iter().rev() {
        add(&mut hull, start, p);
    }
    hull.pop();
    hull
}

/// Even-odd point-in-polygon test, device px.
fn inside(points: &[ScreenPoint], x: f64, y: f64) -> bool {
    let mut hit = false;
    let n = points.len();
    for i in 0..n {
        let (a, b) = (points[i], points[(i + n - 1) % n]);
        if (a.y > y) != (b.y > y) && x < a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y) {
            hit = !hit;
        }
    }
    hit
}

impl DisplayList {
    /// The index of the topmost ghost arm ([`Part::GhostArm`]) whose drawn facets cover the
    /// point `(x, y)` in **device** px, or `None`. Only ghost arms are considered: the arm, the
    /// annotations and the ground drawn over a ghost do not hide it. The list must be sorted
    /// (as [`crate::Scene::build`] returns it).
    #[must_use]
    pub fn ghost_arm_at(&self, x: f64, y: f64) -> Option<usize> {
        match self.topmost_polygon_at(x, y, |p| matches!(p, Part::GhostArm(_)))? {
            Part::GhostArm(i) => Some(usize::from(i)),
            _ => None,
        }
    }

    /// The part of the topmost polygon covering `(x, y)` (device px) among the parts `which`
    /// accepts, or `None`; the list must be sorted, topmost last.
    pub(crate) fn topmost_polygon_at(
        &self,
        x: f64,
        y: f64,
        which: impl Fn(Part) -> bool,
    ) -> Option<Part> {
        if !(x.is_finite() && y.is_finite()) {
            return None;
        }
        self.items.iter().rev().find_map(|it| match &it.primitive {
            Primitive::Polygon { points, .. } if which(it.part) && inside(points, x, y) => {
                Some(it.part)
            }
            _ => None,
        })
    }
}
