//! A first guess for Newton's method on a fine mesh (nested iteration):
//! the same plate on a mesh of the same region with an eighth of the
//! vertices, converged along the load fractions there (a tenth of the work)
//! and interpolated. It is within the coarse mesh's discretisation error of
//! the answer, so on the fine mesh Newton's method starts at the full load
//! and takes a handful of iterations; the answer is still the fine mesh's
//! own equilibrium, to the same tolerance.

use super::{
    LargeDeflection, LargeError, NewtonOptions, NewtonProgress, solve_large_deflection_with,
};
use crate::geometry::locate::Locator;
use crate::geometry::triangulate::ChartMesh;
use crate::plate::exact::{BoundaryShape, PlateMesh, Support};
use glam::{DVec2, DVec3};

/// Meshes with fewer vertices are solved from 0: the guess would save
/// little.
pub(super) const FINE: usize = 2_000;

/// The coarse mesh has about 1 / COARSENING of the vertices.
const COARSENING: usize = 8;

/// The coarse solve's tolerance at most: its discretisation error (some
/// 10⁻³ of w at 2.5k vertices) is far larger, and the fine mesh's residuals
/// from the guess are the same as from one converged to 10⁻⁷ (Figure 3:
/// 0.75, 1.6e-3, 2.4e-6, 2.4e-11).
const COARSE_TOLERANCE: f64 = 1e-5;

/// The guessed in-plane displacement and deflection, per fine vertex.
pub(super) struct Guess {
    pub(super) u: Vec<DVec2>,
    pub(super) w: Vec<f64>,
}

/// The coarse mesh's solution of `problem`, interpolated at its mesh's
/// vertices; None for a small mesh, an edge that is not one loop of fixed
/// vertices, or a coarse mesh or solve that fails. The coarse solve's
/// Newton iterations are reported to `progress` too, so that it can be
/// cancelled ([`LargeError::Cancelled`], the one error passed on).
pub(super) fn guess(
    problem: &LargeDeflection<'_>,
    options: &NewtonOptions,
    progress: &mut dyn FnMut(&NewtonProgress) -> bool,
) -> Result<Option<Guess>, LargeError> {
    let mesh = problem.mesh;
    let nv = mesh.positions.len();
    if nv < FINE {
        return Ok(None);
    }
    let Some(boundary) = boundary_loop(mesh) else {
        return Ok(None);
    };
    let flat: Vec<DVec2> = mesh.positions.iter().map(|p| p.truncate()).collect();
    let polygon: Vec<DVec2> = boundary.iter().map(|&v| flat[v as usize]).collect();
    let Ok(chart) = ChartMesh::with_vertices(&polygon, nv / COARSENING) else {
        return Ok(None);
    };
    if 2 * chart.points.len() > nv {
        return Ok(None);
    }
    let coarse_mesh = PlateMesh {
        positions: chart.points.iter().map(|p| p.extend(0.0)).collect(),
        triangles: chart.triangles.clone(),
        fixed: chart.boundary_mask(),
    };
    // The fine mesh's per-vertex inputs (heights, given curvatures), read
    // at the coarse vertices.
    let inward = inward(mesh, &flat);
    let fine = Locator::new(&flat, &mesh.triangles);
    let read_fine = |values: &[f64]| -> Vec<f64> {
        chart
            .points
            .iter()
            .map(|&p| fine.interpolate(values, p).unwrap_or(0.0))
            .collect()
    };
    let heights = problem.initial_height.map(read_fine);
    let shape = problem.load_shape.map(read_fine);
    let support = match &problem.support.shape {
        BoundaryShape::Curvature(k) if k.len() == nv => Support {
            shape: BoundaryShape::Curvature(read_fine(k)),
            ..problem.support.clone()
        },
        _ => problem.support.clone(),
    };
    let coarse = LargeDeflection {
        mesh: &coarse_mesh,
        support,
        in_plane: problem.in_plane,
        material: problem.material,
        load: problem.load,
        load_shape: shape.as_deref(),
        initial_height: heights.as_deref(),
    };
    let coarse_options = NewtonOptions {
        tolerance: options.tolerance.max(COARSE_TOLERANCE),
        ..options.clone()
    };
    let solution = match solve_large_deflection_with(&coarse, &coarse_options, progress) {
        Ok(solution) => solution,
        Err(LargeError::Cancelled(f)) => return Err(LargeError::Cancelled(f)),
        Err(_) => return Ok(None),
    };
    let values: Vec<DVec3> = solution
        .u
        .iter()
        .zip(&solution.w)
        .map(|(u, &w)| u.extend(w))
        .collect();
    let locator = Locator::new(&chart.points, &chart.triangles);
    let quadratic = Quadratic::new(&chart.points, &chart.triangles, &values);
    let mut guess = Guess {
        u: vec![DVec2::ZERO; nv],
        w: vec![0.0; nv],
    };
    // Every vertex: a sliding edge's move in the plane too.
    for v in 0..nv {
        // A vertex just outside the coarse mesh (by a boundary chord's
        // sagitta) is read a little inside.
        let p = flat[v];
        let found = [0.0, 0.5, 1.0, 2.0, 4.0]
            .iter()
            .find_map(|&s| locator.locate(p + s * inward[v]));
        if let Some(location) = found {
            let value = quadratic.at(location.triangle as usize, location.barycentric);
            guess.u[v] = value.truncate();
            guess.w[v] = value.z;
        }
    }
    Ok(Some(guess))
}

