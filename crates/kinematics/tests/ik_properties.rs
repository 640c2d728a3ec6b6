//! Inverse kinematics by its oracle, the round trip: every solution
//! reproduces the target, the joint vector that made the target is among the
//! solutions, and the configuration labels agree with the geometry of the
//! arm computed independently from the link frames.

mod common;
use common::*;
use puma_kinematics::nalgebra::{Matrix4, Vector3};
use puma_kinematics::{Configuration, Elbow, IkSolution, Robot, Shoulder, Wrist};

const POS_TOL: f64 = 1e-9;
const ROT_TOL: f64 = 1e-9;

/// The configuration of `q`, from the link frames (not from the IK code).
/// `None` for a label the geometry leaves open (at a singularity).
fn geometric_config(robot: &Robot, q: &[f64]) -> (Option<Shoulder>, Option<Elbow>, Wrist) {
    let f = robot.fkine_all(q).unwrap();
    let origin = |m: &Matrix4<f64>| Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]);
    let axis = |m: &Matrix4<f64>, c: usize| Vector3::new(m[(0, c)], m[(1, c)], m[(2, c)]);
    let (x1, y1) = (axis(&f[0], 0), axis(&f[0], 1));
    let (shoulder, elbow, wrist) = (origin(&f[1]), origin(&f[2]), origin(&f[3]));
    // Reach along x1, offset along y1 (frame 0 at the shoulder, z up).
    let reach = wrist.dot(&x1);
    let offset = wrist.dot(&y1);
    let open = reach.abs() < 1e-9;
    let s = (!open).then_some(if reach * offset < 0.0 {
        Shoulder::Right
    } else {
        Shoulder::Left
    });
    // In the arm plane: h along the reach direction, z up.
    let sign = reach.signum();
    let plane = |p: Vector3<f64>| (sign * p.dot(&x1), p.z);
    let (sh, sz) = plane(shoulder);
    let (eh, ez) = plane(elbow);
    let (wh, wz) = plane(wrist);
    let cross = (wh - sh) * (ez - sz) - (wz - sz) * (eh - sh);
    let e =
        (!open && cross.abs() > 1e-9).then_some(if cross > 0.0 { Elbow::Up } else { Elbow::Down });
    // Wrist: z4 × z6 = sin θ5 · z5 for this table's twists, so the bend's
    // direction about z5 tells the sign of θ5 without reading q.
    let bend = axis(&f[3], 2).cross(&axis(&f[5], 2)).dot(&axis(&f[4], 2));
    let w = if bend >= 0.0 {
        Wrist::NoFlip
    } else {
        Wrist::Flip
    };
    (s, e, w)
}

fn random_q(rng: &mut Rng, robot: &Robot) -> [f64; 6] {
    let lim = robot.qlim();
    std::array::from_fn(|i| rng.uniform(lim[i][0], lim[i][1]))
}

/// Checks every solution of IK(fkine(q)); returns whether q was found.
fn check_round_trip(robot: &Robot, q: &[f64; 6], qref: &[f64; 6]) -> bool {
    let target = robot.fkine(q).unwrap();
    let solutions = robot
        .ikine(&target, qref)
        .unwrap_or_else(|e| panic!("q = {q:?}: {e}"));
    assert_eq!(solutions.len(), 8, "q = {q:?}");
    let mut configs: Vec<Configuration> = solutions
        .iter()
        .map(|s| {
            s.config
                .expect("a closed-form solution has its configuration")
        })
        .collect();
    configs.sort_by_key(|c| c.to_string());
    configs.dedup();
    assert_eq!(
        configs.len(),
        8,
        "eight distinct configurations for q = {q:?}"
    );
    let mut found = false;
    for s in &solutions {
        let config = s
            .config
            .expect("a closed-form solution has its configuration");
        let (dp, dr) = pose_error(&robot.fkine(&s.q).unwrap(), &target);
        assert!(
            dp < POS_TOL && dr < ROT_TOL,
            "q = {q:?}: solution {:?} ({}) misses by {dp:e} m, {dr:e}",
            s.q,
            config
        );
        assert_eq!(s.within_limits, robot.within_limits(&s.q));
        if !s.wrist_singular {
            let (sh, el, wr) = geometric_config(robot, &s.q);
            assert_eq!(wr, config.wrist, "wrist label of {:?}", s.q);
            assert!(
                sh.is_none_or(|sh| sh == config.shoulder),
                "shoulder label of {:?}",
                s.q
            );
            assert!(
                el.is_none_or(|el| el == config.elbow),
                "elbow label of {:?}",
                s.q
            );
        }
        if s.q
            .iter()
            .zip(q)
            .all(|(a, b)| angle_diff(*a, *b).abs() < 1e-7)
        {
            found = true;
        }
    }
    // Sorted: inside the limits first, then nearest the reference within
    // each group.
    let inside = solutions.iter().take_while(|s| s.within_limits).count();
    assert!(solutions[inside..].iter().all(|s| !s.within_limits));
    let dist =
        |s: &IkSolution| -> f64 { s.q.iter().zip(qref).map(|(a, b)| (a - b) * (a - b)).sum() };
    for group in [&solutions[..inside], &solutions[inside..]] {
        assert!(
            group.windows(2).all(|w| dist(&w[0]) <= dist(&w[1])),
            "nearest first within a group"
        );
    }
    found
}

