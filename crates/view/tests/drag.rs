//! Dragging the arm: what a press grabs, and that each drag step moves what was grabbed with
//! the pointer — the tool origin under the pointer, a handle along its axis, a ring or a link
//! turning by the angle the pointer turned.

mod common;

use common::{puma_pose, v};
use nalgebra::{Rotation3, Unit, Vector3};
use puma_view::{DragStep, Grab, Part, ViewState, RING_SCALE};

/// A pose clear of singularities with the tool frame in plain view.
const Q: [f64; 6] = [0.35, -0.7, -0.7, 0.2, 0.5, 0.3];

fn state(dpr: f64) -> ViewState {
    let mut s = ViewState::new(800.0, 600.0, dpr);
    s.set_pose(puma_pose(Q));
    s
}

/// World point → CSS px.
fn css(s: &ViewState, p: &Vector3<f64>) -> (f64, f64) {
    let (x, y, _) = s.camera().view().project(p).expect("in front");
    let dpr = s.camera().dpr();
    (x / dpr, y / dpr)
}

fn tool(s: &ViewState) -> (Vector3<f64>, [Vector3<f64>; 3]) {
    let m = s.pose().world(6);
    let o = v(m[(0, 3)], m[(1, 3)], m[(2, 3)]);
    (
        o,
        core::array::from_fn(|c| v(m[(0, c)], m[(1, c)], m[(2, c)])),
    )
}

#[test]
fn a_press_grabs_the_handle_ring_tool_or_link_under_it_and_nothing_on_empty_space() {
    for dpr in [1.0, 2.0] {
        let s = state(dpr);
        let (o, axes) = tool(&s);
        let len = s.options().triad_length;
        assert_eq!(s.grab_at(css(&s, &o).0, css(&s, &o).1), Some(Grab::Tool));
        for (c, a) in axes.iter().enumerate() {
            let handle = css(&s, &(o + a * (0.85 * len)));
            assert_eq!(
                s.grab_at(handle.0, handle.1),
                Some(Grab::Axis(c as u8)),
                "axis {c}"
            );
        }
        // a point of each ring, away from the handles: along the sum of the other two axes
        for (c, a) in axes.iter().enumerate() {
            let (b, d) = (axes[(c + 1) % 3], axes[(c + 2) % 3]);
            let on = o + (b - d).normalize() * (len * RING_SCALE);
            assert!((on - o).dot(a).abs() < 1e-12);
            let p = css(&s, &on);
            assert_eq!(s.grab_at(p.0, p.1), Some(Grab::Ring(c as u8)), "ring {c}");
        }
        // the middle of the upper arm (the link leaving frame 2) turns joint 2
        let mid = (s.pose().origin(2) + s.pose().origin(3)) * 0.5;
        let p = css(&s, &mid);
        assert_eq!(s.grab_at(p.0, p.1), Some(Grab::Link(2)));
        // the pedestal and empty space grab nothing
        let foot = css(&s, &v(0.0, 0.0, -0.5));
        assert_eq!(s.grab_at(foot.0, foot.1), None);
        assert_eq!(s.grab_at(3.0, 3.0), None);
        assert_eq!(s.grab_at(f64::NAN, 3.0), None);
    }
}

#[test]
fn dragging_the_tool_keeps_its_origin_under_the_pointer() {
    let s = state(2.0);
    let (o, _) = tool(&s);
    let from = css(&s, &o);
    for (dx, dy) in [(12.0, 0.0), (0.0, -7.5), (-20.0, 15.0)] {
        let to = (from.0 + dx, from.1 + dy);
        let Some(DragStep::Translate(d)) = s.drag_step(Grab::Tool, from, to) else {
            panic!("a translation")
        };
        let moved = css(&s, &(o + d));
        assert!(
            (moved.0 - to.0).abs() < 1e-6 && (moved.1 - to.1).abs() < 1e-6,
            "{moved:?} vs {to:?}"
        );
        assert!(
            d.dot(&s.camera().view().forward).abs() < 1e-12,
            "in the plane facing the camera"
        );
    }
    assert_eq!(s.drag_step(Grab::Tool, from, from), None);
}

