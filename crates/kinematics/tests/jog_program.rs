//! Cartesian jogging and taught programs: exact jog steps over thousands of
//! poses, every way a jog stops, and programs planned and checked against
//! the toolbox's `jtraj`/`ctraj` fixtures and their own properties.

mod common;
use common::*;
use puma_kinematics::nalgebra::{Matrix4, Rotation3, Vector3};
use puma_kinematics::{
    Jog, JogFrame, Joints, KinematicsError, Move, PlanOptions, Program, Robot, TaughtPoint,
};

fn random_q(rng: &mut Rng, robot: &Robot, margin: f64) -> [f64; 6] {
    let lim = robot.qlim();
    std::array::from_fn(|i| rng.uniform(lim[i][0] + margin, lim[i][1] - margin))
}

fn translation(t: &Matrix4<f64>) -> Vector3<f64> {
    t.fixed_view::<3, 1>(0, 3).into_owned()
}

fn rotation(t: &Matrix4<f64>) -> puma_kinematics::nalgebra::Matrix3<f64> {
    t.fixed_view::<3, 3>(0, 0).into_owned()
}

/// The pose a jog of `delta` should reach from `t`, by the issue's
/// definition: world `[Rot(r)·R | p + d]`, tool `T · Trans(d) · Rot(r)`.
fn stepped(t: &Matrix4<f64>, delta: &[f64; 6], frame: JogFrame) -> Matrix4<f64> {
    let r = Rotation3::new(Vector3::new(delta[3], delta[4], delta[5]));
    let d = Vector3::new(delta[0], delta[1], delta[2]);
    let mut step = Matrix4::identity();
    step.fixed_view_mut::<3, 3>(0, 0).copy_from(r.matrix());
    match frame {
        JogFrame::Tool => {
            step.fixed_view_mut::<3, 1>(0, 3).copy_from(&d);
            t * step
        }
        JogFrame::World => {
            let mut e = *t;
            e.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&(r.matrix() * rotation(t)));
            e.fixed_view_mut::<3, 1>(0, 3)
                .copy_from(&(translation(t) + d));
            e
        }
    }
}

/// Jogs `q` and checks the step: when it moved, the new pose is `expected`
/// to 1e-12 and the configuration is kept; when it stopped, q is unchanged.
fn check_jog(robot: &Robot, q: &[f64; 6], jog: &Jog, expected: &Matrix4<f64>) -> bool {
    // moved or not, the jog reports the pose it aimed at
    let (dp, dr) = pose_error(&jog.target, expected);
    assert!(dp < 1e-14 && dr < 1e-14, "target: {dp:e} m, {dr:e}");
    if jog.moved {
        assert!(jog.stopped_by.is_none());
        let got = robot.fkine(&jog.q).unwrap();
        let (dp, dr) = pose_error(&got, expected);
        assert!(dp < 1e-12 && dr < 1e-12, "jog is exact: {dp:e} m, {dr:e}");
        assert_eq!(
            robot.configuration(&jog.q).unwrap(),
            robot.configuration(q).unwrap(),
            "configuration kept"
        );
        assert!(robot.within_limits(&jog.q));
    } else {
        assert_eq!(&jog.q, q, "a stopped jog does not move");
        let kind = jog.stopped_by.as_ref().expect("a reason").kind();
        assert!(
            [
                "OutOfLimits",
                "Unreachable",
                "Singular",
                "ConfigChange",
                "Collision"
            ]
            .contains(&kind),
            "{kind}"
        );
    }
    jog.moved
}

