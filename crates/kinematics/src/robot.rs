//! The robot as data: Denavit–Hartenberg links, joint limits, base and tool
//! transforms, named poses, JSON (de)serialisation and validation.

use nalgebra::Matrix4;
use serde::{Deserialize, Serialize};

use crate::chain::Chain;
use crate::error::{GeometryProblem, KinematicsError, ModelProblem, Result, TransformProblem};
use crate::ik::PumaGeometry;
use crate::joints::{joints_of, Joints, PerJoint, MAX_LINKS};
use crate::numeric_ik::NumericIk;
use crate::transform::{is_rigid, Frame};

/// Number of joints of the PUMA family (the six-revolute arms with the closed-form IK).
pub const NJOINTS: usize = 6;

/// The largest magnitude (m) of a link length `a`, a link offset `d` and a
/// base or tool translation: far beyond any arm, and small enough that every
/// result stays finite.
pub const MAX_LENGTH: f64 = 100.0;

/// The largest magnitude (rad) of a link twist `alpha` and a joint-angle
/// `offset`: one turn, 2π.
pub const MAX_LINK_ANGLE: f64 = std::f64::consts::TAU;

/// The largest magnitude (rad) of a joint limit and of a named pose's joint
/// value: two turns, 4π (the span of a joint's limits is bounded by [`MAX_JOINT_SPAN`]).
pub const MAX_JOINT_ANGLE: f64 = 2.0 * std::f64::consts::TAU;

/// The widest span `max − min` (rad) of a revolute joint's limits: three turns, 6π (the
/// IRB140's sixth joint turns ±400°).
pub const MAX_JOINT_SPAN: f64 = 3.0 * std::f64::consts::TAU;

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

/// What a joint does: turn about its axis or slide along it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum JointKind {
    /// The joint turns: `theta = s·q + offset` (rad), `d` fixed.
    #[default]
    Revolute,
    /// The joint slides: `d = s·q + offset` (m), `theta` fixed.
    Prismatic,
}

/// One link: its DH parameters, its joint's kind and limits.
///
/// Lengths in metres, angles in radians. The joint variable `q` (what the
/// user sees: sliders, limits, trajectories) enters the transform as
/// `s·q + offset`, `s = −1` for a flipped joint, else 1: as `theta` for a
/// revolute joint, as `d` for a prismatic one (the toolbox's convention).
/// The JSON form has, for a revolute link, `alpha, a, d, offset, qlim`; for a
/// prismatic one, `"kind": "prismatic"` and `alpha, a, theta, offset, qlim`
/// (a `d` there is an error, as a `theta` is on a revolute link); `name` and
/// `"flip": true` are optional.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "LinkForm", into = "LinkForm")]
pub struct Link {
    /// Revolute (the default) or prismatic.
    pub kind: JointKind,
    /// The joint's name (e.g. `"shoulder_pan"`), if the model gives one.
    pub name: Option<String>,
    /// Link twist, rad (`alpha_{i-1}` in modified DH, `alpha_i` in standard DH).
    pub alpha: f64,
    /// Link length, m (`a_{i-1}` in modified DH, `a_i` in standard DH).
    pub a: f64,
    /// Link offset along the joint axis, m: a revolute joint's (a prismatic
    /// joint's is its variable; this is 0 then).
    pub d: f64,
    /// Joint angle, rad: a prismatic joint's (a revolute joint's is its
    /// variable; this is 0 then).
    pub theta: f64,
    /// The joint variable's offset (rad, or m for a prismatic joint).
    pub offset: f64,
    /// Joint limits `[min, max]` of `q` (rad, or m for a prismatic joint).
    pub qlim: [f64; 2],
    /// The joint turns or slides the other way (`s = −1`), as the toolbox's
    /// `flip` (the Jaco's and Mico's first joint).
    pub flip: bool,
}

impl Link {
    /// A revolute link with zero offset, unflipped and unnamed.
    pub const fn new(alpha: f64, a: f64, d: f64, qlim: [f64; 2]) -> Self {
        Self {
            kind: JointKind::Revolute,
            name: None,
            alpha,
            a,
            d,
            theta: 0.0,
            offset: 0.0,
            qlim,
            flip: false,
        }
    }