/// A field given per vertex of a triangulation, read between them by the
/// quadratic on each triangle through the vertex values and, at the edge
/// midpoints, the values that the vertices' recovered gradients (each the
/// area-weighted mean of its triangles') give: `f_ab = (f_a + f_b) / 2 +
/// (g_a − g_b)·(p_b − p_a) / 8`, exact for a quadratic. Linear
/// interpolation would leave a kink at every coarse edge, which the fine
/// mesh's bending and stretching read as a force of the coarse spacing's
/// order.
struct Quadratic<'a> {
    points: &'a [DVec2],
    triangles: &'a [[u32; 3]],
    values: &'a [DVec3],
    /// Per vertex, ∂/∂x and ∂/∂y of the three fields.
    gradients: Vec<[DVec3; 2]>,
}

impl<'a> Quadratic<'a> {
    fn new(points: &'a [DVec2], triangles: &'a [[u32; 3]], values: &'a [DVec3]) -> Self {
        let mut sum = vec![[DVec3::ZERO; 2]; points.len()];
        let mut weight = vec![0.0; points.len()];
        for t in triangles {
            let [a, b, c] = t.map(|i| i as usize);
            let (e1, e2) = (points[b] - points[a], points[c] - points[a]);
            let twice = e1.perp_dot(e2);
            if twice == 0.0 || !twice.is_finite() {
                continue;
            }
            // ∇f = (Δf₁ perp(e₂)ᵀ − Δf₂ perp(e₁)ᵀ) / 2A in components.
            let (d1, d2) = (values[b] - values[a], values[c] - values[a]);
            let gx = (d1 * e2.y - d2 * e1.y) / twice;
            let gy = (d2 * e1.x - d1 * e2.x) / twice;
            let area = twice.abs() / 2.0;
            for v in [a, b, c] {
                sum[v][0] += area * gx;
                sum[v][1] += area * gy;
                weight[v] += area;
            }
        }
        let gradients = sum
            .iter()
            .zip(&weight)
            .map(|(g, &w)| {
                if w > 0.0 {
                    [g[0] / w, g[1] / w]
                } else {
                    [DVec3::ZERO; 2]
                }
            })
            .collect();
        Self {
            points,
            triangles,
            values,
            gradients,
        }
    }

    /// The field at barycentric coordinates `l` of triangle `t`.
    fn at(&self, t: usize, l: [f64; 3]) -> DVec3 {
        let v = self.triangles[t].map(|i| i as usize);
        let mid = |i: usize, j: usize| {
            let (a, b) = (v[i], v[j]);
            let d = self.points[b] - self.points[a];
            let slope = |k: usize| self.gradients[k][0] * d.x + self.gradients[k][1] * d.y;
            (self.values[a] + self.values[b]) / 2.0 + (slope(a) - slope(b)) / 8.0
        };
        let mut f = DVec3::ZERO;
        for i in 0..3 {
            f += self.values[v[i]] * (l[i] * (2.0 * l[i] - 1.0));
        }
        f + mid(0, 1) * (4.0 * l[0] * l[1])
            + mid(1, 2) * (4.0 * l[1] * l[2])
            + mid(2, 0) * (4.0 * l[2] * l[0])
    }
}