both! {
fn world_jog_is_exact_over_random_poses() {
    let robot = Robot::puma560();
    let mut rng = Rng::new(81);
    let mut moved = 0;
    let n = 3000;
    for k in 0..n {
        let q = random_q(&mut rng, &robot, 0.0);
        let t = robot.fkine(&q).unwrap();
        // One axis per pose, translation or rotation, ± 0.1–10 mm or degrees.
        let axis = k % 6;
        let size: f64 = [1e-4, 1e-3, 1e-2][k % 3] * if k % 2 == 0 { 1.0 } else { -1.0 };
        let mut delta = [0.0; 6];
        // 0.1, 1, 10 mm, or 0.1°, 1°, 10°.
        delta[axis] = if axis < 3 { size } else { (size * 1000.0).to_radians() };
        let jog = robot.jog(&q, &delta, JogFrame::World).unwrap();
        let expected = stepped(&t, &delta, JogFrame::World);
        if check_jog(&robot, &q, &jog, &expected) {
            moved += 1;
        }
    }
    // Random poses are rarely next to a limit or a singularity.
    assert!(moved > n * 9 / 10, "{moved} of {n} moved");
}
}

both! {
fn the_issues_world_x_jog() {
    // fkine(jog(q, [0.01, 0, 0, 0, 0, 0], "world").q) = T with p + (0.01, 0, 0).
    let robot = Robot::puma560();
    // qB is 2.7° from the stretched elbow, and 10 mm along x straightens the
    // arm past it: that one stops, saying so.
    let qb = robot.named("qB").unwrap();
    let stop = robot.jog(&qb, &[0.01, 0.0, 0.0, 0.0, 0.0, 0.0], JogFrame::World).unwrap();
    assert!(matches!(
        stop.stopped_by,
        Some(KinematicsError::Singular { singularity: puma_kinematics::Singularity::Elbow, joint: 3, .. })
    ), "{:?}", stop.stopped_by);
    assert_eq!(stop.q, qb);
    // qr and qs are the stretched arm: any step along x leaves the workspace.
    for name in ["qr", "qs"] {
        let q = robot.named(name).unwrap();
        let jog = robot.jog(&q, &[0.01, 0.0, 0.0, 0.0, 0.0, 0.0], JogFrame::World).unwrap();
        assert_eq!(jog.stopped_by.map(|e| e.kind()), Some("Unreachable"), "{name}");
    }
    for name in ["qA", "qz", "qn"] {
        let q = robot.named(name).unwrap();
        let t = robot.fkine(&q).unwrap();
        let jog = robot.jog(&q, &[0.01, 0.0, 0.0, 0.0, 0.0, 0.0], JogFrame::World).unwrap();
        assert!(jog.moved, "{name}: {:?}", jog.stopped_by);
        let got = robot.fkine(&jog.q).unwrap();
        let dp = translation(&got) - translation(&t) - Vector3::new(0.01, 0.0, 0.0);
        assert!(dp.amax() < 1e-12, "{name}: {dp:?}");
        assert!((rotation(&got) - rotation(&t)).amax() < 1e-12, "{name}: same rotation");
    }
}
}

both! {
fn tool_jog_is_t_trans_rot() {
    let robot = Robot::puma560();
    let mut rng = Rng::new(82);
    for _ in 0..2000 {
        let q = random_q(&mut rng, &robot, 0.1);
        let delta: [f64; 6] = std::array::from_fn(|i| rng.uniform(-1.0, 1.0) * if i < 3 { 0.005 } else { 0.05 });
        let expected = stepped(&robot.fkine(&q).unwrap(), &delta, JogFrame::Tool);
        let jog = robot.jog(&q, &delta, JogFrame::Tool).unwrap();
        check_jog(&robot, &q, &jog, &expected);
    }
}
}

both! {
fn jogging_there_and_back_returns() {
    let robot = Robot::puma560();
    let q0 = robot.named("qA").unwrap();
    let mut q = q0;
    for dir in [1.0, -1.0] {
        for _ in 0..100 {
            let jog = robot.jog(&q, &[0.0, 0.0, dir * 1e-3, 0.0, 0.0, 0.0], JogFrame::World).unwrap();
            assert!(jog.moved, "{:?}", jog.stopped_by);
            q = jog.q;
        }
    }
    assert!(max_diff(&q, &q0) < 1e-9, "{:e}", max_diff(&q, &q0));
}
}

