//! The workspace: every pose inside the limits has its wrist centre inside,
//! points beyond the boundary are outside by how far they are, and the IK
//! agrees.

mod common;
use common::*;
use puma_kinematics::nalgebra::{Matrix3, Matrix4, Vector3};
use puma_kinematics::{rpy2tr, KinematicsError, Robot, RpyOrder, Workspace};

fn random_q(robot: &Robot, rng: &mut Rng) -> [f64; 6] {
    let lim = robot.qlim();
    std::array::from_fn(|i| rng.uniform(lim[i][0], lim[i][1]))
}

fn position(t: &Matrix4<f64>) -> Vector3<f64> {
    Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)])
}

fn with_tool(robot: &Robot) -> Robot {
    let mut model = robot.model();
    model.tool = [
        [0.0, 0.0, 1.0, 0.02],
        [0.0, 1.0, 0.0, -0.01],
        [-1.0, 0.0, 0.0, 0.12],
        [0.0, 0.0, 0.0, 1.0],
    ];
    Robot::new(model).unwrap()
}

both! {
fn table_1_has_an_outer_envelope_and_a_hole() {
    let ws = Robot::puma560().workspace().unwrap();
    assert_eq!(ws.loops().len(), 2, "{:?}", ws.loops().iter().map(Vec::len).collect::<Vec<_>>());
    let far = ws.loops()[0].iter().map(|p| p[0].hypot(p[1])).fold(0.0, f64::max);
    assert!((far - (0.4318f64).hypot(0.0) - (0.0203f64).hypot(0.4331)).abs() < 1e-9, "{far}");
    for l in ws.loops() {
        for p in l {
            let d = ws.distance_outside_plane(p[0], p[1]);
            assert!(d.abs() < 1e-9, "{p:?}: {d}");
        }
    }
    let [lo, hi] = ws.theta1_range();
    assert!((lo + 160f64.to_radians()).abs() < 1e-12 && (hi - 160f64.to_radians()).abs() < 1e-12);
    assert_eq!(ws.shoulder_offset(), 0.1491);
}
}

both! {
fn every_wrist_centre_within_the_limits_is_inside() {
    for robot in [Robot::puma560(), Robot::puma560_as_printed()] {
        let ws = robot.workspace().unwrap();
        let mut rng = Rng::new(10);
        let mut worst = f64::NEG_INFINITY;
        for _ in 0..5000 {
            let q = random_q(&robot, &mut rng);
            let d = ws.distance_outside(&position(&robot.fkine(&q).unwrap()));
            worst = worst.max(d);
        }
        assert!(worst <= 1e-9, "{}: {worst}", robot.name());
    }
}
}

both! {
fn with_a_tool_the_pose_is_checked_at_its_wrist_centre() {
    let robot = with_tool(&Robot::puma560());
    let ws: Workspace = robot.workspace().unwrap();
    let mut rng = Rng::new(11);
    for _ in 0..500 {
        let t = robot.fkine(&random_q(&robot, &mut rng)).unwrap();
        let d = ws.distance_outside_pose(&t);
        assert!(d <= 1e-9, "{d}");
        // The tool point minus the offset is the wrist centre (frame 4's origin).
        let r: Matrix3<f64> = t.fixed_view::<3, 3>(0, 0).into_owned();
        assert!(ws.tool_offset(&r).norm() > 0.1);
    }
}
}

both! {
fn points_a_centimetre_beyond_the_boundary_are_outside_by_a_centimetre() {
    let ws = Robot::puma560().workspace().unwrap();
    let (mut exact, mut total) = (0, 0);
    for l in ws.loops() {
        let n = l.len();
        for i in 0..n {
            let (a, p, b) = (l[(i + n - 1) % n], l[i], l[(i + 1) % n]);
            let (tx, tz) = (b[0] - a[0], b[1] - a[1]);
            let len = tx.hypot(tz);
            let normal = [tz / len, -tx / len];
            // Outwards: the side the region is not on.
            let probe = |s: f64| ws.distance_outside_plane(p[0] + s * 1e-4 * normal[0], p[1] + s * 1e-4 * normal[1]);
            let s = if probe(1.0) > probe(-1.0) { 1.0 } else { -1.0 };
            let d = ws.distance_outside_plane(p[0] + s * 0.01 * normal[0], p[1] + s * 0.01 * normal[1]);
            // A boundary point is in the region, so never more than 1 cm.
            assert!(d <= 0.01 + 1e-9, "{p:?}: {d}");
            total += 1;
            if (d - 0.01).abs() < 1e-6 {
                exact += 1;
            }
        }
    }
    // Away from the corners the nearest boundary point is the one we left.
    assert!(exact * 10 >= total * 9, "{exact} of {total}");

    // In space: radially beyond the stretched arm's sphere.
    let robot = Robot::puma560();
    let mut rng = Rng::new(12);
    for _ in 0..200 {
        let mut q = random_q(&robot, &mut rng);
        q[1] = rng.uniform(-200f64.to_radians(), 30f64.to_radians());
        q[2] = -(0.4331f64).atan2(-0.0203); // elbow stretched
        let p = position(&robot.fkine(&q).unwrap());
        let beyond = p * ((p.norm() + 0.01) / p.norm());
        let d = ws.distance_outside(&beyond);
        assert!((d - 0.01).abs() < 1e-6, "{q:?}: {d}");
        assert!(ws.distance_outside(&p) <= 1e-9);
    }
}
}

both! {
fn the_ik_agrees_outside_and_well_inside() {
    let robot = Robot::puma560();
    let ws = robot.workspace().unwrap();
    let mut rng = Rng::new(13);
    let orientations: Vec<Matrix4<f64>> = (0..40)
        .map(|_| {
            rpy2tr(
                [rng.uniform(-3.1, 3.1), rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1)],
                RpyOrder::Zyx,
            )
        })
        .collect();
    let (mut outside, mut inside) = (0, 0);
    while outside < 300 || inside < 300 {
        let p = Vector3::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        let d = ws.distance_outside(&p);
        if d > 1e-3 && outside < 300 {
            outside += 1;
            for r in &orientations {
                let mut t = *r;
                t.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
                match robot.ikine(&t, &[0.0; 6]) {
                    Err(KinematicsError::Unreachable { .. }) => {}
                    Ok(solutions) => assert!(
                        solutions.iter().all(|s| !s.within_limits),
                        "{p:?} outside by {d} has {:?}",
                        solutions[0]
                    ),
                    Err(e) => panic!("{e:?}"),
                }
            }
            // Beyond the stretched arm the IK says Unreachable.
            if p.norm() > 0.8649f64.hypot(0.1491) + 1e-6 {
                let mut t = Matrix4::identity();
                t.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
                assert!(matches!(robot.ikine(&t, &[0.0; 6]), Err(KinematicsError::Unreachable { .. })));
            }
        } else if d < -0.01 && inside < 300 {
            inside += 1;
            let ok = orientations.iter().any(|r| {
                let mut t = *r;
                t.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
                robot.ikine(&t, &[0.0; 6]).is_ok_and(|s| s[0].within_limits)
            });
            assert!(ok, "{p:?} inside by {d} has no solution within the limits");
        }
    }
}
}
