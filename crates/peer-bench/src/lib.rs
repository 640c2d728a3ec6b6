//! The speed peer, `rs-opw-kinematics`, configured as the paper's Table 1,
//! and the shared pieces of its comparison with `puma-kinematics`: the
//! random poses both solve and the check that both give the same answers.
//!
//! Run the comparison with
//! `cargo run --release -p puma-peer-bench -- [rounds] [poses]`.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use puma_kinematics::nalgebra::Matrix4;
use puma_kinematics::{Joints, Robot};
use rs_opw_kinematics::glam::{DMat3, DQuat, DVec3};
use rs_opw_kinematics::kinematics_impl::OPWKinematics;
use rs_opw_kinematics::parameters::opw_kinematics::Parameters;
use rs_opw_kinematics::pose::Pose;

/// Table 1 in OPW parameters (all lengths in metres).
///
/// OPW puts frame 0 at the base, joint 2 `c1` above it and `a1` out along x,
/// with `b` sideways; `c2` is the upper arm, `a2` the elbow's offset and `c3`
/// the forearm to the wrist centre, `c4` the wrist to the flange. Table 1's
/// frame 0 is at the shoulder (`c1 = 0`), with no shoulder length (`a1 = 0`)
/// and the shoulder offset `d2 = 0.1491` sideways (`b`). The upper arm is
/// `a2 = 0.4318` (`c2`), the forearm `d4 = 0.4331` (`c3`), and Table 1's
/// `a3 = −0.0203` is the elbow offset, which OPW counts the other way
/// (`a2 = +0.0203`). The wrist ends at frame 6's origin (`c4 = 0`).
///
/// Angles: the peer turns a joint value into its own angle as
/// `θ_opw = sign · q − offset`. OPW's zero pose has the upper arm and the
/// forearm straight up; Table 1's has the upper arm horizontal and the
/// forearm hanging down, a quarter turn further at each of joints 2 and 3
/// (`θ_opw = q + π/2`, offsets −π/2). Joint 4's zero is half a turn round
/// from OPW's (`θ_opw = q − π`, offset π), and joint 5's axis points the
/// other way (sign −1). `tests/same_answers.rs` checks all of it numerically:
/// on 4,000 random poses the peer's `forward` equals our `fkine` to 1e-15
/// and its eight `inverse` solutions are ours to about 1e-11 rad.
pub fn table1_parameters() -> Parameters {
    Parameters {
        a1: 0.0,
        a2: 0.0203,
        b: 0.1491,
        c1: 0.0,
        c2: 0.4318,
        c3: 0.4331,
        c4: 0.0,
        offsets: [0.0, -FRAC_PI_2, -FRAC_PI_2, PI, 0.0, 0.0],
        sign_corrections: [1, 1, 1, 1, -1, 1],
        dof: 6,
    }
}

/// The peer solver for Table 1.
pub fn peer() -> OPWKinematics {
    OPWKinematics::new(table1_parameters())
}

/// SplitMix64: small, portable, deterministic (as `tests/common` uses).
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

/// The seed of every comparison, so runs see the same poses.
pub const SEED: u64 = 0x5EED_0560;

/// `n` joint vectors uniformly inside `robot`'s limits.
pub fn random_joints(robot: &Robot, n: usize, seed: u64) -> Vec<Joints> {
    let mut rng = Rng::new(seed);
    let lim = robot.qlim();
    (0..n)
        .map(|_| Joints::from_fn(robot.dof(), |i| rng.uniform(lim[i][0], lim[i][1])))
        .collect()
}

/// `q` as the peer's joint vector (six values; panics for another length).
pub fn six(q: &[f64]) -> [f64; 6] {
    q.try_into().expect("six joint values")
}

/// Our 4×4 target as the peer's pose (translation and unit quaternion).
pub fn to_pose(t: &Matrix4<f64>) -> Pose {
    let col = |c: usize| DVec3::new(t[(0, c)], t[(1, c)], t[(2, c)]);
    let rotation = DQuat::from_mat3(&DMat3::from_cols(col(0), col(1), col(2)));
    Pose::from_parts(col(3), rotation)
}

/// The peer's pose as a 4×4 homogeneous matrix.
pub fn to_matrix(pose: &Pose) -> Matrix4<f64> {
    let r = DMat3::from_quat(pose.rotation);
    let p = pose.translation;
    let cols = [r.x_axis, r.y_axis, r.z_axis, p];
    Matrix4::from_fn(|i, j| match (i, j) {
        (3, 3) => 1.0,
        (3, _) => 0.0,
        (i, j) => cols[j][i],
    })
}

/// `a − b` reduced to (−π, π].
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    if d > PI {
        d - TAU
    } else {
        d
    }
}

/// The largest joint difference, modulo 2π, between two solution sets when
/// each solution of one is paired with its nearest in the other, or `None`
/// when the sets differ in size or two solutions pair with the same one.
pub fn set_distance(ours: &[impl AsRef<[f64]>], theirs: &[impl AsRef<[f64]>]) -> Option<f64> {
    if ours.len() != theirs.len() {
        return None;
    }
    let dist = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| angle_diff(*x, *y).abs())
            .fold(0.0, f64::max)
    };
    let mut used = vec![false; theirs.len()];
    let mut worst = 0.0f64;
    for a in ours {
        let (k, d) = theirs
            .iter()
            .enumerate()
            .map(|(k, b)| (k, dist(a.as_ref(), b.as_ref())))
            .min_by(|x, y| x.1.total_cmp(&y.1))?;
        if std::mem::replace(&mut used[k], true) {
            return None;
        }
        worst = worst.max(d);
    }
    Some(worst)
}

/// What [`compare`] found over a set of poses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Agreement {
    /// Largest elementwise difference between our `fkine` and the peer's `forward`.
    pub fkine: f64,
    /// Largest joint difference (rad, modulo 2π) between the solution sets.
    pub ikine: f64,
    /// Poses whose solution sets differ in size or pairing.
    pub mismatched: usize,
}

/// Compares our forward and inverse kinematics with the peer's on `qs`.
pub fn compare(robot: &Robot, peer: &OPWKinematics, qs: &[Joints]) -> Agreement {
    use rs_opw_kinematics::kinematic_traits::Kinematics;
    let mut out = Agreement {
        fkine: 0.0,
        ikine: 0.0,
        mismatched: 0,
    };
    for q in qs {
        let t = robot.fkine(q).expect("finite joints");
        let theirs = to_matrix(&peer.forward(&six(q)));
        out.fkine = out.fkine.max((t - theirs).abs().max());
        let ours: Vec<Joints> = robot
            .ikine(&t, &[0.0; 6])
            .expect("reachable")
            .iter()
            .map(|s| s.q)
            .collect();
        match set_distance(&ours, &peer.inverse(&to_pose(&t))) {
            Some(d) => out.ikine = out.ikine.max(d),
            None => out.mismatched += 1,
        }
    }
    out
}
