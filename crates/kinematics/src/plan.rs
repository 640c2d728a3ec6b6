//! Planning and checking a taught [`Program`]: every move sampled in time,
//! joined end to end, with everything that would go wrong found before the
//! arm runs it (the paper's reason for simulating at all).

use nalgebra::Vector6;

use crate::collision::Contact;
use crate::error::{check_range, Jump, KinematicsError, Result, Singularity, TimeProblem};
use crate::ik::Configuration;
use crate::jog::JUMP_SLACK;
use crate::joints::Joints;
use crate::program::{Move, Program};
use crate::robot::Robot;
use crate::traj::{ctraj, jtraj, JointTrajectory, Time, MAX_JOINT_VALUE, MAX_SAMPLES, MIN_STEP};

/// How a program is sampled and checked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanOptions {
    /// Sample step, s: each move is sampled at `0, dt, 2·dt, …` of its own
    /// time and at its exact end.
    pub dt: f64,
    /// Joint speed limits, rad/s (magnitudes), for [`KinematicsError::TooFast`];
    /// `None` checks no speeds.
    pub qdmax: Option<Joints>,
}

impl Default for PlanOptions {
    /// `dt` 10 ms, no speed limits.
    fn default() -> Self {
        Self {
            dt: 0.01,
            qdmax: None,
        }
    }
}

/// Something wrong with a program, where and when it happens.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanProblem {
    /// The move (0-based) it happens in; `None` for the program as a whole
    /// (its form, its start point, a point no move uses).
    pub move_index: Option<usize>,
    /// The point involved, when the problem is a point's (outside the limits).
    pub point: Option<String>,
    /// Program time, s, of the first sample where it happens.
    pub t: f64,
    /// What: [`KinematicsError::InvalidProgram`], `OutOfLimits`,
    /// `Unreachable`, `ConfigChange`, `Singular`, `TooFast` or `Collision`.
    pub error: KinematicsError,
}

/// A program sampled in time.
#[derive(Debug, Clone, PartialEq)]
pub struct ProgramPlan {
    /// Times (s), joint positions (rad), velocities (rad/s) and
    /// accelerations (rad/s²) of every sample. Each move boundary is one
    /// sample; positions are continuous across moves and velocities are zero
    /// at every boundary.
    pub trajectory: JointTrajectory,
    /// The move (0-based) each sample belongs to; sample 0, the start, counts
    /// as the first move's, a boundary as the move that ends there.
    pub moves: Vec<u32>,
    /// Each move's end time, s.
    pub ends: Vec<f64>,
    /// What would go wrong (at most one problem of each kind per move), in
    /// order of time. Empty for a program that can run.
    pub problems: Vec<PlanProblem>,
}

/// A move's own sample times: `0, dt, 2·dt, …` strictly before `duration`,
/// then `duration` itself. A remainder shorter than `max(1e-9·duration,
/// MIN_STEP)` stretches the last step instead (as [`crate::time_vector`]).
fn local_times(duration: f64, dt: f64) -> Vec<f64> {
    let tol = (1e-9 * duration).max(MIN_STEP);
    let mut t = vec![0.0];
    let mut k = 1.0;
    while k * dt < duration - tol {
        t.push(k * dt);
        k += 1.0;
    }
    t.push(duration);
    t
}

/// Kinds recorded once per move.
const KINDS: [&str; 7] = [
    "OutOfLimits",
    "Unreachable",
    "NotSolved",
    "ConfigChange",
    "Singular",
    "TooFast",
    "Collision",
];

/// The problems of one move, at most one of each kind.
struct MoveProblems<'a> {
    out: &'a mut Vec<PlanProblem>,
    index: usize,
    seen: [bool; KINDS.len()],
}

