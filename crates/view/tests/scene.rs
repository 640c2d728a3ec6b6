//! Scene → display list: contents, order, culling, shading, trail, DPR.

mod common;

use common::{camera, count_polygons, points, puma_pose, q_a, q_b, v};
use nalgebra::{Matrix4, Vector3};
use puma_view::{
    lambert, ArmPose, Camera, DisplayList, Layer, Part, Primitive, Rgba, Scene, SceneOptions,
    TriadKind,
};

fn build(pose: &ArmPose, cam: &Camera, opt: &SceneOptions, trail: &[Vector3<f64>]) -> DisplayList {
    Scene::build(pose, cam, opt, trail)
}

fn default_list(q: [f64; 6]) -> DisplayList {
    build(&puma_pose(q), &camera(), &SceneOptions::default(), &[])
}

fn lines_of(list: &DisplayList, part: Part) -> usize {
    list.parts(|p| p == part)
        .filter(|it| matches!(it.primitive, Primitive::Line { .. }))
        .count()
}

fn texts_of(list: &DisplayList, part: Part) -> Vec<String> {
    list.parts(|p| p == part)
        .filter_map(|it| match &it.primitive {
            Primitive::Text { text, .. } => Some(text.to_string()),
            _ => None,
        })
        .collect()
}

/// Twice the signed area of a screen polygon (y down: positive = clockwise on screen).
fn signed_area(pts: &[puma_view::ScreenPoint]) -> f64 {
    let n = pts.len();
    (0..n)
        .map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % n]);
            a.x * b.y - b.x * a.y
        })
        .sum()
}

fn centroid_x(pts: &[puma_view::ScreenPoint]) -> f64 {
    pts.iter().map(|p| p.x).sum::<f64>() / pts.len() as f64
}

fn fill_of(p: &Primitive) -> Rgba {
    match p {
        Primitive::Polygon { fill, .. } => *fill,
        _ => panic!("not a polygon"),
    }
}

#[test]
fn test_fk_helper_matches_the_fixture_poses() {
    // T(qA) position and T(qB) from the spec (Robotics Toolbox for Python)
    let a = puma_pose(q_a());
    assert!((a.origin(6) - v(0.4115, 0.1491, -0.4331)).norm() < 1e-9);
    let b = puma_pose(q_b()).frames[5];
    let expect = Matrix4::new(
        0.0, 1.0, 0.0, -0.1491, 0.0, 0.0, 1.0, 0.8649, 1.0, 0.0, 0.0, -0.0203, 0.0, 0.0, 0.0, 1.0,
    );
    assert!((b - expect).norm() < 1e-9, "{b}");
    // the shoulder offset: frame 2 is 0.1491 m sideways from frame 1
    assert!((a.origin(2) - a.origin(1)).norm() - 0.1491 < 1e-12);
}

#[test]
fn sample_pose_contains_the_expected_parts() {
    for q in [q_a(), q_b(), [0.3, -1.2, -0.4, 0.7, 0.9, -0.5]] {
        let list = default_list(q);
        for j in 1..=6 {
            assert!(
                count_polygons(&list, |p| p == Part::Joint(j)) >= 3,
                "joint {j} drawn for {q:?}"
            );
        }
        assert_eq!(
            list.parts(|p| matches!(p, Part::Joint(_))).count(),
            count_polygons(&list, |p| matches!(p, Part::Joint(_)))
        );
        assert!(list
            .parts(|p| matches!(p, Part::Joint(7..)))
            .next()
            .is_none());
        // ±1 m at 0.1 m: 21 lines each way
        assert_eq!(lines_of(&list, Part::Grid), 42);
        assert_eq!(list.count(Part::Floor), 1);
        // two triads, three axes and three labels each
        for kind in [TriadKind::Base, TriadKind::Tool] {
            assert_eq!(lines_of(&list, Part::Triad(kind)), 3, "{kind:?}");
            let mut labels = texts_of(&list, Part::Triad(kind));
            labels.sort();
            assert_eq!(labels, ["x", "y", "z"]);
        }
        assert_eq!(list.count(Part::Triad(TriadKind::Ghost)), 0);
        // shadow: 2 pedestal cylinders, 4 link cylinders (shoulder stub, upper arm, and the forearm
        // in two pieces: the 20.3 mm a3 offset and d4), 6 joints
        assert_eq!(count_polygons(&list, |p| p == Part::Shadow), 12, "{q:?}");
        assert!(count_polygons(&list, |p| p == Part::Pedestal) > 0);
        for link in [1, 2, 3] {
            assert!(
                count_polygons(&list, |p| p == Part::Link(link)) > 0,
                "link {link}"
            );
        }
        // zero-length links (frame 0→1, 4→5, 5→6 share origins) draw nothing
        for link in [0, 4, 5] {
            assert_eq!(list.count(Part::Link(link)), 0, "link {link}");
        }
        assert_eq!(list.count(Part::Trail), 0);
        assert_eq!(
            list.count(Part::JointAxis(1)),
            0,
            "joint axes are off by default"
        );
        assert_eq!((list.width, list.height), (800.0, 600.0));
    }
}