both! {
fn ten_thousand_random_poses_round_trip() {
    let robot = Robot::puma560();
    let mut rng = Rng::new(560);
    let mut missing = 0;
    for _ in 0..10_000 {
        let q = random_q(&mut rng, &robot);
        // Away from singularities the generating q must be among the solutions.
        let s = robot.singularities(&q).unwrap().unwrap();
        let regular = s.wrist > 1e-3 && s.elbow > 1e-3 && s.shoulder > 1e-3;
        if !check_round_trip(&robot, &q, &[0.0; 6]) && regular {
            missing += 1;
            eprintln!("not found: {q:?}");
        }
    }
    assert_eq!(missing, 0);
}
}

both! {
fn generating_q_is_nearest_when_it_is_the_reference() {
    let robot = Robot::puma560();
    let mut rng = Rng::new(7);
    for _ in 0..2_000 {
        let q = random_q(&mut rng, &robot);
        let sols = robot.ikine(&robot.fkine(&q).unwrap(), &q).unwrap();
        assert!(sols[0].within_limits);
        let d = max_diff(&sols[0].q, &q);
        assert!(d < 1e-7, "q = {q:?}, first solution {:?} differs by {d:e}", sols[0].q);
        assert_eq!(robot.ikine_nearest(&robot.fkine(&q).unwrap(), &q).unwrap(), sols[0]);
    }
}
}

both! {
fn singular_families_round_trip() {
    let robot = Robot::puma560();
    let mut rng = Rng::new(42);
    // Wrist singular (q5 = 0, and tiny q5), elbow stretched (θ3 at the
    // boundary), and the shoulder plane (wrist centre above the offset line).
    let phi = 0.4331f64.atan2(-0.0203);
    for k in 0..3_000 {
        let mut q = random_q(&mut rng, &robot);
        match k % 5 {
            0 => q[4] = 0.0,
            1 => q[4] = 1e-9 * rng.uniform(-1.0, 1.0),
            2 => q[2] = -phi,
            3 => q[4] = 1e-5,
            _ => {
                // Put the wrist centre on the shoulder singularity: X = 0.
                q[2] = -1.0;
                let (x, y) = (0.4318 + -0.0203 * q[2].cos() - 0.4331 * q[2].sin(), -0.0203 * q[2].sin() + 0.4331 * q[2].cos());
                q[1] = -(y.atan2(x)) + std::f64::consts::FRAC_PI_2;
                if q[1] > robot.qlim()[1][1] { q[1] -= std::f64::consts::PI; }
            }
        }
        check_round_trip(&robot, &q, &random_q(&mut rng, &robot));
    }
}
}

