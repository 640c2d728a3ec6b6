//! Per-joint values of an arm with a runtime number of joints (1 to [`MAX_LINKS`]).
//!
//! [`PerJoint`] keeps its values inline, in a fixed array of [`MAX_LINKS`] with a length, so
//! that it is `Copy` and never allocates: forward kinematics, the closed-form IK and a jog
//! step run on it thousands of times a frame (a `Vec` there cost the PUMA's `ikine` about
//! 15 % in the criterion bench, `cargo bench -p puma-kinematics --bench kinematics`). It
//! dereferences to a slice, so `q[i]`, `q.iter()` and `&q` as `&[f64]` work as for an array.

use std::fmt;
use std::ops::{Deref, DerefMut};

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::error::{check_finite, KinematicsError, Result};

/// The most links (joints) a chain may have: 12, twice the PUMA's six.
pub const MAX_LINKS: usize = 12;

/// One value per joint, for an arm of 1 to [`MAX_LINKS`] joints, stored inline.
#[derive(Clone, Copy)]
pub struct PerJoint<T: Copy> {
    len: u8,
    values: [T; MAX_LINKS],
}

/// A joint vector: radians for a revolute joint, metres for a prismatic one.
pub type Joints = PerJoint<f64>;

impl<T: Copy> PerJoint<T> {
    /// `n` copies of `value` (`n` is capped at [`MAX_LINKS`]).
    #[inline]
    pub fn filled(n: usize, value: T) -> Self {
        Self {
            len: n.min(MAX_LINKS) as u8,
            values: [value; MAX_LINKS],
        }
    }

    /// `f(0), …, f(n − 1)` (`n` is capped at [`MAX_LINKS`]).
    #[inline]
    pub fn from_fn(n: usize, mut f: impl FnMut(usize) -> T) -> Self
    where
        T: Default,
    {
        let n = n.min(MAX_LINKS);
        let mut values = [T::default(); MAX_LINKS];
        for (i, v) in values.iter_mut().enumerate().take(n) {
            *v = f(i);
        }
        Self {
            len: n as u8,
            values,
        }
    }

    /// The values of `s`, or `None` when it has more than [`MAX_LINKS`].
    #[inline]
    pub fn from_slice(s: &[T]) -> Option<Self> {
        let (&first, _) = s.split_first()?;
        if s.len() > MAX_LINKS {
            return None;
        }
        let mut values = [first; MAX_LINKS];
        values[..s.len()].copy_from_slice(s);
        Some(Self {
            len: s.len() as u8,
            values,
        })
    }

    /// The values as a slice.
    #[inline(always)]
    pub fn as_slice(&self) -> &[T] {
        &self.values[..self.len as usize]
    }

    /// The values as a mutable slice.
    #[inline(always)]
    pub fn as_mut_slice(&mut self) -> &mut [T] {
        &mut self.values[..self.len as usize]
    }

    /// `f` applied to every value.
    #[inline]
    pub fn map<U: Copy + Default>(&self, mut f: impl FnMut(T) -> U) -> PerJoint<U> {
        PerJoint::from_fn(self.len(), |i| f(self.values[i]))
    }
}

impl<T: Copy> Deref for PerJoint<T> {
    type Target = [T];
    #[inline(always)]
    fn deref(&self) -> &[T] {
        self.as_slice()
    }
}

impl<T: Copy> DerefMut for PerJoint<T> {
    #[inline(always)]
    fn deref_mut(&mut self) -> &mut [T] {
        self.as_mut_slice()
    }
}

impl<T: Copy> AsRef<[T]> for PerJoint<T> {
    fn as_ref(&self) -> &[T] {
        self.as_slice()
    }
}

impl<T: Copy + PartialEq> PartialEq for PerJoint<T> {
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl<T: Copy + PartialEq, const N: usize> PartialEq<[T; N]> for PerJoint<T> {
    fn eq(&self, other: &[T; N]) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl<T: Copy + fmt::Debug> fmt::Debug for PerJoint<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.as_slice().fmt(f)
    }
}

