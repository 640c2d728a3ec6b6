//! Closed-form inverse kinematics of PUMA-type arms (paper section 2.3).
//!
//! The paper follows Paul's method: pre-multiply `0T6` by `A_1⁻¹`, `A_2⁻¹`, …
//! and equate elements. For this frame assignment (Craig's) that gives:
//!
//! * **joint 1** from the wrist centre's horizontal position and the shoulder
//!   offset `D = d2 + d3`: two solutions (shoulder left/right);
//! * **joint 3** from the wrist centre's distance to the shoulder (law of
//!   cosines in `a2`, `a3`, `d4`): two solutions (elbow up/down);
//! * **joint 2** from a 2×2 linear system, one solution per branch;
//! * **joints 4, 5, 6** from the wrist rotation `R36 = R03ᵀ · R06`, which for
//!   twists −90°, 90°, −90° equals `Rot_x(−90°) · [Rz(θ4) Ry(−θ5) Rz(θ6)]`,
//!   i.e. ZYZ Euler angles with a negated middle angle: two solutions (wrist
//!   no-flip/flip, `θ4 + π, −θ5, θ6 + π`).
//!
//! Any model of the family works: modified or standard DH, any lengths and
//! offsets, base and tool transforms, twists of the same magnitudes with
//! either sign (a sign change is absorbed by negating later joints). Other
//! geometries are refused with [`KinematicsError::UnsupportedGeometry`].

use std::f64::consts::{PI, TAU};
use std::fmt;
use std::str::FromStr;

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::error::{GeometryProblem, KinematicsError, ModelProblem, Result, UnreachableReason};
use crate::joints::Joints;
use crate::math::{atan2, atan2_n, floor};
use crate::robot::{DhConvention, JointKind, Robot, NJOINTS};
use crate::transform::{is_rigid, Frame, NotRigid};

/// Shoulder configuration (toolbox letters `l`/`r`).
///
/// Looking down the waist axis (frame 0's z) with the arm reaching away from
/// you, the upper arm sits on the left or the right of the waist.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Shoulder {
    /// Left-handed arm, `l`.
    Left,
    /// Right-handed arm, `r`.
    Right,
}

/// Elbow configuration (toolbox letters `u`/`d`): whether the elbow lies
/// above or below the line from the shoulder to the wrist centre, in the arm
/// plane, "above" meaning towards frame 0's +z as the arm reaches outwards.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Elbow {
    /// Elbow up, `u`.
    Up,
    /// Elbow down, `d`.
    Down,
}

/// Wrist configuration (toolbox letters `n`/`f`): no-flip when the DH angle of
/// joint 5 (`q5 + offset5`) is positive, flipped when it is negative. At the
/// wrist singularity (`θ5 = 0`) the solution that keeps `q4` at the
/// reference is called no-flip.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Wrist {
    /// Not flipped, `n`.
    NoFlip,
    /// Flipped, `f`.
    Flip,
}

/// One of the (up to) eight arm configurations, written as the toolbox writes
/// them: three letters such as `"lun"` (shoulder, elbow, wrist).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Configuration {
    /// Shoulder left/right.
    pub shoulder: Shoulder,
    /// Elbow up/down.
    pub elbow: Elbow,
    /// Wrist no-flip/flip.
    pub wrist: Wrist,
}

impl Default for Configuration {
    /// The toolbox's default, `"lun"`.
    fn default() -> Self {
        Self {
            shoulder: Shoulder::Left,
            elbow: Elbow::Up,
            wrist: Wrist::NoFlip,
        }
    }
}

impl fmt::Display for Configuration {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self.shoulder {
            Shoulder::Left => 'l',
            Shoulder::Right => 'r',
        };
        let e = match self.elbow {
            Elbow::Up => 'u',
            Elbow::Down => 'd',
        };
        let w = match self.wrist {
            Wrist::NoFlip => 'n',
            Wrist::Flip => 'f',
        };
        write!(f, "{s}{e}{w}")
    }
}

