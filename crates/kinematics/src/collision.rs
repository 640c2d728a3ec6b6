//! Self-collision: the arm's bodies as capsules (a segment and a radius),
//! matching the shapes the 3D view draws, and the distances between the pairs
//! that can meet.
//!
//! Body `k` (1…6) is what joint `k` moves: its hub (a short cylinder along
//! `z_k` at the origin of frame `k`) and the link from that origin to frame
//! `k+1`'s, through the corner where the modified-DH offset `a_k` ends. The
//! pedestal is a column from the floor to just below frame 0; the floor a
//! plane. Distances are between the capsules' surfaces, m, negative when
//! they overlap.

use nalgebra::Vector3;

use crate::robot::{Joints, Robot, NJOINTS};
use crate::transform::Frame;

/// One body of the arm and its surroundings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Body {
    /// The floor plane.
    Floor,
    /// The pedestal column under frame 0.
    Pedestal,
    /// The body joint `k` (1…6) moves.
    Link(u8),
}

impl Body {
    /// `"floor"`, `"pedestal"`, `"link1"` … `"link6"`.
    pub fn name(self) -> &'static str {
        const LINKS: [&str; 6] = ["link1", "link2", "link3", "link4", "link5", "link6"];
        match self {
            Body::Floor => "floor",
            Body::Pedestal => "pedestal",
            Body::Link(k) => LINKS[usize::from(k.clamp(1, 6)) - 1],
        }
    }
}

/// The sizes of the bodies, m: the 3D view's defaults (`puma-view`'s
/// `SceneOptions`), so that what collides is what the student sees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodySizes {
    /// Floor height in the world frame (the view's `floor_z`).
    pub floor_z: f64,
    /// Pedestal radius.
    pub pedestal_radius: f64,
    /// Link radius of each body 1…6 (the link from its frame to the next).
    pub link_radius: [f64; NJOINTS],
    /// Hub radius of each joint 1…6.
    pub hub_radius: [f64; NJOINTS],
    /// Hub length of each joint 1…6, along its axis.
    pub hub_length: [f64; NJOINTS],
    /// Pairs closer than this are reported (a margin before contact).
    pub clearance: f64,
}

impl BodySizes {
    /// The PUMA560 as the view draws it (see [`BodySizes::default`]).
    pub const VIEW: BodySizes = {
        const LINK: [f64; 6] = [1.0, 1.0, 0.8, 0.7, 0.7, 0.6];
        const HUB_R: [f64; 6] = [1.0, 1.0, 0.9, 0.72, 0.68, 0.62];
        const HUB_L: [f64; 6] = [1.0, 1.0, 0.9, 0.8, 0.75, 0.3];
        const fn scaled(s: [f64; 6], k: f64) -> [f64; 6] {
            [k * s[0], k * s[1], k * s[2], k * s[3], k * s[4], k * s[5]]
        }
        BodySizes {
            floor_z: -0.672,
            pedestal_radius: 0.09,
            link_radius: scaled(LINK, 0.05),
            hub_radius: scaled(HUB_R, 0.065),
            hub_length: scaled(HUB_L, 0.12),
            clearance: 0.03,
        }
    };
}

