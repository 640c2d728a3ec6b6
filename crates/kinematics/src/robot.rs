//! The robot as data: Denavit–Hartenberg links, joint limits, base and tool
//! transforms, named poses, JSON (de)serialisation and validation.

use nalgebra::Matrix4;
use serde::{Deserialize, Serialize};

use crate::error::{
    to_array, GeometryProblem, KinematicsError, ModelProblem, Result, TransformProblem,
};
use crate::ik::PumaGeometry;
use crate::transform::{is_rigid, Frame};

/// Number of joints of every robot this crate models.
pub const NJOINTS: usize = 6;

/// The largest magnitude (m) of a link length `a`, a link offset `d` and a
/// base or tool translation: far beyond any arm, and small enough that every
/// result stays finite.
pub const MAX_LENGTH: f64 = 100.0;

/// The largest magnitude (rad) of a link twist `alpha` and a joint-angle
/// `offset`: one turn, 2π.
pub const MAX_LINK_ANGLE: f64 = std::f64::consts::TAU;

/// The largest magnitude (rad) of a joint limit and of a named pose's joint
/// value, and the largest span `max − min` of a joint's limits: two turns, 4π.
pub const MAX_JOINT_ANGLE: f64 = 2.0 * std::f64::consts::TAU;

/// A joint vector: one angle per joint, rad, joint 1 first.
pub type Joints = [f64; NJOINTS];

/// Which Denavit–Hartenberg convention a link's parameters follow.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum DhConvention {
    /// Modified DH (Craig), as the paper uses it, equation (1):
    /// `A_i = Trans_x(a_{i-1}) · Rot_x(alpha_{i-1}) · Trans_z(d_i) · Rot_z(theta_i)`.
    /// A link's `alpha` and `a` are those *before* its joint.
    #[default]
    Modified,
    /// Standard DH (Denavit–Hartenberg, the toolbox's default):
    /// `A_i = Rot_z(theta_i) · Trans_z(d_i) · Trans_x(a_i) · Rot_x(alpha_i)`.
    Standard,
}

/// One revolute link.
///
/// Lengths in metres, angles in radians. The joint angle that enters the
/// transform is `theta = q + offset`, where `q` is the joint coordinate the
/// user sees (sliders, limits, trajectories).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Link {
    /// Link twist, rad (`alpha_{i-1}` in modified DH, `alpha_i` in standard DH).
    pub alpha: f64,
    /// Link length, m (`a_{i-1}` in modified DH, `a_i` in standard DH).
    pub a: f64,
    /// Link offset along the joint axis, m.
    pub d: f64,
    /// Joint-angle offset, rad: `theta = q + offset`.
    #[serde(default)]
    pub offset: f64,
    /// Joint limits `[min, max]` of `q`, rad.
    pub qlim: [f64; 2],
}

impl Link {
    /// A link with zero offset.
    pub const fn new(alpha: f64, a: f64, d: f64, qlim: [f64; 2]) -> Self {
        Self {
            alpha,
            a,
            d,
            offset: 0.0,
            qlim,
        }
    }
}

/// A link twist classified for the forward-kinematics hot path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TwistKind {
    Zero,
    PlusQuarter,
    MinusQuarter,
    Half,
    General,
}

impl TwistKind {
    /// The kind of `alpha` (rad); within 1e-12 rad of a multiple of 90° counts as it.
    fn of(alpha: f64) -> Self {
        use std::f64::consts::{FRAC_PI_2, PI, TAU};
        let a = alpha.rem_euclid(TAU);
        let near = |x: f64| (a - x).abs() < 1e-12;
        if near(0.0) || near(TAU) {
            Self::Zero
        } else if near(FRAC_PI_2) {
            Self::PlusQuarter
        } else if near(PI) {
            Self::Half
        } else if near(3.0 * FRAC_PI_2) {
            Self::MinusQuarter
        } else {
            Self::General
        }
    }
}

/// A named joint vector, such as the paper's pose A.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NamedPose {
    /// Short name, e.g. `"qA"`.
    pub name: String,
    /// What the pose is, in a sentence.
    #[serde(default)]
    pub description: String,
    /// The joint vector, rad.
    pub q: Joints,
}

/// The serialised form of a [`Robot`]: plain data, no validation.
///
/// Transforms are 4×4 matrices written as four rows; angles are radians,
/// lengths metres. `base` and `tool` default to the identity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotModel {
    /// Display name.
    pub name: String,
    /// The DH convention of `links`.
    #[serde(default)]
    pub convention: DhConvention,
    /// Exactly six revolute links, joint 1 first.
    pub links: Vec<Link>,
    /// Pose of frame 0 in the world, 4×4 rows.
    #[serde(default = "identity_rows")]
    pub base: [[f64; 4]; 4],
    /// Pose of the tool in the last link frame, 4×4 rows.
    #[serde(default = "identity_rows")]
    pub tool: [[f64; 4]; 4],
    /// Named poses.
    #[serde(default)]
    pub named: Vec<NamedPose>,
}

