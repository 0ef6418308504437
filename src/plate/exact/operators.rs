//! The cotangent Laplace–Beltrami operator L and the lumped mass M of a
//! triangle mesh in 3D (a flat mesh is the special case z = 0).
//!
//! L is assembled straight into compressed columns: each triangle adds its
//! six off-diagonal half-edge weights to a per-vertex bucket (a counting
//! sort), then each column is sorted, merged and given its diagonal. No
//! global triplet sort. Plain Rust and glam only.

use super::{ExactError, PlateMesh};
use glam::DVec3;

/// How the lumped mass of a vertex is measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MassKind {
    /// Meyer et al.'s mixed Voronoi area (libigl's default): the Voronoi cell
    /// inside non-obtuse triangles, a half or a quarter of obtuse ones.
    #[default]
    Voronoi,
    /// A third of each incident triangle's area.
    Barycentric,
}

/// A symmetric sparse matrix with every entry stored, in compressed columns
/// (so equally in compressed rows), row indices sorted in each column.
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricCsc {
    /// The order n.
    pub n: usize,
    /// Column j's entries are `col_ptr[j]..col_ptr[j + 1]`.
    pub col_ptr: Vec<usize>,
    /// Row index of each entry.
    pub row_idx: Vec<u32>,
    /// Value of each entry.
    pub values: Vec<f64>,
}

impl SymmetricCsc {
    /// Column j as (row, value) pairs.
    pub fn column(&self, j: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let range = self.col_ptr[j]..self.col_ptr[j + 1];
        self.row_idx[range.clone()]
            .iter()
            .zip(&self.values[range])
            .map(|(&i, &v)| (i as usize, v))
    }

    /// y = A x.
    pub fn mul_vec(&self, x: &[f64]) -> Vec<f64> {
        (0..self.n)
            .map(|j| self.column(j).map(|(i, v)| v * x[i]).sum())
            .collect()
    }
}

/// The operators of a mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct Operators {
    /// The cotangent Laplacian, positive semi-definite: `L_ij = −(cot α +
    /// cot β) / 2` on an edge, `L_ii = −Σ_j L_ij`. Boundary rows included.
    pub laplacian: SymmetricCsc,
    /// The lumped mass (area) of each vertex; 0 for a vertex that no
    /// triangle with area touches.
    pub mass: Vec<f64>,
    /// Triangles left out for having (almost) no area: their cotangents
    /// would be infinite.
    pub skipped_triangles: usize,
}

/// A triangle whose doubled area is below this fraction of its longest edge
/// squared is skipped: its smallest angle is then under about 1e-12 rad and
/// its cotangent beyond 1e12, which only ruins the conditioning.
const DEGENERATE_RATIO: f64 = 1e-12;

/// Checks `mesh` and assembles L and M.
pub fn operators(mesh: &PlateMesh, mass_kind: MassKind) -> Result<Operators, ExactError> {
    validate(mesh)?;
    let n = mesh.positions.len();
    let mut mass = vec![0.0; n];
    let mut skipped = 0;
    // Per triangle: the cotangent weights of its edges (bc, ca, ab), or None.
    let weights: Vec<Option<[f64; 3]>> = mesh
        .triangles
        .iter()
        .map(|t| {
            let w = triangle_terms(mesh, t, mass_kind, &mut mass);
            skipped += usize::from(w.is_none());
            w
        })
        .collect();
    let laplacian = assemble_laplacian(n, &mesh.triangles, &weights)?;
    Ok(Operators {
        laplacian,
        mass,
        skipped_triangles: skipped,
    })
}

/// Finite positions, in-range and distinct triangle indices, one `fixed`
/// flag per vertex.
fn validate(mesh: &PlateMesh) -> Result<(), ExactError> {
    let n = mesh.positions.len();
    if mesh.fixed.len() != n {
        return Err(ExactError::FixedLength {
            vertices: n,
            flags: mesh.fixed.len(),
        });
    }
    if n > u32::MAX as usize {
        return Err(ExactError::TooLarge(n));
    }
    if let Some(vertex) = mesh.positions.iter().position(|p| !p.is_finite()) {
        return Err(ExactError::NotFinite { vertex });
    }
    for (triangle, t) in mesh.triangles.iter().enumerate() {
        if t.iter().any(|&i| i as usize >= n) {
            return Err(ExactError::IndexOutOfRange { triangle });
        }
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            return Err(ExactError::RepeatedVertex { triangle });
        }
    }
    Ok(())
}

