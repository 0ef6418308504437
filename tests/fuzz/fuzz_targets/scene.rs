//! The `scene` target: a list of edits on a scene, checked after each (see
//! `plate_sculpt_fuzz::scene`).
#![no_main]

libfuzzer_sys::fuzz_target!(|edits: Vec<plate_sculpt_fuzz::scene::Edit>| {
    plate_sculpt_fuzz::init();
    plate_sculpt_fuzz::scene::run(&edits);
});
