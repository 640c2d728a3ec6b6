//! Messages that tell the truth (issue 16 §4): the numbers a `TooFast`, a
//! singular or configuration-changing jog, an out-of-reach target and a
//! joint-limit stop report, each checked against a computation of its own.

mod common;
use puma_kinematics::nalgebra::{Matrix4, Rotation3, Vector3};
use puma_kinematics::{
    to_fixed, Field, JogFrame, Joints, Jump, KinematicsError, Move, PlanOptions, Program, Robot,
    TaughtPoint,
};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn deg(q: [f64; 6]) -> [f64; 6] {
    q.map(|x| x * DEG)
}

/// A program of one move from A to B.
fn one_move(a: [f64; 6], b: [f64; 6], mv: Move) -> Program {
    let point = |name: &str, q: [f64; 6]| TaughtPoint {
        name: name.into(),
        q: Joints::from(q),
    };
    Program::new("puma560", vec![point("A", a), point("B", b)], "A", vec![mv])
}

fn too_fast(robot: &Robot, program: &Program, limit: f64) -> Option<KinematicsError> {
    let options = PlanOptions {
        dt: 0.01,
        qdmax: Some(Joints::from([limit; 6])),
    };
    let problems = robot.check_program(program, &options).unwrap();
    problems
        .into_iter()
        .map(|p| p.error)
        .find(|e| e.kind() == "TooFast")
}

both! {
fn too_fast_reports_the_peak_and_the_shortest_duration() {
    // A 2 s MoveJ of 40° on J1 at a 30°/s limit: the quintic peaks at
    // 15/8 · Δ/T = 37.5°/s (the first sample over the limit is only 30.2°/s),
    // and T · peak/limit = 15/8 · Δ/limit = 2.5 s is the shortest move.
    let robot = Robot::puma560();
    let a = deg([0.0, -45.0, -30.0, 0.0, 45.0, 0.0]);
    let mut b = a;
    b[0] += 40.0 * DEG;
    let limit = 30.0 * DEG;
    let e = too_fast(&robot, &one_move(a, b, Move::MoveJ { to: "B".into(), duration: 2.0 }), limit)
        .expect("too fast");
    let KinematicsError::TooFast { joint, value, limit: l, min_duration } = e.clone() else { unreachable!() };
    let (delta, t) = (40.0 * DEG, 2.0);
    let peak = 15.0 / 8.0 * delta / t;
    assert_eq!((joint, l), (1, limit));
    assert!((value - peak).abs() <= 1e-15, "{value} vs {peak}");
    assert_eq!(to_fixed(value / DEG, 2), "37.50");
    let shortest = 15.0 / 8.0 * delta / limit;
    assert!((min_duration - shortest).abs() <= 1e-12 && (shortest - 2.5).abs() < 1e-12, "{min_duration}");
    assert!(e.fields().contains(&("minDuration", Field::Num(min_duration))));
    assert!(e.to_string().contains("peak of 37.50°/s, over its limit of 30.00°/s; the move must last at least 2.5"), "{e}");
    // The first sample over the limit is much slower than the peak.
    let plan = robot.plan_program(&one_move(a, b, Move::MoveJ { to: "B".into(), duration: 2.0 }), &PlanOptions::default()).unwrap();
    let first = plan.trajectory.qd.iter().map(|qd| qd[0]).find(|v| v.abs() > limit).unwrap();
    assert_eq!(to_fixed(first / DEG, 1), "30.2");
    // That duration passes; a hair shorter does not.
    for (duration, fast) in [(min_duration, false), (2.5, false), (2.49, true), (2.2, true)] {
        let p = one_move(a, b, Move::MoveJ { to: "B".into(), duration });
        assert_eq!(too_fast(&robot, &p, limit).is_some(), fast, "{duration} s");
    }
}
}

both! {
fn too_fast_in_a_straight_line_scales_its_fastest_sample() {
    // A MoveL's joint speeds scale as 1/T too (the path does not depend on
    // T): the reported peak is the fastest sample's, and the duration is
    // the one at which it would be at the limit.
    let robot = Robot::puma560();
    let a = deg([0.0, -45.0, -30.0, 0.0, 45.0, 0.0]);
    let b = deg([20.0, -35.0, -40.0, 0.0, 40.0, 10.0]);
    let mv = |duration| Move::MoveL { to: "B".into(), duration };
    let limit = 10.0 * DEG;
    let program = one_move(a, b, mv(1.0));
    let e = too_fast(&robot, &program, limit).expect("too fast");
    let KinematicsError::TooFast { joint, value, min_duration, .. } = e else { unreachable!() };
    let plan = robot.plan_program(&program, &PlanOptions { dt: 0.01, qdmax: None }).unwrap();
    let fastest = |j: usize| plan.trajectory.qd.iter().map(|qd| qd[j].abs()).fold(0.0, f64::max);
    let worst = (0..6).max_by(|&x, &y| fastest(x).total_cmp(&fastest(y))).unwrap();
    assert_eq!(joint, worst + 1);
    assert_eq!(value.abs(), fastest(worst));
    assert!((min_duration - 1.0 * fastest(worst) / limit).abs() < 1e-12);
    assert!(too_fast(&robot, &one_move(a, b, mv(min_duration * 1.001)), limit).is_none());
    assert!(too_fast(&robot, &one_move(a, b, mv(min_duration * 0.99)), limit).is_some());
}
}

/// The tool pose `T` turned by `r` (rad) about world-parallel axes through its point.
fn turned(t: &Matrix4<f64>, r: Vector3<f64>) -> Matrix4<f64> {
    let mut out = *t;
    let rot = Rotation3::new(r).matrix() * t.fixed_view::<3, 3>(0, 0);
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&rot);
    out
}