fn identity_rows() -> [[f64; 4]; 4] {
    RobotModel::IDENTITY_ROWS
}

fn rows_of(m: &Matrix4<f64>) -> [[f64; 4]; 4] {
    std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)]))
}

fn matrix_of(rows: &[[f64; 4]; 4]) -> Matrix4<f64> {
    Matrix4::from_fn(|r, c| rows[r][c])
}

/// A six-joint revolute arm: links, limits, base and tool, named poses.
///
/// Build one with [`Robot::puma560`], [`Robot::puma560_as_printed`],
/// [`Robot::new`] from a [`RobotModel`], or [`Robot::from_json`]. A `Robot`
/// is always valid: every parameter finite and bounded (see [`Robot::new`]),
/// limits ordered, base and tool rigid, so that every kinematic result for a
/// finite joint vector is finite. The kinematics are methods in [`crate::fk`], [`crate::ik`] and
/// [`crate::jacobian`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RobotModel", into = "RobotModel")]
pub struct Robot {
    name: String,
    convention: DhConvention,
    links: [Link; NJOINTS],
    base: Matrix4<f64>,
    tool: Matrix4<f64>,
    named: Vec<NamedPose>,
    /// Precomputed for forward kinematics: `(cos alpha, sin alpha)` per link.
    pub(crate) twist_trig: [(f64, f64); NJOINTS],
    /// Which twists are multiples of 90°, so the link update can skip them.
    pub(crate) twist_kind: [TwistKind; NJOINTS],
    /// `base` and `tool` as rigid frames, `None` when they are the identity.
    pub(crate) base_frame: Option<Frame>,
    pub(crate) tool_frame: Option<Frame>,
    /// The closed-form IK's view of the arm, or why it has none.
    pub(crate) puma: Result<PumaGeometry>,
    /// Whether the links are Table 1's shape, so that FK takes the closed
    /// form (see `Robot::is_puma_shape`); fixed when the robot is built.
    pub(crate) puma_shape: bool,
    /// The workspace, built the first time an error needs its distance.
    pub(crate) workspace: crate::workspace::WorkspaceCache,
}

impl TryFrom<RobotModel> for Robot {
    type Error = KinematicsError;
    fn try_from(model: RobotModel) -> Result<Self> {
        Robot::new(model)
    }
}

impl From<Robot> for RobotModel {
    fn from(robot: Robot) -> Self {
        robot.model()
    }
}

fn invalid(field: String, problem: ModelProblem, value: f64, limit: f64) -> KinematicsError {
    KinematicsError::InvalidModel {
        field,
        problem,
        value,
        limit,
    }
}

/// Checks that `value` (the model field `field`) is finite and at most
/// `limit` in magnitude.
fn check_bounded(field: impl FnOnce() -> String, value: f64, limit: f64) -> Result<()> {
    if !value.is_finite() {
        Err(invalid(field(), ModelProblem::NotFinite, value, limit))
    } else if value.abs() > limit {
        Err(invalid(field(), ModelProblem::TooLarge, value, limit))
    } else {
        Ok(())
    }
}

/// Checks a base or tool transform given as rows: finite, translation within
/// [`MAX_LENGTH`], rigid.
fn check_frame(what: &str, rows: &[[f64; 4]; 4]) -> Result<()> {
    for (r, row) in rows.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            // Rotation and last-row elements are bounded by the rigidity check.
            let limit = if r < 3 && c == 3 {
                MAX_LENGTH
            } else {
                f64::MAX
            };
            check_bounded(|| format!("{what}[{r}][{c}]"), v, limit)?;
        }
    }
    is_rigid(&matrix_of(rows)).map_err(|e| {
        let problem = match e.problem {
            TransformProblem::BadLastRow => ModelProblem::BadLastRow,
            TransformProblem::Reflection => ModelProblem::Reflection,
            TransformProblem::NotOrthonormal => ModelProblem::NotOrthonormal,
            // Excluded above, by finiteness and MAX_LENGTH.
            TransformProblem::NotFinite => ModelProblem::NotFinite,
            TransformProblem::TooFar => ModelProblem::TooLarge,
        };
        let field = match e.index {
            0 => what.to_owned(),
            i => format!("{what}[{}][{}]", (i - 1) / 4, (i - 1) % 4),
        };
        invalid(field, problem, e.value, e.limit)
    })
}

