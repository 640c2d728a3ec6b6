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

impl Default for BodySizes {
    /// The PUMA560 as the view draws it: upper arm radius 5 cm, wrist links
    /// thinner, joints 1 and 2 hubs 6.5 cm by 12 cm, pedestal 9 cm, floor
    /// 0.672 m below frame 0, clearance 3 cm.
    fn default() -> Self {
        const LINK: [f64; 6] = [1.0, 1.0, 0.8, 0.7, 0.7, 0.6];
        const HUB_R: [f64; 6] = [1.0, 1.0, 0.9, 0.72, 0.68, 0.62];
        const HUB_L: [f64; 6] = [1.0, 1.0, 0.9, 0.8, 0.75, 0.3];
        Self {
            floor_z: -0.672,
            pedestal_radius: 0.09,
            link_radius: LINK.map(|s| 0.05 * s),
            hub_radius: HUB_R.map(|s| 0.065 * s),
            hub_length: HUB_L.map(|s| 0.12 * s),
            clearance: 0.03,
        }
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

/// A capsule: segment `a`–`b`, radius `r`.
#[derive(Debug, Clone, Copy)]
struct Capsule {
    a: Vector3<f64>,
    b: Vector3<f64>,
    r: f64,
}

/// The pairs that can meet: not neighbours (which share a joint), not within
/// the wrist (bodies 4–6 share the wrist centre), and the pedestal not with
/// the two bodies on top of it.
const PAIRS: [(Body, Body); 16] = {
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
        let base = self.base_frame.unwrap_or(Frame::IDENTITY);
        let chain = self.chain(q);
        let frames: [Frame; NJOINTS + 1] = std::array::from_fn(|i| {
            if i == 0 {
                base
            } else {
                base.compose(&chain[i - 1])
            }
        });
        // Each body: its hub and up to two link pieces.
        let mut bodies = [[None; 3]; NJOINTS];
        for k in 0..NJOINTS {
            let f = &frames[k + 1];
            let z: Vector3<f64> = f.r.column(2).into_owned();
            let half = 0.5 * sizes.hub_length[k];
            bodies[k][0] = Some(Capsule {
                a: f.p - z * half,
                b: f.p + z * half,
                r: sizes.hub_radius[k],
            });
            if k + 2 <= NJOINTS {
                let (p, next) = (f.p, frames[k + 2].p);
                let x: Vector3<f64> = f.r.column(0).into_owned();
                let corner = p + x * (next - p).dot(&x);
                let r = sizes.link_radius[k];
                // A piece of no length (the wrist's, Table 1's d1) is inside its hub.
                let piece = |a: Vector3<f64>, b: Vector3<f64>| {
                    ((b - a).norm_squared() > 1e-18).then_some(Capsule { a, b, r })
                };
                bodies[k][1] = piece(p, corner);
                bodies[k][2] = piece(corner, next);
            }
        }
        let top = frames[0].p - Vector3::z() * (0.5 * sizes.hub_length[0]);
        let pedestal = Capsule {
            a: Vector3::new(top.x, top.y, sizes.floor_z),
            b: top,
            r: sizes.pedestal_radius,
        };
        let mut out = Vec::new();
        for (a, b) in PAIRS {
            let Body::Link(kb) = b else { continue };
            let parts_b = &bodies[usize::from(kb) - 1];
            let mut best = f64::INFINITY;
            for cb in parts_b.iter().flatten() {
                let d = match a {
                    Body::Floor => cb.a.z.min(cb.b.z) - cb.r - sizes.floor_z,
                    Body::Pedestal => {
                        segment_distance(&pedestal.a, &pedestal.b, &cb.a, &cb.b).sqrt()
                            - pedestal.r
                            - cb.r
                    }
                    Body::Link(ka) => bodies[usize::from(ka) - 1]
                        .iter()
                        .flatten()
                        .map(|ca| segment_distance(&ca.a, &ca.b, &cb.a, &cb.b).sqrt() - ca.r - cb.r)
                        .fold(f64::INFINITY, f64::min),
                };
                best = best.min(d);
            }
            if best < sizes.clearance {
                out.push(Contact {
                    a,
                    b,
                    distance: best,
                });
            }
        }
        crate::math::sort_small_by(&mut out, |x, y| x.distance < y.distance);
        out
    }
}
