//! A run starts where the arm is: `Program::with_approach` adds a checked
//! MoveJ from the arm's pose to the start, as move 0.

mod common;
use common::*;
use puma_kinematics::{
    approach_duration, Joints, KinematicsError, Move, PlanOptions, Program, Robot, TaughtPoint,
    APPROACH_SPEED, MIN_APPROACH_DURATION,
};

const DEG: f64 = std::f64::consts::PI / 180.0;

both! {
fn the_issues_run_from_elsewhere_starts_with_a_smooth_approach() {
    // The arm at (0, −45, −30, 0, 45, 0)°, the program starting at P1 = qA.
    let robot = Robot::puma560();
    let program = example_program();
    let here = Joints::from([0.0, -45.0, -30.0, 0.0, 45.0, 0.0].map(|x: f64| x * DEG));
    let run = program.with_approach(&here, None).unwrap().expect("an approach");
    assert_eq!(run.start, "here");
    assert_eq!(run.points[0], TaughtPoint { name: "here".into(), q: here });
    assert_eq!(run.points[1..], program.points[..]);
    assert_eq!(run.moves[1..], program.moves[..]);
    let Move::MoveJ { to, duration } = &run.moves[0] else {
        panic!("{:?}", run.moves[0]);
    };
    assert_eq!(to, "P1");
    // 45° is the largest offset: 15/8 · π/4 / 0.5 rad/s = 2.945… s, up to 2.95.
    assert_eq!(*duration, 2.95);
    let plan = robot.plan_program(&run, &PlanOptions { dt: 1.0 / 120.0, qdmax: None }).unwrap();
    assert!(plan.problems.is_empty(), "{:?}", plan.problems);
    assert_eq!(plan.trajectory.q[0], here, "it starts where the arm is");
    // No jump: every step between samples is what the speeds allow.
    let peak = plan.trajectory.qd.iter().zip(&plan.moves)
        .filter(|(_, &m)| m == 0)
        .flat_map(|(qd, _)| qd.iter().map(|v| v.abs()))
        .fold(0.0, f64::max);
    assert!(peak <= APPROACH_SPEED * (1.0 + 1e-9), "{peak}");
    let step = plan.trajectory.q.windows(2)
        .flat_map(|w| (0..6).map(move |j| (w[1][j] - w[0][j]).abs()))
        .fold(0.0, f64::max);
    // (A MoveL's speeds are J⁻¹·ẋ at its samples, so a step may exceed
    // the fastest sampled speed times the step by a little, not by a jump.)
    let fastest = plan.trajectory.qd.iter().flat_map(|qd| qd.iter().map(|v| v.abs())).fold(0.0, f64::max);
    assert!(step <= fastest / 120.0 * 1.2, "largest step {step} rad at {fastest} rad/s");
}
}

both! {
fn no_approach_from_the_start_itself() {
    let program = example_program();
    let start = program.point("P1").unwrap().q;
    assert_eq!(program.with_approach(&start, None).unwrap(), None);
}
}

both! {
fn the_approach_keeps_to_the_speed_limit_and_to_its_bounds() {
    let robot = Robot::puma560();
    // One point and a short wait: the approach is what is checked.
    let program = Program::new(
        "puma560",
        vec![TaughtPoint { name: "P1".into(), q: Joints::from([0.0; 6]) }],
        "P1",
        vec![Move::Wait { duration: 0.1 }],
    );
    let limit = Joints::from([0.3; 6]);
    let mut rng = Rng::new(3);
    let lim = robot.qlim();
    for _ in 0..60 {
        let from: [f64; 6] = std::array::from_fn(|j| rng.uniform(lim[j][0], lim[j][1]));
        let run = program.with_approach(&from, Some(&limit)).unwrap().unwrap();
        let d = run.moves[0].duration();
        assert!((MIN_APPROACH_DURATION..=3600.0).contains(&d), "{d}");
        assert_eq!(d, (d * 100.0).round() / 100.0, "whole 10 ms: {d}");
        let check = robot
            .check_program(&run, &PlanOptions { dt: 0.01, qdmax: Some(limit) })
            .unwrap();
        assert!(!check.iter().any(|p| p.move_index == Some(0) && p.error.kind() == "TooFast"),
            "{:?}", check);
        // And not slower than it need be: 10 ms shorter would be too fast
        // (unless the minimum applies).
        if d > MIN_APPROACH_DURATION {
            let start = program.point("P1").unwrap().q;
            let peak = (0..6).map(|j| 15.0 / 8.0 * (start[j] - from[j]).abs() / (d - 0.01)).fold(0.0, f64::max);
            assert!(peak > 0.3, "{d} s is longer than needed");
        }
    }
    assert_eq!(approach_duration(&Joints::from([0.0; 6]), &Joints::from([1e-6; 6]), None), MIN_APPROACH_DURATION);
    assert_eq!(approach_duration(&Joints::from([0.0; 6]), &Joints::from([1.0; 6]), Some(&Joints::from([0.0; 6]))), 3600.0);
}
}

