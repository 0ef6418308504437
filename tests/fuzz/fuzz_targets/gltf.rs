//! The `gltf` target: see `oracle::run` for what it makes of its bytes and checks.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    plate_sculpt_fuzz::init();
    plate_sculpt_fuzz::oracle::run("gltf", data);
});
