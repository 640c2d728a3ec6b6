//! Annotations: axis triads and their labels, joint axis lines, the IK ghost target and the goal
//! frame.

use std::borrow::Cow;

use nalgebra::Matrix4;

use crate::color::Rgba;
use crate::display::{Part, Primitive, ScreenPoint, Stroke, TriadKind};
use crate::scene::{axis, translation, ArmPose, Builder};

impl Builder<'_> {
    /// An axis triad at `m` (world): x, y, z in the palette's axis colours, with `alpha` when
    /// given, or all three in `tint` when given (the goal). Labelled x/y/z when labels are on,
    /// the triad is opaque and untinted, and it is frame 0 or 6 (or `label_all_frames`).
    /// A frame's x, y, z axes at `m` (world). `mark`: the frame's number, for a marked frame
    /// ([`crate::SceneOptions::marked_frames`]): drawn thicker and labelled `x₃ y₃ z₃`.
    pub(crate) fn triad(
        &mut self,
        m: &Matrix4<f64>,
        kind: TriadKind,
        alpha: Option<u8>,
        tint: Option<Rgba>,
        mark: Option<usize>,
    ) {
        let pal = self.opt.palette;
        let o = translation(m);
        let len = self.opt.triad_length;
        let width = self.px(self.opt.line_width * if mark.is_some() { 1.6 } else { 1.0 });
        let layer = self.annotation_layer();
        let part = Part::Triad(kind);
        let colors = [pal.axis_x, pal.axis_y, pal.axis_z];
        const NAMES: [&str; 3] = ["x", "y", "z"];
        let end_frame = matches!(kind, TriadKind::Base | TriadKind::Tool);
        let labelled = self.opt.show_labels
            && alpha.is_none()
            && tint.is_none()
            && (end_frame || self.opt.label_all_frames || mark.is_some());
        for c in 0..3 {
            let color = match (tint, alpha) {
                (Some(t), _) => t,
                (None, Some(a)) => colors[c].with_alpha(a),
                (None, None) => colors[c],
            };
            let dir = axis(m, c);
            let tip = o + dir * len;
            self.line_world(&o, &tip, width, color, layer, part);
            if labelled {
                if let Some((x, y, d)) = self.view.project(&(o + dir * (len * 1.22))) {
                    let size = self.px(self.opt.label_size);
                    self.list.push(
                        layer,
                        part,
                        d,
                        Primitive::Text {
                            at: ScreenPoint::new(x, y),
                            text: match mark {
                                Some(i) => Cow::Owned(format!("{}{}", NAMES[c], subscript(i))),
                                None => Cow::Borrowed(NAMES[c]),
                            },
                            color,
                            size,
                        },
                    );
                }
            }
        }
    }

    /// Joint axes, the frame triads, the IK ghost target and the goal frame.
    pub(crate) fn annotations(&mut self, pose: &ArmPose) {
        let layer = self.annotation_layer();
        if self.opt.show_joint_axes {
            let half = 0.5 * self.opt.joint_axis_length;
            let width = self.px(1.0);
            let color = self.opt.palette.joint_axis;
            for j in 1..=pose.joints() {
                let m = pose.joint_frame(j);
                let (o, z) = (translation(&m), axis(&m, 2));
                self.line_world(
                    &(o - z * half),
                    &(o + z * half),
                    width,
                    color,
                    layer,
                    Part::JointAxis(j as u8),
                );
            }
        }
        let marks = self.opt.marked_frames;
        let mark = |i: usize| (i < 16 && marks & (1 << i) != 0).then_some(i);
        if self.opt.show_base_triad || mark(0).is_some() {
            self.triad(&pose.base, TriadKind::Base, None, None, mark(0));
        }
        for i in 1..pose.joints() {
            if self.opt.show_link_triads || mark(i).is_some() {
                self.triad(
                    &pose.world(i),
                    TriadKind::Link(i as u8),
                    None,
                    None,
                    mark(i),
                );
            }
        }
        let n = pose.joints();
        if self.opt.show_tool_triad || mark(n).is_some() {
            self.triad(&pose.tool(), TriadKind::Tool, None, None, mark(n));
        }
        if self.opt.show_tool_triad && self.opt.show_drag_rings {
            self.drag_rings(&pose.tool());
        }
        if let Some(g) = self.opt.goal {
            if g.iter().all(|v| v.is_finite()) {
                self.goal(&(pose.base * g));
            }
        }
        if let Some(g) = self.opt.ghost {
            if g.iter().all(|v| v.is_finite()) {
                let m = pose.base * g;
                let alpha = self.opt.palette.ghost_alpha;
                self.triad(&m, TriadKind::Ghost, Some(alpha), None, None);
                if let Some((x, y, d)) = self.view.project(&translation(&m)) {
                    let stroke = Stroke {
                        color: self.opt.palette.joint.with_alpha(alpha.saturating_add(60)),
                        width: self.px(1.5),
                    };
                    self.list.push(
                        layer,
                        Part::Ghost,
                        d,
                        Primitive::Circle {
                            center: ScreenPoint::new(x, y),
                            radius: self.px(7.0),
                            fill: None,
                            stroke: Some(stroke),
                        },
                    );
                }
            }
        }
    }

    /// The goal frame at `m` (world): a triad in the goal colour and a
    /// filled ring at its origin.
    fn goal(&mut self, m: &Matrix4<f64>) {
        let color = self.opt.palette.goal;
        self.triad(m, TriadKind::Goal, None, Some(color), None);
        if let Some((x, y, d)) = self.view.project(&translation(m)) {
            let stroke = Stroke {
                color,
                width: self.px(2.0),
            };
            let layer = self.annotation_layer();
            self.list.push(
                layer,
                Part::Goal,
                d,
                Primitive::Circle {
                    center: ScreenPoint::new(x, y),
                    radius: self.px(9.0),
                    fill: Some(color.with_alpha(color.a / 4)),
                    stroke: Some(stroke),
                },
            );
        }
    }
}

/// `i` in subscript digits (`3` → `₃`, `12` → `₁₂`), for a marked frame's axis labels.
fn subscript(i: usize) -> String {
    i.to_string()
        .chars()
        .map(|c| char::from_u32(0x2080 + c.to_digit(10).unwrap_or(0)).unwrap_or(c))
        .collect()
}
