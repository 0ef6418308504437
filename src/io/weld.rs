//! What every reader hands over (positions as the file lists them and
//! triangles into them), and the welding of corners that share a position.

use super::error::Problem;
use super::{MAX_LISTED_VERTICES, MAX_TRIANGLES, MAX_VERTICES};
use glam::Vec3;
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A file's vertices and triangles before welding. The readers check
/// finiteness and index ranges themselves, in their own numbering.
#[derive(Debug, Default)]
pub(crate) struct RawMesh {
    pub positions: Vec<Vec3>,
    pub triangles: Vec<[u32; 3]>,
}

impl RawMesh {
    /// Adds a vertex, unless the file has already listed
    /// [`MAX_LISTED_VERTICES`].
    pub fn push_position(&mut self, p: Vec3) -> Result<(), Problem> {
        check_listed(self.positions.len(), 1)?;
        self.positions.push(p);
        Ok(())
    }

    /// Adds a polygon of three or more corners as a fan around its first
    /// corner (right for the convex polygons OBJ and PLY writers emit).
    pub fn push_polygon(&mut self, corners: &[u32]) -> Result<(), Problem> {
        if self.triangles.len() + corners.len().saturating_sub(2) > MAX_TRIANGLES {
            return Err(Problem::TooManyTriangles);
        }
        for pair in corners[1..].windows(2) {
            self.triangles.push([corners[0], pair[0], pair[1]]);
        }
        Ok(())
    }
}

/// Fails unless `more` vertices can follow the `listed` ones within
/// [`MAX_LISTED_VERTICES`].
pub(crate) fn check_listed(listed: usize, more: usize) -> Result<(), Problem> {
    if more > MAX_LISTED_VERTICES.saturating_sub(listed) {
        Err(Problem::TooManyListedVertices)
    } else {
        Ok(())
    }
}

/// Fails with the file's own numbering if `p` has a NaN or infinite
/// coordinate.
pub(crate) fn check_finite(p: Vec3, element: &'static str, number: usize) -> Result<(), Problem> {
    if p.is_finite() {
        Ok(())
    } else {
        Err(Problem::NotFinite { element, number })
    }
}

/// A mesh whose vertices all have different positions.
#[derive(Debug)]
pub(crate) struct Welded {
    pub positions: Vec<Vec3>,
    pub triangles: Vec<[u32; 3]>,
    /// How many of the file's vertices were merged into an earlier one.
    pub merged: usize,
}

/// Merges vertices with exactly equal positions (bit for bit, with -0.0 equal
/// to 0.0), keeping the first of each; vertices no face uses stay.
///
/// Equal positions are found by sorting, not hashing: any fixed hash lets a
/// file list positions that all collide (they can be computed for the hash
/// this used before, and 40 000 of them took 1.4 s, 2 million an hour),
/// while a sort costs n log n whatever the file holds.
pub(crate) fn weld(raw: RawMesh) -> Result<Welded, Problem> {
    if raw.triangles.is_empty() {
        return Err(Problem::NoFaces);
    }
    // Each vertex as its key's bits above its index: sorted, equal
    // positions lie together, the first listed first.
    let mut order: Vec<u128> = raw
        .positions
        .iter()
        .enumerate()
        .map(|(i, &p)| Key::of(p).bits() << 32 | i as u128)
        .collect();
    match COMPARISONS.with(Cell::get) {
        Some(counter) => sort_counting(&mut order, counter),
        None => order.sort_unstable(),
    }
    // The first vertex at each vertex's position...
    let mut new_index = vec![0u32; raw.positions.len()];
    for run in order.chunk_by(|a, b| a >> 32 == b >> 32) {
        let first = run[0] as u32;
        for &v in run {
            new_index[v as u32 as usize] = first;
        }
    }
    drop(order);
    // ...becomes, in the order they are listed, the number of its position.
    let mut positions = Vec::with_capacity(raw.positions.len().min(MAX_VERTICES));
    for (v, &p) in raw.positions.iter().enumerate() {
        let first = new_index[v] as usize;
        if first == v {
            if positions.len() == MAX_VERTICES {
                return Err(Problem::TooManyVertices);
            }
            new_index[v] = positions.len() as u32;
            positions.push(p);
        } else {
            new_index[v] = new_index[first];
        }
    }
    // The readers check indices; this keeps a miss an error, not a panic.
    let vertices = raw.positions.len();
    let mut triangles = Vec::with_capacity(raw.triangles.len());
    for (t, tri) in raw.triangles.iter().enumerate() {
        let mut welded = [0; 3];
        for (w, &i) in welded.iter_mut().zip(tri) {
            *w = *new_index.get(i as usize).ok_or(Problem::IndexOutOfRange {
                face: t + 1,
                index: i.into(),
                vertices,
            })?;
        }
        triangles.push(welded);
    }
    Ok(Welded {
        merged: vertices - positions.len(),
        positions,
        triangles,
    })
}

