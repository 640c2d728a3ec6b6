//! Any arm from a DH table (`Chain`): the paper's PUMA as a chain gives the toolbox's numbers
//! (fk.json) and the closed-form robot's; prismatic and flipped joints in both conventions have
//! the Jacobian of their own forward kinematics; the numeric IK finds the pose of thousands of
//! targets to 1e-9; malformed models are errors that name the field.

mod common;
use common::*;
use puma_kinematics::nalgebra::Matrix4;
use puma_kinematics::{
    Chain, DhConvention, IkSolver, JointKind, KinematicsError, Link, ModelProblem, NumericIk,
    Robot, RobotModel, IK_TOLERANCE,
};

fn puma_chain() -> Chain {
    Chain::new(Robot::puma560().model()).expect("Table 1 is a chain")
}

fn random_q(chain: &Chain, rng: &mut Rng) -> Vec<f64> {
    chain
        .qlim()
        .iter()
        .map(|&[lo, hi]| rng.uniform(lo, hi))
        .collect()
}

both! {
fn the_papers_puma_as_a_chain_gives_the_toolboxs_numbers() {
    let chain = puma_chain();
    assert_eq!(chain.dof(), 6);
    let fx = fk_fixture();
    for case in fx["cases"].as_array().unwrap() {
        let q = vec_f64(&case["q"]);
        let t = chain.fkine(&q).unwrap();
        assert!(mat_diff(&t, &matrix4(&case["T"])) < 1e-12, "T at {q:?}");
        let frames = chain.fkine_all(&q).unwrap();
        for (f, want) in frames.iter().zip(case["frames"].as_array().unwrap()) {
            assert!(mat_diff(f, &matrix4(want)) < 1e-12);
        }
        let j = chain.jacob0(&q).unwrap();
        let want: Vec<f64> = rows(&case["jacob0"]).concat();
        assert!(max_diff(&j, &want) < 1e-10, "jacob0 at {q:?}");
        let m = chain.manipulability(&q).unwrap();
        assert!((m - case["manipulability"].as_f64().unwrap()).abs() < 1e-9);
        // each A_i composes to the pose
        let mut p = *chain.base();
        for (i, &qi) in q.iter().enumerate() {
            p *= chain.a(i, qi).unwrap();
        }
        assert!(mat_diff(&(p * chain.tool()), &t) < 1e-15);
    }
}
}

/// A Stanford-like arm with a prismatic third joint and a flipped first one, in `convention`,
/// with a base and a tool.
fn mixed(convention: DhConvention) -> Chain {
    let mut links = vec![
        Link::new(-std::f64::consts::FRAC_PI_2, 0.0, 0.412, [-2.8, 2.8]),
        Link::new(std::f64::consts::FRAC_PI_2, 0.05, 0.154, [-1.7, 1.7]),
        Link::prismatic(0.0, 0.02, 0.3, [0.1, 0.9]),
        Link::new(-std::f64::consts::FRAC_PI_2, 0.0, 0.0, [-3.0, 3.0]),
        Link::new(std::f64::consts::FRAC_PI_2, 0.0, 0.0, [-1.6, 1.6]),
        Link::new(0.0, 0.0, 0.263, [-3.0, 3.0]),
        Link::prismatic(0.4, 0.01, -0.2, [-0.1, 0.1]),
    ];
    links[0].flip = true;
    links[2].offset = 0.05;
    links[6].flip = true;
    let mut model = Robot::puma560().model();
    model.name = "mixed".into();
    model.convention = convention;
    model.links = links;
    model.named.clear();
    model.base[0][3] = 0.3;
    model.base[2][3] = 0.1;
    model.tool[2][3] = 0.12;
    Chain::new(model).unwrap()
}

both! {
fn prismatic_and_flipped_joints_have_the_jacobian_of_their_own_fkine() {
    for convention in [DhConvention::Standard, DhConvention::Modified] {
        let chain = mixed(convention);
        let n = chain.dof();
        let mut rng = Rng::new(11);
        for _ in 0..50 {
            let q = random_q(&chain, &mut rng);
            let j = chain.jacob0(&q).unwrap();
            let t = chain.fkine(&q).unwrap();
            for c in 0..n {
                let h = 1e-6;
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[c] += h;
                qm[c] -= h;
                let (tp, tm) = (chain.fkine(&qp).unwrap(), chain.fkine(&qm).unwrap());
                for r in 0..3 {
                    let v = (tp[(r, 3)] - tm[(r, 3)]) / (2.0 * h);
                    assert!((v - j[r * n + c]).abs() < 1e-7, "{convention:?} v{r} joint {c}");
                }
                // ω from dR/dq · Rᵀ
                let dr = (tp - tm) / (2.0 * h);
                let w = dr.fixed_view::<3, 3>(0, 0) * t.fixed_view::<3, 3>(0, 0).transpose();
                let omega = [w[(2, 1)], w[(0, 2)], w[(1, 0)]];
                for r in 0..3 {
                    assert!((omega[r] - j[(r + 3) * n + c]).abs() < 1e-7, "{convention:?} w{r} joint {c}");
                }
            }
            // a prismatic joint slides its frame by exactly Δq along its axis (flip: the other way)
            let mut q2 = q.clone();
            q2[2] += 0.01;
            let moved = chain.fkine(&q2).unwrap();
            let d: f64 = (0..3).map(|r| (moved[(r, 3)] - t[(r, 3)]).powi(2)).sum::<f64>().sqrt();
            assert!((d - 0.01).abs() < 1e-12, "{d}");
        }
    }
}
}