both! {
fn a_name_taken_gets_a_number_and_bad_input_is_refused() {
    let mut program = example_program();
    program.points[1].name = "here".into();
    for m in &mut program.moves {
        if let Move::MoveJ { to, .. } | Move::MoveL { to, .. } = m {
            if to == "P2" {
                *to = "here".into();
            }
        }
    }
    let run = program.with_approach(&[0.1; 6], None).unwrap().unwrap();
    assert_eq!(run.start, "here 2");
    assert!(run.validate().is_ok());
    assert!(matches!(program.with_approach(&[0.1; 5], None), Err(KinematicsError::WrongLength { .. })));
    assert!(matches!(program.with_approach(&[f64::NAN; 6], None), Err(KinematicsError::NotFinite { .. })));
    assert!(matches!(program.with_approach(&[0.1; 6], Some(&Joints::from([f64::INFINITY; 6]))), Err(KinematicsError::NotFinite { .. })));
}
}

both! {
fn an_approach_through_the_pedestal_is_move_0s_collision() {
    // From a pose with the wrist by the pedestal on the far side, the
    // approach to P1 is checked like any move.
    let robot = Robot::puma560();
    let program = example_program();
    let lim = robot.qlim();
    let mut rng = Rng::new(7);
    let mut seen = 0;
    for _ in 0..400 {
        if seen == 3 {
            break;
        }
        let from = near_pedestal(&mut rng, &lim);
        let Some(run) = program.with_approach(&from, None).unwrap() else { continue };
        let check = robot.check_program(&run, &PlanOptions::default()).unwrap();
        if check.iter().any(|p| p.move_index == Some(0) && p.error.kind() == "Collision") {
            seen += 1;
        }
    }
    assert_eq!(seen, 3, "approaches through a body");
}
}

both! {
fn a_program_at_the_limits_still_runs_from_elsewhere_and_only_the_approach_is_extra() {
    use puma_kinematics::{ProgramProblem, MAX_MOVES, MAX_POINTS};
    let points: Vec<TaughtPoint> = (0..MAX_POINTS)
        .map(|i| TaughtPoint { name: format!("P{}", i + 1), q: Joints::from([0.01 * i as f64; 6]) })
        .collect();
    let moves: Vec<Move> = (0..MAX_MOVES)
        .map(|i| Move::MoveJ { to: format!("P{}", (i * 7 + 1) % MAX_POINTS + 1), duration: 1.0 })
        .collect();
    let program = Program::new("puma560", points, "P1", moves);
    assert!(program.validate().is_ok());
    let run = program.with_approach(&[0.3; 6], None).unwrap().unwrap();
    assert_eq!((run.points.len(), run.moves.len()), (MAX_POINTS + 1, MAX_MOVES + 1));
    assert!(run.validate().is_ok(), "{:?}", run.validate());
    // one more point or move of a student's own is still too many
    let too_many = |p: &Program| matches!(
        p.validate(),
        Err(KinematicsError::InvalidProgram { problem: ProgramProblem::TooMany, .. })
    );
    let mut more = program.clone();
    more.points.push(TaughtPoint { name: "extra".into(), q: Joints::from([0.0; 6]) });
    assert!(too_many(&more));
    // a "here" start that is not an approach's shape (its move 0 a Wait) gets no room
    let mut wait_first = run.clone();
    wait_first.moves[0] = Move::Wait { duration: 1.0 };
    assert!(too_many(&wait_first));
    let mut beyond = run.clone();
    beyond.points.push(TaughtPoint { name: "extra".into(), q: Joints::from([0.0; 6]) });
    assert!(too_many(&beyond));
}
}
