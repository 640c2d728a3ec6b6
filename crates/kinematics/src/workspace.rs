//! The workspace: where the wrist centre can be, within the joint limits.
//!
//! # The plane of the arm
//!
//! In the closed form's canonical frames (see [`crate::ik`]) the wrist centre
//! is `Rz(θ1) · (X, D, d1 + Z)` in frame 0, with `D = d2 + d3` the shoulder
//! offset (perpendicular to the arm's plane) and `(X, Z)` depending on `θ2`,
//! `θ3` only. Writing `W = −Z` and `u(α) = (cos α, sin α)`:
//!
//! ```text
//! (X, W) = a2 · u(θ2)  +  L · u(θ2 + θ3 + φ),    L = √(a3² + d4²),  φ = atan2(d4, a3)
//! ```
//!
//! the elbow at `a2 · u(θ2)`, the forearm of length `L` after it. The distance
//! from the shoulder is `ρ² = a2² + L² + 2 a2 L cos(θ3 + φ)`, largest with the
//! elbow stretched (`θ3 = −φ`) and smallest folded (`θ3 = π − φ`).
//!
//! # The boundary
//!
//! The planar region `A` is the image of the rectangle of (canonical) `θ2`,
//! `θ3` limits under that map. Its boundary lies on the images of the
//! rectangle's four edges and of the map's singular curves (where its
//! Jacobian, `∝ sin(θ3 + φ)`, vanishes: the stretched and folded elbow), and
//! each of those is an arc of a circle:
//!
//! * `θ3` at a limit, or at the stretched/folded value when that is inside
//!   the limits: an arc about the shoulder of radius `ρ(θ3)`, spanning
//!   `θ2`'s range;
//! * `θ2` at a limit: an arc of radius `L` about that elbow position, spanning
//!   `θ3`'s range.
//!
//! Each arc is sampled (2,048 points) and a sample is on the boundary when a
//! point 0.1 µm off it, on one side or the other, is outside `A` (the exact
//! membership test below); the ends of each run of boundary samples are
//! refined by bisection to ~1e-12 of the arc, and the runs (exact sub-arcs, the
//! outer and inner envelopes) are chained end to end into closed loops. For
//! Table 1 these are two: the outer one (the 0.8649 m reach, notched where
//! `θ2`'s 270° leave a gap) and the hole about the shoulder that `θ3`'s limits
//! cut out (the folded elbow is outside them).
//!
//! Membership of a point `(X, W)` is exact: `ρ` gives `cos(θ3 + φ)`, hence the
//! two candidate `θ3`, each of which must be within its limits (mod 2π), and
//! then `θ2 = atan2(W, X) − β(θ3)` must be within its limits, `β(θ3)` being the
//! angle of the wrist centre from the upper arm.
//!
//! # Distances
//!
//! Outside, the planar distance is the exact distance to the nearest boundary
//! sub-arc; inside it is minus the distance to the nearest one. In space the
//! region is the plane's region swept over `θ1`'s range at the offset `D`;
//! the distance of a point from it is the minimum over `θ1` of
//! `√((v − D)² + d_A(u, W)²)` (`u`, `v` the point's coordinates in the arm's
//! plane at `θ1`), found by sampling `θ1`'s range and refining each local minimum
//! of the samples by golden-section search; a point whose distance from the waist axis is
//! below `|D|` is outside by at least `|D| − h`. All lengths are metres, angles
//! radians.
//!
//! # The tool
//!
//! The tool point is the wrist centre plus `R · t`, `R` the tool's orientation
//! and `t` the flange-to-tool translation of the model (`d6` and the tool
//! transform, in the tool frame): [`Workspace::tool_offset`]. For a fixed `R`
//! the reachable tool points are the wrist-centre region shifted by `R · t`;
//! that is exact when the wrist (joints 4–6) can produce `R` within its own
//! limits, which it can for most orientations but not all.

use std::f64::consts::{PI, TAU};

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::error::{check_range, to_array, Result};
use crate::robot::Robot;
use crate::transform::{Frame, MAX_TRANSLATION};

