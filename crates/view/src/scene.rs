//! Arm pose + camera + options → display list.

use std::borrow::Cow;

use nalgebra::{Matrix4, Vector3};

use crate::camera::{Camera, View};
use crate::color::{Palette, Rgba};
use crate::display::{DisplayList, Layer, Part, Primitive, ScreenPoint, Stroke, TriadKind};

/// The pose of the arm as transforms — the view does no kinematics.
///
/// Units metres, homogeneous 4×4 transforms, z up.
/// - `base`: the world pose of frame 0 (identity puts frame 0, the shoulder, at the world
///   origin, which is the paper's convention).
/// - `frames[i]` = ⁰T₍ᵢ₊₁₎, the pose of link frame `i + 1` **relative to frame 0** (modified DH:
///   the z axis of `frames[i]` is the axis of joint `i + 1` and its origin lies on that axis).
///   `frames[5]` is the tool/end-effector frame 6. This is exactly the `frames` array of the
///   kinematics fixtures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmPose {
    /// World pose of frame 0.
    pub base: Matrix4<f64>,
    /// ⁰T₁ … ⁰T₆.
    pub frames: [Matrix4<f64>; 6],
}

impl ArmPose {
    /// A pose from the six ⁰Tᵢ with frame 0 at the world origin.
    #[must_use]
    pub fn from_frames(frames: [Matrix4<f64>; 6]) -> Self {
        Self {
            base: Matrix4::identity(),
            frames,
        }
    }

    /// World pose of frame `i` (0 = base, 1–6 = link frames). Panics if `i > 6`.
    #[must_use]
    pub fn world(&self, i: usize) -> Matrix4<f64> {
        if i == 0 {
            self.base
        } else {
            self.base * self.frames[i - 1]
        }
    }

    /// World position of the origin of frame `i` (0–6), metres — `world(6)` origin is the tip
    /// whose positions the trail usually records.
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
    /// All frames at the origin (a degenerate but valid pose).
    fn default() -> Self {
        Self {
            base: Matrix4::identity(),
            frames: [Matrix4::identity(); 6],
        }
    }
}

/// What to draw and how. Lengths are metres, `*_width`/`label_size` are CSS px (multiplied by the
/// camera's DPR in the display list). [`Default`] is tuned for the PUMA560.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneOptions {
    /// World z of the floor, metres (the PUMA560's shoulder is 0.672 m above it). Default −0.672.
    pub floor_z: f64,
    /// Grid spacing, metres (default 0.1).
    pub grid_spacing: f64,
    /// The grid and floor square span ±`grid_extent` metres around the base in x and y
    /// (default 1.0).
    pub grid_extent: f64,
    /// Draw the floor square.
    pub show_floor: bool,
    /// Draw the floor grid.
    pub show_grid: bool,
    /// Draw the arm's shadow (vertical projection onto the floor).
    pub show_shadow: bool,
    /// Draw the pedestal column from the floor up to frame 0 (visual only).
    pub show_pedestal: bool,
    /// Draw the base (frame 0) triad.
    pub show_base_triad: bool,
    /// Draw the tool (frame 6) triad.
    pub show_tool_triad: bool,
    /// Label triad axes x/y/z.
    pub show_labels: bool,
    /// Draw each joint's axis as a thin line along its z.
    pub show_joint_axes: bool,
    /// Draw the trail passed to [`Scene::build`].
    pub show_trail: bool,
    /// Draw triads, joint axes and labels in the `Overlay` layer over the solids (default);
    /// when false they are depth-sorted with the solids.
    pub annotations_on_top: bool,
    /// Drop cylinder facets and caps facing away from the eye (default true).
    pub cull_back_faces: bool,
    /// Outline facets with their own fill colour (1 device px) to hide anti-aliasing seams.
    pub outline_facets: bool,
    /// Side facets per cylinder (clamped to 3–64; default 12).
    pub facets: usize,
    /// Longest cylinder section along its axis, metres: longer links are split so the painter's
    /// sort stays right where links meet joints (default 0.12).
    pub max_section_length: f64,
    /// Radius of the upper arm, metres; other links are proportionally thinner (default 0.05).
    pub link_radius: f64,
    /// Radius of joints 1 and 2, metres; wrist joints are smaller (default 0.065).
    pub joint_radius: f64,
    /// Length of joints 1 and 2 along their axes, metres (default 0.12).
    pub joint_length: f64,
    /// Pedestal column radius, metres (default 0.09).
    pub pedestal_radius: f64,
    /// Triad axis length, metres (default 0.15).
    pub triad_length: f64,
    /// Total length of a joint axis line, metres, centred on the frame origin (default 0.35).
    pub joint_axis_length: f64,
    /// Triad line width, CSS px (default 2).
    pub line_width: f64,
    /// Trail line width, CSS px (default 2).
    pub trail_width: f64,
    /// Label font size, CSS px (default 12).
    pub label_size: f64,
    /// Direction towards the light **in view coordinates** (x right, y up, z towards the viewer),
    /// so the arm stays lit however the camera orbits; normalised when used.
    /// Default `(-0.35, 0.55, 0.75)`: upper left, over the viewer's shoulder.
    pub light: Vector3<f64>,
    /// Ambient fraction of the Lambert model, 0–1 (default 0.35).
    pub ambient: f64,
    /// Optional ghost / target tool frame, **relative to frame 0** like `ArmPose::frames`,
    /// drawn as a translucent triad with a ring at its origin.
    pub ghost: Option<Matrix4<f64>>,
    /// Colours.
    pub palette: Palette,
}

