//! The harmonic disk map of a U-shaped region (not star-shaped, so the
//! radial map cannot take it) at about 10k and 100k vertices: topology
//! checks, mean-value weights, the sparse LU with two right-hand sides,
//! the fold check, the centre and ∇w, all of `HarmonicMap::new`.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::{DVec2, DVec3};
use plate_sculpt::map::harmonic::{HarmonicMap, Weighting};
use std::collections::HashMap;
use std::hint::black_box;

/// A U in the square [0, 3]² (the notch [1, 2] × [1, 3] cut out), in grid
/// cells of size 1/k split along a diagonal; the loop runs counter-clockwise
/// from the corner (0, 0).
fn u_region(k: usize) -> (Vec<DVec3>, Vec<[u32; 3]>, Vec<u32>) {
    let n = 3 * k;
    let inside = |i: usize, j: usize| !(i >= k && i < 2 * k && j >= k);
    let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let mut triangles = Vec::new();
    for j in 0..n {
        for i in 0..n {
            if inside(i, j) {
                let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
                triangles.extend([[a, b, c], [a, c, d]]);
            }
        }
    }
    // Drop the grid vertices no kept cell uses, renumbering the rest.
    let mut renumber = vec![u32::MAX; (n + 1) * (n + 1)];
    let mut positions = Vec::new();
    for t in &mut triangles {
        for v in t.iter_mut() {
            if renumber[*v as usize] == u32::MAX {
                let (i, j) = (*v as usize % (n + 1), *v as usize / (n + 1));
                renumber[*v as usize] = positions.len() as u32;
                positions.push(DVec2::new(i as f64, j as f64).extend(0.0) / k as f64);
            }
            *v = renumber[*v as usize];
        }
    }
    let boundary = trace_boundary(&triangles, renumber[0]);
    (positions, triangles, boundary)
}

/// The loop of edges used by one triangle, along the triangles' winding.
fn trace_boundary(triangles: &[[u32; 3]], start: u32) -> Vec<u32> {
    let mut uses: HashMap<(u32, u32), u32> = HashMap::new();
    for t in triangles {
        for c in 0..3 {
            let (a, b) = (t[c], t[(c + 1) % 3]);
            *uses.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let mut next = HashMap::new();
    for t in triangles {
        for c in 0..3 {
            let (a, b) = (t[c], t[(c + 1) % 3]);
            if uses[&(a.min(b), a.max(b))] == 1 {
                next.insert(a, b);
            }
        }
    }
    let mut boundary = vec![start];
    while let Some(&v) = next.get(boundary.last().unwrap_or(&start)) {
        if v == start {
            break;
        }
        boundary.push(v);
    }
    boundary
}

fn harmonic(c: &mut Criterion) {
    let mut group = c.benchmark_group("harmonic");
    group.sample_size(10);
    for (k, label) in [(38, "10k"), (120, "100k")] {
        let (positions, triangles, boundary) = u_region(k);
        group.throughput(Throughput::Elements(positions.len() as u64));
        for weighting in [Weighting::MeanValue, Weighting::Uniform] {
            let name = format!("U-{weighting:?}");
            group.bench_function(BenchmarkId::new(name, label), |b| {
                b.iter(|| {
                    HarmonicMap::new(black_box(&positions), &triangles, &boundary, weighting)
                        .map(|m| m.centre())
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, harmonic);
criterion_main!(benches);
