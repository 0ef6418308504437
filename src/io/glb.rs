//! GLB, binary glTF 2.0: a 12-byte header, a JSON chunk describing meshes,
//! accessors and buffer views, and a BIN chunk holding the arrays.
//!
//! Import reads the triangle primitives of every mesh the default scene
//! places, each moved by its node's transform (all meshes as they are when
//! there is no scene), from the BIN chunk; files that keep their arrays in
//! other files or need a compression extension are refused by name.

use super::MAX_TRIANGLES;
use super::error::Problem;
use super::json::Json;
use super::weld::{RawMesh, check_finite, check_listed};
use crate::geometry::mesh::Mesh;
use glam::{Mat4, Quat, Vec3};
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

const MAGIC: &[u8; 4] = b"glTF";
const JSON_CHUNK: u32 = 0x4e4f_534a;
const BIN_CHUNK: u32 = 0x004e_4942;

const FLOAT: usize = 5126;
const UNSIGNED_BYTE: usize = 5121;
const UNSIGNED_SHORT: usize = 5123;
const UNSIGNED_INT: usize = 5125;

fn u32_at(bytes: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_le_bytes(bytes.get(at..at + 4)?.try_into().ok()?))
}

fn invalid(what: impl Into<String>) -> Problem {
    Problem::Invalid(what.into())
}

/// Reads the triangles of a GLB file.
pub(crate) fn read(bytes: &[u8]) -> Result<RawMesh, Problem> {
    if !bytes.starts_with(MAGIC) {
        return Err(invalid("it does not start with \"glTF\""));
    }
    let (Some(version), Some(length)) = (u32_at(bytes, 4), u32_at(bytes, 8)) else {
        return Err(Problem::Truncated(format!(
            "a GLB file starts with a 12-byte header, but the file has {} bytes",
            bytes.len()
        )));
    };
    if version != 2 {
        return Err(Problem::Unsupported(format!(
            "glTF version {version} (this program reads version 2)"
        )));
    }
    let length = length as usize;
    if length > bytes.len() {
        return Err(Problem::Truncated(format!(
            "its header announces {length} bytes but the file has {}",
            bytes.len()
        )));
    }
    let bytes = &bytes[..length];
    let mut json = None;
    let mut bin = None;
    let mut at = 12;
    while at < bytes.len() {
        let (Some(chunk_length), Some(kind)) = (u32_at(bytes, at), u32_at(bytes, at + 4)) else {
            return Err(Problem::Truncated(format!(
                "a chunk header at byte {at} is cut off"
            )));
        };
        // Checked: a u32 length overflows wasm32's usize past `at`.
        let end = (at + 8).checked_add(chunk_length as usize);
        let data = end.and_then(|end| bytes.get(at + 8..end)).ok_or_else(|| {
            Problem::Truncated(format!(
                "the chunk at byte {at} announces {chunk_length} bytes but only {} follow",
                bytes.len() - at - 8
            ))
        })?;
        match kind {
            JSON_CHUNK if json.is_none() => json = Some(data),
            BIN_CHUNK if bin.is_none() => bin = Some(data),
            // Chunks of unknown kinds are to be skipped, says the spec.
            _ => {}
        }
        at += 8 + chunk_length as usize;
    }
    let json = json.ok_or_else(|| invalid("it has no JSON chunk"))?;
    let doc = Json::parse(json).map_err(|e| invalid(format!("its JSON chunk is not JSON: {e}")))?;
    if let Some(required) = doc
        .get("extensionsRequired")
        .and_then(|r| r.items().first())
    {
        return Err(Problem::Unsupported(format!(
            "the glTF extension {}",
            required.as_str().unwrap_or("?")
        )));
    }
    let file = Gltf::new(&doc, bin);
    let mut mesh = RawMesh::default();
    for (m, transform) in file.placed_meshes()? {
        for &primitive in file.primitives(m)?.iter() {
            file.read_primitive(primitive, transform, &mut mesh)?;
        }
    }
    if mesh.triangles.is_empty() {
        return Err(Problem::NoFaces);
    }
    Ok(mesh)
}