impl MoveProblems<'_> {
    /// Whether a problem of `kind` is already listed for this move.
    fn has(&self, kind: &str) -> bool {
        KINDS
            .iter()
            .position(|k| *k == kind)
            .is_some_and(|k| self.seen[k])
    }

    fn add(&mut self, t: f64, error: KinematicsError) {
        let kind = KINDS.iter().position(|k| *k == error.kind());
        if let Some(k) = kind {
            if std::mem::replace(&mut self.seen[k], true) {
                return;
            }
        }
        self.out.push(PlanProblem {
            move_index: Some(self.index),
            point: None,
            t,
            error,
        });
    }
}

/// Derivative of sampled `f` by finite differences: central inside,
/// one-sided at the ends.
fn derivative(t: &[f64], f: &[Joints]) -> Vec<Joints> {
    let n = f.len();
    (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
            Joints::from_fn(f[i].len(), |j| (f[b][j] - f[a][j]) / (t[b] - t[a]))
        })
        .collect()
}

impl Robot {
    /// Samples `program` (see [`PlanOptions`]) into one joint trajectory and
    /// finds what would go wrong running it:
    ///
    /// * `MoveJ`: [`jtraj`] from the previous move's end to the point;
    /// * `MoveL`: [`ctraj`] from the previous end's tool pose to the point's,
    ///   each sample solved by [`Robot::step_to`] on the configuration the
    ///   move starts in; its velocities are `J(q)⁻¹ · ẋ` (exact, zero at both
    ///   ends), its accelerations finite differences of those;
    /// * `Wait`: the previous end, held.
    ///
    /// Problems: a sample outside the joint limits (`OutOfLimits`, with the
    /// point named when it is the move's target that is outside), a `MoveL`
    /// sample out of reach (`Unreachable`; the sample repeats the one
    /// before), a `MoveL` whose end is in another configuration
    /// (`ConfigChange`, at the move's start) or that crosses a singularity
    /// (`Singular`), a joint faster than `qdmax` (`TooFast`), a sample where
    /// two bodies of the arm, the pedestal or the floor overlap
    /// (`Collision`, the view's shapes [`Robot::body_sizes`]: contact, not the
    /// clearance margin; the point named when the move's target itself is in
    /// contact; the start point in contact is a problem of the program as a
    /// whole, as one outside the limits).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidProgram`] (the first of
    /// [`Program::problems`]), [`KinematicsError::InvalidTime`] for `dt` or
    /// for more than [`MAX_SAMPLES`] samples, `qdmax`'s
    /// `NotFinite`/`OutOfRange`, and [`KinematicsError::UnsupportedGeometry`]
    /// for an arm that is not of the PUMA family with a `MoveL`.
    pub fn plan_program(&self, program: &Program, options: &PlanOptions) -> Result<ProgramPlan> {
        // Every point of the robot's length, then the rest of the form (as `validate_program`).
        if let Some(p) = self.wrong_length_points(program).into_iter().next() {
            return Err(p.error);
        }
        program.validate()?;
        let dt = options.dt;
        if !(dt.is_finite() && dt >= MIN_STEP) {
            return Err(KinematicsError::InvalidTime {
                problem: TimeProblem::BadStep,
                index: 0,
                value: dt,
                limit: MIN_STEP,
            });
        }
        let qdmax = match &options.qdmax {
            Some(v) => {
                if v.len() != self.dof() {
                    return Err(KinematicsError::WrongLength {
                        what: "joint speed limits qdmax",
                        expected: self.dof(),
                        length: v.len(),
                    });
                }
                check_range("joint speed limits qdmax", v, MAX_JOINT_VALUE)?;
                Some(v.map(f64::abs))
            }
            None => None,
        };
        // Count before allocating: each move has at most duration / dt + 1 samples.
        let total: f64 = program
            .moves
            .iter()
            .map(|m| (m.duration() / dt).floor() + 1.0)
            .sum();
        if total + 1.0 > MAX_SAMPLES as f64 {
            let duration: f64 = program.moves.iter().map(Move::duration).sum();
            return Err(KinematicsError::InvalidTime {
                problem: TimeProblem::StepTooSmall,
                index: 0,
                value: dt,
                limit: duration / (MAX_SAMPLES - program.moves.len() - 1) as f64,
            });
        }
        let zero = Joints::filled(self.dof(), 0.0);
        let point = |name: &str| program.point(name).expect("validated").q;
        let q0 = point(&program.start);
        let n = total as usize + 1;
        let mut traj = JointTrajectory {
            t: Vec::with_capacity(n),
            q: Vec::with_capacity(n),
            qd: Vec::with_capacity(n),
            qdd: Vec::with_capacity(n),
        };
        traj.t.push(0.0);
        traj.q.push(q0);
        traj.qd.push(zero);
        traj.qdd.push(zero);
        let mut moves = Vec::with_capacity(n);
        moves.push(0);
        let mut ends = Vec::with_capacity(program.moves.len());
        let mut problems = Vec::new();
        if let Err(error) = self.check_limits(&q0) {
            problems.push(PlanProblem {
                move_index: None,
                point: Some(program.start.clone()),
                t: 0.0,
                error,
            });
        }
        if let Some(Contact { a, b, distance }) = self.overlap(&q0, self.body_sizes()) {
            problems.push(PlanProblem {
                move_index: None,
                point: Some(program.start.clone()),
                t: 0.0,
                error: KinematicsError::Collision { a, b, distance },
            });
        }
        // The collision check's state: the joints of the last sample, the
        // margin (m) at the last one measured and how far the arm has moved
        // since (see `Robot::joint_reach`).
        let reach = self.joint_reach(self.body_sizes());
        let (mut last, mut margin, mut moved) = (q0, f64::NEG_INFINITY, 0.0);
        let mut start_time = 0.0;
        for (index, m) in program.moves.iter().enumerate() {
            let local = local_times(m.duration(), dt);
            let q_prev = *traj.q.last().expect("the start sample");
            let first = problems.len();
            // The first sample faster than `qdmax` (program time, s) and each
            // joint's fastest sample (rad/s, signed).
            let (mut fast_at, mut peak): (_, Joints) = (None, zero);
            let mut found = MoveProblems {
                out: &mut problems,
                index,
                seen: [false; KINDS.len()],
            };
            let part = match m {
                Move::MoveJ { to, .. } => {
                    jtraj(&q_prev, &point(to), Time::Vector(&local), None, None)?
                }
                Move::MoveL { to, .. } if self.puma.is_ok() => {
                    self.move_line(&q_prev, &point(to), &local, start_time, &mut found)?
                }
                Move::MoveL { to, .. } => {
                    self.move_line_numeric(&q_prev, &point(to), &local, start_time, &mut found)?
                }
                Move::Wait { .. } => JointTrajectory {
                    q: vec![q_prev; local.len()],
                    qd: vec![zero; local.len()],
                    qdd: vec![zero; local.len()],
                    t: local.clone(),
                },
            };
            for (k, &tk) in local.iter().enumerate().skip(1) {
                let t = start_time + tk;
                let (q, qd) = (part.q[k], part.qd[k]);
                if let Some(j) = self.leaves_limits(&q_prev, &q) {
                    let [min, max] = self.links()[j].qlim;
                    let (joint, value) = (j + 1, q[j]);
                    found.add(
                        t,
                        KinematicsError::OutOfLimits {
                            joint,
                            value,
                            min,
                            max,
                            current: None,
                        },
                    );
                }
                // One collision a move: once found, the move's other
                // samples are not measured. Nor are samples that cannot be
                // in contact: the arm has moved less since the last
                // measurement than the margin it then had.
                moved += (0..q.len())
                    .map(|j| reach[j] * (q[j] - last[j]).abs())
                    .sum::<f64>();
                last = q;
                if !found.has("Collision") && moved >= margin {
                    let (contact, m) = self.overlap_and_margin(&q, self.body_sizes(), MARGIN_CAP);
                    (margin, moved) = (m, 0.0);
                    if let Some(Contact { a, b, distance }) = contact {
                        found.add(t, KinematicsError::Collision { a, b, distance });
                    }
                }
                if let Some(limit) = &qdmax {
                    if fast_at.is_none() && (0..qd.len()).any(|j| qd[j].abs() > limit[j]) {
                        fast_at = Some(t);
                    }
                    for j in 0..qd.len() {
                        if qd[j].abs() > peak[j].abs() {
                            peak[j] = qd[j];
                        }
                    }
                }
                traj.t.push(t);
                traj.q.push(q);
                traj.qd.push(qd);
                traj.qdd.push(part.qdd[k]);
                moves.push(index as u32);
            }
            if let (Some(t), Some(limit)) = (fast_at, &qdmax) {
                if let Move::MoveJ { to, .. } = m {
                    peak = quintic_peak(&q_prev, &point(to), m.duration());
                }
                found.add(t, too_fast(&peak, limit, m.duration()));
            }
            // (`found` borrows `problems` until here.)
            // A target outside the limits, or in contact, is the point's
            // problem: name it.
            if let Some(to) = m.target() {
                let q_to = point(to);
                let mine = |kind: &str| problems[first..].iter().any(|p| p.error.kind() == kind);
                let out = !self.within_limits(&q_to);
                let touching =
                    mine("Collision") && self.overlap(&q_to, self.body_sizes()).is_some();
                for p in problems[first..].iter_mut() {
                    let kind = p.error.kind();
                    if (out && kind == "OutOfLimits") || (touching && kind == "Collision") {
                        p.point = Some(to.to_owned());
                    }
                }
            }
            start_time += m.duration();
            // The boundary exactly where the move says it ends.
            *traj.t.last_mut().expect("each move adds its end") = start_time;
            ends.push(start_time);
        }
        crate::math::sort_small_by(&mut problems, |a, b| a.t < b.t);
        Ok(ProgramPlan {
            trajectory: traj,
            moves,
            ends,
            problems,
        })
    }

