//! `cargo xtask build | serve | test | bench | dist | fuzz`: the project's
//! own build steps, which install what they need (wasm target, the
//! wasm-bindgen CLI at the version in Cargo.lock, npm packages, Debian's
//! Chromium, the nightly toolchain and cargo-fuzz) before using it.

mod bench;
mod fuzz;
mod lint;
mod package;
mod python;
mod serve;
mod size;
mod stages;
mod test;
mod tools;
mod wasm;

use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "cargo xtask", about = "Build, serve and test plate-sculpt")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Build both WebAssembly modules (WebGPU only, and WebGL2) into www/pkg.
    Build,
    /// Build, then serve www/ over HTTP.
    Serve {
        /// Port to listen on.
        #[arg(long, default_value_t = 8080)]
        port: u16,
        /// Address to listen on (0.0.0.0 to reach it from other machines).
        #[arg(long, default_value = "127.0.0.1")]
        host: String,
    },
    /// Run every test: the lint gate (rustfmt, clippy natively and for
    /// wasm32, the TypeScript check of www/), Rust (unit, integration, CLI,
    /// benchmarks once), a few seconds of every fuzz target and the browser
    /// tests in headless Chromium on WebGPU and WebGL2; prints how long each
    /// stage took. With --suite or --backend, the quick loop: only the
    /// modules into www/pkg and those browser suites.
    Test {
        /// Only this browser suite (tests/browser/NAME.test.mjs), from www/.
        #[arg(long)]
        suite: Option<String>,
        /// Only this backend in the browser suites.
        #[arg(long, value_enum)]
        backend: Option<test::Backend>,
        /// Browser suites run at the same time.
        #[arg(long, default_value_t = test::SUITES_AT_ONCE)]
        suites_at_once: usize,
        /// Only the Python package's lane: its environments, its wheel and
        /// pytest on tests/python.
        #[arg(long, conflicts_with_all = ["suite", "backend"])]
        python: bool,
    },
    /// Measure: the native benchmarks (criterion) and the same steps in
    /// headless Chromium; prints ns/vertex for both.
    Bench,
    /// Write dist/: an optimised static folder to copy to any web server,
    /// dist/package/, the npm package, and dist/python/, the Python
    /// package's wheel; prints every file's size, raw and gzipped.
    Dist,
    /// Fuzz the file readers, the link parser and the scene's edits
    /// (cargo fuzz on nightly, both installed when missing).
    Fuzz {
        /// Seconds each target runs (0: each input of the corpora once).
        #[arg(long, default_value_t = 20)]
        seconds: u64,
        /// Targets run at the same time.
        #[arg(long, default_value_t = 1)]
        parallel: usize,
        /// Stop each target after this many executions if sooner.
        #[arg(long)]
        runs: Option<u64>,
        /// One target (obj, stl_ascii, stl_binary, ply_ascii, ply_binary_le,
        /// ply_binary_be, glb, link, scene); all when left out.
        target: Option<String>,
    },
}

/// The workspace root (the parent of this crate's directory).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives inside the workspace")
        .to_path_buf()
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Build => timed(wasm::build),
        Command::Serve { port, host } => {
            timed(wasm::build).and_then(|_| serve::serve(&root().join("www"), &host, port))
        }
        Command::Test {
            suite,
            backend,
            suites_at_once,
            python,
        } => test::run(&test::Options {
            suite,
            backend,
            at_once: suites_at_once,
            python,
        }),
        Command::Bench => bench::run(),
        Command::Dist => timed(|stages| {
            let dir = wasm::dist(stages)?;
            // After the site: writing dist/ clears it.
            stages.run("dist/python: the wheel (maturin, release)", || {
                python::wheel(
                    &root(),
                    &dir.join("python"),
                    python::Profile::Release,
                    Some(&dir),
                )
            })?;
            Ok(dir)
        })
        .and_then(|dir| size::report(&dir)),
        Command::Fuzz {
            seconds,
            parallel,
            runs,
            target,
        } => fuzz::run(
            &root(),
            &fuzz::Options {
                seconds,
                parallel,
                runs,
                target,
            },
        ),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::FAILURE
        }
    }
}

/// Runs `work` as stages and prints their table.
fn timed<T>(work: impl FnOnce(&stages::Stages) -> Result<T, String>) -> Result<T, String> {
    let stages = stages::Stages::new(root().join("target/xtask/logs"));
    let result = work(&stages);
    eprintln!("\n{}", stages.table());
    result
}
