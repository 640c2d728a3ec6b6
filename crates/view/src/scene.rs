//! Arm pose + camera + options → display list.

use nalgebra::{Matrix4, Vector3};

use crate::arm::Solid;
use crate::camera::{Camera, View};
use crate::color::Rgba;
use crate::display::{DisplayList, Layer, Part, Primitive, ScreenPoint, Stroke};
use crate::options::{FrameConvention, SceneOptions};

/// The pose of the arm as transforms — the view does no kinematics.
///
/// Units metres, homogeneous 4×4 transforms, z up.
/// - `base`: the world pose of frame 0 (identity puts frame 0, the shoulder, at the world
///   origin, which is the paper's convention).
/// - `frames[i]` = ⁰T₍ᵢ₊₁₎, the pose of link frame `i + 1` **relative to frame 0** (modified DH:
///   the z axis of `frames[i]` is the axis of joint `i + 1` and its origin lies on that axis;
///   standard DH: that of joint `i + 2`, joint 1's being frame 0's z, see `convention`),
///   one per joint (the kinematics crate's `link_frames`: six for the PUMA560, 1 to 12 for any
///   arm). The last, `frames[n − 1]`, is the tool/end-effector frame `n` (frame 6 of the PUMA560).
///   For the PUMA560 this is exactly the `frames` array of the kinematics fixtures.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmPose {
    /// World pose of frame 0.
    pub base: Matrix4<f64>,
    /// ⁰T₁ … ⁰Tₙ.
    pub frames: Vec<Matrix4<f64>>,
    /// The DH convention of the frames: which frame's z is a joint's axis
    /// ([`ArmPose::joint_frame`]).
    pub convention: FrameConvention,
    /// The prismatic joints: bit `k − 1` set when joint `k` slides along its axis (a link drag
    /// then moves it along the axis, m, instead of turning it). 0: every joint turns.
    pub sliding: u16,
}

impl ArmPose {
    /// A pose from the ⁰Tᵢ (an array or a `Vec`, one per joint) with frame 0 at the world
    /// origin.
    #[must_use]
    pub fn from_frames(frames: impl Into<Vec<Matrix4<f64>>>) -> Self {
        Self {
            base: Matrix4::identity(),
            frames: frames.into(),
            convention: FrameConvention::Modified,
            sliding: 0,
        }
    }

    /// Whether joint `k` (1-based) slides (see [`ArmPose::sliding`]).
    #[must_use]
    pub fn slides(&self, k: usize) -> bool {
        (1..=16).contains(&k) && self.sliding & (1 << (k - 1)) != 0
    }

    /// The number of joints `n` (link frames).
    #[must_use]
    pub fn joints(&self) -> usize {
        self.frames.len()
    }

    /// World pose of frame `i` (0 = base, 1–n = link frames). Panics if `i > n`.
    #[must_use]
    pub fn world(&self, i: usize) -> Matrix4<f64> {
        if i == 0 {
            self.base
        } else {
            self.base * self.frames[i - 1]
        }
    }

    /// World pose of the frame whose z axis is joint `j`'s axis (1–n), its origin on that axis:
    /// frame `j` in modified DH, frame `j − 1` in standard DH. Panics if `j > n`.
    #[must_use]
    pub fn joint_frame(&self, j: usize) -> Matrix4<f64> {
        match self.convention {
            FrameConvention::Modified => self.world(j),
            FrameConvention::Standard => self.world(j.saturating_sub(1)),
        }
    }

    /// World pose of the tool frame, the last one (frame `n`; frame 6 of the PUMA560).
    #[must_use]
    pub fn tool(&self) -> Matrix4<f64> {
        self.world(self.joints())
    }

    /// World position of the origin of frame `i` (0–n), metres — the tool frame's origin
    /// (`origin(n)`) is the tip whose positions the trail usually records.
    #[must_use]
    pub fn origin(&self, i: usize) -> Vector3<f64> {
        translation(&self.world(i))
    }

    /// True when every matrix entry is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.base.iter().all(|v| v.is_finite())
            && self.frames.iter().all(|m| m.iter().all(|v| v.is_finite()))
    }
}

impl Default for ArmPose {
    /// Six frames at the origin (a degenerate but valid pose of a six-joint arm).
    fn default() -> Self {
        Self {
            base: Matrix4::identity(),
            frames: vec![Matrix4::identity(); 6],
            convention: FrameConvention::Modified,
            sliding: 0,
        }
    }
}

/// Polylines of the trail are cut into chunks of this many points, each depth-sorted on its own.
const TRAIL_CHUNK: usize = 32;
/// Brightness gain on the Lambert term, so a fully lit facet is a little lighter than the base
/// colour and the base colour sits in the middle of the shading range.
const LIGHT_GAIN: f64 = 1.2;