/// A glTF document and its BIN chunk, with what has been read of it.
///
/// Every object is read once: the top-level arrays, each mesh's triangle
/// primitives, each accessor and each buffer view are kept once found.
/// Otherwise a file whose many primitives share an object with many members
/// (or sit beside many top-level members) makes the reader scan those
/// members again for every primitive: 1.3 MB took 5.5 s, and the time
/// grows with the square of the size.
struct Gltf<'a> {
    doc: &'a Json,
    bin: Option<&'a [u8]>,
    /// The top-level arrays, by name.
    lists: Vec<(&'a str, &'a [Json])>,
    /// The triangle primitives of the meshes read so far.
    meshes: RefCell<HashMap<usize, Rc<[Primitive]>>>,
    /// The accessors read so far.
    accessors: RefCell<HashMap<usize, Accessor<'a>>>,
    /// The buffer views read so far.
    views: RefCell<HashMap<usize, View<'a>>>,
}

/// A primitive that makes triangles (mode 4, 5 or 6).
#[derive(Debug, Clone, Copy)]
struct Primitive {
    mode: usize,
    position: usize,
    indices: Option<usize>,
}

/// An accessor's members.
#[derive(Debug, Clone, Copy)]
struct Accessor<'a> {
    count: usize,
    offset: usize,
    view: usize,
    component: Option<usize>,
    kind: Option<&'a str>,
}

/// A buffer view's bytes and stride.
#[derive(Debug, Clone, Copy)]
struct View<'a> {
    data: &'a [u8],
    stride: Option<usize>,
}

impl<'a> Gltf<'a> {
    fn new(doc: &'a Json, bin: Option<&'a [u8]>) -> Self {
        let lists = [
            "accessors",
            "bufferViews",
            "buffers",
            "meshes",
            "nodes",
            "scenes",
        ]
        .into_iter()
        .map(|name| (name, doc.get(name).map_or(&[][..], Json::items)))
        .collect();
        Gltf {
            doc,
            bin,
            lists,
            meshes: RefCell::default(),
            accessors: RefCell::default(),
            views: RefCell::default(),
        }
    }

