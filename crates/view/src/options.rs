//! What to draw and how: [`SceneOptions`].

use nalgebra::{Matrix4, Vector3};

use crate::arm::{scale, JOINT_L_SCALE, JOINT_R_SCALE, LINK_SCALE};
use crate::color::Palette;
use crate::ghosts::GhostArm;
use crate::shell::WorkspaceShell;
use crate::status::ArmStatus;
use std::borrow::Cow;
use std::sync::Arc;

/// What to draw and how. Lengths are metres, `*_width`/`label_size` are CSS px (multiplied by the
/// camera's DPR in the display list). [`Default`] is tuned for the PUMA560.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneOptions {
    /// World z of the floor, metres (the PUMA560's shoulder is 0.672 m above it). Default −0.672.
    /// Ignored when [`SceneOptions::bodies`] is set (its `floor_z` is drawn).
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
    /// Draw the trail passed to [`crate::Scene::build`].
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
    /// Radius of the upper arm, metres; other links are proportionally thinner (default 0.05,
    /// the PUMA560's). Ignored when [`SceneOptions::bodies`] is set.
    pub link_radius: f64,
    /// Radius of joints 1 and 2, metres; wrist joints are smaller (default 0.065). Ignored when
    /// [`SceneOptions::bodies`] is set.
    pub joint_radius: f64,
    /// Length of joints 1 and 2 along their axes, metres (default 0.12). Ignored when
    /// [`SceneOptions::bodies`] is set.
    pub joint_length: f64,
    /// Pedestal column radius, metres (default 0.09). Ignored when [`SceneOptions::bodies`] is
    /// set.
    pub pedestal_radius: f64,
    /// The arm's bodies joint by joint, as the collision check has them (the kinematics
    /// crate's `Robot::body_sizes`): when set, the pedestal, hubs, links and floor are drawn —
    /// and grabbed, framed, ghosted and tinted — with these sizes instead of `link_radius`,
    /// `joint_radius`, `joint_length`, `pedestal_radius` and `floor_z` scaled by the PUMA560's
    /// proportions. `None` (the default) draws the PUMA560's.
    pub bodies: Option<BodyShapes>,
    /// Triad axis length, metres (default 0.15).
    pub triad_length: f64,
    /// Total length of a joint axis line, metres, centred on the frame origin (default 0.35).
    pub joint_axis_length: f64,
    /// Triad line width, CSS px (default 2).
    pub line_width: f64,
    /// Trail line width, CSS px (default 2).
    pub trail_width: f64,
    /// Font size of every label — frame names, singularity distances, the trail's ticks — CSS px
    /// (default 12). One size, so the painter sets the canvas's font once (see
    /// [`crate::paint`]).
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
    /// Optional goal frame (an exercise's target pose), **relative to frame 0** like `ghost`,
    /// drawn as a triad in `Palette::goal` with a ring at its origin; independent of `ghost`.
    pub goal: Option<Matrix4<f64>>,
    /// Translucent whole arms (IK solutions, the goal pose, poses outside the limits), drawn with
    /// the arm's shapes and depth-sorted with it; at most [`crate::MAX_GHOST_ARMS`] are drawn.
    pub ghost_arms: Vec<GhostArm>,
    /// Draw the triads of link frames 1–5 too (default false).
    pub show_link_triads: bool,
    /// Frames drawn and labelled with their number (`x₃ y₃ z₃`, thicker) whatever the other
    /// triad options say: bit `i` for frame `i` (0, the base, to `n`, the tool). What the chain
    /// panel's hovered row shows (frames `i − 1` and `i`). Default 0, none.
    pub marked_frames: u16,
    /// Label the axes of every drawn frame triad; by default (false) only frames 0 and 6 are
    /// labelled, which keeps the shoulder readable. `show_labels` off hides all labels.
    pub label_all_frames: bool,
    /// Draw the rotation rings around the tool origin that a drag turns the tool with (default
    /// true; only with `show_tool_triad`).
    pub show_drag_rings: bool,
    /// Draw the workspace shell (`workspace`), default false.
    pub show_workspace: bool,
    /// The workspace shell to draw when `show_workspace` is set (built once per model).
    pub workspace: Option<Arc<WorkspaceShell>>,
    /// How far (metres, world) the shell is drawn shifted: the tool point's offset from the wrist
    /// centre, `R · t`, for the tool orientation `R` the shell is shown for, so it bounds the
    /// tool points reachable with that orientation (`Workspace::tool_offset` in the kinematics
    /// crate). Zero (the default) draws the wrist centres' region, which is also the tool
    /// points' for a model without a tool offset (Table 1).
    pub workspace_offset: Vector3<f64>,
    /// Draw x, y, z axes with ticks in metres around the trail's bounding box whenever the trail
    /// is drawn (the paper's Figure 8), default true.
    pub show_trail_axes: bool,
    /// How close the arm is to its limits, to other bodies and to its singularities, as the
    /// caller computed it ([`ArmStatus`]; default: nothing known, nothing drawn).
    pub status: ArmStatus,
    /// Tint each body by its joint's limit margin (default true).
    pub show_limit_tint: bool,
    /// Colour and outline bodies in or near contact (default true).
    pub show_contacts: bool,
    /// Bodies closer than this (m) are "near" (default 0.03, the kinematics crate's clearance).
    pub contact_clearance: f64,
    /// Label the singularity distances near the wrist, elbow and shoulder (default true).
    pub show_singularities: bool,
    /// The words of those labels: wrist, elbow, shoulder (default English).
    pub singularity_names: [Cow<'static, str>; 3],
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
            bodies: None,
            triad_length: 0.15,
            joint_axis_length: 0.35,
            line_width: 2.0,
            trail_width: 2.0,
            label_size: 12.0,
            light: Vector3::new(-0.35, 0.55, 0.75),
            ambient: 0.35,
            ghost: None,
            goal: None,
            ghost_arms: Vec::new(),
            show_link_triads: false,
            marked_frames: 0,
            label_all_frames: false,
            show_drag_rings: true,
            show_workspace: false,
            workspace: None,
            workspace_offset: Vector3::zeros(),
            show_trail_axes: true,
            status: ArmStatus::default(),
            show_limit_tint: true,
            show_contacts: true,
            contact_clearance: 0.03,
            show_singularities: true,
            singularity_names: [
                Cow::Borrowed("wrist"),
                Cow::Borrowed("elbow"),
                Cow::Borrowed("shoulder"),
            ],
            palette: Palette::default(),
        }
    }
}

