//! The paper's PUMA560 (Table 1) and its named poses.

use std::f64::consts::FRAC_PI_2;

use crate::robot::{DhConvention, Link, NamedPose, Robot, RobotModel, NJOINTS};

const DEG: f64 = std::f64::consts::PI / 180.0;

/// Table 1 of the paper: `(alpha_{i-1} °, a_{i-1} m, d_i m)` per joint.
pub const TABLE1_DH: [(f64, f64, f64); 6] = [
    (0.0, 0.0, 0.0),
    (-90.0, 0.0, 0.1491),
    (0.0, 0.4318, 0.0),
    (-90.0, -0.0203, 0.4331),
    (90.0, 0.0, 0.0),
    (-90.0, 0.0, 0.0),
];

/// Joint limits we use, degrees: Table 1 with joint 3 corrected to
/// −225…45° (SPEC erratum 3: the printed −45…225° excludes the paper's own
/// pose B).
pub const LIMITS_DEG: [[f64; 2]; 6] = [
    [-160.0, 160.0],
    [-225.0, 45.0],
    [-225.0, 45.0],
    [-110.0, 170.0],
    [-100.0, 100.0],
    [-266.0, 266.0],
];

/// Joint limits exactly as Table 1 prints them, degrees.
pub const LIMITS_AS_PRINTED_DEG: [[f64; 2]; 6] = [
    [-160.0, 160.0],
    [-225.0, 45.0],
    [-45.0, 225.0],
    [-110.0, 170.0],
    [-100.0, 100.0],
    [-266.0, 266.0],
];

/// The paper's pose A: all joints zero (L-shaped, forearm pointing down).
pub const QA: [f64; NJOINTS] = [0.0; 6];
/// The paper's pose B, `[π/2, 0, −π/2, 0, 0, 0]` (erratum 2: the paper
/// drops a comma): the arm stretched horizontally along +y.
pub const QB: [f64; NJOINTS] = [FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0, 0.0, 0.0];
/// Ready: upper arm and forearm pointing straight up (`q2 = q3 = −90°`).
pub const QR: [f64; NJOINTS] = [0.0, -FRAC_PI_2, -FRAC_PI_2, 0.0, 0.0, 0.0];
/// Stretched: the arm straight and horizontal along +x.
pub const QS: [f64; NJOINTS] = [0.0, 0.0, -FRAC_PI_2, 0.0, 0.0, 0.0];
/// Nominal: a pose away from the wrist, elbow and shoulder singularities.
pub const QN: [f64; NJOINTS] = [0.0, -45.0 * DEG, -30.0 * DEG, 0.0, 45.0 * DEG, 0.0];

fn named_poses() -> Vec<NamedPose> {
    let pose = |name: &str, description: &str, q: [f64; NJOINTS]| NamedPose {
        name: name.into(),
        description: description.into(),
        q: q.to_vec(),
    };
    vec![
        pose(
            "qA",
            "paper pose A: all joints zero, forearm pointing down",
            QA,
        ),
        pose(
            "qB",
            "paper pose B: arm stretched horizontally along +y",
            QB,
        ),
        pose("qz", "zero: all joints zero (same as qA)", QA),
        pose("qr", "ready: arm straight up", QR),
        pose("qs", "stretched: arm straight out along +x", QS),
        pose("qn", "nominal: away from every singularity", QN),
    ]
}

fn table1(name: &str, limits_deg: [[f64; 2]; 6]) -> Robot {
    let links = TABLE1_DH
        .iter()
        .zip(limits_deg)
        .map(|(&(alpha, a, d), [lo, hi])| Link::new(alpha * DEG, a, d, [lo * DEG, hi * DEG]))
        .collect();
    let model = RobotModel {
        name: name.into(),
        convention: DhConvention::Modified,
        links,
        named: named_poses(),
        ..RobotModel::default()
    };
    // Neither `expect` (the error's `Debug`) nor `{e}` (its `Display`):
    // either would link Rust's float formatting (~20 KB) into the wasm
    // module, which otherwise never formats a float. The tests cover it.
    match Robot::new(model) {
        Ok(robot) => robot,
        Err(_) => panic!("Table 1 is a valid model"),
    }
}

impl Default for RobotModel {
    /// No links, modified DH, identity base and tool, no named poses.
    fn default() -> Self {
        Self {
            name: String::new(),
            convention: DhConvention::default(),
            links: Vec::new(),
            base: Self::IDENTITY_ROWS,
            tool: Self::IDENTITY_ROWS,
            named: Vec::new(),
            source: String::new(),
            notes: String::new(),
            qlim_assumed: false,
        }
    }
}

impl RobotModel {
    /// The 4×4 identity written as rows.
    pub const IDENTITY_ROWS: [[f64; 4]; 4] = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
}

impl Robot {
    /// The paper's PUMA560: Table 1 in modified DH with the joint limits we
    /// use ([`LIMITS_DEG`], joint 3 corrected), no base or tool transform,
    /// and the named poses qA, qB, qz, qr, qs, qn.
    pub fn puma560() -> Robot {
        table1("PUMA560 (paper Table 1)", LIMITS_DEG)
    }

    /// Table 1 exactly as printed, joint-3 limits −45…225° included
    /// (SPEC erratum 3): pose B is out of limits under this model.
    pub fn puma560_as_printed() -> Robot {
        table1("PUMA560 (Table 1 as printed)", LIMITS_AS_PRINTED_DEG)
    }
}