impl Default for SceneOptions {
    fn default() -> Self {
        Self {
            floor_z: -0.672,
            grid_spacing: 0.1,
            grid_extent: 1.0,
            show_floor: true,
            show_grid: true,
            show_shadow: true,
            show_pedestal: true,
            show_base_triad: true,
            show_tool_triad: true,
            show_labels: true,
            show_joint_axes: false,
            show_trail: true,
            annotations_on_top: true,
            cull_back_faces: true,
            outline_facets: true,
            facets: 12,
            max_section_length: 0.12,
            link_radius: 0.05,
            joint_radius: 0.065,
            joint_length: 0.12,
            pedestal_radius: 0.09,
            triad_length: 0.15,
            joint_axis_length: 0.35,
            line_width: 2.0,
            trail_width: 2.0,
            label_size: 12.0,
            light: Vector3::new(-0.35, 0.55, 0.75),
            ambient: 0.35,
            ghost: None,
            palette: Palette::default(),
        }
    }
}

/// Link radius scale per link index (see [`Part::Link`]): shoulder, upper arm, forearm, wrist.
const LINK_SCALE: [f64; 7] = [1.0, 1.0, 1.0, 0.8, 0.7, 0.7, 0.6];
/// Joint radius scale for joints 1–6.
const JOINT_R_SCALE: [f64; 6] = [1.0, 1.0, 0.9, 0.72, 0.68, 0.62];
/// Joint length scale for joints 1–6 (joint 6 is a thin flange disc).
const JOINT_L_SCALE: [f64; 6] = [1.0, 1.0, 0.9, 0.8, 0.75, 0.3];
/// Polylines of the trail are cut into chunks of this many points, each depth-sorted on its own.
const TRAIL_CHUNK: usize = 32;
/// Segments shorter than this (metres) are not drawn.
const EPS_LEN: f64 = 1e-6;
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
            facets: options.facets.clamp(3, 64),
            scratch: Vec::with_capacity(64),
            clipped: Vec::with_capacity(64),
            solids: Vec::with_capacity(16),
        };
        b.floor(pose);
        if pose.is_finite() {
            b.arm(pose);
        }
        b.grid(pose);
        if pose.is_finite() {
            if options.show_trail {
                b.trail(trail);
            }
            b.annotations(pose);
        }
        b.list.sort();
        b.list
    }
}

/// A cylinder to draw (and to cast a shadow).
#[derive(Debug, Clone, Copy)]
struct Solid {
    a: Vector3<f64>,
    b: Vector3<f64>,
    radius: f64,
    color: Rgba,
    part: Part,
}

/// A joint cylinder centred on its frame origin, for trimming the links that plug into it.
#[derive(Debug, Clone, Copy)]
struct Hub {
    center: Vector3<f64>,
    axis: Vector3<f64>,
    radius: f64,
    half_length: f64,
}

