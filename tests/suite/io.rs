//! Mesh files: every export format read back, small hand-written files of
//! each kind, welding, polygons, and a message for every kind of bad file.

use glam::Vec3;
use plate_sculpt::geometry::mesh::Mesh;
use plate_sculpt::geometry::surfaces::BuiltinSurface;
use plate_sculpt::io::{
    self, ImportError, MAX_FILE_BYTES, MAX_TRIANGLES, MAX_VERTICES, MeshFormat, import,
};
use std::collections::HashMap;

fn message(bytes: &[u8], name: &str) -> String {
    match import(bytes, name) {
        Ok(imported) => panic!(
            "{name} was imported: {} vertices, {} triangles",
            imported.mesh.vertex_count(),
            imported.mesh.triangle_count()
        ),
        Err(e) => e.to_string(),
    }
}

fn positions(mesh: &Mesh) -> Vec<[f32; 3]> {
    mesh.positions().iter().map(|p| p.to_array()).collect()
}

/// A mesh with curved, irregular coordinates and some negative zeros.
fn wave() -> Mesh {
    let mesh = BuiltinSurface::Wave.tessellate(12);
    let mut p = mesh.positions().to_vec();
    p[5] = Vec3::new(-0.0, p[5].y, 1.0 / 3.0);
    Mesh::new(p, mesh.triangles().to_vec(), None).unwrap()
}

#[test]
fn every_format_reads_back_what_it_wrote() {
    let original = wave();
    for format in MeshFormat::ALL {
        let bytes = io::export(&original, format);
        let name = format!("wave.{}", format.extension());
        let back = import(&bytes, &name).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(back.format, format);
        let mesh = &back.mesh;
        assert_eq!(mesh.vertex_count(), original.vertex_count(), "{format}");
        assert_eq!(mesh.triangle_count(), original.triangle_count(), "{format}");
        // STL lists corners triangle by triangle, so its vertices come back
        // in another order: match them by position.
        let by_position: HashMap<[u32; 3], u32> = original
            .positions()
            .iter()
            .enumerate()
            .map(|(i, p)| (p.to_array().map(|c| (c + 0.0).to_bits()), i as u32))
            .collect();
        let original_index: Vec<u32> = mesh
            .positions()
            .iter()
            .map(|p| by_position[&p.to_array().map(|c| (c + 0.0).to_bits())])
            .collect();
        for (p, &o) in mesh.positions().iter().zip(&original_index) {
            assert!(
                (*p - original.positions()[o as usize]).length() < 1e-6,
                "{format}"
            );
        }
        let triangles: Vec<[u32; 3]> = mesh
            .triangles()
            .iter()
            .map(|t| t.map(|i| original_index[i as usize]))
            .collect();
        assert_eq!(triangles, original.triangles(), "{format}");
        if format == MeshFormat::Stl {
            assert_eq!(
                back.welded_vertices,
                3 * original.triangle_count() - original.vertex_count()
            );
        } else {
            assert_eq!(
                positions(mesh),
                positions(&original),
                "{format} keeps the order"
            );
            assert_eq!(back.welded_vertices, 0);
        }
    }
}

#[test]
fn formats_know_their_names() {
    assert_eq!(
        MeshFormat::from_file_name("Bunny.STL"),
        Some(MeshFormat::Stl)
    );
    assert_eq!(MeshFormat::from_file_name("a.b.glb"), Some(MeshFormat::Glb));
    assert_eq!(
        MeshFormat::from_file_name("scene.gltf"),
        Some(MeshFormat::Gltf)
    );
    assert_eq!(MeshFormat::from_file_name("scene.dae"), None);
    assert_eq!(MeshFormat::Gltf.mime_type(), "model/gltf+json");
    assert_eq!(MeshFormat::from_file_name("obj"), None);
    assert_eq!(MeshFormat::Glb.mime_type(), "model/gltf-binary");
    assert_eq!(MeshFormat::Ply.extension(), "ply");
    assert_eq!(MeshFormat::Obj.label(), "OBJ");
}

const SQUARE_ASCII_STL: &[u8] = b"solid square\n\
  facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n  endloop\n endfacet\n\
  facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n  endloop\n endfacet\n\
endsolid square\n";

fn binary_stl(header: &[u8], triangles: &[[[f32; 3]; 3]]) -> Vec<u8> {
    let mut out = vec![b' '; 80];
    out[..header.len()].copy_from_slice(header);
    out.extend_from_slice(&(triangles.len() as u32).to_le_bytes());
    for t in triangles {
        out.extend_from_slice(&[0; 12]);
        for c in t.iter().flatten() {
            out.extend_from_slice(&c.to_le_bytes());
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}

const SQUARE: [[[f32; 3]; 3]; 2] = [
    [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]],
    [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
];

#[test]
fn stl_squares_weld_into_four_vertices() {
    for (bytes, name) in [
        (SQUARE_ASCII_STL.to_vec(), "ascii.stl"),
        (binary_stl(b"binary", &SQUARE), "binary.stl"),
        (binary_stl(b"solid, but binary", &SQUARE), "solid.stl"),
    ] {
        let imported = import(&bytes, name).unwrap();
        assert_eq!(imported.format, MeshFormat::Stl);
        assert_eq!(imported.welded_vertices, 2, "{name}");
        assert_eq!(
            positions(&imported.mesh),
            vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0]
            ],
            "{name}"
        );
        assert_eq!(imported.mesh.triangles(), &[[0, 1, 2], [0, 2, 3]], "{name}");
        assert!((imported.mesh.normals()[3] - Vec3::Z).length() < 1e-6);
    }
}

