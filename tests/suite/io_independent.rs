//! Our exported files read by other people's readers: tobj (OBJ), stl_io
//! (STL), ply-rs (PLY) and gltf (GLB). Positions to 1e-6, same faces.

#![cfg(not(target_arch = "wasm32"))]

use glam::Vec3;
use plate_sculpt::geometry::mesh::Mesh;
use plate_sculpt::geometry::surfaces::BuiltinSurface;
use plate_sculpt::io::{self, MeshFormat};

/// A mesh with curvature and negative coordinates, in odd units.
fn sample() -> Mesh {
    let sphere = BuiltinSurface::Sphere.tessellate(24);
    let positions = sphere
        .positions()
        .iter()
        .map(|p| *p * 37.5 + Vec3::new(-120.0, 3.25, 0.5))
        .collect();
    Mesh::new(positions, sphere.triangles().to_vec(), None).unwrap()
}

fn assert_same(name: &str, mesh: &Mesh, positions: &[[f32; 3]], triangles: &[[u32; 3]]) {
    assert_eq!(triangles.len(), mesh.triangle_count(), "{name}: faces");
    for (t, (a, b)) in triangles.iter().zip(mesh.triangles()).enumerate() {
        for k in 0..3 {
            let (p, q) = (
                Vec3::from_array(positions[a[k] as usize]),
                mesh.positions()[b[k] as usize],
            );
            assert!(
                (p - q).length() <= 1e-6 * q.length().max(1.0),
                "{name}: triangle {t} corner {k}: {p} vs {q}"
            );
        }
    }
}

#[test]
fn tobj_reads_our_obj() {
    let mesh = sample();
    let bytes = io::export(&mesh, MeshFormat::Obj);
    let (models, _) = tobj::load_obj_buf(
        &mut &bytes[..],
        &tobj::LoadOptions {
            triangulate: true,
            ..Default::default()
        },
        |_| Err(tobj::LoadError::OpenFileFailed),
    )
    .unwrap();
    let m = &models[0].mesh;
    let positions: Vec<[f32; 3]> = m.positions.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
    let triangles: Vec<[u32; 3]> = m.indices.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
    assert_eq!(positions.len(), mesh.vertex_count());
    assert_same("obj", &mesh, &positions, &triangles);
}

#[test]
fn stl_io_reads_our_stl() {
    let mesh = sample();
    let bytes = io::export(&mesh, MeshFormat::Stl);
    let indexed = stl_io::read_stl(&mut std::io::Cursor::new(bytes)).unwrap();
    let positions: Vec<[f32; 3]> = indexed
        .vertices
        .iter()
        .map(|v| [v[0], v[1], v[2]])
        .collect();
    let triangles: Vec<[u32; 3]> = indexed
        .faces
        .iter()
        .map(|f| f.vertices.map(|i| i as u32))
        .collect();
    assert_same("stl", &mesh, &positions, &triangles);
}

#[test]
fn ply_rs_reads_our_ply() {
    use ply_rs_bw::parser::Parser;
    use ply_rs_bw::ply::{DefaultElement, Property};
    let mesh = sample();
    let bytes = io::export(&mesh, MeshFormat::Ply);
    let ply = Parser::<DefaultElement>::new()
        .read_ply(&mut &bytes[..])
        .unwrap();
    let float = |e: &DefaultElement, k: &str| match e[k] {
        Property::Float(v) => v,
        Property::Double(v) => v as f32,
        ref other => panic!("{k} is {other:?}"),
    };
    let positions: Vec<[f32; 3]> = ply.payload["vertex"]
        .iter()
        .map(|e| [float(e, "x"), float(e, "y"), float(e, "z")])
        .collect();
    let triangles: Vec<[u32; 3]> = ply.payload["face"]
        .iter()
        .map(|e| match &e["vertex_indices"] {
            Property::ListUInt(v) => [v[0], v[1], v[2]],
            Property::ListInt(v) => [v[0] as u32, v[1] as u32, v[2] as u32],
            other => panic!("vertex_indices is {other:?}"),
        })
        .collect();
    assert_same("ply", &mesh, &positions, &triangles);
}

#[test]
fn gltf_reads_our_glb() {
    let mesh = sample();
    let bytes = io::export(&mesh, MeshFormat::Glb);
    let gltf = gltf::Gltf::from_slice(&bytes).unwrap();
    let blob = gltf.blob.clone().unwrap();
    let primitive = gltf.meshes().next().unwrap().primitives().next().unwrap();
    let reader = primitive.reader(|_| Some(&blob[..]));
    let positions: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
    let indices: Vec<u32> = reader.read_indices().unwrap().into_u32().collect();
    let triangles: Vec<[u32; 3]> = indices.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
    assert_eq!(reader.read_normals().unwrap().count(), mesh.vertex_count());
    assert_same("glb", &mesh, &positions, &triangles);
}
