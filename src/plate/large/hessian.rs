//! The Hessian's lower triangle: its pattern, found once, and its values,
//! assembled in place at each Newton iteration (each element's entries go
//! to slots found with the pattern; the constant bending entries are
//! copied in), and its product with a vector.

use super::{NONE, System};
use faer::sparse::{SparseColMat, SymbolicSparseColMat};

pub(super) struct Hessian {
    /// The lower triangle, rows sorted in each column.
    pub(super) matrix: SparseColMat<usize, f64>,
    /// For each element's local pairs in the lower triangle, in the order
    /// of [`for_local_lower`], the slot in the matrix's values.
    membrane_slots: Vec<u32>,
    /// The bending entries (and zeros elsewhere): each assembly starts
    /// from them.
    base: Vec<f64>,
    /// The slot of each diagonal entry.
    diagonal: Vec<usize>,
}

/// Calls `f(a, b)` for each local pair (a, b) of an element with global
/// unknowns `dofs` whose global (row, col) lies in the lower triangle.
#[inline]
pub(super) fn for_local_lower(dofs: &[usize; 9], mut f: impl FnMut(usize, usize)) {
    for (a, &ga) in dofs.iter().enumerate() {
        if ga == NONE {
            continue;
        }
        for (b, &gb) in dofs.iter().enumerate() {
            if gb != NONE && ga >= gb {
                f(a, b);
            }
        }
    }
}

impl Hessian {
    /// The pattern, built vertex pair by vertex pair: a vertex's unknowns
    /// (u₁, u₂, w, those not held) are numbered together, so each pair of
    /// vertices that share a triangle is a block of whole rows in each
    /// column, and a pair that only the bending couples (Q reaches two
    /// rings) adds the w row to the w column. Each element's entries then
    /// find their slots from their blocks' first rows.
    pub(super) fn new(system: &System) -> Self {
        let n = system.n;
        let nv = system.dof.len();
        let mut owner = vec![0u32; n];
        for (v, d) in system.dof.iter().enumerate() {
            for &g in d.iter().filter(|&&g| g != NONE) {
                owner[g] = v as u32;
            }
        }
        let corner = |dofs: &[usize; 9], k: usize| {
            dofs[3 * k..3 * k + 3]
                .iter()
                .find(|&&g| g != NONE)
                .map(|&g| owner[g])
        };
        // Vertex pairs (low, high, whole block?) bucketed by the low one;
        // each vertex with unknowns pairs with itself (its diagonal block),
        // whether or not an element holds it.
        let mut pairs: Vec<(u32, u32, bool)> = (0..nv as u32)
            .filter(|&v| system.dof[v as usize].iter().any(|&g| g != NONE))
            .map(|v| (v, v, true))
            .collect();
        for (dofs, _) in &system.elements {
            let corners = [corner(dofs, 0), corner(dofs, 1), corner(dofs, 2)];
            for k in 0..3 {
                for l in k..3 {
                    if let (Some(a), Some(b)) = (corners[k], corners[l]) {
                        pairs.push((a.min(b), a.max(b), true));
                    }
                }
            }
        }
        for &(i, j, _) in &system.bending {
            let (a, b) = (owner[i], owner[j]);
            pairs.push((a.min(b), a.max(b), false));
        }
        let mut start = vec![0usize; nv + 1];
        for &(low, _, _) in &pairs {
            start[low as usize + 1] += 1;
        }
        for v in 0..nv {
            start[v + 1] += start[v];
        }
        let mut fill = start.clone();
        let mut bucket = vec![(0u32, false); pairs.len()];
        for &(low, high, whole) in &pairs {
            bucket[fill[low as usize]] = (high, whole);
            fill[low as usize] += 1;
        }
        drop(pairs);
        // Per vertex, its neighbours above it (itself first), each with
        // whether the block is whole, sorted and merged.
        let mut neighbour_start = Vec::with_capacity(nv + 1);
        let mut neighbours: Vec<(u32, bool)> = Vec::new();
        neighbour_start.push(0);
        for v in 0..nv {
            let list = &mut bucket[start[v]..start[v + 1]];
            list.sort_unstable();
            let begin = neighbours.len();
            for &(high, whole) in list.iter() {
                match neighbours[begin..].last_mut() {
                    Some(last) if last.0 == high => last.1 |= whole,
                    _ => neighbours.push((high, whole)),
                }
            }
            neighbour_start.push(neighbours.len());
        }
        drop(bucket);
        // Columns in order; `first[t][β]` is where block t's rows begin in
        // column β of its low vertex.
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx: Vec<usize> = Vec::new();
        let mut first = vec![[u32::MAX; 3]; neighbours.len()];
        col_ptr.push(0);
        for v in 0..nv {
            for (beta, &gb) in system.dof[v].iter().enumerate() {
                if gb == NONE {
                    continue;
                }
                for t in neighbour_start[v]..neighbour_start[v + 1] {
                    let (high, whole) = neighbours[t];
                    let d = &system.dof[high as usize];
                    if whole {
                        first[t][beta] = (row_idx.len() - col_ptr[gb]) as u32;
                        row_idx.extend(d.iter().copied().filter(|&g| g != NONE && g >= gb));
                    } else if beta == 2 && d[2] != NONE && d[2] >= gb {
                        row_idx.push(d[2]);
                    }
                }
                col_ptr.push(row_idx.len());
            }
        }
        // Each element's pairs, in the order `for_local_lower` visits them.
        let mut membrane_slots = Vec::with_capacity(system.elements.len() * 45);
        for (dofs, _) in &system.elements {
            let corners = [corner(dofs, 0), corner(dofs, 1), corner(dofs, 2)];
            // The block of corners (k, l) with k's vertex the higher.
            let block = |k: usize, l: usize| -> usize {
                let (Some(high), Some(low)) = (corners[k], corners[l]) else {
                    return usize::MAX;
                };
                let range = neighbour_start[low as usize]..neighbour_start[low as usize + 1];
                let list = &neighbours[range.clone()];
                range.start + list.partition_point(|&(h, _)| h < high)
            };
            let blocks: [[usize; 3]; 3] =
                std::array::from_fn(|k| std::array::from_fn(|l| block(k, l)));
            // How many of a corner's unknowns come before each component.
            let mut before = [0usize; 9];
            for k in 0..3 {
                for c in 1..3 {
                    before[3 * k + c] =
                        before[3 * k + c - 1] + usize::from(dofs[3 * k + c - 1] != NONE);
                }
            }
            for_local_lower(dofs, |a, b| {
                let (k, l) = (a / 3, b / 3);
                // The rows of k's vertex in this column are its unknowns
                // from dofs[b] on, in order: all of them below another
                // vertex's column, those from b's component on in its own.
                let rank = if corners[k] == corners[l] {
                    before[a] - before[3 * k + b % 3]
                } else {
                    before[a]
                };
                let slot = col_ptr[dofs[b]] + first[blocks[k][l]][b % 3] as usize + rank;
                debug_assert_eq!(row_idx[slot], dofs[a]);
                membrane_slots.push(slot as u32);
            });
        }
        let nnz = row_idx.len();
        let find = |r: usize, c: usize| -> usize {
            let rows = &row_idx[col_ptr[c]..col_ptr[c + 1]];
            col_ptr[c] + rows.partition_point(|&x| x < r)
        };
        let mut base = vec![0.0; nnz];
        for &(i, j, value) in &system.bending {
            base[find(i, j)] += value;
        }
        let diagonal = (0..n).map(|g| find(g, g)).collect();
        // Sorted, in range and without repeats by construction.
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        Self {
            matrix: SparseColMat::new(symbolic, base.clone()),
            membrane_slots,
            base,
            diagonal,
        }
    }

