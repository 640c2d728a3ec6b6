//! The numeric IK of any chain (`Chain::ikine_numeric`) on the bundled arms.
//!
//! Run with `cargo bench -p puma-kinematics --bench numeric_ik` (or `cargo xtask bench`). Each
//! group goes through 1,000 targets made by the arm's own fkine at random joint vectors inside
//! its limits (time ÷ 1,000 is per solve): `first` seeded from another random vector, stopping at
//! the first solution (the toolbox's `ikine_LM` on its own targets does the same); `near` seeded
//! 0.05 a joint away (what a jog step or a drag asks); `all` tries every restart for the
//! distinct solutions (the IK panel's ghosts), on 100 targets. `robot_first` and `robot_near` are
//! `first` and `near` through `Robot::ikine` (the Robot's own link-frame updates). The toolbox's `ikine_LM` takes 4–14 ms a solve on this
//! machine (tests/fixtures/ikine-lm-baseline.json).

mod common;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use puma_kinematics::nalgebra::Matrix4;
use puma_kinematics::{Chain, NumericIk, Robot};
use std::hint::black_box;

const TARGETS: usize = 1000;

/// `n` joint vectors uniformly inside `chain`'s limits (SplitMix64, fixed seed).
fn random_q(chain: &Chain, n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut uniform = common::uniform(seed);
    (0..n)
        .map(|_| {
            chain
                .qlim()
                .iter()
                .map(|&[lo, hi]| uniform(lo, hi))
                .collect()
        })
        .collect()
}

fn numeric_ik(c: &mut Criterion) {
    for name in ["ur5", "kr5", "stanford", "panda", "puma560"] {
        let chain = Chain::bundled(name).expect("bundled");
        let qs = random_q(&chain, TARGETS, 0x5EED_0560);
        let targets: Vec<Matrix4<f64>> =
            qs.iter().map(|q| chain.fkine(q).expect("fkine")).collect();
        let seeds = random_q(&chain, TARGETS, 0x0DD_5EED);
        // a jog's or a drag's seed: the arm's pose a step (0.05 rad or m a joint) away
        let near: Vec<Vec<f64>> = qs
            .iter()
            .map(|q| q.iter().map(|v| v + 0.05).collect())
            .collect();
        let mut g = c.benchmark_group(format!("numeric_ik_{name}_1000"));
        g.throughput(Throughput::Elements(TARGETS as u64));
        g.sample_size(10);
        let first = NumericIk {
            max_solutions: 1,
            ..NumericIk::default()
        };
        g.bench_function("first", |b| {
            b.iter(|| {
                for (t, s) in targets.iter().zip(&seeds) {
                    black_box(
                        chain
                            .ikine_numeric(black_box(t), s, &first)
                            .expect("finite"),
                    );
                }
            })
        });
        g.bench_function("near", |b| {
            b.iter(|| {
                for (t, s) in targets.iter().zip(&near) {
                    black_box(
                        chain
                            .ikine_numeric(black_box(t), s, &first)
                            .expect("finite"),
                    );
                }
            })
        });
        // The same solves through the Robot, whose link-frame updates drive the solver (the
        // PUMA's Robot has the closed form; only the other arms go numeric).
        if name != "puma560" {
            let mut robot = Robot::bundled(name).expect("bundled");
            robot.set_numeric_ik(first);
            g.bench_function("robot_first", |b| {
                b.iter(|| {
                    for (t, s) in targets.iter().zip(&seeds) {
                        black_box(robot.ikine(black_box(t), s).ok());
                    }
                })
            });
            g.bench_function("robot_near", |b| {
                b.iter(|| {
                    for (t, s) in targets.iter().zip(&near) {
                        black_box(robot.ikine(black_box(t), s).ok());
                    }
                })
            });
        }
        if name == "ur5" || name == "puma560" {
            g.bench_function("all", |b| {
                b.iter(|| {
                    for (t, s) in targets.iter().zip(&seeds).take(100) {
                        black_box(
                            chain
                                .ikine_numeric(black_box(t), s, &NumericIk::default())
                                .expect("finite"),
                        );
                    }
                })
            });
        }
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(3));
    targets = numeric_ik
}
criterion_main!(benches);
