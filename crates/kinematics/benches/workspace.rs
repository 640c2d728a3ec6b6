//! The workspace: building it once per model, and `distance_outside` of
//! points inside (the common case: one exact membership test) and outside
//! (the search over joint 1's range); and the sampled reach envelope of any other arm (the UR5,
//! the Panda), built once per model, and its distance of a point.

use criterion::{criterion_group, criterion_main, Criterion};
use puma_kinematics::nalgebra::Vector3;
use puma_kinematics::Robot;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let robot = Robot::puma560();
    c.bench_function("workspace_new", |b| {
        b.iter(|| black_box(&robot).workspace().unwrap())
    });
    let ws = robot.workspace().unwrap();
    let inside = Vector3::new(0.5, 0.2, 0.1);
    let outside = Vector3::new(1.2, 0.0, 0.3);
    assert!(ws.distance_outside(&inside) < 0.0 && ws.distance_outside(&outside) > 0.0);
    c.bench_function("workspace_distance_inside", |b| {
        b.iter(|| ws.distance_outside(black_box(&inside)))
    });
    c.bench_function("workspace_distance_outside", |b| {
        b.iter(|| ws.distance_outside(black_box(&outside)))
    });
    for name in ["ur5", "panda"] {
        let arm = Robot::bundled(name).unwrap();
        c.bench_function(&format!("reach_envelope_{name}"), |b| {
            b.iter(|| black_box(&arm).reach_envelope())
        });
    }
    let env = Robot::bundled("ur5").unwrap().reach_envelope();
    c.bench_function("reach_envelope_distance_ur5", |b| {
        b.iter(|| env.distance_outside(black_box(&outside)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
