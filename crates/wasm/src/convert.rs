//! Conversions at the JS boundary: arguments in, plain values out, core
//! errors to JS `Error`s.
//!
//! Every argument arrives as a `JsValue` and is read by `js/boundary.js`
//! (imported with `catch`) into a fresh `Float64Array` or checked with a
//! wasm-bindgen intrinsic (`as_string`, `as_f64`, `as_bool`) before it is
//! used, so nothing a caller passes can throw through Rust frames: a throw
//! there would skip the destructors that release `&self` borrows and the
//! shadow stack, and poison the module for good.
//!
//! No `format!` here: messages are templates rendered in JavaScript, which
//! keeps Rust's float formatting (about 20 KB of wasm) out of the module.

use js_sys::{Array, Float64Array, JsString, Object, Reflect};
use puma_kinematics::nalgebra::{Matrix4, Matrix6xX};
use puma_kinematics::{row_major, transform_from_row_major, Field, KinematicsError};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

#[wasm_bindgen(module = "/js/boundary.js")]
extern "C" {
    #[wasm_bindgen(catch, js_name = readNumbers)]
    fn read_numbers(
        value: &JsValue,
        expected: u32,
        multiple: u32,
        max: u32,
    ) -> Result<Float64Array, JsValue>;

    #[wasm_bindgen(catch, js_name = outputF64)]
    fn output_f64(value: &JsValue, n: u32) -> Result<Float64Array, JsValue>;

    #[wasm_bindgen(js_name = wellFormed)]
    fn well_formed_js(value: &JsValue) -> bool;

    #[wasm_bindgen(js_name = nameError)]
    fn name_error(err: &JsValue, what: &str) -> JsValue;

    #[wasm_bindgen(js_name = copyF64s)]
    fn copy_f64s(values: &[f64]) -> Float64Array;

    #[wasm_bindgen(js_name = ikSolutions)]
    pub fn ik_solutions(data: &[f64], configs: &str, dof: u32) -> JsValue;

    #[wasm_bindgen(js_name = jointTrajectory)]
    pub fn joint_trajectory(t: &[f64], q: &[f64], qd: &[f64], qdd: &[f64]) -> JsValue;

    #[wasm_bindgen(js_name = cartesianTrajectory)]
    pub fn cartesian_trajectory(
        t: &[f64],
        poses: &[f64],
        s: &[f64],
        velocity: &[f64],
        acceleration: &[f64],
    ) -> JsValue;

    #[wasm_bindgen(js_name = singularities)]
    pub fn singularities_obj(wrist: f64, elbow: f64, shoulder: f64, near: u32) -> JsValue;

    #[wasm_bindgen(js_name = clampResult)]
    pub fn clamp_result(q: &[f64], applied: &[f64]) -> JsValue;

    #[wasm_bindgen(catch, js_name = typeName)]
    fn js_type_name(value: &JsValue) -> Result<JsValue, JsValue>;

    #[wasm_bindgen(catch, js_name = kinError)]
    fn kin_error(kind: &str, template: &str, pairs: &Array) -> Result<JsValue, JsValue>;
}

/// The adapter's result type: errors are already JS `Error`s.
pub type JsResult<T> = Result<T, JsValue>;

/// A JS `Error` of `kind` whose properties are `fields` (numbers in SI
/// units, or texts) and whose message is `template` rendered with them (see
/// `js/boundary.js`). For the adapter's own errors; the core's go through
/// [`js_err`].
pub fn error(kind: &str, template: &str, fields: &[(&str, JsValue)]) -> JsValue {
    build_error(kind, template, fields.iter().cloned())
}

/// A core error as a JS `Error`: its kind, its data fields and its message.
pub fn js_err(e: KinematicsError) -> JsValue {
    // kinError only builds an object; were it to throw, its exception is
    // as good an error as any.
    kin_error(e.kind(), e.template(), &js_fields(&e)).unwrap_or_else(|e| e)
}

/// A core error's fields as the flat `[name, value, …]` list the JS
/// builders take.
pub fn js_fields(e: &KinematicsError) -> Array {
    pairs(e.fields().into_iter().map(|(name, value)| {
        let value = match value {
            Field::Num(x) => JsValue::from_f64(x),
            Field::Int(i) => JsValue::from_f64(i as f64),
            Field::Text(s) => JsValue::from_str(&s),
            Field::List(items) => items
                .iter()
                .map(|s| JsValue::from_str(s))
                .collect::<Array>()
                .into(),
            // `[{joint, by}, …]`: joint 1-based, by in rad.
            Field::Jumps(jumps) => jumps
                .iter()
                .map(|j| -> JsValue {
                    let o = Object::new();
                    // Setting a plain property on a fresh object cannot fail.
                    let _ = Reflect::set(&o, &"joint".into(), &JsValue::from_f64(j.joint as f64));
                    let _ = Reflect::set(&o, &"by".into(), &JsValue::from_f64(j.by));
                    o.into()
                })
                .collect::<Array>()
                .into(),
        };
        (name, value)
    }))
}

