//! Colours and the default palette.

use crate::clamp;
use core::fmt;

/// An sRGB colour with straight (non-premultiplied) alpha, 8 bits per channel.
///
/// `a = 255` is opaque, `a = 0` fully transparent; the default is transparent black. [`fmt::Display`] writes the CSS form
/// `rgba(r,g,b,a)` with `a` in `0..=1`, which is what the canvas backend hands to
/// `fillStyle`/`strokeStyle`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Rgba {
    /// Red, 0–255.
    pub r: u8,
    /// Green, 0–255.
    pub g: u8,
    /// Blue, 0–255.
    pub b: u8,
    /// Alpha, 0 (transparent) – 255 (opaque).
    pub a: u8,
}

impl Rgba {
    /// An opaque colour.
    #[must_use]
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Self { r, g, b, a: 255 }
    }

    /// A colour with alpha, 0–255.
    #[must_use]
    pub const fn new(r: u8, g: u8, b: u8, a: u8) -> Self {
        Self { r, g, b, a }
    }

    /// An opaque colour from `0xRRGGBB`.
    #[must_use]
    pub const fn hex(rgb: u32) -> Self {
        Self::rgb((rgb >> 16) as u8, (rgb >> 8) as u8, rgb as u8)
    }

    /// The same colour with alpha replaced (0–255).
    #[must_use]
    pub const fn with_alpha(self, a: u8) -> Self {
        Self { a, ..self }
    }

    /// Luma (Rec. 601 weights), 0–255, ignoring alpha. Used to compare shading.
    #[must_use]
    pub fn luma(self) -> f64 {
        0.299 * f64::from(self.r) + 0.587 * f64::from(self.g) + 0.114 * f64::from(self.b)
    }

    /// Scale the RGB channels by `k` (clamped to `0..=1.6`, results saturate at 255);
    /// alpha is unchanged. `k = 1` returns the colour itself. This is how a Lambert intensity is
    /// applied to a base colour.
    #[must_use]
    pub fn scaled(self, k: f64) -> Self {
        let k = if k.is_finite() {
            clamp(k, 0.0, 1.6)
        } else {
            1.0
        };
        let ch = |c: u8| (f64::from(c) * k).round() as u8; // `as` saturates
        Self {
            r: ch(self.r),
            g: ch(self.g),
            b: ch(self.b),
            a: self.a,
        }
    }

    /// `self` composited over `under` ("source over"); the result is opaque when `under` is.
    #[must_use]
    pub fn over(self, under: Self) -> Self {
        let a = f64::from(self.a) / 255.0;
        let ub = f64::from(under.a) / 255.0;
        let out_a = a + ub * (1.0 - a);
        if out_a <= 0.0 {
            return Self::default();
        }
        // `as u8` saturates (and maps NaN to 0): no clamp needed.
        let ch = |s: u8, u: u8| {
            ((f64::from(s) * a + f64::from(u) * ub * (1.0 - a)) / out_a).round() as u8
        };
        Self {
            r: ch(self.r, under.r),
            g: ch(self.g, under.g),
            b: ch(self.b, under.b),
            a: (out_a * 255.0).round() as u8,
        }
    }

    /// Linear blend towards `other` by `t` in `0..=1` (alpha included).
    #[must_use]
    pub fn mix(self, other: Self, t: f64) -> Self {
        let t = clamp(t, 0.0, 1.0);
        let ch = |a: u8, b: u8| (f64::from(a) + (f64::from(b) - f64::from(a)) * t).round() as u8;
        Self {
            r: ch(self.r, other.r),
            g: ch(self.g, other.g),
            b: ch(self.b, other.b),
            a: ch(self.a, other.a),
        }
    }
}

impl fmt::Display for Rgba {
    /// CSS `rgba(r,g,b,a)`; alpha printed with up to 3 decimals (`1` when opaque).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.a == 255 {
            write!(f, "rgb({},{},{})", self.r, self.g, self.b)
        } else {
            // Alpha in thousandths with integer arithmetic: `{:.3}` of an f64
            // would link Rust's float formatting (~20 KB) into the wasm
            // module. a·1000/255 is never a tie, so this rounds as `{:.3}` did.
            let milli = (u32::from(self.a) * 1000 + 127) / 255;
            write!(f, "rgba({},{},{},0.{milli:03})", self.r, self.g, self.b)
        }
    }
}

