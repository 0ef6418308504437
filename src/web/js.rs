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
// generated from src/scene/controls.rs: readouts (regenerate: PLATE_SCULPT_REGENERATE=1 cargo test --test suite generated)
/** The readouts; `m` is signed along the force's direction. */
export interface Readouts {
  /** Flexural rigidity D = E h³ / (12 (1 − μ²)). */
  D: number;
  /** The amplitude m = q / (64 D), signed along the force's direction. */
  m: number;
  /** Where the region's centre O moves: m as a vector. */
  amplitude: [number, number, number];
  /** The largest displacement of any vertex. */
  max: number;
  /** Vertices strictly inside the region (0 while the boundary is open). */
  region: number;
  /** Whether the boundary is closed. */
  closed: boolean;
  /** The region's centre O, once closed. */
  centre: [number, number, number] | null;
  /** What is allowed but worth saying (a non-physical μ). */
  warnings: string[];
  /** Boundary points placed. */
  points: number;
  /** Applied deformations that can be undone. */
  undo: number;
  /** Undone deformations that can be redone. */
  redo: number;
  /** The units lengths are in, in words. */
  units: string;
  /** The model asked for. */
  model: 'paper' | 'size-aware' | 'exact' | 'large';
  /** The model the displacement shows (the paper's while the asked one is solved). */
  shown: 'paper' | 'size-aware' | 'exact' | 'large';
  /** The drawn region's disk map, once closed. */
  map: 'radial' | 'harmonic' | null;
  /** Vertices in each region: the drawn one, then its mirror image. */
  regions: number[];
  /** Whether a solve the model or the views need is running. */
  solving: boolean;
  /** The paper's largest displacement. */
  paper: number;
  /** The size-aware estimate m R⁴, signed along the force. */
  estimate: number | null;
  /** Why the estimate is poor here (a region that is not convex). */
  estimateNote: string | null;
  /** The exact plate's largest displacement, signed along the force. */
  exact: number | null;
  /** The exact plate's displacement at O. */
  exactCentre: number | null;
  /** The paper's largest displacement over the exact one's. */
  ratio: number | null;
  /** The L∞ distance of the two shapes, each over its own maximum. */
  shape: number | null;
  /** Where the exact plate moves most. */
  exactAt: [number, number, number] | null;
  /** Vertices of the exact plate's solve mesh. */
  exactVertices: number | null;
  /** How long the exact solve took. */
  exactSeconds: number | null;
  /** Why a solve failed, if one did. */
  failure: string | null;
  /** The large-deflection plate's largest displacement, signed along the force (the model large, or compared). */
  large: number | null;
  /** The shown model's largest displacement over the thickness h. */
  'w-over-h': number;
  /** Whether the large-deflection plate shown is an earlier solve's, scaled to the new load, while it is solved again. */
  updating: boolean;
  /** The shown plate's largest bending stress 6 |M| / h² (force per area): the large-deflection plate's where it is shown, else the linear plate's, once solved. */
  stress: number | null;
  /** The large-deflection plate's largest principal membrane force N (force per length): what the stretching carries. */
  membrane: number | null;
  /** Why the shown model is outside its theory here (w/h beyond about 0.3 for the paper's formula and the linear plate), with what the large-deflection plate gives; null within it. */
  validity: string | null;
  /** The total load ∫ q (1 + s) dA on the region (force), painted or uniform (q times the area), once the linear plate is solved. */
  load: number | null;
}
// end of generated readouts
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
