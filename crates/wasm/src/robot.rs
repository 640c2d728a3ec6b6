//! The `Robot` class: the core's robot with the toolbox's method names.

use js_sys::{Array, Float64Array};
use puma_kinematics::{self as core, Configuration, Joints};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::convert::{
    array, error, f64s, flat, joints, js_err, matrix4_out, matrix6_out, number, numbers,
    optional_numbers, optional_string, string, transform, IntoJs, JsResult, Len, Obj, MAX_NUMBERS,
};
use crate::traj::{joint_trajectory_obj, time_arg, with_time};

/// The paper's two tables, as `Robot.model` names them.
const PAPER_MODELS: [&str; 2] = ["table1", "table1AsPrinted"];

/// A serial arm of 1 to 12 joints (the paper's PUMA560 by default).
#[wasm_bindgen]
pub struct Robot {
    inner: core::Robot,
    /// The workspace, computed on first use (a few ms).
    workspace: std::cell::OnceCell<Reach>,
}

/// The workspace as the geometry defines it: exact for the PUMA family, sampled for any arm.
pub(crate) enum Reach {
    Exact(core::Workspace),
    Sampled(core::ReachEnvelope),
}

impl Reach {
    /// How far (m) the pose's wrist centre (exact) or tool point (sampled) is outside.
    pub(crate) fn distance_outside_pose(&self, t: &puma_kinematics::nalgebra::Matrix4<f64>) -> f64 {
        match self {
            Reach::Exact(ws) => ws.distance_outside_pose(t),
            Reach::Sampled(env) => env.distance_outside(&t.fixed_view::<3, 1>(0, 3).into_owned()),
        }
    }
}

impl Robot {
    fn of(inner: core::Robot) -> Robot {
        Robot {
            inner,
            workspace: std::cell::OnceCell::new(),
        }
    }

    /// The core robot, for the viewer.
    pub(crate) fn core(&self) -> &core::Robot {
        &self.inner
    }

    /// The joint vector argument `q`: `dof` numbers.
    fn q_arg(&self, value: &JsValue) -> JsResult<Vec<f64>> {
        joints("joint vector q", value, self.inner.dof())
    }

    /// The workspace, computed once: exact where the geometry has one, else sampled.
    pub(crate) fn reach(&self) -> &Reach {
        self.workspace.get_or_init(|| match self.inner.workspace() {
            Ok(ws) => Reach::Exact(ws),
            Err(_) => Reach::Sampled(self.inner.reach_envelope()),
        })
    }
}

fn joints_out(q: &Joints) -> Float64Array {
    f64s(q)
}

/// The IK solutions as plain objects, built in JS from one array of numbers
/// and one string of labels (see `ikSolutions` in js/boundary.js).
fn solutions_out(solutions: &[core::IkSolution]) -> JsValue {
    let dof = solutions.first().map_or(0, |s| s.q.len());
    let mut data = Vec::with_capacity((dof + 1) * solutions.len());
    let mut configs = String::with_capacity(3 * solutions.len());
    for s in solutions {
        data.extend_from_slice(&s.q);
        data.push(f64::from(
            u8::from(s.within_limits) | (u8::from(s.wrist_singular) << 1),
        ));
        // Three letters, or three spaces for a solution without a configuration.
        match s.config {
            Some(c) => configs.push_str(&c.to_string()),
            None => configs.push_str("   "),
        }
    }
    crate::convert::ik_solutions(&data, &configs, dof as u32)
}

#[wasm_bindgen]
impl Robot {
    /// The paper's Table 1 (modified DH) with the joint limits we use
    /// (joint 3 corrected to −225…45°, SPEC erratum 3).
    pub fn puma560() -> Robot {
        Robot::of(core::Robot::puma560())
    }

    /// Table 1 exactly as printed: joint 3 −45…225°, under which pose B is
    /// out of limits.
    #[wasm_bindgen(js_name = puma560AsPrinted)]
    pub fn puma560_as_printed() -> Robot {
        Robot::of(core::Robot::puma560_as_printed())
    }

    /// The names `Robot.model` takes: the paper's two tables (`"table1"`, what `puma560()`
    /// gives, and `"table1AsPrinted"`), then the Robotics Toolbox's 24 DH models
    /// (`"puma560"`, `"stanford"`, `"ur3"`, `"ur5"`, …: `roboticstoolbox.models.DH`).
    #[wasm_bindgen(unchecked_return_type = "string[]")]
    pub fn models() -> Array {
        array(
            PAPER_MODELS
                .iter()
                .copied()
                .chain(core::bundled_models())
                .map(JsValue::from_str),
        )
    }

