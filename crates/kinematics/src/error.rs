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

impl KinematicsError {
    /// One error of every kind, and of every `problem`, `reason` and `singularity` code: the
    /// error schema as data, for tests that tie what reads errors (the wasm adapter, a page's
    /// message catalogues) to the one definition here. Not for messages a user sees.
    #[doc(hidden)]
    pub fn examples() -> Vec<KinematicsError> {
        use KinematicsError as E;
        let jumps = vec![Jump { joint: 4, by: 3.1 }, Jump { joint: 6, by: -3.1 }];
        let mut all = vec![
            E::WrongLength {
                what: "joint vector q",
                expected: 6,
                length: 5,
            },
            E::NotFinite {
                what: "joint vector q",
                index: 3,
                value: f64::NAN,
            },
            E::OutOfRange {
                what: "start joint vector q0",
                index: 1,
                value: 1e300,
                limit: 1e6,
            },
            E::OutOfLimits {
                joint: 3,
                value: 1.0,
                min: -1.0,
                max: 0.5,
                current: None,
            },
            E::OutOfLimits {
                joint: 3,
                value: 1.0,
                min: -1.0,
                max: 0.5,
                current: Some(0.4),
            },
            E::NoSuchConfiguration {
                config: "lun".into(),
            },
            E::BadConfiguration { given: "x".into() },
            E::BadRpyOrder {
                given: "yxz".into(),
            },
            E::UnknownPose {
                name: "qX".into(),
                known: vec!["qA".into()],
            },
            E::UnknownModel {
                name: "ur6".into(),
                known: vec!["ur5".into()],
            },
            E::NotSolved { seeds: 101 },
            E::Json {
                message: "EOF".into(),
            },
            E::BadJointIndex { index: 7, dof: 6 },
            E::BadJogFrame {
                given: "base".into(),
            },
            E::ConfigChange {
                from: "lun".into(),
                to: "ldn".into(),
                joint: 3,
                jumps: jumps.clone(),
            },
            E::ConfigChange {
                from: "lun".into(),
                to: "ldn".into(),
                joint: 3,
                jumps: Vec::new(),
            },
            E::TooFast {
                joint: 2,
                value: 0.66,
                limit: 0.5,
                min_duration: 2.64,
            },
            E::Collision {
                a: Body::Pedestal,
                b: Body::Link(5),
                distance: -0.0021,
            },
        ];
        all.extend(
            UnreachableReason::ALL
                .iter()
                .map(|&reason| E::Unreachable { reason, by: 0.01 }),
        );
        for &singularity in Singularity::ALL {
            all.push(E::Singular {
                singularity,
                joint: 5,
                jumps: jumps.clone(),
            });
            all.push(E::Singular {
                singularity,
                joint: 5,
                jumps: Vec::new(),
            });
        }
        all.extend(ModelProblem::ALL.iter().map(|&problem| E::InvalidModel {
            field: "links[3].d".into(),
            problem,
            value: 1e3,
            limit: 100.0,
        }));
        all.extend(
            GeometryProblem::ALL
                .iter()
                .map(|&problem| E::UnsupportedGeometry {
                    parameter: "links[4].d".into(),
                    problem,
                    value: 0.05,
                    required: 0.0,
                }),
        );
        all.extend(TimeProblem::ALL.iter().map(|&problem| E::InvalidTime {
            problem,
            index: 2,
            value: 0.5,
            limit: 1.0,
        }));
        all.extend(
            TransformProblem::ALL
                .iter()
                .map(|&problem| E::NotATransform {
                    problem,
                    index: 5,
                    value: 2.0,
                    limit: 1e-6,
                }),
        );
        all.extend(
            ProgramProblem::ALL
                .iter()
                .map(|&problem| E::InvalidProgram {
                    path: "moves[2].to".into(),
                    problem,
                    detail: "P9".into(),
                    value: 101.0,
                    limit: 100.0,
                }),
        );
        all
    }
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

impl KinematicsError {
    /// The variant name, e.g. `"OutOfLimits"`: what JavaScript sees as the error's `kind`.
    pub fn kind(&self) -> &'static str {
        self.into()
    }

    /// How many kinds of error there are (variants of this enum).
    pub const KINDS: usize = <Self as strum::EnumCount>::COUNT;

