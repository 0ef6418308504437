//! `cargo xtask build | serve | test | bench | dist | fuzz`: the project's
//! own build steps, which install what they need (wasm target, the
//! wasm-bindgen CLI at the version in Cargo.lock, npm packages, Debian's
//! Chromium, the nightly toolchain and cargo-fuzz) before using it.

mod bench;
mod fuzz;
mod lint;
mod package;
mod serve;
mod size;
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
    /// tests in headless Chromium on WebGPU and WebGL2.
    Test,
    /// Measure: the native benchmarks (criterion) and the same steps in
    /// headless Chromium; prints ns/vertex for both.
    Bench,
    /// Write dist/: an optimised static folder to copy to any web server,
    /// and dist/package/, the npm package; prints every file's size, raw
    /// and gzipped.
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
        Command::Build => wasm::build(),
        Command::Serve { port, host } => {
            wasm::build().and_then(|_| serve::serve(&root().join("www"), &host, port))
        }
        Command::Test => test(),
        Command::Bench => bench::run(),
        Command::Dist => wasm::dist().and_then(|dir| size::report(&dir)),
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

fn test() -> Result<(), String> {
    let root = root();
    let browser_tests = root.join("tests/browser");
    // The npm packages come first: the Rust tests read the bunny they hold.
    let bunny = tools::bunny_obj(&root)?;
    lint::rust(&root)?;
    tools::step("Rust tests");
    tools::run(
        tools::cargo()
            .args(["test", "--workspace", "--all-targets"])
            .env("PLATE_SCULPT_BUNNY", &bunny)
            .current_dir(&root),
    )?;
    // The bunny tests are ignored in a plain `cargo test`, which has no bunny.
    tools::run(
        tools::cargo()
            .args([
                "test",
                "--test",
                "suite",
                "bunny",
                "--",
                "--include-ignored",
            ])
            .env("PLATE_SCULPT_BUNNY", &bunny)
            .current_dir(&root),
    )?;
    tools::run(
        tools::cargo()
            .args(["test", "--workspace", "--doc"])
            .current_dir(&root),
    )?;
    // A few seconds each: the seeds, the regressions and what the fuzzer
    // finds from them in that time (the campaign is docs/hardening.md's).
    fuzz::run(
        &root,
        &fuzz::Options {
            seconds: fuzz::SMOKE_SECONDS,
            parallel: 2,
            runs: None,
            target: None,
        },
    )?;
    wasm::build()?;
    lint::types(&root)?;
    let dist = wasm::dist()?;
    tools::step("Sizes of dist/'s files");
    size::report(&dist)?;
    let chromium = tools::ensure_chromium()?;
    let node = |args: &[&str]| {
        let mut command = std::process::Command::new("node");
        command
            .args(args)
            .env("CHROMIUM", &chromium)
            .env("PLATE_SCULPT_WWW", root.join("www"))
            .env("PLATE_SCULPT_DIST", &dist)
            .current_dir(&browser_tests);
        command
    };
    tools::step("Browser tests (headless Chromium: WebGPU and WebGL2)");
    tools::run(&mut node(&[
        "--test",
        "--test-concurrency=1",
        "--test-reporter=spec",
    ]))?;
    tools::step("Budgets: what the browser fetched per page load, gzipped (dist/)");
    tools::run(&mut node(&["budget.mjs"]))?;
    tools::step("First frame (dist/; printed, not asserted)");
    tools::run(&mut node(&["first-frame.mjs"]))?;
    tools::step("All tests passed");
    Ok(())
}
