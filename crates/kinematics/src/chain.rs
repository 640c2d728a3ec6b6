//! Any serial arm from a DH table: a runtime number of joints (1 to [`crate::MAX_LINKS`]), each
//! revolute or prismatic, in standard or modified DH, with a base and a tool — the toolbox's
//! `DHRobot` / `SerialLink`. Forward kinematics (equations (1)–(3) for any chain), each
//! `A_i` and `⁰T_i`, the geometric Jacobian in the world frame, manipulability and joint
//! limits; the numeric inverse kinematics is in [`crate::numeric_ik`].
//!
//! A [`crate::Robot`] is the six-revolute arm with the closed-form IK and the pendant's
//! full toolset; a `Chain` is any arm. Both are built from the same [`RobotModel`] JSON.

use nalgebra::{Matrix4, Vector3};

use crate::error::{KinematicsError, Result};
use crate::robot::{check_model_parts, DhConvention, JointKind, Link, NamedPose, RobotModel};

/// A serial arm of 1 to [`crate::MAX_LINKS`] joints. Always valid: every parameter finite and
/// bounded, limits ordered, base and tool rigid (as [`crate::Robot::new`] checks them), so
/// every result for a finite joint vector is finite.
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    name: String,
    convention: DhConvention,
    links: Vec<Link>,
    base: Matrix4<f64>,
    tool: Matrix4<f64>,
    named: Vec<NamedPose>,
    source: String,
    notes: String,
    qlim_assumed: bool,
}

fn matrix_of(rows: &[[f64; 4]; 4]) -> Matrix4<f64> {
    Matrix4::from_fn(|r, c| rows[r][c])
}

fn rows_of(m: &Matrix4<f64>) -> [[f64; 4]; 4] {
    std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)]))
}

/// `Rot_z(theta) · Trans_z(d) · Trans_x(a) · Rot_x(alpha)` (standard DH) or
/// `Trans_x(a) · Rot_x(alpha) · Trans_z(d) · Rot_z(theta)` (modified DH, equation (1)).
pub(crate) fn dh_matrix(
    convention: DhConvention,
    alpha: f64,
    a: f64,
    theta: f64,
    d: f64,
) -> Matrix4<f64> {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    match convention {
        DhConvention::Standard => Matrix4::new(
            ct,
            -st * ca,
            st * sa,
            a * ct, //
            st,
            ct * ca,
            -ct * sa,
            a * st, //
            0.0,
            sa,
            ca,
            d, //
            0.0,
            0.0,
            0.0,
            1.0,
        ),
        DhConvention::Modified => Matrix4::new(
            ct,
            -st,
            0.0,
            a, //
            st * ca,
            ct * ca,
            -sa,
            -sa * d, //
            st * sa,
            ct * sa,
            ca,
            ca * d, //
            0.0,
            0.0,
            0.0,
            1.0,
        ),
    }
}

impl Chain {
    /// Validates `model` and builds the chain.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidModel`] naming the field: no links or more than
    /// [`crate::MAX_LINKS`] (`WrongLinkCount`), a parameter not finite or beyond its bound, limits not
    /// `min < max` (or a revolute joint's wider than two turns), a base or tool that is not
    /// rigid, a named pose of the wrong length or beyond its bound.
    pub fn new(model: RobotModel) -> Result<Self> {
        let RobotModel {
            name,
            convention,
            links,
            base,
            tool,
            named,
            source,
            notes,
            qlim_assumed,
        } = model;
        check_model_parts(&links, &base, &tool, &named)?;
        Ok(Self {
            name,
            convention,
            links,
            base: matrix_of(&base),
            tool: matrix_of(&tool),
            named,
            source,
            notes,
            qlim_assumed,
        })
    }

