//! Trajectories: quintic `jtraj`, trapezoidal `mtraj`, Cartesian `ctraj`
//! and its conversion to joint space. Every generator returns positions,
//! velocities and accelerations per sample.

use nalgebra::{Matrix4, UnitQuaternion, Vector3};

use crate::error::{check_finite, check_range, KinematicsError, Result, TimeProblem};
use crate::ik::Configuration;
use crate::joints::{joints_of, Joints, PerJoint};
use crate::robot::{Robot, NJOINTS};
use crate::transform::{is_rigid, Frame, NotRigid};

/// The most bytes of numbers a sampled result may hold: 8 MiB (8,388,608).
///
/// A result lives three times over while it is made and handed to a page (the core's vectors,
/// their copy in JavaScript, and wasm memory, which grows for good and never shrinks), so this
/// keeps a trajectory's or a program plan's peak near 25 MB and its copy to JavaScript to a few
/// milliseconds: what a phone's tab bears. Each kind of result gets as many samples as fit:
/// [`MAX_SAMPLES`], [`MAX_CARTESIAN_SAMPLES`], [`MAX_CARTESIAN_JOINT_SAMPLES`].
pub const MAX_RESULT_BYTES: usize = 8 << 20;

/// The samples of `bytes` bytes each that fit in [`MAX_RESULT_BYTES`].
const fn fitting(bytes: usize) -> usize {
    MAX_RESULT_BYTES / bytes
}

/// The most samples of a joint-space result (53,773): a [`JointTrajectory`]'s time, q, qd
/// and qdd (19 f64) and a program plan's move index (an i32), 156 bytes a sample; also the
/// most samples [`colon`] and [`time_vector`] give.
pub const MAX_SAMPLES: usize = fitting(19 * 8 + 4);

/// The most samples of a [`CartesianTrajectory`] (34,952): time, pose (16), path parameter,
/// velocity (6) and acceleration (6), 30 f64 a sample.
pub const MAX_CARTESIAN_SAMPLES: usize = fitting(30 * 8);

/// The most samples of a Cartesian path in joint space, [`Robot::ctraj_joint`] (29,959): its
/// joint trajectory (19 f64) and the pose of each sample the page is given with it (16).
pub const MAX_CARTESIAN_JOINT_SAMPLES: usize = fitting(35 * 8);

/// The most sample problems [`Robot::ctraj_joint`] lists (100): the first ones, in order;
/// [`CartesianJointPath::more_problems`] counts the rest.
pub const MAX_PROBLEMS: usize = 100;

/// The shortest gap between two samples of a time vector, and the smallest
/// step of [`colon`] and [`time_vector`], s (1 ns).
pub const MIN_STEP: f64 = 1e-9;

/// The shortest motion a time vector may describe, s (1 µs): below it the
/// velocities and accelerations of a motion between joint limits overflow.
pub const MIN_DURATION: f64 = 1e-6;

/// The longest motion a time vector may describe, s (10⁶ s, 11.6 days).
pub const MAX_DURATION: f64 = 1e6;

/// The largest magnitude of a trajectory's joint values (rad) and joint
/// velocities (rad/s): far beyond any joint, and small enough that every
/// result stays finite.
pub const MAX_JOINT_VALUE: f64 = 1e6;

/// How the samples of a trajectory are placed in time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Time<'a> {
    /// Explicit sample times, s: non-negative, strictly increasing. As in the
    /// toolbox, time is scaled by the *largest* value, so the motion ends at
    /// the last sample (for MATLAB's `0:0.056:2`, at 1.96 s).
    Vector(&'a [f64]),
    /// A number of samples (≥ 2) over normalised time 0…1 (toolbox
    /// `jtraj(q0, q1, n)`): velocities are per unit of normalised time.
    Samples(usize),
}

/// A joint-space trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct JointTrajectory {
    /// Sample times, s (normalised 0…1 for [`Time::Samples`]).
    pub t: Vec<f64>,
    /// Joint positions per sample, rad.
    pub q: Vec<Joints>,
    /// Joint velocities per sample, rad/s.
    pub qd: Vec<Joints>,
    /// Joint accelerations per sample, rad/s².
    pub qdd: Vec<Joints>,
}

fn bad_time(problem: TimeProblem, index: usize, value: f64, limit: f64) -> KinematicsError {
    KinematicsError::InvalidTime {
        problem,
        index,
        value,
        limit,
    }
}

