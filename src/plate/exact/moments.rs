//! Bending moments and stresses from a solved deflection.
//!
//! The P1 field w has no second derivatives of its own. Its Laplacian is
//! the mixed method's `−M⁻¹ L w`; the rest of the curvature is recovered
//! at each vertex by a least-squares cubic fitted to w over the vertex's
//! rings (at least [`MIN_SAMPLES`] vertices, so that a boundary vertex's
//! one-sided neighbourhood still determines the cubic). The cubic's
//! curvature at the vertex is exact for a cubic w and O(h²) off it, where
//! the quadratic fit's one-sided error would be O(h): that matters at a
//! clamped edge, where the largest moment is. Then, for a plate of
//! rigidity D and Poisson ratio μ (Timoshenko & Woinowsky-Krieger §10),
//! `Mx = −D (w_xx + μ w_yy)`, `My = −D (w_yy + μ w_xx)`,
//! `Mxy = −D (1 − μ) w_xy`, and the largest bending stress `6 |M| / h²`.
//!
//! The mesh is read as flat in the xy plane (a chart's mesh); a curved
//! mesh's z is ignored.

use super::boundary::BoundaryGeometry;
use super::{MassKind, PlateMesh, operators};
use crate::plate::edge::Edge;
use glam::DVec2;

/// The fewest vertices a fit uses: the cubic has 10 coefficients.
pub const MIN_SAMPLES: usize = 20;

/// The most rings a fit reaches out to gather [`MIN_SAMPLES`] vertices.
const MAX_RINGS: usize = 4;

/// The second derivatives of w at a vertex.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Curvature {
    /// ∂²w/∂x².
    pub xx: f64,
    /// ∂²w/∂y².
    pub yy: f64,
    /// ∂²w/∂x∂y.
    pub xy: f64,
}

/// The bending and twisting moments at a vertex (moment per unit length).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Moment {
    /// Mx = −D (w_xx + μ w_yy).
    pub mx: f64,
    /// My = −D (w_yy + μ w_xx).
    pub my: f64,
    /// Mxy = −D (1 − μ) w_xy.
    pub mxy: f64,
}

impl Moment {
    /// The moments of curvature `k` in a plate of rigidity D and ratio μ.
    pub fn of(k: Curvature, rigidity: f64, poisson_ratio: f64) -> Self {
        Self {
            mx: -rigidity * (k.xx + poisson_ratio * k.yy),
            my: -rigidity * (k.yy + poisson_ratio * k.xx),
            mxy: -rigidity * (1.0 - poisson_ratio) * k.xy,
        }
    }

    /// The principal moments (M1 ≥ M2), the eigenvalues of [[Mx, Mxy],
    /// [Mxy, My]].
    pub fn principal(&self) -> (f64, f64) {
        let mean = (self.mx + self.my) / 2.0;
        let radius = ((self.mx - self.my) / 2.0).hypot(self.mxy);
        (mean + radius, mean - radius)
    }

    /// The principal moment of largest magnitude, with its sign.
    pub fn largest_principal(&self) -> f64 {
        let (a, b) = self.principal();
        if a.abs() >= b.abs() { a } else { b }
    }
}

/// The largest bending stress `6 |M| / h²` of a moment M per unit length in
/// a plate of thickness h (at its faces).
pub fn bending_stress(moment: f64, thickness: f64) -> f64 {
    6.0 * moment.abs() / (thickness * thickness)
}

/// The principal moment of largest magnitude over the mesh, and where.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakMoment {
    /// The vertex.
    pub vertex: u32,
    /// Its position in the plane.
    pub position: DVec2,
    /// The principal moment there, signed (negative: hogging).
    pub moment: f64,
}

/// The recovered curvature of `w` at every vertex of `mesh`, whose fixed
/// vertices are held by `edge`.
///
/// The trace comes from the mixed method's own Laplacian `Δw = −(L w)_i /
/// M_i` (second order at interior vertices, where a fit to the nodal
/// values meets their O(h²) ripple divided by h²), the deviator from the
/// cubic fit. At a clamped boundary vertex w and its slope vanish along
/// the edge, so the curvature is `Δw n nᵀ` with n the boundary's normal.
/// A vertex whose rings are too few for a cubic gets a quadratic fit, one
/// without even that zeros; a mesh the operators reject gets the fits alone.
pub fn curvatures(mesh: &PlateMesh, w: &[f64], edge: Edge) -> Vec<Curvature> {
    CurvatureRecovery::new(mesh, edge).curvatures(w)
}

