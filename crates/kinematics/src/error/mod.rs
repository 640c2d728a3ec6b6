//! The crate's one error type, as data.
//!
//! An error carries numbers as numbers and text only for names, paths and
//! text the user gave: no variant holds a message built by formatting a
//! float, so a caller that never uses [`Display`](fmt::Display) (the wasm
//! adapter, which renders messages in JavaScript) does not link Rust's float
//! formatting.
//!
//! Each error describes itself in three parts:
//!
//! * [`KinematicsError::kind`]: the variant name, e.g. `"OutOfLimits"`;
//! * [`KinematicsError::fields`]: its data as `(name, Field)` pairs, names in
//!   camelCase (they become properties of a JS `Error`), indices 1-based;
//! * [`KinematicsError::template`]: an English message with `{placeholders}`.
//!
//! [`render`] fills a template with fields; `Display` is
//! `render(template(), fields())`.
//!
//! The template grammar is documented on [`render`].

use std::fmt;

use crate::collision::Body;

mod examples;
mod render;
mod templates;

pub use render::{js_number, placeholders, render, to_fixed};

/// Defines a fieldless code enum with `ALL` and `code()`.
macro_rules! codes {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $v:ident,)+ }) => {
        $(#[$m])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        #[non_exhaustive]
        pub enum $name {
            $($(#[$vm])* $v,)+
        }

        impl $name {
            /// Every value, in declaration order.
            pub const ALL: &'static [Self] = &[$(Self::$v,)+];

            /// The value's name, as errors report it in their `problem` or
            /// `reason` field (e.g. for a page's message catalogue).
            pub fn code(self) -> &'static str {
                match self {
                    $(Self::$v => stringify!($v),)+
                }
            }
        }
    };
}

codes! {
    /// Why a pose is out of reach ([`KinematicsError::Unreachable`]'s `reason`).
    UnreachableReason {
        /// `"TooFar"`: the wrist centre is farther from the shoulder than the
        /// stretched arm.
        TooFar,
        /// `"TooClose"`: the wrist centre is closer to the shoulder than the
        /// folded arm allows.
        TooClose,
        /// `"InsideShoulderOffset"`: the wrist centre lies inside the cylinder
        /// swept by the shoulder offset around the waist axis.
        InsideShoulderOffset,
    }
}

codes! {
    /// What is wrong with a robot model ([`KinematicsError::InvalidModel`]'s
    /// `problem`). The meaning of the error's `value` and `limit` is given
    /// per code.
    ModelProblem {
        /// `"WrongLinkCount"`: `field` is `"links"`, `value` the number of
        /// links given, `limit` the most allowed (12); a model has at least one.
        WrongLinkCount,
        /// `"NotSixRevolute"`: a [`crate::Robot`] (the arms with the closed-form
        /// IK and the pendant's full toolset) takes six revolute, unflipped
        /// links; `field` is `"links"` (`value` the number given, `limit` 6)
        /// or the first link's `kind` or `flip` that is not. Any other chain is
        /// a [`crate::Chain`].
        NotSixRevolute,
        /// `"WrongPoseLength"`: `field` is a named pose's `q`, `value` its
        /// length, `limit` the model's number of links.
        WrongPoseLength,
        /// `"NotFinite"`: `value` is NaN or ±∞; `limit` the largest magnitude
        /// the field may have (m or rad).
        NotFinite,
        /// `"TooLarge"`: |`value`| exceeds `limit` (m for lengths and
        /// translations, rad for angles).
        TooLarge,
        /// `"ReversedLimits"`: `field` is a joint's `qlim`, `value` its lower
        /// and `limit` its upper limit (rad), and not `value < limit`.
        ReversedLimits,
        /// `"LimitSpanTooLarge"`: `field` is a revolute joint's `qlim`, `value`
        /// the span `max − min` (rad), more than `limit` (three turns, 6π).
        LimitSpanTooLarge,
        /// `"BadLastRow"`: `field` is an element of the last row of the base
        /// or tool transform, `value` the element, which differs from 0 (or 1
        /// for the corner) by more than `limit`.
        BadLastRow,
        /// `"NotOrthonormal"`: `field` is `"base"` or `"tool"`; `value` is the
        /// largest element of `RᵀR − I`, more than `limit`.
        NotOrthonormal,
        /// `"Reflection"`: `field` is `"base"` or `"tool"`; its rotation part
        /// has determinant `value` < 0 (`limit` is 0).
        Reflection,
    }
}

codes! {
    /// Why the closed-form inverse kinematics does not apply to an arm
    /// ([`KinematicsError::UnsupportedGeometry`]'s `problem`). `parameter` is
    /// the model field path, `value` its value and `required` what it must
    /// be, per code.
    GeometryProblem {
        /// `"WrongTwist"`: a twist (`value`, rad) must equal `required` (rad)
        /// or differ from it by π.
        WrongTwist,
        /// `"AxesDoNotIntersect"`: a link length (`value`, m) must be
        /// `required` (0) for consecutive joint axes to intersect.
        AxesDoNotIntersect,
        /// `"WristOffset"`: d5 (`value`, m) must be `required` (0) for the
        /// three wrist axes to meet in one point.
        WristOffset,
        /// `"ZeroUpperArm"`: the upper-arm length |a2| (`value`, m) must be at
        /// least `required` (m).
        ZeroUpperArm,
        /// `"ZeroForearm"`: the forearm length `sqrt(a3² + d4²)` (`value`, m)
        /// must be at least `required` (m).
        ZeroForearm,
    }
}

codes! {
    /// What is wrong with a time specification
    /// ([`KinematicsError::InvalidTime`]'s `problem`). `index` is a 1-based
    /// sample number where one is named, else 0; the meaning of `value` and
    /// `limit` is given per code (seconds unless said otherwise).
    TimeProblem {
        /// `"TooFewSamples"`: `value` samples given, at least `limit` (2)
        /// needed.
        TooFewSamples,
        /// `"TooManySamples"`: `value` samples asked for, at most `limit`.
        TooManySamples,
        /// `"StepTooSmall"`: a step of `value` would make more samples than
        /// allowed; `limit` is the smallest step that does not.
        StepTooSmall,
        /// `"Negative"`: sample `index` is at `value` < 0.
        Negative,
        /// `"NotIncreasing"`: sample `index` is at `value`, not after the one
        /// before it at `limit`.
        NotIncreasing,
        /// `"SamplesTooClose"`: sample `index` comes only `value` after the one
        /// before it; samples must be at least `limit` apart.
        SamplesTooClose,
        /// `"TooShort"`: the motion lasts `value`, less than `limit`.
        TooShort,
        /// `"TooLong"`: the motion lasts `value`, more than `limit`.
        TooLong,
        /// `"BadStep"`: the step `value` is not a finite number of at least
        /// `limit`.
        BadStep,
        /// `"BadDuration"`: the duration (or stop time) `value` is not a finite
        /// number at least as long as the step `limit`.
        BadDuration,
    }
}

codes! {
    /// Why a 4×4 matrix is not a rigid-body transform
    /// ([`KinematicsError::NotATransform`]'s `problem`). `index` is the
    /// 1-based row-major element number (1…16) where one element is at fault,
    /// else 0.
    TransformProblem {
        /// `"NotFinite"`: element `index` is `value`, NaN or ±∞.
        NotFinite,
        /// `"BadLastRow"`: element `index` of the last row is `value`, more
        /// than `limit` from 0 (or from 1 for element 16).
        BadLastRow,
        /// `"NotOrthonormal"`: the largest element of `RᵀR − I` is `value`,
        /// more than `limit`.
        NotOrthonormal,
        /// `"Reflection"`: the rotation part has determinant `value` < 0
        /// (`limit` is 0).
        Reflection,
        /// `"TooFar"`: translation element `index` is `value` m, more than
        /// `limit` m from the origin.
        TooFar,
    }
}

codes! {
    /// Which of the PUMA's singularities a motion meets
    /// ([`KinematicsError::Singular`]'s `singularity`).
    Singularity {
        /// `"Wrist"`: θ5 = 0, joints 4 and 6 aligned.
        Wrist,
        /// `"Elbow"`: the arm stretched or folded (joint 3).
        Elbow,
        /// `"Shoulder"`: the wrist centre on the waist axis's plane of the
        /// shoulder offset (joint 1).
        Shoulder,
    }
}

codes! {
    /// What is wrong with a program ([`KinematicsError::InvalidProgram`]'s
    /// `problem`). `path` is where, as a path into the program's JSON form
    /// (`"moves[2].duration"`, 0-based indices); `detail`, `value` and
    /// `limit` are given per code (`""` and 0 where unused).
    ProgramProblem {
        /// `"NotJson"`: the text is not JSON; `detail` is the parser's message.
        NotJson,
        /// `"WrongType"`: the value at `path` has the wrong JSON type;
        /// `detail` names the type required (`"object"`, `"array"`,
        /// `"string"`, `"number"`).
        WrongType,
        /// `"Missing"`: the required field `path` is absent.
        Missing,
        /// `"UnknownField"`: the object at `path` has a field `detail` that
        /// programs do not have.
        UnknownField,
        /// `"BadFormat"`: `format` is `detail`, not `"puma-pendant-program"`.
        BadFormat,
        /// `"BadVersion"`: `version` is `value`; this reader knows `limit` (1).
        BadVersion,
        /// `"BadName"`: a point name (`detail`) is empty or longer than
        /// `limit` characters.
        BadName,
        /// `"DuplicateName"`: two points are called `detail`.
        DuplicateName,
        /// `"UnknownPoint"`: `start` or a move's `to` names `detail`, which is
        /// not a point of the program.
        UnknownPoint,
        /// `"UnknownMoveType"`: a move's `type` is `detail`, not `"MoveJ"`,
        /// `"MoveL"` or `"Wait"`.
        UnknownMoveType,
        /// `"BadDuration"`: a move's duration is `value` s; it must be
        /// positive, and at most `limit` s.
        BadDuration,
        /// `"TooMany"`: the list at `path` has `value` entries, more than
        /// `limit`.
        TooMany,
        /// `"NoMoves"`: the program has no moves.
        NoMoves,
        /// `"NotUnicode"`: the text at `path` holds a lone UTF-16 surrogate
        /// (half of a pair), which would read as U+FFFD and so as another
        /// text; `detail` is it as read (with U+FFFD).
        NotUnicode,
        /// `"BadJoints"`: the joint value at `path` is `value`, not finite
        /// (`detail` `"notFinite"`) or beyond ±`limit` rad (`"tooLarge"`).
        /// (A `q` that is not an array of six numbers is `WrongType`.)
        BadJoints,
    }
}

/// Every way a kinematic computation can refuse its input.
///
/// Every variant is plain data: [`KinematicsError::fields`] reports it,
/// [`KinematicsError::template`] words it and [`render`] puts the two
/// together. Indices (`index`,
/// `joint`) are 1-based, as a student counts.
#[derive(Debug, Clone, PartialEq, strum::IntoStaticStr, strum::EnumCount)]
#[non_exhaustive]
pub enum KinematicsError {
    /// An array had the wrong number of elements.
    WrongLength {
        /// What the array is, e.g. `"joint vector q"`.
        what: &'static str,
        /// The number of elements required.
        expected: usize,
        /// The number of elements given.
        length: usize,
    },
    /// A value was NaN or infinite.
    NotFinite {
        /// What the value is, e.g. `"joint vector q"`.
        what: &'static str,
        /// 1-based index of the first offending element.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// A finite value is too large in magnitude for the computation to stay
    /// finite or accurate (e.g. a trajectory's joint vector of 1e300 rad).
    OutOfRange {
        /// What the value is, e.g. `"start joint vector q0"`.
        what: &'static str,
        /// 1-based index of the first offending element.
        index: usize,
        /// The offending value (rad, rad/s, …, as `what` says).
        value: f64,
        /// The largest magnitude accepted, same unit.
        limit: f64,
    },
    /// A joint value lies outside its limits.
    OutOfLimits {
        /// Joint number, 1-based as in the paper.
        joint: usize,
        /// The value, rad: where a stopped motion would have taken the
        /// joint, outside the limits.
        value: f64,
        /// Lower limit, rad.
        min: f64,
        /// Upper limit, rad.
        max: f64,
        /// Where the joint is now (rad), for a motion that stops rather than
        /// take it to `value` (a jog, a step); `None` where nothing moves
        /// (a joint vector checked as given).
        current: Option<f64>,
    },
    /// The target pose cannot be reached by the arm.
    Unreachable {
        /// Which geometric condition fails (`reason` code: `"TooFar"`,
        /// `"TooClose"` or `"InsideShoulderOffset"`).
        reason: UnreachableReason,
        /// How far (m) the target's wrist centre lies outside the workspace:
        /// [`crate::Workspace::distance_outside`], the one distance every
        /// out-of-reach report gives.
        by: f64,
    },
    /// No solution of the inverse kinematics has the requested configuration.
    NoSuchConfiguration {
        /// The configuration asked for, e.g. `"lun"`.
        config: String,
    },
    /// A configuration string was not understood.
    BadConfiguration {
        /// The string as given.
        given: String,
    },
    /// A roll-pitch-yaw order was not understood.
    BadRpyOrder {
        /// The string as given.
        given: String,
    },
    /// The robot model is not valid.
    InvalidModel {
        /// The model field at fault, as a path into the model's JSON form
        /// (0-based array indices, e.g. `"links[3].d"`, `"base[0][3]"`,
        /// `"named[1].q[2]"`).
        field: String,
        /// What is wrong with it.
        problem: ModelProblem,
        /// The offending value (see [`ModelProblem`] for each code).
        value: f64,
        /// The bound it breaks (see [`ModelProblem`]).
        limit: f64,
    },
    /// The robot is not of the PUMA family, so the closed-form inverse
    /// kinematics does not apply.
    UnsupportedGeometry {
        /// The model field path of the parameter that breaks the PUMA
        /// structure, e.g. `"links[4].d"`.
        parameter: String,
        /// What is wrong with it.
        problem: GeometryProblem,
        /// The parameter's value (m or rad, see [`GeometryProblem`]).
        value: f64,
        /// What it must be (see [`GeometryProblem`]).
        required: f64,
    },
    /// A time vector or duration is unusable.
    InvalidTime {
        /// What is wrong with it.
        problem: TimeProblem,
        /// 1-based sample number at fault, 0 when none is.
        index: usize,
        /// The offending value (see [`TimeProblem`]), usually s.
        value: f64,
        /// The bound it breaks (see [`TimeProblem`]).
        limit: f64,
    },
    /// A 4×4 matrix is not a rigid-body transform.
    NotATransform {
        /// What is wrong with it.
        problem: TransformProblem,
        /// 1-based row-major element number at fault, 0 when no single
        /// element is.
        index: usize,
        /// The offending value (see [`TransformProblem`]).
        value: f64,
        /// The tolerance or bound it breaks.
        limit: f64,
    },
    /// A named pose does not exist.
    UnknownPose {
        /// The name asked for.
        name: String,
        /// The names that exist.
        known: Vec<String>,
    },
    /// The numeric inverse kinematics found no joint values inside the limits that reach the
    /// target (it may be out of reach, or beyond what its seeds lead to).
    NotSolved {
        /// How many starting points it tried (`qref` and the restarts).
        seeds: usize,
    },
    /// A bundled model does not exist.
    UnknownModel {
        /// The name asked for.
        name: String,
        /// The bundled models' names.
        known: Vec<String>,
    },
    /// JSON text could not be read as a robot model.
    Json {
        /// The parser's message.
        message: String,
    },
    /// A joint index was out of range.
    BadJointIndex {
        /// The index given (1-based).
        index: usize,
        /// The arm's number of joints.
        dof: usize,
    },
    /// A jog frame was not understood.
    BadJogFrame {
        /// The string as given.
        given: String,
    },
    /// A motion would pass through (or start its way across) a singularity,
    /// where the joint speeds needed grow without bound.
    Singular {
        /// Which singularity.
        singularity: Singularity,
        /// The joint whose sign decides the configuration group that would
        /// change (5 for the wrist, 3 for the elbow, 1 for the shoulder), or
        /// for a sampled path the first joint that jumps; 1-based.
        joint: usize,
        /// The joints that keeping the configuration would make jump, and by
        /// how much (empty where the motion lands on the singularity and no
        /// joint jumps).
        jumps: Vec<Jump>,
    },
    /// A motion would need the arm to change configuration (shoulder,
    /// elbow or wrist), which a Cartesian motion cannot do.
    ConfigChange {
        /// The configuration the arm is in, e.g. `"lun"`.
        from: String,
        /// The configuration the motion needs, e.g. `"ldn"`.
        to: String,
        /// The joint the changing group turns first (1 shoulder, 3 elbow, 5 wrist).
        joint: usize,
        /// The joints that keeping the configuration would make jump, and by
        /// how much (a jog's stop; empty for a planned move, whose end is
        /// given as joints).
        jumps: Vec<Jump>,
    },
    /// A joint would move faster than its speed limit.
    TooFast {
        /// Joint number, 1-based: the joint that needs the longest move.
        joint: usize,
        /// Its peak speed over the move, rad/s (signed).
        value: f64,
        /// Its limit, rad/s (positive).
        limit: f64,
        /// The shortest duration (s) of the move that keeps every joint
        /// within its limit.
        min_duration: f64,
    },
    /// Two bodies of the arm (or the arm and the pedestal or the floor)
    /// would overlap: a jog that would bring them into contact, or deeper
    /// into it, or a program sample where they touch.
    Collision {
        /// One body (`"floor"`, `"pedestal"` or `"link1"` … `"link6"`).
        a: Body,
        /// The other.
        b: Body,
        /// Their surface distance, m (negative: the depth of the overlap).
        distance: f64,
    },
    /// A program is not valid.
    InvalidProgram {
        /// Where, as a path into the program's JSON form (`"moves[2].to"`).
        path: String,
        /// What is wrong.
        problem: ProgramProblem,
        /// A name or text involved (see [`ProgramProblem`]), `""` if none.
        detail: String,
        /// A number involved (see [`ProgramProblem`]), 0 if none.
        value: f64,
        /// The bound involved (see [`ProgramProblem`]), 0 if none.
        limit: f64,
    },
}

/// One field of an error, for [`KinematicsError::fields`] and [`render`].
#[derive(Debug, Clone, PartialEq)]
pub enum Field {
    /// A number (its unit is the field's, documented on the variant).
    Num(f64),
    /// A count or a 1-based index.
    Int(usize),
    /// A name, path, code or text the user gave.
    Text(String),
    /// A list of names.
    List(Vec<String>),
    /// Joints that would jump, and by how much (rad).
    Jumps(Vec<Jump>),
}

/// A joint that would jump: what keeping the configuration would do to it
/// ([`KinematicsError::Singular`], [`KinematicsError::ConfigChange`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jump {
    /// Joint number, 1-based.
    pub joint: usize,
    /// How far (rad, signed) the configuration-keeping solution would turn
    /// it in one step.
    pub by: f64,
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, KinematicsError>;

impl fmt::Display for KinematicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&render(self.template(), &self.fields()))
    }
}

impl std::error::Error for KinematicsError {}

/// Checks that `values` are all finite: a `NotFinite` error naming `what` and
/// the first offending element (1-based) otherwise.
pub fn check_finite(what: &'static str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(KinematicsError::NotFinite {
            what,
            index: i + 1,
            value: values[i],
        }),
        None => Ok(()),
    }
}

/// Checks that `values` are all finite and at most `limit` in magnitude.
pub(crate) fn check_range(what: &'static str, values: &[f64], limit: f64) -> Result<()> {
    check_finite(what, values)?;
    match values.iter().position(|v| v.abs() > limit) {
        Some(i) => Err(KinematicsError::OutOfRange {
            what,
            index: i + 1,
            value: values[i],
            limit,
        }),
        None => Ok(()),
    }
}

/// Converts a slice to a fixed-size array, checking length and finiteness.
pub(crate) fn to_array<const N: usize>(what: &'static str, values: &[f64]) -> Result<[f64; N]> {
    let arr: [f64; N] = values
        .try_into()
        .map_err(|_| KinematicsError::WrongLength {
            what,
            expected: N,
            length: values.len(),
        })?;
    check_finite(what, &arr)?;
    Ok(arr)
}
