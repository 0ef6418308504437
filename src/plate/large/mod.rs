//! The plate as it really bends: large deflections (von Kármán), and the
//! shallow shell with an initial height w₀ (Marguerre).
//!
//! Unknowns: the in-plane displacement u = (u₁, u₂) and the deflection w,
//! linear on each triangle. The total energy
//! `Π = Σ_T A_T ½ N:ε + ½ D wᵀ Q w − q Σ_i M_i w_i` joins the membrane
//! (`membrane.rs`, constant strain per triangle, stretched by the slope:
//! `ε = sym ∇u + ½ ∇w ∇wᵀ`) and the linear solver's mixed bilaplacian Q
//! (with the same edge conditions, [`crate::plate::exact::row_weights`]).
//! Π is minimised by Newton's method with its exact, symmetric Hessian,
//! factored by faer's sparse Cholesky (one symbolic analysis for all
//! iterations; a diagonal shift where a pivot is not positive), a
//! backtracking line search on Π, and load steps (the load is raised in
//! fractions; a step whose Newton iteration stalls is halved). An
//! iteration stops when the residual's norm is below a tolerance relative
//! to the load vector's. See `docs/method.md`.

mod membrane;

use crate::plate::exact::solver::{Unknowns, analyse, factor_values, solve_with};
use crate::plate::exact::{
    ExactError, MassKind, Ordering, PlateMesh, Support, operators, row_weights,
};
use crate::plate::material::Material;
use faer::sparse::{Pair, SparseColMat, SymbolicSparseColMat};
use glam::{DVec2, DVec3};
use membrane::Element;

// Defined beside the bending edge (no faer): the scene's settings name it
// in builds without the solver too.
pub use crate::plate::edge::InPlane;

/// A large-deflection problem.
#[derive(Debug, Clone)]
pub struct LargeDeflection<'a> {
    /// The flat mesh (xy plane); its `fixed` vertices are the edge.
    pub mesh: &'a PlateMesh,
    /// The bending edge condition (clamped or simply supported).
    pub support: Support,
    /// The in-plane edge condition.
    pub in_plane: InPlane,
    /// E, μ and h.
    pub material: Material,
    /// The uniform pressure q, along +w.
    pub load: f64,
    /// Marguerre's initial height w₀ per vertex (a shallow shell); None
    /// for a flat plate.
    pub initial_height: Option<&'a [f64]>,
}

/// How Newton's method runs.
#[derive(Debug, Clone)]
pub struct NewtonOptions {
    /// The load fractions to converge at in turn, rising to 1.
    pub load_fractions: Vec<f64>,
    /// Stop when |residual| ≤ tolerance · |load vector|.
    pub tolerance: f64,
    /// Newton iterations allowed per load step before it is halved.
    pub max_iterations: usize,
    /// How many times in all a stalled step may be halved.
    pub max_halvings: usize,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        Self {
            load_fractions: vec![0.125, 0.25, 0.5, 1.0],
            tolerance: 1e-9,
            max_iterations: 25,
            max_halvings: 8,
        }
    }
}

/// Reported after every Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonProgress {
    /// The load fraction being converged.
    pub load_fraction: f64,
    /// The iteration within that step, from 1.
    pub iteration: usize,
    /// |residual| / |load vector| after the iteration.
    pub residual: f64,
    /// The line search's step length.
    pub step_length: f64,
}

/// One converged load step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadStep {
    /// Its load fraction.
    pub load_fraction: f64,
    /// Newton iterations it took.
    pub iterations: usize,
    /// The final relative residual.
    pub residual: f64,
    /// The largest deflection.
    pub max_deflection: f64,
}

/// The converged large deflection.
#[derive(Debug, Clone, PartialEq)]
pub struct LargeSolution {
    /// w per vertex (0 on the fixed ones).
    pub w: Vec<f64>,
    /// The in-plane displacement per vertex.
    pub u: Vec<DVec2>,
    /// The load steps, in order.
    pub steps: Vec<LoadStep>,
}

impl LargeSolution {
    /// Newton iterations over all load steps.
    pub fn newton_iterations(&self) -> usize {
        self.steps.iter().map(|s| s.iterations).sum()
    }
}

