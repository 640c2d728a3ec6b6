//! Self-collision: the capsules the view draws, the pairs that can meet, and
//! the poses the issue names.

mod common;
use common::*;
use puma_kinematics::{
    Body, BodySizes, Contact, JogFrame, Joints, KinematicsError, Move, PlanOptions, Program, Robot,
    TaughtPoint,
};

/// The pairs that overlap at `q` (surface distance < 0), deepest first.
fn overlaps(robot: &Robot, q: &[f64]) -> Vec<Contact> {
    robot
        .self_collisions(
            q,
            &BodySizes {
                clearance: 0.0,
                ..BodySizes::puma560()
            },
        )
        .unwrap()
}

/// 2 mm towards the waist axis, horizontally, in the world frame.
fn toward_the_axis(robot: &Robot, q: &[f64], step: f64) -> [f64; 6] {
    let t = robot.fkine(q).unwrap();
    let (x, y) = (t[(0, 3)], t[(1, 3)]);
    let h = x.hypot(y);
    [-step * x / h, -step * y / h, 0.0, 0.0, 0.0, 0.0]
}

/// A pose near the lower limits of joints 2 and 3 (−225°), clear of the
/// pedestal, from which the wrist reaches it 2 mm at a time.
const NEAR_LOWER: [f64; 6] = [0.05, -3.22, -3.67, 0.24, 0.77, 0.0];

/// Jogs `q` by `delta` until it stops (at most `max` jogs): the last pose
/// and the reason.
fn jog_until_stopped(
    robot: &Robot,
    mut q: Joints,
    max: usize,
) -> (Joints, usize, Option<KinematicsError>) {
    for n in 0..max {
        let delta = toward_the_axis(robot, &q, 0.002);
        let jog = robot.jog(&q, &delta, JogFrame::World).unwrap();
        if !jog.moved {
            assert_eq!(jog.q, q, "a stopped jog does not move");
            return (q, n, jog.stopped_by);
        }
        q = jog.q;
    }
    (q, max, None)
}

both! {
fn lower_limits_bring_the_forearm_against_the_pedestal() {
    let robot = Robot::puma560();
    let lower: Vec<f64> = robot.qlim().iter().map(|l| l[0]).collect();
    let contacts = robot.self_collisions(&lower, &BodySizes::puma560()).unwrap();
    let first = contacts.first().expect("a contact");
    assert_eq!((first.a, first.b), (Body::Pedestal, Body::Link(3)), "{contacts:?}");
    // Within the 3 cm clearance: 19 mm from the pedestal.
    assert!(first.distance > 0.0 && first.distance < 0.03, "{}", first.distance);
    assert!(contacts.windows(2).all(|w| w[0].distance <= w[1].distance), "nearest first");
}
}

both! {
fn the_named_poses_are_clear() {
    let robot = Robot::puma560();
    for name in ["qA", "qB", "qz", "qr", "qs", "qn"] {
        let q = robot.named(name).unwrap();
        let contacts = robot.self_collisions(&q, &BodySizes::puma560()).unwrap();
        assert!(contacts.is_empty(), "{name}: {contacts:?}");
    }
}
}

both! {
fn distances_are_surface_distances() {
    // With a clearance large enough to list every pair, each distance is the
    // gap between the capsules: shrinking every radius by δ grows every
    // link–link gap by 2δ and every floor gap by δ.
    let robot = Robot::puma560();
    let wide = BodySizes { clearance: 100.0, ..BodySizes::puma560() };
    let delta = 0.01;
    let thin = BodySizes {
        link_radius: wide.link_radius.map(|r| r - delta),
        hub_radius: wide.hub_radius.map(|r| r - delta),
        pedestal_radius: wide.pedestal_radius - delta,
        ..wide
    };
    let mut rng = Rng::new(91);
    for _ in 0..2000 {
        let lim = robot.qlim();
        let q: [f64; 6] = std::array::from_fn(|i| rng.uniform(lim[i][0], lim[i][1]));
        let a = robot.self_collisions(&q, &wide).unwrap();
        let b = robot.self_collisions(&q, &thin).unwrap();
        assert_eq!(a.len(), 16, "every pair listed");
        // The broad phase skips only pairs beyond the clearance: the default
        // list is the wide one cut at 3 cm, the same numbers.
        let near: Vec<_> = a.iter().filter(|c| c.distance < 0.03).copied().collect();
        assert_eq!(robot.self_collisions(&q, &BodySizes::puma560()).unwrap(), near);
        for c in &a {
            let d = b.iter().find(|d| d.a == c.a && d.b == c.b).unwrap();
            let grow = if c.a == Body::Floor { delta } else { 2.0 * delta };
            // The nearest parts may change when radii differ by hub vs link: at least δ.
            assert!(d.distance - c.distance >= delta - 1e-12 && d.distance - c.distance <= grow + 1e-12,
                "{:?}-{:?}: {} → {}", c.a, c.b, c.distance, d.distance);
        }
    }
}
}

