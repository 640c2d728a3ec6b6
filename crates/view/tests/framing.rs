//! The default framing: the arm is big (≥ 40 % of the canvas height at qA/qz and qr) and
//! inside the canvas at every size and aspect; it follows resizes until the user moves the
//! camera; `arm_bounds` measures it.

mod common;

use common::{puma_pose, q_a, q_b};
use puma_view::{Camera, Reach, SceneOptions, ViewState};

// the named poses of crates/kinematics/src/presets.rs (qz is qA, all zeros)
use puma_kinematics::presets::{QN, QR, QS};

/// Embed, wide embed, phone, desktop, ultra-wide and square canvases (CSS px).
const SIZES: [(f64, f64); 13] = [
    (640.0, 480.0),
    (344.0, 466.0), // the embed's view beside its sliders
    (372.0, 352.0), // a 390 × 844 phone
    (702.0, 729.0), // a 1280 × 800 desktop
    (342.0, 267.0), // a 360 × 640 phone
    (640.0, 260.0),
    (390.0, 300.0),
    (2560.0, 1000.0),
    (800.0, 600.0),
    (1280.0, 720.0),
    (1000.0, 800.0),
    (480.0, 480.0),
    (300.0, 300.0),
];

fn state_at(w: f64, h: f64, dpr: f64, q: [f64; 6]) -> ViewState {
    let mut s = ViewState::new(w, h, dpr);
    s.set_pose(puma_pose(q));
    s
}

#[test]
fn the_arm_fills_at_least_40_percent_of_the_height_and_stays_inside() {
    for (w, h) in SIZES {
        for dpr in [1.0, 2.0] {
            for (name, q) in [("qA = qz", q_a()), ("qr", QR)] {
                let s = state_at(w, h, dpr, q);
                let b = s.arm_bounds().expect("arm drawn");
                let ratio = b.height / h;
                println!("{w}x{h}@{dpr} {name}: {:.3} of the height", ratio);
                // SIDE_REACH: a square or portrait canvas frames the reach squeezed sideways
                let least = 0.40;
                assert!(ratio >= least, "{name} in {w}x{h}@{dpr}: {ratio:.3}");
            }
            for (name, q) in [
                ("qA", q_a()),
                ("qB", q_b()),
                ("qr", QR),
                ("qs", QS),
                ("qn", QN),
            ] {
                let b = state_at(w, h, dpr, q).arm_bounds().unwrap();
                assert!(
                    b.x >= 0.0 && b.y >= 0.0 && b.x + b.width <= w && b.y + b.height <= h,
                    "{name} leaves the {w}x{h} canvas: {b:?}"
                );
            }
        }
    }
}

/// Joint vectors spread over Table 1's limits (a fixed LCG: the same poses every run).
fn spread_poses(n: usize) -> Vec<[f64; 6]> {
    let lim = [
        (-160.0, 160.0),
        (-225.0, 45.0),
        (-45.0, 225.0),
        (-110.0, 170.0),
        (-100.0, 100.0),
        (-266.0, 266.0),
    ];
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    (0..n)
        .map(|_| {
            core::array::from_fn(|j| {
                x = x
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                let u = (x >> 11) as f64 / (1u64 << 53) as f64;
                (lim[j].0 + u * (lim[j].1 - lim[j].0)).to_radians()
            })
        })
        .collect()
}

#[test]
fn an_auto_framed_view_keeps_the_whole_arm_in_the_canvas_at_every_pose() {
    // stretched sideways, forwards, up, and 400 poses over the limits, moved to one after
    // another as a slider drag or playback does
    let mut poses = vec![QS, QR, QN, q_a(), q_b()];
    poses.extend([
        [1.57, 0.0, -1.57, 0.0, 0.0, 0.0],
        [-1.57, 0.0, -1.57, 0.0, 0.0, 0.0],
    ]);
    poses.extend(spread_poses(400));
    for (w, h) in SIZES {
        let mut s = state_at(w, h, 1.0, q_a());
        let mut widened = 0;
        let framed = s.camera().distance();
        for q in &poses {
            s.set_pose(puma_pose(*q));
            let b = s.arm_bounds().unwrap();
            let slack = 0.5; // px: the fit is exact on the padded frame origins
            assert!(
                b.x >= -slack
                    && b.y >= -slack
                    && b.x + b.width <= w + slack
                    && b.y + b.height <= h + slack,
                "{q:?} leaves the {w}x{h} canvas: {b:?}"
            );
            if s.camera().distance() > framed + 1e-9 {
                widened += 1;
            }
        }
        // back at qA the view is the default framing again
        s.set_pose(puma_pose(q_a()));
        assert!((s.camera().distance() - framed).abs() < 1e-9);
        println!("{w}x{h}: widened for {widened} of {} poses", poses.len());
        if w / h >= 1.2 {
            assert!(
                widened * 20 <= poses.len(),
                "{w}x{h}: a wide canvas rarely needs to widen"
            );
        }
    }
}

