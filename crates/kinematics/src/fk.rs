//! Forward kinematics, paper equations (1)–(3).

use nalgebra::{ArrayStorage, Matrix3, Matrix4, Vector3};

use crate::error::{KinematicsError, Result};
use crate::joints::{Joints, PerJoint};
use crate::math::{sin_cos, sin_cos6};
use crate::robot::{DhConvention, Robot, TwistKind, NJOINTS};

/// The twists of Table 1 (Craig's PUMA 560 frames), alpha_0 … alpha_5.
const PUMA_TWISTS: [TwistKind; NJOINTS] = [
    TwistKind::Zero,
    TwistKind::MinusQuarter,
    TwistKind::Zero,
    TwistKind::MinusQuarter,
    TwistKind::PlusQuarter,
    TwistKind::MinusQuarter,
];
use crate::transform::Frame;

/// `u · cu + v · cv` for 3-vectors.
#[inline(always)]
fn comb(u: &[f64; 3], cu: f64, v: &[f64; 3], cv: f64) -> [f64; 3] {
    [
        u[0] * cu + v[0] * cv,
        u[1] * cu + v[1] * cv,
        u[2] * cu + v[2] * cv,
    ]
}

#[inline(always)]
fn neg(u: &[f64; 3]) -> [f64; 3] {
    [-u[0], -u[1], -u[2]]
}

/// The y and z axes after `Rot_x(alpha)` applied to axes `y`, `z`:
/// `(y cos α + z sin α, z cos α − y sin α)`, without arithmetic for the
/// twists PUMA tables are made of (0, ±90°, 180°), which are also exact then.
#[inline(always)]
fn twist(kind: TwistKind, y: &[f64; 3], z: &[f64; 3], ca: f64, sa: f64) -> ([f64; 3], [f64; 3]) {
    match kind {
        TwistKind::Zero => (*y, *z),
        TwistKind::PlusQuarter => (*z, neg(y)),
        TwistKind::MinusQuarter => (neg(z), *y),
        TwistKind::Half => (neg(y), neg(z)),
        TwistKind::General => (comb(y, ca, z, sa), comb(z, ca, y, -sa)),
    }
}

/// The lengths and offsets [`Robot::puma_flange`] reads, fixed-size (the robot's links are a
/// `Vec` of any length): built once for an arm of Table 1's shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PumaFlange {
    offset: [f64; NJOINTS],
    d1: f64,
    /// d2 + d3.
    shoulder_offset: f64,
    a2: f64,
    a3: f64,
    d4: f64,
    d6: f64,
}

impl PumaFlange {
    /// The flange parameters of `robot`'s links when they are Table 1's shape.
    pub(crate) fn of(robot: &Robot) -> Option<Self> {
        if !robot.is_puma_shape() {
            return None;
        }
        let l = robot.links();
        Some(Self {
            offset: std::array::from_fn(|i| l[i].offset),
            d1: l[0].d,
            shoulder_offset: l[1].d + l[2].d,
            a2: l[2].a,
            a3: l[3].a,
            d4: l[3].d,
            d6: l[5].d,
        })
    }
}

impl Robot {
    /// Appends link `i` (0-based) to `frame`: `frame · A_i`, with `(st, ct, d)`
    /// the sine and cosine of its `theta` and its `d` (see [`crate::Link::theta_d`]).
    ///
    /// Written out on the columns of the rotation (x, y, z axes) rather than
    /// as 4×4 products: a link costs about 36 flops.
    #[inline(always)]
    fn push_link(&self, frame: &Frame, i: usize, (st, ct, d): (f64, f64, f64)) -> Frame {
        let link = &self.links()[i];
        let (ca, sa) = self.twist_trig[i];
        let r = &frame.r.data.0; // columns
        let (r0, r1, r2) = (&r[0], &r[1], &r[2]);
        let (x, y, z, p) = match self.convention() {
            DhConvention::Modified => {
                // Trans_x(a) · Rot_x(alpha): translate along x, mix y and z,
                // then Trans_z(d) · Rot_z(theta): along the new z, mix x and y.
                let (y, z) = twist(self.twist_kind[i], r1, r2, ca, sa);
                let d = comb(r0, link.a, &z, d);
                (comb(r0, ct, &y, st), comb(&y, ct, r0, -st), z, d)
            }
            DhConvention::Standard => {
                // Rot_z(theta) · Trans_z(d) · Trans_x(a) · Rot_x(alpha)
                let x = comb(r0, ct, r1, st);
                let y = comb(r1, ct, r0, -st);
                let d = comb(r2, d, &x, link.a);
                let (y2, z2) = twist(self.twist_kind[i], &y, r2, ca, sa);
                (x, y2, z2, d)
            }
        };
        let p = [frame.p.x + p[0], frame.p.y + p[1], frame.p.z + p[2]];
        Frame {
            r: Matrix3::from_data(ArrayStorage([x, y, z])),
            p: Vector3::new(p[0], p[1], p[2]),
        }
    }