/// Why the large deflection was not found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LargeError {
    /// The mesh or the linear system failed as in the linear solve.
    #[error(transparent)]
    Exact(#[from] ExactError),
    /// The initial height has not one value per vertex.
    #[error("the initial height has {heights} values for {vertices} vertices")]
    HeightLength {
        /// Vertex count.
        vertices: usize,
        /// Heights given.
        heights: usize,
    },
    /// Newton's method stalled even on halved load steps.
    #[error("Newton's method did not converge at load fraction {0}")]
    Stalled(f64),
    /// The progress callback asked to stop.
    #[error("cancelled at load fraction {0}")]
    Cancelled(f64),
}

/// Where a vertex's unknowns sit in the global vector: u₁, u₂, w.
const NONE: usize = usize::MAX;

struct System {
    /// Per vertex, the global index of u₁, u₂ and w (or NONE).
    dof: Vec<[usize; 3]>,
    elements: Vec<(usize, Element)>,
    /// D Q's lower triangle as (global row, global col, value).
    bending: Vec<(usize, usize, f64)>,
    /// The load per global unknown for q = 1 (the w rows' mass).
    unit_load: Vec<f64>,
    c: f64,
    mu: f64,
    n: usize,
}

impl System {
    fn new(problem: &LargeDeflection<'_>) -> Result<Self, LargeError> {
        let mesh = problem.mesh;
        let nv = mesh.positions.len();
        if let Some(h) = problem.initial_height
            && h.len() != nv
        {
            return Err(LargeError::HeightLength {
                vertices: nv,
                heights: h.len(),
            });
        }
        let ops = operators(mesh, MassKind::default())?;
        let unknowns = Unknowns::new(&mesh.fixed, &ops.mass);
        if unknowns.vertex.is_empty() {
            return Err(ExactError::NoFreeVertex.into());
        }
        let weights = row_weights(mesh, &ops, &problem.support);
        let q = crate::plate::exact::solver::weighted_bilaplacian_lower(
            &ops.laplacian,
            &weights,
            &unknowns,
        );
        let pinned = in_plane_pins(mesh, &ops.mass, problem.in_plane);
        let mut dof = vec![[NONE; 3]; nv];
        let mut n = 0;
        for v in 0..nv {
            for (alpha, slot) in dof[v].iter_mut().take(2).enumerate() {
                if ops.mass[v] > 0.0 && !pinned[v][alpha] {
                    *slot = n;
                    n += 1;
                }
            }
            if unknowns.column[v] != u32::MAX {
                dof[v][2] = n;
                n += 1;
            }
        }
        let rigidity = problem.material.rigidity();
        let (col_ptr, row_idx, values) = (q.symbolic().col_ptr(), q.symbolic().row_idx(), q.val());
        let mut bending = Vec::with_capacity(values.len());
        for j in 0..q.ncols() {
            let gj = dof[unknowns.vertex[j] as usize][2];
            for k in col_ptr[j]..col_ptr[j + 1] {
                let gi = dof[unknowns.vertex[row_idx[k]] as usize][2];
                bending.push((gi.max(gj), gi.min(gj), rigidity * values[k]));
            }
        }
        let mut unit_load = vec![0.0; n];
        for v in 0..nv {
            if dof[v][2] != NONE {
                unit_load[dof[v][2]] = ops.mass[v];
            }
        }
        let w0 = |i: u32| problem.initial_height.map_or(0.0, |h| h[i as usize]);
        let flat = |i: u32| {
            let p: DVec3 = mesh.positions[i as usize];
            DVec2::new(p.x, p.y)
        };
        let elements = mesh
            .triangles
            .iter()
            .enumerate()
            .filter_map(|(t, tri)| Some((t, Element::new(tri.map(flat), tri.map(w0))?)))
            .collect();
        let (e, mu, h) = (
            problem.material.youngs_modulus(),
            problem.material.poisson_ratio(),
            problem.material.thickness(),
        );
        Ok(Self {
            dof,
            elements,
            bending,
            unit_load,
            c: e * h / (1.0 - mu * mu),
            mu,
            n,
        })
    }