both! {
fn a_jog_at_the_limit_stops_with_the_joint() {
    let robot = Robot::puma560();
    let lim = robot.qlim();
    let mut q = robot.named("qA").unwrap();
    q[0] = lim[0][1]; // joint 1 at its upper limit
    let t = robot.fkine(&q).unwrap();
    // Turning the whole arm further about the waist axis needs q1 beyond it.
    let p = translation(&t);
    let turn = 0.01;
    let rotated = Rotation3::new(Vector3::new(0.0, 0.0, turn)) * p;
    let d = rotated - p;
    let jog = robot.jog(&q, &[d.x, d.y, d.z, 0.0, 0.0, turn], JogFrame::World).unwrap();
    assert!(!jog.moved);
    assert_eq!(jog.q, q);
    match jog.stopped_by {
        Some(KinematicsError::OutOfLimits { joint, .. }) => assert_eq!(joint, 1),
        other => panic!("{other:?}"),
    }
    // The other way is fine.
    let back = robot.jog(&q, &[-d.x, -d.y, -d.z, 0.0, 0.0, -turn], JogFrame::World);
    let back = back.unwrap();
    assert!(back.moved, "{:?}", back.stopped_by);
}
}

both! {
fn a_jog_out_of_reach_stops() {
    let robot = Robot::puma560();
    // qr points the arm straight up: half a metre higher is out of reach.
    let q = robot.named("qr").unwrap();
    let jog = robot.jog(&q, &[0.0, 0.0, 0.5, 0.0, 0.0, 0.0], JogFrame::World).unwrap();
    assert!(!jog.moved);
    assert_eq!(jog.stopped_by.unwrap().kind(), "Unreachable");
    // the target it could not reach is 0.5 m above qr's tool point, outside the workspace by
    // its distance from the surface the stretched arm sweeps (Table 1: no tool, so the tool
    // point is the wrist centre; the shoulder at the origin; the arm's plane 0.1491 m off the
    // waist axis; reach a2 + √(a3² + d4²); J2, J3's limits do not cut it above the shoulder),
    // found here by brute force over a million angles of joint 1
    let up = robot.fkine(&q).unwrap();
    let p = translation(&up) + Vector3::new(0.0, 0.0, 0.5);
    assert_eq!(translation(&jog.target), p);
    let reach = 0.4318 + (0.0203f64.powi(2) + 0.4331f64.powi(2)).sqrt();
    let expected = (0..1_000_000)
        .map(|k| {
            let (s, c) = (-0.5 + k as f64 * 1e-6).sin_cos();
            let (u, v) = (p.x * c + p.y * s, -p.x * s + p.y * c);
            (v - 0.1491).hypot(u.hypot(p.z) - reach)
        })
        .fold(f64::INFINITY, f64::min);
    let outside = robot.workspace().unwrap().distance_outside_pose(&jog.target);
    assert!((outside - expected).abs() < 1e-9, "{outside} {expected}");
}
}

both! {
fn a_jog_across_the_wrist_singularity_stops() {
    let robot = Robot::puma560();
    let deg = std::f64::consts::PI / 180.0;
    let q = [0.3, -0.5, -1.0, 0.4, 0.5 * deg, 0.2];
    let frames = robot.fkine_all(&q).unwrap();
    // Turning about joint 5's axis (through the wrist centre, which is the
    // tool point here) by −1° takes θ5 from +0.5° to −0.5°.
    let z5: Vector3<f64> = frames[4].fixed_view::<3, 1>(0, 2).into_owned();
    let r = z5 * -deg;
    let jog = robot.jog(&q, &[0.0, 0.0, 0.0, r.x, r.y, r.z], JogFrame::World).unwrap();
    assert!(!jog.moved);
    match jog.stopped_by {
        Some(KinematicsError::Singular { joint, .. }) => assert_eq!(joint, 5),
        other => panic!("{other:?}"),
    }
    // Half of it stays on this side and moves.
    let half = robot.jog(&q, &[0.0, 0.0, 0.0, r.x / 4.0, r.y / 4.0, r.z / 4.0], JogFrame::World).unwrap();
    assert!(half.moved, "{:?}", half.stopped_by);
}
}