#[test]
fn dragging_a_handle_moves_the_tool_along_its_axis_with_the_pointer() {
    let s = state(1.0);
    let (o, axes) = tool(&s);
    let len = s.options().triad_length;
    for (c, a) in axes.iter().enumerate() {
        let (p0, p1) = (css(&s, &o), css(&s, &(o + a * len)));
        let (sx, sy) = (p1.0 - p0.0, p1.1 - p0.1);
        let n = (sx * sx + sy * sy).sqrt();
        // 10 px along the drawn axis, plus 6 px across it (ignored)
        let from = css(&s, &(o + a * (0.8 * len)));
        let to = (
            from.0 + 10.0 * sx / n - 6.0 * sy / n,
            from.1 + 10.0 * sy / n + 6.0 * sx / n,
        );
        let Some(DragStep::Translate(d)) = s.drag_step(Grab::Axis(c as u8), from, to) else {
            panic!("a translation")
        };
        assert!(
            d.cross(a).norm() < 1e-12 * d.norm().max(1.0),
            "along axis {c}"
        );
        assert!((d.norm() - 10.0 / n * len).abs() < 1e-12, "{}", d.norm());
    }
}

#[test]
fn dragging_a_ring_or_a_link_turns_by_the_angle_the_pointer_turned() {
    let s = state(1.0);
    let (o, axes) = tool(&s);
    let centre = css(&s, &o);
    let forward = s.camera().view().forward;
    for (c, a) in axes.iter().enumerate() {
        // 30 px from the centre, turned 10° anticlockwise on the screen (y down)
        let t = 10f64.to_radians();
        let from = (centre.0 + 30.0, centre.1);
        let to = (centre.0 + 30.0 * t.cos(), centre.1 - 30.0 * t.sin());
        let Some(DragStep::Rotate(r)) = s.drag_step(Grab::Ring(c as u8), from, to) else {
            panic!("a rotation")
        };
        assert!(r.cross(a).norm() < 1e-12, "about axis {c}");
        let want = if a.dot(&forward) <= 0.0 { t } else { -t };
        assert!((r.dot(a) - want).abs() < 1e-12, "{} vs {want}", r.dot(a));
        // the turn is the one seen: a point on the ring moves anticlockwise on the screen too
        let (b, _) = (axes[(c + 1) % 3], ());
        let p = o + b * 0.05;
        let turned = o + Rotation3::from_axis_angle(&Unit::new_normalize(*a), r.dot(a)) * (p - o);
        let (p0, p1) = (css(&s, &p), css(&s, &turned));
        let cross = (p0.0 - centre.0) * -(p1.1 - centre.1) - -(p0.1 - centre.1) * (p1.0 - centre.0);
        assert!(cross >= -1e-9, "axis {c}: turns the way the pointer did");
    }
    for k in 1..=5u8 {
        let centre = css(&s, &s.pose().origin(usize::from(k)));
        let from = (centre.0 + 40.0, centre.1 + 5.0);
        let to = (centre.0 + 38.0, centre.1 - 12.0);
        match s.drag_step(Grab::Link(k), from, to) {
            Some(DragStep::Joint { joint, angle }) => {
                assert_eq!(joint, k);
                assert!(angle.abs() > 0.1 && angle.abs() < 1.0, "{angle}");
            }
            other => panic!("joint {k}: {other:?}"),
        }
    }
}

#[test]
fn the_rings_are_drawn_with_the_tool_frame_and_can_be_hidden() {
    let mut s = state(1.0);
    let count = |s: &mut ViewState| {
        s.build()
            .items
            .iter()
            .filter(|it| matches!(it.part, Part::DragRing(_)))
            .count()
    };
    assert_eq!(count(&mut s), 3);
    let mut o = s.options().clone();
    o.show_drag_rings = false;
    s.set_options(o);
    assert_eq!(count(&mut s), 0);
    assert_eq!(s.grab_at(-5.0, -5.0), None);
}

