//! The orbit camera: a perspective camera looking at a target point from a distance, an
//! azimuth and an elevation, world z up.

use crate::clamp;
use crate::framing::Reach;
use nalgebra::Vector3;

/// A perspective orbit camera around a target point, world z up.
///
/// Conventions:
/// - world coordinates in metres, z up (the arm's base frame when `ArmPose::base` is identity);
/// - the eye sits at `target + distance · (cos el · cos az, cos el · sin az, sin el)`, so
///   azimuth is measured in the world x-y plane from +x towards +y, and elevation is the angle
///   above the x-y plane (both radians);
/// - the viewport is `css_width × css_height` CSS pixels at `dpr` device pixels per CSS pixel;
///   **every screen coordinate this crate produces is in device pixels**, origin at the top-left
///   corner, x right, y down;
/// - `fov_y` is the full vertical field of view (radians).
///
/// Setters clamp: distance to [`Camera::MIN_DISTANCE`, `Camera::MAX_DISTANCE`], elevation to
/// ±[`Camera::MAX_ELEVATION`] (so the view never flips over the pole), the field of view to
/// 5°–120°, the viewport to at least 1×1 CSS px and the DPR to 0.25–8.
#[derive(Debug, Clone, PartialEq)]
pub struct Camera {
    target: Vector3<f64>,
    distance: f64,
    azimuth: f64,
    elevation: f64,
    fov_y: f64,
    css_width: f64,
    css_height: f64,
    dpr: f64,
}

/// A camera frozen for one frame: eye position, orthonormal view basis and the pinhole
/// projection constants, all precomputed so that projecting a point is a handful of
/// multiply-adds. Obtain it with [`Camera::view`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Eye position, world metres.
    pub eye: Vector3<f64>,
    /// Unit vector pointing right on screen, world coordinates.
    pub right: Vector3<f64>,
    /// Unit vector pointing up on screen, world coordinates.
    pub up: Vector3<f64>,
    /// Unit viewing direction (from the eye into the scene), world coordinates.
    pub forward: Vector3<f64>,
    /// Focal length in device pixels (`height_px / 2 / tan(fov_y / 2)`).
    pub focal_px: f64,
    /// Viewport centre x, device px.
    pub cx: f64,
    /// Viewport centre y, device px.
    pub cy: f64,
    /// Near-plane depth, metres: points with a smaller view depth are not projected.
    pub near: f64,
    /// Device pixels per CSS pixel.
    pub dpr: f64,
}

impl View {
    /// World point → view coordinates `(x right, y up, z depth along forward)`, metres.
    #[inline]
    #[must_use]
    pub fn to_view(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let d = p - self.eye;
        Vector3::new(d.dot(&self.right), d.dot(&self.up), d.dot(&self.forward))
    }

    /// View coordinates → device pixels. The caller guarantees `v.z >= near`.
    #[inline]
    #[must_use]
    pub fn view_to_screen(&self, v: &Vector3<f64>) -> (f64, f64) {
        let s = self.focal_px / v.z;
        (self.cx + v.x * s, self.cy - v.y * s)
    }

    /// World point → `(x_px, y_px, depth_m)`, or `None` when the point is behind the near plane.
    #[inline]
    #[must_use]
    pub fn project(&self, p: &Vector3<f64>) -> Option<(f64, f64, f64)> {
        let v = self.to_view(p);
        if v.z < self.near || !v.z.is_finite() {
            return None;
        }
        let (x, y) = self.view_to_screen(&v);
        Some((x, y, v.z))
    }

    /// Size in device px of a world length `len_m` seen face-on at view depth `depth_m`.
    #[inline]
    #[must_use]
    pub fn px_at_depth(&self, len_m: f64, depth_m: f64) -> f64 {
        self.focal_px * len_m / depth_m.max(self.near)
    }

    /// Rotate a direction given in view coordinates (x right, y up, z towards the viewer)
    /// into world coordinates.
    #[inline]
    #[must_use]
    pub fn view_dir_to_world(&self, d: &Vector3<f64>) -> Vector3<f64> {
        self.right * d.x + self.up * d.y - self.forward * d.z
    }
}