    /// What is wrong with `program`'s form for this arm, without planning it: its points'
    /// lengths (each the arm's [`Robot::dof`]) and then [`Program::placed_problems`]. What a
    /// reader of a file or a link asks before it takes a program in; [`Robot::check_program`]
    /// reports these first.
    pub fn validate_program(&self, program: &Program) -> Vec<PlanProblem> {
        let mut problems = self.wrong_length_points(program);
        problems.extend(program.placed_problems());
        problems
    }

    /// The points whose joint vector is not of the robot's length: an
    /// [`KinematicsError::InvalidProgram`] `WrongType` at `points[i].q` each (detail
    /// `"array of 6 numbers"` for a six-joint arm), as a malformed program's.
    fn wrong_length_points(&self, program: &Program) -> Vec<PlanProblem> {
        let dof = self.dof();
        program
            .points
            .iter()
            .enumerate()
            .filter(|(_, p)| p.q.len() != dof)
            .map(|(i, p)| PlanProblem {
                move_index: None,
                point: Some(p.name.clone()),
                t: 0.0,
                error: KinematicsError::InvalidProgram {
                    path: format!("points[{i}].q"),
                    problem: crate::ProgramProblem::WrongType,
                    detail: format!("array of {dof} numbers"),
                    value: p.q.len() as f64,
                    limit: dof as f64,
                },
            })
            .collect()
    }