#[test]
fn ply_ascii_and_binary_big_endian_read_alike() {
    let ascii = b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
        property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\
        0 0 0\n2 0 0\n0 2 -1.5\n3 0 1 2\n";
    let mut big = b"ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\n\
        property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
        .to_vec();
    for c in [0.0f32, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 2.0, -1.5] {
        big.extend_from_slice(&c.to_be_bytes());
    }
    big.push(3);
    for i in [0i32, 1, 2] {
        big.extend_from_slice(&i.to_be_bytes());
    }
    for (bytes, name) in [(&ascii[..], "a.ply"), (&big[..], "b.ply")] {
        let imported = import(bytes, name).unwrap();
        assert_eq!(imported.format, MeshFormat::Ply);
        assert_eq!(
            positions(&imported.mesh),
            vec![[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, -1.5]],
            "{name}"
        );
        assert_eq!(imported.mesh.triangles(), &[[0, 1, 2]], "{name}");
    }
}

#[test]
fn polygons_become_fans_and_split_vertices_weld() {
    // A hexagon in OBJ, whose last vertex repeats the first.
    let mut obj = String::new();
    for k in 0..6 {
        let a = std::f32::consts::TAU * k as f32 / 6.0;
        obj += &format!("v {} {} 0\n", a.cos(), a.sin());
    }
    obj += "v 1 0 0\nf 1 2 3 4 5 6\nf 7 1 4\n";
    let imported = import(obj.as_bytes(), "hexagon.obj").unwrap();
    assert_eq!(imported.mesh.vertex_count(), 6);
    assert_eq!(imported.welded_vertices, 1);
    assert_eq!(
        imported.mesh.triangles(),
        &[[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 0, 3]]
    );
    let ply = b"ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n\
        property float z\nelement face 1\nproperty list uchar uint vertex_index\nend_header\n\
        0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 0 1 2 3 4\n";
    let pentagon = import(ply, "pentagon.ply").unwrap();
    assert_eq!(
        pentagon.mesh.triangles(),
        &[[0, 1, 2], [0, 2, 3], [0, 3, 4]]
    );
}

#[test]
fn content_with_a_magic_word_wins_over_the_extension() {
    let glb = io::export(&BuiltinSurface::Plane.tessellate(2), MeshFormat::Glb);
    let imported = import(&glb, "actually-glb.obj").unwrap();
    assert_eq!(imported.format, MeshFormat::Glb);
    assert_eq!(imported.mesh.vertex_count(), 9);
}

#[test]
fn size_extension_and_empty_files_are_refused_before_parsing() {
    assert_eq!(
        message(b"v 0 0 0", "notes.txt"),
        "notes.txt is not a mesh file this program reads: the name should end in .obj, .stl, .ply, .glb or .gltf"
    );
    assert_eq!(message(b"", "empty.ply"), "empty.ply is empty");
    let big = vec![b' '; MAX_FILE_BYTES + 1];
    assert_eq!(
        message(&big, "big.stl"),
        "big.stl is 256.1 MiB, larger than the 256 MiB this program reads"
    );
}

#[test]
fn truncated_binary_files_say_what_was_announced() {
    let mut bunny = binary_stl(b"bunny", &[SQUARE[0]; 1000]);
    bunny.truncate(3000);
    assert_eq!(
        message(&bunny, "bunny.stl"),
        "bunny.stl ends early: its header announces 1000 triangles (50084 bytes) but the file has 3000 bytes"
    );
    let ply = io::export(&BuiltinSurface::Plane.tessellate(4), MeshFormat::Ply);
    assert_eq!(
        message(&ply[..ply.len() - 100], "plane.ply"),
        "plane.ply ends early: its header announces 32 faces but the data stops in face 25"
    );
    let glb = io::export(&BuiltinSurface::Plane.tessellate(4), MeshFormat::Glb);
    assert_eq!(
        message(&glb[..1000], "plane.glb"),
        format!(
            "plane.glb ends early: its header announces {} bytes but the file has 1000",
            glb.len()
        )
    );
}

