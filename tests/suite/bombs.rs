//! Allocation bombs: files whose headers claim far more than they hold, or
//! that make a little data count many times, each refused with its message
//! and without reserving what it claims. The peak is measured by the
//! binary's counting allocator (`support::alloc`, which counts each thread
//! on its own, so the other tests running beside these do not count) and
//! asserted with a generous bound; the times are measured and written in
//! docs/hardening.md, not asserted. Files that once took quadratic time
//! have the work bounded instead: the welder's comparisons.
//!
//! `cargo test --release --test suite bombs -- --ignored --nocapture` also
//! reads the largest files the limits accept and prints their peaks.

use crate::support::alloc::PerThread;
use plate_sculpt::io::{self, MAX_LISTED_VERTICES, MAX_TRIANGLES, MeshFormat};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

const MIB: usize = 1 << 20;

/// Imports `bytes` as `name`: the message (or the counts, if accepted), the
/// peak of memory above what was live before, and the time taken.
fn measure(bytes: &[u8], name: &str) -> (Result<String, String>, usize, f64) {
    let live = PerThread::live();
    PerThread::reset_peak();
    let start = Instant::now();
    let outcome = io::import(bytes, name).map(|i| {
        format!(
            "{} vertices, {} triangles",
            i.mesh.vertex_count(),
            i.mesh.triangle_count()
        )
    });
    let seconds = start.elapsed().as_secs_f64();
    let peak = (PerThread::peak() - live).max(0) as usize;
    println!(
        "{name}: {} bytes, {:.3} s, peak {:.1} MiB: {}",
        bytes.len(),
        seconds,
        peak as f64 / MIB as f64,
        match &outcome {
            Ok(counts) => counts.clone(),
            Err(e) => e.to_string(),
        }
    );
    (outcome.map_err(|e| e.to_string()), peak, seconds)
}

/// Asserts that `bytes` is refused with `message` within `mib` MiB.
#[track_caller]
fn refused(bytes: &[u8], name: &str, message: &str, mib: usize) {
    let (outcome, peak, _) = measure(bytes, name);
    assert_eq!(outcome, Err(message.to_string()));
    assert!(
        peak <= mib * MIB,
        "{name} took {:.1} MiB to refuse",
        peak as f64 / MIB as f64
    );
}

fn ply_header(format: &str, vertices: u64, vertex_type: &str, faces: u64, index: &str) -> Vec<u8> {
    format!(
        "ply\nformat {format} 1.0\nelement vertex {vertices}\nproperty {vertex_type} x\n\
         property {vertex_type} y\nproperty {vertex_type} z\nelement face {faces}\n\
         property list uchar {index} vertex_indices\nend_header\n"
    )
    .into_bytes()
}

/// A binary little-endian triangle (three float vertices, one face) after
/// `header`, with `index` as the face's last corner.
fn ply_triangle(mut bytes: Vec<u8>, index: u32) -> Vec<u8> {
    for c in [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        bytes.extend_from_slice(&c.to_le_bytes());
    }
    bytes.push(3);
    for i in [0, 1, index] {
        bytes.extend_from_slice(&i.to_le_bytes());
    }
    bytes
}

/// A GLB of `json` (padded) and `bin`.
fn glb(json: &str, bin: &[u8]) -> Vec<u8> {
    let mut json = json.as_bytes().to_vec();
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(bin);
    out
}

#[test]
fn a_ply_announcing_four_billion_vertices() {
    let bytes = ply_triangle(
        ply_header("binary_little_endian", 4_000_000_000, "float", 1, "uint"),
        2,
    );
    refused(
        &bytes,
        "billions.ply",
        "billions.ply ends early: its header announces 4000000000 vertices (48000000000 bytes) \
         but only 49 bytes are left for them",
        1,
    );
}

#[test]
fn an_ascii_ply_announcing_two_billion_faces() {
    let mut bytes = ply_header("ascii", 3, "float", 2_000_000_000, "int");
    bytes.extend_from_slice(b"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    refused(
        &bytes,
        "faces.ply",
        "faces.ply ends early: its header announces 2000000000 faces but only 9 bytes are left for them",
        1,
    );
}

#[test]
fn a_binary_stl_counting_two_to_the_31_triangles() {
    let mut bytes = vec![b' '; 80];
    bytes.extend_from_slice(&(1u32 << 31).to_le_bytes());
    bytes.extend_from_slice(&[0; 50]);
    refused(
        &bytes,
        "count.stl",
        "count.stl ends early: its header announces 2147483648 triangles (107374182484 bytes) \
         but the file has 134 bytes",
        1,
    );
}

