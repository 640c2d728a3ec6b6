//! Inputs from a hostile audit: huge references, tiny and huge times,
//! extreme models and end points. Every accepted input gives finite, correct
//! output promptly; everything else is a typed error.

mod common;
use common::*;
use puma_kinematics::nalgebra::Matrix4;
use puma_kinematics::{KinematicsError as E, Robot};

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
            "qref {qref:?}: {:?} ({}) misses by {dp:e} m, {dr:e}",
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
            let q = robot.ikine_config(&tb, nearest.config, &qref).unwrap();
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
