//! The toolbox's 24 DH models, bundled (`models/*.json`), against the toolbox's own numbers
//! (`tests/fixtures/dh-zoo.json`: fkine to 1e-12, jacob0 to 1e-10 at 20 random joint vectors
//! inside the limits each), and the numeric IK on the toolbox's `ikine_LM` targets
//! (`tests/fixtures/ikine-lm-baseline.json`, 50 a model): at least 99 % solved inside the limits
//! with fkine equal to the target to 1e-9, element by element.

mod common;
use common::*;
use puma_kinematics::{bundled_models, Chain, KinematicsError, NumericIk, Robot, IK_TOLERANCE};
use serde_json::Value;

fn fixture(name: &str) -> Value {
    let text = match name {
        "zoo" => include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../tests/fixtures/dh-zoo.json"
        )),
        _ => include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../tests/fixtures/ikine-lm-baseline.json"
        )),
    };
    serde_json::from_str(text).expect("fixture parses")
}

#[test]
fn every_bundled_model_loads_and_equals_the_toolboxs_fkine_and_jacob0() {
    let fx = fixture("zoo");
    let models = fx["models"].as_object().unwrap();
    let names: Vec<_> = bundled_models().collect();
    assert_eq!(names.len(), 24);
    assert_eq!(names[0], "puma560");
    let (mut worst_t, mut worst_j) = (0.0f64, 0.0f64);
    for name in &names {
        let chain = Chain::bundled(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        let want = &models[*name];
        assert_eq!(chain.dof() as u64, want["n"].as_u64().unwrap(), "{name}");
        for case in want["cases"].as_array().unwrap() {
            let q = vec_f64(&case["q"]);
            assert!(
                chain.within_limits(&q),
                "{name}: the fixture's q is inside the limits"
            );
            let t = chain.fkine(&q).unwrap();
            let dt = mat_diff(&t, &matrix4(&case["T"]));
            assert!(dt <= 1e-12, "{name}: fkine off by {dt:e}");
            let j = chain.jacob0(&q).unwrap();
            let dj = max_diff(&j, &rows(&case["jacob0"]).concat());
            assert!(dj <= 1e-10, "{name}: jacob0 off by {dj:e}");
            let m = chain.manipulability(&q).unwrap();
            assert!(
                (m - case["manipulability"].as_f64().unwrap()).abs() <= 1e-9,
                "{name}: manipulability {m}"
            );
            worst_t = worst_t.max(dt);
            worst_j = worst_j.max(dj);
        }
        // the model's JSON round-trips
        let again = Chain::new(chain.model()).unwrap();
        assert_eq!(again, chain, "{name}");
        // The Robot of the same model: the same numbers through its own link-frame updates, and
        // its smallest singular value that of nalgebra's SVD of the same Jacobian.
        let robot = Robot::bundled(name).unwrap();
        assert_eq!(robot.dof(), chain.dof());
        for case in want["cases"].as_array().unwrap() {
            let q = vec_f64(&case["q"]);
            let dt = mat_diff(&robot.fkine(&q).unwrap(), &matrix4(&case["T"]));
            assert!(dt <= 1e-12, "{name}: Robot fkine off by {dt:e}");
            let j = robot.jacob0(&q).unwrap();
            let row_major: Vec<f64> = (0..6 * chain.dof())
                .map(|i| j[(i / chain.dof(), i % chain.dof())])
                .collect();
            let dj = max_diff(&row_major, &rows(&case["jacob0"]).concat());
            assert!(dj <= 1e-10, "{name}: Robot jacob0 off by {dj:e}");
            let m = robot.manipulability(&q).unwrap();
            assert!(
                (m - case["manipulability"].as_f64().unwrap()).abs() <= 1e-9,
                "{name}: Robot manipulability {m}"
            );
            let svd = j.clone().svd(false, false).singular_values;
            let want_sv = svd.iter().copied().fold(f64::INFINITY, f64::min);
            let sv = robot.min_singular_value(&q).unwrap();
            assert!(
                (sv - want_sv).abs() <= 1e-7 * (1.0 + want_sv),
                "{name}: σ_min {sv} vs SVD {want_sv}"
            );
            let frames = robot.fkine_all(&q).unwrap();
            let chain_frames = chain.fkine_all(&q).unwrap();
            for (a, b) in frames.iter().zip(&chain_frames) {
                assert!(mat_diff(a, b) <= 1e-12, "{name}: fkine_all");
            }
        }
    }
    println!("24 models × 20 poses: fkine within {worst_t:e}, jacob0 within {worst_j:e}");
    assert!(
        matches!(Chain::bundled("ur6"), Err(KinematicsError::UnknownModel { ref known, .. }) if known.len() == 24)
    );
}

#[test]
fn the_numeric_ik_solves_99_percent_of_the_zoos_targets_to_1e_9() {
    let fx = fixture("ik");
    let options = NumericIk {
        max_solutions: 1,
        ..NumericIk::default()
    };
    let (mut solved, mut total) = (0usize, 0usize);
    let mut report = Vec::new();
    for name in bundled_models() {
        let chain = Chain::bundled(name).unwrap();
        let targets = fx["models"][name]["targets"].as_array().unwrap();
        let mut ok = 0;
        for target in targets {
            let t = matrix4(&target["T"]);
            let q0 = vec_f64(&target["q0"]);
            let found = chain.ikine_numeric(&t, &q0, &options).unwrap();
            if let Some(q) = found.first() {
                assert!(chain.within_limits(q), "{name}");
                assert!(
                    mat_diff(&chain.fkine(q).unwrap(), &t) <= IK_TOLERANCE,
                    "{name}"
                );
                ok += 1;
            }
        }
        report.push(format!("{name} {ok}/{}", targets.len()));
        solved += ok;
        total += targets.len();
    }
    println!("numeric IK: {solved}/{total} ({})", report.join(", "));
    assert!(
        solved as f64 >= 0.99 * total as f64,
        "{solved}/{total}: {}",
        report.join(", ")
    );
}
