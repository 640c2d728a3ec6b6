//! Grab targets for a finger (issue 16 §4): on a 390 × 844 CSS px phone the mouse's hit test
//! left the tool no area at all at qA, qB and qn (its 14 px disc is covered by the axis handles
//! and rings, drawn 20 px across there); a touch press gets targets of at least 44 × 44 CSS px,
//! and a link too small for one (the wrist's, inside the tool's square) is no target of its own.

mod common;

use std::collections::BTreeMap;

use common::{puma_pose, q_a, q_b};
use puma_view::{Grab, Pointer, ViewState, TOUCH_TARGET_PX};

/// The view's canvas on a 390 × 844 CSS px phone: the page's width less its 8 px padding and
/// the 1 px border, by 42 % of the height (style.css, the stacked layout), at DPR 3.
const PHONE: (f64, f64, f64) = (372.0, 352.0, 3.0);
/// qn: away from every singularity (the kinematics' `QN`).
const QN: [f64; 6] = puma_kinematics::presets::QN;
/// Grid step of the area count, CSS px (each sample stands for STEP² px²).
const STEP: usize = 4;

fn phone(q: [f64; 6]) -> ViewState {
    let mut s = ViewState::new(PHONE.0, PHONE.1, PHONE.2);
    s.set_pose(puma_pose(q));
    s
}

/// The area, CSS px², that grabs each target, sampled every STEP px over the drawn arm's box
/// grown by a target's size (nothing outside it is within reach of a finger).
fn areas(s: &ViewState, pointer: Pointer) -> BTreeMap<String, usize> {
    let mut out = BTreeMap::new();
    let b = s.arm_bounds().expect("the arm is drawn");
    let (x0, y0) = (
        (b.x - TOUCH_TARGET_PX).max(0.0),
        (b.y - TOUCH_TARGET_PX).max(0.0),
    );
    let x1 = (b.x + b.width + TOUCH_TARGET_PX).min(PHONE.0);
    let y1 = (b.y + b.height + TOUCH_TARGET_PX).min(PHONE.1);
    for y in (y0 as usize..y1 as usize).step_by(STEP) {
        for x in (x0 as usize..x1 as usize).step_by(STEP) {
            let (cx, cy) = (x as f64 + 0.5 * STEP as f64, y as f64 + 0.5 * STEP as f64);
            if let Some(g) = s.grab_at_with(cx, cy, pointer) {
                *out.entry(format!("{g:?}")).or_insert(0) += STEP * STEP;
            }
        }
    }
    out
}

fn tool_point(s: &ViewState) -> (f64, f64) {
    let o = s.pose().origin(6);
    let (x, y, _) = s.camera().project(&o).expect("in front");
    (x / PHONE.2, y / PHONE.2)
}

#[test]
fn on_a_phone_every_target_a_finger_is_offered_is_44_px_the_tool_and_links_1_to_3_among_them() {
    let min = (TOUCH_TARGET_PX * TOUCH_TARGET_PX) as usize;
    for (name, q) in [("qA", q_a()), ("qB", q_b()), ("qn", QN)] {
        let s = phone(q);
        let mouse = areas(&s, Pointer::Mouse);
        // what a finger had before: the mouse's targets, none for the tool
        assert_eq!(mouse.get("Tool"), None, "{name}: {mouse:?}");
        let touch = areas(&s, Pointer::Touch);
        for target in ["Tool", "Link(1)", "Link(2)", "Link(3)"] {
            let a = touch.get(target).copied().unwrap_or(0);
            assert!(a >= min, "{name}: {target} {a} px² < 44 × 44 ({touch:?})");
        }
        // every target a finger is offered is one it can hit: the wrist's links, drawn inside
        // the tool's square here, are the tool's
        for (target, &a) in &touch {
            assert!(a >= min, "{name}: {target} {a} px² < 44 × 44 ({touch:?})");
        }
        assert!(
            !touch.contains_key("Link(4)") && !touch.contains_key("Link(5)"),
            "{name}: {touch:?}"
        );
        // the whole 44 × 44 square around the tool point is the tool's
        let (ox, oy) = tool_point(&s);
        let h = 0.5 * TOUCH_TARGET_PX;
        for k in 0..=8 {
            for j in 0..=8 {
                let (x, y) = (ox - h + k as f64 * h / 4.0, oy - h + j as f64 * h / 4.0);
                assert_eq!(
                    s.grab_at_with(x, y, Pointer::Touch),
                    Some(Grab::Tool),
                    "{name} {x} {y}"
                );
            }
        }
        // far from the arm a finger orbits, as a mouse does
        assert_eq!(s.grab_at_with(2.0, 2.0, Pointer::Touch), None);
        assert_eq!(s.grab_at_with(f64::NAN, 2.0, Pointer::Touch), None);
    }
}

#[test]
fn a_mouse_grabs_as_before_and_a_big_tool_frame_keeps_its_handles_for_a_finger() {
    // a desktop view: the rings are drawn large, so a finger on a ring turns the tool
    let mut s = ViewState::new(800.0, 600.0, 1.0);
    s.set_pose(puma_pose([0.35, -0.7, -0.7, 0.2, 0.5, 0.3]));
    s.zoom(3.0);
    let m = s.pose().world(6);
    let o = s.pose().origin(6);
    let axis = |c: usize| nalgebra::Vector3::new(m[(0, c)], m[(1, c)], m[(2, c)]);
    let len = s.options().triad_length;
    // the tip of each axis handle, outside the tool's square
    let mut seen = 0;
    for c in 0..3 {
        let (x, y, _) = s.camera().project(&(o + axis(c) * len)).unwrap();
        let (ox, oy, _) = s.camera().project(&o).unwrap();
        if (x - ox).abs() > 0.5 * TOUCH_TARGET_PX || (y - oy).abs() > 0.5 * TOUCH_TARGET_PX {
            let g = s.grab_at_with(x, y, Pointer::Touch);
            assert!(
                matches!(g, Some(Grab::Axis(_) | Grab::Ring(_))),
                "axis {c}: {g:?}"
            );
            seen += 1;
        }
    }
    assert!(seen >= 2, "handles outside the tool's square");
    assert_eq!(
        s.grab_at(3.0, 3.0),
        s.grab_at_with(3.0, 3.0, Pointer::Mouse)
    );
}