    /// Everything [`Robot::plan_program`] would find wrong, and a
    /// malformed program's [`Program::problems`] (with the move they are in
    /// where the path names one), and any point that no move uses but that is
    /// outside the limits or in contact. An empty list means the program can run.
    ///
    /// # Errors
    /// As [`Robot::plan_program`], except that a malformed program is
    /// reported in the list, not as an error.
    pub fn check_program(
        &self,
        program: &Program,
        options: &PlanOptions,
    ) -> Result<Vec<PlanProblem>> {
        let invalid = self.validate_program(program);
        if !invalid.is_empty() {
            return Ok(invalid);
        }
        let mut problems = self.plan_program(program, options)?.problems;
        for p in &program.points {
            let used = p.name == program.start
                || program.moves.iter().any(|m| m.target() == Some(&p.name));
            if !used {
                if let Err(error) = self.check_limits(&p.q) {
                    problems.push(PlanProblem {
                        move_index: None,
                        point: Some(p.name.clone()),
                        t: 0.0,
                        error,
                    });
                }
                if let Some(Contact { a, b, distance }) = self.overlap(&p.q, self.body_sizes()) {
                    problems.push(PlanProblem {
                        move_index: None,
                        point: Some(p.name.clone()),
                        t: 0.0,
                        error: KinematicsError::Collision { a, b, distance },
                    });
                }
            }
        }
        Ok(problems)
    }

