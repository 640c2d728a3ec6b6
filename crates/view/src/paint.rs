//! Backend-neutral replay of a [`DisplayList`] onto anything with a Canvas-2D-like API.
//!
//! [`Canvas2d`] is the handful of `CanvasRenderingContext2d` calls the view needs; [`paint`]
//! drives it, skipping redundant style changes. Colours go to the backend as [`Rgba`] (its
//! `Display` is the CSS string), so a backend can keep each colour's string instead of sending a
//! new one for every facet; the font is set only when a label's size differs from the previous
//! label's (the scene's labels share one size, [`crate::SceneOptions::label_size`]: a Chromium
//! `font` set re-resolves the family list, and with labels at three sizes the sets were 13 % of
//! a slider step, `tests/bench-page.mjs`).
//! The `canvas` feature implements the trait for web-sys; tests implement it with a recorder, so
//! the drawing logic is checked natively.

use core::fmt::Write as _;

use crate::color::Rgba;
use crate::display::{DisplayList, Primitive, ScreenPoint, Stroke};

/// Font family of labels.
pub const FONT_FAMILY: &str = "system-ui, -apple-system, 'Segoe UI', sans-serif";

/// The subset of the HTML Canvas 2D API used to draw a display list. Coordinates and sizes are
/// device pixels; colours are [`Rgba`] (CSS `rgb()`/`rgba()` by its `Display`), the font a CSS
/// string.
pub trait Canvas2d {
    /// The transform that maps the list's device px onto the canvas, global alpha 1, round line
    /// caps and joins, text centred on its point
    /// (`textAlign = "center"`, `textBaseline = "middle"`).
    fn reset(&mut self);
    /// `clearRect(0, 0, width, height)`.
    fn clear(&mut self, width: f64, height: f64);
    /// `fillRect(0, 0, width, height)` with the current fill style.
    fn fill_all(&mut self, width: f64, height: f64);
    /// `fillStyle = color`.
    fn set_fill_style(&mut self, color: Rgba);
    /// `strokeStyle = color`.
    fn set_stroke_style(&mut self, color: Rgba);
    /// `lineWidth = width`.
    fn set_line_width(&mut self, width: f64);
    /// `font = css`.
    fn set_font(&mut self, css: &str);
    /// `beginPath()`.
    fn begin_path(&mut self);
    /// `moveTo(x, y)`.
    fn move_to(&mut self, x: f64, y: f64);
    /// `lineTo(x, y)`.
    fn line_to(&mut self, x: f64, y: f64);
    /// `closePath()`.
    fn close_path(&mut self);
    /// `arc(x, y, r, 0, 2π)`.
    fn circle(&mut self, x: f64, y: f64, r: f64);
    /// `fill()`.
    fn fill(&mut self);
    /// `stroke()`.
    fn stroke(&mut self);
    /// `fillText(text, x, y)`.
    fn fill_text(&mut self, text: &str, x: f64, y: f64);
}

/// Remembers the current styles so unchanged ones are not re-sent.
struct Styles {
    fill: Option<Rgba>,
    stroke: Option<Rgba>,
    width: f64,
    font_size: f64,
    buf: String,
}

impl Styles {
    fn fill<C: Canvas2d + ?Sized>(&mut self, c: &mut C, color: Rgba) {
        if self.fill != Some(color) {
            c.set_fill_style(color);
            self.fill = Some(color);
        }
    }

    fn stroke<C: Canvas2d + ?Sized>(&mut self, c: &mut C, color: Rgba, width: f64) {
        if self.stroke != Some(color) {
            c.set_stroke_style(color);
            self.stroke = Some(color);
        }
        if self.width != width {
            c.set_line_width(width);
            self.width = width;
        }
    }

    fn font<C: Canvas2d + ?Sized>(&mut self, c: &mut C, size: f64) {
        if self.font_size != size {
            self.buf.clear();
            // Tenths by integer arithmetic, not `{:.1}` (see Rgba's Display).
            let tenths = (size.max(0.0) * 10.0).round() as u64;
            let _ = write!(self.buf, "{}.{}px {FONT_FAMILY}", tenths / 10, tenths % 10);
            c.set_font(&self.buf);
            self.font_size = size;
        }
    }
}

