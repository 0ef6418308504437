//! The bilaplacian system `Q_ff φ_f = (M 1)_f` with `Q = L W L` (W = M⁻¹
//! for the clamped plate; other edges reweight the boundary rows), and its
//! sparse Cholesky solve (faer).
//!
//! Q's lower triangle is formed column by column as a sparse product
//! (Gustavson's algorithm with a dense accumulator): `Q[:, j] = Σ_k (L_kj /
//! M_k) L[:, k]`, k over column j of L, every k (boundary rows too: that is
//! what imposes ∂φ/∂n = 0). Columns come out in order, so no triplet sort.

use super::operators::SymmetricCsc;
use super::ordering::nested_dissection;
use super::{ExactError, Ordering};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par, Side};
use glam::DVec3;

/// The unknowns: which vertices are solved for and their column in Q.
#[derive(Debug, Clone)]
pub(crate) struct Unknowns {
    /// For each vertex, its column, or `u32::MAX` when it is held at 0.
    pub column: Vec<u32>,
    /// For each column, its vertex.
    pub vertex: Vec<u32>,
}

impl Unknowns {
    /// Free vertices with some mass. A free vertex with no area (it touches
    /// only degenerate triangles, or none) has an empty row in Q and is held
    /// at 0 with the boundary.
    pub(crate) fn new(fixed: &[bool], mass: &[f64]) -> Self {
        let mut column = vec![u32::MAX; fixed.len()];
        let mut vertex = Vec::new();
        for (v, (&is_fixed, &m)) in fixed.iter().zip(mass).enumerate() {
            if !is_fixed && m > 0.0 {
                column[v] = vertex.len() as u32;
                vertex.push(v as u32);
            }
        }
        Self { column, vertex }
    }
}

/// The lower triangle of `(L diag(weights) L)_ff`: the clamped Q has
/// `weights = 1 / M` on every row; other edge conditions change the
/// boundary rows' weights (see `supported.rs`). A zero weight drops a row.
pub(crate) fn weighted_bilaplacian_lower(
    l: &SymmetricCsc,
    weights: &[f64],
    unknowns: &Unknowns,
) -> SparseColMat<usize, f64> {
    let nf = unknowns.vertex.len();
    let mut col_ptr = Vec::with_capacity(nf + 1);
    // About 19 lower entries per column on a regular mesh: guess, then grow.
    let mut row_idx = Vec::with_capacity(nf * 12);
    let mut values = Vec::with_capacity(nf * 12);
    let mut accumulator = vec![0.0; nf];
    let mut seen = vec![u32::MAX; nf];
    let mut pattern: Vec<u32> = Vec::with_capacity(64);
    col_ptr.push(0);
    for (j, &vj) in unknowns.vertex.iter().enumerate() {
        pattern.clear();
        for (k, l_kj) in l.column(vj as usize) {
            let weight = weights[k];
            if weight == 0.0 {
                continue; // an empty or dropped row of L: nothing to add.
            }
            let scale = l_kj * weight;
            accumulate(
                l,
                k,
                scale,
                j as u32,
                unknowns,
                &mut accumulator,
                &mut seen,
                &mut pattern,
            );
        }
        pattern.sort_unstable();
        for &i in &pattern {
            row_idx.push(i as usize);
            values.push(accumulator[i as usize]);
            accumulator[i as usize] = 0.0;
        }
        col_ptr.push(row_idx.len());
    }
    // Sorted, in range and without repeats by construction.
    let symbolic = SymbolicSparseColMat::new_checked(nf, nf, col_ptr, None, row_idx);
    SparseColMat::new(symbolic, values)
}

/// `acc[i] += scale · L_ik` for the unknowns i ≥ j in column k of L.
#[allow(clippy::too_many_arguments)]
#[inline]
fn accumulate(
    l: &SymmetricCsc,
    k: usize,
    scale: f64,
    j: u32,
    unknowns: &Unknowns,
    accumulator: &mut [f64],
    seen: &mut [u32],
    pattern: &mut Vec<u32>,
) {
    for (i, l_ik) in l.column(k) {
        let ci = unknowns.column[i];
        if ci == u32::MAX || ci < j {
            continue;
        }
        let slot = ci as usize;
        if seen[slot] != j {
            seen[slot] = j;
            pattern.push(ci);
        }
        accumulator[slot] += scale * l_ik;
    }
}

