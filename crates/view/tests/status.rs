//! "Before it happens": limit tints, contact colours and singularity labels, from the numbers
//! the wasm adapter computes (`common::puma_status`), checked on the display list and through
//! a recording canvas.

mod common;

use common::{camera, puma_limits, puma_pose, puma_status, q_a};
use puma_view::paint::{paint, Canvas2d};
use puma_view::{
    ArmStatus, DisplayList, Layer, LimitLevel, Part, Primitive, Rgba, Scene, SceneOptions,
    SingularityKind,
};

/// The scene of the PUMA560 at `q`, told what `setPose` tells it.
fn scene(q: [f64; 6], options: &SceneOptions) -> DisplayList {
    let options = SceneOptions {
        status: puma_status(q),
        ..options.clone()
    };
    Scene::build(&puma_pose(q), &camera(), &options, &[])
}

fn fills(list: &DisplayList, part: Part) -> Vec<Rgba> {
    list.items
        .iter()
        .filter(|it| it.part == part)
        .filter_map(|it| match &it.primitive {
            Primitive::Polygon { fill, .. } => Some(*fill),
            _ => None,
        })
        .collect()
}

/// What a shaded facet colour reads as: its hue class, whatever the Lambert factor did to it.
#[derive(Debug, PartialEq, Eq)]
enum Hue {
    Red,
    Amber,
    BlueGrey,
    Other,
}

fn hue(c: Rgba) -> Hue {
    let (r, g, b) = (f64::from(c.r), f64::from(c.g), f64::from(c.b));
    if r > 2.0 * g && r > 2.0 * b {
        Hue::Red
    } else if r >= g && g > 1.5 * b {
        Hue::Amber
    } else if b > r && b > g {
        Hue::BlueGrey
    } else {
        Hue::Other
    }
}

/// Every facet of `part` reads as `want` (and there are some).
fn assert_hue(list: &DisplayList, part: Part, want: Hue) {
    let f = fills(list, part);
    assert!(!f.is_empty(), "{part:?} drawn");
    for c in &f {
        assert_eq!(hue(*c), want, "{part:?}: {c}");
    }
}

/// A pose away from the limits, every singularity and every other body.
fn mid() -> [f64; 6] {
    [0.3, -0.9, -1.2, 0.4, 0.9, 0.2]
}

#[test]
fn mid_range_joints_are_not_tinted() {
    let status = puma_status(mid());
    for k in 1..=6 {
        assert_eq!(status.limit_level(k), LimitLevel::Clear, "J{k}");
    }
    let opts = SceneOptions::default();
    let tinted = scene(mid(), &opts);
    let plain = Scene::build(&puma_pose(mid()), &camera(), &opts, &[]);
    // (links 4–6 have no length in Table 1: the wrist is its joints)
    for k in 1..=3 {
        assert_hue(&tinted, Part::Link(k), Hue::BlueGrey);
    }
    for k in 1..=6 {
        assert_eq!(
            fills(&tinted, Part::Joint(k)),
            fills(&plain, Part::Joint(k)),
            "J{k}"
        );
    }
    assert_eq!(tinted.count(Part::Contact(3)), 0);
}