/// Adds triangle `t`'s lumped mass to `mass` and returns half the cotangent
/// of the angle opposite each edge (bc, ca, ab); None for a degenerate one.
fn triangle_terms(
    mesh: &PlateMesh,
    t: &[u32; 3],
    mass_kind: MassKind,
    mass: &mut [f64],
) -> Option<[f64; 3]> {
    let p: [DVec3; 3] = t.map(|i| mesh.positions[i as usize]);
    // e[k] is the edge opposite vertex k.
    let e = [p[2] - p[1], p[0] - p[2], p[1] - p[0]];
    let twice_area = e[0].cross(e[1]).length();
    let longest = e.iter().map(|v| v.length_squared()).fold(0.0, f64::max);
    if twice_area.is_nan() || twice_area <= DEGENERATE_RATIO * longest {
        return None;
    }
    // cot at vertex k = (edges leaving k)·(each other) / (2 area).
    let cot = [
        -e[1].dot(e[2]) / twice_area,
        -e[2].dot(e[0]) / twice_area,
        -e[0].dot(e[1]) / twice_area,
    ];
    let area = twice_area / 2.0;
    let lumped = match mass_kind {
        MassKind::Barycentric => [area / 3.0; 3],
        MassKind::Voronoi => mixed_voronoi(area, &cot, &e),
    };
    for k in 0..3 {
        mass[t[k] as usize] += lumped[k];
    }
    Some(cot.map(|c| c / 2.0))
}

/// Meyer et al. (2003): the Voronoi area of each corner in a non-obtuse
/// triangle, else half the area to the obtuse corner and a quarter to the
/// others (the Voronoi cell would leave the triangle).
fn mixed_voronoi(area: f64, cot: &[f64; 3], e: &[DVec3; 3]) -> [f64; 3] {
    if let Some(obtuse) = (0..3).find(|&k| cot[k] < 0.0) {
        let mut m = [area / 4.0; 3];
        m[obtuse] = area / 2.0;
        return m;
    }
    // Corner k's cell: its two edges, each weighted by the opposite cotangent.
    let l2 = e.map(|v| v.length_squared());
    [
        (l2[2] * cot[2] + l2[1] * cot[1]) / 8.0,
        (l2[0] * cot[0] + l2[2] * cot[2]) / 8.0,
        (l2[1] * cot[1] + l2[0] * cot[0]) / 8.0,
    ]
}

/// L in compressed columns from the triangles' edge weights. An edge met by
/// more than two triangles makes the surface non-manifold, which the
/// discrete bilaplacian does not model: an error.
fn assemble_laplacian(
    n: usize,
    triangles: &[[u32; 3]],
    weights: &[Option<[f64; 3]>],
) -> Result<SymmetricCsc, ExactError> {
    // Bucket sizes: two half-edges per corner (skipped triangles keep their
    // pattern so that the manifold check sees them, with weight 0).
    let mut start = vec![0usize; n + 1];
    for t in triangles {
        for &v in t {
            start[v as usize + 1] += 2;
        }
    }
    for i in 0..n {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut entries = vec![(0u32, 0.0f64); start[n]];
    for (t, w) in triangles.iter().zip(weights) {
        let w = w.unwrap_or([0.0; 3]);
        // Edge k joins the two corners other than k.
        for (k, &wk) in w.iter().enumerate() {
            let (a, b) = (t[(k + 1) % 3], t[(k + 2) % 3]);
            for (from, to) in [(a, b), (b, a)] {
                entries[fill[from as usize]] = (to, wk);
                fill[from as usize] += 1;
            }
        }
    }
    let mut col_ptr = Vec::with_capacity(n + 1);
    let mut row_idx = Vec::with_capacity(start[n] / 2 + n);
    let mut values = Vec::with_capacity(start[n] / 2 + n);
    col_ptr.push(0);
    for j in 0..n {
        let bucket = &mut entries[start[j]..start[j + 1]];
        bucket.sort_unstable_by_key(|&(i, _)| i);
        emit_column(j as u32, bucket, &mut row_idx, &mut values)?;
        col_ptr.push(row_idx.len());
    }
    Ok(SymmetricCsc {
        n,
        col_ptr,
        row_idx,
        values,
    })
}

/// Merges a sorted bucket's repeated rows (one per incident triangle),
/// negates the weights and puts the diagonal in its sorted place.
fn emit_column(
    j: u32,
    bucket: &[(u32, f64)],
    row_idx: &mut Vec<u32>,
    values: &mut Vec<f64>,
) -> Result<(), ExactError> {
    let mut diagonal = 0.0;
    let mut diagonal_slot = None;
    let mut k = 0;
    while k < bucket.len() {
        let i = bucket[k].0;
        let (mut weight, mut count) = (0.0, 0);
        while k < bucket.len() && bucket[k].0 == i {
            weight += bucket[k].1;
            count += 1;
            k += 1;
        }
        if count > 2 {
            return Err(ExactError::NonManifoldEdge {
                a: j.min(i),
                b: j.max(i),
                triangles: count,
            });
        }
        if diagonal_slot.is_none() && i > j {
            diagonal_slot = Some(row_idx.len());
            row_idx.push(j);
            values.push(0.0);
        }
        row_idx.push(i);
        values.push(-weight);
        diagonal += weight;
    }
    let slot = diagonal_slot.unwrap_or_else(|| {
        row_idx.push(j);
        values.push(0.0);
        row_idx.len() - 1
    });
    values[slot] = diagonal;
    Ok(())
}