/// Flattens fields to `[name, value, …]`.
fn pairs<'a>(fields: impl Iterator<Item = (&'a str, JsValue)>) -> Array {
    let pairs = Array::new();
    for (name, value) in fields {
        pairs.push(&JsValue::from_str(name));
        pairs.push(&value);
    }
    pairs
}

/// Builds a JS `Error` from flattened fields with `kinError`.
fn build_error<'a>(
    kind: &str,
    template: &str,
    fields: impl Iterator<Item = (&'a str, JsValue)>,
) -> JsValue {
    kin_error(kind, template, &pairs(fields)).unwrap_or_else(|e| e)
}

/// Extension to turn core results into JS results with `?`.
pub trait IntoJs<T> {
    /// Converts the error into a JS `Error`.
    fn js(self) -> JsResult<T>;
}

impl<T> IntoJs<T> for Result<T, KinematicsError> {
    fn js(self) -> JsResult<T> {
        self.map_err(js_err)
    }
}

/// How many numbers an argument must hold.
#[derive(Clone, Copy)]
pub enum Len {
    /// Exactly this many.
    Exactly(u32),
    /// A multiple of the first, at most the second.
    Multiple(u32, u32),
}

/// The most numbers a list argument may hold (1,048,576: 8 MiB, the core's
/// [`MAX_RESULT_BYTES`](puma_kinematics::MAX_RESULT_BYTES)): more would grow
/// wasm memory for good (it never shrinks). Its length is checked before
/// anything is copied.
pub const MAX_NUMBERS: u32 = (puma_kinematics::MAX_RESULT_BYTES / 8) as u32;

/// Reads a list of numbers (a typed array or a plain array of numbers) of
/// the given length. Finiteness is the core's to check.
pub fn numbers(what: &str, value: &JsValue, len: Len) -> JsResult<Vec<f64>> {
    let (expected, multiple, max) = match len {
        Len::Exactly(n) => (n, 1, n),
        Len::Multiple(m, max) => (0, m, max),
    };
    match read_numbers(value, expected, multiple, max) {
        Ok(a) => Ok(a.to_vec()),
        // Only now, on the cold path, does `what` cross as a string.
        Err(e) => Err(name_error(&e, what)),
    }
}

/// The caller's output array of `n` numbers, as a view Rust can write into.
pub fn output_f64s(what: &str, value: &JsValue, n: u32) -> JsResult<Float64Array> {
    output_f64(value, n).map_err(|e| name_error(&e, what))
}

/// [`numbers`] with `undefined`/`null` meaning "not given".
pub fn optional_numbers(what: &str, value: &JsValue, len: Len) -> JsResult<Option<Vec<f64>>> {
    if value.is_undefined() || value.is_null() {
        Ok(None)
    } else {
        numbers(what, value, len).map(Some)
    }
}

/// A joint vector: `dof` numbers (rad, or m for a prismatic joint).
pub fn joints(what: &str, value: &JsValue, dof: usize) -> JsResult<Vec<f64>> {
    numbers(what, value, Len::Exactly(dof as u32))
}

/// A joint vector of an arm not known here (a free function's): 1 to 12 numbers, which the
/// core checks against each other.
pub fn any_joints(what: &str, value: &JsValue) -> JsResult<Vec<f64>> {
    numbers(
        what,
        value,
        Len::Multiple(1, puma_kinematics::MAX_LINKS as u32),
    )
}

/// Joint vectors one after the other, flattened (k × dof numbers).
pub fn flat_joints(rows: &[puma_kinematics::Joints]) -> Vec<f64> {
    let mut out = Vec::with_capacity(rows.iter().map(|q| q.len()).sum());
    for q in rows {
        out.extend_from_slice(q);
    }
    out
}

/// Reads a rigid 4×4 transform from 16 row-major numbers.
pub fn transform(what: &str, value: &JsValue) -> JsResult<Matrix4<f64>> {
    transform_from_row_major(&numbers(what, value, Len::Exactly(16))?).js()
}

/// The longest text argument accepted (robot model JSON), in UTF-16 units.
const MAX_TEXT: u32 = 1 << 20;

