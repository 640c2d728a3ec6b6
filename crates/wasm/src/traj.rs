//! Trajectory functions: `jtraj`, `trapezoidal`, `ctraj`, `timeVector`.

use js_sys::Float64Array;
use puma_kinematics::{self as core, JointTrajectory, KinematicsError, Time};
use wasm_bindgen::prelude::*;

use crate::convert::{
    any_joints, error, f64s, flat_joints, number, numbers, optional_numbers, transform, IntoJs,
    JsResult, Len,
};

/// A time argument as JS gives it: a time vector or a sample count.
pub(crate) enum TimeArg {
    Vector(Vec<f64>),
    Samples(usize),
}

/// Reads `t`: an array of times (s) or a whole number of samples ≥ 2.
pub(crate) fn time_arg(t: &JsValue) -> JsResult<TimeArg> {
    match t.as_f64() {
        // Whole and at most 2⁵³ (exact); the core refuses too few or too many.
        Some(n) if n.fract() == 0.0 && (0.0..=9_007_199_254_740_992.0).contains(&n) => {
            Ok(TimeArg::Samples(n as usize))
        }
        Some(n) => Err(error(
            "InvalidTime",
            "invalid time: a sample count must be a whole number, not {value}",
            &[("problem", "BadSampleCount".into()), ("value", n.into())],
        )),
        // No trajectory takes more samples than a joint trajectory does.
        None => numbers(
            "time vector t",
            t,
            Len::Multiple(1, core::MAX_SAMPLES as u32),
        )
        .map(TimeArg::Vector),
    }
}

/// Calls `f` with the borrowed form of `time`.
pub(crate) fn with_time<T>(
    time: &TimeArg,
    f: impl FnOnce(Time<'_>) -> Result<T, KinematicsError>,
) -> JsResult<T> {
    match time {
        TimeArg::Vector(v) => f(Time::Vector(v)),
        TimeArg::Samples(n) => f(Time::Samples(*n)),
    }
    .js()
}

/// `{ n, t, q, qd, qdd }` with n×dof row-major arrays, as a plain object.
pub(crate) fn joint_trajectory_obj(traj: &JointTrajectory) -> JsValue {
    crate::convert::joint_trajectory(
        &traj.t,
        &flat_joints(&traj.q),
        &flat_joints(&traj.qd),
        &flat_joints(&traj.qdd),
    )
}

/// Quintic joint trajectory from `q0` to `q1` (toolbox `jtraj`). `t` is a
/// time vector (s; the motion spans `max(t)`, as in the toolbox) or a number
/// of samples over normalised time 0…1. Optional start/end velocities (rad/s).
/// A plain `{ n, t, q, qd, qdd }`.
#[wasm_bindgen(unchecked_return_type = "JointTrajectory")]
pub fn jtraj(
    #[wasm_bindgen(unchecked_param_type = "Numbers")] q0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Numbers")] q1: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Numbers | number")] t: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "Numbers")] qd0: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "Numbers")] qd1: JsValue,
) -> JsResult<JsValue> {
    let (q0, q1) = (any_joints("start q0", &q0)?, any_joints("end q1", &q1)?);
    let n = Len::Exactly(q0.len() as u32);
    let qd0 = optional_numbers("start velocity qd0", &qd0, n)?;
    let qd1 = optional_numbers("end velocity qd1", &qd1, n)?;
    let time = time_arg(&t)?;
    let traj = with_time(&time, |time| {
        core::jtraj(&q0, &q1, time, qd0.as_deref(), qd1.as_deref())
    })?;
    Ok(joint_trajectory_obj(&traj))
}

/// Trapezoidal-velocity joint trajectory (toolbox `mtraj(@trapezoidal, …)`,
/// default cruise speed 1.5× the mean).
#[wasm_bindgen(unchecked_return_type = "JointTrajectory")]
pub fn trapezoidal(
    #[wasm_bindgen(unchecked_param_type = "Numbers")] q0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Numbers")] q1: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Numbers | number")] t: JsValue,
) -> JsResult<JsValue> {
    let (q0, q1) = (any_joints("start q0", &q0)?, any_joints("end q1", &q1)?);
    let time = time_arg(&t)?;
    let traj = with_time(&time, |time| core::trapezoidal(&q0, &q1, time))?;
    Ok(joint_trajectory_obj(&traj))
}

/// Cartesian trajectory between two poses (toolbox `ctraj`): straight line,
/// quaternion slerp, trapezoidal in time. Poses n×16, velocity n×6.
#[wasm_bindgen(unchecked_return_type = "CartesianTrajectory")]
pub fn ctraj(
    #[wasm_bindgen(js_name = T0, unchecked_param_type = "Numbers")] t0: JsValue,
    #[wasm_bindgen(js_name = T1, unchecked_param_type = "Numbers")] t1: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Numbers | number")] t: JsValue,
) -> JsResult<JsValue> {
    let (a, b) = (
        transform("start pose T0", &t0)?,
        transform("end pose T1", &t1)?,
    );
    let time = time_arg(&t)?;
    let traj = with_time(&time, |time| core::ctraj(&a, &b, time))?;
    let poses: Vec<[f64; 16]> = traj.poses.iter().map(core::row_major).collect();
    Ok(crate::convert::cartesian_trajectory(
        &traj.t,
        poses.as_flattened(),
        &traj.s,
        traj.velocity.as_flattened(),
        traj.acceleration.as_flattened(),
    ))
}

/// MATLAB's `0:step:stop` (s): the paper's `t = 0:0.056:2` is
/// `colon(0.056, 2)`, 36 samples ending at 1.96 s.
#[wasm_bindgen]
pub fn colon(
    #[wasm_bindgen(unchecked_param_type = "number")] step: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] stop: JsValue,
) -> JsResult<Float64Array> {
    let (step, stop) = (number("step", &step)?, number("stop", &stop)?);
    core::colon(step, stop).map(|t| f64s(&t)).js()
}

/// Sample times `0, step, 2·step, …` ending exactly at `duration` (s).
#[wasm_bindgen(js_name = timeVector)]
pub fn time_vector(
    #[wasm_bindgen(unchecked_param_type = "number")] duration: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] step: JsValue,
) -> JsResult<Float64Array> {
    let (duration, step) = (number("duration", &duration)?, number("step", &step)?);
    core::time_vector(duration, step).map(|t| f64s(&t)).js()
}
