//! Accessors: typed elements in a buffer view, including the quantized
//! positions of KHR_mesh_quantization (bytes and shorts, normalized or not)
//! and sparse accessors (a base, or zeros, with some elements replaced).

use super::super::error::Problem;
use super::super::json::Json;
use super::invalid;
use glam::Vec3;

pub(super) const BYTE: usize = 5120;
pub(super) const UNSIGNED_BYTE: usize = 5121;
pub(super) const SHORT: usize = 5122;
pub(super) const UNSIGNED_SHORT: usize = 5123;
pub(super) const UNSIGNED_INT: usize = 5125;
pub(super) const FLOAT: usize = 5126;

/// An accessor's members.
#[derive(Debug, Clone, Copy)]
pub(super) struct Accessor<'a> {
    pub count: usize,
    pub offset: usize,
    /// None: all zeros (only with `sparse`, or the spec's "initialised to
    /// zeros" of an accessor without a view).
    pub view: Option<usize>,
    pub component: Option<usize>,
    pub normalized: bool,
    pub kind: Option<&'a str>,
    pub sparse: Option<&'a Json>,
}

impl<'a> Accessor<'a> {
    /// Accessor `a`'s members from its JSON object.
    pub fn parse(a: usize, accessor: &'a Json) -> Result<Self, Problem> {
        let count = accessor
            .get("count")
            .and_then(Json::as_usize)
            .ok_or_else(|| invalid(format!("accessor {a} has no count")))?;
        // glTF asks for at least one; an empty one placed many times would
        // cost time and add nothing.
        if count == 0 {
            return Err(invalid(format!("accessor {a} has a count of 0")));
        }
        let view =
            match accessor.get("bufferView") {
                Some(v) => Some(v.as_usize().ok_or_else(|| {
                    invalid(format!("accessor {a}'s buffer view is not an index"))
                })?),
                None => None,
            };
        let sparse = accessor.get("sparse");
        if view.is_none() && sparse.is_none() {
            // Draco's accessors have none: their data is in the extension.
            return Err(Problem::Unsupported(format!(
                "accessor {a} has no buffer view (its data is in an extension)"
            )));
        }
        Ok(Accessor {
            count,
            offset: accessor
                .get("byteOffset")
                .and_then(Json::as_usize)
                .unwrap_or(0),
            view,
            component: accessor.get("componentType").and_then(Json::as_usize),
            normalized: accessor.get("normalized") == Some(&Json::Bool(true)),
            kind: accessor.get("type").and_then(Json::as_str),
            sparse,
        })
    }
}

/// The size in bytes of one component of a position: a float, or for
/// KHR_mesh_quantization a byte or a short.
pub(super) fn position_component_size(a: usize, accessor: &Accessor) -> Result<usize, Problem> {
    if accessor.kind != Some("VEC3") {
        return Err(Problem::Unsupported(format!(
            "positions that are not three components (accessor {a})"
        )));
    }
    match accessor.component {
        Some(FLOAT) => Ok(4),
        Some(SHORT | UNSIGNED_SHORT) => Ok(2),
        Some(BYTE | UNSIGNED_BYTE) => Ok(1),
        other => Err(Problem::Unsupported(format!(
            "positions of component type {} (accessor {a}; glTF allows floats, and bytes or shorts with KHR_mesh_quantization)",
            other.map_or_else(|| "none".to_owned(), |c| c.to_string())
        ))),
    }
}

/// One position at `data[at..]`, as glTF 2.0 turns each component into a
/// float: integers as they are, normalized ones into [0, 1] (unsigned) or
/// [−1, 1] (signed, max(c / 127, −1) so that both −128 and −127 are −1).
pub(super) fn position_at(data: &[u8], at: usize, component: usize, normalized: bool) -> Vec3 {
    let c = |i: usize| -> f32 {
        match component {
            FLOAT => {
                let b = at + 4 * i;
                f32::from_le_bytes([data[b], data[b + 1], data[b + 2], data[b + 3]])
            }
            SHORT => {
                let b = at + 2 * i;
                let v = f32::from(i16::from_le_bytes([data[b], data[b + 1]]));
                if normalized {
                    (v / 32767.0).max(-1.0)
                } else {
                    v
                }
            }
            UNSIGNED_SHORT => {
                let b = at + 2 * i;
                let v = f32::from(u16::from_le_bytes([data[b], data[b + 1]]));
                if normalized { v / 65535.0 } else { v }
            }
            BYTE => {
                let v = f32::from(data[at + i] as i8);
                if normalized { (v / 127.0).max(-1.0) } else { v }
            }
            _ => {
                let v = f32::from(data[at + i]);
                if normalized { v / 255.0 } else { v }
            }
        }
    };
    Vec3::new(c(0), c(1), c(2))
}

/// A sparse accessor's substitutions: which elements, and the bytes of the
/// views their indices and values are in.
pub(super) struct Sparse<'a> {
    pub count: usize,
    pub indices: &'a Json,
    pub values: &'a Json,
}

impl<'a> Sparse<'a> {
    /// The `sparse` member of accessor `a`.
    pub fn parse(a: usize, sparse: &'a Json) -> Result<Self, Problem> {
        let bad = || invalid(format!("accessor {a}'s sparse member is incomplete"));
        Ok(Sparse {
            count: sparse
                .get("count")
                .and_then(Json::as_usize)
                .ok_or_else(bad)?,
            indices: sparse.get("indices").ok_or_else(bad)?,
            values: sparse.get("values").ok_or_else(bad)?,
        })
    }
}

/// The `i`th unsigned integer of `data`, `size` bytes each, packed.
pub(super) fn index_at(data: &[u8], i: usize, stride: usize, size: usize) -> u32 {
    let at = i * stride;
    match size {
        1 => data[at].into(),
        2 => u16::from_le_bytes([data[at], data[at + 1]]).into(),
        _ => u32::from_le_bytes([data[at], data[at + 1], data[at + 2], data[at + 3]]),
    }
}

/// The size of an index component type, if it is one.
pub(super) fn index_size(component: Option<usize>) -> Option<usize> {
    match component {
        Some(UNSIGNED_BYTE) => Some(1),
        Some(UNSIGNED_SHORT) => Some(2),
        Some(UNSIGNED_INT) => Some(4),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantized_components_follow_the_gltf_formulas() {
        let bytes = [0x80, 0x81, 0x7f, 0, 0, 0];
        assert_eq!(
            position_at(&bytes, 0, BYTE, true),
            Vec3::new(-1.0, -1.0, 1.0)
        );
        assert_eq!(
            position_at(&bytes, 0, BYTE, false),
            Vec3::new(-128.0, -127.0, 127.0)
        );
        assert_eq!(
            position_at(&bytes, 0, UNSIGNED_BYTE, true),
            Vec3::new(128.0 / 255.0, 129.0 / 255.0, 127.0 / 255.0)
        );
        let shorts: Vec<u8> = [i16::MIN, -16384, i16::MAX]
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        assert_eq!(
            position_at(&shorts, 0, SHORT, true),
            Vec3::new(-1.0, -16384.0 / 32767.0, 1.0)
        );
        assert_eq!(
            position_at(&shorts, 0, UNSIGNED_SHORT, false),
            Vec3::new(32768.0, 49152.0, 32767.0)
        );
        assert_eq!(
            position_at(&shorts, 0, UNSIGNED_SHORT, true),
            Vec3::new(32768.0 / 65535.0, 49152.0 / 65535.0, 32767.0 / 65535.0)
        );
    }
}