impl FromStr for Configuration {
    type Err = KinematicsError;
    /// Parses toolbox letters in any order; a missing group takes the default
    /// (`l`, `u`, `n`), so `"r"` means `"run"`. Each group may appear once.
    fn from_str(s: &str) -> Result<Self> {
        let bad = || KinematicsError::BadConfiguration {
            given: s.to_owned(),
        };
        let mut config = Configuration::default();
        let mut seen = [false; 3];
        for ch in s.chars() {
            let group = match ch.to_ascii_lowercase() {
                'l' => {
                    config.shoulder = Shoulder::Left;
                    0
                }
                'r' => {
                    config.shoulder = Shoulder::Right;
                    0
                }
                'u' => {
                    config.elbow = Elbow::Up;
                    1
                }
                'd' => {
                    config.elbow = Elbow::Down;
                    1
                }
                'n' => {
                    config.wrist = Wrist::NoFlip;
                    2
                }
                'f' => {
                    config.wrist = Wrist::Flip;
                    2
                }
                _ => return Err(bad()),
            };
            if std::mem::replace(&mut seen[group], true) {
                return Err(bad());
            }
        }
        Ok(config)
    }
}

/// One inverse-kinematics solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkSolution {
    /// Joint vector (rad, or m for a prismatic joint). Each revolute joint is shifted by a
    /// multiple of 2π into its limits where that is possible (nearest the reference when two
    /// shifts fit, as for joint 6's ±266°).
    pub q: Joints,
    /// The arm configuration this solution has: a closed-form solution's; `None` for a
    /// numeric one (the geometry defines no configurations).
    pub config: Option<Configuration>,
    /// Whether every joint is within its limits (always, for a numeric solution).
    pub within_limits: bool,
    /// Whether the pose is at the wrist singularity (`θ5 ≈ 0`): only
    /// `θ4 + θ6` is determined there and `q4` was kept at the reference. Never, for a
    /// numeric solution.
    pub wrist_singular: bool,
}

/// One closed-form solution as the solver makes it: six joint values (not [`Joints`], whose 12
/// slots made the eight solutions' copies cost the PUMA's `ikine` 5 % against
/// rs-opw-kinematics), its configuration and flags; [`ClosedSolution::solution`] is the
/// public form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ClosedSolution {
    pub(crate) q: [f64; NJOINTS],
    pub(crate) config: Configuration,
    pub(crate) within_limits: bool,
    pub(crate) wrist_singular: bool,
}

impl ClosedSolution {
    /// As an [`IkSolution`].
    #[inline]
    pub(crate) fn solution(&self) -> IkSolution {
        IkSolution {
            q: Joints::from(self.q),
            config: Some(self.config),
            within_limits: self.within_limits,
            wrist_singular: self.wrist_singular,
        }
    }
}

/// |sin θ5| below which the wrist counts as singular and `q4` is taken from
/// the reference. The orientation error this can cause is below this value
/// times |Δq4| ≤ π.
pub const WRIST_SINGULAR_EPS: f64 = 1e-10;

/// Below this (m²) the elbow counts as on the shoulder→wrist line.
const ELBOW_LINE_EPS: f64 = 1e-14;

/// How far (m) a wrist centre may lie beyond the workspace boundary and
/// still be treated as on it (rounding in the target's own computation).
const REACH_TOL: f64 = 1e-10;

/// Twists of the PUMA family for joints 2…6 (`alpha_1 … alpha_5`, modified DH).
const CANONICAL_TWIST: [f64; 5] = [-PI / 2.0, 0.0, -PI / 2.0, PI / 2.0, -PI / 2.0];

/// The robot reduced to the parameters the closed form needs, in a canonical
/// frame assignment (modified DH, twists as the paper's). Computed once per
/// robot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PumaGeometry {
    /// World → canonical frame 0.
    pub(crate) base_inv: Frame,
    /// Canonical flange → world tool, inverted.
    pub(crate) tool_inv: Frame,
    /// Both of those are the identity (Table 1 as it is): the target is
    /// read as it is.
    plain: bool,
    pub(crate) d1: f64,
    /// Shoulder offset `d2 + d3` (canonical signs).
    pub(crate) shoulder_offset: f64,
    pub(crate) a2: f64,
    pub(crate) a3: f64,
    pub(crate) d4: f64,
    /// `atan2(d4, a3)`: `a3 c3 − d4 s3 = R cos(θ3 + φ)`, so the elbow is
    /// stretched or folded where `θ3 + φ` is a multiple of π.
    elbow_phase: f64,
    /// Canonical `theta_i = sign_i · (q_i + offset_i)`.
    sign: [f64; NJOINTS],
    offset: [f64; NJOINTS],
    /// The joint limits, fixed-size for the shift into them (the robot's links are a `Vec`).
    qlim: [[f64; 2]; NJOINTS],
}

fn unsupported(
    parameter: String,
    problem: GeometryProblem,
    value: f64,
    required: f64,
) -> KinematicsError {
    KinematicsError::UnsupportedGeometry {
        parameter,
        problem,
        value,
        required,
    }
}

