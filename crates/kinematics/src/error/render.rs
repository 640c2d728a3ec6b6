//! The template grammar ([`render`]) and the number formatting it shares with JavaScript
//! ([`js_number`], [`to_fixed`]).

use super::Field;

/// Fills `template`'s placeholders with `fields`. The JS side implements the
/// same function, so the grammar below is exact.
///
/// # Grammar
///
/// A placeholder is `{name}` or `{name:unit}`, `name` an ASCII letter
/// followed by ASCII letters or digits, naming a field of the error. It is
/// replaced by the field's value:
///
/// | placeholder | field | text |
/// |---|---|---|
/// | `{name}` | [`Field::Num`] | the shortest text that reads back as the same number, as JS `String(x)` writes it (`0.1`, `1e-7`, `1e+21`, `NaN`, `Infinity`, `-Infinity`; `-0` as `0`) |
/// | `{name}` | [`Field::Int`] | decimal digits |
/// | `{name}` | [`Field::Text`] | the text |
/// | `{name}` | [`Field::List`] | the items joined with `", "` |
/// | `{name}` or `{name:unit}` | [`Field::Jumps`] | each jump as `joint J by B`, `B` its `by` as a number with that unit, joined with `", "` |
/// | `{name:deg}` | [`Field::Num`], rad | `x * 180 / π` (evaluated left to right in f64, as JS `x * 180 / Math.PI`) with 2 decimals, then `°` |
/// | `{name:rad}` | [`Field::Num`], rad | `x` with 4 decimals |
/// | `{name:mm}` | [`Field::Num`], m | `x * 1000` with 1 decimal |
///
/// "With n decimals" is JS `Number.prototype.toFixed(n)`: the decimal nearest
/// the exact binary value, a tie rounded away from zero, a `-` for any
/// negative value (so `-0.001` gives `-0.00`), and `String(x)` for NaN,
/// infinities and magnitudes of 1e21 or more. A unit on a field that is not
/// a number (or jumps) is ignored. Anything else — a `{` that does not start a
/// placeholder, an unknown field name or unit — is copied as it stands, and
/// scanning resumes just after that `{` (so `{{n}}` gives `{42}` for n = 42).
pub fn render(template: &str, fields: &[(&str, Field)]) -> String {
    let mut out = String::with_capacity(template.len() + 16);
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        match placeholder(after).and_then(|(name, unit, len)| {
            let (_, field) = fields.iter().find(|(n, _)| *n == name)?;
            Some((field_text(field, unit)?, len))
        }) {
            Some((text, len)) => {
                out.push_str(&text);
                rest = &after[len + 1..];
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// The placeholder names a template uses, in order (for tests and
/// catalogues): every `{name}` or `{name:unit}` that [`render`] would fill
/// given a field of that name.
pub fn placeholders(template: &str) -> Vec<&str> {
    let mut names = Vec::new();
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        let after = &rest[open + 1..];
        match placeholder(after) {
            Some((name, _, len)) => {
                names.push(name);
                rest = &after[len + 1..];
            }
            None => rest = after,
        }
    }
    names
}

/// A unit a placeholder may carry.
#[derive(Clone, Copy)]
enum Unit {
    Plain,
    Deg,
    Rad,
    Mm,
}

/// Parses `name}` or `name:unit}` at the start of `s` (just after a `{`):
/// the name, the unit and the length up to, not including, the `}`.
fn placeholder(s: &str) -> Option<(&str, Unit, usize)> {
    let close = s.find('}')?;
    let inner = &s[..close];
    let (name, unit) = match inner.split_once(':') {
        Some((name, "deg")) => (name, Unit::Deg),
        Some((name, "rad")) => (name, Unit::Rad),
        Some((name, "mm")) => (name, Unit::Mm),
        Some(_) => return None,
        None => (inner, Unit::Plain),
    };
    let mut chars = name.chars();
    let first_ok = chars.next().is_some_and(|c| c.is_ascii_alphabetic());
    (first_ok && chars.all(|c| c.is_ascii_alphanumeric())).then_some((name, unit, close))
}

fn field_text(field: &Field, unit: Unit) -> Option<String> {
    Some(match (field, unit) {
        (Field::Num(x), Unit::Plain) => js_number(*x),
        (Field::Num(x), Unit::Deg) => to_fixed(*x * 180.0 / std::f64::consts::PI, 2) + "°",
        (Field::Num(x), Unit::Rad) => to_fixed(*x, 4),
        (Field::Num(x), Unit::Mm) => to_fixed(*x * 1000.0, 1),
        (Field::Int(i), _) => i.to_string(),
        (Field::Text(s), _) => s.clone(),
        (Field::List(items), _) => items.join(", "),
        (Field::Jumps(jumps), unit) => jumps
            .iter()
            .map(|j| {
                let by = field_text(&Field::Num(j.by), unit).unwrap_or_default();
                format!("joint {} by {by}", j.joint)
            })
            .collect::<Vec<_>>()
            .join(", "),
    })
}

/// `x` as JS `String(x)` writes it (ECMAScript Number::toString): the
/// shortest round-trip digits, plain for decimal exponents −7 < e < 21,
/// otherwise as `d.ddde±n`.
pub fn js_number(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "Infinity" } else { "-Infinity" }.into();
    }
    let sign = if x < 0.0 { "-" } else { "" };
    // Shortest round-trip digits d.ddd and exponent: "1.2345e3", "5e-324".
    let sci = format!("{:e}", x.abs());
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let digits: String = mantissa.chars().filter(|c| *c != '.').collect();
    let k = digits.len() as i64;
    // x = 0.digits × 10^n.
    let n = exp.parse::<i64>().unwrap_or(0) + 1;
    let body = if k <= n && n <= 21 {
        digits + &"0".repeat((n - k) as usize)
    } else if 0 < n && n <= 21 {
        let (int, frac) = digits.split_at(n as usize);
        format!("{int}.{frac}")
    } else if -6 < n && n <= 0 {
        format!("0.{}{digits}", "0".repeat((-n) as usize))
    } else {
        let e = n - 1;
        let e_sign = if e < 0 { '-' } else { '+' };
        let (first, more) = digits.split_at(1);
        let dot = if more.is_empty() { "" } else { "." };
        format!("{first}{dot}{more}e{e_sign}{}", e.abs())
    };
    format!("{sign}{body}")
}

