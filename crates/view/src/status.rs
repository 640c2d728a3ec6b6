//! "Before it happens": how close the arm is to trouble, as the view shows it — each body tinted
//! by how near its joint is to a limit (the joint sliders' scale), bodies in or near contact
//! outlined, and the wrist, elbow and shoulder singularity distances as small labels on the arm.
//!
//! The view does no kinematics: [`ArmStatus`] carries numbers the caller computed (the wasm
//! adapter, from the kinematics crate's `limit_margins`, `self_collisions` and `singularities`);
//! this module only turns them into colours and labels.

use std::borrow::Cow;

use nalgebra::Vector3;

use crate::arm::Solid;
use crate::color::Rgba;
use crate::display::{Layer, Part, Primitive, ScreenPoint, Stroke};
use crate::scene::{translation, ArmPose, Builder};

/// Bodies the status speaks of: index 0 is the pedestal, `k` (1–12) the body joint `k` moves —
/// its joint cylinder ([`Part::Joint`]`(k)`) and the link leaving frame `k` ([`Part::Link`]`(k)`),
/// as the kinematics crate's collision bodies `"link1"` … `"link12"` (an arm has at most 12
/// joints, its `MAX_LINKS`; the PUMA560 uses bodies 0–6).
pub const BODIES: usize = 13;

/// Margins (fractions of a joint's range from its nearer limit) below this are "at the limit".
/// Rounding only: one slider step is ~3·10⁻⁴ of the smallest range.
pub const AT_LIMIT: f64 = 1e-6;
/// Margins below this (10 % of the range) are "near the limit", the joint sliders' amber band.
pub const NEAR_LIMIT: f64 = 0.1;
/// A singularity's label shows while its distance is below this many times its "near"
/// threshold (so 15°, 15° and 15 cm for the PUMA560): far from all three, nothing is drawn.
pub const SINGULARITY_LABEL_FACTOR: f64 = 3.0;

/// How close a joint is to its limits, on the joint sliders' scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub enum LimitLevel {
    /// More than 10 % of the range from both limits: no tint.
    #[default]
    Clear,
    /// Within 10 % of the range from a limit: amber.
    Near,
    /// At a limit (or outside): red.
    At,
}

impl LimitLevel {
    /// The level of a margin ([`ArmStatus::limit_margins`]); NaN is `Clear`.
    #[must_use]
    pub fn of(margin: f64) -> Self {
        if margin < AT_LIMIT {
            Self::At
        } else if margin < NEAR_LIMIT {
            Self::Near
        } else {
            Self::Clear
        }
    }
}

/// How close a body is to another.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub enum ContactLevel {
    /// Farther than the clearance from everything.
    #[default]
    Clear,
    /// Within the clearance ([`crate::SceneOptions::contact_clearance`]) but not touching.
    Near,
    /// Overlapping another body (distance < 0).
    Contact,
}

impl ContactLevel {
    /// The level of a surface distance `d` (m) under `clearance` (m); NaN is `Clear`.
    #[must_use]
    pub fn of(d: f64, clearance: f64) -> Self {
        if d < 0.0 {
            Self::Contact
        } else if d < clearance {
            Self::Near
        } else {
            Self::Clear
        }
    }
}

/// The three singularities the labels name, in the order of [`SingularityStatus`]'s fields.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SingularityKind {
    /// θ5 near 0 (joints 4 and 6 aligned), labelled at joint 5.
    Wrist,
    /// The arm stretched or folded, labelled at joint 3.
    Elbow,
    /// The wrist centre over the waist axis, labelled at joint 1.
    Shoulder,
}

impl SingularityKind {
    /// Wrist, elbow, shoulder.
    pub const ALL: [Self; 3] = [Self::Wrist, Self::Elbow, Self::Shoulder];

    /// The joint (1–6 of the PUMA560) the label sits at and the highlight rings.
    #[must_use]
    pub fn joint(self) -> usize {
        match self {
            Self::Wrist => 5,
            Self::Elbow => 3,
            Self::Shoulder => 1,
        }
    }
}