both! {
fn a_jog_from_a_singular_pose_moves() {
    // qz and qn's neighbours: on the wrist singularity the wrist may choose.
    let robot = Robot::puma560();
    let q = robot.named("qz").unwrap();
    for axis in 0..3 {
        let mut delta = [0.0; 6];
        delta[axis] = -0.01;
        let jog = robot.jog(&q, &delta, JogFrame::World).unwrap();
        let mut expected = robot.fkine(&q).unwrap();
        expected[(axis, 3)] -= 0.01;
        assert!(jog.moved, "axis {axis}: {:?}", jog.stopped_by);
        let (dp, dr) = pose_error(&robot.fkine(&jog.q).unwrap(), &expected);
        assert!(dp < 1e-12 && dr < 1e-12);
    }
}
}

both! {
fn bad_jog_arguments_are_errors() {
    let robot = Robot::puma560();
    let q = [0.0; 6];
    assert_eq!(robot.jog(&q, &[0.0; 5], JogFrame::World).unwrap_err().kind(), "WrongLength");
    assert_eq!(robot.jog(&q, &[f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0], JogFrame::Tool).unwrap_err().kind(), "NotFinite");
    assert_eq!(robot.jog(&q, &[100.0, 0.0, 0.0, 0.0, 0.0, 0.0], JogFrame::Tool).unwrap_err().kind(), "OutOfRange");
    assert_eq!("sideways".parse::<JogFrame>().unwrap_err().kind(), "BadJogFrame");
    assert_eq!(robot.jog(&[0.0; 3], &[0.0; 6], JogFrame::World).unwrap_err().kind(), "WrongLength");
}
}

fn point(name: &str, q: impl Into<Joints>) -> TaughtPoint {
    TaughtPoint {
        name: name.into(),
        q: q.into(),
    }
}

fn paper_program(robot: &Robot, mv: fn(String, f64) -> Move) -> Program {
    let (qa, qb) = (robot.named("qA").unwrap(), robot.named("qB").unwrap());
    Program::new(
        "puma560",
        vec![point("qA", qa), point("qB", qb)],
        "qA",
        vec![mv("qB".into(), 1.96)],
    )
}

both! {
fn the_papers_run_is_jtraj() {
    // planProgram of one MoveJ qA→qB, dt 0.056: the toolbox's
    // jtraj(qA, qB, 0:0.056:2), 36 samples.
    let robot = Robot::puma560();
    let program = paper_program(&robot, |to, duration| Move::MoveJ { to, duration });
    let plan = robot.plan_program(&program, &PlanOptions { dt: 0.056, qdmax: None }).unwrap();
    let fx = traj_fixture();
    let paper = &fx["paper_A_to_B"];
    let t = vec_f64(&paper["t"]);
    assert_eq!(plan.trajectory.t.len(), 36);
    assert_eq!(plan.trajectory.t.len(), t.len());
    for k in 0..36 {
        assert!((plan.trajectory.t[k] - t[k]).abs() < 1e-12);
        for (field, ours) in [("q", &plan.trajectory.q), ("qd", &plan.trajectory.qd), ("qdd", &plan.trajectory.qdd)] {
            let theirs = rows(&paper[field]);
            assert!(max_diff(&ours[k], &theirs[k]) < 1e-12, "{field} sample {k}");
        }
    }
    assert_eq!(plan.trajectory.t[35], 1.96, "the move ends exactly at its duration");
    assert_eq!(plan.trajectory.q[35], robot.named("qB").unwrap(), "and exactly at the point");
    assert!(plan.problems.is_empty(), "{:?}", plan.problems);
    assert_eq!(plan.ends, vec![1.96]);
}
}