impl Camera {
    /// Closest allowed eye–target distance, metres.
    pub const MIN_DISTANCE: f64 = 0.25;
    /// Farthest allowed eye–target distance, metres.
    pub const MAX_DISTANCE: f64 = 25.0;
    /// Largest |coordinate| of the target, metres (10⁷): ten times farther than any robot's
    /// base may be (`puma_kinematics::MAX_TRANSLATION`), and near enough that every point of
    /// the scene projects to finite pixels. [`Camera::pan`] and [`Camera::set_target`] clamp
    /// to it.
    pub const MAX_TARGET: f64 = 1e7;
    /// Largest |elevation|, radians (85°): keeps the view basis well defined.
    pub const MAX_ELEVATION: f64 = 85.0 * core::f64::consts::PI / 180.0;
    /// The largest drag [`Camera::pan`] takes along each axis, CSS px (10⁹, far more than
    /// moves the target to [`Camera::MAX_TARGET`]): a larger one is taken as this, so that the
    /// move stays finite and the target ends clamped instead of unchanged.
    pub const MAX_PAN_PX: f64 = 1e9;
    /// Near-plane depth, metres.
    pub const NEAR: f64 = 0.02;
    /// Orbit sensitivity, radians per CSS pixel dragged (0.5°/px).
    pub const ORBIT_RAD_PER_PX: f64 = 0.5 * core::f64::consts::PI / 180.0;

    /// A look-at point for the PUMA560 (metres, base frame): the shoulder, roughly halfway
    /// between the floor (−0.672 m) and the top of the reach (≈ +0.92 m). The default view
    /// ([`Camera::reset`]) aims at the middle of the framed reach instead.
    pub const DEFAULT_TARGET: [f64; 3] = [0.0, 0.0, 0.0];
    /// Radius (m) of a sphere around the shoulder that holds the whole arm (it reaches ≈ 0.97 m
    /// with its flange), for [`Camera::fit`]; the default view frames the reach more tightly.
    pub const DEFAULT_FIT_RADIUS: f64 = 1.1;
    /// Default azimuth, radians (−55°: looking from the front-right, +x towards the viewer).
    pub const DEFAULT_AZIMUTH: f64 = -55.0 * core::f64::consts::PI / 180.0;
    /// Default elevation, radians (22°).
    pub const DEFAULT_ELEVATION: f64 = 22.0 * core::f64::consts::PI / 180.0;
    /// Default vertical field of view, radians (40°).
    pub const DEFAULT_FOV_Y: f64 = 40.0 * core::f64::consts::PI / 180.0;

    /// A camera with the default PUMA560 view ([`Camera::reset`]) for a viewport of
    /// `css_width × css_height` CSS px at `dpr` device px per CSS px.
    #[must_use]
    pub fn new(css_width: f64, css_height: f64, dpr: f64) -> Self {
        let mut c = Self {
            target: Vector3::from(Self::DEFAULT_TARGET),
            distance: 3.0,
            azimuth: Self::DEFAULT_AZIMUTH,
            elevation: Self::DEFAULT_ELEVATION,
            fov_y: Self::DEFAULT_FOV_Y,
            css_width: 1.0,
            css_height: 1.0,
            dpr: 1.0,
        };
        c.resize(css_width, css_height, dpr);
        c.reset();
        c
    }

    /// Restore the default view of the paper's PUMA560: azimuth, elevation, field of view, and
    /// the target and distance that frame its reach ([`Camera::frame`] of [`Reach::puma560`]) in
    /// the current viewport. The viewport size and DPR are kept. [`crate::ViewState`] frames
    /// the reach of the model it is showing instead.
    pub fn reset(&mut self) {
        self.reset_orientation();
        self.frame(&Reach::puma560());
    }

    /// Restore the default azimuth, elevation and field of view only.
    pub fn reset_orientation(&mut self) {
        self.azimuth = Self::DEFAULT_AZIMUTH;
        self.elevation = Self::DEFAULT_ELEVATION;
        self.fov_y = Self::DEFAULT_FOV_Y;
    }

    /// Aim at `center` and pick the distance at which a sphere of `radius` metres just fits the
    /// narrower of the horizontal and vertical fields of view (clamped distance).
    pub fn fit(&mut self, center: Vector3<f64>, radius: f64) {
        self.target = center;
        let half = 0.5 * self.fov_y.min(self.fov_x());
        self.set_distance(radius.abs() / half.sin());
    }

    /// Horizontal field of view, radians, from `fov_y` and the viewport aspect ratio.
    #[must_use]
    pub fn fov_x(&self) -> f64 {
        2.0 * ((0.5 * self.fov_y).tan() * self.css_width / self.css_height).atan()
    }

