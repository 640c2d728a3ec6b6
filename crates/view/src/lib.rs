//! # puma-view — the PUMA560 teach pendant's 3D view
//!
//! Turns an arm pose (transforms, no kinematics) and an orbit [`Camera`] into a [`DisplayList`]:
//! projected, depth-sorted, Lambert-shaded 2D primitives in **device pixels**. The list is plain
//! data, built and tested natively; the optional `canvas` feature draws it on a
//! `CanvasRenderingContext2d` through web-sys.
//!
//! Conventions: metres and radians; world z is up; `ArmPose::base` is the world pose of frame 0
//! (the shoulder, as in the paper) and `ArmPose::frames[i]` is ⁰T₍ᵢ₊₁₎, one per joint (modified
//! DH: z of frame i is joint i's axis). Screen coordinates are device px (CSS px × DPR), origin top-left, y down.
//! The bodies — pedestal, hubs, links — and the floor are drawn with [`SceneOptions::bodies`]
//! when it is set (the collision check's sizes, from the kinematics crate), else with the
//! PUMA560's (floor at z = −0.672 m), which are the same numbers (`tests/bodies.rs`).
//!
//! ```
//! use nalgebra::{Matrix4, Vector3};
//! use puma_view::{ArmPose, Camera, Scene, SceneOptions};
//!
//! // a toy pose of six joints: frames stacked straight up, 0.2 m apart
//! let frames: Vec<_> = (0..6)
//!     .map(|i| Matrix4::new_translation(&Vector3::new(0.0, 0.0, 0.2 * i as f64)))
//!     .collect();
//! let pose = ArmPose::from_frames(frames);
//! let camera = Camera::new(640.0, 480.0, 2.0);
//! let list = Scene::build(&pose, &camera, &SceneOptions::default(), &[]);
//! assert_eq!(list.width, 1280.0);
//! assert!(!list.is_empty());
//! ```
//!
//! Layers: this crate imports only nalgebra (and web-sys/wasm-bindgen behind `canvas`); it knows
//! nothing of the kinematics crate or the wasm adapter above it.

/// `x` limited to `lo..=hi` (`lo` for NaN). Not `f64::clamp`: its panic
/// message formats floats, which links Rust's float formatting (~20 KB) into
/// the wasm module.
pub(crate) fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    x.max(lo).min(hi)
}

mod annotations;
mod arm;
mod axes;
mod camera;
mod color;
mod display;
mod drag;
mod framing;
mod ghosts;
mod options;
pub mod paint;
mod scene;
mod shell;
mod state;
pub mod status;

#[cfg(feature = "canvas")]
pub mod canvas;

pub use axes::{decimal, Ticks};
pub use camera::{Camera, View};
pub use color::{Palette, Rgba};
pub use display::{
    DisplayList, Item, Layer, Part, Primitive, Rect, ScreenPoint, Stroke, TriadKind,
};
pub use drag::{DragStep, Grab, Pointer, GRAB_PX, RING_SCALE, TOOL_GRAB_PX, TOUCH_TARGET_PX};
pub use framing::{Reach, FRAME_MARGIN, SIDE_REACH};
pub use ghosts::{GhostArm, GhostArmError, GhostStyle, FADED_GHOST_ALPHA, MAX_GHOST_ARMS};
pub use options::{BodyShapes, FrameConvention, SceneOptions};
pub use scene::{lambert, ArmPose, Scene};
pub use shell::{WorkspaceShell, MERIDIANS, RING_STEP_DEG};
pub use state::ViewState;
pub use status::{
    ArmStatus, ContactLevel, LimitLevel, SingularityDistance, SingularityKind, SingularityStatus,
};
