//! Inputs from a hostile audit: huge references, tiny and huge times,
//! extreme models and end points. Every accepted input gives finite, correct
//! output promptly; everything else is a typed error.

mod common;
use common::*;
use puma_kinematics::nalgebra::Matrix4;
use puma_kinematics::{IkSolver, Joints, KinematicsError as E, NumericIk, Robot};

const TOL: f64 = 1e-9;

/// Magnitudes 1, 10, …, 1e300, both signs, and a few awkward ones around
/// 2⁵³ turns.
fn magnitudes() -> Vec<f64> {
    let mut m: Vec<f64> = (0..=300).map(|k| 10f64.powi(k)).collect();
    m.extend([
        6e16,
        6e19,
        2f64.powi(53) * std::f64::consts::TAU,
        1e154,
        f64::MAX,
    ]);
    let neg: Vec<f64> = m.iter().map(|x| -x).collect();
    m.extend(neg);
    m
}

/// Every solution reproduces `target`, its flag is right, and the solutions
/// inside the limits come first.
fn check_solutions(robot: &Robot, target: &Matrix4<f64>, qref: &[f64; 6]) {
    let solutions = robot
        .ikine(target, qref)
        .unwrap_or_else(|e| panic!("qref {qref:?}: {e}"));
    for s in &solutions {
        assert!(
            s.q.iter().all(|v| v.is_finite()),
            "qref {qref:?}: {:?}",
            s.q
        );
        let (dp, dr) = pose_error(&robot.fkine(&s.q).unwrap(), target);
        assert!(
            dp < TOL && dr < TOL,
            "qref {qref:?}: {:?} ({:?}) misses by {dp:e} m, {dr:e}",
            s.q,
            s.config
        );
        assert_eq!(
            s.within_limits,
            robot.within_limits(&s.q),
            "qref {qref:?}: {:?}",
            s.q
        );
    }
    let inside = solutions.iter().take_while(|s| s.within_limits).count();
    assert!(
        inside > 0,
        "qref {qref:?}: the target's own q is inside the limits"
    );
    assert!(
        solutions[inside..].iter().all(|s| !s.within_limits),
        "qref {qref:?}: order"
    );
}

both! {
fn huge_ik_references_give_exact_solutions_promptly() {
    #[cfg(not(target_arch = "wasm32"))]
    let start = std::time::Instant::now();
    let robot = Robot::puma560();
    let qb = robot.named("qB").unwrap();
    let tb = robot.fkine(&qb).unwrap();
    let mut rng = Rng::new(1e16 as u64);
    let regular: Vec<[f64; 6]> = (0..3)
        .map(|_| {
            let lim = robot.qlim();
            std::array::from_fn(|i| rng.uniform(lim[i][0], lim[i][1]))
        })
        .collect();
    for m in magnitudes() {
        // The wrist-singular pose B, where q4 comes from the reference.
        for qref in [[0.0, 0.0, 0.0, m, 0.0, 0.0], [m; 6], [m, -m, m, m, -m, m]] {
            check_solutions(&robot, &tb, &qref);
            let nearest = robot.ikine_nearest(&tb, &qref).unwrap();
            assert!(nearest.within_limits);
            let q = robot.ikine_config(&tb, nearest.config.unwrap(), &qref).unwrap();
            let (dp, dr) = pose_error(&robot.fkine(&q).unwrap(), &tb);
            assert!(dp < TOL && dr < TOL, "ikine_config, qref {qref:?}");
        }
        for q in &regular {
            check_solutions(&robot, &robot.fkine(q).unwrap(), &[m; 6]);
        }
    }
    // The Cartesian path to pose B, joint space from a huge reference.
    let ta = robot.fkine(&robot.named("qA").unwrap()).unwrap();
    for m in [6e16, -1e19, 1e300] {
        let path = robot
            .ctraj_joint(&ta, &tb, puma_kinematics::Time::Samples(10), &[0.0, 0.0, 0.0, m, 0.0, 0.0])
            .unwrap();
        let cart = puma_kinematics::ctraj(&ta, &tb, puma_kinematics::Time::Samples(10)).unwrap();
        for (q, pose) in path.trajectory.q.iter().zip(&cart.poses) {
            let (dp, dr) = pose_error(&robot.fkine(q).unwrap(), pose);
            assert!(dp < TOL && dr < TOL, "ctraj_joint from qref[3] = {m:e}");
        }
    }
    // A small reference still fixes q4 at the singular pose.
    let keep = robot.ikine(&tb, &[0.0, 0.0, 0.0, 0.7, 0.0, 0.0]).unwrap();
    assert_eq!(keep[0].q[3], 0.7);
    #[cfg(not(target_arch = "wasm32"))]
    assert!(start.elapsed().as_secs_f64() < 20.0, "took {:?}", start.elapsed());
}
}