#[test]
fn a_drag_to_or_from_a_huge_point_asks_for_nothing_and_every_step_is_finite() {
    // dragStep('axis', 0, 200, 150, 1e308, 1e308) once gave d = [NaN, NaN, NaN].
    let s = state(1.0);
    let grabs = [
        Grab::Tool,
        Grab::Axis(0),
        Grab::Axis(1),
        Grab::Axis(2),
        Grab::Ring(0),
        Grab::Link(3),
    ];
    for g in grabs {
        for h in [
            1e308,
            -1e308,
            f64::MAX,
            1.0e6 + 1.0,
            f64::INFINITY,
            f64::NAN,
        ] {
            assert_eq!(s.drag_step(g, (200.0, 150.0), (h, h)), None, "{g:?} to {h}");
            assert_eq!(
                s.drag_step(g, (h, 0.0), (200.0, 150.0)),
                None,
                "{g:?} from {h}"
            );
        }
        // Up to the limit, a step is finite.
        for h in [1e6, -1e6, 1e5, 123.0] {
            let step = s.drag_step(g, (200.0, 150.0), (h, -h));
            let finite = match step {
                None => true,
                Some(DragStep::Translate(d) | DragStep::Rotate(d)) => {
                    d.iter().all(|x| x.is_finite())
                }
                Some(DragStep::Joint { angle, .. }) => angle.is_finite(),
            };
            assert!(finite, "{g:?} to {h}: {step:?}");
        }
    }
}

/// The UR5 (standard DH, where joint k turns about frame k − 1's z) at a pose in plain view.
fn ur5_state() -> (ViewState, puma_kinematics::Robot, Vec<f64>) {
    let robot = puma_kinematics::Robot::bundled("ur5").unwrap();
    let q = vec![0.3, -1.0, 1.2, -0.6, 0.8, 0.4];
    let mut s = ViewState::new(800.0, 600.0, 1.0);
    s.set_pose(puma_view::ArmPose {
        base: *robot.base(),
        frames: robot.link_frames(&q).unwrap(),
        convention: puma_view::FrameConvention::Standard,
        sliding: 0,
    });
    (s, robot, q)
}