#[test]
fn a_glb_accessor_of_a_billion_vertices_in_36_bytes() {
    let json = r#"{"asset":{"version":"2.0"},"buffers":[{"byteLength":36}],
        "bufferViews":[{"buffer":0,"byteLength":36}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":1000000000,"type":"VEC3"}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}]}"#;
    refused(
        &glb(json, &[0; 36]),
        "billion.glb",
        "billion.glb is not a valid GLB file: accessor 0 needs 12000000000 bytes of buffer view 0, \
         which has 36",
        1,
    );
}

#[test]
fn an_obj_face_of_1_2_million_corners() {
    // Three vertices, and one face through vertices 1 to 1 200 000.
    let mut obj = String::from("v 0 0 0\nv 1 0 0\nv 0 1 0\nf");
    for i in 1..=1_200_000 {
        obj += &format!(" {i}");
    }
    obj.push('\n');
    refused(
        obj.as_bytes(),
        "corners.obj",
        "corners.obj: face 1 refers to vertex 4 but the file has 3 vertices",
        128,
    );
}

#[test]
fn an_index_of_four_billion() {
    let bytes = ply_triangle(
        ply_header("binary_little_endian", 3, "float", 1, "uint"),
        4_000_000_000,
    );
    refused(
        &bytes,
        "index.ply",
        "index.ply: face 1 refers to vertex 4000000000 but the file has 3 vertices",
        1,
    );
    refused(
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4000000000\n",
        "index.obj",
        "index.obj: face 1 refers to vertex 4000000000 but the file has 3 vertices",
        1,
    );
}

// The bombs below were found by trying as an attacker would, beyond the six
// above: each held far more than 2 GiB before the readers counted what a file
// lists, not only what it claims.

#[test]
fn a_ply_of_one_byte_coordinates_lists_too_many_vertices() {
    // 3 bytes a vertex: 256 MiB would list 89 million vertices, 1 GiB of
    // positions (2.4 GiB while the array grows); one more than the limit
    // is refused before any is read.
    let n = MAX_LISTED_VERTICES + 1;
    let mut bytes = ply_header("binary_little_endian", n as u64, "uchar", 1, "uint");
    bytes.resize(bytes.len() + 3 * n, 0);
    bytes.push(3);
    for i in [0u32, 1, 2] {
        bytes.extend_from_slice(&i.to_le_bytes());
    }
    refused(
        &bytes,
        "bytes.ply",
        &format!(
            "bytes.ply lists more than {MAX_LISTED_VERTICES} vertices (before equal ones are joined), \
             the most this program reads"
        ),
        1,
    );
}

#[test]
fn a_glb_strip_of_byte_indices_is_refused_before_it_is_read() {
    // One byte an index, a triangle an index: 256 MiB would make 268 million
    // triangles (4.3 GiB of indices and corners) before the count was checked.
    let indices = MAX_TRIANGLES + 3;
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"buffers":[{{"byteLength":{total}}}],
        "bufferViews":[{{"buffer":0,"byteLength":36}},{{"buffer":0,"byteOffset":36,"byteLength":{indices}}}],
        "accessors":[{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}},
                     {{"bufferView":1,"componentType":5121,"count":{indices},"type":"SCALAR"}}],
        "meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"indices":1,"mode":5}}]}}]}}"#,
        total = 36 + indices
    );
    let mut bin = vec![0u8; 36 + indices];
    bin[12..16].copy_from_slice(&1.0f32.to_le_bytes());
    refused(
        &glb(&json, &bin),
        "strip.glb",
        &format!(
            "strip.glb has more than {MAX_TRIANGLES} triangles, the most this program handles"
        ),
        1,
    );
}

