//! Self-collision: the capsules the view draws, the pairs that can meet, and
//! the poses the issue names.

mod common;
use common::*;
use puma_kinematics::{Body, BodySizes, Robot};

both! {
fn lower_limits_bring_the_forearm_against_the_pedestal() {
    let robot = Robot::puma560();
    let lower: Vec<f64> = robot.qlim().iter().map(|l| l[0]).collect();
    let contacts = robot.self_collisions(&lower, &BodySizes::default()).unwrap();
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
        let contacts = robot.self_collisions(&q, &BodySizes::default()).unwrap();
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
    let wide = BodySizes { clearance: 100.0, ..BodySizes::default() };
    let delta = 0.01;
    let thin = BodySizes {
        link_radius: wide.link_radius.map(|r| r - delta),
        hub_radius: wide.hub_radius.map(|r| r - delta),
        pedestal_radius: wide.pedestal_radius - delta,
        ..wide
    };
    let mut rng = Rng::new(91);
    for _ in 0..200 {
        let lim = robot.qlim();
        let q: [f64; 6] = std::array::from_fn(|i| rng.uniform(lim[i][0], lim[i][1]));
        let a = robot.self_collisions(&q, &wide).unwrap();
        let b = robot.self_collisions(&q, &thin).unwrap();
        assert_eq!(a.len(), 16, "every pair listed");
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
    assert_eq!(robot.self_collisions(&[0.0; 5], &BodySizes::default()).unwrap_err().kind(), "WrongLength");
    assert_eq!(
        robot.self_collisions(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0], &BodySizes::default()).unwrap_err().kind(),
        "NotFinite"
    );
    assert_eq!(Body::Link(3).name(), "link3");
    assert_eq!(Body::Pedestal.name(), "pedestal");
}
}
