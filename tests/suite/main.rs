//! The integration tests, as one test binary with a module a topic: one
//! link of the crate and its dependencies instead of one a file
//! (docs/testing.md lists what each module checks). `cargo test --test
//! suite MODULE` runs one topic; the bunny's tests are ignored without the
//! bunny and run by `cargo test --test suite bunny -- --include-ignored`.

mod axisymmetric;
mod bombs;
mod bunny;
mod cli;
mod closed_form;
mod compare;
mod curved;
mod edges;
mod exact;
mod fuzz_replay;
mod generated;
mod gltf_tools;
mod harmonic;
mod io;
mod io_independent;
mod mapping;
mod paint;
mod presets;
mod properties;
mod regressions;
mod render;
mod support;
mod wild_meshes;

// The fuzz crate's scene target (tests/fuzz/src/scene.rs, included by
// fuzz_replay as it is) names the oracle `crate::oracle`, where the fuzz
// crate's root has it.
use fuzz_replay::oracle;

/// Counts each thread's allocations, so that the bombs' peaks are their own
/// while the other tests of the binary run beside them.
#[global_allocator]
static ALLOCATOR: support::alloc::PerThread = support::alloc::PerThread;