#[test]
fn a_glb_whose_primitives_all_use_one_accessor() {
    // 120 000 vertices (1.4 MiB) used by 101 primitives would list 12.1
    // million; each primitive counts, and the one past the limit is refused.
    let vertices = 120_000;
    let primitive = r#"{"attributes":{"POSITION":0},"indices":1}"#;
    let primitives = vec![primitive; 101].join(",");
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"buffers":[{{"byteLength":{total}}}],
        "bufferViews":[{{"buffer":0,"byteLength":{positions}}},{{"buffer":0,"byteOffset":{positions},"byteLength":12}}],
        "accessors":[{{"bufferView":0,"componentType":5126,"count":{vertices},"type":"VEC3"}},
                     {{"bufferView":1,"componentType":5125,"count":3,"type":"SCALAR"}}],
        "meshes":[{{"primitives":[{primitives}]}}]}}"#,
        positions = 12 * vertices,
        total = 12 * vertices + 12
    );
    let mut bin = vec![0u8; 12 * vertices + 12];
    for (v, chunk) in bin[..12 * vertices].chunks_exact_mut(12).enumerate() {
        chunk[..4].copy_from_slice(&(v as f32).to_le_bytes());
    }
    for (i, chunk) in bin[12 * vertices..].chunks_exact_mut(4).enumerate() {
        chunk.copy_from_slice(&(i as u32).to_le_bytes());
    }
    // What 100 primitives hold: 12 million positions, 137 MiB, and a little more.
    refused(
        &glb(&json, &bin),
        "shared.glb",
        &format!(
            "shared.glb lists more than {MAX_LISTED_VERTICES} vertices (before equal ones are joined), \
             the most this program reads"
        ),
        400,
    );
}

/// A grid of `side` × `side` vertices (not flat, so that no two triangles
/// lie in one plane), two triangles a cell.
fn grid(side: u32) -> plate_sculpt::geometry::mesh::Mesh {
    use glam::Vec3;
    let mut positions = Vec::new();
    for j in 0..side {
        for i in 0..side {
            positions.push(Vec3::new(i as f32, j as f32, ((i * j) % 7) as f32));
        }
    }
    let mut triangles = Vec::new();
    for j in 0..side - 1 {
        for i in 0..side - 1 {
            let v = j * side + i;
            triangles.push([v, v + 1, v + side + 1]);
            triangles.push([v, v + side + 1, v + side]);
        }
    }
    plate_sculpt::geometry::mesh::Mesh::new(positions, triangles, None).unwrap()
}

/// The peak of importing the largest files the limits accept: STL, PLY
/// and GLB of a grid of almost `MAX_VERTICES` vertices and `MAX_TRIANGLES`
/// triangles (STL 190 MiB, its 12 million corners welded), OBJ of the
/// largest grid under 256 MiB, and an OBJ that lists `MAX_LISTED_VERTICES`
/// vertices, all alike, and `MAX_TRIANGLES` faces.
#[test]
#[ignore = "reads files of hundreds of MiB; run with --release --ignored --nocapture"]
fn the_largest_accepted_files() {
    let largest = grid(1414);
    let obj_grid = grid(1264);
    let mut files: Vec<(String, Vec<u8>, &str)> = Vec::new();
    for format in [MeshFormat::Stl, MeshFormat::Ply, MeshFormat::Glb] {
        let name = format!("largest.{}", format.extension());
        files.push((
            name,
            io::export(&largest, format),
            "1999396 vertices, 3993138 triangles",
        ));
    }
    files.push((
        "largest.obj".into(),
        io::export(&obj_grid, MeshFormat::Obj),
        "1597696 vertices, 3190338 triangles",
    ));
    let mut listed = "v 0 0 0\n".repeat(MAX_LISTED_VERTICES);
    listed += &"f 1 1 1\n".repeat(MAX_TRIANGLES);
    files.push((
        "listed.obj".into(),
        listed.into_bytes(),
        "1 vertices, 4000000 triangles",
    ));
    drop((largest, obj_grid));
    for (name, bytes, counts) in files {
        let (outcome, peak, seconds) = measure(&bytes, &name);
        assert_eq!(outcome, Ok(counts.to_string()), "{name}");
        let mib = bytes.len() as f64 / MIB as f64;
        println!("{name}: {mib:.1} MiB file, {:.3} s/MiB", seconds / mib);
        assert!(peak < 2048 * MIB, "{name}: {peak} bytes");
    }
}

/// Positions whose welding keys all hash alike under the reader's hash
/// (the multiply-xor of its three coordinate words, then MurmurHash3's
/// finaliser): for any z there is one (x, y) that gives the same word.
fn colliding_positions(n: usize) -> Vec<[f32; 3]> {
    const C1: u64 = 0x9e37_79b9_7f4a_7c15;
    const C2: u64 = 0xc2b2_ae3d_27d4_eb4f;
    // C1 is odd, so it has an inverse modulo 2^64 (Newton's iteration).
    let mut inverse: u64 = 1;
    for _ in 0..6 {
        inverse = inverse.wrapping_mul(2u64.wrapping_sub(C1.wrapping_mul(inverse)));
    }
    let finite = |bits: u32| (bits >> 23) & 0xff != 0xff && bits & 0x7fff_ffff != 0;
    let target = 0x0123_4567_89ab_cdef_u64;
    let mut out = Vec::with_capacity(n);
    let mut z = 1.0f32.to_bits();
    while out.len() < n {
        z += 1;
        let xy = (target ^ u64::from(z).wrapping_mul(C2)).wrapping_mul(inverse);
        let (x, y) = (xy as u32, (xy >> 32) as u32);
        if finite(x) && finite(y) {
            out.push([f32::from_bits(x), f32::from_bits(y), f32::from_bits(z)]);
        }
    }
    out
}

