//! The boundary → weights step (region, disk map, ρ, w and ∇w for every
//! vertex) on planes of 65k and 1M vertices, and a slider change, which must
//! not depend on the mesh size. `cargo xtask bench` prints ns/vertex.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::{DVec2, DVec3, Vec3};
use plate_sculpt::geometry::surfaces::BuiltinSurface;
use plate_sculpt::plate::{Load, Material};
use plate_sculpt::scene::{Model, Scene};
use std::hint::black_box;

/// The paper's Figure 3 setting: a triangle covering a fifth of the plane.
const TRIANGLE: [Vec3; 3] = [
    Vec3::new(-2.0, -1.5, 0.0),
    Vec3::new(2.0, -1.5, 0.0),
    Vec3::new(0.0, 2.0, 0.0),
];

/// An ellipse of 64 points: more sectors to search.
fn ellipse() -> Vec<Vec3> {
    (0..64)
        .map(|k| {
            let t = std::f32::consts::TAU * k as f32 / 64.0;
            Vec3::new(2.5 * t.cos(), 1.5 * t.sin(), 0.0)
        })
        .collect()
}

fn scene(quads: u32, boundary: &[Vec3]) -> Scene {
    let mut scene = Scene::new(BuiltinSurface::Plane, quads);
    for &p in boundary {
        scene.add_point_near(p).unwrap();
    }
    scene
}

fn weights(c: &mut Criterion) {
    let mut group = c.benchmark_group("weights");
    group.sample_size(20);
    for (quads, label) in [(255u32, "65k"), (999, "1M")] {
        let vertices = ((quads + 1) * (quads + 1)) as u64;
        group.throughput(Throughput::Elements(vertices));
        for (shape, boundary) in [("triangle", TRIANGLE.to_vec()), ("ellipse64", ellipse())] {
            let mut scene = scene(quads, &boundary);
            group.bench_function(BenchmarkId::new(shape, label), |b| {
                b.iter(|| black_box(&mut scene).close().unwrap())
            });
        }
    }
    group.finish();
}

/// A cap on the sphere, across its seam: ρ measured along the surface
/// (the per-ray length table) and the chart read modulo its period.
fn curved(c: &mut Criterion) {
    let mut group = c.benchmark_group("weights-curved");
    group.sample_size(20);
    for (quads, label) in [(255u32, "65k"), (999, "1M")] {
        let vertices = ((quads + 1) * (quads + 1)) as u64;
        group.throughput(Throughput::Elements(vertices));
        let mut scene = Scene::new(BuiltinSurface::Sphere, quads);
        for k in 0..32 {
            let t = std::f64::consts::TAU * k as f64 / 32.0;
            scene
                .add_chart_point(DVec2::new(0.9 * t.cos(), 0.2 + 0.6 * t.sin()))
                .unwrap();
        }
        group.bench_function(BenchmarkId::new("sphere-cap", label), |b| {
            b.iter(|| black_box(&mut scene).close().unwrap())
        });
    }
    group.finish();
}

/// A slider change: the material and load set, the readouts read. In the
/// exact model too, whose weights are the solved plate's: the same cost.
fn slider(c: &mut Criterion) {
    let mut group = c.benchmark_group("slider");
    for (quads, label) in [(31u32, "1k"), (999, "1M")] {
        for model in [Model::Paper, Model::Exact] {
            let mut scene = scene(quads, &TRIANGLE);
            scene.close().unwrap();
            scene.set_model(model).unwrap();
            let material = Material::PAPER_BASE;
            let mut q = 0.0;
            let name = match model {
                Model::Paper => label.to_string(),
                _ => format!("{label}-{}", model.name()),
            };
            group.bench_function(name, |b| {
                b.iter(|| {
                    q = (q + 1.0) % 300.0;
                    scene
                        .set_plate(material, Load::Fixed(DVec3::new(0.0, 0.0, q)))
                        .unwrap();
                    black_box(scene.readouts());
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, weights, curved, slider);
criterion_main!(benches);
