//! Taught programs: named joint-space points and the moves between them, as
//! data with its JSON form (`format: "puma-pendant-program"`, version 1, SI
//! units), and the checks that make a program well formed. Planning and
//! checking a program's motion is in `plan.rs`.

use serde::{Deserialize, Serialize};

use crate::error::{KinematicsError, ProgramProblem, Result};
use crate::joints::Joints;
use crate::robot::MAX_JOINT_ANGLE;
use crate::traj::MIN_DURATION;

/// The value of a program's `format` field.
pub const PROGRAM_FORMAT: &str = "puma-pendant-program";
/// The program format version this crate reads and writes.
pub const PROGRAM_VERSION: u32 = 1;
/// The most points a program may have. With [`MAX_MOVES`], what a phone can
/// read, check and list without the page stalling: the page validates a
/// program it is given (link, host, storage) on its own thread, and that
/// grows with points × moves (README "Taught programs" has the figures).
pub const MAX_POINTS: usize = 100;
/// The most moves a program may have (see [`MAX_POINTS`]).
pub const MAX_MOVES: usize = 1000;
/// The longest point name, in characters.
pub const MAX_NAME: usize = 64;
/// The longest duration of one move, s (one hour).
pub const MAX_MOVE_DURATION: f64 = 3600.0;

/// A taught point: a name and a joint vector.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaughtPoint {
    /// The point's name, 1 to [`MAX_NAME`] characters, unique in its program
    /// (`"P1"`, `"qA"`).
    pub name: String,
    /// Joint vector, rad.
    pub q: Joints,
}

/// One move of a program.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", deny_unknown_fields)]
pub enum Move {
    /// A joint-space move to a point: the quintic `jtraj` from where the
    /// previous move ended, zero velocity at both ends.
    MoveJ {
        /// The point's name.
        to: String,
        /// Duration, s.
        duration: f64,
    },
    /// A straight line of the tool point with the orientation slerped, on a
    /// trapezoidal time scaling (the toolbox's `ctraj`), solved on the
    /// configuration the move starts in.
    MoveL {
        /// The point's name.
        to: String,
        /// Duration, s.
        duration: f64,
    },
    /// Stay where the previous move ended.
    Wait {
        /// Duration, s.
        duration: f64,
    },
}

impl Move {
    /// The move's duration, s.
    pub fn duration(&self) -> f64 {
        match self {
            Move::MoveJ { duration, .. }
            | Move::MoveL { duration, .. }
            | Move::Wait { duration } => *duration,
        }
    }

    /// The point the move goes to (`None` for a wait).
    pub fn target(&self) -> Option<&str> {
        match self {
            Move::MoveJ { to, .. } | Move::MoveL { to, .. } => Some(to),
            Move::Wait { .. } => None,
        }
    }
}

/// A taught program. Its JSON form is the struct's (serde):
///
/// ```json
/// { "format": "puma-pendant-program", "version": 1, "robot": "puma560",
///   "points": [ { "name": "P1", "q": [0, 0, 0, 0, 0, 0] } ],
///   "start": "P1",
///   "moves": [ { "type": "Wait", "duration": 0.5 } ] }
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Program {
    /// Always [`PROGRAM_FORMAT`].
    pub format: String,
    /// Always [`PROGRAM_VERSION`].
    pub version: u32,
    /// The name of the robot the program was taught on (informational).
    pub robot: String,
    /// The taught points.
    pub points: Vec<TaughtPoint>,
    /// The name of the point the program starts at.
    pub start: String,
    /// The moves, in order.
    pub moves: Vec<Move>,
}

fn invalid(
    path: String,
    problem: ProgramProblem,
    detail: &str,
    value: f64,
    limit: f64,
) -> KinematicsError {
    KinematicsError::InvalidProgram {
        path,
        problem,
        detail: detail.to_owned(),
        value,
        limit,
    }
}

impl Program {
    /// A program of the current format with these points, start and moves.
    pub fn new(robot: &str, points: Vec<TaughtPoint>, start: &str, moves: Vec<Move>) -> Self {
        Self {
            format: PROGRAM_FORMAT.to_owned(),
            version: PROGRAM_VERSION,
            robot: robot.to_owned(),
            points,
            start: start.to_owned(),
            moves,
        }
    }