/// A path being gathered: consecutive lines and polylines of one colour and width are stroked as
/// one path, consecutive opaque polygons of one colour and winding without an outline filled as
/// one. The grid's lines, the workspace shell's chunks and the shadows were a call each (a
/// canvas call is 0.2–0.5 µs in Chromium, and a frame with everything on made ~3,000). Lines
/// stroked together do not darken each other where they cross; opaque simple (not
/// self-intersecting) polygons of one winding look the same filled together (nonzero rule).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Open {
    Nothing,
    Stroke(Rgba, f64),
    Fill(Rgba, bool),
}

impl Styles {
    /// Stroke or fill the gathered path.
    fn finish<C: Canvas2d + ?Sized>(&mut self, c: &mut C, open: &mut Open) {
        match *open {
            Open::Stroke(color, width) => {
                self.stroke(c, color, width);
                c.stroke();
            }
            Open::Fill(color, _) => {
                self.fill(c, color);
                c.fill();
            }
            Open::Nothing => {}
        }
        *open = Open::Nothing;
    }

    /// Make `want` the gathered path, finishing another one first.
    fn gather<C: Canvas2d + ?Sized>(&mut self, c: &mut C, open: &mut Open, want: Open) {
        if *open != want {
            self.finish(c, open);
            c.begin_path();
            *open = want;
        }
    }
}

/// Append `points` to the current path as one subpath.
fn subpath<C: Canvas2d + ?Sized>(c: &mut C, points: &[ScreenPoint]) {
    if let Some((first, rest)) = points.split_first() {
        c.move_to(first.x, first.y);
        for p in rest {
            c.line_to(p.x, p.y);
        }
    }
}

/// True when `points` run counter-clockwise on screen (y down: negative shoelace sum).
fn counter_clockwise(points: &[ScreenPoint]) -> bool {
    let n = points.len();
    let twice_area: f64 = (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            a.x * b.y - b.x * a.y
        })
        .sum();
    twice_area < 0.0
}

/// Clear to the list's background and draw every item in list order. Degenerate items
/// (polygons with fewer than 3 points, polylines with fewer than 2) are skipped. Runs of lines
/// and of opaque polygons are drawn as one path each.
pub fn paint<C: Canvas2d + ?Sized>(c: &mut C, list: &DisplayList) {
    c.reset();
    c.clear(list.width, list.height);
    let mut st = Styles {
        fill: None,
        stroke: None,
        width: f64::NAN,
        font_size: f64::NAN,
        buf: String::with_capacity(64),
    };
    if list.background.a > 0 {
        st.fill(c, list.background);
        c.fill_all(list.width, list.height);
    }
    let mut open = Open::Nothing;
    for item in &list.items {
        match &item.primitive {
            Primitive::Polygon {
                points,
                fill,
                stroke,
            } => {
                if points.len() < 3 {
                    continue;
                }
                if stroke.is_none() && fill.a == 255 {
                    st.gather(c, &mut open, Open::Fill(*fill, counter_clockwise(points)));
                    subpath(c, points);
                    c.close_path();
                    continue;
                }
                st.finish(c, &mut open);
                c.begin_path();
                subpath(c, points);
                c.close_path();
                st.fill(c, *fill);
                c.fill();
                if let Some(Stroke { color, width }) = stroke {
                    st.stroke(c, *color, *width);
                    c.stroke();
                }
            }
            Primitive::Line {
                from,
                to,
                width,
                color,
            } => {
                st.gather(c, &mut open, Open::Stroke(*color, *width));
                c.move_to(from.x, from.y);
                c.line_to(to.x, to.y);
            }
            Primitive::Polyline {
                points,
                width,
                color,
            } => {
                if points.len() < 2 {
                    continue;
                }
                st.gather(c, &mut open, Open::Stroke(*color, *width));
                subpath(c, points);
            }
            Primitive::Circle {
                center,
                radius,
                fill,
                stroke,
            } => {
                st.finish(c, &mut open);
                c.begin_path();
                c.circle(center.x, center.y, radius.max(0.0));
                if let Some(f) = fill {
                    st.fill(c, *f);
                    c.fill();
                }
                if let Some(Stroke { color, width }) = stroke {
                    st.stroke(c, *color, *width);
                    c.stroke();
                }
            }
            Primitive::Text {
                at,
                text,
                color,
                size,
            } => {
                st.finish(c, &mut open);
                st.font(c, *size);
                st.fill(c, *color);
                c.fill_text(text, at.x, at.y);
            }
        }
    }
    st.finish(c, &mut open);
}