both! {
fn wrist_singular_keeps_reference_q4() {
    let robot = Robot::puma560();
    let qb = robot.named("qB").unwrap();
    let tb = robot.fkine(&qb).unwrap();
    let qref = [1.0, -0.5, -1.0, 0.7, 0.3, 0.1];
    let sols = robot.ikine(&tb, &qref).unwrap();
    // Only the shoulder-left, elbow-up pair shares qB's q5 = 0.
    let singular: Vec<_> = sols.iter().filter(|s| s.wrist_singular).collect();
    assert_eq!(singular.len(), 2);
    assert!(singular.iter().all(|s| s.config.unwrap().shoulder == Shoulder::Left && s.config.unwrap().elbow == Elbow::Up));
    let n = singular.iter().find(|s| s.config.unwrap().wrist == Wrist::NoFlip).unwrap();
    assert!((n.q[3] - 0.7).abs() < 1e-12, "q4 kept at the reference, got {}", n.q[3]);
    // The rest went into q6: q4 + q6 is what qB has (0).
    assert!(angle_diff(n.q[3] + n.q[5], 0.0).abs() < 1e-9);
}
}

both! {
fn paper_step_4_ik_of_tb_returns_qb() {
    let robot = Robot::puma560();
    let qb = robot.named("qB").unwrap();
    let tb = robot.fkine(&qb).unwrap();
    // From the page's usual reference (the current pose, e.g. qA).
    let sols = robot.ikine(&tb, &robot.named("qA").unwrap()).unwrap();
    let best = sols[0];
    assert!(best.within_limits);
    assert!(max_diff(&best.q, &qb) < 1e-9, "got {:?}", best.q);
    assert_eq!(best.config.unwrap().to_string(), "lun");
    // Under "Table 1 as printed" the same solution is out of limits (erratum 3).
    let printed = Robot::puma560_as_printed();
    let sols = printed.ikine(&tb, &qb).unwrap();
    let same = sols.iter().find(|s| max_diff(&s.q, &qb) < 1e-9).unwrap();
    assert!(!same.within_limits);
}
}

both! {
fn ikine_config_selects_by_letters() {
    let robot = Robot::puma560();
    let qn = robot.named("qn").unwrap();
    let t = robot.fkine(&qn).unwrap();
    let all = robot.ikine(&t, &qn).unwrap();
    for s in all.iter().filter(|s| s.within_limits) {
        let q = robot.ikine_config(&t, s.config.unwrap(), &qn).unwrap();
        assert_eq!(q, s.q);
    }
    let c: Configuration = "r".parse().unwrap();
    assert_eq!(c.to_string(), "run");
    assert!("lux".parse::<Configuration>().is_err());
    assert!("llu".parse::<Configuration>().is_err());
}
}

both! {
fn joint6_tie_goes_to_the_lower_representation() {
    // q6 = ±π are equally far from 0: the lower one, whatever path finds it.
    let robot = Robot::puma560();
    for q6 in [std::f64::consts::PI, -std::f64::consts::PI] {
        let q = [0.2, -0.8, -0.9, 0.3, 0.6, q6];
        let t = robot.fkine(&q).unwrap();
        let sols = robot.ikine(&t, &[0.0; 6]).unwrap();
        let same = sols.iter().find(|s| s.q[..5].iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9)).unwrap();
        assert!((same.q[5] + std::f64::consts::PI).abs() < 1e-9, "got {}", same.q[5]);
    }
}
}

both! {
fn joint6_picks_the_2pi_shift_nearest_the_reference() {
    let robot = Robot::puma560();
    let q = [0.2, -0.8, -0.9, 0.3, 0.6, 4.0]; // 4.0 rad and 4.0 − 2π are both inside ±266°
    let t = robot.fkine(&q).unwrap();
    let near_high = robot.ikine(&t, &q).unwrap()[0];
    assert!((near_high.q[5] - 4.0).abs() < 1e-9);
    let mut low = q;
    low[5] = 4.0 - std::f64::consts::TAU;
    let near_low = robot.ikine(&t, &low).unwrap()[0];
    assert!((near_low.q[5] - low[5]).abs() < 1e-9);
}
}