    /// The English message with placeholders for [`Self::fields`] (grammar
    /// on [`render`]). It depends on the variant and, for
    /// variants with a `problem` or `reason`, on that code.
    pub fn template(&self) -> &'static str {
        use KinematicsError::*;
        match self {
            WrongLength { .. } => "{what} must have {expected} elements, but has {length}",
            NotFinite { .. } => {
                "{what} element {index} is {value}; every value must be a finite number"
            }
            OutOfRange { .. } => {
                "{what} element {index} is {value}, but its magnitude may be at most {limit}"
            }
            OutOfLimits { current: None, .. } => {
                "joint {joint} is {value:deg} ({value:rad} rad), outside its limits {min:deg}…{max:deg}"
            }
            OutOfLimits { current: Some(_), .. } => {
                "joint {joint} would reach {value:deg} ({value:rad} rad), outside its limits \
                 {min:deg}…{max:deg}; it is at {current:deg}"
            }
            Unreachable { reason, .. } => match reason {
                UnreachableReason::TooFar => {
                    "target is out of reach: the wrist centre is farther than the stretched \
                     arm reaches; it is {by:mm} mm outside the workspace"
                }
                UnreachableReason::TooClose => {
                    "target is out of reach: the wrist centre is closer to the shoulder than \
                     the folded arm allows; it is {by:mm} mm outside the workspace"
                }
                UnreachableReason::InsideShoulderOffset => {
                    "target is out of reach: the wrist centre is inside the circle swept by \
                     the shoulder offset around the waist axis; it is {by:mm} mm outside the \
                     workspace"
                }
            },
            NoSuchConfiguration { .. } => {
                "no inverse-kinematics solution has configuration \"{config}\" for this target"
            }
            BadConfiguration { .. } => {
                "configuration \"{given}\" not understood: use letters l/r (shoulder \
                 left/right), u/d (elbow up/down) and n/f (wrist no-flip/flip), e.g. \"lun\""
            }
            BadRpyOrder { .. } => {
                "roll-pitch-yaw order \"{given}\" not understood: use \"zyx\" or \"xyz\""
            }
            InvalidModel { problem, .. } => match problem {
                ModelProblem::WrongLinkCount => {
                    "invalid robot model: a robot has 1 to {limit} links, this model has \
                     {value}"
                }
                ModelProblem::NotSixRevolute => {
                    "invalid robot model: {field}: this arm type needs exactly {limit} \
                     revolute, unflipped links (the model has {value})"
                }
                ModelProblem::WrongPoseLength => {
                    "invalid robot model: the named pose {field} has {value} values, one \
                     per joint of the model's {limit}"
                }
                ModelProblem::NotFinite => {
                    "invalid robot model: {field} is {value}; it must be a finite number"
                }
                ModelProblem::TooLarge => {
                    "invalid robot model: {field} is {value}, but its magnitude may be at \
                     most {limit}"
                }
                ModelProblem::ReversedLimits => {
                    "invalid robot model: the joint limits {field} must satisfy min < max, \
                     but are {value:deg}…{limit:deg}"
                }
                ModelProblem::LimitSpanTooLarge => {
                    "invalid robot model: the joint limits {field} span {value:deg}, more \
                     than the three full turns ({limit:deg}) allowed"
                }
                ModelProblem::BadLastRow => {
                    "invalid robot model: {field} is {value}, but the last row of a \
                     transform must be [0, 0, 0, 1]"
                }
                ModelProblem::NotOrthonormal => {
                    "invalid robot model: the {field} transform is not rigid: its rotation \
                     part is not orthonormal (error {value})"
                }
                ModelProblem::Reflection => {
                    "invalid robot model: the {field} transform is not rigid: its rotation \
                     part is a reflection (determinant {value})"
                }
            },
            UnsupportedGeometry { problem, .. } => match problem {
                GeometryProblem::WrongTwist => {
                    "closed-form inverse kinematics needs a PUMA-type arm: the twist \
                     {parameter} is {value:deg}, but must be {required:deg} or differ from it \
                     by 180°"
                }
                GeometryProblem::AxesDoNotIntersect => {
                    "closed-form inverse kinematics needs a PUMA-type arm: the link length \
                     {parameter} is {value} m, but must be 0 so that the axes intersect"
                }
                GeometryProblem::WristOffset => {
                    "closed-form inverse kinematics needs a PUMA-type arm: the wrist offset d5 \
                     ({parameter}) is {value} m, but must be 0 for the three wrist axes to meet \
                     in one point"
                }
                GeometryProblem::ZeroUpperArm => {
                    "closed-form inverse kinematics needs a PUMA-type arm: the upper arm \
                     length {parameter} is {value} m, but must be at least {required} m"
                }
                GeometryProblem::ZeroForearm => {
                    "closed-form inverse kinematics needs a PUMA-type arm: the forearm length \
                     from {parameter} is {value} m, but must be at least {required} m"
                }
            },
            InvalidTime { problem, .. } => match problem {
                TimeProblem::TooFewSamples => {
                    "invalid time: a trajectory needs at least {limit} samples, got {value}"
                }
                TimeProblem::TooManySamples => {
                    "invalid time: {value} samples is too many; at most {limit} are allowed"
                }
                TimeProblem::StepTooSmall => {
                    "invalid time: a step of {value} s makes too many samples; use a step of \
                     at least {limit} s"
                }
                TimeProblem::Negative => {
                    "invalid time: times must not be negative, but sample {index} is {value} s"
                }
                TimeProblem::NotIncreasing => {
                    "invalid time: times must increase, but sample {index} ({value} s) is not \
                     after the sample before it ({limit} s)"
                }
                TimeProblem::SamplesTooClose => {
                    "invalid time: samples must be at least {limit} s apart, but sample \
                     {index} comes only {value} s after the sample before it"
                }
                TimeProblem::TooShort => {
                    "invalid time: the motion lasts {value} s, but must last at least {limit} s"
                }
                TimeProblem::TooLong => {
                    "invalid time: the motion lasts {value} s, but may last at most {limit} s"
                }
                TimeProblem::BadStep => {
                    "invalid time: the step must be a number of seconds no smaller than \
                     {limit}, got {value}"
                }
                TimeProblem::BadDuration => {
                    "invalid time: the duration must be a finite number of seconds no shorter \
                     than the step ({limit} s), got {value}"
                }
            },
            NotATransform { problem, .. } => match problem {
                TransformProblem::NotFinite => {
                    "not a rigid-body transform: element {index} is {value}; every element \
                     must be a finite number"
                }
                TransformProblem::BadLastRow => {
                    "not a rigid-body transform: its last row must be [0, 0, 0, 1], but \
                     element {index} is {value}"
                }
                TransformProblem::NotOrthonormal => {
                    "not a rigid-body transform: its rotation part is not orthonormal \
                     (error {value})"
                }
                TransformProblem::Reflection => {
                    "not a rigid-body transform: its rotation part is a reflection \
                     (determinant {value})"
                }
                TransformProblem::TooFar => {
                    "not a rigid-body transform: its translation element {index} is {value} m, \
                     farther than the {limit} m allowed"
                }
            },
            UnknownPose { .. } => "no pose named \"{pose}\"; known poses: {known}",
            UnknownModel { .. } => "no bundled model named \"{model}\"; known models: {known}",
            NotSolved { .. } => {
                "no joint values inside the limits reach this target: the numeric inverse \
                 kinematics tried {seeds} starting points"
            }
            Json { .. } => "robot model JSON could not be read: {detail}",
            BadJointIndex { .. } => {
                "joint index {index} is out of range: joints are numbered 1 to {dof}"
            }
            BadJogFrame { .. } => "jog frame \"{given}\" not understood: use \"world\" or \"tool\"",
            Singular {
                singularity, jumps, ..
            } => match (singularity, jumps.is_empty()) {
                (Singularity::Wrist, false) => {
                    "the wrist singularity (joints 4 and 6 aligned, θ5 = 0) is in the way: \
                     keeping the configuration would turn {jumps:deg} at once"
                }
                (Singularity::Elbow, false) => {
                    "the elbow singularity (arm stretched or folded) is in the way: keeping \
                     the configuration would turn {jumps:deg} at once"
                }
                (Singularity::Shoulder, false) => {
                    "the shoulder singularity (wrist centre over the waist axis) is in the \
                     way: keeping the configuration would turn {jumps:deg} at once"
                }
                (Singularity::Wrist, true) => {
                    "the motion meets the wrist singularity (joints 4 and 6 aligned, θ5 = 0), \
                     where the configuration is undecided"
                }
                (Singularity::Elbow, true) => {
                    "the motion meets the elbow singularity (arm stretched or folded), where \
                     the configuration is undecided"
                }
                (Singularity::Shoulder, true) => {
                    "the motion meets the shoulder singularity (wrist centre over the waist \
                     axis), where the configuration is undecided"
                }
            },
            ConfigChange { jumps, .. } if jumps.is_empty() => {
                "the motion needs configuration \"{to}\" but the arm is in \"{from}\"; \
                 a Cartesian motion cannot change configuration"
            }
            ConfigChange { .. } => {
                "the motion needs configuration \"{to}\" but the arm is in \"{from}\"; \
                 a Cartesian motion cannot change configuration, and keeping it would turn \
                 {jumps:deg} at once"
            }
            TooFast { .. } => {
                "joint {joint} would move at a peak of {value:deg}/s, over its limit of \
                 {limit:deg}/s; the move must last at least {minDuration} s"
            }
            Collision { .. } => {
                "self-collision: {a} and {b} would overlap (surface distance {distance:mm} mm)"
            }
            InvalidProgram { problem, .. } => match problem {
                ProgramProblem::NotJson => "invalid program: not JSON ({detail})",
                ProgramProblem::WrongType => "invalid program: {path} must be of type {detail}",
                ProgramProblem::Missing => "invalid program: {path} is missing",
                ProgramProblem::UnknownField => {
                    "invalid program: {path} has an unknown field \"{detail}\""
                }
                ProgramProblem::BadFormat => {
                    "invalid program: format is \"{detail}\", not \"puma-pendant-program\""
                }
                ProgramProblem::BadVersion => {
                    "invalid program: version {value} is not known; this pendant reads version {limit}"
                }
                ProgramProblem::BadName => {
                    "invalid program: {path}, the point name \"{detail}\", must have 1 to {limit} characters"
                }
                ProgramProblem::DuplicateName => {
                    "invalid program: two points are called \"{detail}\" ({path})"
                }
                ProgramProblem::UnknownPoint => {
                    "invalid program: {path} names \"{detail}\", which is not a point of the program"
                }
                ProgramProblem::UnknownMoveType => {
                    "invalid program: {path} is \"{detail}\"; a move is MoveJ, MoveL or Wait"
                }
                ProgramProblem::BadDuration => {
                    "invalid program: {path} is {value} s; a duration must be positive and at most {limit} s"
                }
                ProgramProblem::TooMany => {
                    "invalid program: {path} has {value} entries, more than the {limit} allowed"
                }
                ProgramProblem::NoMoves => "invalid program: it has no moves",
                ProgramProblem::NotUnicode => {
                    "invalid program: {path} (\"{detail}\") is not valid Unicode text: it holds a lone surrogate"
                }
                ProgramProblem::BadJoints => {
                    "invalid program: {path} is {value}; a joint angle must be a finite number of at most {limit} rad"
                }
            },
        }
    }

    /// The error's data as `(name, value)` pairs, names in camelCase (they
    /// become properties of a JS `Error`). Codes (`problem`, `reason`) are
    /// [`Field::Text`]; every variant reports all of its fields.
    pub fn fields(&self) -> Vec<(&'static str, Field)> {
        use Field::{Int, List, Num, Text};
        use KinematicsError::*;
        let text = |s: &str| Text(s.to_owned());
        match self {
            WrongLength {
                what,
                expected,
                length,
            } => vec![
                ("what", text(what)),
                ("expected", Int(*expected)),
                ("length", Int(*length)),
            ],
            NotFinite { what, index, value } => vec![
                ("what", text(what)),
                ("index", Int(*index)),
                ("value", Num(*value)),
            ],
            OutOfRange {
                what,
                index,
                value,
                limit,
            } => vec![
                ("what", text(what)),
                ("index", Int(*index)),
                ("value", Num(*value)),
                ("limit", Num(*limit)),
            ],
            OutOfLimits {
                joint,
                value,
                min,
                max,
                current,
            } => {
                let mut fields = vec![
                    ("joint", Int(*joint)),
                    ("value", Num(*value)),
                    ("min", Num(*min)),
                    ("max", Num(*max)),
                ];
                fields.extend(current.map(|c| ("current", Num(c))));
                fields
            }
            Unreachable { reason, by } => {
                vec![("reason", text(reason.code())), ("by", Num(*by))]
            }
            NoSuchConfiguration { config } => vec![("config", text(config))],
            BadConfiguration { given } | BadRpyOrder { given } => vec![("given", text(given))],
            InvalidModel {
                field,
                problem,
                value,
                limit,
            } => vec![
                ("field", text(field)),
                ("problem", text(problem.code())),
                ("value", Num(*value)),
                ("limit", Num(*limit)),
            ],
            UnsupportedGeometry {
                parameter,
                problem,
                value,
                required,
            } => vec![
                ("parameter", text(parameter)),
                ("problem", text(problem.code())),
                ("value", Num(*value)),
                ("required", Num(*required)),
            ],
            InvalidTime {
                problem,
                index,
                value,
                limit,
            } => vec![
                ("problem", text(problem.code())),
                ("index", Int(*index)),
                ("value", Num(*value)),
                ("limit", Num(*limit)),
            ],
            NotATransform {
                problem,
                index,
                value,
                limit,
            } => vec![
                ("problem", text(problem.code())),
                ("index", Int(*index)),
                ("value", Num(*value)),
                ("limit", Num(*limit)),
            ],
            UnknownPose { name, known } => {
                vec![("pose", text(name)), ("known", List(known.clone()))]
            }
            UnknownModel { name, known } => {
                vec![("model", text(name)), ("known", List(known.clone()))]
            }
            NotSolved { seeds } => vec![("seeds", Int(*seeds))],
            Json { message } => vec![("detail", text(message))],
            BadJointIndex { index, dof } => vec![("index", Int(*index)), ("dof", Int(*dof))],
            BadJogFrame { given } => vec![("given", text(given))],
            Singular {
                singularity,
                joint,
                jumps,
            } => vec![
                ("singularity", text(singularity.code())),
                ("joint", Int(*joint)),
                ("jumps", Field::Jumps(jumps.clone())),
            ],
            ConfigChange {
                from,
                to,
                joint,
                jumps,
            } => vec![
                ("from", text(from)),
                ("to", text(to)),
                ("joint", Int(*joint)),
                ("jumps", Field::Jumps(jumps.clone())),
            ],
            TooFast {
                joint,
                value,
                limit,
                min_duration,
            } => vec![
                ("joint", Int(*joint)),
                ("value", Num(*value)),
                ("limit", Num(*limit)),
                ("minDuration", Num(*min_duration)),
            ],
            Collision { a, b, distance } => vec![
                ("a", text(a.name())),
                ("b", text(b.name())),
                ("distance", Num(*distance)),
            ],
            InvalidProgram {
                path,
                problem,
                detail,
                value,
                limit,
            } => vec![
                ("path", text(path)),
                ("problem", text(problem.code())),
                ("detail", text(detail)),
                ("value", Num(*value)),
                ("limit", Num(*limit)),
            ],
        }
    }
}