fn all_finite<'a>(rows: impl IntoIterator<Item = &'a Joints>) -> bool {
    rows.into_iter().all(|r| r.iter().all(|v| v.is_finite()))
}

fn finite_joint_traj(tr: &puma_kinematics::JointTrajectory) -> bool {
    all_finite(&tr.q)
        && all_finite(&tr.qd)
        && all_finite(&tr.qdd)
        && tr.t.iter().all(|t| t.is_finite())
}

fn is_invalid_time<T>(r: &Result<T, E>) -> bool {
    matches!(r, Err(E::InvalidTime { .. }))
}

both! {
fn tiny_durations_are_refused_not_nan() {
    use puma_kinematics::{ctraj, jtraj, trapezoidal, Time};
    let robot = Robot::puma560();
    let (qz, ones) = ([0.0; 6], [1.0; 6]);
    let r = trapezoidal(&qz, &ones, Time::Vector(&[0.0, 1e-160]));
    assert!(is_invalid_time(&r), "{r:?}");
    let (q0, q1) = (robot.named("qA").unwrap(), robot.named("qB").unwrap());
    let r = jtraj(&q0, &q1, Time::Vector(&[0.0, 5e-324]), None, None);
    assert!(is_invalid_time(&r), "{r:?}");
    let (ta, tb) = (robot.fkine(&q0).unwrap(), robot.fkine(&q1).unwrap());
    let r = ctraj(&ta, &tb, Time::Vector(&[0.0, 5e-324]));
    assert!(is_invalid_time(&r), "{r:?}");
    let r = robot.ctraj_joint(&ta, &tb, Time::Vector(&[0.0, 1e-300, 1.0]), &q0);
    assert!(is_invalid_time(&r), "{r:?}");
}
}

