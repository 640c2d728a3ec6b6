//! The backend-neutral painter, driven into a recording Canvas2d.

mod common;

use common::{camera, puma_pose, q_a, v};
use puma_view::paint::{paint, Canvas2d};
use puma_view::{
    DisplayList, Layer, Part, Primitive, Rgba, Scene, SceneOptions, ScreenPoint, Stroke,
};

#[derive(Default)]
struct Recorder {
    calls: Vec<String>,
}

impl Canvas2d for Recorder {
    fn reset(&mut self) {
        self.calls.push("reset".into());
    }
    fn clear(&mut self, w: f64, h: f64) {
        self.calls.push(format!("clear {w} {h}"));
    }
    fn fill_all(&mut self, w: f64, h: f64) {
        self.calls.push(format!("fillRect {w} {h}"));
    }
    fn set_fill_style(&mut self, color: Rgba) {
        self.calls.push(format!("fillStyle {color}"));
    }
    fn set_stroke_style(&mut self, color: Rgba) {
        self.calls.push(format!("strokeStyle {color}"));
    }
    fn set_line_width(&mut self, w: f64) {
        self.calls.push(format!("lineWidth {w}"));
    }
    fn set_font(&mut self, css: &str) {
        self.calls.push(format!("font {css}"));
    }
    fn begin_path(&mut self) {
        self.calls.push("begin".into());
    }
    fn move_to(&mut self, x: f64, y: f64) {
        self.calls.push(format!("M {x} {y}"));
    }
    fn line_to(&mut self, x: f64, y: f64) {
        self.calls.push(format!("L {x} {y}"));
    }
    fn close_path(&mut self) {
        self.calls.push("close".into());
    }
    fn circle(&mut self, x: f64, y: f64, r: f64) {
        self.calls.push(format!("circle {x} {y} {r}"));
    }
    fn fill(&mut self) {
        self.calls.push("fill".into());
    }
    fn stroke(&mut self) {
        self.calls.push("stroke".into());
    }
    fn fill_text(&mut self, t: &str, x: f64, y: f64) {
        self.calls.push(format!("text {t} {x} {y}"));
    }
}

fn p(x: f64, y: f64) -> ScreenPoint {
    ScreenPoint::new(x, y)
}

#[test]
fn paints_each_primitive_with_the_right_calls() {
    let red = Rgba::hex(0xFF0000);
    let blue = Rgba::new(0, 0, 255, 51);
    let mut list = DisplayList::new(20.0, 10.0, Rgba::hex(0xFFFFFF));
    let tri = vec![p(0.0, 0.0), p(4.0, 0.0), p(0.0, 3.0)];
    list.push(
        Layer::Scene,
        Part::Link(1),
        1.0,
        Primitive::Polygon {
            points: tri.clone(),
            fill: red,
            stroke: Some(Stroke {
                color: red,
                width: 1.0,
            }),
        },
    );
    // same style again: no style calls
    list.push(
        Layer::Scene,
        Part::Link(1),
        1.0,
        Primitive::Polygon {
            points: tri,
            fill: red,
            stroke: Some(Stroke {
                color: red,
                width: 1.0,
            }),
        },
    );
    list.push(
        Layer::Scene,
        Part::Grid,
        1.0,
        Primitive::Line {
            from: p(1.0, 1.0),
            to: p(2.0, 2.0),
            width: 3.0,
            color: blue,
        },
    );
    list.push(
        Layer::Scene,
        Part::Trail,
        1.0,
        Primitive::Polyline {
            points: vec![p(0.0, 0.0), p(1.0, 0.0), p(1.0, 1.0)],
            width: 3.0,
            color: blue,
        },
    );
    list.push(
        Layer::Scene,
        Part::Ghost,
        1.0,
        Primitive::Circle {
            center: p(5.0, 5.0),
            radius: 2.0,
            fill: None,
            stroke: Some(Stroke {
                color: red,
                width: 1.5,
            }),
        },
    );
    list.push(
        Layer::Overlay,
        Part::Triad(puma_view::TriadKind::Base),
        1.0,
        Primitive::Text {
            at: p(7.0, 8.0),
            text: "x".into(),
            color: red,
            size: 12.0,
        },
    );
    // degenerate ones are skipped
    list.push(
        Layer::Scene,
        Part::Link(2),
        1.0,
        Primitive::Polygon {
            points: vec![p(0.0, 0.0), p(1.0, 1.0)],
            fill: blue,
            stroke: None,
        },
    );
    list.push(
        Layer::Scene,
        Part::Trail,
        1.0,
        Primitive::Polyline {
            points: vec![p(0.0, 0.0)],
            width: 1.0,
            color: red,
        },
    );
    let mut r = Recorder::default();
    paint(&mut r, &list);
    let expected = [
        "reset",
        "clear 20 10",
        "fillStyle rgb(255,255,255)",
        "fillRect 20 10",
        // polygon 1
        "begin",
        "M 0 0",
        "L 4 0",
        "L 0 3",
        "close",
        "fillStyle rgb(255,0,0)",
        "fill",
        "strokeStyle rgb(255,0,0)",
        "lineWidth 1",
        "stroke",
        // polygon 2: styles unchanged
        "begin",
        "M 0 0",
        "L 4 0",
        "L 0 3",
        "close",
        "fill",
        "stroke",
        // the line and the polyline after it, of the same colour and width: one path
        "begin",
        "M 1 1",
        "L 2 2",
        "M 0 0",
        "L 1 0",
        "L 1 1",
        "strokeStyle rgba(0,0,255,0.200)",
        "lineWidth 3",
        "stroke",
        // circle outline only
        "begin",
        "circle 5 5 2",
        "strokeStyle rgb(255,0,0)",
        "lineWidth 1.5",
        "stroke",
        // text: fill style is still red from the polygons
        &format!("font 12.0px {}", puma_view::paint::FONT_FAMILY),
        "text x 7 8",
    ];
    assert_eq!(r.calls, expected);
}

