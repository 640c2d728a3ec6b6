//! Shared test support: the toolbox fixtures, a portable PRNG and
//! comparison helpers. Used by the native and the wasm32 test runs alike.
#![allow(dead_code)]

use puma_kinematics::nalgebra::Matrix4;
use serde_json::Value;

/// `fixtures/fk.json` from the Robotics Toolbox for Python.
pub fn fk_fixture() -> Value {
    serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/fixtures/fk.json"
    )))
    .expect("fk.json parses")
}

/// `fixtures/traj.json` from the Robotics Toolbox for Python.
pub fn traj_fixture() -> Value {
    serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/fixtures/traj.json"
    )))
    .expect("traj.json parses")
}

pub fn vec_f64(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

pub fn joints(v: &Value) -> [f64; 6] {
    vec_f64(v).try_into().expect("six values")
}

pub fn rows(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().expect("array").iter().map(vec_f64).collect()
}

pub fn matrix4(v: &Value) -> Matrix4<f64> {
    let r = rows(v);
    Matrix4::from_fn(|i, j| r[i][j])
}

/// Largest absolute elementwise difference.
pub fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "lengths differ");
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

pub fn mat_diff(a: &Matrix4<f64>, b: &Matrix4<f64>) -> f64 {
    (a - b).abs().max()
}

/// Position (m) and rotation (max element of Rᵀ_a R_b − I) differences.
pub fn pose_error(a: &Matrix4<f64>, b: &Matrix4<f64>) -> (f64, f64) {
    let dp = (a.fixed_view::<3, 1>(0, 3) - b.fixed_view::<3, 1>(0, 3)).norm();
    let ra = a.fixed_view::<3, 3>(0, 0);
    let rb = b.fixed_view::<3, 3>(0, 0);
    let dr = (ra.transpose() * rb - puma_kinematics::nalgebra::Matrix3::identity())
        .abs()
        .max();
    (dp, dr)
}

/// Angle difference reduced to (−π, π].
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

/// SplitMix64: small, portable, deterministic (same sequence natively and in wasm).
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

/// Declares a test that runs natively and under wasm-bindgen-test.
#[macro_export]
macro_rules! both {
    ($(#[$m:meta])* fn $name:ident() $body:block) => {
        $(#[$m])*
        #[cfg_attr(not(target_arch = "wasm32"), test)]
        #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
        fn $name() $body
    };
}

/// The issue's example program.
pub fn example_program() -> puma_kinematics::Program {
    puma_kinematics::Program::from_json(
        r#"{ "format": "puma-pendant-program", "version": 1, "robot": "puma560",
      "points": [ { "name": "P1", "q": [0, 0, 0, 0, 0, 0] }, { "name": "P2", "q": [1.5708, 0, -1.5708, 0, 0, 0] } ],
      "start": "P1",
      "moves": [ { "type": "MoveJ", "to": "P2", "duration": 1.96 },
                 { "type": "MoveL", "to": "P1", "duration": 2.5 },
                 { "type": "Wait", "duration": 0.5 } ] }"#,
    )
    .unwrap()
}

/// A pose with the shoulder and elbow near their lower limits (where the wrist and forearm come
/// down by the pedestal), the rest spread: most collisions inside the limits happen here.
pub fn near_pedestal(rng: &mut Rng, lim: &[[f64; 2]]) -> [f64; 6] {
    [
        rng.uniform(-0.5, 0.5),
        lim[1][0] + rng.uniform(0.0, 0.8),
        lim[2][0] + rng.uniform(0.0, 0.8),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.5, 1.5),
        rng.uniform(-1.0, 1.0),
    ]
}
