//! The fuzz targets' committed inputs, run natively through the checks the
//! targets make (`tests/fuzz/src/oracle.rs`, included here as it is): the
//! seeds, and every input that once made a target fail
//! (`tests/fuzz/regressions/TARGET/`), so that a plain `cargo test` keeps
//! each finding fixed without nightly or cargo-fuzz.

#[path = "fuzz/src/oracle.rs"]
#[allow(dead_code)]
mod oracle;

use std::path::Path;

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
    for target in oracle::BYTE_TARGETS {
        let seeds = inputs("seeds", target);
        for (name, bytes) in &seeds {
            oracle::run(target, bytes);
            // The file seeds are all good files: each is read.
            let file = match target {
                "obj" => Some((bytes.clone(), "seed.obj")),
                "stl_ascii" => Some((oracle::stl_ascii_file(bytes), "seed.stl")),
                "stl_binary" => Some((oracle::stl_binary_file(bytes), "seed.stl")),
                "ply_ascii" => Some((oracle::ply_file("ascii", bytes), "seed.ply")),
                "ply_binary_le" => {
                    Some((oracle::ply_file("binary_little_endian", bytes), "seed.ply"))
                }
                "ply_binary_be" => Some((oracle::ply_file("binary_big_endian", bytes), "seed.ply")),
                "glb" => Some((oracle::glb_file(bytes), "seed.glb")),
                _ => None,
            };
            if let Some((file, as_name)) = file {
                if let Err(e) = plate_sculpt::io::import(&file, as_name) {
                    panic!("the {target} seed {name} is refused: {e}");
                }
            }
        }
        counts.push((target, seeds.len()));
    }
    assert_eq!(
        counts,
        [
            ("obj", 9),
            ("stl_ascii", 5),
            ("stl_binary", 7),
            ("ply_ascii", 5),
            ("ply_binary_le", 5),
            ("ply_binary_be", 2),
            ("glb", 14),
            ("link", 11),
        ]
    );
}

#[test]
fn every_input_that_once_failed_passes_its_targets_checks() {
    for target in oracle::BYTE_TARGETS {
        for (_, bytes) in inputs("regressions", target) {
            oracle::run(target, &bytes);
        }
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
