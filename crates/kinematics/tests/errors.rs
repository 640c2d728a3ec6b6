//! Every error path gives a typed error with a message a student understands.

mod common;
use puma_kinematics::nalgebra::Matrix4;
use puma_kinematics::{
    ctraj, jtraj, time_vector, transform_from_row_major, trapezoidal, KinematicsError as E, Robot,
    Time, UnreachableReason,
};

fn msg(e: &E) -> String {
    e.to_string()
}

both! {
fn wrong_lengths() {
    let robot = Robot::puma560();
    let e = robot.fkine(&[0.0; 5]).unwrap_err();
    assert_eq!(e, E::WrongLength { what: "joint vector q", expected: 6, length: 5 });
    assert_eq!(msg(&e), "joint vector q must have 6 elements, but has 5");
    assert!(matches!(robot.fkine_all(&[0.0; 7]), Err(E::WrongLength { length: 7, .. })));
    assert!(matches!(robot.jacob0(&[]), Err(E::WrongLength { length: 0, .. })));
    assert!(matches!(robot.ikine(&Matrix4::identity(), &[0.0; 3]), Err(E::WrongLength { length: 3, .. })));
    assert!(matches!(transform_from_row_major(&[0.0; 12]), Err(E::WrongLength { expected: 16, length: 12, .. })));
    let e = jtraj(&[0.0; 6], &[0.0; 6], Time::Samples(10), Some(&[0.0; 2]), None).unwrap_err();
    assert!(msg(&e).contains("start velocity qd0 must have 6 elements"), "{e}");
}
}

both! {
fn nan_and_infinity() {
    let robot = Robot::puma560();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let q = [0.0, 0.0, bad, 0.0, 0.0, 0.0];
        let e = robot.fkine(&q).unwrap_err();
        assert!(matches!(e, E::NotFinite { index: 3, .. }), "{e:?}");
        assert!(msg(&e).starts_with("joint vector q element 3 is"), "{e}");
        assert!(robot.jacob0(&q).is_err());
        assert!(robot.manipulability(&q).is_err());
        assert!(robot.singularities(&q).is_err());
        assert!(robot.clamp(&q).is_err(), "clamping must not hide a NaN");
        assert!(robot.link_transform(1, bad).is_err());
        let mut t = robot.fkine(&[0.0; 6]).unwrap();
        t[(1, 3)] = bad;
        assert!(matches!(robot.ikine(&t, &[0.0; 6]), Err(E::NotATransform { .. })));
        assert!(jtraj(&q, &[0.0; 6], Time::Samples(5), None, None).is_err());
        assert!(jtraj(&[0.0; 6], &[0.0; 6], Time::Vector(&[0.0, bad]), None, None).is_err());
    }
}
}

both! {
fn out_of_limits() {
    let robot = Robot::puma560();
    let q = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]; // 57.3° > 45°
    let e = robot.check_limits(&q).unwrap_err();
    assert!(matches!(e, E::OutOfLimits { joint: 3, .. }), "{e:?}");
    assert_eq!(msg(&e), "joint 3 is 57.30° (1.0000 rad), outside its limits -225.00°…45.00°");
    let (clamped, applied) = robot.clamp(&q).unwrap();
    assert_eq!(clamped[2], 45f64.to_radians());
    assert_eq!(applied[2], Some(45f64.to_radians()));
    assert!(applied.iter().enumerate().all(|(i, a)| i == 2 || a.is_none()));
    // Pose B is out of limits under Table 1 as printed (erratum 3).
    let printed = Robot::puma560_as_printed();
    let qb = printed.named("qB").unwrap();
    assert!(matches!(printed.check_limits(&qb), Err(E::OutOfLimits { joint: 3, .. })));
    assert!(Robot::puma560().check_limits(&qb).is_ok());
}
}

both! {
fn limit_margins_are_fractions_of_the_range() {
    let robot = Robot::puma560();
    let lim = robot.qlim();
    let lower = lim.map(|l| l[0]);
    let upper = lim.map(|l| l[1]);
    let middle = lim.map(|l| 0.5 * (l[0] + l[1]));
    assert_eq!(robot.limit_margins(&lower), [0.0; 6]);
    assert_eq!(robot.limit_margins(&upper), [0.0; 6]);
    for m in robot.limit_margins(&middle).iter() {
        assert!((m - 0.5).abs() < 1e-12, "{m}");
    }
    // J3 (−225…45°) at 18°: 27° from the upper limit, a tenth of its 270° range
    let mut q = [0.0; 6];
    q[2] = 18f64.to_radians();
    assert!((robot.limit_margins(&q)[2] - 0.1).abs() < 1e-12);
    // outside, by how many ranges
    q[2] = 72f64.to_radians();
    assert!((robot.limit_margins(&q)[2] + 0.1).abs() < 1e-12);
}
}

