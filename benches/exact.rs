//! The exact plate solver: triangulating a disk, then assembling,
//! analysing, factoring and solving its clamped bilaplacian at about 16k,
//! 65k and 250k unknowns (per-stage medians printed after each size), and
//! carrying φ to a display mesh with the point locator (ns per point);
//! and a worker's job on the disk at 20k and 65k solve vertices, first
//! (meshing, factoring, solving, moments, reading at 7 800 display points)
//! and again with only its painted load changed (the kept factor: two
//! triangular solves, the moments and the reading).
//! Run with `cargo bench --bench exact`. In a debug build (`cargo test
//! --all-targets` runs each benchmark once) only the smallest size runs.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;
use plate_sculpt::geometry::triangulate::ChartMesh;
use plate_sculpt::plate::exact::{ExactSolution, Timings, unit_load_solution};
use plate_sculpt::solve::flat_plate_mesh;
use std::hint::black_box;
use std::time::Duration;

/// The unit disk, finely sampled: its mesh's boundary follows the circle.
fn disk() -> Vec<DVec2> {
    (0..4096)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / 4096.0;
            DVec2::new(t.cos(), t.sin())
        })
        .collect()
}

/// Mesh vertex targets and their labels (unknowns are about 1 % fewer).
fn sizes() -> &'static [(usize, &'static str)] {
    if cfg!(debug_assertions) {
        &[(16_500, "16k")]
    } else {
        &[(16_500, "16k"), (65_500, "65k"), (252_000, "250k")]
    }
}

fn triangulate(c: &mut Criterion) {
    let mut group = c.benchmark_group("exact-mesh");
    group.sample_size(10);
    let polygon = disk();
    for &(target, label) in sizes() {
        group.throughput(Throughput::Elements(target as u64));
        group.bench_function(BenchmarkId::new("disk", label), |b| {
            b.iter(|| ChartMesh::with_vertices(black_box(&polygon), target).unwrap())
        });
    }
    group.finish();
}

fn solve(c: &mut Criterion) {
    let mut group = c.benchmark_group("exact-solve");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(10));
    for &(target, label) in sizes() {
        let chart = ChartMesh::with_vertices(&disk(), target).unwrap();
        let mesh = flat_plate_mesh(&chart);
        let mut runs: Vec<ExactSolution> = Vec::new();
        group.bench_function(BenchmarkId::new("disk", label), |b| {
            b.iter(|| runs.push(unit_load_solution(black_box(&mesh)).unwrap()))
        });
        report(label, &runs);
    }
    group.finish();
}

/// The median of each stage over the runs, and the system's size.
fn report(label: &str, runs: &[ExactSolution]) {
    let Some(first) = runs.first() else { return };
    let median = |stage: fn(&Timings) -> f64| {
        let mut t: Vec<f64> = runs.iter().map(|r| stage(&r.timings)).collect();
        t.sort_by(f64::total_cmp);
        t[t.len() / 2]
    };
    let s = first.stats;
    println!(
        "exact {label}: {} unknowns, nnz(Q lower) {}, nnz(factor) {}; median s: assemble {:.4}, \
         analyse {:.4}, factor {:.4}, solve {:.4}, total {:.4}",
        s.unknowns,
        s.nnz_lower,
        s.nnz_factor,
        median(|t| t.assemble),
        median(|t| t.analyse),
        median(|t| t.factor),
        median(|t| t.solve),
        median(|t| t.total()),
    );
}

/// φ carried onto a 1000 × 1000 display grid over the disk's square (a
/// million points, 21 % of them outside).
fn locate(c: &mut Criterion) {
    let mut group = c.benchmark_group("exact-locate");
    group.sample_size(10);
    let chart = ChartMesh::with_vertices(&disk(), sizes()[sizes().len() - 1].0).unwrap();
    let phi: Vec<f64> = chart
        .points
        .iter()
        .map(|p| 1.0 - p.length_squared())
        .collect();
    let side = if cfg!(debug_assertions) { 100 } else { 1000 };
    let display: Vec<DVec2> = (0..side * side)
        .map(|k| {
            let (i, j) = (k % side, k / side);
            DVec2::new(i as f64, j as f64) * (2.0 / (side - 1) as f64) - DVec2::ONE
        })
        .collect();
    group.bench_function("build-locator", |b| b.iter(|| black_box(&chart).locator()));
    let locator = chart.locator();
    group.throughput(Throughput::Elements(display.len() as u64));
    group.bench_function(BenchmarkId::new("interpolate", display.len()), |b| {
        b.iter(|| locator.interpolate_all(&phi, black_box(&display), 0.0))
    });
    group.finish();
}

/// A worker's job on the unit disk of the plane: the exact plate at
/// `vertices` solve vertices, read at a grid of display points.
fn disk_job(vertices: u32) -> plate_sculpt::solve::RegionJob {
    use plate_sculpt::geometry::sculpted::SculptedSurface;
    use plate_sculpt::geometry::surfaces::BuiltinSurface;
    use plate_sculpt::solve::job::Domain;
    let polygon: Vec<DVec2> = (0..128)
        .map(|k| DVec2::from_angle(std::f64::consts::TAU * k as f64 / 128.0))
        .collect();
    let targets = (0..100)
        .flat_map(|i| (0..100).map(move |j| DVec2::new(i as f64, j as f64) / 50.0 - 1.0))
        .filter(|p| p.length() < 0.999)
        .collect();
    plate_sculpt::solve::RegionJob {
        generation: 1,
        part: 0,
        harmonic: false,
        exact: true,
        domain: Domain::Chart {
            polygon,
            surface: SculptedSurface::new(BuiltinSurface::Plane, 8),
        },
        targets,
        solve_vertices: vertices,
        support: Default::default(),
        large: None,
        paint: Default::default(),
    }
}

fn repaint(c: &mut Criterion) {
    use plate_sculpt::plate::{Dab, PaintedLoad};
    use plate_sculpt::solve::run::{Runner, run};
    let mut group = c.benchmark_group("exact-job");
    group.sample_size(10);
    let sizes: &[(u32, &str)] = if cfg!(debug_assertions) {
        &[(2_000, "2k")]
    } else {
        &[(20_000, "20k"), (65_500, "65k")]
    };
    for &(vertices, label) in sizes {
        let job = disk_job(vertices);
        group.bench_function(BenchmarkId::new("first", label), |b| {
            b.iter(|| run(black_box(&job), None, &mut |_| true).unwrap())
        });
        let mut runner = Runner::default();
        runner.run(&job, None, &mut |_| true).unwrap();
        let mut strokes = 0u32;
        group.bench_function(BenchmarkId::new("repaint", label), |b| {
            b.iter(|| {
                strokes += 1;
                let mut painted = job.clone();
                painted.paint = PaintedLoad::new(vec![Dab {
                    at: glam::DVec3::ZERO,
                    radius: 0.3,
                    amount: 0.25 * strokes as f64,
                }])
                .unwrap();
                runner
                    .run(black_box(&painted), None, &mut |_| true)
                    .unwrap()
            })
        });
    }
    group.finish();
}

criterion_group!(benches, triangulate, solve, locate, repaint);
criterion_main!(benches);