#[test]
fn a_real_scene_paints_every_item_once() {
    let trail: Vec<_> = (0..10).map(|i| v(0.4, 0.02 * i as f64, -0.3)).collect();
    let list = Scene::build(
        &puma_pose(q_a()),
        &camera(),
        &SceneOptions::default(),
        &trail,
    );
    let mut r = Recorder::default();
    paint(&mut r, &list);
    // every polygon, line and polyline is one subpath (one moveTo), a circle an arc
    let count = |prefix: &str| r.calls.iter().filter(|c| c.starts_with(prefix)).count();
    assert_eq!(count("M ") + count("circle ") + count("text "), list.len());
    // and the runs of lines and of opaque shadows are far fewer paths
    assert!(
        count("begin") < list.len() * 3 / 4,
        "{} paths",
        count("begin")
    );
    // style changes are far fewer than primitives thanks to the cache
    let style_calls = r
        .calls
        .iter()
        .filter(|c| c.starts_with("fillStyle") || c.starts_with("strokeStyle"))
        .count();
    assert!(
        style_calls < 2 * list.len(),
        "{style_calls} style calls for {} items",
        list.len()
    );
    let grid_style = format!("strokeStyle {}", SceneOptions::default().palette.grid);
    assert!(
        r.calls.iter().filter(|c| **c == grid_style).count() <= 3,
        "grid lines share one stroke style"
    );
}

#[test]
fn every_label_of_a_busy_frame_is_in_one_font() {
    // frame names, the singularity labels and the trail's ticks: one `font` set a frame
    let trail: Vec<_> = (0..50)
        .map(|i| v(0.4, 0.01 * i as f64, -0.3 + 0.004 * i as f64))
        .collect();
    let options = SceneOptions {
        show_trail_axes: true,
        status: common::puma_status(q_a()),
        ..SceneOptions::default()
    };
    let list = Scene::build(&puma_pose(q_a()), &camera(), &options, &trail);
    let mut r = Recorder::default();
    paint(&mut r, &list);
    let texts = r.calls.iter().filter(|c| c.starts_with("text ")).count();
    let fonts = r.calls.iter().filter(|c| c.starts_with("font ")).count();
    assert!(texts > 8, "{texts} labels");
    assert_eq!(fonts, 1);
}

#[test]
fn runs_of_one_style_are_drawn_as_one_path_and_nothing_else_is() {
    let (red, grey) = (Rgba::hex(0xFF0000), Rgba::hex(0x808080));
    let square = |x: f64, ccw: bool| {
        let pts = vec![p(x, 0.0), p(x + 1.0, 0.0), p(x + 1.0, 1.0), p(x, 1.0)];
        Primitive::Polygon {
            points: if ccw {
                pts.into_iter().rev().collect()
            } else {
                pts
            },
            fill: red,
            stroke: None,
        }
    };
    let line = |color: Rgba, width: f64| Primitive::Line {
        from: p(0.0, 0.0),
        to: p(1.0, 1.0),
        width,
        color,
    };
    let mut list = DisplayList::new(20.0, 10.0, Rgba::new(0, 0, 0, 0));
    for primitive in [
        square(0.0, false),
        square(2.0, false), // same fill and winding: same path
        square(4.0, true),  // the other winding would cut a hole where they overlap: new path
        Primitive::Polygon {
            points: vec![p(0.0, 0.0), p(1.0, 0.0), p(0.0, 1.0)],
            fill: red.with_alpha(100), // translucent: on its own
            stroke: None,
        },
        line(grey, 1.0),
        line(grey, 1.0), // same stroke: same path
        line(grey, 2.0), // another width: new path
        line(red, 2.0),  // another colour: new path
        square(6.0, false),
    ] {
        list.push(Layer::Scene, Part::Grid, 0.0, primitive);
    }
    let mut r = Recorder::default();
    paint(&mut r, &list);
    let ends: Vec<&str> = r
        .calls
        .iter()
        .filter(|c| *c == "fill" || *c == "stroke" || *c == "begin")
        .map(String::as_str)
        .collect();
    assert_eq!(
        ends,
        [
            "begin", "fill", // squares 1 and 2
            "begin", "fill", // square 3
            "begin", "fill", // the translucent triangle
            "begin", "stroke", // lines 1 and 2
            "begin", "stroke", // line 3
            "begin", "stroke", // line 4
            "begin", "fill", // the last square
        ]
    );
    assert_eq!(r.calls.iter().filter(|c| c.starts_with("M ")).count(), 9);
}