/// What [`curvatures`] does to a w, built once for a mesh and an edge: the
/// recovery is linear in w (a least-squares fit is a fixed combination of
/// the values it fits), so each vertex's fit becomes weights on its
/// samples' values, and a new w (a newly painted load, a new edge's
/// moments) costs a sparse product instead of a fit per vertex.
pub struct CurvatureRecovery {
    /// Vertex v's samples are `weights[starts[v]..starts[v + 1]]`.
    starts: Vec<usize>,
    /// A sample's vertex and its weights in w_xx, w_yy and w_xy.
    weights: Vec<(u32, [f64; 3])>,
    /// The mixed Laplacian and lumped mass, for the trace (None where the
    /// operators reject the mesh: the fits alone then).
    laplacian: Option<(super::SymmetricCsc, Vec<f64>)>,
    /// What the trace does at each vertex.
    trace: Vec<Trace>,
}

/// How a vertex's recovered curvature takes the Laplacian's trace.
#[derive(Debug, Clone, Copy)]
enum Trace {
    /// Shifted so that its trace is the Laplacian's (an interior vertex).
    Shift,
    /// Δw n nᵀ (a clamped boundary vertex with a chord normal n).
    Normal(DVec2),
    /// The fit as it is (no mass, or a boundary vertex not so held).
    Fit,
}

impl CurvatureRecovery {
    /// The recovery on `mesh` held by `edge`.
    pub fn new(mesh: &PlateMesh, edge: Edge) -> Self {
        let adjacency = adjacency(mesh);
        let n = mesh.positions.len();
        let mut mark = vec![u32::MAX; n];
        let mut samples = Vec::new();
        let mut starts = Vec::with_capacity(n + 1);
        let mut weights = Vec::with_capacity(n * MIN_SAMPLES);
        starts.push(0);
        for v in 0..n {
            gather(&adjacency, v, &mut mark, &mut samples);
            fit_weights(mesh, v, &samples, &mut weights);
            starts.push(weights.len());
        }
        let ops = operators(mesh, MassKind::default()).ok();
        let geometry = BoundaryGeometry::of(mesh);
        let trace = (0..n)
            .map(|v| match &ops {
                Some(ops) if ops.mass[v] > 0.0 => {
                    if !(mesh.fixed[v] && geometry.on_boundary[v]) {
                        Trace::Shift
                    } else if edge == Edge::Clamped {
                        boundary_normal(mesh, &adjacency, &geometry, v)
                            .map_or(Trace::Fit, Trace::Normal)
                    } else {
                        Trace::Fit
                    }
                }
                _ => Trace::Fit,
            })
            .collect();
        Self {
            starts,
            weights,
            laplacian: ops.map(|ops| (ops.laplacian, ops.mass)),
            trace,
        }
    }

    /// The curvature of `w` at every vertex (see [`curvatures`]).
    pub fn curvatures(&self, w: &[f64]) -> Vec<Curvature> {
        let at = |u: u32| w.get(u as usize).copied().unwrap_or(0.0);
        let lw = self.laplacian.as_ref().map(|(l, _)| l.mul_vec(w));
        self.trace
            .iter()
            .enumerate()
            .map(|(v, trace)| {
                let mut k = Curvature::default();
                for &(u, [xx, yy, xy]) in &self.weights[self.starts[v]..self.starts[v + 1]] {
                    let wu = at(u);
                    k.xx += xx * wu;
                    k.yy += yy * wu;
                    k.xy += xy * wu;
                }
                let (Some(lw), Some((_, mass))) = (&lw, &self.laplacian) else {
                    return k;
                };
                let laplacian = -lw[v] / mass[v];
                match *trace {
                    Trace::Shift => {
                        let shift = (laplacian - k.xx - k.yy) / 2.0;
                        k.xx += shift;
                        k.yy += shift;
                        k
                    }
                    Trace::Normal(n) => Curvature {
                        xx: laplacian * n.x * n.x,
                        yy: laplacian * n.y * n.y,
                        xy: laplacian * n.x * n.y,
                    },
                    Trace::Fit => k,
                }
            })
            .collect()
    }

