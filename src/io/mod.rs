//! Reading and writing triangle-mesh files: OBJ, STL (ASCII and binary), PLY
//! (ASCII and binary, either byte order) and glTF 2.0 (GLB, and .gltf with
//! its buffers embedded or in files beside it, which the caller reads).
//!
//! Everything works on bytes in memory (the browser hands over an
//! `ArrayBuffer`; a native caller reads the file first), needs no threads and
//! no file system, and refuses a bad file with an [`ImportError`] that names
//! the file and its problem in one line instead of panicking.
//!
//! Import keeps only positions and faces: normals, texture coordinates and
//! colours in the file are skipped (the mesh derives its own normals).
//! Polygons are split into a fan of triangles around their first corner,
//! which is right for convex polygons (what OBJ and PLY writers emit). Corners
//! at exactly the same position are welded into one vertex, so the triangle
//! soup of an STL file becomes a connected surface.
//!
//! The readers are this module's own rather than crates'; why, with the
//! crates' measured cost in the browser build, is in docs/architecture.md
//! ("Why the mesh readers are our own").

mod error;
mod gltf;
mod json;
mod obj;
mod ply;
mod stl;
mod text;
mod weld;

pub use error::ImportError;
pub use obj::write_obj;
pub use weld::count_weld_comparisons;

use crate::geometry::mesh::Mesh;
use error::Problem;

/// The largest file [`import`] reads: 256 MiB.
///
/// Big enough for this module's own exports of the meshes the project works
/// with: a million-vertex grid is 46 MiB as GLB, 48 MiB as PLY, 95 MiB as STL
/// and 156 MiB as OBJ, and at [`MAX_VERTICES`] GLB, PLY and STL (190 MiB)
/// still fit; OBJ, the most verbose, up to about 1.6 million vertices.
/// Small enough for a browser tab: reading a file this size holds its bytes
/// twice (JavaScript's copy and the module's) plus the parsed arrays, under a
/// GiB at worst (binary STL, whose corners are all listed before welding),
/// well inside wasm32's 4 GiB.
pub const MAX_FILE_BYTES: usize = 256 * 1024 * 1024;

/// The most vertices an imported mesh may have, counted after welding: 2
/// million.
///
/// Every vertex costs the mesh, the deformation and the renderer about a
/// hundred bytes and work on every change of the region, so twice the
/// million vertices the project benchmarks is where interaction in the
/// browser ends.
pub const MAX_VERTICES: usize = 2_000_000;

/// The most triangles an imported mesh may have: 4 million, twice
/// [`MAX_VERTICES`], which a closed surface of that many vertices has.
///
/// Without it a 64 MiB OBJ of long polygons with one-digit indices could ask
/// for 30 million triangles, more memory than a tab has.
pub const MAX_TRIANGLES: usize = 2 * MAX_VERTICES;

/// The most vertices a file may list before equal ones are welded: 12
/// million, the corners of [`MAX_TRIANGLES`] triangles listed one by one as
/// STL does.
///
/// Without it a file could list far more vertices than it has distinct
/// ones and make the reader hold them all: a PLY of one-byte coordinates
/// lists 89 million vertices in 256 MiB (over 2 GiB of positions), and a
/// GLB whose primitives all use one large accessor lists it again for each.
pub const MAX_LISTED_VERTICES: usize = 3 * MAX_TRIANGLES;

/// A mesh file format this module reads and writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MeshFormat {
    /// Wavefront OBJ (text).
    Obj,
    /// STL: read as ASCII or binary, written as binary.
    Stl,
    /// PLY: read as ASCII or binary of either byte order, written as binary
    /// little endian.
    Ply,
    /// Binary glTF 2.0.
    Glb,
    /// glTF 2.0 as JSON text: read with its buffers embedded or in files
    /// beside it, written with the buffer embedded (base64).
    Gltf,
}

impl MeshFormat {
    /// Every format, in the order a file picker lists them.
    pub const ALL: [MeshFormat; 5] = [
        MeshFormat::Obj,
        MeshFormat::Stl,
        MeshFormat::Ply,
        MeshFormat::Glb,
        MeshFormat::Gltf,
    ];