thread_local! {
    /// Where this thread's welds add the comparisons they make, if anywhere.
    static COMPARISONS: Cell<Option<&'static AtomicUsize>> = const { Cell::new(None) };
}

/// Has every weld of an import on this thread add the comparisons of keys
/// it makes (its sort's and its pass over the sorted keys) to `counter` as
/// it goes; `None` stops counting. A deterministic measure of the work a
/// file costs: a test bounds it, watching from another thread, so that a
/// file that made welding quadratic fails there instead of taking hours.
pub fn count_weld_comparisons(counter: Option<&'static AtomicUsize>) {
    COMPARISONS.with(|c| c.set(counter));
}

/// Sorts `order` as `sort_unstable` does, adding the comparisons to
/// `counter` a thousand at a time (a watcher sees the count at most that
/// far behind, and the sort is barely slower).
fn sort_counting(order: &mut [u128], counter: &AtomicUsize) {
    let mut batch = 0;
    order.sort_unstable_by(|a, b| {
        batch += 1;
        if batch == 1000 {
            counter.fetch_add(batch, Ordering::Relaxed);
            batch = 0;
        }
        a.cmp(b)
    });
    // The pass over the runs of equal positions compares each key with
    // the one before.
    counter.fetch_add(batch + order.len().saturating_sub(1), Ordering::Relaxed);
}

/// A position's bit patterns, with -0.0 made 0.0 so the two weld.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Key([u32; 3]);

impl Key {
    fn of(p: Vec3) -> Self {
        Key(p.to_array().map(|c| if c == 0.0 { 0 } else { c.to_bits() }))
    }

    /// The three words in one number, x highest.
    fn bits(self) -> u128 {
        let [x, y, z] = self.0.map(u128::from);
        x << 64 | y << 32 | z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn raw(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> RawMesh {
        RawMesh {
            positions: positions.iter().map(|&p| Vec3::from_array(p)).collect(),
            triangles: triangles.to_vec(),
        }
    }

    #[test]
    fn merges_equal_positions_and_renumbers_triangles() {
        let square = raw(
            &[
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
            ],
            &[[0, 1, 2], [3, 4, 5]],
        );
        let w = weld(square).unwrap();
        assert_eq!(w.merged, 2);
        assert_eq!(w.positions.len(), 4);
        assert_eq!(w.triangles, vec![[0, 1, 2], [0, 2, 3]]);
    }

    #[test]
    fn negative_zero_welds_with_zero_but_nearby_values_do_not() {
        let w = weld(raw(
            &[[0.0, 1.0, 0.0], [-0.0, 1.0, -0.0], [1e-7, 1.0, 0.0]],
            &[[0, 1, 2]],
        ))
        .unwrap();
        assert_eq!(w.merged, 1);
        assert_eq!(w.triangles, vec![[0, 0, 1]]);
        assert_eq!(w.positions[1], Vec3::new(1e-7, 1.0, 0.0));
    }

    #[test]
    fn fans_polygons_and_refuses_no_faces() {
        let mut r = raw(&[[0.0; 3]; 5], &[]);
        r.push_polygon(&[0, 1, 2, 3, 4]).unwrap();
        assert_eq!(r.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
        assert_eq!(weld(raw(&[[0.0; 3]], &[])).unwrap_err(), Problem::NoFaces);
    }

    #[test]
    fn hashing_keeps_a_grid_apart() {
        let mut r = RawMesh::default();
        for i in 0..300 {
            for j in 0..300 {
                r.positions
                    .push(Vec3::new(i as f32 * 0.01, j as f32 * 0.01, 0.0));
            }
        }
        r.triangles.push([0, 1, 2]);
        assert_eq!(weld(r).unwrap().merged, 0);
    }
}
