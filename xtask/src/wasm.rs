//! Building the WebAssembly module and its JavaScript glue, for serving
//! (www/pkg) and for shipping (dist/, optimised).

use crate::tools;
use std::path::{Path, PathBuf};

/// Builds the wasm module with the `wasm` profile and runs wasm-bindgen
/// into www/pkg; returns the path of the .wasm file written.
///
/// The library is built as a cdylib alone (`cargo rustc --crate-type
/// cdylib`): with both crate types, as Cargo.toml lists them for the tests,
/// link-time optimisation does not apply, and it is worth a fifth of the
/// module's size.
pub fn build() -> Result<PathBuf, String> {
    let root = crate::root();
    let module = compile(&root)?;
    bindgen(&root, &module, &root.join("www/pkg"), false)
}

fn compile(root: &Path) -> Result<PathBuf, String> {
    tools::ensure_wasm_target()?;
    tools::step("Building the WebAssembly module");
    // Panic locations name source files: shorten the paths to the crate's
    // name and the registry's crate folders, which also keeps this
    // machine's folders out of the shipped module.
    let registry = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))
        .map(|home| home.join("registry/src"));
    let mut flags = vec![format!(
        "--remap-path-prefix={}=plate-sculpt",
        root.display()
    )];
    for index in registry
        .and_then(|r| std::fs::read_dir(r).ok())
        .into_iter()
        .flatten()
        .flatten()
    {
        flags.push(format!(
            "--remap-path-prefix={}=crates",
            index.path().display()
        ));
    }
    if let Some(rustup) = std::env::var_os("RUSTUP_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".rustup")))
    {
        flags.push(format!("--remap-path-prefix={}=rustup", rustup.display()));
    }
    // For every crate of the module, not just ours: the encoded form of
    // RUSTFLAGS, keeping whatever the caller set.
    let mut all: Vec<String> = std::env::var("RUSTFLAGS")
        .map(|f| f.split_whitespace().map(String::from).collect())
        .unwrap_or_default();
    all.extend(flags);
    tools::run(
        tools::cargo()
            .args([
                "rustc",
                "--lib",
                "--package",
                "plate-sculpt",
                "--crate-type",
                "cdylib",
            ])
            .args(["--target", "wasm32-unknown-unknown", "--profile", "wasm"])
            .env_remove("RUSTFLAGS")
            .env("CARGO_ENCODED_RUSTFLAGS", all.join("\u{1f}"))
            .current_dir(root),
    )?;
    Ok(root.join("target/wasm32-unknown-unknown/wasm/plate_sculpt.wasm"))
}

fn bindgen(root: &Path, module: &Path, out_dir: &Path, strip: bool) -> Result<PathBuf, String> {
    let wasm_bindgen = tools::ensure_wasm_bindgen(root)?;
    let mut command = std::process::Command::new(&wasm_bindgen);
    command.args(["--target", "web"]);
    if strip {
        command.args(["--remove-name-section", "--remove-producers-section"]);
    }
    tools::run(command.arg("--out-dir").arg(out_dir).arg(module))?;
    let built = out_dir.join("plate_sculpt_bg.wasm");
    let size = std::fs::metadata(&built).map(|m| m.len()).unwrap_or(0);
    eprintln!("wrote {} ({:.2} MB)", built.display(), size as f64 / 1e6);
    Ok(built)
}

/// The files of www/ that make the product (the benchmark page, the gallery
/// and the README's screenshot stay behind).
pub const SHIPPED: [&str; 17] = [
    "index.html",
    "embed.html",
    "embed.js",
    "main.js",
    "controls.js",
    "link.js",
    "teaching.js",
    "plate-sculpt.js",
    "plate-sculpt.d.ts",
    "view.js",
    "element.js",
    "gestures.js",
    "format.js",
    "loader.js",
    "style.css",
    "plate-sculpt.css",
    "favicon.svg",
];

/// Writes dist/: the page, its scripts and styles, and the wasm module
/// optimised with binaryen's wasm-opt (the npm package; Debian's wasm-opt
/// breaks the module). Returns dist/'s path.
pub fn dist() -> Result<PathBuf, String> {
    let root = crate::root();
    let module = compile(&root)?;
    let dist = root.join("dist");
    if dist.exists() {
        std::fs::remove_dir_all(&dist)
            .map_err(|e| format!("cannot clear {}: {e}", dist.display()))?;
    }
    let pkg = dist.join("pkg");
    std::fs::create_dir_all(&pkg).map_err(|e| format!("cannot create {}: {e}", pkg.display()))?;
    let bound = bindgen(&root, &module, &pkg, true)?;
    let tools_dir = root.join("xtask");
    tools::ensure_npm_packages(&tools_dir)?;
    tools::step("Optimising the module (wasm-opt -Oz)");
    let optimised = pkg.join("plate_sculpt_bg.opt.wasm");
    tools::run(
        std::process::Command::new(tools_dir.join("node_modules/binaryen/bin/wasm-opt"))
            .args([
                "-Oz",
                "--enable-bulk-memory",
                "--enable-nontrapping-float-to-int",
                "--enable-sign-ext",
            ])
            .args([
                "--enable-mutable-globals",
                "--enable-reference-types",
                "--enable-multivalue",
            ])
            .arg(&bound)
            .arg("-o")
            .arg(&optimised),
    )?;
    std::fs::rename(&optimised, &bound)
        .map_err(|e| format!("cannot move the optimised module: {e}"))?;
    for name in SHIPPED {
        let from = root.join("www").join(name);
        std::fs::copy(&from, dist.join(name))
            .map_err(|e| format!("cannot copy {}: {e}", from.display()))?;
    }
    tools::step("Minifying the scripts (terser)");
    let scripts = SHIPPED
        .iter()
        .filter(|n| n.ends_with(".js"))
        .map(|n| dist.join(n))
        .chain([pkg.join("plate_sculpt.js")]);
    for script in scripts {
        tools::run(
            std::process::Command::new(tools_dir.join("node_modules/.bin/terser"))
                .arg(&script)
                .args(["--module", "--compress", "--mangle", "--output"])
                .arg(&script),
        )?;
    }
    Ok(dist)
}