    /// The format a file name's extension names (case-insensitive), if any.
    pub fn from_file_name(file_name: &str) -> Option<Self> {
        let (_, extension) = file_name.rsplit_once('.')?;
        extension.to_ascii_lowercase().parse().ok()
    }

    /// The file name extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            MeshFormat::Obj => "obj",
            MeshFormat::Stl => "stl",
            MeshFormat::Ply => "ply",
            MeshFormat::Glb => "glb",
            MeshFormat::Gltf => "gltf",
        }
    }

    /// The media type for a download. PLY has no registered one, so it goes
    /// out as plain bytes.
    pub fn mime_type(self) -> &'static str {
        match self {
            MeshFormat::Obj => "model/obj",
            MeshFormat::Stl => "model/stl",
            MeshFormat::Ply => "application/octet-stream",
            MeshFormat::Glb => "model/gltf-binary",
            MeshFormat::Gltf => "model/gltf+json",
        }
    }

    /// A short name to show a person ("OBJ", "STL", "PLY", "GLB", "glTF").
    pub fn label(self) -> &'static str {
        match self {
            MeshFormat::Obj => "OBJ",
            MeshFormat::Stl => "STL",
            MeshFormat::Ply => "PLY",
            MeshFormat::Glb => "GLB",
            MeshFormat::Gltf => "glTF",
        }
    }

    /// The format the bytes themselves announce, where it is unambiguous:
    /// PLY and GLB open with a magic word, so a misnamed file still loads.
    fn sniff(bytes: &[u8]) -> Option<Self> {
        if bytes.starts_with(b"glTF") {
            Some(MeshFormat::Glb)
        } else if bytes.starts_with(b"ply\n") || bytes.starts_with(b"ply\r\n") {
            Some(MeshFormat::Ply)
        } else {
            None
        }
    }
}

impl std::str::FromStr for MeshFormat {
    type Err = crate::names::UnknownName;

    /// The format with this [`MeshFormat::extension`] ("obj", "stl", "ply",
    /// "glb", "gltf").
    fn from_str(name: &str) -> Result<Self, Self::Err> {
        crate::names::lookup("format", name, &Self::ALL, Self::extension)
    }
}

impl std::fmt::Display for MeshFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}

/// A mesh read from a file, and what the reading did to it.
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    /// The mesh, with its vertices welded.
    pub mesh: Mesh,
    /// The format the file was read as (the extension's, unless the content
    /// announced another).
    pub format: MeshFormat,
    /// How many vertices of the file were duplicates of an earlier one's
    /// position and were merged into it (for an STL file, the corners shared
    /// between triangles).
    pub welded_vertices: usize,
    /// The glTF node transform that places every mesh of the file, where
    /// one does ([`file_frame`]); an export writes it back
    /// ([`export_in_frame`]). None for the other formats.
    pub frame: Option<glam::Mat4>,
}

/// Reads the file a glTF buffer's URI names (percent-escapes decoded, as
/// written: usually a name relative to the .gltf, "model.bin"), or says why
/// it cannot. The command line reads it beside the .gltf; the browser
/// looks among the files dropped together or fetches it beside the URL.
pub type BufferResolver<'a> = dyn FnMut(&str) -> Result<Vec<u8>, String> + 'a;

/// Reads a mesh from a file's bytes; `file_name` picks the format by its
/// extension and names the file in errors. A glTF file that keeps its
/// arrays in other files is refused ([`import_with_buffers`] reads them).
///
/// The format comes from the extension, except that content opening with
/// PLY's or GLB's magic word is read as that format. STL is read as binary
/// when its size matches the triangle count in its header, even if the
/// header starts with "solid" as some binary writers' do, and as ASCII
/// otherwise.
pub fn import(bytes: &[u8], file_name: &str) -> Result<Imported, ImportError> {
    import_with_buffers(bytes, file_name, &mut |_| {
        Err("only the file itself was given (give its buffer files with it)".to_owned())
    })
}