    /// A `MoveL` from `q0` to `q1` at the move's own times `local`.
    #[inline(never)]
    fn move_line(
        &self,
        q0: &Joints,
        q1: &Joints,
        local: &[f64],
        start_time: f64,
        found: &mut MoveProblems<'_>,
    ) -> Result<JointTrajectory> {
        let (t0, t1) = (self.fkine_joints(q0), self.fkine_joints(q1));
        let config = self.configuration_at(q0, &t0)?;
        let end_config = self.configuration_at(q1, &t1)?;
        let here = self.singularities_of(q0)?;
        let there = self.singularities_of(q1)?;
        // A group decided at neither end (a singularity there) may differ.
        let on = 1e-9;
        let differs = [
            (
                config.wrist != end_config.wrist && here.wrist > on && there.wrist > on,
                5,
            ),
            (
                config.elbow != end_config.elbow && here.elbow > on && there.elbow > on,
                3,
            ),
            (
                config.shoulder != end_config.shoulder && here.shoulder > on && there.shoulder > on,
                1,
            ),
        ];
        let change = differs.iter().find(|(d, _)| *d).map(|&(_, joint)| joint);
        if let Some(joint) = change {
            found.add(
                start_time,
                KinematicsError::ConfigChange {
                    from: config.to_string(),
                    to: end_config.to_string(),
                    joint,
                    jumps: Vec::new(),
                },
            );
        }
        let cart = ctraj(&t0, &t1, Time::Vector(local))?;
        let mut q = Vec::with_capacity(local.len());
        let mut qd: Vec<Joints> = Vec::with_capacity(local.len());
        q.push(*q0);
        qd.push(Joints::filled(q0.len(), 0.0));
        let (mut prev, mut prev_config): (Joints, Configuration) = (*q0, config);
        let mut prev_singularities = here;
        for k in 1..local.len() {
            let (step, there) =
                self.step_from(&prev, prev_config, &prev_singularities, &cart.poses[k])?;
            if let Some(problem) = step.problem {
                // Out-of-limits samples are found with every move's; the
                // first sample out of reach gets the workspace distance.
                let kind = problem.kind();
                if kind == "Unreachable" && !found.has(kind) {
                    found.add(
                        start_time + local[k],
                        self.reach_error(problem, &cart.poses[k]),
                    );
                } else if kind != "OutOfLimits" {
                    found.add(start_time + local[k], problem);
                }
            }
            let last = k == local.len() - 1;
            if let (Some(singularity), false) = (step.lands_on, last) {
                // Through a singularity exactly at a sample: as crossing it.
                let joint = match singularity {
                    Singularity::Wrist => 5,
                    Singularity::Elbow => 3,
                    Singularity::Shoulder => 1,
                };
                found.add(
                    start_time + local[k],
                    KinematicsError::Singular {
                        singularity,
                        joint,
                        jumps: Vec::new(),
                    },
                );
            }
            if let (Some(s), Some(there)) = (step.solution, there) {
                (prev, prev_config, prev_singularities) =
                    (s.q, s.config.unwrap_or(prev_config), there);
            }
            if last && change.is_none() {
                // The point itself, not its pose solved back to rounding
                // (joint by joint: on a wrist singularity only q4 + q6 is
                // the point's, and the line arrives with its own q4).
                for j in 0..prev.len() {
                    if (prev[j] - q1[j]).abs() < 1e-9 {
                        prev[j] = q1[j];
                    }
                }
            }
            let v = Vector6::from_row_slice(&cart.velocity[k]);
            let rate = if cart.velocity[k] == [0.0; 6] {
                Some(Vector6::zeros())
            } else {
                self.jacob0(&prev)?
                    .fixed_columns::<6>(0)
                    .into_owned()
                    .lu()
                    .solve(&v)
            };
            // A singular Jacobian: the backward difference instead.
            let h = local[k] - local[k - 1];
            let rate: Joints = match rate {
                Some(r) if r.iter().all(|x| x.is_finite()) => Joints::from_fn(6, |j| r[j]),
                _ => Joints::from_fn(prev.len(), |j| (prev[j] - q[k - 1][j]) / h),
            };
            // A joint that jumps between samples, far beyond what its speed
            // at either sample covers: the line leaves (or crosses) a
            // singularity, where the joint would have to turn without bound.
            let jumps: Vec<Jump> = (0..prev.len())
                .filter_map(|j| {
                    let covered = 2.0 * h * qd[k - 1][j].abs().max(rate[j].abs());
                    let by = prev[j] - q[k - 1][j];
                    (by.abs() > covered + JUMP_SLACK).then_some(Jump { joint: j + 1, by })
                })
                .collect();
            if let Some(&Jump { joint, .. }) = jumps.first() {
                let singularity = self.nearest_singularity(&q[k - 1], &prev)?;
                found.add(
                    start_time + local[k],
                    KinematicsError::Singular {
                        singularity,
                        joint,
                        jumps,
                    },
                );
            }
            q.push(prev);
            qd.push(rate);
        }
        let qdd = derivative(local, &qd);
        Ok(JointTrajectory {
            t: local.to_vec(),
            q,
            qd,
            qdd,
        })
    }

