//! A run starts where the arm is: the approach move.
//!
//! A taught program starts at its start point, but the arm is wherever the
//! student left it. A pendant does not snap it there: it first moves to the
//! start with a joint move, planned and checked like every other move.
//! [`Program::with_approach`] is that program: the arm's pose as a point of
//! its own, and a `MoveJ` from it to the start as move 0, the program's own
//! moves following from index 1.

use crate::error::{check_range, Result};
use crate::joints::{joints_of, Joints};
use crate::program::{Move, Program, TaughtPoint, MAX_MOVE_DURATION};
use crate::traj::MAX_JOINT_VALUE;

/// The approach's peak joint speed without a speed limit, rad/s (about
/// 29°/s: the pace of the pendant's hold-to-jog, 20°/s, a little faster).
pub const APPROACH_SPEED: f64 = 0.5;

/// The shortest approach, s: a small offset is not made in a jerk.
pub const MIN_APPROACH_DURATION: f64 = 0.5;

/// A `MoveJ`'s peak joint speed over its mean speed: the quintic's
/// `s'(1/2) = 15/8` (`s(τ) = 10τ³ − 15τ⁴ + 6τ⁵`).
const QUINTIC_PEAK: f64 = 15.0 / 8.0;

/// The name the arm's pose takes in the approached program: `"here"`, or
/// `"here 2"`, `"here 3"`, … when a point of the program has that name.
fn free_name(program: &Program) -> String {
    let taken = |name: &str| program.points.iter().any(|p| p.name == name);
    let mut name = "here".to_owned();
    let mut k = 2;
    while taken(&name) {
        name = format!("here {k}");
        k += 1;
    }
    name
}

/// Whether `program` has the shape [`Program::with_approach`] gives: its first point is its
/// start, named `"here"` or `"here N"`, and move 0 is a `MoveJ` to another point. Such a
/// program may have one point and one move more than [`crate::MAX_POINTS`] and
/// [`crate::MAX_MOVES`]: a program at the limits must still run from wherever the arm is.
pub(crate) fn has_approach(program: &Program) -> bool {
    let named_here = |name: &str| {
        name == "here"
            || name
                .strip_prefix("here ")
                .is_some_and(|k| !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit()))
    };
    match (program.points.first(), program.moves.first()) {
        (Some(first), Some(Move::MoveJ { to, .. })) => {
            first.name == program.start && named_here(&first.name) && *to != first.name
        }
        _ => false,
    }
}

/// The duration of a `MoveJ` from `from` to `to` (rad) whose fastest joint
/// peaks at its speed: `qdmax[j]` (rad/s) when given, else
/// [`APPROACH_SPEED`]. So `T = max_j 15/8·|Δq_j| / v_j`, rounded up to the
/// next 10 ms (a duration a student can type back), at least
/// [`MIN_APPROACH_DURATION`] and at most [`MAX_MOVE_DURATION`].
#[allow(clippy::manual_clamp)] // deliberately not f64::clamp (see below)
pub fn approach_duration(from: &Joints, to: &Joints, qdmax: Option<&Joints>) -> f64 {
    let speed = |j: usize| {
        qdmax
            .and_then(|v| v.get(j))
            .map_or(APPROACH_SPEED, |v| v.abs())
    };
    let t = (0..from.len().min(to.len()))
        .map(|j| QUINTIC_PEAK * (to[j] - from[j]).abs() / speed(j))
        .fold(0.0, f64::max);
    // A joint with no speed at all (0 rad/s) gets the longest move.
    let t = if t.is_nan() { MAX_MOVE_DURATION } else { t };
    // (max/min, not f64::clamp: its panic message links float formatting into wasm.)
    ((t * 100.0).ceil() / 100.0)
        .max(MIN_APPROACH_DURATION)
        .min(MAX_MOVE_DURATION)
}

impl Program {
    /// The program as run from the arm's pose `from` (rad): `None` when
    /// `from` is exactly the start point's joints (nothing to approach),
    /// else this program with `from` as a new point (named `"here"`, or
    /// `"here 2"`, … if that name is taken) that is the start, and a `MoveJ`
    /// from it to the old start of [`approach_duration`] as move 0. Its
    /// other moves keep their order, from index 1.
    ///
    /// # Errors
    /// [`crate::KinematicsError::InvalidProgram`] for a program that is not valid
    /// ([`Program::validate`]); `WrongLength` unless `from` has the start point's length, `NotFinite`;
    /// `NotFinite`/`OutOfRange` for `qdmax`.
    pub fn with_approach(&self, from: &[f64], qdmax: Option<&Joints>) -> Result<Option<Program>> {
        self.validate()?;
        let start = self.point(&self.start).expect("validated").q;
        let from = joints_of("joint vector q", from, start.len())?;
        if let Some(v) = qdmax {
            joints_of("joint speed limits qdmax", v, start.len())?;
            check_range("joint speed limits qdmax", v, MAX_JOINT_VALUE)?;
        }
        if from == start {
            return Ok(None);
        }
        let here = free_name(self);
        let mut points = Vec::with_capacity(self.points.len() + 1);
        points.push(TaughtPoint {
            name: here.clone(),
            q: from,
        });
        points.extend(self.points.iter().cloned());
        let mut moves = Vec::with_capacity(self.moves.len() + 1);
        moves.push(Move::MoveJ {
            to: self.start.clone(),
            duration: approach_duration(&from, &start, qdmax),
        });
        moves.extend(self.moves.iter().cloned());
        Ok(Some(Program::new(&self.robot, points, &here, moves)))
    }
}
