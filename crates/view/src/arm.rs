//! The arm's solids: the pedestal, joint and link cylinders built from the frames, drawn as
//! faceted, shaded, back-face-culled cylinders with their shadows.

use nalgebra::{Matrix4, Vector3};

use crate::color::Rgba;
use crate::display::{Layer, Part, Primitive, ScreenPoint};
use crate::options::SceneOptions;
use crate::scene::{axis, translation, ArmPose, Builder};

/// Link radius scale per link index (see [`Part::Link`]): shoulder, upper arm, forearm, wrist
/// (the PUMA560's; a link past the table takes the last value, see [`scale`]).
pub(crate) const LINK_SCALE: [f64; 7] = [1.0, 1.0, 1.0, 0.8, 0.7, 0.7, 0.6];
/// Joint radius scale for joints 1–6 (an arm's joints past the sixth take the last value).
pub(crate) const JOINT_R_SCALE: [f64; 6] = [1.0, 1.0, 0.9, 0.72, 0.68, 0.62];
/// Joint length scale for joints 1–6 (joint 6 is a thin flange disc; an arm's joints past the
/// sixth take the last value).
pub(crate) const JOINT_L_SCALE: [f64; 6] = [1.0, 1.0, 0.9, 0.8, 0.75, 0.3];

/// `table[i]`, or its last value for an `i` past its end (an arm of more joints than the
/// PUMA560's six).
pub(crate) fn scale(table: &[f64], i: usize) -> f64 {
    table[i.min(table.len() - 1)]
}

/// The joint (0-based) whose hub the flange disc of an arm of `n` joints is drawn past: the
/// first wrist joint, joint 4 of the PUMA560 (two before the last).
pub(crate) fn flange_hub(n: usize) -> usize {
    n.saturating_sub(3)
}

/// Where the last joint's hub of an arm of `n` joints is drawn, frame `n`'s origin at `tool` and
/// the centre of the flange hub ([`flange_hub`]) at `wrist`: `Some(start)`, a flange disc from
/// `start` to `start +` its length past `tool` along `z_n`, so that it is not hidden inside the
/// wrist's hubs — always without [`SceneOptions::bodies`] (the PUMA560's look), and with them
/// when frame `n` is at that hub's centre (a spherical wrist's); `None`, centred on frame `n`
/// like the collision check's hub (and then the link before it plugs into it).
pub(crate) fn flange_start(
    opt: &SceneOptions,
    tool: &Vector3<f64>,
    wrist: &Vector3<f64>,
    n: usize,
) -> Option<f64> {
    let fh = flange_hub(n);
    let hidden = fh + 1 < n && (tool - wrist).norm() <= EPS_LEN;
    (opt.bodies.is_none() || hidden)
        .then(|| 0.5 * opt.hub_length(fh) + 0.1 * opt.hub_length(n.saturating_sub(1)))
}

/// Radius of the pedestal's foot (plinth) over the column's.
pub(crate) const PLINTH_SCALE: f64 = 1.5;
/// Segments shorter than this (metres) are not drawn.
pub(crate) const EPS_LEN: f64 = 1e-6;

/// A cylinder to draw (and to cast a shadow).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Solid {
    pub(crate) a: Vector3<f64>,
    pub(crate) b: Vector3<f64>,
    pub(crate) radius: f64,
    pub(crate) color: Rgba,
    pub(crate) part: Part,
}

/// A solid's length and an orthonormal frame `(w, u, v)`, `w` along its axis from `a` to `b`.
pub(crate) type SolidAxes = (f64, Vector3<f64>, Vector3<f64>, Vector3<f64>);

