//! Fast, accurate scalar maths for the hot paths: `sin_cos`, `atan2` and
//! `floor` as the kinematics need them, each tested against the standard
//! library. Forward and inverse kinematics spend most of their time here.

/// `(sin x, cos x)`, both to within an ulp of the correctly rounded value.
///
/// Joint angles are small, so one Cody–Waite reduction by π/2 (π/2 split
/// in three parts, good to 2⁻¹¹⁸) and the classic minimax kernels on
/// [−π/4, π/4] (the coefficients of Sun's fdlibm) compute both at the price
/// of one libm call. Huge or non-finite arguments go to the standard library.
///
/// Without a branch on the argument: the quadrant's swap and signs are
/// selected from the quotient's bits, so random joint angles cost no
/// mispredictions and six calls side by side can share vector registers.
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() >= 1.0e5 {
        return x.sin_cos();
    }
    let (n, y0, y1) = rem_pio2(x);
    let (s, c) = (kernel_sin(y0, y1), kernel_cos(y0, y1));
    // Quadrant n: (s, c), (c, −s), (−s, −c), (−c, s).
    let odd = n & 1 != 0;
    let (s, c) = (if odd { c } else { s }, if odd { s } else { c });
    let sign = |v: f64, bit: u64| f64::from_bits(v.to_bits() ^ ((bit & 2) << 62));
    (sign(s, n), sign(c, n.wrapping_add(1)))
}

/// [`sin_cos`] of six angles, `(sines, cosines)`: with no branch per
/// angle, so that the compiler can keep two angles to a vector register.
#[inline(always)]
pub(crate) fn sin_cos6(x: &[f64; 6]) -> ([f64; 6], [f64; 6]) {
    let (mut s, mut c) = ([0.0; 6], [0.0; 6]);
    if x.iter().any(|v| v.is_nan() || v.abs() >= 1.0e5) {
        for i in 0..6 {
            (s[i], c[i]) = x[i].sin_cos();
        }
        return (s, c);
    }
    for i in 0..6 {
        let (n, y0, y1) = rem_pio2(x[i]);
        let (ks, kc) = (kernel_sin(y0, y1), kernel_cos(y0, y1));
        let odd = n & 1 != 0;
        let (ks, kc) = (if odd { kc } else { ks }, if odd { ks } else { kc });
        s[i] = f64::from_bits(ks.to_bits() ^ ((n & 2) << 62));
        c[i] = f64::from_bits(kc.to_bits() ^ ((n.wrapping_add(1) & 2) << 62));
    }
    (s, c)
}

/// `x = n·π/2 + (y0 + y1)` with |y0 + y1| ≤ π/4, for |x| < 1e5; `n` as the
/// low bits of a two's complement integer (only `n mod 4` is used).
#[inline(always)]
#[allow(clippy::excessive_precision)] // the published constants, digit for digit
fn rem_pio2(x: f64) -> (u64, f64, f64) {
    const PIO2_1: f64 = 1.570_796_326_734_125_614_17e0; // first 33 bits of π/2
    const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11; // next 33 bits
    const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21; // π/2 − (PIO2_1 + PIO2_2)
                                                           // Round to nearest by the 1.5·2⁵² trick (no libm call on baseline
                                                           // x86-64): the sum's last mantissa bits are then n itself.
    const TO_INT: f64 = 6_755_399_441_055_744.0;
    let big = x * std::f64::consts::FRAC_2_PI + TO_INT;
    let f = big - TO_INT;
    let r = x - f * PIO2_1; // exact: f has at most 17 bits
                            // Subtract the next 33 bits; w keeps the rest of π/2 and the rounding
                            // error of the subtraction, 2⁻¹¹⁸ in all: far below any remainder a
                            // double this small can have.
    let t = r;
    let w = f * PIO2_2;
    let r = t - w;
    let w = f * PIO2_2T - ((t - r) - w);
    let y0 = r - w;
    let y1 = (r - y0) - w;
    (big.to_bits(), y0, y1)
}