both! {
fn random_time_vectors_give_finite_output_or_invalid_time() {
    use puma_kinematics::{ctraj, jtraj, trapezoidal, Time};
    let robot = Robot::puma560();
    let lim = robot.qlim();
    let (ta, tb) = (
        robot.fkine(&robot.named("qA").unwrap()).unwrap(),
        robot.fkine(&robot.named("qn").unwrap()).unwrap(),
    );
    let mut rng = Rng::new(2);
    let (mut accepted, mut refused) = (0, 0);
    for round in 0..3000 {
        // Log-uniform steps from subnormal to 1e300 s, sometimes all alike.
        let n = 2 + (rng.next_u64() % 6) as usize;
        // A third over the whole range, the rest around the plausible.
        let scale = if round % 3 == 1 {
            10f64.powf(rng.uniform(-320.0, 300.0))
        } else {
            10f64.powf(rng.uniform(-10.0, 6.0))
        };
        let mut t = vec![if rng.uniform(0.0, 1.0) < 0.5 { 0.0 } else { scale * rng.uniform(0.0, 1.0) }];
        for _ in 1..n {
            let step = if round % 3 == 0 { scale } else { scale * 10f64.powf(rng.uniform(-3.0, 3.0)) };
            let next = t[t.len() - 1] + step;
            t.push(next);
        }
        let q0: [f64; 6] = std::array::from_fn(|i| rng.uniform(lim[i][0], lim[i][1]));
        let q1: [f64; 6] = std::array::from_fn(|i| rng.uniform(lim[i][0], lim[i][1]));
        let qd: [f64; 6] = std::array::from_fn(|_| rng.uniform(-10.0, 10.0));
        let time = Time::Vector(&t);
        for r in [jtraj(&q0, &q1, time, None, None), jtraj(&q0, &q1, time, Some(&qd), Some(&qd)), trapezoidal(&q0, &q1, time)] {
            match &r {
                Ok(tr) => {
                    assert!(finite_joint_traj(tr), "t = {t:?}");
                    accepted += 1;
                }
                Err(E::InvalidTime { .. } | E::NotFinite { .. }) => refused += 1,
                Err(e) => panic!("t = {t:?}: {e:?}"),
            }
        }
        match ctraj(&ta, &tb, time) {
            Ok(c) => {
                assert!(c.s.iter().all(|s| (0.0..=1.0).contains(s)), "t = {t:?}");
                assert!(c.velocity.iter().chain(&c.acceleration).all(|v| v.iter().all(|x| x.is_finite())), "t = {t:?}");
                assert!(c.poses.iter().all(|p| p.iter().all(|x| x.is_finite())), "t = {t:?}");
            }
            Err(E::InvalidTime { .. } | E::NotFinite { .. }) => {}
            Err(e) => panic!("t = {t:?}: {e:?}"),
        }
        if round % 20 == 0 {
            match robot.ctraj_joint(&ta, &tb, time, &q0) {
                Ok(p) => assert!(finite_joint_traj(&p.trajectory), "t = {t:?}"),
                Err(E::InvalidTime { .. } | E::NotFinite { .. }) => {}
                Err(e) => panic!("t = {t:?}: {e:?}"),
            }
        }
    }
    assert!(accepted > 1000 && refused > 1000, "{accepted} accepted, {refused} refused");
    // Huge joint vectors and velocities are refused rather than overflowing.
    let big = [1e308; 6];
    let neg = [-1e308; 6];
    assert!(matches!(jtraj(&big, &neg, Time::Samples(3), None, None), Err(E::OutOfRange { index: 1, .. })));
    assert!(matches!(trapezoidal(&big, &neg, Time::Samples(3)), Err(E::OutOfRange { .. })));
    let r = jtraj(&[0.0; 6], &[1.0; 6], Time::Vector(&[0.0, 1e5]), Some(&[1e300; 6]), None);
    assert!(matches!(r, Err(E::OutOfRange { .. })), "{r:?}");
    // colon and time_vector: whatever they accept is a valid time vector.
    for _ in 0..3000 {
        let duration = 10f64.powf(rng.uniform(-12.0, 12.0));
        // Down to 1e-4 of the duration (1e4 samples), and now and then far
        // smaller, which must be refused without building the vector.
        let ratio = if rng.uniform(0.0, 1.0) < 0.1 { rng.uniform(-300.0, -7.0) } else { rng.uniform(-4.0, 1.0) };
        let step = duration * 10f64.powf(ratio);
        for t in [puma_kinematics::colon(step, duration), puma_kinematics::time_vector(duration, step)] {
            match t {
                Ok(t) => {
                    let tr = jtraj(&[0.0; 6], &[1.0; 6], Time::Vector(&t), None, None)
                        .unwrap_or_else(|e| panic!("duration {duration:e}, step {step:e}: {e}"));
                    assert!(finite_joint_traj(&tr));
                }
                Err(E::InvalidTime { .. }) => {}
                Err(e) => panic!("{e:?}"),
            }
        }
    }
}
}

