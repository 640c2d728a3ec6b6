//! The workspace shell (part `Workspace`) and the trail's axes (part `TrailAxes`, Figure 8).

mod common;

use common::{camera, puma_pose, q_a};
use nalgebra::{Matrix4, Vector3};
use puma_view::{
    decimal, DisplayList, Part, Primitive, Scene, SceneOptions, Ticks, WorkspaceShell, MERIDIANS,
};
use std::sync::Arc;

/// Table 1's two loops, roughly: the 0.865 m reach and a 0.31 m hole.
fn loops() -> Vec<Vec<[f64; 2]>> {
    [(0.865, 300), (0.31, 250)]
        .iter()
        .map(|&(r, n)| {
            (0..n)
                .map(|k| {
                    let a = k as f64 / n as f64 * std::f64::consts::TAU;
                    [r * a.cos(), r * a.sin()]
                })
                .collect()
        })
        .collect()
}

fn shell() -> WorkspaceShell {
    let j1 = 160f64.to_radians();
    WorkspaceShell::new(&Matrix4::identity(), 0.1491, [-j1, j1], &loops())
}

fn texts(list: &DisplayList, part: Part) -> Vec<String> {
    list.parts(|p| p == part)
        .filter_map(|it| match &it.primitive {
            Primitive::Text { text, .. } => Some(text.to_string()),
            _ => None,
        })
        .collect()
}

#[test]
fn the_shell_has_rings_and_meridians_on_the_revolved_boundary() {
    let s = shell();
    // 2 loops × MERIDIANS meridians, and a ring every 18° of each loop.
    assert_eq!(
        s.lines().len(),
        2 * MERIDIANS + 2 * 20,
        "{}",
        s.lines().len()
    );
    for line in s.lines() {
        for p in line {
            // Rz(θ)·(r, D, z): distance from the axis² = r² + D², and (r, z) on a circle.
            let h2 = p.x * p.x + p.y * p.y;
            let r2 = h2 - 0.1491f64.powi(2) + p.z * p.z;
            let on = [0.865f64, 0.31]
                .iter()
                .any(|r| (r2.sqrt() - r).abs() < 1e-9);
            assert!(on, "{p:?}");
        }
    }
    assert!(
        WorkspaceShell::new(&Matrix4::identity(), f64::NAN, [0.0, 1.0], &loops())
            .lines()
            .is_empty()
    );
}

#[test]
fn the_shell_is_drawn_only_when_asked() {
    let pose = puma_pose(q_a());
    let off = SceneOptions {
        workspace: Some(Arc::new(shell())),
        ..SceneOptions::default()
    };
    assert_eq!(
        Scene::build(&pose, &camera(), &off, &[]).count(Part::Workspace),
        0
    );
    let on = SceneOptions {
        show_workspace: true,
        ..off.clone()
    };
    let list = Scene::build(&pose, &camera(), &on, &[]);
    assert!(
        list.count(Part::Workspace) > 50,
        "{}",
        list.count(Part::Workspace)
    );
    for it in list.parts(|p| p == Part::Workspace) {
        match &it.primitive {
            Primitive::Polyline { color, .. } => assert!(color.a < 128, "translucent"),
            other => panic!("{other:?}"),
        }
    }
    // On but without a shell: nothing.
    let none = SceneOptions {
        show_workspace: true,
        ..SceneOptions::default()
    };
    assert_eq!(
        Scene::build(&pose, &camera(), &none, &[]).count(Part::Workspace),
        0
    );
}

#[test]
fn ticks_are_round_and_cover_the_range() {
    let mut seed = 7u64;
    let mut uniform = |lo: f64, hi: f64| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
    };
    for _ in 0..2000 {
        let a = uniform(-1.5, 1.5);
        let b = a + uniform(0.0, 2.0) * uniform(0.0, 1.0);
        let t = Ticks::covering(a, b).unwrap();
        assert!([1, 2, 5].contains(&t.step), "{t:?}");
        assert_eq!(t.first % t.step, 0);
        assert_eq!(t.last % t.step, 0);
        let v = t.values();
        assert!(
            v[0] <= a + 1e-12 && *v.last().unwrap() >= b - 1e-12,
            "{a} {b}: {v:?}"
        );
        assert!((3..=9).contains(&v.len()), "{a} {b}: {v:?}");
        for (value, label) in v.iter().zip(t.labels()) {
            assert!(
                (label.parse::<f64>().unwrap() - value).abs() < 1e-12,
                "{label} {value}"
            );
        }
    }
    // The paper's A→B path spans about 0.56 m in x: steps of 0.1 or 0.2 m.
    let t = Ticks::covering(-0.1491, 0.4115).unwrap();
    assert_eq!((t.step, t.exp), (2, -1));
    assert_eq!(t.labels(), ["-0.2", "0", "0.2", "0.4", "0.6"]);
    assert_eq!(decimal(-25, -2), "-0.25");
    assert_eq!(decimal(5, -3), "0.005");
    assert_eq!(decimal(3, 1), "30");
    assert_eq!(decimal(0, -1), "0");
    assert_eq!(decimal(10, -1), "1");
    assert!(Ticks::covering(f64::NAN, 1.0).is_none());
}

