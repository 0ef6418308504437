//! A geometric nested-dissection ordering of Q's unknowns.
//!
//! On a planar-like mesh, AMD lets the Cholesky factor fill in faster than
//! n log n; nested dissection keeps it there: split the unknowns at the
//! median of their longest coordinate axis, take as separator the vertices
//! of one half that touch the other in Q's graph (a band about two rings
//! of L wide, since Q = L M⁻¹ L reaches two rings), order the two halves
//! recursively and the separator last. Geometry only chooses the cut; any
//! choice gives a valid ordering, so a folded surface only costs fill.

use faer::sparse::SparseColMat;
use glam::DVec3;

/// Below this many vertices a part is ordered as it stands: its fill is
/// dense anyway.
const LEAF: usize = 32;

/// The elimination order (`order[k]` is eliminated k-th) of the unknowns at
/// `points`, whose graph is the pattern of Q's lower triangle `q`.
pub(super) fn nested_dissection(q: &SparseColMat<usize, f64>, points: &[DVec3]) -> Vec<usize> {
    let n = points.len();
    let adjacency = Adjacency::from_lower(q);
    let mut label = vec![0u32; n];
    let mut next_label = 1;
    let mut order = Vec::with_capacity(n);
    let mut all: Vec<usize> = (0..n).collect();
    // An explicit stack rather than recursion: depth is only log n, but the
    // browser worker's stack is small and this keeps the frames tiny.
    let mut work = vec![Task::Split(std::mem::take(&mut all))];
    while let Some(task) = work.pop() {
        match task {
            Task::Emit(vertices) => order.extend(vertices),
            Task::Split(mut part) => {
                if part.len() <= LEAF {
                    order.extend(part);
                    continue;
                }
                let (left, right, separator) =
                    bisect(&mut part, points, &adjacency, &mut label, &mut next_label);
                // Popped in reverse: left, then right, then the separator.
                work.push(Task::Emit(separator));
                work.push(Task::Split(right));
                work.push(Task::Split(left));
            }
        }
    }
    order
}

enum Task {
    Split(Vec<usize>),
    Emit(Vec<usize>),
}

/// Splits `part` at the median of its longest axis; returns the left half
/// less the separator, the right half, and the separator.
fn bisect(
    part: &mut [usize],
    points: &[DVec3],
    adjacency: &Adjacency,
    label: &mut [u32],
    next_label: &mut u32,
) -> (Vec<usize>, Vec<usize>, Vec<usize>) {
    let (lo, hi) = part.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), &v| (lo.min(points[v]), hi.max(points[v])),
    );
    let extent = hi - lo;
    let axis = if extent.x >= extent.y && extent.x >= extent.z {
        0
    } else if extent.y >= extent.z {
        1
    } else {
        2
    };
    let mid = part.len() / 2;
    part.select_nth_unstable_by(mid, |&a, &b| points[a][axis].total_cmp(&points[b][axis]));
    let (left, right) = part.split_at(mid);
    let (left_id, right_id) = (*next_label, *next_label + 1);
    *next_label += 2;
    for &v in left {
        label[v] = left_id;
    }
    for &v in right {
        label[v] = right_id;
    }
    let (separator, rest): (Vec<usize>, Vec<usize>) = left.iter().partition(|&&v| {
        adjacency
            .neighbours(v)
            .iter()
            .any(|&u| label[u as usize] == right_id)
    });
    (rest, right.to_vec(), separator)
}

/// Q's full pattern (both triangles, no diagonal) in compressed rows.
struct Adjacency {
    start: Vec<usize>,
    neighbours: Vec<u32>,
}

impl Adjacency {
    fn from_lower(q: &SparseColMat<usize, f64>) -> Self {
        let n = q.ncols();
        let (col_ptr, row_idx) = (q.symbolic().col_ptr(), q.symbolic().row_idx());
        let mut start = vec![0usize; n + 1];
        for j in 0..n {
            for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
                if i != j {
                    start[i + 1] += 1;
                    start[j + 1] += 1;
                }
            }
        }
        for k in 0..n {
            start[k + 1] += start[k];
        }
        let mut fill = start.clone();
        let mut neighbours = vec![0u32; start[n]];
        for j in 0..n {
            for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
                if i != j {
                    neighbours[fill[i]] = j as u32;
                    fill[i] += 1;
                    neighbours[fill[j]] = i as u32;
                    fill[j] += 1;
                }
            }
        }
        Self { start, neighbours }
    }

    fn neighbours(&self, v: usize) -> &[u32] {
        &self.neighbours[self.start[v]..self.start[v + 1]]
    }
}