both! {
fn huge_sample_counts_are_refused_promptly() {
    use puma_kinematics::{colon, jtraj, time_vector, trapezoidal, Time, MAX_SAMPLES};
    #[cfg(not(target_arch = "wasm32"))]
    let start = std::time::Instant::now();
    assert!(is_invalid_time(&colon(5e-324, 1.0)));
    assert!(is_invalid_time(&colon(1e-9, 1e5)), "1e14 samples");
    assert!(is_invalid_time(&time_vector(1.0, 1e-300)));
    assert!(is_invalid_time(&time_vector(1e6, 1e-3)), "1e9 samples");
    // A million samples of 1 s (152 MB of trajectory) was once accepted.
    assert!(is_invalid_time(&time_vector(1.0, 1e-6)), "10⁶ samples");
    let q = [0.0; 6];
    for n in [usize::MAX, usize::MAX / 2, 1_000_000, MAX_SAMPLES + 1] {
        assert!(is_invalid_time(&jtraj(&q, &q, Time::Samples(n), None, None)), "{n}");
        assert!(is_invalid_time(&trapezoidal(&q, &q, Time::Samples(n))), "{n}");
    }
    // The largest allowed counts still work.
    let last = time_vector(1.0, 1.0 / (MAX_SAMPLES - 2) as f64).unwrap();
    assert!(last.len() <= MAX_SAMPLES, "{}", last.len());
    assert_eq!(jtraj(&q, &q, Time::Vector(&last), None, None).unwrap().t.len(), last.len());
    assert_eq!(jtraj(&q, &q, Time::Samples(MAX_SAMPLES), None, None).unwrap().t.len(), MAX_SAMPLES);
    #[cfg(not(target_arch = "wasm32"))]
    assert!(start.elapsed().as_secs_f64() < 20.0, "took {:?}", start.elapsed());
}
}

both! {
fn every_sampled_result_fits_the_byte_budget() {
    use puma_kinematics::{
        ctraj, jtraj, Time, MAX_CARTESIAN_JOINT_SAMPLES,
        MAX_CARTESIAN_SAMPLES, MAX_RESULT_BYTES, MAX_SAMPLES,
    };
    // Numbers a sample: a joint trajectory (t, q, qd, qdd) and a plan's move index; a
    // Cartesian one (t, T, s, velocity, acceleration); a Cartesian path in joint space with
    // the pose of each sample.
    const { assert!(MAX_SAMPLES * (19 * 8 + 4) <= MAX_RESULT_BYTES) };
    const { assert!(MAX_CARTESIAN_SAMPLES * 30 * 8 <= MAX_RESULT_BYTES) };
    const { assert!(MAX_CARTESIAN_JOINT_SAMPLES * 35 * 8 <= MAX_RESULT_BYTES) };
    const { assert!(MAX_RESULT_BYTES <= 8 << 20) };
    let robot = Robot::puma560();
    let q = robot.named("qn").unwrap();
    let (a, b) = (robot.fkine(&q).unwrap(), robot.fkine(&robot.named("qA").unwrap()).unwrap());
    let limit = |r: Result<(), E>| match r {
        Err(E::InvalidTime { limit, .. }) => limit,
        other => panic!("{other:?}"),
    };
    let n = MAX_SAMPLES + 1;
    assert_eq!(limit(jtraj(&q, &q, Time::Samples(n), None, None).map(|_| ())), MAX_SAMPLES as f64);
    let n = MAX_CARTESIAN_SAMPLES + 1;
    assert_eq!(limit(ctraj(&a, &b, Time::Samples(n)).map(|_| ())), MAX_CARTESIAN_SAMPLES as f64);
    let n = MAX_CARTESIAN_JOINT_SAMPLES + 1;
    let r = robot.ctraj_joint(&a, &b, Time::Samples(n), &q).map(|_| ());
    assert_eq!(limit(r), MAX_CARTESIAN_JOINT_SAMPLES as f64);
    assert_eq!(ctraj(&a, &b, Time::Samples(MAX_CARTESIAN_SAMPLES)).unwrap().t.len(), MAX_CARTESIAN_SAMPLES);
}
}

both! {
fn a_path_out_of_reach_lists_its_first_problems_and_counts_the_rest() {
    use puma_kinematics::{Time, MAX_CARTESIAN_JOINT_SAMPLES, MAX_PROBLEMS};
    // The audit's call: from qn to a pose 5 m away, a sample count the arm cannot follow.
    let robot = Robot::puma560();
    let q = robot.named("qn").unwrap();
    let a = robot.fkine(&q).unwrap();
    let mut far = Matrix4::identity();
    far[(0, 3)] = 3.0;
    far[(1, 3)] = 3.0;
    far[(2, 3)] = 3.0;
    let n = MAX_CARTESIAN_JOINT_SAMPLES;
    let path = robot.ctraj_joint(&a, &far, Time::Samples(n), &q).unwrap();
    assert_eq!(path.problems.len(), MAX_PROBLEMS);
    assert!(path.more_problems > n / 2, "{}", path.more_problems);
    // The first ones, in order; the rest only counted.
    assert!(path.problems.windows(2).all(|w| w[0].index < w[1].index));
    let few = robot.ctraj_joint(&a, &far, Time::Samples(50), &q).unwrap();
    assert_eq!(few.more_problems, 0);
    assert_eq!(few.problems.last().unwrap().index, 49);
}
}