/// Checks a motion's duration (s) against [`MIN_DURATION`] and [`MAX_DURATION`].
fn check_duration(duration: f64) -> Result<()> {
    if duration < MIN_DURATION {
        Err(bad_time(TimeProblem::TooShort, 0, duration, MIN_DURATION))
    } else if duration > MAX_DURATION {
        Err(bad_time(TimeProblem::TooLong, 0, duration, MAX_DURATION))
    } else {
        Ok(())
    }
}

/// Checks that `time` has from 2 to `max` samples.
fn check_count(time: Time<'_>, max: usize) -> Result<()> {
    let count = match time {
        Time::Samples(n) => n,
        Time::Vector(t) => t.len(),
    };
    if count < 2 {
        return Err(bad_time(TimeProblem::TooFewSamples, 0, count as f64, 2.0));
    }
    if count > max {
        return Err(bad_time(
            TimeProblem::TooManySamples,
            0,
            count as f64,
            max as f64,
        ));
    }
    Ok(())
}

/// Validates a time specification of at most `max` samples and returns the
/// sample times and the scale (the duration the motion is stretched over).
fn samples(time: Time<'_>, max: usize) -> Result<(Vec<f64>, f64)> {
    check_count(time, max)?;
    match time {
        Time::Samples(n) => Ok(((0..n).map(|i| i as f64 / (n - 1) as f64).collect(), 1.0)),
        Time::Vector(t) => {
            check_finite("time vector", t)?;
            if t[0] < 0.0 {
                return Err(bad_time(TimeProblem::Negative, 1, t[0], 0.0));
            }
            if let Some(i) = (1..t.len()).find(|&i| t[i] <= t[i - 1]) {
                return Err(bad_time(TimeProblem::NotIncreasing, i + 1, t[i], t[i - 1]));
            }
            let duration = t[t.len() - 1];
            check_duration(duration)?;
            if let Some(i) = (1..t.len()).find(|&i| t[i] - t[i - 1] < MIN_STEP) {
                return Err(bad_time(
                    TimeProblem::SamplesTooClose,
                    i + 1,
                    t[i] - t[i - 1],
                    MIN_STEP,
                ));
            }
            Ok((t.to_vec(), duration))
        }
    }
}

/// MATLAB's colon `0:step:stop`: `0, step, 2·step, …` up to the last
/// multiple of `step` not beyond `stop` (s). This is how the paper builds
/// `t = 0:0.056:2`: 36 samples, the last at 1.96 s. A sample within 1e-9 of
/// a step of `stop` counts as reaching it, as MATLAB's colon tolerates
/// rounding.
///
/// # Errors
/// [`KinematicsError::InvalidTime`] unless [`MIN_STEP`] ≤ `step` ≤ `stop`,
/// [`MIN_DURATION`] ≤ `stop` ≤ [`MAX_DURATION`] (and the last sample is
/// no earlier than [`MIN_DURATION`]) and there are fewer than
/// [`MAX_SAMPLES`] samples.
pub fn colon(step: f64, stop: f64) -> Result<Vec<f64>> {
    let n = sample_count(stop, step)?;
    let mut t: Vec<f64> = (0..=n).map(|i| i as f64 * step).collect();
    // Within the tolerance of stop (0.1·3 = 0.30000000000000004): stop itself.
    if t[n] > stop {
        t[n] = stop;
    }
    // The motion ends at the last sample, which may fall short of stop.
    check_duration(t[n])?;
    Ok(t)
}

/// The number of whole steps in `duration`, validated.
fn sample_count(duration: f64, step: f64) -> Result<usize> {
    if !(step.is_finite() && step >= MIN_STEP) {
        return Err(bad_time(TimeProblem::BadStep, 0, step, MIN_STEP));
    }
    if !(duration.is_finite() && duration >= step) {
        return Err(bad_time(TimeProblem::BadDuration, 0, duration, step));
    }
    check_duration(duration)?;
    // At most 1e6 / 1e-9 = 1e15: finite, and exact as an integer.
    let n = (duration / step + 1e-9).floor();
    // n + 1 samples, and time_vector may add one more.
    if n + 2.0 > MAX_SAMPLES as f64 {
        return Err(bad_time(
            TimeProblem::StepTooSmall,
            0,
            step,
            duration / (MAX_SAMPLES - 2) as f64,
        ));
    }
    Ok(n as usize)
}

