//! `plate_sculpt._native`: the Python package's compiled half. A thin
//! shell over the library's `report` module, which the command line calls
//! too: Python's arguments become a `DeformRequest`, its answer the stats
//! (the same keys and values as `deform --stats -`) and numpy arrays.
//! Every refusal is a `ValueError` with the command line's one-line
//! message; the solves run with the GIL released.
//!
//! The Python side (`plate_sculpt/__init__.py`) holds the docstrings users
//! read and the classes they get; this file only converts.

mod convert;

use convert::{json_to_py, points, triangles};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use plate_sculpt::report::{DeformRequest, Deformed, ExactField, MeshInput, Stats, StatsRequest};
use plate_sculpt::scene::controls::{Kind, SETTINGS, Setting};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString};
use std::path::PathBuf;

/// The table's settings that `deform` takes as keyword arguments: those
/// the command line has a flag for, by the flag's name.
fn keyword_settings() -> impl Iterator<Item = (&'static str, &'static Setting)> {
    SETTINGS.iter().filter_map(|s| s.flag.map(|flag| (flag, s)))
}

/// A keyword argument's value as the table's rules read it: text for a
/// name, a number as Python writes it (what one would type after the
/// command line's flag, so that a message quotes it alike).
fn setting_value(name: &str, value: &Bound<'_, PyAny>) -> PyResult<String> {
    if value.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(format!(
            "{name}: a bool is neither a number nor a name"
        )));
    }
    if let Ok(text) = value.downcast::<PyString>() {
        return text.extract::<String>();
    }
    if value.is_instance_of::<PyInt>() || value.is_instance_of::<PyFloat>() {
        return value.str()?.extract::<String>();
    }
    // numpy scalars and the like: whatever converts to a float.
    let number: f64 = value
        .extract()
        .map_err(|_| PyTypeError::new_err(format!("{name}: needs a number or a name")))?;
    PyFloat::new(value.py(), number).str()?.extract::<String>()
}

