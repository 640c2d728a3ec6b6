//! Annotations: axis triads and their labels, joint axis lines, the IK ghost target and the goal
//! frame.

use std::borrow::Cow;

use nalgebra::Matrix4;

use crate::display::{Part, Primitive, ScreenPoint, Stroke, TriadKind};
use crate::scene::{axis, translation, ArmPose, Builder};

impl Builder<'_> {
    pub(crate) fn triad(&mut self, m: &Matrix4<f64>, kind: TriadKind, alpha: Option<u8>) {
        let pal = self.opt.palette;
        let o = translation(m);
        let len = self.opt.triad_length;
        let width = self.px(self.opt.line_width);
        let layer = self.annotation_layer();
        let part = Part::Triad(kind);
        let colors = [pal.axis_x, pal.axis_y, pal.axis_z];
        const NAMES: [&str; 3] = ["x", "y", "z"];
        for c in 0..3 {
            let color = match alpha {
                Some(a) => colors[c].with_alpha(a),
                None => colors[c],
            };
            let dir = axis(m, c);
            let tip = o + dir * len;
            self.line_world(&o, &tip, width, color, layer, part);
            if self.opt.show_labels && alpha.is_none() {
                if let Some((x, y, d)) = self.view.project(&(o + dir * (len * 1.22))) {
                    let size = self.px(self.opt.label_size);
                    self.list.push(
                        layer,
                        part,
                        d,
                        Primitive::Text {
                            at: ScreenPoint::new(x, y),
                            text: Cow::Borrowed(NAMES[c]),
                            color,
                            size,
                        },
                    );
                }
            }
        }
    }

    pub(crate) fn annotations(&mut self, pose: &ArmPose) {
        let layer = self.annotation_layer();
        if self.opt.show_joint_axes {
            let half = 0.5 * self.opt.joint_axis_length;
            let width = self.px(1.0);
            let color = self.opt.palette.joint_axis;
            for j in 1..=6 {
                let m = pose.world(j);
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
        if self.opt.show_base_triad {
            self.triad(&pose.base, TriadKind::Base, None);
        }
        if self.opt.show_tool_triad {
            self.triad(&pose.world(6), TriadKind::Tool, None);
        }
        if let Some(g) = self.opt.ghost {
            if g.iter().all(|v| v.is_finite()) {
                let m = pose.base * g;
                let alpha = self.opt.palette.ghost_alpha;
                self.triad(&m, TriadKind::Ghost, Some(alpha));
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
}