/// Sample times `0, step, 2·step, …` ending exactly at `duration` (s); the
/// last step is shorter when `duration` is not a multiple of `step`.
///
/// A remainder shorter than [`MIN_STEP`] (or than 1e-9 of the duration)
/// lengthens the last step instead, so that the result is a valid time
/// vector for [`jtraj`].
///
/// # Errors
/// As [`colon`].
pub fn time_vector(duration: f64, step: f64) -> Result<Vec<f64>> {
    let n = sample_count(duration, step)?;
    let mut t: Vec<f64> = (0..=n).map(|i| i as f64 * step).collect();
    let last = t[n];
    if duration - last > (1e-9 * duration).max(MIN_STEP) {
        t.push(duration);
    } else {
        t[n] = duration;
    }
    Ok(t)
}

/// A trajectory's joint vector (rad, or m) or joint velocities (rad/s, or m/s): `n` finite
/// values within ±[`MAX_JOINT_VALUE`] (`n` is 1 to [`crate::MAX_LINKS`]: the start vector's
/// length, which every other vector must have).
fn traj_joints(what: &'static str, v: &[f64], n: usize) -> Result<Joints> {
    let v = joints_of(what, v, n)?;
    check_range(what, &v, MAX_JOINT_VALUE)?;
    Ok(v)
}

/// The start vector `q0` of a trajectory: 1 to [`crate::MAX_LINKS`] values.
fn start_joints(q0: &[f64]) -> Result<Joints> {
    let n = if (1..=crate::MAX_LINKS).contains(&q0.len()) {
        q0.len()
    } else {
        NJOINTS
    };
    traj_joints("start joint vector q0", q0, n)
}

fn joints_or_zero(what: &'static str, v: Option<&[f64]>, n: usize) -> Result<Joints> {
    match v {
        Some(v) => traj_joints(what, v, n),
        None => Ok(Joints::filled(n, 0.0)),
    }
}

/// Quintic-polynomial joint trajectory from `q0` to `q1` (toolbox `jtraj`),
/// with optional start and end velocities `qd0`, `qd1` (rad/s; default 0).
/// Zero end accelerations. With [`Time::Vector`] the motion spans `max(t)`.
///
/// Every output is finite. Between rest states (`qd0 = qd1 = 0`) no sample
/// leaves `[min(q0, q1), max(q0, q1)]` per joint, and the last sample is
/// exactly `q1`.
///
/// # Errors
/// [`KinematicsError::WrongLength`]/[`KinematicsError::NotFinite`]/
/// [`KinematicsError::OutOfRange`] (beyond ±[`MAX_JOINT_VALUE`]) for the
/// joint vectors and velocities, [`KinematicsError::InvalidTime`] for the
/// time (see [`Time`], [`MAX_SAMPLES`], [`MIN_STEP`], [`MIN_DURATION`],
/// [`MAX_DURATION`]).
// Not inlined: called once per trajectory or move; each inlined copy cost
// ~3 KB of wasm (measured with the program planner, 2026-12-15).
#[inline(never)]
pub fn jtraj(
    q0: &[f64],
    q1: &[f64],
    time: Time<'_>,
    qd0: Option<&[f64]>,
    qd1: Option<&[f64]>,
) -> Result<JointTrajectory> {
    let q0 = start_joints(q0)?;
    let n = q0.len();
    let q1 = traj_joints("end joint vector q1", q1, n)?;
    let qd0 = joints_or_zero("start velocity qd0", qd0, n)?;
    let qd1 = joints_or_zero("end velocity qd1", qd1, n)?;
    let (t, tscal) = samples(time, MAX_SAMPLES)?;
    // q(τ) = A τ⁵ + B τ⁴ + C τ³ + E τ + F, τ = t / tscal.
    let mut coef = PerJoint::filled(n, [0.0; 5]);
    for j in 0..n {
        let dq = q1[j] - q0[j];
        let (v0, v1) = (qd0[j] * tscal, qd1[j] * tscal);
        coef[j] = [
            6.0 * dq - 3.0 * (v1 + v0),
            -15.0 * dq + 8.0 * v0 + 7.0 * v1,
            10.0 * dq - 6.0 * v0 - 4.0 * v1,
            v0,
            q0[j],
        ];
    }
    Ok(sample_joints(t, n, |ti, j| {
        let [ca, cb, cc, ce, cf] = coef[j];
        let s = ti / tscal;
        // The polynomial at τ = 1 is q1 up to rounding; land on it exactly.
        let mut p = if s == 1.0 {
            q1[j]
        } else {
            (((ca * s + cb) * s + cc) * s * s + ce) * s + cf
        };
        if qd0[j] == 0.0 && qd1[j] == 0.0 {
            // Monotone between rest states: rounding must not overshoot.
            // max/min, not f64::clamp, whose panic message formats floats.
            p = p.max(q0[j].min(q1[j])).min(q0[j].max(q1[j]));
        }
        let v = (((5.0 * ca * s + 4.0 * cb) * s + 3.0 * cc) * s * s + ce) / tscal;
        let a = ((20.0 * ca * s + 12.0 * cb) * s + 6.0 * cc) * s / (tscal * tscal);
        (p, v, a)
    }))
}

