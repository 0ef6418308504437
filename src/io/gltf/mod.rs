//! glTF 2.0, binary (GLB: a 12-byte header, a JSON chunk describing meshes,
//! accessors and buffer views, and a BIN chunk holding the arrays) and JSON
//! (.gltf: the same document as a text file, its arrays in `data:` URIs or
//! in files beside it).
//!
//! Import reads the triangle primitives of every mesh the default scene
//! places, each moved by its node's transform (all meshes as they are when
//! there is no scene), into one surface that [`weld`](super::weld) joins.
//! Positions may be floats or KHR_mesh_quantization's bytes and shorts
//! (the node's scale and translation bring them back to the file's units),
//! sparse, and compressed by EXT_meshopt_compression (decoded by `meshopt`
//! natively, by www/meshopt.js before the page's module reads it) or by
//! KHR_draco_mesh_compression (decoded by `draco` natively, by www/draco.js
//! in the page). Skins and morph targets are ignored: a skinned or morphed
//! mesh is read in its bind pose. What is not read (an unknown required
//! extension, primitives of points or lines only) is refused by name.

mod accessors;
mod container;
mod export;
// Natively only: the page's module leaves meshopt to meshoptimizer's own
// decoder, which www/meshopt.js runs before the file reaches the reader
// (the port would cost every visitor 3 KB gzipped of the module; the
// JavaScript decoder is fetched only by a page that opens such a file).
#[cfg(not(target_arch = "wasm32"))]
mod meshopt;
// Natively only, for the same reason: the page decodes Draco with Google's
// draco3d (www/draco.js) before the file reaches the reader.
#[cfg(not(target_arch = "wasm32"))]
mod draco;

use super::BufferResolver;
use super::MAX_TRIANGLES;
use super::error::Problem;
use super::json::Json;
use super::weld::{RawMesh, check_finite, check_listed};
use accessors::{Accessor, Sparse};
use glam::{Mat4, Quat, Vec3};
use std::borrow::Cow;
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

pub(crate) use export::{write_glb, write_gltf};

fn invalid(what: impl Into<String>) -> Problem {
    Problem::Invalid(what.into())
}

/// Extensions a file may require that change nothing this reader reads
/// (materials, textures, lights), by prefix, and the ones it implements.
const HARMLESS_PREFIXES: [&str; 4] = [
    "KHR_materials_",
    "KHR_texture_",
    "EXT_texture_",
    "KHR_lights_",
];
const IMPLEMENTED: [&str; 4] = [
    "KHR_mesh_quantization",
    container::MESHOPT[0],
    container::MESHOPT[1],
    container::DRACO,
];

/// Reads the triangles of a GLB file; `resolve` reads the files its
/// buffers name (GLB files rarely have any).
pub(crate) fn read_glb(bytes: &[u8], resolve: &mut BufferResolver<'_>) -> Result<RawMesh, Problem> {
    let (json, bin) = container::split_glb(bytes)?;
    let doc = Json::parse(json).map_err(|e| invalid(format!("its JSON chunk is not JSON: {e}")))?;
    read_document(&doc, bin, resolve)
}

/// Reads the triangles of a .gltf file (JSON); `resolve` reads the files its
/// buffers name.
pub(crate) fn read_gltf(
    bytes: &[u8],
    resolve: &mut BufferResolver<'_>,
) -> Result<RawMesh, Problem> {
    // A byte order mark is allowed before JSON text by some writers.
    let text = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    let doc = Json::parse(text).map_err(|e| invalid(format!("it is not JSON: {e}")))?;
    read_document(&doc, None, resolve)
}

/// The world transform that every mesh a glTF file (GLB or JSON) places
/// shares, when it is not the identity: a quantized file's dequantizing
/// scale and offset, a model's scale or rotation. What export writes back
/// as the node's matrix (`None` where the meshes are placed differently,
/// and for a file this reader refuses).
pub(crate) fn frame(bytes: &[u8]) -> Option<Mat4> {
    let json = match container::split_glb(bytes) {
        Ok((json, _)) => json,
        Err(_) => bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes),
    };
    let doc = Json::parse(json).ok()?;
    let file = Gltf::new(&doc, &[], &[]);
    let placed = file.placed_meshes().ok()?;
    let (_, first) = *placed.first()?;
    (first != Mat4::IDENTITY && placed.iter().all(|&(_, t)| t == first)).then_some(first)
}

