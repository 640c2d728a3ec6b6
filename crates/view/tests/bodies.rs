//! The bodies the view draws and the ones the collision check measures are one definition: the
//! kinematics crate's `BodySizes`. Without `SceneOptions::bodies` the view draws the PUMA560's
//! from its own defaults, which must be `BodySizes::puma560()` to the last bit; with them it
//! draws any arm's, as `Robot::body_sizes` derives them.

mod common;

use common::{camera, puma_pose, puma_status, q_a, q_b};
use puma_kinematics::{BodySizes, DhConvention, IkSolver, Robot};
use puma_view::{
    ArmPose, BodyShapes, DisplayList, FrameConvention, GhostArm, GhostStyle, Part, Pointer, Reach,
    Scene, SceneOptions, ViewState,
};

/// What the wasm adapter's `Viewer` tells the view about `robot`'s bodies.
fn shapes_of(sizes: &BodySizes) -> BodyShapes {
    BodyShapes {
        link_radius: sizes.link_radius.to_vec(),
        hub_radius: sizes.hub_radius.to_vec(),
        hub_length: sizes.hub_length.to_vec(),
        pedestal_radius: sizes.pedestal_radius,
        floor_z: sizes.floor_z,
    }
}

fn puma_bodies() -> SceneOptions {
    SceneOptions {
        bodies: Some(shapes_of(&BodySizes::puma560())),
        ..SceneOptions::default()
    }
}

/// Poses of the paper's PUMA560: the zero pose, qB, one with the wrist flexed, and one with
/// the wrist down into the pedestal (in contact, so the contact tints and outlines are drawn).
fn puma_poses() -> [[f64; 6]; 4] {
    let deg = |q: [f64; 6]| q.map(f64::to_radians);
    [
        q_a(),
        q_b(),
        [0.4, -0.7, 0.3, 0.8, 1.1, -0.5],
        deg([-150.0, 30.0, 25.0, 0.0, -70.0, 0.0]),
    ]
}

/// `a == b`, or a panic naming the first item that differs (not two whole lists).
fn assert_same(a: &DisplayList, b: &DisplayList, what: &str) {
    if a == b {
        return;
    }
    let first = a.items.iter().zip(&b.items).position(|(x, y)| x != y);
    match first {
        Some(i) => panic!(
            "{what}: item {i} differs:\n{:?}\n{:?}",
            a.items[i], b.items[i]
        ),
        None => panic!(
            "{what}: {} items vs {} (or the lists' sizes differ)",
            a.items.len(),
            b.items.len()
        ),
    }
}

#[test]
fn the_views_defaults_are_the_puma560s_bodies() {
    let puma = BodySizes::puma560();
    let drawn = SceneOptions::default().body_shapes(6);
    for j in 0..6 {
        let k = j + 1;
        assert_eq!(
            drawn.hub_radius[j], puma.hub_radius[j],
            "hub radius, joint {k}"
        );
        assert_eq!(
            drawn.hub_length[j], puma.hub_length[j],
            "hub length, joint {k}"
        );
        assert_eq!(
            drawn.link_radius[j], puma.link_radius[j],
            "link radius, body {k}"
        );
    }
    assert_eq!(
        drawn.pedestal_radius, puma.pedestal_radius,
        "pedestal radius"
    );
    assert_eq!(drawn.floor_z, puma.floor_z, "floor height");
    assert_eq!(drawn, shapes_of(&puma));
    assert_eq!(SceneOptions::default().contact_clearance, puma.clearance);
    // and the sizes given are the sizes drawn
    assert_eq!(puma_bodies().body_shapes(6), drawn);
    // the Table 1 PUMA is the closed-form arm whose bodies these are
    let robot = Robot::puma560();
    assert_eq!(robot.ik_solver(), IkSolver::ClosedForm);
    assert_eq!(*robot.body_sizes(), puma);
}

#[test]
fn the_puma_is_drawn_the_same_from_its_bodies_as_from_the_defaults() {
    let ghosts: Vec<GhostArm> = [q_b(), [0.5, -1.0, -0.8, 0.0, 0.5, 0.0]]
        .into_iter()
        .enumerate()
        .map(|(i, q)| GhostArm {
            pose: puma_pose(q),
            style: GhostStyle::Solution,
            highlight: i == 1,
        })
        .collect();
    let robot = Robot::puma560();
    let mut contacts = 0;
    for q in puma_poses() {
        contacts += robot.self_collisions(&q, robot.body_sizes()).unwrap().len();
        let pose = puma_pose(q);
        for extra in [false, true] {
            let mut defaults = SceneOptions {
                status: puma_status(q),
                ..SceneOptions::default()
            };
            if extra {
                defaults.show_joint_axes = true;
                defaults.show_link_triads = true;
                defaults.ghost_arms = ghosts.clone();
            }
            let bodies = SceneOptions {
                bodies: puma_bodies().bodies,
                ..defaults.clone()
            };
            let a = Scene::build(&pose, &camera(), &defaults, &[]);
            let b = Scene::build(&pose, &camera(), &bodies, &[]);
            assert!(a.parts(Part::is_arm).count() > 20, "the arm is drawn");
            assert_same(&a, &b, &format!("q = {q:?}, extras {extra}"));

            // the same framing, the same grab targets
            let ra = Reach::of_pose(&pose, &defaults).unwrap();
            let rb = Reach::of_pose(&pose, &bodies).unwrap();
            assert_eq!(ra.radius, rb.radius);
            assert_eq!(
                (ra.center, ra.floor_z, ra.foot_radius),
                (rb.center, rb.floor_z, rb.foot_radius)
            );
            // auto-framed, as the page shows it: the same camera, the same drawing
            let mut states = [defaults, bodies].map(|options| {
                let mut s = ViewState::new(344.0, 466.0, 2.0);
                s.set_options(options);
                s.set_pose(pose.clone());
                s
            });
            assert_eq!(states[0].camera(), states[1].camera());
            assert_eq!(states[0].arm_bounds(), states[1].arm_bounds());
            let lists = [states[0].build(), states[1].build()];
            assert_same(&lists[0], &lists[1], &format!("framed, q = {q:?}"));
            for i in 0..35 {
                for j in 0..30 {
                    let (x, y) = (10.0 * f64::from(i) + 3.0, 16.0 * f64::from(j) + 7.0);
                    for pointer in [Pointer::Mouse, Pointer::Touch] {
                        assert_eq!(
                            states[0].grab_at_with(x, y, pointer),
                            states[1].grab_at_with(x, y, pointer),
                            "q = {q:?}, ({x}, {y}) {pointer:?}"
                        );
                    }
                }
            }
        }
    }
    assert!(
        contacts > 0,
        "one of the poses is in contact (its tints are compared)"
    );
}