impl fmt::Display for KinematicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&render(self.template(), &self.fields()))
    }
}

impl std::error::Error for KinematicsError {}

/// Fills `template`'s placeholders with `fields`. The JS side implements the
/// same function, so the grammar below is exact.
///
/// # Grammar
///
/// A placeholder is `{name}` or `{name:unit}`, `name` an ASCII letter
/// followed by ASCII letters or digits, naming a field of the error. It is
/// replaced by the field's value:
///
/// | placeholder | field | text |
/// |---|---|---|
/// | `{name}` | [`Field::Num`] | the shortest text that reads back as the same number, as JS `String(x)` writes it (`0.1`, `1e-7`, `1e+21`, `NaN`, `Infinity`, `-Infinity`; `-0` as `0`) |
/// | `{name}` | [`Field::Int`] | decimal digits |
/// | `{name}` | [`Field::Text`] | the text |
/// | `{name}` | [`Field::List`] | the items joined with `", "` |
/// | `{name}` or `{name:unit}` | [`Field::Jumps`] | each jump as `joint J by B`, `B` its `by` as a number with that unit, joined with `", "` |
/// | `{name:deg}` | [`Field::Num`], rad | `x * 180 / π` (evaluated left to right in f64, as JS `x * 180 / Math.PI`) with 2 decimals, then `°` |
/// | `{name:rad}` | [`Field::Num`], rad | `x` with 4 decimals |
/// | `{name:mm}` | [`Field::Num`], m | `x * 1000` with 1 decimal |
///
/// "With n decimals" is JS `Number.prototype.toFixed(n)`: the decimal nearest
/// the exact binary value, a tie rounded away from zero, a `-` for any
/// negative value (so `-0.001` gives `-0.00`), and `String(x)` for NaN,
/// infinities and magnitudes of 1e21 or more. A unit on a field that is not
/// a number (or jumps) is ignored. Anything else — a `{` that does not start a
/// placeholder, an unknown field name or unit — is copied as it stands, and
/// scanning resumes just after that `{` (so `{{n}}` gives `{42}` for n = 42).
pub fn render(template: &str, fields: &[(&str, Field)]) -> String {
    let mut out = String::with_capacity(template.len() + 16);
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        match placeholder(after).and_then(|(name, unit, len)| {
            let (_, field) = fields.iter().find(|(n, _)| *n == name)?;
            Some((field_text(field, unit)?, len))
        }) {
            Some((text, len)) => {
                out.push_str(&text);
                rest = &after[len + 1..];
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// The placeholder names a template uses, in order (for tests and
/// catalogues): every `{name}` or `{name:unit}` that [`render`] would fill
/// given a field of that name.
pub fn placeholders(template: &str) -> Vec<&str> {
    let mut names = Vec::new();
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        let after = &rest[open + 1..];
        match placeholder(after) {
            Some((name, _, len)) => {
                names.push(name);
                rest = &after[len + 1..];
            }
            None => rest = after,
        }
    }
    names
}

/// A unit a placeholder may carry.
#[derive(Clone, Copy)]
enum Unit {
    Plain,
    Deg,
    Rad,
    Mm,
}

/// Parses `name}` or `name:unit}` at the start of `s` (just after a `{`):
/// the name, the unit and the length up to, not including, the `}`.
fn placeholder(s: &str) -> Option<(&str, Unit, usize)> {
    let close = s.find('}')?;
    let inner = &s[..close];
    let (name, unit) = match inner.split_once(':') {
        Some((name, "deg")) => (name, Unit::Deg),
        Some((name, "rad")) => (name, Unit::Rad),
        Some((name, "mm")) => (name, Unit::Mm),
        Some(_) => return None,
        None => (inner, Unit::Plain),
    };
    let mut chars = name.chars();
    let first_ok = chars.next().is_some_and(|c| c.is_ascii_alphabetic());
    (first_ok && chars.all(|c| c.is_ascii_alphanumeric())).then_some((name, unit, close))
}

fn field_text(field: &Field, unit: Unit) -> Option<String> {
    Some(match (field, unit) {
        (Field::Num(x), Unit::Plain) => js_number(*x),
        (Field::Num(x), Unit::Deg) => to_fixed(*x * 180.0 / std::f64::consts::PI, 2) + "°",
        (Field::Num(x), Unit::Rad) => to_fixed(*x, 4),
        (Field::Num(x), Unit::Mm) => to_fixed(*x * 1000.0, 1),
        (Field::Int(i), _) => i.to_string(),
        (Field::Text(s), _) => s.clone(),
        (Field::List(items), _) => items.join(", "),
        (Field::Jumps(jumps), unit) => jumps
            .iter()
            .map(|j| {
                let by = field_text(&Field::Num(j.by), unit).unwrap_or_default();
                format!("joint {} by {by}", j.joint)
            })
            .collect::<Vec<_>>()
            .join(", "),
    })
}

/// `x` as JS `String(x)` writes it (ECMAScript Number::toString): the
/// shortest round-trip digits, plain for decimal exponents −7 < e < 21,
/// otherwise as `d.ddde±n`.
pub fn js_number(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "Infinity" } else { "-Infinity" }.into();
    }
    let sign = if x < 0.0 { "-" } else { "" };
    // Shortest round-trip digits d.ddd and exponent: "1.2345e3", "5e-324".
    let sci = format!("{:e}", x.abs());
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let digits: String = mantissa.chars().filter(|c| *c != '.').collect();
    let k = digits.len() as i64;
    // x = 0.digits × 10^n.
    let n = exp.parse::<i64>().unwrap_or(0) + 1;
    let body = if k <= n && n <= 21 {
        digits + &"0".repeat((n - k) as usize)
    } else if 0 < n && n <= 21 {
        let (int, frac) = digits.split_at(n as usize);
        format!("{int}.{frac}")
    } else if -6 < n && n <= 0 {
        format!("0.{}{digits}", "0".repeat((-n) as usize))
    } else {
        let e = n - 1;
        let e_sign = if e < 0 { '-' } else { '+' };
        let (first, more) = digits.split_at(1);
        let dot = if more.is_empty() { "" } else { "." };
        format!("{first}{dot}{more}e{e_sign}{}", e.abs())
    };
    format!("{sign}{body}")
}

