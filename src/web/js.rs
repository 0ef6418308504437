//! Plain JavaScript objects built from core values, for the page.

use crate::presets::Preset;
use crate::scene::Readouts;
use crate::teaching::{self, MappingView, Profile};
use glam::{DVec2, DVec3};
use js_sys::{Array, Float64Array, Object, Reflect};
use wasm_bindgen::JsValue;

/// Sets a property on a plain object (which cannot fail).
pub fn set(object: &Object, key: &str, value: impl Into<JsValue>) {
    let _ = Reflect::set(object, &JsValue::from_str(key), &value.into());
}

/// `[x, y, z]`.
pub fn vector(v: DVec3) -> Array {
    [v.x, v.y, v.z]
        .iter()
        .map(|&c| JsValue::from_f64(c))
        .collect()
}

fn pair(v: DVec2) -> Array {
    [v.x, v.y].iter().map(|&c| JsValue::from_f64(c)).collect()
}

fn pairs(points: &[DVec2]) -> Array {
    points.iter().map(|p| JsValue::from(pair(*p))).collect()
}

/// `{ D, m, amplitude, max, region, closed, centre, warnings }`, with `m`
/// the signed amplitude along the force's direction.
pub fn readouts(r: &Readouts, m: f64) -> Object {
    let out = Object::new();
    set(&out, "D", r.rigidity);
    set(&out, "m", m);
    set(&out, "amplitude", vector(r.amplitude));
    set(&out, "max", r.max_displacement);
    set(&out, "region", r.region_vertices as u32);
    set(&out, "closed", r.centre.is_some());
    set(
        &out,
        "centre",
        r.centre.map_or(JsValue::NULL, |c| vector(c).into()),
    );
    let warnings: Array = r.warnings.iter().map(|w| JsValue::from_str(w)).collect();
    set(&out, "warnings", warnings);
    out
}

/// `{ id, title }`.
pub fn preset(p: &Preset) -> Object {
    let out = Object::new();
    set(&out, "id", p.id);
    set(&out, "title", p.title);
    out
}

/// The mapping inset's data: `{ boundary, centre, marks: [{ label, chart,
/// disk }], rays: [{ chart, disk }], contours, contourValues }`, points as `[s, t]`.
pub fn mapping(view: &MappingView) -> Object {
    let out = Object::new();
    set(&out, "boundary", pairs(&view.boundary));
    set(&out, "centre", pair(view.centre));
    let marks: Array = view
        .marks
        .iter()
        .map(|m| {
            let o = Object::new();
            set(&o, "label", m.label.to_string());
            set(&o, "chart", pair(m.chart));
            set(&o, "disk", pair(m.disk));
            JsValue::from(o)
        })
        .collect();
    set(&out, "marks", marks);
    let rays: Array = view
        .rays
        .iter()
        .map(|(chart, disk)| {
            let o = Object::new();
            set(&o, "chart", pair(*chart));
            set(&o, "disk", pair(*disk));
            JsValue::from(o)
        })
        .collect();
    set(&out, "rays", rays);
    let contours: Array = view
        .contours
        .iter()
        .map(|c| JsValue::from(pairs(c)))
        .collect();
    set(&out, "contours", contours);
    let values: Array = teaching::CONTOURS
        .iter()
        .map(|&v| JsValue::from_f64(v))
        .collect();
    set(&out, "contourValues", values);
    out
}

/// The profile: `{ distance: Float64Array, weight: Float64Array, centre }`.
pub fn profile(p: &Profile) -> Object {
    let out = Object::new();
    set(&out, "distance", Float64Array::from(&p.distance[..]));
    set(&out, "weight", Float64Array::from(&p.weight[..]));
    set(&out, "centre", p.centre);
    out
}