/// The Lambert shading factor `ambient + (1 − ambient) · max(0, n̂ · l̂)`, in `[ambient, 1]`.
/// `normal` and `light` need not be unit length; a zero vector gives `ambient`.
#[must_use]
pub fn lambert(normal: &Vector3<f64>, light: &Vector3<f64>, ambient: f64) -> f64 {
    let ambient = crate::clamp(ambient, 0.0, 1.0);
    let nl = normal.norm() * light.norm();
    let c = if nl > 0.0 {
        (normal.dot(light) / nl).max(0.0)
    } else {
        0.0
    };
    ambient + (1.0 - ambient) * c
}

/// Builds display lists. Stateless: see [`Scene::build`].
#[derive(Debug, Clone, Copy, Default)]
pub struct Scene;

impl Scene {
    /// Turn an arm pose seen through `camera` into a sorted display list.
    ///
    /// `trail` is a polyline of **world** points (metres), oldest first. Drawing order: floor,
    /// shadow and grid first; then pedestal, links, joints (and trail, and the annotations unless
    /// `annotations_on_top`) back to front; then the annotations. A pose with non-finite entries
    /// draws only the ground.
    #[must_use]
    pub fn build(
        pose: &ArmPose,
        camera: &Camera,
        options: &SceneOptions,
        trail: &[Vector3<f64>],
    ) -> DisplayList {
        let view = camera.view();
        let (w, h) = (
            camera.css_width() * view.dpr,
            camera.css_height() * view.dpr,
        );
        let mut b = Builder {
            view,
            opt: options,
            list: DisplayList::new(w, h, options.palette.background),
            light: view.view_dir_to_world(&options.light),
            scratch: Vec::with_capacity(64),
            clipped: Vec::with_capacity(64),
            solids: Vec::with_capacity(16),
            rings: Vec::with_capacity(128),
            ring_screen: Vec::with_capacity(128),
            turns: Turns::new(options.facets.clamp(3, 64)),
        };
        b.floor(pose);
        if pose.is_finite() {
            b.arm(pose);
        }
        b.ghost_arms();
        b.grid(pose);
        if options.show_workspace {
            if let Some(shell) = &options.workspace {
                b.workspace_shell(shell);
            }
        }
        if pose.is_finite() {
            if options.show_trail {
                b.trail(trail);
                if options.show_trail_axes {
                    b.trail_axes(trail);
                }
            }
            b.annotations(pose);
            b.singularity_labels(pose);
        }
        b.list.sort();
        b.list
    }
}

/// One display list under construction: the frozen view, the options and reusable buffers. Its
/// drawing methods are spread over the modules by what they draw (`arm`, `ghosts`,
/// `annotations`).
pub(crate) struct Builder<'a> {
    pub(crate) view: View,
    pub(crate) opt: &'a SceneOptions,
    pub(crate) list: DisplayList,
    /// Direction towards the light, world coordinates (not necessarily unit).
    pub(crate) light: Vector3<f64>,
    /// Reusable buffers (view-space polygon before/after clipping).
    pub(crate) scratch: Vec<Vector3<f64>>,
    pub(crate) clipped: Vec<Vector3<f64>>,
    pub(crate) solids: Vec<Solid>,
    /// A cylinder's facet corners, view space, and (when all are in front of the near plane)
    /// on screen ([`Builder::cylinder`]).
    pub(crate) rings: Vec<Vector3<f64>>,
    pub(crate) ring_screen: Vec<ScreenPoint>,
    /// The angles every cylinder and shadow of this frame is cut at.
    pub(crate) turns: Turns,
}

/// `(sin, cos)` tables shared by every solid of a frame, so a frame computes them once instead
/// of once per cylinder and shadow (they were 8 % of an everything-on frame, `cargo bench -p
/// puma-view --bench build`).
pub(crate) struct Turns {
    /// Of the facet edges `k·2π/n`, `k = 0..=n`.
    pub(crate) edges: Vec<(f64, f64)>,
    /// Of the facet middles `(k + ½)·2π/n`, `k = 0..n`.
    pub(crate) middles: Vec<(f64, f64)>,
    /// `cos(π/n)`: a facet's distance from the axis over the radius (`n` the facet count,
    /// `SceneOptions::facets` clamped to 3–64).
    pub(crate) apothem: f64,
    /// Of `k·π/SHADOW_HALF`, `k = 0..=SHADOW_HALF`: a shadow's half circles.
    pub(crate) half_circle: [(f64, f64); SHADOW_HALF + 1],
}

/// Segments of each half circle of a shadow's outline.
pub(crate) const SHADOW_HALF: usize = 8;

impl Turns {
    /// Side facets a cylinder has this frame.
    pub(crate) fn facets(&self) -> usize {
        self.middles.len()
    }

