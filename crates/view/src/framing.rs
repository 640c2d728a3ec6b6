//! Framing the default view: the region the arm can reach ([`Reach`]) and the camera distance
//! and target that fit it into the viewport ([`Camera::frame`]).

use nalgebra::Vector3;

use crate::arm::{flange_hub, flange_start, scale, JOINT_L_SCALE, PLINTH_SCALE};
use crate::camera::Camera;
use crate::options::SceneOptions;
use crate::scene::ArmPose;

/// The region the default view keeps in frame: the arm's reach, in world metres, z up.
///
/// It is the **upper half** of the reach sphere (centre `center`, radius `radius`: everything
/// at or above the shoulder's height that the drawn arm can touch, in every direction) plus the
/// pedestal's foot (a disc of `foot_radius` on the floor at `floor_z` under the shoulder). The
/// part of the sphere below the shoulder is left out on purpose: framing it down to the floor
/// in front of the arm would make the arm a third of the canvas. Poses that reach down and far
/// out (the tool near the floor, 0.6 m in front) can therefore leave the bottom edge; every
/// pose with the wrist at or above the shoulder, the arm hanging down by the pedestal (qA) and
/// the arm up (qr) stay inside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reach {
    /// The shoulder: the origin of frame 1, world metres (where joints 1 and 2 meet on the
    /// PUMA560).
    pub center: Vector3<f64>,
    /// How far the drawn arm reaches from `center`, metres.
    pub radius: f64,
    /// World z of the floor, metres.
    pub floor_z: f64,
    /// Radius of the pedestal's foot on the floor, metres.
    pub foot_radius: f64,
}

/// Fraction of the half-width and half-height left free around the framed reach.
pub const FRAME_MARGIN: f64 = 0.04;

/// How much of the reach to either side the framing keeps: the envelope's rings have this
/// fraction of the reach radius horizontally. Where the canvas is wide, its height limits the
/// fit and this changes nothing; in a square or portrait canvas (the embed's view beside its
/// sliders is 344 × 466 px) the full sideways reach (1.93 m across) would leave the arm a
/// quarter of the height: keeping 0.62 of it makes the arm at qA 40 % of the height, and only
/// an arm stretched out sideways near the horizontal leaves the canvas there.
pub const SIDE_REACH: f64 = 0.62;

/// How far the drawn flange of an arm of `n` joints, its frame origins `o` (0…n),
/// sticks out past its tool frame (frame 6 of the PUMA560) along its approach axis, metres: the
/// flange disc's far end, or half the last hub's length when it is centred on the tool frame
/// (see [`flange_start`]).
pub(crate) fn flange_length(options: &SceneOptions, o: &[Vector3<f64>], n: usize) -> f64 {
    if options.bodies.is_none() {
        let joint = options.joint_length.abs();
        return 0.5 * joint * scale(&JOINT_L_SCALE, flange_hub(n))
            + 1.1 * joint * scale(&JOINT_L_SCALE, n.saturating_sub(1));
    }
    if n == 0 {
        return 0.0;
    }
    let last = options.hub_length(n - 1).abs();
    match flange_start(options, &o[n], &o[flange_hub(n) + 1], n) {
        // the disc's start (half the flange hub's length and a tenth of its own) and its
        // length, summed as above: the PUMA560's bodies frame it to the last bit as its
        // defaults do
        Some(_) => 0.5 * options.hub_length(flange_hub(n)).abs() + 1.1 * last,
        None => 0.5 * last,
    }
}

/// Appends world points (metres) whose hull holds the arm drawn at `pose` with `options`: a cube
/// around each frame origin that holds the joint drawn there, and the tip of the flange past
/// the tool frame (frame 6 of the PUMA560). What [`crate::ViewState`] keeps in frame besides the reach, for the arm and each
/// ghost arm. `pose` must be finite.
pub(crate) fn drawn_extent(pose: &ArmPose, options: &SceneOptions, out: &mut Vec<Vector3<f64>>) {
    // every drawn joint (a cylinder about its frame origin) lies in a cube of this half-size
    let pad = match &options.bodies {
        None => options
            .joint_radius
            .abs()
            .max(options.link_radius.abs())
            .max(0.5 * options.joint_length.abs()),
        Some(b) => b
            .hub_radius
            .iter()
            .chain(&b.link_radius)
            .map(|r| r.abs())
            .chain(b.hub_length.iter().map(|l| 0.5 * l.abs()))
            .fold(0.0, f64::max),
    };
    let n = pose.joints();
    let o: Vec<Vector3<f64>> = (0..=n).map(|i| pose.origin(i)).collect();
    for &c in &o {
        for k in 0..8 {
            let corner = |bit: usize| if k & bit == 0 { -pad } else { pad };
            out.push(c + Vector3::new(corner(1), corner(2), corner(4)));
        }
    }
    let tool = pose.tool();
    let approach = Vector3::new(tool[(0, 2)], tool[(1, 2)], tool[(2, 2)]);
    out.push(o[n] + approach * flange_length(options, &o, n));
}

impl Reach {
    /// The PUMA560 of the paper (Table 1) with the default [`SceneOptions`]: shoulder at the
    /// origin, radius 0.966 m (see [`Reach::of_pose`]), floor at −0.672 m. Used until a pose is
    /// known.
    #[must_use]
    pub fn puma560() -> Self {
        Self {
            center: Vector3::zeros(),
            radius: 0.9658,
            floor_z: -0.672,
            foot_radius: 0.135,
        }
    }