impl Solid {
    /// Its length and axes ([`SolidAxes`]), or `None` for a solid too short or thin to draw.
    pub(crate) fn axes(&self) -> Option<SolidAxes> {
        let d = self.b - self.a;
        let len = d.norm();
        if len < EPS_LEN || self.radius <= 0.0 {
            return None;
        }
        let w = d / len;
        let (u, v) = perpendiculars(&w);
        Some((len, w, u, v))
    }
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

/// Two unit vectors completing `w` (unit) to an orthonormal basis.
pub(crate) fn perpendiculars(w: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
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
    /// A faceted, capped cylinder from `a` to `b`.
    pub(crate) fn cylinder(&mut self, s: &Solid) {
        let Some((len, w, u, v)) = s.axes() else {
            return;
        };
        let n = self.turns.facets();
        let max_sec = self.opt.max_section_length.max(0.01);
        let sections = ((len / max_sec).ceil() as usize).clamp(1, 64);
        let apothem = s.radius * self.turns.apothem;
        let sec_len = len / sections as f64;
        let bound = (0.25 * sec_len * sec_len + s.radius * s.radius).sqrt();
        // The facets' corners: ring `j` (section boundary `j`, 0..=sections) at edge angle `k`
        // (0..=n), in view space, each computed once and shared by the facets and caps that
        // meet there (a frame with ghosts, shell and marks spent a fifth of its time
        // re-projecting corners facet by facet).
        let stride = n + 1;
        self.rings.clear();
        for j in 0..=sections {
            let c = s.a + w * (len * j as f64 / sections as f64);
            for &(sk, ck) in &self.turns.edges[..=n] {
                let q = self.view.to_view(&(c + (u * ck + v * sk) * s.radius));
                self.rings.push(q);
            }
        }
        // In front of the near plane (nearly always), corners are projected once too and the
        // polygons need no clipping.
        let near = self.view.near;
        let in_front = self.rings.iter().all(|q| q.z >= near && q.z.is_finite());
        self.ring_screen.clear();
        if in_front {
            for q in &self.rings {
                let (x, y) = self.view.view_to_screen(q);
                self.ring_screen.push(ScreenPoint::new(x, y));
            }
        }
        // Each section is a convex piece: with back faces culled its visible facets never overlap
        // one another, so they are drawn together under one sort key — the view depth of the
        // nearest point of the piece's bounding sphere. Sorting whole pieces this way keeps a thin
        // link plugging into a fatter joint behind the joint's near surface, which per-facet
        // centroids get wrong.
        for j in 0..sections {
            let p0 = s.a + w * (len * j as f64 / sections as f64);
            let p1 = s.a + w * (len * (j + 1) as f64 / sections as f64);
            let key = self.view.to_view(&((p0 + p1) * 0.5)).z - bound;
            for k in 0..n {
                let (sm, cm) = self.turns.middles[k];
                let normal = u * cm + v * sm;
                let center = (p0 + p1) * 0.5 + normal * apothem;
                if !self.facing(&normal, &center) {
                    continue;
                }
                let color = self.shade(s.color, &normal);
                // p0 + o0, p0 + o1, p1 + o1, p1 + o0
                let corners = [
                    j * stride + k,
                    j * stride + k + 1,
                    (j + 1) * stride + k + 1,
                    (j + 1) * stride + k,
                ];
                self.ring_polygon(corners, s.part, color, key);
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
                let ring = if backwards { 0 } else { sections * stride };
                let corners = (0..n).map(|i| ring + if backwards { n - 1 - i } else { i });
                self.ring_polygon(corners, s.part, color, key);
            }
        }
    }

    /// A facet or cap of the cylinder whose corners are in `self.rings`, by index.
    fn ring_polygon(
        &mut self,
        corners: impl IntoIterator<Item = usize>,
        part: Part,
        color: Rgba,
        key: f64,
    ) {
        let stroke = self.facet_stroke(color);
        if self.ring_screen.is_empty() {
            self.scratch.clear();
            for i in corners {
                let q = self.rings[i];
                self.scratch.push(q);
            }
            self.emit_scratch_polygon(Layer::Scene, part, color, stroke, Some(key));
        } else {
            let points = corners.into_iter().map(|i| self.ring_screen[i]).collect();
            self.list.push(
                Layer::Scene,
                part,
                key,
                Primitive::Polygon {
                    points,
                    fill: color,
                    stroke,
                },
            );
        }
    }

    /// Collect the arm's cylinders, draw them and their shadows.
    pub(crate) fn arm(&mut self, pose: &ArmPose) {
        let pal = self.opt.palette;
        let look = Look {
            link: pal.link,
            joint: pal.joint,
            pedestal: self.opt.show_pedestal.then_some(pal.pedestal),
            part: None,
        };
        let mut solids = core::mem::take(&mut self.solids);
        solids.clear();
        collect_solids(self.opt, pose, &look, &mut solids);
        if self.opt.show_shadow {
            for s in &solids {
                self.shadow(s);
            }
        }
        for s in &mut solids {
            let (color, outline) = self.status_look(s.part, s.color);
            s.color = color;
            self.cylinder(s);
            if let Some(stroke) = outline {
                self.outline(s, stroke);
            }
        }
        self.solids = solids;
    }

    /// Shadow of a cylinder under a light straight overhead: the "stadium" swept by a disc of the
    /// cylinder's radius along the segment's vertical projection onto the floor.
    pub(crate) fn shadow(&mut self, s: &Solid) {
        let floor_z = self.opt.drawn_floor_z();
        let z = floor_z + 1e-4;
        if s.a.z.max(s.b.z) < floor_z {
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
        self.scratch.clear();
        // half circle around b (from +side through +dir to −side), then around a
        for (c, sign) in [(b, 1.0), (a, -1.0)] {
            for &(st, ct) in &self.turns.half_circle {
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
}

/// How one arm's solids are coloured: base colours of links, joints and (when drawn) the
/// pedestal, and the part every solid is tagged with (`None`: its own `Link`/`Joint`/`Pedestal`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Look {
    pub(crate) link: Rgba,
    pub(crate) joint: Rgba,
    pub(crate) pedestal: Option<Rgba>,
    pub(crate) part: Option<Part>,
}

/// Appends the cylinders of the arm at `pose` — pedestal (when `look.pedestal`), joints, links —
/// to `solids`, in world metres. Pure geometry: the same shapes for the arm and its ghosts.
pub(crate) fn collect_solids(
    opt: &SceneOptions,
    pose: &ArmPose,
    look: &Look,
    solids: &mut Vec<Solid>,
) {
    let n = pose.joints();
    let world: Vec<Matrix4<f64>> = (0..=n).map(|i| pose.world(i)).collect();
    let origin: Vec<Vector3<f64>> = world.iter().map(translation).collect();
    let first = solids.len();

    // Pedestal: a vertical column from the floor to just below joint 1.
    if let Some(pedestal) = look.pedestal {
        let (floor_z, pedestal_radius) = (opt.drawn_floor_z(), opt.drawn_pedestal_radius());
        let top = origin[0] - Vector3::z() * (0.5 * opt.hub_length(0));
        if top.z > floor_z + EPS_LEN {
            let foot = Vector3::new(top.x, top.y, floor_z);
            solids.push(Solid {
                a: foot,
                b: top,
                radius: pedestal_radius,
                color: pedestal,
                part: look.part.unwrap_or(Part::Pedestal),
            });
            let plinth = Vector3::new(top.x, top.y, (floor_z + 0.03).min(top.z));
            solids.push(Solid {
                a: foot,
                b: plinth,
                radius: pedestal_radius * PLINTH_SCALE,
                color: pedestal,
                part: look.part.unwrap_or(Part::Pedestal),
            });
        }
    }

    // Joints: short cylinders along each joint's z axis, centred on the frame origin; the last
    // (joint 6 of the PUMA560) is a flange disc just past the wrist so it is not hidden inside
    // joints 4 and 5 (see `flange_start`).
    let flange = (n > 0)
        .then(|| flange_start(opt, &origin[n], &origin[flange_hub(n) + 1], n))
        .flatten();
    let mut hubs: Vec<Option<Hub>> = vec![None; n];
    for j in 0..n {
        let m = &world[j + 1];
        let z = axis(m, 2);
        let zn = z.norm();
        if zn < EPS_LEN {
            continue;
        }
        let z = z / zn;
        let len = opt.hub_length(j);
        let radius = opt.hub_radius(j);
        let o = origin[j + 1];
        let (a, b) = if let Some(start) = flange.filter(|_| j + 1 == n) {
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
        solids.push(Solid {
            a,
            b,
            radius,
            color: look.joint,
            part: look.part.unwrap_or(Part::Joint(j as u8 + 1)),
        });
    }

    // Links: origin i → origin i+1 through the corner point O_i + a_i·x_i, which is where the
    // modified-DH offset a_i (along x_i) ends and d_{i+1} (along z_{i+1}) begins (in standard
    // DH: O_i + d_{i+1}·z_i, then a_{i+1} along x_{i+1}). Ends that sit
    // on a joint centre are pulled back to just inside that joint, so the painter's sort never
    // has to order a link against the inside of the joint it plugs into.
    let corner_axis = pose.convention.link_corner_axis();
    for i in 0..n {
        let (p, q) = (origin[i], origin[i + 1]);
        let x = axis(&world[i], corner_axis);
        let corner = p + x * (q - p).dot(&x);
        let radius = opt.link_radius_from(i);
        let part = look.part.unwrap_or(Part::Link(i as u8));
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
                solids.push(Solid {
                    a: a + d * ta,
                    b: b - d * tb,
                    radius,
                    color: look.link,
                    part,
                });
            }
        }
    }

    let mut index = 0;
    solids.retain(|s| {
        index += 1;
        index <= first || ((s.b - s.a).norm() >= EPS_LEN && s.radius > 0.0)
    });
}

#[cfg(test)]
mod tests {
    //! The solids drawn with `SceneOptions::bodies` are the collision check's capsules (the
    //! kinematics crate's `capsules_in_world`, a dev-dependency here) as cylinders: the same
    //! segments and radii, body for body.
    use super::*;
    use crate::options::{BodyShapes, FrameConvention};
    use puma_kinematics::{BodySizes, DhConvention, Robot};

    fn solids_of(robot: &Robot, q: &[f64]) -> (Vec<Solid>, BodySizes, Vec<Vector3<f64>>) {
        let sizes = *robot.body_sizes();
        let opt = SceneOptions {
            bodies: Some(BodyShapes {
                link_radius: sizes.link_radius.to_vec(),
                hub_radius: sizes.hub_radius.to_vec(),
                hub_length: sizes.hub_length.to_vec(),
                pedestal_radius: sizes.pedestal_radius,
                floor_z: sizes.floor_z,
            }),
            ..SceneOptions::default()
        };
        let pose = ArmPose {
            base: *robot.base(),
            frames: robot.link_frames(q).unwrap(),
            convention: match robot.convention() {
                DhConvention::Modified => FrameConvention::Modified,
                DhConvention::Standard => FrameConvention::Standard,
            },
            sliding: 0,
        };
        let c = Rgba::new(0, 0, 0, 255);
        let look = Look {
            link: c,
            joint: c,
            pedestal: Some(c),
            part: None,
        };
        let mut solids = Vec::new();
        collect_solids(&opt, &pose, &look, &mut solids);
        let origins = (0..=pose.joints()).map(|i| pose.origin(i)).collect();
        (solids, sizes, origins)
    }

    /// Distance of `p` from the segment `a`–`b`.
    fn off_segment(p: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
        let d = b - a;
        let t = if d.norm_squared() > 0.0 {
            ((p - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p - (a + d * t)).norm()
    }

    #[test]
    fn a_derived_arms_solids_are_its_collision_capsules() {
        let robot = Robot::bundled("ur5").unwrap();
        let n = robot.dof();
        for q in [[0.0; 6], [0.3, -1.2, 1.4, -0.6, 1.1, 0.2]] {
            let (solids, sizes, o) = solids_of(&robot, &q);
            let frames: Vec<_> = (0..=n)
                .map(|i| {
                    if i == 0 {
                        *robot.base()
                    } else {
                        robot.base() * robot.link_frames(&q).unwrap()[i - 1]
                    }
                })
                .collect();
            let z =
                |i: usize| Vector3::new(frames[i][(0, 2)], frames[i][(1, 2)], frames[i][(2, 2)]);
            // the pedestal: the floor up to half joint 1's hub below frame 0
            let pedestal = solids.iter().find(|s| s.part == Part::Pedestal).unwrap();
            let top = o[0] - Vector3::z() * (0.5 * sizes.hub_length[0]);
            assert!((pedestal.b - top).norm() < 1e-12);
            assert!((pedestal.a.z - sizes.floor_z).abs() < 1e-12);
            assert_eq!(pedestal.radius, sizes.pedestal_radius);
            for k in 1..=n {
                // the hub: centred on frame k along z_k, every one (the UR5's frame 6 is
                // past its wrist, not inside it)
                let hubs: Vec<_> = solids
                    .iter()
                    .filter(|s| s.part == Part::Joint(k as u8))
                    .collect();
                assert_eq!(hubs.len(), 1, "joint {k}");
                let h = hubs[0];
                let half = z(k) * (0.5 * sizes.hub_length[k - 1]);
                assert!((h.a - (o[k] - half)).norm() < 1e-12, "hub {k}");
                assert!((h.b - (o[k] + half)).norm() < 1e-12, "hub {k}");
                assert_eq!(h.radius, sizes.hub_radius[k - 1], "hub {k}");
                // the link to frame k + 1: along z_k (standard DH) to the corner, then on
                if k == n {
                    continue;
                }
                let (p, next) = (o[k], o[k + 1]);
                let corner = p + z(k) * (next - p).dot(&z(k));
                let links: Vec<_> = solids
                    .iter()
                    .filter(|s| s.part == Part::Link(k as u8))
                    .collect();
                let length = (corner - p).norm() + (next - corner).norm();
                // all of it but the ends inside the hubs at frames k and k + 1
                let inside =
                    |j: usize| (0.5 * sizes.hub_length[j - 1]).hypot(sizes.hub_radius[j - 1]);
                let drawn: f64 = links.iter().map(|s| (s.b - s.a).norm()).sum();
                assert!(
                    drawn <= length + 1e-12 && drawn >= length - inside(k) - inside(k + 1),
                    "body {k}: {drawn} of {length} drawn"
                );
                for s in links {
                    assert_eq!(s.radius, sizes.link_radius[k - 1], "body {k}");
                    let on = |a, b| off_segment(&s.a, a, b).max(off_segment(&s.b, a, b)) < 1e-9;
                    assert!(on(&p, &corner) || on(&corner, &next), "body {k}");
                }
            }
        }
    }

    #[test]
    fn the_pumas_last_hub_is_drawn_past_its_wrist() {
        // Table 1: frames 4, 5 and 6 share the wrist centre, where hub 6 would be hidden
        let robot = Robot::puma560();
        let (solids, sizes, o) = solids_of(&robot, &[0.0; 6]);
        let flange = solids.iter().find(|s| s.part == Part::Joint(6)).unwrap();
        let start = 0.5 * sizes.hub_length[3] + 0.1 * sizes.hub_length[5];
        assert!(((flange.a - o[6]).norm() - start).abs() < 1e-12);
        assert!(((flange.b - flange.a).norm() - sizes.hub_length[5]).abs() < 1e-12);
    }
}