fn read_document(
    doc: &Json,
    bin: Option<&[u8]>,
    resolve: &mut BufferResolver<'_>,
) -> Result<RawMesh, Problem> {
    if doc.get("asset").is_none() {
        return Err(invalid(
            "it has no \"asset\" member (every glTF file has one)",
        ));
    }
    for required in doc.get("extensionsRequired").map_or(&[][..], Json::items) {
        let name = required.as_str().unwrap_or("?");
        if IMPLEMENTED.contains(&name) || HARMLESS_PREFIXES.iter().any(|p| name.starts_with(p)) {
            continue;
        }
        return Err(Problem::Unsupported(format!("the glTF extension {name}")));
    }
    let buffers = container::load_buffers(doc, bin, resolve)?;
    #[cfg(not(target_arch = "wasm32"))]
    let decoded = meshopt::decode_views(doc, &buffers)?;
    #[cfg(target_arch = "wasm32")]
    let decoded = container::refuse_meshopt(doc)?;
    let file = Gltf::new(doc, &buffers, &decoded);
    let mut mesh = RawMesh::default();
    for (m, transform) in file.placed_meshes()? {
        for &primitive in file.primitives(m)?.iter() {
            file.read_primitive(primitive, transform, &mut mesh)?;
        }
    }
    if mesh.triangles.is_empty() {
        let skipped = file.skipped_modes.borrow();
        if let Some(&mode) = skipped.iter().min() {
            let name = match mode {
                0 => "points",
                _ => "lines",
            };
            return Err(Problem::Unsupported(format!(
                "primitives of {name} (mode {mode}) and no triangles: they make no surface"
            )));
        }
        return Err(Problem::NoFaces);
    }
    Ok(mesh)
}

/// A glTF document and its buffers, with what has been read of it.
///
/// Every object is read once: the top-level arrays, each mesh's triangle
/// primitives, each accessor and each buffer view are kept once found.
/// Otherwise a file whose many primitives share an object with many members
/// (or sit beside many top-level members) makes the reader scan those
/// members again for every primitive: 1.3 MB took 5.5 s, and the time
/// grows with the square of the size.
struct Gltf<'a> {
    doc: &'a Json,
    buffers: &'a [Option<Cow<'a, [u8]>>],
    /// Each buffer view's meshopt-decoded bytes, where it is compressed.
    decoded: &'a [Option<Vec<u8>>],
    /// The top-level arrays, by name.
    lists: Vec<(&'a str, &'a [Json])>,
    /// The triangle primitives of the meshes read so far.
    meshes: RefCell<HashMap<usize, Rc<[Primitive]>>>,
    /// The accessors read so far.
    accessors: RefCell<HashMap<usize, Accessor<'a>>>,
    /// The buffer views read so far.
    views: RefCell<HashMap<usize, View<'a>>>,
    /// The modes of the primitives skipped as points or lines.
    skipped_modes: RefCell<Vec<usize>>,
}

/// A primitive that makes triangles (mode 4, 5 or 6).
#[derive(Debug, Clone, Copy)]
struct Primitive {
    mode: usize,
    position: usize,
    indices: Option<usize>,
    /// Where its positions and indices are when Draco-compressed.
    draco: Option<Draco>,
}

/// A primitive's KHR_draco_mesh_compression: the buffer view of its Draco
/// stream and the Draco attribute (by unique id) of its positions.
#[derive(Debug, Clone, Copy)]
struct Draco {
    mesh: usize,
    primitive: usize,
    #[cfg_attr(target_arch = "wasm32", allow(dead_code))]
    view: usize,
    #[cfg_attr(target_arch = "wasm32", allow(dead_code))]
    position: u32,
}

/// A buffer view's bytes and stride.
#[derive(Debug, Clone, Copy)]
struct View<'a> {
    data: &'a [u8],
    stride: Option<usize>,
}

