//! Numeric inverse kinematics for any [`Chain`]: Levenberg–Marquardt on the pose error, inside
//! the joint limits, seeded from the caller's `qref` and then from seeds spread over the limits,
//! returning every distinct solution found (the IK panel's ghost arms), nearest `qref` first.
//!
//! The pose error is the toolbox's (`ikine_LM`'s): the translation difference and the
//! rotation `R_target · Rᵀ` as an angle-axis vector, both in the world frame. A step solves
//! the damped normal equations in task space, `Δq = Jᵀ (J Jᵀ + λ I₆)⁻¹ e` (a 6 × 6 Cholesky
//! for any number of joints: the same step as `(JᵀJ + λI)⁻¹ Jᵀ e`), is projected into the
//! joint limits (a revolute joint first tries a whole turn back into its range), and is taken
//! only when it lowers the error (λ shrinks threefold then, and grows fourfold on a refused
//! step), so near a solution it is Gauss–Newton and converges quadratically. A chain of fewer
//! than six joints converges to the pose it can reach (exactly, for a target its own `fkine`
//! made); one of more takes the solution its projected steps lead to, inside the limits.

use nalgebra::{Matrix4, Matrix6, Vector3, Vector6};

use crate::chain::Chain;
use crate::error::{check_finite, Result};
use crate::joints::MAX_LINKS;
use crate::robot::JointKind;
use crate::robot::Link;
use crate::transform::transform_from_row_major;

/// How close `fkine(solution)` is to the target for a solution to count: every element of the
/// 4 × 4 pose (m for the translation) within this.
pub const IK_TOLERANCE: f64 = 1e-9;

/// Options of [`Chain::ikine_numeric`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NumericIk {
    /// Seeds tried after `qref` (spread over the joint limits, the same every call).
    pub restarts: usize,
    /// The most LM iterations from one seed (refused steps included).
    pub max_iterations: usize,
    /// Stop as soon as this many distinct solutions are found (`usize::MAX`: try every seed).
    pub max_solutions: usize,
}

impl Default for NumericIk {
    /// 100 restarts (as the toolbox's `ikine_LM`), 100 iterations each, every seed tried.
    fn default() -> Self {
        Self {
            restarts: 100,
            max_iterations: 100,
            max_solutions: usize::MAX,
        }
    }
}

/// Stop iterating once the pose error's norm is below this (m and rad).
const CONVERGED: f64 = 1e-14;
/// Two solutions are the same when no joint differs by more than this (rad or m).
const SAME: f64 = 1e-6;
const LAMBDA_START: f64 = 1e-2;
/// A step that keeps more than this share of the squared error, [`STALL_STEPS`] times in a row
/// while the error is still above 1e-6, ends the descent from a seed.
// (0.8 and 4, from 0.9 and 8: the toolbox's own ikine_LM targets solved in a mean 17 µs
// instead of 21–23 µs, the same 1199 of 1200 zoo targets and closed-form solutions found;
// `cargo run --release -p puma-kinematics --example lm_probe`, 2026-12-21.)
const STALL: f64 = 0.8;
const STALL_STEPS: usize = 4;
const LAMBDA_MIN: f64 = 1e-15;
const LAMBDA_MAX: f64 = 1e8;

/// The pose error `[p_target − p; angle-axis(R_target Rᵀ)]` (the toolbox's `angle_axis`).
fn pose_error(t: &Matrix4<f64>, target: &Matrix4<f64>) -> Vector6<f64> {
    let mut e = Vector6::zeros();
    for r in 0..3 {
        e[r] = target[(r, 3)] - t[(r, 3)];
    }
    // R = R_target · Rᵀ
    let r = |i: usize, j: usize| (0..3).map(|k| target[(i, k)] * t[(j, k)]).sum::<f64>();
    let li = Vector3::new(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
    let tr = r(0, 0) + r(1, 1) + r(2, 2);
    let ln = li.norm();
    let w = if ln > 1e-10 || (ln > 0.0 && tr > 0.0) {
        li * (ln.atan2(tr - 1.0) / ln)
    } else if tr > 0.0 {
        Vector3::zeros()
    } else {
        // a half turn: the axis from the diagonal (the toolbox's choice)
        Vector3::new(r(0, 0) + 1.0, r(1, 1) + 1.0, r(2, 2) + 1.0) * std::f64::consts::FRAC_PI_2
    };
    e[3] = w.x;
    e[4] = w.y;
    e[5] = w.z;
    e
}

/// The largest element difference of two poses.
fn pose_gap(a: &Matrix4<f64>, b: &Matrix4<f64>) -> f64 {
    (a - b).abs().max()
}

/// The `k`-th point (from 1) of the Halton sequence in base `base`, in (0, 1): the restarts'
/// seeds here, the reach envelope's samples (`reach.rs`).
pub(crate) fn halton(mut k: usize, base: usize) -> f64 {
    let (mut f, mut x) = (1.0, 0.0);
    while k > 0 {
        f /= base as f64;
        x += f * (k % base) as f64;
        k /= base;
    }
    x
}

/// The first twelve primes: one Halton base per joint.
pub(crate) const PRIMES: [usize; 12] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];