/// Everything `deform` and `solve_exact` take, as the library's request.
#[allow(clippy::too_many_arguments)]
fn request(
    surface: Option<String>,
    boundary: Option<&Bound<'_, PyAny>>,
    vertices: Option<&Bound<'_, PyAny>>,
    faces: Option<&Bound<'_, PyAny>>,
    input: Option<PathBuf>,
    preset: Option<String>,
    resolution: Option<u32>,
    force: Option<&Bound<'_, PyAny>>,
    q: Option<f64>,
    normal_force: Option<f64>,
    solve_vertices: Option<u32>,
    compare: bool,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<DeformRequest> {
    // The command line's conflicts, in its words.
    let conflict = |a: &str, b: &str| {
        Err(PyValueError::new_err(format!(
            "the argument '--{a}' cannot be used with '--{b}'"
        )))
    };
    if preset.is_some() {
        for (given, name) in [
            (surface.is_some(), "surface"),
            (boundary.is_some(), "boundary"),
            (resolution.is_some(), "resolution"),
            (input.is_some() || vertices.is_some(), "input"),
        ] {
            if given {
                return conflict("preset", name);
            }
        }
    }
    if surface.is_some() && (input.is_some() || vertices.is_some()) {
        return conflict("surface", "input");
    }
    if resolution.is_some() && (input.is_some() || vertices.is_some()) {
        return conflict("resolution", "input");
    }
    let mesh = match (input, vertices, faces) {
        (Some(_), Some(_), _) | (Some(_), _, Some(_)) => {
            return Err(PyValueError::new_err(
                "give a mesh as input= (a file) or as vertices= and faces=, not both",
            ));
        }
        (Some(path), None, None) => Some(MeshInput::File(path)),
        (None, Some(v), Some(f)) => Some(MeshInput::Arrays {
            vertices: points("vertices", v)?
                .iter()
                .map(|p| p.to_array())
                .collect(),
            faces: triangles("faces", f)?,
        }),
        (None, Some(_), None) | (None, None, Some(_)) => {
            return Err(PyValueError::new_err(
                "a mesh needs both vertices= (n×3) and faces= (m×3)",
            ));
        }
        (None, None, None) => None,
    };
    let boundary = match boundary {
        Some(b) => points("boundary", b)?,
        None if preset.is_none() => {
            return Err(PyValueError::new_err(
                "the following required arguments were not provided: --boundary <BOUNDARY>",
            ));
        }
        None => Vec::new(),
    };
    let force = force
        .map(|f| {
            let v: Vec<f64> = f
                .extract()
                .map_err(|_| PyValueError::new_err("force: needs three numbers qx, qy, qz"))?;
            <[f64; 3]>::try_from(v.as_slice())
                .map(glam::DVec3::from_array)
                .map_err(|_| PyValueError::new_err("force: needs three numbers qx, qy, qz"))
        })
        .transpose()?;
    let mut given = Vec::new();
    if let Some(settings) = settings {
        for (key, value) in settings.iter() {
            let key: String = key.extract()?;
            let Some((_, setting)) = keyword_settings().find(|(flag, _)| *flag == key) else {
                let known: Vec<&str> = keyword_settings().map(|(flag, _)| flag).collect();
                return Err(PyTypeError::new_err(format!(
                    "got an unexpected keyword argument '{key}' (the settings are {})",
                    known.join(", ")
                )));
            };
            given.push((setting, setting_value(&key, &value)?));
        }
    }
    // The table's order, as the command line applies them.
    given.sort_by_key(|(s, _)| SETTINGS.iter().position(|t| t.key == s.key));
    Ok(DeformRequest {
        preset,
        surface,
        input: mesh,
        resolution,
        boundary,
        force,
        q,
        normal_force,
        settings: given,
        compare,
        solve_vertices,
        // `deform` sets the painted load from its own argument.
        load: Vec::new(),
    })
}

/// What a build hands back to Python, computed without the GIL.
struct Built {
    stats: serde_json::Value,
    deformed: Deformed,
    exact: Option<ExactField>,
}

/// Builds the request with the GIL released; a refusal is a ValueError,
/// a panic (a bug) a RuntimeError rather than a dead interpreter.
fn build(
    py: Python<'_>,
    request: DeformRequest,
    preset: Option<String>,
    input: Option<String>,
    queries: Option<Vec<glam::DVec3>>,
) -> PyResult<Built> {
    let result = py.allow_threads(move || {
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let scene = request.build()?;
            let stats = Stats::of(
                &scene,
                StatsRequest {
                    preset: preset.as_deref(),
                    input: input.as_deref(),
                    compare: request.compare,
                    queries: queries.as_deref(),
                },
            );
            Ok::<_, String>(Built {
                stats: stats.to_value()?,
                deformed: Deformed::of(&scene),
                exact: ExactField::of(&scene),
            })
        }))
    });
    match result {
        Ok(Ok(built)) => Ok(built),
        Ok(Err(message)) => Err(PyValueError::new_err(message)),
        Err(panic) => {
            let what = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Err(PyRuntimeError::new_err(format!(
                "plate-sculpt failed inside (a bug): {what}"
            )))
        }
    }
}

/// An (n, 3) array of rows.
fn rows<'py, T: numpy::Element + Copy>(
    py: Python<'py>,
    rows: &[[T; 3]],
) -> Bound<'py, PyArray2<T>> {
    let flat: Vec<T> = rows.iter().flatten().copied().collect();
    Array2::from_shape_vec((rows.len(), 3), flat)
        .expect("three columns a row")
        .into_pyarray(py)
}