#[test]
fn a_joint_at_its_limit_tints_its_link_and_joint_red_within_ten_percent_amber() {
    let lim = puma_limits();
    // contacts off: a joint at a limit can also drive a link into something (J2 at 45° puts the
    // forearm of this pose in the floor), which is the next test's business
    let opts = SceneOptions {
        show_contacts: false,
        ..SceneOptions::default()
    };
    for k in 1..=6usize {
        for (end, inward) in [(lim[k - 1][0], 1.0), (lim[k - 1][1], -1.0)] {
            let range = lim[k - 1][1] - lim[k - 1][0];
            for (offset, level) in [
                (0.0, LimitLevel::At),
                (-0.02 * range, LimitLevel::At), // outside
                (0.05 * range, LimitLevel::Near),
                (0.099 * range, LimitLevel::Near),
                (0.101 * range, LimitLevel::Clear),
            ] {
                let mut q = mid();
                q[k - 1] = end + inward * offset;
                assert_eq!(puma_status(q).limit_level(k), level, "J{k} {offset}");
                let list = scene(q, &opts);
                let plain = Scene::build(&puma_pose(q), &camera(), &opts, &[]);
                // the link (links 4–6 have no length in Table 1: the wrist is its joints)
                if k <= 3 {
                    let want = match level {
                        LimitLevel::At => Hue::Red,
                        LimitLevel::Near => Hue::Amber,
                        LimitLevel::Clear => Hue::BlueGrey,
                    };
                    assert_hue(&list, Part::Link(k as u8), want);
                }
                for other in (1..=3).filter(|&j| j != k) {
                    assert_hue(&list, Part::Link(other as u8), Hue::BlueGrey);
                }
                for other in (1..=6).filter(|&j| j != k) {
                    let joint = Part::Joint(other as u8);
                    assert_eq!(fills(&list, joint), fills(&plain, joint), "J{other}");
                }
                // the joint (orange to begin with) turns red, or towards the amber
                let joint = Part::Joint(k as u8);
                match level {
                    LimitLevel::At => assert_hue(&list, joint, Hue::Red),
                    LimitLevel::Near => {
                        // yellower than the joints' orange: green over red up by a tenth
                        let yellow = |l: &DisplayList| {
                            let f = fills(l, joint);
                            f.iter()
                                .map(|c| f64::from(c.g) / f64::from(c.r))
                                .sum::<f64>()
                                / f.len() as f64
                        };
                        assert!(yellow(&list) > yellow(&plain) + 0.1, "J{k} amber");
                        assert_hue(&list, joint, Hue::Amber);
                    }
                    LimitLevel::Clear => assert_eq!(fills(&list, joint), fills(&plain, joint)),
                }
            }
        }
    }
    // the tint can be turned off
    let mut q = mid();
    q[2] = lim[2][0];
    let off = scene(
        q,
        &SceneOptions {
            show_limit_tint: false,
            ..SceneOptions::default()
        },
    );
    assert_hue(&off, Part::Link(3), Hue::BlueGrey);
}

#[test]
fn the_lower_limits_put_the_forearm_against_the_pedestal_and_qa_is_clear() {
    let lower = puma_limits().map(|l| l[0]);
    let opts = SceneOptions::default();
    let status = puma_status(lower);
    // the forearm (link 3) is within the clearance of the pedestal (19 mm, the core's test)
    assert!(
        status.contacts[0] >= 0.0 && status.contacts[0] < 0.03,
        "{:?}",
        status.contacts
    );
    assert_eq!(status.contacts[0], status.contacts[3]);
    let list = scene(lower, &opts);
    for body in [0u8, 3] {
        assert!(list.count(Part::Contact(body)) > 0, "body {body} outlined");
        for it in list.parts(|p| p == Part::Contact(body)) {
            let Primitive::Polygon { fill, stroke, .. } = &it.primitive else {
                panic!("an outline is a polygon")
            };
            assert_eq!(fill.a, 0, "outlines are not filled");
            assert_eq!(stroke.unwrap().color, opts.palette.contact_near_outline);
            assert_eq!(it.layer, Layer::Scene);
        }
    }
    // the pedestal blushes; nothing else is outlined
    let plain = Scene::build(&puma_pose(lower), &camera(), &opts, &[]);
    assert_ne!(fills(&list, Part::Pedestal), fills(&plain, Part::Pedestal));
    for body in [1u8, 2, 4, 5, 6] {
        assert_eq!(list.count(Part::Contact(body)), 0, "body {body}");
    }

    let list = scene(q_a(), &opts);
    assert!(puma_status(q_a()).contacts.iter().all(|d| d.is_infinite()));
    assert!(list
        .items
        .iter()
        .all(|it| !matches!(it.part, Part::Contact(_))));
    assert_eq!(
        fills(&list, Part::Pedestal),
        fills(
            &Scene::build(&puma_pose(q_a()), &camera(), &opts, &[]),
            Part::Pedestal
        )
    );
}

fn deg(q: [f64; 6]) -> [f64; 6] {
    q.map(f64::to_radians)
}

