//! Criterion benchmarks of the calls the page makes on every frame.
//!
//! Run with `cargo bench -p puma-kinematics` (or `cargo xtask bench`).
//! `random_poses_4000/*` go through 4,000 random joint vectors inside the
//! limits per iteration (criterion prints poses per second; time ÷ 4,000 is
//! per pose); the others time one pose, `qn`, as the wasm bench's
//! counterparts. The comparison with rs-opw-kinematics on the same poses is
//! `cargo run --release -p puma-peer-bench`.

mod common;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use puma_kinematics::{jtraj, BodySizes, JogFrame, Joints, PlanOptions, Program, Robot, Time};
use std::hint::black_box;

/// How many random poses the per-pose benches go through.
const POSES: usize = 4000;

/// `n` joint vectors uniformly inside the limits, from SplitMix64 with a
/// fixed seed (as tests/common), so every run and machine times the same set.
fn random_joints(robot: &Robot, n: usize) -> Vec<Joints> {
    let mut uniform = common::uniform(0x5EED_0560);
    let lim = robot.qlim();
    (0..n)
        .map(|_| Joints::from_fn(robot.dof(), |i| uniform(lim[i][0], lim[i][1])))
        .collect()
}

fn per_pose(c: &mut Criterion) {
    let robot = Robot::puma560();
    let qs = random_joints(&robot, POSES);
    let targets: Vec<_> = qs.iter().map(|q| robot.fkine(q).expect("fkine")).collect();
    let qref = [0.0; 6];
    // Throughput in elements: criterion reports poses per second, and the
    // time per iteration divided by POSES is the time per pose.
    let mut g = c.benchmark_group("random_poses_4000");
    g.throughput(Throughput::Elements(POSES as u64));
    g.bench_function("fkine", |b| {
        b.iter(|| {
            for q in &qs {
                black_box(robot.fkine(black_box(q)).expect("finite"));
            }
        })
    });
    g.bench_function("fkine_all", |b| {
        b.iter(|| {
            for q in &qs {
                black_box(robot.fkine_all(black_box(q)).expect("finite"));
            }
        })
    });
    g.bench_function("ikine_all", |b| {
        b.iter(|| {
            for t in &targets {
                black_box(robot.ikine(black_box(t), &qref).expect("reachable"));
            }
        })
    });
    g.bench_function("jacob0", |b| {
        b.iter(|| {
            for q in &qs {
                black_box(robot.jacob0(black_box(q)).expect("finite"));
            }
        })
    });
    // One pendant step, +1 mm along world x, from each pose.
    let step = [1e-3, 0.0, 0.0, 0.0, 0.0, 0.0];
    g.bench_function("jog", |b| {
        b.iter(|| {
            for q in &qs {
                black_box(
                    robot
                        .jog(black_box(q), &step, JogFrame::World)
                        .expect("valid"),
                );
            }
        })
    });
    let sizes = BodySizes::puma560();
    g.bench_function("self_collisions", |b| {
        b.iter(|| {
            for q in &qs {
                black_box(robot.self_collisions(black_box(q), &sizes).expect("finite"));
            }
        })
    });
    g.finish();
}

/// `checkProgram` of a 20-move program (alternating MoveJ and MoveL of 1 s
/// between 21 points taught around one pose, `benches/program20.json`,
/// shared with tests/bench-wasm.mjs) sampled every 10 ms with speed limits.
fn programs(c: &mut Criterion) {
    let robot = Robot::puma560();
    let program = Program::from_json(include_str!("program20.json")).expect("valid program");
    let options = PlanOptions {
        dt: 0.01,
        qdmax: Some(Joints::from([2.0, 2.0, 2.0, 4.0, 4.0, 4.0])),
    };
    c.bench_function("check_program_20", |b| {
        b.iter(|| {
            black_box(
                robot
                    .check_program(black_box(&program), &options)
                    .expect("plans"),
            )
        })
    });
}

/// One pose, `qn`: the names tests/bench-wasm.mjs divides its JS figures by.
fn benches(c: &mut Criterion) {
    let robot = Robot::puma560();
    let q = robot.named("qn").expect("qn exists");
    let target = robot.fkine(&q).expect("fkine");
    let qa = robot.named("qA").expect("qA");
    let qb = robot.named("qB").expect("qB");
    let t: Vec<f64> = (0..36).map(|i| i as f64 * 0.056).collect();

    c.bench_function("fkine", |b| b.iter(|| robot.fkine(black_box(&q))));
    c.bench_function("fkine_all", |b| b.iter(|| robot.fkine_all(black_box(&q))));
    c.bench_function("ikine_all", |b| {
        b.iter(|| robot.ikine(black_box(&target), black_box(&q)))
    });
    let many: Vec<[f64; 6]> = (0..1000)
        .map(|k| std::array::from_fn(|j| (0.37 * (6 * k + j) as f64).sin()))
        .collect();
    // The same work as the JS API's fkineMany: check each vector, then write
    // the poses row-major into one flat array, so the ratio is the wasm's.
    let flat: Vec<f64> = many.iter().flatten().copied().collect();
    c.bench_function("fkine_many_1000", |b| {
        b.iter(|| {
            let qs: Vec<_> = black_box(&flat)
                .chunks_exact(6)
                .map(|c| robot.joints(c).expect("six finite values"))
                .collect();
            let mut out = Vec::with_capacity(qs.len() * 16);
            for q in &qs {
                out.extend_from_slice(&puma_kinematics::row_major(&robot.fkine_joints(q)));
            }
            out
        })
    });
    c.bench_function("jacob0", |b| b.iter(|| robot.jacob0(black_box(&q))));
    c.bench_function("jtraj_paper_36", |b| {
        b.iter(|| {
            jtraj(
                black_box(&qa),
                black_box(&qb),
                Time::Vector(black_box(&t)),
                None,
                None,
            )
        })
    });
}

criterion_group! {
    name = kinematics;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = per_pose, benches, programs
}
criterion_main!(kinematics);
