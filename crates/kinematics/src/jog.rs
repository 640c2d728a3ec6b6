//! Cartesian jogging: one exact step of the tool, solved by the closed-form
//! inverse kinematics on the arm's own configuration.
//!
//! A teach pendant's jog moves the tool by a small step along or about the
//! axes of the world or the tool frame. Here the new joint vector is not a
//! Jacobian step but the closed-form solution of the stepped pose that keeps
//! the shoulder, elbow and wrist configuration and is nearest the current
//! joints, so `fkine(jog(q, δ).q)` is the stepped pose to rounding. A step
//! that cannot be made whole is not made at all: the result says why.
//!
//! The same step ([`Robot::step_to`]) follows each sample of a program's
//! straight-line moves (`program` module).

use std::str::FromStr;

use nalgebra::{Matrix4, Rotation3, Vector3};

use crate::collision::Contact;
use crate::error::{check_range, to_array, Jump, KinematicsError, Result, Singularity};
use crate::ik::{Configuration, IkSolution};
use crate::jacobian::Singularities;
use crate::joints::{Joints, PerJoint};
use crate::robot::Robot;
use crate::transform::Frame;

/// The largest magnitude of a jog step's elements: 10 m, or 10 rad.
pub const MAX_JOG_STEP: f64 = 10.0;

/// Below this distance from a singularity (rad for the wrist and elbow, m for
/// the shoulder) the arm counts as on it, and the configuration group it
/// decides (wrist, elbow, shoulder) is free to change in a step.
const ON_SINGULARITY: f64 = 1e-9;

/// Whose axes a jog step is taken along and about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JogFrame {
    /// `"world"`: the tool point moves by `(dx, dy, dz)` in the world frame
    /// and the tool turns about world-parallel axes through the tool point:
    /// `p' = p + d`, `R' = Rot(r) · R`.
    World,
    /// `"tool"`: along and about the tool's own axes: `T' = T · Trans(d) · Rot(r)`.
    Tool,
}

impl FromStr for JogFrame {
    type Err = KinematicsError;
    /// `"world"` or `"tool"`.
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "world" => Ok(Self::World),
            "tool" => Ok(Self::Tool),
            _ => Err(KinematicsError::BadJogFrame {
                given: s.to_owned(),
            }),
        }
    }
}

/// The result of a jog.
#[derive(Debug, Clone, PartialEq)]
pub struct Jog {
    /// The new joint vector, rad; the input itself when the jog stopped.
    pub q: Joints,
    /// Whether the arm moved.
    pub moved: bool,
    /// Why it did not: [`KinematicsError::OutOfLimits`] (a joint would leave
    /// its limits), [`KinematicsError::Unreachable`],
    /// [`KinematicsError::Singular`] (a singularity lies across the step) or
    /// [`KinematicsError::ConfigChange`] (the nearest solution is in another
    /// configuration although no singularity is near: a step too large to be
    /// a jog) or, when none of those, [`KinematicsError::Collision`] (two of
    /// the bodies the 3D view draws, [`Robot::body_sizes`], would overlap, or
    /// overlap deeper than they already do; the clearance margin does not
    /// stop a jog, only contact, and a step out of a contact is made).
    /// `None` when it moved.
    pub stopped_by: Option<KinematicsError>,
    /// The stepped tool pose the jog aimed at (4×4, world frame, metres): where
    /// it landed when it moved, and what a stopped jog could not reach (whose
    /// distance outside the workspace, [`crate::Workspace::distance_outside_pose`],
    /// tells a student how far off it is).
    pub target: Matrix4<f64>,
}

/// One step towards a pose on the current configuration ([`Robot::step_to`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// The solution that keeps the configuration, nearest the previous
    /// joints; `None` when the pose is out of reach.
    pub solution: Option<IkSolution>,
    /// What is wrong with taking it, if anything (see [`Jog::stopped_by`]).
    pub problem: Option<KinematicsError>,
    /// The singularity the solution is on (within 1e-9), if any, and not
    /// the previous joints: a path that lands exactly on a singularity
    /// between two samples has crossed nothing the samples can see.
    pub lands_on: Option<Singularity>,
}

