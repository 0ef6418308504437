//! Where φ is largest: at a vertex, or refined by a local quadratic fit.

use super::PlateMesh;
use glam::{DVec2, DVec3};

/// A maximum of φ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// The vertex with the largest φ.
    pub vertex: u32,
    /// φ there (refined: the fitted quadratic's maximum).
    pub value: f64,
    /// Where (refined: in the vertex's tangent plane, so off a curved
    /// surface by O(h²) times its curvature).
    pub position: DVec3,
}

/// The vertex with the largest φ (NaN never wins).
pub(super) fn vertex_max(phi: &[f64], positions: &[DVec3]) -> Option<Peak> {
    let (vertex, &value) = phi
        .iter()
        .enumerate()
        .filter(|(_, v)| !v.is_nan())
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    Some(Peak {
        vertex: vertex as u32,
        value,
        position: *positions.get(vertex)?,
    })
}

/// The vertex maximum moved to the maximum of the least-squares quadratic
/// through its two rings, when that quadratic is concave and peaks within
/// the first ring; else the vertex maximum.
pub(super) fn refined_max(phi: &[f64], mesh: &PlateMesh) -> Option<Peak> {
    let peak = vertex_max(phi, &mesh.positions)?;
    Some(fit_peak(phi, mesh, peak).unwrap_or(peak))
}

fn fit_peak(phi: &[f64], mesh: &PlateMesh, peak: Peak) -> Option<Peak> {
    let centre = peak.vertex;
    let ring1 = neighbours(&mesh.triangles, &[centre]);
    let mut seeds = ring1.clone();
    seeds.push(centre);
    let ring2 = neighbours(&mesh.triangles, &seeds);
    let origin = peak.position;
    let normal = vertex_normal(mesh, centre)?;
    let (t1, t2) = normal.any_orthonormal_pair();
    let local = |v: u32| {
        let d = mesh.positions[v as usize] - origin;
        DVec2::new(d.dot(t1), d.dot(t2))
    };
    let radius = ring1.iter().map(|&v| local(v).length()).fold(0.0, f64::max);
    if radius <= 0.0 {
        return None;
    }
    // Coordinates in units of the ring's radius keep the normal equations
    // well conditioned whatever the mesh's scale.
    let samples: Vec<(DVec2, f64)> = ring2
        .iter()
        .chain(&ring1)
        .chain(std::iter::once(&centre))
        .map(|&v| Some((local(v) / radius, *phi.get(v as usize)?)))
        .collect::<Option<_>>()?;
    let c = fit_quadratic(&samples)?;
    // φ ≈ c0 + c1 u + c2 v + c3 u² + c4 uv + c5 v²; ∇φ = 0 at the peak.
    let (a, b, d) = (2.0 * c[3], c[4], 2.0 * c[5]);
    let det = a * d - b * b;
    if !(a < 0.0 && det > 0.0) {
        return None; // not concave: no single maximum
    }
    let u = DVec2::new(-(d * c[1] - b * c[2]) / det, -(a * c[2] - b * c[1]) / det);
    if u.length() > 1.0 {
        return None;
    }
    let value =
        c[0] + c[1] * u.x + c[2] * u.y + c[3] * u.x * u.x + c[4] * u.x * u.y + c[5] * u.y * u.y;
    Some(Peak {
        vertex: centre,
        value,
        position: origin + radius * (u.x * t1 + u.y * t2),
    })
}

/// The vertices sharing a triangle with any of `seeds`, seeds excluded.
fn neighbours(triangles: &[[u32; 3]], seeds: &[u32]) -> Vec<u32> {
    let mut out: Vec<u32> = triangles
        .iter()
        .filter(|t| t.iter().any(|v| seeds.contains(v)))
        .flatten()
        .copied()
        .filter(|v| !seeds.contains(v))
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}

/// The area-weighted normal of the vertex's triangles, each turned to agree
/// with the first (the mesh's orientation need not be consistent).
fn vertex_normal(mesh: &PlateMesh, vertex: u32) -> Option<DVec3> {
    let mut sum = DVec3::ZERO;
    for t in mesh.triangles.iter().filter(|t| t.contains(&vertex)) {
        let p = t.map(|i| mesh.positions[i as usize]);
        let n = (p[1] - p[0]).cross(p[2] - p[0]);
        sum += if n.dot(sum) < 0.0 { -n } else { n };
    }
    sum.try_normalize()
}

/// Least-squares coefficients of `c0 + c1 u + c2 v + c3 u² + c4 uv + c5 v²`.
fn fit_quadratic(samples: &[(DVec2, f64)]) -> Option<[f64; 6]> {
    if samples.len() < 6 {
        return None;
    }
    let mut a = [[0.0; 7]; 6];
    for &(p, value) in samples {
        let basis = [1.0, p.x, p.y, p.x * p.x, p.x * p.y, p.y * p.y];
        for r in 0..6 {
            for c in 0..6 {
                a[r][c] += basis[r] * basis[c];
            }
            a[r][6] += basis[r] * value;
        }
    }
    solve_6(a)
}

/// Gaussian elimination with partial pivoting on an augmented 6×7 system.
fn solve_6(mut a: [[f64; 7]; 6]) -> Option<[f64; 6]> {
    for col in 0..6 {
        let pivot = (col..6).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col].abs() < 1e-12 {
            return None;
        }
        a.swap(col, pivot);
        let pivot_row = a[col];
        for row in a.iter_mut().skip(col + 1) {
            let f = row[col] / pivot_row[col];
            for (x, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                *x -= f * p;
            }
        }
    }
    let mut x = [0.0; 6];
    for row in (0..6).rev() {
        let tail: f64 = (row + 1..6).map(|k| a[row][k] * x[k]).sum();
        x[row] = (a[row][6] - tail) / a[row][row];
    }
    Some(x)
}
