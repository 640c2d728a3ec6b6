//! Orientation conversions for the readouts.

use js_sys::Float64Array;
use puma_kinematics::{self as core, RpyOrder};
use wasm_bindgen::prelude::*;

use crate::convert::{
    f64s, matrix4_out, numbers, optional_string, transform, IntoJs, JsResult, Len, Obj,
};

/// The RPY order argument: `"zyx"` (default) or `"xyz"`.
fn order(order: &JsValue) -> JsResult<RpyOrder> {
    let order = optional_string("roll-pitch-yaw order", order)?;
    order.as_deref().unwrap_or("zyx").parse().js()
}

/// Reads three finite numbers.
fn three(what: &'static str, value: &JsValue) -> JsResult<[f64; 3]> {
    let v = numbers(what, value, Len::Exactly(3))?;
    core::check_finite(what, &v).js()?;
    Ok([v[0], v[1], v[2]])
}

/// Roll, pitch, yaw (rad) of a pose (toolbox `tr2rpy`); `order` is
/// `"zyx"` (default) or `"xyz"`.
#[wasm_bindgen]
pub fn tr2rpy(
    #[wasm_bindgen(js_name = T, unchecked_param_type = "Numbers")] t: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "\"zyx\" | \"xyz\"")] order_: JsValue,
) -> JsResult<Float64Array> {
    let t = transform("pose T", &t)?;
    Ok(f64s(&core::tr2rpy(&t, order(&order_)?)))
}

/// The rotation (as a 4×4 pose, 16 numbers) of roll, pitch, yaw (toolbox `rpy2tr`).
#[wasm_bindgen]
pub fn rpy2tr(
    #[wasm_bindgen(unchecked_param_type = "Numbers")] rpy: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "\"zyx\" | \"xyz\"")] order_: JsValue,
) -> JsResult<Float64Array> {
    Ok(matrix4_out(&core::rpy2tr(
        three("roll-pitch-yaw angles", &rpy)?,
        order(&order_)?,
    )))
}

/// The pose (16 numbers) at `xyz` (m) with roll, pitch, yaw `rpy` (rad):
/// toolbox `transl(xyz) * rpy2tr(rpy, order)`.
#[wasm_bindgen(js_name = xyzRpy2tr)]
pub fn xyz_rpy2tr(
    #[wasm_bindgen(unchecked_param_type = "Numbers")] xyz: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Numbers")] rpy: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "\"zyx\" | \"xyz\"")] order_: JsValue,
) -> JsResult<Float64Array> {
    let xyz = three("position xyz", &xyz)?;
    let rpy = three("roll-pitch-yaw angles", &rpy)?;
    Ok(matrix4_out(&core::xyz_rpy2tr(xyz, rpy, order(&order_)?)))
}

/// ZYZ Euler angles φ, θ, ψ (rad) of a pose (toolbox `tr2eul`).
#[wasm_bindgen]
pub fn tr2eul(
    #[wasm_bindgen(js_name = T, unchecked_param_type = "Numbers")] t: JsValue,
) -> JsResult<Float64Array> {
    let t = transform("pose T", &t)?;
    Ok(f64s(&core::tr2eul(&t)))
}

/// The rotation (as a 4×4 pose) of ZYZ Euler angles (toolbox `eul2tr`).
#[wasm_bindgen]
pub fn eul2tr(
    #[wasm_bindgen(unchecked_param_type = "Numbers")] eul: JsValue,
) -> JsResult<Float64Array> {
    Ok(matrix4_out(&core::eul2tr(three("Euler angles", &eul)?)))
}

/// How far pose `B` is from pose `A`: `{ pos, ang }`, the distance between
/// their origins (m) and the angle of the rotation between their
/// orientations (rad, 0…π). The pendant's goal check.
#[wasm_bindgen(js_name = poseDistance, unchecked_return_type = "PoseDistance")]
pub fn pose_distance(
    #[wasm_bindgen(js_name = A, unchecked_param_type = "Numbers")] a: JsValue,
    #[wasm_bindgen(js_name = B, unchecked_param_type = "Numbers")] b: JsValue,
) -> JsResult<JsValue> {
    let (pos, ang) = core::pose_distance(&transform("pose A", &a)?, &transform("pose B", &b)?);
    Ok(Obj::new().set("pos", pos).set("ang", ang).build())
}

#[wasm_bindgen(typescript_custom_section)]
const POSE_DISTANCE: &str = r#"
/** How far one pose is from another: `pos` (m) between the origins, `ang` (rad, 0…π) between the orientations. */
export interface PoseDistance { pos: number; ang: number }
"#;
