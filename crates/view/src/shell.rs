//! The workspace shell: the boundary of the wrist centre's region in the arm's plane, revolved
//! about joint 1's axis over its range, drawn as faint contour rings and a few meridians.

use std::f64::consts::PI;

use nalgebra::{Matrix4, Vector3};

use crate::display::Part;
use crate::scene::Builder;

/// A ring every this many degrees of a boundary point's angle about the frame's origin.
pub const RING_STEP_DEG: f64 = 18.0;
/// Meridians (the whole boundary at one angle of the plane), joint 1's limits included.
pub const MERIDIANS: usize = 5;
/// Angle step of a ring, rad.
const RING_ANGLE_STEP: f64 = 12.0 * PI / 180.0;
/// The largest angle (rad, about the frame's origin) between a meridian's vertices.
const MERIDIAN_STEP: f64 = 4.5 * PI / 180.0;
/// Points per depth-sorted chunk of a shell line.
const CHUNK: usize = 24;

/// The workspace shell as world polylines, built once per model ([`WorkspaceShell::new`]) and
/// only projected per frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WorkspaceShell {
    lines: Vec<Vec<Vector3<f64>>>,
}

impl WorkspaceShell {
    /// The shell of the region whose boundary `loops` (closed, `(r, z)` metres) lies in the plane
    /// `Rz(θ)·(r, offset, z)` of `frame` (world pose), swept over `theta = [min, max]` (rad).
    /// Non-finite input gives an empty shell.
    #[must_use]
    pub fn new(
        frame: &Matrix4<f64>,
        offset: f64,
        theta: [f64; 2],
        loops: &[Vec<[f64; 2]>],
    ) -> Self {
        let finite = frame.iter().all(|v| v.is_finite())
            && offset.is_finite()
            && theta.iter().all(|v| v.is_finite())
            && loops.iter().flatten().flatten().all(|v| v.is_finite());
        if !finite || theta[1] < theta[0] {
            return Self::default();
        }
        let span = (theta[1] - theta[0]).min(2.0 * PI);
        let at = |r: f64, z: f64, t: f64| {
            let (s, c) = t.sin_cos();
            let p = Vector3::new(c * r - s * offset, s * r + c * offset, z);
            (frame * p.push(1.0)).xyz()
        };
        let mut lines = Vec::new();
        // Meridians.
        for k in 0..MERIDIANS {
            let t = theta[0] + span * k as f64 / (MERIDIANS - 1) as f64;
            for l in loops {
                let mut line: Vec<_> = thinned(l).map(|p| at(p[0], p[1], t)).collect();
                if let Some(&first) = line.first() {
                    line.push(first);
                }
                lines.push(line);
            }
        }
        // Rings where a boundary point's angle crosses a multiple of the step.
        let steps = ((span / RING_ANGLE_STEP).ceil() as usize).max(1);
        let step = RING_STEP_DEG.to_radians();
        for l in loops {
            let n = l.len();
            for i in 0..n {
                let (a, b) = (l[i], l[(i + 1) % n]);
                let (ka, kb) = (
                    (a[1].atan2(a[0]) / step).floor(),
                    (b[1].atan2(b[0]) / step).floor(),
                );
                // A crossing (not the ±π seam, where the angle jumps by a whole turn).
                if ka != kb && (ka - kb).abs() < 2.0 * PI / step - 1.0 {
                    lines.push(
                        (0..=steps)
                            .map(|j| at(a[0], a[1], theta[0] + span * j as f64 / steps as f64))
                            .collect(),
                    );
                }
            }
        }
        Self { lines }
    }

    /// The polylines (world, metres).
    #[must_use]
    pub fn lines(&self) -> &[Vec<Vector3<f64>>] {
        &self.lines
    }
}

/// The vertices of a loop at least [`MERIDIAN_STEP`] apart in angle about the origin (the
/// corners kept: a vertex is dropped only where the loop is smooth).
fn thinned(l: &[[f64; 2]]) -> impl Iterator<Item = &[f64; 2]> {
    let mut last: Option<f64> = None;
    l.iter()
        .enumerate()
        .filter(move |(i, p)| {
            let a = p[1].atan2(p[0]);
            let keep = *i == 0
                || *i + 1 == l.len()
                || last.is_none_or(|b| {
                    let d = (a - b).abs();
                    d.min(2.0 * PI - d) >= MERIDIAN_STEP * 0.999
                });
            if keep {
                last = Some(a);
            }
            keep
        })
        .map(|(_, p)| p)
}

impl Builder<'_> {
    /// The workspace shell, faint lines depth-sorted in chunks with the arm, shifted by
    /// `SceneOptions::workspace_offset`.
    pub(crate) fn workspace_shell(&mut self, shell: &WorkspaceShell) {
        let width = self.px(1.0);
        let color = self.opt.palette.workspace;
        let shift = self.opt.workspace_offset;
        for line in shell.lines() {
            self.polyline_chunks(line, &shift, CHUNK, width, color, Part::Workspace);
        }
    }
}
