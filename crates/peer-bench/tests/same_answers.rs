//! The peer is a fair comparison only if it solves the same arm: its
//! forward kinematics must be Table 1's ⁰T₆ and its eight inverse solutions
//! ours, on the poses the benchmark times.

use puma_kinematics::Robot;
use puma_peer_bench::{compare, peer, random_joints, six, SEED};

#[test]
fn peer_solves_table_1_as_we_do() {
    let robot = Robot::puma560();
    let qs = random_joints(&robot, 4000, SEED);
    let found = compare(&robot, &peer(), &qs);
    assert_eq!(found.mismatched, 0, "{found:?}");
    assert!(found.fkine < 1e-14, "{found:?}");
    assert!(found.ikine < 1e-10, "{found:?}");
}

#[test]
fn paper_pose_b_matches() {
    use rs_opw_kinematics::kinematic_traits::Kinematics;
    let robot = Robot::puma560();
    let qb = robot.named("qB").unwrap();
    let t = puma_peer_bench::to_matrix(&peer().forward(&six(&qb)));
    assert!((t - robot.fkine(&qb).unwrap()).abs().max() < 1e-12, "{t}");
}