    /// The top-level array `list` (empty if the file has none).
    fn list(&self, list: &str) -> &'a [Json] {
        self.lists
            .iter()
            .find(|(name, _)| *name == list)
            .map_or(&[][..], |(_, items)| items)
    }

    /// Element `i` of the top-level array `list` ("accessors", "nodes", …).
    fn index(&self, list: &str, i: usize) -> Result<&'a Json, Problem> {
        self.list(list)
            .get(i)
            .ok_or_else(|| invalid(format!("it refers to {list} {i}, which it does not have")))
    }

    /// The primitives of mesh `m` that make triangles: points and lines
    /// make no surface.
    fn primitives(&self, m: usize) -> Result<Rc<[Primitive]>, Problem> {
        if let Some(known) = self.meshes.borrow().get(&m) {
            return Ok(known.clone());
        }
        let mut found = Vec::new();
        for primitive in self
            .index("meshes", m)?
            .get("primitives")
            .map_or(&[][..], Json::items)
        {
            let mode = primitive.get("mode").and_then(Json::as_usize).unwrap_or(4);
            if !(4..=6).contains(&mode) {
                continue;
            }
            let position = primitive
                .get("attributes")
                .and_then(|a| a.get("POSITION"))
                .and_then(Json::as_usize)
                .ok_or_else(|| invalid("a primitive has no POSITION attribute"))?;
            let indices = match primitive.get("indices") {
                Some(a) => Some(
                    a.as_usize()
                        .ok_or_else(|| invalid("a primitive's indices are not an index"))?,
                ),
                None => None,
            };
            found.push(Primitive {
                mode,
                position,
                indices,
            });
        }
        let found: Rc<[Primitive]> = found.into();
        self.meshes.borrow_mut().insert(m, found.clone());
        Ok(found)
    }

    /// Every mesh a node of the default scene places, with the node's world
    /// transform; every mesh untransformed when there is no scene.
    fn placed_meshes(&self) -> Result<Vec<(usize, Mat4)>, Problem> {
        let nodes = self.list("nodes");
        if self.list("scenes").is_empty() {
            let meshes = self.list("meshes").len();
            return Ok((0..meshes).map(|m| (m, Mat4::IDENTITY)).collect());
        }
        let scene = self.doc.get("scene").and_then(Json::as_usize).unwrap_or(0);
        let roots = self.index("scenes", scene)?.get("nodes");
        let mut stack: Vec<(usize, Mat4)> = roots
            .map_or(&[][..], Json::items)
            .iter()
            .map(|n| n.as_usize().map(|n| (n, Mat4::IDENTITY)))
            .collect::<Option<_>>()
            .ok_or_else(|| invalid("a scene's nodes are not indices"))?;
        let mut seen = vec![false; nodes.len()];
        let mut placed = Vec::new();
        while let Some((n, parent)) = stack.pop() {
            let node = self.index("nodes", n)?;
            // A node has one parent, so the tree is finite; a file that
            // breaks that would otherwise loop for ever.
            if std::mem::replace(&mut seen[n], true) {
                return Err(invalid(format!("node {n} appears twice in the scene")));
            }
            let world = parent * local_transform(node);
            if !world.is_finite() {
                return Err(invalid(format!(
                    "node {n} has a transform that is not finite"
                )));
            }
            if let Some(m) = node.get("mesh") {
                let m = m
                    .as_usize()
                    .ok_or_else(|| invalid(format!("node {n}'s mesh is not an index")))?;
                placed.push((m, world));
            }
            for child in node.get("children").map_or(&[][..], Json::items) {
                let child = child
                    .as_usize()
                    .ok_or_else(|| invalid(format!("node {n}'s children are not indices")))?;
                stack.push((child, world));
            }
        }
        Ok(placed)
    }

    fn read_primitive(
        &self,
        primitive: Primitive,
        transform: Mat4,
        mesh: &mut RawMesh,
    ) -> Result<(), Problem> {
        let Primitive {
            mode,
            position,
            indices,
        } = primitive;
        let base = mesh.positions.len();
        let positions = self.positions(position, base)?;
        let identity = transform == Mat4::IDENTITY;
        for (i, p) in positions.into_iter().enumerate() {
            check_finite(p, "vertex", base + i + 1)?;
            // Multiplying by the identity would still turn -0.0 into 0.0.
            let p = if identity {
                p
            } else {
                transform.transform_point3(p)
            };
            check_finite(p, "vertex", base + i + 1)?;
            mesh.positions.push(p);
        }
        let count = mesh.positions.len() - base;
        let indices = match indices {
            Some(a) => {
                // No more indices than the triangles left make: a strip of
                // byte indices would otherwise list 3 × 256 million corners.
                let left = MAX_TRIANGLES.saturating_sub(mesh.triangles.len());
                let most = if mode == 4 { 3 * left + 2 } else { left + 2 };
                self.indices(a, most)?
            }
            None => (0..count as u32).collect(),
        };
        let corners: Vec<[u32; 3]> = match mode {
            4 => indices
                .chunks_exact(3)
                .map(|t| [t[0], t[1], t[2]])
                .collect(),
            // A strip flips every other triangle to keep them all facing one way.
            5 => indices
                .windows(3)
                .enumerate()
                .map(|(i, t)| {
                    if i % 2 == 0 {
                        [t[0], t[1], t[2]]
                    } else {
                        [t[1], t[0], t[2]]
                    }
                })
                .collect(),
            _ => indices
                .windows(2)
                .skip(1)
                .map(|t| [t[0], t[1], indices[0]])
                .collect(),
        };
        if mesh.triangles.len() + corners.len() > MAX_TRIANGLES {
            return Err(Problem::TooManyTriangles);
        }
        for t in corners {
            if let Some(&bad) = t.iter().find(|&&i| i as usize >= count) {
                return Err(Problem::IndexOutOfRange {
                    face: mesh.triangles.len() + 1,
                    index: bad.into(),
                    vertices: count,
                });
            }
            mesh.triangles.push(t.map(|i| i + base as u32));
        }
        Ok(())
    }

    /// Accessor `a`'s members, read once.
    fn accessor_members(&self, a: usize) -> Result<Accessor<'a>, Problem> {
        if let Some(&known) = self.accessors.borrow().get(&a) {
            return Ok(known);
        }
        let accessor = self.index("accessors", a)?;
        if accessor.get("sparse").is_some() {
            return Err(Problem::Unsupported(format!("sparse accessor {a}")));
        }
        let count = accessor
            .get("count")
            .and_then(Json::as_usize)
            .ok_or_else(|| invalid(format!("accessor {a} has no count")))?;
        // glTF asks for at least one; an empty one placed many times would
        // cost time and add nothing.
        if count == 0 {
            return Err(invalid(format!("accessor {a} has a count of 0")));
        }
        let offset = accessor
            .get("byteOffset")
            .and_then(Json::as_usize)
            .unwrap_or(0);
        let Some(v) = accessor.get("bufferView") else {
            return Err(Problem::Unsupported(format!(
                "accessor {a} has no buffer view"
            )));
        };
        let view = v
            .as_usize()
            .ok_or_else(|| invalid(format!("accessor {a}'s buffer view is not an index")))?;
        let found = Accessor {
            count,
            offset,
            view,
            component: accessor.get("componentType").and_then(Json::as_usize),
            kind: accessor.get("type").and_then(Json::as_str),
        };
        self.accessors.borrow_mut().insert(a, found);
        Ok(found)
    }

    /// Buffer view `v`'s bytes and stride, read once.
    fn buffer_view(&self, v: usize) -> Result<View<'a>, Problem> {
        if let Some(&known) = self.views.borrow().get(&v) {
            return Ok(known);
        }
        let view = self.index("bufferViews", v)?;
        let found = View {
            data: self.view(v, view)?,
            stride: view.get("byteStride").and_then(Json::as_usize),
        };
        self.views.borrow_mut().insert(v, found);
        Ok(found)
    }

    /// The bytes of accessor `a`'s elements: the view's data from the
    /// accessor's offset, the stride, the count, and the accessor itself.
    fn accessor(
        &self,
        a: usize,
        element_size: usize,
    ) -> Result<(&'a [u8], usize, usize, Accessor<'a>), Problem> {
        let accessor = self.accessor_members(a)?;
        let (count, offset, v) = (accessor.count, accessor.offset, accessor.view);
        let view = self.buffer_view(v)?;
        let stride = view.stride.unwrap_or(element_size);
        // Elements may not overlap (and a zero stride would let a tiny view
        // announce billions of them).
        if stride < element_size {
            return Err(invalid(format!(
                "buffer view {v} has a stride of {stride} bytes, less than an element's {element_size}"
            )));
        }
        let data = view.data;
        // Checked: the sizes come from the file and wasm32's usize is small.
        let needed = stride
            .checked_mul(count - 1)
            .and_then(|s| s.checked_add(offset)?.checked_add(element_size));
        let data = needed
            .filter(|&needed| needed <= data.len())
            .and_then(|_| data.get(offset..))
            .ok_or_else(|| {
                invalid(format!(
                    "accessor {a} needs {} bytes of buffer view {v}, which has {}",
                    needed.map_or_else(|| "more".to_owned(), |n| n.to_string()),
                    data.len()
                ))
            })?;
        Ok((data, stride, count, accessor))
    }

    fn view(&self, v: usize, view: &Json) -> Result<&'a [u8], Problem> {
        let b = view.get("buffer").and_then(Json::as_usize).unwrap_or(0);
        let buffer = self.index("buffers", b)?;
        if buffer.get("uri").is_some() || b != 0 {
            return Err(Problem::Unsupported(format!(
                "buffer {b} is kept outside the GLB's BIN chunk"
            )));
        }
        let bin = self.bin.ok_or_else(|| invalid("it has no BIN chunk"))?;
        let length = view.get("byteLength").and_then(Json::as_usize).unwrap_or(0);
        let offset = view.get("byteOffset").and_then(Json::as_usize).unwrap_or(0);
        let end = offset.saturating_add(length);
        bin.get(offset..end).ok_or_else(|| {
            Problem::Truncated(format!(
                "buffer view {v} needs bytes {offset} to {end} but the BIN chunk has {}",
                bin.len()
            ))
        })
    }

    /// The positions of accessor `a`, refused if they would take the
    /// vertices listed past [`MAX_LISTED_VERTICES`](super::MAX_LISTED_VERTICES).
    fn positions(&self, a: usize, listed: usize) -> Result<Vec<Vec3>, Problem> {
        let (data, stride, count, accessor) = self.accessor(a, 12)?;
        check_listed(listed, count)?;
        if accessor.component != Some(FLOAT) || accessor.kind != Some("VEC3") {
            return Err(Problem::Unsupported(format!(
                "positions that are not three floats (accessor {a})"
            )));
        }
        Ok((0..count)
            .map(|i| {
                let f = |c: usize| {
                    let at = i * stride + 4 * c;
                    f32::from_le_bytes([data[at], data[at + 1], data[at + 2], data[at + 3]])
                };
                Vec3::new(f(0), f(1), f(2))
            })
            .collect())
    }

    /// The indices of accessor `a`, refused if there are more than `most`.
    fn indices(&self, a: usize, most: usize) -> Result<Vec<u32>, Problem> {
        let size = match self.accessor_members(a)?.component {
            Some(UNSIGNED_BYTE) => 1,
            Some(UNSIGNED_SHORT) => 2,
            Some(UNSIGNED_INT) => 4,
            _ => {
                return Err(invalid(format!(
                    "accessor {a}'s indices are not unsigned integers"
                )));
            }
        };
        let (data, stride, count, _) = self.accessor(a, size)?;
        if count > most {
            return Err(Problem::TooManyTriangles);
        }
        Ok((0..count)
            .map(|i| {
                let at = i * stride;
                match size {
                    1 => data[at].into(),
                    2 => u16::from_le_bytes([data[at], data[at + 1]]).into(),
                    _ => u32::from_le_bytes([data[at], data[at + 1], data[at + 2], data[at + 3]]),
                }
            })
            .collect())
    }
}

