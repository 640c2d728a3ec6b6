//! Test helpers: real PUMA560 poses (from the kinematics crate, a dev-dependency only), a
//! camera, and queries on display lists.

#![allow(dead_code)]

use nalgebra::Vector3;
use puma_view::{ArmPose, Camera, DisplayList, Part, Primitive, ScreenPoint};

/// ⁰T₁ … ⁰T₆ of the paper's PUMA560 for joint angles `q`, from the kinematics crate.
pub fn puma_pose(q: [f64; 6]) -> ArmPose {
    let frames = puma_kinematics::Robot::puma560()
        .link_frames(&q)
        .expect("six finite angles");
    ArmPose::from_frames(frames)
}

pub fn q_a() -> [f64; 6] {
    [0.0; 6]
}

pub fn q_b() -> [f64; 6] {
    [
        core::f64::consts::FRAC_PI_2,
        0.0,
        -core::f64::consts::FRAC_PI_2,
        0.0,
        0.0,
        0.0,
    ]
}

pub fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
    Vector3::new(x, y, z)
}

/// All screen points of a primitive.
pub fn points(p: &Primitive) -> Vec<ScreenPoint> {
    match p {
        Primitive::Polygon { points, .. } | Primitive::Polyline { points, .. } => points.clone(),
        Primitive::Line { from, to, .. } => vec![*from, *to],
        Primitive::Circle { center, .. } => vec![*center],
        Primitive::Text { at, .. } => vec![*at],
    }
}

pub fn count_polygons(list: &DisplayList, pred: impl Fn(Part) -> bool) -> usize {
    list.items
        .iter()
        .filter(|it| pred(it.part) && matches!(it.primitive, Primitive::Polygon { .. }))
        .count()
}

pub fn camera() -> Camera {
    Camera::new(800.0, 600.0, 1.0)
}

/// What the wasm adapter's `setPose` tells the view about `q` (its `arm_status`, repeated here
/// from the same kinematics calls): limit margins, each body's nearest contact, singularities.
pub fn puma_status(q: [f64; 6]) -> puma_view::ArmStatus {
    use puma_kinematics::{Body, BodySizes, Robot, Singularities};
    use puma_view::{ArmStatus, SingularityDistance, SingularityStatus};
    let robot = Robot::puma560();
    let mut status = ArmStatus {
        limit_margins: Some(robot.limit_margins(&q).to_vec()),
        ..ArmStatus::default()
    };
    let index = |b: Body| match b {
        Body::Floor => None,
        Body::Pedestal => Some(0),
        Body::Link(k) => Some(usize::from(k)),
    };
    for c in robot.self_collisions(&q, &BodySizes::puma560()).unwrap() {
        status.add_contact(index(c.a), index(c.b), c.distance);
    }
    let s = robot
        .singularities(&q)
        .unwrap()
        .expect("the PUMA560's singularities");
    let d = |value, near| SingularityDistance { value, near };
    status.singularities = Some(SingularityStatus {
        wrist: d(s.wrist, Singularities::WRIST_NEAR),
        elbow: d(s.elbow, Singularities::ELBOW_NEAR),
        shoulder: d(s.shoulder, Singularities::SHOULDER_NEAR),
    });
    status
}

/// The PUMA560's joint limits, rad.
pub fn puma_limits() -> [[f64; 2]; 6] {
    let lim = puma_kinematics::Robot::puma560().qlim();
    core::array::from_fn(|i| lim[i])
}