both! {
fn a_straight_move_is_ctraj() {
    // MoveL qA→qB sampled like the paper's run: each sample's pose is the
    // toolbox's ctraj(TA, TB, t).
    let robot = Robot::puma560();
    let program = paper_program(&robot, |to, duration| Move::MoveL { to, duration });
    let plan = robot.plan_program(&program, &PlanOptions { dt: 0.056, qdmax: None }).unwrap();
    let fx = traj_fixture();
    let poses = fx["ctraj_A_to_B"]["T"].as_array().unwrap();
    assert_eq!(plan.trajectory.q.len(), poses.len());
    for (k, pose) in poses.iter().enumerate() {
        let (dp, dr) = pose_error(&robot.fkine(&plan.trajectory.q[k]).unwrap(), &matrix4(pose));
        assert!(dp < 1e-9 && dr < 1e-9, "sample {k}: {dp:e} {dr:e}");
    }
    let n = plan.trajectory.q.len();
    // qB is on the wrist singularity (θ5 = 0): only q4 + q6 is fixed there,
    // and the line arrives with the q4 it has; the pose is qB's.
    let (qb, end) = (robot.named("qB").unwrap(), plan.trajectory.q[n - 1]);
    assert_eq!(end[..3], qb[..3]);
    assert!(angle_diff(end[3] + end[5], qb[3] + qb[5]).abs() < 1e-12);
    assert!(plan.trajectory.qd[0].iter().chain(&plan.trajectory.qd[n - 1]).all(|v| *v == 0.0));
    // qA is on the wrist singularity too, and the line leaves it in a
    // direction that needs q4 ≈ −32° at once: the check says so.
    assert_eq!(plan.problems.len(), 1, "{:?}", plan.problems);
    let p = &plan.problems[0];
    assert_eq!((p.move_index, p.t), (Some(0), 0.056));
    assert!(matches!(p.error, KinematicsError::Singular { singularity: puma_kinematics::Singularity::Wrist, joint: 4, .. }), "{p:?}");
    // Velocities are J⁻¹ ẋ: after that first step they agree with
    // differences of the positions (sampled finely for the comparison),
    // away from the singular ends, where J⁻¹ is ill-conditioned.
    let fine = robot.plan_program(&program, &PlanOptions { dt: 0.0005, qdmax: None }).unwrap().trajectory;
    for k in 2..fine.t.len() - 1 {
        if robot.singularities(&fine.q[k]).unwrap().unwrap().wrist < 2f64.to_radians() {
            continue;
        }
        let h = fine.t[k + 1] - fine.t[k - 1];
        for j in 0..6 {
            let fd = (fine.q[k + 1][j] - fine.q[k - 1][j]) / h;
            assert!((fd - fine.qd[k][j]).abs() < 1e-3, "sample {k} joint {j}: {fd} {}", fine.qd[k][j]);
        }
    }
}
}