/// Reads a string argument (at most 1 Mi characters).
pub fn string(what: &str, value: &JsValue) -> JsResult<String> {
    if let Some(s) = value.dyn_ref::<JsString>() {
        if s.length() > MAX_TEXT {
            return Err(error(
                "TooLong",
                "{what} is longer than {max} characters",
                &[("what", what.into()), ("max", MAX_TEXT.into())],
            ));
        }
    }
    let s = value
        .as_string()
        .ok_or_else(|| wrong_type(what, value, "a string"))?;
    if !well_formed(value) {
        return Err(not_unicode(what));
    }
    Ok(s)
}

/// Whether the JS string `value` is well-formed UTF-16 (no lone surrogate,
/// which Rust would read as U+FFFD, so that two different names would read
/// as one). Anything but a string is not.
pub fn well_formed(value: &JsValue) -> bool {
    well_formed_js(value)
}

/// A `NotUnicode` error: the text `what` holds a lone UTF-16 surrogate.
pub fn not_unicode(what: &str) -> JsValue {
    error(
        "NotUnicode",
        "{what} is not valid Unicode text: it holds a lone surrogate (half of a UTF-16 pair)",
        &[("what", what.into())],
    )
}

/// [`string`] with `undefined`/`null` meaning "not given".
pub fn optional_string(what: &str, value: &JsValue) -> JsResult<Option<String>> {
    if value.is_undefined() || value.is_null() {
        Ok(None)
    } else {
        string(what, value).map(Some)
    }
}

/// Reads a number argument (finiteness is the caller's to check).
pub fn number(what: &str, value: &JsValue) -> JsResult<f64> {
    value
        .as_f64()
        .ok_or_else(|| wrong_type(what, value, "a number"))
}

/// Reads a boolean argument.
pub fn boolean(what: &str, value: &JsValue) -> JsResult<bool> {
    value
        .as_bool()
        .ok_or_else(|| wrong_type(what, value, "true or false"))
}

/// A `WrongType` error: `what` must be `expected`, and is not.
pub fn wrong_type(what: &str, value: &JsValue, expected: &str) -> JsValue {
    let got = type_name(value);
    error(
        "WrongType",
        "{what} must be {expected}, not {got}",
        &[
            ("what", what.into()),
            ("expected", expected.into()),
            ("got", got.into()),
        ],
    )
}

/// A short description of a JS value's type for error messages.
fn type_name(value: &JsValue) -> String {
    js_type_name(value)
        .ok()
        .and_then(|s| s.as_string())
        .unwrap_or_default()
}

/// Numbers as a new `Float64Array` (copied out of wasm memory once).
pub fn f64s(values: &[f64]) -> Float64Array {
    copy_f64s(values)
}

/// A 4×4 matrix as 16 row-major numbers.
pub fn matrix4_out(m: &Matrix4<f64>) -> Float64Array {
    f64s(&row_major(m))
}

/// A 6×n matrix as 6·n row-major numbers.
pub fn matrix6_out(m: &Matrix6xX<f64>) -> Float64Array {
    let n = m.ncols();
    let v: Vec<f64> = (0..6 * n).map(|i| m[(i / n, i % n)]).collect();
    f64s(&v)
}

/// Many fixed-size rows flattened into one array.
pub fn flat<const N: usize>(rows: &[[f64; N]]) -> Float64Array {
    f64s(rows.as_flattened())
}

/// A builder for plain JS objects.
pub struct Obj(Object);

impl Obj {
    /// An empty object.
    pub fn new() -> Self {
        Self(Object::new())
    }

    /// An object made elsewhere (by a helper in js/boundary.js), to add to.
    pub fn extend(object: JsValue) -> Self {
        Self(object.unchecked_into())
    }

    /// Sets `key` to `value`.
    pub fn set(self, key: &str, value: impl Into<JsValue>) -> Self {
        self.set_value(key, value.into())
    }

    /// [`Obj::set`] for one type, so that its body is not repeated at every
    /// call site of the module.
    #[inline(never)]
    fn set_value(self, key: &str, value: JsValue) -> Self {
        // Reflect.set is imported with `catch`; on a fresh plain object it
        // cannot fail.
        let _ = Reflect::set(&self.0, &key.into(), &value);
        self
    }

    /// The object as a JS value.
    pub fn build(self) -> JsValue {
        self.0.into()
    }
}

/// A JS array from values.
pub fn array(values: impl IntoIterator<Item = JsValue>) -> Array {
    values.into_iter().collect()
}

/// [`error`] from JS values (for `js/puma560.js`, which has no Rust types).
pub fn raw_error(kind: &JsValue, template: &JsValue, pairs: &JsValue) -> JsValue {
    let pairs = pairs.dyn_ref::<Array>().cloned().unwrap_or_default();
    kin_error(
        &kind.as_string().unwrap_or_default(),
        &template.as_string().unwrap_or_default(),
        &pairs,
    )
    .unwrap_or_else(|e| e)
}
