//! Jogging and taught programs: `Robot.configuration`, `Robot.jog`,
//! `Robot.planProgram` and `Robot.checkProgram`.
//!
//! A program arrives as JSON text or as a JS value. Either way
//! `js/boundary.js`'s `programValue` (imported with `catch`) turns it into a
//! fresh plain value — `JSON.parse` of the text, or of `JSON.stringify` of
//! the value — so that no getter, proxy or cycle of the caller's can run
//! while Rust reads it. The value is read here field by field into the
//! core's `Program` (by hand, not serde: see `model.rs`), each shape error an
//! `InvalidProgram` with its path; the core checks the rest.

use js_sys::{Array, Object};
use puma_kinematics::{
    self as core, JogFrame, Joints, KinematicsError, Move, PlanOptions, PlanProblem, Program,
    ProgramProblem, TaughtPoint, MAX_LINKS,
};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::convert::{
    any_joints, array, flat_joints, joints, js_fields, number, numbers, string, IntoJs, JsResult,
    Len,
};
use crate::model::{field, index, join};
use crate::robot::Robot;

#[wasm_bindgen(module = "/js/boundary.js")]
extern "C" {
    #[wasm_bindgen(catch, js_name = programValue)]
    fn program_value(value: &JsValue) -> Result<JsValue, JsValue>;

    #[wasm_bindgen(catch, js_name = programText)]
    fn program_text_js(value: &JsValue) -> Result<JsValue, JsValue>;

    #[wasm_bindgen(catch, js_name = optionsValue)]
    fn options_value(value: &JsValue) -> Result<JsValue, JsValue>;

    #[wasm_bindgen(js_name = planProblem)]
    fn plan_problem(
        move_index: &JsValue,
        point: &JsValue,
        t: f64,
        kind: &str,
        template: &str,
        pairs: &Array,
    ) -> JsValue;

    #[wasm_bindgen(js_name = jogResult)]
    fn jog_result(
        q: &[f64],
        moved: bool,
        stopped_by: &JsValue,
        target: &[f64],
        outside_workspace: f64,
    ) -> JsValue;

    #[wasm_bindgen(js_name = programOut)]
    #[allow(clippy::too_many_arguments)]
    fn program_out(
        format: &str,
        version: u32,
        robot: &str,
        names: &Array,
        q: &[f64],
        start: &str,
        types: &Array,
        tos: &Array,
        durations: &[f64],
    ) -> JsValue;

    #[wasm_bindgen(js_name = jointMoveResult)]
    fn joint_move_result(q: &[f64], reached: bool, stopped_by: &JsValue) -> JsValue;

    #[wasm_bindgen(js_name = programPlan)]
    fn program_plan(
        t: &[f64],
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        moves: &[i32],
        ends: &[f64],
        problems: &Array,
    ) -> JsValue;

    #[wasm_bindgen(js_name = programCheck)]
    fn program_check(problems: &Array) -> JsValue;
}

/// The reader's result: shape errors are the core's `InvalidProgram`.
type Read<T> = Result<T, KinematicsError>;

fn invalid(path: &str, problem: ProgramProblem, detail: &str) -> KinematicsError {
    KinematicsError::InvalidProgram {
        path: path.to_owned(),
        problem,
        detail: detail.to_owned(),
        value: 0.0,
        limit: 0.0,
    }
}

fn object<'a>(value: &'a JsValue, path: &str, allowed: &[&str]) -> Read<&'a Object> {
    if !value.is_object() || Array::is_array(value) {
        return Err(invalid(path, ProgramProblem::WrongType, "object"));
    }
    let obj: &Object = value.unchecked_ref();
    for key in Object::keys(obj).iter() {
        let key = key.as_string().unwrap_or_default();
        if !allowed.contains(&key.as_str()) {
            return Err(invalid(path, ProgramProblem::UnknownField, &key));
        }
    }
    Ok(obj)
}

fn required(obj: &Object, key: &str, path: &str) -> Read<JsValue> {
    field(obj, key).ok_or_else(|| invalid(&join(path, key), ProgramProblem::Missing, ""))
}

/// Field `key` of `obj` read by `read`, which says what type it must be.
fn typed<T>(
    obj: &Object,
    key: &str,
    path: &str,
    expected: &str,
    read: impl FnOnce(&JsValue) -> Option<T>,
) -> Read<T> {
    read(&required(obj, key, path)?)
        .ok_or_else(|| invalid(&join(path, key), ProgramProblem::WrongType, expected))
}