    /// Rotate the view by a mouse drag of `(dx_px, dy_px)` CSS pixels: dragging right turns the
    /// scene to the right (azimuth decreases), dragging down tilts the view down onto the arm
    /// from above (elevation increases). [`Camera::ORBIT_RAD_PER_PX`] radians per pixel;
    /// elevation clamped to ±[`Camera::MAX_ELEVATION`]; azimuth wrapped to (−π, π].
    pub fn orbit(&mut self, dx_px: f64, dy_px: f64) {
        if !(dx_px.is_finite() && dy_px.is_finite()) {
            return;
        }
        self.set_azimuth(self.azimuth - dx_px * Self::ORBIT_RAD_PER_PX);
        self.set_elevation(self.elevation + dy_px * Self::ORBIT_RAD_PER_PX);
    }

    /// Move the target in the view plane by a drag of `(dx_px, dy_px)` CSS pixels so that the
    /// point under the cursor at the target's depth follows the cursor (drag right → scene moves
    /// right). The target stays within ±[`Camera::MAX_TARGET`].
    pub fn pan(&mut self, dx_px: f64, dy_px: f64) {
        if !(dx_px.is_finite() && dy_px.is_finite()) {
            return;
        }
        let v = self.view();
        // metres per CSS px at the target depth
        let m_per_px = self.distance * v.dpr / v.focal_px;
        // Each pixel count clamped first, so that the sum stays finite.
        let (dx, dy) = (
            clamp(dx_px, -Self::MAX_PAN_PX, Self::MAX_PAN_PX),
            clamp(dy_px, -Self::MAX_PAN_PX, Self::MAX_PAN_PX),
        );
        self.set_target(self.target + (-v.right * dx + v.up * dy) * m_per_px);
    }