    fn new(facets: usize) -> Self {
        let step = core::f64::consts::TAU / facets as f64;
        Self {
            edges: (0..=facets).map(|k| (k as f64 * step).sin_cos()).collect(),
            middles: (0..facets)
                .map(|k| ((k as f64 + 0.5) * step).sin_cos())
                .collect(),
            apothem: (0.5 * step).cos(),
            half_circle: core::array::from_fn(|k| {
                (core::f64::consts::PI * k as f64 / SHADOW_HALF as f64).sin_cos()
            }),
        }
    }
}

/// The origin of a homogeneous transform.
pub(crate) fn translation(m: &Matrix4<f64>) -> Vector3<f64> {
    Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)])
}

/// Column `col` (0 = x, 1 = y, 2 = z) of a transform's rotation.
pub(crate) fn axis(m: &Matrix4<f64>, col: usize) -> Vector3<f64> {
    Vector3::new(m[(0, col)], m[(1, col)], m[(2, col)])
}

impl Builder<'_> {
    pub(crate) fn annotation_layer(&self) -> Layer {
        if self.opt.annotations_on_top {
            Layer::Overlay
        } else {
            Layer::Scene
        }
    }

    pub(crate) fn px(&self, css: f64) -> f64 {
        css.max(0.0) * self.view.dpr
    }

    /// Clip the view-space polygon in `self.scratch` against the near plane into `self.clipped`.
    fn clip_scratch(&mut self) {
        let near = self.view.near;
        self.clipped.clear();
        let n = self.scratch.len();
        for i in 0..n {
            let cur = self.scratch[i];
            let prev = self.scratch[(i + n - 1) % n];
            let (cin, pin) = (cur.z >= near, prev.z >= near);
            if cin != pin {
                let t = (near - prev.z) / (cur.z - prev.z);
                self.clipped.push(prev + (cur - prev) * t);
            }
            if cin {
                self.clipped.push(cur);
            }
        }
    }

    /// Emit the view-space polygon in `self.scratch`.
    pub(crate) fn emit_scratch_polygon(
        &mut self,
        layer: Layer,
        part: Part,
        fill: Rgba,
        stroke: Option<Stroke>,
        key: Option<f64>,
    ) {
        self.clip_scratch();
        if self.clipped.len() < 3 {
            return;
        }
        let mut depth = 0.0;
        let mut points = Vec::with_capacity(self.clipped.len());
        for v in &self.clipped {
            depth += v.z;
            let (x, y) = self.view.view_to_screen(v);
            points.push(ScreenPoint::new(x, y));
        }
        depth = key.unwrap_or(depth / self.clipped.len() as f64);
        self.list.push(
            layer,
            part,
            depth,
            Primitive::Polygon {
                points,
                fill,
                stroke,
            },
        );
    }

    /// Emit a polygon of world points.
    pub(crate) fn polygon_world(
        &mut self,
        pts: &[Vector3<f64>],
        layer: Layer,
        part: Part,
        fill: Rgba,
        stroke: Option<Stroke>,
    ) {
        self.scratch.clear();
        for p in pts {
            let v = self.view.to_view(p);
            self.scratch.push(v);
        }
        self.emit_scratch_polygon(layer, part, fill, stroke, None);
    }

    /// Near-clip a view-space segment.
    fn clip_segment(
        &self,
        mut a: Vector3<f64>,
        mut b: Vector3<f64>,
    ) -> Option<(Vector3<f64>, Vector3<f64>)> {
        let near = self.view.near;
        if a.z < near && b.z < near {
            return None;
        }
        if a.z < near {
            a += (b - a) * ((near - a.z) / (b.z - a.z));
        } else if b.z < near {
            b += (a - b) * ((near - b.z) / (a.z - b.z));
        }
        Some((a, b))
    }

    /// Emit a world-space line segment; width in device px.
    pub(crate) fn line_world(
        &mut self,
        a: &Vector3<f64>,
        b: &Vector3<f64>,
        width: f64,
        color: Rgba,
        layer: Layer,
        part: Part,
    ) {
        let (va, vb) = (self.view.to_view(a), self.view.to_view(b));
        if let Some((va, vb)) = self.clip_segment(va, vb) {
            let (x0, y0) = self.view.view_to_screen(&va);
            let (x1, y1) = self.view.view_to_screen(&vb);
            let depth = 0.5 * (va.z + vb.z);
            self.list.push(
                layer,
                part,
                depth,
                Primitive::Line {
                    from: ScreenPoint::new(x0, y0),
                    to: ScreenPoint::new(x1, y1),
                    width,
                    color,
                },
            );
        }
    }

    pub(crate) fn facet_stroke(&self, fill: Rgba) -> Option<Stroke> {
        self.opt.outline_facets.then_some(Stroke {
            color: fill,
            width: self.view.dpr,
        })
    }

    pub(crate) fn shade(&self, base: Rgba, normal: &Vector3<f64>) -> Rgba {
        base.scaled(LIGHT_GAIN * lambert(normal, &self.light, self.opt.ambient))
    }

    pub(crate) fn facing(&self, normal: &Vector3<f64>, center: &Vector3<f64>) -> bool {
        !self.opt.cull_back_faces || normal.dot(&(self.view.eye - center)) > 0.0
    }

    /// Grid centre (the base's x, y), extent and floor height.
    fn floor_frame(&self, pose: &ArmPose) -> (f64, f64, f64, f64) {
        let o = translation(&pose.base);
        let (ox, oy) = if o.x.is_finite() && o.y.is_finite() {
            (o.x, o.y)
        } else {
            (0.0, 0.0)
        };
        (ox, oy, self.opt.grid_extent.abs(), self.opt.drawn_floor_z())
    }

    fn floor(&mut self, pose: &ArmPose) {
        let (ox, oy, e, z) = self.floor_frame(pose);
        let pal = self.opt.palette;
        if self.opt.show_floor && e > 0.0 {
            let corners = [
                Vector3::new(ox - e, oy - e, z),
                Vector3::new(ox + e, oy - e, z),
                Vector3::new(ox + e, oy + e, z),
                Vector3::new(ox - e, oy + e, z),
            ];
            self.polygon_world(&corners, Layer::Ground, Part::Floor, pal.floor, None);
        }
    }

    fn grid(&mut self, pose: &ArmPose) {
        let (ox, oy, e, z) = self.floor_frame(pose);
        let pal = self.opt.palette;
        if self.opt.show_grid && self.opt.grid_spacing > 0.0 && e > 0.0 {
            let step = self.opt.grid_spacing;
            let n = ((e / step + 1e-9).floor() as i64).min(200);
            let width = self.px(1.0);
            for i in -n..=n {
                let t = i as f64 * step;
                let color = if i == 0 { pal.grid_axis } else { pal.grid };
                // line of constant x, then of constant y
                self.line_world(
                    &Vector3::new(ox + t, oy - e, z),
                    &Vector3::new(ox + t, oy + e, z),
                    width,
                    color,
                    Layer::Ground,
                    Part::Grid,
                );
                self.line_world(
                    &Vector3::new(ox - e, oy + t, z),
                    &Vector3::new(ox + e, oy + t, z),
                    width,
                    color,
                    Layer::Ground,
                    Part::Grid,
                );
            }
        }
    }

    fn trail(&mut self, trail: &[Vector3<f64>]) {
        let width = self.px(self.opt.trail_width);
        let color = self.opt.palette.trail;
        self.polyline_chunks(
            trail,
            &Vector3::zeros(),
            TRAIL_CHUNK,
            width,
            color,
            Part::Trail,
        );
    }

    /// A world polyline, moved by `shift` (m), as screen polylines of at most `chunk` segments,
    /// each depth-sorted with the scene by its mean depth (so a long line passes in front of and
    /// behind the arm where it does); broken where a point is not finite or behind the near
    /// plane.
    pub(crate) fn polyline_chunks(
        &mut self,
        line: &[Vector3<f64>],
        shift: &Vector3<f64>,
        chunk: usize,
        width: f64,
        color: Rgba,
        part: Part,
    ) {
        if line.len() < 2 {
            return;
        }
        let mut points: Vec<ScreenPoint> = Vec::with_capacity(chunk + 1);
        let mut depth_sum = 0.0;
        for p in line {
            let projected = if p.iter().all(|c| c.is_finite()) {
                self.view.project(&(p + shift))
            } else {
                None
            };
            match projected {
                Some((x, y, d)) => {
                    let sp = ScreenPoint::new(x, y);
                    points.push(sp);
                    depth_sum += d;
                    if points.len() > chunk {
                        self.flush_polyline(&mut points, depth_sum, width, color, part);
                        // the next chunk starts where this one ended
                        points.push(sp);
                        depth_sum = d;
                    }
                }
                None => {
                    self.flush_polyline(&mut points, depth_sum, width, color, part);
                    depth_sum = 0.0;
                }
            }
        }
        self.flush_polyline(&mut points, depth_sum, width, color, part);
    }

    fn flush_polyline(
        &mut self,
        points: &mut Vec<ScreenPoint>,
        depth_sum: f64,
        width: f64,
        color: Rgba,
        part: Part,
    ) {
        if points.len() >= 2 {
            let depth = depth_sum / points.len() as f64;
            let pts = core::mem::take(points);
            self.list.push(
                Layer::Scene,
                part,
                depth,
                Primitive::Polyline {
                    points: pts,
                    width,
                    color,
                },
            );
        } else {
            points.clear();
        }
    }
}
