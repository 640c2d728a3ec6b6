//! Orientation conversions for the readouts (toolbox `tr2rpy`, `tr2eul`,
//! `rpy2tr`, `eul2tr`). Angles in radians.

use std::str::FromStr;

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::error::KinematicsError;

/// The order of the roll-pitch-yaw rotations, as the toolbox names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RpyOrder {
    /// `'zyx'`, the toolbox default: `R = Rz(yaw) · Ry(pitch) · Rx(roll)`.
    #[default]
    Zyx,
    /// `'xyz'` (for an arm's gripper): `R = Rx(yaw) · Ry(pitch) · Rz(roll)`.
    Xyz,
}

impl FromStr for RpyOrder {
    type Err = KinematicsError;
    /// Accepts `"zyx"`/`"vehicle"` and `"xyz"`/`"arm"`; anything else is
    /// [`KinematicsError::BadRpyOrder`].
    fn from_str(s: &str) -> Result<Self, KinematicsError> {
        match s {
            "zyx" | "vehicle" => Ok(Self::Zyx),
            "xyz" | "arm" => Ok(Self::Xyz),
            _ => Err(KinematicsError::BadRpyOrder {
                given: s.to_owned(),
            }),
        }
    }
}

fn rot(t: &Matrix4<f64>) -> Matrix3<f64> {
    t.fixed_view::<3, 3>(0, 0).into_owned()
}

fn rx(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}
fn ry(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}
fn rz(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

fn homogeneous(r: Matrix3<f64>) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    t
}

/// Below this |cos pitch| (or |sin θ| for Euler angles) the decomposition is
/// at its singularity and the first angle is set to zero, as the toolbox does.
const GIMBAL_EPS: f64 = 1e-12;

/// Roll, pitch, yaw `[r, p, y]` of the rotation part of `t` (toolbox
/// `tr2rpy`). Pitch is in [−π/2, π/2]; at |pitch| = π/2 roll is 0 and the
/// whole rotation about the aligned axes is put in yaw.
pub fn tr2rpy(t: &Matrix4<f64>, order: RpyOrder) -> [f64; 3] {
    let r = rot(t);
    match order {
        RpyOrder::Zyx => {
            // R = Rz(y) Ry(p) Rx(r): R20 = −sin p.
            let cp = (r[(0, 0)] * r[(0, 0)] + r[(1, 0)] * r[(1, 0)]).sqrt();
            let pitch = (-r[(2, 0)]).atan2(cp);
            if cp < GIMBAL_EPS {
                // Rz(y) Ry(±π/2) Rx(r) depends on y ∓ r only: put it all in yaw.
                let yaw = (-r[(0, 1)]).atan2(r[(1, 1)]);
                [0.0, pitch, yaw]
            } else {
                [
                    r[(2, 1)].atan2(r[(2, 2)]),
                    pitch,
                    r[(1, 0)].atan2(r[(0, 0)]),
                ]
            }
        }
        RpyOrder::Xyz => {
            // R = Rx(y) Ry(p) Rz(r): R02 = sin p.
            let cp = (r[(0, 0)] * r[(0, 0)] + r[(0, 1)] * r[(0, 1)]).sqrt();
            let pitch = r[(0, 2)].atan2(cp);
            if cp < GIMBAL_EPS {
                [0.0, pitch, r[(2, 1)].atan2(r[(1, 1)])]
            } else {
                [
                    (-r[(0, 1)]).atan2(r[(0, 0)]),
                    pitch,
                    (-r[(1, 2)]).atan2(r[(2, 2)]),
                ]
            }
        }
    }
}

/// The homogeneous transform (zero translation) of roll, pitch, yaw (toolbox
/// `rpy2tr`), the inverse of [`tr2rpy`].
pub fn rpy2tr(rpy: [f64; 3], order: RpyOrder) -> Matrix4<f64> {
    let [roll, pitch, yaw] = rpy;
    homogeneous(match order {
        RpyOrder::Zyx => rz(yaw) * ry(pitch) * rx(roll),
        RpyOrder::Xyz => rx(yaw) * ry(pitch) * rz(roll),
    })
}

/// The pose at position `xyz` (m) with roll-pitch-yaw orientation `rpy`:
/// toolbox `transl(xyz) * rpy2tr(rpy, order)`, the inverse of reading the
/// translation column and [`tr2rpy`].
pub fn xyz_rpy2tr(xyz: [f64; 3], rpy: [f64; 3], order: RpyOrder) -> Matrix4<f64> {
    let mut t = rpy2tr(rpy, order);
    t.fixed_view_mut::<3, 1>(0, 3).copy_from_slice(&xyz);
    t
}