both! {
fn bad_joints_are_errors() {
    let robot = Robot::puma560();
    assert_eq!(robot.self_collisions(&[0.0; 5], &BodySizes::puma560()).unwrap_err().kind(), "WrongLength");
    assert_eq!(
        robot.self_collisions(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0], &BodySizes::puma560()).unwrap_err().kind(),
        "NotFinite"
    );
    assert_eq!(Body::Link(3).name(), "link3");
    assert_eq!(Body::Pedestal.name(), "pedestal");
}
}

both! {
fn a_jog_toward_the_pedestal_stops_on_contact() {
    // Within the limits the forearm keeps 19 mm from the pedestal (the lower
    // limits of joints 2 and 3 stop it first): it is the wrist that meets it.
    let robot = Robot::puma560();
    assert!(robot.within_limits(&NEAR_LOWER) && overlaps(&robot, &NEAR_LOWER).is_empty());
    let (q, n, stop) = jog_until_stopped(&robot, NEAR_LOWER.into(), 400);
    assert!(n > 10, "it moved {n} jogs before stopping");
    let Some(KinematicsError::Collision { a, b, distance }) = stop else {
        panic!("stopped by {stop:?}");
    };
    assert_eq!((a, b), (Body::Pedestal, Body::Link(5)));
    assert!(distance < 0.0 && distance > -0.005, "a step deep: {distance}");
    // Where it stopped, nothing overlaps, and the pedestal is a step away.
    assert!(overlaps(&robot, &q).is_empty(), "{:?}", overlaps(&robot, &q));
    let near = robot.self_collisions(&q, &BodySizes::puma560()).unwrap();
    assert_eq!((near[0].a, near[0].b), (Body::Pedestal, Body::Link(5)));
    assert!(near[0].distance < 0.005, "{near:?}");
    // The reason's fields and message.
    let e = KinematicsError::Collision { a, b, distance };
    assert_eq!(e.kind(), "Collision");
    assert_eq!(e.fields()[0], ("a", puma_kinematics::Field::Text("pedestal".into())));
    assert_eq!(e.fields()[1], ("b", puma_kinematics::Field::Text("link5".into())));
    assert!(e.to_string().starts_with("self-collision: pedestal and link5 would overlap (surface distance -"), "{e}");
}
}

both! {
fn a_jog_out_of_contact_is_allowed() {
    let robot = Robot::puma560();
    let (q, _, _) = jog_until_stopped(&robot, NEAR_LOWER.into(), 400);
    // The step the jog refused, taken anyway: a pose in contact.
    let delta = toward_the_axis(&robot, &q, 0.002);
    let target = {
        let mut t = robot.fkine(&q).unwrap();
        t[(0, 3)] += delta[0];
        t[(1, 3)] += delta[1];
        t
    };
    let config = robot.configuration(&q).unwrap().unwrap();
    let inside = robot.step_to(&q, config, &target).unwrap().solution.unwrap().q;
    let depth = overlaps(&robot, &inside);
    assert_eq!((depth[0].a, depth[0].b), (Body::Pedestal, Body::Link(5)), "{depth:?}");
    // Further in: stopped. Back out: made, and shallower or clear.
    let further = robot.jog(&inside, &toward_the_axis(&robot, &inside, 0.001), JogFrame::World).unwrap();
    assert!(!further.moved);
    assert_eq!(further.stopped_by.as_ref().unwrap().kind(), "Collision");
    let away = toward_the_axis(&robot, &inside, -0.001);
    let out = robot.jog(&inside, &away, JogFrame::World).unwrap();
    assert!(out.moved, "{:?}", out.stopped_by);
    let after = overlaps(&robot, &out.q);
    assert!(after.first().is_none_or(|c| c.distance > depth[0].distance), "{after:?}");
    // A move that keeps the contact as deep as it is (a turn of the flange
    // about its own axis: joint 6 only) is made too.
    let turn = robot.jog(&inside, &[0.0, 0.0, 0.0, 0.0, 0.0, 0.05], JogFrame::Tool).unwrap();
    assert!(turn.moved, "{:?}", turn.stopped_by);
}
}