/// Samples per arc when the boundary pieces are found.
const ARC_SAMPLES: usize = 2048;

/// How far (m) off an arc the side test looks.
const SIDE_STEP: f64 = 1e-7;

/// Angular tolerance (rad) of the limit tests.
const ANGLE_TOL: f64 = 1e-12;

/// Samples of `θ1`'s range in the spatial distance search.
const THETA1_SAMPLES: usize = 96;

/// The largest angle step (rad) between the display vertices of a loop.
const DISPLAY_STEP: f64 = 1.5 * PI / 180.0;

/// An arc of a circle in the `(X, W)` plane: centre, radius, start angle and
/// (non-negative) angular span.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Arc {
    c: [f64; 2],
    r: f64,
    a0: f64,
    span: f64,
}

impl Arc {
    fn point(&self, t: f64) -> [f64; 2] {
        let (s, c) = (self.a0 + t * self.span).sin_cos();
        [self.c[0] + self.r * c, self.c[1] + self.r * s]
    }

    fn normal(&self, t: f64) -> [f64; 2] {
        let (s, c) = (self.a0 + t * self.span).sin_cos();
        [c, s]
    }

    fn sub(&self, t0: f64, t1: f64) -> Arc {
        Arc {
            c: self.c,
            r: self.r,
            a0: self.a0 + t0 * self.span,
            span: (t1 - t0) * self.span,
        }
    }

    /// The exact distance from `p` to the arc.
    fn distance(&self, p: [f64; 2]) -> f64 {
        let (dx, dy) = (p[0] - self.c[0], p[1] - self.c[1]);
        let d = dx.hypot(dy);
        if d > 0.0 {
            let along = (dy.atan2(dx) - self.a0).rem_euclid(TAU);
            if along <= self.span {
                return (d - self.r).abs();
            }
        } else {
            return self.r;
        }
        let (e0, e1) = (self.point(0.0), self.point(1.0));
        (p[0] - e0[0])
            .hypot(p[1] - e0[1])
            .min((p[0] - e1[0]).hypot(p[1] - e1[1]))
    }
}

/// An angle range `[lo, hi]` (rad), `hi − lo ≥ 2π` meaning every angle.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Range {
    lo: f64,
    hi: f64,
}

impl Range {
    fn full(&self) -> bool {
        self.hi - self.lo >= TAU - ANGLE_TOL
    }

    fn contains(&self, angle: f64) -> bool {
        if self.full() {
            return true;
        }
        let a = (angle - self.lo).rem_euclid(TAU);
        a <= self.hi - self.lo + ANGLE_TOL || a >= TAU - ANGLE_TOL
    }
}

/// The region of wrist-centre positions the arm reaches within its joint
/// limits, computed once per model ([`Robot::workspace`]).
///
/// Coordinates: the arm's plane at angle `θ1` about frame 0's z holds the
/// points `Rz(θ1) · (r, D, z)` of (canonical) frame 0, `D` the shoulder
/// offset; a boundary point `(r, z)` is in metres, `r` negative when the arm
/// reaches back over the shoulder. See the module documentation for the
/// method.
#[derive(Debug, Clone, PartialEq)]
pub struct Workspace {
    a2: f64,
    l: f64,
    phi: f64,
    d1: f64,
    offset: f64,
    theta1: Range,
    theta2: Range,
    theta3: Range,
    /// World → canonical frame 0.
    base_inv: Frame,
    /// The flange-to-tool translation in the tool frame.
    tool_t: Vector3<f64>,
    /// The boundary as exact sub-arcs in `(X, W)`.
    pieces: Vec<Arc>,
    /// The boundary as closed loops of `(r, z)`, the outer one first.
    loops: Vec<Vec<[f64; 2]>>,
}

/// A robot's workspace, built once on first use: part of a `Robot` that
/// its comparison and its debug output leave out (it follows from the rest).
#[derive(Default, Clone)]
pub(crate) struct WorkspaceCache(std::sync::OnceLock<Result<Workspace>>);

impl PartialEq for WorkspaceCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for WorkspaceCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("WorkspaceCache")
    }
}

