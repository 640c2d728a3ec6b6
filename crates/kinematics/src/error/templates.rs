//! Each error's kind, English template and fields: what [`super::render`] and the JS side
//! put together.

use super::*;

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