both! {
fn random_jogs_never_land_in_contact() {
    // 3,000 jogs from clear poses inside the limits, half of them near the
    // pedestal, of up to 2 cm and 5°: every jog that moves lands clear, every
    // collision stop names a pair that the refused step would overlap.
    let robot = Robot::puma560();
    let lim = robot.qlim();
    let mut rng = Rng::new(93);
    let (mut moved, mut collisions, mut n) = (0, 0, 0);
    while n < 3000 {
        let q: [f64; 6] = if n % 2 == 0 {
            std::array::from_fn(|i| rng.uniform(lim[i][0], lim[i][1]))
        } else {
            near_pedestal(&mut rng, &lim)
        };
        if !overlaps(&robot, &q).is_empty() {
            continue;
        }
        n += 1;
        let delta: [f64; 6] = std::array::from_fn(|i| {
            if i < 3 { rng.uniform(-0.02, 0.02) } else { rng.uniform(-5f64, 5.0).to_radians() }
        });
        let frame = if n % 3 == 0 { JogFrame::Tool } else { JogFrame::World };
        let jog = robot.jog(&q, &delta, frame).unwrap();
        if jog.moved {
            moved += 1;
            let o = overlaps(&robot, &jog.q);
            assert!(o.is_empty(), "{q:?} {delta:?} landed in contact: {o:?}");
        } else if let Some(KinematicsError::Collision { a, b, distance }) = jog.stopped_by {
            collisions += 1;
            assert!(distance < 0.0);
            // The step refused: the same jog's solution overlaps that pair.
            let t = robot.fkine(&q).unwrap();
            let target = stepped(&t, &delta, frame);
            let config = robot.configuration(&q).unwrap().unwrap();
            let there = robot.step_to(&q, config, &target).unwrap().solution.unwrap().q;
            let o = overlaps(&robot, &there);
            assert_eq!((o[0].a, o[0].b, o[0].distance), (a, b, distance), "the deepest pair");
        }
    }
    assert!(moved > 2000, "{moved} moved");
    assert!(collisions > 30, "{collisions} collision stops");
}
}

/// `delta` applied to `t` as a jog does (world: `p + d`, `Rot(r)·R`; tool: `T·Trans(d)·Rot(r)`).
fn stepped(
    t: &puma_kinematics::nalgebra::Matrix4<f64>,
    delta: &[f64; 6],
    frame: JogFrame,
) -> puma_kinematics::nalgebra::Matrix4<f64> {
    use puma_kinematics::nalgebra::{Matrix4, Rotation3, Vector3};
    let r = *Rotation3::new(Vector3::new(delta[3], delta[4], delta[5])).matrix();
    let d = Vector3::new(delta[0], delta[1], delta[2]);
    let rot = t.fixed_view::<3, 3>(0, 0).into_owned();
    let p = t.fixed_view::<3, 1>(0, 3).into_owned();
    let (rot, p) = match frame {
        JogFrame::World => (r * rot, p + d),
        JogFrame::Tool => (rot * r, p + rot * d),
    };
    let mut out = Matrix4::identity();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&rot);
    out.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
    out
}

fn point(name: &str, q: impl Into<Joints>) -> TaughtPoint {
    TaughtPoint {
        name: name.into(),
        q: q.into(),
    }
}