    /// The link transform `A_i` itself as a frame, written out as the
    /// paper's equation (1) (or its standard-DH counterpart), from the sine
    /// and cosine of its `theta` and its `d`.
    #[inline(always)]
    fn link_frame(&self, i: usize, (st, ct, d): (f64, f64, f64)) -> Frame {
        let link = &self.links()[i];
        let (ca, sa) = self.twist_trig[i];
        let (x, y, z, p) = match self.convention() {
            // [[ct, −st, 0, a], [st·ca, ct·ca, −sa, −d·sa], [st·sa, ct·sa, ca, d·ca]]
            DhConvention::Modified => (
                [ct, st * ca, st * sa],
                [-st, ct * ca, ct * sa],
                [0.0, -sa, ca],
                [link.a, -d * sa, d * ca],
            ),
            // [[ct, −st·ca, st·sa, a·ct], [st, ct·ca, −ct·sa, a·st], [0, sa, ca, d]]
            DhConvention::Standard => (
                [ct, st, 0.0],
                [-st * ca, ct * ca, sa],
                [st * sa, -ct * sa, ca],
                [link.a * ct, link.a * st, d],
            ),
        };
        Frame {
            r: Matrix3::from_data(ArrayStorage([x, y, z])),
            p: Vector3::new(p[0], p[1], p[2]),
        }
    }

    /// Frames 0T1 … 0Tn relative to frame 0 (no base, no tool).
    #[inline]
    pub(crate) fn link_frames_of(&self, q: &[f64]) -> PerJoint<Frame> {
        let v = self.joint_values(q);
        let mut frames = PerJoint::filled(v.len(), Frame::IDENTITY);
        let mut f = self.link_frame(0, v[0]);
        frames[0] = f;
        for i in 1..v.len() {
            f = self.push_link(&f, i, v[i]);
            frames[i] = f;
        }
        frames
    }

    /// Whether the links are Table 1's shape (modified DH, its twists, the
    /// link lengths that are zero there and d5 = 0): any lengths a2, a3,
    /// offsets d1…d4, d6 and joint offsets, for [`Robot::puma_flange`].
    /// Computed once, in [`Robot::new`] (the `puma_flange` field).
    pub(crate) fn is_puma_shape(&self) -> bool {
        let l = self.links();
        self.dof() == NJOINTS
            && self.plain_revolute
            && self.convention() == DhConvention::Modified
            && self.twist_kind == PUMA_TWISTS
            && l[0].a == 0.0
            && l[1].a == 0.0
            && l[4].a == 0.0
            && l[5].a == 0.0
            && l[4].d == 0.0
    }

    /// `(sines, cosines)` of the six joints' `theta = q + offset`, side by side, for an arm of
    /// Table 1's shape (six plain revolute joints).
    #[inline(always)]
    fn joint_sin_cos(&self, q: &[f64]) -> ([f64; NJOINTS], [f64; NJOINTS]) {
        let l = self.links();
        sin_cos6(&std::array::from_fn(|i| {
            q.get(i).copied().unwrap_or(0.0) + l[i].offset
        }))
    }

    /// `(sin theta, cos theta, d)` of every link at `q` ([`crate::Link::theta_d`]); the six
    /// sines and cosines of a plain six-revolute arm side by side.
    #[inline(always)]
    fn joint_values(&self, q: &[f64]) -> PerJoint<(f64, f64, f64)> {
        let l = self.links();
        if self.plain_revolute && l.len() == NJOINTS {
            let (s, c) = self.joint_sin_cos(q);
            return PerJoint::from_fn(NJOINTS, |i| (s[i], c[i], l[i].d));
        }
        // (`get`: a caller's vector of another length gives some pose, never a panic)
        PerJoint::from_fn(l.len(), |i| {
            let (theta, d) = l[i].theta_d(q.get(i).copied().unwrap_or(0.0));
            let (s, c) = sin_cos(theta);
            (s, c, d)
        })
    }

