//! The JavaScript face of the PUMA560 pendant: a thin wasm-bindgen adapter.
//!
//! It converts types and errors and does no kinematics: every number comes
//! from `puma-kinematics`, every pixel from `puma-view`. Names follow the
//! Robotics Toolbox (`fkine`, `ikine`, `jtraj`, `ctraj`, `jacob0`, …), so a
//! student can read the toolbox's documentation alongside.
//!
//! Conventions at the boundary: matrices are row-major `Float64Array`s
//! (4×4 → 16 numbers, 6×6 → 36), sequences of vectors are flattened
//! (n joint vectors → n×6 numbers), angles are radians, lengths metres.
//! Any bad input throws a JS `Error` whose message says what is wrong; its
//! `kind` property names the error variant (`"OutOfLimits"`, …).

mod convert;
mod model;
mod orientation;
mod program;
mod robot;
mod traj;
mod viewer;

pub use orientation::{eul2tr, rpy2tr, tr2eul, tr2rpy, xyz_rpy2tr};
pub use robot::Robot;
pub use traj::{colon, ctraj, jtraj, time_vector, trapezoidal};
pub use viewer::Viewer;

use wasm_bindgen::prelude::*;

/// Builds one of the module's errors (`kind`, a message template, flat
/// `[name, value, …]` fields), for the class guards in `js/puma560.js`.
#[wasm_bindgen(js_name = __makeError, skip_typescript)]
pub fn make_error(kind: JsValue, template: JsValue, pairs: JsValue) -> JsValue {
    convert::raw_error(&kind, &template, &pairs)
}

/// A program's JSON text as `planProgram` reads it (`js/boundary.js`'s
/// bounded `programText`), or `undefined` when it has none (too long, a
/// cycle, a throwing getter): for `js/script.js`, which writes its script
/// from exactly the text `planProgram` checked.
#[wasm_bindgen(js_name = __programText, skip_typescript)]
pub fn program_text(value: JsValue) -> JsValue {
    program::program_text(&value)
}

/// Installs the panic hook, so that a panic (a bug) is printed to the
/// console with its message instead of an opaque "unreachable".
/// Calling it again installs the same hook again; `set_once` would guard
/// that with a `std::sync::Once`, which costs the module ~0.5 KB.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(console_error_panic_hook::hook));
}

/// The version of this module (the crate version).
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_owned()
}

