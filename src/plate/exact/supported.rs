//! The edge conditions in the mixed form: one bilaplacian `Q = L W L` whose
//! row weights W say how the boundary is held.
//!
//! Ciarlet–Raviart: with v = Δw as a second P1 field and g = ∂w/∂n on the
//! boundary, `M v = S g − L w` (S the boundary length per vertex; L is
//! −Δ weakly). The bending energy of a plate with w = 0 on its boundary is
//! `½∫(Δw)² − ½(1 − μ)∮κ g²` (the twisting term ∫det ∇²w integrates to
//! `½∮κ g²`). Per edge condition:
//! - clamped: g = 0, so v = −M⁻¹ L w on every row and W = M⁻¹;
//! - simply supported on straight sides (a polygon): Δw = 0 on the
//!   boundary, its rows drop out, W = 0 there (the two Dirichlet Poisson
//!   solves `Δv = 1`, `Δφ = v` in one system);
//! - simply supported on a curve: g is free and the moment condition
//!   `Δw = (1 − μ) κ g` holds at the boundary vertex; minimising over g
//!   row by row leaves `W_jj = −(1 − μ) κ_j / (s_j − (1 − μ) κ_j M_j)`,
//!   a negative weight that is 0 where κ = 0 (so a polygon is the special
//!   case of straight sides). See `docs/method.md`.

use super::boundary::{BoundaryGeometry, BoundaryShape};
use super::{ExactError, ExactSolution, Operators, PlateMesh, SolveOptions, Stage};
use crate::plate::edge::Edge;

/// How the plate is held: the edge condition along its fixed boundary and,
/// for a simply supported one, how the boundary's shape is read.
#[derive(Debug, Clone, PartialEq)]
pub struct Support {
    /// Clamped or simply supported.
    pub edge: Edge,
    /// Polygon (corners pinned, sides straight), smooth curve, or given
    /// curvatures; only a simply supported edge reads it.
    pub shape: BoundaryShape,
    /// μ: the curved simply supported edge's moment condition needs it.
    pub poisson_ratio: f64,
}

impl Support {
    /// The clamped plate (the shape and μ do not matter).
    pub fn clamped() -> Self {
        Self {
            edge: Edge::Clamped,
            shape: BoundaryShape::Polygon,
            poisson_ratio: 0.3,
        }
    }

    /// A simply supported plate with boundary `shape` and Poisson ratio μ.
    pub fn simply_supported(shape: BoundaryShape, poisson_ratio: f64) -> Self {
        Self {
            edge: Edge::SimplySupported,
            shape,
            poisson_ratio,
        }
    }
}

/// The diagonal W of `Q = L W L` for `support` on `mesh`: `1 / M` on every
/// row except the simply supported boundary's (the fixed vertices on the
/// mesh's boundary), which get the curvature weight above. A vertex with
/// no mass gets 0.
pub fn row_weights(mesh: &PlateMesh, ops: &Operators, support: &Support) -> Vec<f64> {
    let mut weights: Vec<f64> = ops
        .mass
        .iter()
        .map(|&m| if m > 0.0 { 1.0 / m } else { 0.0 })
        .collect();
    if support.edge == Edge::Clamped {
        return weights;
    }
    let geometry = BoundaryGeometry::of(mesh);
    let one_minus_mu = 1.0 - support.poisson_ratio;
    for (j, w) in weights.iter_mut().enumerate() {
        if !(mesh.fixed[j] && geometry.on_boundary[j]) {
            continue;
        }
        let kappa = match &support.shape {
            BoundaryShape::Polygon => 0.0,
            BoundaryShape::Smooth => geometry.curvature[j],
            BoundaryShape::Curvature(k) => k.get(j).copied().unwrap_or(0.0),
        };
        let (s, m) = (geometry.length[j], ops.mass[j]);
        // (1 − μ) κ M is O(h) against s; capped at s / 2 so that a sharp
        // corner read as "smooth" cannot turn the weight's sign.
        let bend = (one_minus_mu * kappa * m).clamp(-s / 2.0, s / 2.0);
        *w = if s > 0.0 && kappa.is_finite() {
            -bend / (m * (s - bend))
        } else {
            0.0
        };
    }
    weights
}

/// φ with `Δ²φ = 1` and the edge condition of `support`, default options.
pub fn supported_solution(
    mesh: &PlateMesh,
    support: &Support,
) -> Result<ExactSolution, ExactError> {
    supported_solution_with(mesh, support, &SolveOptions::default(), &mut |_| true)
}