impl Robot {
    /// [`Robot::workspace`], built on the first call and kept.
    pub(crate) fn cached_workspace(&self) -> Result<&Workspace> {
        self.workspace
            .0
            .get_or_init(|| self.workspace())
            .as_ref()
            .map_err(Clone::clone)
    }

    /// The workspace of this arm within its joint limits.
    ///
    /// # Errors
    /// [`crate::KinematicsError::UnsupportedGeometry`] for an arm that is not
    /// of the PUMA family (as [`Robot::ikine`]).
    pub fn workspace(&self) -> Result<Workspace> {
        Workspace::new(self)
    }
}

/// A point given as three numbers (m), checked as a transform's translation is: beyond
/// ±[`MAX_TRANSLATION`] the squares of a distance overflow and would mean nothing.
pub(crate) fn point_of(p: &[f64]) -> Result<Vector3<f64>> {
    let p: [f64; 3] = to_array("point p", p)?;
    check_range("point p", &p, MAX_TRANSLATION)?;
    Ok(Vector3::from(p))
}

impl Workspace {
    /// The workspace of `robot`; see [`Robot::workspace`].
    ///
    /// # Errors
    /// As [`Robot::workspace`].
    pub fn new(robot: &Robot) -> Result<Self> {
        let g = robot.ik_geometry()?;
        let qlim = robot.qlim();
        let range = |i: usize| {
            let (a, b) = (g.canonical(i, qlim[i][0]), g.canonical(i, qlim[i][1]));
            Range {
                lo: a.min(b),
                hi: a.max(b),
            }
        };
        let mut ws = Workspace {
            a2: g.a2,
            l: g.a3.hypot(g.d4),
            phi: g.d4.atan2(g.a3),
            d1: g.d1,
            offset: g.shoulder_offset,
            theta1: range(0),
            theta2: range(1),
            theta3: range(2),
            base_inv: g.base_inv,
            // tool_inv = (Rᵀ, −Rᵀ t) of the canonical flange → tool (R, t):
            // the tool point is wc + R_flange · t = wc + R_tool · (Rᵀ t).
            tool_t: -g.tool_inv.p,
            pieces: Vec::new(),
            loops: Vec::new(),
        };
        ws.pieces = ws.boundary_pieces();
        ws.loops = ws.chain_loops();
        Ok(ws)
    }

    /// The boundary of the region in the arm's plane as closed loops of
    /// `(r, z)` points (m, frame 0's z; the last point is not repeated), the
    /// outer one first. Table 1 has two: the outer envelope and the hole
    /// about the shoulder.
    pub fn loops(&self) -> &[Vec<[f64; 2]>] {
        &self.loops
    }

    /// The range `[min, max]` (rad) of the angle `θ1` of the arm's plane
    /// about frame 0's z (joint 1's limits, `q1 + offset1`).
    pub fn theta1_range(&self) -> [f64; 2] {
        [self.theta1.lo, self.theta1.hi]
    }

    /// The shoulder offset `D = d2 + d3` (m): the arm's plane is at this
    /// distance from the waist axis.
    pub fn shoulder_offset(&self) -> f64 {
        self.offset
    }

    /// The world pose of the frame the loops are in (the robot's base times
    /// joint 1's fixed part; the base itself for Table 1).
    pub fn frame(&self) -> Matrix4<f64> {
        self.base_inv.inverse().to_matrix()
    }

    /// The tool point minus the wrist centre (m, world) for the tool
    /// orientation `r` (world): `r · t`, `t` the flange-to-tool translation.
    /// Zero for Table 1 without a tool.
    pub fn tool_offset(&self, r: &Matrix3<f64>) -> Vector3<f64> {
        r * self.tool_t
    }

    /// Signed distance (m) of the plane point `(r, z)` from the planar
    /// region: positive outside (exact), negative inside (minus the distance
    /// to the boundary), 0 on it.
    pub fn distance_outside_plane(&self, r: f64, z: f64) -> f64 {
        let p = [r, self.d1 - z];
        let d = self.distance_to_boundary(p);
        if self.contains_plane(p) {
            -d
        } else {
            d
        }
    }

