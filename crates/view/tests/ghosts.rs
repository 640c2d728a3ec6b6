//! Ghost arms, the goal frame and frame labels, on the recording of a display list.

mod common;

use common::{puma_pose, q_a, q_b};
use nalgebra::Matrix4;
use puma_view::{
    GhostArm, GhostArmError, GhostStyle, Layer, Part, Primitive, Rgba, SceneOptions, TriadKind,
    ViewState, MAX_GHOST_ARMS,
};

fn ghost(q: [f64; 6], style: GhostStyle, highlight: bool) -> GhostArm {
    GhostArm {
        pose: puma_pose(q),
        style,
        highlight,
    }
}

fn state() -> ViewState {
    let mut s = ViewState::new(800.0, 600.0, 1.0);
    s.set_pose(puma_pose(q_a()));
    s
}

fn fills(list: &puma_view::DisplayList, part: Part) -> Vec<Rgba> {
    list.parts(|p| p == part)
        .filter_map(|it| match it.primitive {
            Primitive::Polygon { fill, .. } => Some(fill),
            _ => None,
        })
        .collect()
}

#[test]
fn ghost_arms_are_translucent_depth_sorted_copies_of_the_arm() {
    let mut s = state();
    let qs = [
        q_b(),
        [0.5, -1.0, -0.8, 0.0, 0.5, 0.0],
        [-0.6, -0.3, -1.2, 0.4, -0.6, 0.2],
    ];
    let arms = qs
        .iter()
        .map(|q| ghost(*q, GhostStyle::Solution, false))
        .collect();
    s.set_ghost_arms(arms).unwrap();
    let list = s.build();
    for i in 0..3u8 {
        let f = fills(&list, Part::GhostArm(i));
        assert!(f.len() >= 8, "ghost {i}: a polygon a solid, {}", f.len());
        assert!(f.iter().all(|c| c.a < 255), "translucent");
        assert!(list
            .parts(|p| p == Part::GhostArm(i))
            .all(|it| it.layer == Layer::Scene));
    }
    // interleaved with the arm in the painter's order, not drawn in one block after it
    let order: Vec<bool> = list
        .items
        .iter()
        .filter(|it| it.layer == Layer::Scene)
        .map(|it| matches!(it.part, Part::GhostArm(_)))
        .collect();
    let switches = order.windows(2).filter(|w| w[0] != w[1]).count();
    assert!(
        switches > 2,
        "ghosts sorted with the arm ({switches} switches)"
    );
    // no shadows for ghosts: the ground is the arm's alone
    let alone = {
        let mut t = state();
        t.build()
    };
    assert_eq!(list.count(Part::Shadow), alone.count(Part::Shadow));
}

#[test]
fn styles_differ_and_out_of_limits_is_reddish_fainter_and_outlined() {
    let mut s = state();
    let styles = [
        GhostStyle::Goal,
        GhostStyle::Solution,
        GhostStyle::OutOfLimits,
    ];
    s.set_ghost_arms(styles.iter().map(|st| ghost(q_b(), *st, false)).collect())
        .unwrap();
    let list = s.build();
    let mean = |i: u8| {
        let f = fills(&list, Part::GhostArm(i));
        let n = f.len() as f64;
        let sum = f.iter().fold([0.0; 4], |a, c| {
            [
                a[0] + c.r as f64,
                a[1] + c.g as f64,
                a[2] + c.b as f64,
                a[3] + c.a as f64,
            ]
        });
        sum.map(|x| x / n)
    };
    let (goal, sol, out) = (mean(0), mean(1), mean(2));
    assert!(
        goal[1] > goal[0] && goal[1] > goal[2],
        "goal green-ish {goal:?}"
    );
    assert!(sol[2] > sol[0], "solution blue-ish {sol:?}");
    assert!(
        out[0] > out[1] && out[0] > out[2],
        "out of limits reddish {out:?}"
    );
    assert!(out[3] < sol[3] && out[3] < goal[3], "and fainter");
    let outlined = |i: u8| {
        list.parts(|p| p == Part::GhostArm(i)).all(|it| {
            matches!(
                it.primitive,
                Primitive::Polygon {
                    stroke: Some(_),
                    ..
                }
            )
        })
    };
    assert!(outlined(2) && !outlined(1) && !outlined(0));
}