/// The mesh's boundary as one loop of vertices, when its boundary edges
/// (those one triangle has) form exactly one loop and its fixed vertices
/// are exactly that loop's.
fn boundary_loop(mesh: &PlateMesh) -> Option<Vec<u32>> {
    let nv = mesh.positions.len();
    let mut edges: Vec<(u32, u32)> = mesh
        .triangles
        .iter()
        .flat_map(|t| (0..3).map(move |k| (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]))))
        .collect();
    if edges.iter().any(|&(_, b)| b as usize >= nv) {
        return None;
    }
    edges.sort_unstable();
    let mut next = vec![[u32::MAX; 2]; nv];
    let mut count = vec![0u8; nv];
    let mut k = 0;
    let mut boundary_edges = 0;
    while k < edges.len() {
        let mut end = k + 1;
        while end < edges.len() && edges[end] == edges[k] {
            end += 1;
        }
        if end - k == 1 {
            let (a, b) = edges[k];
            for (from, to) in [(a, b), (b, a)] {
                let c = &mut count[from as usize];
                if *c >= 2 {
                    return None; // a vertex where the boundary touches itself
                }
                next[from as usize][*c as usize] = to;
                *c += 1;
            }
            boundary_edges += 1;
        }
        k = end;
    }
    let first = (0..nv).find(|&v| count[v] > 0)?;
    let mut ring = vec![first as u32];
    let (mut previous, mut current) = (first as u32, next[first][0]);
    while current as usize != first {
        if count[current as usize] != 2 || ring.len() > boundary_edges {
            return None;
        }
        ring.push(current);
        let [a, b] = next[current as usize];
        let following = if a == previous { b } else { a };
        previous = current;
        current = following;
    }
    let mut on_loop = vec![false; nv];
    for &v in &ring {
        on_loop[v as usize] = true;
    }
    let one_loop = ring.len() == boundary_edges;
    let fixed_is_loop =
        (0..nv).all(|v| mesh.fixed[v] == on_loop[v] || count[v] == 0 && !mesh.fixed[v]);
    (one_loop && fixed_is_loop && ring.len() >= 3).then_some(ring)
}

/// Per vertex, a short step into the mesh: a third of the mean from the
/// vertex to its triangles' centroids.
fn inward(mesh: &PlateMesh, flat: &[DVec2]) -> Vec<DVec2> {
    let mut sum = vec![DVec2::ZERO; flat.len()];
    let mut count = vec![0u32; flat.len()];
    for t in &mesh.triangles {
        let centroid = (flat[t[0] as usize] + flat[t[1] as usize] + flat[t[2] as usize]) / 3.0;
        for &v in t {
            sum[v as usize] += centroid - flat[v as usize];
            count[v as usize] += 1;
        }
    }
    sum.iter()
        .zip(&count)
        .map(|(s, &c)| {
            if c > 0 {
                *s / (3.0 * c as f64)
            } else {
                DVec2::ZERO
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plate::exact::test_meshes::disk;

    /// A disk's rim is its one loop; an interior vertex held too, or a
    /// rim vertex left free, leaves no loop to mesh.
    #[test]
    fn the_boundary_is_one_loop_of_the_fixed_vertices() {
        let mut mesh = disk(4);
        let ring = boundary_loop(&mesh).unwrap();
        assert_eq!(ring.len(), 24);
        for pair in ring.windows(2) {
            let (a, b) = (
                mesh.positions[pair[0] as usize],
                mesh.positions[pair[1] as usize],
            );
            assert!((a - b).length() < 0.3 && (a.length() - 1.0).abs() < 1e-12);
        }
        mesh.fixed[0] = true;
        assert!(boundary_loop(&mesh).is_none());
        mesh.fixed[0] = false;
        mesh.fixed[ring[3] as usize] = false;
        assert!(boundary_loop(&mesh).is_none());
    }
}