impl Robot {
    /// Validates `model` and builds the robot.
    ///
    /// Every parameter is bounded so that every result of a valid robot is
    /// finite: lengths and translations by [`MAX_LENGTH`], twists and
    /// offsets by [`MAX_LINK_ANGLE`], limits and named poses by
    /// [`MAX_JOINT_ANGLE`]. A named pose may lie outside the joint limits: the
    /// preset [`Robot::puma560_as_printed`] names the paper's pose B, which its
    /// printed joint-3 limits exclude (SPEC erratum 3), so that the page can
    /// show the discrepancy.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidModel`] naming the field (see
    /// [`ModelProblem`] for the codes) when there are not six links, a
    /// parameter is not finite or exceeds its bound, a limit pair is not
    /// `min < max` or spans more than two turns, the base or tool is not a
    /// rigid transform, or a named pose is not finite or exceeds its bound.
    pub fn new(model: RobotModel) -> Result<Self> {
        let RobotModel {
            name,
            convention,
            links,
            base,
            tool,
            named,
        } = model;
        let links: [Link; NJOINTS] = links.try_into().map_err(|l: Vec<Link>| {
            invalid(
                "links".into(),
                ModelProblem::WrongLinkCount,
                l.len() as f64,
                NJOINTS as f64,
            )
        })?;
        for (i, link) in links.iter().enumerate() {
            let fields = [
                ("alpha", link.alpha, MAX_LINK_ANGLE),
                ("a", link.a, MAX_LENGTH),
                ("d", link.d, MAX_LENGTH),
                ("offset", link.offset, MAX_LINK_ANGLE),
                ("qlim[0]", link.qlim[0], MAX_JOINT_ANGLE),
                ("qlim[1]", link.qlim[1], MAX_JOINT_ANGLE),
            ];
            for (name, value, limit) in fields {
                check_bounded(|| format!("links[{i}].{name}"), value, limit)?;
            }
            let [lo, hi] = link.qlim;
            let field = || format!("links[{i}].qlim");
            if lo >= hi {
                return Err(invalid(field(), ModelProblem::ReversedLimits, lo, hi));
            }
            if hi - lo > MAX_JOINT_ANGLE {
                return Err(invalid(
                    field(),
                    ModelProblem::LimitSpanTooLarge,
                    hi - lo,
                    MAX_JOINT_ANGLE,
                ));
            }
        }
        check_frame("base", &base)?;
        check_frame("tool", &tool)?;
        let base = matrix_of(&base);
        let tool = matrix_of(&tool);
        for (k, pose) in named.iter().enumerate() {
            for (j, &v) in pose.q.iter().enumerate() {
                check_bounded(|| format!("named[{k}].q[{j}]"), v, MAX_JOINT_ANGLE)?;
            }
        }
        let twist_kind = links.map(|l| TwistKind::of(l.alpha));
        // Exact cosines and sines for the right-angle twists, as the link
        // update's axis swaps use them (cos 90° is 0, not 6e-17).
        let twist_trig: [(f64, f64); NJOINTS] = std::array::from_fn(|i| match twist_kind[i] {
            TwistKind::Zero => (1.0, 0.0),
            TwistKind::PlusQuarter => (0.0, 1.0),
            TwistKind::MinusQuarter => (0.0, -1.0),
            TwistKind::Half => (-1.0, 0.0),
            TwistKind::General => (links[i].alpha.cos(), links[i].alpha.sin()),
        });
        let frame_unless_identity =
            |m: &Matrix4<f64>| (*m != Matrix4::identity()).then(|| Frame::from_matrix(m));
        let mut robot = Self {
            name,
            convention,
            base_frame: frame_unless_identity(&base),
            tool_frame: frame_unless_identity(&tool),
            links,
            base,
            tool,
            named,
            twist_trig,
            twist_kind,
            // Replaced just below, once the robot exists to be reduced.
            puma: Err(KinematicsError::UnsupportedGeometry {
                parameter: String::new(),
                problem: GeometryProblem::WrongTwist,
                value: 0.0,
                required: 0.0,
            }),
            puma_shape: false,
            workspace: Default::default(),
        };
        robot.puma = PumaGeometry::of(&robot);
        robot.puma_shape = robot.is_puma_shape();
        Ok(robot)
    }

    /// Reads a robot from JSON text in the [`RobotModel`] form and validates it.
    ///
    /// # Errors
    /// [`KinematicsError::Json`] for text that is not a model, and the errors
    /// of [`Robot::new`].
    #[cfg(feature = "json")]
    pub fn from_json(text: &str) -> Result<Self> {
        let model: RobotModel = serde_json::from_str(text).map_err(|e| KinematicsError::Json {
            message: e.to_string(),
        })?;
        Self::new(model)
    }

