//! Cost of one frame: `Scene::build` for a PUMA560 pose with a full trail, with eight ghost arms
//! and a goal frame, and painting the result into a no-op canvas. `cargo bench -p puma-view`.

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Matrix4;
use nalgebra::Vector3;
use puma_view::paint::{paint, Canvas2d};
use puma_view::Rgba;
use puma_view::{
    ArmPose, ArmStatus, Camera, GhostArm, GhostStyle, Scene, SceneOptions, SingularityDistance,
    SingularityStatus, WorkspaceShell,
};
use std::hint::black_box;

/// The link frames of the paper's PUMA560 at `q`, from the kinematics crate.
fn pose(q: [f64; 6]) -> ArmPose {
    let frames = puma_kinematics::Robot::puma560()
        .link_frames(&q)
        .expect("six finite angles");
    ArmPose::from_frames(frames)
}

/// Swallows every call, so only the painter's own work is measured.
struct Null;

impl Canvas2d for Null {
    fn reset(&mut self) {}
    fn clear(&mut self, _: f64, _: f64) {}
    fn fill_all(&mut self, _: f64, _: f64) {}
    fn set_fill_style(&mut self, color: Rgba) {
        black_box(color);
    }
    fn set_stroke_style(&mut self, color: Rgba) {
        black_box(color);
    }
    fn set_line_width(&mut self, _: f64) {}
    fn set_font(&mut self, _: &str) {}
    fn begin_path(&mut self) {}
    fn move_to(&mut self, x: f64, y: f64) {
        black_box((x, y));
    }
    fn line_to(&mut self, x: f64, y: f64) {
        black_box((x, y));
    }
    fn close_path(&mut self) {}
    fn circle(&mut self, _: f64, _: f64, _: f64) {}
    fn fill(&mut self) {}
    fn stroke(&mut self) {}
    fn fill_text(&mut self, _: &str, _: f64, _: f64) {}
}

fn bench(c: &mut Criterion) {
    let p = pose([0.3, -1.2, -0.4, 0.7, 0.9, -0.5]);
    let camera = Camera::new(1280.0, 800.0, 2.0);
    let options = SceneOptions {
        show_joint_axes: true,
        ..SceneOptions::default()
    };
    let trail: Vec<Vector3<f64>> = (0..2000)
        .map(|i| {
            let s = i as f64 * 0.005;
            Vector3::new(0.5 * s.cos(), 0.5 * s.sin(), 0.2 + 0.1 * (3.0 * s).sin())
        })
        .collect();
    c.bench_function("scene_build_no_trail", |b| {
        b.iter(|| Scene::build(black_box(&p), &camera, &options, &[]))
    });
    c.bench_function("scene_build_trail_2000", |b| {
        b.iter(|| Scene::build(black_box(&p), &camera, &options, &trail))
    });
    // the IK panel's worst case: eight solutions (two outside the limits, one highlighted) and
    // the goal frame
    let ghosts = SceneOptions {
        goal: Some(p.frames[5] * Matrix4::new_translation(&Vector3::new(0.05, 0.0, 0.0))),
        ghost_arms: (0..8)
            .map(|k| GhostArm {
                pose: pose([
                    0.3 + 0.4 * k as f64,
                    -1.2 + 0.1 * k as f64,
                    -0.4 - 0.2 * k as f64,
                    0.7,
                    0.9,
                    -0.5,
                ]),
                style: if k >= 6 {
                    GhostStyle::OutOfLimits
                } else {
                    GhostStyle::Solution
                },
                highlight: k == 2,
            })
            .collect(),
        ..options.clone()
    };
    c.bench_function("scene_build_8_ghost_arms_goal", |b| {
        b.iter(|| Scene::build(black_box(&p), &camera, &ghosts, &[]))
    });
    // the workspace shell on: Table 1's two loops (~300 and ~250 points) over J1's ±160°
    let loops: Vec<Vec<[f64; 2]>> = [(0.865, 300), (0.31, 250)]
        .iter()
        .map(|&(r, n)| {
            (0..n)
                .map(|k| {
                    let a = k as f64 / n as f64 * std::f64::consts::TAU;
                    [r * a.cos(), r * a.sin()]
                })
                .collect()
        })
        .collect();
    let j1 = 160f64.to_radians();
    let shell = SceneOptions {
        show_workspace: true,
        workspace: Some(std::sync::Arc::new(WorkspaceShell::new(
            &Matrix4::identity(),
            0.1491,
            [-j1, j1],
            &loops,
        ))),
        ..options.clone()
    };
    c.bench_function("scene_build_workspace_shell", |b| {
        b.iter(|| Scene::build(black_box(&p), &camera, &shell, &[]))
    });
    // issue 10's "before it happens", everything at once: two joints tinted (one at a limit),
    // two bodies in contact and one near (outlined), all three singularity labels, one ringed
    let d = |value: f64, near: f64| SingularityDistance { value, near };
    let mut status = ArmStatus {
        limit_margins: Some(vec![0.0, 0.05, 0.3, 0.4, 0.2, 0.5]),
        singularities: Some(SingularityStatus {
            wrist: d(0.02, 0.087),
            elbow: d(0.2, 0.087),
            shoulder: d(0.1, 0.05),
        }),
        ..ArmStatus::default()
    };
    status.add_contact(Some(0), Some(3), -0.01);
    status.add_contact(Some(2), Some(5), 0.02);
    let warned = SceneOptions {
        status,
        ..options.clone()
    };
    c.bench_function("scene_build_status", |b| {
        b.iter(|| Scene::build(black_box(&p), &camera, &warned, &[]))
    });
    // issue 10's figure: eight ghost arms and the goal, the workspace shell and the status marks
    // (collision colouring included) all on in one frame
    let everything = SceneOptions {
        status: warned.status,
        show_workspace: true,
        workspace: shell.workspace.clone(),
        ..ghosts.clone()
    };
    c.bench_function("scene_build_everything", |b| {
        b.iter(|| Scene::build(black_box(&p), &camera, &everything, &[]))
    });
    let list = Scene::build(&p, &camera, &everything, &[]);
    c.bench_function("paint_null_canvas_everything", |b| {
        b.iter(|| paint(&mut Null, black_box(&list)))
    });
    // what `Viewer.setPose` now adds to the frames: the status from the kinematics
    let robot = puma_kinematics::Robot::puma560();
    let q = [0.3, -1.2, -0.4, 0.7, 0.9, -0.5];
    c.bench_function("arm_status_kinematics", |b| {
        b.iter(|| {
            let q = black_box(&q);
            let margins = robot.limit_margins(q);
            let contacts = robot
                .self_collisions(q, &puma_kinematics::BodySizes::puma560())
                .unwrap();
            let s = robot.singularities(q).unwrap();
            black_box((margins, contacts, s))
        })
    });
    let list = Scene::build(&p, &camera, &options, &trail);
    c.bench_function("paint_null_canvas", |b| {
        b.iter(|| paint(&mut Null, black_box(&list)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