    /// How far (m) the wrist centre `p` (world) is outside the workspace:
    /// positive outside, 0 or negative inside (minus an estimate of the depth:
    /// the distance to the nearest of the boundary in the arm's plane, the
    /// shoulder-offset cylinder and the planes at joint 1's limits).
    pub fn distance_outside(&self, p: &Vector3<f64>) -> f64 {
        let q = self.base_inv.r * p + self.base_inv.p;
        let (px, py, w) = (q.x, q.y, self.d1 - q.z);
        let h2 = px * px + py * py;
        let d = self.offset;
        // Inside through either shoulder branch?
        let reach = (h2 - d * d).max(0.0).sqrt();
        if h2 >= d * d - 2.0 * d.abs() * 1e-12 {
            let mut depth: Option<f64> = None;
            for x in [reach, -reach] {
                let theta1 = if h2 > 0.0 {
                    (py * x - px * d).atan2(px * x + py * d)
                } else {
                    0.0
                };
                if self.theta1.contains(theta1) && self.contains_plane([x, w]) {
                    let mut e = self.distance_to_boundary([x, w]);
                    if d != 0.0 {
                        e = e.min(h2.sqrt() - d.abs());
                    }
                    if !self.theta1.full() {
                        for end in [self.theta1.lo, self.theta1.hi] {
                            e = e.min(self.slice_distance(px, py, w, end));
                        }
                    }
                    depth = Some(depth.map_or(e, |old: f64| old.max(e)));
                }
            }
            if let Some(e) = depth {
                return -e.max(0.0);
            }
        }
        // Outside: the nearest slice.
        let (lo, span) = if self.theta1.full() {
            (0.0, TAU)
        } else {
            (self.theta1.lo, self.theta1.hi - self.theta1.lo)
        };
        let f = |t: f64| self.slice_distance(px, py, w, lo + t);
        let step = span / THETA1_SAMPLES as f64;
        let samples: Vec<f64> = (0..=THETA1_SAMPLES).map(|k| f(k as f64 * step)).collect();
        let mut best = f64::INFINITY;
        for (k, &v) in samples.iter().enumerate() {
            // Refine every local minimum of the samples (the two shoulder
            // branches give one each, with sharp V-shaped bottoms).
            let before = if k > 0 { samples[k - 1] } else { f64::INFINITY };
            let after = samples.get(k + 1).copied().unwrap_or(f64::INFINITY);
            if v <= before && v <= after {
                let t = k as f64 * step;
                best = best
                    .min(v)
                    .min(golden_min(&f, (t - step).max(0.0), (t + step).min(span)));
            }
        }
        if h2 < d * d {
            best = best.max(d.abs() - h2.sqrt());
        }
        best
    }

    /// [`Workspace::distance_outside`] of the wrist centre of the tool point
    /// `p` with the tool orientation `r` (both world).
    pub fn distance_outside_tool(&self, p: &Vector3<f64>, r: &Matrix3<f64>) -> f64 {
        self.distance_outside(&(p - self.tool_offset(r)))
    }

    /// [`Workspace::distance_outside`] of the wrist centre of the tool pose
    /// `t` (4×4, world).
    pub fn distance_outside_pose(&self, t: &Matrix4<f64>) -> f64 {
        let r: Matrix3<f64> = t.fixed_view::<3, 3>(0, 0).into_owned();
        let p = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
        self.distance_outside_tool(&p, &r)
    }

    /// [`Workspace::distance_outside`] of the wrist centre `p` given as three
    /// numbers (m, world), checked as a transform's translation is: beyond
    /// ±[`MAX_TRANSLATION`] the squares of the distance overflow and the
    /// result would mean nothing.
    ///
    /// # Errors
    /// [`crate::KinematicsError::WrongLength`] unless `p` has three numbers,
    /// [`crate::KinematicsError::NotFinite`], and
    /// [`crate::KinematicsError::OutOfRange`] for a coordinate beyond
    /// ±[`MAX_TRANSLATION`].
    pub fn distance_outside_point(&self, p: &[f64]) -> Result<f64> {
        Ok(self.distance_outside(&point_of(p)?))
    }

