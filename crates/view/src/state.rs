//! `ViewState`: everything a viewer handle owns, with a dirty flag for redraw-on-change.

use std::collections::VecDeque;

use nalgebra::{Matrix4, Vector3};

use crate::camera::Camera;
use crate::display::{DisplayList, Part, Rect};
use crate::framing::Reach;
use crate::ghosts::{GhostArm, GhostArmError, MAX_GHOST_ARMS};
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
    /// The reach the default view frames (of the last pose, or the PUMA560's before one).
    reach: Reach,
    /// True until the user orbits, pans or zooms: the view then re-frames the reach on every
    /// resize and model change. `reset_view`/`fit` set it again.
    auto_frame: bool,
    /// The camera that frames the reach alone, for this reach, viewport and default
    /// orientation: what every pose inside it is shown with. `None` after the reach, the
    /// viewport or the orientation changed (it is framed again on the next use).
    reach_view: Option<Camera>,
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
            reach: Reach::puma560(),
            auto_frame: true,
            reach_view: None,
            dirty: true,
        }
    }

    /// The reach the default view frames: [`Reach::of_pose`] of the current pose, or
    /// [`Reach::puma560`] before a usable pose was set.
    #[must_use]
    pub fn reach(&self) -> &Reach {
        &self.reach
    }

    /// Whether the camera is still the default framing (no orbit, pan, zoom or `camera_mut`
    /// since the last [`ViewState::new`], [`ViewState::reset_view`] or [`ViewState::fit`]):
    /// then every resize and every change of the model's reach re-frames it.
    #[must_use]
    pub fn is_auto_framed(&self) -> bool {
        self.auto_frame
    }

    /// Re-frame: the default orientation and [`Camera::frame`] of the current reach, widened
    /// for the arm and the ghost arms where they stick out of it, and keep re-framing on
    /// resize, pose, ghost and model changes until the user moves the camera. Same as [`ViewState::reset_view`].
    pub fn fit(&mut self) {
        self.camera.reset_orientation();
        self.reach_view = None;
        self.frame_now();
        self.auto_frame = true;
        self.dirty = true;
    }

    /// Frame the reach ([`Camera::frame`]), the arm as it is now and its ghost arms: where the
    /// reach is squeezed sideways ([`crate::SIDE_REACH`], a square or portrait canvas) or cut
    /// at the shoulder's height, an arm or a ghost arm (an IK solution reaching down behind
    /// the pedestal) sticking out of it widens the view just enough to stay whole, and the view
    /// closes in again as it comes back or the ghosts go.
    fn frame_now(&mut self) {
        // the reach's own framing, once per reach and viewport: a slider drag or a playback
        // calls this for every pose, and nearly every pose fits it
        let reach_view = self.reach_view.get_or_insert_with(|| {
            let mut c = self.camera.clone();
            c.frame_points(
                &self.reach.envelope(),
                &self.reach.center,
                crate::framing::FRAME_MARGIN,
            );
            c
        });
        self.camera = reach_view.clone();
        let mut arm = Vec::with_capacity(57 * (1 + self.options.ghost_arms.len()));
        let ghosts = self.options.ghost_arms.iter().take(MAX_GHOST_ARMS);
        for pose in core::iter::once(&self.pose).chain(ghosts.map(|g| &g.pose)) {
            if pose.is_finite() {
                crate::framing::drawn_extent(pose, &self.options, &mut arm);
            }
        }
        // only an arm that sticks out of the reach's framing moves the camera
        let (w, h) = self.camera.device_size();
        let inside = |p: &Vector3<f64>| {
            self.camera.project(p).is_some_and(|(x, y, _)| {
                (0.0..=f64::from(w)).contains(&x) && (0.0..=f64::from(h)).contains(&y)
            })
        };
        if !arm.iter().all(inside) {
            let mut points = self.reach.envelope();
            points.extend(arm);
            self.camera
                .frame_points(&points, &self.reach.center, crate::framing::FRAME_MARGIN);
        }
    }

    /// Recompute the reach from the pose and options; re-frame if it changed and the view is
    /// auto-framed.
    fn update_reach(&mut self) {
        let reach = Reach::of_pose(&self.pose, &self.options).unwrap_or_else(|| Reach {
            floor_z: self.options.drawn_floor_z(),
            ..Reach::puma560()
        });
        let moved = (reach.center - self.reach.center).norm()
            + (reach.radius - self.reach.radius).abs()
            + (reach.floor_z - self.reach.floor_z).abs()
            + (reach.foot_radius - self.reach.foot_radius).abs();
        // a new pose of the same model gives the same reach up to rounding: no re-framing
        if moved.is_nan() || moved >= 1e-9 {
            self.reach = reach;
            self.reach_view = None;
            if self.auto_frame {
                self.frame_now();
                self.dirty = true;
            }
        }
    }

    /// The camera.
    #[must_use]
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// Mutable camera access; marks the view dirty and ends auto-framing (the caller is placing
    /// the camera).
    pub fn camera_mut(&mut self) -> &mut Camera {
        self.dirty = true;
        self.auto_frame = false;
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

    /// Replace the options (dirty only if they differ); the reach follows their floor and
    /// shape sizes. (Changes made through [`ViewState::options_mut`] reach the framing at the
    /// next pose, resize or fit.)
    pub fn set_options(&mut self, options: SceneOptions) {
        if options != self.options {
            self.options = options;
            self.dirty = true;
            self.update_reach();
        }
    }

    /// The current pose.
    #[must_use]
    pub fn pose(&self) -> &ArmPose {
        &self.pose
    }

    /// Set the pose (dirty only if it differs from the current one). A pose of another model
    /// (other link lengths, tool or base) changes the reach, which an auto-framed view
    /// re-frames; poses of one model inside the framed reach never move the camera, and one
    /// that sticks out of it (stretched sideways in a portrait canvas) widens an auto-framed
    /// view just enough.
    pub fn set_pose(&mut self, pose: ArmPose) {
        if pose != self.pose {
            self.pose = pose;
            self.dirty = true;
            let reach = self.reach;
            self.update_reach();
            if self.auto_frame && self.reach == reach {
                self.frame_now();
            }
        }
    }

    /// Set what is known of the arm's limits, contacts and singularities
    /// ([`SceneOptions::status`]); dirty only if it differs.
    pub fn set_status(&mut self, status: crate::status::ArmStatus) {
        if status != self.options.status {
            self.options.status = status;
            self.dirty = true;
        }
    }

    /// Set the singularity labels' words (wrist, elbow, shoulder); dirty only if they differ.
    pub fn set_singularity_names(&mut self, names: [String; 3]) {
        let names = names.map(std::borrow::Cow::Owned);
        if names != self.options.singularity_names {
            self.options.singularity_names = names;
            self.dirty = true;
        }
    }

    /// Set (or clear with `None`) the goal frame, relative to frame 0 (`SceneOptions::goal`).
    pub fn set_goal(&mut self, goal: Option<Matrix4<f64>>) {
        if goal != self.options.goal {
            self.options.goal = goal;
            self.dirty = true;
        }
    }

    /// Replace the ghost arms. Refused, leaving the current ones, when there are more than
    /// [`MAX_GHOST_ARMS`] or one has a non-finite frame. An auto-framed view keeps them in
    /// frame as it keeps the arm (see [`ViewState::fit`]).
    pub fn set_ghost_arms(&mut self, arms: Vec<GhostArm>) -> Result<(), GhostArmError> {
        if arms.len() > MAX_GHOST_ARMS {
            return Err(GhostArmError::TooMany {
                count: arms.len(),
                max: MAX_GHOST_ARMS,
            });
        }
        if let Some(index) = arms.iter().position(|g| !g.pose.is_finite()) {
            return Err(GhostArmError::NotFinite { index });
        }
        if arms != self.options.ghost_arms {
            let moved = arms.len() != self.options.ghost_arms.len()
                || arms
                    .iter()
                    .zip(&self.options.ghost_arms)
                    .any(|(a, b)| a.pose != b.pose);
            self.options.ghost_arms = arms;
            self.dirty = true;
            // a new highlight changes no extent: the camera stays put while a row is hovered
            if moved && self.auto_frame {
                self.frame_now();
            }
        }
        Ok(())
    }

    /// Remove every ghost arm (an auto-framed view closes in on the arm again).
    pub fn clear_ghost_arms(&mut self) {
        if !self.options.ghost_arms.is_empty() {
            self.options.ghost_arms.clear();
            self.dirty = true;
            if self.auto_frame {
                self.frame_now();
            }
        }
    }

    /// The ghost arms drawn.
    #[must_use]
    pub fn ghost_arms(&self) -> &[GhostArm] {
        &self.options.ghost_arms
    }

    /// Index of the topmost ghost arm drawn under the point `(x, y)` in **CSS** px (origin
    /// top-left), or `None` ([`DisplayList::ghost_arm_at`] on the current scene).
    #[must_use]
    pub fn ghost_arm_at(&self, css_x: f64, css_y: f64) -> Option<usize> {
        if self.options.ghost_arms.is_empty() {
            return None;
        }
        let dpr = self.camera.dpr();
        self.scene().ghost_arm_at(css_x * dpr, css_y * dpr)
    }

    /// The bounding box, **CSS** px, of the arm as drawn now: its pedestal, links and joints
    /// ([`Part::is_arm`]; not the floor, grid, shadow, trail, triads, labels or ghost arms), or
    /// `None` when none of it is drawn.
    #[must_use]
    pub fn arm_bounds(&self) -> Option<Rect> {
        let dpr = self.camera.dpr();
        self.scene().bounds(Part::is_arm).map(|r| Rect {
            x: r.x / dpr,
            y: r.y / dpr,
            width: r.width / dpr,
            height: r.height / dpr,
        })
    }

    /// The arm part drawn topmost at device px `(x, y)` now ([`DisplayList::arm_part_at`]).
    pub(crate) fn scene_part_at(&self, x: f64, y: f64) -> Option<Part> {
        self.scene().arm_part_at(x, y)
    }

    /// The display list of the current state, without touching the dirty flag.
    fn scene(&self) -> DisplayList {
        let (a, b) = self.trail.as_slices();
        if b.is_empty() {
            Scene::build(&self.pose, &self.camera, &self.options, a)
        } else {
            let trail: Vec<Vector3<f64>> = self.trail.iter().copied().collect();
            Scene::build(&self.pose, &self.camera, &self.options, &trail)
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
        let tip = self.pose.origin(self.pose.joints());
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

    /// [`Camera::orbit`] by a drag in CSS px; marks dirty and ends auto-framing.
    pub fn orbit(&mut self, dx_px: f64, dy_px: f64) {
        self.auto_frame = false;
        self.camera.orbit(dx_px, dy_px);
        self.dirty = true;
    }

    /// [`Camera::pan`] by a drag in CSS px; marks dirty and ends auto-framing.
    pub fn pan(&mut self, dx_px: f64, dy_px: f64) {
        self.auto_frame = false;
        self.camera.pan(dx_px, dy_px);
        self.dirty = true;
    }

    /// [`Camera::zoom`] (`factor > 1` moves closer); marks dirty and ends auto-framing.
    pub fn zoom(&mut self, factor: f64) {
        self.auto_frame = false;
        self.camera.zoom(factor);
        self.dirty = true;
    }

    /// The default view of the arm: [`ViewState::fit`]; marks dirty.
    pub fn reset_view(&mut self) {
        self.fit();
    }

    /// [`Camera::resize`] to `css_w × css_h` CSS px at `dpr`; marks dirty when anything changed,
    /// and re-frames the reach while the view is auto-framed.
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
            self.reach_view = None;
            if self.auto_frame {
                self.frame_now();
            }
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