both! {
fn unreachable_says_by_how_much() {
    let robot = Robot::puma560();
    let mut t = Matrix4::identity();
    t[(0, 3)] = 1.5;
    let e = robot.ikine(&t, &[0.0; 6]).unwrap_err();
    let E::Unreachable { reason, by } = e.clone() else { panic!("{e:?}") };
    assert_eq!(reason, UnreachableReason::TooFar);
    // The one distance: the wrist centre's outside the workspace (within the
    // joint limits), not the one in the arm's plane past the stretched arm,
    // sqrt(1.5² − 0.1491²) − (a2 + |(a3, d4)|).
    let expected = robot.workspace().unwrap().distance_outside_pose(&t);
    assert_eq!(by, expected);
    let reach = 0.4318 + (0.0203f64.powi(2) + 0.4331f64.powi(2)).sqrt();
    let plane = (1.5f64.powi(2) - 0.1491f64.powi(2)).sqrt() - reach;
    assert!((by - plane).abs() > 1e-3, "by {by}, plane {plane}");
    assert!(msg(&e).contains("farther than the stretched arm reaches; it is"), "{e}");
    assert!(msg(&e).contains("mm outside the workspace"), "{e}");
    // Inside the shoulder-offset cylinder.
    let mut t = Matrix4::identity();
    t[(0, 3)] = 0.05;
    let e = robot.ikine(&t, &[0.0; 6]).unwrap_err();
    assert!(matches!(e, E::Unreachable { reason: UnreachableReason::InsideShoulderOffset, .. }), "{e:?}");
    // Too close: the wrist centre near the shoulder (folded arm).
    let mut t = Matrix4::identity();
    t[(1, 3)] = 0.1491;
    t[(2, 3)] = 0.001;
    let e = robot.ikine(&t, &[0.0; 6]).unwrap_err();
    assert!(matches!(e, E::Unreachable { reason: UnreachableReason::TooClose, .. }), "{e:?}");
    assert!(robot.ikine_nearest(&t, &[0.0; 6]).is_err());
}
}

both! {
fn not_a_transform() {
    let robot = Robot::puma560();
    let mut t = Matrix4::identity();
    t[(0, 0)] = 2.0;
    assert!(msg(&robot.ikine(&t, &[0.0; 6]).unwrap_err()).contains("not orthonormal"));
    let mut t = Matrix4::identity();
    t[(3, 0)] = 1.0;
    assert!(msg(&robot.ikine(&t, &[0.0; 6]).unwrap_err()).contains("last row"));
    let mirror = Matrix4::from_diagonal(&puma_kinematics::nalgebra::Vector4::new(1.0, 1.0, -1.0, 1.0));
    assert!(msg(&robot.ikine(&mirror, &[0.0; 6]).unwrap_err()).contains("reflection"));
    assert!(ctraj(&mirror, &Matrix4::identity(), Time::Samples(3)).is_err());
}
}

both! {
fn bad_model_json() {
    let cases = [
        ("not json", "robot model JSON could not be read"),
        ("{\"name\": \"x\", \"links\": []}", "1 to 12 links, this model has 0"),
        ("{\"name\": \"x\", \"links\": [], \"colour\": 1}", "unknown field"),
    ];
    for (text, expected) in cases {
        let e = Robot::from_json(text).unwrap_err();
        assert!(msg(&e).contains(expected), "{text}: {e}");
    }
    // Limits the wrong way round, and a non-rigid base.
    let mut model = Robot::puma560().model();
    model.links[1].qlim = [1.0, -1.0];
    assert!(msg(&Robot::new(model).unwrap_err()).contains("the joint limits links[1].qlim must satisfy min < max, but are 57.30°…-57.30°"));
    let mut model = Robot::puma560().model();
    model.base[0][0] = 3.0;
    assert!(msg(&Robot::new(model).unwrap_err()).contains("base transform is not rigid"));
    // JSON has no NaN, but a huge number overflows to ∞.
    let mut text = Robot::puma560().to_json();
    text = text.replacen("0.4318", "1e999", 1);
    assert!(Robot::from_json(&text).is_err());
}
}