#[test]
fn a_highlighted_ghost_is_drawn_stronger() {
    let draw = |highlight| {
        let mut s = state();
        s.set_ghost_arms(vec![ghost(q_b(), GhostStyle::Solution, highlight)])
            .unwrap();
        s.build()
    };
    let (plain, strong) = (draw(false), draw(true));
    let alpha = |l: &puma_view::DisplayList| fills(l, Part::GhostArm(0))[0].a;
    assert!(
        alpha(&strong) > alpha(&plain),
        "{} vs {}",
        alpha(&strong),
        alpha(&plain)
    );
    assert_ne!(plain, strong);
    assert!(strong.parts(|p| p == Part::GhostArm(0)).all(|it| matches!(
        it.primitive,
        Primitive::Polygon {
            stroke: Some(_),
            ..
        }
    )));
}

#[test]
fn bad_ghost_lists_are_refused_and_change_nothing() {
    let mut s = state();
    s.set_ghost_arms(vec![ghost(q_b(), GhostStyle::Goal, false)])
        .unwrap();
    let _ = s.build();
    let too_many = vec![ghost(q_a(), GhostStyle::Solution, false); MAX_GHOST_ARMS + 1];
    assert_eq!(
        s.set_ghost_arms(too_many),
        Err(GhostArmError::TooMany { count: 10, max: 9 })
    );
    let mut bad = ghost(q_a(), GhostStyle::Solution, false);
    bad.pose.frames[2][(0, 3)] = f64::NAN;
    assert_eq!(
        s.set_ghost_arms(vec![ghost(q_a(), GhostStyle::Solution, false), bad]),
        Err(GhostArmError::NotFinite { index: 1 })
    );
    assert!(!s.needs_redraw(), "nothing changed");
    assert_eq!(s.ghost_arms().len(), 1);
    assert_eq!(
        GhostStyle::from_name("outOfLimits"),
        Some(GhostStyle::OutOfLimits)
    );
    assert_eq!(GhostStyle::from_name("bogus"), None);
    // nine are fine; clearing empties
    s.set_ghost_arms(vec![ghost(q_a(), GhostStyle::Solution, false); 9])
        .unwrap();
    s.clear_ghost_arms();
    assert!(s.ghost_arms().is_empty() && s.needs_redraw());
}

#[test]
fn ghost_arm_at_finds_the_topmost_ghost_under_a_css_pixel() {
    for dpr in [1.0, 2.0] {
        let mut s = ViewState::new(800.0, 600.0, dpr);
        s.set_pose(puma_pose(q_a()));
        s.set_ghost_arms(vec![
            ghost(q_b(), GhostStyle::Solution, false),
            ghost(
                [-1.6, 0.0, -1.5, 0.0, 0.0, 0.0],
                GhostStyle::OutOfLimits,
                false,
            ),
        ])
        .unwrap();
        let list = s.build();
        for i in 0..2u8 {
            // the centroid of ghost i's facet farthest from the shoulder (where they overlap)
            let (bx, by, _) = s.camera().project(&common::v(0.0, 0.0, 0.0)).unwrap();
            let (x, y) = list
                .parts(|p| p == Part::GhostArm(i))
                .filter_map(|it| match &it.primitive {
                    Primitive::Polygon { points, .. } => {
                        let n = points.len() as f64;
                        Some(
                            points
                                .iter()
                                .fold((0.0, 0.0), |a, p| (a.0 + p.x / n, a.1 + p.y / n)),
                        )
                    }
                    _ => None,
                })
                .max_by(|a, b| {
                    let d = |p: &(f64, f64)| (p.0 - bx).hypot(p.1 - by);
                    d(a).total_cmp(&d(b))
                })
                .expect("drawn");
            assert_eq!(
                s.ghost_arm_at(x / dpr, y / dpr),
                Some(usize::from(i)),
                "dpr {dpr}"
            );
        }
        assert_eq!(s.ghost_arm_at(1.0, 1.0), None, "a corner is empty");
        assert_eq!(s.ghost_arm_at(f64::NAN, 3.0), None);
    }
}