#[test]
fn the_reach_comes_from_the_frames_and_is_the_same_for_every_pose() {
    let opt = SceneOptions::default();
    let a = Reach::of_pose(&puma_pose(q_a()), &opt).unwrap();
    for q in [q_b(), QR, QS, QN, [0.3, -1.2, -0.4, 0.7, 0.9, -0.5]] {
        let r = Reach::of_pose(&puma_pose(q), &opt).unwrap();
        assert!((r.radius - a.radius).abs() < 1e-12 && (r.center - a.center).norm() < 1e-12);
    }
    // √(0.1491² + (0.4318 + √(0.0203² + 0.4331²))²) + the flange
    let arm = (0.1491f64.powi(2)
        + (0.4318 + (0.0203f64.powi(2) + 0.4331f64.powi(2)).sqrt()).powi(2))
    .sqrt();
    assert!((a.radius - arm - 0.0876).abs() < 1e-9, "{}", a.radius);
    assert!((a.radius - Reach::puma560().radius).abs() < 1e-3);
    // every drawn point of a stretched arm lies within it
    assert!(puma_pose(QR).origin(6).z + 0.0876 <= a.radius);
    // nothing to reach from a degenerate pose
    assert!(Reach::of_pose(&puma_view::ArmPose::default(), &opt).is_none());
}

#[test]
fn framing_follows_resizes_until_the_user_moves_the_camera() {
    let mut s = state_at(640.0, 480.0, 1.0, q_a());
    assert!(s.is_auto_framed());
    s.resize(640.0, 260.0, 1.0);
    let wide = s.arm_bounds().unwrap();
    assert!(wide.height / 260.0 >= 0.40, "re-framed on resize: {wide:?}");
    // a fresh view of that size frames the same
    let fresh = state_at(640.0, 260.0, 1.0, q_a()).arm_bounds().unwrap();
    assert!((fresh.height - wide.height).abs() < 1e-9);

    s.zoom(1.5);
    assert!(!s.is_auto_framed());
    let zoomed = s.camera().clone();
    s.resize(900.0, 260.0, 1.0);
    assert_eq!(
        s.camera().distance(),
        zoomed.distance(),
        "the user's view is kept"
    );
    assert_eq!(s.camera().target(), zoomed.target());

    s.orbit(40.0, 0.0);
    s.fit();
    assert!(s.is_auto_framed());
    let refit = state_at(900.0, 260.0, 1.0, q_a());
    assert_eq!(s.camera(), refit.camera(), "fit = a fresh default view");
    s.pan(5.0, 5.0);
    s.reset_view();
    assert_eq!(s.camera(), refit.camera(), "reset_view = fit");
}

#[test]
fn a_pose_of_the_same_model_never_moves_the_camera_but_another_model_reframes() {
    let mut s = state_at(640.0, 480.0, 1.0, q_a());
    let cam = s.camera().clone();
    s.set_pose(puma_pose(QR));
    s.set_pose(puma_pose([0.3, -1.2, -0.4, 0.7, 0.9, -0.5]));
    assert_eq!(*s.camera(), cam);
    // a longer arm (everything scaled by 1.5 about the shoulder) is framed smaller
    let mut big = puma_pose(q_a());
    for f in &mut big.frames {
        for r in 0..3 {
            f[(r, 3)] *= 1.5;
        }
    }
    s.set_pose(big);
    assert!(s.camera().distance() > cam.distance() * 1.2);
    // but not once the user has zoomed
    s.zoom(1.1);
    let d = s.camera().distance();
    s.set_pose(puma_pose(q_a()));
    assert_eq!(s.camera().distance(), d);
}

#[test]
fn camera_frame_points_fits_exactly_in_the_limiting_dimension() {
    for (w, h) in [(800.0, 300.0), (300.0, 800.0)] {
        let mut c = Camera::new(w, h, 1.0);
        let pts: Vec<_> = (0..8)
            .map(|i| {
                common::v(
                    if i & 1 == 0 { -0.5 } else { 0.5 },
                    if i & 2 == 0 { -0.3 } else { 0.3 },
                    if i & 4 == 0 { -0.2 } else { 0.4 },
                )
            })
            .collect();
        c.frame_points(&pts, &common::v(0.0, 0.0, 0.0), 0.0);
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for p in &pts {
            let (x, y, _) = c.project(p).unwrap();
            (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
        }
        assert!(x0 >= -1e-6 && y0 >= -1e-6 && x1 <= w + 1e-6 && y1 <= h + 1e-6);
        // touching both edges of the limiting dimension
        let touch_x = x0.abs() < 1e-6 && (x1 - w).abs() < 1e-6;
        let touch_y = y0.abs() < 1e-6 && (y1 - h).abs() < 1e-6;
        assert!(touch_x || touch_y, "{x0} {x1} {y0} {y1}");
        assert!(
            if w > h { touch_y } else { touch_x },
            "the narrow dimension limits"
        );
    }
}
