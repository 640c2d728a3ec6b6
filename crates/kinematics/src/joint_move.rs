//! A joint-space move that stops at contact: what a slider drag, a typed
//! joint value, a joint jog, a hold or a link drag does.
//!
//! The arm moves along the straight line from `from` to `to` in joint space
//! (`q(s) = from + s·(to − from)`, `s` ∈ [0, 1]). It stops at the first pose
//! where two of the bodies the view draws ([`BodySizes`]) would come into
//! contact, or deeper into a contact they were already in at `from` — so a
//! move out of a contact is made, as [`Robot::jog`] allows. It ends at the
//! last pose before that contact, within [`CONTACT_TOLERANCE`] of it, and says
//! which pair met.
//!
//! The line is walked by conservative advancement: every pair's surface
//! distance changes by at most `Σ reach_j·|Δq_j|` between two joint vectors
//! ([`Robot::joint_reach`]), so a step no longer than the current margin
//! cannot skip a contact. Near a body the step is at least [`MIN_ADVANCE`]
//! (smaller than any body's thickness, so none is passed through), and the
//! first sample in contact is bisected back to the tolerance.

use crate::collision::BodySizes;
use crate::error::{check_range, KinematicsError, Result};
use crate::joints::Joints;
use crate::robot::{Robot, MAX_JOINT_ANGLE};

/// How close to the contact a stopped move ends, m: the most any point of
/// the arm could still move before the bodies touch (0.1 mm).
pub const CONTACT_TOLERANCE: f64 = 1e-4;

/// The smallest advance along the line, m of the largest point motion: 2 mm,
/// under the thinnest body (the view's smallest radius is 15 mm, so a body
/// is at least 30 mm thick and cannot be passed between two samples).
const MIN_ADVANCE: f64 = 2e-3;

/// A pair counts as deeper than it was only by more than rounding, m.
const ROUNDING: f64 = 1e-12;

/// Steps from the contact to the end of the line at which a stopped move's
/// depth (the deepest overlap the rest of it would have reached) is taken.
const DEPTH_SAMPLES: usize = 32;

/// The result of [`Robot::move_joints`].
#[derive(Debug, Clone, PartialEq)]
pub struct JointMove {
    /// Where the arm ends, rad: `to`, or the last pose on the line before
    /// the contact.
    pub q: Joints,
    /// Whether it reached `to`.
    pub reached: bool,
    /// [`KinematicsError::Collision`] when it stopped: the pair that met,
    /// with the deepest overlap (negative surface distance, m) the rest of
    /// the line would have taken them to, measured at 33 poses from the
    /// contact to `to`. `None` when it reached `to`.
    pub stopped_by: Option<KinematicsError>,
}

impl Robot {
    /// Moves the joints from `from` towards `to` (rad) in a straight line
    /// in joint space, stopping at contact (see the module's docs). Limits
    /// are the caller's: both ends are taken as given, and every pose
    /// between two vectors inside the limits is inside them.
    ///
    /// # Errors
    /// [`Robot::joints`]'s errors for either vector, and
    /// [`KinematicsError::OutOfRange`] for a joint value beyond
    /// ±[`MAX_JOINT_ANGLE`] (two turns).
    pub fn move_joints(&self, from: &[f64], to: &[f64], sizes: &BodySizes) -> Result<JointMove> {
        let from = self.joints(from)?;
        let to = self.joints(to)?;
        // Bounded so the walk is: at most Σ reach·|Δq| / MIN_ADVANCE samples (a few 10⁵).
        check_range("joint vector from", &from, MAX_JOINT_ANGLE)?;
        check_range("joint vector to", &to, MAX_JOINT_ANGLE)?;
        let reached = JointMove {
            q: to,
            reached: true,
            stopped_by: None,
        };
        let reach = self.joint_reach(sizes);
        // The most any surface distance can change over the whole line, m.
        let span: f64 = (0..from.len())
            .map(|j| reach[j] * (to[j] - from[j]).abs())
            .sum();
        if span == 0.0 {
            return Ok(reached);
        }
        let at = |s: f64| -> Joints {
            if s >= 1.0 {
                to
            } else {
                Joints::from_fn(from.len(), |j| from[j] + s * (to[j] - from[j]))
            }
        };
        // Each pair may not go below its floor: 0, or its overlap at `from`.
        let mut floors = self.pair_distances(&from, sizes, span);
        for d in &mut floors {
            *d = d.min(0.0);
        }
        let margin = |q: &Joints, cap: f64| -> (f64, usize) {
            let d = self.pair_distances(q, sizes, cap);
            (0..d.len())
                .map(|i| (d[i] - floors[i], i))
                .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a })
        };
        let (mut lo, mut hi) = (0.0_f64, None::<(f64, usize)>);
        let mut gap = margin(&from, span).0;
        while lo < 1.0 {
            let s = (lo + gap.max(MIN_ADVANCE) / span).min(1.0);
            let (m, pair) = margin(&at(s), span * (1.0 - lo) + MIN_ADVANCE);
            if m < -ROUNDING {
                hi = Some((s, pair));
                break;
            }
            (lo, gap) = (s, m.max(0.0));
        }
        let Some((mut s_hi, mut pair)) = hi else {
            return Ok(reached);
        };
        // Bisect back to the contact: until no point moves more than the
        // tolerance between the last clear pose and the first in contact.
        while span * (s_hi - lo) > CONTACT_TOLERANCE {
            let s = 0.5 * (lo + s_hi);
            let (m, p) = margin(&at(s), span);
            if m < -ROUNDING {
                (s_hi, pair) = (s, p);
            } else {
                lo = s;
            }
        }
        // How deep the rest of the line would have taken that pair: its
        // deepest overlap over 33 poses from the contact to `to`.
        let (a, b) = self.pairs[pair];
        let distance = (0..=DEPTH_SAMPLES)
            .map(|k| s_hi + (1.0 - s_hi) * k as f64 / DEPTH_SAMPLES as f64)
            .map(|s| self.pair_distances(&at(s), sizes, 0.0)[pair])
            .fold(f64::INFINITY, f64::min);
        Ok(JointMove {
            q: at(lo),
            reached: false,
            stopped_by: Some(KinematicsError::Collision { a, b, distance }),
        })
    }
}