/// A node's transform: its matrix (column-major) or its translation,
/// rotation and scale.
fn local_transform(node: &Json) -> Mat4 {
    let numbers = |key: &str| -> Option<Vec<f32>> {
        node.get(key)?
            .items()
            .iter()
            .map(|n| n.as_f64().map(|n| n as f32))
            .collect()
    };
    if let Some(m) = numbers("matrix").filter(|m| m.len() == 16) {
        return Mat4::from_cols_slice(&m);
    }
    let vec3 = |key: &str, default: Vec3| {
        numbers(key)
            .filter(|v| v.len() == 3)
            .map_or(default, |v| Vec3::from_slice(&v))
    };
    let rotation = numbers("rotation")
        .filter(|q| q.len() == 4)
        .map_or(Quat::IDENTITY, |q| Quat::from_slice(&q).normalize());
    Mat4::from_scale_rotation_translation(
        vec3("scale", Vec3::ONE),
        rotation,
        vec3("translation", Vec3::ZERO),
    )
}

/// One mesh in one node: positions (with the bounds the spec requires),
/// normals and u32 triangle indices in one BIN chunk.
pub(crate) fn write(mesh: &Mesh) -> Vec<u8> {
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
    let mut json = format!(
        concat!(
            r#"{{"asset":{{"version":"2.0","generator":"plate-sculpt"}},"scene":0,"scenes":[{{"nodes":[0]}}],"#,
            r#""nodes":[{{"mesh":0}}],"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1}},"indices":2,"mode":4}}]}}],"#,
            r#""buffers":[{{"byteLength":{total}}}],"bufferViews":["#,
            r#"{{"buffer":0,"byteOffset":0,"byteLength":{vec3},"target":34962}},"#,
            r#"{{"buffer":0,"byteOffset":{vec3},"byteLength":{vec3},"target":34962}},"#,
            r#"{{"buffer":0,"byteOffset":{normals_end},"byteLength":{index},"target":34963}}],"#,
            r#""accessors":["#,
            r#"{{"bufferView":0,"componentType":5126,"count":{vertices},"type":"VEC3","min":{lo},"max":{hi}}},"#,
            r#"{{"bufferView":1,"componentType":5126,"count":{vertices},"type":"VEC3"}},"#,
            r#"{{"bufferView":2,"componentType":5125,"count":{corners},"type":"SCALAR"}}]}}"#
        ),
        total = 2 * vec3_bytes + index_bytes,
        vec3 = vec3_bytes,
        normals_end = 2 * vec3_bytes,
        index = index_bytes,
        vertices = vertices,
        corners = 3 * triangles,
        lo = list(lo),
        hi = list(hi),
    );
    // Chunks are 4-byte aligned: JSON padded with spaces. The BIN data is all
    // 4-byte values, so it needs none.
    while json.len() % 4 != 0 {
        json.push(' ');
    }
    let bin_bytes = 2 * vec3_bytes + index_bytes;
    let total = 12 + 8 + json.len() + 8 + bin_bytes;
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(&JSON_CHUNK.to_le_bytes());
    out.extend_from_slice(json.as_bytes());
    out.extend_from_slice(&(bin_bytes as u32).to_le_bytes());
    out.extend_from_slice(&BIN_CHUNK.to_le_bytes());
    for v in mesh.positions().iter().chain(mesh.normals()) {
        for c in v.to_array() {
            out.extend_from_slice(&c.to_le_bytes());
        }
    }
    for t in mesh.triangles() {
        for i in t {
            out.extend_from_slice(&i.to_le_bytes());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A GLB of `json` and `bin`, chunks padded as the spec asks.
    fn glb(json: &str, bin: &[u8]) -> Vec<u8> {
        let mut json = json.as_bytes().to_vec();
        while json.len() % 4 != 0 {
            json.push(b' ');
        }
        let mut out = Vec::new();
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&2u32.to_le_bytes());
        out.extend_from_slice(&((12 + 8 + json.len() + 8 + bin.len()) as u32).to_le_bytes());
        out.extend_from_slice(&(json.len() as u32).to_le_bytes());
        out.extend_from_slice(&JSON_CHUNK.to_le_bytes());
        out.extend_from_slice(&json);
        out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
        out.extend_from_slice(&BIN_CHUNK.to_le_bytes());
        out.extend_from_slice(bin);
        out
    }

    fn triangle_bin() -> Vec<u8> {
        let mut bin = Vec::new();
        for c in [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
            bin.extend_from_slice(&c.to_le_bytes());
        }
        for i in [0u16, 1, 2, 0] {
            bin.extend_from_slice(&i.to_le_bytes());
        }
        bin
    }

    const TRIANGLE: &str = r#"{"asset":{"version":"2.0"},"buffers":[{"byteLength":44}],
        "bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                     {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}]NODES}"#;

    #[test]
    fn reads_u16_indices_and_applies_node_transforms() {
        let plain = read(&glb(&TRIANGLE.replace("NODES", ""), &triangle_bin())).unwrap();
        assert_eq!(plain.positions[1], Vec3::X);
        assert_eq!(plain.triangles, vec![[0, 1, 2]]);
        let placed = TRIANGLE.replace(
            "NODES",
            r#","scenes":[{"nodes":[0]}],"nodes":[{"translation":[0,0,5],"children":[1]},
               {"mesh":0,"scale":[2,2,2]}]"#,
        );
        let moved = read(&glb(&placed, &triangle_bin())).unwrap();
        assert_eq!(moved.positions[1], Vec3::new(2.0, 0.0, 5.0));
    }

    #[test]
    fn names_what_it_cannot_read() {
        let external = TRIANGLE
            .replace(r#"{"byteLength":44}"#, r#"{"byteLength":44,"uri":"a.bin"}"#)
            .replace("NODES", "");
        assert_eq!(
            read(&glb(&external, &[])).unwrap_err(),
            Problem::Unsupported("buffer 0 is kept outside the GLB's BIN chunk".into())
        );
        let draco = TRIANGLE.replace(
            "NODES",
            r#","extensionsRequired":["KHR_draco_mesh_compression"]"#,
        );
        assert_eq!(
            read(&glb(&draco, &triangle_bin())).unwrap_err(),
            Problem::Unsupported("the glTF extension KHR_draco_mesh_compression".into())
        );
        let cycle = TRIANGLE.replace(
            "NODES",
            r#","scenes":[{"nodes":[0]}],"nodes":[{"children":[0]}]"#,
        );
        assert_eq!(
            read(&glb(&cycle, &triangle_bin())).unwrap_err(),
            Problem::Invalid("node 0 appears twice in the scene".into())
        );
        let short_view = TRIANGLE
            .replace(r#""byteLength":36}"#, r#""byteLength":30}"#)
            .replace("NODES", "");
        assert_eq!(
            read(&glb(&short_view, &triangle_bin())).unwrap_err(),
            Problem::Invalid("accessor 0 needs 36 bytes of buffer view 0, which has 30".into())
        );
        let empty = TRIANGLE
            .replace(r#""count":3,"type":"VEC3""#, r#""count":0,"type":"VEC3""#)
            .replace("NODES", "");
        assert_eq!(
            read(&glb(&empty, &triangle_bin())).unwrap_err(),
            Problem::Invalid("accessor 0 has a count of 0".into())
        );
        let mut bad_index = triangle_bin();
        bad_index[38] = 7;
        assert_eq!(
            read(&glb(&TRIANGLE.replace("NODES", ""), &bad_index)).unwrap_err(),
            Problem::IndexOutOfRange {
                face: 1,
                index: 7,
                vertices: 3
            }
        );
        assert_eq!(
            read(&glb("{\"asset\":", &[])).unwrap_err(),
            Problem::Invalid(
                "its JSON chunk is not JSON: the document ends where a value should be at byte 12"
                    .into()
            )
        );
    }

    #[test]
    fn writes_aligned_chunks_and_position_bounds() {
        let mesh = crate::geometry::surfaces::BuiltinSurface::Plane.tessellate(1);
        let bytes = write(&mesh);
        assert_eq!(u32_at(&bytes, 8), Some(bytes.len() as u32));
        let json_len = u32_at(&bytes, 12).unwrap() as usize;
        assert_eq!(json_len % 4, 0);
        let doc = Json::parse(&bytes[20..20 + json_len]).unwrap();
        let position = &doc.get("accessors").unwrap().items()[0];
        let min: Vec<f64> = position
            .get("min")
            .unwrap()
            .items()
            .iter()
            .filter_map(Json::as_f64)
            .collect();
        assert_eq!(min, vec![-3.0, -3.0, 0.0]);
        assert_eq!(u32_at(&bytes, 20 + json_len), Some(4 * 24 + 2 * 12));
    }
}
