//! Writing glTF: one mesh in one node, as GLB or as a .gltf whose buffer is
//! a base64 `data:` URI (one file, like the other formats).
//!
//! The node may carry the transform the imported file placed its mesh by
//! ([`frame`](super::frame)): the mesh is then written in the node's own
//! frame, so that a quantized file's dequantizing scale and offset, or a
//! model's scale and rotation, are still the node's after a round trip and
//! the positions are the file's own numbers, moved by the deformation.

use super::container::{BIN_CHUNK, JSON_CHUNK, MAGIC, base64_encode};
use crate::geometry::mesh::Mesh;
use glam::{DMat4, DVec3, Mat4, Vec3};

/// The document's JSON (its buffer embedded as a `data:` URI if `embed`)
/// and its buffer: positions (with the bounds the spec requires), normals
/// and u32 triangle indices, in the frame of a node whose transform is
/// `frame` (the mesh's own when it is `None`).
fn document(mesh: &Mesh, frame: Option<Mat4>, embed: bool) -> (String, Vec<u8>) {
    let (vertices, triangles) = (mesh.vertex_count(), mesh.triangle_count());
    let vec3_bytes = 12 * vertices;
    let index_bytes = 12 * triangles;
    let local = in_frame(mesh, frame);
    let (positions, normals): (&[Vec3], &[Vec3]) = match &local {
        Some((p, n)) => (p, n),
        None => (mesh.positions(), mesh.normals()),
    };
    let (lo, hi) = match &local {
        Some((p, _)) => p.iter().fold(
            (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        ),
        None => mesh.bounds(),
    };
    // Each f32 written as its f64, so that a reader gets the same matrix.
    let node = match local.as_ref().and(frame) {
        Some(m) => {
            let numbers: Vec<String> = m
                .to_cols_array()
                .iter()
                .map(|&c| f64::from(c).to_string())
                .collect();
            format!(r#"{{"mesh":0,"matrix":[{}]}}"#, numbers.join(","))
        }
        None => r#"{"mesh":0}"#.to_owned(),
    };
    // Written as the f64 of each f32, so the bounds equal the data exactly
    // whether a reader compares in single or double precision.
    let list = |v: Vec3| {
        let [x, y, z] = v.to_array().map(f64::from);
        format!("[{x},{y},{z}]")
    };
    let mut bin = Vec::with_capacity(2 * vec3_bytes + index_bytes);
    for v in positions.iter().chain(normals) {
        for c in v.to_array() {
            bin.extend_from_slice(&c.to_le_bytes());
        }
    }
    for t in mesh.triangles() {
        for i in t {
            bin.extend_from_slice(&i.to_le_bytes());
        }
    }
    let uri = if embed {
        let data = base64_encode(&bin);
        format!(r#","uri":"data:application/octet-stream;base64,{data}""#)
    } else {
        String::new()
    };
    let json = format!(
        concat!(
            r#"{{"asset":{{"version":"2.0","generator":"plate-sculpt"}},"scene":0,"scenes":[{{"nodes":[0]}}],"#,
            r#""nodes":[{node}],"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1}},"indices":2,"mode":4}}]}}],"#,
            r#""buffers":[{{"byteLength":{total}{uri}}}],"bufferViews":["#,
            r#"{{"buffer":0,"byteOffset":0,"byteLength":{vec3},"target":34962}},"#,
            r#"{{"buffer":0,"byteOffset":{vec3},"byteLength":{vec3},"target":34962}},"#,
            r#"{{"buffer":0,"byteOffset":{normals_end},"byteLength":{index},"target":34963}}],"#,
            r#""accessors":["#,
            r#"{{"bufferView":0,"componentType":5126,"count":{vertices},"type":"VEC3","min":{lo},"max":{hi}}},"#,
            r#"{{"bufferView":1,"componentType":5126,"count":{vertices},"type":"VEC3"}},"#,
            r#"{{"bufferView":2,"componentType":5125,"count":{corners},"type":"SCALAR"}}]}}"#
        ),
        total = 2 * vec3_bytes + index_bytes,
        uri = uri,
        node = node,
        vec3 = vec3_bytes,
        normals_end = 2 * vec3_bytes,
        index = index_bytes,
        vertices = vertices,
        corners = 3 * triangles,
        lo = list(lo),
        hi = list(hi),
    );
    (json, bin)
}

/// `mesh`'s positions and normals in the frame of a node placed by
/// `frame`, if it is a transform other than the identity that can be undone.
/// Computed in double precision: the reader's single-precision transform
/// then gives back the positions to within a few of their last bits.
fn in_frame(mesh: &Mesh, frame: Option<Mat4>) -> Option<(Vec<Vec3>, Vec<Vec3>)> {
    let frame = frame.filter(|m| *m != Mat4::IDENTITY && m.is_finite())?;
    let forward = frame.as_dmat4();
    if forward.determinant().abs() < f64::MIN_POSITIVE {
        return None;
    }
    let inverse = forward.inverse();
    // Normals go back by the transpose of the forward matrix (the inverse
    // of the inverse transpose that carries them out of the node).
    let normal = DMat4::from_mat3(glam::DMat3::from_mat4(forward).transpose());
    let positions: Vec<Vec3> = mesh
        .positions()
        .iter()
        .map(|p| inverse.transform_point3(p.as_dvec3()).as_vec3())
        .collect();
    if !positions.iter().all(|p| p.is_finite()) {
        return None;
    }
    let normals = mesh
        .normals()
        .iter()
        .map(|n| {
            let n = normal.transform_vector3(n.as_dvec3());
            n.try_normalize().unwrap_or(DVec3::Z).as_vec3()
        })
        .collect();
    Some((positions, normals))
}

/// `mesh` as GLB: the document and its buffer in one binary file, in the
/// frame of a node placed by `frame` (see [`document`]).
pub(crate) fn write_glb(mesh: &Mesh, frame: Option<Mat4>) -> Vec<u8> {
    let (mut json, bin) = document(mesh, frame, false);
    // Chunks are 4-byte aligned: JSON padded with spaces. The BIN data is all
    // 4-byte values, so it needs none.
    while json.len() % 4 != 0 {
        json.push(' ');
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(&JSON_CHUNK.to_le_bytes());
    out.extend_from_slice(json.as_bytes());
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(&BIN_CHUNK.to_le_bytes());
    out.extend_from_slice(&bin);
    out
}

/// `mesh` as a .gltf: the document as JSON text, its buffer in a base64
/// `data:` URI (a third larger than GLB, but one file), in the frame of a
/// node placed by `frame`.
pub(crate) fn write_gltf(mesh: &Mesh, frame: Option<Mat4>) -> Vec<u8> {
    document(mesh, frame, true).0.into_bytes()
}
