//! Orbit camera: projection, clamps, pan/zoom/orbit behaviour.

mod common;

use common::v;
use nalgebra::Vector3;
use puma_view::Camera;

const EPS: f64 = 1e-9;

#[test]
fn target_projects_to_viewport_centre_for_any_view() {
    for &(w, h, dpr) in &[
        (800.0, 600.0, 1.0),
        (333.0, 777.0, 2.0),
        (1920.0, 1080.0, 1.5),
    ] {
        let mut c = Camera::new(w, h, dpr);
        for &(az, el) in &[(0.0, 0.0), (1.0, 0.5), (-2.5, -0.7), (3.1, 1.4)] {
            c.set_azimuth(az);
            c.set_elevation(el);
            c.set_target(v(0.3, -0.2, 0.1));
            let (x, y, depth) = c.project(&c.target()).expect("target is in front");
            assert!((x - 0.5 * w * dpr).abs() < 1e-6, "x = {x}");
            assert!((y - 0.5 * h * dpr).abs() < 1e-6, "y = {y}");
            assert!((depth - c.distance()).abs() < 1e-9);
        }
    }
}

#[test]
fn known_configuration_projects_exactly() {
    // az = 0, el = 0: eye on +x looking towards −x; screen right is world +y, screen up world +z.
    let mut c = Camera::new(800.0, 600.0, 1.0);
    c.set_target(Vector3::zeros());
    c.set_azimuth(0.0);
    c.set_elevation(0.0);
    c.set_distance(2.0);
    c.set_fov_y(60f64.to_radians());
    assert!((c.eye() - v(2.0, 0.0, 0.0)).norm() < EPS);
    let f = 300.0 / 30f64.to_radians().tan();
    let (x, y, d) = c.project(&v(0.0, 0.5, 0.0)).unwrap();
    assert!((x - (400.0 + f * 0.25)).abs() < 1e-9, "x = {x}");
    assert!((y - 300.0).abs() < 1e-9);
    assert!((d - 2.0).abs() < EPS);
    // up in the world is up on screen (smaller y); nearer points have smaller depth
    let (_, y_up, d_up) = c.project(&v(1.0, 0.0, 0.5)).unwrap();
    assert!((y_up - (300.0 - f * 0.5)).abs() < 1e-9, "y = {y_up}");
    assert!((d_up - 1.0).abs() < EPS);
}

#[test]
fn point_right_of_target_in_view_space_lands_right_of_centre() {
    let mut c = Camera::new(640.0, 480.0, 2.0);
    c.orbit(123.0, -40.0);
    let view = c.view();
    let (cx, cy) = (640.0, 480.0);
    let (x, y, _) = c.project(&(c.target() + view.right * 0.2)).unwrap();
    assert!(x > cx + 10.0, "x = {x}");
    assert!((y - cy).abs() < 1e-6);
    let (x, y, _) = c.project(&(c.target() + view.up * 0.2)).unwrap();
    assert!(y < cy - 10.0, "up is towards smaller y, got {y}");
    assert!((x - cx).abs() < 1e-6);
    // farther along the same ray → same pixel, larger depth
    let p = c.target() + view.right * 0.2;
    let q = view.eye + (p - view.eye) * 2.0;
    let (xp, yp, dp) = c.project(&p).unwrap();
    let (xq, yq, dq) = c.project(&q).unwrap();
    assert!((xp - xq).abs() < 1e-6 && (yp - yq).abs() < 1e-6);
    assert!(dq > dp);
}

#[test]
fn behind_the_camera_or_inside_the_near_plane_is_none() {
    let c = Camera::default();
    let view = c.view();
    assert!(
        c.project(&(view.eye - view.forward * 0.5)).is_none(),
        "behind"
    );
    assert!(c.project(&view.eye).is_none(), "at the eye");
    assert!(
        c.project(&(view.eye + view.forward * (Camera::NEAR * 0.5)))
            .is_none(),
        "inside near"
    );
    assert!(
        c.project(&(view.eye + view.forward * (Camera::NEAR * 2.0)))
            .is_some(),
        "just past near"
    );
    // sideways but slightly behind
    assert!(c
        .project(&(view.eye + view.right * 3.0 - view.forward * 0.01))
        .is_none());
}

#[test]
fn elevation_is_clamped_and_the_view_never_flips() {
    let mut c = Camera::default();
    c.orbit(0.0, 1.0e6);
    assert_eq!(c.elevation(), Camera::MAX_ELEVATION);
    let v1 = c.view();
    assert!(v1.up.z > 0.0 && v1.right.iter().all(|x| x.is_finite()));
    c.orbit(0.0, -1.0e6);
    assert_eq!(c.elevation(), -Camera::MAX_ELEVATION);
    assert!(c.view().up.z > 0.0);
    const { assert!(Camera::MAX_ELEVATION < core::f64::consts::FRAC_PI_2) };
}

#[test]
fn orbit_directions_and_rate() {
    let mut c = Camera::default();
    let (az, el) = (c.azimuth(), c.elevation());
    c.orbit(10.0, 4.0);
    assert!((c.azimuth() - (az - 10.0 * Camera::ORBIT_RAD_PER_PX)).abs() < 1e-12);
    assert!((c.elevation() - (el + 4.0 * Camera::ORBIT_RAD_PER_PX)).abs() < 1e-12);
    // dragging right swings the eye to the left around the target, so the scene turns like a
    // turntable pushed to the right: a point right of the target moves away (depth grows)
    let mut c = Camera::default();
    let p = c.target() + c.view().right * 0.5;
    let (_, _, d0) = c.project(&p).unwrap();
    c.orbit(20.0, 0.0);
    let (_, _, d1) = c.project(&p).unwrap();
    assert!(
        d1 > d0,
        "right-hand point moves away when dragging right: {d0} → {d1}"
    );
    // NaN drags are ignored
    let before = c.clone();
    c.orbit(f64::NAN, 1.0);
    assert_eq!(c, before);
}