/// The stepped pose: `delta = [dx, dy, dz, rx, ry, rz]` (m, and a rotation
/// vector in rad) applied to `t` in `frame`.
fn stepped(t: &Frame, delta: &[f64; 6], frame: JogFrame) -> Frame {
    let d = Vector3::new(delta[0], delta[1], delta[2]);
    let r = Vector3::new(delta[3], delta[4], delta[5]);
    // No rotation: R itself, not R times a rounded identity.
    let rot = (r != Vector3::zeros()).then(|| *Rotation3::new(r).matrix());
    match frame {
        JogFrame::World => Frame {
            r: rot.map_or(t.r, |m| m * t.r),
            p: t.p + d,
        },
        JogFrame::Tool => Frame {
            r: rot.map_or(t.r, |m| t.r * m),
            p: t.p + t.r * d,
        },
    }
}

fn squared_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

impl Robot {
    /// The arm configuration of `q` (toolbox letters, e.g. `"lun"`): that of
    /// the inverse-kinematics solution of `fkine(q)` that is `q` itself. At a
    /// singularity, where two configurations meet, the one the inverse
    /// kinematics labels first.
    ///
    /// `None` for an arm that is not of the PUMA family: its geometry defines no
    /// configurations.
    ///
    /// # Errors
    /// As [`Robot::fkine`].
    pub fn configuration(&self, q: &[f64]) -> Result<Option<Configuration>> {
        let q = self.joints(q)?;
        if self.puma.is_err() {
            return Ok(None);
        }
        let t = self.fkine_joints(&q);
        self.configuration_at(&q, &t).map(Some)
    }

    /// [`Robot::configuration`] with `t = fkine(q)` already known.
    pub(crate) fn configuration_at(&self, q: &Joints, t: &Matrix4<f64>) -> Result<Configuration> {
        let solutions = self.ikine_unsorted(t, q)?;
        let nearest = solutions
            .iter()
            .min_by(|a, b| squared_distance(&a.q, q).total_cmp(&squared_distance(&b.q, q)))
            .expect("eight solutions");
        Ok(nearest.config)
    }

    /// Jogs the tool by `delta = [dx, dy, dz, rx, ry, rz]` (m; a rotation
    /// vector, rad) in `frame` (see [`JogFrame`]). The new joints are the
    /// closed-form solution of the stepped pose in `q`'s own configuration
    /// nearest `q`, so the step is exact. A step that cannot be made whole is
    /// not made: [`Jog::stopped_by`] says why and [`Jog::q`] is `q`. That
    /// includes a step that would bring two bodies into contact
    /// ([`KinematicsError::Collision`], checked on the stepped joints after
    /// everything else).
    ///
    /// Meant for small steps (a pendant's 0.1–10 mm or degrees): the
    /// singularity test compares the configuration-keeping solution with the
    /// nearest solution overall, which for a step of a large fraction of a
    /// turn no longer tells a crossing from a long way round.
    ///
    /// # Errors
    /// [`Robot::joints`]'s errors for `q`; [`KinematicsError::WrongLength`],
    /// [`KinematicsError::NotFinite`] or [`KinematicsError::OutOfRange`]
    /// (beyond ±[`MAX_JOG_STEP`]) for `delta`;
    /// [`KinematicsError::UnsupportedGeometry`] for an arm that is not of the
    /// PUMA family. Everything that only stops the jog is in the result.
    pub fn jog(&self, q: &[f64], delta: &[f64], frame: JogFrame) -> Result<Jog> {
        let q = self.joints(q)?;
        let delta: [f64; 6] = to_array("jog step delta", delta)?;
        check_range("jog step delta", &delta, MAX_JOG_STEP)?;
        let t = self.tool_frame_of(&q);
        if self.puma.is_err() {
            return Ok(self.jog_numeric(&q, &stepped(&t, &delta, frame).to_matrix()));
        }
        let config = self.configuration_at(&q, &t.to_matrix())?;
        let target = stepped(&t, &delta, frame).to_matrix();
        let here = self.singularities_of(&q)?;
        let (step, there) = self.step_with_chain(&q, config, &here, &target)?;
        // Collisions last, on the frames the step computed: only a step that
        // can otherwise be made is measured.
        let collision = match (&step.problem, &step.solution, &there) {
            (None, Some(_), Some((_, chain))) => self.collides(&q, chain, self.body_sizes()),
            _ => None,
        };
        if let Some(Contact { a, b, distance }) = collision {
            return Ok(Jog {
                q,
                moved: false,
                stopped_by: Some(KinematicsError::Collision { a, b, distance }),
                target,
            });
        }
        Ok(match (step.problem, step.solution) {
            (None, Some(s)) => Jog {
                q: s.q,
                moved: true,
                stopped_by: None,
                target,
            },
            (problem, _) => Jog {
                q,
                moved: false,
                stopped_by: problem.map(|e| self.reach_error(e, &target)),
                target,
            },
        })
    }

