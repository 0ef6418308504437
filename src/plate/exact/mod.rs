//! The exact clamped plate on any meshed region: φ with `Δ²φ = 1` inside and
//! `φ = ∂φ/∂n = 0` on the boundary, so that the deflection under a uniform
//! load q of a plate of rigidity D is `w = (q / D) φ` (a slider then changes
//! one number, not the solve).
//!
//! Discretisation: libigl's mixed (Ciarlet–Raviart) form with linear
//! elements, second order on triangle meshes. With L the cotangent
//! Laplace–Beltrami operator with all its rows (the boundary rows impose
//! `∂φ/∂n = 0` weakly) and M the lumped mass, φ minimises
//! `½ φᵀ L M⁻¹ L φ − φᵀ M 1` with φ = 0 on the fixed vertices, that is
//! `Q_ff φ_f = (M 1)_f` for `Q = L M⁻¹ L`, solved by sparse Cholesky.
//!
//! Part of layer 1 (see [`crate::plate`]): may use glam and faer only. The
//! meshes it solves on come from above: [`crate::solve`] triangulates a
//! region's chart polygon or takes an imported mesh's own triangles.

mod boundary;
pub mod moments;
mod operators;
mod ordering;
mod peak;
pub(crate) mod solver;
mod supported;
#[cfg(test)]
pub(crate) mod test_meshes;

pub use boundary::{BoundaryGeometry, BoundaryShape};
pub use operators::{MassKind, Operators, SymmetricCsc, operators};
pub use peak::Peak;
pub use supported::{
    Support, factor_supported, row_weights, supported_solution, supported_solution_with,
};

use glam::DVec3;
use std::fmt;

/// A triangle mesh to solve on, flat (z = 0) or curved.
#[derive(Debug, Clone, PartialEq)]
pub struct PlateMesh {
    /// Vertex positions.
    pub positions: Vec<DVec3>,
    /// Triangles (any orientation), indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
    /// True for the clamped vertices (φ = 0 there), one flag per vertex.
    pub fixed: Vec<bool>,
}

/// Why the plate could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExactError {
    /// `fixed` does not have one flag per vertex.
    #[error("the mesh has {vertices} vertices but {flags} fixed/free flags")]
    FixedLength {
        /// Vertex count.
        vertices: usize,
        /// Flag count.
        flags: usize,
    },
    /// More vertices than 32-bit indices can name.
    #[error("the mesh has {0} vertices, more than 32-bit indices can address")]
    TooLarge(usize),
    /// A position is NaN or infinite.
    #[error("vertex {vertex} has a position that is not a finite number")]
    NotFinite {
        /// The vertex.
        vertex: usize,
    },
    /// A triangle names a vertex that does not exist.
    #[error("triangle {triangle} refers to a vertex that does not exist")]
    IndexOutOfRange {
        /// The triangle.
        triangle: usize,
    },
    /// A triangle names the same vertex twice.
    #[error("triangle {triangle} uses the same vertex twice")]
    RepeatedVertex {
        /// The triangle.
        triangle: usize,
    },
    /// An edge shared by more than two triangles.
    #[error(
        "the mesh is not a surface: the edge between vertices {a} and {b} is shared by \
         {triangles} triangles (at most 2 allowed)"
    )]
    NonManifoldEdge {
        /// One end.
        a: u32,
        /// The other end.
        b: u32,
        /// How many triangles share it.
        triangles: usize,
    },
    /// Every vertex is fixed (or has no area): nothing to solve.
    #[error("no vertex is free to move: the region has no inside at this resolution")]
    NoFreeVertex,
    /// A connected part of the mesh touches no fixed vertex.
    #[error(
        "the part of the mesh around vertex {vertex} is not attached to the clamped boundary: \
         the plate would float"
    )]
    Floating {
        /// A free vertex of that part.
        vertex: u32,
    },
    /// The factorisation met a non-positive pivot.
    #[error("the plate's system is not positive definite (a badly shaped or disconnected mesh)")]
    NotPositiveDefinite,
    /// The progress callback asked to stop.
    #[error("cancelled before the {0} stage")]
    Cancelled(Stage),
    /// Memory for the factor could not be had.
    #[error("not enough memory for the plate's factorisation")]
    OutOfMemory,
    /// Any other failure of the sparse solver.
    #[error("the sparse solver failed: {0}")]
    Solver(String),
}

/// A step of the solve, reported to the progress callback before it starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// L, M and Q are built.
    Assemble,
    /// The fill-reducing ordering and symbolic factorisation.
    Analyse,
    /// The numeric Cholesky factorisation (the longest).
    Factor,
    /// The two triangular solves.
    Solve,
}

impl fmt::Display for Stage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Stage::Assemble => "assemble",
            Stage::Analyse => "analyse",
            Stage::Factor => "factor",
            Stage::Solve => "solve",
        })
    }
}

/// Seconds spent in each stage; all 0 where no clock was available.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Timings {
    /// Building L, M and Q.
    pub assemble: f64,
    /// Ordering and symbolic analysis.
    pub analyse: f64,
    /// Numeric factorisation.
    pub factor: f64,
    /// Triangular solves.
    pub solve: f64,
}