#[test]
fn zoom_scales_distance_and_is_clamped() {
    let mut c = Camera::default();
    let d = c.distance();
    c.zoom(2.0);
    assert!((c.distance() - d / 2.0).abs() < 1e-12);
    c.zoom(0.5);
    assert!((c.distance() - d).abs() < 1e-12);
    c.zoom(1e9);
    assert_eq!(c.distance(), Camera::MIN_DISTANCE);
    c.zoom(1e-9);
    assert_eq!(c.distance(), Camera::MAX_DISTANCE);
    for bad in [0.0, -2.0, f64::NAN, f64::INFINITY] {
        c.zoom(bad);
        assert_eq!(c.distance(), Camera::MAX_DISTANCE, "factor {bad} ignored");
    }
    c.set_distance(-5.0);
    assert_eq!(c.distance(), Camera::MIN_DISTANCE);
}

#[test]
fn pan_makes_the_target_follow_the_cursor() {
    for dpr in [1.0, 2.0] {
        let mut c = Camera::new(800.0, 600.0, dpr);
        let old_target = c.target();
        c.pan(30.0, -12.0);
        let (x, y, _) = c.project(&old_target).unwrap();
        // the old target sits under the cursor: moved 30 css px right and 12 up
        assert!((x - (400.0 + 30.0) * dpr).abs() < 1e-6, "x = {x}");
        assert!((y - (300.0 - 12.0) * dpr).abs() < 1e-6, "y = {y}");
        assert!((c.distance() - Camera::new(800.0, 600.0, dpr).distance()).abs() < 1e-12);
    }
}

#[test]
fn reset_restores_the_default_view_but_keeps_the_viewport() {
    let mut c = Camera::new(500.0, 400.0, 2.0);
    let fresh = c.clone();
    c.orbit(300.0, 80.0);
    c.pan(40.0, 40.0);
    c.zoom(3.0);
    assert_ne!(c, fresh);
    c.reset();
    assert_eq!(c, fresh);
    assert_eq!(c.device_size(), (1000, 800));
}

#[test]
fn default_view_frames_the_reach_and_the_pedestal_foot() {
    // wide, square and tall viewports
    for &(w, h) in &[(1200.0, 500.0), (600.0, 600.0), (400.0, 900.0)] {
        let c = Camera::new(w, h, 1.0);
        let mut pts = vec![
            v(0.0, 0.0, -0.672),
            v(0.135, 0.0, -0.672),
            v(0.0, -0.135, -0.672),
        ];
        // the upper half of the reach, ~0.96 m around the shoulder, squeezed sideways to
        // SIDE_REACH (an arm stretched out past it widens the view: tests/framing.rs)
        let side = 0.96 * puma_view::SIDE_REACH;
        for k in 0..16 {
            let a = k as f64 * core::f64::consts::TAU / 16.0;
            pts.push(v(side * a.cos(), side * a.sin(), 0.0));
            pts.push(v(0.0, side * a.cos(), 0.96 * a.sin().abs()));
            pts.push(v(side * a.cos(), 0.0, 0.96 * a.sin().abs()));
        }
        for p in &pts {
            let (x, y, _) = c.project(p).unwrap();
            assert!(
                (0.0..=w).contains(&x) && (0.0..=h).contains(&y),
                "{p:?} at ({x}, {y}) in {w}x{h}"
            );
        }
    }
}

#[test]
fn resize_scales_the_projection_with_dpr() {
    let p = v(0.3, 0.4, 0.2);
    let mut c = Camera::new(700.0, 500.0, 1.0);
    let (x1, y1, d1) = c.project(&p).unwrap();
    c.resize(700.0, 500.0, 2.0);
    let (x2, y2, d2) = c.project(&p).unwrap();
    assert!((x2 - 2.0 * x1).abs() < 1e-9 && (y2 - 2.0 * y1).abs() < 1e-9);
    assert_eq!(d1, d2);
    c.resize(f64::NAN, -3.0, 100.0);
    assert_eq!((c.css_width(), c.css_height(), c.dpr()), (1.0, 1.0, 8.0));
}

#[test]
fn huge_pans_and_zooms_keep_the_camera_finite_and_clamped() {
    // zoom(1e308), pan(1e308, 0) once gave the arm's bounds a width of Infinity.
    let mut c = Camera::new(800.0, 600.0, 1.0);
    for x in [1e308, -1e308, f64::MAX, 1e20, -1e12] {
        c.zoom(x.abs());
        c.pan(x, -x);
        c.pan(x, x);
        let t = c.target();
        assert!(
            t.iter()
                .all(|v| v.is_finite() && v.abs() <= Camera::MAX_TARGET),
            "{t:?}"
        );
        assert!(c.distance() >= Camera::MIN_DISTANCE && c.distance() <= Camera::MAX_DISTANCE);
        let (px, py, _) = c.project(&t).expect("the target is in front");
        assert!(px.is_finite() && py.is_finite());
    }
    c.set_target(Vector3::new(1e300, -1e300, 3.0));
    assert_eq!(
        c.target(),
        Vector3::new(Camera::MAX_TARGET, -Camera::MAX_TARGET, 3.0)
    );
}