#[test]
fn layers_are_in_order_and_the_scene_is_painted_back_to_front() {
    let opt = SceneOptions {
        show_joint_axes: true,
        ..SceneOptions::default()
    };
    let trail: Vec<_> = (0..50)
        .map(|i| v(0.4, 0.1 + 0.01 * i as f64, -0.3))
        .collect();
    let list = build(&puma_pose(q_b()), &camera(), &opt, &trail);
    let layers: Vec<Layer> = list.items.iter().map(|it| it.layer).collect();
    let mut sorted = layers.clone();
    sorted.sort();
    assert_eq!(layers, sorted, "ground, then scene, then overlay");
    assert!(list
        .items
        .iter()
        .take_while(|it| it.layer == Layer::Ground)
        .any(|it| it.part == Part::Shadow));
    for it in &list.items {
        let ground = matches!(it.part, Part::Floor | Part::Grid | Part::Shadow);
        assert_eq!(ground, it.layer == Layer::Ground, "{:?}", it.part);
    }
    let scene: Vec<f64> = list
        .items
        .iter()
        .filter(|it| it.layer == Layer::Scene)
        .map(|it| it.depth)
        .collect();
    assert!(scene.len() > 50);
    assert!(
        scene.windows(2).all(|w| w[0] >= w[1]),
        "scene items sorted far → near"
    );
    // floor, then shadow, then the grid over the shadow
    let first_shadow = list
        .items
        .iter()
        .position(|it| it.part == Part::Shadow)
        .unwrap();
    let last_shadow = list
        .items
        .iter()
        .rposition(|it| it.part == Part::Shadow)
        .unwrap();
    let first_grid = list
        .items
        .iter()
        .position(|it| it.part == Part::Grid)
        .unwrap();
    assert_eq!(list.items[0].part, Part::Floor);
    assert!(last_shadow < first_grid && first_shadow > 0);
    // shadow pieces are opaque so overlaps do not darken
    assert!(list
        .parts(|p| p == Part::Shadow)
        .all(|it| matches!(it.primitive, Primitive::Polygon { fill, .. } if fill.a == 255)));
}

#[test]
fn a_near_polygon_is_drawn_after_a_far_one() {
    let poly = |x: f64| Primitive::Polygon {
        points: vec![
            puma_view::ScreenPoint::new(x, 0.0),
            puma_view::ScreenPoint::new(x + 1.0, 0.0),
            puma_view::ScreenPoint::new(x, 1.0),
        ],
        fill: Rgba::rgb(1, 2, 3),
        stroke: None,
    };
    let mut list = DisplayList::new(10.0, 10.0, Rgba::rgb(255, 255, 255));
    list.push(Layer::Scene, Part::Link(1), 1.0, poly(1.0)); // near, pushed first
    list.push(Layer::Overlay, Part::Triad(TriadKind::Base), 9.0, poly(3.0));
    list.push(Layer::Scene, Part::Link(2), 5.0, poly(5.0)); // far
    list.push(Layer::Ground, Part::Floor, 0.5, poly(7.0)); // ground, even though nearest
    list.sort();
    let order: Vec<Part> = list.items.iter().map(|it| it.part).collect();
    assert_eq!(
        order,
        [
            Part::Floor,
            Part::Link(2),
            Part::Link(1),
            Part::Triad(TriadKind::Base)
        ]
    );

    // and in a real scene: looking down the y axis at pose B (arm stretched along +y, towards
    // the viewer), the tool-side joints are nearer than the shoulder and drawn later
    let mut cam = camera();
    cam.set_azimuth(90f64.to_radians());
    cam.set_elevation(10f64.to_radians());
    let list = build(&puma_pose(q_b()), &cam, &SceneOptions::default(), &[]);
    let last_index = |part: Part| list.items.iter().rposition(|it| it.part == part).unwrap();
    let first_index = |part: Part| list.items.iter().position(|it| it.part == part).unwrap();
    assert!(first_index(Part::Joint(5)) > last_index(Part::Joint(2)));
    assert!(first_index(Part::Joint(3)) > first_index(Part::Joint(1)));
}