    /// Reads a chain from JSON text in the [`RobotModel`] form and validates it.
    ///
    /// # Errors
    /// [`KinematicsError::Json`] for text that is not a model (the message names the field:
    /// `links[2].kind: unknown variant …`), and the errors of [`Chain::new`].
    #[cfg(feature = "json")]
    pub fn from_json(text: &str) -> Result<Self> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let model: RobotModel = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner().to_string();
            KinematicsError::Json {
                message: if path == "." {
                    inner
                } else {
                    format!("{path}: {inner}")
                },
            }
        })?;
        Self::new(model)
    }

    /// The chain's data as a plain [`RobotModel`].
    pub fn model(&self) -> RobotModel {
        RobotModel {
            name: self.name.clone(),
            convention: self.convention,
            links: self.links.clone(),
            base: rows_of(&self.base),
            tool: rows_of(&self.tool),
            named: self.named.clone(),
            source: self.source.clone(),
            notes: self.notes.clone(),
            qlim_assumed: self.qlim_assumed,
        }
    }

    /// Display name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The DH convention of the links.
    pub fn convention(&self) -> DhConvention {
        self.convention
    }

    /// The number of joints.
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    /// The links, joint 1 first.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// Pose of frame 0 in the world (4×4 homogeneous).
    pub fn base(&self) -> &Matrix4<f64> {
        &self.base
    }

    /// Pose of the tool in the last link frame (4×4 homogeneous).
    pub fn tool(&self) -> &Matrix4<f64> {
        &self.tool
    }

    /// The named poses.
    pub fn named_poses(&self) -> &[NamedPose] {
        &self.named
    }

    /// Joint limits `[min, max]` per joint (rad, or m for a prismatic joint).
    pub fn qlim(&self) -> Vec<[f64; 2]> {
        self.links.iter().map(|l| l.qlim).collect()
    }

    /// Checks a joint vector's length (the chain's [`Chain::dof`]) and finiteness.
    ///
    /// # Errors
    /// [`KinematicsError::WrongLength`], [`KinematicsError::NotFinite`].
    pub fn check_q(&self, q: &[f64]) -> Result<()> {
        crate::joints::joints_of("joint vector q", q, self.dof()).map(drop)
    }

    /// Link `i`'s transform `A_i` (0-based `i`) at joint value `qi` (rad, or m), equation (1)
    /// for a modified-DH chain.
    ///
    /// # Errors
    /// [`KinematicsError::BadJointIndex`] for `i ≥ dof` (its `index` 1-based), `NotFinite`
    /// for `qi`.
    pub fn a(&self, i: usize, qi: f64) -> Result<Matrix4<f64>> {
        let link = self.links.get(i).ok_or(KinematicsError::BadJointIndex {
            index: i + 1,
            dof: self.dof(),
        })?;
        crate::error::check_finite("joint value", &[qi])?;
        Ok(self.link_matrix(link, qi))
    }

    fn link_matrix(&self, link: &Link, qi: f64) -> Matrix4<f64> {
        let (theta, d) = link.theta_d(qi);
        dh_matrix(self.convention, link.alpha, link.a, theta, d)
    }

    /// The tool's pose in the world at `q`: `base · A_1 ⋯ A_n · tool` (equation (3)).
    ///
    /// # Errors
    /// [`Chain::check_q`]'s.
    pub fn fkine(&self, q: &[f64]) -> Result<Matrix4<f64>> {
        self.check_q(q)?;
        Ok(self.fkine_unchecked(q))
    }

    /// [`Chain::fkine`] for a `q` already checked.
    pub(crate) fn fkine_unchecked(&self, q: &[f64]) -> Matrix4<f64> {
        let mut t = self.base;
        for (link, &qi) in self.links.iter().zip(q) {
            t *= self.link_matrix(link, qi);
        }
        t * self.tool
    }

    /// The world pose of every link frame at `q`: `⁰T_1 … ⁰T_n` (with the base; the last
    /// without the tool), as the toolbox's `fkine_all` without its frame 0.
    ///
    /// # Errors
    /// [`Chain::check_q`]'s.
    pub fn fkine_all(&self, q: &[f64]) -> Result<Vec<Matrix4<f64>>> {
        self.check_q(q)?;
        let mut t = self.base;
        Ok(self
            .links
            .iter()
            .zip(q)
            .map(|(link, &qi)| {
                t *= self.link_matrix(link, qi);
                t
            })
            .collect())
    }

    /// The geometric Jacobian in the world frame at `q`, 6 × dof, row-major (rows vx, vy, vz,
    /// ωx, ωy, ωz; column j joint j+1): the toolbox's `jacob0`, for the tool point.
    ///
    /// # Errors
    /// [`Chain::check_q`]'s.
    pub fn jacob0(&self, q: &[f64]) -> Result<Vec<f64>> {
        self.check_q(q)?;
        let mut j = vec![0.0; 6 * self.dof()];
        self.pose_and_jacobian(q, &mut j);
        Ok(j)
    }

    /// The tool pose at `q` and the 6 × dof world Jacobian there (row-major, into `j`), in one
    /// pass over the links.
    pub(crate) fn pose_and_jacobian(&self, q: &[f64], j: &mut [f64]) -> Matrix4<f64> {
        let n = self.dof();
        let mut axes = [(Vector3::zeros(), Vector3::zeros()); crate::MAX_LINKS];
        let mut frame = *self.base();
        for (i, (link, &qi)) in self.links().iter().zip(q).enumerate() {
            let (theta, d) = link.theta_d(qi);
            let a = dh_matrix(self.convention(), link.alpha, link.a, theta, d);
            if self.convention() == DhConvention::Modified {
                frame *= a;
            }
            axes[i] = (
                Vector3::new(frame[(0, 2)], frame[(1, 2)], frame[(2, 2)]),
                Vector3::new(frame[(0, 3)], frame[(1, 3)], frame[(2, 3)]),
            );
            if self.convention() == DhConvention::Standard {
                frame *= a;
            }
        }
        let t = frame * self.tool();
        let pe = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
        for (i, link) in self.links().iter().enumerate() {
            let (z, o) = axes[i];
            let s = link.sign();
            let (v, w) = match link.kind {
                JointKind::Revolute => (z.cross(&(pe - o)) * s, z * s),
                JointKind::Prismatic => (z * s, Vector3::zeros()),
            };
            for r in 0..3 {
                j[r * n + i] = v[r];
                j[(r + 3) * n + i] = w[r];
            }
        }
        t
    }

    /// Yoshikawa's manipulability `√det(J Jᵀ)` of the 6 × dof world Jacobian at `q` (the
    /// toolbox's `manipulability`): for six joints computed as `|det J|`, which equals it and
    /// keeps its last digits near a singularity (where `det(J Jᵀ)`'s rounding shows as ~1e-9);
    /// 0 for a chain of fewer than six joints, whose `J Jᵀ` is singular.
    ///
    /// # Errors
    /// [`Chain::check_q`]'s.
    pub fn manipulability(&self, q: &[f64]) -> Result<f64> {
        let j = self.jacob0(q)?;
        Ok(crate::jacobian::yoshikawa(
            &nalgebra::Matrix6xX::from_row_slice(&j),
        ))
    }

    /// Whether every joint of `q` is within its limits (inclusive).
    pub fn within_limits(&self, q: &[f64]) -> bool {
        q.len() == self.dof()
            && self
                .links
                .iter()
                .zip(q)
                .all(|(l, &v)| (l.qlim[0]..=l.qlim[1]).contains(&v))
    }

    /// Checks that every joint of `q` is within its limits.
    ///
    /// # Errors
    /// [`KinematicsError::OutOfLimits`] for the first joint outside, and [`Chain::check_q`]'s.
    pub fn check_limits(&self, q: &[f64]) -> Result<()> {
        self.check_q(q)?;
        match self
            .links
            .iter()
            .zip(q)
            .position(|(l, &v)| !(l.qlim[0]..=l.qlim[1]).contains(&v))
        {
            Some(j) => Err(KinematicsError::OutOfLimits {
                joint: j + 1,
                value: q[j],
                min: self.links[j].qlim[0],
                max: self.links[j].qlim[1],
                current: None,
            }),
            None => Ok(()),
        }
    }

    /// `q` clamped into the joint limits.
    ///
    /// # Errors
    /// [`Chain::check_q`]'s: clamping never hides a NaN.
    pub fn clamp(&self, q: &[f64]) -> Result<Vec<f64>> {
        self.check_q(q)?;
        #[allow(clippy::manual_clamp)] // no float formatting in the module (see error.rs)
        Ok(self
            .links
            .iter()
            .zip(q)
            .map(|(l, &v)| v.max(l.qlim[0]).min(l.qlim[1]))
            .collect())
    }
}