impl<T: Copy, const N: usize> From<[T; N]> for PerJoint<T> {
    /// The array's values; an array longer than [`MAX_LINKS`] fails to compile.
    fn from(a: [T; N]) -> Self {
        const { assert!(N >= 1 && N <= MAX_LINKS, "1 to MAX_LINKS joints") };
        let mut values = [a[0]; MAX_LINKS];
        values[..N].copy_from_slice(&a);
        Self {
            len: N as u8,
            values,
        }
    }
}

impl<'a, T: Copy> IntoIterator for &'a PerJoint<T> {
    type Item = &'a T;
    type IntoIter = std::slice::Iter<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.as_slice().iter()
    }
}

impl<T: Copy + Serialize> Serialize for PerJoint<T> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        self.as_slice().serialize(s)
    }
}

impl<'de, T: Copy + Deserialize<'de>> Deserialize<'de> for PerJoint<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let v = Vec::<T>::deserialize(d)?;
        Self::from_slice(&v).ok_or_else(|| {
            serde::de::Error::invalid_length(v.len(), &"1 to 12 joint values (MAX_LINKS)")
        })
    }
}

/// `values` as a joint vector of `n` values, each finite.
///
/// # Errors
/// [`KinematicsError::WrongLength`] unless `values` has `n` values,
/// [`KinematicsError::NotFinite`] for NaN or ∞.
pub(crate) fn joints_of(what: &'static str, values: &[f64], n: usize) -> Result<Joints> {
    if values.len() != n || n == 0 || n > MAX_LINKS {
        return Err(KinematicsError::WrongLength {
            what,
            expected: n,
            length: values.len(),
        });
    }
    check_finite(what, values)?;
    Ok(Joints::from_slice(values).unwrap_or_else(|| Joints::filled(n, 0.0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn behaves_as_its_slice() {
        let mut q = Joints::from([1.0, 2.0, 3.0]);
        assert_eq!(q.len(), 3);
        assert_eq!(q, [1.0, 2.0, 3.0]);
        q[1] = 5.0;
        assert_eq!(q.iter().sum::<f64>(), 9.0);
        assert_eq!(format!("{q:?}"), "[1.0, 5.0, 3.0]");
        assert_eq!(Joints::filled(2, 0.5), [0.5, 0.5]);
        assert_eq!(Joints::from_fn(4, |i| i as f64), [0.0, 1.0, 2.0, 3.0]);
        assert_eq!(Joints::from_fn(0, |i| i as f64).len(), 0);
        assert!(Joints::from_slice(&[0.0; 13]).is_none());
        assert!(Joints::from_slice(&[]).is_none());
        // Unused capacity does not take part in equality.
        let mut a = Joints::filled(3, 1.0);
        a.values[5] = 9.0;
        assert_eq!(a, Joints::filled(3, 1.0));
    }

    #[test]
    fn joints_of_checks_length_and_finiteness() {
        assert!(joints_of("q", &[0.0; 6], 6).is_ok());
        assert!(matches!(
            joints_of("q", &[0.0; 5], 6),
            Err(KinematicsError::WrongLength {
                expected: 6,
                length: 5,
                ..
            })
        ));
        assert!(matches!(
            joints_of("q", &[0.0, f64::NAN], 2),
            Err(KinematicsError::NotFinite { .. })
        ));
    }

    #[cfg(feature = "json")]
    #[test]
    fn serde_as_a_sequence() {
        let q = Joints::from([0.5, -1.0]);
        assert_eq!(serde_json::to_string(&q).unwrap(), "[0.5,-1.0]");
        let back: Joints = serde_json::from_str("[0.5,-1.0]").unwrap();
        assert_eq!(back, q);
        assert!(serde_json::from_str::<Joints>("[]").is_err());
        assert!(serde_json::from_str::<Joints>(&format!("{:?}", [0.0; 13])).is_err());
    }
}