/// What the solver needs of an arm: its links (kinds and limits), its tool pose and its world
/// Jacobian. [`Chain`] gives them by 4 × 4 products; [`crate::Robot`] by its link-frame updates,
/// about three times fewer operations (`cargo bench -p puma-kinematics --bench numeric_ik`).
pub(crate) trait Kinematic {
    /// The links, joint 1 first.
    fn links(&self) -> &[Link];
    /// The tool pose at `q` (the arm's length, finite).
    fn pose(&self, q: &[f64]) -> Matrix4<f64>;
    /// The tool pose at `q` and the 6 × n world Jacobian there, row-major into `j`.
    fn pose_and_jacobian(&self, q: &[f64], j: &mut [f64]) -> Matrix4<f64>;
}

impl Kinematic for Chain {
    fn links(&self) -> &[Link] {
        Chain::links(self)
    }
    fn pose(&self, q: &[f64]) -> Matrix4<f64> {
        self.fkine_unchecked(q)
    }
    fn pose_and_jacobian(&self, q: &[f64], j: &mut [f64]) -> Matrix4<f64> {
        Chain::pose_and_jacobian(self, q, j)
    }
}

/// `q` moved into the limits: a revolute joint outside its range first by a whole turn (if
/// that lands inside), then every joint clamped.
fn project_into_limits(arm: &impl Kinematic, q: &mut [f64]) {
    use std::f64::consts::TAU;
    for (v, link) in q.iter_mut().zip(arm.links()) {
        let [lo, hi] = link.qlim;
        if link.kind == JointKind::Revolute && !(lo..=hi).contains(v) {
            let turns = ((lo - *v) / TAU).ceil();
            let w = *v + turns * TAU;
            if (lo..=hi).contains(&w) {
                *v = w;
            }
        }
        #[allow(clippy::manual_clamp)] // no float formatting in the module (see error.rs)
        {
            *v = v.max(lo).min(hi);
        }
    }
}

/// One Levenberg–Marquardt descent from `seed` (inside the limits): the joint vector it ends
/// at, if `fkine` of it is within [`IK_TOLERANCE`] of `target` element by element.
pub(crate) fn lm_from(
    arm: &impl Kinematic,
    target: &Matrix4<f64>,
    seed: &[f64],
    max_iterations: usize,
) -> Option<Vec<f64>> {
    let n = arm.links().len();
    let mut q = seed.to_vec();
    project_into_limits(arm, &mut q);
    let mut jac = [0.0; 6 * MAX_LINKS];
    let j = &mut jac[..6 * n];
    let mut t = arm.pose_and_jacobian(&q, j);
    let mut e = pose_error(&t, target);
    let mut cost = e.norm_squared();
    let mut lambda = LAMBDA_START;
    let mut stalled = 0;
    let mut trial = vec![0.0; n];
    for _ in 0..max_iterations {
        if cost.sqrt() < CONVERGED {
            break;
        }
        // (J Jᵀ + λ I) y = e, Δq = Jᵀ y
        let mut a =
            Matrix6::from_fn(|r, c| (0..n).map(|k| j[r * n + k] * j[c * n + k]).sum::<f64>());
        for d in 0..6 {
            a[(d, d)] += lambda;
        }
        let Some(chol) = a.cholesky() else {
            lambda = (lambda * 4.0).min(LAMBDA_MAX);
            continue;
        };
        let y = chol.solve(&e);
        for (k, v) in trial.iter_mut().enumerate() {
            *v = q[k] + (0..6).map(|r| j[r * n + k] * y[r]).sum::<f64>();
        }
        project_into_limits(arm, &mut trial);
        // the pose first: a refused step costs no Jacobian
        let t2 = arm.pose(&trial);
        let e2 = pose_error(&t2, target);
        let cost2 = e2.norm_squared();
        if cost2 < cost {
            // a descent that has stalled far from the target is a local minimum (often
            // against a limit): give up on this seed, the next one is likelier
            stalled = if cost2 > STALL * cost && cost2 > 1e-12 {
                stalled + 1
            } else {
                0
            };
            if stalled >= STALL_STEPS {
                break;
            }
            q.copy_from_slice(&trial);
            t = arm.pose_and_jacobian(&q, j);
            e = e2;
            cost = cost2;
            lambda = (lambda / 3.0).max(LAMBDA_MIN);
        } else {
            lambda *= 4.0;
            if lambda > LAMBDA_MAX {
                break; // no step lowers the error: a local minimum or a limit
            }
        }
    }
    (pose_gap(&t, target) <= IK_TOLERANCE).then_some(q)
}