    fn local(&self, tri: &[u32; 3], x: &[f64]) -> [f64; 9] {
        let mut out = [0.0; 9];
        for k in 0..3 {
            for a in 0..3 {
                let g = self.dof[tri[k] as usize][a];
                if g != NONE {
                    out[3 * k + a] = x[g];
                }
            }
        }
        out
    }

    /// Π and its gradient at x for the load q.
    fn energy(&self, mesh: &PlateMesh, x: &[f64], q: f64, gradient: &mut [f64]) -> f64 {
        gradient.iter_mut().for_each(|g| *g = 0.0);
        let mut total = 0.0;
        let mut local_grad = [0.0; 9];
        for (t, element) in &self.elements {
            let tri = &mesh.triangles[*t];
            let xl = self.local(tri, x);
            total += element.evaluate(&xl, self.c, self.mu, &mut local_grad, None);
            self.scatter(tri, &local_grad, gradient);
        }
        for &(i, j, value) in &self.bending {
            gradient[i] += value * x[j];
            total += 0.5 * value * x[i] * x[j];
            if i != j {
                gradient[j] += value * x[i];
                total += 0.5 * value * x[i] * x[j];
            }
        }
        for (k, &f) in self.unit_load.iter().enumerate() {
            gradient[k] -= q * f;
            total -= q * f * x[k];
        }
        total
    }

    fn scatter(&self, tri: &[u32; 3], local: &[f64; 9], global: &mut [f64]) {
        for k in 0..3 {
            for a in 0..3 {
                let g = self.dof[tri[k] as usize][a];
                if g != NONE {
                    global[g] += local[3 * k + a];
                }
            }
        }
    }

    /// The Hessian's lower triangle as values in the fixed order of
    /// [`System::pattern`]: membranes, bending, then a diagonal `shift`.
    fn hessian_values(&self, mesh: &PlateMesh, x: &[f64], shift: f64, out: &mut Vec<f64>) {
        out.clear();
        let mut g = [0.0; 9];
        let mut h = [[0.0; 9]; 9];
        for (t, element) in &self.elements {
            let tri = &mesh.triangles[*t];
            let xl = self.local(tri, x);
            element.evaluate(&xl, self.c, self.mu, &mut g, Some(&mut h));
            self.for_local_lower(tri, |a, b, _, _| out.push(h[a][b]));
        }
        out.extend(self.bending.iter().map(|e| e.2));
        out.extend(std::iter::repeat_n(shift, self.n));
    }

    /// Calls `f(a, b, row, col)` for each local pair whose global (row, col)
    /// lies in the lower triangle.
    fn for_local_lower(&self, tri: &[u32; 3], mut f: impl FnMut(usize, usize, usize, usize)) {
        for a in 0..9 {
            let ga = self.dof[tri[a / 3] as usize][a % 3];
            if ga == NONE {
                continue;
            }
            for b in 0..9 {
                let gb = self.dof[tri[b / 3] as usize][b % 3];
                if gb != NONE && ga >= gb {
                    f(a, b, ga, gb);
                }
            }
        }
    }

    /// The (row, col) pairs matching [`System::hessian_values`].
    fn pattern(&self, mesh: &PlateMesh) -> Vec<Pair<usize, usize>> {
        let mut pairs = Vec::new();
        for (t, _) in &self.elements {
            self.for_local_lower(&mesh.triangles[*t], |_, _, r, c| {
                pairs.push(Pair::new(r, c))
            });
        }
        pairs.extend(self.bending.iter().map(|e| Pair::new(e.0, e.1)));
        pairs.extend((0..self.n).map(|k| Pair::new(k, k)));
        pairs
    }
}

/// Which in-plane components are held at each vertex.
fn in_plane_pins(mesh: &PlateMesh, mass: &[f64], in_plane: InPlane) -> Vec<[bool; 2]> {
    let nv = mesh.positions.len();
    match in_plane {
        InPlane::Held => mesh.fixed.iter().map(|&f| [f, f]).collect(),
        InPlane::Sliding => {
            let mut pins = vec![[false; 2]; nv];
            let flat = |v: usize| DVec2::new(mesh.positions[v].x, mesh.positions[v].y);
            let Some(a) = (0..nv).find(|&v| mass[v] > 0.0) else {
                return pins;
            };
            let far = (0..nv)
                .filter(|&v| mass[v] > 0.0)
                .max_by(|&i, &j| {
                    (flat(i) - flat(a))
                        .length_squared()
                        .total_cmp(&(flat(j) - flat(a)).length_squared())
                })
                .unwrap_or(a);
            pins[a] = [true, true];
            // A rotation about a moves `far` along perp(far − a): hold the
            // component that sees most of it.
            let across = (flat(far) - flat(a)).perp();
            let component = usize::from(across.y.abs() > across.x.abs());
            if far != a {
                pins[far][component] = true;
            }
            pins
        }
    }
}

