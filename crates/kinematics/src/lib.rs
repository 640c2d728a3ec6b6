//! Kinematics of the PUMA560 as the paper *Study on the Simulation of PUMA560
//! Robot Motion Based on MATLAB* (2010) models it, with the Robotics
//! Toolbox's names and semantics.
//!
//! * [`Robot`]: the arm as data — modified or standard DH [`Link`]s, joint
//!   limits and offsets, base and tool transforms, named poses, JSON.
//!   [`Robot::puma560`] is the paper's Table 1 with the joint limits we use.
//! * Forward kinematics ([`Robot::fkine`], [`Robot::fkine_all`],
//!   [`Robot::link_transform`]), paper equations (1)–(3).
//! * Closed-form inverse kinematics ([`Robot::ikine`]), all eight
//!   configurations, paper section 2.3.
//! * [`Robot::jacob0`], [`Robot::manipulability`], [`Robot::singularities`].
//! * Trajectories: [`jtraj`], [`trapezoidal`], [`ctraj`], [`Robot::ctraj_joint`].
//! * Teach pendant: [`Robot::jog`] (an exact Cartesian step on the arm's own
//!   configuration), taught [`Program`]s, [`Robot::plan_program`] and
//!   [`Robot::check_program`].
//! * [`Robot::workspace`]: the region the wrist centre reaches within the
//!   limits, its boundary and [`Workspace::distance_outside`].
//! * Orientation conversions: [`tr2rpy`], [`rpy2tr`], [`xyz_rpy2tr`], [`tr2eul`], [`eul2tr`].
//!
//! Units are SI (metres, radians, seconds) throughout; matrices are
//! `nalgebra::Matrix4<f64>` homogeneous transforms.
//!
//! # Example: the paper's step 3, the pose TB
//!
//! ```
//! use puma_kinematics::Robot;
//!
//! let robot = Robot::puma560();
//! let qb = robot.named("qB")?; // [π/2, 0, −π/2, 0, 0, 0]
//! let tb = robot.fkine(&qb)?;
//! // TB = [[0, 1, 0, −0.1491], [0, 0, 1, 0.8649], [1, 0, 0, −0.0203], [0, 0, 0, 1]]
//! let expected = [
//!     [0.0, 1.0, 0.0, -0.1491],
//!     [0.0, 0.0, 1.0, 0.8649],
//!     [1.0, 0.0, 0.0, -0.0203],
//!     [0.0, 0.0, 0.0, 1.0],
//! ];
//! for r in 0..4 {
//!     for c in 0..4 {
//!         assert!((tb[(r, c)] - expected[r][c]).abs() < 1e-12);
//!     }
//! }
//! // Step 4: inverse kinematics of TB gives back qB among its solutions.
//! let solutions = robot.ikine(&tb, &qb)?;
//! assert!(solutions[0].within_limits);
//! assert!(solutions[0].q.iter().zip(&qb).all(|(a, b)| (a - b).abs() < 1e-9));
//! # Ok::<(), puma_kinematics::KinematicsError>(())
//! ```

mod approach;
mod chain;
pub mod collision;
mod error;
pub mod fk;
pub mod ik;
pub mod jacobian;
pub mod jog;
mod joint_move;
mod joints;
mod math;
mod models;
mod numeric_ik;
pub mod orientation;
pub mod plan;
pub mod presets;
pub mod program;
mod reach;
mod robot;
pub mod traj;
mod transform;
pub mod workspace;

pub use approach::{approach_duration, APPROACH_SPEED, MIN_APPROACH_DURATION};
pub use chain::Chain;
pub use collision::{Body, BodySizes, Contact};
pub use error::{
    check_finite, js_number, placeholders, render, to_fixed, Field, GeometryProblem, Jump,
    KinematicsError, ModelProblem, ProgramProblem, Result, Singularity, TimeProblem,
    TransformProblem, UnreachableReason,
};
pub use ik::{Configuration, Elbow, IkSolution, Shoulder, Wrist};
pub use jacobian::Singularities;
pub use jog::{Jog, JogFrame, Step, MAX_JOG_STEP};
pub use joint_move::{JointMove, CONTACT_TOLERANCE};
pub use joints::{Joints, PerJoint, MAX_LINKS};
pub use models::{bundled_model_json, bundled_models, unknown_model};
pub use numeric_ik::{NumericIk, IK_TOLERANCE};
pub use orientation::{eul2tr, noa, pose_distance, rpy2tr, tr2eul, tr2rpy, xyz_rpy2tr, RpyOrder};
pub use plan::{PlanOptions, PlanProblem, ProgramPlan};
pub use program::{
    Move, Program, TaughtPoint, MAX_MOVES, MAX_MOVE_DURATION, MAX_NAME, MAX_POINTS, PROGRAM_FORMAT,
    PROGRAM_VERSION,
};
pub use reach::ReachEnvelope;
pub use robot::{
    DhConvention, IkSolver, JointKind, Link, NamedPose, Robot, RobotModel, MAX_JOINT_ANGLE,
    MAX_JOINT_SPAN, MAX_LENGTH, MAX_LINK_ANGLE, NJOINTS,
};
pub use traj::{
    colon, ctraj, jtraj, time_vector, trapezoidal, CartesianJointPath, CartesianTrajectory,
    JointTrajectory, SampleProblem, Time, MAX_CARTESIAN_JOINT_SAMPLES, MAX_CARTESIAN_SAMPLES,
    MAX_DURATION, MAX_JOINT_VALUE, MAX_PROBLEMS, MAX_RESULT_BYTES, MAX_SAMPLES, MIN_DURATION,
    MIN_STEP,
};
pub use transform::{row_major, transform_from_row_major, MAX_TRANSLATION};
pub use workspace::Workspace;

/// The README's Rust examples, compiled and run as doctests.
#[doc = include_str!("../../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;

/// Re-export of the linear-algebra crate the API is written in.
pub use nalgebra;