/// One singularity distance: `value` (rad for the wrist and elbow, m for the shoulder) and the
/// distance under which it counts as near (the kinematics crate's `WRIST_NEAR` …).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingularityDistance {
    /// How far the arm is from the singularity.
    pub value: f64,
    /// Below this it is "near": the label turns to the warning colour and the joint is ringed.
    pub near: f64,
}

impl SingularityDistance {
    /// Whether it is near.
    #[must_use]
    pub fn is_near(&self) -> bool {
        self.value < self.near
    }

    /// Whether its label shows (within [`SINGULARITY_LABEL_FACTOR`] × `near`).
    #[must_use]
    pub fn is_labelled(&self) -> bool {
        self.value < SINGULARITY_LABEL_FACTOR * self.near
    }
}

/// The wrist, elbow and shoulder singularity distances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingularityStatus {
    /// |θ5| from a multiple of π, rad.
    pub wrist: SingularityDistance,
    /// The elbow angle from stretched or folded, rad.
    pub elbow: SingularityDistance,
    /// The wrist centre's distance from the waist axis's plane, m.
    pub shoulder: SingularityDistance,
}

impl SingularityStatus {
    /// The distance of `kind`.
    #[must_use]
    pub fn get(&self, kind: SingularityKind) -> SingularityDistance {
        match kind {
            SingularityKind::Wrist => self.wrist,
            SingularityKind::Elbow => self.elbow,
            SingularityKind::Shoulder => self.shoulder,
        }
    }
}

/// What the caller knows about the arm's pose beyond its frames. The default (nothing known)
/// draws the arm as before: no tints, no outlines, no labels.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmStatus {
    /// Per joint 1–n (index 0–n−1): its distance from the nearer limit as a fraction of its
    /// range (0 at a limit, 0.5 mid-range, negative outside), or `None` for no limit tint. A
    /// joint without a value has no tint.
    pub limit_margins: Option<Vec<f64>>,
    /// Per body ([`BODIES`]: 0 the pedestal, `k` the body joint `k` moves): the surface distance
    /// (m) to the nearest body it can meet, negative when they overlap, `INFINITY` when nothing
    /// is near.
    pub contacts: [f64; BODIES],
    /// The singularity distances, or `None` for no labels (a model the closed form does not
    /// cover).
    pub singularities: Option<SingularityStatus>,
}

impl Default for ArmStatus {
    fn default() -> Self {
        Self {
            limit_margins: None,
            contacts: [f64::INFINITY; BODIES],
            singularities: None,
        }
    }
}

impl ArmStatus {
    /// The limit level of joint `k` (1–n); `Clear` without its margin.
    #[must_use]
    pub fn limit_level(&self, k: usize) -> LimitLevel {
        match (&self.limit_margins, k.checked_sub(1)) {
            (Some(m), Some(i)) => m.get(i).map_or(LimitLevel::Clear, |&v| LimitLevel::of(v)),
            _ => LimitLevel::Clear,
        }
    }

    /// The contact level of body `b` (0 pedestal, 1–n) under `clearance` (m).
    #[must_use]
    pub fn contact_level(&self, b: usize, clearance: f64) -> ContactLevel {
        self.contacts
            .get(b)
            .map_or(ContactLevel::Clear, |&d| ContactLevel::of(d, clearance))
    }

    /// Record that bodies `a` and `b` (indices as [`ArmStatus::contacts`]; out of range ones,
    /// such as the floor, are skipped) are `distance` m apart.
    pub fn add_contact(&mut self, a: Option<usize>, b: Option<usize>, distance: f64) {
        for body in [a, b].into_iter().flatten() {
            if let Some(d) = self.contacts.get_mut(body) {
                *d = d.min(distance);
            }
        }
    }
}