/// Evaluates `f(t, joint) → (position, velocity, acceleration)` at every
/// sample time for each of the `joints` joints.
fn sample_joints(
    t: Vec<f64>,
    joints: usize,
    f: impl Fn(f64, usize) -> (f64, f64, f64),
) -> JointTrajectory {
    let n = t.len();
    let (mut q, mut qd, mut qdd) = (
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    );
    let zero = Joints::filled(joints, 0.0);
    for &ti in &t {
        let (mut p, mut v, mut a) = (zero, zero, zero);
        for j in 0..joints {
            (p[j], v[j], a[j]) = f(ti, j);
        }
        q.push(p);
        qd.push(v);
        qdd.push(a);
    }
    JointTrajectory { t, q, qd, qdd }
}

/// One scalar trapezoidal (linear segment with parabolic blends) profile from
/// `p0` to `p1` over `tf`, cruise speed 1.5× the mean speed (toolbox
/// `trapezoidal` with its default), so the blends last `tf / 3`.
///
/// Computed in normalised time `τ = t / tf` as `p0 + (p1 − p0) · f(τ)` with
/// `f` rising from 0 to 1, clamped between the end points and exactly `p1`
/// from `t = tf` on: mathematically the toolbox's formula, without its
/// overshoot by rounding and finite for every duration [`samples`] accepts.
#[derive(Debug, Clone, Copy)]
struct Trapezoid {
    p0: f64,
    p1: f64,
    tf: f64,
}

impl Trapezoid {
    fn new(p0: f64, p1: f64, tf: f64) -> Self {
        Self { p0, p1, tf }
    }

    /// Position, velocity, acceleration at time `t`.
    fn at(&self, t: f64) -> (f64, f64, f64) {
        let Self { p0, p1, tf } = *self;
        if p0 == p1 {
            return (p0, 0.0, 0.0);
        }
        let dp = p1 - p0;
        let tau = t / tf;
        // f, f' and f'' (per unit τ) of the normalised profile.
        let (f, fd, fdd) = if tau <= 1.0 / 3.0 {
            (2.25 * tau * tau, 4.5 * tau, 4.5)
        } else if tau <= 2.0 / 3.0 {
            (1.5 * tau - 0.25, 1.5, 0.0)
        } else {
            let r = (1.0 - tau).max(0.0);
            (1.0 - 2.25 * r * r, 4.5 * r, -4.5)
        };
        let p = if t >= tf {
            p1
        } else {
            (p0 + dp * f).max(p0.min(p1)).min(p0.max(p1))
        };
        (p, dp * fd / tf, dp * fdd / (tf * tf))
    }
}

/// Trapezoidal-velocity joint trajectory from `q0` to `q1` (toolbox
/// `mtraj(@trapezoidal, q0, q1, t)` with its default cruise speed, 1.5× the
/// mean speed of each joint). All joints start and stop together. Every
/// output is finite, no sample leaves `[min(q0, q1), max(q0, q1)]` per joint,
/// and the last sample is exactly `q1`.
///
/// # Errors
/// As [`jtraj`].
pub fn trapezoidal(q0: &[f64], q1: &[f64], time: Time<'_>) -> Result<JointTrajectory> {
    let q0 = start_joints(q0)?;
    let n = q0.len();
    let q1 = traj_joints("end joint vector q1", q1, n)?;
    let (t, tf) = samples(time, MAX_SAMPLES)?;
    let profiles: Vec<Trapezoid> = (0..n).map(|j| Trapezoid::new(q0[j], q1[j], tf)).collect();
    Ok(sample_joints(t, n, |ti, j| profiles[j].at(ti)))
}

