//! The manipulator Jacobian, manipulability and nearness to singularities.

use nalgebra::{Matrix6xX, Vector3};

use crate::error::Result;
use crate::joints::{Joints, PerJoint};
use crate::robot::{DhConvention, JointKind, Robot};
use crate::transform::Frame;

/// Distance from each of the PUMA's three singularities, for the page's
/// warnings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Singularities {
    /// Wrist: |θ5| from the nearest multiple of π, rad. At 0 joints 4 and 6
    /// are aligned and only `q4 + q6` is determined.
    pub wrist: f64,
    /// Elbow: how far the elbow angle is from the stretched or folded arm,
    /// rad (angle between the upper arm and the elbow→wrist line, from 0 or π).
    pub elbow: f64,
    /// Shoulder: horizontal distance of the wrist centre from the vertical
    /// plane through the waist axis and the shoulder offset, m. At 0 the two
    /// shoulder solutions meet.
    pub shoulder: f64,
}

impl Singularities {
    /// Threshold for "near the wrist singularity", rad (5°).
    pub const WRIST_NEAR: f64 = 5.0 * std::f64::consts::PI / 180.0;
    /// Threshold for "near the elbow singularity", rad (5°).
    pub const ELBOW_NEAR: f64 = 5.0 * std::f64::consts::PI / 180.0;
    /// Threshold for "near the shoulder singularity", m (5 cm).
    pub const SHOULDER_NEAR: f64 = 0.05;

    /// Whether the wrist is within [`Self::WRIST_NEAR`] of its singularity.
    pub fn near_wrist(&self) -> bool {
        self.wrist < Self::WRIST_NEAR
    }
    /// Whether the elbow is within [`Self::ELBOW_NEAR`] of its singularity.
    pub fn near_elbow(&self) -> bool {
        self.elbow < Self::ELBOW_NEAR
    }
    /// Whether the shoulder is within [`Self::SHOULDER_NEAR`] of its singularity.
    pub fn near_shoulder(&self) -> bool {
        self.shoulder < Self::SHOULDER_NEAR
    }
}

impl Robot {
    /// The 6 × n Jacobian in the world (base) frame, toolbox `jacob0`: rows
    /// `vx vy vz ωx ωy ωz` (m/s and rad/s per rad/s, or per m/s of a prismatic joint), one
    /// column per joint, for the tool point.
    ///
    /// # Errors
    /// As [`Robot::fkine`].
    pub fn jacob0(&self, q: &[f64]) -> Result<Matrix6xX<f64>> {
        let q = self.joints(q)?;
        let mut j = Matrix6xX::zeros(q.len());
        self.pose_and_jacobian_of(&q, |r, c, v| j[(r, c)] = v);
        Ok(j)
    }

    /// The tool's world pose at `q` and every element `(row, column, value)` of the 6 × n
    /// world Jacobian there, from one pass over the link frames.
    #[inline]
    pub(crate) fn pose_and_jacobian_of(
        &self,
        q: &[f64],
        mut set: impl FnMut(usize, usize, f64),
    ) -> Frame {
        let mut chain = self.link_frames_of(q);
        if let Some(base) = &self.base_frame {
            for f in chain.iter_mut() {
                *f = base.compose(f);
            }
        }
        let base = self.base_frame.unwrap_or(Frame::IDENTITY);
        let n = chain.len();
        let flange = match &self.tool_frame {
            Some(tool) => chain[n - 1].compose(tool),
            None => chain[n - 1],
        };
        let tip = flange.p;
        for (i, link) in self.links().iter().enumerate() {
            // The axis of joint i: z of frame i (modified) or of frame i−1 (standard).
            let frame = match self.convention() {
                DhConvention::Modified => &chain[i],
                DhConvention::Standard if i == 0 => &base,
                DhConvention::Standard => &chain[i - 1],
            };
            let z: Vector3<f64> = frame.r.column(2).into_owned() * link.sign();
            let (v, w) = match link.kind {
                JointKind::Revolute => (z.cross(&(tip - frame.p)), z),
                JointKind::Prismatic => (z, Vector3::zeros()),
            };
            for r in 0..3 {
                set(r, i, v[r]);
                set(r + 3, i, w[r]);
            }
        }
        flange
    }