/// `x` with `decimals` digits after the point, as JS `x.toFixed(decimals)`:
/// the nearest decimal to the exact binary value, ties away from zero.
pub fn to_fixed(x: f64, decimals: usize) -> String {
    if !x.is_finite() || x.abs() >= 1e21 {
        return js_number(x);
    }
    // Every double's exact decimal expansion has at most 1074 fractional
    // digits, so this is exact and the rounding below sees the true digits.
    let exact = format!("{:.1100}", x.abs());
    let (int, frac) = exact.split_once('.').unwrap_or((&exact, ""));
    let frac = frac.as_bytes();
    let mut digits: Vec<u8> = int
        .bytes()
        .chain(frac[..decimals].iter().copied())
        .collect();
    if frac[decimals] >= b'5' {
        // Round up: carry through the nines.
        let mut i = digits.len();
        loop {
            if i == 0 {
                digits.insert(0, b'1');
                break;
            }
            i -= 1;
            if digits[i] == b'9' {
                digits[i] = b'0';
            } else {
                digits[i] += 1;
                break;
            }
        }
    }
    let split = digits.len() - decimals;
    let mut out = String::with_capacity(digits.len() + 2);
    if x < 0.0 {
        out.push('-');
    }
    out.push_str(std::str::from_utf8(&digits[..split]).unwrap_or("0"));
    if decimals > 0 {
        out.push('.');
        out.push_str(std::str::from_utf8(&digits[split..]).unwrap_or("0"));
    }
    out
}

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_examples_have_every_kind_and_finished_messages() {
        let all = KinematicsError::examples();
        let mut kinds: Vec<&str> = all.iter().map(KinematicsError::kind).collect();
        kinds.sort_unstable();
        kinds.dedup();
        assert_eq!(
            kinds.len(),
            KinematicsError::KINDS,
            "one of each kind: {kinds:?}"
        );
        for e in &all {
            let text = e.to_string();
            assert!(
                !text.contains('{') && !text.contains('}'),
                "{}: {text}",
                e.kind()
            );
        }
    }

    #[test]
    fn js_number_matches_ecmascript() {
        // Expected strings are what V8's String(x) gives.
        let cases: &[(f64, &str)] = &[
            (0.0, "0"),
            (-0.0, "0"),
            (1.0, "1"),
            (-2.5, "-2.5"),
            (0.1, "0.1"),
            (0.1 + 0.2, "0.30000000000000004"),
            (123456789.0, "123456789"),
            (1e21, "1e+21"),
            (1.5e21, "1.5e+21"),
            (1e20, "100000000000000000000"),
            (123e18, "123000000000000000000"),
            (1e-6, "0.000001"),
            (1.5e-6, "0.0000015"),
            (1e-7, "1e-7"),
            (-1.25e-7, "-1.25e-7"),
            (5e-324, "5e-324"),
            (f64::MAX, "1.7976931348623157e+308"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "Infinity"),
            (f64::NEG_INFINITY, "-Infinity"),
            (std::f64::consts::PI, "3.141592653589793"),
            (1000000.0, "1000000"),
        ];
        for &(x, s) in cases {
            assert_eq!(js_number(x), s, "{x:e}");
        }
    }

    #[test]
    fn to_fixed_matches_ecmascript() {
        let cases: &[(f64, usize, &str)] = &[
            (0.125, 2, "0.13"), // an exact tie: away from zero
            (-0.125, 2, "-0.13"),
            (0.375, 2, "0.38"),
            (1.005, 2, "1.00"), // 1.00499999999999989…
            (2.5, 0, "3"),
            (-2.5, 0, "-3"),
            (9.995, 2, "9.99"), // 9.99499999999999921…
            (9.9951, 2, "10.00"),
            (99.96, 1, "100.0"),
            (-0.001, 2, "-0.00"),
            (-0.0, 2, "0.00"),
            (0.0, 4, "0.0000"),
            (57.29577951308232, 2, "57.30"),
            (5e-324, 4, "0.0000"),
            (1e21, 2, "1e+21"),
            (f64::NAN, 2, "NaN"),
            (f64::NEG_INFINITY, 1, "-Infinity"),
        ];
        for &(x, d, s) in cases {
            assert_eq!(to_fixed(x, d), s, "{x:e} to {d}");
        }
    }
}