/// The large deflection of `problem` with default options.
pub fn solve_large_deflection(problem: &LargeDeflection<'_>) -> Result<LargeSolution, LargeError> {
    solve_large_deflection_with(problem, &NewtonOptions::default(), &mut |_| true)
}

/// The large deflection of `problem`. `progress` is called after every
/// Newton iteration; returning false stops with [`LargeError::Cancelled`].
pub fn solve_large_deflection_with(
    problem: &LargeDeflection<'_>,
    options: &NewtonOptions,
    progress: &mut dyn FnMut(&NewtonProgress) -> bool,
) -> Result<LargeSolution, LargeError> {
    let mesh = problem.mesh;
    let system = System::new(problem)?;
    let n = system.n;
    let pairs = system.pattern(mesh);
    let (symbolic_h, argsort) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs)
        .map_err(|e| ExactError::Solver(format!("{e:?}")))?;
    let points: Vec<DVec3> = {
        let mut p = vec![DVec3::ZERO; n];
        for (v, d) in system.dof.iter().enumerate() {
            for &g in d.iter().filter(|&&g| g != NONE) {
                p[g] = mesh.positions[v];
            }
        }
        p
    };
    let mut values = Vec::with_capacity(pairs.len());
    let assemble = |x: &[f64], shift: f64, values: &mut Vec<f64>| {
        system.hessian_values(mesh, x, shift, values);
        SparseColMat::new_from_argsort(symbolic_h.clone(), &argsort, values)
            .map_err(|_| ExactError::OutOfMemory)
    };
    let x0 = vec![0.0; n];
    let h0 = assemble(&x0, 0.0, &mut values)?;
    let symbolic = analyse(&h0, Ordering::NestedDissection, &points)?;
    let load_norm = system.unit_load.iter().map(|f| f * f).sum::<f64>().sqrt() * problem.load.abs();

    let mut x = x0;
    let mut steps = Vec::new();
    let mut targets: Vec<f64> = options.load_fractions.clone();
    targets.reverse(); // a stack: the next target on top
    let mut done = 0.0;
    let mut halvings = 0;
    let mut gradient = vec![0.0; n];
    let mut trial_gradient = vec![0.0; n];
    while let Some(&fraction) = targets.last() {
        let q = fraction * problem.load;
        let scale = (fraction * load_norm).max(f64::MIN_POSITIVE);
        let start = x.clone();
        let mut energy = system.energy(mesh, &x, q, &mut gradient);
        let mut residual = norm(&gradient) / scale;
        let mut iterations = 0;
        let mut converged = residual <= options.tolerance;
        while !converged && iterations < options.max_iterations {
            iterations += 1;
            let mut step: Vec<f64> = gradient.iter().map(|g| -g).collect();
            newton_direction(&symbolic, &assemble, &x, &mut values, &mut step)?;
            let slope: f64 = step.iter().zip(&gradient).map(|(d, g)| d * g).sum();
            let mut length = 1.0;
            let mut trial: Vec<f64>;
            loop {
                trial = x.iter().zip(&step).map(|(a, d)| a + length * d).collect();
                let e = system.energy(mesh, &trial, q, &mut trial_gradient);
                // Armijo, with room for rounding once Π barely changes.
                if e <= energy + 1e-4 * length * slope.min(0.0) + 1e-12 * energy.abs()
                    || length < 1e-3
                {
                    energy = e;
                    break;
                }
                length /= 2.0;
            }
            x = trial;
            std::mem::swap(&mut gradient, &mut trial_gradient);
            residual = norm(&gradient) / scale;
            converged = residual <= options.tolerance;
            let report = NewtonProgress {
                load_fraction: fraction,
                iteration: iterations,
                residual,
                step_length: length,
            };
            if !progress(&report) {
                return Err(LargeError::Cancelled(fraction));
            }
        }
        if converged {
            targets.pop();
            done = fraction;
            steps.push(LoadStep {
                load_fraction: fraction,
                iterations,
                residual,
                max_deflection: max_w(&system, &x),
            });
        } else {
            if halvings >= options.max_halvings {
                return Err(LargeError::Stalled(fraction));
            }
            halvings += 1;
            x = start;
            targets.push((done + fraction) / 2.0);
        }
    }
    let mut w = vec![0.0; mesh.positions.len()];
    let mut u = vec![DVec2::ZERO; mesh.positions.len()];
    for (v, d) in system.dof.iter().enumerate() {
        let read = |g: usize| if g == NONE { 0.0 } else { x[g] };
        u[v] = DVec2::new(read(d[0]), read(d[1]));
        w[v] = read(d[2]);
    }
    Ok(LargeSolution { w, u, steps })
}