both! {
fn plans_join_moves_at_their_boundaries() {
    let robot = Robot::puma560();
    let program = example_program();
    let plan = robot.plan_program(&program, &PlanOptions::default()).unwrap();
    let tr = &plan.trajectory;
    assert_eq!(plan.ends, vec![1.96, 1.96 + 2.5, 1.96 + 2.5 + 0.5]);
    // Strictly increasing, each boundary once, steps of dt or a shorter last one.
    for k in 1..tr.t.len() {
        let h = tr.t[k] - tr.t[k - 1];
        assert!(h > 0.0 && h <= 0.01 + 1e-12, "step {k}: {h}");
    }
    for end in &plan.ends {
        assert_eq!(tr.t.iter().filter(|t| *t == end).count(), 1, "boundary {end} once");
    }
    // Sample counts: 0, 196 of the MoveJ, 250 of the MoveL, 50 of the wait.
    assert_eq!(tr.t.len(), 1 + 196 + 250 + 50);
    assert_eq!(plan.moves.len(), tr.t.len());
    assert_eq!(plan.moves.iter().filter(|m| **m == 0).count(), 197);
    assert_eq!(plan.moves.iter().filter(|m| **m == 2).count(), 50);
    // Ends exactly at the points and at rest.
    let b0 = 196;
    assert_eq!(tr.q[b0], program.points[1].q);
    // P1 (qz) is on the wrist singularity: the line reaches its pose with q4 + q6 fixed.
    let (dp, dr) = pose_error(&robot.fkine(&tr.q[b0 + 250]).unwrap(), &robot.fkine(&program.points[0].q).unwrap());
    assert!(dp < 1e-12 && dr < 1e-12);
    for k in [0, b0, b0 + 250, tr.t.len() - 1] {
        assert!(tr.qd[k].iter().all(|v| v.abs() < 1e-12), "at rest at sample {k}");
    }
    // The wait holds.
    assert!(tr.q[b0 + 250..].iter().all(|q| *q == tr.q[b0 + 250]));
    // The MoveL's tool point is on the segment.
    let (pa, pb) = (translation(&robot.fkine(&tr.q[b0]).unwrap()), translation(&robot.fkine(&tr.q[b0 + 250]).unwrap()));
    for q in &tr.q[b0..=b0 + 250] {
        let p = translation(&robot.fkine(q).unwrap());
        let s = (p - pa).dot(&(pb - pa)) / (pb - pa).norm_squared();
        assert!((pa + (pb - pa) * s - p).norm() < 1e-9 && (-1e-12..=1.0 + 1e-12).contains(&s));
    }
    // P2 is on the wrist singularity (θ5 = 0), but this line leaves it with
    // q4 where it is: the program can run.
    assert!(plan.problems.is_empty(), "{:?}", plan.problems);
}
}

both! {
fn check_finds_a_point_outside_the_limits() {
    let robot = Robot::puma560();
    let mut program = example_program();
    program.points[1].q[1] = 1.2; // joint 2 beyond its 45° upper limit
    let problems = robot.check_program(&program, &PlanOptions::default()).unwrap();
    let p = problems.iter().find(|p| p.error.kind() == "OutOfLimits").expect("found");
    assert_eq!(p.move_index, Some(0));
    assert_eq!(p.point.as_deref(), Some("P2"));
    match p.error {
        KinematicsError::OutOfLimits { joint, .. } => assert_eq!(joint, 2),
        _ => unreachable!(),
    }
    assert!(p.t > 0.0 && p.t <= 1.96, "when it leaves the limits: {}", p.t);
}
}

both! {
fn check_finds_a_straight_line_through_the_wrist_singularity() {
    let robot = Robot::puma560();
    let deg = std::f64::consts::PI / 180.0;
    // The same arm, θ5 from +20° to −20° with q4, q6 fixed: in joint space
    // a wrist flip through θ5 = 0; as a straight line (same point, the
    // orientation slerped) it crosses the wrist singularity.
    let a = [0.3, -0.5, -1.0, 0.4, 20.0 * deg, 0.2];
    let b = [0.3, -0.5, -1.0, 0.4, -20.0 * deg, 0.2];
    let program = Program::new(
        "puma560",
        vec![point("A", a), point("B", b)],
        "A",
        vec![Move::MoveL { to: "B".into(), duration: 2.0 }],
    );
    let problems = robot.check_program(&program, &PlanOptions::default()).unwrap();
    let kinds: Vec<_> = problems.iter().map(|p| p.error.kind()).collect();
    assert!(kinds.contains(&"ConfigChange"), "{kinds:?}");
    let singular = problems.iter().find(|p| p.error.kind() == "Singular").expect("singular");
    assert_eq!(singular.move_index, Some(0));
    // The crossing is halfway, at 1 s: found at the sample where it happens.
    assert!((singular.t - 1.0).abs() <= 0.011, "{}", singular.t);
    // As a MoveJ the same two points are fine.
    let mut joint = program.clone();
    joint.moves[0] = Move::MoveJ { to: "B".into(), duration: 2.0 };
    assert!(robot.check_program(&joint, &PlanOptions::default()).unwrap().is_empty());
}
}