/// Every outline of body `body` is stroked in `color`, and drawn after (over) `part`'s facets.
fn assert_outlined(list: &DisplayList, body: u8, part: Part, color: Rgba) {
    let outlines: Vec<_> = list.parts(|p| p == Part::Contact(body)).collect();
    assert!(!outlines.is_empty(), "body {body} outlined");
    for it in &outlines {
        let Primitive::Polygon { stroke, .. } = &it.primitive else {
            panic!("an outline is a polygon")
        };
        assert_eq!(stroke.unwrap().color, color);
    }
    let last_facet = list.items.iter().rposition(|it| it.part == part).unwrap();
    let last_outline = list
        .items
        .iter()
        .rposition(|it| it.part == Part::Contact(body))
        .unwrap();
    assert!(
        last_outline > last_facet,
        "body {body}'s outline over its facets"
    );
}

#[test]
fn bodies_in_contact_are_red_and_outlined() {
    let opts = SceneOptions::default();
    let red = opts.palette.contact_outline;
    // inside the limits: the wrist bent down into the pedestal (joint 5's hub, 30 mm deep)
    let q = deg([-150.0, 30.0, 25.0, 0.0, -70.0, 0.0]);
    let status = puma_status(q);
    assert!(
        status.contacts[0] < -0.02 && status.contacts[5] < -0.02,
        "{:?}",
        status.contacts
    );
    let list = scene(q, &opts);
    assert_hue(&list, Part::Pedestal, Hue::Red);
    assert_hue(&list, Part::Joint(5), Hue::Red);
    assert_outlined(&list, 0, Part::Pedestal, red);
    assert_outlined(&list, 5, Part::Joint(5), red);
    // the forearm, 19 mm away: near, faintly outlined, and keeping its limit tint (J3 at 25°
    // is within 10 % of its 45° limit) — the outline and the fill tell two things apart
    assert_outlined(&list, 3, Part::Link(3), opts.palette.contact_near_outline);
    assert_hue(&list, Part::Link(3), Hue::Amber);

    // the forearm and wrist down through the floor (the floor itself is not coloured)
    let q = deg([0.0, 45.0, -60.0, 0.0, 0.0, 0.0]);
    let list = scene(q, &opts);
    assert_hue(&list, Part::Link(3), Hue::Red);
    assert_outlined(&list, 3, Part::Link(3), red);
    let plain = Scene::build(&puma_pose(q), &camera(), &opts, &[]);
    assert_eq!(fills(&list, Part::Floor), fills(&plain, Part::Floor));

    // the collisions part off: no outline, no red
    let off = scene(
        deg([-150.0, 30.0, 25.0, 0.0, -70.0, 0.0]),
        &SceneOptions {
            show_contacts: false,
            ..SceneOptions::default()
        },
    );
    assert!(off
        .items
        .iter()
        .all(|it| !matches!(it.part, Part::Contact(_))));
    assert_eq!(hue(fills(&off, Part::Pedestal)[0]), Hue::BlueGrey);
}

fn label_texts(list: &DisplayList) -> Vec<(SingularityKind, String)> {
    list.items
        .iter()
        .filter_map(|it| match (&it.part, &it.primitive) {
            (Part::Singularity(k), Primitive::Text { text, .. }) => Some((*k, text.to_string())),
            _ => None,
        })
        .collect()
}