/// How far (metres) a link of radius `r` leaving `end` along unit `dir` can be shortened and still
/// reach into every joint centred on `end`: the largest `t` for which the link's end disc at
/// `end + t·dir` lies inside one of those joints (conservative bound). 0 when no joint is there.
fn trim_into_hubs(end: &Vector3<f64>, dir: &Vector3<f64>, r: f64, hubs: &[Option<Hub>]) -> f64 {
    let mut best: f64 = 0.0;
    for h in hubs.iter().flatten() {
        if (h.center - end).norm() > 1e-6 {
            continue;
        }
        let c = dir.dot(&h.axis).abs().min(1.0);
        let s = (1.0 - c * c).sqrt();
        // along the axis: t·c + r·s ≤ H; radially: t·s + r ≤ R
        let along = if c > 1e-9 {
            (h.half_length - r * s) / c
        } else {
            f64::INFINITY
        };
        let radial = if s > 1e-9 {
            (h.radius - r) / s
        } else {
            f64::INFINITY
        };
        let t = along.min(radial);
        if t.is_finite() {
            best = best.max(t);
        }
    }
    best
}

struct Builder<'a> {
    view: View,
    opt: &'a SceneOptions,
    list: DisplayList,
    /// Direction towards the light, world coordinates (not necessarily unit).
    light: Vector3<f64>,
    facets: usize,
    /// Reusable buffers (view-space polygon before/after clipping).
    scratch: Vec<Vector3<f64>>,
    clipped: Vec<Vector3<f64>>,
    solids: Vec<Solid>,
}

fn translation(m: &Matrix4<f64>) -> Vector3<f64> {
    Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)])
}

fn axis(m: &Matrix4<f64>, col: usize) -> Vector3<f64> {
    Vector3::new(m[(0, col)], m[(1, col)], m[(2, col)])
}

/// Two unit vectors completing `w` (unit) to an orthonormal basis.
fn perpendiculars(w: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let helper = if w.z.abs() < 0.9 {
        Vector3::z()
    } else {
        Vector3::x()
    };
    let u = helper.cross(w).normalize();
    let v = w.cross(&u);
    (u, v)
}

