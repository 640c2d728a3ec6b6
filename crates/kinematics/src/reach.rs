//! The sampled reach envelope: the workspace of any arm ([`ReachEnvelope`]).

use nalgebra::{Matrix4, Vector3};

use crate::numeric_ik::{halton, PRIMES};
use crate::{Result, Robot};

/// The sampled reach envelope: where the tool point of any arm goes within its joint limits.
///
/// The PUMA family's workspace is worked out exactly ([`crate::Workspace`]); an arm of any other
/// geometry has no such closed form, so its workspace is sampled. The tool point (the tool
/// frame's origin, in the base frame, m) is computed at [`ReachEnvelope::SAMPLES`] joint vectors
/// spread over the limits by a Halton sequence (deterministic: the same arm gives the same
/// envelope), and its cylindrical coordinates about the base's z axis, `r = √(x² + y²)` and `z`,
/// are binned in `z` ([`ReachEnvelope::BINS`] bins). The envelope's profile is the sample of
/// largest `r` in each bin, bottom to top, then the sample of smallest `r` in each bin, top to
/// bottom: a closed loop of points the arm reaches, which swept about the base's z axis over the
/// samples' range of azimuth holds the workspace to the sampling's resolution (a bin's height,
/// and how close the samples come to the stretched arm). A planar arm's loop has no area.
#[derive(Debug, Clone, PartialEq)]
pub struct ReachEnvelope {
    samples: usize,
    profile: Vec<[f64; 2]>,
    azimuth: [f64; 2],
    reach: f64,
    frame: Matrix4<f64>,
    frame_inv: Matrix4<f64>,
}

impl Robot {
    /// The sampled reach envelope of this arm's tool point ([`ReachEnvelope::SAMPLES`] joint
    /// vectors inside the limits). For the PUMA family [`Robot::workspace`] is exact; this is
    /// the workspace of every arm.
    pub fn reach_envelope(&self) -> ReachEnvelope {
        ReachEnvelope::new(self, ReachEnvelope::SAMPLES)
    }
}

impl ReachEnvelope {
    /// The joint vectors sampled by [`Robot::reach_envelope`]: 6.0 ms native for the UR5, 7.6 ms
    /// for the seven-joint Panda (`cargo bench -p puma-kinematics --bench workspace`), once per
    /// model.
    pub const SAMPLES: usize = 20_000;
    /// The bins in `z`: the profile's resolution is the samples' `z` range over this.
    pub const BINS: usize = 64;
    /// The widest gap (rad) in the samples' azimuths about the base's z axis that still counts
    /// as a full turn: about 2 % of one, wider than any gap 20,000 samples leave in an arm that
    /// turns all the way round.
    pub const AZIMUTH_GAP: f64 = 0.125;

    /// The envelope of `robot`'s tool point over `samples` joint vectors (at least one).
    pub fn new(robot: &Robot, samples: usize) -> Self {
        let samples = samples.max(1);
        let qlim = robot.qlim();
        let frame = *robot.base();
        let frame_inv = frame.try_inverse().unwrap_or_else(Matrix4::identity);
        let mut points = Vec::with_capacity(samples);
        let mut q = vec![0.0; robot.dof()];
        for i in 0..samples {
            for (j, (qj, lim)) in q.iter_mut().zip(qlim.iter()).enumerate() {
                // Index i + 1: the sequence's 0 would put every joint at its lower limit.
                *qj = lim[0] + (lim[1] - lim[0]) * halton(i + 1, PRIMES[j]);
            }
            // q is inside the limits and of the arm's length, so fkine does not fail.
            if let Ok(t) = robot.fkine(&q) {
                let p = frame_inv * t.column(3);
                points.push([p.x, p.y, p.z]);
            }
        }
        let (z_lo, z_hi) = points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[2]), hi.max(p[2]))
            });
        let height = (z_hi - z_lo).max(0.0);
        let bin = |z: f64| {
            if height == 0.0 {
                0
            } else {
                (((z - z_lo) / height * Self::BINS as f64) as usize).min(Self::BINS - 1)
            }
        };
        // Per bin: the (r, z) of the sample farthest from the axis and of the nearest.
        let mut outer: Vec<Option<[f64; 2]>> = vec![None; Self::BINS];
        let mut inner: Vec<Option<[f64; 2]>> = vec![None; Self::BINS];
        let mut reach = 0.0_f64;
        let mut azimuths = Vec::with_capacity(points.len());
        for p in &points {
            let r = p[0].hypot(p[1]);
            let b = bin(p[2]);
            if outer[b].is_none_or(|o| r > o[0]) {
                outer[b] = Some([r, p[2]]);
            }
            if inner[b].is_none_or(|o| r < o[0]) {
                inner[b] = Some([r, p[2]]);
            }
            reach = reach.max(r.hypot(p[2]));
            if r > 1e-9 {
                azimuths.push(p[1].atan2(p[0]));
            }
        }
        let mut profile: Vec<[f64; 2]> = outer.iter().flatten().copied().collect();
        profile.extend(inner.iter().rev().flatten().copied());
        ReachEnvelope {
            samples: points.len(),
            profile,
            azimuth: azimuth_range(azimuths),
            reach,
            frame,
            frame_inv,
        }
    }

    /// The number of joint vectors sampled.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The profile: a closed loop of `(r, z)` points (m, in [`ReachEnvelope::frame`]; the last
    /// point is not repeated), each one the arm reaches: outward and up, then inward and down.
    pub fn profile(&self) -> &[[f64; 2]] {
        &self.profile
    }

    /// The range `[min, max]` (rad, `max − min` at most 2π) of the samples' azimuth about the
    /// frame's z axis; `[−π, π]` when the arm turns all the way round.
    pub fn azimuth_range(&self) -> [f64; 2] {
        self.azimuth
    }

    /// The farthest the tool point came from the frame's origin (m).
    pub fn reach(&self) -> f64 {
        self.reach
    }

    /// The world pose of the frame the profile is in: the robot's base.
    pub fn frame(&self) -> Matrix4<f64> {
        self.frame
    }

    /// Signed distance (m) of the world point `p` from the envelope swept about the frame's z
    /// axis: positive outside, negative inside (minus the distance to the profile), measured in
    /// the `(r, z)` plane (the azimuth range is not counted).
    pub fn distance_outside(&self, p: &Vector3<f64>) -> f64 {
        let local = self.frame_inv * p.push(1.0);
        let q = [local.x.hypot(local.y), local.z];
        let d = distance_to_loop(&self.profile, q);
        if contains(&self.profile, q) {
            -d
        } else {
            d
        }
    }

    /// [`ReachEnvelope::distance_outside`] of the point `p` given as three numbers (m, world),
    /// checked as [`crate::Workspace::distance_outside_point`] checks it.
    ///
    /// # Errors
    /// As [`crate::Workspace::distance_outside_point`].
    pub fn distance_outside_point(&self, p: &[f64]) -> Result<f64> {
        Ok(self.distance_outside(&crate::workspace::point_of(p)?))
    }
}