#[test]
fn bad_coordinates_and_indices_are_named() {
    let mut obj = String::new();
    for k in 0..16 {
        obj += &format!("v {k} 0 0\n");
    }
    obj += "v 1 inf 0\nf 1 2 3\n";
    assert_eq!(
        message(obj.as_bytes(), "spiky.obj"),
        "spiky.obj: vertex 17 has a coordinate that is not a finite number"
    );
    let mut nan_stl = binary_stl(b"", &SQUARE);
    nan_stl[84 + 50 + 20..84 + 50 + 24].copy_from_slice(&f32::NAN.to_le_bytes());
    assert_eq!(
        message(&nan_stl, "nan.stl"),
        "nan.stl: triangle 2 has a coordinate that is not a finite number"
    );
    let cube = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
                f 1 2 3 4\nf 5 6 7 8\nf 1 2 99 5\n";
    assert_eq!(
        message(cube.as_bytes(), "cube.obj"),
        "cube.obj: face 3 refers to vertex 99 but the file has 8 vertices"
    );
}

#[test]
fn files_without_faces_are_refused() {
    assert_eq!(
        message(b"v 0 0 0\nv 1 0 0\n", "points.obj"),
        "points.obj has no faces"
    );
    assert_eq!(
        message(&binary_stl(b"", &[]), "none.stl"),
        "none.stl has no faces"
    );
    let ply = b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n\
        property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n";
    assert_eq!(message(ply, "cloud.ply"), "cloud.ply has no faces");
}

#[test]
fn random_bytes_are_refused_under_every_name() {
    let mut next = noise(0x2545_f491_4f6c_dd1d);
    let garbage: Vec<u8> = (0..4096).map(|_| (next() >> 24) as u8).collect();
    let obj = message(&garbage, "noise.obj");
    assert!(
        obj.starts_with("noise.obj is not a valid OBJ file: it holds binary data (byte "),
        "{obj}"
    );
    let stl = message(&garbage, "noise.stl");
    assert!(
        stl.starts_with("noise.stl ends early: its header announces "),
        "{stl}"
    );
    assert_eq!(
        message(&garbage, "noise.ply"),
        "noise.ply is not a valid PLY file: it does not start with a \"ply\" line"
    );
    assert_eq!(
        message(&garbage, "noise.glb"),
        "noise.glb is not a valid GLB file: it does not start with \"glTF\""
    );
    for name in ["noise.obj", "noise.stl", "noise.ply", "noise.glb"] {
        let e = import(&garbage, name).unwrap_err();
        assert_eq!(e.file_name(), name);
        assert!(!e.to_string().contains('\n'));
    }
}

#[test]
fn too_many_vertices_or_triangles_are_refused() {
    // Binary PLY: one more distinct vertex than allowed, and one face.
    let n = MAX_VERTICES + 1;
    let mut ply = format!(
        "ply\nformat binary_little_endian 1.0\nelement vertex {n}\nproperty float x\n\
         property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    )
    .into_bytes();
    for i in 0..n {
        for c in [i as f32, 0.0, 0.0] {
            ply.extend_from_slice(&c.to_le_bytes());
        }
    }
    ply.push(3);
    for i in [0i32, 1, 2] {
        ply.extend_from_slice(&i.to_le_bytes());
    }
    assert_eq!(
        message(&ply, "huge.ply"),
        format!(
            "huge.ply has more than {MAX_VERTICES} distinct vertices, the most this program handles"
        )
    );
    // One polygon of more corners than the triangle limit allows.
    let obj = format!(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf{}\n",
        " 1 2 3".repeat(MAX_TRIANGLES / 3 + 2)
    );
    assert_eq!(
        message(obj.as_bytes(), "fan.obj"),
        format!("fan.obj has more than {MAX_TRIANGLES} triangles, the most this program handles")
    );
}

#[test]
fn import_errors_are_matchable() {
    assert!(matches!(
        import(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "t.obj"),
        Err(ImportError::IndexOutOfRange {
            face: 1,
            index: 4,
            vertices: 3,
            ..
        })
    ));
}

/// Bytes from a fixed xorshift sequence.
fn noise(seed: u64) -> impl FnMut() -> u64 {
    let mut state = seed | 1;
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    }
}

#[test]
fn damaged_files_give_errors_not_panics() {
    let mesh = BuiltinSurface::Dome.tessellate(3);
    let mut next = noise(0x9e37_79b9_7f4a_7c15);
    let mut refused = 0;
    for format in MeshFormat::ALL {
        let name = format!("damaged.{}", format.extension());
        let good = io::export(&mesh, format);
        for round in 0..300 {
            let mut bytes = good.clone();
            if round % 3 == 0 {
                bytes.truncate(next() as usize % good.len());
            } else {
                // A few bytes overwritten, anywhere (headers included).
                for _ in 0..1 + round % 4 {
                    let at = next() as usize % bytes.len();
                    bytes[at] = next() as u8;
                }
            }
            if let Err(e) = import(&bytes, &name) {
                refused += 1;
                let text = e.to_string();
                assert!(text.starts_with(&name) && !text.contains('\n'), "{text}");
            }
        }
    }
    // Truncation alone refuses a third of the rounds.
    assert!(refused >= 400, "{refused}");
}