/// `x` with `decimals` digits after the point, as JS `x.toFixed(decimals)`:
/// the nearest decimal to the exact binary value, ties away from zero.
pub fn to_fixed(x: f64, decimals: usize) -> String {
    if !x.is_finite() || x.abs() >= 1e21 {
        return js_number(x);
    }
    // Every double's exact decimal expansion has at most 1074 fractional
    // digits, so this is exact and the rounding below sees the true digits.
    let exact = format!("{:.1100}", x.abs());
    let (int, frac) = exact.split_once('.').unwrap_or((&exact, ""));
    let frac = frac.as_bytes();
    let mut digits: Vec<u8> = int
        .bytes()
        .chain(frac[..decimals].iter().copied())
        .collect();
    if frac[decimals] >= b'5' {
        // Round up: carry through the nines.
        let mut i = digits.len();
        loop {
            if i == 0 {
                digits.insert(0, b'1');
                break;
            }
            i -= 1;
            if digits[i] == b'9' {
                digits[i] = b'0';
            } else {
                digits[i] += 1;
                break;
            }
        }
    }
    let split = digits.len() - decimals;
    let mut out = String::with_capacity(digits.len() + 2);
    if x < 0.0 {
        out.push('-');
    }
    out.push_str(std::str::from_utf8(&digits[..split]).unwrap_or("0"));
    if decimals > 0 {
        out.push('.');
        out.push_str(std::str::from_utf8(&digits[split..]).unwrap_or("0"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn js_number_matches_ecmascript() {
        // Expected strings are what V8's String(x) gives.
        let cases: &[(f64, &str)] = &[
            (0.0, "0"),
            (-0.0, "0"),
            (1.0, "1"),
            (-2.5, "-2.5"),
            (0.1, "0.1"),
            (0.1 + 0.2, "0.30000000000000004"),
            (123456789.0, "123456789"),
            (1e21, "1e+21"),
            (1.5e21, "1.5e+21"),
            (1e20, "100000000000000000000"),
            (123e18, "123000000000000000000"),
            (1e-6, "0.000001"),
            (1.5e-6, "0.0000015"),
            (1e-7, "1e-7"),
            (-1.25e-7, "-1.25e-7"),
            (5e-324, "5e-324"),
            (f64::MAX, "1.7976931348623157e+308"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "Infinity"),
            (f64::NEG_INFINITY, "-Infinity"),
            (std::f64::consts::PI, "3.141592653589793"),
            (1000000.0, "1000000"),
        ];
        for &(x, s) in cases {
            assert_eq!(js_number(x), s, "{x:e}");
        }
    }

    #[test]
    fn to_fixed_matches_ecmascript() {
        let cases: &[(f64, usize, &str)] = &[
            (0.125, 2, "0.13"), // an exact tie: away from zero
            (-0.125, 2, "-0.13"),
            (0.375, 2, "0.38"),
            (1.005, 2, "1.00"), // 1.00499999999999989…
            (2.5, 0, "3"),
            (-2.5, 0, "-3"),
            (9.995, 2, "9.99"), // 9.99499999999999921…
            (9.9951, 2, "10.00"),
            (99.96, 1, "100.0"),
            (-0.001, 2, "-0.00"),
            (-0.0, 2, "0.00"),
            (0.0, 4, "0.0000"),
            (57.29577951308232, 2, "57.30"),
            (5e-324, 4, "0.0000"),
            (1e21, 2, "1e+21"),
            (f64::NAN, 2, "NaN"),
            (f64::NEG_INFINITY, 1, "-Infinity"),
        ];
        for &(x, d, s) in cases {
            assert_eq!(to_fixed(x, d), s, "{x:e} to {d}");
        }
    }
}
