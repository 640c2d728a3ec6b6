//! Self-collision: the arm's bodies as capsules (a segment and a radius),
//! matching the shapes the 3D view draws, and the distances between the pairs
//! that can meet.
//!
//! Body `k` (1…n) is what joint `k` moves: its hub (a short cylinder along
//! `z_k` at the origin of frame `k`) and the link from that origin to frame
//! `k+1`'s, through the corner where the modified-DH offset `a_k` ends. The
//! pedestal is a column from the floor to just below frame 0; the floor a
//! plane. Distances are between the capsules' surfaces, m, negative when
//! they overlap.

use nalgebra::Vector3;

use crate::joints::{Joints, PerJoint, MAX_LINKS};
use crate::robot::{DhConvention, Robot, NJOINTS};
use crate::transform::Frame;

/// One body of the arm and its surroundings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Body {
    /// The floor plane.
    Floor,
    /// The pedestal column under frame 0.
    Pedestal,
    /// The body joint `k` (1…n) moves.
    Link(u8),
}

impl Body {
    /// `"floor"`, `"pedestal"`, `"link1"` … `"link12"`.
    pub fn name(self) -> &'static str {
        const LINKS: [&str; MAX_LINKS] = [
            "link1", "link2", "link3", "link4", "link5", "link6", "link7", "link8", "link9",
            "link10", "link11", "link12",
        ];
        match self {
            Body::Floor => "floor",
            Body::Pedestal => "pedestal",
            Body::Link(k) => LINKS[usize::from(k.clamp(1, MAX_LINKS as u8)) - 1],
        }
    }
}

/// The sizes of the bodies, m: what the 3D view draws, so that what collides is what the
/// student sees. One value per joint for the links and hubs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodySizes {
    /// Floor height in the world frame (the view's `floor_z`).
    pub floor_z: f64,
    /// Pedestal radius.
    pub pedestal_radius: f64,
    /// Link radius of each body 1…n (the link from its frame to the next).
    pub link_radius: PerJoint<f64>,
    /// Hub radius of each joint 1…n.
    pub hub_radius: PerJoint<f64>,
    /// Hub length of each joint 1…n, along its axis.
    pub hub_length: PerJoint<f64>,
    /// Pairs closer than this are reported (a margin before contact).
    pub clearance: f64,
}

/// The PUMA560's bodies as shares of the upper arm's link radius (5 cm), hub radius
/// (6.5 cm) and hub length (12 cm), joint 1 first: the wrist links thinner.
const PUMA_LINK: [f64; NJOINTS] = [1.0, 1.0, 0.8, 0.7, 0.7, 0.6];
const PUMA_HUB_R: [f64; NJOINTS] = [1.0, 1.0, 0.9, 0.72, 0.68, 0.62];
const PUMA_HUB_L: [f64; NJOINTS] = [1.0, 1.0, 0.9, 0.8, 0.75, 0.3];

impl BodySizes {
    /// The PUMA560 as the view draws it: upper arm radius 5 cm, wrist links thinner, joints
    /// 1 and 2 hubs 6.5 cm by 12 cm, pedestal 9 cm, floor 0.672 m below frame 0, clearance
    /// 3 cm.
    pub fn puma560() -> Self {
        let scaled = |s: &[f64; NJOINTS], k: f64| PerJoint::from_fn(NJOINTS, |i| k * s[i]);
        BodySizes {
            floor_z: -0.672,
            pedestal_radius: 0.09,
            link_radius: scaled(&PUMA_LINK, 0.05),
            hub_radius: scaled(&PUMA_HUB_R, 0.065),
            hub_length: scaled(&PUMA_HUB_L, 0.12),
            clearance: 0.03,
        }
    }