/// A string field, refused when it holds a lone surrogate: Rust would read
/// it as U+FFFD, so that `"\uD800"` and `"\uFFFD"` would name one point.
fn text(obj: &Object, key: &str, path: &str) -> Read<String> {
    let mut well_formed = true;
    let s = typed(obj, key, path, "string", |v| {
        well_formed = crate::convert::well_formed(v);
        v.as_string()
    })?;
    if well_formed {
        Ok(s)
    } else {
        Err(invalid(&join(path, key), ProgramProblem::NotUnicode, &s))
    }
}

fn num(obj: &Object, key: &str, path: &str) -> Read<f64> {
    typed(obj, key, path, "number", JsValue::as_f64)
}

/// The array `obj[key]` of at most `limit` items, else `TooMany` (reported with `limit`); one
/// more is read (the approach `withApproach` adds: the core's [`Program::problems`] decides
/// whether that one may be there) before anything is copied.
fn list(obj: &Object, key: &str, limit: usize) -> Read<Array> {
    let value = required(obj, key, "")?;
    if !Array::is_array(&value) {
        return Err(invalid(key, ProgramProblem::WrongType, "array"));
    }
    let items: Array = value.unchecked_into();
    if items.length() as usize > limit + 1 {
        return Err(KinematicsError::InvalidProgram {
            path: key.to_owned(),
            problem: ProgramProblem::TooMany,
            detail: String::new(),
            value: f64::from(items.length()),
            limit: limit as f64,
        });
    }
    Ok(items)
}

fn point(value: &JsValue, path: &str) -> Read<TaughtPoint> {
    let obj = object(value, path, &["name", "q"])?;
    let q_path = join(path, "q");
    let q = required(obj, "q", path)?;
    let q = q
        .dyn_ref::<Array>()
        .filter(|a| (1..=MAX_LINKS).contains(&(a.length() as usize)))
        .ok_or_else(|| {
            invalid(
                &q_path,
                ProgramProblem::WrongType,
                "array of 1 to 12 numbers",
            )
        })?;
    let mut joints = Joints::filled(q.length() as usize, 0.0);
    for (i, x) in joints.iter_mut().enumerate() {
        *x = q
            .get(i as u32)
            .as_f64()
            .ok_or_else(|| invalid(&index(&q_path, i), ProgramProblem::WrongType, "number"))?;
    }
    Ok(TaughtPoint {
        name: text(obj, "name", path)?,
        q: joints,
    })
}

fn one_move(value: &JsValue, path: &str) -> Read<Move> {
    let obj = object(value, path, &["type", "to", "duration"])?;
    let kind = text(obj, "type", path)?;
    let duration = num(obj, "duration", path)?;
    Ok(match kind.as_str() {
        "MoveJ" => Move::MoveJ {
            to: text(obj, "to", path)?,
            duration,
        },
        "MoveL" => Move::MoveL {
            to: text(obj, "to", path)?,
            duration,
        },
        "Wait" => {
            if field(obj, "to").is_some() {
                return Err(invalid(path, ProgramProblem::UnknownField, "to"));
            }
            Move::Wait { duration }
        }
        _ => {
            return Err(invalid(
                &join(path, "type"),
                ProgramProblem::UnknownMoveType,
                &kind,
            ))
        }
    })
}

/// A program's JSON text as [`read_program`] reads it, or `undefined` when
/// it has none.
pub(crate) fn program_text(value: &JsValue) -> JsValue {
    program_text_js(value).unwrap_or(JsValue::UNDEFINED)
}

/// Reads a program (JSON text or a JS value) into the core's form, checking
/// its shape; its content is the core's to check.
pub(crate) fn read_program(value: &JsValue) -> Read<Program> {
    let value = program_value(value).map_err(|e| {
        let detail = e
            .dyn_ref::<js_sys::Error>()
            .and_then(|e| e.message().as_string())
            .unwrap_or_default();
        invalid("", ProgramProblem::NotJson, &detail)
    })?;
    let obj = object(
        &value,
        "",
        &["format", "version", "robot", "points", "start", "moves"],
    )?;
    let version = num(obj, "version", "")?;
    let mut points = Vec::new();
    for (i, p) in list(obj, "points", core::MAX_POINTS)?.iter().enumerate() {
        points.push(point(&p, &index("points", i))?);
    }
    let mut moves = Vec::new();
    for (i, m) in list(obj, "moves", core::MAX_MOVES)?.iter().enumerate() {
        moves.push(one_move(&m, &index("moves", i))?);
    }
    Ok(Program {
        format: text(obj, "format", "")?,
        // A version that is not a small whole number is no version we know.
        version: if version.fract() == 0.0 && (0.0..=1e6).contains(&version) {
            version as u32
        } else {
            u32::MAX
        },
        robot: text(obj, "robot", "")?,
        points,
        start: text(obj, "start", "")?,
        moves,
    })
}