/// The smallest arc `[min, max]` holding every azimuth, or `[−π, π]` when no gap between them
/// is wider than [`ReachEnvelope::AZIMUTH_GAP`]. By bins of 0.5° holding their least and
/// greatest azimuth, not by sorting: the same answer, and a sort of f64s added 13 KB to the wasm.
fn azimuth_range(a: Vec<f64>) -> [f64; 2] {
    use std::f64::consts::{PI, TAU};
    const N: usize = 720;
    let mut bins: Vec<Option<[f64; 2]>> = vec![None; N];
    for &x in &a {
        let b = (((x + PI) / TAU * N as f64) as usize).min(N - 1);
        let e = bins[b].get_or_insert([x, x]);
        *e = [e[0].min(x), e[1].max(x)];
    }
    let occupied: Vec<(usize, [f64; 2])> = bins
        .iter()
        .enumerate()
        .filter_map(|(i, b)| b.map(|b| (i, b)))
        .collect();
    let (Some(&(_, first)), Some(&(_, last))) = (occupied.first(), occupied.last()) else {
        return [0.0, 0.0];
    };
    // The widest gap, the one across ±π included: `after` the first occupied bin after it.
    let (mut gap, mut after) = (first[0] + TAU - last[1], 0);
    for k in 1..occupied.len() {
        let g = occupied[k].1[0] - occupied[k - 1].1[1];
        if g > gap {
            (gap, after) = (g, k);
        }
    }
    if gap <= ReachEnvelope::AZIMUTH_GAP {
        return [-PI, PI];
    }
    let lo = occupied[after].1[0];
    let hi = if after == 0 {
        last[1]
    } else {
        occupied[after - 1].1[1] + TAU
    };
    [lo, hi]
}

/// Distance from `p` to the nearest edge of the closed loop (to its point when it has one).
fn distance_to_loop(points: &[[f64; 2]], p: [f64; 2]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| segment_distance(points[i], points[(i + 1) % n], p))
        .fold(f64::INFINITY, f64::min)
}

fn segment_distance(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
}

/// Whether `p` is inside the loop (even-odd rule).
fn contains(points: &[[f64; 2]], p: [f64; 2]) -> bool {
    let n = points.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (points[i], points[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if p[0] < x {
                inside = !inside;
            }
        }
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn azimuth_of_a_half_turn_and_of_a_full_one() {
        let half: Vec<f64> = (0..=100).map(|i| -0.5 + i as f64 * 0.03).collect();
        let [lo, hi] = azimuth_range(half);
        assert!(
            (lo + 0.5).abs() < 1e-12 && (hi - 2.5).abs() < 1e-12,
            "{lo} {hi}"
        );
        // Across ±π: from 3 rad round to −3 rad.
        let across = vec![3.0, 3.1, -3.1, -3.0];
        let [lo, hi] = azimuth_range(across);
        assert!((lo - 3.0).abs() < 1e-12 && (hi - (-3.0 + std::f64::consts::TAU)).abs() < 1e-12);
        let full: Vec<f64> = (0..400).map(|i| -3.0 + i as f64 * 0.0157).collect();
        assert_eq!(
            azimuth_range(full),
            [-std::f64::consts::PI, std::f64::consts::PI]
        );
    }

    #[test]
    fn a_square_loop_contains_its_inside() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert!(contains(&sq, [0.5, 0.5]));
        assert!(!contains(&sq, [1.5, 0.5]));
        assert!((distance_to_loop(&sq, [1.5, 0.5]) - 0.5).abs() < 1e-15);
        assert!((distance_to_loop(&sq, [0.5, 0.25]) - 0.25).abs() < 1e-15);
    }
}