    /// A `MoveL` of an arm without the closed form: each sample of the straight line solved
    /// by the numeric IK from the one before (the continuous motion), its rate by backward
    /// differences. A sample it cannot solve there ([`KinematicsError::NotSolved`]: out of
    /// reach, beyond a limit, or a singularity the line crosses) is reported once, and the
    /// arm holds until the line can be followed again.
    fn move_line_numeric(
        &self,
        q0: &Joints,
        q1: &Joints,
        local: &[f64],
        start_time: f64,
        found: &mut MoveProblems<'_>,
    ) -> Result<JointTrajectory> {
        let (t0, t1) = (self.fkine_joints(q0), self.fkine_joints(q1));
        let cart = ctraj(&t0, &t1, Time::Vector(local))?;
        let from_previous = crate::NumericIk {
            restarts: 0,
            ..self.numeric
        };
        let mut q = Vec::with_capacity(local.len());
        q.push(*q0);
        let mut prev = *q0;
        for k in 1..local.len() {
            let last = k == local.len() - 1;
            let solved = crate::numeric_ik::solve(self, &cart.poses[k], &prev, &from_previous)
                .first()
                .and_then(|v| Joints::from_slice(v));
            match solved {
                // The point itself where the line arrives at it, joint by joint, not its pose
                // solved back to rounding. An arm of more than six joints may arrive at the
                // point's pose with other joints (its null space): it keeps them, no jump.
                Some(mut next) if last => {
                    for j in 0..next.len() {
                        if (next[j] - q1[j]).abs() < 1e-9 {
                            next[j] = q1[j];
                        }
                    }
                    prev = next;
                }
                Some(next) => prev = next,
                None if !found.has("NotSolved") => found.add(
                    start_time + local[k],
                    KinematicsError::NotSolved { seeds: 1 },
                ),
                None => {}
            }
            q.push(prev);
        }
        let qd = derivative(local, &q);
        let qdd = derivative(local, &qd);
        Ok(JointTrajectory {
            t: local.to_vec(),
            q,
            qd,
            qdd,
        })
    }
}

