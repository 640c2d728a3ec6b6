//! The robot model's JS form: JSON text parsed by the browser's own
//! `JSON.parse`, then read field by field into a `RobotModel`, and written
//! back as plain objects for `JSON.stringify`.
//!
//! By hand rather than through serde: serde's error messages format floats
//! (`invalid type: floating point 1.5`), which alone linked Rust's float
//! formatting into the module, and with serde-wasm-bindgen the model's
//! (de)serialisation cost about 9 KB of gzipped wasm (measured against this
//! file, 2026-12-15). Measured again for any arm (2026-12-22): reading the model with the
//! core's own serde reader (`Chain::from_json`, serde_json and serde_path_to_error turned on
//! in the wasm) made the module 537 → 634 KiB raw and 205 → 250 KiB gzip, a quarter of the
//! 120 KB the whole module may weigh. The field names and defaults are those of the serde
//! derive on `RobotModel`, which native Rust users keep (`Robot::from_json`);
//! `tests/js_api.rs` checks the round trip of a whole model, those defaults
//! and the refusal of unknown fields.

use js_sys::{Array, Object, Reflect, JSON};
use puma_kinematics::{DhConvention, JointKind, Link, NamedPose, RobotModel};
use wasm_bindgen::{JsCast, JsValue};

use crate::convert::{array, error, IntoJs, JsResult, Obj};

/// A `Json` error naming the field path (`links[2].d`) and what is wrong.
fn bad(path: &str, problem: &str) -> JsValue {
    let mut message = String::from(path);
    message.push(' ');
    message.push_str(problem);
    error(
        "Json",
        "robot model JSON could not be read: {detail}",
        &[("detail", message.into()), ("field", path.into())],
    )
}

/// `path.key` or `path[i]`.
pub(crate) fn join(path: &str, key: &str) -> String {
    let mut s = String::from(path);
    if !path.is_empty() {
        s.push('.');
    }
    s.push_str(key);
    s
}

pub(crate) fn index(path: &str, i: usize) -> String {
    let mut s = String::from(path);
    s.push('[');
    s.push_str(&i.to_string());
    s.push(']');
    s
}

/// An object's own keys, refusing anything but the allowed ones.
fn object<'a>(value: &'a JsValue, path: &str, allowed: &[&str]) -> JsResult<&'a Object> {
    if !value.is_object() || Array::is_array(value) {
        return Err(bad(path, "must be an object"));
    }
    let obj: &Object = value.unchecked_ref();
    for key in Object::keys(obj).iter() {
        let key = key.as_string().unwrap_or_default();
        if !allowed.contains(&key.as_str()) {
            let mut problem = String::from("has an unknown field \"");
            problem.push_str(&key);
            problem.push_str("\"; known fields: ");
            problem.push_str(&allowed.join(", "));
            return Err(bad(path, &problem));
        }
    }
    Ok(obj)
}

/// A field, `None` when absent (or `undefined`).
pub(crate) fn field(obj: &Object, key: &str) -> Option<JsValue> {
    // Reflect.get is imported with `catch`; parsed JSON has no getters.
    Reflect::get(obj, &key.into())
        .ok()
        .filter(|v| !v.is_undefined())
}

fn required(obj: &Object, key: &str, path: &str) -> JsResult<JsValue> {
    field(obj, key).ok_or_else(|| bad(&join(path, key), "is missing"))
}

fn number(value: &JsValue, path: &str) -> JsResult<f64> {
    value.as_f64().ok_or_else(|| bad(path, "must be a number"))
}

fn text(value: &JsValue, path: &str) -> JsResult<String> {
    let s = value
        .as_string()
        .ok_or_else(|| bad(path, "must be a string"))?;
    if !crate::convert::well_formed(value) {
        // Rust would read a lone surrogate as U+FFFD: two names as one.
        return Err(bad(
            path,
            "is not valid Unicode text (it holds a lone surrogate)",
        ));
    }
    Ok(s)
}

fn list<'a>(value: &'a JsValue, path: &str) -> JsResult<&'a Array> {
    if Array::is_array(value) {
        Ok(value.unchecked_ref())
    } else {
        Err(bad(path, "must be an array"))
    }
}

fn numbers<const N: usize>(value: &JsValue, path: &str) -> JsResult<[f64; N]> {
    let items = list(value, path)?;
    if items.length() as usize != N {
        let mut problem = String::from("must have ");
        problem.push_str(&N.to_string());
        problem.push_str(" numbers");
        return Err(bad(path, &problem));
    }
    let mut out = [0.0; N];
    for (i, x) in out.iter_mut().enumerate() {
        *x = number(&items.get(i as u32), &index(path, i))?;
    }
    Ok(out)
}