    /// Yoshikawa's manipulability `sqrt(det(J Jᵀ))` (toolbox `manipulability`) of the world
    /// Jacobian: for six joints computed as `|det J|`, which equals it for the square
    /// Jacobian and keeps its last digits near a singularity, where `det(J Jᵀ)`'s rounding
    /// would show as ~1e-9 instead of 0; 0 for fewer than six joints (`J Jᵀ` is singular).
    ///
    /// # Errors
    /// As [`Robot::fkine`].
    pub fn manipulability(&self, q: &[f64]) -> Result<f64> {
        Ok(yoshikawa(&self.jacob0(q)?))
    }

    /// The world Jacobian's smallest singular value at `q` (m/s per rad/s): 0 at a
    /// singularity, for any arm the distance from one; for fewer than six joints the
    /// smallest of its `n` singular values (the directions it can move in).
    ///
    /// # Errors
    /// As [`Robot::fkine`].
    pub fn min_singular_value(&self, q: &[f64]) -> Result<f64> {
        let j = self.jacob0(q)?;
        let n = j.ncols();
        // σ_min² is the smallest eigenvalue of Jᵀ J (n ≤ 6) or of J Jᵀ (n > 6), at most 6 × 6.
        let k = n.min(6);
        let mut g = [[0.0; 6]; 6];
        for (r, row) in g.iter_mut().enumerate().take(k) {
            for (c, v) in row.iter_mut().enumerate().take(k) {
                *v = if n <= 6 {
                    (0..6).map(|i| j[(i, r)] * j[(i, c)]).sum()
                } else {
                    (0..n).map(|i| j[(r, i)] * j[(c, i)]).sum()
                };
            }
        }
        Ok(smallest_eigenvalue(&mut g, k).max(0.0).sqrt())
    }

    /// How near `q` is to the wrist, elbow and shoulder singularities: `None` for an arm
    /// that is not of the PUMA family, whose geometry names none (use
    /// [`Robot::manipulability`] and [`Robot::min_singular_value`] there).
    ///
    /// # Errors
    /// As [`Robot::fkine`].
    pub fn singularities(&self, q: &[f64]) -> Result<Option<Singularities>> {
        let q = self.joints(q)?;
        if self.puma.is_err() {
            return Ok(None);
        }
        self.singularities_of(&q).map(Some)
    }

    /// [`Robot::singularities`] of a validated joint vector.
    #[inline(never)] // ~1 KB of wasm per inlined copy; called twice per jog step
    pub(crate) fn singularities_of(&self, q: &Joints) -> Result<Singularities> {
        Ok(self.singularities_and_chain(q)?.0)
    }

    /// [`Robot::singularities_of`] and the frames `0T1 … 0T6` it computes
    /// on the way (for the collision check of a jog).
    pub(crate) fn singularities_and_chain(
        &self,
        q: &[f64],
    ) -> Result<(Singularities, PerJoint<Frame>)> {
        let g = self.ik_geometry()?;
        let wrist = off_pi(g.canonical(4, q[4]));
        // Elbow: a3 c3 − d4 s3 = R cos(θ3 + φ), stretched or folded where sin(θ3 + φ) = 0.
        let elbow = off_pi(g.canonical(2, q[2]) + g.elbow_phase());
        // Shoulder: the wrist centre's reach X along x1 (the two solutions meet at X = 0).
        let chain = self.link_frames_of(q);
        let wrist_centre = chain[3].p;
        let x1: Vector3<f64> = chain[0].r.column(0).into_owned();
        let shoulder = wrist_centre.dot(&x1).abs();
        let singularities = Singularities {
            wrist,
            elbow,
            shoulder,
        };
        Ok((singularities, chain))
    }
}

