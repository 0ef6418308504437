//! glTF files as people's tools write them: the bunny converted by
//! obj2gltf, then rewritten by gltf-transform (quantize, meshopt, reorder,
//! unweld, weld, draco, sparse, simplify, copy to .gltf + .bin) and gltfpack
//! (defaults, -cc);
//! and the CLI's export of them, in the frame of the file's node.
//! `cargo xtask test` makes them before running these (no copy is
//! committed) and names their folder in PLATE_SCULPT_GLTF. Run by hand with
//! `node tests/browser/gltf-fixtures.mjs DIR` (after `npm ci` there) and
//! `PLATE_SCULPT_GLTF=DIR cargo test --test suite gltf_tools -- --include-ignored`.

#![cfg(not(target_arch = "wasm32"))]

use plate_sculpt::io::{self, ImportError, Imported};
use std::path::{Path, PathBuf};
use std::process::Command;

const NEEDS: &str = "needs the glTF fixtures in PLATE_SCULPT_GLTF (cargo xtask test makes them)";

fn dir() -> PathBuf {
    PathBuf::from(std::env::var("PLATE_SCULPT_GLTF").expect(NEEDS))
}

/// The fixture `name`, its buffer files read beside it as the CLI does.
fn import(name: &str) -> Result<Imported, ImportError> {
    let dir = dir();
    let path = dir.join(name);
    let bytes =
        std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e} ({NEEDS})", path.display()));
    io::import_with_buffers(&bytes, name, &mut |uri| {
        std::fs::read(dir.join(uri)).map_err(|e| e.to_string())
    })
}

/// The files that keep the source's vertices, with the bits their
/// positions were quantized to (gltf-transform's and gltfpack's default,
/// 14, for the quantizing ones; Draco's too, inside its stream).
const SAME_VERTICES: [(&str, Option<u32>); 11] = [
    ("bunny-embedded.gltf", None),
    ("copy.gltf", None),
    ("reorder.glb", None),
    ("unweld.glb", None),
    ("weld.glb", None),
    ("quantize.glb", Some(14)),
    ("meshopt.glb", Some(14)),
    ("gltfpack.glb", Some(14)),
    ("gltfpack-cc.glb", Some(14)),
    ("draco.glb", Some(14)),
    // gltf-transform's sparse stores an accessor sparsely where a third of
    // its values are zero; the bunny has none such, so its file is the
    // source's rewritten (the sparse reader's own tests are hand-made:
    // src/io/gltf/accessors.rs).
    ("sparse.glb", None),
];

/// How far a quantized bound may be from the source's: a step of `bits`
/// over the largest extent (both tools quantize all axes with one scale).
fn step(extent: f32, bits: Option<u32>) -> f32 {
    bits.map_or(0.0, |bits| extent / ((1u32 << (bits - 1)) - 1) as f32)
}

#[test]
#[ignore = "needs the glTF fixtures in PLATE_SCULPT_GLTF (cargo xtask test makes them)"]
fn every_tools_file_imports_with_the_sources_vertices_and_bounds() {
    let source = import("bunny.glb").unwrap().mesh;
    let (lo, hi) = source.bounds();
    let extent = (hi - lo).max_element();
    // The bunny of the npm package as its OBJ has it: obj2gltf keeps its
    // vertices and triangles.
    assert_eq!(source.vertex_count(), 1839);
    assert_eq!(source.triangle_count(), 3674);
    let check = |name: &str, bits: Option<u32>| {
        let mesh = import(name).unwrap_or_else(|e| panic!("{e}")).mesh;
        let (l, h) = mesh.bounds();
        let tolerance = step(extent, bits) + 1e-5 * extent;
        assert!(
            (l - lo).abs().max_element() <= tolerance && (h - hi).abs().max_element() <= tolerance,
            "{name}: bounds {l} {h}, the source's {lo} {hi}, allowed {tolerance}"
        );
        mesh
    };
    for (name, bits) in SAME_VERTICES {
        let mesh = check(name, bits);
        assert_eq!(mesh.vertex_count(), source.vertex_count(), "{name}");
        assert_eq!(mesh.triangle_count(), source.triangle_count(), "{name}");
    }
    // At 8 bits the grid step is 0.04 of the bunny's 10 units, still finer
    // than its vertices' spacing: none fall together, the bounds move more.
    let coarse = check("quantize-8.glb", Some(8));
    assert_eq!(coarse.vertex_count(), source.vertex_count());
    // gltf-transform's simplify to half the triangles (error 1 %): fewer
    // vertices, within the source's bounds, still one closed surface.
    let simple = import("simplify.glb").unwrap().mesh;
    let (l, h) = simple.bounds();
    assert!(
        simple.vertex_count() < source.vertex_count() * 3 / 4
            && simple.vertex_count() > source.vertex_count() / 4,
        "{} vertices",
        simple.vertex_count()
    );
    assert!(
        l.cmpge(lo - 1e-5 * extent).all() && h.cmple(hi + 1e-5 * extent).all(),
        "simplify.glb: bounds {l} {h} outside the source's {lo} {hi}"
    );
    assert!(
        (h - l).min_element() > 0.9 * (hi - lo).min_element(),
        "simplify.glb: bounds {l} {h} shrank from the source's {lo} {hi}"
    );
}

