//! Forward kinematics, frames, Jacobian, manipulability and trajectories
//! against the Robotics Toolbox for Python (tests/fixtures), to 1e-9.

mod common;
use common::*;
use puma_kinematics::{ctraj, jtraj, trapezoidal, Robot, Time};

const TOL: f64 = 1e-9;

both! {
fn table_matches_fixture() {
    let fx = fk_fixture();
    let robot = Robot::puma560();
    for (link, row) in robot.links().iter().zip(fx["table"].as_array().unwrap()) {
        assert!((link.alpha.to_degrees() - row["alpha_deg"].as_f64().unwrap()).abs() < 1e-12);
        assert_eq!(link.a, row["a"].as_f64().unwrap());
        assert_eq!(link.d, row["d"].as_f64().unwrap());
        let lim = vec_f64(&row["limits_deg"]);
        assert!((link.qlim[0].to_degrees() - lim[0]).abs() < 1e-12);
        assert!((link.qlim[1].to_degrees() - lim[1]).abs() < 1e-12);
    }
}
}

both! {
fn named_poses_match_fixture() {
    let fx = fk_fixture();
    let robot = Robot::puma560();
    for name in ["qA", "qB"] {
        let q = robot.named(name).unwrap();
        assert!(max_diff(&q, &joints(&fx["named"][name]["q"])) == 0.0, "{name}");
        let t = robot.fkine(&q).unwrap();
        assert!(mat_diff(&t, &matrix4(&fx["named"][name]["T"])) < TOL, "{name}");
        // Both paper poses are wrist-singular: no manipulability, not rounding noise.
        assert!(robot.manipulability(&q).unwrap() < 1e-15, "{name}");
    }
}
}

both! {
fn all_264_cases_fkine_frames_jacobian_manipulability() {
    let fx = fk_fixture();
    let robot = Robot::puma560();
    let cases = fx["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 264);
    let (mut worst_t, mut worst_f, mut worst_j, mut worst_m) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for case in cases {
        let q = joints(&case["q"]);
        worst_t = worst_t.max(mat_diff(&robot.fkine(&q).unwrap(), &matrix4(&case["T"])));
        let frames = robot.fkine_all(&q).unwrap();
        for (f, expected) in frames.iter().zip(case["frames"].as_array().unwrap()) {
            worst_f = worst_f.max(mat_diff(f, &matrix4(expected)));
        }
        let j = robot.jacob0(&q).unwrap();
        let expected = rows(&case["jacob0"]);
        for r in 0..6 {
            for c in 0..6 {
                worst_j = worst_j.max((j[(r, c)] - expected[r][c]).abs());
            }
        }
        let m = robot.manipulability(&q).unwrap();
        worst_m = worst_m.max((m - case["manipulability"].as_f64().unwrap()).abs());
    }
    assert!(worst_t < TOL, "fkine off by {worst_t:e}");
    assert!(worst_f < TOL, "frames off by {worst_f:e}");
    assert!(worst_j < TOL, "jacob0 off by {worst_j:e}");
    assert!(worst_m < TOL, "manipulability off by {worst_m:e}");
}
}

both! {
fn link_transforms_multiply_to_fkine() {
    let robot = Robot::puma560();
    let q = [0.3, -0.7, -1.2, 0.4, 0.9, -2.0];
    let mut t = puma_kinematics::nalgebra::Matrix4::identity();
    for (i, qi) in q.iter().enumerate() {
        t *= robot.link_transform(i + 1, *qi).unwrap();
    }
    assert!(mat_diff(&t, &robot.fkine(&q).unwrap()) < 1e-14);
}
}

fn check_joint_traj(name: &str, got: &puma_kinematics::JointTrajectory, fx: &serde_json::Value) {
    assert_eq!(
        got.t.len(),
        fx["t"].as_array().unwrap().len(),
        "{name}: sample count"
    );
    assert!(max_diff(&got.t, &vec_f64(&fx["t"])) < 1e-15, "{name}: t");
    for (key, data) in [("q", &got.q), ("qd", &got.qd), ("qdd", &got.qdd)] {
        let expected = rows(&fx[key]);
        let worst = data
            .iter()
            .zip(&expected)
            .map(|(a, b)| max_diff(a, b))
            .fold(0.0, f64::max);
        assert!(worst < TOL, "{name}: {key} off by {worst:e}");
    }
}

both! {
fn paper_a_to_b_jtraj() {
    let fx = traj_fixture();
    let case = &fx["paper_A_to_B"];
    let robot = Robot::puma560();
    let t = vec_f64(&case["t"]);
    assert_eq!(t.len(), 36);
    // MATLAB's 0:0.056:2, as the paper builds it.
    assert!(max_diff(&puma_kinematics::colon(0.056, 2.0).unwrap(), &t) < 1e-15);
    let traj = jtraj(&robot.named("qA").unwrap(), &robot.named("qB").unwrap(), Time::Vector(&t), None, None).unwrap();
    check_joint_traj("paper A→B", &traj, case);
    // Tip path (the paper's Figure 7).
    let tips = robot.tip_positions(&traj.q).unwrap();
    let expected = rows(&case["tip_xyz"]);
    assert_eq!(tips.len(), expected.len());
    for (p, e) in tips.iter().zip(expected) {
        assert!(max_diff(p.as_slice(), &e) < TOL);
    }
}
}

both! {
fn jtraj_with_end_velocities() {
    let fx = traj_fixture();
    let case = &fx["jtraj_with_end_velocities"];
    let t = vec_f64(&case["t"]);
    let (qd0, qd1) = (vec_f64(&case["qd0"]), vec_f64(&case["qd1"]));
    let traj = jtraj(&vec_f64(&case["q0"]), &vec_f64(&case["q1"]), Time::Vector(&t), Some(&qd0), Some(&qd1)).unwrap();
    check_joint_traj("with end velocities", &traj, case);
    assert!(max_diff(&traj.qd[0], &qd0) < 1e-12);
    assert!(max_diff(&traj.qd[t.len() - 1], &qd1) < 1e-12);
}
}

both! {
fn trapezoidal_a_to_b() {
    let fx = traj_fixture();
    let case = &fx["trapezoidal_A_to_B"];
    let robot = Robot::puma560();
    let t = vec_f64(&case["t"]);
    let traj = trapezoidal(&robot.named("qA").unwrap(), &robot.named("qB").unwrap(), Time::Vector(&t)).unwrap();
    check_joint_traj("trapezoidal", &traj, case);
}
}

both! {
fn ctraj_a_to_b() {
    let fx = traj_fixture();
    let case = &fx["ctraj_A_to_B"];
    let robot = Robot::puma560();
    let t = vec_f64(&case["t"]);
    let ta = robot.fkine(&robot.named("qA").unwrap()).unwrap();
    let tb = robot.fkine(&robot.named("qB").unwrap()).unwrap();
    let traj = ctraj(&ta, &tb, Time::Vector(&t)).unwrap();
    let expected = case["T"].as_array().unwrap();
    assert_eq!(traj.poses.len(), expected.len());
    let worst = traj.poses.iter().zip(expected).map(|(a, b)| mat_diff(a, &matrix4(b))).fold(0.0, f64::max);
    assert!(worst < TOL, "ctraj off by {worst:e}");
}
}