#[test]
fn the_goal_frame_is_a_green_triad_with_a_ring_apart_from_the_ik_ghost() {
    let mut s = state();
    let mut goal = Matrix4::identity();
    goal[(0, 3)] = 0.4;
    goal[(2, 3)] = 0.3;
    s.set_goal(Some(goal));
    let list = s.build();
    let lines: Vec<Rgba> = list
        .parts(|p| p == Part::Triad(TriadKind::Goal))
        .filter_map(|it| match it.primitive {
            Primitive::Line { color, .. } => Some(color),
            _ => None,
        })
        .collect();
    assert_eq!(lines.len(), 3);
    let goal_color = SceneOptions::default().palette.goal;
    assert!(lines.iter().all(|c| *c == goal_color) && goal_color.a < 255);
    assert!(goal_color.g > goal_color.r && goal_color.g > goal_color.b);
    assert_eq!(list.count(Part::Goal), 1);
    assert_eq!(list.count(Part::Ghost), 0, "not the IK ghost");
    // no labels on the goal
    assert!(list
        .parts(|p| p == Part::Triad(TriadKind::Goal))
        .all(|it| !matches!(it.primitive, Primitive::Text { .. })));
    // at its place: the ring centre is the projected goal origin
    let (x, y, _) = s.camera().project(&common::v(0.4, 0.0, 0.3)).unwrap();
    let ring = list.parts(|p| p == Part::Goal).next().unwrap();
    let Primitive::Circle { center, .. } = ring.primitive else {
        panic!()
    };
    assert!((center.x - x).abs() < 1e-9 && (center.y - y).abs() < 1e-9);
    // a non-finite goal draws nothing; None clears it
    goal[(1, 1)] = f64::INFINITY;
    s.set_goal(Some(goal));
    assert_eq!(s.build().count(Part::Goal), 0);
    s.set_goal(None);
    assert_eq!(s.build().count(Part::Triad(TriadKind::Goal)), 0);
}

#[test]
fn labels_only_frames_0_and_6_unless_asked_for_all() {
    let texts = |opt: &SceneOptions| -> Vec<Part> {
        let mut s = state();
        s.set_options(opt.clone());
        s.build()
            .items
            .iter()
            .filter(|it| matches!(it.primitive, Primitive::Text { .. }))
            .map(|it| it.part)
            .collect()
    };
    let frames = SceneOptions {
        show_link_triads: true,
        ..SceneOptions::default()
    };
    let t = texts(&frames);
    assert_eq!(t.len(), 6, "x, y, z of frames 0 and 6: {t:?}");
    assert!(t
        .iter()
        .all(|p| matches!(p, Part::Triad(TriadKind::Base | TriadKind::Tool))));
    // the link triads are drawn, unlabelled
    let s = {
        let mut s = state();
        s.set_options(frames.clone());
        s.build()
    };
    for i in 1..=5u8 {
        assert_eq!(s.count(Part::Triad(TriadKind::Link(i))), 3);
    }
    let all = SceneOptions {
        label_all_frames: true,
        ..frames.clone()
    };
    assert_eq!(texts(&all).len(), 21);
    let none = SceneOptions {
        show_labels: false,
        ..all
    };
    assert!(
        texts(&none).is_empty(),
        "the labels toggle still hides every label"
    );
}

/// The eight IK solutions of pose B (the arm stretched along +y), from the kinematics crate.
fn solutions_at_b() -> Vec<[f64; 6]> {
    let robot = puma_kinematics::Robot::puma560();
    let t = robot.fkine(&q_b()).unwrap();
    robot
        .ikine(&t, &q_b())
        .unwrap()
        .iter()
        .map(|s| core::array::from_fn(|i| s.q[i]))
        .collect()
}

