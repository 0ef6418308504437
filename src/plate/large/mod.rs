//! The plate as it really bends: large deflections (von Kármán), and the
//! shallow shell with an initial height w₀ (Marguerre).
//!
//! Unknowns: the in-plane displacement u = (u₁, u₂) and the deflection w,
//! linear on each triangle. The total energy
//! `Π = Σ_T A_T ½ N:ε + ½ D wᵀ Q w − q Σ_i M_i w_i` joins the membrane
//! (`membrane.rs`, constant strain per triangle, stretched by the slope:
//! `ε = sym ∇u + ½ ∇w ∇wᵀ`) and the linear solver's mixed bilaplacian Q
//! (with the same edge conditions, [`crate::plate::exact::row_weights`]).
//! Π is minimised by Newton's method with its exact, symmetric Hessian H
//! (`hessian.rs`: assembled in place into one pattern). Each direction
//! solves `H d = −∇Π` by conjugate gradients preconditioned by the latest
//! sparse Cholesky factor (faer, one symbolic analysis for all iterations;
//! `linear.rs`): a new factor of H is made only when the last one, of an
//! earlier iterate's H, would take more than a factorisation's worth of
//! iterations, with a diagonal shift where a pivot is not positive. The
//! linear residual is held to about the nonlinear one's size (inexact
//! Newton, still quadratic). A backtracking line search on Π, whose change
//! along the step is summed element by element rather than taken as a
//! difference of totals (whose rounding hid the last steps' descent). On a
//! fine mesh the first guess is the solution on a coarser mesh of the same
//! region, itself converged along the load fractions, interpolated
//! (`coarse.rs`), and Newton's method starts at the full load; otherwise
//! the load is raised in fractions (a step whose Newton iteration stalls is
//! halved). An iteration stops when the residual's norm is below a
//! tolerance relative to the load vector's. See `docs/method.md`.

mod coarse;
mod hessian;
mod linear;
mod membrane;

use crate::plate::exact::solver::{Unknowns, analyse};
use crate::plate::exact::{
    ExactError, MassKind, Ordering, PlateMesh, Support, operators, row_weights,
};
use crate::plate::material::Material;
use glam::{DVec2, DVec3};
use hessian::Hessian;
use linear::{Cholesky, Krylov, Work, dot, norm, pcg};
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
    /// The pressure q, along +w: uniform, or shaped by `load_shape`.
    pub load: f64,
    /// The load's factor per vertex (a painted load, see
    /// [`crate::plate::paint`]): the pressure at v is `load · shape[v]`;
    /// None for a uniform load.
    pub load_shape: Option<&'a [f64]>,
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