    /// 0T6 of an arm of Table 1's shape in closed form (Craig's PUMA 560,
    /// with d2 + d3 the shoulder offset): R03 from θ1 and θ2 + θ3, the wrist
    /// R36 = Rx(−90°)Rz(θ4) · Rx(90°)Rz(θ5) · Rx(−90°)Rz(θ6), and the wrist
    /// centre; about half the arithmetic of five general link updates. `q` is six values; the
    /// lengths are the robot's `PumaFlange`, fixed-size so that nothing is bounds-checked.
    #[inline(always)]
    fn puma_flange(f: &PumaFlange, q: &[f64; NJOINTS]) -> Frame {
        let (s, c) = sin_cos6(&std::array::from_fn(|i| q[i] + f.offset[i]));
        let (s1, c1) = (s[0], c[0]);
        let (s2, c2) = (s[1], c[1]);
        let (c23, s23) = (c2 * c[2] - s2 * s[2], s2 * c[2] + c2 * s[2]);
        let (s4, c4, s5, c5, s6, c6) = (s[3], c[3], s[4], c[4], s[5], c[5]);
        // R36 by rows.
        let (c4c5, s4c5) = (c4 * c5, s4 * c5);
        let w0 = [c4c5 * c6 - s4 * s6, -c4c5 * s6 - s4 * c6, -c4 * s5];
        let w1 = [s5 * c6, -s5 * s6, c5];
        let w2 = [-s4c5 * c6 - c4 * s6, s4c5 * s6 - c4 * c6, s4 * s5];
        // R03's rows are c1·v3 − s1·e2, s1·v3 + c1·e2 and u3, with
        // v3 = (c23, −s23, 0), u3 = (−s23, −c23, 0): times R36.
        let v: [f64; 3] = std::array::from_fn(|j| c23 * w0[j] - s23 * w1[j]);
        let u: [f64; 3] = std::array::from_fn(|j| -s23 * w0[j] - c23 * w1[j]);
        let row0: [f64; 3] = std::array::from_fn(|j| c1 * v[j] - s1 * w2[j]);
        let row1: [f64; 3] = std::array::from_fn(|j| s1 * v[j] + c1 * w2[j]);
        // The wrist centre, then d6 along z6.
        let reach = f.a2 * c2 + f.a3 * c23 - f.d4 * s23;
        let p = [
            c1 * reach - s1 * f.shoulder_offset + f.d6 * row0[2],
            s1 * reach + c1 * f.shoulder_offset + f.d6 * row1[2],
            f.d1 - f.a2 * s2 - f.a3 * s23 - f.d4 * c23 + f.d6 * u[2],
        ];
        Frame {
            r: Matrix3::from_data(ArrayStorage([
                [row0[0], row1[0], u[0]],
                [row0[1], row1[1], u[1]],
                [row0[2], row1[2], u[2]],
            ])),
            p: Vector3::new(p[0], p[1], p[2]),
        }
    }

    /// 0Tn relative to frame 0, then with base and tool applied, for `q` of the robot's length.
    #[inline]
    pub(crate) fn tool_frame_of(&self, q: &[f64]) -> Frame {
        // (a slice, not `Joints`: the hot path copies nothing)
        if let (Some(flange), Ok(q6)) = (&self.puma_flange, <&[f64; NJOINTS]>::try_from(q)) {
            let f = Self::puma_flange(flange, q6);
            let f = match &self.base_frame {
                Some(base) => base.compose(&f),
                None => f,
            };
            return match &self.tool_frame {
                Some(tool) => f.compose(tool),
                None => f,
            };
        }
        let v = self.joint_values(q);
        let a1 = self.link_frame(0, v[0]);
        let mut f = match &self.base_frame {
            Some(base) => base.compose(&a1),
            None => a1,
        };
        for i in 1..v.len() {
            f = self.push_link(&f, i, v[i]);
        }
        match &self.tool_frame {
            Some(tool) => f.compose(tool),
            None => f,
        }
    }

    /// The tool pose `T = base · A1 A2 A3 A4 A5 A6 · tool` (paper equation 3;
    /// toolbox `fkine`), 4×4 homogeneous, metres. With the default identity
    /// base and tool this is the paper's 0T6.
    ///
    /// # Errors
    /// [`KinematicsError::WrongLength`] unless `q` has six values,
    /// [`KinematicsError::NotFinite`] for NaN or ∞. Limits are not checked:
    /// use [`Robot::check_limits`] for that.
    pub fn fkine(&self, q: &[f64]) -> Result<Matrix4<f64>> {
        self.chain().check_q(q)?;
        Ok(self.tool_frame_of(q).to_matrix())
    }

    /// The tool pose for an already validated joint vector.
    #[inline]
    pub fn fkine_joints(&self, q: &Joints) -> Matrix4<f64> {
        self.tool_frame_of(q).to_matrix()
    }

    /// Every link frame `base · 0Ti`, i = 1…n (paper equation 2; toolbox
    /// `fkine_all` without the base frame itself). The tool transform is not
    /// applied: the last element is the flange frame n. The page draws the arm from
    /// these.
    ///
    /// # Errors
    /// As [`Robot::fkine`].
    pub fn fkine_all(&self, q: &[f64]) -> Result<Vec<Matrix4<f64>>> {
        let q = self.joints(q)?;
        let frames = self.link_frames_of(&q);
        Ok(match &self.base_frame {
            Some(base) => frames.iter().map(|f| base.compose(f).to_matrix()).collect(),
            None => frames.iter().map(|f| f.to_matrix()).collect(),
        })
    }