/// The body (index into [`ArmStatus::contacts`]) an arm part belongs to: the pedestal 0, joint
/// `k` and the link leaving frame `k` are body `k`; the link from frame 0 (fixed) is none.
#[must_use]
pub fn body_of(part: Part) -> Option<usize> {
    match part {
        Part::Pedestal => Some(0),
        Part::Joint(k) | Part::Link(k) if (1..BODIES).contains(&usize::from(k)) => {
            Some(usize::from(k))
        }
        _ => None,
    }
}

impl Builder<'_> {
    /// The base colour of an arm solid after its limit tint and contact colour, and the outline
    /// (the silhouette, drawn over its facets) a body near or in contact gets.
    pub(crate) fn status_look(&self, part: Part, base: Rgba) -> (Rgba, Option<Stroke>) {
        let opt = self.opt;
        let pal = &opt.palette;
        let Some(body) = body_of(part) else {
            return (base, None);
        };
        let mut color = base;
        if opt.show_limit_tint && body >= 1 {
            // Joints are orange already: they take the tint whole, links keep a trace of grey.
            let strength = if matches!(part, Part::Joint(_)) {
                1.0
            } else {
                0.8
            };
            color = match opt.status.limit_level(body) {
                LimitLevel::Clear => color,
                LimitLevel::Near => color.mix(pal.limit_near, strength),
                LimitLevel::At => color.mix(pal.limit_at, strength),
            };
        }
        if !opt.show_contacts {
            return (color, None);
        }
        match opt.status.contact_level(body, opt.contact_clearance) {
            ContactLevel::Clear => (color, None),
            ContactLevel::Near => (
                if body == 0 {
                    // the pedestal has no limit tint: a faint blush says which one is near
                    color.mix(pal.contact, 0.3)
                } else {
                    color
                },
                Some(Stroke {
                    color: pal.contact_near_outline,
                    width: self.px(1.5),
                }),
            ),
            ContactLevel::Contact => (
                color.mix(pal.contact, 0.9),
                Some(Stroke {
                    color: pal.contact_outline,
                    width: self.px(2.5),
                }),
            ),
        }
    }

    /// The silhouette of a solid drawn by [`Builder::cylinder`] (the hull of its end rims, at
    /// the facets' own angles, so it is the drawn cylinder's own silhouette), stroked, unfilled,
    /// just in front of its facets in the sort.
    pub(crate) fn outline(&mut self, s: &Solid, stroke: Stroke) {
        let Some((len, _, u, v)) = s.axes() else {
            return;
        };
        let n = self.turns.facets();
        let mut pts: Vec<ScreenPoint> = Vec::with_capacity(2 * n);
        for c in [s.a, s.b] {
            for &(sk, ck) in &self.turns.edges[..n] {
                match self.view.project(&(c + (u * ck + v * sk) * s.radius)) {
                    Some((x, y, _)) => pts.push(ScreenPoint::new(x, y)),
                    None => return,
                }
            }
        }
        let hull = crate::ghosts::convex_hull(pts);
        if hull.len() < 3 {
            return;
        }
        // The whole solid's bounding sphere holds every section's, so its nearest point sorts
        // before (nearer than) all of the solid's facets: the outline lands on top of them.
        let mid = (s.a + s.b) * 0.5;
        let bound = (0.25 * len * len + s.radius * s.radius).sqrt();
        let key = self.view.to_view(&mid).z - bound - 1e-6;
        let body = body_of(s.part).unwrap_or(0) as u8;
        self.list.push(
            Layer::Scene,
            Part::Contact(body),
            key,
            Primitive::Polygon {
                points: hull,
                fill: Rgba::default(),
                stroke: Some(stroke),
            },
        );
    }

    /// The singularity labels (those within [`SINGULARITY_LABEL_FACTOR`] of near) beside joints
    /// 5, 3 and 1, on a pale plate, and a ring on the joint of each one that is near.
    pub(crate) fn singularity_labels(&mut self, pose: &ArmPose) {
        let opt = self.opt;
        let Some(status) = opt.status.singularities else {
            return;
        };
        if !opt.show_singularities {
            return;
        }
        let size = self.px(opt.label_size);
        let pad = self.px(3.0);
        let mut placed: Vec<(f64, f64, f64, f64)> = Vec::with_capacity(3);
        for (i, kind) in SingularityKind::ALL.into_iter().enumerate() {
            let dist = status.get(kind);
            if !dist.is_labelled() || !dist.value.is_finite() {
                continue;
            }
            let joint = kind.joint();
            if joint > pose.joints() {
                continue; // not an arm of the PUMA family's joints
            }
            let centre: Vector3<f64> = translation(&pose.world(joint));
            let Some((x, y, depth)) = self.view.project(&centre) else {
                continue;
            };
            let near = dist.is_near();
            let part = Part::Singularity(kind);
            let radius = self.view.px_at_depth(opt.hub_radius(joint - 1), depth);
            if near {
                self.list.push(
                    Layer::Overlay,
                    part,
                    depth,
                    Primitive::Circle {
                        center: ScreenPoint::new(x, y),
                        radius: radius + self.px(4.0),
                        fill: None,
                        stroke: Some(Stroke {
                            color: opt.palette.singularity_near,
                            width: self.px(2.0),
                        }),
                    },
                );
            }
            let text = label_text(&opt.singularity_names[i], kind, dist.value);
            let width = text_width(&text, size) + 2.0 * pad;
            let height = size + 2.0 * pad;
            // to the right of the joint, a little above its centre; moved down past a label
            // already placed when they would overlap
            let mut left = x + radius + self.px(6.0);
            let mut top = y - radius - 0.5 * height;
            for _ in 0..3 {
                let hit = placed.iter().find(|&&(l, t, w, h)| {
                    left < l + w && l < left + width && top < t + h && t < top + height
                });
                match hit {
                    Some(&(_, t, _, h)) => top = t + h + self.px(2.0),
                    None => break,
                }
            }
            left = left.min(self.list.width - width).max(0.0);
            placed.push((left, top, width, height));
            let plate = [
                ScreenPoint::new(left, top),
                ScreenPoint::new(left + width, top),
                ScreenPoint::new(left + width, top + height),
                ScreenPoint::new(left, top + height),
            ];
            let (ink, edge) = if near {
                (opt.palette.singularity_near, opt.palette.singularity_near)
            } else {
                (
                    opt.palette.singularity_text,
                    opt.palette.singularity_plate_edge,
                )
            };
            self.list.push(
                Layer::Overlay,
                part,
                depth,
                Primitive::Polygon {
                    points: plate.to_vec(),
                    fill: opt.palette.singularity_plate,
                    stroke: Some(Stroke {
                        color: edge,
                        width: self.px(1.0),
                    }),
                },
            );
            self.list.push(
                Layer::Overlay,
                part,
                depth,
                Primitive::Text {
                    at: ScreenPoint::new(left + 0.5 * width, top + 0.5 * height),
                    text: Cow::Owned(text),
                    color: ink,
                    size,
                },
            );
        }
    }
}

/// `"wrist 3.2°"`, `"shoulder 42 mm"`: the name and the distance, degrees to a tenth for the
/// angles, whole millimetres for the shoulder. Integer formatting only (float formatting would
/// add ~20 KB to the wasm module).
#[must_use]
pub fn label_text(name: &str, kind: SingularityKind, value: f64) -> String {
    let value = value.max(0.0);
    match kind {
        SingularityKind::Shoulder => {
            let mm = (value * 1000.0).round() as u64;
            format!("{name} {mm} mm")
        }
        SingularityKind::Wrist | SingularityKind::Elbow => {
            let tenths = (value.to_degrees() * 10.0).round() as u64;
            format!("{name} {}.{}°", tenths / 10, tenths % 10)
        }
    }
}

/// A width estimate (device px) of `text` at `size` px in the label font: no text metrics here,
/// so ~0.56 em a Latin character and 1 em an ideograph.
fn text_width(text: &str, size: f64) -> f64 {
    text.chars()
        .map(|c| if c >= '\u{2E80}' { 1.0 } else { 0.56 })
        .sum::<f64>()
        * size
}