    /// The model called `name` (one of `Robot.models()`). Throws `UnknownModel` listing them.
    pub fn model(
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> JsResult<Robot> {
        let name = string("model name", &name)?;
        match name.as_str() {
            "table1" => return Ok(Robot::puma560()),
            "table1AsPrinted" => return Ok(Robot::puma560_as_printed()),
            _ => {}
        }
        let text = core::bundled_model_json(&name)
            .ok_or_else(|| js_err(core::unknown_model(&name, &PAPER_MODELS)))?;
        core::Robot::new(crate::model::from_json(text)?)
            .map(Robot::of)
            .js()
    }

    /// The JSON text of the model called `name` (one of `Robot.models()`), the form `fromJson`
    /// reads: what a page lists (its `name`, its links) without building every robot (about
    /// 1 ms each), and the starting point of an edited table. Throws `UnknownModel`.
    #[wasm_bindgen(js_name = modelJson)]
    pub fn model_json(
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> JsResult<String> {
        let name = string("model name", &name)?;
        match name.as_str() {
            "table1" => Robot::puma560().to_json(),
            "table1AsPrinted" => Robot::puma560_as_printed().to_json(),
            _ => core::bundled_model_json(&name)
                .map(str::to_owned)
                .ok_or_else(|| js_err(core::unknown_model(&name, &PAPER_MODELS))),
        }
    }

    /// A robot from JSON text (the form `toJson` writes). Throws on bad JSON
    /// or an invalid model.
    #[wasm_bindgen(js_name = fromJson)]
    pub fn from_json(
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
    ) -> JsResult<Robot> {
        let text = string("robot model JSON", &text)?;
        core::Robot::new(crate::model::from_json(&text)?)
            .map(Robot::of)
            .js()
    }

    /// The model as pretty-printed JSON (the form `fromJson` reads).
    #[wasm_bindgen(js_name = toJson)]
    pub fn to_json(&self) -> JsResult<String> {
        crate::model::to_json(&self.inner.model())
    }

    /// Display name.
    #[wasm_bindgen(getter)]
    pub fn name(&self) -> String {
        self.inner.name().to_owned()
    }

    /// `"modified"` or `"standard"` DH.
    #[wasm_bindgen(getter)]
    pub fn convention(&self) -> String {
        match self.inner.convention() {
            core::DhConvention::Modified => "modified".into(),
            core::DhConvention::Standard => "standard".into(),
        }
    }

    /// The number of joints.
    #[wasm_bindgen(getter)]
    pub fn dof(&self) -> usize {
        self.inner.dof()
    }

    /// `"closedForm"` (the PUMA family's eight labelled solutions) or `"numeric"` (any
    /// other arm): which inverse kinematics `ikine` uses.
    #[wasm_bindgen(getter, js_name = ikSolver)]
    pub fn ik_solver(&self) -> String {
        match self.inner.ik_solver() {
            core::IkSolver::ClosedForm => "closedForm".into(),
            _ => "numeric".into(),
        }
    }

    /// Each joint, joint 1 first: `{name, kind, qlim, unit}`, `name` the model's or `"J1"`…,
    /// `kind` `"revolute"` or `"prismatic"`, `qlim` `[min, max]` in `unit` (`"rad"` or `"m"`).
    #[wasm_bindgen(unchecked_return_type = "JointInfo[]")]
    pub fn joints(&self) -> Array {
        array(self.inner.links().iter().enumerate().map(|(i, l)| {
            let (kind, unit) = match l.kind {
                core::JointKind::Revolute => ("revolute", "rad"),
                core::JointKind::Prismatic => ("prismatic", "m"),
            };
            let name = l.name.clone().unwrap_or_else(|| {
                let mut n = String::from("J");
                n.push_str(&(i + 1).to_string());
                n
            });
            Obj::new()
                .set("name", name)
                .set("kind", kind)
                .set("qlim", array([l.qlim[0].into(), l.qlim[1].into()]))
                .set("unit", unit)
                .build()
        }))
    }

    /// Joint limits: min1, max1, …, minN, maxN (rad, or m for a prismatic joint).
    pub fn qlim(&self) -> Float64Array {
        flat(&self.inner.qlim())
    }

    /// The DH table, one row per joint.
    #[wasm_bindgen(js_name = dhTable, unchecked_return_type = "DhRow[]")]
    pub fn dh_table(&self) -> Array {
        array(self.inner.links().iter().map(crate::model::link_obj))
    }

    /// The joint vector of a named pose (`"qA"`, `"qB"`, `"qz"`, `"qr"`, `"qs"`, `"qn"`).
    pub fn named(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> JsResult<Float64Array> {
        let name = string("pose name", &name)?;
        self.inner.named(&name).map(|q| joints_out(&q)).js()
    }

    /// Every named pose.
    #[wasm_bindgen(js_name = namedPoses, unchecked_return_type = "NamedPose[]")]
    pub fn named_poses(&self) -> Array {
        array(self.inner.named_poses().iter().map(|p| {
            Obj::new()
                .set("name", p.name.as_str())
                .set("description", p.description.as_str())
                .set("q", f64s(&p.q))
                .build()
        }))
    }

    /// Whether every joint of `q` is within its limits (throws for a bad vector).
    #[wasm_bindgen(js_name = withinLimits)]
    pub fn within_limits(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<bool> {
        let q = self.inner.joints(&self.q_arg(&q)?).js()?;
        Ok(self.inner.within_limits(&q))
    }

    /// Throws an `OutOfLimits` error naming the first joint outside its limits.
    #[wasm_bindgen(js_name = checkLimits)]
    pub fn check_limits(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<Float64Array> {
        self.inner
            .check_limits(&self.q_arg(&q)?)
            .map(|q| joints_out(&q))
            .js()
    }

    /// Clamps `q` into the limits and says which limits applied.
    #[wasm_bindgen(unchecked_return_type = "ClampResult")]
    pub fn clamp(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<JsValue> {
        let (q, applied) = self.inner.clamp(&self.q_arg(&q)?).js()?;
        let qlim = self.inner.qlim();
        // [joint (1-based), 1 = max / 0 = min, limit] per clamped joint.
        let mut clamped = Vec::new();
        for (i, a) in applied.iter().enumerate() {
            if let Some(limit) = *a {
                let max = if limit == qlim[i][0] { 0.0 } else { 1.0 };
                clamped.extend_from_slice(&[(i + 1) as f64, max, limit]);
            }
        }
        Ok(crate::convert::clamp_result(&q, &clamped))
    }

    /// Tool pose T = base · A1…An · tool (paper equation 3), 16 numbers row-major.
    pub fn fkine(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<Float64Array> {
        self.inner
            .fkine(&self.q_arg(&q)?)
            .map(|t| matrix4_out(&t))
            .js()
    }

    /// `fkine` into a caller's `Float64Array(16)` instead of a new one, for
    /// hot loops: creating a typed array costs V8 more than the kinematics.
    #[wasm_bindgen(js_name = fkineInto)]
    pub fn fkine_into(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] out: JsValue,
    ) -> JsResult<()> {
        // A view the caller cannot have tampered with (its own `length`
        // redefined, a detached buffer), so copy_from below cannot throw.
        let out = crate::convert::output_f64s("the output array out", &out, 16)?;
        let t = self.inner.fkine(&self.q_arg(&q)?).js()?;
        out.copy_from(&core::row_major(&t));
        Ok(())
    }

    /// Link frames base·0T1 … base·0Tn (paper equation 2), n×16 numbers.
    #[wasm_bindgen(js_name = fkineAll)]
    pub fn fkine_all(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<Float64Array> {
        let frames = self.inner.fkine_all(&self.q_arg(&q)?).js()?;
        let rows: Vec<[f64; 16]> = frames.iter().map(core::row_major).collect();
        Ok(flat(&rows))
    }

    /// Tool poses for many joint vectors (`qs` flattened k×dof, at most 65,536
    /// vectors: 8 MiB of poses) → n×16 numbers.
    #[wasm_bindgen(js_name = fkineMany)]
    pub fn fkine_many(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] qs: JsValue,
    ) -> JsResult<Float64Array> {
        // 16 numbers out a vector: the result within MAX_RESULT_BYTES (65,536 vectors).
        let qs = self.many_joints(&qs, (core::MAX_RESULT_BYTES / (16 * 8)) as u32)?;
        let mut out = Vec::with_capacity(qs.len() * 16);
        for q in &qs {
            out.extend_from_slice(&core::row_major(&self.inner.fkine_joints(q)));
        }
        Ok(f64s(&out))
    }

    /// Tool positions for many joint vectors (`qs` flattened k×dof) → k×3 numbers (m).
    #[wasm_bindgen(js_name = tipPositions)]
    pub fn tip_positions(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] qs: JsValue,
    ) -> JsResult<Float64Array> {
        let qs = self.many_joints(&qs, MAX_NUMBERS / self.inner.dof() as u32)?;
        let tips = self.inner.tip_positions(&qs).js()?;
        let rows: Vec<[f64; 3]> = tips.iter().map(|p| [p.x, p.y, p.z]).collect();
        Ok(flat(&rows))
    }

    /// The link transform A_i(q_i) of joint `i` (1-based), paper equation (1).
    #[wasm_bindgen(js_name = A)]
    pub fn link_transform(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] i: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] qi: JsValue,
    ) -> JsResult<Float64Array> {
        let (i, qi) = (number("joint index i", &i)?, number("joint value qi", &qi)?);
        let dof = self.inner.dof() as f64;
        if !(i.fract() == 0.0 && (1.0..=dof).contains(&i)) {
            return Err(error(
                "BadJointIndex",
                "joint index {index} is out of range: joints are numbered 1 to {dof}",
                &[("index", i.into()), ("dof", dof.into())],
            ));
        }
        self.inner
            .link_transform(i as usize, qi)
            .map(|t| matrix4_out(&t))
            .js()
    }

    /// Every inverse-kinematics solution of the pose `T` (16 numbers), inside
    /// the limits first, then nearest `qref`: plain objects
    /// `{config, withinLimits, wristSingular, q}`.
    #[wasm_bindgen(unchecked_return_type = "IkSolution[]")]
    pub fn ikine(
        &self,
        #[wasm_bindgen(js_name = T, unchecked_param_type = "Numbers")] t: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] qref: JsValue,
    ) -> JsResult<JsValue> {
        let target = transform("pose T", &t)?;
        let qref = joints("reference qref", &qref, self.inner.dof())?;
        let solutions = self.inner.ikine(&target, &qref).js()?;
        Ok(solutions_out(&solutions))
    }

    /// The numeric IK's first solution of the pose `T` (toolbox `ikine_LM`), for any arm:
    /// Levenberg–Marquardt from `q0`, then from 100 spread restarts until one reaches `T` to
    /// 1e-9 inside the limits. A plain `{config: null, withinLimits: true, wristSingular: false,
    /// q}`; throws `NotSolved` when none does.
    #[wasm_bindgen(js_name = ikineLM, unchecked_return_type = "IkSolution")]
    pub fn ikine_lm(
        &self,
        #[wasm_bindgen(js_name = T, unchecked_param_type = "Numbers")] t: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q0: JsValue,
    ) -> JsResult<JsValue> {
        let target = transform("pose T", &t)?;
        let q0 = joints("start q0", &q0, self.inner.dof())?;
        let solution = self.inner.ikine_lm(&target, &q0).js()?;
        let list: js_sys::Array = solutions_out(&[solution]).unchecked_into();
        Ok(list.get(0))
    }

    /// The solution with configuration `config` (toolbox letters, e.g.
    /// `"lun"`, `"rdf"`; missing letters default to l, u, n). Throws when the
    /// pose is unreachable or that solution is outside the limits. `qref`
    /// (default zeros) fixes q4 at the wrist singularity.
    pub fn ikine6s(
        &self,
        #[wasm_bindgen(js_name = T, unchecked_param_type = "Numbers")] t: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "string")] config: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Numbers")] qref: JsValue,
    ) -> JsResult<Float64Array> {
        let target = transform("pose T", &t)?;
        let config = optional_string("configuration", &config)?;
        let config: Configuration = config.as_deref().unwrap_or("lun").parse().js()?;
        let dof = self.inner.dof();
        let qref = optional_numbers("reference qref", &qref, Len::Exactly(dof as u32))?
            .unwrap_or_else(|| vec![0.0; dof]);
        self.inner
            .ikine_config(&target, config, &qref)
            .map(|q| joints_out(&q))
            .js()
    }

    /// The 6×n Jacobian in the base frame (toolbox `jacob0`), 6·n numbers row-major.
    pub fn jacob0(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<Float64Array> {
        self.inner
            .jacob0(&self.q_arg(&q)?)
            .map(|j| matrix6_out(&j))
            .js()
    }

    /// The Jacobian's smallest singular value (m/s per rad/s): for any arm, the distance
    /// from a singularity (0 on one).
    #[wasm_bindgen(js_name = minSingularValue)]
    pub fn min_singular_value(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<f64> {
        self.inner.min_singular_value(&self.q_arg(&q)?).js()
    }

    /// Yoshikawa's manipulability (toolbox `manipulability`).
    pub fn manipulability(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<f64> {
        self.inner.manipulability(&self.q_arg(&q)?).js()
    }

    /// The workspace within the joint limits, as its boundary in a plane through frame 0's z
    /// axis: `{ kind, boundary, loops, j1, offset, frame, samples }`. `boundary` the `(r, z)`
    /// pairs (m) of every closed loop one after the other, the outer one first; `loops` the
    /// number of points in each; `j1` `[min, max]` (rad) the plane's angle about frame 0's z;
    /// `offset` the plane's distance from that axis (m; a plane point `(r, z)` at angle θ is
    /// `Rz(θ)·(r, offset, z)`); `frame` the 16 numbers of the world pose of the frame all that
    /// is in. `kind` is `"exact"` for the PUMA family: the wrist centre's region, worked out
    /// (two loops for Table 1: the outer envelope and the hole about the shoulder; `offset` the
    /// shoulder offset, `frame` the base); `samples` is 0. For any other arm it is `"sampled"`:
    /// the tool point's reach envelope over `samples` joint vectors spread over the limits (one
    /// loop, the farthest and nearest samples from the base's z axis at each height; `offset` 0,
    /// `frame` the base), to the sampling's resolution: 99 % of an arm's poses within 1 % of its
    /// reach.
    #[wasm_bindgen(unchecked_return_type = "Workspace")]
    pub fn workspace(&self) -> JsValue {
        let (kind, loops, [lo, hi], offset, frame, samples) = match self.reach() {
            Reach::Exact(ws) => (
                "exact",
                ws.loops().to_vec(),
                ws.theta1_range(),
                ws.shoulder_offset(),
                ws.frame(),
                0,
            ),
            Reach::Sampled(env) => (
                "sampled",
                vec![env.profile().to_vec()],
                env.azimuth_range(),
                0.0,
                env.frame(),
                env.samples(),
            ),
        };
        let boundary: Vec<f64> = loops.iter().flatten().flatten().copied().collect();
        Obj::new()
            .set("kind", kind)
            .set("boundary", f64s(&boundary))
            .set(
                "loops",
                array(loops.iter().map(|l| JsValue::from_f64(l.len() as f64))),
            )
            .set("j1", array([lo.into(), hi.into()]))
            .set("offset", offset)
            .set("frame", matrix4_out(&frame))
            .set("samples", samples as f64)
            .build()
    }

    /// How far (m) a target is outside the workspace (`workspace()`): positive outside, 0 or
    /// negative (how deep) inside. `p` is 3 numbers, a point, or 16, a tool pose `T`. For the
    /// PUMA family the point is the wrist centre (the tool point too for Table 1 without a
    /// tool) and a pose's wrist centre is checked (its orientation carries the tool offset),
    /// exactly; for any other arm the point is the tool point, checked against the sampled
    /// envelope in its plane (its angle about the base's z is not counted).
    #[wasm_bindgen(js_name = workspaceDistance)]
    pub fn workspace_distance(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] p: JsValue,
    ) -> JsResult<f64> {
        let values = numbers("point or pose", &p, Len::Multiple(1, 16))?;
        match (values.len(), self.reach()) {
            (3, Reach::Exact(ws)) => ws.distance_outside_point(&values).js(),
            (3, Reach::Sampled(env)) => env.distance_outside_point(&values).js(),
            (16, reach) => {
                let t = core::transform_from_row_major(&values).js()?;
                Ok(reach.distance_outside_pose(&t))
            }
            (n, _) => Err(error(
                "WrongLength",
                "{what} must have 3 (a point) or 16 (a pose) elements, but has {length}",
                &[
                    ("what", "point or pose".into()),
                    ("expected", 3.0.into()),
                    ("length", (n as f64).into()),
                ],
            )),
        }
    }

    /// The pairs of bodies (`"floor"`, `"pedestal"`, `"link1"` … `"link6"`,
    /// capsules matching the 3D view's shapes) closer than 3 cm, nearest
    /// first: plain `{a, b, distance}` objects, distance in m, negative when
    /// they overlap.
    #[wasm_bindgen(js_name = selfCollisions, unchecked_return_type = "Contact[]")]
    pub fn self_collisions(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<Array> {
        let contacts = self
            .inner
            .self_collisions(&self.q_arg(&q)?, self.inner.body_sizes())
            .js()?;
        Ok(array(contacts.iter().map(|c| {
            Obj::new()
                .set("a", c.a.name())
                .set("b", c.b.name())
                .set("distance", c.distance)
                .build()
        })))
    }

    /// Distances from the wrist (rad), elbow (rad) and shoulder (m) singularities; `null`
    /// for an arm that is not of the PUMA family (its geometry names none: see
    /// `manipulability` and `minSingularValue`).
    #[wasm_bindgen(unchecked_return_type = "Singularities | null")]
    pub fn singularities(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] q: JsValue,
    ) -> JsResult<JsValue> {
        let Some(s) = self.inner.singularities(&self.q_arg(&q)?).js()? else {
            return Ok(JsValue::NULL);
        };
        let near = u32::from(s.near_wrist())
            | u32::from(s.near_elbow()) << 1
            | u32::from(s.near_shoulder()) << 2;
        Ok(crate::convert::singularities_obj(
            s.wrist, s.elbow, s.shoulder, near,
        ))
    }

    /// Cartesian trajectory from `T0` to `T1` (toolbox `ctraj`) converted to
    /// joint space, keeping the configuration of the first pose's solution
    /// nearest `qref`. The first 100 samples that are unreachable or out of
    /// limits are listed in `problems`, and `moreProblems` counts the rest.
    /// At most 29,959 samples (8 MiB of results).
    #[wasm_bindgen(unchecked_return_type = "CartesianJointPath")]
    pub fn ctraj(
        &self,
        #[wasm_bindgen(js_name = T0, unchecked_param_type = "Numbers")] t0: JsValue,
        #[wasm_bindgen(js_name = T1, unchecked_param_type = "Numbers")] t1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Numbers | number")] t: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Numbers")] qref: JsValue,
    ) -> JsResult<JsValue> {
        let (a, b) = (
            transform("start pose T0", &t0)?,
            transform("end pose T1", &t1)?,
        );
        let dof = self.inner.dof();
        let qref = optional_numbers("reference qref", &qref, Len::Exactly(dof as u32))?
            .unwrap_or_else(|| vec![0.0; dof]);
        let time = time_arg(&t)?;
        let path = with_time(&time, |time| self.inner.ctraj_joint(&a, &b, time, &qref))?;
        let poses: Vec<[f64; 16]> = path
            .trajectory
            .q
            .iter()
            .map(|q| core::row_major(&self.inner.fkine_joints(q)))
            .collect();
        let problems = array(path.problems.iter().map(|p| {
            Obj::new()
                .set("index", p.index as f64)
                .set("t", p.t)
                .set("kind", p.error.kind())
                .set("error", js_err(p.error.clone()))
                .build()
        }));
        Ok(Obj::extend(joint_trajectory_obj(&path.trajectory))
            .set("T", flat(&poses))
            .set(
                "config",
                path.config
                    .map_or(JsValue::NULL, |c| JsValue::from(c.to_string())),
            )
            .set("problems", problems)
            .set("moreProblems", path.more_problems as f64)
            .build())
    }
}

impl Robot {
    /// Reads a flat k×dof list of joint vectors, at most [`MAX_NUMBERS`] numbers
    /// and at most `max_vectors` vectors.
    fn many_joints(&self, value: &JsValue, max_vectors: u32) -> JsResult<Vec<Joints>> {
        let dof = self.inner.dof() as u32;
        let max = (dof * max_vectors).min(MAX_NUMBERS / dof * dof);
        let flat = numbers("joint vectors qs", value, Len::Multiple(dof, max))?;
        let mut qs = Vec::with_capacity(flat.len() / dof as usize);
        for c in flat.chunks_exact(dof as usize) {
            qs.push(self.inner.joints(c).js()?);
        }
        Ok(qs)
    }
}