/// Below this (m) the upper arm or the forearm counts as having no length.
const MIN_ARM_LENGTH: f64 = 1e-9;

fn rot_x(angle: f64) -> Frame {
    let (s, c) = angle.sin_cos();
    Frame {
        r: Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
        p: Vector3::zeros(),
    }
}

fn trans(x: f64, y: f64, z: f64) -> Frame {
    Frame {
        r: Matrix3::identity(),
        p: Vector3::new(x, y, z),
    }
}

/// `angle` reduced to (−π, π].
fn wrap_pi(angle: f64) -> f64 {
    let a = angle.rem_euclid(TAU);
    if a > PI {
        a - TAU
    } else {
        a
    }
}

/// Whether `angle ≡ target (mod 2π)` to within a tolerance.
fn same_angle(angle: f64, target: f64) -> bool {
    wrap_pi(angle - target).abs() < 1e-9
}

impl PumaGeometry {
    /// Reduces `robot` to the canonical PUMA form, or says why it is not one.
    pub(crate) fn of(robot: &Robot) -> Result<Self> {
        let links = robot.links();
        // The closed form is of six revolute, unflipped joints (every index below assumes six).
        let not_six_revolute = |field: String| KinematicsError::InvalidModel {
            field,
            problem: ModelProblem::NotSixRevolute,
            value: links.len() as f64,
            limit: NJOINTS as f64,
        };
        if links.len() != NJOINTS {
            return Err(not_six_revolute("links".into()));
        }
        if let Some((i, link)) = links
            .iter()
            .enumerate()
            .find(|(_, l)| l.kind != JointKind::Revolute || l.flip)
        {
            let field = if link.flip { "flip" } else { "kind" };
            return Err(not_six_revolute(format!("links[{i}].{field}")));
        }
        // Everything as modified-DH quadruples (alpha_{i-1}, a_{i-1}, d_i, offset_i)
        // plus a fixed transform after the last joint (standard DH's Tx(a6) Rx(alpha6)).
        let (quads, post): (Vec<(f64, f64, f64, f64)>, Frame) = match robot.convention() {
            DhConvention::Modified => (
                links
                    .iter()
                    .map(|l| (l.alpha, l.a, l.d, l.offset))
                    .collect(),
                Frame::IDENTITY,
            ),
            DhConvention::Standard => {
                let mut quads = vec![(0.0, 0.0, links[0].d, links[0].offset)];
                quads.extend((1..NJOINTS).map(|i| {
                    (
                        links[i - 1].alpha,
                        links[i - 1].a,
                        links[i].d,
                        links[i].offset,
                    )
                }));
                let last = &links[NJOINTS - 1];
                (quads, trans(last.a, 0.0, 0.0).compose(&rot_x(last.alpha)))
            }
        };
        // Joint 1's fixed part Tx(a0) Rx(alpha0) joins the base.
        let base = Frame::from_matrix(robot.base())
            .compose(&trans(quads[0].1, 0.0, 0.0))
            .compose(&rot_x(quads[0].0));
        // The model field that holds quads[i]'s twist or length ("alpha"/"a"):
        // link i's own in modified DH, link i−1's in standard DH.
        let fixed_path = |i: usize, name: &str| match robot.convention() {
            DhConvention::Modified => format!("links[{i}].{name}"),
            DhConvention::Standard => format!("links[{}].{name}", i - 1),
        };
        let mut sign = [1.0; NJOINTS];
        let mut flipped = false;
        for i in 1..NJOINTS {
            let (alpha, a, _, _) = quads[i];
            let canonical = CANONICAL_TWIST[i - 1];
            if same_angle(alpha, canonical + PI) {
                flipped = !flipped;
            } else if !same_angle(alpha, canonical) {
                return Err(unsupported(
                    fixed_path(i, "alpha"),
                    GeometryProblem::WrongTwist,
                    alpha,
                    canonical,
                ));
            }
            if matches!(i, 1 | 4 | 5) && a.abs() > 1e-12 {
                return Err(unsupported(
                    fixed_path(i, "a"),
                    GeometryProblem::AxesDoNotIntersect,
                    a,
                    0.0,
                ));
            }
            sign[i] = if flipped { -1.0 } else { 1.0 };
        }
        if quads[4].2.abs() > 1e-12 {
            return Err(unsupported(
                "links[4].d".into(),
                GeometryProblem::WristOffset,
                quads[4].2,
                0.0,
            ));
        }
        let d = |i: usize| sign[i] * quads[i].2;
        let a2 = quads[2].1;
        if a2.abs() < MIN_ARM_LENGTH {
            return Err(unsupported(
                fixed_path(2, "a"),
                GeometryProblem::ZeroUpperArm,
                a2.abs(),
                MIN_ARM_LENGTH,
            ));
        }
        // Without a forearm the elbow angle is undetermined (0/0 below).
        let forearm = quads[3].1.hypot(quads[3].2);
        if forearm < MIN_ARM_LENGTH {
            return Err(unsupported(
                format!("{} and links[3].d", fixed_path(3, "a")),
                GeometryProblem::ZeroForearm,
                forearm,
                MIN_ARM_LENGTH,
            ));
        }
        // d6 commutes with Rot_z(theta6) and joins the tool, as does a pending flip.
        let mut tool = trans(0.0, 0.0, d(5));
        if flipped {
            tool = tool.compose(&rot_x(PI));
        }
        let tool = tool
            .compose(&post)
            .compose(&Frame::from_matrix(robot.tool()));
        let (base_inv, tool_inv) = (base.inverse(), tool.inverse());
        Ok(Self {
            base_inv,
            tool_inv,
            plain: base_inv == Frame::IDENTITY && tool_inv == Frame::IDENTITY,
            d1: d(0),
            shoulder_offset: d(1) + d(2),
            a2,
            a3: quads[3].1,
            d4: d(3),
            elbow_phase: d(3).atan2(quads[3].1),
            sign,
            offset: std::array::from_fn(|i| quads[i].3),
            qlim: std::array::from_fn(|i| links[i].qlim),
        })
    }

