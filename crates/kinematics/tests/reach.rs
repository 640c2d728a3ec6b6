//! The sampled reach envelope (`Robot::reach_envelope`), every arm's workspace: the tool point
//! at random joint vectors inside the limits (not the envelope's own Halton samples) is inside
//! it to the sampling's resolution for all 24 bundled arms; points well beyond the reach are
//! outside by about the difference; and for the paper's PUMA it agrees with the exact
//! workspace (`Robot::workspace`) on points away from that one's boundary.

mod common;
use common::*;
use puma_kinematics::nalgebra::Vector3;
use puma_kinematics::{bundled_models, ReachEnvelope, Robot};

fn random_q(robot: &Robot, rng: &mut Rng) -> Vec<f64> {
    robot
        .qlim()
        .iter()
        .map(|&[lo, hi]| rng.uniform(lo, hi))
        .collect()
}

fn tool_point(robot: &Robot, q: &[f64]) -> Vector3<f64> {
    let t = robot.fkine(q).unwrap();
    Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)])
}

#[test]
fn every_arms_own_poses_are_inside_its_envelope_to_the_sampling_resolution() {
    let mut rng = Rng::new(17);
    for name in bundled_models() {
        let robot = Robot::bundled(name).unwrap();
        let env = robot.reach_envelope();
        assert_eq!(env.samples(), ReachEnvelope::SAMPLES, "{name}");
        assert!(env.reach() > 0.0 && env.reach().is_finite(), "{name}");
        assert!(env.profile().len() >= 2, "{name}");
        let mut worst = f64::NEG_INFINITY;
        let mut over = 0;
        for _ in 0..1000 {
            let d = env.distance_outside(&tool_point(&robot, &random_q(&robot, &mut rng)));
            worst = worst.max(d / env.reach());
            if d > 0.01 * env.reach() {
                over += 1;
            }
        }
        // 20,000 samples spread over a 10- or 12-joint snake (Hyper3d, Coil) leave the most out:
        // up to 0.6 % of its poses more than 1 % of the reach outside, none more than 5.3 %.
        assert!(
            over <= 10,
            "{name}: {over} of 1000 poses more than 1 % of the reach outside"
        );
        assert!(worst <= 0.06, "{name}: a pose {worst} of the reach outside");
    }
}

#[test]
fn a_point_beyond_the_reach_is_outside_by_about_the_difference() {
    for name in bundled_models() {
        let robot = Robot::bundled(name).unwrap();
        let env = robot.reach_envelope();
        let base = robot.base();
        for dir in [
            Vector3::x(),
            Vector3::y(),
            Vector3::z(),
            -Vector3::z(),
            Vector3::new(1.0, 1.0, 1.0).normalize(),
        ] {
            let p =
                Vector3::new(base[(0, 3)], base[(1, 3)], base[(2, 3)]) + 3.0 * env.reach() * dir;
            let d = env.distance_outside(&p);
            // Every profile point is within the reach of the base: the triangle inequality.
            assert!(
                d >= 2.0 * env.reach() - 1e-9 && d <= 4.0 * env.reach() + 1e-9,
                "{name}: {d} for reach {}",
                env.reach()
            );
        }
    }
}

#[test]
fn the_same_arm_gives_the_same_envelope() {
    let ur5 = Robot::bundled("ur5").unwrap();
    assert_eq!(ur5.reach_envelope(), ur5.reach_envelope());
}

#[test]
fn for_the_papers_puma_it_agrees_with_the_exact_workspace() {
    let robot = Robot::puma560();
    let exact = robot.workspace().unwrap();
    let env = robot.reach_envelope();
    let mut rng = Rng::new(5);
    let (mut agree, mut total) = (0, 0);
    for _ in 0..4000 {
        // Inside joint 1's ±160°, whose gap the sampled distance does not count.
        let (r, z, a) = (
            rng.uniform(0.0, 1.1),
            rng.uniform(-1.1, 1.1),
            rng.uniform(-2.4, 2.4),
        );
        let p = Vector3::new(r * a.cos(), r * a.sin(), z);
        let de = exact.distance_outside(&p);
        if de.abs() < 0.03 {
            continue;
        }
        total += 1;
        let ds = env.distance_outside(&p);
        if (de > 0.0) == (ds > 0.0) {
            agree += 1;
        }
    }
    // Within 3 cm of the exact boundary either answer is within the sampling's resolution.
    assert!(total > 3000, "{total} points away from the boundary");
    assert_eq!(
        agree, total,
        "inside/outside agree for every point away from the boundary"
    );
    // Joint 1 turns ±160°, but the arm reaches back over its shoulder: every azimuth.
    assert_eq!(
        env.azimuth_range(),
        [-std::f64::consts::PI, std::f64::consts::PI]
    );
    let [lo, hi] = Robot::bundled("planar2")
        .unwrap()
        .reach_envelope()
        .azimuth_range();
    assert_eq!(
        [lo, hi],
        [-std::f64::consts::PI, std::f64::consts::PI],
        "a planar arm about z all the way round"
    );
}
