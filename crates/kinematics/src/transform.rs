//! Rigid transforms: a compact frame type for the hot paths, conversions
//! to and from 4×4 homogeneous matrices, and their validation.

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::error::{to_array, KinematicsError, Result, TransformProblem};

/// A rigid frame: rotation `r` (columns are the frame's x, y, z axes) and
/// origin `p`, both expressed in the parent frame. Metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Frame {
    pub r: Matrix3<f64>,
    pub p: Vector3<f64>,
}

impl Default for Frame {
    /// The identity.
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Frame {
    pub const IDENTITY: Frame = Frame {
        r: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        p: Vector3::new(0.0, 0.0, 0.0),
    };

    pub fn from_matrix(m: &Matrix4<f64>) -> Self {
        Self {
            r: m.fixed_view::<3, 3>(0, 0).into_owned(),
            p: m.fixed_view::<3, 1>(0, 3).into_owned(),
        }
    }

    pub fn to_matrix(self) -> Matrix4<f64> {
        let (r, p) = (self.r, self.p);
        Matrix4::new(
            r[(0, 0)],
            r[(0, 1)],
            r[(0, 2)],
            p.x,
            r[(1, 0)],
            r[(1, 1)],
            r[(1, 2)],
            p.y,
            r[(2, 0)],
            r[(2, 1)],
            r[(2, 2)],
            p.z,
            0.0,
            0.0,
            0.0,
            1.0,
        )
    }

    /// `self · other`.
    #[inline]
    pub fn compose(&self, other: &Frame) -> Frame {
        Frame {
            r: self.r * other.r,
            p: self.p + self.r * other.p,
        }
    }

    /// The inverse transform.
    #[inline]
    pub fn inverse(&self) -> Frame {
        let rt = self.r.transpose();
        Frame {
            r: rt,
            p: -(rt * self.p),
        }
    }
}

/// Tolerance for a matrix to count as rigid: orthonormality and the last row.
pub(crate) const RIGID_TOL: f64 = 1e-6;

/// The largest translation (m) a transform may have: far beyond any arm, and
/// small enough that every computation on it stays finite.
pub const MAX_TRANSLATION: f64 = 1e6;

/// Why a matrix is not rigid, as [`KinematicsError::NotATransform`]'s data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct NotRigid {
    pub problem: TransformProblem,
    /// 1-based row-major element number, 0 for the rotation as a whole.
    pub index: usize,
    pub value: f64,
    pub limit: f64,
}

impl NotRigid {
    pub fn into_error(self) -> KinematicsError {
        let NotRigid {
            problem,
            index,
            value,
            limit,
        } = self;
        KinematicsError::NotATransform {
            problem,
            index,
            value,
            limit,
        }
    }
}

/// Checks that `m` is a rigid-body transform: all finite, translation within
/// [`MAX_TRANSLATION`], last row `[0 0 0 1]` and a proper rotation (RᵀR = I,
/// det R = +1), both to [`RIGID_TOL`].
pub(crate) fn is_rigid(m: &Matrix4<f64>) -> std::result::Result<(), NotRigid> {
    let fault = |problem, r: usize, c: usize, value, limit| NotRigid {
        problem,
        index: 4 * r + c + 1,
        value,
        limit,
    };
    for r in 0..4 {
        for c in 0..4 {
            if !m[(r, c)].is_finite() {
                return Err(fault(TransformProblem::NotFinite, r, c, m[(r, c)], 0.0));
            }
        }
    }
    for c in 0..4 {
        let want = if c == 3 { 1.0 } else { 0.0 };
        if (m[(3, c)] - want).abs() > RIGID_TOL {
            return Err(fault(
                TransformProblem::BadLastRow,
                3,
                c,
                m[(3, c)],
                RIGID_TOL,
            ));
        }
    }
    for r in 0..3 {
        if m[(r, 3)].abs() > MAX_TRANSLATION {
            return Err(fault(
                TransformProblem::TooFar,
                r,
                3,
                m[(r, 3)],
                MAX_TRANSLATION,
            ));
        }
    }
    // RᵀR − I from the six distinct column dot products.
    let col = |c: usize| Vector3::new(m[(0, c)], m[(1, c)], m[(2, c)]);
    let (x, y, z) = (col(0), col(1), col(2));
    let err = [
        x.dot(&x) - 1.0,
        y.dot(&y) - 1.0,
        z.dot(&z) - 1.0,
        x.dot(&y),
        x.dot(&z),
        y.dot(&z),
    ]
    .iter()
    .fold(0.0f64, |acc, e| acc.max(e.abs()));
    let whole = |problem, value, limit| NotRigid {
        problem,
        index: 0,
        value,
        limit,
    };
    if err > RIGID_TOL {
        return Err(whole(TransformProblem::NotOrthonormal, err, RIGID_TOL));
    }
    let det = x.cross(&y).dot(&z);
    if det < 0.0 {
        return Err(whole(TransformProblem::Reflection, det, 0.0));
    }
    Ok(())
}

/// Reads a 4×4 transform from 16 numbers in row-major order and checks that
/// it is rigid.
///
/// # Errors
/// [`KinematicsError::WrongLength`], [`KinematicsError::NotFinite`],
/// [`KinematicsError::NotATransform`] (which includes a translation beyond
/// [`MAX_TRANSLATION`]).
pub fn transform_from_row_major(values: &[f64]) -> Result<Matrix4<f64>> {
    let v: [f64; 16] = to_array("4×4 transform", values)?;
    let m = Matrix4::from_fn(|r, c| v[4 * r + c]);
    is_rigid(&m).map_err(NotRigid::into_error)?;
    Ok(m)
}

/// Writes a 4×4 matrix as 16 numbers in row-major order.
pub fn row_major(m: &Matrix4<f64>) -> [f64; 16] {
    std::array::from_fn(|i| m[(i / 4, i % 4)])
}