    /// A jog step of an arm without the closed form: the numeric IK from `q` alone (a small
    /// step's solution is the continuous motion's), inside the limits, checked for contact.
    /// Stopped by [`KinematicsError::NotSolved`] when it does not converge there (the pose
    /// out of reach, beyond a limit, or across a singularity the arm cannot pass).
    fn jog_numeric(&self, q: &Joints, target: &Matrix4<f64>) -> Jog {
        let from_here = crate::NumericIk {
            restarts: 0,
            ..self.numeric
        };
        let stopped = |e| Jog {
            q: *q,
            moved: false,
            stopped_by: Some(e),
            target: *target,
        };
        // A pose outside the limits: the solver would move it inside, a jump the student did
        // not ask for.
        if let Some(j) = self.first_violation(q) {
            let [min, max] = self.links()[j].qlim;
            return stopped(KinematicsError::OutOfLimits {
                joint: j + 1,
                value: q[j],
                min,
                max,
                current: Some(q[j]),
            });
        }
        let found = crate::numeric_ik::solve(self, target, q, &from_here);
        let Some(next) = found.first().and_then(|v| Joints::from_slice(v)) else {
            return stopped(KinematicsError::NotSolved { seeds: 1 });
        };
        // A step that turns a joint far beyond what the step asks (a branch switch at a
        // singularity) is no continuous motion.
        if next
            .iter()
            .zip(q)
            .any(|(a, b)| (a - b).abs() > NUMERIC_JOG_MAX_TURN)
        {
            return stopped(KinematicsError::NotSolved { seeds: 1 });
        }
        let frames = self.link_frames_of(&next);
        if let Some(Contact { a, b, distance }) = self.collides(q, &frames, self.body_sizes()) {
            return stopped(KinematicsError::Collision { a, b, distance });
        }
        Jog {
            q: next,
            moved: true,
            stopped_by: None,
            target: *target,
        }
    }