/// The colours of the scene. The default is a light "technical drawing" look: white
/// background, light floor with a faint grid, blue-grey links, orange joints, RGB triads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Palette {
    /// Canvas background, painted by the backend before anything else.
    pub background: Rgba,
    /// Floor square fill.
    pub floor: Rgba,
    /// Minor grid lines.
    pub grid: Rgba,
    /// The two grid lines through the base (x = 0 and y = 0 of the base, on the floor).
    pub grid_axis: Rgba,
    /// Shadow on the floor, given as a translucent colour: it is composited once over the floor
    /// (or the background when the floor is hidden) and drawn opaque, under the grid.
    pub shadow: Rgba,
    /// Link cylinders (lit by the Lambert model).
    pub link: Rgba,
    /// Joint cylinders (lit by the Lambert model).
    pub joint: Rgba,
    /// Pedestal column (lit by the Lambert model).
    pub pedestal: Rgba,
    /// Tip trail polyline.
    pub trail: Rgba,
    /// Joint axis lines.
    pub joint_axis: Rgba,
    /// Triad x axis.
    pub axis_x: Rgba,
    /// Triad y axis.
    pub axis_y: Rgba,
    /// Triad z axis.
    pub axis_z: Rgba,
    /// Alpha (0–255) applied to the ghost/target triad and marker.
    pub ghost_alpha: u8,
    /// The goal frame (`SceneOptions::goal`): its triad's axes and its ring, translucent.
    pub goal: Rgba,
    /// Ghost arms of style `Goal`: fill, alpha included.
    pub ghost_goal: Rgba,
    /// Ghost arms of style `Solution`: fill, alpha included.
    pub ghost_solution: Rgba,
    /// Ghost arms of style `OutOfLimits`: fill, alpha included (fainter; they are also outlined).
    pub ghost_out_of_limits: Rgba,
    /// The least alpha (0–255) of a highlighted ghost arm (which also doubles its style's alpha).
    pub ghost_highlight_alpha: u8,
    /// The workspace shell's lines, translucent.
    pub workspace: Rgba,
    /// The trail's axes, ticks and labels.
    pub trail_axes: Rgba,
    /// A joint within 10 % of its range from a limit: its body is tinted towards this (amber,
    /// yellower than the joints' own orange so that a wrist joint's tint reads).
    pub limit_near: Rgba,
    /// A joint at a limit: its body is tinted towards this (red).
    pub limit_at: Rgba,
    /// A body in contact with another: filled with this.
    pub contact: Rgba,
    /// A body in contact: its outline.
    pub contact_outline: Rgba,
    /// A body within the clearance of another, not touching: its (thinner) outline.
    pub contact_near_outline: Rgba,
    /// A singularity label's text while far from it.
    pub singularity_text: Rgba,
    /// A singularity label's text, its plate's edge and the ring on the joint while near it.
    pub singularity_near: Rgba,
    /// The plate under a singularity label.
    pub singularity_plate: Rgba,
    /// The plate's edge while far from the singularity.
    pub singularity_plate_edge: Rgba,
}

impl Default for Palette {
    fn default() -> Self {
        Self {
            background: Rgba::hex(0xFFFFFF),
            floor: Rgba::hex(0xF3F5F8),
            grid: Rgba::hex(0xDCE1E8),
            grid_axis: Rgba::hex(0xB4BCC8),
            shadow: Rgba::new(30, 38, 52, 60),
            link: Rgba::hex(0x7D8CA3),
            joint: Rgba::hex(0xE8833A),
            pedestal: Rgba::hex(0x5A6270),
            trail: Rgba::hex(0x8E44AD),
            joint_axis: Rgba::new(47, 111, 214, 170),
            axis_x: Rgba::hex(0xD64541),
            axis_y: Rgba::hex(0x2E9D4F),
            axis_z: Rgba::hex(0x2F6FD6),
            ghost_alpha: 120,
            goal: Rgba::new(22, 160, 92, 190),
            ghost_goal: Rgba::new(40, 170, 100, 70),
            ghost_solution: Rgba::new(70, 110, 190, 60),
            ghost_out_of_limits: Rgba::new(220, 70, 60, 35),
            ghost_highlight_alpha: 150,
            workspace: Rgba::new(47, 111, 214, 60),
            trail_axes: Rgba::hex(0x5A6472),
            limit_near: Rgba::hex(0xF2B705),
            limit_at: Rgba::hex(0xD0342C),
            contact: Rgba::hex(0xE0201B),
            contact_outline: Rgba::hex(0x7A0E0E),
            contact_near_outline: Rgba::new(200, 30, 30, 170),
            singularity_text: Rgba::hex(0x4A5568),
            singularity_near: Rgba::hex(0x9A5B00),
            singularity_plate: Rgba::new(255, 255, 255, 215),
            singularity_plate_edge: Rgba::hex(0xCBD2DC),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn css_forms() {
        assert_eq!(Rgba::hex(0x102030).to_string(), "rgb(16,32,48)");
        assert_eq!(Rgba::new(1, 2, 3, 51).to_string(), "rgba(1,2,3,0.200)");
    }

    #[test]
    fn scaling_saturates_and_keeps_alpha() {
        let c = Rgba::new(200, 100, 0, 10).scaled(1.5);
        assert_eq!(c, Rgba::new(255, 150, 0, 10));
        assert_eq!(Rgba::rgb(100, 100, 100).scaled(0.5), Rgba::rgb(50, 50, 50));
        assert!(Rgba::rgb(100, 100, 100).scaled(0.9).luma() < Rgba::rgb(100, 100, 100).luma());
    }

    #[test]
    fn over_composites() {
        let white = Rgba::rgb(255, 255, 255);
        assert_eq!(Rgba::new(0, 0, 0, 255).over(white), Rgba::rgb(0, 0, 0));
        assert_eq!(Rgba::new(0, 0, 0, 0).over(white), white);
        assert_eq!(Rgba::new(0, 0, 0, 51).over(white), Rgba::rgb(204, 204, 204));
        assert_eq!(
            Rgba::new(10, 20, 30, 0).over(Rgba::default()),
            Rgba::default()
        );
    }

    #[test]
    fn mix_endpoints() {
        let a = Rgba::rgb(0, 0, 0);
        let b = Rgba::new(255, 255, 255, 0);
        assert_eq!(a.mix(b, 0.0), a);
        assert_eq!(a.mix(b, 1.0), b);
    }
}