/// The bundled UR5 (standard DH, numeric IK): its bodies derived from its DH segments.
fn ur5() -> Robot {
    let robot = Robot::bundled("ur5").unwrap();
    assert_eq!(robot.ik_solver(), IkSolver::Numeric);
    assert_eq!(robot.convention(), DhConvention::Standard);
    robot
}

fn pose_of(robot: &Robot, q: &[f64]) -> ArmPose {
    ArmPose {
        base: *robot.base(),
        frames: robot.link_frames(q).unwrap(),
        convention: match robot.convention() {
            DhConvention::Modified => FrameConvention::Modified,
            DhConvention::Standard => FrameConvention::Standard,
        },
        sliding: 0,
    }
}

/// `shapes` with every radius `k` times thicker.
fn thicker(shapes: &BodyShapes, k: f64) -> BodyShapes {
    let times = |v: &[f64]| v.iter().map(|r| k * r).collect();
    BodyShapes {
        link_radius: times(&shapes.link_radius),
        hub_radius: times(&shapes.hub_radius),
        pedestal_radius: k * shapes.pedestal_radius,
        ..shapes.clone()
    }
}

/// The arm's bounding box drawn through one fixed camera, CSS px.
fn bounds(pose: &ArmPose, options: SceneOptions) -> puma_view::Rect {
    let mut s = ViewState::new(800.0, 600.0, 1.0);
    s.set_options(options);
    s.set_pose(pose.clone());
    *s.camera_mut() = camera();
    s.arm_bounds().unwrap()
}

#[test]
fn another_arm_is_drawn_with_its_derived_bodies() {
    let robot = ur5();
    let sizes = *robot.body_sizes();
    assert_ne!(sizes, BodySizes::puma560(), "derived, not the PUMA's");
    let shapes = shapes_of(&sizes);
    let options = SceneOptions {
        bodies: Some(shapes.clone()),
        ..SceneOptions::default()
    };
    assert_eq!(options.body_shapes(robot.dof()), shapes);
    assert_eq!(options.drawn_floor_z(), sizes.floor_z);
    for q in [[0.0; 6], [0.3, -1.2, 1.4, -0.6, 1.1, 0.2]] {
        let pose = pose_of(&robot, &q);
        let drawn = bounds(&pose, options.clone());
        // every radius twice as thick: the arm is drawn wider and taller, its frames unchanged
        let thick = bounds(
            &pose,
            SceneOptions {
                bodies: Some(thicker(&shapes, 2.0)),
                ..options.clone()
            },
        );
        assert!(thick.width > drawn.width + 2.0, "{thick:?} vs {drawn:?}");
        assert!(thick.height > drawn.height + 2.0, "{thick:?} vs {drawn:?}");
        // and not the PUMA's sizes either: the UR5's are thinner
        let puma = bounds(&pose, SceneOptions::default());
        assert!(puma.width > drawn.width + 1.0, "{puma:?} vs {drawn:?}");
        let list = Scene::build(&pose, &camera(), &options, &[]);
        assert_ne!(
            list,
            Scene::build(&pose, &camera(), &SceneOptions::default(), &[])
        );
        // every joint's hub and every link drawn
        for k in 1..=6u8 {
            assert!(list.count(Part::Joint(k)) > 0, "joint {k}");
        }
        for i in 0..6u8 {
            assert!(list.count(Part::Link(i)) > 0, "link from frame {i}");
        }
    }
}

#[test]
fn the_floor_is_drawn_where_the_bodies_put_it() {
    let robot = ur5();
    let shapes = shapes_of(robot.body_sizes());
    let pose = pose_of(&robot, &[0.0; 6]);
    let floor_at = |z: f64| {
        let options = SceneOptions {
            bodies: Some(BodyShapes {
                floor_z: z,
                ..shapes.clone()
            }),
            // ignored when the bodies are set
            floor_z: 5.0,
            ..SceneOptions::default()
        };
        let list = Scene::build(&pose, &camera(), &options, &[]);
        list.bounds(|p| p == Part::Floor).unwrap()
    };
    let (low, high) = (floor_at(shapes.floor_z - 0.2), floor_at(shapes.floor_z));
    // seen from above, a lower floor square is further away: smaller, lower on the screen
    assert!(low.width < high.width - 1.0, "{low:?} vs {high:?}");
    assert!(
        low.y + low.height > high.y + high.height,
        "{low:?} vs {high:?}"
    );
}