    /// The bodies of `robot`: the PUMA560's ([`BodySizes::puma560`]) for an arm of the PUMA
    /// family, else derived from its DH segments. An arm's size `L` is the sum of its link
    /// lengths and offsets (`|a| + |d|`, and a prismatic joint's longer limit); each link is
    /// `L/25` in radius (1.5–4.5 cm), tapering to 60 % at the last joint, its hub 1.2 × that
    /// radius and 2 × it long; the pedestal 1.5 × the first radius, the clearance half of it. The
    /// floor is set by [`Robot::new`] under the arm at its zero pose (see `fit_to_arm`).
    pub fn for_robot(robot: &Robot) -> Self {
        if robot.ik_solver() == crate::IkSolver::ClosedForm {
            return Self::puma560();
        }
        let links = robot.links();
        let n = links.len();
        let size: f64 = links
            .iter()
            .map(|l| {
                l.a.abs()
                    + l.d.abs()
                    + match l.kind {
                        crate::JointKind::Prismatic => l.qlim[1].abs().max(l.qlim[0].abs()),
                        crate::JointKind::Revolute => 0.0,
                    }
            })
            .sum();
        #[allow(clippy::manual_clamp)] // no float formatting in the module (see error.rs)
        let r0 = (size / 25.0).max(0.015).min(0.045);
        let taper = |i: usize| {
            if n == 1 {
                1.0
            } else {
                1.0 - 0.4 * i as f64 / (n - 1) as f64
            }
        };
        let link_radius = PerJoint::from_fn(n, |i| r0 * taper(i));
        BodySizes {
            floor_z: robot.base()[(2, 3)] - 2.0 * r0,
            pedestal_radius: 1.5 * r0,
            hub_radius: link_radius.map(|r| 1.2 * r),
            hub_length: link_radius.map(|r| 2.0 * r),
            link_radius,
            clearance: 0.5 * r0,
        }
    }
}

impl Robot {
    /// For an arm whose bodies are derived ([`BodySizes::for_robot`]), fits the floor and the
    /// pairs to the arm at its zero pose (every joint 0, clamped into its limits), where nothing
    /// can be in contact by construction: the floor goes a clearance below the lowest body, and
    /// a pair closer than the clearance there is one the derived shapes make touch wherever the
    /// arm is (two bodies at a short link's ends), so it is not checked. The PUMA family keeps
    /// its bodies and its 16 pairs.
    pub(crate) fn fit_bodies_to_arm(&mut self) {
        if self.ik_solver() == crate::IkSolver::ClosedForm {
            self.pairs = PUMA_PAIRS.to_vec();
            return;
        }
        #[allow(clippy::manual_clamp)] // no float formatting in the module (see error.rs)
        let zero = Joints::from_fn(self.dof(), |i| {
            let [lo, hi] = self.links()[i].qlim;
            0.0_f64.max(lo).min(hi)
        });
        let mut sizes = self.body_sizes;
        let capsules = self.capsules(&zero, &sizes);
        let lowest = capsules.bodies[..self.dof()]
            .iter()
            .zip(&capsules.parts)
            .flat_map(|(parts, &k)| parts[..k].iter())
            .map(|c| c.a.z.min(c.b.z) - c.r)
            .fold(f64::INFINITY, f64::min);
        sizes.floor_z = sizes.floor_z.min(lowest - sizes.clearance);
        self.body_sizes = sizes;
        let capsules = self.capsules(&zero, &sizes);
        self.pairs
            .retain(|&(a, b)| capsules.distance(a, b, f64::INFINITY) >= sizes.clearance);
    }
}

/// Two bodies closer than the clearance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// One body.
    pub a: Body,
    /// The other.
    pub b: Body,
    /// Surface distance, m; negative when they overlap.
    pub distance: f64,
}

/// A capsule: segment `a`–`b`, radius `r`, and the radius `bound` of its
/// bounding sphere about the segment's midpoint, for the broad phase.
#[derive(Debug, Clone, Copy)]
struct Capsule {
    a: Vector3<f64>,
    b: Vector3<f64>,
    r: f64,
    bound: f64,
}

impl Capsule {
    /// The capsule `a`–`b` of radius `r`, its segment `length` long.
    #[inline]
    fn new(a: Vector3<f64>, b: Vector3<f64>, r: f64, length: f64) -> Self {
        // (1 nm more: `length` may be a rounding short of |b − a|.)
        let bound = 0.5 * length.abs() + r + 1e-9;
        Self { a, b, r, bound }
    }