#[test]
fn singularity_labels_show_near_a_singularity_and_follow_the_part_toggle() {
    let opts = SceneOptions::default();
    // qA is wrist-singular (θ5 = 0) and far from the elbow and shoulder ones
    let list = scene(q_a(), &opts);
    assert_eq!(
        label_texts(&list),
        vec![(SingularityKind::Wrist, "wrist 0.0°".to_owned())]
    );
    let ring = list
        .parts(|p| p == Part::Singularity(SingularityKind::Wrist))
        .filter(|it| matches!(it.primitive, Primitive::Circle { .. }))
        .count();
    assert_eq!(ring, 1, "the near joint is ringed");
    assert!(list
        .parts(|p| matches!(p, Part::Singularity(_)))
        .all(|it| it.layer == Layer::Overlay));

    // 10° from the wrist singularity: labelled, not ringed; 20°: no label
    let mut q = q_a();
    q[4] = 10f64.to_radians();
    let list = scene(q, &opts);
    assert_eq!(
        label_texts(&list),
        vec![(SingularityKind::Wrist, "wrist 10.0°".to_owned())]
    );
    assert!(!list
        .items
        .iter()
        .any(|it| matches!(it.part, Part::Singularity(_))
            && matches!(it.primitive, Primitive::Circle { .. })));
    q[4] = 20f64.to_radians();
    assert!(label_texts(&scene(q, &opts)).is_empty());

    // the ready pose, arm up: the forearm in line with the upper arm (2.7° off stretched, for
    // a3) and the wrist centre 20 mm from the waist axis's plane; θ5 = 0.5 rad keeps the wrist out
    let ready = [0.0, -90f64.to_radians(), -90f64.to_radians(), 0.0, 0.5, 0.0];
    let texts = label_texts(&scene(ready, &opts));
    assert_eq!(texts.len(), 2, "{texts:?}");
    assert!(
        texts.contains(&(SingularityKind::Elbow, "elbow 2.7°".to_owned())),
        "{texts:?}"
    );
    assert!(
        texts.contains(&(SingularityKind::Shoulder, "shoulder 20 mm".to_owned())),
        "{texts:?}"
    );
    // two labels never overlap
    let plates: Vec<_> = scene(ready, &opts)
        .items
        .into_iter()
        .filter(|it| matches!(it.part, Part::Singularity(_)))
        .filter_map(|it| match it.primitive {
            Primitive::Polygon { points, .. } => Some(points),
            _ => None,
        })
        .collect();
    assert_eq!(plates.len(), 2);
    let (a, b) = (&plates[0], &plates[1]);
    let apart = a[2].x <= b[0].x || b[2].x <= a[0].x || a[2].y <= b[0].y || b[2].y <= a[0].y;
    assert!(apart, "{a:?} {b:?}");

    // the page's words
    let zh = SceneOptions {
        singularity_names: ["腕部".into(), "肘部".into(), "肩部".into()],
        ..SceneOptions::default()
    };
    assert_eq!(label_texts(&scene(q_a(), &zh))[0].1, "腕部 0.0°");

    // the part toggle
    let hidden = SceneOptions {
        show_singularities: false,
        ..SceneOptions::default()
    };
    let list = scene(q_a(), &hidden);
    assert!(list
        .items
        .iter()
        .all(|it| !matches!(it.part, Part::Singularity(_))));
    // nothing known, nothing drawn
    let none = Scene::build(&puma_pose(q_a()), &camera(), &opts, &[]);
    assert!(none
        .items
        .iter()
        .all(|it| !matches!(it.part, Part::Singularity(_))));
    assert_eq!(opts.status, ArmStatus::default());
}

#[derive(Default)]
struct Texts(Vec<String>);

impl Canvas2d for Texts {
    fn reset(&mut self) {}
    fn clear(&mut self, _: f64, _: f64) {}
    fn fill_all(&mut self, _: f64, _: f64) {}
    fn set_fill_style(&mut self, _: Rgba) {}
    fn set_stroke_style(&mut self, _: Rgba) {}
    fn set_line_width(&mut self, _: f64) {}
    fn set_font(&mut self, _: &str) {}
    fn begin_path(&mut self) {}
    fn move_to(&mut self, _: f64, _: f64) {}
    fn line_to(&mut self, _: f64, _: f64) {}
    fn close_path(&mut self) {}
    fn circle(&mut self, _: f64, _: f64, _: f64) {}
    fn fill(&mut self) {}
    fn stroke(&mut self) {}
    fn fill_text(&mut self, text: &str, x: f64, y: f64) {
        assert!(x.is_finite() && y.is_finite());
        self.0.push(text.to_owned());
    }
}

#[test]
fn the_painted_frame_carries_the_labels() {
    let mut canvas = Texts::default();
    paint(&mut canvas, &scene(q_a(), &SceneOptions::default()));
    assert!(canvas.0.iter().any(|t| t == "wrist 0.0°"), "{:?}", canvas.0);
    let mut canvas = Texts::default();
    let hidden = SceneOptions {
        show_singularities: false,
        ..SceneOptions::default()
    };
    paint(&mut canvas, &scene(q_a(), &hidden));
    assert!(!canvas.0.iter().any(|t| t.starts_with("wrist")));
}