/// A numeric Cholesky factor with its symbolic analysis.
pub(super) struct Factor {
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
}

impl Factor {
    /// Stored entries of L (the factor), a measure of the fill.
    pub(super) fn nnz(&self) -> usize {
        self.values.len()
    }
}

/// The fill-reducing ordering and the symbolic factorisation of Q's
/// pattern. Nested dissection cuts at the unknowns' positions `points`.
pub(crate) fn analyse(
    q: &SparseColMat<usize, f64>,
    ordering: Ordering,
    points: &[DVec3],
) -> Result<SymbolicCholesky<usize>, ExactError> {
    let symbolic = match ordering {
        Ordering::Amd => factorize_symbolic_cholesky(
            q.symbolic(),
            Side::Lower,
            SymmetricOrdering::Amd,
            Default::default(),
        ),
        Ordering::NestedDissection => {
            let forward = nested_dissection(q, points);
            let mut inverse = vec![0; forward.len()];
            for (k, &v) in forward.iter().enumerate() {
                inverse[v] = k;
            }
            let perm = PermRef::new_checked(&forward, &inverse, forward.len());
            factorize_symbolic_cholesky(
                q.symbolic(),
                Side::Lower,
                SymmetricOrdering::Custom(perm),
                Default::default(),
            )
        }
    };
    symbolic.map_err(|e| ExactError::Solver(format!("{e:?}")))
}

/// The numeric factorisation, single-threaded (the browser worker has one
/// thread; faer is built without rayon).
pub(super) fn factor(
    symbolic: SymbolicCholesky<usize>,
    q: &SparseColMat<usize, f64>,
) -> Result<Factor, ExactError> {
    let values = factor_values(&symbolic, q)?;
    Ok(Factor { symbolic, values })
}

/// The numeric LLᵀ factor's values for a matrix with the analysed pattern
/// (so that a Newton iteration reuses one symbolic analysis).
pub(crate) fn factor_values(
    symbolic: &SymbolicCholesky<usize>,
    q: &SparseColMat<usize, f64>,
) -> Result<Vec<f64>, ExactError> {
    let mut values = Vec::new();
    values
        .try_reserve_exact(symbolic.len_val())
        .map_err(|_| ExactError::OutOfMemory)?;
    values.resize(symbolic.len_val(), 0.0);
    let scratch = symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default());
    let mut buffer = MemBuffer::try_new(scratch).map_err(|_| ExactError::OutOfMemory)?;
    let result = symbolic.factorize_numeric_llt(
        &mut values,
        q.as_ref(),
        Side::Lower,
        LltRegularization::default(),
        Par::Seq,
        MemStack::new(&mut buffer),
        Default::default(),
    );
    // The only failure left once memory is had: a non-positive pivot.
    match result {
        Ok(_) => Ok(values),
        Err(_) => Err(ExactError::NotPositiveDefinite),
    }
}

/// Solves in place: `rhs` becomes Q⁻¹ rhs.
pub(super) fn solve(factor: &Factor, rhs: &mut [f64]) -> Result<(), ExactError> {
    solve_with(&factor.symbolic, &factor.values, rhs)
}

/// Solves in place with a factor from [`factor_values`].
pub(crate) fn solve_with(
    symbolic: &SymbolicCholesky<usize>,
    values: &[f64],
    rhs: &mut [f64],
) -> Result<(), ExactError> {
    let llt = faer::sparse::linalg::cholesky::LltRef::new(symbolic, values);
    let scratch = StackReq::any_of(&[symbolic.solve_in_place_scratch::<f64>(1, Par::Seq)]);
    let mut buffer = MemBuffer::try_new(scratch).map_err(|_| ExactError::OutOfMemory)?;
    let n = rhs.len();
    let rhs = MatMut::from_column_major_slice_mut(rhs, n, 1);
    llt.solve_in_place_with_conj(Conj::No, rhs, Par::Seq, MemStack::new(&mut buffer));
    Ok(())
}