/// The largest principal membrane force |N| (force per unit length) of any
/// triangle of `problem`'s mesh in `solution`: how hard the plate is
/// stretched (or, negative principal values, compressed) in its plane.
pub fn membrane_max(problem: &LargeDeflection<'_>, solution: &LargeSolution) -> f64 {
    let mesh = problem.mesh;
    let (e, mu, h) = (
        problem.material.youngs_modulus(),
        problem.material.poisson_ratio(),
        problem.material.thickness(),
    );
    let c = e * h / (1.0 - mu * mu);
    let w0 = |i: u32| {
        problem
            .initial_height
            .and_then(|h| h.get(i as usize).copied())
            .unwrap_or(0.0)
    };
    let flat = |i: u32| {
        let p: DVec3 = mesh.positions[i as usize];
        DVec2::new(p.x, p.y)
    };
    let mut largest: f64 = 0.0;
    for tri in &mesh.triangles {
        if tri.iter().any(|&i| i as usize >= solution.w.len()) {
            continue;
        }
        let Some(element) = Element::new(tri.map(flat), tri.map(w0)) else {
            continue;
        };
        let mut x = [0.0; 9];
        for (k, &i) in tri.iter().enumerate() {
            let u = solution.u[i as usize];
            x[3 * k] = u.x;
            x[3 * k + 1] = u.y;
            x[3 * k + 2] = solution.w[i as usize];
        }
        let n = element.force(&x, c, mu);
        let mean = (n[0] + n[1]) / 2.0;
        let radius = ((n[0] - n[1]) / 2.0).hypot(n[2]);
        largest = largest
            .max((mean + radius).abs())
            .max((mean - radius).abs());
    }
    largest
}

/// Builds the Hessian at x with a diagonal shift, reusing a value buffer.
type Assemble<'a> =
    dyn Fn(&[f64], f64, &mut Vec<f64>) -> Result<SparseColMat<usize, f64>, ExactError> + 'a;

/// Solves `H d = rhs` in place (rhs = −gradient), shifting H's diagonal
/// until its Cholesky factorisation succeeds (H is positive definite at a
/// stable equilibrium; away from one a shift keeps d a descent direction).
fn newton_direction(
    symbolic: &faer::sparse::linalg::cholesky::SymbolicCholesky<usize>,
    assemble: &Assemble<'_>,
    x: &[f64],
    values: &mut Vec<f64>,
    rhs: &mut [f64],
) -> Result<(), ExactError> {
    let mut shift = 0.0;
    for _ in 0..40 {
        let h = assemble(x, shift, values)?;
        match factor_values(symbolic, &h) {
            Ok(factor) => return solve_with(symbolic, &factor, rhs),
            Err(ExactError::NotPositiveDefinite) => {
                let diagonal = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                shift = if shift == 0.0 {
                    1e-10 * diagonal
                } else {
                    shift * 10.0
                };
            }
            Err(e) => return Err(e),
        }
    }
    Err(ExactError::NotPositiveDefinite)
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|a| a * a).sum::<f64>().sqrt()
}

fn max_w(system: &System, x: &[f64]) -> f64 {
    system
        .dof
        .iter()
        .filter(|d| d[2] != NONE)
        .map(|d| x[d[2]])
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests;
