//! Times `Robot::ikine_lm` (the toolbox's `ikine_LM` for any arm) on the Robotics Toolbox's own
//! targets — `tests/fixtures/ikine-lm-baseline.json`, 50 a model for its 24 DH arms, each seeded
//! from the `q0` the toolbox was — and prints the mean time a solve per arm and over all, with
//! how many it solved to 1e-9 inside the limits. A quick probe for tuning the solver; the
//! benchmarks of record are `cargo bench -p puma-kinematics --bench numeric_ik` and
//! `node tests/bench-wasm.mjs ikineLM`.
//!
//! `cargo run --release -p puma-kinematics --example lm_probe`

use puma_kinematics::nalgebra::Matrix4;
use puma_kinematics::{Robot, IK_TOLERANCE};
use serde_json::Value;

fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(items) => items.iter().flat_map(numbers).collect(),
        other => vec![other.as_f64().expect("a number")],
    }
}

fn main() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/fixtures/ikine-lm-baseline.json"
    );
    let text = std::fs::read_to_string(path).expect("the fixture");
    let fixture: Value = serde_json::from_str(&text).expect("JSON");
    let (mut total, mut count, mut solved) = (std::time::Duration::ZERO, 0, 0);
    for (name, model) in fixture["models"].as_object().expect("models") {
        let robot = Robot::bundled(name).expect("a bundled arm");
        let targets: Vec<(Matrix4<f64>, Vec<f64>)> = model["targets"]
            .as_array()
            .expect("targets")
            .iter()
            .map(|t| {
                (
                    Matrix4::from_row_slice(&numbers(&t["T"])),
                    numbers(&t["q0"]),
                )
            })
            .collect();
        let start = std::time::Instant::now();
        const ROUNDS: usize = 5;
        for _ in 0..ROUNDS {
            for (t, q0) in &targets {
                std::hint::black_box(robot.ikine_lm(t, q0).ok());
            }
        }
        let elapsed = start.elapsed();
        for (t, q0) in &targets {
            if let Ok(s) = robot.ikine_lm(t, q0) {
                let gap = (robot.fkine(&s.q).expect("finite") - t).abs().max();
                solved += usize::from(s.within_limits && gap <= IK_TOLERANCE);
            }
        }
        let n = ROUNDS * targets.len();
        println!(
            "{name:10} {:8.1} µs",
            elapsed.as_secs_f64() * 1e6 / n as f64
        );
        total += elapsed;
        count += targets.len();
    }
    let mean = total.as_secs_f64() * 1e6 / (5 * count) as f64;
    println!("mean {mean:.1} µs a solve; solved {solved} of {count} to 1e-9 inside the limits");
}