    /// Writes the robot as pretty-printed JSON in the [`RobotModel`] form.
    #[cfg(feature = "json")]
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.model()).expect("a RobotModel always serialises")
    }

    /// The robot's data as a plain [`RobotModel`].
    pub fn model(&self) -> RobotModel {
        RobotModel {
            name: self.name.clone(),
            convention: self.convention,
            links: self.links.to_vec(),
            base: rows_of(&self.base),
            tool: rows_of(&self.tool),
            named: self.named.clone(),
        }
    }

    /// Display name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// DH convention of the links.
    pub fn convention(&self) -> DhConvention {
        self.convention
    }

    /// The six links, joint 1 first.
    pub fn links(&self) -> &[Link; NJOINTS] {
        &self.links
    }

    /// Pose of frame 0 in the world (4×4 homogeneous).
    pub fn base(&self) -> &Matrix4<f64> {
        &self.base
    }

    /// Pose of the tool in the last link frame (4×4 homogeneous).
    pub fn tool(&self) -> &Matrix4<f64> {
        &self.tool
    }

    /// Joint limits `[min, max]` per joint, rad.
    pub fn qlim(&self) -> [[f64; 2]; NJOINTS] {
        self.links.map(|l| l.qlim)
    }

    /// The named poses.
    pub fn named_poses(&self) -> &[NamedPose] {
        &self.named
    }

    /// The joint vector of the pose called `name`.
    ///
    /// # Errors
    /// [`KinematicsError::UnknownPose`] listing the known names.
    pub fn named(&self, name: &str) -> Result<Joints> {
        self.named
            .iter()
            .find(|p| p.name == name)
            .map(|p| p.q)
            .ok_or_else(|| KinematicsError::UnknownPose {
                name: name.to_owned(),
                known: self.named.iter().map(|p| p.name.clone()).collect(),
            })
    }

    /// Checks a joint vector's length and finiteness and returns it as an array.
    ///
    /// # Errors
    /// [`KinematicsError::WrongLength`], [`KinematicsError::NotFinite`].
    pub fn joints(q: &[f64]) -> Result<Joints> {
        to_array("joint vector q", q)
    }

    /// Checks that every joint of `q` is within its limits.
    ///
    /// # Errors
    /// [`KinematicsError::OutOfLimits`] for the first joint outside, and the
    /// errors of [`Robot::joints`].
    pub fn check_limits(&self, q: &[f64]) -> Result<Joints> {
        let q = Self::joints(q)?;
        match self.first_violation(&q) {
            Some(joint) => {
                let [min, max] = self.links[joint].qlim;
                Err(KinematicsError::OutOfLimits {
                    joint: joint + 1,
                    value: q[joint],
                    min,
                    max,
                    current: None,
                })
            }
            None => Ok(q),
        }
    }

    /// Whether every joint of `q` is within its limits (inclusive).
    pub fn within_limits(&self, q: &Joints) -> bool {
        self.first_violation(q).is_none()
    }

    fn first_violation(&self, q: &Joints) -> Option<usize> {
        (0..NJOINTS).find(|&i| {
            let [lo, hi] = self.links[i].qlim;
            !(lo..=hi).contains(&q[i])
        })
    }

    /// Clamps `q` into the joint limits. Returns the clamped vector and, for
    /// each joint, which limit applied (`Some(min)`/`Some(max)`) or `None`.
    ///
    /// # Errors
    /// [`Robot::joints`]'s errors: clamping never hides a NaN.
    pub fn clamp(&self, q: &[f64]) -> Result<(Joints, [Option<f64>; NJOINTS])> {
        let mut q = Self::joints(q)?;
        let mut applied = [None; NJOINTS];
        for i in 0..NJOINTS {
            let [lo, hi] = self.links[i].qlim;
            if q[i] < lo {
                q[i] = lo;
                applied[i] = Some(lo);
            } else if q[i] > hi {
                q[i] = hi;
                applied[i] = Some(hi);
            }
        }
        Ok((q, applied))
    }

    /// How far each joint of `q` is from its nearer limit, as a fraction of
    /// that joint's range: 0 at a limit, 0.5 mid-range, negative outside
    /// (by how much, in ranges). A joint whose range is empty is 0 at it and
    /// −1 anywhere else. What the view's limit tint and the joint panel's
    /// track colour read ("within 10 % of the range from a limit").
    pub fn limit_margins(&self, q: &Joints) -> [f64; NJOINTS] {
        std::array::from_fn(|i| {
            let [lo, hi] = self.links[i].qlim;
            let range = hi - lo;
            let from_nearer = (q[i] - lo).min(hi - q[i]);
            if range > 0.0 {
                from_nearer / range
            } else if from_nearer == 0.0 {
                0.0
            } else {
                -1.0
            }
        })
    }
}
