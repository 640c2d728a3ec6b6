//! The display list: what the backend draws, in order.

use std::borrow::Cow;

use crate::color::Rgba;
use crate::status::SingularityKind;

/// A point on the canvas, device pixels, origin top-left, x right, y down.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ScreenPoint {
    /// Device px from the left edge.
    pub x: f64,
    /// Device px from the top edge.
    pub y: f64,
}

impl ScreenPoint {
    /// A point at `(x, y)` device px.
    #[must_use]
    pub const fn new(x: f64, y: f64) -> Self {
        Self { x, y }
    }
}

/// An axis-aligned screen rectangle: top-left corner and size, in the pixels its producer names
/// (device px in a [`DisplayList`], CSS px from [`crate::ViewState::arm_bounds`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Rect {
    /// Left edge.
    pub x: f64,
    /// Top edge.
    pub y: f64,
    /// Width (≥ 0).
    pub width: f64,
    /// Height (≥ 0).
    pub height: f64,
}

/// An outline: colour and width in device px.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stroke {
    /// Stroke colour.
    pub color: Rgba,
    /// Line width, device px.
    pub width: f64,
}

/// One 2D drawing command. All coordinates and widths are device pixels; lines have round caps
/// and joins.
#[derive(Debug, Clone, PartialEq)]
pub enum Primitive {
    /// A closed, filled polygon (a cylinder facet, a cap, the floor), optionally outlined.
    /// Facets are outlined with their own fill colour to hide anti-aliasing seams.
    Polygon {
        /// Vertices in drawing order (at least 3).
        points: Vec<ScreenPoint>,
        /// Fill colour.
        fill: Rgba,
        /// Optional outline.
        stroke: Option<Stroke>,
    },
    /// A straight line segment.
    Line {
        /// Start point.
        from: ScreenPoint,
        /// End point.
        to: ScreenPoint,
        /// Width, device px.
        width: f64,
        /// Colour.
        color: Rgba,
    },
    /// An open polyline (the tip trail).
    Polyline {
        /// Vertices in order (at least 2).
        points: Vec<ScreenPoint>,
        /// Width, device px.
        width: f64,
        /// Colour.
        color: Rgba,
    },
    /// A circle, filled and/or outlined (the ghost target marker).
    Circle {
        /// Centre.
        center: ScreenPoint,
        /// Radius, device px.
        radius: f64,
        /// Optional fill.
        fill: Option<Rgba>,
        /// Optional outline.
        stroke: Option<Stroke>,
    },
    /// A short label centred on `at` (axis names x/y/z).
    Text {
        /// Centre of the text, device px.
        at: ScreenPoint,
        /// The text.
        text: Cow<'static, str>,
        /// Colour.
        color: Rgba,
        /// Font size, device px.
        size: f64,
    },
}

/// Drawing pass of an item. The backend draws all `Ground` items first (in insertion order), then
/// `Scene` items back to front by depth (painter's algorithm), then `Overlay` items in insertion
/// order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Layer {
    /// Floor, shadow and grid (in that order): always behind the arm.
    Ground,
    /// Depth-sorted solid geometry (and, unless annotations are on top, the annotations).
    Scene,
    /// Annotations drawn over everything (triads, joint axes, labels) when
    /// `SceneOptions::annotations_on_top` is set.
    Overlay,
}

/// Which triad a primitive belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TriadKind {
    /// Frame 0 (the base), at `ArmPose::base`.
    Base,
    /// The tool / end-effector frame: the last, frame `n` (frame 6 of the PUMA560).
    Tool,
    /// The ghost / target tool frame (`SceneOptions::ghost`).
    Ghost,
    /// The goal frame (`SceneOptions::goal`).
    Goal,
    /// Link frame `i` (1 to n − 1: 1–5 of the PUMA560), drawn when
    /// `SceneOptions::show_link_triads` is set.
    Link(u8),
}

/// What part of the scene a primitive depicts — for tests, hit-testing and styling.
/// Joint, link and axis indices are 1-based like the paper (joint `i` rotates about the z axis of
/// frame `i`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Part {
    /// The floor square.
    Floor,
    /// A floor grid line.
    Grid,
    /// The arm's shadow on the floor.
    Shadow,
    /// The pedestal column under frame 0.
    Pedestal,
    /// Link cylinder leaving frame `i` (0 = from frame 0, 6 = the flange stub past the wrist).
    Link(u8),
    /// Joint `i` (1–n; 1–6 of the PUMA560) cylinder.
    Joint(u8),
    /// Axis line of joint `i` (1–n).
    JointAxis(u8),
    /// An axis triad or its labels.
    Triad(TriadKind),
    /// The ghost / target marker (circle at the target origin).
    Ghost,
    /// The goal marker (ring at the goal frame's origin).
    Goal,
    /// Ghost arm `i` (0-based index into `SceneOptions::ghost_arms`): its cylinders' facets.
    GhostArm(u8),
    /// The tip trail.
    Trail,
    /// The rotation ring around the tool's axis `0..=2` (x, y, z of frame 6), for dragging.
    DragRing(u8),
    /// The axes, ticks and labels around the trail (Figure 8).
    TrailAxes,
    /// A line of the workspace shell.
    Workspace,
    /// The outline of body `i` in or near contact with another (0 the pedestal, `k` the body
    /// joint `k` moves: see [`crate::status::body_of`]).
    Contact(u8),
    /// A singularity's distance label, its plate and, when near, the ring on its joint.
    Singularity(SingularityKind),
}

