//! Joint-space moves that stop at contact (`Robot::move_joints`): the
//! issue's presses and drags into the pedestal and the floor, moves out of a
//! contact, and random lines by the pedestal against a brute-force walk.

mod common;
use common::*;
use puma_kinematics::{Body, BodySizes, Joints, KinematicsError, Robot, CONTACT_TOLERANCE};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn deg(q: [f64; 6]) -> [f64; 6] {
    q.map(|x| x * DEG)
}

/// The deepest overlap at `q` (surface distance < 0), if any.
fn deepest(robot: &Robot, q: &[f64]) -> Option<f64> {
    let sizes = BodySizes {
        clearance: 0.0,
        ..BodySizes::puma560()
    };
    robot
        .self_collisions(q, &sizes)
        .unwrap()
        .first()
        .map(|c| c.distance)
}

fn lerp(a: &[f64], b: &[f64], s: f64) -> [f64; 6] {
    std::array::from_fn(|j| a[j] + s * (b[j] - a[j]))
}

/// Where `q` lies on the line `a`–`b` (by the joint that moves most).
fn param(a: &[f64], b: &[f64], q: &[f64]) -> f64 {
    let j = (0..6)
        .max_by(|&i, &k| (b[i] - a[i]).abs().total_cmp(&(b[k] - a[k]).abs()))
        .unwrap();
    (q[j] - a[j]) / (b[j] - a[j])
}

/// The most any point can move per unit of the line's parameter, m (an upper
/// bound, the same the module uses: the links' lengths out from each joint).
fn span_bound(robot: &Robot, a: &[f64], b: &[f64]) -> f64 {
    let links = robot.links();
    (0..6usize)
        .map(|j| {
            let out: f64 = links[j.saturating_sub(1)..]
                .iter()
                .map(|l| l.a.abs() + l.d.abs())
                .sum();
            (out + 0.1) * (b[j] - a[j]).abs()
        })
        .sum()
}

both! {
fn eight_presses_of_j3_stop_at_the_pedestal() {
    // The issue: from (0, −220, −225, 0, 0, 0)°, clear of everything, eight
    // presses of J3+ by 10° put the wrist into the pedestal and the floor.
    let robot = Robot::puma560();
    let from = deg([0.0, -220.0, -225.0, 0.0, 0.0, 0.0]);
    assert_eq!(deepest(&robot, &from), None, "the start is clear");
    let mut q = Joints::from(from);
    let mut stop = None;
    for _ in 0..8 {
        let mut to = q;
        to[2] += 10.0 * DEG;
        let m = robot.move_joints(&q, &to, &BodySizes::puma560()).unwrap();
        q = m.q;
        if let Some(e) = m.stopped_by {
            assert!(!m.reached);
            stop = Some(e);
            break;
        }
        assert!(m.reached && m.q == to);
    }
    let Some(KinematicsError::Collision { a, b, distance }) = stop else {
        panic!("the presses were not stopped: {stop:?}");
    };
    assert!(distance < 0.0, "{distance}");
    assert!([a, b].contains(&Body::Pedestal) || [a, b].contains(&Body::Floor), "{a:?} {b:?}");
    // Stopped at contact: clear, and 0.2 mm further along J3 is in contact.
    assert_eq!(deepest(&robot, &q), None, "the stop is clear");
    let mut further = q;
    further[2] += 2.0 * CONTACT_TOLERANCE / 0.9;
    assert!(deepest(&robot, &further).is_some(), "stopped within the tolerance of contact");
    assert!(q[1] == from[1] && q[0] == from[0], "only J3 moved");
}
}