#[test]
fn sorting_matches_a_stable_sort_by_layer_then_far_to_near() {
    // 3,000 items over the three layers with repeated depths, ±0, ±∞ and NaNs of both signs:
    // the list's key sort must give exactly the order of the contract's stable sort.
    let depths = [
        1.0,
        0.5,
        -0.25,
        0.0,
        -0.0,
        2.0,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        -f64::NAN,
        1e-300,
        -1e300,
    ];
    let layers = [Layer::Ground, Layer::Scene, Layer::Overlay];
    let mut list = DisplayList::new(10.0, 10.0, Rgba::rgb(255, 255, 255));
    let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
    for i in 0..3000 {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
        let depth = if seed >> 60 < 4 {
            depths[(seed >> 33) as usize % depths.len()]
        } else {
            ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 4.0
        };
        let point = puma_view::ScreenPoint::new(i as f64, 0.0);
        list.push(
            layers[(seed >> 40) as usize % 3],
            Part::Link((i % 7) as u8),
            depth,
            Primitive::Line {
                from: point,
                to: point,
                width: 1.0,
                color: Rgba::rgb(0, 0, 0),
            },
        );
    }
    let mut expected = list.items.clone();
    expected.sort_by(|a, b| {
        a.layer.cmp(&b.layer).then_with(|| {
            if a.layer == Layer::Scene {
                b.depth.total_cmp(&a.depth)
            } else {
                core::cmp::Ordering::Equal
            }
        })
    });
    list.sort();
    let order = |items: &[puma_view::Item]| -> Vec<u64> {
        items
            .iter()
            .map(|it| match it.primitive {
                Primitive::Line { from, .. } => from.x as u64,
                _ => unreachable!("only lines were pushed"),
            })
            .collect()
    };
    assert_eq!(order(&list.items), order(&expected));
}

#[test]
fn back_face_culling_drops_about_half_the_facets_and_keeps_one_winding() {
    let pose = puma_pose([0.3, -1.2, -0.4, 0.7, 0.9, -0.5]);
    let solid = |p: Part| matches!(p, Part::Link(_) | Part::Joint(_) | Part::Pedestal);
    let culled = build(&pose, &camera(), &SceneOptions::default(), &[]);
    let all = build(
        &pose,
        &camera(),
        &SceneOptions {
            cull_back_faces: false,
            ..SceneOptions::default()
        },
        &[],
    );
    let (n_culled, n_all) = (count_polygons(&culled, solid), count_polygons(&all, solid));
    assert!(n_culled * 10 < n_all * 6, "{n_culled} of {n_all}");
    assert!(n_culled * 10 > n_all * 4, "{n_culled} of {n_all}");
    // every polygon is wound counter-clockwise seen from outside, so after culling all visible
    // facets have the same orientation on screen; without culling both orientations appear
    let signs = |list: &DisplayList| {
        let mut pos = 0;
        let mut neg = 0;
        for it in list.parts(solid) {
            let a = signed_area(&points(&it.primitive));
            if a > 1.0 {
                pos += 1;
            } else if a < -1.0 {
                neg += 1;
            }
        }
        (pos, neg)
    };
    // counter-clockwise as seen on screen is a negative shoelace sum in y-down coordinates
    let (pos, neg) = signs(&culled);
    assert!(
        pos == 0 && neg > 10,
        "culled list keeps only front faces: {pos} / {neg}"
    );
    // facet resolution
    let coarse = build(
        &pose,
        &camera(),
        &SceneOptions {
            facets: 6,
            ..SceneOptions::default()
        },
        &[],
    );
    assert!(count_polygons(&coarse, solid) < n_culled);
}