    fn user_joints(&self, theta: &[f64; NJOINTS]) -> [f64; NJOINTS] {
        std::array::from_fn(|i| self.sign[i] * theta[i] - self.offset[i])
    }

    /// Shifts each joint by a multiple of 2π into its limits, nearest `qref`
    /// among the shifts that fit; a joint no shift brings inside is reduced
    /// to the representation nearest its range.
    fn shift_into_limits(&self, q: &[f64; NJOINTS], qref: &Joints) -> [f64; NJOINTS] {
        std::array::from_fn::<f64, NJOINTS, _>(|i| {
            let [lo, hi] = self.qlim[i];
            let above_lo = q[i] - lo;
            if hi - lo < TAU && above_lo >= 0.0 && q[i] <= hi {
                // Inside a range narrower than a turn: the only representation
                // that fits, which is what the search below would find.
                return q[i];
            }
            let shifted = |k: f64| if k == 0.0 { q[i] } else { q[i] + k * TAU };
            // q + k·2π for k from the lowest shift at or above lo upwards; k = 0
            // is q itself, untouched.
            let k_low = -floor(above_lo / TAU);
            let mut best: Option<f64> = None;
            let mut k = k_low;
            while shifted(k) <= hi + 1e-12 {
                let c = shifted(k).min(hi);
                // Nearest the reference; on a tie the lower one (visited first).
                if best.is_none_or(|b| (c - qref[i]).abs() < (b - qref[i]).abs()) {
                    best = Some(c);
                }
                k += 1.0;
            }
            best.unwrap_or_else(|| {
                // Outside whatever the shift: take the one closest to the range.
                let base = shifted(k_low); // in [lo, lo + 2π)
                if base - hi <= lo + TAU - base {
                    base
                } else {
                    base - TAU
                }
            })
        })
    }

    /// Joint `i`'s (0-based) canonical angle for the user's `q`.
    pub(crate) fn canonical(&self, i: usize, q: f64) -> f64 {
        self.sign[i] * (q + self.offset[i])
    }

    /// See the field.
    pub(crate) fn elbow_phase(&self) -> f64 {
        self.elbow_phase
    }
}

