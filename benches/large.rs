//! The large-deflection solver on Way's plate (clamped, held unit disk,
//! E 10000, h 0.1, μ 0.3, q = 10): one whole Newton solve at about 20k
//! vertices, with its load steps, Newton iterations and seconds per
//! iteration printed after the run (the solve starts from a coarser mesh's
//! solution at the full load, so one load step; its seconds include that
//! coarse solve and the set-up). Run with `cargo bench --bench large`;
//! in a debug build (`cargo test --all-targets` runs each benchmark once)
//! a 2k-vertex disk stands in.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use glam::DVec2;
use plate_sculpt::geometry::triangulate::ChartMesh;
use plate_sculpt::plate::Material;
use plate_sculpt::plate::exact::Support;
use plate_sculpt::plate::large::{
    InPlane, LargeDeflection, NewtonOptions, solve_large_deflection_with,
};
use plate_sculpt::solve::flat_plate_mesh;
use std::hint::black_box;
use std::time::{Duration, Instant};

/// The unit disk, finely sampled: its mesh's boundary follows the circle.
fn disk() -> Vec<DVec2> {
    (0..2048)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / 2048.0;
            DVec2::new(t.cos(), t.sin())
        })
        .collect()
}

fn way(c: &mut Criterion) {
    let (target, label) = if cfg!(debug_assertions) {
        (2_000, "2k")
    } else {
        (20_000, "20k")
    };
    let chart = ChartMesh::with_vertices(&disk(), target).unwrap();
    let mesh = flat_plate_mesh(&chart);
    let problem = LargeDeflection {
        mesh: &mesh,
        support: Support::clamped(),
        in_plane: InPlane::Held,
        material: Material::new(10_000.0, 0.3, 0.1).unwrap(),
        load: 10.0,
        load_shape: None,
        initial_height: None,
    };
    let mut group = c.benchmark_group("large-deflection");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(20));
    let mut runs: Vec<(f64, usize, f64, usize)> = Vec::new();
    group.bench_function(BenchmarkId::new("way-disk", label), |b| {
        b.iter(|| {
            let start = Instant::now();
            let solution = solve_large_deflection_with(
                black_box(&problem),
                &NewtonOptions::default(),
                &mut |_| true,
            )
            .unwrap();
            let seconds = start.elapsed().as_secs_f64();
            let centre = solution.w.iter().copied().fold(0.0, f64::max);
            runs.push((
                seconds,
                solution.newton_iterations(),
                centre,
                solution.steps.len(),
            ));
        })
    });
    group.finish();
    runs.sort_by(|a, b| a.0.total_cmp(&b.0));
    if let Some(&(seconds, iterations, centre, steps)) = runs.get(runs.len() / 2) {
        println!(
            "large {label}: {} vertices, {steps} load steps, {iterations} Newton iterations, \
             median {seconds:.3} s ({:.4} s per iteration); centre {centre:.6} (Way 0.105195)",
            mesh.positions.len(),
            seconds / iterations as f64,
        );
    }
}

criterion_group!(benches, way);
criterion_main!(benches);