both! {
fn json_round_trip() {
    for robot in [Robot::puma560(), Robot::puma560_as_printed()] {
        let back = Robot::from_json(&robot.to_json()).unwrap();
        assert_eq!(back, robot);
        let q = [0.1, -0.2, -0.3, 0.4, 0.5, 0.6];
        assert_eq!(back.fkine(&q).unwrap(), robot.fkine(&q).unwrap());
    }
    // Optional fields default: base, tool, offsets, convention, named.
    let minimal = r#"{"name": "m", "links": [
        {"alpha": 0, "a": 0, "d": 0, "qlim": [-1, 1]},
        {"alpha": -1.5707963267948966, "a": 0, "d": 0.1491, "qlim": [-1, 1]},
        {"alpha": 0, "a": 0.4318, "d": 0, "qlim": [-1, 1]},
        {"alpha": -1.5707963267948966, "a": -0.0203, "d": 0.4331, "qlim": [-1, 1]},
        {"alpha": 1.5707963267948966, "a": 0, "d": 0, "qlim": [-1, 1]},
        {"alpha": -1.5707963267948966, "a": 0, "d": 0, "qlim": [-1, 1]}]}"#;
    let robot = Robot::from_json(minimal).unwrap();
    let t = robot.fkine(&[0.0; 6]).unwrap();
    assert!((t[(0, 3)] - 0.4115).abs() < 1e-12 && (t[(2, 3)] + 0.4331).abs() < 1e-12);
}
}

both! {
fn bad_times() {
    let q = [0.0; 6];
    let cases: [(&[f64], &str); 5] = [
        (&[], "at least 2 samples"),
        (&[0.0], "at least 2 samples"),
        (&[0.0, 0.5, 0.4], "sample 3 (0.4 s) is not after the sample before it (0.5 s)"),
        (&[0.0, 0.0], "must increase"),
        (&[-1.0, 0.0], "must not be negative"),
    ];
    for (t, expected) in cases {
        let e = jtraj(&q, &q, Time::Vector(t), None, None).unwrap_err();
        assert!(matches!(e, E::InvalidTime { .. }) && msg(&e).contains(expected), "{t:?}: {e}");
        assert!(trapezoidal(&q, &q, Time::Vector(t)).is_err());
    }
    assert!(jtraj(&q, &q, Time::Samples(1), None, None).is_err());
    for (d, s) in [(2.0, 0.0), (2.0, -0.1), (0.0, 0.1), (f64::NAN, 0.1), (1.0, 2.0), (1e9, 1e-6)] {
        assert!(time_vector(d, s).is_err(), "duration {d}, step {s}");
    }
}
}

both! {
fn unknown_names_and_indices() {
    let robot = Robot::puma560();
    let e = robot.named("qX").unwrap_err();
    assert_eq!(msg(&e), "no pose named \"qX\"; known poses: qA, qB, qz, qr, qs, qn");
    for i in [0, 7] {
        assert!(matches!(robot.link_transform(i, 0.0), Err(E::BadJointIndex { .. })));
    }
    let tb = robot.fkine(&robot.named("qB").unwrap()).unwrap();
    let printed = Robot::puma560_as_printed();
    // ikine_config on a solution outside the limits says which joint.
    let e = printed.ikine_config(&tb, "lun".parse().unwrap(), &[0.0; 6]).unwrap_err();
    assert!(matches!(e, E::OutOfLimits { joint: 3, .. }), "{e:?}");
}
}

both! {
fn render_fills_each_placeholder_kind() {
    use puma_kinematics::{render, Field};
    let fields = [
        ("x", Field::Num(0.1 + 0.2)),
        ("big", Field::Num(1e21)),
        ("tiny", Field::Num(-1.5e-7)),
        ("nan", Field::Num(f64::NAN)),
        ("inf", Field::Num(f64::NEG_INFINITY)),
        ("angle", Field::Num(1.0)),
        ("tie", Field::Num(0.125)),
        ("m", Field::Num(0.01234)),
        ("n", Field::Int(42)),
        ("s", Field::Text("lun".into())),
        ("l", Field::List(vec!["qA".into(), "qB".into()])),
        ("e", Field::List(vec![])),
    ];
    let r = |t: &str| render(t, &fields);
    // Num: shortest round trip as JS String(x).
    assert_eq!(r("{x}|{big}|{tiny}|{nan}|{inf}"), "0.30000000000000004|1e+21|-1.5e-7|NaN|-Infinity");
    // Units: degrees with 2 decimals and °, radians with 4, millimetres with 1.
    assert_eq!(r("{angle:deg}|{angle:rad}|{m:mm}"), "57.30°|1.0000|12.3");
    assert_eq!(r("{x:deg}"), "17.19°");
    // toFixed rounding: an exact tie goes away from zero; NaN passes through.
    assert_eq!(r("{tie:rad}|{nan:deg}"), "0.1250|NaN°");
    assert_eq!(render("{v:rad}", &[("v", Field::Num(0.00005))]), "0.0001");
    assert_eq!(render("{v:mm}", &[("v", Field::Num(-0.00004))]), "-0.0");
    assert_eq!(render("{v:deg}", &[("v", Field::Num(std::f64::consts::PI))]), "180.00°");
    // Int, Text, List (joined with ", "); units on them are ignored.
    assert_eq!(r("{n} {s} [{l}] [{e}] {n:deg}"), "42 lun [qA, qB] [] 42");
    // Not placeholders: copied as they stand.
    assert_eq!(r("{missing} {x:km} {1x} { n} {n"), "{missing} {x:km} {1x} { n} {n");
    assert_eq!(r("{{n}}"), "{42}");
    assert_eq!(r("no fields"), "no fields");
}
}