/// A Cartesian straight-line trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct CartesianTrajectory {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Tool poses, 4×4, world frame.
    pub poses: Vec<Matrix4<f64>>,
    /// Path parameter 0…1 per sample (trapezoidal in time).
    pub s: Vec<f64>,
    /// Tool velocity per sample: `[vx, vy, vz, ωx, ωy, ωz]`, m/s and rad/s.
    pub velocity: Vec<[f64; 6]>,
    /// Tool acceleration per sample: `[ax, ay, az, αx, αy, αz]`, m/s², rad/s².
    pub acceleration: Vec<[f64; 6]>,
}

/// Cartesian trajectory from `t0` to `t1` (toolbox `ctraj`): the path
/// parameter follows a trapezoidal profile in time, the position moves on a
/// straight line and the orientation by quaternion slerp (shortest arc).
///
/// # Errors
/// [`KinematicsError::NotATransform`] for a non-rigid pose,
/// [`KinematicsError::InvalidTime`] for the time (at most
/// [`MAX_CARTESIAN_SAMPLES`] samples).
#[inline(never)] // as jtraj
pub fn ctraj(t0: &Matrix4<f64>, t1: &Matrix4<f64>, time: Time<'_>) -> Result<CartesianTrajectory> {
    for m in [t0, t1] {
        is_rigid(m).map_err(NotRigid::into_error)?;
    }
    let (t, tf) = samples(time, MAX_CARTESIAN_SAMPLES)?;
    let profile = Trapezoid::new(0.0, 1.0, tf);
    let (f0, f1) = (Frame::from_matrix(t0), Frame::from_matrix(t1));
    let quat = |f: &Frame| UnitQuaternion::from_matrix(&f.r);
    let (qa, mut qb) = (quat(&f0), quat(&f1));
    if qa.coords.dot(&qb.coords) < 0.0 {
        qb = UnitQuaternion::new_unchecked(-qb.into_inner());
    }
    let dp = f1.p - f0.p;
    // Relative rotation as an axis-angle vector in the world frame.
    let rel = qb * qa.inverse();
    let omega: Vector3<f64> = rel.scaled_axis();
    let n = t.len();
    let mut out = CartesianTrajectory {
        t: Vec::with_capacity(n),
        poses: Vec::with_capacity(n),
        s: Vec::with_capacity(n),
        velocity: Vec::with_capacity(n),
        acceleration: Vec::with_capacity(n),
    };
    for &ti in &t {
        let (s, sd, sdd) = profile.at(ti);
        let q = qa.try_slerp(&qb, s, 1e-12).unwrap_or(qa);
        // The end poses exactly, not as they come back from quaternions.
        let frame = if s <= 0.0 {
            f0
        } else if s >= 1.0 {
            f1
        } else {
            Frame {
                r: *q.to_rotation_matrix().matrix(),
                p: f0.p + dp * s,
            }
        };
        let v = dp * sd;
        let w = omega * sd;
        let a = dp * sdd;
        let al = omega * sdd;
        out.t.push(ti);
        out.poses.push(frame.to_matrix());
        out.s.push(s);
        out.velocity.push([v.x, v.y, v.z, w.x, w.y, w.z]);
        out.acceleration.push([a.x, a.y, a.z, al.x, al.y, al.z]);
    }
    Ok(out)
}

/// A sample of a Cartesian path that the arm cannot follow.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleProblem {
    /// Sample index, 0-based.
    pub index: usize,
    /// Sample time, s.
    pub t: f64,
    /// What is wrong: unreachable, or a joint out of limits.
    pub error: KinematicsError,
}

/// A Cartesian trajectory converted to joint space.
#[derive(Debug, Clone, PartialEq)]
pub struct CartesianJointPath {
    /// Joint positions, velocities and accelerations (by finite differences
    /// of the positions: central inside, one-sided at the ends).
    pub trajectory: JointTrajectory,
    /// The configuration kept along the whole path.
    pub config: Option<Configuration>,
    /// The first [`MAX_PROBLEMS`] samples that are unreachable or outside the
    /// joint limits, in order. An unreachable sample repeats the previous
    /// joint vector.
    pub problems: Vec<SampleProblem>,
    /// How many more samples have a problem than `problems` lists.
    pub more_problems: usize,
}