both! {
fn check_finds_joints_too_fast() {
    let robot = Robot::puma560();
    let program = paper_program(&robot, |to, duration| Move::MoveJ { to, duration });
    // jtraj qA→qB: joints 1 and 3 move π/2 in 1.96 s, peak 15/8·(π/2)/1.96 = 1.5 rad/s.
    let slow = PlanOptions { dt: 0.01, qdmax: Some(Joints::from([1.0; 6])) };
    let problems = robot.check_program(&program, &slow).unwrap();
    assert_eq!(problems.len(), 1, "{problems:?}");
    match problems[0].error {
        KinematicsError::TooFast { joint, value, limit, .. } => {
            assert_eq!(joint, 1);
            assert!(value.abs() > 1.0 && limit == 1.0);
        }
        _ => panic!("{problems:?}"),
    }
    let fast = PlanOptions { dt: 0.01, qdmax: Some(Joints::from([1.6; 6])) };
    assert!(robot.check_program(&program, &fast).unwrap().is_empty());
}
}

both! {
fn malformed_programs_say_where() {
    let robot = Robot::puma560();
    let mut program = example_program();
    program.moves[1] = Move::MoveL { to: "P9".into(), duration: 1.0 };
    program.moves[2] = Move::Wait { duration: 0.0 };
    program.points.push(point("P1", [0.0; 6]));
    program.format = "other".into();
    let problems = robot.check_program(&program, &PlanOptions::default()).unwrap();
    let codes: Vec<(String, Option<usize>)> = problems
        .iter()
        .map(|p| match &p.error {
            KinematicsError::InvalidProgram { path, problem, .. } => (format!("{}:{path}", problem.code()), p.move_index),
            e => panic!("{e:?}"),
        })
        .collect();
    assert_eq!(
        codes,
        vec![
            ("BadFormat:format".to_string(), None),
            ("DuplicateName:points[2].name".to_string(), None),
            ("UnknownPoint:moves[1].to".to_string(), Some(1)),
            ("BadDuration:moves[2].duration".to_string(), Some(2)),
        ]
    );
    let err = robot.plan_program(&program, &PlanOptions::default()).unwrap_err();
    assert_eq!(err.kind(), "InvalidProgram");
    assert_eq!(
        err.to_string(),
        "invalid program: format is \"other\", not \"puma-pendant-program\""
    );
    // Bad options are errors.
    let bad_dt = PlanOptions { dt: 0.0, qdmax: None };
    assert_eq!(robot.plan_program(&example_program(), &bad_dt).unwrap_err().kind(), "InvalidTime");
    let tiny = PlanOptions { dt: 1e-9, qdmax: None };
    assert_eq!(robot.plan_program(&example_program(), &tiny).unwrap_err().kind(), "InvalidTime");
    assert_eq!(Program::from_json("{").unwrap_err().kind(), "InvalidProgram");
    let json = example_program().to_json();
    assert_eq!(Program::from_json(&json).unwrap(), example_program(), "JSON round trip");
}
}