both! {
fn workspace_distances_of_points_beyond_the_length_limit_are_refused() {
    use puma_kinematics::MAX_TRANSLATION;
    let ws = Robot::puma560().workspace().unwrap();
    // Once 0.1491 and −5.98e153 ("inside").
    for p in [[1e155, 0.0, 0.0], [1e154, 1e154, 1e154], [0.0, 0.0, -1.000001e6], [f64::MAX, 0.0, 0.0]] {
        match ws.distance_outside_point(&p) {
            Err(E::OutOfRange { limit, .. }) => assert_eq!(limit, MAX_TRANSLATION),
            other => panic!("{p:?}: {other:?}"),
        }
    }
    assert!(matches!(ws.distance_outside_point(&[f64::NAN, 0.0, 0.0]), Err(E::NotFinite { .. })));
    assert!(matches!(ws.distance_outside_point(&[0.0, 0.0]), Err(E::WrongLength { .. })));
    // At the limit: outside by about the distance itself, less the reach.
    for p in [[1e6, 0.0, 0.0], [-1e6, 1e6, 1e6]] {
        let d = ws.distance_outside_point(&p).unwrap();
        let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        assert!(d > r - 2.0 && d < r + 2.0, "{p:?}: {d}");
    }
    let inside = ws.distance_outside_point(&[0.5, 0.2, 0.3]).unwrap();
    assert_eq!(inside, ws.distance_outside(&puma_kinematics::nalgebra::Vector3::new(0.5, 0.2, 0.3)));
}
}

both! {
fn trapezoidal_and_jtraj_end_exactly_and_never_overshoot() {
    use puma_kinematics::{jtraj, time_vector, trapezoidal, Time};
    let robot = Robot::puma560();
    let lim = robot.qlim();
    let mut rng = Rng::new(98);
    for round in 0..3000 {
        let q0: [f64; 6] = std::array::from_fn(|i| rng.uniform(lim[i][0], lim[i][1]));
        let q1: [f64; 6] = std::array::from_fn(|i| rng.uniform(lim[i][0], lim[i][1]));
        let duration = rng.uniform(0.1, 10.0);
        let n = 2 + (rng.next_u64() % 60) as usize;
        let t: Vec<f64> = if round % 2 == 0 {
            (0..n).map(|i| duration * i as f64 / (n - 1) as f64).collect()
        } else {
            time_vector(duration, rng.uniform(0.01, duration)).unwrap()
        };
        for tr in [trapezoidal(&q0, &q1, Time::Vector(&t)).unwrap(), jtraj(&q0, &q1, Time::Vector(&t), None, None).unwrap()] {
            assert_eq!(tr.q[0], q0);
            assert_eq!(*tr.q.last().unwrap(), q1, "ends exactly at q1");
            for q in &tr.q {
                for j in 0..6 {
                    assert!(q0[j].min(q1[j]) <= q[j] && q[j] <= q0[j].max(q1[j]), "joint {}: {} outside {}…{}", j + 1, q[j], q0[j], q1[j]);
                }
            }
        }
    }
    // Between the two limit poses every sample stays within the limits.
    let lo: [f64; 6] = std::array::from_fn(|i| lim[i][0]);
    let hi: [f64; 6] = std::array::from_fn(|i| lim[i][1]);
    for (a, b) in [(lo, hi), (hi, lo)] {
        for samples in [2, 3, 36, 101, 1000] {
            for tr in [trapezoidal(&a, &b, Time::Samples(samples)).unwrap(), jtraj(&a, &b, Time::Samples(samples), None, None).unwrap()] {
                assert!(tr.q.iter().all(|q| robot.within_limits(q)), "{samples} samples");
                assert_eq!(*tr.q.last().unwrap(), b);
            }
        }
    }
}
}