#[test]
fn facets_facing_the_light_are_brighter() {
    assert_eq!(lambert(&v(0.0, 0.0, 2.0), &v(0.0, 0.0, 1.0), 0.3), 1.0);
    assert_eq!(lambert(&v(0.0, 0.0, -1.0), &v(0.0, 0.0, 1.0), 0.3), 0.3);
    let half = lambert(&v(1.0, 0.0, 1.0), &v(0.0, 0.0, 1.0), 0.0);
    assert!((half - core::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);

    // a single vertical link seen from the side, lit from the left of the screen
    let frames: [Matrix4<f64>; 6] = core::array::from_fn(|i| {
        Matrix4::new_translation(&v(0.0, 0.0, if i >= 1 { 0.5 } else { 0.0 }))
    });
    let pose = ArmPose::from_frames(frames);
    let mut cam = camera();
    cam.set_elevation(0.0);
    cam.set_target(v(0.0, 0.0, 0.25));
    let opt = SceneOptions {
        light: v(-1.0, 0.0, 0.0),
        ambient: 0.2,
        show_shadow: false,
        ..SceneOptions::default()
    };
    let list = build(&pose, &cam, &opt, &[]);
    let mut facets: Vec<(f64, f64)> = list
        .parts(|p| p == Part::Link(1))
        .filter_map(|it| {
            let pts = points(&it.primitive);
            (pts.len() == 4).then(|| (centroid_x(&pts), fill_of(&it.primitive).luma()))
        })
        .collect();
    assert!(facets.len() >= 5, "{} side facets", facets.len());
    facets.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (left, right) = (facets[0], facets[facets.len() - 1]);
    assert!(left.1 > right.1 + 40.0, "left {left:?} vs right {right:?}");
    for w in facets.windows(2) {
        if w[1].0 - w[0].0 > 1.0 {
            assert!(w[0].1 >= w[1].1, "brightness falls off to the right: {w:?}");
        }
    }
    // flipping the light flips the gradient
    let list = build(
        &pose,
        &cam,
        &SceneOptions {
            light: v(1.0, 0.0, 0.0),
            ..opt
        },
        &[],
    );
    let mut facets: Vec<(f64, f64)> = list
        .parts(|p| p == Part::Link(1))
        .map(|it| points(&it.primitive))
        .filter(|pts| pts.len() == 4)
        .zip(
            list.parts(|p| p == Part::Link(1))
                .filter(|it| points(&it.primitive).len() == 4),
        )
        .map(|(pts, it)| (centroid_x(&pts), fill_of(&it.primitive).luma()))
        .collect();
    facets.sort_by(|a, b| a.0.total_cmp(&b.0));
    assert!(facets[0].1 + 40.0 < facets[facets.len() - 1].1);
}

#[test]
fn the_trail_is_a_polyline_through_the_projected_points() {
    let cam = camera();
    let opt = SceneOptions::default();
    let trail: Vec<_> = (0..10)
        .map(|i| v(0.4, -0.2 + 0.04 * i as f64, -0.3))
        .collect();
    let list = build(&puma_pose(q_a()), &cam, &opt, &trail);
    let polylines: Vec<_> = list.parts(|p| p == Part::Trail).collect();
    assert_eq!(polylines.len(), 1);
    match &polylines[0].primitive {
        Primitive::Polyline {
            points,
            width,
            color,
        } => {
            assert_eq!(points.len(), 10);
            assert_eq!(*width, 2.0);
            assert_eq!(*color, opt.palette.trail);
            for (p, w) in points.iter().zip(&trail) {
                let (x, y, _) = cam.project(w).unwrap();
                assert!((p.x - x).abs() < 1e-9 && (p.y - y).abs() < 1e-9);
            }
        }
        other => panic!("trail is {other:?}"),
    }
    assert_eq!(polylines[0].layer, Layer::Scene);

    // long trails are chunked; chunks share end points so there is no gap
    let long: Vec<_> = (0..100)
        .map(|i| {
            v(
                0.5 * (i as f64 * 0.1).cos(),
                0.5 * (i as f64 * 0.1).sin(),
                0.2,
            )
        })
        .collect();
    let list = build(&puma_pose(q_a()), &cam, &opt, &long);
    let chunks: Vec<Vec<_>> = list
        .parts(|p| p == Part::Trail)
        .map(|it| points(&it.primitive))
        .collect();
    assert!(chunks.len() >= 3);
    let total: usize = chunks.iter().map(Vec::len).sum();
    assert_eq!(total, 100 + chunks.len() - 1);

    // a point behind the camera splits the trail; fewer than two points draw nothing
    let mut split = trail.clone();
    split.insert(5, cam.eye() - cam.view().forward);
    let list = build(&puma_pose(q_a()), &cam, &opt, &split);
    let lens: Vec<usize> = list
        .parts(|p| p == Part::Trail)
        .map(|it| points(&it.primitive).len())
        .collect();
    assert_eq!(lens.iter().sum::<usize>(), 10);
    assert_eq!(lens.len(), 2);
    assert_eq!(
        build(&puma_pose(q_a()), &cam, &opt, &trail[..1]).count(Part::Trail),
        0
    );
    let hidden = SceneOptions {
        show_trail: false,
        ..SceneOptions::default()
    };
    assert_eq!(
        build(&puma_pose(q_a()), &cam, &hidden, &trail).count(Part::Trail),
        0
    );
}

#[test]
fn device_pixel_ratio_scales_every_coordinate_and_width() {
    let pose = puma_pose([0.3, -1.2, -0.4, 0.7, 0.9, -0.5]);
    let trail: Vec<_> = (0..40).map(|i| v(0.3, 0.01 * i as f64, 0.1)).collect();
    let opt = SceneOptions {
        ghost: Some(puma_pose(q_b()).frames[5]),
        show_joint_axes: true,
        ..SceneOptions::default()
    };
    let one = build(&pose, &Camera::new(640.0, 480.0, 1.0), &opt, &trail);
    let mut cam = Camera::new(640.0, 480.0, 1.0);
    cam.resize(640.0, 480.0, 2.0);
    let two = build(&pose, &cam, &opt, &trail);
    assert_eq!((two.width, two.height), (1280.0, 960.0));
    assert_eq!(one.len(), two.len());
    let width = |p: &Primitive| match p {
        Primitive::Line { width, .. } | Primitive::Polyline { width, .. } => Some(*width),
        Primitive::Polygon { stroke, .. } => stroke.map(|s| s.width),
        Primitive::Circle { radius, .. } => Some(*radius),
        Primitive::Text { size, .. } => Some(*size),
    };
    for (a, b) in one.items.iter().zip(&two.items) {
        assert_eq!(a.part, b.part);
        let (pa, pb) = (points(&a.primitive), points(&b.primitive));
        assert_eq!(pa.len(), pb.len());
        for (p, q) in pa.iter().zip(&pb) {
            assert!((q.x - 2.0 * p.x).abs() < 1e-7 && (q.y - 2.0 * p.y).abs() < 1e-7);
        }
        if let (Some(wa), Some(wb)) = (width(&a.primitive), width(&b.primitive)) {
            assert!((wb - 2.0 * wa).abs() < 1e-9, "{:?}", a.part);
        }
    }
}

#[test]
fn ghost_joint_axes_and_annotation_layer() {
    let ghost = puma_pose(q_b()).frames[5];
    let opt = SceneOptions {
        ghost: Some(ghost),
        show_joint_axes: true,
        ..SceneOptions::default()
    };
    let list = build(&puma_pose(q_a()), &camera(), &opt, &[]);
    assert_eq!(lines_of(&list, Part::Triad(TriadKind::Ghost)), 3);
    assert_eq!(list.count(Part::Ghost), 1);
    let ghost_alpha = opt.palette.ghost_alpha;
    assert!(list
        .parts(|p| p == Part::Triad(TriadKind::Ghost))
        .all(|it| matches!(it.primitive, Primitive::Line { color, .. } if color.a == ghost_alpha)));
    for j in 1..=6 {
        assert_eq!(lines_of(&list, Part::JointAxis(j)), 1);
    }
    // joint axis 1 is vertical through the shoulder: its ends straddle the shoulder's projection
    let cam = camera();
    let (_, ys, _) = cam.project(&v(0.0, 0.0, 0.0)).unwrap();
    let axis1 = list.parts(|p| p == Part::JointAxis(1)).next().unwrap();
    let pts = points(&axis1.primitive);
    assert!(pts[0].y > ys && pts[1].y < ys);
    assert!(list
        .parts(|p| matches!(p, Part::Triad(_) | Part::JointAxis(_)))
        .all(|it| it.layer == Layer::Overlay));
    let sorted = SceneOptions {
        annotations_on_top: false,
        ..opt
    };
    let list = build(&puma_pose(q_a()), &camera(), &sorted, &[]);
    assert!(list
        .parts(|p| matches!(p, Part::Triad(_) | Part::JointAxis(_)))
        .all(|it| it.layer == Layer::Scene));
    assert_eq!(
        list.items
            .iter()
            .filter(|it| it.layer == Layer::Overlay)
            .count(),
        0
    );
}

#[test]
fn tool_triad_follows_frame_6() {
    let pose = puma_pose(q_b());
    let cam = camera();
    let list = build(&pose, &cam, &SceneOptions::default(), &[]);
    let tip = cam.project(&pose.origin(6)).unwrap();
    let m = pose.world(6);
    for (c, line) in list
        .parts(|p| p == Part::Triad(TriadKind::Tool))
        .filter(|it| matches!(it.primitive, Primitive::Line { .. }))
        .enumerate()
    {
        let Primitive::Line {
            from, to, color, ..
        } = line.primitive
        else {
            unreachable!()
        };
        assert!((from.x - tip.0).abs() < 1e-9 && (from.y - tip.1).abs() < 1e-9);
        let end = pose.origin(6) + Vector3::new(m[(0, c)], m[(1, c)], m[(2, c)]) * 0.15;
        let (x, y, _) = cam.project(&end).unwrap();
        assert!(
            (to.x - x).abs() < 1e-9 && (to.y - y).abs() < 1e-9,
            "axis {c}"
        );
        let expected = [
            Rgba::hex(0xD64541),
            Rgba::hex(0x2E9D4F),
            Rgba::hex(0x2F6FD6),
        ][c];
        assert_eq!(color, expected);
    }
}

#[test]
fn floor_height_moves_the_grid_and_the_pedestal_foot() {
    let pose = puma_pose(q_a());
    let cam = camera();
    let lowest = |list: &DisplayList, part: Part| {
        list.parts(|p| p == part)
            .flat_map(|it| points(&it.primitive))
            .map(|p| p.y)
            .fold(f64::MIN, f64::max)
    };
    let high = build(
        &pose,
        &cam,
        &SceneOptions {
            floor_z: -0.4,
            ..SceneOptions::default()
        },
        &[],
    );
    let low = build(
        &pose,
        &cam,
        &SceneOptions {
            floor_z: -0.9,
            ..SceneOptions::default()
        },
        &[],
    );
    assert!(lowest(&low, Part::Pedestal) > lowest(&high, Part::Pedestal) + 20.0);
    let grid_centre = |list: &DisplayList| {
        let pts: Vec<_> = list
            .parts(|p| p == Part::Grid)
            .flat_map(|it| points(&it.primitive))
            .collect();
        pts.iter().map(|p| p.y).sum::<f64>() / pts.len() as f64
    };
    assert!(grid_centre(&low) > grid_centre(&high) + 20.0);
    // a floor above the shoulder: no pedestal
    let above = build(
        &pose,
        &cam,
        &SceneOptions {
            floor_z: 0.1,
            ..SceneOptions::default()
        },
        &[],
    );
    assert_eq!(above.count(Part::Pedestal), 0);
    let none = build(
        &pose,
        &cam,
        &SceneOptions {
            show_pedestal: false,
            show_grid: false,
            show_floor: false,
            show_shadow: false,
            ..SceneOptions::default()
        },
        &[],
    );
    assert!(none
        .items
        .iter()
        .all(|it| it.layer != Layer::Ground && it.part != Part::Pedestal));
}

#[test]
fn the_base_transform_moves_the_whole_arm() {
    let mut pose = puma_pose(q_a());
    let cam = camera();
    let here = build(&pose, &cam, &SceneOptions::default(), &[]);
    pose.base = Matrix4::new_translation(&v(0.0, 0.3, 0.0));
    let there = build(&pose, &cam, &SceneOptions::default(), &[]);
    let mean_x = |list: &DisplayList, part: Part| {
        let pts: Vec<_> = list
            .parts(|p| p == part)
            .flat_map(|it| points(&it.primitive))
            .collect();
        pts.iter().map(|p| p.x).sum::<f64>() / pts.len() as f64
    };
    // +y is to the right in the default view
    assert!(cam.view().right.y > 0.5);
    for part in [
        Part::Joint(1),
        Part::Joint(3),
        Part::Pedestal,
        Part::Triad(TriadKind::Base),
    ] {
        assert!(
            mean_x(&there, part) > mean_x(&here, part) + 20.0,
            "{part:?}"
        );
    }
}

#[test]
fn a_non_finite_pose_draws_only_the_ground() {
    let mut pose = puma_pose(q_a());
    pose.frames[2][(0, 3)] = f64::NAN;
    let list = build(
        &pose,
        &camera(),
        &SceneOptions::default(),
        &[v(0.0, 0.0, 0.0), v(0.1, 0.0, 0.0)],
    );
    assert!(!list.is_empty());
    assert!(list
        .items
        .iter()
        .all(|it| matches!(it.part, Part::Floor | Part::Grid)));
}

#[test]
fn geometry_crossing_the_near_plane_is_clipped_not_dropped() {
    // camera very close, inside the grid: grid lines passing beside/behind the eye are clipped
    let mut cam = camera();
    cam.set_target(v(0.0, 0.0, -0.6));
    cam.set_elevation(5f64.to_radians());
    cam.set_distance(Camera::MIN_DISTANCE);
    let list = build(&puma_pose(q_a()), &cam, &SceneOptions::default(), &[]);
    let grid = lines_of(&list, Part::Grid);
    assert!(grid > 0 && grid <= 42);
    for it in &list.items {
        for p in points(&it.primitive) {
            assert!(p.x.is_finite() && p.y.is_finite(), "{:?}", it.part);
        }
        // solids are keyed by their bounding spheres' near points; everything else by real
        // depths, which clipping keeps at or beyond the near plane
        let solid = matches!(it.part, Part::Link(_) | Part::Joint(_) | Part::Pedestal);
        assert!(
            it.depth.is_finite() && (solid || it.depth >= Camera::NEAR - 1e-12),
            "{:?} at depth {}",
            it.part,
            it.depth
        );
    }
    let floor = list
        .parts(|p| p == Part::Floor)
        .next()
        .expect("floor still drawn");
    assert!(points(&floor.primitive).len() >= 3);
}

#[test]
fn a_link_plugging_into_a_fatter_joint_is_drawn_before_the_whole_joint() {
    // joint 1 at the origin (vertical axis); link 1 runs sideways along +x to frame 2, seen
    // side-on from +y: the link's root is inside the joint, so every facet of the joint —
    // including its oblique side facets, whose centroids are farther than the link's front
    // facets — must be painted after the link
    let frames: [Matrix4<f64>; 6] = core::array::from_fn(|i| {
        if i == 0 {
            Matrix4::identity()
        } else {
            // frame 2..6 at x = 0.4 with z along +x, far enough to stay out of the way
            let mut m = Matrix4::new_translation(&v(0.4, 0.0, 0.0));
            m.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&nalgebra::Matrix3::new(
                    0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0,
                ));
            m
        }
    });
    let pose = ArmPose::from_frames(frames);
    let mut cam = camera();
    cam.set_target(v(0.2, 0.0, 0.0));
    cam.set_azimuth(90f64.to_radians());
    cam.set_elevation(0.0);
    let opt = SceneOptions {
        show_shadow: false,
        show_pedestal: false,
        ..SceneOptions::default()
    };
    let list = build(&pose, &cam, &opt, &[]);
    let last_link = list
        .items
        .iter()
        .rposition(|it| it.part == Part::Link(1))
        .unwrap();
    let first_joint = list
        .items
        .iter()
        .position(|it| it.part == Part::Joint(1))
        .unwrap();
    assert!(
        first_joint > last_link,
        "joint 1 starts at {first_joint}, link 1 ends at {last_link}"
    );
    // and the link was pulled back out of the joint centre: no link vertex projects onto the
    // joint's axis
    let (axis_x, _, _) = cam.project(&v(0.0, 0.0, 0.0)).unwrap();
    let nearest = list
        .parts(|p| p == Part::Link(1))
        .flat_map(|it| points(&it.primitive))
        .map(|p| (p.x - axis_x).abs())
        .fold(f64::MAX, f64::min);
    assert!(
        nearest > 1.0,
        "link reaches {nearest} px from the joint axis"
    );
}