    /// Whether the wrist centre `p` (world) is inside (to 1e-9 m).
    pub fn contains(&self, p: &Vector3<f64>) -> bool {
        self.distance_outside(p) <= 1e-9
    }

    /// The distance from the canonical point (px, py, W) to the slice at θ1.
    fn slice_distance(&self, px: f64, py: f64, w: f64, theta1: f64) -> f64 {
        let (s, c) = theta1.sin_cos();
        let (u, v) = (c * px + s * py, -s * px + c * py);
        let off = v - self.offset;
        let p = [u, w];
        let inplane = if self.contains_plane(p) {
            0.0
        } else {
            self.distance_to_boundary(p)
        };
        off.hypot(inplane)
    }

    fn distance_to_boundary(&self, p: [f64; 2]) -> f64 {
        self.pieces
            .iter()
            .map(|a| a.distance(p))
            .fold(f64::INFINITY, f64::min)
    }

    /// `β(θ3)`, the angle of the wrist centre from the upper arm, and `ρ(θ3)`.
    fn beta_rho(&self, theta3: f64) -> (f64, f64) {
        let (s, c) = (theta3 + self.phi).sin_cos();
        let (x, y) = (self.a2 + self.l * c, self.l * s);
        (y.atan2(x), x.hypot(y))
    }

    /// Exact membership of `(X, W)` in the planar region.
    fn contains_plane(&self, p: [f64; 2]) -> bool {
        let rho2 = p[0] * p[0] + p[1] * p[1];
        let (a2, l) = (self.a2, self.l);
        let k = (rho2 - a2 * a2 - l * l) / (2.0 * a2 * l);
        // 1e-12 m of reach, as a tolerance on k (dk/dρ = ρ / (a2 L)).
        let tol = rho2.sqrt().max(1e-3) * 1e-12 / (a2 * l).abs();
        if !(-1.0 - tol..=1.0 + tol).contains(&k) {
            return false;
        }
        // max/min, not f64::clamp: its panic message formats floats (see presets.rs).
        #[allow(clippy::manual_clamp)]
        let psi = k.max(-1.0).min(1.0).acos();
        let angle = p[1].atan2(p[0]);
        for e in [psi, -psi] {
            let theta3 = e - self.phi;
            if !self.theta3.contains(theta3) {
                continue;
            }
            let (beta, rho) = self.beta_rho(theta3);
            if rho < 1e-12 || self.theta2.contains(angle - beta) {
                return true;
            }
        }
        false
    }

    /// The arcs the boundary lies on (module documentation).
    fn candidate_arcs(&self) -> Vec<Arc> {
        let mut arcs = Vec::new();
        let (t2, t3) = (self.theta2, self.theta3);
        let span2 = if t2.full() { TAU } else { t2.hi - t2.lo };
        let span3 = if t3.full() { TAU } else { t3.hi - t3.lo };
        let mut theta3s = Vec::new();
        if !t3.full() {
            theta3s.extend([t3.lo, t3.hi]);
        }
        for special in [-self.phi, PI - self.phi] {
            if t3.contains(special) {
                theta3s.push(special);
            }
        }
        for theta3 in theta3s {
            let (beta, rho) = self.beta_rho(theta3);
            arcs.push(Arc {
                c: [0.0, 0.0],
                r: rho,
                a0: t2.lo + beta,
                span: span2,
            });
        }
        if !t2.full() {
            for theta2 in [t2.lo, t2.hi] {
                let (s, c) = theta2.sin_cos();
                arcs.push(Arc {
                    c: [self.a2 * c, self.a2 * s],
                    r: self.l,
                    a0: theta2 + t3.lo + self.phi,
                    span: span3,
                });
            }
        }
        arcs
    }