/// Each joint's peak speed (rad/s, signed) in a [`jtraj`] from `q0` to `q1`
/// lasting `duration` s: the quintic's speed `Δ/T · 30τ²(1 − τ)²` is
/// greatest at `τ = ½`, `15/8 · Δ/T`, whether or not a sample falls there.
fn quintic_peak(q0: &Joints, q1: &Joints, duration: f64) -> Joints {
    Joints::from_fn(q0.len(), |j| 1.875 * (q1[j] - q0[j]) / duration)
}

/// The [`KinematicsError::TooFast`] of a move lasting `duration` s whose
/// joints peak at `peak` (rad/s, signed) against `limit` (rad/s): the joint
/// that needs the longest move, and that move's duration. A move's joint
/// speeds all scale as `1/T` with its duration `T` (a `MoveJ`'s quintic in
/// `t/T`, a `MoveL`'s path parameter a trapezoid in `t/T` on a path that does
/// not depend on `T`), so `T · peak/limit` is the shortest that keeps the
/// joint within its limit: exact for a `MoveJ`, whose peak is the quintic's
/// own; for a `MoveL` the peak is its fastest sample's, so the duration is
/// the one at which that sample would be at the limit.
fn too_fast(peak: &Joints, limit: &Joints, duration: f64) -> KinematicsError {
    let ratio = |j: usize| peak[j].abs() / limit[j];
    let j = (1..peak.len()).fold(0, |best, j| if ratio(j) > ratio(best) { j } else { best });
    KinematicsError::TooFast {
        joint: j + 1,
        value: peak[j],
        limit: limit[j],
        min_duration: duration * ratio(j),
    }
}

/// The margin (m) beyond which the collision check does not measure pairs:
/// a sample whose every pair is this far apart lets the next samples go
/// unmeasured until the arm has moved as far.
const MARGIN_CAP: f64 = 0.15;

impl Robot {
    /// The singularity nearest either of two joint vectors, relative to each
    /// one's "near" threshold.
    fn nearest_singularity(&self, a: &Joints, b: &Joints) -> Result<Singularity> {
        let (sa, sb) = (self.singularities_of(a)?, self.singularities_of(b)?);
        let wrist = sa.wrist.min(sb.wrist) / crate::Singularities::WRIST_NEAR;
        let elbow = sa.elbow.min(sb.elbow) / crate::Singularities::ELBOW_NEAR;
        let shoulder = sa.shoulder.min(sb.shoulder) / crate::Singularities::SHOULDER_NEAR;
        Ok(if wrist <= elbow && wrist <= shoulder {
            Singularity::Wrist
        } else if elbow <= shoulder {
            Singularity::Elbow
        } else {
            Singularity::Shoulder
        })
    }
}

/// The move index in a path such as `"moves[3].to"`.
impl Program {
    /// [`Program::problems`] (its form only: no motion is planned), each placed in the move its
    /// path names, as [`Robot::check_program`] reports them: what a reader of a file or a link
    /// asks before it takes a program in.
    pub fn placed_problems(&self) -> Vec<PlanProblem> {
        self.problems()
            .into_iter()
            .map(|error| PlanProblem {
                move_index: match &error {
                    KinematicsError::InvalidProgram { path, .. } => move_of(path),
                    _ => None,
                },
                point: None,
                t: 0.0,
                error,
            })
            .collect()
    }
}

fn move_of(path: &str) -> Option<usize> {
    let rest = path.strip_prefix("moves[")?;
    rest[..rest.find(']')?].parse().ok()
}
