//! The Newton direction's linear solves: a sparse Cholesky factor of the
//! Hessian (faer; one symbolic analysis, the numeric buffers kept), used
//! straight after it is made and, while it stays close, as the
//! preconditioner of conjugate gradients on later Hessians.

use super::hessian::Hessian;
use crate::plate::exact::ExactError;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::SparseColMatRef;
use faer::sparse::linalg::cholesky::{LltRef, SymbolicCholesky};
use faer::{Conj, MatMut, Par, Side};

/// A numeric LLᵀ factor with its analysis and its work space.
pub(super) struct Cholesky {
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    factor_scratch: MemBuffer,
    solve_scratch: MemBuffer,
}

impl Cholesky {
    /// Buffers for the factor of a matrix with `symbolic`'s pattern.
    pub(super) fn new(symbolic: SymbolicCholesky<usize>) -> Result<Self, ExactError> {
        let mut values = Vec::new();
        values
            .try_reserve_exact(symbolic.len_val())
            .map_err(|_| ExactError::OutOfMemory)?;
        values.resize(symbolic.len_val(), 0.0);
        let factor_scratch = MemBuffer::try_new(
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
        )
        .map_err(|_| ExactError::OutOfMemory)?;
        let solve_scratch = MemBuffer::try_new(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq))
            .map_err(|_| ExactError::OutOfMemory)?;
        Ok(Self {
            symbolic,
            values,
            factor_scratch,
            solve_scratch,
        })
    }

    /// Factors `h` (single-threaded: the browser worker has one thread);
    /// false where a pivot is not positive (the factor is then unusable).
    pub(super) fn factor(&mut self, matrix: SparseColMatRef<'_, usize, f64>) -> bool {
        self.symbolic
            .factorize_numeric_llt(
                &mut self.values,
                matrix,
                Side::Lower,
                LltRegularization::default(),
                Par::Seq,
                MemStack::new(&mut self.factor_scratch),
                Default::default(),
            )
            .is_ok()
    }

    /// `rhs ← (L Lᵀ)⁻¹ rhs`.
    pub(super) fn solve(&mut self, rhs: &mut [f64]) {
        let llt = LltRef::new(&self.symbolic, &self.values);
        let n = rhs.len();
        let rhs = MatMut::from_column_major_slice_mut(rhs, n, 1);
        llt.solve_in_place_with_conj(
            Conj::No,
            rhs,
            Par::Seq,
            MemStack::new(&mut self.solve_scratch),
        );
    }
}

/// How conjugate gradients ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Krylov {
    /// The residual fell below the tolerance after this many iterations.
    Converged(usize),
    /// A direction of non-positive curvature: H is not positive definite.
    NegativeCurvature,
    /// It would take more than the iterations allowed (judged from the
    /// rate so far).
    Slow(usize),
}

/// Work vectors for [`pcg`].
pub(super) struct Work {
    r: Vec<f64>,
    z: Vec<f64>,
    p: Vec<f64>,
    q: Vec<f64>,
}

impl Work {
    pub(super) fn new(n: usize) -> Self {
        Self {
            r: vec![0.0; n],
            z: vec![0.0; n],
            p: vec![0.0; n],
            q: vec![0.0; n],
        }
    }
}

/// Solves `H x = b` by conjugate gradients preconditioned by `factor` (a
/// factor of H itself or of a nearby Hessian), from x = 0, until
/// `|b − H x| ≤ tolerance |b|`. Gives up once the rate so far says that
/// more than `most` iterations would be needed.
pub(super) fn pcg(
    h: &Hessian,
    factor: &mut Cholesky,
    b: &[f64],
    tolerance: f64,
    most: usize,
    x: &mut [f64],
    work: &mut Work,
) -> Krylov {
    let Work { r, z, p, q } = work;
    x.iter_mut().for_each(|v| *v = 0.0);
    r.copy_from_slice(b);
    let start = norm(r);
    if start == 0.0 {
        return Krylov::Converged(0);
    }
    let goal = tolerance * start;
    z.copy_from_slice(r);
    factor.solve(z);
    p.copy_from_slice(z);
    let mut rz = dot(r, z);
    for k in 1..=most {
        h.multiply(p, q);
        let curvature = dot(p, q);
        if curvature <= 0.0 || !curvature.is_finite() {
            return Krylov::NegativeCurvature;
        }
        let alpha = rz / curvature;
        for i in 0..x.len() {
            x[i] += alpha * p[i];
            r[i] -= alpha * q[i];
        }
        let residual = norm(r);
        if residual <= goal {
            return Krylov::Converged(k);
        }
        // The mean rate so far, projected to the goal.
        let rate = (residual / start).powf(1.0 / k as f64);
        if k >= 2 && (rate >= 1.0 || k as f64 + (goal / residual).ln() / rate.ln() > most as f64) {
            return Krylov::Slow(k);
        }
        z.copy_from_slice(r);
        factor.solve(z);
        let rz_next = dot(r, z);
        let beta = rz_next / rz;
        rz = rz_next;
        for i in 0..p.len() {
            p[i] = z[i] + beta * p[i];
        }
    }
    Krylov::Slow(most)
}

pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

pub(super) fn norm(v: &[f64]) -> f64 {
    dot(v, v).sqrt()
}