impl Builder<'_> {
    fn annotation_layer(&self) -> Layer {
        if self.opt.annotations_on_top {
            Layer::Overlay
        } else {
            Layer::Scene
        }
    }

    fn px(&self, css: f64) -> f64 {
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
    fn emit_scratch_polygon(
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
    fn polygon_world(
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
    fn line_world(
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

    fn facet_stroke(&self, fill: Rgba) -> Option<Stroke> {
        self.opt.outline_facets.then_some(Stroke {
            color: fill,
            width: self.view.dpr,
        })
    }

    fn shade(&self, base: Rgba, normal: &Vector3<f64>) -> Rgba {
        base.scaled(LIGHT_GAIN * lambert(normal, &self.light, self.opt.ambient))
    }

    fn facing(&self, normal: &Vector3<f64>, center: &Vector3<f64>) -> bool {
        !self.opt.cull_back_faces || normal.dot(&(self.view.eye - center)) > 0.0
    }

    /// A faceted, capped cylinder from `a` to `b`.
    fn cylinder(&mut self, s: &Solid) {
        let d = s.b - s.a;
        let len = d.norm();
        if len < EPS_LEN || s.radius <= 0.0 {
            return;
        }
        let w = d / len;
        let (u, v) = perpendiculars(&w);
        let n = self.facets;
        let max_sec = self.opt.max_section_length.max(0.01);
        let sections = ((len / max_sec).ceil() as usize).clamp(1, 64);
        let dtheta = core::f64::consts::TAU / n as f64;
        let apothem = s.radius * (0.5 * dtheta).cos();
        let sec_len = len / sections as f64;
        let bound = (0.25 * sec_len * sec_len + s.radius * s.radius).sqrt();
        // Each section is a convex piece: with back faces culled its visible facets never overlap
        // one another, so they are drawn together under one sort key — the view depth of the
        // nearest point of the piece's bounding sphere. Sorting whole pieces this way keeps a thin
        // link plugging into a fatter joint behind the joint's near surface, which per-facet
        // centroids get wrong.
        for j in 0..sections {
            let p0 = s.a + d * (j as f64 / sections as f64);
            let p1 = s.a + d * ((j + 1) as f64 / sections as f64);
            let key = self.view.to_view(&((p0 + p1) * 0.5)).z - bound;
            for k in 0..n {
                let (sm, cm) = ((k as f64 + 0.5) * dtheta).sin_cos();
                let normal = u * cm + v * sm;
                let center = (p0 + p1) * 0.5 + normal * apothem;
                if !self.facing(&normal, &center) {
                    continue;
                }
                let (s0, c0) = (k as f64 * dtheta).sin_cos();
                let (s1, c1) = ((k + 1) as f64 * dtheta).sin_cos();
                let o0 = (u * c0 + v * s0) * s.radius;
                let o1 = (u * c1 + v * s1) * s.radius;
                let color = self.shade(s.color, &normal);
                let stroke = self.facet_stroke(color);
                self.scratch.clear();
                for p in [p0 + o0, p0 + o1, p1 + o1, p1 + o0] {
                    let q = self.view.to_view(&p);
                    self.scratch.push(q);
                }
                self.emit_scratch_polygon(Layer::Scene, s.part, color, stroke, Some(key));
            }
            // End caps belong to the first and last pieces. Every polygon is wound
            // counter-clockwise seen from outside (side facets: tangent × axis = outward normal),
            // so the cap at `a`, facing −w, runs backwards.
            let caps = [(j == 0, s.a, -w, true), (j + 1 == sections, s.b, w, false)];
            for (present, center, normal, backwards) in caps {
                if !present || !self.facing(&normal, &center) {
                    continue;
                }
                let color = self.shade(s.color, &normal);
                let stroke = self.facet_stroke(color);
                self.scratch.clear();
                for i in 0..n {
                    let k = if backwards { n - 1 - i } else { i };
                    let (sk, ck) = (k as f64 * dtheta).sin_cos();
                    let q = self.view.to_view(&(center + (u * ck + v * sk) * s.radius));
                    self.scratch.push(q);
                }
                self.emit_scratch_polygon(Layer::Scene, s.part, color, stroke, Some(key));
            }
        }
    }

    /// Grid centre (the base's x, y), extent and floor height.
    fn floor_frame(&self, pose: &ArmPose) -> (f64, f64, f64, f64) {
        let o = translation(&pose.base);
        let (ox, oy) = if o.x.is_finite() && o.y.is_finite() {
            (o.x, o.y)
        } else {
            (0.0, 0.0)
        };
        (ox, oy, self.opt.grid_extent.abs(), self.opt.floor_z)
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

    /// Collect the arm's cylinders into `self.solids`, draw them and their shadows.
    fn arm(&mut self, pose: &ArmPose) {
        let opt = self.opt;
        let pal = opt.palette;
        let world: [Matrix4<f64>; 7] = core::array::from_fn(|i| pose.world(i));
        let origin: [Vector3<f64>; 7] = core::array::from_fn(|i| translation(&world[i]));
        self.solids.clear();

        // Pedestal: a vertical column from the floor to just below joint 1.
        if opt.show_pedestal {
            let top = origin[0] - Vector3::z() * (0.5 * opt.joint_length * JOINT_L_SCALE[0]);
            if top.z > opt.floor_z + EPS_LEN {
                let foot = Vector3::new(top.x, top.y, opt.floor_z);
                self.solids.push(Solid {
                    a: foot,
                    b: top,
                    radius: opt.pedestal_radius,
                    color: pal.pedestal,
                    part: Part::Pedestal,
                });
                let plinth = Vector3::new(top.x, top.y, (opt.floor_z + 0.03).min(top.z));
                self.solids.push(Solid {
                    a: foot,
                    b: plinth,
                    radius: opt.pedestal_radius * 1.5,
                    color: pal.pedestal,
                    part: Part::Pedestal,
                });
            }
        }

        // Joints: short cylinders along each joint's z axis, centred on the frame origin; joint 6
        // is a flange disc just past the wrist so it is not hidden inside joints 4 and 5.
        let mut hubs: [Option<Hub>; 6] = [None; 6];
        for j in 0..6 {
            let m = &world[j + 1];
            let z = axis(m, 2);
            let zn = z.norm();
            if zn < EPS_LEN {
                continue;
            }
            let z = z / zn;
            let len = opt.joint_length * JOINT_L_SCALE[j];
            let radius = opt.joint_radius * JOINT_R_SCALE[j];
            let o = origin[j + 1];
            let (a, b) = if j == 5 {
                let start = 0.5 * opt.joint_length * JOINT_L_SCALE[3] + 0.1 * len;
                (o + z * start, o + z * (start + len))
            } else {
                hubs[j] = Some(Hub {
                    center: o,
                    axis: z,
                    radius,
                    half_length: 0.5 * len,
                });
                (o - z * (0.5 * len), o + z * (0.5 * len))
            };
            self.solids.push(Solid {
                a,
                b,
                radius,
                color: pal.joint,
                part: Part::Joint(j as u8 + 1),
            });
        }

        // Links: origin i → origin i+1 through the corner point O_i + a_i·x_i, which is where the
        // modified-DH offset a_i (along x_i) ends and d_{i+1} (along z_{i+1}) begins. Ends that sit
        // on a joint centre are pulled back to just inside that joint, so the painter's sort never
        // has to order a link against the inside of the joint it plugs into.
        for i in 0..6 {
            let (p, q) = (origin[i], origin[i + 1]);
            let x = axis(&world[i], 0);
            let corner = p + x * (q - p).dot(&x);
            let radius = opt.link_radius * LINK_SCALE[i];
            let part = Part::Link(i as u8);
            let pieces: [(Vector3<f64>, Vector3<f64>); 2] =
                if (corner - p).norm() > EPS_LEN && (q - corner).norm() > EPS_LEN {
                    [(p, corner), (corner, q)]
                } else {
                    [(p, q), (q, q)]
                };
            for (a, b) in pieces {
                let len = (b - a).norm();
                if len < EPS_LEN {
                    continue;
                }
                let d = (b - a) / len;
                let ta = trim_into_hubs(&a, &d, radius, &hubs);
                let tb = trim_into_hubs(&b, &-d, radius, &hubs);
                if ta + tb < len - EPS_LEN {
                    self.solids.push(Solid {
                        a: a + d * ta,
                        b: b - d * tb,
                        radius,
                        color: pal.link,
                        part,
                    });
                }
            }
        }

        let mut solids = core::mem::take(&mut self.solids);
        solids.retain(|s| (s.b - s.a).norm() >= EPS_LEN && s.radius > 0.0);
        if opt.show_shadow {
            for s in &solids {
                self.shadow(s);
            }
        }
        for s in &solids {
            self.cylinder(s);
        }
        self.solids = solids;
    }

    /// Shadow of a cylinder under a light straight overhead: the "stadium" swept by a disc of the
    /// cylinder's radius along the segment's vertical projection onto the floor.
    fn shadow(&mut self, s: &Solid) {
        let z = self.opt.floor_z + 1e-4;
        if s.a.z.max(s.b.z) < self.opt.floor_z {
            return;
        }
        let a = Vector3::new(s.a.x, s.a.y, z);
        let b = Vector3::new(s.b.x, s.b.y, z);
        let d = b - a;
        let len = d.norm();
        let (dir, side) = if len > 1e-4 {
            let dir = d / len;
            (dir, Vector3::new(-dir.y, dir.x, 0.0))
        } else {
            (Vector3::x(), Vector3::y())
        };
        const HALF: usize = 8;
        self.scratch.clear();
        // half circle around b (from +side through +dir to −side), then around a
        for (c, sign) in [(b, 1.0), (a, -1.0)] {
            for k in 0..=HALF {
                let t = core::f64::consts::PI * k as f64 / HALF as f64;
                let (st, ct) = t.sin_cos();
                let p = c + (side * ct * sign + dir * st * sign) * s.radius;
                let q = self.view.to_view(&p);
                self.scratch.push(q);
            }
        }
        // Composited once over the floor and drawn opaque, so overlapping pieces of shadow do not
        // stack up into dark blotches; the grid is drawn over it.
        let pal = self.opt.palette;
        let under = if self.opt.show_floor {
            pal.floor
        } else {
            pal.background
        };
        let color = pal.shadow.over(under);
        self.emit_scratch_polygon(Layer::Ground, Part::Shadow, color, None, None);
    }

    fn trail(&mut self, trail: &[Vector3<f64>]) {
        if trail.len() < 2 {
            return;
        }
        let width = self.px(self.opt.trail_width);
        let color = self.opt.palette.trail;
        let mut points: Vec<ScreenPoint> = Vec::with_capacity(TRAIL_CHUNK + 1);
        let mut depth_sum = 0.0;
        for p in trail {
            let projected = if p.iter().all(|c| c.is_finite()) {
                self.view.project(p)
            } else {
                None
            };
            match projected {
                Some((x, y, d)) => {
                    let sp = ScreenPoint::new(x, y);
                    points.push(sp);
                    depth_sum += d;
                    if points.len() > TRAIL_CHUNK {
                        self.flush_trail(&mut points, depth_sum, width, color);
                        // the next chunk starts where this one ended
                        points.push(sp);
                        depth_sum = d;
                    }
                }
                None => {
                    self.flush_trail(&mut points, depth_sum, width, color);
                    depth_sum = 0.0;
                }
            }
        }
        self.flush_trail(&mut points, depth_sum, width, color);
    }

    fn flush_trail(
        &mut self,
        points: &mut Vec<ScreenPoint>,
        depth_sum: f64,
        width: f64,
        color: Rgba,
    ) {
        if points.len() >= 2 {
            let depth = depth_sum / points.len() as f64;
            let pts = core::mem::replace(points, Vec::with_capacity(TRAIL_CHUNK + 1));
            self.list.push(
                Layer::Scene,
                Part::Trail,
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

    fn triad(&mut self, m: &Matrix4<f64>, kind: TriadKind, alpha: Option<u8>) {
        let pal = self.opt.palette;
        let o = translation(m);
        let len = self.opt.triad_length;
        let width = self.px(self.opt.line_width);
        let layer = self.annotation_layer();
        let part = Part::Triad(kind);
        let colors = [pal.axis_x, pal.axis_y, pal.axis_z];
        const NAMES: [&str; 3] = ["x", "y", "z"];
        for c in 0..3 {
            let color = match alpha {
                Some(a) => colors[c].with_alpha(a),
                None => colors[c],
            };
            let dir = axis(m, c);
            let tip = o + dir * len;
            self.line_world(&o, &tip, width, color, layer, part);
            if self.opt.show_labels && alpha.is_none() {
                if let Some((x, y, d)) = self.view.project(&(o + dir * (len * 1.22))) {
                    let size = self.px(self.opt.label_size);
                    self.list.push(
                        layer,
                        part,
                        d,
                        Primitive::Text {
                            at: ScreenPoint::new(x, y),
                            text: Cow::Borrowed(NAMES[c]),
                            color,
                            size,
                        },
                    );
                }
            }
        }
    }

    fn annotations(&mut self, pose: &ArmPose) {
        let layer = self.annotation_layer();
        if self.opt.show_joint_axes {
            let half = 0.5 * self.opt.joint_axis_length;
            let width = self.px(1.0);
            let color = self.opt.palette.joint_axis;
            for j in 1..=6 {
                let m = pose.world(j);
                let (o, z) = (translation(&m), axis(&m, 2));
                self.line_world(
                    &(o - z * half),
                    &(o + z * half),
                    width,
                    color,
                    layer,
                    Part::JointAxis(j as u8),
                );
            }
        }
        if self.opt.show_base_triad {
            self.triad(&pose.base, TriadKind::Base, None);
        }
        if self.opt.show_tool_triad {
            self.triad(&pose.world(6), TriadKind::Tool, None);
        }
        if let Some(g) = self.opt.ghost {
            if g.iter().all(|v| v.is_finite()) {
                let m = pose.base * g;
                let alpha = self.opt.palette.ghost_alpha;
                self.triad(&m, TriadKind::Ghost, Some(alpha));
                if let Some((x, y, d)) = self.view.project(&translation(&m)) {
                    let stroke = Stroke {
                        color: self.opt.palette.joint.with_alpha(alpha.saturating_add(60)),
                        width: self.px(1.5),
                    };
                    self.list.push(
                        layer,
                        Part::Ghost,
                        d,
                        Primitive::Circle {
                            center: ScreenPoint::new(x, y),
                            radius: self.px(7.0),
                            fill: None,
                            stroke: Some(stroke),
                        },
                    );
                }
            }
        }
    }
}
