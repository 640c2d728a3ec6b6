//! The JS API under wasm-bindgen-test in Node: the numbers of the paper and
//! the fixtures through the real boundary, and a JS `Error` with a readable
//! message for every bad input. Run with
//! `cargo test -p puma-wasm --target wasm32-unknown-unknown` (Node runner).
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Float64Array, Reflect};
use puma_wasm::{
    ctraj, jtraj, rpy2tr, time_vector, tr2eul, tr2rpy, trapezoidal, xyz_rpy2tr, Robot,
};
use serde_json::Value;
use std::f64::consts::FRAC_PI_2;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn fixture(name: &str) -> Value {
    let text = match name {
        "fk" => include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../tests/fixtures/fk.json"
        )),
        _ => include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../tests/fixtures/traj.json"
        )),
    };
    serde_json::from_str(text).unwrap()
}

fn nums(v: &Value) -> Vec<f64> {
    fn walk(v: &Value, out: &mut Vec<f64>) {
        match v {
            Value::Array(a) => a.iter().for_each(|x| walk(x, out)),
            x => out.push(x.as_f64().unwrap()),
        }
    }
    let mut out = Vec::new();
    walk(v, &mut out);
    out
}

fn arr(v: &[f64]) -> JsValue {
    Float64Array::from(v).into()
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn get(obj: &JsValue, key: &str) -> JsValue {
    Reflect::get(obj, &key.into()).unwrap()
}

fn vec_of(obj: &JsValue, key: &str) -> Vec<f64> {
    get(obj, key).unchecked_into::<Float64Array>().to_vec()
}

/// The thrown value is a JS `Error` whose message contains `needle`.
fn assert_js_error(result: Result<impl Sized, JsValue>, needle: &str) {
    let Err(err) = result else {
        panic!("expected an error containing {needle:?}")
    };
    let err: js_sys::Error = err.dyn_into().expect("a JS Error object");
    let message: String = err.message().into();
    assert!(
        message.contains(needle),
        "message {message:?} lacks {needle:?}"
    );
    assert!(get(&err, "kind").is_string(), "kind property");
}

#[wasm_bindgen_test]
fn paper_tb() {
    let robot = Robot::puma560();
    let qb = robot.named("qB".into()).unwrap();
    let tb = robot.fkine(qb.into()).unwrap().to_vec();
    let expected = [
        0.0, 1.0, 0.0, -0.1491, 0.0, 0.0, 1.0, 0.8649, 1.0, 0.0, 0.0, -0.0203, 0.0, 0.0, 0.0, 1.0,
    ];
    assert!(max_diff(&tb, &expected) < 1e-12);
}

#[wasm_bindgen_test]
fn fixture_cases_through_the_boundary() {
    let fx = fixture("fk");
    let robot = Robot::puma560();
    for case in fx["cases"].as_array().unwrap().iter().step_by(11) {
        let q = nums(&case["q"]);
        assert!(max_diff(&robot.fkine(arr(&q)).unwrap().to_vec(), &nums(&case["T"])) < 1e-9);
        assert!(
            max_diff(
                &robot.fkine_all(arr(&q)).unwrap().to_vec(),
                &nums(&case["frames"])
            ) < 1e-9
        );
        assert!(
            max_diff(
                &robot.jacob0(arr(&q)).unwrap().to_vec(),
                &nums(&case["jacob0"])
            ) < 1e-9
        );
        let m = robot.manipulability(arr(&q)).unwrap();
        assert!((m - case["manipulability"].as_f64().unwrap()).abs() < 1e-9);
        // A plain JS array works as well as a Float64Array.
        let plain: Array = q.iter().map(|&x| JsValue::from(x)).collect();
        assert_eq!(
            robot.fkine(plain.into()).unwrap().to_vec(),
            robot.fkine(arr(&q)).unwrap().to_vec()
        );
    }
}

#[wasm_bindgen_test]
fn fkine_many_matches_fkine() {
    let robot = Robot::puma560();
    let qs: Vec<f64> = (0..60).map(|i| (i as f64 * 0.37).sin()).collect();
    let many = robot.fkine_many(arr(&qs)).unwrap().to_vec();
    for (k, q) in qs.chunks(6).enumerate() {
        assert_eq!(
            &many[16 * k..16 * k + 16],
            &robot.fkine(arr(q)).unwrap().to_vec()[..]
        );
    }
    let tips = robot.tip_positions(arr(&qs)).unwrap().to_vec();
    assert_eq!(tips.len(), 30);
    assert_eq!(tips[0], many[3]);
}

#[wasm_bindgen_test]
fn ikine_round_trips() {
    let robot = Robot::puma560();
    for q in [
        [0.3, -0.8, -0.9, 0.3, 0.6, 1.0],
        [-1.2, -2.0, -2.5, 1.5, -1.2, -3.0],
        [FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0, 0.0, 0.0],
    ] {
        let t = robot.fkine(arr(&q)).unwrap();
        let solutions: Array = robot
            .ikine(t.clone().into(), arr(&q))
            .unwrap()
            .unchecked_into();
        assert_eq!(solutions.length(), 8);
        let first = solutions.get(0);
        assert!(
            max_diff(&vec_of(&first, "q"), &q) < 1e-9,
            "nearest the reference first"
        );
        assert_eq!(get(&first, "withinLimits"), JsValue::TRUE);
        for s in solutions.iter() {
            let back = robot.fkine(get(&s, "q")).unwrap().to_vec();
            assert!(max_diff(&back, &t.to_vec()) < 1e-9);
            assert_eq!(get(&s, "config").as_string().unwrap().len(), 3);
            assert!(get(&s, "free").is_undefined(), "a plain object");
        }
        let config = get(&first, "config");
        let q6s = robot.ikine6s(t.into(), config, arr(&q)).unwrap().to_vec();
        assert!(max_diff(&q6s, &q) < 1e-9);
    }
}

#[wasm_bindgen_test]
fn paper_jtraj_and_trapezoidal() {
    let fx = fixture("traj");
    let robot = Robot::puma560();
    let (qa, qb) = (
        robot.named("qA".into()).unwrap(),
        robot.named("qB".into()).unwrap(),
    );
    for (key, traj) in [
        (
            "paper_A_to_B",
            jtraj(
                qa.clone().into(),
                qb.clone().into(),
                arr(&nums(&fx["paper_A_to_B"]["t"])),
                JsValue::UNDEFINED,
                JsValue::UNDEFINED,
            )
            .unwrap(),
        ),
        (
            "trapezoidal_A_to_B",
            trapezoidal(
                qa.clone().into(),
                qb.clone().into(),
                arr(&nums(&fx["trapezoidal_A_to_B"]["t"])),
            )
            .unwrap(),
        ),
    ] {
        assert_eq!(get(&traj, "n").as_f64(), Some(36.0));
        assert!(get(&traj, "free").is_undefined(), "a plain object");
        for field in ["t", "q", "qd", "qdd"] {
            assert!(
                max_diff(&vec_of(&traj, field), &nums(&fx[key][field])) < 1e-9,
                "{key}.{field}"
            );
        }
    }
    let traj = jtraj(
        qa.into(),
        qb.into(),
        arr(&nums(&fx["paper_A_to_B"]["t"])),
        JsValue::NULL,
        JsValue::NULL,
    )
    .unwrap();
    let tips = robot.tip_positions(get(&traj, "q")).unwrap().to_vec();
    assert!(max_diff(&tips, &nums(&fx["paper_A_to_B"]["tip_xyz"])) < 1e-9);
    // A sample count works too.
    let traj = jtraj(
        arr(&[0.0; 6]),
        arr(&[1.0; 6]),
        JsValue::from(5.0),
        JsValue::UNDEFINED,
        JsValue::UNDEFINED,
    )
    .unwrap();
    assert_eq!(vec_of(&traj, "t"), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
}

#[wasm_bindgen_test]
fn cartesian_paths() {
    let fx = fixture("traj");
    let robot = Robot::puma560();
    let ta = robot
        .fkine(robot.named("qA".into()).unwrap().into())
        .unwrap();
    let tb = robot
        .fkine(robot.named("qB".into()).unwrap().into())
        .unwrap();
    let t = arr(&nums(&fx["ctraj_A_to_B"]["t"]));
    let cart = ctraj(ta.clone().into(), tb.clone().into(), t.clone()).unwrap();
    assert!(max_diff(&vec_of(&cart, "T"), &nums(&fx["ctraj_A_to_B"]["T"])) < 1e-9);
    let path = robot
        .ctraj(ta.into(), tb.into(), t, JsValue::UNDEFINED)
        .unwrap();
    assert_eq!(get(&path, "n").as_f64(), Some(36.0));
    assert!(get(&path, "problems").is_array());
    assert_eq!(vec_of(&path, "q").len(), 36 * 6);
}

#[wasm_bindgen_test]
fn orientation_round_trips() {
    let r = rpy2tr(arr(&[0.1, 0.2, 0.3]), JsValue::UNDEFINED).unwrap();
    assert!(
        max_diff(
            &tr2rpy(r.into(), JsValue::UNDEFINED).unwrap().to_vec(),
            &[0.1, 0.2, 0.3]
        ) < 1e-12
    );
    let r = rpy2tr(arr(&[0.1, 0.2, 0.3]), JsValue::from("xyz")).unwrap();
    assert!(
        max_diff(
            &tr2rpy(r.clone().into(), JsValue::from("xyz"))
                .unwrap()
                .to_vec(),
            &[0.1, 0.2, 0.3]
        ) < 1e-12
    );
    assert_eq!(tr2eul(r.into()).unwrap().length(), 3);
    let p = xyz_rpy2tr(
        arr(&[0.4, -0.1, 0.25]),
        arr(&[0.1, 0.2, 0.3]),
        JsValue::UNDEFINED,
    )
    .unwrap()
    .to_vec();
    let r = rpy2tr(arr(&[0.1, 0.2, 0.3]), JsValue::UNDEFINED)
        .unwrap()
        .to_vec();
    assert_eq!([p[3], p[7], p[11]], [0.4, -0.1, 0.25]);
    assert_eq!([p[0], p[5], p[10]], [r[0], r[5], r[10]]);
    assert_js_error(
        xyz_rpy2tr(
            arr(&[0.0, f64::NAN, 0.0]),
            arr(&[0.0; 3]),
            JsValue::UNDEFINED,
        ),
        "position xyz element 2 is NaN",
    );
    assert_js_error(
        tr2rpy(arr(&[1.0; 16]), JsValue::UNDEFINED),
        "not a rigid-body transform",
    );
    assert_js_error(
        rpy2tr(arr(&[0.0, 1.0]), JsValue::from("xyz")),
        "must have 3 elements",
    );
    assert_js_error(
        rpy2tr(arr(&[0.0, 1.0, 2.0]), JsValue::from("abc")),
        "order \"abc\" not understood",
    );
}

#[wasm_bindgen_test]
fn every_bad_input_throws_a_readable_error() {
    let robot = Robot::puma560();
    assert_js_error(
        robot.fkine(arr(&[0.0; 5])),
        "must have 6 elements, but has 5",
    );
    assert_js_error(
        robot.fkine(arr(&[0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0])),
        "element 2 is NaN",
    );
    assert_js_error(
        robot.fkine(arr(&[0.0, f64::INFINITY, 0.0, 0.0, 0.0, 0.0])),
        "element 2 is Infinity",
    );
    assert_js_error(
        robot.fkine(JsValue::from_str("0,0,0,0,0,0")),
        "must be an array of numbers",
    );
    assert_js_error(robot.fkine(JsValue::NULL), "not null");
    let with_string: Array = (0..6)
        .map(|i| {
            if i == 1 {
                JsValue::from("x")
            } else {
                JsValue::from(0.0)
            }
        })
        .collect();
    assert_js_error(
        robot.fkine(with_string.into()),
        "element 2 must be a number, not a string",
    );
    assert_js_error(robot.fkine_many(arr(&[0.0; 7])), "multiple of 6");
    assert_js_error(
        robot.link_transform(JsValue::from(7.0), JsValue::from(0.0)),
        "joints are numbered 1 to 6",
    );
    let plain: Array = (0..16).map(|_| JsValue::from(0.0)).collect();
    assert_js_error(
        robot.fkine_into(arr(&[0.0; 6]), plain.into()),
        "must be a Float64Array",
    );
    assert_js_error(
        robot.fkine_into(arr(&[0.0; 6]), arr(&[0.0; 4])),
        "must have 16 elements",
    );
    let out = Float64Array::new_with_length(16);
    robot
        .fkine_into(arr(&[0.0; 6]), out.clone().into())
        .unwrap();
    assert_eq!(out.to_vec(), robot.fkine(arr(&[0.0; 6])).unwrap().to_vec());
    assert_js_error(
        robot.link_transform(JsValue::from(2.5), JsValue::from(0.0)),
        "joint index 2.5 is out of range",
    );
    let big = js_sys::BigInt64Array::new_with_length(6);
    assert_js_error(robot.fkine(big.into()), "must be an array of numbers");
    // The object stays usable after a refused call.
    assert!(robot.fkine(arr(&[0.0; 6])).is_ok());
    let f32s = js_sys::Float32Array::new_with_length(6);
    assert!(
        robot.fkine(f32s.into()).is_ok(),
        "other numeric typed arrays convert"
    );
    assert_js_error(
        robot.link_transform(JsValue::from(f64::NAN), JsValue::from(0.0)),
        "joints are numbered 1 to 6",
    );
    assert_js_error(robot.named("qX".into()), "no pose named \"qX\"");
    assert_js_error(
        robot.check_limits(arr(&[3.0, 0.0, 0.0, 0.0, 0.0, 0.0])),
        "joint 1 is 171.89°",
    );
    let far = [
        1.0, 0.0, 0.0, 2.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];
    assert_js_error(robot.ikine(arr(&far), arr(&[0.0; 6])), "out of reach");
    assert_js_error(
        robot.ikine6s(arr(&far), JsValue::UNDEFINED, JsValue::UNDEFINED),
        "out of reach",
    );
    let tb = robot
        .fkine(robot.named("qB".into()).unwrap().into())
        .unwrap();
    assert_js_error(
        robot.ikine6s(tb.clone().into(), JsValue::from("xyz"), JsValue::UNDEFINED),
        "not understood",
    );
    assert_js_error(
        Robot::puma560_as_printed().ikine6s(tb.into(), JsValue::from("lun"), JsValue::UNDEFINED),
        "outside its limits",
    );
    assert_js_error(
        robot.ikine(arr(&[0.0; 16]), arr(&[0.0; 6])),
        "not a rigid-body transform",
    );
    assert_js_error(
        Robot::from_json("{".into()),
        "robot model JSON could not be read",
    );
    assert_js_error(
        Robot::from_json("{\"name\":\"x\",\"links\":[]}".into()),
        "a robot has 1 to 12 links, this model has 0",
    );
    let five = r#"{"name":"x","links":[{"alpha":0,"a":0,"d":0,"qlim":[-1,1]},{"alpha":0,"a":0,"d":0,"qlim":[-1,1]},{"alpha":0,"a":0,"d":0,"qlim":[-1,1]},{"alpha":0,"a":0,"d":0,"qlim":[-1,1]},{"alpha":0,"a":0,"d":0,"qlim":[-1,1]}]}"#;
    // Any chain of 1 to 12 links is a robot: five joints, read at its own length.
    let five = Robot::from_json(five.into()).expect("a five-link arm");
    assert_eq!(five.dof(), 5);
    assert_js_error(
        five.fkine(arr(&[0.0; 6])),
        "must have 5 elements, but has 6",
    );
    let q = arr(&[0.0; 6]);
    assert_js_error(
        jtraj(
            q.clone(),
            q.clone(),
            arr(&[]),
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
        ),
        "at least 2 samples",
    );
    assert_js_error(
        jtraj(
            q.clone(),
            q.clone(),
            arr(&[0.0, 1.0, 0.5]),
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
        ),
        "must increase",
    );
    assert_js_error(
        jtraj(
            q.clone(),
            q.clone(),
            JsValue::from(2.5),
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
        ),
        "whole number",
    );
    assert_js_error(
        jtraj(
            q.clone(),
            q,
            JsValue::from(1.0),
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
        ),
        "at least 2 samples",
    );
    assert_js_error(time_vector(2.0.into(), 0.0.into()), "step");
}

#[wasm_bindgen_test]
fn json_round_trip_and_model_data() {
    let robot = Robot::puma560();
    let text = robot.to_json().unwrap();
    let back = Robot::from_json(text.clone().into()).unwrap();
    // The whole model survives the hand-written reader and writer.
    assert_eq!(back.to_json().unwrap(), text);
    // Defaults, as the serde derive on RobotModel has them: no offset,
    // description, convention, base, tool or named poses.
    let minimal: serde_json::Value = serde_json::from_str(&text).unwrap();
    let links: Vec<serde_json::Value> = minimal["links"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| serde_json::json!({"alpha": l["alpha"], "a": l["a"], "d": l["d"], "qlim": l["qlim"]}))
        .collect();
    let minimal = serde_json::json!({"name": "m", "links": links}).to_string();
    let m = Robot::from_json(minimal.as_str().into()).unwrap();
    let read: serde_json::Value = serde_json::from_str(&m.to_json().unwrap()).unwrap();
    assert_eq!(read["convention"], "modified");
    assert_eq!(read["named"], serde_json::json!([]));
    assert_eq!(read["links"][2]["offset"], 0.0);
    // (JSON.stringify writes 1, not 1.0.)
    let identity = serde_json::json!([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
    assert_eq!(read["base"], identity);
    assert_eq!(read["tool"], identity);
    // An unknown field in an otherwise valid model is refused, by name.
    let mut extra: serde_json::Value = serde_json::from_str(&text).unwrap();
    extra["colour"] = 1.into();
    assert_js_error(
        Robot::from_json(extra.to_string().into()),
        "unknown field \"colour\"",
    );
    assert_eq!(back.qlim().to_vec(), robot.qlim().to_vec());
    assert_eq!(robot.qlim().length(), 12);
    assert_eq!(robot.dh_table().length(), 6);
    assert_eq!(robot.named_poses().length(), 6);
    let clamp = robot.clamp(arr(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0])).unwrap();
    assert_eq!(vec_of(&clamp, "q")[2], 45f64.to_radians());
    let clamped: Array = get(&clamp, "clamped").unchecked_into();
    assert_eq!(clamped.length(), 1);
    assert_eq!(get(&clamped.get(0), "joint").as_f64(), Some(3.0));
    assert_eq!(
        get(&clamped.get(0), "bound").as_string().as_deref(),
        Some("max")
    );
    let s = robot
        .singularities(robot.named("qB".into()).unwrap().into())
        .unwrap();
    assert_eq!(get(&s, "nearWrist"), JsValue::TRUE);
}