both! {
fn a_singular_jog_names_the_joints_that_would_jump() {
    // A −10° world pitch from q5 = 5°: the nearest solution takes J5 to
    // −5° (the other wrist configuration); the one that keeps the
    // configuration flips J4 and J6 by 180°.
    let robot = Robot::puma560();
    let q = deg([0.0, -45.0, -30.0, 0.0, 5.0, 0.0]);
    let jog = robot.jog(&q, &[0.0, 0.0, 0.0, 0.0, -10.0 * DEG, 0.0], JogFrame::World).unwrap();
    let Some(KinematicsError::Singular { jumps, .. }) = jog.stopped_by.clone() else { panic!("{:?}", jog.stopped_by) };
    // Independently, from the eight solutions of the stepped pose.
    let target = turned(&robot.fkine(&q).unwrap(), Vector3::new(0.0, -10.0 * DEG, 0.0));
    let solutions = robot.ikine(&target, &q).unwrap();
    let config = robot.configuration(&q).unwrap();
    let d2 = |s: &[f64]| s.iter().zip(&q).map(|(a, b)| (a - b) * (a - b)).sum::<f64>();
    let nearest = solutions.iter().min_by(|a, b| d2(&a.q).total_cmp(&d2(&b.q))).unwrap();
    let kept = solutions.iter().filter(|s| s.config == config).min_by(|a, b| d2(&a.q).total_cmp(&d2(&b.q))).unwrap();
    assert!((nearest.q[4] - -5.0 * DEG).abs() < 1e-9, "J5 → {}", nearest.q[4] / DEG);
    assert!((kept.q[4] - q[4]).abs() < 1e-9, "the kept solution leaves J5 at 5°");
    let expected = [3, 5].map(|j| Jump { joint: j + 1, by: kept.q[j] - q[j] });
    assert_eq!(jumps, expected);
    assert!(jumps.iter().all(|j| (j.by.abs() - 180.0 * DEG).abs() < 1e-9), "{jumps:?}");
    let text = jog.stopped_by.unwrap().to_string();
    assert!(text.contains("would turn joint 4 by 180.00°, joint 6 by -180.00° at once"), "{text}");
    assert!(!text.contains("without bound"), "{text}");
}
}

both! {
fn out_of_reach_gives_the_workspace_distance_everywhere() {
    let robot = Robot::puma560();
    let ws = robot.workspace().unwrap();
    // The stretched arm, stepped 10 mm further out: the jog and the IK of
    // the same target report the one distance, the workspace's.
    let q = robot.named("qs").unwrap();
    let jog = robot.jog(&q, &[0.01, 0.0, 0.0, 0.0, 0.0, 0.0], JogFrame::World).unwrap();
    let Some(KinematicsError::Unreachable { by, .. }) = jog.stopped_by else { panic!("{:?}", jog.stopped_by) };
    assert_eq!(by, ws.distance_outside_pose(&jog.target));
    assert!(by > 0.0);
    let Err(KinematicsError::Unreachable { by: ik_by, .. }) = robot.ikine(&jog.target, &q) else { panic!() };
    assert_eq!(ik_by, by);
    // Far out (the 0.86 m): the same.
    let mut t = robot.fkine(&robot.named("qn").unwrap()).unwrap();
    t[(0, 3)] += 1.2;
    let Err(e @ KinematicsError::Unreachable { .. }) = robot.ikine(&t, &q) else { panic!() };
    let KinematicsError::Unreachable { by, .. } = e else { unreachable!() };
    assert_eq!(by, ws.distance_outside_pose(&t));
}
}

both! {
fn a_joint_limit_stop_says_the_target_and_the_current_value() {
    // J3 near its upper limit (45°): the first Cartesian step that would take
    // it past reports where it would go and where it is.
    let robot = Robot::puma560();
    let q = deg([0.0, -45.0, 44.0, 0.0, 45.0, 0.0]);
    let config = robot.configuration(&q).unwrap();
    let d2 = |s: &[f64]| s.iter().zip(&q).map(|(a, b)| (a - b) * (a - b)).sum::<f64>();
    let mut found = false;
    for axis in 0..3 {
        for sign in [-1.0, 1.0] {
            let mut delta = [0.0; 6];
            delta[axis] = sign * 0.01;
            let jog = robot.jog(&q, &delta, JogFrame::World).unwrap();
            let Some(e @ KinematicsError::OutOfLimits { joint: 3, .. }) = jog.stopped_by.clone() else { continue };
            let KinematicsError::OutOfLimits { value, max, current, .. } = e.clone() else { unreachable!() };
            let kept = robot.ikine(&jog.target, &q).unwrap().into_iter()
                .filter(|s| s.config == config).min_by(|a, b| d2(&a.q).total_cmp(&d2(&b.q))).unwrap();
            assert_eq!(value, kept.q[2]);
            assert!(value > max);
            assert_eq!(current, Some(q[2]));
            assert!(e.fields().contains(&("current", Field::Num(q[2]))));
            let text = e.to_string();
            assert!(text.contains("would reach") && text.ends_with("it is at 44.00°"), "{text}");
            found = true;
        }
    }
    assert!(found, "some step takes J3 past 45°");
    // A joint vector checked as given has no current value.
    let e = robot.check_limits(&deg([0.0, 0.0, 50.0, 0.0, 0.0, 0.0])).unwrap_err();
    assert!(matches!(e, KinematicsError::OutOfLimits { current: None, .. }));
    assert!(!e.fields().iter().any(|(n, _)| *n == "current"));
}
}