/// The CLI's stats for a ring round the top of the bunny's back (y is up),
/// in the file's units, on the file's own vertices.
fn deform(path: &Path) -> serde_json::Value {
    deform_to(path, None)
}

/// [`deform`], the deformed mesh also written to `out`.
fn deform_to(path: &Path, out: Option<&Path>) -> serde_json::Value {
    let ring: Vec<String> = (0..7)
        .map(|k| {
            let a = std::f32::consts::TAU * k as f32 / 7.0;
            format!("{},6.1,{}", 2.0 + 1.1 * a.cos(), 1.2 + 1.1 * a.sin())
        })
        .collect();
    let mut command = Command::new(env!("CARGO_BIN_EXE_plate-sculpt"));
    command.args(["deform", "--input"]).arg(path).args([
        "--boundary",
        &ring.join(";"),
        "--refine",
        "off",
        "--stats",
        "-",
    ]);
    if let Some(out) = out {
        command.arg("--out").arg(out);
    }
    let out = command.output().unwrap();
    assert!(
        out.status.success(),
        "{}: {}",
        path.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
#[ignore = "needs the glTF fixtures in PLATE_SCULPT_GLTF (cargo xtask test makes them)"]
fn the_cli_deforms_each_like_the_source() {
    let source = deform(&dir().join("bunny.glb"));
    let region = source["region_vertices"].as_u64().unwrap();
    let max = source["max_displacement"].as_f64().unwrap();
    assert!(region > 20 && max > 0.0, "{source}");
    for (name, _) in SAME_VERTICES {
        let stats = deform(&dir().join(name));
        assert_eq!(stats["vertices"], source["vertices"], "{name}");
        assert_eq!(stats["region_vertices"].as_u64(), Some(region), "{name}");
        let m = stats["max_displacement"].as_f64().unwrap();
        assert!(
            (m - max).abs() <= 1e-3 * max,
            "{name}: {m}, the source {max}"
        );
    }
    // The simplified bunny deforms too, under the same ring: fewer of its
    // vertices inside, none moving further than the centre's m.
    let simple = deform(&dir().join("simplify.glb"));
    let simple_region = simple["region_vertices"].as_u64().unwrap();
    assert!(
        simple_region > 5 && simple_region < region,
        "simplify.glb: {simple_region} vertices in the region, the source {region}"
    );
    let m: f64 = simple["m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_f64().unwrap().powi(2))
        .sum::<f64>()
        .sqrt();
    let moved = simple["max_displacement"].as_f64().unwrap();
    assert!(
        moved > 0.5 * m && moved <= m * (1.0 + 1e-9),
        "simplify.glb: {moved} against m {m}"
    );
}

/// A GLB of `json` and `bin` (the JSON padded with spaces).
fn glb(json: &str, bin: &[u8]) -> Vec<u8> {
    let mut json = json.as_bytes().to_vec();
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = b"glTF".to_vec();
    for word in [2, total, json.len(), 0x4e4f_534a] {
        out.extend_from_slice(&(word as u32).to_le_bytes());
    }
    out.extend_from_slice(&json);
    for word in [bin.len(), 0x004e_4942] {
        out.extend_from_slice(&(word as u32).to_le_bytes());
    }
    out.extend_from_slice(bin);
    out
}

/// A GLB's JSON chunk and BIN chunk (each file here has both, in that order).
fn chunks(bytes: &[u8]) -> (String, Vec<u8>) {
    let word = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
    let json = 20 + word(12);
    let json_text = String::from_utf8(bytes[20..json].to_vec()).unwrap();
    (json_text, bytes[json + 8..json + 8 + word(json)].to_vec())
}

#[test]
#[ignore = "needs the glTF fixtures in PLATE_SCULPT_GLTF (cargo xtask test makes them)"]
fn an_unknown_extension_and_a_missing_bin_are_refused_by_name() {
    // Draco is read; an extension this program does not know beside it is
    // refused by name.
    let bytes = std::fs::read(dir().join("draco.glb")).expect(NEEDS);
    let (json, bin) = chunks(&bytes);
    let required = r#""extensionsRequired":["KHR_draco_mesh_compression""#;
    assert!(json.contains(required), "{json}");
    let unknown = json.replace(required, &format!("{required},\"EXT_mesh_gpu_instancing\""));
    let refused = io::import(&glb(&unknown, &bin), "instanced.glb")
        .unwrap_err()
        .to_string();
    assert!(
        refused.starts_with(
            "instanced.glb uses something this program does not read: the glTF extension EXT_mesh_gpu_instancing"
        ),
        "{refused}"
    );
    // The .gltf alone, away from its .bin.
    let alone = std::env::temp_dir().join(format!("plate-sculpt-gltf-{}", std::process::id()));
    std::fs::create_dir_all(&alone).unwrap();
    let gltf = alone.join("copy.gltf");
    std::fs::copy(dir().join("copy.gltf"), &gltf).unwrap();
    let bytes = std::fs::read(&gltf).unwrap();
    assert_eq!(
        io::import(&bytes, "copy.gltf").unwrap_err().to_string(),
        "copy.gltf keeps its arrays in copy.bin, which could not be read: \
         only the file itself was given (give its buffer files with it)"
    );
    let out = Command::new(env!("CARGO_BIN_EXE_plate-sculpt"))
        .args(["deform", "--input"])
        .arg(&gltf)
        .args(["--boundary", "0,0,0;1,0,0;0,1,0"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success()
            && stderr.contains("copy.gltf keeps its arrays in copy.bin, which could not be read: "),
        "{stderr}"
    );
    std::fs::remove_dir_all(alone).ok();
}

#[test]
#[ignore = "needs the glTF fixtures in PLATE_SCULPT_GLTF (cargo xtask test makes them)"]
fn the_cli_and_the_page_export_glb_in_the_frame_of_the_files_node() {
    let out = std::env::temp_dir().join(format!("plate-sculpt-frame-{}", std::process::id()));
    std::fs::create_dir_all(&out).unwrap();
    let read = |path: &Path| std::fs::read(path).unwrap();
    // gltf-transform's quantize puts its dequantizing scale and offset on
    // the node; obj2gltf's bunny has none.
    let quantized = dir().join("quantize.glb");
    let frame = io::file_frame(&read(&quantized), "quantize.glb");
    assert!(frame.is_some());
    assert_eq!(
        io::file_frame(&read(&dir().join("bunny.glb")), "bunny.glb"),
        None
    );
    let (from_source, from_quantized) = (out.join("source.glb"), out.join("quantized.glb"));
    deform_to(&dir().join("bunny.glb"), Some(&from_source));
    deform_to(&quantized, Some(&from_quantized));
    assert_eq!(io::file_frame(&read(&from_source), "source.glb"), None);
    assert_eq!(
        io::file_frame(&read(&from_quantized), "quantized.glb"),
        frame
    );
    // Placed by it, the deformed vertices are where the source's are.
    let source = io::import(&read(&from_source), "source.glb").unwrap().mesh;
    let mesh = io::import(&read(&from_quantized), "quantized.glb")
        .unwrap()
        .mesh;
    let (lo, hi) = source.bounds();
    let extent = (hi - lo).max_element();
    assert_eq!(mesh.vertex_count(), source.vertex_count());
    let (l, h) = mesh.bounds();
    let tolerance = step(extent, Some(14)) + 1e-5 * extent;
    assert!(
        (l - lo).abs().max_element() <= tolerance && (h - hi).abs().max_element() <= tolerance,
        "bounds {l} {h}, the source's {lo} {hi}"
    );
    // The page's export (the session's) keeps it too: the scene holds the
    // frame the file was read with.
    let mut session = plate_sculpt::session::Session::new(
        plate_sculpt::geometry::surfaces::BuiltinSurface::Plane,
        plate_sculpt::session::view::Viewport::new(400.0, 300.0, 1.0),
    );
    session
        .import_mesh(&read(&quantized), "quantize.glb")
        .unwrap();
    assert_eq!(session.scene().file_frame(), frame);
    let exported = session.export_mesh("glb").unwrap();
    assert_eq!(io::file_frame(&exported, "page.glb"), frame);
    std::fs::remove_dir_all(out).ok();
}
