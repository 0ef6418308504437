//! Structured meshes for the tests: a disk of rings and a square grid,
//! boundary vertices fixed. Independent of the crate's own triangulator so
//! that the plate's tests check the plate alone.

use super::PlateMesh;
use glam::DVec3;
use std::f64::consts::TAU;

/// The unit disk: a centre vertex and `rings` rings, ring k with 6k
/// vertices at radius k / rings (the rim is the inscribed 6·rings-gon).
pub(crate) fn disk(rings: usize) -> PlateMesh {
    let mut positions = vec![DVec3::ZERO];
    let mut start = vec![0usize];
    for k in 1..=rings {
        start.push(positions.len());
        let r = k as f64 / rings as f64;
        for i in 0..6 * k {
            let t = TAU * i as f64 / (6 * k) as f64;
            positions.push(DVec3::new(r * t.cos(), r * t.sin(), 0.0));
        }
    }
    let mut triangles = Vec::new();
    for k in 1..=rings {
        let (na, nb) = (6 * (k - 1), 6 * k);
        if k == 1 {
            triangles.extend((0..nb).map(|j| [0, (1 + j) as u32, (1 + (j + 1) % nb) as u32]));
            continue;
        }
        let a = |i: usize| (start[k - 1] + i % na) as u32;
        let b = |j: usize| (start[k] + j % nb) as u32;
        let (mut i, mut j) = (0, 0);
        while i < na || j < nb {
            let next_b = (j + 1) as f64 / nb as f64;
            let next_a = (i + 1) as f64 / na as f64;
            if j < nb && (i >= na || next_b <= next_a) {
                triangles.push([a(i), b(j), b(j + 1)]);
                j += 1;
            } else {
                triangles.push([a(i), b(j), a(i + 1)]);
                i += 1;
            }
        }
    }
    let n = positions.len();
    let fixed = (0..n).map(|v| v >= start[rings]).collect();
    PlateMesh {
        positions,
        triangles,
        fixed,
    }
}

/// The square [0, side]² as an n × n grid of cells, each cut along the
/// diagonal that points at the centre (symmetric under the square's
/// rotations and reflections); vertex `j (n + 1) + i` at (i, j) side / n.
pub(crate) fn square(n: usize, side: f64) -> PlateMesh {
    let h = side / n as f64;
    let index = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let mut positions = Vec::new();
    let mut fixed = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            positions.push(DVec3::new(i as f64 * h, j as f64 * h, 0.0));
            fixed.push(i == 0 || j == 0 || i == n || j == n);
        }
    }
    let mut triangles = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (
                index(i, j),
                index(i + 1, j),
                index(i + 1, j + 1),
                index(i, j + 1),
            );
            if (2 * i < n) == (2 * j < n) {
                triangles.push([a, b, c]);
                triangles.push([a, c, d]);
            } else {
                triangles.push([a, b, d]);
                triangles.push([b, c, d]);
            }
        }
    }
    PlateMesh {
        positions,
        triangles,
        fixed,
    }
}