/// The PUMA560's model edited by `json_edit`, which both doors accept alike.
fn model_loads(json_edit: impl FnOnce(&mut puma_kinematics::RobotModel)) -> Robot {
    let mut model = Robot::puma560().model();
    json_edit(&mut model);
    let text = serde_json::to_string(&model).unwrap();
    let from_json = Robot::from_json(&text).unwrap();
    let robot = Robot::new(model).unwrap();
    assert_eq!(from_json, robot);
    robot
}

fn model_error(json_edit: impl FnOnce(&mut puma_kinematics::RobotModel)) -> E {
    let mut model = Robot::puma560().model();
    json_edit(&mut model);
    // Both doors: the Rust constructor and the JSON reader.
    let text = serde_json::to_string(&model).unwrap();
    let from_json = Robot::from_json(&text);
    let e = Robot::new(model).unwrap_err();
    if !matches!(
        e,
        E::InvalidModel {
            problem: puma_kinematics::ModelProblem::NotFinite,
            ..
        }
    ) {
        assert_eq!(from_json.unwrap_err(), e);
    }
    e
}

both! {
fn extreme_models_are_refused_with_the_field() {
    use puma_kinematics::ModelProblem as P;
    let field_of = |e: &E| match e {
        E::InvalidModel { field, problem, .. } => (field.clone(), *problem),
        other => panic!("{other:?}"),
    };
    let e = model_error(|m| m.base[0][3] = 1.7e308);
    assert_eq!(field_of(&e), ("base[0][3]".into(), P::TooLarge));
    assert_eq!(e.to_string(), "invalid robot model: base[0][3] is 1.7e+308, but its magnitude may be at most 100");
    assert_eq!(field_of(&model_error(|m| m.tool[2][3] = -101.0)), ("tool[2][3]".into(), P::TooLarge));
    assert_eq!(field_of(&model_error(|m| m.links[2].offset = 1e308)), ("links[2].offset".into(), P::TooLarge));
    assert_eq!(field_of(&model_error(|m| m.links[3].d = 1e200)), ("links[3].d".into(), P::TooLarge));
    assert_eq!(field_of(&model_error(|m| m.links[1].a = -1e3)), ("links[1].a".into(), P::TooLarge));
    assert_eq!(field_of(&model_error(|m| m.links[4].alpha = 1e10)), ("links[4].alpha".into(), P::TooLarge));
    let two55 = 2f64.powi(55);
    assert_eq!(field_of(&model_error(|m| m.links[0].qlim = [two55, two55 + 8.0])), ("links[0].qlim[0]".into(), P::TooLarge));
    assert_eq!(field_of(&model_error(|m| m.links[5].qlim = [-12.0, 12.0])), ("links[5].qlim".into(), P::LimitSpanTooLarge));
    assert_eq!(field_of(&model_error(|m| m.named[1].q[2] = 1e300)), ("named[1].q[2]".into(), P::TooLarge));
    assert_eq!(field_of(&model_error(|m| m.named[0].q[5] = f64::NAN)), ("named[0].q[5]".into(), P::NotFinite));
    assert_eq!(field_of(&model_error(|m| m.links[0].d = f64::INFINITY)), ("links[0].d".into(), P::NotFinite));
    assert_eq!(field_of(&model_error(|m| m.links.pop().map(|_| ()).unwrap())), ("named[0].q".into(), P::WrongPoseLength));
    // Five links: a robot of five joints, with the numeric IK.
    let five = model_loads(|m| { m.links.pop(); m.named.clear(); });
    assert_eq!((five.dof(), five.ik_solver()), (5, IkSolver::Numeric));
    assert_eq!(field_of(&model_error(|m| m.links.clear())), ("links".into(), P::WrongLinkCount));
    assert_eq!(field_of(&model_error(|m| m.links = vec![m.links[0].clone(); 13])), ("links".into(), P::WrongLinkCount));
    // A prismatic or a flipped joint: six joints, with the numeric IK.
    let prismatic = model_loads(|m| m.links[2].kind = puma_kinematics::JointKind::Prismatic);
    assert_eq!((prismatic.dof(), prismatic.ik_solver()), (6, IkSolver::Numeric));
    assert_eq!(prismatic.links()[2].kind, puma_kinematics::JointKind::Prismatic);
    let flipped = model_loads(|m| m.links[0].flip = true);
    assert_eq!((flipped.dof(), flipped.ik_solver()), (6, IkSolver::Numeric));
    assert!(flipped.links()[0].flip);
    assert_eq!(field_of(&model_error(|m| m.named[1].q.pop().map(|_| ()).unwrap())), ("named[1].q".into(), P::WrongPoseLength));
    let e = model_error(|m| m.tool[0][0] = 2.0);
    assert!(matches!(e, E::InvalidModel { problem: P::NotOrthonormal, .. }), "{e:?}");
    let e = model_error(|m| {
        m.tool[0][0] = -1.0;
        m.tool[1][1] = 1.0;
        m.tool[2][2] = 1.0;
        m.tool[1][0] = 0.0;
    });
    // diag(−1, 1, 1): orthonormal, a reflection.
    assert!(matches!(e, E::InvalidModel { problem: P::Reflection, .. }), "{e:?}");
    let e = model_error(|m| m.base[3][0] = 0.5);
    assert_eq!(field_of(&e), ("base[3][0]".into(), P::BadLastRow));
    // At the bounds: accepted.
    let mut model = Robot::puma560().model();
    model.base[0][3] = 100.0;
    model.links[2].offset = std::f64::consts::TAU;
    model.links[5].qlim = [-2.0 * std::f64::consts::TAU, 0.0];
    assert!(Robot::new(model).is_ok());
    // A named pose outside the limits but bounded is accepted: the printed
    // Table 1 names pose B, which its joint-3 limits exclude (erratum 3).
    let printed = Robot::puma560_as_printed();
    assert!(!printed.within_limits(&printed.named("qB").unwrap()));
    // A forearm of no length: refused by the IK, not NaN.
    let mut model = Robot::puma560().model();
    model.links[3].a = 0.0;
    model.links[3].d = 0.0;
    let robot = Robot::new(model).unwrap();
    let t = robot.fkine(&[0.1; 6]).unwrap();
    // Its IK is the numeric one; the closed form's reason is what a closed-form step gives.
    assert_eq!(robot.ik_solver(), IkSolver::Numeric);
    match robot.ikine(&t, &[0.0; 6]) {
        Ok(solutions) => {
            for s in solutions {
                let (dp, dr) = pose_error(&robot.fkine(&s.q).unwrap(), &t);
                assert!(dp < TOL && dr < TOL, "{:?} misses by {dp:e} m, {dr:e}", s.q);
            }
        }
        Err(e) => assert!(matches!(e, E::NotSolved { .. }), "{e:?}"),
    }
    let e = robot.step_to(&[0.0; 6], Default::default(), &t).unwrap_err();
    assert!(matches!(e, E::UnsupportedGeometry { problem: puma_kinematics::GeometryProblem::ZeroForearm, .. }), "{e:?}");
}
}