/// Reads `{dt, qdmax}` (both optional; `dt` default 0.01 s).
fn read_options(value: &JsValue) -> JsResult<PlanOptions> {
    let mut options = PlanOptions::default();
    if value.is_undefined() || value.is_null() {
        return Ok(options);
    }
    // A plain copy of the caller's object: see `program_value`.
    let value = options_value(value)?;
    let obj: &Object = value.unchecked_ref();
    if let Some(dt) = field(obj, "dt") {
        options.dt = number("plan option dt", &dt)?;
    }
    if let Some(v) = field(obj, "qdmax").filter(|v| !v.is_null()) {
        let v = any_joints("joint speed limits qdmax", &v)?;
        // Checked against the arm's length where it is used (plan, check, approach).
        options.qdmax = Joints::from_slice(&v);
    }
    Ok(options)
}

/// A problem or a jog's reason as a plain object: `{move, point, t, kind,
/// joint, message, …fields}` (`joint` null when the error has none).
fn problem_obj(
    move_index: Option<usize>,
    point: Option<&str>,
    t: f64,
    error: &KinematicsError,
) -> JsValue {
    let move_index = move_index.map_or(JsValue::NULL, |m| JsValue::from_f64(m as f64));
    let point = point.map_or(JsValue::NULL, JsValue::from_str);
    plan_problem(
        &move_index,
        &point,
        t,
        error.kind(),
        error.template(),
        &js_fields(error),
    )
}

fn problems_out(problems: &[PlanProblem]) -> Array {
    array(
        problems
            .iter()
            .map(|p| problem_obj(p.move_index, p.point.as_deref(), p.t, &p.error)),
    )
}

#[wasm_bindgen]
impl Robot {
    /// The arm configuration of `q` in toolbox letters (`"lun"` … `"rdf"`):
    /// shoulder left/right, elbow up/down, wrist no-flip/flip; `null` for an arm that is not
    /// of the PUMA family (its geometry defines none).
    #[wasm_bindgen(unchecked_return_type = "string | null")]
    pub fn configuration(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<JsValue> {
        let q = joints("joint vector q", &q, self.core().dof())?;
        Ok(self
            .core()
            .configuration(&q)
            .js()?
            .map_or(JsValue::NULL, |c| JsValue::from(c.to_string())))
    }

    /// Jogs the tool by `delta = [dx, dy, dz, rx, ry, rz]` (m; a rotation
    /// vector, rad) in `frame` (`"world"`: along world axes, turning about
    /// world axes through the tool point; `"tool"`: `T · Trans(d) · Rot(r)`).
    /// The new q is the closed-form IK on q's own configuration, nearest q:
    /// exact. `{q, moved, stoppedBy, target, outsideWorkspace}`; when the whole step cannot be made,
    /// `moved` is false, `q` the input and `stoppedBy` `{kind, joint,
    /// message, …}` with kind `OutOfLimits`, `Unreachable`, `Singular`,
    /// `ConfigChange` or `Collision` (`a`, `b`: the bodies, `distance`: m,
    /// negative — the step would bring them into contact or deeper into it).
    /// `target` is the stepped pose it aimed at (16 numbers, row-major) and
    /// `outsideWorkspace` (m) how far that pose's wrist centre is outside the
    /// workspace when the jog stopped (0 when it moved or is inside).
    #[wasm_bindgen(unchecked_return_type = "JogResult")]
    pub fn jog(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] delta: JsValue,
        #[wasm_bindgen(unchecked_param_type = "\"world\" | \"tool\"")] frame: JsValue,
    ) -> JsResult<JsValue> {
        let q = joints("joint vector q", &q, self.core().dof())?;
        let delta = numbers("jog step delta", &delta, Len::Exactly(6))?;
        let frame: JogFrame = string("jog frame", &frame)?.parse().js()?;
        let jog = self.core().jog(&q, &delta, frame).js()?;
        let stopped = jog
            .stopped_by
            .as_ref()
            .map_or(JsValue::NULL, |e| problem_obj(None, None, 0.0, e));
        // How far a target it could not reach is outside the workspace (only worked out for a
        // stop: up to 0.14 ms where it is outside, `cargo bench -p puma-kinematics --bench
        // workspace`).
        let outside = if jog.moved {
            0.0
        } else {
            self.reach().distance_outside_pose(&jog.target).max(0.0)
        };
        Ok(jog_result(
            &jog.q,
            jog.moved,
            &stopped,
            &puma_kinematics::row_major(&jog.target),
            outside,
        ))
    }

