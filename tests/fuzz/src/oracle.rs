//! What the byte-level fuzz targets check about one input, beyond "it does
//! not panic", and how each target turns its bytes into a file or a link.
//!
//! Shared word for word with `tests/suite/fuzz_replay.rs` (which includes this
//! file), so that the committed seeds and every input the fuzzer once
//! crashed on run through the same checks in a plain `cargo test`.
//!
//! - A refused file's message is one line that starts with the file's name.
//! - An accepted file is a usable mesh within the limits (finite positions
//!   and normals, at least one triangle, at most `MAX_VERTICES` and
//!   `MAX_TRIANGLES`), every format's export of it reads back as the same
//!   mesh, and it sits in a scene with finite readouts.
//! - A refused link's message is one line in the link's terms; an accepted
//!   link's own `to_link` is accepted again, reads back to the same link,
//!   and builds whenever the original built.

use plate_sculpt::geometry::mesh::Mesh;
use plate_sculpt::io::{self, Imported, MAX_TRIANGLES, MAX_VERTICES, MeshFormat};
use plate_sculpt::scene::{Readouts, Scene, SceneSpec};

/// Runs one input of the byte-level target `target` through its checks.
pub fn run(target: &str, data: &[u8]) {
    match file(target, data) {
        Some((bytes, name)) => check_file(&bytes, name),
        None if target == "link" => check_link(&String::from_utf8_lossy(data)),
        None => panic!("no fuzz target is called {target}"),
    }
}

/// The file a reader target makes of its input, and the name it reads it
/// under; None for the link target (and names of no target).
pub fn file(target: &str, data: &[u8]) -> Option<(Vec<u8>, &'static str)> {
    Some(match target {
        "obj" => (data.to_vec(), "fuzz.obj"),
        "stl_ascii" => (stl_ascii_file(data), "fuzz.stl"),
        "stl_binary" => (stl_binary_file(data), "fuzz.stl"),
        "ply_ascii" => (ply_file("ascii", data), "fuzz.ply"),
        "ply_binary_le" => (ply_file("binary_little_endian", data), "fuzz.ply"),
        "ply_binary_be" => (ply_file("binary_big_endian", data), "fuzz.ply"),
        "glb" => (glb_file(data), "fuzz.glb"),
        // A .gltf as it is: JSON whose buffers are data: URIs (or name
        // files, which are refused: none is given).
        "gltf" => (data.to_vec(), "fuzz.gltf"),
        _ => return None,
    })
}

/// ASCII STL: the input, after "solid" unless it starts with it (so that
/// mutations stay in the ASCII reader).
pub fn stl_ascii_file(data: &[u8]) -> Vec<u8> {
    if data.trim_ascii_start().starts_with(b"solid") {
        data.to_vec()
    } else {
        [b"solid ".as_slice(), data].concat()
    }
}

/// Binary STL: the input after its first byte; when that byte is even the
/// header's triangle count is made to match the size (so that mutations of
/// the triangles reach the reader), when odd the bytes are left as they are.
pub fn stl_binary_file(data: &[u8]) -> Vec<u8> {
    let Some((&mode, rest)) = data.split_first() else {
        return Vec::new();
    };
    let mut bytes = rest.to_vec();
    if mode % 2 == 0 && bytes.len() >= 84 {
        let count = (bytes.len() - 84) / 50;
        bytes.truncate(84 + 50 * count);
        bytes[80..84].copy_from_slice(&(count as u32).to_le_bytes());
    }
    bytes
}

/// PLY of one encoding: the "ply" and format lines, then the input (the
/// rest of the header and the data).
pub fn ply_file(encoding: &str, data: &[u8]) -> Vec<u8> {
    [format!("ply\nformat {encoding} 1.0\n").as_bytes(), data].concat()
}

/// GLB: the input as it is when it starts with "glTF"; otherwise JSON, a
/// NUL byte and the BIN chunk's bytes, put into a GLB with correct lengths
/// (so that mutations of the JSON reach the glTF reader).
pub fn glb_file(data: &[u8]) -> Vec<u8> {
    if data.starts_with(b"glTF") {
        return data.to_vec();
    }
    let (json, bin) = match data.iter().position(|&b| b == 0) {
        Some(at) => (&data[..at], &data[at + 1..]),
        None => (data, &[][..]),
    };
    glb(json, bin)
}

/// A GLB holding `json` (padded with spaces) and, unless empty, `bin`.
pub fn glb(json: &[u8], bin: &[u8]) -> Vec<u8> {
    let mut json = json.to_vec();
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let bin_chunk = if bin.is_empty() { 0 } else { 8 + bin.len() };
    let total = 12 + 8 + json.len() + bin_chunk;
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json);
    if !bin.is_empty() {
        out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
        out.extend_from_slice(b"BIN\0");
        out.extend_from_slice(bin);
    }
    out
}

/// Imports `bytes` as `name` and checks the outcome, whichever it is.
pub fn check_file(bytes: &[u8], name: &str) {
    if let Some(imported) = check_import(bytes, name) {
        check_round_trips(&imported.mesh, name);
        check_scene(imported, name);
    }
}