both! {
fn other_puma_tables_work() {
    // Other lengths and offsets, a base and a tool, and the toolbox's
    // standard-DH PUMA560 (mdl_puma560, opposite twist signs).
    use puma_kinematics::{DhConvention, Link, RobotModel};
    let deg = std::f64::consts::PI / 180.0;
    let std_model = RobotModel {
        name: "toolbox standard DH".into(),
        convention: DhConvention::Standard,
        links: vec![
            Link::new(90.0 * deg, 0.0, 0.672, [-160.0 * deg, 160.0 * deg]),
            Link::new(0.0, 0.4318, 0.0, [-45.0 * deg, 225.0 * deg]),
            Link::new(-90.0 * deg, 0.0203, 0.15005, [-225.0 * deg, 45.0 * deg]),
            Link::new(90.0 * deg, 0.0, 0.4318, [-110.0 * deg, 170.0 * deg]),
            Link::new(-90.0 * deg, 0.0, 0.0, [-100.0 * deg, 100.0 * deg]),
            Link::new(0.0, 0.0, 0.0, [-266.0 * deg, 266.0 * deg]),
        ],
        base: RobotModel::IDENTITY_ROWS,
        tool: [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.1], [0.0, 0.0, 0.0, 1.0]],
        named: vec![],
        ..RobotModel::default()
    };
    let mut modified = Robot::puma560().model();
    modified.links[1].d = 0.2;
    modified.links[2].d = -0.05;
    modified.links[3].a = 0.03;
    modified.links[0].d = 0.3;
    modified.links[1].offset = 0.2;
    modified.links[5].d = 0.08;
    modified.base = [[0.0, -1.0, 0.0, 0.1], [1.0, 0.0, 0.0, 0.2], [0.0, 0.0, 1.0, 0.5], [0.0, 0.0, 0.0, 1.0]];
    for model in [std_model, modified] {
        let robot = Robot::new(model).unwrap();
        let mut rng = Rng::new(99);
        for _ in 0..1_000 {
            let q = random_q(&mut rng, &robot);
            let target = robot.fkine(&q).unwrap();
            let sols = robot.ikine(&target, &[0.0; 6]).unwrap();
            assert_eq!(sols.len(), 8);
            let mut found = false;
            for s in &sols {
                let (dp, dr) = pose_error(&robot.fkine(&s.q).unwrap(), &target);
                assert!(dp < POS_TOL && dr < ROT_TOL, "{}: misses by {dp:e}, {dr:e}", robot.name());
                found |= s.q.iter().zip(&q).all(|(a, b)| angle_diff(*a, *b).abs() < 1e-7);
            }
            assert!(found || robot.singularities(&q).unwrap().unwrap().wrist < 1e-3, "{}: {q:?} not found", robot.name());
        }
    }
}
}

both! {
fn other_geometries_are_refused() {
    // The closed form refuses them (a closed-form step says why); their IK is the numeric one,
    // whose every solution reproduces the target.
    use puma_kinematics::{IkSolver, KinematicsError, IK_TOLERANCE};
    let numeric_ik_holds = |robot: &Robot, t: &Matrix4<f64>| {
        assert_eq!(robot.ik_solver(), IkSolver::Numeric);
        match robot.ikine(t, &[0.0; 6]) {
            Ok(solutions) => {
                for s in solutions {
                    let d = mat_diff(&robot.fkine(&s.q).unwrap(), t);
                    assert!(d <= IK_TOLERANCE && s.config.is_none(), "{:?} misses by {d:e}", s.q);
                }
            }
            Err(e) => assert!(matches!(e, KinematicsError::NotSolved { .. }), "{e:?}"),
        }
    };
    let mut model = Robot::puma560().model();
    model.links[4].d = 0.05; // the wrist axes no longer meet
    let robot = Robot::new(model).unwrap();
    let t = robot.fkine(&[0.0; 6]).unwrap();
    numeric_ik_holds(&robot, &t);
    let err = robot.step_to(&[0.0; 6], Configuration::default(), &t).unwrap_err();
    assert!(matches!(err, KinematicsError::UnsupportedGeometry { .. }), "{err}");
    assert!(err.to_string().contains("d5"), "{err}");
    let mut model = Robot::puma560().model();
    model.links[2].alpha = 0.3;
    let robot = Robot::new(model).unwrap();
    numeric_ik_holds(&robot, &t);
    assert!(robot.step_to(&[0.0; 6], Configuration::default(), &t).unwrap_err().to_string().contains("the twist links[2].alpha is 17.19°, but must be 0.00° or differ from it by 180°"));
}
}