impl Default for BodySizes {
    /// The PUMA560 as the view draws it: upper arm radius 5 cm, wrist links
    /// thinner, joints 1 and 2 hubs 6.5 cm by 12 cm, pedestal 9 cm, floor
    /// 0.672 m below frame 0, clearance 3 cm ([`BodySizes::VIEW`]).
    fn default() -> Self {
        Self::VIEW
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
pub(crate) const NPAIRS: usize = 16;

/// The pairs that can meet: not neighbours (which share a joint), not within
/// the wrist (bodies 4–6 share the wrist centre), and the pedestal not with
/// the two bodies on top of it.
pub(crate) const PAIRS: [(Body, Body); NPAIRS] = {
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
    /// Each body's parts, the first `parts[k]` of them present.
    bodies: [[Capsule; 3]; NJOINTS],
    parts: [usize; NJOINTS],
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
        let q = Robot::joints(q)?;
        Ok(self.contacts(&q, sizes))
    }

    pub(crate) fn contacts(&self, q: &Joints, sizes: &BodySizes) -> Vec<Contact> {
        let capsules = self.capsules(q, sizes);
        let mut out = Vec::new();
        for (a, b) in PAIRS {
            let distance = capsules.distance(a, b, sizes.clearance);
            if distance < sizes.clearance {
                out.push(Contact { a, b, distance });
            }
        }
        crate::math::sort_small_by(&mut out, |x, y| x.distance < y.distance);
        out
    }

    /// Every pair's surface distance at `q` (m, negative when they overlap),
    /// in [`PAIRS`]' order; a pair `cutoff` or more apart may be given as any
    /// value at least `cutoff` (the broad phase does not measure it).
    pub(crate) fn pair_distances(
        &self,
        q: &Joints,
        sizes: &BodySizes,
        cutoff: f64,
    ) -> [f64; NPAIRS] {
        let capsules = self.capsules(q, sizes);
        PAIRS.map(|(a, b)| capsules.distance(a, b, cutoff))
    }

    /// The deepest overlap (distance < 0) of `q`, if any.
    pub(crate) fn overlap(&self, q: &Joints, sizes: &BodySizes) -> Option<Contact> {
        let capsules = self.capsules(q, sizes);
        let mut worst: Option<Contact> = None;
        for (a, b) in PAIRS {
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
        for (a, b) in PAIRS {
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
        let extent = (0..NJOINTS)
            .map(|k| {
                (0.5 * sizes.hub_length[k].abs() + sizes.hub_radius[k]).max(sizes.link_radius[k])
            })
            .fold(0.0, f64::max);
        std::array::from_fn(|j| {
            let from = j.saturating_sub(1);
            let lengths: f64 = links[from..].iter().map(|l| l.a.abs() + l.d.abs()).sum();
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
        to: &[Frame; NJOINTS],
        sizes: &BodySizes,
    ) -> Option<Contact> {
        let there = self.capsules_of(to, sizes);
        let mut here = None;
        let mut worst: Option<Contact> = None;
        for (a, b) in PAIRS {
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
        self.capsules_of(&self.chain(q), sizes)
    }

    /// The capsules of the joints whose frames `0T1 … 0T6` are `chain`.
    #[inline(always)]
    fn capsules_of(&self, chain: &[Frame; NJOINTS], sizes: &BodySizes) -> Capsules {
        match &self.base_frame {
            Some(base) => capsules_in_world(&chain.map(|f| base.compose(&f)), &base.p, sizes),
            None => capsules_in_world(chain, &Vector3::zeros(), sizes),
        }
    }
}

/// The capsules of the bodies whose world frames are `frames` (`base · 0Tk`,
/// k = 1…6), frame 0's origin at `origin`.
#[inline(always)]
fn capsules_in_world(
    frames: &[Frame; NJOINTS],
    origin: &Vector3<f64>,
    sizes: &BodySizes,
) -> Capsules {
    let none = Capsule::new(Vector3::zeros(), Vector3::zeros(), 0.0, 0.0);
    let mut bodies = [[none; 3]; NJOINTS];
    let mut parts = [1; NJOINTS];
    for k in 0..NJOINTS {
        let f = &frames[k];
        let z: Vector3<f64> = f.r.column(2).into_owned();
        let length = sizes.hub_length[k];
        let half = 0.5 * length;
        bodies[k][0] = Capsule::new(f.p - z * half, f.p + z * half, sizes.hub_radius[k], length);
        if k + 2 <= NJOINTS {
            let (p, next) = (f.p, frames[k + 1].p);
            let x: Vector3<f64> = f.r.column(0).into_owned();
            let (to_next, along) = ((next - p).norm_squared(), (next - p).dot(&x));
            let corner = p + x * along;
            let r = sizes.link_radius[k];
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
    let top = origin - Vector3::z() * (0.5 * sizes.hub_length[0]);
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