    /// The segment's midpoint, the bounding sphere's centre.
    #[inline]
    fn mid(&self) -> Vector3<f64> {
        0.5 * (self.a + self.b)
    }
}

/// How many pairs of bodies can meet.
/// Joint `k`'s size in `sizes`, or its last one for a joint beyond (a caller's sizes of
/// another arm: some shapes, never a panic); 0 for no sizes at all.
fn per_joint(sizes: &PerJoint<f64>, k: usize) -> f64 {
    sizes.get(k).or(sizes.last()).copied().unwrap_or(0.0)
}

/// The PUMA family's pairs (the 16 [`pairs_of`] gives Table 1): fixed for every arm of the
/// family, whose wrist bodies share the wrist centre even when its d6 is not 0.
const PUMA_PAIRS: [(Body, Body); 16] = {
    use Body::{Floor, Link, Pedestal};
    [
        (Pedestal, Link(3)),
        (Pedestal, Link(4)),
        (Pedestal, Link(5)),
        (Pedestal, Link(6)),
        (Floor, Link(2)),
        (Floor, Link(3)),
        (Floor, Link(4)),
        (Floor, Link(5)),
        (Floor, Link(6)),
        (Link(1), Link(3)),
        (Link(1), Link(4)),
        (Link(1), Link(5)),
        (Link(1), Link(6)),
        (Link(2), Link(4)),
        (Link(2), Link(5)),
        (Link(2), Link(6)),
    ]
};

/// The pairs of bodies that can meet, for an arm of `links`: not neighbours (which share a
/// joint), not two bodies that meet at a point because every body between them has no length
/// (the PUMA's wrist: bodies 4–6 share the wrist centre), the floor not with body 1 and the
/// pedestal not with bodies 1 and 2, which stand on them. For the PUMA these are its 16 pairs.
pub(crate) fn pairs_of(links: &[crate::Link]) -> Vec<(Body, Body)> {
    let n = links.len();
    // Body k (0-based) goes from frame k+1 to frame k+2: through link k+2's a and d (in
    // either convention), one of which slides if that joint is prismatic.
    let length = |k: usize| -> f64 {
        links.get(k + 1).map_or(0.0, |l| {
            l.a.abs() + l.d.abs() + f64::from(u8::from(l.kind == crate::JointKind::Prismatic))
        })
    };
    let link = |k: usize| Body::Link(k as u8 + 1);
    let mut pairs = Vec::new();
    pairs.extend((2..n).map(|k| (Body::Pedestal, link(k))));
    pairs.extend((1..n).map(|k| (Body::Floor, link(k))));
    for a in 0..n {
        for b in a + 2..n {
            if (a + 1..b).any(|k| length(k) > 1e-9) {
                pairs.push((link(a), link(b)));
            }
        }
    }
    pairs
}

/// `x` clamped into [0, 1] (by max/min: `f64::clamp`'s panic message would
/// link float formatting into the wasm module).
#[inline]
#[allow(clippy::manual_clamp)] // deliberately not f64::clamp (see above)
fn unit(x: f64) -> f64 {
    if x < 0.0 {
        0.0
    } else if x > 1.0 {
        1.0
    } else {
        x
    }
}

/// Squared distance between segments `p1q1` and `p2q2` (Ericson, *Real-Time
/// Collision Detection*, 5.1.9).
fn segment_distance(
    p1: &Vector3<f64>,
    q1: &Vector3<f64>,
    p2: &Vector3<f64>,
    q2: &Vector3<f64>,
) -> f64 {
    let (d1, d2, r) = (q1 - p1, q2 - p2, p1 - p2);
    let (a, e, f) = (d1.dot(&d1), d2.dot(&d2), d2.dot(&r));
    const EPS: f64 = 1e-18;
    let (s, t) = if a <= EPS && e <= EPS {
        (0.0, 0.0)
    } else if a <= EPS {
        (0.0, unit(f / e))
    } else {
        let c = d1.dot(&r);
        if e <= EPS {
            (unit(-c / a), 0.0)
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s = if denom > EPS {
                unit((b * f - c * e) / denom)
            } else {
                0.0
            };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = unit(-c / a);
            } else if t > 1.0 {
                t = 1.0;
                s = unit((b - c) / a);
            }
            (s, t)
        }
    };
    let c1 = p1 + d1 * s;
    let c2 = p2 + d2 * t;
    (c1 - c2).norm_squared()
}