    /// One step from `q` (in configuration `config`) to the tool pose
    /// `target` (4×4, world frame, rigid): the solution in `config` nearest
    /// `q`, with what stands in the way of moving there. Where `q` is on a
    /// singularity the group it decides (wrist, elbow or shoulder) may change.
    ///
    /// The problems, in order of precedence: [`KinematicsError::Unreachable`]
    /// (no solution); [`KinematicsError::Singular`] when another
    /// configuration's solution is nearer `q` and the singularity between the
    /// two is within its "near" threshold ([`crate::Singularities`]) at `q`
    /// or at the solution — the continuous motion crosses it, and keeping the
    /// configuration makes joints 4 and 6 (wrist), 2 and 3 (elbow) or 1
    /// (shoulder) jump; [`KinematicsError::ConfigChange`] when another
    /// configuration is nearer with no singularity near;
    /// [`KinematicsError::OutOfLimits`] when a joint would leave its limits
    /// (or, already outside, move further out).
    ///
    /// # Errors
    /// [`Robot::joints`]'s for `q`; [`KinematicsError::UnsupportedGeometry`] for an arm that
    /// is not of the PUMA family; `target` is not checked for rigidity.
    pub fn step_to(&self, q: &[f64], config: Configuration, target: &Matrix4<f64>) -> Result<Step> {
        let q = &self.joints(q)?;
        let here = self.singularities_of(q)?;
        let mut step = self.step_from(q, config, &here, target)?.0;
        step.problem = step.problem.map(|e| self.reach_error(e, target));
        Ok(step)
    }

    /// [`Robot::step_to`] with `here = singularities(q)` known, returning
    /// the solution's singularity distances too (the next step's `here`;
    /// `None` when the pose is out of reach).
    pub(crate) fn step_from(
        &self,
        q: &Joints,
        config: Configuration,
        here: &Singularities,
        target: &Matrix4<f64>,
    ) -> Result<(Step, Option<Singularities>)> {
        let (step, there) = self.step_with_chain(q, config, here, target)?;
        Ok((step, there.map(|(s, _)| s)))
    }

    /// [`Robot::step_from`], with the solution's frames `0T1 … 0T6` (which
    /// its singularity distances need anyway) for the collision check.
    #[allow(clippy::type_complexity)]
    pub(crate) fn step_with_chain(
        &self,
        q: &Joints,
        config: Configuration,
        here: &Singularities,
        target: &Matrix4<f64>,
    ) -> Result<(Step, Option<(Singularities, PerJoint<Frame>)>)> {
        let solutions = match self.ikine_unsorted(target, q) {
            Ok(s) => s,
            Err(e @ KinematicsError::Unreachable { .. }) => {
                let step = Step {
                    solution: None,
                    problem: Some(e),
                    lands_on: None,
                };
                return Ok((step, None));
            }
            Err(e) => return Err(e),
        };
        let free = [
            here.shoulder < ON_SINGULARITY,
            here.elbow < ON_SINGULARITY,
            here.wrist < ON_SINGULARITY,
        ];
        let keeps = |c: &Configuration| {
            (free[0] || c.shoulder == config.shoulder)
                && (free[1] || c.elbow == config.elbow)
                && (free[2] || c.wrist == config.wrist)
        };
        let dist = solutions.map(|s| squared_distance(&s.q, q));
        let configs = solutions.map(|s| s.config);
        let best = |pred: &dyn Fn(usize) -> bool| {
            (0..8)
                .filter(|&i| pred(i))
                .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))
                .expect("every configuration has a solution")
        };
        let kept = best(&|i| keeps(&configs[i]));
        let nearest = best(&|_| true);
        let other = configs[nearest];
        let mut crossing = dist[nearest] < dist[kept] && !keeps(&other);
        let mut solution = solutions[kept].solution();
        let (mut there, mut chain) = self.singularities_and_chain(&solution.q)?;
        if crossing {
            // A target on a singularity labels its two meeting branches by
            // convention: the nearest solution is then the same arm, not a
            // crossing, when it is on the singularity of every group in
            // which it differs.
            let (s, nearest_chain) = self.singularities_and_chain(&solutions[nearest].q)?;
            let same_arm = (other.wrist == config.wrist || free[2] || s.wrist < ON_SINGULARITY)
                && (other.elbow == config.elbow || free[1] || s.elbow < ON_SINGULARITY)
                && (other.shoulder == config.shoulder || free[0] || s.shoulder < ON_SINGULARITY);
            if same_arm {
                (solution, there, chain, crossing) =
                    (solutions[nearest].solution(), s, nearest_chain, false);
            }
        }
        let on = [
            there.shoulder < ON_SINGULARITY,
            there.elbow < ON_SINGULARITY,
            there.wrist < ON_SINGULARITY,
        ];
        let lands_on = if on[2] && !free[2] {
            Some(Singularity::Wrist)
        } else if on[1] && !free[1] {
            Some(Singularity::Elbow)
        } else if on[0] && !free[0] {
            Some(Singularity::Shoulder)
        } else {
            None
        };
        let mut problem = None;
        if crossing {
            // The group that differs: the wrist first (it changes most often).
            let (singularity, joint, near) = if other.wrist != config.wrist && !free[2] {
                let near = here.near_wrist() || there.near_wrist();
                (Singularity::Wrist, 5, near)
            } else if other.elbow != config.elbow && !free[1] {
                let near = here.near_elbow() || there.near_elbow();
                (Singularity::Elbow, 3, near)
            } else {
                let near = here.near_shoulder() || there.near_shoulder();
                (Singularity::Shoulder, 1, near)
            };
            let jumps = jumps(q, &solution.q, &solutions[nearest].q);
            problem = Some(if near {
                KinematicsError::Singular {
                    singularity,
                    joint,
                    jumps,
                }
            } else {
                KinematicsError::ConfigChange {
                    from: config.to_string(),
                    to: mixed(config, other, free).to_string(),
                    joint,
                    jumps,
                }
            });
        } else if let Some(j) = self.leaves_limits(q, &solution.q) {
            let [min, max] = self.links()[j].qlim;
            problem = Some(KinematicsError::OutOfLimits {
                joint: j + 1,
                value: solution.q[j],
                min,
                max,
                current: Some(q[j]),
            });
        }
        let step = Step {
            solution: Some(solution),
            problem,
            lands_on,
        };
        Ok((step, Some((there, chain))))
    }

    /// The first joint that `to` puts outside its limits, where `from` had
    /// it inside or less far outside.
    pub(crate) fn leaves_limits(&self, from: &Joints, to: &Joints) -> Option<usize> {
        (0..self.dof()).find(|&j| {
            let [lo, hi] = self.links()[j].qlim;
            let beyond = |v: f64| (lo - v).max(v - hi).max(0.0);
            // Rounding in a joint that barely moved is not "further out".
            beyond(to[j]) > beyond(from[j]) + 1e-12
        })
    }
}

