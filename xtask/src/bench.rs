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
    let mut native = Vec::new();
    for (name, vertices) in WEIGHTS {
        let ns = median_ns(&criterion.join("weights").join(name))?;
        native.push((name, ns / vertices));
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
    let browser = root.join("target/browser-bench.json");
    tools::run(
        std::process::Command::new("node")
            .arg("bench.mjs")
            .env("CHROMIUM", &chromium)
            .env("PLATE_SCULPT_WWW", root.join("www"))
            .env("PLATE_SCULPT_BENCH_JSON", &browser)
            .current_dir(&browser_tests),
    )?;
    print_comparison(&native, &browser)
}

/// The weights side by side: native and in the browser, per vertex, and
/// their ratio (the page's modules are built for size, see
/// docs/performance.md; the target is at most 1.5).
fn print_comparison(native: &[(&str, f64)], browser: &Path) -> Result<(), String> {
    let text = std::fs::read_to_string(browser)
        .map_err(|e| format!("cannot read {}: {e}", browser.display()))?;
    let json: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", browser.display()))?;
    println!("\nboundary -> weights, ns/vertex (median): native, browser, browser / native");
    for &(name, ns) in native {
        let Some(wasm) = json["weights"][name]["nsPerVertex"].as_f64() else {
            println!("  {name:<14} {ns:>8.2}  (not measured in the browser)");
            continue;
        };
        println!("  {name:<14} {ns:>8.2}  {wasm:>8.2}  {:>5.2}", wasm / ns);
    }
    Ok(())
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