/// The capsules of one pose: each body's hub and up to two link pieces,
/// the pedestal (vertical, from the floor to just below frame 0) and the
/// floor's height.
struct Capsules {
    /// Each body's parts, the first `parts[k]` of them present, for the first `n` bodies.
    bodies: [[Capsule; 3]; MAX_LINKS],
    parts: [usize; MAX_LINKS],
    pedestal: Capsule,
    floor_z: f64,
}

impl Capsules {
    /// The surface distance of a pair (m, negative when they overlap) when
    /// it is below `cutoff`; otherwise some value at least `cutoff` (the
    /// broad phase: a pair of pieces whose bounding spheres are `cutoff`
    /// apart is not measured).
    #[inline]
    fn distance(&self, a: Body, b: Body, cutoff: f64) -> f64 {
        let Body::Link(kb) = b else {
            return f64::INFINITY;
        };
        let kb = usize::from(kb) - 1;
        let parts_b = &self.bodies[kb][..self.parts[kb]];
        let mut best = f64::INFINITY;
        match a {
            Body::Floor => {
                for cb in parts_b {
                    let d = cb.a.z.min(cb.b.z) - cb.r - self.floor_z;
                    if d < best {
                        best = d;
                    }
                }
            }
            Body::Pedestal => {
                let p = &self.pedestal;
                let (lo, hi) = (p.a.z.min(p.b.z), p.a.z.max(p.b.z));
                for cb in parts_b {
                    // The bounding sphere's distance from the vertical segment.
                    let m = cb.mid();
                    let (dx, dy) = (m.x - p.b.x, m.y - p.b.y);
                    let dz = (lo - m.z).max(m.z - hi).max(0.0);
                    let reach = cb.bound + p.r + if best < cutoff { best } else { cutoff };
                    if reach <= 0.0 || dx * dx + dy * dy + dz * dz >= reach * reach {
                        continue;
                    }
                    let d = segment_distance(&p.a, &p.b, &cb.a, &cb.b).sqrt() - p.r - cb.r;
                    if d < best {
                        best = d;
                    }
                }
            }
            Body::Link(ka) => {
                let ka = usize::from(ka) - 1;
                for ca in &self.bodies[ka][..self.parts[ka]] {
                    let ma = ca.mid();
                    for cb in parts_b {
                        let reach = ca.bound + cb.bound + if best < cutoff { best } else { cutoff };
                        if reach <= 0.0 || (ma - cb.mid()).norm_squared() >= reach * reach {
                            continue;
                        }
                        let d = segment_distance(&ca.a, &ca.b, &cb.a, &cb.b).sqrt() - ca.r - cb.r;
                        if d < best {
                            best = d;
                        }
                    }
                }
            }
        }
        best
    }
}

impl Robot {
    /// The pairs of bodies ([`Body`]) of `q` closer than `sizes.clearance`,
    /// with their surface distance (m, negative when they overlap), nearest
    /// first. The bodies are capsules of `sizes` along the arm's frames in
    /// the world (base applied).
    ///
    /// # Errors
    /// As [`Robot::fkine`].
    pub fn self_collisions(&self, q: &[f64], sizes: &BodySizes) -> crate::Result<Vec<Contact>> {
        let q = self.joints(q)?;
        Ok(self.contacts(&q, sizes))
    }

    pub(crate) fn contacts(&self, q: &Joints, sizes: &BodySizes) -> Vec<Contact> {
        let capsules = self.capsules(q, sizes);
        let mut out = Vec::new();
        for &(a, b) in &self.pairs {
            let distance = capsules.distance(a, b, sizes.clearance);
            if distance < sizes.clearance {
                out.push(Contact { a, b, distance });
            }
        }
        crate::math::sort_small_by(&mut out, |x, y| x.distance < y.distance);
        out
    }