/// Yoshikawa's manipulability of a 6 × n Jacobian (see [`Robot::manipulability`]).
pub(crate) fn yoshikawa(j: &Matrix6xX<f64>) -> f64 {
    match j.ncols() {
        6 => j.fixed_columns::<6>(0).into_owned().determinant().abs(),
        n if n < 6 => 0.0,
        // J Jᵀ by hand into a fixed 6 × 6: a dynamic product linked a general matrix multiply
        // into the wasm module (3 KB).
        n => nalgebra::Matrix6::from_fn(|r, c| (0..n).map(|i| j[(r, i)] * j[(c, i)]).sum::<f64>())
            .determinant()
            .max(0.0)
            .sqrt(),
    }
}

/// The smallest eigenvalue of the symmetric `k × k` top-left block of `a` (k ≤ 6), by cyclic
/// Jacobi rotations (destroys `a`). Written out rather than nalgebra's SVD or symmetric eigen
/// decomposition, which cost the wasm module 9 KB (twiggy, 2026-12-21) for a 6 × 6 at most;
/// converges to the last digits in a handful of sweeps.
fn smallest_eigenvalue(a: &mut [[f64; 6]; 6], k: usize) -> f64 {
    for _sweep in 0..50 {
        let off: f64 = (0..k)
            .flat_map(|p| (0..k).filter(move |&q| q != p).map(move |q| (p, q)))
            .map(|(p, q)| a[p][q] * a[p][q])
            .sum();
        let scale: f64 = (0..k).map(|p| a[p][p] * a[p][p]).sum();
        if off <= 1e-30 * scale || off == 0.0 {
            break;
        }
        for p in 0..k {
            for q in p + 1..k {
                if a[p][q] == 0.0 {
                    continue;
                }
                // The rotation that zeroes a[p][q] (Golub & Van Loan, the symmetric Schur step).
                let tau = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = tau.signum() / (tau.abs() + (1.0 + tau * tau).sqrt());
                let t = if tau == 0.0 { 1.0 } else { t };
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = t * c;
                for row in a.iter_mut().take(k) {
                    let (arp, arq) = (row[p], row[q]);
                    row[p] = c * arp - s * arq;
                    row[q] = s * arp + c * arq;
                }
                let (rp, rq) = (a[p], a[q]);
                for r in 0..k {
                    a[p][r] = c * rp[r] - s * rq[r];
                    a[q][r] = s * rp[r] + c * rq[r];
                }
            }
        }
    }
    (0..k).map(|p| a[p][p]).fold(f64::INFINITY, f64::min)
}

/// How far `x` (rad) is from the nearest multiple of π, in [0, π/2]: what
/// `asin(|sin x|)` is, by reduction instead of two calls to libm (which in
/// wasm are software and were a third of a jog step).
fn off_pi(x: f64) -> f64 {
    let k = (x / std::f64::consts::PI + 0.5).floor();
    (x - k * std::f64::consts::PI).abs()
}

impl crate::numeric_ik::Kinematic for Robot {
    fn links(&self) -> &[crate::Link] {
        Robot::links(self)
    }
    // (q is the arm's length: the solver's own vectors)
    fn pose(&self, q: &[f64]) -> nalgebra::Matrix4<f64> {
        self.tool_frame_of(q).to_matrix()
    }
    fn pose_and_jacobian(&self, q: &[f64], j: &mut [f64]) -> nalgebra::Matrix4<f64> {
        let n = q.len();
        self.pose_and_jacobian_of(q, |r, c, v| j[r * n + c] = v)
            .to_matrix()
    }
}

#[cfg(test)]
mod tests {
    use super::smallest_eigenvalue;

    #[test]
    fn jacobi_finds_the_smallest_eigenvalue() {
        // diag(4, 1, 9) turned by a rotation: eigenvalues 1, 4, 9.
        let (c, s) = (0.6_f64, 0.8_f64);
        let r = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
        let d = [4.0, 1.0, 9.0];
        let mut a = [[0.0; 6]; 6];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] = (0..3).map(|k| r[i][k] * d[k] * r[j][k]).sum();
            }
        }
        assert!((smallest_eigenvalue(&mut a, 3) - 1.0).abs() < 1e-14);
        let mut zero = [[0.0; 6]; 6];
        zero[0][0] = 2.0;
        assert_eq!(smallest_eigenvalue(&mut zero, 2), 0.0);
    }
}