#[test]
fn colliding_positions_weld_in_n_log_n_comparisons() {
    // 200 000 of them took 36 s with the hash, and would take hours in a
    // test build. The work is counted, not timed: a sort makes about
    // n log2 n comparisons whatever the keys (3.5 million here), a hash
    // they all collide in n² / 2 probes (2·10¹⁰). The bound is generous.
    let n: usize = 200_000;
    let bound = 4 * n * (n.ilog2() as usize + 1);
    let mut bytes = ply_header("binary_little_endian", n as u64, "float", 1, "uint");
    for p in colliding_positions(n) {
        for c in p {
            bytes.extend_from_slice(&c.to_le_bytes());
        }
    }
    bytes.push(3);
    for i in [0u32, 1, 2] {
        bytes.extend_from_slice(&i.to_le_bytes());
    }
    static COMPARISONS: AtomicUsize = AtomicUsize::new(0);
    let weld = std::thread::spawn(move || {
        io::count_weld_comparisons(Some(&COMPARISONS));
        measure(&bytes, "collisions.ply").0
    });
    // Watched as it goes, so that a welder gone quadratic fails as soon as
    // it passes the bound (its thread ends with the test binary).
    let over = |count: usize| {
        format!(
            "welding {n} colliding positions took {count} comparisons, more than \
             4 n (log2 n + 1) = {bound}: the welder is no longer n log n on them"
        )
    };
    while !weld.is_finished() {
        let count = COMPARISONS.load(Ordering::Relaxed);
        assert!(count <= bound, "{}", over(count));
        std::thread::sleep(Duration::from_millis(5));
    }
    let outcome = weld.join().unwrap();
    assert_eq!(outcome, Ok(format!("{n} vertices, 1 triangles")));
    let count = COMPARISONS.load(Ordering::Relaxed);
    assert!(count <= bound, "{}", over(count));
    // Each key is compared at least once: fewer means the count was lost
    // (a new welder must count its work too), not that it was fast.
    assert!(
        count >= n - 1,
        "{count} comparisons counted for {n} positions: the welder does not count its work"
    );
    println!("{n} colliding vertices: {count} comparisons (bound {bound})");
}

#[test]
fn a_glb_of_many_primitives_and_members() {
    // 40 000 members and 20 000 primitives (1.3 MB) took 5.5 s when every
    // primitive scanned the members again, and 4 MB would take minutes.
    for (junk, primitives) in [(100_000, 50_000)] {
        let members: String = (0..junk).map(|i| format!("\"k{i}\":0,")).collect();
        let primitive = r#"{"attributes":{"POSITION":0},"indices":1}"#;
        let json = format!(
            r#"{{{members}"asset":{{"version":"2.0"}},"buffers":[{{"byteLength":48}}],
            "bufferViews":[{{"buffer":0,"byteLength":36}},{{"buffer":0,"byteOffset":36,"byteLength":12}}],
            "accessors":[{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}},
                         {{"bufferView":1,"componentType":5125,"count":3,"type":"SCALAR"}}],
            "meshes":[{{"primitives":[{}]}}]}}"#,
            vec![primitive; primitives].join(",")
        );
        let mut bin = vec![0u8; 48];
        bin[12..16].copy_from_slice(&1.0f32.to_le_bytes());
        bin[28..32].copy_from_slice(&1.0f32.to_le_bytes());
        for (i, c) in bin[36..].chunks_exact_mut(4).enumerate() {
            c.copy_from_slice(&(i as u32).to_le_bytes());
        }
        let bytes = glb(&json, &bin);
        let (outcome, _, seconds) = measure(&bytes, "members.glb");
        assert_eq!(outcome, Ok(format!("3 vertices, {primitives} triangles")));
        println!("{} bytes: {seconds:.3} s", bytes.len());
    }
}