impl Robot {
    /// Every solution for the tool pose `target` (4×4, world frame), by the robot's
    /// [`crate::IkSolver`].
    ///
    /// The PUMA family's closed form gives all eight, one per [`Configuration`], sorted with
    /// the solutions inside the joint limits first and, within each group, nearest `qref`
    /// first (Euclidean distance in joint space). `qref` also fixes `q4` at the wrist
    /// singularity (modulo 2π when beyond ±π, so that any finite reference gives exact
    /// solutions) and picks between two legal 2π shifts. Any other arm gets every distinct
    /// solution the numeric IK finds inside the limits, nearest `qref` first (seeded from
    /// `qref`, then from spread restarts; see [`crate::NumericIk`]).
    ///
    /// # Errors
    /// [`KinematicsError::NotATransform`] if `target` is not rigid,
    /// [`KinematicsError::Unreachable`] with the distance (m) to the
    /// workspace (closed form), [`KinematicsError::NotSolved`] when the numeric IK finds no
    /// solution, and the errors of [`Robot::joints`] for `qref`.
    pub fn ikine(&self, target: &Matrix4<f64>, qref: &[f64]) -> Result<Vec<IkSolution>> {
        let qref = self.joints(qref)?;
        is_rigid(target).map_err(NotRigid::into_error)?;
        if self.puma.is_err() {
            return self.ikine_numeric(target, &qref);
        }
        let solutions = self
            .ikine_unsorted(target, &qref)
            .map_err(|e| self.reach_error(e, target))?;
        // Inside the limits before outside, then by squared distance, as one
        // exact integer key: the top bit says "outside", the rest are the
        // distance's bits (a double ≥ +0, +∞ for a huge qref, orders as its
        // bit pattern). Not a penalty added to the distance: any penalty
        // large enough to dominate +∞ or 1e300 swallows the distance itself.
        let keys = solutions.each_ref().map(|s| {
            let dist: f64 = s.q.iter().zip(&qref).map(|(a, b)| (a - b) * (a - b)).sum();
            (u64::from(!s.within_limits) << 63) | dist.abs().to_bits()
        });
        let order = crate::math::sort8(&keys);
        Ok(order.iter().map(|&i| solutions[i].solution()).collect())
    }

    /// Every solution the numeric IK finds ([`crate::Chain::ikine_numeric`] with the robot's
    /// [`NumericIk`] options), nearest `qref` first, all inside the limits.
    ///
    /// # Errors
    /// [`KinematicsError::NotSolved`] when none is found.
    fn ikine_numeric(&self, target: &Matrix4<f64>, qref: &Joints) -> Result<Vec<IkSolution>> {
        let found = crate::numeric_ik::solve(self, target, qref, &self.numeric);
        if found.is_empty() {
            return Err(KinematicsError::NotSolved {
                seeds: self.numeric.restarts + 1,
            });
        }
        Ok(found
            .iter()
            .map(|q| IkSolution {
                q: Joints::from_slice(q).unwrap_or(*qref),
                config: None,
                within_limits: true,
                wrist_singular: false,
            })
            .collect())
    }

    /// The numeric IK's first solution for `target` (toolbox `ikine_LM`), for any arm, the PUMA
    /// family's too: Levenberg–Marquardt from `qref`, then from the robot's spread restarts
    /// until one reaches `target` to [`crate::IK_TOLERANCE`] inside the limits.
    ///
    /// # Errors
    /// [`KinematicsError::NotATransform`] if `target` is not rigid, [`KinematicsError::NotSolved`]
    /// when no seed leads to a solution, and [`Robot::joints`]'s errors for `qref`.
    pub fn ikine_lm(&self, target: &Matrix4<f64>, qref: &[f64]) -> Result<IkSolution> {
        let qref = self.joints(qref)?;
        is_rigid(target).map_err(NotRigid::into_error)?;
        let first = crate::NumericIk {
            max_solutions: 1,
            ..self.numeric
        };
        let found = crate::numeric_ik::solve(self, target, &qref, &first);
        let q = found.first().and_then(|q| Joints::from_slice(q)).ok_or(
            KinematicsError::NotSolved {
                seeds: first.restarts + 1,
            },
        )?;
        Ok(IkSolution {
            q,
            config: None,
            within_limits: true,
            wrist_singular: false,
        })
    }

    /// The solution with configuration `config` (toolbox `ikine6s`/`ikine_a`).
    ///
    /// # Errors
    /// As [`Robot::ikine`], and [`KinematicsError::OutOfLimits`] when that
    /// solution violates a joint limit.
    pub fn ikine_config(
        &self,
        target: &Matrix4<f64>,
        config: Configuration,
        qref: &[f64],
    ) -> Result<Joints> {
        // An arm without the closed form has no configurations: why, before any search.
        self.ik_geometry()?;
        let solutions = self.ikine(target, qref)?;
        let solution = solutions
            .iter()
            .find(|s| s.config == Some(config))
            .ok_or_else(|| KinematicsError::NoSuchConfiguration {
                config: config.to_string(),
            })?;
        self.check_limits(&solution.q)
    }