/// [`import`], with the files a glTF document's buffers name read by
/// `buffers` (called once for each, when the file is glTF).
pub fn import_with_buffers(
    bytes: &[u8],
    file_name: &str,
    buffers: &mut BufferResolver<'_>,
) -> Result<Imported, ImportError> {
    let Some(named) = MeshFormat::from_file_name(file_name) else {
        return Err(ImportError::UnknownFormat {
            file: file_name.to_owned(),
        });
    };
    if bytes.len() > MAX_FILE_BYTES {
        return Err(ImportError::TooLarge {
            file: file_name.to_owned(),
            bytes: bytes.len(),
            limit: MAX_FILE_BYTES,
        });
    }
    if bytes.is_empty() {
        return Err(ImportError::Empty {
            file: file_name.to_owned(),
        });
    }
    let format = MeshFormat::sniff(bytes).unwrap_or(named);
    read(bytes, format, buffers).map_err(|p| p.in_file(file_name, format))
}

fn read(
    bytes: &[u8],
    format: MeshFormat,
    buffers: &mut BufferResolver<'_>,
) -> Result<Imported, Problem> {
    let raw = match format {
        MeshFormat::Obj => obj::read(bytes)?,
        MeshFormat::Stl => stl::read(bytes)?,
        MeshFormat::Ply => ply::read(bytes)?,
        MeshFormat::Glb => gltf::read_glb(bytes, buffers)?,
        MeshFormat::Gltf => gltf::read_gltf(bytes, buffers)?,
    };
    let welded = weld::weld(raw)?;
    let mesh = Mesh::new(welded.positions, welded.triangles, None).map_err(Problem::from)?;
    Ok(Imported {
        mesh,
        format,
        welded_vertices: welded.merged,
        frame: frame_of(bytes, format),
    })
}

/// Writes `mesh` (positions as they are, its vertex normals and its
/// triangles) in `format`: OBJ text, binary STL (face normals; STL has no
/// others), binary little-endian PLY, GLB, or a .gltf with its buffer
/// embedded.
pub fn export(mesh: &Mesh, format: MeshFormat) -> Vec<u8> {
    export_in_frame(mesh, format, None)
}

/// The transform a glTF file's nodes place its mesh by (the world
/// transform all the meshes it places share, when that is not the
/// identity), read from its JSON alone; `None` for the other formats and
/// for a glTF file whose meshes are placed by different transforms. Import
/// applies it (the mesh is in the file's world units); [`export_in_frame`]
/// writes it back.
pub fn file_frame(bytes: &[u8], file_name: &str) -> Option<glam::Mat4> {
    let format = MeshFormat::sniff(bytes).or_else(|| MeshFormat::from_file_name(file_name))?;
    frame_of(bytes, format)
}

/// The node transform of a file read as `format` (glTF's alone have nodes).
fn frame_of(bytes: &[u8], format: MeshFormat) -> Option<glam::Mat4> {
    match format {
        MeshFormat::Glb | MeshFormat::Gltf => gltf::frame(bytes),
        MeshFormat::Obj | MeshFormat::Stl | MeshFormat::Ply => None,
    }
}

/// [`export`], the glTF formats written in the frame of a node placed by
/// `frame` (what [`file_frame`] found in the imported file): the node
/// carries it as its matrix and the positions are its inverse applied to
/// `mesh`'s, so that a reader places them where `mesh` has them. The other
/// formats have no nodes and write `mesh`'s positions as they are.
pub fn export_in_frame(mesh: &Mesh, format: MeshFormat, frame: Option<glam::Mat4>) -> Vec<u8> {
    match format {
        MeshFormat::Obj => {
            let mut bytes = Vec::new();
            write_obj(mesh, &mut bytes).expect("writing to a Vec cannot fail");
            bytes
        }
        MeshFormat::Stl => stl::write(mesh),
        MeshFormat::Ply => ply::write(mesh),
        MeshFormat::Glb => gltf::write_glb(mesh, frame),
        MeshFormat::Gltf => gltf::write_gltf(mesh, frame),
    }
}