/// Imports and checks the mesh or the message; the mesh if accepted.
pub fn check_import(bytes: &[u8], name: &str) -> Option<Imported> {
    match io::import(bytes, name) {
        Ok(imported) => {
            check_mesh(&imported.mesh, name);
            Some(imported)
        }
        Err(e) => {
            let message = e.to_string();
            assert_eq!(e.file_name(), name);
            assert!(
                message.starts_with(name) && message.len() > name.len() + 4,
                "a message that does not name the file: {message}"
            );
            assert!(!message.contains('\n'), "a message of two lines: {message}");
            None
        }
    }
}

/// An imported mesh is usable and within the limits.
pub fn check_mesh(mesh: &Mesh, name: &str) {
    assert!(mesh.triangle_count() >= 1, "{name}: no triangles");
    assert!(
        mesh.vertex_count() <= MAX_VERTICES,
        "{name}: {} vertices",
        mesh.vertex_count()
    );
    assert!(
        mesh.triangle_count() <= MAX_TRIANGLES,
        "{name}: {} triangles",
        mesh.triangle_count()
    );
    assert!(
        mesh.positions().iter().all(|p| p.is_finite()),
        "{name}: a position that is not finite"
    );
    assert!(
        mesh.normals().iter().all(|n| n.is_finite()),
        "{name}: a normal that is not finite"
    );
    assert!(
        mesh.triangles()
            .iter()
            .flatten()
            .all(|&i| (i as usize) < mesh.vertex_count()),
        "{name}: an index out of range"
    );
}

/// Every format's export of `mesh` reads back as the same mesh: the same
/// positions in the same order and the same triangles, except that STL,
/// which lists corners triangle by triangle, gives back the same corner
/// positions of the same triangles.
pub fn check_round_trips(mesh: &Mesh, name: &str) {
    for format in MeshFormat::ALL {
        let file = format!("back.{}", format.extension());
        let bytes = io::export(mesh, format);
        let back = match io::import(&bytes, &file) {
            Ok(back) => back.mesh,
            Err(e) => panic!("{name} exported as {format} does not read back: {e}"),
        };
        assert_eq!(
            back.triangle_count(),
            mesh.triangle_count(),
            "{name} as {format}"
        );
        if format == MeshFormat::Stl {
            let corners = |m: &Mesh| -> Vec<[[f32; 3]; 3]> {
                m.triangles()
                    .iter()
                    .map(|t| t.map(|i| m.positions()[i as usize].to_array()))
                    .collect()
            };
            assert!(
                corners(&back) == corners(mesh),
                "{name} as STL: other corners"
            );
        } else {
            assert!(
                back.positions() == mesh.positions(),
                "{name} as {format}: other positions"
            );
            assert_eq!(back.triangles(), mesh.triangles(), "{name} as {format}");
        }
    }
}

/// The mesh placed in a scene: finite positions in the view box, finite
/// readouts.
pub fn check_scene(imported: Imported, name: &str) {
    let scene = Scene::imported(imported, name);
    assert!(
        scene
            .mesh()
            .positions()
            .iter()
            .all(|p| p.is_finite() && p.length() <= 3.01),
        "{name}: placed outside the view box"
    );
    check_readouts(&scene.readouts(), name);
}

/// Every number the page shows is finite.
pub fn check_readouts(r: &Readouts, what: &str) {
    assert!(
        r.rigidity.is_finite() && r.rigidity > 0.0,
        "{what}: D = {}",
        r.rigidity
    );
    assert!(r.amplitude.is_finite(), "{what}: m = {}", r.amplitude);
    assert!(
        r.max_displacement.is_finite(),
        "{what}: max displacement {}",
        r.max_displacement
    );
    assert!(
        r.normal_amplitude.is_none_or(f64::is_finite),
        "{what}: normal m"
    );
    assert!(r.centre.is_none_or(|c| c.is_finite()), "{what}: centre");
}

/// The coarsest grid a link's scene is built on here: a link may ask for
/// 1024 quads per side, which is a test of patience, not of the parser.
const LINK_RESOLUTION: u32 = 12;

/// Parses a link, checks the message or the spec, and builds the spec on a
/// coarse grid.
pub fn check_link(hash: &str) {
    let (spec, warnings) = match SceneSpec::from_link(hash) {
        Ok(parsed) => parsed,
        Err(e) => {
            let message = e.to_string();
            assert!(
                message.starts_with("the link's scene ") && !message.contains('\n'),
                "{message}"
            );
            return;
        }
    };
    assert!(warnings.iter().all(|w| !w.contains('\n')));
    let link = spec.to_link();
    let again = match SceneSpec::from_link(&link) {
        Ok((again, warnings)) => {
            assert!(warnings.is_empty(), "{link}: {warnings:?}");
            again
        }
        Err(e) => panic!("the link {hash:?} was accepted, but its own link {link:?} is not: {e}"),
    };
    assert_eq!(
        again.to_link(),
        link,
        "the link does not read back as itself"
    );
    if spec.preset.is_some() {
        // The figures are built, each at its own resolution, by tests/suite/presets.rs.
        return;
    }
    let coarse = |s: &SceneSpec| SceneSpec {
        resolution: Some(s.resolution.unwrap_or(LINK_RESOLUTION).min(LINK_RESOLUTION)),
        ..s.clone()
    };
    let Ok(built) = coarse(&spec).build() else {
        return;
    };
    check_readouts(&built.scene.readouts(), hash);
    if let Err(e) = coarse(&again).build() {
        panic!("the link {hash:?} builds, but its own link {link:?} does not: {e}");
    }
}
