//! Meshes from files: import of the bunny and of a million-vertex mesh in
//! each format, a region's weights on them (paths, loop, projection chart
//! and all), and undo of a deformation of about 100k vertices next to
//! copying the mesh. `cargo xtask bench` prints these; the bunny comes from
//! PLATE_SCULPT_BUNNY (xtask converts the npm package) and is skipped
//! without it. In a debug build (`cargo test --all-targets` runs each
//! benchmark once, to keep it working) the meshes have 40k vertices, not a
//! million: building a million-vertex mesh unoptimised took a minute.

use criterion::{BatchSize, BenchmarkId, Criterion, criterion_group, criterion_main};
use glam::Vec3;
use plate_sculpt::geometry::surfaces::BuiltinSurface;
use plate_sculpt::io::{self, MeshFormat};
use plate_sculpt::scene::Scene;
use std::hint::black_box;

/// Quads per side of the large meshes: a million vertices when optimised.
const QUADS: u32 = if cfg!(debug_assertions) { 199 } else { 999 };

/// The large meshes' size, as the benchmarks' names give it.
const SIZE: &str = if cfg!(debug_assertions) { "40k" } else { "1M" };

/// A million-vertex mesh file (see [`QUADS`]): the wave.
fn million(format: MeshFormat) -> Vec<u8> {
    let scene = Scene::new(BuiltinSurface::Wave, QUADS);
    io::export(&scene.export_mesh().unwrap(), format)
}

fn bunny() -> Option<Vec<u8>> {
    std::fs::read(std::env::var("PLATE_SCULPT_BUNNY").ok()?).ok()
}

fn import(c: &mut Criterion) {
    let mut group = c.benchmark_group("import");
    group.sample_size(10);
    if let Some(bytes) = bunny() {
        group.bench_function("bunny-obj", |b| {
            b.iter(|| io::import(black_box(&bytes), "bunny.obj").unwrap())
        });
    }
    for format in [
        MeshFormat::Obj,
        MeshFormat::Stl,
        MeshFormat::Ply,
        MeshFormat::Glb,
    ] {
        let bytes = million(format);
        let name = format!("wave.{}", format.extension());
        group.bench_function(BenchmarkId::new(SIZE, format.extension()), |b| {
            b.iter(|| io::import(black_box(&bytes), &name).unwrap())
        });
    }
    group.finish();
}

/// An imported scene with a boundary of `points` placed round `centre`.
fn with_ring(bytes: &[u8], name: &str, centre: Vec3, radius: f32, axis: usize) -> Scene {
    let mut scene = Scene::imported(io::import(bytes, name).unwrap(), name);
    for k in 0..8 {
        let a = std::f32::consts::TAU * k as f32 / 8.0;
        let mut offset = Vec3::ZERO;
        offset[(axis + 1) % 3] = radius * a.cos();
        offset[(axis + 2) % 3] = radius * a.sin();
        scene.add_point_near(centre + offset).unwrap();
    }
    scene
}

fn weights(c: &mut Criterion) {
    let mut group = c.benchmark_group("mesh-weights");
    group.sample_size(10);
    if let Some(bytes) = bunny() {
        // The top of the back: y is up in the bunny's file, placed into view.
        let mut scene = with_ring(&bytes, "bunny.obj", Vec3::new(0.76, 0.48, 0.44), 0.35, 1);
        group.bench_function("bunny", |b| {
            b.iter(|| black_box(&mut scene).close().unwrap())
        });
    }
    let stl = million(MeshFormat::Stl);
    let mut scene = with_ring(&stl, "wave.stl", Vec3::ZERO, 1.2, 2);
    group.bench_function(SIZE, |b| b.iter(|| black_box(&mut scene).close().unwrap()));
    group.finish();
}

/// The plane at a million vertices (see [`QUADS`]) with a square region of
/// `half` width applied: about 2 · 10⁵ · half² vertices moved.
fn applied_square(half: f32) -> Scene {
    let mut scene = Scene::new(BuiltinSurface::Plane, QUADS);
    for (x, y) in [(-half, -half), (half, -half), (half, half), (-half, half)] {
        scene.add_point_near(Vec3::new(x, y, 0.0)).unwrap();
    }
    scene.close().unwrap();
    scene.apply().unwrap();
    scene
}

fn undo(c: &mut Criterion) {
    let mut group = c.benchmark_group("undo");
    group.sample_size(10);
    // About a tenth, and a thousandth, of the million-vertex plane moves:
    // undo and redo touch only those vertices and their neighbours.
    for (label, half) in [("100k-of-1M", 1.0), ("1k-of-1M", 0.1)] {
        let mut scene = applied_square(half);
        group.bench_function(label, |b| {
            b.iter_batched_ref(
                || (),
                |_| {
                    scene.undo();
                    scene.redo();
                },
                BatchSize::SmallInput,
            )
        });
    }
    let positions = Scene::new(BuiltinSurface::Plane, QUADS)
        .mesh()
        .positions()
        .to_vec();
    group.bench_function("copy-1M-positions", |b| {
        b.iter(|| black_box(positions.clone()))
    });
    group.finish();
}

criterion_group!(benches, import, weights, undo);
criterion_main!(benches);