    /// The moments of `w` in a plate of rigidity D and Poisson ratio μ.
    pub fn moments(&self, w: &[f64], rigidity: f64, poisson_ratio: f64) -> Vec<Moment> {
        self.curvatures(w)
            .into_iter()
            .map(|k| Moment::of(k, rigidity, poisson_ratio))
            .collect()
    }
}

/// The unit normal to the boundary at v: perpendicular to the chord
/// through its two boundary neighbours.
fn boundary_normal(
    mesh: &PlateMesh,
    adjacency: &[Vec<u32>],
    geometry: &BoundaryGeometry,
    v: usize,
) -> Option<DVec2> {
    let ends: Vec<DVec2> = adjacency[v]
        .iter()
        .filter(|&&u| geometry.on_boundary[u as usize] && mesh.fixed[u as usize])
        .map(|&u| {
            let p = mesh.positions[u as usize];
            DVec2::new(p.x, p.y)
        })
        .collect();
    // Only a vertex with exactly two boundary neighbours has a chord (a
    // diagonal across a thin corner could add a third).
    let [a, b] = ends[..] else { return None };
    (b - a).perp().try_normalize()
}

/// The moments at every vertex for a deflection `w` of a plate of rigidity
/// D and Poisson ratio μ held by `edge`.
pub fn moments(
    mesh: &PlateMesh,
    w: &[f64],
    edge: Edge,
    rigidity: f64,
    poisson_ratio: f64,
) -> Vec<Moment> {
    curvatures(mesh, w, edge)
        .into_iter()
        .map(|k| Moment::of(k, rigidity, poisson_ratio))
        .collect()
}

/// The vertex whose largest principal moment is largest in magnitude; None
/// for no vertices (NaN never wins).
pub fn peak_moment(mesh: &PlateMesh, moments: &[Moment]) -> Option<PeakMoment> {
    let (vertex, moment) = moments
        .iter()
        .map(Moment::largest_principal)
        .enumerate()
        .filter(|(_, m)| !m.is_nan())
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))?;
    let p = mesh.positions.get(vertex)?;
    Some(PeakMoment {
        vertex: vertex as u32,
        position: DVec2::new(p.x, p.y),
        moment,
    })
}

/// Each vertex's neighbours in compressed rows.
fn adjacency(mesh: &PlateMesh) -> Vec<Vec<u32>> {
    let mut nb: Vec<Vec<u32>> = vec![Vec::new(); mesh.positions.len()];
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            nb[a as usize].push(b);
            nb[b as usize].push(a);
        }
    }
    for list in &mut nb {
        list.sort_unstable();
        list.dedup();
    }
    nb
}

/// `samples` becomes v and its rings, ring by ring, until there are
/// MIN_SAMPLES or MAX_RINGS rings.
fn gather(adjacency: &[Vec<u32>], v: usize, mark: &mut [u32], samples: &mut Vec<u32>) {
    samples.clear();
    samples.push(v as u32);
    mark[v] = v as u32;
    let mut ring_start = 0;
    for _ in 0..MAX_RINGS {
        if samples.len() >= MIN_SAMPLES {
            break;
        }
        let ring_end = samples.len();
        for k in ring_start..ring_end {
            for &u in &adjacency[samples[k] as usize] {
                if mark[u as usize] != v as u32 {
                    mark[u as usize] = v as u32;
                    samples.push(u);
                }
            }
        }
        if samples.len() == ring_end {
            break;
        }
        ring_start = ring_end;
    }
}