    /// Every pair's surface distance at `q` (m, negative when they overlap),
    /// in [`Robot::collision_pairs`]' order; a pair `cutoff` or more apart may be given as any
    /// value at least `cutoff` (the broad phase does not measure it).
    pub(crate) fn pair_distances(&self, q: &Joints, sizes: &BodySizes, cutoff: f64) -> Vec<f64> {
        let capsules = self.capsules(q, sizes);
        self.pairs
            .iter()
            .map(|&(a, b)| capsules.distance(a, b, cutoff))
            .collect()
    }

    /// The pairs of bodies the collision check measures (see [`Body`]): not neighbours, not
    /// two bodies that meet at a point (the PUMA's wrist), not the floor or pedestal with the
    /// bodies that stand on them.
    pub fn collision_pairs(&self) -> &[(Body, Body)] {
        &self.pairs
    }

    /// The deepest overlap (distance < 0) of `q`, if any.
    pub(crate) fn overlap(&self, q: &Joints, sizes: &BodySizes) -> Option<Contact> {
        let capsules = self.capsules(q, sizes);
        let mut worst: Option<Contact> = None;
        for &(a, b) in &self.pairs {
            let cutoff = worst.map_or(0.0, |w| w.distance);
            let distance = capsules.distance(a, b, cutoff);
            if distance < cutoff {
                worst = Some(Contact { a, b, distance });
            }
        }
        worst
    }

    /// The deepest overlap of `q`, if any, and a lower bound on every
    /// pair's surface distance, at most `cap` (m): pairs farther than `cap`
    /// are not measured.
    pub(crate) fn overlap_and_margin(
        &self,
        q: &Joints,
        sizes: &BodySizes,
        cap: f64,
    ) -> (Option<Contact>, f64) {
        let capsules = self.capsules(q, sizes);
        let mut worst: Option<Contact> = None;
        let mut margin = cap;
        for &(a, b) in &self.pairs {
            let distance = capsules.distance(a, b, cap);
            if distance < margin {
                margin = distance;
                if distance < 0.0 {
                    worst = Some(Contact { a, b, distance });
                }
            }
        }
        (worst, margin)
    }

    /// How far (m) any point of body `k` or beyond can move, relative to
    /// the pedestal, the floor or any body before it, per radian of joint
    /// `k`: a bound on its distance from joint `k`'s axis (the lengths and
    /// offsets of the links from there out, plus the largest hub or link
    /// radius). The surface distance of every pair changes by at most
    /// `Σ reach[j]·|Δq_j|` between two joint vectors.
    pub(crate) fn joint_reach(&self, sizes: &BodySizes) -> Joints {
        let links = self.links();
        let extent = (0..links.len())
            .map(|k| {
                (0.5 * per_joint(&sizes.hub_length, k).abs() + per_joint(&sizes.hub_radius, k))
                    .max(per_joint(&sizes.link_radius, k))
            })
            .fold(0.0, f64::max);
        // A prismatic joint's offset reaches as far as its longer limit.
        let span = |l: &crate::Link| {
            l.a.abs()
                + l.d.abs()
                + match l.kind {
                    crate::JointKind::Prismatic => {
                        l.offset.abs() + l.qlim[0].abs().max(l.qlim[1].abs())
                    }
                    crate::JointKind::Revolute => 0.0,
                }
        };
        Joints::from_fn(links.len(), |j| {
            let from = j.saturating_sub(1);
            let lengths: f64 = links[from..].iter().map(span).sum();
            lengths + extent
        })
    }

