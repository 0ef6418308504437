//! Plain JavaScript values built from the session's, and the TypeScript
//! declarations of their shapes.

use crate::scene::Value;
use crate::scene::teaching::{self, MappingView, Profile};
use glam::{DVec2, DVec3};
use js_sys::{Array, Float64Array, Object, Reflect};
use wasm_bindgen::JsValue;
use wasm_bindgen::prelude::wasm_bindgen;

#[wasm_bindgen(typescript_custom_section)]
const SHAPES: &'static str = r#"
/** The readouts; `m` is signed along the force's direction. */
export interface Readouts {
  D: number; m: number; amplitude: [number, number, number]; max: number;
  region: number; closed: boolean; centre: [number, number, number] | null;
  warnings: string[]; points: number; undo: number; redo: number; units: string;
  model: 'paper' | 'size-aware' | 'exact'; shown: 'paper' | 'size-aware' | 'exact';
  map: 'radial' | 'harmonic' | null; regions: number[]; solving: boolean;
  paper: number; estimate: number | null; estimateNote: string | null;
  exact: number | null; exactCentre: number | null; ratio: number | null; shape: number | null;
  exactAt: [number, number, number] | null; exactVertices: number | null; exactSeconds: number | null;
  failure: string | null;
}
/** The plate parameters as the sliders show them. */
export interface Plate { E: number; nu: number; h: number; q: number; axis: 'x' | 'y' | 'z' | 'normal'; }
/** The mapping inset's data; points are [s, t] in the chart or [u, v] in the disk. */
export interface MappingView {
  boundary: [number, number][]; centre: [number, number];
  marks: { label: string; chart: [number, number]; disk: [number, number] }[];
  rays: { chart: [number, number]; disk: [number, number] }[];
  contours: [number, number][][]; contourValues: number[]; contourLevels: number[];
  rayCurves: [number, number][][]; creases: [number, number][]; map: 'radial' | 'harmonic';
  diskProfile: number[];
}
/** The deflection profile through O: the displacement is weight × m. */
export interface Profile { distance: Float64Array; weight: Float64Array; exact: Float64Array | null; centre: number; }
"#;

/// A plain object with these properties.
pub fn object(entries: &[(&str, JsValue)]) -> Object {
    let out = Object::new();
    for (key, value) in entries {
        // Setting a property on a plain object cannot fail.
        let _ = Reflect::set(&out, &JsValue::from_str(key), value);
    }
    out
}

/// `[a, b, …]` of numbers.
pub fn numbers(values: &[f64]) -> Array {
    values.iter().map(|&v| JsValue::from_f64(v)).collect()
}

/// `[s, …]` of strings.
pub fn strings<'a>(values: impl IntoIterator<Item = &'a str>) -> Array {
    values.into_iter().map(JsValue::from_str).collect()
}

fn vector(v: DVec3) -> JsValue {
    numbers(&v.to_array()).into()
}

fn pair(v: DVec2) -> JsValue {
    numbers(&v.to_array()).into()
}

fn pairs(points: &[DVec2]) -> JsValue {
    points.iter().map(|p| pair(*p)).collect::<Array>().into()
}

/// One readout's value as JavaScript shows it.
fn value(v: &Value) -> JsValue {
    match v {
        Value::Number(x) => JsValue::from_f64(*x),
        Value::Count(n) => JsValue::from_f64(*n as f64),
        Value::Flag(b) => JsValue::from_bool(*b),
        Value::Vector(v) => vector(*v),
        Value::Point(p) => p.map_or(JsValue::NULL, vector),
        Value::Texts(t) => strings(t.iter().map(String::as_str)).into(),
        Value::Text(t) => JsValue::from_str(t),
        Value::Counts(c) => c
            .iter()
            .map(|&n| JsValue::from_f64(n as f64))
            .collect::<Array>()
            .into(),
        Value::Missing => JsValue::NULL,
    }
}

/// The readouts object, one property per entry.
pub fn readouts(entries: &[(&'static str, Value)]) -> Object {
    let entries: Vec<(&str, JsValue)> = entries.iter().map(|(k, v)| (*k, value(v))).collect();
    object(&entries)
}

/// The mapping inset's data (see [`SHAPES`]'s `MappingView`).
pub fn mapping(view: &MappingView) -> Object {
    let marks: Array = view
        .marks
        .iter()
        .map(|m| {
            JsValue::from(object(&[
                ("label", m.label.to_string().into()),
                ("chart", pair(m.chart)),
                ("disk", pair(m.disk)),
            ]))
        })
        .collect();
    let rays: Array = view
        .rays
        .iter()
        .map(|(chart, disk)| {
            JsValue::from(object(&[("chart", pair(*chart)), ("disk", pair(*disk))]))
        })
        .collect();
    let contours: Array = view.contours.iter().map(|c| pairs(c)).collect();
    object(&[
        ("boundary", pairs(&view.boundary)),
        ("centre", pair(view.centre_chart)),
        ("marks", marks.into()),
        ("rays", rays.into()),
        ("contours", contours.into()),
        ("contourValues", numbers(&teaching::CONTOURS).into()),
        (
            "contourLevels",
            numbers(
                &view
                    .contour_levels
                    .iter()
                    .map(|&l| l as f64)
                    .collect::<Vec<_>>(),
            )
            .into(),
        ),
        (
            "rayCurves",
            view.ray_curves
                .iter()
                .map(|c| pairs(c))
                .collect::<Array>()
                .into(),
        ),
        ("creases", pairs(&view.creases)),
        ("map", view.map.into()),
        ("diskProfile", numbers(&view.disk_profile).into()),
    ])
}

/// The profile: `{ distance: Float64Array, weight: Float64Array, centre }`.
pub fn profile(p: &Profile) -> Object {
    object(&[
        ("distance", Float64Array::from(&p.distance[..]).into()),
        ("weight", Float64Array::from(&p.weight[..]).into()),
        (
            "exact",
            p.exact
                .as_ref()
                .map_or(JsValue::NULL, |e| Float64Array::from(&e[..]).into()),
        ),
        ("centre", p.centre.into()),
    ])
}