/// Appends the weights with which the least-squares cubic (else
/// quadratic) through the values at `samples` gives its curvature at v,
/// in coordinates scaled by the samples' radius; none where neither fit
/// is determined (the curvature is then zero).
fn fit_weights(mesh: &PlateMesh, v: usize, samples: &[u32], out: &mut Vec<(u32, [f64; 3])>) {
    let origin = mesh.positions[v];
    let local: Vec<DVec2> = samples
        .iter()
        .map(|&u| {
            let d = mesh.positions[u as usize] - origin;
            DVec2::new(d.x, d.y)
        })
        .collect();
    let radius = local.iter().map(|p| p.length()).fold(0.0, f64::max);
    if radius <= 0.0 {
        return;
    }
    for terms in [10, 6] {
        if local.len() < terms + 2 {
            continue;
        }
        let basis: Vec<[f64; 10]> = local.iter().map(|p| monomials(*p / radius)).collect();
        // Rows 3, 4 and 5 of the normal matrix's inverse: the x², xy and
        // y² coefficients as combinations of the fitted values.
        // The normal matrix with e₃, e₄, e₅ beside it: one elimination
        // gives rows 3, 4 and 5 of its inverse (it is symmetric). On the
        // stack: this runs once per vertex of every solve.
        let mut a = [[0.0; 13]; 10];
        for b in &basis {
            for (r, br) in b[..terms].iter().enumerate() {
                for (x, bc) in a[r][r..terms].iter_mut().zip(&b[r..terms]) {
                    *x += br * bc;
                }
            }
        }
        for r in 1..terms {
            let (above, below) = a.split_at_mut(r);
            for (c, row) in above.iter().enumerate() {
                below[0][c] = row[r];
            }
        }
        for (j, k) in [3, 4, 5].into_iter().enumerate() {
            a[k][terms + j] = 1.0;
        }
        let Some(x) = solve_dense(&mut a, terms) else {
            continue;
        };
        let rows: [[f64; 10]; 3] = std::array::from_fn(|j| {
            let mut row = [0.0; 10];
            for t in 0..terms {
                row[t] = x[t][j];
            }
            row
        });
        let s = radius * radius;
        for (&u, b) in samples.iter().zip(&basis) {
            let dot = |row: &[f64; 10]| (0..terms).map(|t| row[t] * b[t]).sum::<f64>();
            out.push((
                u,
                [
                    2.0 * dot(&rows[0]) / s,
                    2.0 * dot(&rows[2]) / s,
                    dot(&rows[1]) / s,
                ],
            ));
        }
        return;
    }
}

/// The monomials 1, x, y, x², xy, y², x³, x²y, xy², y³ at p.
fn monomials(p: DVec2) -> [f64; 10] {
    let (x, y) = (p.x, p.y);
    [
        1.0,
        x,
        y,
        x * x,
        x * y,
        y * y,
        x * x * x,
        x * x * y,
        x * y * y,
        y * y * y,
    ]
}