fn matrix(value: &JsValue, path: &str) -> JsResult<[[f64; 4]; 4]> {
    let rows = list(value, path)?;
    if rows.length() != 4 {
        return Err(bad(path, "must have 4 rows of 4 numbers"));
    }
    let mut out = [[0.0; 4]; 4];
    for (r, row) in out.iter_mut().enumerate() {
        *row = numbers(&rows.get(r as u32), &index(path, r))?;
    }
    Ok(out)
}

fn link(value: &JsValue, path: &str) -> JsResult<Link> {
    let obj = object(
        value,
        path,
        &[
            "kind", "name", "alpha", "a", "d", "theta", "offset", "qlim", "flip",
        ],
    )?;
    let num = |key: &str| number(&required(obj, key, path)?, &join(path, key));
    let kind = match field(obj, "kind") {
        None => JointKind::Revolute,
        Some(v) => match text(&v, &join(path, "kind"))?.as_str() {
            "revolute" => JointKind::Revolute,
            "prismatic" => JointKind::Prismatic,
            _ => {
                return Err(bad(
                    &join(path, "kind"),
                    "must be \"revolute\" or \"prismatic\"",
                ))
            }
        },
    };
    let name = match field(obj, "name") {
        Some(v) => Some(text(&v, &join(path, "name"))?),
        None => None,
    };
    // the core's LinkForm rules: the joint variable's own field is absent
    let (absent, present) = match kind {
        JointKind::Revolute => ("theta", "d"),
        JointKind::Prismatic => ("d", "theta"),
    };
    if field(obj, absent).is_some() {
        return Err(bad(
            &join(path, absent),
            if kind == JointKind::Revolute {
                "is not a field of a revolute link: its theta is the joint variable"
            } else {
                "is not a field of a prismatic link: its d is the joint variable"
            },
        ));
    }
    // read in the fields' order, so the first error is the first bad field
    let (alpha, a, fixed) = (num("alpha")?, num("a")?, num(present)?);
    let offset = match field(obj, "offset") {
        Some(v) => number(&v, &join(path, "offset"))?,
        None => 0.0,
    };
    let qlim = numbers(&required(obj, "qlim", path)?, &join(path, "qlim"))?;
    let flip = match field(obj, "flip") {
        Some(v) => v
            .as_bool()
            .ok_or_else(|| bad(&join(path, "flip"), "must be true or false"))?,
        None => false,
    };
    let link = match kind {
        JointKind::Revolute => Link::new(alpha, a, fixed, qlim),
        JointKind::Prismatic => Link::prismatic(alpha, a, fixed, qlim),
    };
    Ok(Link {
        name,
        offset,
        flip,
        ..link
    })
}

/// A list of numbers of any length.
fn number_list(value: &JsValue, path: &str) -> JsResult<Vec<f64>> {
    let items = list(value, path)?;
    (0..items.length())
        .map(|i| number(&items.get(i), &index(path, i as usize)))
        .collect()
}

fn named_pose(value: &JsValue, path: &str) -> JsResult<NamedPose> {
    let obj = object(value, path, &["name", "description", "q"])?;
    Ok(NamedPose {
        name: text(&required(obj, "name", path)?, &join(path, "name"))?,
        description: match field(obj, "description") {
            Some(v) => text(&v, &join(path, "description"))?,
            None => String::new(),
        },
        q: number_list(&required(obj, "q", path)?, &join(path, "q"))?,
    })
}