    /// The solution inside the limits nearest `qref`.
    ///
    /// # Errors
    /// As [`Robot::ikine`], and [`KinematicsError::OutOfLimits`] (for the
    /// nearest solution) when none is inside the limits.
    pub fn ikine_nearest(&self, target: &Matrix4<f64>, qref: &[f64]) -> Result<IkSolution> {
        let solutions = self.ikine(target, qref)?;
        let best = solutions[0];
        if best.within_limits {
            Ok(best)
        } else {
            self.check_limits(&best.q).map(|_| best)
        }
    }

    /// `e` as reported: an [`KinematicsError::Unreachable`] from the closed
    /// form (whose `by` is only the distance in the arm's plane, past the
    /// stretched or folded arm) gets the target's distance outside the
    /// workspace, [`crate::Workspace::distance_outside_pose`], so that every
    /// out-of-reach report gives that one distance. Up to 0.14 ms (and the
    /// workspace, about 3 ms, once per robot): for a report, not for every
    /// sample of a path.
    pub(crate) fn reach_error(&self, e: KinematicsError, target: &Matrix4<f64>) -> KinematicsError {
        match e {
            KinematicsError::Unreachable { reason, by } => KinematicsError::Unreachable {
                reason,
                by: self
                    .cached_workspace()
                    .map_or(by, |ws| ws.distance_outside_pose(target).max(0.0)),
            },
            e => e,
        }
    }