#[test]
fn arms_of_one_to_twelve_joints_are_drawn_grabbed_and_tinted_per_joint() {
    use puma_view::{ArmStatus, Grab, LimitLevel, Reach, ViewState};
    for n in [1, 2, 3, 5, 7, 12] {
        // a toy arm of n joints: frames turning and climbing
        let frames: Vec<Matrix4<f64>> = (1..=n)
            .map(|i| {
                let mut m = Matrix4::new_rotation(Vector3::new(0.2 * i as f64, 0.4, 0.0));
                m[(0, 3)] = 0.05 * i as f64;
                m[(2, 3)] = 0.12 * i as f64;
                m
            })
            .collect();
        let pose = ArmPose::from_frames(frames);
        assert_eq!(pose.joints(), n);
        assert_eq!(pose.tool(), pose.world(n));
        let opt = SceneOptions {
            show_joint_axes: true,
            show_link_triads: true,
            ..SceneOptions::default()
        };
        let list = build(&pose, &camera(), &opt, &[]);
        for k in 1..=n as u8 {
            assert_eq!(
                lines_of(&list, Part::JointAxis(k)),
                1,
                "{n} joints: axis {k}"
            );
            assert!(
                count_polygons(&list, |p| p == Part::Joint(k)) > 0,
                "{n} joints: joint {k}"
            );
        }
        assert_eq!(lines_of(&list, Part::JointAxis(n as u8 + 1)), 0);
        assert_eq!(
            lines_of(&list, Part::Triad(TriadKind::Tool)),
            3,
            "{n} joints"
        );
        assert_eq!(
            (1..=n as u8)
                .filter(|&k| lines_of(&list, Part::Triad(TriadKind::Link(k))) > 0)
                .count(),
            n - 1,
            "{n} joints: a triad at every link frame but the tool's"
        );
        assert_eq!(Reach::of_pose(&pose, &opt).is_some(), n >= 2, "{n} joints");
        // the tool is grabbed at its origin (its handles hidden); a link drag turns a joint
        let mut state = ViewState::new(800.0, 600.0, 1.0);
        state.set_options(SceneOptions {
            show_tool_triad: false,
            ..SceneOptions::default()
        });
        state.set_pose(pose.clone());
        let (x, y, _) = state.camera().view().project(&pose.origin(n)).unwrap();
        assert_eq!(state.grab_at(x, y), Some(Grab::Tool), "{n} joints");
        let step = state.drag_step(Grab::Link(n as u8 + 5), (x + 40.0, y), (x + 40.0, y + 30.0));
        if let Some(puma_view::DragStep::Joint { joint, .. }) = step {
            assert_eq!(usize::from(joint), n, "clamped to the last joint");
        }
        // one limit margin per joint: the last one at its limit
        let mut margins = vec![0.5; n];
        margins[n - 1] = 0.0;
        let status = ArmStatus {
            limit_margins: Some(margins),
            ..ArmStatus::default()
        };
        assert_eq!(status.limit_level(n), LimitLevel::At);
        assert_eq!(status.limit_level(n + 1), LimitLevel::Clear);
        assert_eq!(
            status.limit_level(1),
            if n == 1 {
                LimitLevel::At
            } else {
                LimitLevel::Clear
            }
        );
        state.set_status(status);
        assert!(!state.build().is_empty());
    }
}

