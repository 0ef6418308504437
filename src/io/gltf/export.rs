//! Writing glTF: one mesh in one node, as GLB or as a .gltf whose buffer is
//! a base64 `data:` URI (one file, like the other formats).

use super::container::{BIN_CHUNK, JSON_CHUNK, MAGIC, base64_encode};
use crate::geometry::mesh::Mesh;
use glam::Vec3;

/// The document's JSON (its buffer embedded as a `data:` URI if `embed`)
/// and its buffer: positions (with the bounds the spec requires), normals
/// and u32 triangle indices.
fn document(mesh: &Mesh, embed: bool) -> (String, Vec<u8>) {
    let (vertices, triangles) = (mesh.vertex_count(), mesh.triangle_count());
    let vec3_bytes = 12 * vertices;
    let index_bytes = 12 * triangles;
    let (lo, hi) = mesh.bounds();
    // Written as the f64 of each f32, so the bounds equal the data exactly
    // whether a reader compares in single or double precision.
    let list = |v: Vec3| {
        let [x, y, z] = v.to_array().map(f64::from);
        format!("[{x},{y},{z}]")
    };
    let mut bin = Vec::with_capacity(2 * vec3_bytes + index_bytes);
    for v in mesh.positions().iter().chain(mesh.normals()) {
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
            r#""nodes":[{{"mesh":0}}],"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1}},"indices":2,"mode":4}}]}}],"#,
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

/// `mesh` as GLB: the document and its buffer in one binary file.
pub(crate) fn write_glb(mesh: &Mesh) -> Vec<u8> {
    let (mut json, bin) = document(mesh, false);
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
/// `data:` URI (a third larger than GLB, but one file).
pub(crate) fn write_gltf(mesh: &Mesh) -> Vec<u8> {
    document(mesh, true).0.into_bytes()
}