/// The DH convention of an [`crate::ArmPose`]'s frames (the kinematics crate's `DhConvention`,
/// which this crate does not depend on): which frame's z is a joint's axis, and which axis of
/// frame `k` a link leaves frame `k`'s origin along, to the corner where it turns towards frame
/// `k + 1`'s origin (the foot of the perpendicular from there).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FrameConvention {
    /// Modified DH (the PUMA560 of Table 1): joint `k` turns about `z_k`; a link leaves along
    /// `x_k`, where the offset `a_k` comes first.
    #[default]
    Modified,
    /// Standard DH: joint `k` turns about `z_(k−1)`; a link leaves along `z_k`, where the offset
    /// `d_(k+1)` comes first.
    Standard,
}

impl FrameConvention {
    /// The axis (0 = x, 2 = z) of frame `k` a link leaves frame `k`'s origin along.
    #[must_use]
    pub fn link_corner_axis(self) -> usize {
        match self {
            FrameConvention::Modified => 0,
            FrameConvention::Standard => 2,
        }
    }
}

/// The arm's bodies, the shapes the collision check's capsules have (the kinematics crate's
/// `BodySizes`): all lengths metres, the per-joint lists joint 1 first. A list shorter than the
/// arm's joints repeats its last value (an empty one draws nothing of that kind).
///
/// Body `k`'s hub is a cylinder along `z_k`, centred on frame `k`'s origin (joint `k`'s axis in
/// modified DH, joint `k + 1`'s in standard DH, where it is that joint's housing; the last one's
/// is drawn as a flange disc past frame `n` when that origin is also joint `n − 2`'s, inside the
/// wrist: the PUMA560's spherical wrist). The link from frame `k` to frame `k + 1` (and the one
/// from frame 0 to frame 1, with joint 1's radius) runs along the axis
/// [`FrameConvention::link_corner_axis`] of the pose's convention to the corner, then on to
/// frame `k + 1`'s origin. The pedestal is a vertical column from the floor
/// up to half joint 1's hub length below frame 0.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyShapes {
    /// Radius of the link leaving frame `k` (to frame `k + 1`) for joint `k` = 1…n, metres.
    pub link_radius: Vec<f64>,
    /// Radius of joint `k`'s hub, metres.
    pub hub_radius: Vec<f64>,
    /// Length of joint `k`'s hub along `z_k`, metres.
    pub hub_length: Vec<f64>,
    /// Radius of the pedestal column, metres.
    pub pedestal_radius: f64,
    /// World z of the floor, metres.
    pub floor_z: f64,
}