    /// Moves the joints from `from` towards `to` (rad, six each) in a
    /// straight line in joint space, stopping at contact: `{q, reached,
    /// stoppedBy}`. `q` is `to`, or the last pose before two of the bodies
    /// the view draws would come into contact (within 0.1 mm of it), or
    /// deeper into a contact they were in at `from` (a move out of one is
    /// made); `stoppedBy` is then a `Collision` problem `{kind, a, b,
    /// distance, message}` (the pair, and the deepest overlap the rest of the
    /// move would have taken them to, m, negative), else `null`. Limits are not
    /// checked: clamp both ends first (`clamp`). What a slider, a typed
    /// joint value, a joint jog or a link drag does.
    #[wasm_bindgen(js_name = moveJoints, unchecked_return_type = "JointMoveResult")]
    pub fn move_joints(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] from: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] to: JsValue,
    ) -> JsResult<JsValue> {
        let dof = self.core().dof();
        let from = joints("joint vector from", &from, dof)?;
        let to = joints("joint vector to", &to, dof)?;
        let core = self.core();
        let m = core.move_joints(&from, &to, core.body_sizes()).js()?;
        let stopped = m
            .stopped_by
            .as_ref()
            .map_or(JsValue::NULL, |e| problem_obj(None, None, 0.0, e));
        Ok(joint_move_result(&m.q, m.reached, &stopped))
    }

    /// The program (JSON text or a value of the program format) as run from
    /// the arm's pose `q` (rad): `null` when `q` is exactly the start point's
    /// joints, else a new program value whose start is `q` as a point named
    /// `"here"` (`"here 2"`, … when taken) and whose move 0 is a `MoveJ` from
    /// it to the old start, the program's moves following from index 1. The
    /// approach's fastest joint peaks at `options.qdmax` (rad/s, six) when
    /// given, else at 0.5 rad/s; its duration is rounded up to 10 ms, at
    /// least 0.5 s. Check and plan that program to run from where the arm is.
    #[wasm_bindgen(js_name = withApproach, unchecked_return_type = "Program | null")]
    pub fn with_approach(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Program | string")] program: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "PlanOptions")] options: JsValue,
    ) -> JsResult<JsValue> {
        let program = read_program(&program).js()?;
        let q = joints("joint vector q", &q, self.core().dof())?;
        let options = read_options(&options)?;
        let Some(run) = program.with_approach(&q, options.qdmax.as_ref()).js()? else {
            return Ok(JsValue::NULL);
        };
        let names: Array = run
            .points
            .iter()
            .map(|p| JsValue::from_str(&p.name))
            .collect();
        let qs: Vec<f64> = run.points.iter().flat_map(|p| p.q.to_vec()).collect();
        let types: Array = run
            .moves
            .iter()
            .map(|m| {
                JsValue::from_str(match m {
                    Move::MoveJ { .. } => "MoveJ",
                    Move::MoveL { .. } => "MoveL",
                    Move::Wait { .. } => "Wait",
                })
            })
            .collect();
        let tos: Array = run
            .moves
            .iter()
            .map(|m| m.target().map_or(JsValue::NULL, JsValue::from_str))
            .collect();
        let durations: Vec<f64> = run.moves.iter().map(Move::duration).collect();
        Ok(program_out(
            &run.format,
            run.version,
            &run.robot,
            &names,
            &qs,
            &run.start,
            &types,
            &tos,
            &durations,
        ))
    }

    /// Samples a program (JSON text or a value of the program format) every
    /// `dt` s (default 0.01) within each move plus its exact end: `{n, t, q,
    /// qd, qdd, move, ends, problems}`, q/qd/qdd n×6, `move[k]` the move
    /// sample k belongs to, `ends` each move's end time. Throws
    /// `InvalidProgram` for a malformed program.
    #[wasm_bindgen(js_name = planProgram, unchecked_return_type = "ProgramPlan")]
    pub fn plan_program(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Program | string")] program: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "PlanOptions")] options: JsValue,
    ) -> JsResult<JsValue> {
        let program = read_program(&program).js()?;
        let options = read_options(&options)?;
        let plan = self.core().plan_program(&program, &options).js()?;
        let moves: Vec<i32> = plan.moves.iter().map(|&m| m as i32).collect();
        let tr = &plan.trajectory;
        Ok(program_plan(
            &tr.t,
            &flat_joints(&tr.q),
            &flat_joints(&tr.qd),
            &flat_joints(&tr.qdd),
            &moves,
            &plan.ends,
            &problems_out(&plan.problems),
        ))
    }

    /// Reads a program's form only, planning no motion: `{ok, problems}` as
    /// `checkProgram` gives them, every problem an `InvalidProgram` (its
    /// `path` and `problem` code). What the page asks of a file, a link or
    /// a saved program before it takes it in: a program at the limits (100
    /// points, 1000 moves) reads in about a millisecond, where planning it
    /// takes hundreds.
    #[wasm_bindgen(js_name = validateProgram, unchecked_return_type = "ProgramCheck")]
    pub fn validate_program(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Program | string")] program: JsValue,
    ) -> JsResult<JsValue> {
        check_with(&program, |p| Ok(self.core().validate_program(p)))
    }

    /// Checks a program before it runs: `{ok, problems}`, each problem
    /// `{move, point, t, kind, joint, message, …}` with kind
    /// `InvalidProgram`, `OutOfLimits`, `Unreachable`, `ConfigChange`,
    /// `Singular`, `TooFast` (with `qdmax`, rad/s per joint) or `Collision`
    /// (`a`, `b`, `distance`: the first sample of a move where two bodies
    /// overlap). A malformed
    /// program is reported, not thrown.
    #[wasm_bindgen(js_name = checkProgram, unchecked_return_type = "ProgramCheck")]
    pub fn check_program(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Program | string")] program: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "PlanOptions")] options: JsValue,
    ) -> JsResult<JsValue> {
        let options = read_options(&options)?;
        check_with(&program, |p| self.core().check_program(p, &options).js())
    }
}