/// Gaussian elimination with partial pivoting on the n × n system in
/// `a`'s first n columns with its three right-hand sides in the next
/// three (n ≤ 10); the solution's rows; None when a pivot is
/// (relatively) zero.
fn solve_dense(a: &mut [[f64; 13]; 10], n: usize) -> Option<[[f64; 3]; 10]> {
    let width = n + 3;
    let scale = (0..n).map(|i| a[i][i].abs()).fold(0.0, f64::max);
    for col in 0..n {
        let pivot = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col].abs().partial_cmp(&(1e-12 * scale)) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        a.swap(col, pivot);
        let pivot_row = a[col];
        for row in a.iter_mut().take(n).skip(col + 1) {
            let f = row[col] / pivot_row[col];
            for k in col..width {
                row[k] -= f * pivot_row[k];
            }
        }
    }
    let mut x = [[0.0; 3]; 10];
    for row in (0..n).rev() {
        for j in 0..3 {
            let tail: f64 = (row + 1..n).map(|k| a[row][k] * x[k][j]).sum();
            x[row][j] = (a[row][n + j] - tail) / a[row][row];
        }
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plate::exact::test_meshes::{disk, square};
    use crate::plate::exact::{BoundaryShape, Support, supported_solution};

    const MU: f64 = 0.3;

    /// Moments in units of q a² for the unit load on a unit plate: with
    /// w = (q / D) φ and q = 1 the rigidity cancels.
    fn unit_moments(mesh: &PlateMesh, support: &Support) -> Vec<Moment> {
        let phi = supported_solution(mesh, support).unwrap().phi;
        moments(mesh, &phi, support.edge, 1.0, MU)
    }

    fn close(got: f64, want: f64, tol: f64, what: &str) {
        assert!(
            (got / want - 1.0).abs() < tol,
            "{what}: {got}, reference {want}"
        );
    }

    #[test]
    fn a_cubic_is_recovered_exactly_even_on_the_boundary() {
        let mesh = square(6, 1.0);
        let f = |x: f64, y: f64| {
            1.0 + x - 2.0 * y + 3.0 * x * x - x * y + 0.5 * y * y + x * x * y - y * y * y
        };
        let w: Vec<f64> = mesh.positions.iter().map(|p| f(p.x, p.y)).collect();
        for (p, k) in mesh
            .positions
            .iter()
            .zip(curvatures(&mesh, &w, Edge::SimplySupported))
        {
            assert!((k.xx - (6.0 + 2.0 * p.y)).abs() < 1e-8);
            assert!((k.xy - (-1.0 + 2.0 * p.x)).abs() < 1e-8);
            assert!((k.yy - (1.0 - 6.0 * p.y)).abs() < 1e-8);
        }
    }

    #[test]
    fn principal_moments_and_stress() {
        let m = Moment {
            mx: 3.0,
            my: -1.0,
            mxy: 2.0,
        };
        let (a, b) = m.principal();
        assert!((a - (1.0 + 8f64.sqrt())).abs() < 1e-12);
        assert!((b - (1.0 - 8f64.sqrt())).abs() < 1e-12);
        assert_eq!(m.largest_principal(), a);
        assert!((bending_stress(-2.0, 0.1) - 1200.0).abs() < 1e-9);
    }

    /// Roark 11.11 case 10b: clamped, centre (1 + μ) q a² / 16, edge
    /// −q a² / 8.
    #[test]
    fn clamped_disk_moments() {
        let mesh = disk(24);
        let m = unit_moments(&mesh, &Support::clamped());
        close(m[0].mx, (1.0 + MU) / 16.0, 0.03, "centre Mx");
        close(m[0].my, (1.0 + MU) / 16.0, 0.03, "centre My");
        let rim = mesh.positions.len() - 6 * 24; // the vertex at (1, 0)
        close(m[rim].mx, -1.0 / 8.0, 0.03, "edge Mr");
        let peak = peak_moment(&mesh, &m).unwrap();
        close(peak.moment, -1.0 / 8.0, 0.03, "peak");
        assert!((peak.position.length() - 1.0).abs() < 1e-12);
    }

    /// Roark 11.11 case 10a: simply supported, centre (3 + μ) q a² / 16.
    #[test]
    fn simply_supported_disk_centre_moment() {
        let mesh = disk(24);
        let support = Support::simply_supported(BoundaryShape::Smooth, MU);
        let m = unit_moments(&mesh, &support);
        close(m[0].mx, (3.0 + MU) / 16.0, 0.03, "centre Mx");
    }

    /// Timoshenko & Woinowsky-Krieger Table 35 (clamped, b/a = 1): centre
    /// 0.0229 q a², middle of an edge −0.0513 q a²; Table 8 (simply
    /// supported): centre 0.0479 q a².
    #[test]
    fn square_moments_match_the_tables() {
        let n = 40;
        let mesh = square(n, 1.0);
        let centre = (n / 2) * (n + 1) + n / 2;
        let edge_middle = n / 2; // (0.5, 0)
        let m = unit_moments(&mesh, &Support::clamped());
        close(m[centre].mx, 0.0229, 0.03, "clamped centre");
        close(m[edge_middle].my, -0.0513, 0.03, "clamped edge");
        let m = unit_moments(
            &mesh,
            &Support::simply_supported(BoundaryShape::Polygon, MU),
        );
        close(m[centre].mx, 0.0479, 0.03, "supported centre");
        close(m[centre].my, 0.0479, 0.03, "supported centre, y");
    }
}