/// sin(x + y) for |x + y| ≤ π/4, y a tail below half an ulp of x.
#[inline(always)]
#[allow(clippy::excessive_precision)]
fn kernel_sin(x: f64, y: f64) -> f64 {
    const S1: f64 = -1.666_666_666_666_663_243_48e-1;
    const S2: f64 = 8.333_333_333_322_489_461_24e-3;
    const S3: f64 = -1.984_126_982_985_794_931_34e-4;
    const S4: f64 = 2.755_731_370_707_006_767_89e-6;
    const S5: f64 = -2.505_076_025_340_686_341_95e-8;
    const S6: f64 = 1.589_690_995_211_550_102_21e-10;
    let z = x * x;
    let v = z * x;
    let r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    x - ((z * (0.5 * y - v * r) - y) - v * S1)
}

/// cos(x + y) for |x + y| ≤ π/4, y a tail below half an ulp of x.
#[inline(always)]
#[allow(clippy::excessive_precision)]
fn kernel_cos(x: f64, y: f64) -> f64 {
    const C1: f64 = 4.166_666_666_666_660_190_37e-2;
    const C2: f64 = -1.388_888_888_887_410_957_49e-3;
    const C3: f64 = 2.480_158_728_947_672_941_78e-5;
    const C4: f64 = -2.755_731_435_139_066_330_35e-7;
    const C5: f64 = 2.087_572_321_298_174_827_90e-9;
    const C6: f64 = -1.135_964_755_778_819_482_65e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

/// `atan2(y, x)`, rad, in (−π, π], within an ulp of the correctly rounded
/// value, and without a branch on the argument for finite nonzero `x`, `y`
/// below 1e300 (random poses would mispredict any such branch).
///
/// fdlibm's reduction, made branch-free: with `a = min/max` of the
/// magnitudes, `atan a = atan c + atan((a − c)/(1 + a·c))` for `c` = 0, ½ or
/// 1 as `a` lies below 7/16, 11/16 or not (one division, whose numerator is
/// exact), then fdlibm's 11-term odd polynomial. The octant adds a constant
/// (`atan c` with a multiple of π/2, split in two parts) and a sign, from a
/// table. Zeros, huge values, infinities and NaN take [`atan2_special`].
#[inline(always)]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    let (r, ok) = atan2_fast(y, x);
    if ok {
        r
    } else {
        atan2_special(y, x)
    }
}