/// A random model inside every bound: lengths up to 100 m (some zero, some
/// tiny), offsets up to a turn, limits up to two turns, base and tool
/// anywhere within 100 m; PUMA-type twists most of the time.
fn random_model(rng: &mut Rng) -> puma_kinematics::RobotModel {
    use puma_kinematics::{rpy2tr, DhConvention, Link, RobotModel, RpyOrder};
    use std::f64::consts::{FRAC_PI_2, PI, TAU};
    let length = |rng: &mut Rng| match rng.next_u64() % 4 {
        0 => 0.0,
        1 => rng.uniform(-100.0, 100.0),
        _ => 10f64.powf(rng.uniform(-12.0, 2.0)) * if rng.next_u64() % 2 == 0 { 1.0 } else { -1.0 },
    };
    let standard = rng.next_u64() % 2 == 0;
    // PUMA-type twists, and zero lengths where the closed form needs them.
    let (twists, zero_a) = if standard {
        (
            [-FRAC_PI_2, 0.0, -FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, 0.0],
            [0, 3, 4],
        )
    } else {
        (
            [0.0, -FRAC_PI_2, 0.0, -FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2],
            [1, 4, 5],
        )
    };
    let general = rng.next_u64() % 5 == 0;
    let links = (0..6)
        .map(|i| {
            let alpha = if general {
                rng.uniform(-TAU, TAU)
            } else {
                twists[i] + if rng.next_u64() % 4 == 0 { PI } else { 0.0 }
            };
            let lo = rng.uniform(-2.0 * TAU, 2.0 * TAU - 0.1);
            let hi = rng.uniform(lo + 1e-6, (lo + 2.0 * TAU).min(2.0 * TAU));
            let (mut a, mut d) = (length(rng), length(rng));
            if !general && zero_a.contains(&i) {
                a = 0.0;
            }
            if !general && i == 4 {
                d = 0.0;
            }
            Link {
                offset: rng.uniform(-TAU, TAU),
                ..Link::new(alpha, a, d, [lo, hi])
            }
        })
        .collect();
    let frame = |rng: &mut Rng| {
        let m = rpy2tr(
            [
                rng.uniform(-PI, PI),
                rng.uniform(-PI, PI),
                rng.uniform(-PI, PI),
            ],
            RpyOrder::Zyx,
        );
        let mut rows: [[f64; 4]; 4] = std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)]));
        for row in rows.iter_mut().take(3) {
            row[3] = rng.uniform(-100.0, 100.0);
        }
        rows
    };
    let (base, tool) = (frame(rng), frame(rng));
    let convention = if standard {
        DhConvention::Standard
    } else {
        DhConvention::Modified
    };
    RobotModel {
        name: "random".into(),
        convention,
        links,
        base,
        tool,
        named: vec![],
        ..RobotModel::default()
    }
}