    /// Reads a program from its JSON text and checks it ([`Program::problems`]).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidProgram`]: `NotJson` when serde cannot read
    /// the text as a program (its message in `detail`), else the first of
    /// [`Program::problems`].
    #[cfg(feature = "json")]
    pub fn from_json(text: &str) -> Result<Self> {
        let program: Program = serde_json::from_str(text).map_err(|e| {
            invalid(
                String::new(),
                ProgramProblem::NotJson,
                &e.to_string(),
                0.0,
                0.0,
            )
        })?;
        program.validate()?;
        Ok(program)
    }

    /// The program as JSON text.
    #[cfg(feature = "json")]
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a program serialises")
    }

    /// The first of [`Program::problems`], if any.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidProgram`].
    pub fn validate(&self) -> Result<()> {
        match self.problems().into_iter().next() {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// Everything that makes the program ill-formed, each an
    /// [`KinematicsError::InvalidProgram`] with its path: the format and
    /// version, the number of points and moves (at most [`MAX_POINTS`] and
    /// [`MAX_MOVES`], one more of each for the approach
    /// [`Program::with_approach`] adds), point names (1 to
    /// [`MAX_NAME`] characters, unique) and joint values (finite, at most
    /// [`MAX_JOINT_ANGLE`] in magnitude), `start`
    /// and each move's `to` naming a point, and each duration positive (at
    /// least [`MIN_DURATION`]) and at most [`MAX_MOVE_DURATION`].
    pub fn problems(&self) -> Vec<KinematicsError> {
        use ProgramProblem as P;
        let mut out = Vec::new();
        if self.format != PROGRAM_FORMAT {
            out.push(invalid(
                "format".into(),
                P::BadFormat,
                &self.format,
                0.0,
                0.0,
            ));
        }
        if self.version != PROGRAM_VERSION {
            let v = f64::from(self.version);
            out.push(invalid(
                "version".into(),
                P::BadVersion,
                "",
                v,
                f64::from(PROGRAM_VERSION),
            ));
        }
        // the approach Program::with_approach adds does not count against the limits
        let room = usize::from(crate::approach::has_approach(self));
        if self.points.len() > MAX_POINTS + room {
            let n = self.points.len() as f64;
            out.push(invalid(
                "points".into(),
                P::TooMany,
                "",
                n,
                MAX_POINTS as f64,
            ));
            return out;
        }
        if self.moves.len() > MAX_MOVES + room {
            let n = self.moves.len() as f64;
            out.push(invalid("moves".into(), P::TooMany, "", n, MAX_MOVES as f64));
            return out;
        }
        for (i, p) in self.points.iter().enumerate() {
            let chars = p.name.chars().count();
            if chars == 0 || chars > MAX_NAME {
                let path = format!("points[{i}].name");
                out.push(invalid(
                    path,
                    P::BadName,
                    &p.name,
                    chars as f64,
                    MAX_NAME as f64,
                ));
            } else if self.points[..i].iter().any(|o| o.name == p.name) {
                out.push(invalid(
                    format!("points[{i}].name"),
                    P::DuplicateName,
                    &p.name,
                    0.0,
                    0.0,
                ));
            }
            // NaN is outside every range: named "notFinite" apart from too large.
            let ok = |v: &f64| (-MAX_JOINT_ANGLE..=MAX_JOINT_ANGLE).contains(v);
            if let Some(j) = p.q.iter().position(|v| !ok(v)) {
                let path = format!("points[{i}].q[{j}]");
                let what = if p.q[j].is_finite() {
                    "tooLarge"
                } else {
                    "notFinite"
                };
                out.push(invalid(path, P::BadJoints, what, p.q[j], MAX_JOINT_ANGLE));
            }
        }
        if self.point(&self.start).is_none() {
            out.push(invalid(
                "start".into(),
                P::UnknownPoint,
                &self.start,
                0.0,
                0.0,
            ));
        }
        if self.moves.is_empty() {
            out.push(invalid("moves".into(), P::NoMoves, "", 0.0, 0.0));
        }
        for (i, m) in self.moves.iter().enumerate() {
            if let Some(to) = m.target() {
                if self.point(to).is_none() {
                    out.push(invalid(
                        format!("moves[{i}].to"),
                        P::UnknownPoint,
                        to,
                        0.0,
                        0.0,
                    ));
                }
            }
            let d = m.duration();
            // NaN is outside the range too.
            if !(MIN_DURATION..=MAX_MOVE_DURATION).contains(&d) {
                let path = format!("moves[{i}].duration");
                out.push(invalid(path, P::BadDuration, "", d, MAX_MOVE_DURATION));
            }
        }
        out
    }

    /// The point called `name`.
    pub fn point(&self, name: &str) -> Option<&TaughtPoint> {
        self.points.iter().find(|p| p.name == name)
    }
}