#[test]
fn the_trail_gets_axes_with_round_labels() {
    let pose = puma_pose(q_a());
    let trail: Vec<Vector3<f64>> = (0..=35)
        .map(|i| {
            let s = i as f64 / 35.0;
            Vector3::new(
                0.4115 * (1.0 - s) - 0.1491 * s,
                0.1491 * (1.0 - s) + 0.8649 * s,
                -0.4331 * (1.0 - s) - 0.0203 * s,
            )
        })
        .collect();
    let opt = SceneOptions::default();
    let list = Scene::build(&pose, &camera(), &opt, &trail);
    let labels = texts(&list, Part::TrailAxes);
    for name in ["x (m)", "y (m)", "z (m)"] {
        assert!(labels.iter().any(|l| l == name), "{labels:?}");
    }
    for value in ["-0.2", "0", "0.4", "0.8", "1"] {
        assert!(labels.iter().any(|l| l == value), "{value} in {labels:?}");
    }
    let hidden = SceneOptions {
        show_trail_axes: false,
        ..opt.clone()
    };
    assert_eq!(
        Scene::build(&pose, &camera(), &hidden, &trail).count(Part::TrailAxes),
        0
    );
    let no_trail = SceneOptions {
        show_trail: false,
        ..opt.clone()
    };
    assert_eq!(
        Scene::build(&pose, &camera(), &no_trail, &trail).count(Part::TrailAxes),
        0
    );
    assert_eq!(
        Scene::build(&pose, &camera(), &opt, &trail[..1]).count(Part::TrailAxes),
        0
    );
}

#[test]
fn an_offset_shell_is_the_shell_of_the_shifted_region() {
    // The tool points reachable with one orientation: the wrist centres' region shifted by
    // R·t. Drawn through `workspace_offset`, it must be exactly the shell built in a frame
    // translated by that offset.
    let d = Vector3::new(0.05, -0.02, 0.1);
    let j1 = 160f64.to_radians();
    let shifted = WorkspaceShell::new(&Matrix4::new_translation(&d), 0.1491, [-j1, j1], &loops());
    let pose = puma_pose(q_a());
    let base = SceneOptions {
        show_workspace: true,
        ..SceneOptions::default()
    };
    let by_offset = SceneOptions {
        workspace: Some(Arc::new(shell())),
        workspace_offset: d,
        ..base.clone()
    };
    let by_frame = SceneOptions {
        workspace: Some(Arc::new(shifted)),
        ..base
    };
    let lines = |o: &SceneOptions| -> Vec<Vec<puma_view::ScreenPoint>> {
        Scene::build(&pose, &camera(), o, &[])
            .parts(|p| p == Part::Workspace)
            .map(|it| match &it.primitive {
                Primitive::Polyline { points, .. } => points.clone(),
                other => panic!("{other:?}"),
            })
            .collect()
    };
    let (a, b) = (lines(&by_offset), lines(&by_frame));
    assert!(a.len() > 50);
    assert_eq!(a.len(), b.len());
    for (la, lb) in a.iter().zip(&b) {
        for (p, q) in la.iter().zip(lb) {
            assert!(
                (p.x - q.x).abs() < 1e-9 && (p.y - q.y).abs() < 1e-9,
                "{p:?} {q:?}"
            );
        }
    }
    // and it moved
    let unshifted = lines(&SceneOptions {
        workspace_offset: Vector3::zeros(),
        ..by_offset.clone()
    });
    assert!((unshifted[0][0].x - a[0][0].x).abs() > 1.0);
}