both! {
fn a_link_drag_of_j3_stops_at_contact_and_a_move_out_is_made() {
    // Dragging link 3 from J3 −225° to −134° went 129 mm into the floor.
    let robot = Robot::puma560();
    let from = deg([0.0, -220.0, -225.0, 0.0, 0.0, 0.0]);
    let to = deg([0.0, -220.0, -134.0, 0.0, 0.0, 0.0]);
    let deep = deepest(&robot, &to).expect("the target is in contact");
    assert!(deep < -0.05, "{deep}");
    let m = robot.move_joints(&from, &to, &BodySizes::puma560()).unwrap();
    assert!(!m.reached && m.q[2] > from[2] && m.q[2] < to[2]);
    assert_eq!(deepest(&robot, &m.q), None);
    // The depth is how far in the rest of the drag would have gone: deep,
    // not the graze where it stopped.
    match m.stopped_by {
        Some(KinematicsError::Collision { distance, .. }) => assert!(distance < -0.01, "{distance}"),
        other => panic!("{other:?}"),
    }
    // From inside the floor (J3 −160°; the depth peaks at about −142°): a
    // step out of it is made whole, further in is not made.
    let inside = deg([0.0, -220.0, -160.0, 0.0, 0.0, 0.0]);
    let (mut out, mut deeper) = (inside, inside);
    out[2] -= 5.0 * DEG;
    deeper[2] += 5.0 * DEG;
    let depth = |q: &[f64; 6]| deepest(&robot, q).unwrap();
    assert!(depth(&out) > depth(&inside) && depth(&deeper) < depth(&inside));
    let back = robot.move_joints(&inside, &out, &BodySizes::puma560()).unwrap();
    assert!(back.reached && back.stopped_by.is_none() && back.q == out, "{back:?}");
    let worse = robot.move_joints(&inside, &deeper, &BodySizes::puma560()).unwrap();
    assert!(!worse.reached);
    assert!(matches!(worse.stopped_by, Some(KinematicsError::Collision { .. })));
    assert!((worse.q[2] - inside[2]).abs() < 0.01 * DEG, "it stays where it was: {:?}", worse.q);
}
}

both! {
fn bad_vectors_are_errors() {
    let robot = Robot::puma560();
    let q = [0.0; 6];
    assert!(matches!(robot.move_joints(&q[..5], &q, &BodySizes::puma560()), Err(KinematicsError::WrongLength { .. })));
    assert!(matches!(robot.move_joints(&q, &[f64::NAN; 6], &BodySizes::puma560()), Err(KinematicsError::NotFinite { .. })));
    // A million radians would be a walk of 10⁹ samples: beyond two turns is refused.
    assert!(matches!(robot.move_joints(&q, &[1e6; 6], &BodySizes::puma560()), Err(KinematicsError::OutOfRange { .. })));
    let same = robot.move_joints(&q, &q, &BodySizes::puma560()).unwrap();
    assert!(same.reached && same.q == q);
}
}

both! {
fn random_lines_by_the_pedestal_stop_where_a_fine_walk_first_meets_contact() {
    let robot = Robot::puma560();
    let lim = robot.qlim();
    let mut rng = Rng::new(16);
    let (mut stopped, mut reached) = (0, 0);
    const SAMPLES: usize = 3000;
    while stopped + reached < 200 {
        let from = near_pedestal(&mut rng, &lim);
        if deepest(&robot, &from).is_some() {
            continue;
        }
        let to = if rng.uniform(0.0, 1.0) < 0.5 {
            near_pedestal(&mut rng, &lim)
        } else {
            std::array::from_fn(|j| (from[j] + rng.uniform(-0.6, 0.6)).clamp(lim[j][0], lim[j][1]))
        };
        let m = robot.move_joints(&from, &to, &BodySizes::puma560()).unwrap();
        let first = (1..=SAMPLES)
            .map(|k| k as f64 / SAMPLES as f64)
            .find(|&s| deepest(&robot, &lerp(&from, &to, s)).is_some());
        let span = span_bound(&robot, &from, &to);
        assert_eq!(deepest(&robot, &m.q), None, "the end is clear: {from:?} → {to:?}");
        if m.reached {
            assert_eq!(first, None, "reached through a contact: {from:?} → {to:?}");
            assert_eq!(m.q, to);
            reached += 1;
            continue;
        }
        stopped += 1;
        assert!(matches!(m.stopped_by, Some(KinematicsError::Collision { .. })));
        let s = param(&from, &to, &m.q);
        assert!(m.q.iter().zip(lerp(&from, &to, s)).all(|(a, b)| (a - b).abs() < 1e-12), "on the line");
        match first {
            // Not past the first contact, and within the tolerance of it
            // (allowing the walk's own spacing).
            Some(s_first) => {
                assert!(s <= s_first, "{s} past the first contact {s_first}");
                assert!((s_first - s) * span <= CONTACT_TOLERANCE + span / SAMPLES as f64 + 1e-9, "{s} far before {s_first}");
            }
            // A graze between the walk's samples: it must be real.
            None => {
                let near = (1..=100).any(|k| {
                    let s2 = s + k as f64 * CONTACT_TOLERANCE / span / 50.0;
                    s2 <= 1.0 && deepest(&robot, &lerp(&from, &to, s2)).is_some()
                });
                assert!(near, "stopped with no contact near: {from:?} → {to:?} at {s}");
            }
        }
    }
    assert!(stopped > 30 && reached > 30, "{stopped} stopped, {reached} reached");
}
}
