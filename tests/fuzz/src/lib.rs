//! The checks behind plate-sculpt's fuzz targets (`fuzz_targets/`): what
//! each byte-level target makes of its input and checks ([`oracle`]), the
//! scene target's edits ([`scene`]), and the allocator that caps every
//! target's memory at 2 GiB ([`alloc`]).

pub mod alloc;
pub mod oracle;
pub mod scene;

/// The most memory any input may take: what the readers promise for files
/// up to the 256 MiB limit.
pub const MEMORY_CAP: usize = 2 << 30;

#[global_allocator]
static ALLOCATOR: alloc::Counting = alloc::Counting;

/// Caps the memory (once per process; every target calls it first).
pub fn init() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| alloc::Counting::cap(MEMORY_CAP));
}