/// One `Error` of every kind the kinematics throw, and of every `problem`, `reason` and
/// `singularity` code, exactly as the module throws them: the error schema as data, from its one
/// definition in the core (`KinematicsError::examples`), for a page's message catalogue to be
/// tested against.
#[wasm_bindgen(js_name = errorExamples, unchecked_return_type = "KinematicsError[]")]
pub fn error_examples() -> js_sys::Array {
    puma_kinematics::KinematicsError::examples()
        .into_iter()
        .map(convert::js_err)
        .collect()
}

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
/** A joint vector (robot.dof numbers: rad, or m for a prismatic joint) or any list of numbers. */
export type Numbers = Float64Array | number[];
/** A named pose. */
export interface NamedPose { name: string; description: string; q: Float64Array; }
/** One row of the DH table (modified or standard, see Robot.convention). */
export interface DhRow { kind?: "prismatic"; name?: string; alpha: number; a: number; d?: number; theta?: number; offset: number; qlim: [number, number]; flip?: true; }
/** One joint of Robot.joints(): its name, kind, limits and their unit. */
export interface JointInfo { name: string; kind: "revolute" | "prismatic"; qlim: [number, number]; unit: "rad" | "m"; }
/** A joint that clamping moved onto a limit (joint is 1-based). */
export interface ClampedJoint { joint: number; bound: "min" | "max"; limit: number; }
/** Result of Robot.clamp. */
export interface ClampResult { q: Float64Array; clamped: ClampedJoint[]; }
/** Distances from the three singularities and whether each is near. */
export interface Singularities {
  wrist: number; elbow: number; shoulder: number;
  nearWrist: boolean; nearElbow: boolean; nearShoulder: boolean;
}
/** A Cartesian trajectory: n poses flattened n×16, velocity/acceleration n×6 (v, ω). */
export interface CartesianTrajectory { n: number; t: Float64Array; T: Float64Array; s: Float64Array; velocity: Float64Array; acceleration: Float64Array; }
/** One inverse-kinematics solution: toolbox letters (shoulder l/r, elbow u/d, wrist n/f, e.g. "lun"; null for a numeric solution, whose arm has no configurations), whether every joint is within its limits, whether it is at the wrist singularity (q5 ≈ 0, only q4 + q6 determined), and the joint vector (rad, or m). */
export interface IkSolution { config: string | null; withinLimits: boolean; wristSingular: boolean; q: Float64Array; }
/** A joint-space trajectory: n samples at times t (s); q, qd, qdd flattened n×dof (rad, rad/s, rad/s², or m for a prismatic joint). */
export interface JointTrajectory { n: number; t: Float64Array; q: Float64Array; qd: Float64Array; qdd: Float64Array; }
/** Every error the module throws: `kind` names it; its data are further fields (SI units). */
export interface KinematicsError extends Error { kind: string; [field: string]: unknown; }
/** A sample of a Cartesian path the arm cannot follow: `error` is the KinematicsError it raised. */
export interface SampleProblem { index: number; t: number; kind: string; error: KinematicsError; }
/** A Cartesian trajectory converted to joint space by inverse kinematics: `problems` lists the first 100 samples it cannot follow, `moreProblems` counts the rest. */
export interface CartesianJointPath { n: number; t: Float64Array; q: Float64Array; qd: Float64Array; qdd: Float64Array; T: Float64Array; config: string | null; problems: SampleProblem[]; moreProblems: number; }
/** Why a jog stopped, or one problem of a program: `kind` names it (as an error's), `joint` is 1-based or null, `message` is English; the error's data are further fields. For a program, `move` is the move's index (null for the program as a whole), `point` the point involved (or null) and `t` the program time (s) at which it happens. */
export interface Problem { kind: string; joint: number | null; message: string; move: number | null; point: string | null; t: number; [field: string]: unknown; }
/** Two bodies of the arm closer than the clearance (Robot.selfCollisions): names ("floor", "pedestal", "link1"…"link12") and the surface distance, m (negative when they overlap). */
export interface Contact { a: string; b: string; distance: number; }
/** The workspace (Robot.workspace): every boundary loop's (r, z) pairs, m, one after the other (outer first), the points per loop, joint 1's plane angle range (rad), the shoulder offset (m) and the world pose (16, row-major) of the frame they are in. */
/** Robot.workspace(): exact for the PUMA family, a sampled reach envelope for any other arm. */
export interface Workspace { kind: "exact" | "sampled"; boundary: Float64Array; loops: number[]; j1: [number, number]; offset: number; frame: Float64Array; samples: number; }
/** Result of Robot.jog. */
export interface JogResult { q: Float64Array; moved: boolean; stoppedBy: Problem | null; target: Float64Array; outsideWorkspace: number; }
export interface JointMoveResult { q: Float64Array; reached: boolean; stoppedBy: Problem | null; }
/** A taught point: name and joint vector (rad, or m; the arm's length). */
export interface ProgramPoint { name: string; q: number[]; }
/** One move: MoveJ/MoveL to a point, or Wait; duration in s. */
export type ProgramMove = { type: "MoveJ" | "MoveL"; to: string; duration: number } | { type: "Wait"; duration: number };
/** A taught program (format "puma-pendant-program", version 1, SI units). */
export interface Program { format: "puma-pendant-program"; version: 1; robot: string; points: ProgramPoint[]; start: string; moves: ProgramMove[]; }
/** Options of planProgram/checkProgram: sample step dt (s, default 0.01), joint speed limits qdmax (rad/s, one per joint). */
export interface PlanOptions { dt?: number; qdmax?: Numbers | null; }
/** A planned program: n samples, q/qd/qdd n×dof, move[k] the move sample k belongs to, ends each move's end time (s). */
export interface ProgramPlan { n: number; t: Float64Array; q: Float64Array; qd: Float64Array; qdd: Float64Array; move: Int32Array; ends: Float64Array; problems: Problem[]; }
/** One ghost arm for Viewer.setGhostArms: joint vector (rad), style, drawn stronger when highlight. */
export interface GhostArmSpec { q: Numbers; style: "goal" | "solution" | "outOfLimits"; highlight?: boolean; }
/** Viewer.armBounds: the drawn arm's bounding box and the canvas size, CSS px. */
export interface ArmBounds { x: number; y: number; width: number; height: number; canvasWidth: number; canvasHeight: number; }
/** What a press on the view grabs (Viewer.grabAt). */
export type Grab = { kind: "axis" | "ring"; axis: 0 | 1 | 2 } | { kind: "tool" } | { kind: "link"; joint: number };
/** What a drag of a grab asks of the arm (Viewer.dragStep): world metres and radians. */
export type DragStep = { kind: "translate"; d: Float64Array } | { kind: "rotate"; r: Float64Array } | { kind: "joint"; joint: number; angle: number };
/** Result of Robot.checkProgram. */
export interface ProgramCheck { ok: boolean; problems: Problem[]; }
"#;