    fn on_boundary(&self, arc: &Arc, t: f64) -> bool {
        let p = arc.point(t);
        let n = arc.normal(t);
        let side = |s: f64| [p[0] + s * SIDE_STEP * n[0], p[1] + s * SIDE_STEP * n[1]];
        !self.contains_plane(side(1.0)) || !self.contains_plane(side(-1.0))
    }

    /// The runs of each arc that are boundary, as sub-arcs.
    fn boundary_pieces(&self) -> Vec<Arc> {
        let mut pieces = Vec::new();
        for arc in self.candidate_arcs() {
            let n = ARC_SAMPLES;
            let flags: Vec<bool> = (0..=n)
                .map(|k| self.on_boundary(&arc, k as f64 / n as f64))
                .collect();
            let refine = |mut inside: f64, mut outside: f64| {
                for _ in 0..42 {
                    let mid = 0.5 * (inside + outside);
                    if self.on_boundary(&arc, mid) {
                        inside = mid;
                    } else {
                        outside = mid;
                    }
                }
                inside
            };
            let mut k = 0;
            while k <= n {
                if !flags[k] {
                    k += 1;
                    continue;
                }
                let start = k;
                while k < n && flags[k + 1] {
                    k += 1;
                }
                let t0 = if start == 0 {
                    0.0
                } else {
                    refine(start as f64 / n as f64, (start - 1) as f64 / n as f64)
                };
                let t1 = if k == n {
                    1.0
                } else {
                    refine(k as f64 / n as f64, (k + 1) as f64 / n as f64)
                };
                if t1 > t0 {
                    pieces.push(arc.sub(t0, t1));
                }
                k += 1;
            }
        }
        pieces
    }

    /// The pieces chained end to end into closed loops of display points.
    fn chain_loops(&self) -> Vec<Vec<[f64; 2]>> {
        let dist = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
        let mut unused: Vec<Arc> = self.pieces.clone();
        let mut loops = Vec::new();
        while let Some(first) = unused.pop() {
            let start = first.point(0.0);
            let mut chain = vec![first];
            let mut end = first.point(1.0);
            loop {
                // The unused piece with an end nearest `end`, or back to the start.
                let mut best: Option<(usize, bool, f64)> = None;
                for (i, a) in unused.iter().enumerate() {
                    for (rev, e) in [(false, a.point(0.0)), (true, a.point(1.0))] {
                        let d = dist(e, end);
                        if best.is_none_or(|b| d < b.2) {
                            best = Some((i, rev, d));
                        }
                    }
                }
                match best {
                    Some((i, rev, d)) if d < dist(start, end) || chain.len() < 2 && d < 1e-6 => {
                        let mut a = unused.swap_remove(i);
                        if rev {
                            a = Arc {
                                a0: a.a0 + a.span,
                                span: -a.span,
                                ..a
                            };
                        }
                        end = a.point(1.0);
                        chain.push(a);
                    }
                    _ => break,
                }
            }
            let mut points = Vec::new();
            for a in &chain {
                let steps = ((a.span.abs() / DISPLAY_STEP).ceil() as usize).max(1);
                for k in 0..steps {
                    let p = a.point(k as f64 / steps as f64);
                    points.push([p[0], self.d1 - p[1]]);
                }
            }
            if points.len() >= 3 {
                loops.push(points);
            }
        }
        let area = |l: &Vec<[f64; 2]>| {
            let n = l.len();
            (0..n)
                .map(|i| {
                    let (a, b) = (l[i], l[(i + 1) % n]);
                    a[0] * b[1] - a[1] * b[0]
                })
                .sum::<f64>()
                .abs()
        };
        loops.sort_by(|a, b| area(b).total_cmp(&area(a)));
        loops
    }
}

/// The smallest value of `f` golden-section search finds in `[a, b]`.
fn golden_min(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut e) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fe) = (f(c), f(e));
    for _ in 0..50 {
        if fc < fe {
            (b, e, fe) = (e, c, fc);
            c = b - g * (b - a);
            fc = f(c);
        } else {
            (a, c, fc) = (c, e, fe);
            e = a + g * (b - a);
            fe = f(e);
        }
    }
    fc.min(fe)
}