/// ZYZ Euler angles `[φ, θ, ψ]` with `R = Rz(φ) · Ry(θ) · Rz(ψ)` (toolbox
/// `tr2eul`), θ in [0, π]. At θ = 0 or π, φ is 0 and the rotation is in ψ.
pub fn tr2eul(t: &Matrix4<f64>) -> [f64; 3] {
    let r = rot(t);
    let st = (r[(0, 2)] * r[(0, 2)] + r[(1, 2)] * r[(1, 2)]).sqrt();
    let theta = st.atan2(r[(2, 2)]);
    if st < GIMBAL_EPS {
        // Rz(φ) Ry(0 or π) Rz(ψ): with φ = 0, R = Ry(θ) Rz(ψ).
        let psi = r[(1, 0)].atan2(r[(1, 1)]);
        [0.0, theta, psi]
    } else {
        [
            r[(1, 2)].atan2(r[(0, 2)]),
            theta,
            r[(2, 1)].atan2(-r[(2, 0)]),
        ]
    }
}

/// The homogeneous transform (zero translation) of ZYZ Euler angles (toolbox
/// `eul2tr`), the inverse of [`tr2eul`].
pub fn eul2tr(eul: [f64; 3]) -> Matrix4<f64> {
    homogeneous(rz(eul[0]) * ry(eul[1]) * rz(eul[2]))
}

/// The columns n, o, a (normal, orientation, approach) of the rotation part
/// of `t`, as the toolbox's teach panel shows them.
pub fn noa(t: &Matrix4<f64>) -> [[f64; 3]; 3] {
    std::array::from_fn(|c| std::array::from_fn(|r| t[(r, c)]))
}

/// How far pose `b` is from pose `a`: `(position, angle)`, the distance
/// between their origins (m) and the angle of the rotation `Raᵀ·Rb` that
/// turns one orientation into the other (rad, in [0, π]) — the toolbox's
/// `norm(transl(a) - transl(b))` and `angle(UnitQuaternion(Raᵀ·Rb))`.
///
/// The angle is `atan2(|vee(R − Rᵀ)| / 2, (trace R − 1) / 2)` for `R = Raᵀ·Rb`,
/// accurate near 0 and near π (an `acos` of the trace loses half its digits
/// at small angles, which is where a goal tolerance of 2° lives).
pub fn pose_distance(a: &Matrix4<f64>, b: &Matrix4<f64>) -> (f64, f64) {
    let d = Vector3::new(
        a[(0, 3)] - b[(0, 3)],
        a[(1, 3)] - b[(1, 3)],
        a[(2, 3)] - b[(2, 3)],
    );
    let r = rot(a).transpose() * rot(b);
    let v = Vector3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    );
    let sin = v.norm() / 2.0;
    let cos = (r.trace() - 1.0) / 2.0;
    (d.norm(), crate::math::atan2(sin, cos))
}

#[cfg(test)]
mod distance_tests {
    use super::*;

    #[test]
    fn pose_distance_is_the_translation_and_the_rotation_angle() {
        let a = xyz_rpy2tr([0.1, -0.2, 0.3], [0.3, -0.4, 1.1], RpyOrder::Zyx);
        for &angle in &[
            0.0,
            1e-9,
            1e-4,
            0.0349,
            1.0,
            3.0,
            std::f64::consts::PI - 1e-7,
        ] {
            // b = a · Trans(0.003, 0.004, 0) · Rot(axis, angle): 5 mm away, `angle` turned.
            let axis = Vector3::new(1.0, 2.0, -2.0).normalize();
            let r =
                nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(axis), angle);
            let mut step = Matrix4::identity();
            step.fixed_view_mut::<3, 3>(0, 0).copy_from(r.matrix());
            step[(0, 3)] = 0.003;
            step[(1, 3)] = 0.004;
            let b = a * step;
            let (pos, ang) = pose_distance(&a, &b);
            assert!((pos - 0.005).abs() < 1e-15, "{pos}");
            assert!(
                (ang - angle).abs() <= 1e-15 + 1e-14 * angle,
                "{angle}: {ang}"
            );
            let (pos2, ang2) = pose_distance(&b, &a);
            assert!((pos2 - pos).abs() < 1e-16 && (ang2 - ang).abs() < 1e-14);
        }
    }
}