/// deform(...) -> dict: the keyword arguments are `plate_sculpt.deform`'s
/// (which documents them); the dict holds the arrays and the stats.
#[pyfunction]
#[pyo3(signature = (
    surface=None, boundary=None, *, vertices=None, faces=None, input=None, preset=None,
    resolution=None, force=None, q=None, normal_force=None, solve_vertices=None,
    compare=false, exact=false, query=None, load=None, **settings
))]
#[allow(clippy::too_many_arguments)]
fn deform<'py>(
    py: Python<'py>,
    surface: Option<String>,
    boundary: Option<&Bound<'py, PyAny>>,
    vertices: Option<&Bound<'py, PyAny>>,
    faces: Option<&Bound<'py, PyAny>>,
    input: Option<PathBuf>,
    preset: Option<String>,
    resolution: Option<u32>,
    force: Option<&Bound<'py, PyAny>>,
    q: Option<f64>,
    normal_force: Option<f64>,
    solve_vertices: Option<u32>,
    compare: bool,
    exact: bool,
    query: Option<&Bound<'py, PyAny>>,
    load: Option<String>,
    settings: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let queries = query.map(|q| points("query", q)).transpose()?;
    let input_name = input.as_ref().map(|p| p.display().to_string());
    let mut request = request(
        surface,
        boundary,
        vertices,
        faces,
        input,
        preset.clone(),
        resolution,
        force,
        q,
        normal_force,
        solve_vertices,
        compare,
        settings,
    )?;
    // The exact plate's field needs its solve: compare solves it beside
    // any model, and the stats then say so as `--compare` does.
    request.compare |= exact;
    // The painted load comes as the JSON `--load` reads (the Python side
    // writes it from lists and dicts), checked by the same rules.
    if let Some(text) = load {
        request.load = plate_sculpt::report::request::load_from_json(&text)
            .map_err(|e| PyValueError::new_err(format!("load: {e}")))?;
    }
    let built = build(py, request, preset, input_name, queries)?;
    let out = PyDict::new(py);
    out.set_item("vertices", rows(py, &built.deformed.vertices))?;
    out.set_item("displacement", rows(py, &built.deformed.displacement))?;
    out.set_item("faces", rows(py, &built.deformed.faces))?;
    out.set_item("region", PyArray1::from_vec(py, built.deformed.region))?;
    out.set_item("stats", json_to_py(py, &built.stats)?)?;
    if let Some(field) = built.exact.filter(|_| exact) {
        let solved = PyDict::new(py);
        solved.set_item("vertices", rows(py, &field.vertices))?;
        solved.set_item("triangles", rows(py, &field.triangles))?;
        solved.set_item("w", PyArray1::from_vec(py, field.w))?;
        out.set_item("exact", solved)?;
    }
    Ok(out)
}

/// presets() -> list of (id, title): the paper's figures, in the command
/// line's order.
#[pyfunction]
fn presets() -> Vec<(&'static str, &'static str)> {
    plate_sculpt::scene::presets::all()
        .into_iter()
        .map(|p| (p.id, p.title))
        .collect()
}

/// settings() -> list of dict: the settings table's entries `deform`
/// takes as keyword arguments (name, label, default, doc, choices, and a
/// number's slider range).
#[pyfunction]
fn settings(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let list = PyList::empty(py);
    for (name, setting) in keyword_settings() {
        let entry = PyDict::new(py);
        entry.set_item("name", name)?;
        entry.set_item("label", setting.label)?;
        entry.set_item("default", setting.default)?;
        entry.set_item("doc", setting.doc)?;
        entry.set_item("choices", setting.choices().to_vec())?;
        match setting.kind {
            Kind::Number { min, max, step } => {
                entry.set_item("kind", "number")?;
                entry.set_item("range", (min, max, step))?;
            }
            Kind::Choice(_) => entry.set_item("kind", "choice")?,
            Kind::ChoiceOrCount(_, what) => {
                entry.set_item("kind", "choice or count")?;
                entry.set_item("counts", what)?;
            }
        }
        list.append(entry)?;
    }
    Ok(list)
}

/// The module: `deform`, `presets`, `settings`.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(deform, m)?)?;
    m.add_function(wrap_pyfunction!(presets, m)?)?;
    m.add_function(wrap_pyfunction!(settings, m)?)?;
    Ok(())
}