/// Reads JSON text into a model (its validation is `Robot::new`'s).
pub fn from_json(text_: &str) -> JsResult<RobotModel> {
    let value = JSON::parse(text_).map_err(|e| {
        let message = e
            .dyn_ref::<js_sys::Error>()
            .and_then(|e| e.message().as_string())
            .unwrap_or_else(|| "not JSON".into());
        error(
            "Json",
            "robot model JSON could not be read: {detail}",
            &[("detail", message.into())],
        )
    })?;
    let obj = object(
        &value,
        "the model",
        &[
            "name",
            "convention",
            "links",
            "base",
            "tool",
            "named",
            "source",
            "notes",
            "qlim_assumed",
        ],
    )?;
    let optional_text = |key: &str| match field(obj, key) {
        Some(v) => text(&v, key),
        None => Ok(String::new()),
    };
    let convention = match field(obj, "convention") {
        None => DhConvention::Modified,
        Some(v) => match text(&v, "convention")?.as_str() {
            "modified" => DhConvention::Modified,
            "standard" => DhConvention::Standard,
            _ => return Err(bad("convention", "must be \"modified\" or \"standard\"")),
        },
    };
    let mut links = Vec::new();
    for (i, v) in list(&required(obj, "links", "")?, "links")?
        .iter()
        .enumerate()
    {
        links.push(link(&v, &index("links", i))?);
    }
    let transform = |key: &str| match field(obj, key) {
        Some(v) => matrix(&v, key),
        None => Ok(RobotModel::IDENTITY_ROWS),
    };
    let mut named = Vec::new();
    if let Some(v) = field(obj, "named") {
        for (i, v) in list(&v, "named")?.iter().enumerate() {
            named.push(named_pose(&v, &index("named", i))?);
        }
    }
    Ok(RobotModel {
        name: text(&required(obj, "name", "")?, "name")?,
        convention,
        links,
        base: transform("base")?,
        tool: transform("tool")?,
        named,
        source: optional_text("source")?,
        notes: optional_text("notes")?,
        qlim_assumed: match field(obj, "qlim_assumed") {
            Some(v) => v
                .as_bool()
                .ok_or_else(|| bad("qlim_assumed", "must be true or false"))?,
            None => false,
        },
    })
}

fn rows(m: &[[f64; 4]; 4]) -> Array {
    array(m.iter().map(|r| array(r.iter().map(|&x| x.into())).into()))
}

/// One link as the model's JSON has it: `{alpha, a, d, offset, qlim: [min, max]}` (rad, m) for
/// a revolute link, `{kind: "prismatic", alpha, a, theta, offset, qlim}` for a prismatic one,
/// with `name` and `flip: true` when set: a row of `Robot.dhTable()`.
pub fn link_obj(l: &Link) -> JsValue {
    let mut o = Obj::new();
    if l.kind == JointKind::Prismatic {
        o = o.set("kind", "prismatic");
    }
    if let Some(name) = &l.name {
        o = o.set("name", name.as_str());
    }
    o = o.set("alpha", l.alpha).set("a", l.a);
    o = match l.kind {
        JointKind::Revolute => o.set("d", l.d),
        JointKind::Prismatic => o.set("theta", l.theta),
    };
    o = o
        .set("offset", l.offset)
        .set("qlim", array([l.qlim[0].into(), l.qlim[1].into()]));
    if l.flip {
        o = o.set("flip", true);
    }
    o.build()
}

/// The model as pretty-printed JSON (2-space indent), the form `from_json` reads.
pub fn to_json(model: &RobotModel) -> JsResult<String> {
    let links = array(model.links.iter().map(link_obj));
    let named = array(model.named.iter().map(|p| {
        Obj::new()
            .set("name", p.name.as_str())
            .set("description", p.description.as_str())
            .set("q", array(p.q.iter().map(|&x| x.into())))
            .build()
    }));
    let convention = match model.convention {
        DhConvention::Modified => "modified",
        DhConvention::Standard => "standard",
    };
    let value = Obj::new()
        .set("name", model.name.as_str())
        .set("convention", convention)
        .set("links", links)
        .set("base", rows(&model.base))
        .set("tool", rows(&model.tool))
        .set("named", named);
    let value = if model.source.is_empty() {
        value
    } else {
        value.set("source", model.source.as_str())
    };
    let value = if model.notes.is_empty() {
        value
    } else {
        value.set("notes", model.notes.as_str())
    };
    let value = if model.qlim_assumed {
        value.set("qlim_assumed", true)
    } else {
        value
    }
    .build();
    let text = JSON::stringify_with_replacer_and_space(&value, &JsValue::NULL, &JsValue::from(2))?;
    Ok(text.into())
}

/// Reads and validates a robot model of any serial arm (1 to 12 revolute or prismatic links,
/// standard or modified DH): the JSON text `Robot.toJson` writes and the bundled models use.
/// Returns the model as pretty-printed JSON with its defaults filled in. Throws `Json` (the
/// field named) for text that is not a model and `InvalidModel` (the field named) for a model
/// whose numbers a chain cannot have. A `Robot` still takes six revolute links; this reads what
/// `modelToScript` writes as toolbox code.
#[wasm_bindgen::prelude::wasm_bindgen(js_name = readModel)]
pub fn read_model(
    #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
) -> JsResult<String> {
    let text = crate::convert::string("robot model JSON", &text)?;
    let chain = puma_kinematics::Chain::new(from_json(&text)?).js()?;
    to_json(&chain.model())
}
