//! `ViewState`: everything a viewer handle owns, with a dirty flag for redraw-on-change.

use std::collections::VecDeque;

use nalgebra::{Matrix4, Vector3};

use crate::camera::Camera;
use crate::display::DisplayList;
use crate::options::SceneOptions;
use crate::scene::{ArmPose, Scene};

/// The state behind one 3D view: camera, options, the current pose and the tip trail, plus a
/// dirty flag. Every mutator that changes what would be drawn sets the flag; [`ViewState::build`]
/// clears it. A render loop therefore only needs:
///
/// ```
/// # use puma_view::ViewState;
/// let mut state = ViewState::new(640.0, 480.0, 2.0);
/// if state.needs_redraw() {
///     let list = state.build();
///     // backend: puma_view::canvas::draw(&ctx, &list);
///     # assert!(!list.is_empty());
/// }
/// assert!(!state.needs_redraw());
/// ```
#[derive(Debug, Clone)]
pub struct ViewState {
    camera: Camera,
    options: SceneOptions,
    trail: VecDeque<Vector3<f64>>,
    max_trail: usize,
    pose: ArmPose,
    dirty: bool,
}

impl ViewState {
    /// Default trail capacity, points (oldest dropped first).
    pub const DEFAULT_MAX_TRAIL: usize = 2000;
    /// Trail points closer than this (metres) to the previous point are not recorded, so an idle
    /// arm does not fill the trail.
    pub const TRAIL_MIN_STEP: f64 = 1e-4;

    /// A state with the default camera for a `css_width × css_height` CSS px viewport at `dpr`,
    /// default options, the degenerate default pose and an empty trail. Starts dirty.
    #[must_use]
    pub fn new(css_width: f64, css_height: f64, dpr: f64) -> Self {
        Self {
            camera: Camera::new(css_width, css_height, dpr),
            options: SceneOptions::default(),
            trail: VecDeque::new(),
            max_trail: Self::DEFAULT_MAX_TRAIL,
            pose: ArmPose::default(),
            dirty: true,
        }
    }

    /// The camera.
    #[must_use]
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// Mutable camera access; marks the view dirty.
    pub fn camera_mut(&mut self) -> &mut Camera {
        self.dirty = true;
        &mut self.camera
    }

    /// The scene options.
    #[must_use]
    pub fn options(&self) -> &SceneOptions {
        &self.options
    }

    /// Mutable options access; marks the view dirty.
    pub fn options_mut(&mut self) -> &mut SceneOptions {
        self.dirty = true;
        &mut self.options
    }

    /// Replace the options (dirty only if they differ).
    pub fn set_options(&mut self, options: SceneOptions) {
        if options != self.options {
            self.options = options;
            self.dirty = true;
        }
    }

    /// The current pose.
    #[must_use]
    pub fn pose(&self) -> &ArmPose {
        &self.pose
    }

    /// Set the pose (dirty only if it differs from the current one).
    pub fn set_pose(&mut self, pose: ArmPose) {
        if pose != self.pose {
            self.pose = pose;
            self.dirty = true;
        }
    }

    /// Set (or clear with `None`) the ghost / target tool frame, relative to frame 0.
    pub fn set_ghost(&mut self, ghost: Option<Matrix4<f64>>) {
        if ghost != self.options.ghost {
            self.options.ghost = ghost;
            self.dirty = true;
        }
    }

    /// Append a world point (metres) to the trail. Non-finite points and points within
    /// [`ViewState::TRAIL_MIN_STEP`] of the last one are ignored; beyond the capacity the oldest
    /// point is dropped. Returns whether the point was recorded.
    pub fn push_trail_point(&mut self, p: Vector3<f64>) -> bool {
        if !p.iter().all(|c| c.is_finite()) {
            return false;
        }
        if let Some(last) = self.trail.back() {
            if (last - p).norm() < Self::TRAIL_MIN_STEP {
                return false;
            }
        }
        if self.max_trail == 0 {
            return false;
        }
        while self.trail.len() >= self.max_trail {
            self.trail.pop_front();
        }
        self.trail.push_back(p);
        self.dirty = true;
        true
    }

    /// Append the current tool-frame origin (world) to the trail; see
    /// [`ViewState::push_trail_point`].
    pub fn record_tip(&mut self) -> bool {
        let tip = self.pose.origin(6);
        self.push_trail_point(tip)
    }

    /// Forget the trail.
    pub fn clear_trail(&mut self) {
        if !self.trail.is_empty() {
            self.trail.clear();
            self.dirty = true;
        }
    }

    /// Number of trail points held.
    #[must_use]
    pub fn trail_len(&self) -> usize {
        self.trail.len()
    }

    /// Set the trail capacity (points); excess oldest points are dropped.
    pub fn set_max_trail(&mut self, max: usize) {
        self.max_trail = max;
        while self.trail.len() > max {
            self.trail.pop_front();
            self.dirty = true;
        }
    }

    /// [`Camera::orbit`] by a drag in CSS px; marks dirty.
    pub fn orbit(&mut self, dx_px: f64, dy_px: f64) {
        self.camera.orbit(dx_px, dy_px);
        self.dirty = true;
    }

    /// [`Camera::pan`] by a drag in CSS px; marks dirty.
    pub fn pan(&mut self, dx_px: f64, dy_px: f64) {
        self.camera.pan(dx_px, dy_px);
        self.dirty = true;
    }

    /// [`Camera::zoom`] (`factor > 1` moves closer); marks dirty.
    pub fn zoom(&mut self, factor: f64) {
        self.camera.zoom(factor);
        self.dirty = true;
    }

    /// [`Camera::reset`]: the default view of the arm; marks dirty.
    pub fn reset_view(&mut self) {
        self.camera.reset();
        self.dirty = true;
    }

    /// [`Camera::resize`] to `css_w × css_h` CSS px at `dpr`; marks dirty when anything changed.
    pub fn resize(&mut self, css_w: f64, css_h: f64, dpr: f64) {
        let before = (
            self.camera.css_width(),
            self.camera.css_height(),
            self.camera.dpr(),
        );
        self.camera.resize(css_w, css_h, dpr);
        if before
            != (
                self.camera.css_width(),
                self.camera.css_height(),
                self.camera.dpr(),
            )
        {
            self.dirty = true;
        }
    }

    /// Force the next [`ViewState::needs_redraw`] to be true (e.g. after the canvas was cleared
    /// by the browser).
    pub fn mark_dirty(&mut self) {
        self.dirty = true;
    }

    /// True when something changed since the last [`ViewState::build`].
    #[must_use]
    pub fn needs_redraw(&self) -> bool {
        self.dirty
    }

    /// Build the display list for the current state and clear the dirty flag.
    pub fn build(&mut self) -> DisplayList {
        self.dirty = false;
        let trail = self.trail.make_contiguous();
        Scene::build(&self.pose, &self.camera, &self.options, trail)
    }
}

impl Default for ViewState {
    /// [`ViewState::new`] for 800 × 600 CSS px at DPR 1.
    fn default() -> Self {
        Self::new(800.0, 600.0, 1.0)
    }
}