#[test]
fn a_joints_axis_in_the_view_is_the_one_the_kinematics_turns_it_about_in_either_convention() {
    // jacob0's angular rows of a revolute joint are its axis in the world; its linear rows are
    // that axis × (tool − a point on it).
    for name in ["puma560", "ur5", "panda", "stanford", "irb140"] {
        let robot = puma_kinematics::Robot::bundled(name).unwrap();
        let q: Vec<f64> = robot
            .qlim()
            .iter()
            .map(|l| 0.3 * l[0] + 0.7 * l[1])
            .collect();
        let pose = puma_view::ArmPose {
            base: *robot.base(),
            frames: robot.link_frames(&q).unwrap(),
            convention: match robot.convention() {
                puma_kinematics::DhConvention::Modified => puma_view::FrameConvention::Modified,
                puma_kinematics::DhConvention::Standard => puma_view::FrameConvention::Standard,
            },
            sliding: 0,
        };
        let j = robot.jacob0(&q).unwrap();
        let t = robot.fkine(&q).unwrap();
        let tool = v(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
        for (k, link) in robot.chain().model().links.iter().enumerate() {
            if link.kind != puma_kinematics::JointKind::Revolute {
                continue;
            }
            let f = pose.joint_frame(k + 1);
            let (o, z) = (
                v(f[(0, 3)], f[(1, 3)], f[(2, 3)]),
                v(f[(0, 2)], f[(1, 2)], f[(2, 2)]),
            );
            let s = if link.flip { -1.0 } else { 1.0 };
            let angular = v(j[(3, k)], j[(4, k)], j[(5, k)]);
            let linear = v(j[(0, k)], j[(1, k)], j[(2, k)]);
            assert!(
                (angular - z * s).norm() < 1e-12,
                "{name} joint {}: axis",
                k + 1
            );
            assert!(
                (linear - (z * s).cross(&(tool - o))).norm() < 1e-12,
                "{name} joint {}: a point on the axis",
                k + 1
            );
        }
    }
}

#[test]
fn dragging_a_standard_dh_arms_link_turns_it_about_its_own_joints_axis() {
    let (s, _, _) = ur5_state();
    let forward = s.camera().view().forward;
    let t = 10f64.to_radians();
    for k in 1..=5u8 {
        let f = s.pose().joint_frame(usize::from(k));
        let (o, z) = (
            v(f[(0, 3)], f[(1, 3)], f[(2, 3)]),
            v(f[(0, 2)], f[(1, 2)], f[(2, 2)]),
        );
        let c = css(&s, &o);
        // 40 px from where joint k's axis is drawn, turned 10° anticlockwise on the screen
        let from = (c.0 + 40.0, c.1);
        let to = (c.0 + 40.0 * t.cos(), c.1 - 40.0 * t.sin());
        let Some(DragStep::Joint { joint, angle }) = s.drag_step(Grab::Link(k), from, to) else {
            panic!("joint {k}")
        };
        assert_eq!(joint, k);
        let want = if z.dot(&forward) <= 0.0 { t } else { -t };
        assert!((angle - want).abs() < 1e-12, "joint {k}: {angle} vs {want}");
    }
}

#[test]
fn dragging_a_sliding_joints_link_moves_it_along_its_axis_with_the_pointer() {
    // The Stanford arm: joint 3 slides (standard DH: along frame 2's z).
    let robot = puma_kinematics::Robot::bundled("stanford").unwrap();
    let q = vec![0.3, 0.8, 0.6, 0.2, 0.5, 0.1];
    let mut s = ViewState::new(800.0, 600.0, 1.0);
    s.set_pose(puma_view::ArmPose {
        base: *robot.base(),
        frames: robot.link_frames(&q).unwrap(),
        convention: puma_view::FrameConvention::Standard,
        sliding: 1 << 2,
    });
    let f = s.pose().joint_frame(3);
    let (o, a) = (
        v(f[(0, 3)], f[(1, 3)], f[(2, 3)]),
        v(f[(0, 2)], f[(1, 2)], f[(2, 2)]),
    );
    let len = s.options().triad_length;
    let (p0, p1) = (css(&s, &o), css(&s, &(o + a * len)));
    let (sx, sy) = (p1.0 - p0.0, p1.1 - p0.1);
    let n = sx.hypot(sy);
    // 12 px along the drawn axis (and 5 across, ignored): a slide of 12/n of the axis length.
    let from = (p0.0 + 30.0, p0.1 + 10.0);
    let to = (
        from.0 + 12.0 * sx / n - 5.0 * sy / n,
        from.1 + 12.0 * sy / n + 5.0 * sx / n,
    );
    let Some(DragStep::Joint { joint, angle }) = s.drag_step(Grab::Link(3), from, to) else {
        panic!("a joint step")
    };
    assert_eq!(joint, 3);
    assert!(
        (angle - 12.0 / n * len).abs() < 1e-12,
        "{angle} m vs {}",
        12.0 / n * len
    );
    // Joint 2 of the same arm still turns.
    let f2 = s.pose().joint_frame(2);
    let c = css(&s, &v(f2[(0, 3)], f2[(1, 3)], f2[(2, 3)]));
    let t = 10f64.to_radians();
    let turn = s.drag_step(
        Grab::Link(2),
        (c.0 + 40.0, c.1),
        (c.0 + 40.0 * t.cos(), c.1 - 40.0 * t.sin()),
    );
    let Some(DragStep::Joint { angle, .. }) = turn else {
        panic!("a turn")
    };
    assert!((angle.abs() - t).abs() < 1e-12);
}