both! {
fn a_move_through_the_pedestal_is_reported() {
    // Two clear points near the lower limits of joints 2 and 3; the MoveJ
    // between them swings the wrist through the pedestal.
    let robot = Robot::puma560();
    let (a, b) = ([0.02, -3.4, -3.77, 0.22, 0.56, 0.0], [-0.42, -3.86, -3.77, -0.26, -0.24, 0.0]);
    assert!(overlaps(&robot, &a).is_empty() && overlaps(&robot, &b).is_empty());
    let program = Program::new(
        "puma560",
        vec![point("A", a), point("B", b)],
        "A",
        vec![
            Move::Wait { duration: 0.5 },
            Move::MoveJ { to: "B".into(), duration: 1.0 },
            Move::MoveJ { to: "A".into(), duration: 1.0 },
        ],
    );
    let plan = robot.plan_program(&program, &PlanOptions::default()).unwrap();
    let found: Vec<_> = plan.problems.iter().filter(|p| p.error.kind() == "Collision").collect();
    assert_eq!(found.len(), 2, "one a move, both ways: {:?}", plan.problems);
    assert_eq!(plan.problems.len(), 2, "nothing else: {:?}", plan.problems);
    for (p, index) in found.iter().zip([1, 2]) {
        assert_eq!(p.move_index, Some(index));
        assert_eq!(p.point, None, "both points are clear");
        // The time of the first sample of the move in contact, and its deepest pair.
        let k = (0..plan.trajectory.t.len())
            .find(|&k| plan.moves[k] as usize == index && !overlaps(&robot, &plan.trajectory.q[k]).is_empty())
            .unwrap();
        assert_eq!(p.t, plan.trajectory.t[k]);
        assert!(p.t > plan.ends[index - 1] && p.t < plan.ends[index], "{} inside the move", p.t);
        let o = overlaps(&robot, &plan.trajectory.q[k]);
        let KinematicsError::Collision { a, b, distance } = p.error else { unreachable!() };
        assert_eq!((a, b, distance), (o[0].a, o[0].b, o[0].distance));
        assert_eq!((a, b), (Body::Pedestal, Body::Link(5)));
    }
    // check_program finds the same.
    let checked = robot.check_program(&program, &PlanOptions::default()).unwrap();
    assert_eq!(checked, plan.problems);
}
}

both! {
fn a_point_in_contact_is_named() {
    // A MoveJ to a point where the wrist is inside the pedestal: the problem
    // names the point; as the start, it is the program's problem; unused, too.
    let robot = Robot::puma560();
    let (q, _, _) = jog_until_stopped(&robot, NEAR_LOWER.into(), 400);
    let delta = toward_the_axis(&robot, &q, 0.004);
    let mut target = robot.fkine(&q).unwrap();
    target[(0, 3)] += delta[0];
    target[(1, 3)] += delta[1];
    let config = robot.configuration(&q).unwrap().unwrap();
    let inside = robot.step_to(&q, config, &target).unwrap().solution.unwrap().q;
    assert!(!overlaps(&robot, &inside).is_empty() && robot.within_limits(&inside));
    let points = vec![point("Clear", NEAR_LOWER), point("In", inside), point("Spare", inside)];
    let program = Program::new("puma560", points.clone(), "Clear", vec![Move::MoveJ { to: "In".into(), duration: 1.0 }]);
    let problems = robot.check_program(&program, &PlanOptions::default()).unwrap();
    let kinds: Vec<_> = problems.iter().map(|p| (p.move_index, p.point.as_deref(), p.error.kind())).collect();
    assert_eq!(kinds, vec![(Some(0), Some("In"), "Collision"), (None, Some("Spare"), "Collision")]);
    let program = Program::new("puma560", points, "In", vec![Move::MoveJ { to: "Clear".into(), duration: 1.0 }]);
    let problems = robot.check_program(&program, &PlanOptions::default()).unwrap();
    assert_eq!((problems[0].move_index, problems[0].point.as_deref(), problems[0].t), (None, Some("In"), 0.0));
    assert_eq!(problems[0].error.kind(), "Collision");
}
}

both! {
fn the_example_programs_are_clear() {
    // The example program, the paper's run and the 20-move bench
    // program have no collision (nor any other problem but the known ones).
    let robot = Robot::puma560();
    let example = example_program();
    let bench = Program::from_json(include_str!("../benches/program20.json")).unwrap();
    let (qa, qb) = (robot.named("qA").unwrap(), robot.named("qB").unwrap());
    let paper = Program::new("puma560", vec![point("qA", qa), point("qB", qb)], "qA", vec![Move::MoveJ { to: "qB".into(), duration: 1.96 }]);
    for (name, program) in [("example", example), ("bench", bench), ("paper", paper)] {
        let problems = robot.check_program(&program, &PlanOptions { dt: 0.005, qdmax: None }).unwrap();
        assert!(problems.iter().all(|p| p.error.kind() != "Collision"), "{name}: {problems:?}");
        let plan = robot.plan_program(&program, &PlanOptions { dt: 0.005, qdmax: None }).unwrap();
        for q in &plan.trajectory.q {
            assert!(overlaps(&robot, q).is_empty(), "{name}");
        }
    }
}
}

