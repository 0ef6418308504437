//! `cargo xtask bench`: the criterion benchmarks natively, then the same
//! steps in the browser (www/bench.html in headless Chromium), with the
//! per-vertex figures the README quotes.

use crate::tools;
use std::path::Path;

/// The weights benchmarks and their vertex counts.
const WEIGHTS: [(&str, f64); 4] = [
    ("triangle/65k", 65_536.0),
    ("ellipse64/65k", 65_536.0),
    ("triangle/1M", 1_000_000.0),
    ("ellipse64/1M", 1_000_000.0),
];

pub fn run() -> Result<(), String> {
    let root = crate::root();
    let browser_tests = root.join("tests/browser");
    let bunny = tools::bunny_obj(&root)?;
    tools::step("Native benchmarks (criterion)");
    tools::run(
        tools::cargo()
            .args(["bench", "--bench", "weights", "--bench", "mesh"])
            .args(["--bench", "exact", "--bench", "harmonic"])
            .env("PLATE_SCULPT_BUNNY", &bunny)
            .current_dir(&root),
    )?;
    let criterion = root.join("target/criterion");
    println!("\nboundary -> weights (native, median):");
    for (name, vertices) in WEIGHTS {
        let ns = median_ns(&criterion.join("weights").join(name))?;
        println!(
            "  {name:<14} {vertices:>8} vertices  {:>8.2} ms  {:>6.2} ns/vertex",
            ns / 1e6,
            ns / vertices
        );
    }
    for (name, vertices) in [("sphere-cap/65k", 65_536.0), ("sphere-cap/1M", 1_000_000.0)] {
        let ns = median_ns(&criterion.join("weights-curved").join(name))?;
        println!(
            "  {name:<14} {vertices:>8} vertices  {:>8.2} ms  {:>6.2} ns/vertex (ρ measured on the surface)",
            ns / 1e6,
            ns / vertices
        );
    }
    println!(
        "the exact plate, a disk (native, median of mesh + assemble + analyse + factor + solve):"
    );
    for name in ["16k", "65k", "250k"] {
        let mesh = median_ns(&criterion.join("exact-mesh/disk").join(name))?;
        let solve = median_ns(&criterion.join("exact-solve/disk").join(name))?;
        println!(
            "  {name:<6} triangulate {:>7.1} ms  solve {:>7.1} ms  total {:>7.1} ms",
            mesh / 1e6,
            solve / 1e6,
            (mesh + solve) / 1e6
        );
    }
    println!("slider change (Scene::set_plate + readouts, native, median):");
    for name in ["1k", "1k-exact", "1M", "1M-exact"] {
        let ns = median_ns(&criterion.join("slider").join(name))?;
        println!("  {name:<14} {ns:>8.1} ns per change");
    }
    println!("mesh files (native, median):");
    for name in ["bunny-obj", "1M/obj", "1M/stl", "1M/ply", "1M/glb"] {
        let ns = median_ns(&criterion.join("import").join(name))?;
        println!("  import {name:<10} {:>8.1} ms", ns / 1e6);
    }
    for name in ["bunny", "1M"] {
        let ns = median_ns(&criterion.join("mesh-weights").join(name))?;
        println!("  region weights {name:<6} {:>8.2} ms", ns / 1e6);
    }
    for name in ["100k-of-1M", "1k-of-1M", "copy-1M-positions"] {
        let ns = median_ns(&criterion.join("undo").join(name))?;
        println!("  undo {name:<18} {:>8.2} ms", ns / 1e6);
    }
    crate::wasm::build(&crate::stages::Stages::new(root.join("target/xtask/logs")))?;
    let chromium = tools::ensure_chromium()?;
    tools::step("Browser benchmarks (www/bench.html, headless Chromium)");
    tools::run(
        std::process::Command::new("node")
            .arg("bench.mjs")
            .env("CHROMIUM", &chromium)
            .env("PLATE_SCULPT_WWW", root.join("www"))
            .current_dir(&browser_tests),
    )
}

/// The median point estimate criterion wrote for one benchmark, in ns.
fn median_ns(dir: &Path) -> Result<f64, String> {
    let path = dir.join("new/estimates.json");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let json: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    json["median"]["point_estimate"]
        .as_f64()
        .ok_or_else(|| format!("{} has no median estimate", path.display()))
}