    /// A prismatic link (`d = q + offset`) with zero offset, unflipped and unnamed.
    pub const fn prismatic(alpha: f64, a: f64, theta: f64, qlim: [f64; 2]) -> Self {
        Self {
            kind: JointKind::Prismatic,
            name: None,
            alpha,
            a,
            d: 0.0,
            theta,
            offset: 0.0,
            qlim,
            flip: false,
        }
    }

    /// The joint variable's sign `s`: −1 for a flipped joint, else 1.
    pub fn sign(&self) -> f64 {
        if self.flip {
            -1.0
        } else {
            1.0
        }
    }

    /// `(theta, d)` of the link at joint value `q` (rad, or m).
    pub fn theta_d(&self, q: f64) -> (f64, f64) {
        let v = self.sign() * q + self.offset;
        match self.kind {
            JointKind::Revolute => (v, self.d),
            JointKind::Prismatic => (self.theta, v),
        }
    }
}

/// A link's JSON form: the fields a kind does not have are absent.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct LinkForm {
    #[serde(default, skip_serializing_if = "is_revolute")]
    kind: JointKind,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    name: Option<String>,
    alpha: f64,
    a: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    d: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    theta: Option<f64>,
    #[serde(default)]
    offset: f64,
    qlim: [f64; 2],
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    flip: bool,
}

fn is_revolute(kind: &JointKind) -> bool {
    *kind == JointKind::Revolute
}

impl TryFrom<LinkForm> for Link {
    type Error = String;
    fn try_from(f: LinkForm) -> std::result::Result<Self, String> {
        let (d, theta) = match (f.kind, f.d, f.theta) {
            (JointKind::Revolute, _, Some(_)) => {
                return Err(
                    "a revolute link has no `theta`: its theta is the joint variable".into(),
                )
            }
            (JointKind::Prismatic, Some(_), _) => {
                return Err("a prismatic link has no `d`: its d is the joint variable".into())
            }
            (JointKind::Revolute, Some(d), None) => (d, 0.0),
            (JointKind::Prismatic, None, Some(theta)) => (0.0, theta),
            (JointKind::Revolute, None, None) => return Err("a revolute link needs `d` (m)".into()),
            (JointKind::Prismatic, None, None) => {
                return Err("a prismatic link needs `theta` (rad)".into())
            }
        };
        Ok(Link {
            kind: f.kind,
            name: f.name,
            alpha: f.alpha,
            a: f.a,
            d,
            theta,
            offset: f.offset,
            qlim: f.qlim,
            flip: f.flip,
        })
    }
}

impl From<Link> for LinkForm {
    fn from(l: Link) -> Self {
        let revolute = l.kind == JointKind::Revolute;
        LinkForm {
            kind: l.kind,
            name: l.name,
            alpha: l.alpha,
            a: l.a,
            d: revolute.then_some(l.d),
            theta: (!revolute).then_some(l.theta),
            offset: l.offset,
            qlim: l.qlim,
            flip: l.flip,
        }
    }
}

/// A link twist classified for the forward-kinematics hot path.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) enum TwistKind {
    #[default]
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
    /// The joint vector (rad, or m for a prismatic joint), one value per link.
    pub q: Vec<f64>,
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
    /// 1 to [`MAX_LINKS`] links, joint 1 first ([`Robot`] takes six revolute ones).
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
    /// Where the model comes from (e.g. the toolbox class it was written from); informational.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub source: String,
    /// Notes on the model (e.g. which limits were assumed); informational.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub notes: String,
    /// Whether some joint limits were assumed (the source gives none); informational.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub qlim_assumed: bool,
}

fn identity_rows() -> [[f64; 4]; 4] {
    RobotModel::IDENTITY_ROWS
}

fn matrix_of(rows: &[[f64; 4]; 4]) -> Matrix4<f64> {
    Matrix4::from_fn(|r, c| rows[r][c])
}