both! {
fn every_template_names_only_fields_it_has() {
    use puma_kinematics::placeholders;
    // One value of every variant and every problem, reason and singularity code: the core's
    // own list (the schema's one definition).
    let all = E::examples();
    let mut kinds: Vec<&str> = all.iter().map(|e| e.kind()).collect();
    kinds.sort_unstable();
    kinds.dedup();
    assert_eq!(kinds.len(), E::KINDS, "one of each variant: {kinds:?}");
    for e in &all {
        let fields = e.fields();
        let names: Vec<&str> = fields.iter().map(|(n, _)| *n).collect();
        for p in placeholders(e.template()) {
            assert!(names.contains(&p), "{}: template names {p}, fields are {names:?}", e.kind());
        }
        // camelCase names, no duplicates.
        for (i, n) in names.iter().enumerate() {
            assert!(n.chars().next().unwrap().is_ascii_lowercase() && n.chars().all(|c| c.is_ascii_alphanumeric()), "{n}");
            assert!(!names[..i].contains(n), "{}: {n} twice", e.kind());
        }
        // Every placeholder is filled: no braces are left in the message.
        let text = e.to_string();
        assert!(!text.contains('{') && !text.contains('}'), "{}: {text}", e.kind());
        // The codes are reported as text.
        for key in ["problem", "reason"] {
            if let Some((_, f)) = fields.iter().find(|(n, _)| *n == key) {
                assert!(matches!(f, puma_kinematics::Field::Text(t) if t.chars().next().unwrap().is_ascii_uppercase()));
            }
        }
    }
}
}

both! {
fn kinds_and_fields_of_real_errors() {
    use puma_kinematics::Field;
    let robot = Robot::puma560();
    let e = robot.check_limits(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]).unwrap_err();
    assert_eq!(e.kind(), "OutOfLimits");
    assert_eq!(e.fields()[0], ("joint", Field::Int(3)));
    let e = robot.fkine(&[0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]).unwrap_err();
    assert_eq!(e.kind(), "NotFinite");
    assert_eq!(e.fields()[1], ("index", Field::Int(2)), "1-based");
    let e = robot.named("qX").unwrap_err();
    assert_eq!(e.fields()[1].1, Field::List(vec!["qA", "qB", "qz", "qr", "qs", "qn"].into_iter().map(String::from).collect()));
    let e = "yxz".parse::<puma_kinematics::RpyOrder>().unwrap_err();
    assert_eq!(e.kind(), "BadRpyOrder");
    let mut t = Matrix4::identity();
    t[(3, 1)] = 0.5;
    let e = transform_from_row_major(&puma_kinematics::row_major(&t)).unwrap_err();
    assert_eq!(e, E::NotATransform { problem: puma_kinematics::TransformProblem::BadLastRow, index: 14, value: 0.5, limit: 1e-6 });
    assert_eq!(msg(&e), "not a rigid-body transform: its last row must be [0, 0, 0, 1], but element 14 is 0.5");
}
}

both! {
fn number_formatting_round_trips() {
    use puma_kinematics::{js_number, to_fixed};
    let mut rng = common::Rng::new(21);
    for i in 0..20_000 {
        // Random bit patterns (every exponent) and random plain numbers.
        let x = if i % 2 == 0 {
            f64::from_bits(rng.next_u64())
        } else {
            rng.uniform(-1e4, 1e4)
        };
        if !x.is_finite() {
            continue;
        }
        let s = js_number(x);
        assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
        // JS layout: exponent form outside 1e-6 ≤ |x| < 1e21, with a sign.
        let plain = x == 0.0 || (1e-6..1e21).contains(&x.abs());
        assert_eq!(!s.contains('e'), plain, "{s}");
        if s.contains('e') {
            assert!(s.contains("e+") || s.contains("e-"), "{s}");
        }
        if x.abs() < 1e15 {
            for d in [1, 2, 4] {
                let f = to_fixed(x, d);
                let back: f64 = f.parse().unwrap();
                assert!((back - x).abs() <= 0.5 * 10f64.powi(-(d as i32)) * (1.0 + 1e-12) + x.abs() * 1e-15, "{x} → {f}");
                assert_eq!(f.split_once('.').unwrap().1.len(), d, "{f}");
                assert_eq!(f.starts_with('-'), x < 0.0, "{x} → {f}");
            }
        }
    }
}
}