/// The most (rad, or m) a numeric arm's joint may move in one jog step (20°): a pendant's
/// steps (0.1–10 mm or degrees) turn a joint by far less away from a singularity.
const NUMERIC_JOG_MAX_TURN: f64 = 0.35;

/// How far (rad) beyond what the continuous motion turns it a joint must
/// turn to count as jumping (1.1°): in a jog, beyond twice what the nearest
/// solution turns it; between two samples of a `MoveL`, beyond twice what its
/// speed covers.
pub(crate) const JUMP_SLACK: f64 = 0.02;

/// The joints that the configuration-keeping solution `kept` turns from `q`
/// far more than the nearest solution `nearest` (the continuous motion)
/// does: more than twice as far and by [`JUMP_SLACK`] more.
fn jumps(q: &[f64], kept: &[f64], nearest: &[f64]) -> Vec<Jump> {
    (0..q.len())
        .filter_map(|j| {
            let (by, along) = (kept[j] - q[j], (nearest[j] - q[j]).abs());
            (by.abs() > 2.0 * along + JUMP_SLACK).then_some(Jump { joint: j + 1, by })
        })
        .collect()
}

/// `other`'s groups where they are not free, `config`'s where they are: the
/// configuration a step would change to.
fn mixed(config: Configuration, other: Configuration, free: [bool; 3]) -> Configuration {
    Configuration {
        shoulder: if free[0] {
            config.shoulder
        } else {
            other.shoulder
        },
        elbow: if free[1] { config.elbow } else { other.elbow },
        wrist: if free[2] { config.wrist } else { other.wrist },
    }
}