#[test]
fn the_numeric_ik_solves_thousands_of_puma_poses_to_1e_9_inside_the_limits() {
    let chain = puma_chain();
    let robot = Robot::puma560();
    let mut rng = Rng::new(2026);
    let (mut solved, total) = (0, 2000);
    let options = NumericIk {
        max_solutions: 1,
        ..NumericIk::default()
    };
    for _ in 0..total {
        let q = random_q(&chain, &mut rng);
        let target = chain.fkine(&q).unwrap();
        let qref = random_q(&chain, &mut rng);
        let found = chain.ikine_numeric(&target, &qref, &options).unwrap();
        if let Some(s) = found.first() {
            assert!(chain.within_limits(s));
            assert!(mat_diff(&chain.fkine(s).unwrap(), &target) <= IK_TOLERANCE);
            // and the closed form agrees that it is a solution of the same pose
            assert!(mat_diff(&robot.fkine(s).unwrap(), &target) <= IK_TOLERANCE);
            solved += 1;
        }
    }
    assert!(solved as f64 >= 0.99 * total as f64, "{solved}/{total}");
}

#[test]
fn every_seed_finds_the_closed_forms_solutions_nearest_qref_first() {
    // From random poses the numeric IK finds at least 95 % of the closed form's solutions that
    // lie inside the limits, and no other; the first is the nearest qref.
    let chain = puma_chain();
    let robot = Robot::puma560();
    let mut rng = Rng::new(5);
    // (counted by the closed form's solutions the numeric IK also found: its 2π twins of a
    // wide-range joint would otherwise pad the count)
    let (mut matched, mut closed_total) = (0, 0);
    for _ in 0..100 {
        let q = random_q(&chain, &mut rng);
        let target = chain.fkine(&q).unwrap();
        let all = chain
            .ikine_numeric(&target, &q, &NumericIk::default())
            .unwrap();
        assert!(max_diff(&all[0], &q) < 1e-6, "qref itself first");
        for s in &all {
            assert!(mat_diff(&chain.fkine(s).unwrap(), &target) <= IK_TOLERANCE);
        }
        let closed: Vec<_> = robot
            .ikine(&target, &q)
            .unwrap()
            .into_iter()
            .filter(|s| s.within_limits)
            .collect();
        closed_total += closed.len();
        matched += closed
            .iter()
            .filter(|c| all.iter().any(|s| max_diff(s, &c.q) < 1e-6))
            .count();
    }
    println!("the numeric IK found {matched} of the closed form's {closed_total} solutions inside the limits");
    assert!(
        matched as f64 >= 0.95 * closed_total as f64,
        "{matched} of {closed_total}"
    );
}

#[test]
fn mixed_chains_are_solved_too() {
    for convention in [DhConvention::Standard, DhConvention::Modified] {
        let chain = mixed(convention);
        let mut rng = Rng::new(3);
        let mut solved = 0;
        for _ in 0..300 {
            let q = random_q(&chain, &mut rng);
            let target = chain.fkine(&q).unwrap();
            let qref = random_q(&chain, &mut rng);
            let found = chain
                .ikine_numeric(
                    &target,
                    &qref,
                    &NumericIk {
                        max_solutions: 1,
                        ..NumericIk::default()
                    },
                )
                .unwrap();
            solved += usize::from(!found.is_empty());
        }
        assert!(solved >= 297, "{convention:?}: {solved}/300");
    }
}