    /// The link frames `0Ti`, i = 1…n, relative to frame 0: as
    /// [`Robot::fkine_all`] without the base transform (the 3D view applies
    /// the base itself).
    ///
    /// # Errors
    /// As [`Robot::fkine`].
    pub fn link_frames(&self, q: &[f64]) -> Result<Vec<Matrix4<f64>>> {
        let q = self.joints(q)?;
        Ok(self
            .link_frames_of(&q)
            .iter()
            .map(|f| f.to_matrix())
            .collect())
    }

    /// The single link transform `A_i(q_i)` of joint `i` (1-based), paper
    /// equation (1) in modified DH: `Trans_x(a_{i-1}) Rot_x(alpha_{i-1})
    /// Trans_z(d_i) Rot_z(theta_i)`, with `(theta_i, d_i)` from `q_i` as
    /// [`crate::Link::theta_d`] gives them.
    ///
    /// # Errors
    /// [`KinematicsError::BadJointIndex`] unless `1 ≤ i ≤ dof`,
    /// [`KinematicsError::NotFinite`] for a NaN or infinite `q_i`.
    pub fn link_transform(&self, i: usize, q_i: f64) -> Result<Matrix4<f64>> {
        if !(1..=self.dof()).contains(&i) {
            return Err(KinematicsError::BadJointIndex {
                index: i,
                dof: self.dof(),
            });
        }
        crate::error::check_finite("joint angle", &[q_i])?;
        let (theta, d) = self.links()[i - 1].theta_d(q_i);
        let (s, c) = sin_cos(theta);
        Ok(self.link_frame(i - 1, (s, c, d)).to_matrix())
    }

    /// Tool positions (m) for many joint vectors, e.g. a trajectory's tip path.
    ///
    /// # Errors
    /// As [`Robot::fkine`], for the first bad joint vector.
    pub fn tip_positions(&self, qs: &[Joints]) -> Result<Vec<Vector3<f64>>> {
        qs.iter()
            .map(|q| Ok(self.tool_frame_of(&self.joints(q)?).p))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::RobotModel;

    /// Table 1's shape with other lengths, offsets along the axes (d1, d3,
    /// d6 too), joint offsets, a base and a tool: the closed form agrees
    /// with the product of the link transforms, and an arm that is not of
    /// the shape (one twist changed) still takes the general chain.
    #[test]
    fn closed_form_is_the_product_of_the_links() {
        let mut state = 0x0123_4567_u64;
        let mut uniform = |lo: f64, hi: f64| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            lo + (hi - lo) * ((state >> 11) as f64 / (1u64 << 53) as f64)
        };
        for round in 0..200 {
            let mut model: RobotModel = Robot::puma560().model();
            for (i, link) in model.links.iter_mut().enumerate() {
                link.offset = uniform(-3.0, 3.0);
                if i != 4 {
                    link.d = uniform(-0.5, 0.5);
                }
                if i == 2 || i == 3 {
                    link.a = uniform(-0.6, 0.6);
                }
            }
            if round % 2 == 1 {
                let (s, c) = uniform(-3.0, 3.0).sin_cos();
                model.base = [
                    [c, -s, 0.0, 0.1],
                    [s, c, 0.0, -0.2],
                    [0.0, 0.0, 1.0, 0.3],
                    [0.0, 0.0, 0.0, 1.0],
                ];
                model.tool = [
                    [1.0, 0.0, 0.0, 0.0],
                    [0.0, c, -s, 0.05],
                    [0.0, s, c, 0.1],
                    [0.0, 0.0, 0.0, 1.0],
                ];
            }
            if round % 4 == 3 {
                model.links[3].alpha = 0.3; // no longer Table 1's shape
            }
            let robot = Robot::new(model).unwrap();
            assert_eq!(robot.puma_flange.is_some(), round % 4 != 3);
            let q: [f64; 6] = std::array::from_fn(|_| uniform(-4.0, 4.0));
            let mut t = *robot.base();
            for (i, qi) in q.iter().enumerate() {
                t *= robot.link_transform(i + 1, *qi).unwrap();
            }
            t *= robot.tool();
            let diff = (robot.fkine(&q).unwrap() - t).abs().max();
            assert!(diff < 1e-14, "round {round}: {diff:e}");
            let all = robot.fkine_all(&q).unwrap();
            let flange = (robot.fkine(&q).unwrap() * robot.tool().try_inverse().unwrap() - all[5])
                .abs()
                .max();
            assert!(
                flange < 1e-14,
                "round {round}: fkine_all's frame 6 off by {flange:e}"
            );
        }
    }
}
