//! Building the WebAssembly modules and their JavaScript glue, for serving
//! (www/pkg) and for shipping (dist/, optimised, with dist/package/).
//!
//! There are two builds of the same crate with the same API: WebGPU only
//! (the default `webgpu` feature: no wgpu-core, no naga), which browsers
//! with WebGPU load, and WebGL2 only (the `webgl` feature), the fallback.
//! www/loader.js picks one per page.

use crate::stages::Stages;
use crate::tools;
use std::path::{Path, PathBuf};

/// One build of the module: its cargo profile and feature flags, and the name
/// wasm-bindgen gives its files (`pkg/<name>.js`, `pkg/<name>_bg.wasm`).
#[derive(Clone, Copy)]
pub struct Build {
    /// What the size report calls it.
    pub label: &'static str,
    profile: &'static str,
    features: &'static [&'static str],
    /// Extra compiler flags (the solver's SIMD).
    rustflags: &'static [&'static str],
    /// wasm-opt's level: -Oz for the pages, -O3 for the solver.
    opt: &'static str,
    /// The file names' stem.
    pub name: &'static str,
}

/// The page's modules: the WebGPU-only build and the WebGL2 one.
pub const BUILDS: [Build; 2] = [
    Build {
        label: "WebGPU only",
        profile: "wasm",
        features: &["--no-default-features", "--features", "webgpu"],
        rustflags: &[],
        opt: "-Oz",
        name: "plate_sculpt",
    },
    Build {
        label: "WebGL2",
        profile: "wasm-webgl2",
        features: &["--no-default-features", "--features", "webgl"],
        rustflags: &[],
        opt: "-Oz",
        name: "plate_sculpt_webgl2",
    },
];

/// The solver worker's module (the `worker` feature: the solves, no
/// renderer), fetched by www/solver-worker.js the first time a region needs
/// a solve. Built with SIMD (every browser with WebGPU or WebGL2 here runs
/// it; it speeds the factorisation by about a tenth).
pub const SOLVER: Build = Build {
    label: "solver worker",
    profile: "wasm-solver",
    features: &["--no-default-features", "--features", "worker"],
    rustflags: &["-Ctarget-feature=+simd128"],
    opt: "-O3",
    name: "plate_sculpt_solver",
};

/// Every module: the pages' and the solver's.
pub fn all_builds() -> impl Iterator<Item = Build> {
    BUILDS.into_iter().chain([SOLVER])
}

/// Builds the modules with their profiles and runs wasm-bindgen into
/// www/pkg.
pub fn build(stages: &Stages) -> Result<(), String> {
    let root = crate::root();
    let modules = compile_all(&root, stages)?;
    stages.run("wasm-bindgen into www/pkg", || {
        for (build, module) in &modules {
            bindgen(&root, module, &root.join("www/pkg"), *build, false)?;
        }
        Ok(())
    })
}

/// Compiles every module, side by side, and installs the wasm-bindgen CLI
/// meanwhile if it is missing: a module's last steps (link-time
/// optimisation, one codegen unit) use one core, and each build has its
/// own profile folders, so they do not wait on each other's lock. Returns
/// each build with its module's path.
///
/// The library is built as a cdylib (`cargo rustc --crate-type cdylib`;
/// Cargo.toml lists only the rlib the native builds use): alone, as with
/// both crate types link-time optimisation does not apply, and it is worth
/// a fifth of the module's size.
///
/// rustc alone compiles them, never clippy's driver: the driver turns MIR
/// optimisations off (`-Zmir-opt-level=0`, for its lints), which made each
/// page's module about 950 B larger gzipped than the one `cargo xtask
/// build` ships, so budgets measured on it measured another module.
pub fn compile_all(root: &Path, stages: &Stages) -> Result<Vec<(Build, PathBuf)>, String> {
    tools::ensure_wasm_target()?;
    std::thread::scope(|scope| {
        let bindgen_cli = scope.spawn(|| {
            stages.logged("wasm-bindgen CLI (installed if missing)", || {
                tools::ensure_wasm_bindgen(root).map(|_| ())
            })
        });
        let builds: Vec<_> = all_builds()
            .map(|build| {
                scope.spawn(move || {
                    stages.logged(&format!("wasm build: {}", build.label), || {
                        compile(root, build).map(|module| (build, module))
                    })
                })
            })
            .collect();
        let modules = builds
            .into_iter()
            .map(|b| b.join().expect("a build thread does not panic"))
            .collect::<Vec<_>>();
        let cli = bindgen_cli
            .join()
            .expect("the install thread does not panic");
        let modules = first_error(modules)?;
        cli.map(|()| modules)
    })
}

/// The values, or the first error that is not a stop caused by another.
pub fn first_error<T>(results: Vec<Result<T, String>>) -> Result<Vec<T>, String> {
    let mut values = Vec::new();
    let mut stopped = None;
    for result in results {
        match result {
            Ok(value) => values.push(value),
            Err(e) if e == tools::STOPPED => stopped = Some(e),
            Err(e) => return Err(e),
        }
    }
    match stopped {
        Some(e) => Err(e),
        None => Ok(values),
    }
}

fn compile(root: &Path, build: Build) -> Result<PathBuf, String> {
    tools::step(&format!(
        "Building the WebAssembly module: {} ({})",
        build.label, build.name
    ));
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
    all.extend(build.rustflags.iter().map(|f| f.to_string()));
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
            .args([
                "--target",
                "wasm32-unknown-unknown",
                "--profile",
                build.profile,
            ])
            .args(build.features)
            .env_remove("RUSTFLAGS")
            .env("CARGO_ENCODED_RUSTFLAGS", all.join("\u{1f}"))
            .current_dir(root),
    )?;
    Ok(root
        .join("target/wasm32-unknown-unknown")
        .join(build.profile)
        .join("plate_sculpt.wasm"))
}