impl Timings {
    /// The sum of the stages.
    pub fn total(&self) -> f64 {
        self.assemble + self.analyse + self.factor + self.solve
    }
}

/// The sizes of the system that was solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SystemStats {
    /// Unknowns (free vertices with area).
    pub unknowns: usize,
    /// Entries of Q_ff's lower triangle.
    pub nnz_lower: usize,
    /// Entries of the Cholesky factor.
    pub nnz_factor: usize,
    /// Degenerate triangles left out.
    pub skipped_triangles: usize,
    /// Free vertices held at 0 for touching no triangle with area.
    pub held_vertices: usize,
}

/// The fill-reducing ordering of the Cholesky factorisation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Ordering {
    /// Geometric nested dissection on the vertices' positions: less fill
    /// than AMD on meshes of surfaces, the more so the larger.
    #[default]
    NestedDissection,
    /// faer's approximate minimum degree.
    Amd,
}

/// How to solve.
#[derive(Debug, Clone, Copy)]
pub struct SolveOptions {
    /// The lumped mass.
    pub mass: MassKind,
    /// The fill-reducing ordering.
    pub ordering: Ordering,
    /// A clock in seconds for [`Timings`]. The default is the system clock
    /// natively and none on wasm32, where `std::time::Instant` panics: the
    /// browser shell may pass a function that reads `performance.now()`.
    pub clock: Option<fn() -> f64>,
}

impl Default for SolveOptions {
    fn default() -> Self {
        Self {
            mass: MassKind::default(),
            ordering: Ordering::default(),
            clock: default_clock(),
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn default_clock() -> Option<fn() -> f64> {
    fn seconds() -> f64 {
        static START: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
        START
            .get_or_init(std::time::Instant::now)
            .elapsed()
            .as_secs_f64()
    }
    Some(seconds)
}

#[cfg(target_arch = "wasm32")]
fn default_clock() -> Option<fn() -> f64> {
    None
}

/// φ at every vertex, with what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactSolution {
    /// φ per vertex (0 on the fixed ones): `Δ²φ = 1`, clamped.
    pub phi: Vec<f64>,
    /// Seconds per stage.
    pub timings: Timings,
    /// System sizes.
    pub stats: SystemStats,
}

impl ExactSolution {
    /// The deflection `w = (q / D) φ` per vertex for a load q and rigidity D.
    pub fn deflection(&self, load: f64, rigidity: f64) -> Vec<f64> {
        let scale = load / rigidity;
        self.phi.iter().map(|&p| scale * p).collect()
    }

    /// The largest φ at a vertex; None for an empty mesh.
    pub fn vertex_max(&self, mesh: &PlateMesh) -> Option<Peak> {
        peak::vertex_max(&self.phi, &mesh.positions)
    }

    /// The largest φ refined by a quadratic fitted to the two rings of
    /// vertices round the largest vertex (error O(h³) rather than the
    /// vertex's O(h²) in position); the vertex's own value where the fit
    /// has no maximum nearby.
    pub fn refined_max(&self, mesh: &PlateMesh) -> Option<Peak> {
        peak::refined_max(&self.phi, mesh)
    }
}

/// φ on `mesh` with the default options and no progress callback.
pub fn unit_load_solution(mesh: &PlateMesh) -> Result<ExactSolution, ExactError> {
    unit_load_solution_with(mesh, &SolveOptions::default(), &mut |_| true)
}

/// φ on `mesh`. `progress` is called before each [`Stage`]; returning false
/// stops the solve with [`ExactError::Cancelled`] (a stage itself runs to
/// its end: the factorisation is the longest, about 60 % of the time).
pub fn unit_load_solution_with(
    mesh: &PlateMesh,
    options: &SolveOptions,
    progress: &mut dyn FnMut(Stage) -> bool,
) -> Result<ExactSolution, ExactError> {
    solve_weighted(mesh, options, progress, &|_, ops| {
        ops.mass
            .iter()
            .map(|&m| if m > 0.0 { 1.0 / m } else { 0.0 })
            .collect()
    })
}

/// φ minimising `½ φᵀ L W L φ − φᵀ M 1` with φ = 0 on the fixed vertices,
/// W = diag(`row_weights(mesh, ops)`): the edge condition lives in W alone.
fn solve_weighted(
    mesh: &PlateMesh,
    options: &SolveOptions,
    progress: &mut dyn FnMut(Stage) -> bool,
    row_weights: &dyn Fn(&PlateMesh, &Operators) -> Vec<f64>,
) -> Result<ExactSolution, ExactError> {
    let system = factor_weighted(mesh, options, progress, row_weights)?;
    if !progress(Stage::Solve) {
        return Err(ExactError::Cancelled(Stage::Solve));
    }
    let now = || options.clock.map_or(0.0, |c| c());
    let t3 = now();
    let phi = system.phi(None)?;
    let mut timings = system.timings;
    timings.solve = now() - t3;
    Ok(ExactSolution {
        phi,
        timings,
        stats: system.stats,
    })
}

/// A plate's system factored once: φ for any load shape is then two
/// triangular solves (a painted load's every stroke, in the worker).
pub struct FactoredPlate {
    unknowns: solver::Unknowns,
    /// The lumped mass of every vertex (the load's quadrature weights).
    mass: Vec<f64>,
    factor: solver::Factor,
    /// Seconds of the stages up to the factorisation (`solve` is 0).
    pub timings: Timings,
    /// System sizes.
    pub stats: SystemStats,
}

impl std::fmt::Debug for FactoredPlate {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("FactoredPlate")
            .field("stats", &self.stats)
            .finish_non_exhaustive()
    }
}

impl FactoredPlate {
    /// φ per vertex for the load `q · shape[v]` over q (`Q_ff φ_f = (M
    /// shape)_f`): with `shape` None, the uniform load's φ (Δ²φ = 1).
    /// A shape of the wrong length is read as uniform where it is short.
    pub fn phi(&self, shape: Option<&[f64]>) -> Result<Vec<f64>, ExactError> {
        let mut rhs: Vec<f64> = self
            .unknowns
            .vertex
            .iter()
            .map(|&v| {
                let v = v as usize;
                self.mass[v] * shape.and_then(|s| s.get(v)).copied().unwrap_or(1.0)
            })
            .collect();
        solver::solve(&self.factor, &mut rhs)?;
        let mut phi = vec![0.0; self.mass.len()];
        for (&v, &x) in self.unknowns.vertex.iter().zip(&rhs) {
            phi[v as usize] = x;
        }
        Ok(phi)
    }