both! {
fn the_first_sample_in_contact_is_never_skipped() {
    // Random MoveJ/MoveL programs near the pedestal at random steps: each
    // move's Collision is at the first of its samples where a pair overlaps
    // (the check skips samples it can prove clear, never one in contact),
    // and a move with such a sample always has one.
    let robot = Robot::puma560();
    let lim = robot.qlim();
    let mut rng = Rng::new(95);
    let mut found = 0;
    for _ in 0..60 {
        let points: Vec<TaughtPoint> = (0..3)
            .map(|i| {
                let q = near_pedestal(&mut rng, &lim);
                point(&format!("P{i}"), q)
            })
            .collect();
        let moves: Vec<Move> = (0..4)
            .map(|i| {
                let (to, duration) = (format!("P{}", (i + 1) % 3), rng.uniform(0.2, 2.0));
                if i % 2 == 0 { Move::MoveJ { to, duration } } else { Move::MoveL { to, duration } }
            })
            .collect();
        let program = Program::new("puma560", points, "P0", moves);
        let plan = robot.plan_program(&program, &PlanOptions { dt: rng.uniform(0.005, 0.05), qdmax: None }).unwrap();
        for i in 0..4 {
            let first = (1..plan.trajectory.t.len())
                .find(|&k| plan.moves[k] as usize == i && !overlaps(&robot, &plan.trajectory.q[k]).is_empty());
            let reported = plan.problems.iter().find(|p| p.move_index == Some(i) && p.error.kind() == "Collision");
            assert_eq!(reported.map(|p| p.t), first.map(|k| plan.trajectory.t[k]), "move {i}");
            found += usize::from(reported.is_some());
        }
    }
    assert!(found > 10, "{found} moves in contact");
}
}

both! {
fn the_puma_family_keeps_its_16_pairs_with_a_flange_offset() {
    // Table 1 with d6 = 5 cm is still of the PUMA family: its wrist bodies share the wrist
    // centre, so the pairs are the 16 of Table 1 and the nominal pose is clear.
    let mut model = Robot::puma560().model();
    model.links[5].d = 0.05;
    let robot = Robot::new(model).unwrap();
    assert_eq!(robot.ik_solver(), puma_kinematics::IkSolver::ClosedForm);
    assert_eq!(robot.collision_pairs(), Robot::puma560().collision_pairs());
    assert_eq!(robot.collision_pairs().len(), 16);
    let qn = robot.named("qn").unwrap();
    assert!(robot.self_collisions(&qn, robot.body_sizes()).unwrap().iter().all(|c| c.distance > 0.0));
}
}

both! {
fn a_numeric_arm_outside_its_limits_does_not_jog() {
    // The Panda's named pose qz has q4 = 0, outside its limits: a jog from there would be a
    // jump into them, so it stops and says which joint.
    let robot = Robot::bundled("panda").unwrap();
    let qz = robot.named("qz").unwrap();
    assert!(!robot.within_limits(&qz));
    let jog = robot.jog(&qz, &[0.001, 0.0, 0.0, 0.0, 0.0, 0.0], puma_kinematics::JogFrame::World).unwrap();
    assert!(!jog.moved);
    assert!(matches!(jog.stopped_by, Some(puma_kinematics::KinematicsError::OutOfLimits { joint: 4, .. })), "{:?}", jog.stopped_by);
    // From inside the limits it moves the tool by the step.
    let inside = robot.clamp(&qz).unwrap().0;
    let mid: Vec<f64> = robot.qlim().iter().zip(inside.iter()).map(|(l, &v)| 0.5 * (v + 0.5 * (l[0] + l[1]))).collect();
    let jog = robot.jog(&mid, &[0.0, 0.0, 0.001, 0.0, 0.0, 0.0], puma_kinematics::JogFrame::World).unwrap();
    assert!(jog.moved, "{:?}", jog.stopped_by);
    let (a, b) = (robot.fkine(&mid).unwrap(), robot.fkine(&jog.q).unwrap());
    assert!((b[(2, 3)] - a[(2, 3)] - 0.001).abs() < 1e-9);
}
}