impl Part {
    /// True for the arm's own solids: the pedestal, the links and the joints (not the ground,
    /// shadow, trail, annotations or ghost arms) — what [`crate::ViewState::arm_bounds`] measures.
    #[must_use]
    pub fn is_arm(self) -> bool {
        matches!(self, Part::Pedestal | Part::Link(_) | Part::Joint(_))
    }
}

/// `x`'s bits as an unsigned integer in the order of [`f64::total_cmp`].
fn ordered_bits(x: f64) -> u64 {
    let bits = x.to_bits();
    if bits >> 63 == 1 {
        !bits
    } else {
        bits | 1 << 63
    }
}

/// One entry of a [`DisplayList`].
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    /// What to draw.
    pub primitive: Primitive,
    /// Sort key: view depth in metres along the viewing direction, larger = farther. Lines, text
    /// and trail chunks use their mean depth; the facets of one convex piece of a solid (a
    /// section of a link, joint or pedestal cylinder) share the depth of the nearest point of the
    /// piece's bounding sphere, so they are drawn together. Only `Layer::Scene` items are sorted
    /// by it; it can be smaller than the near plane for such keys.
    pub depth: f64,
    /// Drawing pass.
    pub layer: Layer,
    /// What it depicts.
    pub part: Part,
}

/// A frame's worth of 2D drawing commands, in drawing order once [`DisplayList::sort`] has run
/// (which `Scene::build` does).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DisplayList {
    /// Canvas width, device px.
    pub width: f64,
    /// Canvas height, device px.
    pub height: f64,
    /// Background colour painted over the whole canvas first.
    pub background: Rgba,
    /// The items, in drawing order after sorting.
    pub items: Vec<Item>,
}

impl DisplayList {
    /// An empty list for a `width × height` device-px canvas.
    #[must_use]
    pub fn new(width: f64, height: f64, background: Rgba) -> Self {
        Self {
            width,
            height,
            background,
            items: Vec::with_capacity(512),
        }
    }

    /// Append an item (unsorted).
    pub fn push(&mut self, layer: Layer, part: Part, depth: f64, primitive: Primitive) {
        self.items.push(Item {
            primitive,
            depth,
            layer,
            part,
        });
    }

    /// Put the items in drawing order: by layer (`Ground`, `Scene`, `Overlay`), and within
    /// `Scene` from far to near (descending depth by `f64::total_cmp`: positive NaN first, negative NaN last). The sort is stable, so
    /// equal keys keep insertion order, and `Ground`/`Overlay` keep their insertion order.
    pub fn sort(&mut self) {
        // Sorts 16-byte keys and moves each item once, instead of sorting the ~80-byte items
        // themselves: the sort was 17 % of an everything-on frame (`cargo bench -p puma-view
        // --bench build`). The index in the key keeps equal keys in insertion order.
        let mut keys: Vec<(u8, u64, u32)> = self
            .items
            .iter()
            .enumerate()
            .map(|(i, it)| {
                let depth = if it.layer == Layer::Scene {
                    !ordered_bits(it.depth)
                } else {
                    0
                };
                (it.layer as u8, depth, i as u32)
            })
            .collect();
        keys.sort_unstable();
        let mut items: Vec<Option<Item>> = core::mem::take(&mut self.items)
            .into_iter()
            .map(Some)
            .collect();
        self.items = keys
            .iter()
            .filter_map(|&(_, _, i)| items[i as usize].take())
            .collect();
    }

    /// Number of items.
    #[must_use]
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// True when there is nothing to draw besides the background.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// Items depicting parts that satisfy `pred`.
    pub fn parts<'a>(
        &'a self,
        pred: impl Fn(Part) -> bool + 'a,
    ) -> impl Iterator<Item = &'a Item> + 'a {
        self.items.iter().filter(move |it| pred(it.part))
    }

    /// The bounding box, device px, of every point of the items whose part satisfies `pred`
    /// (polygon and polyline vertices, line ends, circle extents, text anchors), or `None` when
    /// there are none. [`Part::is_arm`] selects the arm's solids.
    #[must_use]
    pub fn bounds(&self, pred: impl Fn(Part) -> bool) -> Option<Rect> {
        let (mut x0, mut y0) = (f64::INFINITY, f64::INFINITY);
        let (mut x1, mut y1) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
        let mut add = |p: &ScreenPoint, r: f64| {
            x0 = x0.min(p.x - r);
            y0 = y0.min(p.y - r);
            x1 = x1.max(p.x + r);
            y1 = y1.max(p.y + r);
        };
        for it in self.items.iter().filter(|it| pred(it.part)) {
            match &it.primitive {
                Primitive::Polygon { points, .. } | Primitive::Polyline { points, .. } => {
                    points.iter().for_each(|p| add(p, 0.0));
                }
                Primitive::Line { from, to, .. } => {
                    add(from, 0.0);
                    add(to, 0.0);
                }
                Primitive::Circle { center, radius, .. } => add(center, radius.abs()),
                Primitive::Text { at, .. } => add(at, 0.0),
            }
        }
        (x0 <= x1 && y0 <= y1).then_some(Rect {
            x: x0,
            y: y0,
            width: x1 - x0,
            height: y1 - y0,
        })
    }

    /// Number of items whose part equals `part`.
    #[must_use]
    pub fn count(&self, part: Part) -> usize {
        self.items.iter().filter(|it| it.part == part).count()
    }
}
