//! Interleaved timing of `puma-kinematics` against `rs-opw-kinematics` on the
//! same random poses inside the limits, one run: each round times ours and
//! the peer's over the whole set, taking turns block by block in
//! alternating order, and the medians of the per-pose times over the rounds
//! are printed with their ratio.
//!
//! `cargo run --release -p puma-peer-bench -- [rounds=41] [poses=4000]`
//!
//! `… -- count fkine|ikine|peer-fkine|peer-ikine [poses]` instead makes one
//! pass of that call over the poses inside `counted_pass`, for instruction
//! counts that do not depend on the machine's load:
//! `valgrind --tool=callgrind --toggle-collect='*counted_pass*' target/release/puma-peer-bench count ikine`
//! (total instructions ÷ poses).

use std::hint::black_box;
use std::ops::Range;
use std::time::Instant;

use puma_kinematics::{Joints, Robot};
use puma_peer_bench::{compare, peer, random_joints, six, to_pose, SEED};
use rs_opw_kinematics::kinematic_traits::Kinematics;

/// Poses per block: ours and the peer's take turns block by block, so that
/// a neighbour's load on this shared machine falls on both alike.
const BLOCK: usize = 200;

/// Nanoseconds `f` takes over `range`.
fn time(f: &mut dyn FnMut(Range<usize>), range: Range<usize>) -> f64 {
    let start = Instant::now();
    f(range);
    start.elapsed().as_nanos() as f64
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}

/// Times `ours` and `theirs` over all `n` poses in each of `rounds` rounds,
/// interleaved by blocks in alternating order; prints the medians over the
/// rounds of the time per pose and their ratio.
fn duel(
    name: &str,
    rounds: usize,
    n: usize,
    ours: &mut dyn FnMut(Range<usize>),
    theirs: &mut dyn FnMut(Range<usize>),
) {
    // One untimed pass of each first: caches, branch predictors, page faults.
    ours(0..n);
    theirs(0..n);
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for round in 0..rounds {
        let (mut ta, mut tb) = (0.0, 0.0);
        for (k, start) in (0..n).step_by(BLOCK).enumerate() {
            let block = start..(start + BLOCK).min(n);
            if (round + k) % 2 == 0 {
                ta += time(ours, block.clone());
                tb += time(theirs, block);
            } else {
                tb += time(theirs, block.clone());
                ta += time(ours, block);
            }
        }
        a.push(ta / n as f64);
        b.push(tb / n as f64);
    }
    let ratios: Vec<f64> = a.iter().zip(&b).map(|(x, y)| y / x).collect();
    let (ma, mb) = (median(a), median(b));
    println!(
        "{name:<8} ours {ma:>8.1} ns   peer {mb:>8.1} ns   peer/ours {:>5.2}x (median of round ratios {:.2}x)",
        mb / ma,
        median(ratios)
    );
}

/// One pass of `f`, alone in a function for callgrind's `--toggle-collect`.
#[inline(never)]
fn counted_pass(f: &mut dyn FnMut()) {
    f();
}

/// `count WHAT [poses]`: one pass of one call, nothing else timed.
fn count(what: &str, n: usize) {
    let robot = Robot::puma560();
    let opw = peer();
    let qs: Vec<Joints> = random_joints(&robot, n, SEED);
    let targets: Vec<_> = qs.iter().map(|q| robot.fkine(q).expect("finite")).collect();
    let poses: Vec<_> = targets.iter().map(to_pose).collect();
    // the peer's own joint vectors, made before any timing
    let peer_qs: Vec<[f64; 6]> = qs.iter().map(|q| six(q)).collect();
    let qref = [0.0; 6];
    let mut f: Box<dyn FnMut()> = match what {
        "fkine" => Box::new(|| {
            for q in &qs {
                black_box(robot.fkine(black_box(q)).expect("finite"));
            }
        }),
        "ikine" => Box::new(|| {
            for t in &targets {
                black_box(robot.ikine(black_box(t), &qref).expect("reachable"));
            }
        }),
        "peer-fkine" => Box::new(|| {
            for q in &peer_qs {
                black_box(opw.forward(black_box(q)));
            }
        }),
        "peer-ikine" => Box::new(|| {
            for p in &poses {
                black_box(opw.inverse(black_box(p)));
            }
        }),
        other => panic!("count what? fkine, ikine, peer-fkine or peer-ikine, not {other}"),
    };
    counted_pass(&mut f);
    println!("one pass of {what} over {n} poses");
}

fn main() {
    let mut args = std::env::args().skip(1).peekable();
    if args.peek().map(String::as_str) == Some("count") {
        args.next();
        let what = args.next().unwrap_or_else(|| "ikine".into());
        let n = args
            .next()
            .map_or(4000, |a| a.parse().expect("a whole number"));
        return count(&what, n);
    }
    let mut arg = |default: usize| {
        args.next()
            .map(|a| a.parse().expect("a whole number"))
            .unwrap_or(default)
    };
    let rounds = arg(41);
    let n = arg(4000);

    let robot = Robot::puma560();
    let opw = peer();
    let qs: Vec<Joints> = random_joints(&robot, n, SEED);
    let agreement = compare(&robot, &opw, &qs);
    println!(
        "{n} random poses inside the limits (seed {SEED:#x}), {rounds} rounds; \
         agreement: fkine {:.1e}, ikine {:.1e} rad, {} mismatched sets",
        agreement.fkine, agreement.ikine, agreement.mismatched
    );
    assert_eq!(agreement.mismatched, 0, "the peer solves a different arm");

    let targets: Vec<_> = qs.iter().map(|q| robot.fkine(q).expect("finite")).collect();
    let poses: Vec<_> = targets.iter().map(to_pose).collect();
    // the peer's own joint vectors, made before any timing
    let peer_qs: Vec<[f64; 6]> = qs.iter().map(|q| six(q)).collect();
    let qref = [0.0; 6];

    duel(
        "fkine",
        rounds,
        n,
        &mut |range| {
            for q in &qs[range] {
                black_box(robot.fkine(black_box(q)).expect("finite"));
            }
        },
        &mut |range| {
            for q in &peer_qs[range] {
                black_box(opw.forward(black_box(q)));
            }
        },
    );
    duel(
        "ikine",
        rounds,
        n,
        &mut |range| {
            for t in &targets[range] {
                black_box(robot.ikine(black_box(t), &qref).expect("reachable"));
            }
        },
        &mut |range| {
            for p in &poses[range] {
                black_box(opw.inverse(black_box(p)));
            }
        },
    );
}