/// The `k`-th spread seed (from 1): a Halton point inside the joint limits (a revolute
/// joint wider than a turn is seeded within one turn of the middle of its range).
fn seed(arm: &impl Kinematic, k: usize) -> Vec<f64> {
    use std::f64::consts::{PI, TAU};
    arm.links()
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let [mut lo, mut hi] = l.qlim;
            if l.kind == JointKind::Revolute && hi - lo > TAU {
                let mid = 0.5 * (lo + hi);
                (lo, hi) = (mid - PI, mid + PI);
            }
            lo + (hi - lo) * halton(k, PRIMES[i % PRIMES.len()])
        })
        .collect()
}

impl Chain {
    /// Every distinct solution the numeric IK finds for the world pose `target` (4 × 4), inside
    /// the limits and with `fkine` within [`IK_TOLERANCE`] of it element by element, nearest
    /// `qref` first (by the sum of squared joint differences). Seeded from `qref` (clamped into
    /// the limits), then from `options.restarts` seeds spread over the limits. Empty when none
    /// is found (the target out of reach, or beyond what the seeds lead to).
    ///
    /// # Errors
    /// [`Chain::check_q`]'s for `qref`; [`crate::KinematicsError::NotFinite`] for a target
    /// that is not finite.
    pub fn ikine_numeric(
        &self,
        target: &Matrix4<f64>,
        qref: &[f64],
        options: &NumericIk,
    ) -> Result<Vec<Vec<f64>>> {
        self.check_q(qref)?;
        check_finite("target pose T", target.as_slice())?;
        Ok(solve(self, target, qref, options))
    }

    /// [`Chain::ikine_numeric`] of a target given as 16 row-major numbers.
    ///
    /// # Errors
    /// As [`Chain::ikine_numeric`], and [`transform_from_row_major`]'s (not 16 finite numbers,
    /// not a rigid transform).
    pub fn ikine_numeric_row_major(
        &self,
        target: &[f64],
        qref: &[f64],
        options: &NumericIk,
    ) -> Result<Vec<Vec<f64>>> {
        let t = transform_from_row_major(target)?;
        self.ikine_numeric(&t, qref, options)
    }
}

/// [`Chain::ikine_numeric`] for any [`Kinematic`] arm, `qref` of its length and finite, `target`
/// finite.
pub(crate) fn solve(
    arm: &impl Kinematic,
    target: &Matrix4<f64>,
    qref: &[f64],
    options: &NumericIk,
) -> Vec<Vec<f64>> {
    let mut found: Vec<Vec<f64>> = Vec::new();
    for k in 0..=options.restarts {
        if found.len() >= options.max_solutions {
            break;
        }
        let seed = if k == 0 { qref.to_vec() } else { seed(arm, k) };
        if let Some(q) = lm_from(arm, target, &seed, options.max_iterations) {
            let same = |p: &Vec<f64>| p.iter().zip(&q).all(|(a, b)| (a - b).abs() <= SAME);
            if !found.iter().any(same) {
                found.push(q);
            }
        }
    }
    let dist = |q: &Vec<f64>| {
        q.iter()
            .zip(qref)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
    };
    // Insertion sort of at most restarts + 1 solutions: the standard library's stable sort of a
    // Vec<Vec<f64>> cost the wasm module 15 KB (twiggy, 2026-12-21).
    crate::math::sort_small_by(&mut found, |a, b| dist(a) < dist(b));
    found
}

#[cfg(test)]
mod tests {
    use super::halton;

    #[test]
    fn halton_is_the_radical_inverse() {
        assert_eq!(halton(1, 2), 0.5);
        assert_eq!(halton(3, 2), 0.75);
        assert!((halton(5, 3) - 7.0 / 9.0).abs() < 1e-15);
    }
}