/// wasm-bindgen on `module` into `out_dir` (`strip`: without the name and
/// producers sections, for dist/); returns the bound module's path.
pub fn bindgen(
    root: &Path,
    module: &Path,
    out_dir: &Path,
    build: Build,
    strip: bool,
) -> Result<PathBuf, String> {
    let wasm_bindgen = tools::ensure_wasm_bindgen(root)?;
    let mut command = std::process::Command::new(&wasm_bindgen);
    command.args(["--target", "web", "--out-name", build.name]);
    if strip {
        command.args(["--remove-name-section", "--remove-producers-section"]);
    }
    tools::run(command.arg("--out-dir").arg(out_dir).arg(module))?;
    let built = out_dir.join(format!("{}_bg.wasm", build.name));
    let size = std::fs::metadata(&built).map(|m| m.len()).unwrap_or(0);
    tools::say(&format!(
        "wrote {} ({:.2} MB)",
        built.display(),
        size as f64 / 1e6
    ));
    Ok(built)
}

/// The files of www/ that make the product (the benchmark page, the gallery
/// and the README's screenshot stay behind).
pub const SHIPPED: [&str; 28] = [
    "index.html",
    "embed.html",
    "embed.js",
    "main.js",
    "controls.js",
    "controls.generated.js",
    "link.js",
    "teaching.js",
    "plate-sculpt.js",
    "plate-sculpt.d.ts",
    "view.js",
    "element.js",
    "fetch-mesh.js",
    "meshopt.js",
    "meshopt-decoder.js",
    "draco.js",
    "draco-decoder.js",
    "draco-decoder.wasm",
    "gestures.js",
    "format.js",
    "loader.js",
    "solver.js",
    "solver-worker.js",
    "style.css",
    "plate-sculpt.css",
    "favicon.svg",
    // embed.html's posters.
    "figures/fig5c.png",
    "figures/fig3.png",
];

/// Writes dist/: the pages, their scripts and styles, both wasm modules
/// optimised with binaryen's wasm-opt (the npm package; Debian's wasm-opt
/// breaks the module), the scripts minified by terser, and the npm package
/// (dist/package/). Returns dist/'s path.
pub fn dist(stages: &Stages) -> Result<PathBuf, String> {
    let root = crate::root();
    let modules = compile_all(&root, stages)?;
    stages.run("dist/: wasm-opt, terser, npm package", || {
        package(&root, &modules)
    })
}

/// dist/ from the compiled `modules` (see `dist`); the modules are
/// optimised side by side.
pub fn package(root: &Path, modules: &[(Build, PathBuf)]) -> Result<PathBuf, String> {
    let dist = root.join("dist");
    if dist.exists() {
        std::fs::remove_dir_all(&dist)
            .map_err(|e| format!("cannot clear {}: {e}", dist.display()))?;
    }
    let pkg = dist.join("pkg");
    std::fs::create_dir_all(&pkg).map_err(|e| format!("cannot create {}: {e}", pkg.display()))?;
    let tools_dir = root.join("xtask");
    tools::ensure_npm_packages(&tools_dir)?;
    let optimised = std::thread::scope(|scope| {
        let jobs: Vec<_> = modules
            .iter()
            .map(|(build, module)| {
                let (pkg, tools_dir, context) = (&pkg, &tools_dir, tools::inherit());
                scope.spawn(move || {
                    context.apply(|| {
                        let bound = bindgen(root, module, pkg, *build, true)?;
                        tools::step(&format!(
                            "Optimising the module: {} (wasm-opt {})",
                            build.label, build.opt
                        ));
                        optimise(tools_dir, &bound, build.opt)
                    })
                })
            })
            .collect();
        jobs.into_iter()
            .map(|j| j.join().expect("an optimiser thread does not panic"))
            .collect::<Vec<_>>()
    });
    first_error(optimised)?;
    std::fs::create_dir_all(dist.join("figures"))
        .map_err(|e| format!("cannot create dist/figures: {e}"))?;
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
        .chain(all_builds().map(|b| pkg.join(format!("{}.js", b.name))));
    for script in scripts {
        tools::run(
            std::process::Command::new(tools_dir.join("node_modules/.bin/terser"))
                .arg(&script)
                .args(["--module", "--compress", "--mangle", "--output"])
                .arg(&script),
        )?;
    }
    crate::package::write(root, &dist)?;
    Ok(dist)
}

/// `wasm-opt` at `level` on `module`, in place.
fn optimise(tools_dir: &Path, module: &Path, level: &str) -> Result<(), String> {
    let optimised = module.with_extension("opt.wasm");
    tools::run(
        std::process::Command::new(tools_dir.join("node_modules/binaryen/bin/wasm-opt"))
            .args([
                level,
                "--enable-simd",
                "--enable-bulk-memory",
                "--enable-nontrapping-float-to-int",
                "--enable-sign-ext",
            ])
            .args([
                "--enable-mutable-globals",
                "--enable-reference-types",
                "--enable-multivalue",
            ])
            .arg(module)
            .arg("-o")
            .arg(&optimised),
    )?;
    std::fs::rename(&optimised, module)
        .map_err(|e| format!("cannot move the optimised module: {e}"))
}