    /// Adds `shift` to every diagonal entry.
    pub(super) fn add_to_diagonal(&mut self, shift: f64) {
        let values = self.matrix.val_mut();
        for &s in &self.diagonal {
            values[s] += shift;
        }
    }

    /// The Hessian at x.
    pub(super) fn assemble(&mut self, system: &System, x: &[f64]) {
        let values = self.matrix.val_mut();
        values.copy_from_slice(&self.base);
        let mut g = [0.0; 9];
        let mut h = [[0.0; 9]; 9];
        let mut slots = self.membrane_slots.iter();
        for (dofs, element) in &system.elements {
            let xl = system.local(dofs, x);
            element.evaluate(&xl, system.c, system.mu, &mut g, Some(&mut h));
            for_local_lower(dofs, |a, b| {
                // One slot per pair, in this very order (see `new`).
                if let Some(&s) = slots.next() {
                    values[s as usize] += h[a][b];
                }
            });
        }
    }

    /// The largest diagonal entry's magnitude.
    pub(super) fn largest_diagonal(&self) -> f64 {
        let values = self.matrix.val();
        self.diagonal
            .iter()
            .fold(0.0f64, |m, &s| m.max(values[s].abs()))
    }

    /// `out = H v` from the lower triangle.
    pub(super) fn multiply(&self, v: &[f64], out: &mut [f64]) {
        out.iter_mut().for_each(|o| *o = 0.0);
        let symbolic = self.matrix.symbolic();
        let (col_ptr, row_idx) = (symbolic.col_ptr(), symbolic.row_idx());
        let values = self.matrix.val();
        for j in 0..v.len() {
            let vj = v[j];
            let mut sum = 0.0;
            for k in col_ptr[j]..col_ptr[j + 1] {
                let i = row_idx[k];
                let a = values[k];
                if i == j {
                    sum += a * vj;
                } else {
                    out[i] += a * vj;
                    sum += a * v[i];
                }
            }
            out[j] += sum;
        }
    }
}