    /// Whether a step from `from` to the joints with frames `to` brings a pair into contact or
    /// further into one: the deepest pair that overlaps at `to` more than
    /// at `from` (by more than rounding, 1e-12 m). A step that leaves an
    /// overlap as deep as it was, or makes it shallower, is free.
    ///
    /// `to` is the step's frames `0T1 … 0T6` (relative to frame 0).
    pub(crate) fn collides(
        &self,
        from: &Joints,
        to: &PerJoint<Frame>,
        sizes: &BodySizes,
    ) -> Option<Contact> {
        let there = self.capsules_of(to, sizes);
        let mut here = None;
        let mut worst: Option<Contact> = None;
        for &(a, b) in &self.pairs {
            let cutoff = worst.map_or(0.0, |w| w.distance);
            let distance = there.distance(a, b, cutoff);
            if distance >= cutoff {
                continue;
            }
            // Rare: only a pair in contact after the step is measured before it.
            let before = here
                .get_or_insert_with(|| self.capsules(from, sizes))
                .distance(a, b, f64::INFINITY);
            if distance < before - 1e-12 {
                worst = Some(Contact { a, b, distance });
            }
        }
        worst
    }

    /// The capsules of `q` in the world (base applied).
    fn capsules(&self, q: &Joints, sizes: &BodySizes) -> Capsules {
        self.capsules_of(&self.link_frames_of(q), sizes)
    }

    /// The capsules of the joints whose frames `0T1 … 0Tn` are `chain`.
    #[inline(always)]
    fn capsules_of(&self, chain: &PerJoint<Frame>, sizes: &BodySizes) -> Capsules {
        let corner_axis = match self.convention() {
            DhConvention::Modified => 0,
            DhConvention::Standard => 2,
        };
        match &self.base_frame {
            Some(base) => capsules_in_world(
                &chain.map(|f| base.compose(&f)),
                &base.p,
                sizes,
                corner_axis,
            ),
            None => capsules_in_world(chain, &Vector3::zeros(), sizes, corner_axis),
        }
    }
}

/// The capsules of the bodies whose world frames are `frames` (`base · 0Tk`,
/// k = 1…n), frame 0's origin at `origin`. A link runs from frame k's origin along its axis
/// `corner_axis` (x in modified DH, where `a` comes first; z in standard DH, where `d` does)
/// to the corner, then on to frame k+1's origin.
#[inline(always)]
fn capsules_in_world(
    frames: &PerJoint<Frame>,
    origin: &Vector3<f64>,
    sizes: &BodySizes,
    corner_axis: usize,
) -> Capsules {
    let none = Capsule::new(Vector3::zeros(), Vector3::zeros(), 0.0, 0.0);
    let n = frames.len();
    let mut bodies = [[none; 3]; MAX_LINKS];
    let mut parts = [1; MAX_LINKS];
    for k in 0..n {
        let f = &frames[k];
        let z: Vector3<f64> = f.r.column(2).into_owned();
        let length = per_joint(&sizes.hub_length, k);
        let half = 0.5 * length;
        let hub_radius = per_joint(&sizes.hub_radius, k);
        bodies[k][0] = Capsule::new(f.p - z * half, f.p + z * half, hub_radius, length);
        if k + 2 <= n {
            let (p, next) = (f.p, frames[k + 1].p);
            let x: Vector3<f64> = f.r.column(corner_axis).into_owned();
            let (to_next, along) = ((next - p).norm_squared(), (next - p).dot(&x));
            let corner = p + x * along;
            let r = per_joint(&sizes.link_radius, k);
            // A piece of no length (the wrist's, Table 1's d1) is inside
            // its hub. The corner is the foot of the perpendicular, so
            // the second piece is √(|next − p|² − along²) long.
            for (a, b, length) in [
                (p, corner, along.abs()),
                (corner, next, (to_next - along * along).max(0.0).sqrt()),
            ] {
                if (b - a).norm_squared() > 1e-18 {
                    bodies[k][parts[k]] = Capsule::new(a, b, r, length);
                    parts[k] += 1;
                }
            }
        }
    }
    let top = origin - Vector3::z() * (0.5 * per_joint(&sizes.hub_length, 0));
    let pedestal = Capsule::new(
        Vector3::new(top.x, top.y, sizes.floor_z),
        top,
        sizes.pedestal_radius,
        (top.z - sizes.floor_z).abs(),
    );
    Capsules {
        bodies,
        parts,
        pedestal,
        floor_z: sizes.floor_z,
    }
}