both! {
fn every_accepted_model_gives_finite_results() {
    let mut rng = Rng::new(308);
    let mut solved = 0;
    for _ in 0..400 {
        let mut robot = Robot::new(random_model(&mut rng)).expect("inside every bound");
        // A few restarts: finiteness, not the search, is what this test is about (the full 100
        // made it 20 s in release and minutes under wasm).
        robot.set_numeric_ik(NumericIk { restarts: 3, ..NumericIk::default() });
        let lim = robot.qlim();
        for k in 0..10 {
            let q: [f64; 6] = match k {
                0 => [1e300; 6],
                1 => [-1e17; 6],
                _ => std::array::from_fn(|i| rng.uniform(lim[i][0], lim[i][1])),
            };
            let t = robot.fkine(&q).unwrap();
            assert!(t.iter().all(|v| v.is_finite()), "{q:?}");
            assert!(robot.fkine_all(&q).unwrap().iter().all(|m| m.iter().all(|v| v.is_finite())));
            assert!(robot.jacob0(&q).unwrap().iter().all(|v| v.is_finite()));
            assert!(robot.manipulability(&q).unwrap().is_finite());
            match robot.singularities(&q) {
                Ok(Some(s)) => assert!(s.wrist.is_finite() && s.elbow.is_finite() && s.shoulder.is_finite()),
                Ok(None) => assert_eq!(robot.ik_solver(), IkSolver::Numeric),
                Err(e) => panic!("{e:?}"),
            }
            for qref in [q, [0.0; 6], [1e300; 6]] {
                match robot.ikine(&t, &qref) {
                    Ok(solutions) => {
                        solved += 1;
                        for s in solutions {
                            assert!(s.q.iter().all(|v| v.is_finite()), "{:?}", s.q);
                            assert!(robot.fkine(&s.q).unwrap().iter().all(|v| v.is_finite()));
                        }
                    }
                    Err(E::UnsupportedGeometry { .. } | E::Unreachable { .. } | E::NotSolved { .. }) => {}
                    Err(e) => panic!("{e:?}"),
                }
            }
        }
    }
    assert!(solved > 1000, "{solved}");
}
}
