//! Python values to the request's and back: point arrays, triangle
//! arrays, and the stats' JSON as Python's own dicts and lists.

use glam::DVec3;
use numpy::{AllowTypeChange, PyArrayLike2, PyUntypedArrayMethods};
use pyo3::IntoPyObjectExt;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// An array-like of k points (k × 3 numbers).
pub fn points(name: &str, value: &Bound<'_, PyAny>) -> PyResult<Vec<DVec3>> {
    let wrong = || PyValueError::new_err(format!("{name}: needs k×3 numbers (one x, y, z a row)"));
    let array: PyArrayLike2<'_, f64, AllowTypeChange> = value.extract().map_err(|_| wrong())?;
    if array.shape()[1] != 3 {
        return Err(wrong());
    }
    let view = array.as_array();
    Ok(view
        .rows()
        .into_iter()
        .map(|r| DVec3::new(r[0], r[1], r[2]))
        .collect())
}

/// An array-like of m triangles (m × 3 vertex indices, from 0).
pub fn triangles(name: &str, value: &Bound<'_, PyAny>) -> PyResult<Vec<[u32; 3]>> {
    let wrong = || {
        PyValueError::new_err(format!(
            "{name}: needs m×3 vertex indices (one triangle a row)"
        ))
    };
    let array: PyArrayLike2<'_, i64, AllowTypeChange> = value.extract().map_err(|_| wrong())?;
    if array.shape()[1] != 3 {
        return Err(wrong());
    }
    let view = array.as_array();
    view.rows()
        .into_iter()
        .enumerate()
        .map(|(i, r)| {
            let mut t = [0u32; 3];
            for (slot, &v) in t.iter_mut().zip(r.iter()) {
                *slot = u32::try_from(v).map_err(|_| {
                    PyValueError::new_err(format!(
                        "{name}: triangle {i} has the vertex index {v}, not one of 0 to {}",
                        u32::MAX
                    ))
                })?;
            }
            Ok(t)
        })
        .collect()
}

/// A JSON value as Python's: None, bool, int, float, str, list, dict.
pub fn json_to_py(py: Python<'_>, value: &serde_json::Value) -> PyResult<PyObject> {
    use serde_json::Value;
    Ok(match value {
        Value::Null => py.None(),
        Value::Bool(b) => b.into_py_any(py)?,
        Value::Number(n) => match (n.as_u64(), n.as_i64()) {
            (Some(u), _) => u.into_py_any(py)?,
            (None, Some(i)) => i.into_py_any(py)?,
            _ => n.as_f64().unwrap_or(f64::NAN).into_py_any(py)?,
        },
        Value::String(s) => s.into_py_any(py)?,
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(json_to_py(py, item)?)?;
            }
            list.into_any().unbind()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, json_to_py(py, v)?)?;
            }
            dict.into_any().unbind()
        }
    })
}