    /// The reach of the arm whose frames `pose` holds, drawn with `options`. Model-dependent
    /// through the frames only, and the same for every pose of one model: the segments between
    /// consecutive frame origins have fixed lengths for revolute joints. With `ρ = |o₂ − o₁|`
    /// (the shoulder offset, d₂ = 0.1491 m; 0 for one joint) and `S = Σᵢ₌₂…ₙ₋₁ |oᵢ₊₁ − oᵢ|`
    /// (upper arm, forearm, wrist, tool), the radius is `√(ρ² + S²)` plus how far the drawn
    /// flange sticks out past the tool frame `n` — exact for PUMA-type arms (`n` = 6), whose
    /// shoulder offset lies along joint 2's axis, square to the plane the rest of the arm moves
    /// in (0.878 + 0.088 m for the paper's table). `None` for a non-finite or degenerate pose
    /// (all frames at one point, or none).
    #[must_use]
    pub fn of_pose(pose: &ArmPose, options: &SceneOptions) -> Option<Self> {
        let n = pose.joints();
        if !pose.is_finite() || n == 0 {
            return None;
        }
        let o: Vec<Vector3<f64>> = (0..=n).map(|i| pose.origin(i)).collect();
        let rho = if n >= 2 { (o[2] - o[1]).norm() } else { 0.0 };
        let s: f64 = (2..n).map(|i| (o[i + 1] - o[i]).norm()).sum();
        let radius = (rho * rho + s * s).sqrt() + flange_length(options, &o, n);
        if !(radius.is_finite() && rho + s > 1e-3) {
            return None;
        }
        Some(Self {
            center: o[1],
            radius,
            floor_z: options.drawn_floor_z(),
            foot_radius: options.drawn_pedestal_radius().abs() * PLINTH_SCALE,
        })
    }

    /// World points whose hull is the framed region: rings of the upper hemisphere every 15°
    /// (36 points each, squeezed sideways to [`SIDE_REACH`]), its pole and the pedestal's foot
    /// (16 points).
    #[must_use]
    pub fn envelope(&self) -> Vec<Vector3<f64>> {
        const AROUND: usize = 36;
        let mut pts = Vec::with_capacity(6 * AROUND + 17);
        let r = self.radius.abs();
        for ring in 0..6 {
            let (se, ce) = (ring as f64 * 15f64.to_radians()).sin_cos();
            for k in 0..AROUND {
                let (sa, ca) = (k as f64 * core::f64::consts::TAU / AROUND as f64).sin_cos();
                let side = ce * SIDE_REACH;
                pts.push(self.center + Vector3::new(side * ca, side * sa, se) * r);
            }
        }
        pts.push(self.center + Vector3::z() * r);
        for k in 0..16 {
            let (sa, ca) = (k as f64 * core::f64::consts::TAU / 16.0).sin_cos();
            let foot = Vector3::new(ca, sa, 0.0) * self.foot_radius;
            pts.push(Vector3::new(
                self.center.x + foot.x,
                self.center.y + foot.y,
                self.floor_z,
            ));
        }
        pts
    }
}

impl Camera {
    /// Keep the orientation and field of view, and move the camera so that `reach`'s envelope
    /// ([`Reach::envelope`]) just fits the viewport with [`FRAME_MARGIN`] on every side: in a
    /// wide viewport its height fills the canvas height, in a narrow one its width fills the
    /// width. The orbit target is put at the depth of the shoulder, on the viewing axis.
    pub fn frame(&mut self, reach: &Reach) {
        self.frame_points(&reach.envelope(), &reach.center, FRAME_MARGIN);
    }

    /// Keep the orientation and field of view, and place the eye where the perspective view
    /// frustum, shrunk by `margin` (a fraction of each half-extent, 0–0.9), just contains every
    /// world point of `points` (metres): the nearest eye position along the viewing direction
    /// with the points centred in the limiting dimension. The target becomes the point on the
    /// viewing axis at the depth of `pivot`. Non-finite points are skipped; nothing changes for
    /// an empty set or a pivot that would end up behind the eye. The distance is clamped to
    /// [`Camera::MIN_DISTANCE`]..=[`Camera::MAX_DISTANCE`] (the framing is then not exact).
    pub fn frame_points(&mut self, points: &[Vector3<f64>], pivot: &Vector3<f64>, margin: f64) {
        let v = self.view();
        let keep = 1.0 - crate::clamp(margin, 0.0, 0.9);
        let ty = (0.5 * self.fov_y()).tan() * keep;
        let tx = ty * self.css_width() / self.css_height();
        let (mut ax, mut bx) = (f64::NEG_INFINITY, f64::INFINITY);
        let (mut ay, mut by) = (f64::NEG_INFINITY, f64::INFINITY);
        for p in points.iter().filter(|p| p.iter().all(|c| c.is_finite())) {
            let (x, y, z) = (p.dot(&v.right), p.dot(&v.up), p.dot(&v.forward));
            // the eye (ex, ey, ez) sees p inside the frustum iff |x − ex| ≤ t·(z − ez)
            ax = ax.max(x - tx * z);
            bx = bx.min(x + tx * z);
            ay = ay.max(y - ty * z);
            by = by.min(y + ty * z);
        }
        if !(ax.is_finite() && bx.is_finite() && ay.is_finite() && by.is_finite()) {
            return;
        }
        let ez = ((bx - ax) / (2.0 * tx)).min((by - ay) / (2.0 * ty));
        let eye = v.right * (0.5 * (ax + bx)) + v.up * (0.5 * (ay + by)) + v.forward * ez;
        let depth = pivot.dot(&v.forward) - ez;
        if !(depth.is_finite() && depth > 0.0) {
            return;
        }
        self.set_distance(depth);
        self.set_target(eye + v.forward * depth);
    }
}
