//! Axes for the tip path, as the paper's Figure 8 draws them: x, y and z along three edges of the
//! path's bounding box, with ticks at round values (steps of 1, 2 or 5 × 10ⁿ m) and labels in
//! metres.

use std::borrow::Cow;

use nalgebra::Vector3;

use crate::display::{Part, Primitive, ScreenPoint};
use crate::scene::Builder;

/// About how many tick intervals an axis gets.
const TARGET_TICKS: f64 = 4.0;
/// The shortest axis drawn, metres: a flat box gets this much extent.
const MIN_EXTENT: f64 = 0.05;

/// The ticks of one axis: `first · 10^exp … last · 10^exp` in steps of `step · 10^exp`, all exact
/// integers, so labels are written without float formatting.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ticks {
    /// The first tick's mantissa (a multiple of `step`).
    pub first: i64,
    /// The last tick's mantissa (a multiple of `step`).
    pub last: i64,
    /// The step's mantissa: 1, 2 or 5.
    pub step: i64,
    /// The decimal exponent.
    pub exp: i32,
}

impl Ticks {
    /// Round ticks covering `[lo, hi]` (metres): the first ≤ `lo`, the last ≥ `hi`, about four
    /// intervals. `None` for non-finite input.
    #[must_use]
    pub fn covering(lo: f64, hi: f64) -> Option<Self> {
        if !(lo.is_finite() && hi.is_finite()) || hi < lo {
            return None;
        }
        let (mut lo, mut hi) = (lo, hi);
        if hi - lo < MIN_EXTENT {
            let mid = 0.5 * (lo + hi);
            (lo, hi) = (mid - 0.5 * MIN_EXTENT, mid + 0.5 * MIN_EXTENT);
        }
        let raw = (hi - lo) / TARGET_TICKS;
        let exp = raw.log10().floor() as i32;
        let unit = 10f64.powi(exp);
        let step = [1, 2, 5, 10]
            .into_iter()
            .find(|&m| m as f64 * unit >= raw * 0.999_999)
            .unwrap_or(10);
        let (step, exp, unit) = if step == 10 {
            (1, exp + 1, unit * 10.0)
        } else {
            (step, exp, unit)
        };
        let s = step as f64 * unit;
        let first = (lo / s + 1e-9).floor() as i64 * step;
        let last = (hi / s - 1e-9).ceil() as i64 * step;
        Some(Self {
            first,
            last,
            step,
            exp,
        })
    }

    /// The tick values, metres.
    #[must_use]
    pub fn values(&self) -> Vec<f64> {
        let unit = 10f64.powi(self.exp);
        (0..)
            .map(|k| self.first + k * self.step)
            .take_while(|&m| m <= self.last)
            .map(|m| m as f64 * unit)
            .collect()
    }

    /// The labels of [`Ticks::values`], e.g. `"-0.2"`, `"0"`, `"0.25"`, `"1"`.
    #[must_use]
    pub fn labels(&self) -> Vec<String> {
        (0..)
            .map(|k| self.first + k * self.step)
            .take_while(|&m| m <= self.last)
            .map(|m| decimal(m, self.exp))
            .collect()
    }
}

/// `mantissa · 10^exp` written in decimal without float formatting.
#[must_use]
pub fn decimal(mantissa: i64, exp: i32) -> String {
    let sign = if mantissa < 0 { "-" } else { "" };
    let digits = mantissa.unsigned_abs().to_string();
    if mantissa == 0 {
        return "0".into();
    }
    if exp >= 0 {
        return format!("{sign}{digits}{}", "0".repeat(exp as usize));
    }
    let shift = (-exp) as usize;
    let padded = if digits.len() <= shift {
        format!("{}{digits}", "0".repeat(shift - digits.len() + 1))
    } else {
        digits
    };
    let (int, frac) = padded.split_at(padded.len() - shift);
    let frac = frac.trim_end_matches('0');
    if frac.is_empty() {
        format!("{sign}{int}")
    } else {
        format!("{sign}{int}.{frac}")
    }
}

impl Builder<'_> {
    /// x, y, z axes with ticks and labels around the bounding box of `path` (world points).
    pub(crate) fn trail_axes(&mut self, path: &[Vector3<f64>]) {
        let finite: Vec<&Vector3<f64>> = path
            .iter()
            .filter(|p| p.iter().all(|c| c.is_finite()))
            .collect();
        if finite.len() < 2 {
            return;
        }
        let mut lo = Vector3::repeat(f64::INFINITY);
        let mut hi = Vector3::repeat(f64::NEG_INFINITY);
        for p in &finite {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let Some(ticks) = (0..3)
            .map(|i| Ticks::covering(lo[i], hi[i]))
            .collect::<Option<Vec<_>>>()
        else {
            return;
        };
        let values: Vec<Vec<f64>> = ticks.iter().map(Ticks::values).collect();
        // The box the ticks cover.
        let b0 = Vector3::new(values[0][0], values[1][0], values[2][0]);
        let b1 = Vector3::new(
            *values[0].last().expect("a tick"),
            *values[1].last().expect("a tick"),
            *values[2].last().expect("a tick"),
        );
        // x along the low-y, low-z edge, y along the high-x, low-z edge, z up the low-x, high-y edge.
        let origins = [
            Vector3::new(0.0, b0.y, b0.z),
            Vector3::new(b1.x, 0.0, b0.z),
            Vector3::new(b0.x, b1.y, 0.0),
        ];
        // Ticks point away from the box.
        let outward = [
            Vector3::new(0.0, -1.0, 0.0),
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(-1.0, 0.0, 0.0),
        ];
        let extent = (b1 - b0).max();
        let tick_len = 0.03 * extent;
        let width = self.px(1.0);
        let color = self.opt.palette.trail_axes;
        let size = self.px(self.opt.label_size);
        let layer = self.annotation_layer();
        const NAMES: [&str; 3] = ["x (m)", "y (m)", "z (m)"];
        for axis in 0..3 {
            let along = |v: f64| {
                let mut p = origins[axis];
                p[axis] = v;
                p
            };
            let (a, b) = (along(b0[axis]), along(b1[axis]));
            self.line_world(&a, &b, width, color, layer, Part::TrailAxes);
            let labels = ticks[axis].labels();
            for (v, label) in values[axis].iter().zip(labels) {
                let p = along(*v);
                let q = p + outward[axis] * tick_len;
                self.line_world(&p, &q, width, color, layer, Part::TrailAxes);
                self.text_world(&(p + outward[axis] * (tick_len * 3.0)), label.into(), size);
            }
            let mid = along(0.5 * (b0[axis] + b1[axis])) + outward[axis] * (tick_len * 7.0);
            self.text_world(&mid, Cow::Borrowed(NAMES[axis]), size);
        }
    }

    fn text_world(&mut self, p: &Vector3<f64>, text: Cow<'static, str>, size: f64) {
        if let Some((x, y, d)) = self.view.project(p) {
            let layer = self.annotation_layer();
            let color = self.opt.palette.trail_axes;
            self.list.push(
                layer,
                Part::TrailAxes,
                d,
                Primitive::Text {
                    at: ScreenPoint::new(x, y),
                    text,
                    color,
                    size,
                },
            );
        }
    }
}