/// `{ok, problems}` of `program` (JSON text or a value): `check`'s problems for a well-formed
/// one, else the reader's shape error as the one problem, placed as the core places its own.
fn check_with(
    program: &JsValue,
    check: impl FnOnce(&Program) -> JsResult<Vec<PlanProblem>>,
) -> JsResult<JsValue> {
    let problems = match read_program(program) {
        Ok(program) => check(&program)?,
        Err(error) => vec![PlanProblem {
            move_index: None,
            point: None,
            t: 0.0,
            error,
        }],
    };
    Ok(program_check(&problems_out(&problems)))
}

/// The duration (s) of an approach `MoveJ` from `from` to `to` (rad, six
/// each) whose fastest joint peaks at `qdmax` (rad/s, six; omitted or null:
/// 0.5 rad/s): `max_j 15/8·|Δq_j| / v_j` rounded up to 10 ms, at least 0.5 s,
/// at most 3600 s — the duration `Robot.withApproach` gives its move 0.
#[wasm_bindgen(js_name = approachDuration)]
pub fn approach_duration(
    #[wasm_bindgen(unchecked_param_type = "Numbers")] from: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Numbers")] to: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "Numbers | null")] qdmax: JsValue,
) -> JsResult<f64> {
    let from = any_joints("joint vector from", &from)?;
    let n = Len::Exactly(from.len() as u32);
    let to = numbers("joint vector to", &to, n)?;
    let (from, to) = (joints_value(&from)?, joints_value(&to)?);
    let qdmax = if qdmax.is_undefined() || qdmax.is_null() {
        None
    } else {
        let v = numbers("joint speed limits qdmax", &qdmax, n)?;
        Some(joints_value(&v)?)
    };
    Ok(core::approach_duration(&from, &to, qdmax.as_ref()))
}

/// 1 to 12 finite values (read by `any_joints` or `numbers`) as [`Joints`].
fn joints_value(v: &[f64]) -> JsResult<Joints> {
    core::check_finite("joint vector", v).js()?;
    Joints::from_slice(v).ok_or_else(|| {
        crate::convert::js_err(KinematicsError::WrongLength {
            what: "joint vector",
            expected: MAX_LINKS,
            length: v.len(),
        })
    })
}