    /// Zoom by `factor`: `factor > 1` moves closer (distance ÷ factor), `factor < 1` moves
    /// away. Non-positive or non-finite factors are ignored; the distance is clamped.
    pub fn zoom(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            self.set_distance(self.distance / factor);
        }
    }

    /// Set the viewport: `css_width × css_height` CSS px (each at least 1) and `dpr` device px per
    /// CSS px (0.25–8; non-finite values become 1).
    pub fn resize(&mut self, css_width: f64, css_height: f64, dpr: f64) {
        let clean = |v: f64, lo: f64, hi: f64, dflt: f64| {
            if v.is_finite() {
                clamp(v, lo, hi)
            } else {
                dflt
            }
        };
        self.css_width = clean(css_width, 1.0, 1.0e5, 1.0);
        self.css_height = clean(css_height, 1.0, 1.0e5, 1.0);
        self.dpr = clean(dpr, 0.25, 8.0, 1.0);
    }

    /// Project a world point (metres) to `(x_px, y_px, depth_m)` in **device** pixels, origin at the
    /// top-left, y down; `depth_m` is the distance along the viewing direction. `None` when the
    /// point lies behind the near plane ([`Camera::NEAR`]), i.e. behind or too close to the eye.
    #[must_use]
    pub fn project(&self, p: &Vector3<f64>) -> Option<(f64, f64, f64)> {
        self.view().project(p)
    }

    /// Freeze the camera into a [`View`] for projecting many points.
    #[must_use]
    pub fn view(&self) -> View {
        let (se, ce) = self.elevation.sin_cos();
        let (sa, ca) = self.azimuth.sin_cos();
        let back = Vector3::new(ce * ca, ce * sa, se); // target → eye, unit
        let eye = self.target + back * self.distance;
        let forward = -back;
        // forward × z: horizontal, non-zero because |elevation| < 90°
        let right = Vector3::new(-sa, ca, 0.0);
        let up = right.cross(&forward);
        let h_px = self.css_height * self.dpr;
        View {
            eye,
            right,
            up,
            forward,
            focal_px: 0.5 * h_px / (0.5 * self.fov_y).tan(),
            cx: 0.5 * self.css_width * self.dpr,
            cy: 0.5 * h_px,
            near: Self::NEAR,
            dpr: self.dpr,
        }
    }

    /// Eye position, world metres.
    #[must_use]
    pub fn eye(&self) -> Vector3<f64> {
        self.view().eye
    }

    /// Look-at point, world metres.
    #[must_use]
    pub fn target(&self) -> Vector3<f64> {
        self.target
    }

    /// Set the look-at point (world metres), each coordinate clamped to
    /// ±[`Camera::MAX_TARGET`]; non-finite input is ignored.
    pub fn set_target(&mut self, target: Vector3<f64>) {
        if target.iter().all(|c| c.is_finite()) {
            self.target = target.map(|c| clamp(c, -Self::MAX_TARGET, Self::MAX_TARGET));
        }
    }

    /// Eye–target distance, metres.
    #[must_use]
    pub fn distance(&self) -> f64 {
        self.distance
    }

    /// Set the eye–target distance (metres), clamped to
    /// [`Camera::MIN_DISTANCE`]..=[`Camera::MAX_DISTANCE`]; NaN is ignored.
    pub fn set_distance(&mut self, d: f64) {
        if !d.is_nan() {
            self.distance = clamp(d, Self::MIN_DISTANCE, Self::MAX_DISTANCE);
        }
    }

    /// Azimuth, radians in (−π, π], from world +x towards +y.
    #[must_use]
    pub fn azimuth(&self) -> f64 {
        self.azimuth
    }

    /// Set the azimuth (radians; wrapped to (−π, π]); non-finite input is ignored.
    pub fn set_azimuth(&mut self, az: f64) {
        if az.is_finite() {
            let tau = core::f64::consts::TAU;
            let mut a = az.rem_euclid(tau);
            if a > core::f64::consts::PI {
                a -= tau;
            }
            self.azimuth = a;
        }
    }

    /// Elevation above the world x-y plane, radians.
    #[must_use]
    pub fn elevation(&self) -> f64 {
        self.elevation
    }

    /// Set the elevation (radians), clamped to ±[`Camera::MAX_ELEVATION`]; NaN is ignored.
    pub fn set_elevation(&mut self, el: f64) {
        if !el.is_nan() {
            self.elevation = clamp(el, -Self::MAX_ELEVATION, Self::MAX_ELEVATION);
        }
    }

    /// Vertical field of view, radians.
    #[must_use]
    pub fn fov_y(&self) -> f64 {
        self.fov_y
    }

    /// Set the vertical field of view (radians), clamped to 5°–120°; NaN is ignored.
    pub fn set_fov_y(&mut self, fov: f64) {
        if !fov.is_nan() {
            self.fov_y = clamp(fov, 5f64.to_radians(), 120f64.to_radians());
        }
    }

    /// Viewport width, CSS px.
    #[must_use]
    pub fn css_width(&self) -> f64 {
        self.css_width
    }

    /// Viewport height, CSS px.
    #[must_use]
    pub fn css_height(&self) -> f64 {
        self.css_height
    }

    /// Device pixels per CSS pixel.
    #[must_use]
    pub fn dpr(&self) -> f64 {
        self.dpr
    }

    /// Viewport size in device pixels, rounded — what the canvas's `width`/`height` attributes
    /// should be set to.
    #[must_use]
    pub fn device_size(&self) -> (u32, u32) {
        let w = (self.css_width * self.dpr).round().max(1.0);
        let h = (self.css_height * self.dpr).round().max(1.0);
        (w as u32, h as u32)
    }
}

impl Default for Camera {
    /// The default view in an 800 × 600 CSS px viewport at DPR 1.
    fn default() -> Self {
        Self::new(800.0, 600.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn view_basis_is_orthonormal_and_right_handed() {
        let mut c = Camera::default();
        for (az, el) in [(0.3, 0.2), (-2.0, 1.4), (3.0, -1.2)] {
            c.set_azimuth(az);
            c.set_elevation(el);
            let v = c.view();
            assert!((v.right.norm() - 1.0).abs() < 1e-12);
            assert!((v.up.norm() - 1.0).abs() < 1e-12);
            assert!(v.right.dot(&v.up).abs() < 1e-12);
            assert!(v.right.dot(&v.forward).abs() < 1e-12);
            // right × up points back towards the viewer
            assert!((v.right.cross(&v.up) + v.forward).norm() < 1e-12);
            assert!(v.up.z > 0.0, "screen up has a world-up component");
        }
    }

    #[test]
    fn azimuth_wraps() {
        let mut c = Camera::default();
        c.set_azimuth(3.0 * core::f64::consts::PI);
        assert!((c.azimuth() - core::f64::consts::PI).abs() < 1e-12);
        c.set_azimuth(-0.5 - core::f64::consts::TAU);
        assert!((c.azimuth() + 0.5).abs() < 1e-12);
    }
}