/// `values[i]`, or the last value for an `i` past the end; 0 for no values.
fn pick(values: &[f64], i: usize) -> f64 {
    values.get(i).or(values.last()).copied().unwrap_or(0.0)
}

impl SceneOptions {
    /// World z of the floor drawn, metres: [`BodyShapes::floor_z`] when `bodies` is set, else
    /// `floor_z`.
    #[must_use]
    pub fn drawn_floor_z(&self) -> f64 {
        self.bodies.as_ref().map_or(self.floor_z, |b| b.floor_z)
    }

    /// Radius of the pedestal column drawn, metres.
    #[must_use]
    pub fn drawn_pedestal_radius(&self) -> f64 {
        self.bodies
            .as_ref()
            .map_or(self.pedestal_radius, |b| b.pedestal_radius)
    }

    /// Radius of the hub drawn for joint `j + 1` (`j` 0-based), metres.
    #[must_use]
    pub fn hub_radius(&self, j: usize) -> f64 {
        match &self.bodies {
            Some(b) => pick(&b.hub_radius, j),
            None => self.joint_radius * scale(&JOINT_R_SCALE, j),
        }
    }

    /// Length of the hub drawn for joint `j + 1` (`j` 0-based) along its axis, metres.
    #[must_use]
    pub fn hub_length(&self, j: usize) -> f64 {
        match &self.bodies {
            Some(b) => pick(&b.hub_length, j),
            None => self.joint_length * scale(&JOINT_L_SCALE, j),
        }
    }

    /// Radius of the link drawn from frame `i` to frame `i + 1` (0: from frame 0, the base,
    /// to frame 1, as thick as joint 1's link), metres.
    #[must_use]
    pub fn link_radius_from(&self, i: usize) -> f64 {
        match &self.bodies {
            Some(b) => pick(&b.link_radius, i.saturating_sub(1)),
            None => self.link_radius * scale(&LINK_SCALE, i),
        }
    }

    /// The bodies drawn for an arm of `n` joints, whether from `bodies` or from the PUMA560's
    /// defaults: every size the drawing, grabbing, framing and tinting read.
    #[must_use]
    pub fn body_shapes(&self, n: usize) -> BodyShapes {
        BodyShapes {
            link_radius: (1..=n).map(|k| self.link_radius_from(k)).collect(),
            hub_radius: (0..n).map(|j| self.hub_radius(j)).collect(),
            hub_length: (0..n).map(|j| self.hub_length(j)).collect(),
            pedestal_radius: self.drawn_pedestal_radius(),
            floor_z: self.drawn_floor_z(),
        }
    }
}
