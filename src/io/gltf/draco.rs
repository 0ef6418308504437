//! KHR_draco_mesh_compression: a primitive whose positions and indices are
//! one Draco stream in a buffer view (what `gltf-transform draco`, Blender
//! and Cesium's tools write), decoded by the pure-Rust `draco-core`. Native
//! builds only: the page's module leaves this to Google's draco3d decoder
//! (www/draco.js), fetched only for a file that needs it.

use super::super::error::Problem;
use super::super::{MAX_FILE_BYTES, MAX_TRIANGLES};
use super::invalid;
use draco_core::{DataType, DecodeLimits, DecoderBuffer, ErrorKind, Mesh, MeshDecoder};
use glam::Vec3;

/// The most bytes a primitive's decoded attributes may take: twice
/// [`MAX_FILE_BYTES`], as for meshopt. Draco codes a regular grid in about
/// 1.4 bytes a vertex, so without it a file within the size limit could
/// decode to gigabytes before the vertex count is checked.
const MAX_DECODED_BYTES: u64 = 2 * MAX_FILE_BYTES as u64;

/// The positions and the triangles (as a flat list of corners) of the
/// Draco stream `bytes`, its positions being the attribute of unique id
/// `position`, refused if it has more than `most_triangles`; `primitive`
/// names the primitive in errors.
pub(super) fn decode(
    bytes: &[u8],
    position: u32,
    most_triangles: usize,
    primitive: &str,
) -> Result<(Vec<Vec3>, Vec<u32>), Problem> {
    let mut mesh = Mesh::new();
    // The decoder checks every read against the stream's end and refuses
    // allocations larger than the stream could describe, so a cut or
    // corrupted stream is an error here, not a panic or a huge allocation;
    // the limits refuse a stream that honestly describes too much.
    let mut limits = DecodeLimits::default();
    limits.max_faces = most_triangles.min(MAX_TRIANGLES) as u64;
    limits.max_decoded_bytes = MAX_DECODED_BYTES;
    let mut buffer = DecoderBuffer::new(bytes).with_limits(limits);
    MeshDecoder::new()
        .decode(&mut buffer, &mut mesh)
        .map_err(|e| match e.kind() {
            ErrorKind::LimitExceeded => {
                if e.message().contains("faces") {
                    Problem::TooManyTriangles
                } else {
                    Problem::Unsupported(format!(
                        "Draco data that decodes to more than {} MiB ({primitive})",
                        MAX_DECODED_BYTES >> 20
                    ))
                }
            }
            _ => invalid(format!(
                "{primitive}'s Draco data cannot be decoded: {}",
                one_line(e.message())
            )),
        })?;
    let attribute = mesh.attribute_by_unique_id(position).ok_or_else(|| {
        invalid(format!(
            "{primitive}'s Draco data has no attribute {position}, which its POSITION names"
        ))
    })?;
    if attribute.num_components() != 3 {
        return Err(Problem::Unsupported(format!(
            "positions that are not three components ({primitive}'s Draco data has {})",
            attribute.num_components()
        )));
    }
    let points = mesh.num_points();
    // Integers are what KHR_mesh_quantization allows beside floats: read
    // as numbers, or, normalized, mapped to [-1, 1] or [0, 1] as glTF says.
    let scale = match (attribute.data_type(), attribute.normalized()) {
        (DataType::Float32 | DataType::Float64, _) | (_, false) => None,
        (DataType::Int8, true) => Some((127.0, -1.0)),
        (DataType::Uint8, true) => Some((255.0, 0.0)),
        (DataType::Int16, true) => Some((32767.0, -1.0)),
        (DataType::Uint16, true) => Some((65535.0, 0.0)),
        (other, true) => {
            return Err(Problem::Unsupported(format!(
                "normalized positions of Draco type {other:?} ({primitive})"
            )));
        }
    };
    let values = attribute.read_f32s(points, 3);
    let positions = values
        .chunks_exact(3)
        .map(|c| {
            let p = Vec3::new(c[0], c[1], c[2]);
            match scale {
                Some((most, least)) => (p / most).max(Vec3::splat(least)),
                None => p,
            }
        })
        .collect();
    let corners = mesh
        .faces()
        .iter()
        .flat_map(|face| face.map(|p| p.0))
        .collect();
    Ok((positions, corners))
}

/// `message` on one line (the reader's errors are one line each).
fn one_line(message: &str) -> String {
    message.split_whitespace().collect::<Vec<_>>().join(" ")
}