/// A serial arm of 1 to [`MAX_LINKS`] joints (revolute or prismatic) with the pendant's full
/// toolset: its [`Chain`] (links, limits, base and tool, named poses) and the IK solver its
/// geometry allows ([`IkSolver`]).
///
/// Build one with [`Robot::puma560`], [`Robot::puma560_as_printed`], [`Robot::new`] from a
/// [`RobotModel`], [`Robot::from_json`] or [`Robot::bundled`]. A `Robot` is always valid:
/// every parameter finite and bounded (see [`Robot::new`]), limits ordered, base and tool
/// rigid, so that every kinematic result for a finite joint vector is finite. The kinematics
/// are methods in [`crate::fk`], [`crate::ik`] and [`crate::jacobian`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RobotModel", into = "RobotModel")]
pub struct Robot {
    chain: Chain,
    /// Precomputed for forward kinematics: `(cos alpha, sin alpha)` per link.
    pub(crate) twist_trig: PerJoint<(f64, f64)>,
    /// Which twists are multiples of 90°, so the link update can skip them.
    pub(crate) twist_kind: PerJoint<TwistKind>,
    /// Whether every joint is revolute and unflipped (`theta = q + offset`), so the link
    /// update takes `q` straight.
    pub(crate) plain_revolute: bool,
    /// `base` and `tool` as rigid frames, `None` when they are the identity.
    pub(crate) base_frame: Option<Frame>,
    pub(crate) tool_frame: Option<Frame>,
    /// The closed-form IK's view of the arm, or why it has none (then the IK is numeric).
    pub(crate) puma: Result<PumaGeometry>,
    /// The links as Table 1's shape, so that FK takes the closed form (see
    /// `Robot::is_puma_shape`), or `None`; fixed when the robot is built.
    pub(crate) puma_flange: Option<crate::fk::PumaFlange>,
    /// The numeric IK's options, for an arm without the closed form.
    pub(crate) numeric: NumericIk,
    /// The pairs of bodies the collision check measures.
    pub(crate) pairs: Vec<(crate::Body, crate::Body)>,
    /// The bodies drawn and checked for collisions.
    pub(crate) body_sizes: crate::BodySizes,
    /// The workspace, built the first time an error needs its distance.
    pub(crate) workspace: crate::workspace::WorkspaceCache,
}

/// Which inverse kinematics a [`Robot`] uses: the seam between the closed form and the numeric
/// solver, chosen from the geometry when the robot is built.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum IkSolver {
    /// The PUMA family's closed form (paper section 2.3): all eight configurations, labelled.
    ClosedForm,
    /// Levenberg–Marquardt on the pose error ([`NumericIk`]), for any other chain: every
    /// distinct solution its seeds find, inside the limits, unlabelled.
    Numeric,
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

/// The bound on a joint value (and on a limit) of a link's kind: [`MAX_JOINT_ANGLE`] rad for a
/// revolute joint, [`MAX_LENGTH`] m for a prismatic one.
pub(crate) fn joint_bound(kind: JointKind) -> f64 {
    match kind {
        JointKind::Revolute => MAX_JOINT_ANGLE,
        JointKind::Prismatic => MAX_LENGTH,
    }
}