/// [`atan2`] of `N` pairs: the fast path on every lane without a branch,
/// so that the compiler can take two lanes at a time, then the rare lanes
/// it does not take.
#[inline(always)]
pub(crate) fn atan2_n<const N: usize>(y: &[f64; N], x: &[f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    let mut all_ok = true;
    for i in 0..N {
        let (r, ok) = atan2_fast(y[i], x[i]);
        out[i] = r;
        all_ok &= ok;
    }
    if !all_ok {
        for i in 0..N {
            if !atan2_fast(y[i], x[i]).1 {
                out[i] = atan2_special(y[i], x[i]);
            }
        }
    }
    out
}

/// [`atan2`]'s branch-free part: the angle, and whether it applies (false
/// for zeros, NaN, infinities and values whose sums could overflow).
#[inline(always)]
fn atan2_fast(y: f64, x: f64) -> (f64, bool) {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    // By octant o = [|y| > |x|] + 2·[x < 0] and c's index j: the high and
    // low parts of C_o ± atan c, C = 0, π/2, π, π/2 (sign − for o = 1, 2).
    const K_HI: [f64; 16] = [
        0.0,
        0.463_647_609_000_806_1,
        FRAC_PI_4,
        0.0,
        FRAC_PI_2,
        1.107_148_717_794_090_4,
        FRAC_PI_4,
        0.0,
        PI,
        2.677_945_044_588_987,
        2.356_194_490_192_345,
        0.0,
        FRAC_PI_2,
        2.034_443_935_795_702_7,
        2.356_194_490_192_345,
        0.0,
    ];
    const K_LO: [f64; 16] = [
        0.0,
        2.269_877_745_296_168_7e-17,
        3.061_616_997_868_383e-17,
        0.0,
        6.123_233_995_736_766e-17,
        9.404_471_373_566_38e-17,
        3.061_616_997_868_383e-17,
        0.0,
        1.224_646_799_147_353_2e-16,
        1.552_770_536_930_314_7e-16,
        9.184_850_993_605_148e-17,
        0.0,
        6.123_233_995_736_766e-17,
        2.841_996_617_907_152e-17,
        9.184_850_993_605_148e-17,
        0.0,
    ];
    const SIGN: [f64; 4] = [1.0, -1.0, -1.0, 1.0];
    let (ax, ay) = (x.abs(), y.abs());
    let steep = ay > ax;
    let (mx, mn) = if steep { (ay, ax) } else { (ax, ay) };
    // A NaN ends up in mx (not steep) or mn (steep or not) and fails here.
    let ok = mn > 0.0 && mx < 1.0e300;
    let j = usize::from(mn >= 0.4375 * mx) + usize::from(mn >= 0.6875 * mx);
    let c = 0.5 * j as f64;
    // mn − c·mx is exact (Sterbenz) where c > 0.
    let t = (mn - c * mx) / (mx + c * mn);
    let p = atan_kernel(t);
    let o = (usize::from(steep) + 2 * usize::from(x < 0.0)) & 3;
    let k = (4 * o + j) & 15;
    // In [0, π]: the sign is y's.
    let r = K_HI[k] + (p * SIGN[o] + K_LO[k]);
    (r.copysign(y), ok)
}

/// `atan(t)` for |t| < 7/16, fdlibm's polynomial.
#[inline(always)]
fn atan_kernel(t: f64) -> f64 {
    t - atan_tail(t)
}

/// `atan(t) = t − atan_tail(t)` for |t| < 7/16: fdlibm's odd polynomial
/// t·(s1 + s2), shared by [`atan_kernel`] and [`atan_positive`].
#[inline(always)]
#[allow(clippy::excessive_precision)] // the published constants, digit for digit
fn atan_tail(t: f64) -> f64 {
    const AT: [f64; 11] = [
        3.333_333_333_333_293_180_27e-1,
        -1.999_999_999_987_648_324_76e-1,
        1.428_571_427_250_346_637_11e-1,
        -1.111_111_040_546_235_578_80e-1,
        9.090_887_133_436_506_561_96e-2,
        -7.691_876_205_044_829_994_95e-2,
        6.661_073_137_387_531_206_69e-2,
        -5.833_570_133_790_573_486_45e-2,
        4.976_877_994_615_932_360_17e-2,
        -3.653_157_274_421_691_552_70e-2,
        1.628_582_011_536_578_236_23e-2,
    ];
    let z = t * t;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    t * (s1 + s2)
}

/// `atan2` with fdlibm's argument reduction, for the cases [`atan2`] does
/// not take: exact zeros by IEEE 754's rules (common at the PUMA's named
/// poses), huge values; infinities and NaN go to the standard library.
#[cold]
fn atan2_special(y: f64, x: f64) -> f64 {
    const PI_LO: f64 = 1.224_646_799_147_353_2e-16; // π − fl(π)
    const PI: f64 = std::f64::consts::PI;
    if !(x.is_finite() && y.is_finite()) {
        return y.atan2(x);
    }
    if y == 0.0 {
        return if x.is_sign_negative() {
            PI.copysign(y)
        } else {
            y
        };
    }
    if x == 0.0 {
        return std::f64::consts::FRAC_PI_2.copysign(y);
    }
    let ratio = (y / x).abs();
    let z = if ratio > 1.0e18 {
        std::f64::consts::FRAC_PI_2
    } else if x < 0.0 && ratio < 1.0e-18 {
        0.0
    } else {
        atan_positive(ratio)
    };
    match (x < 0.0, y < 0.0) {
        (false, false) => z,
        (false, true) => -z,
        (true, false) => PI - (z - PI_LO),
        (true, true) => (z - PI_LO) - PI,
    }
}

/// `atan(x)` for finite `x ≥ 0` (fdlibm's `atan`).
#[inline]
#[allow(clippy::excessive_precision)] // the published constants, digit for digit
fn atan_positive(x: f64) -> f64 {
    const ATAN_HI: [f64; 4] = [
        4.636_476_090_008_060_935_15e-1,
        std::f64::consts::FRAC_PI_4,
        9.827_937_232_473_290_540_82e-1,
        std::f64::consts::FRAC_PI_2,
    ];
    const ATAN_LO: [f64; 4] = [
        2.269_877_745_296_168_709_24e-17,
        3.061_616_997_868_383_017_93e-17,
        1.390_331_103_123_099_845_16e-17,
        6.123_233_995_736_766_035_87e-17,
    ];
    let (id, t) = if x < 0.4375 {
        if x < 7.450_580_596_923_828e-9 {
            return x; // atan x = x to double precision
        }
        (None, x)
    } else if x < 0.6875 {
        (Some(0), (2.0 * x - 1.0) / (2.0 + x))
    } else if x < 1.1875 {
        (Some(1), (x - 1.0) / (x + 1.0))
    } else if x < 2.4375 {
        (Some(2), (x - 1.5) / (1.0 + 1.5 * x))
    } else {
        (Some(3), -1.0 / x)
    };
    match id {
        None => atan_kernel(t),
        Some(i) => ATAN_HI[i] - ((atan_tail(t) - ATAN_LO[i]) - t),
    }
}

/// `floor(x)` for |x| < 2⁶³ without a libm call (baseline x86-64 has no
/// rounding instruction).
#[inline]
pub(crate) fn floor(x: f64) -> f64 {
    let t = x as i64 as f64;
    if t > x {
        t - 1.0
    } else {
        t
    }
}

/// The indices that sort eight keys, ties in index order: the order of a
/// stable sort. Each key's rank is the number of keys before it (smaller,
/// or equal at a lower index), 56 comparisons with no branch, which random
/// keys cannot mispredict as a comparison sort's branches are. For keys
/// that are totally ordered (not NaN).
#[inline]
pub(crate) fn sort8<K: PartialOrd + Copy>(keys: &[K; 8]) -> [usize; 8] {
    let mut order = [0; 8];
    for i in 0..8 {
        let k = keys[i];
        let mut rank = 0;
        for (j, &kj) in keys.iter().enumerate() {
            rank += usize::from(if j < i { kj <= k } else { kj < k });
        }
        order[rank & 7] = i;
    }
    order
}

/// Sorts `items` stably by `less`, by insertion: for the short, nearly
/// sorted lists of a program's problems and of contacts. The standard
/// library's stable sort cost 4.5 KB of wasm per element type (measured
/// 2026-12-15).
pub(crate) fn sort_small_by<T>(items: &mut [T], less: impl Fn(&T, &T) -> bool) {
    for i in 1..items.len() {
        let mut j = i;
        while j > 0 && less(&items[j], &items[j - 1]) {
            items.swap(j - 1, j);
            j -= 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{atan2, atan2_n, floor, sin_cos, sin_cos6, sort8};

    /// Bit for bit [`atan2`] lane by lane, special lanes among ordinary ones.
    #[test]
    fn atan2_n_is_atan2() {
        let ys = [0.3, -0.0, 2.0, f64::NAN, -1e-3, 5.0, 1e300, -0.7];
        let xs = [-0.4, -1.0, 0.0, 1.0, -2.0, 5.0, 1.0, f64::INFINITY];
        for shift in 0..8 {
            let y: [f64; 8] = std::array::from_fn(|i| ys[(i + shift) % 8]);
            let x: [f64; 8] = std::array::from_fn(|i| xs[i]);
            let r = atan2_n(&y, &x);
            for i in 0..8 {
                let e = atan2(y[i], x[i]);
                assert!(
                    r[i].to_bits() == e.to_bits() || (r[i].is_nan() && e.is_nan()),
                    "{i}"
                );
            }
        }
    }

    /// Bit for bit [`sin_cos`], on the fast path and the fallback alike.
    #[test]
    fn sin_cos6_is_sin_cos() {
        for k in 0..20_000 {
            let x: [f64; 6] = std::array::from_fn(|i| ((k * 6 + i) as f64 * 0.731).sin() * 9.0);
            let (s, c) = sin_cos6(&x);
            for i in 0..6 {
                assert_eq!((s[i].to_bits(), c[i].to_bits()), {
                    let (a, b) = sin_cos(x[i]);
                    (a.to_bits(), b.to_bits())
                });
            }
        }
        let x = [0.5, 3.0e7, -0.0, 1.0, 2.0, 3.0];
        let (s, c) = sin_cos6(&x);
        for i in 0..6 {
            assert_eq!((s[i], c[i]), x[i].sin_cos());
        }
    }

    /// The same order as the standard library's stable sort, for random
    /// keys with and without ties.
    #[test]
    fn sort8_is_a_stable_sort() {
        let mut state = 7u64;
        for round in 0..20_000 {
            let keys: [f64; 8] = std::array::from_fn(|_| {
                state = state
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1);
                let v = (state >> 40) as f64;
                // Every other round draws from four values: many ties.
                if round % 2 == 0 {
                    v
                } else {
                    (v as u64 % 4) as f64 * 0.5
                }
            });
            let mut expected: [usize; 8] = std::array::from_fn(|i| i);
            expected.sort_by(|&a, &b| keys[a].total_cmp(&keys[b]));
            assert_eq!(sort8(&keys), expected, "{keys:?}");
        }
        let keys = [3.0, 0.0, 0.0, f64::MAX / 2.0, 1e-300, 3.0, 2.0, 0.5];
        assert_eq!(sort8(&keys), [1, 2, 4, 7, 6, 0, 5, 3]);
    }

    #[test]
    fn atan2_matches_std() {
        let mut worst = 0.0f64;
        let n = 400;
        for i in -n..=n {
            for j in -n..=n {
                let (y, x) = (i as f64 * 0.0173, j as f64 * 0.0211);
                let d = (atan2(y, x) - y.atan2(x)).abs();
                worst = worst.max(d);
            }
        }
        for &(y, x) in &[
            (1e-300, 1.0),
            (1.0, 1e-300),
            (1e-300, -1.0),
            (-1e300, 1e-3),
            (3.0, -0.0),
            (-0.0, -2.0),
            (f64::INFINITY, 1.0),
            (f64::NAN, 1.0),
        ] {
            let (a, b) = (atan2(y, x), y.atan2(x));
            assert!(
                a == b || (a - b).abs() < 5e-16 || (a.is_nan() && b.is_nan()),
                "atan2({y}, {x}) = {a}, std {b}"
            );
        }
        assert!(worst <= 4.5e-16, "worst difference {worst:e}");
        // Also the special cases' own path, bit for bit.
        assert_eq!(super::atan2_special(-0.0, -2.0), (-0.0f64).atan2(-2.0));
        // Signed zeros and the axes exactly, bit for bit.
        for y in [0.0, -0.0, 3.0, -3.0] {
            for x in [0.0, -0.0, 5.0, -5.0] {
                assert_eq!(
                    atan2(y, x).to_bits(),
                    y.atan2(x).to_bits(),
                    "atan2({y:?}, {x:?})"
                );
            }
        }
    }

    /// How many doubles apart `a` and `b` are (of one sign): the distance in
    /// ulps from the standard library's result, itself correctly rounded
    /// nearly always.
    fn ulps(a: f64, b: f64) -> u64 {
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a:e} vs {b:e}");
        a.to_bits().abs_diff(b.to_bits())
    }

    /// Within an ulp of the standard library over random magnitudes
    /// and signs, and at the seams of the branch-free reduction: the diagonal,
    /// the ratios 7/16 and 11/16 (and tan(π/8)).
    #[test]
    fn atan2_within_an_ulp() {
        let mut state = 0x1234_5678_u64;
        let mut next = || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            (z ^ (z >> 31)) as f64 / u64::MAX as f64
        };
        let mut worst = 0;
        let mut check = |y: f64, x: f64| {
            let (a, b) = (atan2(y, x), y.atan2(x));
            let e = ulps(a, b);
            assert!(e <= 1, "atan2({y:e}, {x:e}) = {a:e}, std {b:e}: {e} ulp");
            worst = worst.max(e);
        };
        let t8 = std::f64::consts::FRAC_PI_8.tan();
        for _ in 0..400_000 {
            let mag = (next() * 40.0 - 20.0).exp2();
            let (y, x) = (next() * 2.0 - 1.0, (next() * 2.0 - 1.0) * mag);
            check(y, x);
            check(x, y);
            let r = 1.0 + (next() - 0.5) * 1e-6;
            check(y * r, y);
            check(-y, y * r);
            check(y * t8 * r, y);
            check(y, -y * t8 * r);
            check(y * 0.4375 * r, -y);
            check(-y * 0.6875 * r, y);
        }
        for (y, x) in [
            (1.0, 1.0),
            (-1.0, 1.0),
            (1.0, -1.0),
            (-1.0, -1.0),
            (t8, 1.0),
            (1e-300, -1.0),
        ] {
            check(y, x);
        }
        assert!(worst <= 1, "{worst} ulp");
    }

    #[test]
    fn floor_matches_std() {
        for x in [
            -2.5,
            -2.0,
            -1e-300,
            -0.0,
            0.0,
            0.3,
            1.0,
            7.9999,
            -7.9999,
            1e15 + 0.5,
        ] {
            assert_eq!(floor(x), x.floor(), "{x}");
        }
    }

    /// Within one ulp (relative to 1) of the standard library everywhere a
    /// joint angle can be, and identical for huge arguments.
    #[test]
    fn sin_cos_matches_std() {
        let mut worst = 0.0f64;
        let n = 200_000;
        for i in 0..=n {
            let x = -40.0 + 80.0 * i as f64 / n as f64;
            let (s, c) = sin_cos(x);
            worst = worst.max((s - x.sin()).abs()).max((c - x.cos()).abs());
        }
        for k in -64..=64 {
            // Near multiples of π/2, where the reduction cancels most.
            let x = k as f64 * std::f64::consts::FRAC_PI_2;
            for x in [x, x.next_up(), x.next_down()] {
                let (s, c) = sin_cos(x);
                worst = worst.max((s - x.sin()).abs()).max((c - x.cos()).abs());
            }
        }
        assert!(worst <= 2.3e-16, "worst difference {worst:e}");
        assert_eq!(sin_cos(3.0e7), 3.0e7f64.sin_cos());
        assert!(sin_cos(f64::NAN).0.is_nan());
        assert!(sin_cos(f64::INFINITY).1.is_nan());
        // Signed zeros and the exact values at zero.
        assert_eq!(sin_cos(0.0).0.to_bits(), 0.0f64.to_bits());
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0f64).to_bits());
        assert_eq!(sin_cos(0.0).1, 1.0);
    }

    /// Each of sin and cos within an ulp of the standard library for random angles within the joint ranges (two
    /// turns either way), every quadrant.
    #[test]
    fn sin_cos_relative_error() {
        let mut state = 0x5EED_u64;
        let mut worst = 0;
        for _ in 0..400_000 {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            let x = ((z ^ (z >> 31)) as f64 / u64::MAX as f64 - 0.5) * 8.0 * std::f64::consts::PI;
            let (s, c) = sin_cos(x);
            for (a, b) in [(s, x.sin()), (c, x.cos())] {
                let e = ulps(a, b);
                assert!(e <= 1, "sin_cos({x:e}) = ({s:e}, {c:e}): {e} ulp");
                worst = worst.max(e);
            }
        }
        assert!(worst <= 1, "{worst} ulp");
    }
}