    /// `∫ shape dA` over the whole mesh (its area for the uniform load):
    /// the total load over q.
    pub fn load_integral(&self, shape: Option<&[f64]>) -> f64 {
        match shape {
            None => self.mass.iter().sum(),
            Some(s) => self.mass.iter().zip(s).map(|(m, f)| m * f).sum(),
        }
    }
}

/// The factored system of [`solve_weighted`], before any load.
fn factor_weighted(
    mesh: &PlateMesh,
    options: &SolveOptions,
    progress: &mut dyn FnMut(Stage) -> bool,
    row_weights: &dyn Fn(&PlateMesh, &Operators) -> Vec<f64>,
) -> Result<FactoredPlate, ExactError> {
    let now = || options.clock.map_or(0.0, |c| c());
    let mut stage = |s: Stage| {
        if progress(s) {
            Ok(now())
        } else {
            Err(ExactError::Cancelled(s))
        }
    };
    let mut timings = Timings::default();

    let t0 = stage(Stage::Assemble)?;
    let ops = operators(mesh, options.mass)?;
    let unknowns = solver::Unknowns::new(&mesh.fixed, &ops.mass);
    if unknowns.vertex.is_empty() {
        return Err(ExactError::NoFreeVertex);
    }
    check_attached(&ops.laplacian, &mesh.fixed, &unknowns)?;
    let weights = row_weights(mesh, &ops);
    let q = solver::weighted_bilaplacian_lower(&ops.laplacian, &weights, &unknowns);

    let t1 = stage(Stage::Analyse)?;
    timings.assemble = t1 - t0;
    let points: Vec<DVec3> = unknowns
        .vertex
        .iter()
        .map(|&v| mesh.positions[v as usize])
        .collect();
    let symbolic = solver::analyse(&q, options.ordering, &points)?;

    let t2 = stage(Stage::Factor)?;
    timings.analyse = t2 - t1;
    let factor = solver::factor(symbolic, &q)?;
    timings.factor = now() - t2;

    let free = mesh.fixed.iter().filter(|&&f| !f).count();
    let stats = SystemStats {
        unknowns: unknowns.vertex.len(),
        nnz_lower: q.compute_nnz(),
        nnz_factor: factor.nnz(),
        skipped_triangles: ops.skipped_triangles,
        held_vertices: free - unknowns.vertex.len(),
    };
    Ok(FactoredPlate {
        unknowns,
        mass: ops.mass,
        factor,
        timings,
        stats,
    })
}

/// Every unknown must be joined to a fixed vertex through L's non-zero
/// entries: a floating part makes Q singular (constants are in its kernel),
/// which Cholesky might not even notice in floating point.
fn check_attached(
    l: &SymmetricCsc,
    fixed: &[bool],
    unknowns: &solver::Unknowns,
) -> Result<(), ExactError> {
    let mut reached: Vec<bool> = fixed.to_vec();
    let mut stack: Vec<usize> = (0..fixed.len()).filter(|&v| fixed[v]).collect();
    while let Some(v) = stack.pop() {
        for (i, value) in l.column(v) {
            if value != 0.0 && !reached[i] {
                reached[i] = true;
                stack.push(i);
            }
        }
    }
    match unknowns.vertex.iter().find(|&&v| !reached[v as usize]) {
        Some(&vertex) => Err(ExactError::Floating { vertex }),
        None => Ok(()),
    }
}
