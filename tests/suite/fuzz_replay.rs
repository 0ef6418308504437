//! The fuzz targets' committed inputs, run natively through the checks the
//! targets make (`tests/fuzz/src/oracle.rs`, included here as it is): the
//! seeds, and every input that once made a target fail
//! (`tests/fuzz/regressions/TARGET/`), so that a plain `cargo test` keeps
//! each finding fixed without nightly or cargo-fuzz. The scene target's
//! edits (`tests/fuzz/src/scene.rs`) are included too.

#[path = "../fuzz/src/oracle.rs"]
#[allow(dead_code)]
pub(crate) mod oracle;
#[path = "../fuzz/src/scene.rs"]
mod scene;

use arbitrary::{Arbitrary, Unstructured};

use std::path::Path;

/// The targets that take bytes, by name: every file of
/// `tests/fuzz/fuzz_targets/` but the scene target (which takes edits).
fn byte_targets() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz/fuzz_targets");
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let path = e.unwrap().path();
            let stem = path.file_stem()?.to_str()?.to_string();
            (path.extension()? == "rs" && stem != "scene").then_some(stem)
        })
        .collect();
    names.sort();
    names
}

/// The files of `tests/fuzz/{kind}/{target}`, by name.
fn inputs(kind: &str, target: &str) -> Vec<(String, Vec<u8>)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz")
        .join(kind)
        .join(target);
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return Vec::new();
    };
    let mut files: Vec<(String, Vec<u8>)> = entries
        .map(|e| {
            let path = e.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&path).unwrap())
        })
        .collect();
    files.sort();
    files
}

#[test]
fn every_seed_passes_its_targets_checks_and_every_file_seed_is_read() {
    let mut counts = Vec::new();
    for target in &byte_targets() {
        let seeds = inputs("seeds", target);
        for (name, bytes) in &seeds {
            oracle::run(target, bytes);
            // The file seeds are all good files: each is read.
            if let Some((file, as_name)) = oracle::file(target, bytes)
                && let Err(e) = plate_sculpt::io::import(&file, as_name)
            {
                panic!("the {target} seed {name} is refused: {e}");
            }
        }
        counts.push((target.clone(), seeds.len()));
    }
    let expected = [
        ("glb", 19),
        ("gltf", 2),
        ("link", 11),
        ("obj", 9),
        ("ply_ascii", 5),
        ("ply_binary_be", 2),
        ("ply_binary_le", 5),
        ("stl_ascii", 5),
        ("stl_binary", 7),
    ];
    assert_eq!(counts, expected.map(|(t, n)| (t.to_string(), n)));
}

#[test]
fn every_input_that_once_failed_passes_its_targets_checks() {
    for target in &byte_targets() {
        for (_, bytes) in inputs("regressions", target) {
            oracle::run(target, &bytes);
        }
    }
    // The scene target's inputs are edits, decoded as libFuzzer's
    // `fuzz_target!` decodes them.
    let scenes = inputs("regressions", "scene");
    assert!(!scenes.is_empty());
    for (name, bytes) in scenes {
        let edits = Vec::<scene::Edit>::arbitrary_take_rest(Unstructured::new(&bytes))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        scene::run(&edits);
    }
}

#[test]
fn links_that_are_refused_say_so_in_the_links_terms() {
    // A seed of each kind of refusal the link target starts from.
    for (link, says) in [
        ("E=1&E=2", "the link's scene gives \"E\" twice"),
        (
            "cam=0,0,-1",
            "the link's scene has a bad cam: its zoom must be positive",
        ),
    ] {
        let err = plate_sculpt::scene::SceneSpec::from_link(link).unwrap_err();
        assert_eq!(err.to_string(), says);
        oracle::check_link(link);
    }
}