#[test]
fn bad_input_is_a_typed_error_never_a_panic() {
    let chain = puma_chain();
    assert!(matches!(
        chain.fkine(&[0.0; 5]),
        Err(KinematicsError::WrongLength {
            expected: 6,
            length: 5,
            ..
        })
    ));
    assert!(matches!(
        chain.fkine(&[0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]),
        Err(KinematicsError::NotFinite { .. })
    ));
    assert!(matches!(
        chain.a(6, 0.0),
        Err(KinematicsError::BadJointIndex { index: 7, dof: 6 })
    ));
    assert!(matches!(
        chain.a(0, f64::INFINITY),
        Err(KinematicsError::NotFinite { .. })
    ));
    let mut t = [0.0; 16];
    t[15] = 1.0;
    assert!(
        chain
            .ikine_numeric_row_major(&t, &[0.0; 6], &NumericIk::default())
            .is_err(),
        "not rigid"
    );
    let far = Matrix4::new_translation(&puma_kinematics::nalgebra::Vector3::new(5.0, 0.0, 0.0));
    assert_eq!(
        chain
            .ikine_numeric(&far, &[0.0; 6], &NumericIk::default())
            .unwrap(),
        Vec::<Vec<f64>>::new()
    );
    assert!(matches!(
        chain.check_limits(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]),
        Err(KinematicsError::OutOfLimits { joint: 3, .. })
    ));
    assert_eq!(
        chain.clamp(&[9.0, 0.0, 0.0, 0.0, 0.0, 0.0]).unwrap()[0],
        chain.qlim()[0][1]
    );
}

#[test]
fn malformed_models_name_the_field() {
    let base = Robot::puma560().to_json();
    let with = |from: &str, to: &str| {
        assert!(base.contains(from), "{from}");
        base.replacen(from, to, 1)
    };
    let json_error = |text: &str| match Chain::from_json(text) {
        Err(KinematicsError::Json { message }) => message,
        other => panic!("{other:?}"),
    };
    // the first link, as to_json writes it
    let first = "\"alpha\": 0.0,\n      \"a\": 0.0,\n      \"d\": 0.0,";
    let m = json_error(&with(
        first,
        "\"kind\": \"spherical\", \"alpha\": 0.0, \"a\": 0.0, \"d\": 0.0,",
    ));
    assert!(
        m.starts_with("links[0].kind: unknown variant `spherical`"),
        "{m}"
    );
    let m = json_error(&with(
        first,
        "\"kind\": \"prismatic\", \"alpha\": 0.0, \"a\": 0.0, \"d\": 0.0,",
    ));
    assert!(
        m.starts_with("links[0]: a prismatic link has no `d`"),
        "{m}"
    );
    let m = json_error(&with(
        first,
        "\"alpha\": 0.0, \"a\": 0.0, \"d\": 0.0, \"theta\": 1.0,",
    ));
    assert!(
        m.starts_with("links[0]: a revolute link has no `theta`"),
        "{m}"
    );
    let m = json_error(&with(
        first,
        "\"alpha\": 0.0, \"a\": 0.0, \"d\": 0.0, \"flip\": 3,",
    ));
    assert!(m.starts_with("links[0].flip: invalid type"), "{m}");
    // a prismatic link reads, and a Robot takes what a Chain takes, with the numeric IK
    let prismatic = with(
        first,
        "\"kind\": \"prismatic\", \"alpha\": 0.0, \"a\": 0.0, \"theta\": 0.0,",
    );
    let chain = Chain::from_json(&prismatic).unwrap();
    assert_eq!(chain.links()[0].kind, JointKind::Prismatic);
    let robot = Robot::from_json(&prismatic).unwrap();
    assert_eq!(robot.chain(), &chain);
    assert_eq!((robot.dof(), robot.ik_solver()), (6, IkSolver::Numeric));
    // counts: 1 to 12 links
    let mut model: RobotModel = Robot::puma560().model();
    model.named.clear();
    model.links.truncate(1);
    assert_eq!(Chain::new(model.clone()).unwrap().dof(), 1);
    model.links.clear();
    assert!(matches!(
        Chain::new(model.clone()),
        Err(KinematicsError::InvalidModel {
            problem: ModelProblem::WrongLinkCount,
            ..
        })
    ));
    model.links = vec![Link::new(0.0, 0.1, 0.0, [-1.0, 1.0]); 13];
    assert!(
        matches!(Chain::new(model.clone()), Err(KinematicsError::InvalidModel { problem: ModelProblem::WrongLinkCount, value, limit, .. }) if value == 13.0 && limit == 12.0)
    );
    model.links.truncate(12);
    assert_eq!(Chain::new(model.clone()).unwrap().dof(), 12);
    // a prismatic joint's limits are metres, bounded as lengths; a revolute one's span two turns at most
    model.links[3] = Link::prismatic(0.0, 0.0, 0.0, [0.0, 60.0]);
    assert_eq!(
        Chain::new(model.clone()).unwrap().links()[3].qlim,
        [0.0, 60.0]
    );
    model.links[3].qlim = [0.0, 101.0];
    assert!(
        matches!(Chain::new(model.clone()), Err(KinematicsError::InvalidModel { problem: ModelProblem::TooLarge, ref field, .. }) if field == "links[3].qlim[1]")
    );
}