/// Reported after every Newton iteration: where a coarser mesh gives the
/// first guess, its iterations (the load fractions rising from the first)
/// come before the fine mesh's (at the full load).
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
    /// Each element with the global index of its nine local unknowns.
    elements: Vec<([usize; 9], Element)>,
    /// D Q's lower triangle as (global row, global col, value).
    bending: Vec<(usize, usize, f64)>,
    /// The load per global unknown for q = 1 (the w rows' mass).
    unit_load: Vec<f64>,
    /// A sliding edge's pins: the vertex held in both components, and the
    /// vertex and component held against rotation.
    sliding_pins: Option<(usize, usize, usize)>,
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
        let sliding_pins = match problem.in_plane {
            InPlane::Held => None,
            InPlane::Sliding => {
                let both = pinned.iter().position(|p| p[0] && p[1]);
                let one = pinned.iter().position(|p| p[0] != p[1]);
                both.zip(one)
                    .map(|(a, far)| (a, far, usize::from(pinned[far][1])))
            }
        };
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
                let shape = problem
                    .load_shape
                    .and_then(|s| s.get(v))
                    .copied()
                    .unwrap_or(1.0);
                unit_load[dof[v][2]] = ops.mass[v] * shape;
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
            .filter_map(|tri| {
                let element = Element::new(tri.map(flat), tri.map(w0))?;
                let dofs = std::array::from_fn(|a| dof[tri[a / 3] as usize][a % 3]);
                Some((dofs, element))
            })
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
            sliding_pins,
            c: e * h / (1.0 - mu * mu),
            mu,
            n,
        })
    }

    /// x from a guess per vertex. On a sliding edge the guess's rigid
    /// motion (which costs no energy) is taken out so that its pins are at
    /// rest, as x has them.
    fn start_from(&self, problem: &LargeDeflection<'_>, guess: &coarse::Guess, x: &mut [f64]) {
        let flat = |v: usize| problem.mesh.positions[v].truncate();
        let rigid = |p: DVec2| -> DVec2 {
            let Some((a, far, component)) = self.sliding_pins else {
                return DVec2::ZERO;
            };
            let moved = guess.u[a];
            let arm = (flat(far) - flat(a)).perp();
            let turn = if arm[component] != 0.0 {
                (guess.u[far] - moved)[component] / arm[component]
            } else {
                0.0
            };
            moved + turn * (p - flat(a)).perp()
        };
        for (v, d) in self.dof.iter().enumerate() {
            let u = guess.u[v] - rigid(flat(v));
            for (g, value) in [(d[0], u.x), (d[1], u.y), (d[2], guess.w[v])] {
                if g != NONE {
                    x[g] = value;
                }
            }
        }
    }

    fn local(&self, dofs: &[usize; 9], x: &[f64]) -> [f64; 9] {
        dofs.map(|g| if g == NONE { 0.0 } else { x[g] })
    }

    fn scatter(dofs: &[usize; 9], local: &[f64; 9], global: &mut [f64]) {
        for (&g, &value) in dofs.iter().zip(local) {
            if g != NONE {
                global[g] += value;
            }
        }
    }

    /// `out = B x` for the bending matrix B = D Q.
    fn bend(&self, x: &[f64], out: &mut [f64]) {
        out.iter_mut().for_each(|o| *o = 0.0);
        for &(i, j, value) in &self.bending {
            out[i] += value * x[j];
            if i != j {
                out[j] += value * x[i];
            }
        }
    }

    /// ∇Π at x for the load q; `bent` gets the bending part B x.
    fn gradient(&self, x: &[f64], q: f64, gradient: &mut [f64], bent: &mut [f64]) {
        self.bend(x, bent);
        gradient.copy_from_slice(bent);
        let mut local_grad = [0.0; 9];
        for (dofs, element) in &self.elements {
            let xl = self.local(dofs, x);
            element.evaluate(&xl, self.c, self.mu, &mut local_grad, None);
            Self::scatter(dofs, &local_grad, gradient);
        }
        for (g, &f) in gradient.iter_mut().zip(&self.unit_load) {
            *g -= q * f;
        }
    }

    /// `Π(x + t d) − Π(x)` for the load q, written as a sum of changes (no
    /// difference of two nearly equal totals, whose rounding would hide the
    /// last Newton steps' descent), with the gradient at `x + t d` into
    /// `gradient` and its bending part into `bent_trial`; `bent` is B x.
    #[allow(clippy::too_many_arguments)]
    fn trial(
        &self,
        x: &[f64],
        d: &[f64],
        t: f64,
        q: f64,
        bent: &[f64],
        point: &mut [f64],
        gradient: &mut [f64],
        bent_trial: &mut [f64],
    ) -> f64 {
        for ((p, a), b) in point.iter_mut().zip(x).zip(d) {
            *p = a + t * b;
        }
        self.bend(point, bent_trial);
        gradient.copy_from_slice(bent_trial);
        // Bending is quadratic: its change is t d·B(x + t d / 2).
        let mut change = 0.0;
        for ((&di, &b0), &b1) in d.iter().zip(bent).zip(bent_trial.iter()) {
            change += t * di * 0.5 * (b0 + b1);
        }
        let mut local_grad = [0.0; 9];
        for (dofs, element) in &self.elements {
            let xl = self.local(dofs, x);
            let step = self.local(dofs, d).map(|v| t * v);
            let moved: [f64; 9] = std::array::from_fn(|a| xl[a] + step[a]);
            change += element.energy_change(&xl, &step, self.c, self.mu);
            element.evaluate(&moved, self.c, self.mu, &mut local_grad, None);
            Self::scatter(dofs, &local_grad, gradient);
        }
        for ((g, &f), &di) in gradient.iter_mut().zip(&self.unit_load).zip(d) {
            *g -= q * f;
            change -= t * q * f * di;
        }
        change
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
///
/// On a fine mesh the first guess is the solution on a coarser mesh of the
/// same region (converged along `options`' load fractions there, its
/// iterations reported to `progress` first), interpolated: Newton's method
/// then starts at the full load, a few iterations from the answer. Without
/// one (a small mesh, an edge that is not one loop, a coarse solve that
/// fails), or when Newton's method does not converge from it, the load
/// rises in `options`' fractions from 0.
pub fn solve_large_deflection_with(
    problem: &LargeDeflection<'_>,
    options: &NewtonOptions,
    progress: &mut dyn FnMut(&NewtonProgress) -> bool,
) -> Result<LargeSolution, LargeError> {
    let mesh = problem.mesh;
    let system = System::new(problem)?;
    let mut newton = Newton::new(&system, problem, options)?;
    let mut x = vec![0.0; system.n];
    let mut steps = Vec::new();
    if let Some(guess) = coarse::guess(problem, options, progress)? {
        system.start_from(problem, &guess, &mut x);
        let most = options.max_iterations.min(GUESSED_ITERATIONS);
        match newton.converge(&mut x, 1.0, most, progress)? {
            Some(step) => steps.push(step),
            None => x.iter_mut().for_each(|v| *v = 0.0),
        }
    }
    let mut targets: Vec<f64> = if steps.is_empty() {
        options.load_fractions.iter().rev().copied().collect()
    } else {
        Vec::new()
    };
    let mut done = 0.0;
    let mut halvings = 0;
    while let Some(&fraction) = targets.last() {
        let start = x.clone();
        match newton.converge(&mut x, fraction, options.max_iterations, progress)? {
            Some(step) => {
                targets.pop();
                done = fraction;
                steps.push(step);
            }
            None => {
                if halvings >= options.max_halvings {
                    return Err(LargeError::Stalled(fraction));
                }
                halvings += 1;
                x = start;
                targets.push((done + fraction) / 2.0);
            }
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

/// Newton iterations allowed from a coarse mesh's guess before the solve
/// starts again from 0 (it takes 4 to 6).
const GUESSED_ITERATIONS: usize = 12;

/// Newton's method at one load, with its work space.
struct Newton<'a> {
    system: &'a System,
    directions: Directions,
    load: f64,
    load_norm: f64,
    tolerance: f64,
    gradient: Vec<f64>,
    bent: Vec<f64>,
    trial: Vec<f64>,
    trial_gradient: Vec<f64>,
    trial_bent: Vec<f64>,
    step: Vec<f64>,
    rhs: Vec<f64>,
}

impl<'a> Newton<'a> {
    fn new(
        system: &'a System,
        problem: &LargeDeflection<'_>,
        options: &NewtonOptions,
    ) -> Result<Self, LargeError> {
        let n = system.n;
        let mesh = problem.mesh;
        let mut points = vec![DVec3::ZERO; n];
        for (v, d) in system.dof.iter().enumerate() {
            for &g in d.iter().filter(|&&g| g != NONE) {
                points[g] = mesh.positions[v];
            }
        }
        let load_norm = norm(&system.unit_load) * problem.load.abs();
        Ok(Self {
            system,
            directions: Directions::new(system, &points)?,
            load: problem.load,
            load_norm,
            tolerance: options.tolerance,
            gradient: vec![0.0; n],
            bent: vec![0.0; n],
            trial: vec![0.0; n],
            trial_gradient: vec![0.0; n],
            trial_bent: vec![0.0; n],
            step: vec![0.0; n],
            rhs: vec![0.0; n],
        })
    }

    /// Iterates from x at the load fraction `fraction` until the residual
    /// is within the tolerance (Some, with x the equilibrium) or `most`
    /// iterations have passed (None, x wherever it got to).
    fn converge(
        &mut self,
        x: &mut Vec<f64>,
        fraction: f64,
        most: usize,
        progress: &mut dyn FnMut(&NewtonProgress) -> bool,
    ) -> Result<Option<LoadStep>, LargeError> {
        let system = self.system;
        let q = fraction * self.load;
        let scale = (fraction * self.load_norm).max(f64::MIN_POSITIVE);
        system.gradient(x, q, &mut self.gradient, &mut self.bent);
        let mut residual = norm(&self.gradient) / scale;
        let mut iterations = 0;
        // The residuals of the last two iterations.
        let mut before = [f64::INFINITY; 2];
        while residual > self.tolerance && !at_rounding(residual, before, self.tolerance) {
            if iterations == most {
                return Ok(None);
            }
            iterations += 1;
            before = [before[1], residual];
            for (r, g) in self.rhs.iter_mut().zip(&self.gradient) {
                *r = -g;
            }
            // Inexact Newton: a linear residual about the nonlinear one's
            // size keeps the convergence quadratic, and near the end one
            // that is half the tolerance suffices.
            let forcing = residual
                .max(0.5 * self.tolerance / residual)
                .clamp(1e-12, 0.1);
            self.directions
                .solve(system, x, &self.rhs, forcing, &mut self.step)?;
            let slope = dot(&self.step, &self.gradient);
            let mut length = 1.0;
            loop {
                let change = system.trial(
                    x,
                    &self.step,
                    length,
                    q,
                    &self.bent,
                    &mut self.trial,
                    &mut self.trial_gradient,
                    &mut self.trial_bent,
                );
                // Armijo, on a change of Π formed without cancellation.
                if change <= 1e-4 * length * slope.min(0.0) || length < 1e-3 {
                    break;
                }
                length /= 2.0;
            }
            std::mem::swap(x, &mut self.trial);
            std::mem::swap(&mut self.gradient, &mut self.trial_gradient);
            std::mem::swap(&mut self.bent, &mut self.trial_bent);
            residual = norm(&self.gradient) / scale;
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
        Ok(Some(LoadStep {
            load_fraction: fraction,
            iterations,
            residual,
            max_deflection: max_w(system, x),
        }))
    }
}

/// Whether the residual has stopped falling short of the tolerance: within
/// `FLOOR` times it and not below half of either residual before it
/// (`before`: two iterations in a row have not halved it). It is then the rounding of its own evaluation (on a strongly
/// curved shell the membrane's forces cancel to 10⁻⁸ of the load), and x is
/// the equilibrium as closely as it can be told.
fn at_rounding(residual: f64, before: [f64; 2], tolerance: f64) -> bool {
    residual <= FLOOR * tolerance && before.iter().all(|&b| residual > 0.5 * b)
}

/// How far above the tolerance a residual may stall and count as converged.
const FLOOR: f64 = 100.0;

/// The Newton directions: the Hessian and the latest Cholesky factor.
struct Directions {
    hessian: Hessian,
    factor: Cholesky,
    /// Whether `factor` holds a factor (of some earlier Hessian).
    ready: bool,
    work: Work,
}

/// Conjugate-gradient iterations allowed on an earlier Hessian's factor
/// before a new one is made: about what a factorisation costs (at 20k
/// vertices a factorisation takes 0.25 s, an iteration 0.03 s).
const REUSE: usize = 8;

impl Directions {
    fn new(system: &System, points: &[DVec3]) -> Result<Self, LargeError> {
        let hessian = Hessian::new(system);
        let symbolic = analyse(&hessian.matrix, Ordering::NestedDissection, points)?;
        Ok(Self {
            hessian,
            factor: Cholesky::new(symbolic)?,
            ready: false,
            work: Work::new(system.n),
        })
    }

    /// `H(x) d = rhs` to a relative residual `forcing`: conjugate
    /// gradients preconditioned by the last factor while they converge
    /// fast enough, else a new factor of H(x) (shifted until its pivots
    /// are positive, which keeps d a descent direction away from a stable
    /// equilibrium).
    fn solve(
        &mut self,
        system: &System,
        x: &[f64],
        rhs: &[f64],
        forcing: f64,
        d: &mut [f64],
    ) -> Result<(), ExactError> {
        self.hessian.assemble(system, x);
        if self.ready && self.on_factor(rhs, forcing, d) {
            return Ok(());
        }
        let mut shift = 0.0;
        for _ in 0..40 {
            if self.factor.factor(self.hessian.matrix.as_ref()) {
                self.ready = true;
                // On its own factor an iteration or two reach the forcing.
                if shift == 0.0 && self.on_factor(rhs, forcing, d) {
                    return Ok(());
                }
                d.copy_from_slice(rhs);
                self.factor.solve(d);
                return Ok(());
            }
            self.ready = false;
            let next = if shift == 0.0 {
                1e-10 * self.hessian.largest_diagonal()
            } else {
                shift * 9.0
            };
            self.hessian.add_to_diagonal(next);
            shift += next;
        }
        Err(ExactError::NotPositiveDefinite)
    }

    /// Conjugate gradients on the Hessian, preconditioned by the factor
    /// held: whether they reached `forcing` within [`REUSE`] iterations.
    fn on_factor(&mut self, rhs: &[f64], forcing: f64, d: &mut [f64]) -> bool {
        matches!(
            pcg(
                &self.hessian,
                &mut self.factor,
                rhs,
                forcing,
                REUSE,
                d,
                &mut self.work,
            ),
            Krylov::Converged(_)
        )
    }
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