/// φ with `Δ²φ = 1` and the edge condition of `support`, so that `w = (q /
/// D) φ`; progress and cancellation as in
/// [`super::unit_load_solution_with`].
pub fn supported_solution_with(
    mesh: &PlateMesh,
    support: &Support,
    options: &SolveOptions,
    progress: &mut dyn FnMut(Stage) -> bool,
) -> Result<ExactSolution, ExactError> {
    super::solve_weighted(mesh, options, progress, &|mesh, ops| {
        row_weights(mesh, ops, support)
    })
}

/// The plate's system with the edge condition of `support`, factored and
/// kept: φ for any load shape follows by [`super::FactoredPlate::phi`].
/// Progress as in [`supported_solution_with`], up to the factorisation.
pub fn factor_supported(
    mesh: &PlateMesh,
    support: &Support,
    options: &SolveOptions,
    progress: &mut dyn FnMut(Stage) -> bool,
) -> Result<super::FactoredPlate, ExactError> {
    super::factor_weighted(mesh, options, progress, &|mesh, ops| {
        row_weights(mesh, ops, support)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plate::edge::simply_supported_centre;
    use crate::plate::exact::test_meshes::{disk, square};
    use crate::plate::exact::unit_load_solution;

    const MU: f64 = 0.3;

    fn centre_of_disk(phi: &[f64]) -> f64 {
        phi[0] * 64.0 // in units of m = q / (64 D)
    }

    fn max(phi: &[f64]) -> f64 {
        phi.iter().copied().fold(f64::MIN, f64::max)
    }

    /// Timoshenko & Woinowsky-Krieger, Table 8 (b/a = 1): 0.00406 q a⁴ / D.
    #[test]
    fn simply_supported_square_matches_navier() {
        let mesh = square(48, 1.0);
        let support = Support::simply_supported(BoundaryShape::Polygon, MU);
        let phi = supported_solution(&mesh, &support).unwrap().phi;
        let w = max(&phi);
        assert!((w / 0.004_062_4 - 1.0).abs() < 2e-3, "w_max = {w}");
    }

    /// Table 35 (b/a = 1): 0.00126 q a⁴ / D.
    #[test]
    fn clamped_square_matches_the_tables() {
        let mesh = square(48, 1.0);
        let w = max(&unit_load_solution(&mesh).unwrap().phi);
        let again = max(&supported_solution(&mesh, &Support::clamped()).unwrap().phi);
        assert_eq!(w, again);
        assert!((w / 0.001_265_3 - 1.0).abs() < 5e-3, "w_max = {w}");
    }

    #[test]
    fn simply_supported_disk_as_a_smooth_curve_matches_the_closed_form() {
        let mesh = disk(24);
        let support = Support::simply_supported(BoundaryShape::Smooth, MU);
        let centre = centre_of_disk(&supported_solution(&mesh, &support).unwrap().phi);
        let exact = simply_supported_centre(MU);
        assert!(
            (centre / exact - 1.0).abs() < 0.01,
            "centre {centre} m, exact {exact} m"
        );
    }

    /// Babuška's paradox: the disk's inscribed polygons, simply supported,
    /// converge to Δw = 0 on the rim, centre 3 m for any μ.
    #[test]
    fn simply_supported_disk_as_a_polygon_gives_babuskas_limit() {
        let mesh = disk(24);
        let support = Support::simply_supported(BoundaryShape::Polygon, MU);
        let centre = centre_of_disk(&supported_solution(&mesh, &support).unwrap().phi);
        assert!((centre / 3.0 - 1.0).abs() < 0.01, "centre {centre} m");
    }

    /// Given curvatures equal to the smooth reading on a disk give the same
    /// plate; zero given curvatures give the polygon's.
    #[test]
    fn given_curvatures_agree_with_the_readings() {
        let mesh = disk(12);
        let smooth = Support::simply_supported(BoundaryShape::Smooth, MU);
        let given = Support::simply_supported(
            BoundaryShape::Curvature(BoundaryGeometry::of(&mesh).curvature),
            MU,
        );
        let zero = Support::simply_supported(BoundaryShape::Curvature(vec![0.0; 1]), MU);
        let polygon = Support::simply_supported(BoundaryShape::Polygon, MU);
        let a = supported_solution(&mesh, &smooth).unwrap().phi;
        let b = supported_solution(&mesh, &given).unwrap().phi;
        assert_eq!(a, b);
        let c = supported_solution(&mesh, &zero).unwrap().phi;
        let d = supported_solution(&mesh, &polygon).unwrap().phi;
        assert_eq!(c, d);
        assert!(a[0] > 1.3 * d[0]);
    }
}
