//! The command line: deform a surface inside a boundary (or load one of the
//! paper's figures) and write the mesh, statistics and point queries; draw
//! the figures as PNG files. A thin shell over `Scene` and the renderer.

#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(not(target_arch = "wasm32"))]
mod deform;
#[cfg(not(target_arch = "wasm32"))]
mod figure;
#[cfg(not(target_arch = "wasm32"))]
mod parse;
#[cfg(not(target_arch = "wasm32"))]
mod settings;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

/// The command line is native only; the browser has its own shell.
#[cfg(target_arch = "wasm32")]
fn main() {}