#[test]
fn marked_frames_are_drawn_and_labelled_with_their_number_whatever_the_triad_options() {
    let pose = puma_pose(q_a());
    let cam = camera();
    let mut opt = SceneOptions {
        show_base_triad: false,
        show_tool_triad: false,
        ..SceneOptions::default()
    };
    let plain = build(&pose, &cam, &opt, &[]);
    for i in 0..=6u8 {
        let kind = match i {
            0 => TriadKind::Base,
            6 => TriadKind::Tool,
            _ => TriadKind::Link(i),
        };
        assert_eq!(lines_of(&plain, Part::Triad(kind)), 0, "frame {i} hidden");
    }
    // The chain panel's row 3: frames 2 and 3.
    opt.marked_frames = (1 << 2) | (1 << 3);
    let marked = build(&pose, &cam, &opt, &[]);
    for (i, shown) in [(1u8, false), (2, true), (3, true), (4, false)] {
        let part = Part::Triad(TriadKind::Link(i));
        assert_eq!(
            lines_of(&marked, part),
            if shown { 3 } else { 0 },
            "frame {i}"
        );
        let want: Vec<String> = if shown {
            ["x", "y", "z"]
                .iter()
                .map(|a| format!("{a}{}", ['₂', '₃'][usize::from(i) - 2]))
                .collect()
        } else {
            Vec::new()
        };
        assert_eq!(texts_of(&marked, part), want, "frame {i}'s labels");
    }
    // The base and the tool, marked, are numbered too: 0 and n.
    opt.marked_frames = 1 | (1 << 6);
    let ends = build(&pose, &cam, &opt, &[]);
    assert_eq!(
        texts_of(&ends, Part::Triad(TriadKind::Base)),
        ["x₀", "y₀", "z₀"]
    );
    assert_eq!(
        texts_of(&ends, Part::Triad(TriadKind::Tool)),
        ["x₆", "y₆", "z₆"]
    );
    // No labels at all keeps marked frames unlabelled, still drawn.
    opt.show_labels = false;
    let quiet = build(&pose, &cam, &opt, &[]);
    assert_eq!(lines_of(&quiet, Part::Triad(TriadKind::Tool)), 3);
    assert!(texts_of(&quiet, Part::Triad(TriadKind::Tool)).is_empty());
}