both! {
fn jogs_from_singular_poses_are_exact_or_say_why() {
    // The singular families: wrist (θ5 = 0), elbow stretched (θ3 at the
    // stretched angle), shoulder (wrist centre over the waist axis, via qr/qs
    // neighbours), each jogged along and about every axis.
    let robot = Robot::puma560();
    let mut rng = Rng::new(83);
    let stretched = -(0.4318f64).atan2(0.0203);
    let mut cases = Vec::new();
    for _ in 0..300 {
        let mut q = random_q(&mut rng, &robot, 0.05);
        match cases.len() % 3 {
            0 => q[4] = 0.0,
            1 => q[2] = stretched,
            _ => q[1] = -std::f64::consts::FRAC_PI_2,
        }
        cases.push(Joints::from(q));
    }
    for name in ["qz", "qr", "qs", "qn", "qA", "qB"] {
        cases.push(robot.named(name).unwrap());
    }
    for q in &cases {
        for axis in 0..6 {
            let mut delta = [0.0; 6];
            delta[axis] = if axis < 3 { 1e-3 } else { 1e-2 };
            for frame in [JogFrame::World, JogFrame::Tool] {
                let jog = robot.jog(q, &delta, frame).unwrap();
                assert!(jog.q.iter().all(|v| v.is_finite()));
                if jog.moved {
                    let expected = stepped(&robot.fkine(q).unwrap(), &delta, frame);
                    let (dp, dr) = pose_error(&robot.fkine(&jog.q).unwrap(), &expected);
                    assert!(dp < 1e-12 && dr < 1e-12, "{q:?} axis {axis}: {dp:e} {dr:e}");
                } else {
                    assert_eq!(&jog.q, q);
                    assert!(jog.stopped_by.is_some());
                }
            }
        }
    }
}
}

both! {
fn random_programs_plan_consistently() {
    // Random programs between random points inside the limits: the plan is
    // finite, strictly increasing in time with each boundary once, every
    // MoveJ ends exactly at its point, and every problem lies inside its move.
    let robot = Robot::puma560();
    let mut rng = Rng::new(84);
    for _ in 0..40 {
        let points: Vec<TaughtPoint> = (0..4)
            .map(|i| point(&format!("P{i}"), random_q(&mut rng, &robot, 0.0)))
            .collect();
        let moves: Vec<Move> = (0..6)
            .map(|i| {
                let to = format!("P{}", (i + 1) % 4);
                let duration = rng.uniform(0.05, 2.0);
                match i % 3 {
                    0 => Move::MoveJ { to, duration },
                    1 => Move::MoveL { to, duration },
                    _ => Move::Wait { duration },
                }
            })
            .collect();
        let program = Program::new("puma560", points, "P0", moves);
        let options = PlanOptions { dt: rng.uniform(0.005, 0.1), qdmax: Some(Joints::from([3.0; 6])) };
        let plan = robot.plan_program(&program, &options).unwrap();
        let tr = &plan.trajectory;
        assert!(tr.t.windows(2).all(|w| w[1] > w[0]));
        assert!(tr.q.iter().chain(&tr.qd).chain(&tr.qdd).all(|v| v.iter().all(|x| x.is_finite())));
        let mut start = 0.0;
        for (i, (m, end)) in program.moves.iter().zip(&plan.ends).enumerate() {
            let k = tr.t.iter().position(|t| t == end).expect("each end is a sample");
            assert_eq!(plan.moves[k] as usize, i);
            if let Move::MoveJ { to, .. } = m {
                assert_eq!(tr.q[k], program.point(to).unwrap().q, "MoveJ ends at its point");
            }
            for p in plan.problems.iter().filter(|p| p.move_index == Some(i)) {
                assert!(p.t >= start && p.t <= *end, "{p:?} in move {i} [{start}, {end}]");
            }
            start = *end;
        }
        // The check finds what the plan finds, and P3 (no move goes there)
        // when the arm there is in contact with itself, the pedestal or the floor.
        let checked = robot.check_program(&program, &options).unwrap();
        let (spare, rest): (Vec<_>, Vec<_>) =
            checked.into_iter().partition(|p| p.move_index.is_none() && p.point.as_deref() == Some("P3"));
        assert_eq!(rest, plan.problems);
        assert!(spare.iter().all(|p| p.error.kind() == "Collision"), "{spare:?}");
    }
}
}