/// Checks a model's parts for any chain: 1 to [`MAX_LINKS`] links, every parameter finite and
/// bounded, limits ordered and at most two turns (or [`MAX_LENGTH`]) wide, base and tool rigid,
/// named poses of the model's length and bounded. The one validation [`Robot::new`] and
/// [`crate::Chain::new`] share.
pub(crate) fn check_model_parts(
    links: &[Link],
    base: &[[f64; 4]; 4],
    tool: &[[f64; 4]; 4],
    named: &[NamedPose],
) -> Result<()> {
    if links.is_empty() || links.len() > MAX_LINKS {
        return Err(invalid(
            "links".into(),
            ModelProblem::WrongLinkCount,
            links.len() as f64,
            MAX_LINKS as f64,
        ));
    }
    for (i, link) in links.iter().enumerate() {
        let bound = joint_bound(link.kind);
        let offset_bound = match link.kind {
            JointKind::Revolute => MAX_LINK_ANGLE,
            JointKind::Prismatic => MAX_LENGTH,
        };
        let fields = [
            ("alpha", link.alpha, MAX_LINK_ANGLE),
            ("a", link.a, MAX_LENGTH),
            ("d", link.d, MAX_LENGTH),
            ("theta", link.theta, MAX_LINK_ANGLE),
            ("offset", link.offset, offset_bound),
            ("qlim[0]", link.qlim[0], bound),
            ("qlim[1]", link.qlim[1], bound),
        ];
        for (name, value, limit) in fields {
            check_bounded(|| format!("links[{i}].{name}"), value, limit)?;
        }
        let [lo, hi] = link.qlim;
        let field = || format!("links[{i}].qlim");
        if lo >= hi {
            return Err(invalid(field(), ModelProblem::ReversedLimits, lo, hi));
        }
        if link.kind == JointKind::Revolute && hi - lo > MAX_JOINT_SPAN {
            return Err(invalid(
                field(),
                ModelProblem::LimitSpanTooLarge,
                hi - lo,
                MAX_JOINT_SPAN,
            ));
        }
    }
    check_frame("base", base)?;
    check_frame("tool", tool)?;
    for (k, pose) in named.iter().enumerate() {
        if pose.q.len() != links.len() {
            return Err(invalid(
                format!("named[{k}].q"),
                ModelProblem::WrongPoseLength,
                pose.q.len() as f64,
                links.len() as f64,
            ));
        }
        for (j, &v) in pose.q.iter().enumerate() {
            check_bounded(
                || format!("named[{k}].q[{j}]"),
                v,
                joint_bound(links[j].kind),
            )?;
        }
    }
    Ok(())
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
        let chain = Chain::new(model)?;
        let links = chain.links();
        let n = links.len();
        let twist_kind = PerJoint::from_fn(n, |i| TwistKind::of(links[i].alpha));
        // Exact cosines and sines for the right-angle twists, as the link
        // update's axis swaps use them (cos 90° is 0, not 6e-17).
        let twist_trig = PerJoint::from_fn(n, |i| match twist_kind[i] {
            TwistKind::Zero => (1.0, 0.0),
            TwistKind::PlusQuarter => (0.0, 1.0),
            TwistKind::MinusQuarter => (0.0, -1.0),
            TwistKind::Half => (-1.0, 0.0),
            TwistKind::General => (links[i].alpha.cos(), links[i].alpha.sin()),
        });
        let plain_revolute = links
            .iter()
            .all(|l| l.kind == JointKind::Revolute && !l.flip);
        let frame_unless_identity =
            |m: &Matrix4<f64>| (*m != Matrix4::identity()).then(|| Frame::from_matrix(m));
        let pairs = crate::collision::pairs_of(links);
        let mut robot = Self {
            base_frame: frame_unless_identity(chain.base()),
            tool_frame: frame_unless_identity(chain.tool()),
            twist_trig,
            twist_kind,
            plain_revolute,
            chain,
            // Replaced just below, once the robot exists to be reduced.
            puma: Err(KinematicsError::UnsupportedGeometry {
                parameter: String::new(),
                problem: GeometryProblem::WrongTwist,
                value: 0.0,
                required: 0.0,
            }),
            puma_flange: None,
            numeric: NumericIk::default(),
            pairs,
            body_sizes: crate::BodySizes::puma560(),
            workspace: Default::default(),
        };
        robot.puma = PumaGeometry::of(&robot);
        robot.puma_flange = crate::fk::PumaFlange::of(&robot);
        robot.body_sizes = crate::BodySizes::for_robot(&robot);
        robot.fit_bodies_to_arm();
        Ok(robot)
    }

    /// The bundled model called `name` (see [`crate::bundled_models`]: the toolbox's 24 DH
    /// models and the paper's two tables).
    ///
    /// # Errors
    /// [`KinematicsError::UnknownModel`] listing the bundled names.
    #[cfg(feature = "json")]
    pub fn bundled(name: &str) -> Result<Self> {
        Self::new(Chain::bundled(name)?.model())
    }

    /// The arm as a [`Chain`]: its links, limits, base and tool.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// The number of joints.
    pub fn dof(&self) -> usize {
        self.chain.dof()
    }

    /// The bodies drawn and checked for collisions ([`crate::BodySizes::for_robot`]).
    pub fn body_sizes(&self) -> &crate::BodySizes {
        &self.body_sizes
    }

    /// Which inverse kinematics [`Robot::ikine`] uses for this arm.
    pub fn ik_solver(&self) -> IkSolver {
        if self.puma.is_ok() {
            IkSolver::ClosedForm
        } else {
            IkSolver::Numeric
        }
    }

    /// The numeric IK's options (restarts, iterations), used when [`Robot::ik_solver`] is
    /// [`IkSolver::Numeric`].
    pub fn numeric_ik(&self) -> &NumericIk {
        &self.numeric
    }

    /// Sets the numeric IK's options.
    pub fn set_numeric_ik(&mut self, options: NumericIk) {
        self.numeric = options;
    }

    /// Reads a robot from JSON text in the [`RobotModel`] form and validates it.
    ///
    /// # Errors
    /// [`KinematicsError::Json`] for text that is not a model, and the errors
    /// of [`Robot::new`].
    #[cfg(feature = "json")]
    pub fn from_json(text: &str) -> Result<Self> {
        Self::new(Chain::from_json(text)?.model())
    }

    /// Writes the robot as pretty-printed JSON in the [`RobotModel`] form.
    #[cfg(feature = "json")]
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.model()).expect("a RobotModel always serialises")
    }

    /// The robot's data as a plain [`RobotModel`].
    pub fn model(&self) -> RobotModel {
        self.chain.model()
    }

    /// Display name.
    pub fn name(&self) -> &str {
        self.chain.name()
    }

    /// DH convention of the links.
    pub fn convention(&self) -> DhConvention {
        self.chain.convention()
    }

    /// The links, joint 1 first.
    pub fn links(&self) -> &[Link] {
        self.chain.links()
    }

    /// Pose of frame 0 in the world (4×4 homogeneous).
    pub fn base(&self) -> &Matrix4<f64> {
        self.chain.base()
    }

    /// Pose of the tool in the last link frame (4×4 homogeneous).
    pub fn tool(&self) -> &Matrix4<f64> {
        self.chain.tool()
    }

    /// Joint limits `[min, max]` per joint (rad, or m for a prismatic joint).
    pub fn qlim(&self) -> PerJoint<[f64; 2]> {
        PerJoint::from_fn(self.dof(), |i| self.links()[i].qlim)
    }

    /// The named poses.
    pub fn named_poses(&self) -> &[NamedPose] {
        self.chain.named_poses()
    }

    /// The joint vector of the pose called `name`.
    ///
    /// # Errors
    /// [`KinematicsError::UnknownPose`] listing the known names.
    pub fn named(&self, name: &str) -> Result<Joints> {
        let named = self.named_poses();
        named
            .iter()
            .find(|p| p.name == name)
            // dof values, validated with the model
            .map(|p| Joints::from_slice(&p.q).unwrap_or_else(|| Joints::filled(self.dof(), 0.0)))
            .ok_or_else(|| KinematicsError::UnknownPose {
                name: name.to_owned(),
                known: named.iter().map(|p| p.name.clone()).collect(),
            })
    }

    /// Checks a joint vector's length (the robot's [`Robot::dof`]) and finiteness and returns
    /// it as [`Joints`].
    ///
    /// # Errors
    /// [`KinematicsError::WrongLength`], [`KinematicsError::NotFinite`].
    pub fn joints(&self, q: &[f64]) -> Result<Joints> {
        joints_of("joint vector q", q, self.dof())
    }

    /// Checks that every joint of `q` is within its limits.
    ///
    /// # Errors
    /// [`KinematicsError::OutOfLimits`] for the first joint outside, and the
    /// errors of [`Robot::joints`].
    pub fn check_limits(&self, q: &[f64]) -> Result<Joints> {
        let q = self.joints(q)?;
        match self.first_violation(&q) {
            Some(joint) => {
                let [min, max] = self.links()[joint].qlim;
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

    /// Whether `q` has the robot's length and every joint is within its limits (inclusive).
    pub fn within_limits(&self, q: &[f64]) -> bool {
        q.len() == self.dof() && self.first_violation(q).is_none()
    }

    /// The first joint of `q` outside its limits.
    pub(crate) fn first_violation(&self, q: &[f64]) -> Option<usize> {
        let links = self.links();
        (0..links.len()).find(|&i| {
            let [lo, hi] = links[i].qlim;
            !(lo..=hi).contains(&q[i])
        })
    }

    /// Clamps `q` into the joint limits. Returns the clamped vector and, for
    /// each joint, which limit applied (`Some(min)`/`Some(max)`) or `None`.
    ///
    /// # Errors
    /// [`Robot::joints`]'s errors: clamping never hides a NaN.
    pub fn clamp(&self, q: &[f64]) -> Result<(Joints, PerJoint<Option<f64>>)> {
        let mut q = self.joints(q)?;
        let mut applied = PerJoint::filled(q.len(), None);
        for (i, link) in self.links().iter().enumerate() {
            let [lo, hi] = link.qlim;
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
    pub fn limit_margins(&self, q: &[f64]) -> Joints {
        Joints::from_fn(self.dof().min(q.len()), |i| {
            let [lo, hi] = self.links()[i].qlim;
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
