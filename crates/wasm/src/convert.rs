//! Conversions at the JS boundary: numbers in, typed arrays and plain
//! objects out, core errors to JS `Error`s.

use js_sys::{Array, Float64Array, Object, Reflect};
use puma_kinematics::nalgebra::{Matrix4, Matrix6};
use puma_kinematics::{row_major, transform_from_row_major, KinematicsError};
use wasm_bindgen::{JsCast, JsValue};

/// The adapter's result type: errors are already JS `Error`s.
pub type JsResult<T> = Result<T, JsValue>;

/// A JS `Error` with `message` and a `kind` naming the variant.
pub fn error(kind: &str, message: &str) -> JsValue {
    let err = js_sys::Error::new(message);
    err.set_name("KinematicsError");
    // Setting a property on a fresh Error object cannot fail.
    let _ = Reflect::set(&err, &"kind".into(), &kind.into());
    err.into()
}

/// A core error as a JS `Error` carrying the core's message.
pub fn js_err(e: KinematicsError) -> JsValue {
    error(e.kind(), &e.to_string())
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

/// Reads a list of numbers from a `Float64Array`, any other typed array or a
/// plain array. Length and finiteness are the core's to check.
pub fn numbers(what: &str, value: &JsValue) -> JsResult<Vec<f64>> {
    if let Some(a) = value.dyn_ref::<Float64Array>() {
        return Ok(a.to_vec());
    }
    if Array::is_array(value) {
        let array: &Array = value.unchecked_ref();
        return array
            .iter()
            .enumerate()
            .map(|(i, v)| {
                v.as_f64().ok_or_else(|| {
                    error(
                        "WrongType",
                        &format!(
                            "{what} element {} is not a number (it is {})",
                            i + 1,
                            type_name(&v)
                        ),
                    )
                })
            })
            .collect();
    }
    // Other typed arrays of numbers convert; BigInt arrays and DataViews
    // would make the Float64Array constructor throw, so they are refused here.
    let numeric_view = js_sys::ArrayBuffer::is_view(value)
        && !value.is_instance_of::<js_sys::DataView>()
        && !value.is_instance_of::<js_sys::BigInt64Array>()
        && !value.is_instance_of::<js_sys::BigUint64Array>();
    if numeric_view {
        return Ok(Float64Array::new(value).to_vec());
    }
    Err(error(
        "WrongType",
        &format!(
            "{what} must be an array of numbers (a Float64Array or a plain array), not {}",
            type_name(value)
        ),
    ))
}

/// Like [`numbers`], with `undefined`/`null` meaning "not given".
pub fn optional_numbers(what: &str, value: &JsValue) -> JsResult<Option<Vec<f64>>> {
    if value.is_undefined() || value.is_null() {
        Ok(None)
    } else {
        numbers(what, value).map(Some)
    }
}

/// A short description of a JS value's type for error messages.
fn type_name(value: &JsValue) -> String {
    if value.is_null() {
        "null".into()
    } else if Array::is_array(value) {
        "an array".into()
    } else {
        value
            .js_typeof()
            .as_string()
            .unwrap_or_else(|| "unknown".into())
    }
}

/// Reads a rigid 4×4 transform from 16 row-major numbers.
pub fn transform(what: &str, value: &JsValue) -> JsResult<Matrix4<f64>> {
    transform_from_row_major(&numbers(what, value)?).js()
}

/// A 4×4 matrix as 16 row-major numbers.
pub fn matrix4_out(m: &Matrix4<f64>) -> Float64Array {
    Float64Array::from(&row_major(m)[..])
}

/// A 6×6 matrix as 36 row-major numbers.
pub fn matrix6_out(m: &Matrix6<f64>) -> Float64Array {
    let v: Vec<f64> = (0..36).map(|i| m[(i / 6, i % 6)]).collect();
    Float64Array::from(&v[..])
}

/// Many fixed-size rows flattened into one array.
pub fn flat<const N: usize>(rows: &[[f64; N]]) -> Float64Array {
    Float64Array::from(rows.as_flattened())
}

/// A builder for plain JS objects.
pub struct Obj(Object);

impl Obj {
    /// An empty object.
    pub fn new() -> Self {
        Self(Object::new())
    }

    /// Sets `key` to `value`.
    pub fn set(self, key: &str, value: impl Into<JsValue>) -> Self {
        self.set_value(key, value.into())
    }

    /// [`Obj::set`] for one type, so that its body is not repeated at every
    /// call site of the module.
    #[inline(never)]
    fn set_value(self, key: &str, value: JsValue) -> Self {
        // Defining a property on a plain object cannot fail.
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