#[test]
fn the_hovered_ghost_is_drawn_in_front_of_everything_and_the_others_fade() {
    let qs = solutions_at_b();
    assert_eq!(qs.len(), 8);
    let arms = |hovered: Option<usize>| {
        qs.iter()
            .enumerate()
            .map(|(i, q)| ghost(*q, GhostStyle::Solution, hovered == Some(i)))
            .collect::<Vec<_>>()
    };
    let mut s = state();
    s.set_ghost_arms(arms(None)).unwrap();
    let plain = s.build();
    for hovered in 0..8u8 {
        s.set_ghost_arms(arms(Some(usize::from(hovered)))).unwrap();
        let list = s.build();
        let scene: Vec<_> = list
            .items
            .iter()
            .filter(|it| it.layer == Layer::Scene)
            .collect();
        let first = scene
            .iter()
            .position(|it| it.part == Part::GhostArm(hovered))
            .expect("drawn");
        // every polygon of the hovered ghost comes after every other scene item (the arm,
        // the other ghosts): it is drawn on top
        assert!(
            scene[first..]
                .iter()
                .all(|it| it.part == Part::GhostArm(hovered)),
            "ghost {hovered} last"
        );
        // the others are faded to FADED_GHOST_ALPHA of their alpha; unhovered, they are not
        for other in (0..8u8).filter(|&i| i != hovered) {
            let before = fills(&plain, Part::GhostArm(other));
            let after = fills(&list, Part::GhostArm(other));
            assert_eq!(before.len(), after.len());
            for (b, a) in before.iter().zip(&after) {
                let want = (f64::from(b.a) * puma_view::FADED_GHOST_ALPHA).round() as u8;
                assert_eq!(a.a, want, "ghost {other} faded");
                assert!(a.a < b.a);
            }
        }
        let lit = fills(&list, Part::GhostArm(hovered));
        assert!(lit.iter().all(|c| c.a >= 150), "the hovered one is strong");
        // a click there picks the hovered ghost, the topmost
        let centre = list
            .parts(|p| p == Part::GhostArm(hovered))
            .find_map(|it| match &it.primitive {
                Primitive::Polygon { points, .. } => {
                    let n = points.len() as f64;
                    let (x, y) = points
                        .iter()
                        .fold((0.0, 0.0), |a, p| (a.0 + p.x, a.1 + p.y));
                    Some((x / n, y / n))
                }
                _ => None,
            })
            .unwrap();
        assert_eq!(
            list.ghost_arm_at(centre.0, centre.1),
            Some(usize::from(hovered))
        );
    }
}

#[test]
fn an_auto_framed_view_keeps_every_ghost_arm_whole_and_closes_in_when_they_go() {
    for (w, h) in [(800.0, 600.0), (372.0, 352.0), (344.0, 466.0)] {
        let mut s = ViewState::new(w, h, 2.0);
        s.set_pose(puma_pose(q_b()));
        let alone = s.camera().clone();
        let qs = solutions_at_b();
        s.set_ghost_arms(
            qs.iter()
                .map(|q| ghost(*q, GhostStyle::Solution, false))
                .collect(),
        )
        .unwrap();
        let list = s.build();
        let (dw, dh) = (w * 2.0, h * 2.0);
        for i in 0..8u8 {
            for it in list.parts(|p| p == Part::GhostArm(i)) {
                for p in common::points(&it.primitive) {
                    assert!(
                        (-0.5..=dw + 0.5).contains(&p.x) && (-0.5..=dh + 0.5).contains(&p.y),
                        "{w}×{h}: ghost {i} at {p:?} inside the canvas"
                    );
                }
            }
        }
        // a new highlight does not move the camera; clearing the ghosts frames the arm again
        let framed = s.camera().clone();
        s.set_ghost_arms(
            qs.iter()
                .enumerate()
                .map(|(i, q)| ghost(*q, GhostStyle::Solution, i == 3))
                .collect(),
        )
        .unwrap();
        assert_eq!(s.camera(), &framed);
        s.clear_ghost_arms();
        assert_eq!(s.camera(), &alone, "{w}×{h}");
    }
}