impl Robot {
    /// Cartesian trajectory from `t0` to `t1` (see [`ctraj`]), converted to
    /// joint space by inverse kinematics that keeps the configuration of the
    /// first sample's solution nearest `qref`, and at each step takes that
    /// configuration's solution nearest the previous sample.
    ///
    /// # Errors
    /// As [`ctraj`], with at most [`MAX_CARTESIAN_JOINT_SAMPLES`] samples;
    /// [`Robot::ikine`]'s errors when the first pose cannot be solved. Later
    /// samples that fail are listed in [`CartesianJointPath::problems`]
    /// rather than failing the whole path.
    pub fn ctraj_joint(
        &self,
        t0: &Matrix4<f64>,
        t1: &Matrix4<f64>,
        time: Time<'_>,
        qref: &[f64],
    ) -> Result<CartesianJointPath> {
        let qref = self.joints(qref)?;
        check_count(time, MAX_CARTESIAN_JOINT_SAMPLES)?;
        let cart = ctraj(t0, t1, time)?;
        let first = self.ikine(&cart.poses[0], &qref)?;
        let config = first[0].config;
        let mut prev = first[0].q;
        let from_previous = crate::NumericIk {
            restarts: 0,
            ..self.numeric
        };
        let mut q = Vec::with_capacity(cart.t.len());
        let (mut problems, mut more_problems) = (Vec::new(), 0);
        let mut note = |index: usize, error: KinematicsError| {
            if problems.len() < MAX_PROBLEMS {
                problems.push(SampleProblem {
                    index,
                    t: cart.t[index],
                    error,
                });
            } else {
                more_problems += 1;
            }
        };
        match config {
            Some(mut prev_config) => {
                let mut here = self.singularities_of(&prev)?;
                for (index, pose) in cart.poses.iter().enumerate() {
                    // The pendant's own step: the configuration-keeping solution
                    // nearest the previous sample (a singularity crossed is not a
                    // problem here, only reach and limits are).
                    let (step, there) = self.step_from(&prev, prev_config, &here, pose)?;
                    match (step.solution, there) {
                        (Some(s), Some(there)) => {
                            if let Err(error) = self.check_limits(&s.q) {
                                note(index, error);
                            }
                            prev = s.q;
                            prev_config = s.config.unwrap_or(prev_config);
                            here = there;
                        }
                        _ => note(index, step.problem.expect("an unreachable step says so")),
                    }
                    q.push(prev);
                }
            }
            // No closed form: the numeric IK from the previous sample (the continuous motion).
            None => {
                for (index, pose) in cart.poses.iter().enumerate() {
                    let next = crate::numeric_ik::solve(self, pose, &prev, &from_previous)
                        .first()
                        .and_then(|v| Joints::from_slice(v));
                    match next {
                        Some(next) => prev = next,
                        None => note(index, KinematicsError::NotSolved { seeds: 1 }),
                    }
                    q.push(prev);
                }
            }
        }
        let (qd, qdd) = differentiate(&cart.t, &q);
        Ok(CartesianJointPath {
            trajectory: JointTrajectory {
                t: cart.t,
                q,
                qd,
                qdd,
            },
            config,
            problems,
            more_problems,
        })
    }
}

/// First and second derivatives of sampled joint positions by finite
/// differences (non-uniform central differences inside, one-sided at ends).
fn differentiate(t: &[f64], q: &[Joints]) -> (Vec<Joints>, Vec<Joints>) {
    let d = |f: &[Joints]| -> Vec<Joints> {
        let n = f.len();
        (0..n)
            .map(|i| {
                let (a, b) = if i == 0 {
                    (0, 1)
                } else if i == n - 1 {
                    (n - 2, n - 1)
                } else {
                    (i - 1, i + 1)
                };
                Joints::from_fn(f[i].len(), |j| (f[b][j] - f[a][j]) / (t[b] - t[a]))
            })
            .collect()
    };
    let qd = d(q);
    let qdd = d(&qd);
    (qd, qdd)
}