    /// The solutions in branch order, for an already validated target and reference.
    pub(crate) fn ikine_unsorted(
        &self,
        target: &Matrix4<f64>,
        qref: &Joints,
    ) -> Result<[ClosedSolution; 8]> {
        let g = self.ik_geometry()?;
        // The target in the canonical frames, as rows of R and p.
        let (r, p) = if g.plain {
            (
                std::array::from_fn(|i| [target[(i, 0)], target[(i, 1)], target[(i, 2)]]),
                [target[(0, 3)], target[(1, 3)], target[(2, 3)]],
            )
        } else {
            let t = g
                .base_inv
                .compose(&Frame::from_matrix(target))
                .compose(&g.tool_inv);
            (rows(&t.r), [t.p.x, t.p.y, t.p.z])
        };
        let (px, py, pz) = (p[0], p[1], p[2] - g.d1);
        let dlat = g.shoulder_offset;

        // Joint 1: (px, py) is (X, D) turned by theta1.
        let r2 = px * px + py * py;
        let reach2 = r2 - dlat * dlat;
        if reach2 < -2.0 * dlat.abs() * REACH_TOL {
            return Err(KinematicsError::Unreachable {
                reason: UnreachableReason::InsideShoulderOffset,
                by: dlat.abs() - r2.sqrt(),
            });
        }
        let reach = reach2.max(0.0).sqrt();

        // Joint 3: a3 c3 − d4 s3 = K (law of cosines).
        let (a2, a3, d4) = (g.a2, g.a3, g.d4);
        let rho2 = reach2.max(0.0) + pz * pz;
        let forearm2 = a3 * a3 + d4 * d4;
        let k = (rho2 - a2 * a2 - forearm2) / (2.0 * a2);
        let forearm = forearm2.sqrt();
        let (rho, far, near) = (rho2.sqrt(), a2.abs() + forearm, (a2.abs() - forearm).abs());
        if rho > far + REACH_TOL {
            return Err(KinematicsError::Unreachable {
                reason: UnreachableReason::TooFar,
                by: rho - far,
            });
        }
        if rho < near - REACH_TOL {
            return Err(KinematicsError::Unreachable {
                reason: UnreachableReason::TooClose,
                by: near - rho,
            });
        }
        // max/min, not f64::clamp: its panic message formats floats (see presets.rs).
        let k = k.max(-forearm).min(forearm);
        let sk = (forearm2 - k * k).max(0.0).sqrt();

        // Joint 3 does not depend on the shoulder branch: both elbow
        // solutions once, with (x, y) the wrist centre in frame 2's plane.
        // Joint 2's (cos, sin) are (x X − y pz, −x pz − y X) over their
        // length, which is |(x, y)|·|(X, pz)| for either shoulder (X = ±reach).
        let inv_forearm2 = 1.0 / forearm2;
        let arm2 = reach * reach + pz * pz;
        let elbows = [1.0, -1.0].map(|e_sign| {
            let s = e_sign * sk;
            let c3 = (k * a3 + s * d4) * inv_forearm2;
            let s3 = (s * a3 - k * d4) * inv_forearm2;
            let (x, y) = (a2 + a3 * c3 - d4 * s3, a3 * s3 + d4 * c3);
            let n2 = ((x * x + y * y) * arm2).sqrt();
            Elbow3 {
                e_sign,
                c3,
                s3,
                x,
                y,
                inv_n2: if n2 > 0.0 { 1.0 / n2 } else { 0.0 },
            }
        });
        // Shoulder branch i has X = +reach, then −reach.
        let x_signs = [1.0, -1.0];
        let inv_r2 = 1.0 / r2;
        let shoulders = x_signs.map(|x_sign| {
            let x_reach = x_sign * reach;
            // cos/sin of theta1 without trigonometry.
            let (c1, s1) = if r2 > 0.0 {
                (
                    (px * x_reach + py * dlat) * inv_r2,
                    (py * x_reach - px * dlat) * inv_r2,
                )
            } else {
                // On the waist axis with no offset: theta1 is free; keep the reference.
                let (s, c) = crate::math::sin_cos(g.canonical(0, qref[0]));
                (c, s)
            };
            // Rz(−θ1) · R, the rows that the wrist needs, columns 0 and 2:
            // a0 = c1 R0 + s1 R1, a1 = c1 R1 − s1 R0.
            let mix = |j: usize| (c1 * r[0][j] + s1 * r[1][j], c1 * r[1][j] - s1 * r[0][j]);
            (c1, s1, x_reach, mix(0), mix(2))
        });
        // Joints 1 and 3, four angles at once.
        let [theta1_a, theta1_b, theta3_a, theta3_b] = atan2_n(
            &[shoulders[0].1, shoulders[1].1, elbows[0].s3, elbows[1].s3],
            &[shoulders[0].0, shoulders[1].0, elbows[0].c3, elbows[1].c3],
        );
        let (theta1, theta3) = ([theta1_a, theta1_b], [theta3_a, theta3_b]);

        // The four arms (shoulder i = b / 2, elbow e = b % 2): joint 2 and
        // the wrist matrix, then joints 2, 4, 5, 6 of all four in one go.
        let (mut ys, mut xs) = ([0.0; 16], [0.0; 16]);
        let mut arm = [(0.0, 0.0, 0.0, 0.0, 0.0, 0.0); 4];
        for b in 0..4 {
            let (_, _, x_reach, (a00, a10), (a02, a12)) = shoulders[b / 2];
            let Elbow3 {
                c3,
                s3,
                x,
                y,
                inv_n2,
                ..
            } = elbows[b % 2];
            // Joint 2: X = c2 x − s2 y, Z = −(s2 x + c2 y).
            let (c2n, s2n) = (x * x_reach - y * pz, -x * pz - y * x_reach);
            let (c2, s2) = if inv_n2 > 0.0 {
                (c2n * inv_n2, s2n * inv_n2)
            } else {
                (1.0, 0.0)
            };
            let (c23, s23) = (c2 * c3 - s2 * s3, s2 * c3 + c2 * s3);
            let (r20, r22) = (r[2][0], r[2][2]);
            // Wrist: W = Rx(90°) · R03ᵀ · R = Rz(θ4) Ry(−θ5) Rz(θ6), with
            // R03ᵀ = Rz(−θ23) Rx(90°) Rz(−θ1): rows
            // W0 = c23 a0 − s23 R2, W1 = −a1, W2 = −(c23 R2 + s23 a0).
            let (w00, w02) = (c23 * a00 - s23 * r20, c23 * a02 - s23 * r22);
            let (w10, w12) = (-a10, -a12);
            let (w20, w22) = (-(c23 * r20 + s23 * a00), -(c23 * r22 + s23 * a02));
            let s5sq = w02 * w02 + w12 * w12;
            let s5abs = s5sq.sqrt();
            // θ6 with (c4, s4) = (−w02, −w12)/s5 and the common factor
            // 1/s5 > 0 left out of both of its terms (V = Ry(θ5) Rz(−θ4) W
            // = Rz(θ6): only its first column is needed).
            let u0 = -w02 * w00 - w12 * w10;
            let u1 = w12 * w00 - w02 * w10;
            (ys[b], xs[b]) = (s2n, c2n);
            (ys[4 + b], xs[4 + b]) = (s5abs, w22);
            (ys[8 + b], xs[8 + b]) = (-w12, -w02);
            (ys[12 + b], xs[12 + b]) = (u1, w22 * u0 + s5sq * w20);
            // Elbow above the shoulder→wrist line (see `Elbow`).
            let above = -x_signs[b / 2] * a2 * (x_reach * s2 + pz * c2);
            arm[b] = (above, s5abs, w00, w10, w20, w22);
        }
        let angles = atan2_n(&ys, &xs);

        let mut out = [ClosedSolution {
            q: [0.0; NJOINTS],
            config: Configuration::default(),
            within_limits: false,
            wrist_singular: false,
        }; 8];
        let mut n = 0;
        for b in 0..4 {
            let (above, s5abs, w00, w10, w20, w22) = arm[b];
            let (theta2, theta5) = (angles[b], angles[4 + b]);
            let singular = s5abs < WRIST_SINGULAR_EPS;
            let (theta4, theta6) = if singular {
                // θ4 is free: keep the reference, and θ6 from the whole of W.
                // The reference is reduced to one turn when it is larger: q4
                // lands nearest qref[3] in the shift into the limits below,
                // and a huge angle would lose its last digits there (or, past
                // 2⁵³ turns, never finish shifting).
                let t = g.canonical(3, qref[3]);
                let theta4 = if t.abs() > PI { wrap_pi(t) } else { t };
                let (s4, c4) = crate::math::sin_cos(theta4);
                let u0 = c4 * w00 + s4 * w10;
                let u1 = -s4 * w00 + c4 * w10;
                (theta4, atan2(u1, w22 * u0 + s5abs * w20))
            } else {
                (angles[8 + b], angles[12 + b])
            };
            let (theta4, theta6) = (snap_pi(theta4), snap_pi(theta6));
            // sign(X · D) < 0 is a right arm (see `Shoulder`); X = x_sign · reach.
            let x_sign = x_signs[b / 2];
            let shoulder = if x_sign * dlat < 0.0 || (dlat == 0.0 && x_sign < 0.0) {
                Shoulder::Right
            } else {
                Shoulder::Left
            };
            // On the line (arm stretched or folded) both branches coincide.
            let e_sign = elbows[b % 2].e_sign;
            let elbow = if above > ELBOW_LINE_EPS || (above.abs() <= ELBOW_LINE_EPS && e_sign > 0.0)
            {
                Elbow::Up
            } else {
                Elbow::Down
            };

            let base = [theta1[b / 2], theta2, theta3[b % 2]];
            let branches = [
                (theta4, theta5, theta6),
                (theta4 + PI, -theta5, theta6 + PI),
            ];
            for (k_branch, (t4, t5, t6)) in branches.into_iter().enumerate() {
                let theta = [base[0], base[1], base[2], t4, t5, t6];
                let user_theta5 = g.sign[4] * t5;
                let wrist = if singular {
                    if k_branch == 0 {
                        Wrist::NoFlip
                    } else {
                        Wrist::Flip
                    }
                } else if user_theta5 > 0.0 {
                    Wrist::NoFlip
                } else {
                    Wrist::Flip
                };
                let q = g.shift_into_limits(&g.user_joints(&theta), qref);
                let within = (0..NJOINTS).all(|i| (g.qlim[i][0]..=g.qlim[i][1]).contains(&q[i]));
                out[n] = ClosedSolution {
                    within_limits: within,
                    q,
                    config: Configuration {
                        shoulder,
                        elbow,
                        wrist,
                    },
                    wrist_singular: singular,
                };
                n += 1;
            }
        }
        debug_assert_eq!(n, 8);
        Ok(out)
    }

    pub(crate) fn ik_geometry(&self) -> Result<&PumaGeometry> {
        self.puma.as_ref().map_err(|e| e.clone())
    }
}

/// `angle` (from `atan2`, in (−π, π]) within a few ulps of ±π as exactly
/// ±π: the two are the same joint angle, and there rounding in the target's
/// own computation decides which one atan2 lands nearest. Exactly ±π are
/// what the 2π shift's tie rule (the lower turn) needs to see a tie as one.
#[inline(always)]
fn snap_pi(angle: f64) -> f64 {
    if angle.abs() > PI - 4.0 * f64::EPSILON * PI {
        PI.copysign(angle)
    } else {
        angle
    }
}

/// One elbow branch of joint 3: its cosine and sine, and the wrist centre
/// `(x, y)` in the plane of frame 2.
#[derive(Clone, Copy)]
struct Elbow3 {
    e_sign: f64,
    c3: f64,
    s3: f64,
    x: f64,
    y: f64,
    /// 1 / |(c2, s2)| before normalisation, 0 where that is 0.
    inv_n2: f64,
}

/// The rows of a 3×3 matrix.
#[inline]
fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]])
}
