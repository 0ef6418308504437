//! Building the WebAssembly module and its JavaScript glue into www/pkg.

use crate::tools;
use std::path::PathBuf;

/// Builds the wasm module with the `wasm` profile and runs wasm-bindgen;
/// returns the path of the .wasm file written.
pub fn build() -> Result<PathBuf, String> {
    let root = crate::root();
    tools::ensure_wasm_target()?;
    let wasm_bindgen = tools::ensure_wasm_bindgen(&root)?;
    tools::step("Building the WebAssembly module");
    tools::run(
        tools::cargo()
            .args([
                "build",
                "--lib",
                "--package",
                "plate-sculpt",
                "--target",
                "wasm32-unknown-unknown",
                "--profile",
                "wasm",
            ])
            .current_dir(&root),
    )?;
    let module = root.join("target/wasm32-unknown-unknown/wasm/plate_sculpt.wasm");
    let out_dir = root.join("www/pkg");
    tools::run(
        std::process::Command::new(&wasm_bindgen)
            .args(["--target", "web", "--no-typescript", "--out-dir"])
            .arg(&out_dir)
            .arg(&module),
    )?;
    let built = out_dir.join("plate_sculpt_bg.wasm");
    let size = std::fs::metadata(&built).map(|m| m.len()).unwrap_or(0);
    eprintln!("wrote {} ({:.2} MB)", built.display(), size as f64 / 1e6);
    Ok(built)
}