impl<'a> Gltf<'a> {
    fn new(
        doc: &'a Json,
        buffers: &'a [Option<Cow<'a, [u8]>>],
        decoded: &'a [Option<Vec<u8>>],
    ) -> Self {
        let lists = ["accessors", "bufferViews", "meshes", "nodes", "scenes"]
            .into_iter()
            .map(|name| (name, doc.get(name).map_or(&[][..], Json::items)))
            .collect();
        Gltf {
            doc,
            buffers,
            decoded,
            lists,
            meshes: RefCell::default(),
            accessors: RefCell::default(),
            views: RefCell::default(),
            skipped_modes: RefCell::default(),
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
        for (p, primitive) in self
            .index("meshes", m)?
            .get("primitives")
            .map_or(&[][..], Json::items)
            .iter()
            .enumerate()
        {
            let mode = primitive.get("mode").and_then(Json::as_usize).unwrap_or(4);
            if !(4..=6).contains(&mode) {
                self.skipped_modes.borrow_mut().push(mode);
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
            let draco = match primitive
                .get("extensions")
                .and_then(|e| e.get(container::DRACO))
            {
                Some(ext) => {
                    let bad = |what: &str| {
                        invalid(format!(
                            "mesh {m}'s primitive {p} has Draco data with {what}"
                        ))
                    };
                    let view = ext
                        .get("bufferView")
                        .and_then(Json::as_usize)
                        .ok_or_else(|| bad("no buffer view"))?;
                    let position = ext
                        .get("attributes")
                        .and_then(|a| a.get("POSITION"))
                        .and_then(Json::as_usize)
                        .and_then(|id| u32::try_from(id).ok())
                        .ok_or_else(|| bad("no POSITION attribute"))?;
                    Some(Draco {
                        mesh: m,
                        primitive: p,
                        view,
                        position,
                    })
                }
                None => None,
            };
            found.push(Primitive {
                mode,
                position,
                indices,
                draco,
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
            draco,
        } = primitive;
        let base = mesh.positions.len();
        let (positions, decoded) = match draco {
            Some(draco) => {
                let left = MAX_TRIANGLES.saturating_sub(mesh.triangles.len());
                let (positions, corners) = self.draco(draco, base, left)?;
                (positions, Some(corners))
            }
            None => (self.positions(position, base)?, None),
        };
        // Draco decodes to a list of triangles, whatever the mode says.
        let mode = if decoded.is_some() { 4 } else { mode };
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
        let indices = match (decoded, indices) {
            (Some(corners), _) => corners,
            (None, Some(a)) => {
                // No more indices than the triangles left make: a strip of
                // byte indices would otherwise list 3 × 256 million corners.
                let left = MAX_TRIANGLES.saturating_sub(mesh.triangles.len());
                let most = if mode == 4 { 3 * left + 2 } else { left + 2 };
                self.indices(a, most)?
            }
            (None, None) => (0..count as u32).collect(),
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
        let found = Accessor::parse(a, self.index("accessors", a)?)?;
        self.accessors.borrow_mut().insert(a, found);
        Ok(found)
    }

    /// Buffer view `v`'s bytes (meshopt-decoded where it is compressed) and
    /// stride, read once.
    fn buffer_view(&self, v: usize) -> Result<View<'a>, Problem> {
        if let Some(&known) = self.views.borrow().get(&v) {
            return Ok(known);
        }
        let view = self.index("bufferViews", v)?;
        let data = match self.decoded.get(v) {
            Some(Some(decoded)) => &decoded[..],
            _ => self.view_bytes(v, view)?,
        };
        let found = View {
            data,
            stride: view.get("byteStride").and_then(Json::as_usize),
        };
        self.views.borrow_mut().insert(v, found);
        Ok(found)
    }

    fn view_bytes(&self, v: usize, view: &Json) -> Result<&'a [u8], Problem> {
        let b = view.get("buffer").and_then(Json::as_usize).unwrap_or(0);
        let buffer = match self.buffers.get(b) {
            Some(Some(buffer)) => buffer,
            Some(None) => {
                return Err(invalid(format!(
                    "buffer view {v} is in buffer {b}, a meshopt fallback with no data, but is not compressed"
                )));
            }
            None => {
                return Err(invalid(format!(
                    "it refers to buffers {b}, which it does not have"
                )));
            }
        };
        let length = view.get("byteLength").and_then(Json::as_usize).unwrap_or(0);
        let offset = view.get("byteOffset").and_then(Json::as_usize).unwrap_or(0);
        let end = offset.saturating_add(length);
        buffer.get(offset..end).ok_or_else(|| {
            Problem::Truncated(format!(
                "buffer view {v} needs bytes {offset} to {end} but buffer {b} has {}",
                buffer.len()
            ))
        })
    }

    /// The bytes of `count` elements of `element_size` bytes at `offset` in
    /// buffer view `v`, and their stride; `what` names them in errors.
    fn elements(
        &self,
        what: &str,
        v: usize,
        offset: usize,
        count: usize,
        element_size: usize,
    ) -> Result<(&'a [u8], usize), Problem> {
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
            .checked_mul(count.saturating_sub(1))
            .and_then(|s| s.checked_add(offset)?.checked_add(element_size));
        let data = needed
            .filter(|&needed| needed <= data.len())
            .and_then(|_| data.get(offset..))
            .ok_or_else(|| {
                invalid(format!(
                    "{what} needs {} bytes of buffer view {v}, which has {}",
                    needed.map_or_else(|| "more".to_owned(), |n| n.to_string()),
                    data.len()
                ))
            })?;
        Ok((data, stride))
    }

    /// `length` bytes at `offset` in buffer view `v`, whatever its stride
    /// (a sparse accessor's indices and values are tightly packed).
    fn packed(
        &self,
        what: &str,
        v: usize,
        offset: usize,
        length: usize,
    ) -> Result<&'a [u8], Problem> {
        let data = self.buffer_view(v)?.data;
        offset
            .checked_add(length)
            .and_then(|end| data.get(offset..end))
            .ok_or_else(|| {
                invalid(format!(
                    "{what} need {length} bytes from byte {offset} of buffer view {v}, which has {}",
                    data.len()
                ))
            })
    }

    /// The positions of accessor `a`, refused if they would take the
    /// vertices listed past [`MAX_LISTED_VERTICES`](super::MAX_LISTED_VERTICES).
    fn positions(&self, a: usize, listed: usize) -> Result<Vec<Vec3>, Problem> {
        let accessor = self.accessor_members(a)?;
        let count = accessor.count;
        let size = 3 * accessors::position_component_size(a, &accessor)?;
        let component = accessor.component.unwrap_or(accessors::FLOAT);
        let normalized = accessor.normalized;
        let mut positions = match accessor.view {
            Some(v) => {
                let what = format!("accessor {a}");
                let (data, stride) = self.elements(&what, v, accessor.offset, count, size)?;
                check_listed(listed, count)?;
                (0..count)
                    .map(|i| accessors::position_at(data, i * stride, component, normalized))
                    .collect()
            }
            None => {
                check_listed(listed, count)?;
                vec![Vec3::ZERO; count]
            }
        };
        if let Some(sparse) = accessor.sparse {
            let sparse = Sparse::parse(a, sparse)?;
            let n = sparse.count;
            let member = |json: &'a Json, key: &str| {
                json.get(key)
                    .and_then(Json::as_usize)
                    .ok_or_else(|| invalid(format!("accessor {a}'s sparse {key} is not an index")))
            };
            let offset = |json: &Json| json.get("byteOffset").and_then(Json::as_usize).unwrap_or(0);
            let index_size =
                accessors::index_size(sparse.indices.get("componentType").and_then(Json::as_usize))
                    .ok_or_else(|| {
                        invalid(format!(
                            "accessor {a}'s sparse indices are not unsigned integers"
                        ))
                    })?;
            let what = format!("accessor {a}'s sparse indices");
            let iv = member(sparse.indices, "bufferView")?;
            // Sparse indices and values are tightly packed, whatever the
            // view's stride says.
            let indices = self.packed(&what, iv, offset(sparse.indices), index_size * n)?;
            let what = format!("accessor {a}'s sparse values");
            let vv = member(sparse.values, "bufferView")?;
            let values = self.packed(&what, vv, offset(sparse.values), size * n)?;
            for k in 0..n {
                let i = accessors::index_at(indices, k, index_size, index_size) as usize;
                let slot = positions.get_mut(i).ok_or_else(|| {
                    invalid(format!(
                        "accessor {a}'s sparse index {i} is past its {count} elements"
                    ))
                })?;
                *slot = accessors::position_at(values, k * size, component, normalized);
            }
        }
        Ok(positions)
    }

    /// The positions and triangle corners of a Draco-compressed primitive,
    /// refused if they would take the vertices listed past
    /// [`MAX_LISTED_VERTICES`](super::MAX_LISTED_VERTICES) or it has more
    /// than `most_triangles`.
    #[cfg(not(target_arch = "wasm32"))]
    fn draco(
        &self,
        d: Draco,
        listed: usize,
        most_triangles: usize,
    ) -> Result<(Vec<Vec3>, Vec<u32>), Problem> {
        let bytes = self.buffer_view(d.view)?.data;
        let name = format!("mesh {}'s primitive {}", d.mesh, d.primitive);
        let (positions, corners) = draco::decode(bytes, d.position, most_triangles, &name)?;
        check_listed(listed, positions.len())?;
        Ok((positions, corners))
    }

    /// Refused: in the page's module the page decodes Draco before the
    /// reader sees the file.
    #[cfg(target_arch = "wasm32")]
    fn draco(
        &self,
        d: Draco,
        _listed: usize,
        _most_triangles: usize,
    ) -> Result<(Vec<Vec3>, Vec<u32>), Problem> {
        Err(Problem::Unsupported(format!(
            "mesh {}'s primitive {} compressed with Draco, which the module alone does not decode (the page's loadMesh decodes it first with Google's draco3d decoder)",
            d.mesh, d.primitive
        )))
    }

    /// The indices of accessor `a`, refused if there are more than `most`.
    fn indices(&self, a: usize, most: usize) -> Result<Vec<u32>, Problem> {
        let accessor = self.accessor_members(a)?;
        let size = accessors::index_size(accessor.component)
            .filter(|_| accessor.kind.is_none_or(|k| k == "SCALAR"))
            .ok_or_else(|| invalid(format!("accessor {a}'s indices are not unsigned integers")))?;
        let (Some(v), None) = (accessor.view, accessor.sparse) else {
            return Err(Problem::Unsupported(format!(
                "sparse indices (accessor {a})"
            )));
        };
        if accessor.count > most {
            return Err(Problem::TooManyTriangles);
        }
        let what = format!("accessor {a}");
        let (data, stride) = self.elements(&what, v, accessor.offset, accessor.count, size)?;
        Ok((0..accessor.count)
            .map(|i| accessors::index_at(data, i, stride, size))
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

#[cfg(test)]
mod tests {
    use super::container::{BIN_CHUNK, JSON_CHUNK, MAGIC, base64_encode, u32_at};
    use super::*;

    fn read(bytes: &[u8]) -> Result<RawMesh, Problem> {
        read_glb(bytes, &mut |_| Err("not given".to_owned()))
    }

    /// Unsigned-short positions (each padded to 8 bytes, as the
    /// quantization extension aligns them) followed by short indices.
    fn quantized_bin(points: &[[u16; 3]], indices: &[u16]) -> Vec<u8> {
        let mut bin = Vec::new();
        for p in points {
            for c in p {
                bin.extend_from_slice(&c.to_le_bytes());
            }
            bin.extend_from_slice(&[0, 0]);
        }
        for i in indices {
            bin.extend_from_slice(&i.to_le_bytes());
        }
        bin
    }

    /// A GLB of `json` and `bin`, chunks padded as the spec asks.
    fn glb(json: &str, bin: &[u8]) -> Vec<u8> {
        let mut json = json.as_bytes().to_vec();
        while !json.len().is_multiple_of(4) {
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
            Problem::MissingFile {
                name: "a.bin".into(),
                detail: "not given".into()
            }
        );
        let unknown = TRIANGLE.replace(
            "NODES",
            r#","extensionsRequired":["EXT_mesh_gpu_instancing"]"#,
        );
        assert_eq!(
            read(&glb(&unknown, &triangle_bin())).unwrap_err(),
            Problem::Unsupported("the glTF extension EXT_mesh_gpu_instancing".into())
        );
        let points = TRIANGLE
            .replace(r#""indices":1}"#, r#""indices":1,"mode":0}"#)
            .replace("NODES", "");
        assert_eq!(
            read(&glb(&points, &triangle_bin())).unwrap_err(),
            Problem::Unsupported(
                "primitives of points (mode 0) and no triangles: they make no surface".into()
            )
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

    /// This program's deformed plane (the fuzz seed plate-sculpt-plane.glb)
    /// rewritten by `gltf-transform draco` (positions
    /// quantized to 14 bits inside the Draco stream), a fuzz seed.
    #[cfg(not(target_arch = "wasm32"))]
    const DRACO_PLANE: &[u8] =
        include_bytes!("../../../tests/fuzz/seeds/glb/gltf-transform-draco-plane.glb");

    /// The JSON and the BIN chunk of a GLB, and where the Draco stream of
    /// its first buffer view sits in the BIN chunk.
    #[cfg(not(target_arch = "wasm32"))]
    fn draco_parts(bytes: &[u8]) -> (String, Vec<u8>, std::ops::Range<usize>) {
        let (json, bin) = container::split_glb(bytes).unwrap();
        let doc = Json::parse(json).unwrap();
        let primitive = &doc.get("meshes").unwrap().items()[0]
            .get("primitives")
            .unwrap()
            .items()[0];
        let v = primitive
            .get("extensions")
            .and_then(|e| e.get(container::DRACO))
            .and_then(|d| d.get("bufferView"))
            .and_then(Json::as_usize)
            .unwrap();
        let view = &doc.get("bufferViews").unwrap().items()[v];
        let number = |key| view.get(key).and_then(Json::as_usize).unwrap_or(0);
        let start = number("byteOffset");
        let json = String::from_utf8(json.to_vec()).unwrap();
        (
            json,
            bin.unwrap().to_vec(),
            start..start + number("byteLength"),
        )
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn reads_draco_like_its_source() {
        let source = read(include_bytes!(
            "../../../tests/fuzz/seeds/glb/plate-sculpt-plane.glb"
        ))
        .unwrap();
        let mesh = read(DRACO_PLANE).unwrap();
        assert_eq!(mesh.positions.len(), 16);
        assert_eq!(mesh.triangles.len(), 18);
        // Every vertex of the source within a 14-bit step of the plane's
        // 6 units, and back: the same vertices, reordered by the encoder.
        let step = 6.0 / ((1 << 13) - 1) as f32;
        let near = |a: &[Vec3], b: &[Vec3]| {
            a.iter()
                .all(|p| b.iter().any(|q| (*p - *q).abs().max_element() <= step))
        };
        assert!(near(&mesh.positions, &source.positions));
        assert!(near(&source.positions, &mesh.positions));
    }

    /// A cut or corrupted Draco stream is a one-line error, never a panic;
    /// so is a POSITION naming an attribute the stream has not.
    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn refuses_cut_and_corrupted_draco_streams_in_one_line() {
        let (json, bin, stream) = draco_parts(DRACO_PLANE);
        let cut = |at: usize| {
            let mut bin = bin.clone();
            bin[stream.start + at..stream.end].fill(0);
            bin
        };
        let message = |result: Result<RawMesh, Problem>| match result {
            Ok(_) => None,
            Err(Problem::Invalid(m) | Problem::Unsupported(m) | Problem::Truncated(m)) => {
                assert!(!m.contains('\n'), "{m}");
                Some(m)
            }
            Err(other) => Some(format!("{other:?}")),
        };
        let truncated = message(read(&glb(&json, &cut(stream.len() / 2)))).unwrap();
        assert!(
            truncated.starts_with("mesh 0's primitive 0's Draco data cannot be decoded: "),
            "{truncated}"
        );
        // Cut at every length, and every byte of the stream flipped: each
        // decodes or is refused, and none panics.
        for at in 0..stream.len() {
            message(read(&glb(&json, &cut(at))));
            for flip in [0x01, 0x80, 0xff] {
                let mut bin = bin.clone();
                bin[stream.start + at] ^= flip;
                message(read(&glb(&json, &bin)));
            }
        }
        // A stream of more triangles than are left is refused before its
        // arrays are made.
        assert_eq!(
            draco::decode(&bin[stream.clone()], 0, 10, "it"),
            Err(Problem::TooManyTriangles)
        );
        let renamed = json.replace(r#""POSITION":0,"NORMAL":1}"#, r#""POSITION":7,"NORMAL":1}"#);
        assert_ne!(renamed, json);
        assert_eq!(
            read(&glb(&renamed, &bin)).unwrap_err(),
            Problem::Invalid(
                "mesh 0's primitive 0's Draco data has no attribute 7, which its POSITION names"
                    .into()
            )
        );
    }

    #[test]
    fn writes_aligned_chunks_and_position_bounds() {
        let mesh = crate::geometry::surfaces::BuiltinSurface::Plane.tessellate(1);
        let bytes = write_glb(&mesh, None);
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

    /// gltfpack's layout: unsigned shorts with a stride of 8 (each position
    /// padded to 4-byte alignment), the node's scale and translation taking
    /// them back to the file's units.
    #[test]
    fn reads_quantized_positions_through_the_node_transform() {
        let bin = quantized_bin(&[[0, 0, 0], [16383, 0, 0], [0, 16383, 8000]], &[0, 1, 2, 0]);
        let json = r#"{"asset":{"version":"2.0"},"extensionsRequired":["KHR_mesh_quantization"],
            "buffers":[{"byteLength":32}],
            "bufferViews":[{"buffer":0,"byteLength":24,"byteStride":8},{"buffer":0,"byteOffset":24,"byteLength":6}],
            "accessors":[{"bufferView":0,"componentType":5123,"count":3,"type":"VEC3"},
                         {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],
            "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
            "scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"translation":[-1,2,0],"scale":[0.5,0.5,0.5]}]}"#;
        let mesh = read(&glb(json, &bin)).unwrap();
        assert_eq!(
            mesh.positions,
            [
                Vec3::new(-1.0, 2.0, 0.0),
                Vec3::new(8190.5, 2.0, 0.0),
                Vec3::new(-1.0, 8193.5, 4000.0)
            ]
        );
        // Normalized signed bytes (gltf-transform's quantize at 8 bits),
        // padded to 4 bytes each, on a node scaled by 127.
        let bytes: Vec<u8> = [[-127i8, 0, 0], [127, 0, 0], [0, -128, 64]]
            .iter()
            .flat_map(|p| [p[0] as u8, p[1] as u8, p[2] as u8, 0])
            .chain([0, 1, 2, 0])
            .collect();
        let json = json
            .replace(r#""byteLength":32"#, r#""byteLength":16"#)
            .replace(
                r#""byteLength":24,"byteStride":8"#,
                r#""byteLength":12,"byteStride":4"#,
            )
            .replace(
                r#""byteOffset":24,"byteLength":6"#,
                r#""byteOffset":12,"byteLength":3"#,
            )
            .replace(
                r#""componentType":5123,"count":3,"type":"VEC3""#,
                r#""componentType":5120,"normalized":true,"count":3,"type":"VEC3""#,
            )
            .replace(
                r#""componentType":5123,"count":3,"type":"SCALAR""#,
                r#""componentType":5121,"count":3,"type":"SCALAR""#,
            )
            .replace(
                r#""translation":[-1,2,0],"scale":[0.5,0.5,0.5]"#,
                r#""scale":[127,127,127]"#,
            );
        let mesh = read(&glb(&json, &bytes)).unwrap();
        assert_eq!(
            mesh.positions,
            [
                Vec3::new(-127.0, 0.0, 0.0),
                Vec3::new(127.0, 0.0, 0.0),
                // −128 is −1 like −127; 64 / 127 scaled back by 127.
                Vec3::new(0.0, -127.0, 64.0 / 127.0 * 127.0)
            ]
        );
        let stride_too_small = json.replace(r#""byteStride":4"#, r#""byteStride":2"#);
        assert_eq!(
            read(&glb(&stride_too_small, &bytes)).unwrap_err(),
            Problem::Invalid(
                "buffer view 0 has a stride of 2 bytes, less than an element's 3".into()
            )
        );
        let ints = json.replace(
            r#""componentType":5120,"normalized":true"#,
            r#""componentType":5125"#,
        );
        assert_eq!(
            read(&glb(&ints, &bytes)).unwrap_err(),
            Problem::Unsupported(
                "positions of component type 5125 (accessor 0; glTF allows floats, and bytes or shorts with KHR_mesh_quantization)".into()
            )
        );
    }

    #[test]
    fn reads_gltf_json_with_embedded_and_external_buffers() {
        let bin = triangle_bin();
        let embedded = TRIANGLE.replace("NODES", "").replace(
            r#"{"byteLength":44}"#,
            &format!(
                r#"{{"byteLength":44,"uri":"data:application/gltf-buffer;base64,{}"}}"#,
                base64_encode(&bin)
            ),
        );
        let none = &mut |_: &str| -> Result<Vec<u8>, String> { panic!("nothing to resolve") };
        let mesh = read_gltf(embedded.as_bytes(), none).unwrap();
        assert_eq!(mesh.positions[2], Vec3::Y);
        assert_eq!(mesh.triangles, vec![[0, 1, 2]]);
        let external = TRIANGLE.replace("NODES", "").replace(
            r#"{"byteLength":44}"#,
            r#"{"byteLength":44,"uri":"my%20tri.bin"}"#,
        );
        let mut asked = Vec::new();
        let mesh = read_gltf(external.as_bytes(), &mut |name| {
            asked.push(name.to_owned());
            Ok(bin.clone())
        })
        .unwrap();
        assert_eq!(asked, ["my tri.bin"]);
        assert_eq!(mesh.positions[1], Vec3::X);
        let short = read_gltf(external.as_bytes(), &mut |_| Ok(bin[..40].to_vec()));
        assert_eq!(
            short.unwrap_err(),
            Problem::Truncated("buffer 0 announces 44 bytes but has 40".into())
        );
        let broken = embedded.replace(";base64,", ";base64,*");
        assert_eq!(
            read_gltf(broken.as_bytes(), none).unwrap_err(),
            Problem::Invalid("buffer 0's data: URI is not valid base64".into())
        );
        assert_eq!(
            read_gltf(b"{\"asset\":{}} x", none).unwrap_err(),
            Problem::Invalid(
                "it is not JSON: text after the end of the document at byte 13".into()
            )
        );
    }

    #[test]
    fn reads_sparse_positions_over_a_base_or_zeros() {
        // The triangle's bin, then sparse index 2 (u8, padded) and its
        // replacement (0, 0, 7).
        let mut bin = triangle_bin();
        bin.extend_from_slice(&[2, 0, 0, 0]);
        for c in [0.0f32, 0.0, 7.0] {
            bin.extend_from_slice(&c.to_le_bytes());
        }
        let sparse = r#""sparse":{"count":1,"indices":{"bufferView":2,"componentType":5121},"values":{"bufferView":3}}"#;
        let json = TRIANGLE
            .replace("NODES", "")
            .replace(r#"{"byteLength":44}"#, r#"{"byteLength":60}"#)
            .replace(
                r#"{"buffer":0,"byteOffset":36,"byteLength":6}]"#,
                r#"{"buffer":0,"byteOffset":36,"byteLength":6},{"buffer":0,"byteOffset":44,"byteLength":1},{"buffer":0,"byteOffset":48,"byteLength":12}]"#,
            );
        let over_base = json.replace(
            r#""count":3,"type":"VEC3"}"#,
            &format!(r#""count":3,"type":"VEC3",{sparse}}}"#),
        );
        let mesh = read(&glb(&over_base, &bin)).unwrap();
        assert_eq!(
            mesh.positions,
            [Vec3::ZERO, Vec3::X, Vec3::new(0.0, 0.0, 7.0)]
        );
        let over_zeros = json.replace(
            r#""bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}"#,
            &format!(r#""componentType":5126,"count":3,"type":"VEC3",{sparse}}}"#),
        );
        let mesh = read(&glb(&over_zeros, &bin)).unwrap();
        assert_eq!(
            mesh.positions,
            [Vec3::ZERO, Vec3::ZERO, Vec3::new(0.0, 0.0, 7.0)]
        );
        let past_the_end =
            over_base.replace(r#""count":3,"type":"VEC3""#, r#""count":2,"type":"VEC3""#);
        assert_eq!(
            read(&glb(&past_the_end, &bin)).unwrap_err(),
            Problem::Invalid("accessor 0's sparse index 2 is past its 2 elements".into())
        );
    }

    /// A quantized file (shorts, the dequantizing scale and offset on its
    /// node) under a rotated, moved parent: export keeps the nodes' world
    /// transform as the node's matrix and writes the positions in its frame.
    #[test]
    fn export_keeps_the_files_node_transform() {
        let bin = quantized_bin(
            &[
                [0, 0, 0],
                [16383, 0, 0],
                [0, 16383, 8000],
                [9000, 9000, 300],
            ],
            &[0, 1, 2, 1, 3, 2],
        );
        let json = r#"{"asset":{"version":"2.0"},"extensionsRequired":["KHR_mesh_quantization"],
            "buffers":[{"byteLength":44}],
            "bufferViews":[{"buffer":0,"byteLength":32,"byteStride":8},{"buffer":0,"byteOffset":32,"byteLength":12}],
            "accessors":[{"bufferView":0,"componentType":5123,"count":4,"type":"VEC3"},
                         {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}],
            "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
            "scenes":[{"nodes":[0]}],"nodes":[
              {"rotation":[0,0,0.38268343,0.9238795],"translation":[1,2,3],"children":[1]},
              {"mesh":0,"translation":[-1,0,5],"scale":[0.00061,0.00122,0.00061]}]}"#;
        let file = glb(json, &bin);
        let imported = crate::io::import(&file, "q.glb").unwrap().mesh;
        let frame = crate::io::file_frame(&file, "q.glb").unwrap();
        let parent = Mat4::from_rotation_translation(
            Quat::from_xyzw(0.0, 0.0, 0.38268343, 0.9238795).normalize(),
            Vec3::new(1.0, 2.0, 3.0),
        );
        let child = Mat4::from_scale_rotation_translation(
            Vec3::new(0.00061, 0.00122, 0.00061),
            Quat::IDENTITY,
            Vec3::new(-1.0, 0.0, 5.0),
        );
        assert_eq!(frame, parent * child);
        for format in [crate::io::MeshFormat::Glb, crate::io::MeshFormat::Gltf] {
            let name = format!("out.{}", format.extension());
            let out = crate::io::export_in_frame(&imported, format, Some(frame));
            // The exported node carries the transform, exactly.
            assert_eq!(crate::io::file_frame(&out, &name), Some(frame));
            let back = crate::io::import(&out, &name).unwrap().mesh;
            let (lo, hi) = imported.bounds();
            let extent = (hi - lo).max_element();
            for (a, b) in imported.positions().iter().zip(back.positions()) {
                assert!((*a - *b).abs().max_element() <= 1e-6 * extent, "{a} {b}");
            }
            assert_eq!(back.triangles(), imported.triangles());
            // In the node's frame the positions are the file's shorts again.
            if format == crate::io::MeshFormat::Glb {
                let bin = container::split_glb(&out).unwrap().1.unwrap();
                let second: Vec<f32> = bin[12..24]
                    .chunks_exact(4)
                    .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
                    .collect();
                let error = (Vec3::from_slice(&second) - Vec3::new(16383.0, 0.0, 0.0)).length();
                assert!(error < 0.01, "{second:?}");
            }
        }
        // Without a frame (or with the identity) the node has none.
        let plain = crate::io::export_in_frame(&imported, crate::io::MeshFormat::Glb, None);
        assert_eq!(crate::io::file_frame(&plain, "out.glb"), None);
    }

    #[test]
    fn exports_gltf_with_an_embedded_buffer_that_reads_back() {
        let mesh = crate::geometry::surfaces::BuiltinSurface::Plane.tessellate(1);
        let text = write_gltf(&mesh, None);
        assert!(text.starts_with(b"{\"asset\""));
        let back = read_gltf(&text, &mut |_| Err("none".into())).unwrap();
        assert_eq!(back.positions, mesh.positions());
        let glb = read(&write_glb(&mesh, None)).unwrap();
        assert_eq!(glb.triangles, back.triangles);
    }
}
