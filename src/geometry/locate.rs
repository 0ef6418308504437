//! Which triangle of a 2D triangulation holds a point, and where in it:
//! for reading values stored per vertex of one mesh (a solve's) at the
//! vertices of another (the display's), or anywhere.
//!
//! A uniform grid over the triangles' bounding box lists, per cell, the
//! triangles whose boxes overlap it (about two triangles a cell); a point
//! tests only its cell's triangles, each by two dot products. Built in
//! O(T), a lookup costs a handful of triangles whatever the mesh size.

use super::polygon::{self, BarycentricFrame};
use glam::DVec2;

/// Where a point lies in a mesh: a triangle and barycentric coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Location {
    /// The triangle's index in the triangles given.
    pub triangle: u32,
    /// Weights of the triangle's three vertices, summing to 1.
    pub barycentric: [f64; 3],
}

/// Finds the triangle under a chart point: a uniform grid whose cells list
/// the triangles whose bounding box they overlap, about two triangles a
/// cell, so that a query tests a handful of triangles whatever the
/// order of the queries.
#[derive(Debug, Clone)]
pub struct Locator {
    origin: DVec2,
    inverse_cell: f64,
    nx: usize,
    ny: usize,
    cell_start: Vec<u32>,
    cell_triangles: Vec<u32>,
    /// The triangles kept (those with some area), in the order given.
    triangles: Vec<[u32; 3]>,
    /// Per triangle kept, so that barycentric coordinates cost two dot products.
    frames: Vec<BarycentricFrame>,
    /// Per triangle kept, its index among those given; empty when all are kept.
    ids: Vec<u32>,
}

/// How far outside a triangle (in barycentric units) a point may lie and
/// still be found in it: points on the boundary must not be lost to rounding.
const EDGE_TOLERANCE: f64 = 1e-9;

impl Locator {
    /// Indexes `triangles` over `points`. Triangles with an out-of-range
    /// index, a non-finite point or no area are left out.
    pub fn new(points: &[DVec2], triangles: &[[u32; 3]]) -> Self {
        let mut kept = Vec::with_capacity(triangles.len());
        let mut frames = Vec::with_capacity(triangles.len());
        // Written only once a triangle kept follows one left out: most
        // meshes keep all.
        let mut ids: Vec<u32> = Vec::new();
        for (k, t) in triangles.iter().enumerate() {
            let Some(frame) = triangle_frame(points, t) else {
                continue;
            };
            if kept.len() < k {
                if ids.is_empty() {
                    ids.extend(0..kept.len() as u32);
                }
                ids.push(k as u32);
            }
            kept.push(*t);
            frames.push(frame);
        }
        let corners = |t: &[u32; 3]| t.map(|i| points[i as usize]);
        let (lo, hi) = polygon::bounds(kept.iter().flat_map(corners));
        let (lo, hi) = if kept.is_empty() {
            (DVec2::ZERO, DVec2::ONE)
        } else {
            (lo, hi)
        };
        let extent = (hi - lo).max(DVec2::splat(1e-300));
        // Two triangles' area a cell: a triangle's box then overlaps about
        // four cells, not six (the fill's scattered writes are most of the
        // build), and a lookup still tests only a few triangles.
        let cell = (2.0 * extent.x * extent.y / kept.len().max(1) as f64)
            .sqrt()
            .max(1e-300);
        let nx = ((extent.x / cell).ceil() as usize).clamp(1, 1 << 14);
        let ny = ((extent.y / cell).ceil() as usize).clamp(1, 1 << 14);
        let inverse_cell = 1.0 / (extent.x / nx as f64).max(extent.y / ny as f64);
        let mut locator = Self {
            origin: lo,
            inverse_cell,
            nx,
            ny,
            cell_start: Vec::new(),
            cell_triangles: Vec::new(),
            triangles: kept,
            frames,
            ids,
        };
        locator.fill_cells(points);
        locator
    }

    /// Counting sort of the triangles into the cells their bounding boxes cover.
    fn fill_cells(&mut self, points: &[DVec2]) {
        let spans: Vec<[usize; 4]> = self
            .triangles
            .iter()
            .map(|t| {
                let p = t.map(|i| points[i as usize]);
                let (lo, hi) = (p[0].min(p[1]).min(p[2]), p[0].max(p[1]).max(p[2]));
                let (x0, y0) = self.cell_of(lo);
                let (x1, y1) = self.cell_of(hi);
                [x0, y0, x1, y1]
            })
            .collect();
        let mut count = vec![0u32; self.nx * self.ny + 1];
        for s in &spans {
            for y in s[1]..s[3] + 1 {
                let row = y * self.nx + 1;
                for c in &mut count[row + s[0]..row + s[2] + 1] {
                    *c += 1;
                }
            }
        }
        for i in 1..count.len() {
            count[i] += count[i - 1];
        }
        let mut fill = count.clone();
        self.cell_triangles = vec![0; count[self.nx * self.ny] as usize];
        for (t, s) in spans.iter().enumerate() {
            for y in s[1]..s[3] + 1 {
                let row = y * self.nx;
                for slot in &mut fill[row + s[0]..row + s[2] + 1] {
                    self.cell_triangles[*slot as usize] = t as u32;
                    *slot += 1;
                }
            }
        }
        self.cell_start = count;
    }

    fn cell_of(&self, p: DVec2) -> (usize, usize) {
        let c = (p - self.origin) * self.inverse_cell;
        (
            (c.x.max(0.0) as usize).min(self.nx - 1),
            (c.y.max(0.0) as usize).min(self.ny - 1),
        )
    }

    /// The triangle holding `p` and its barycentric coordinates; None
    /// outside the mesh (points on its boundary are inside, within
    /// rounding).
    pub fn locate(&self, p: DVec2) -> Option<Location> {
        let (k, barycentric) = self.locate_kept(p)?;
        let triangle = if self.ids.is_empty() {
            k as u32
        } else {
            self.ids[k]
        };
        Some(Location {
            triangle,
            barycentric,
        })
    }

    /// [`Locator::locate`] by the triangle's place among those kept.
    fn locate_kept(&self, p: DVec2) -> Option<(usize, [f64; 3])> {
        if !p.is_finite() {
            return None;
        }
        let c = (p - self.origin) * self.inverse_cell;
        if c.x < -EDGE_TOLERANCE
            || c.y < -EDGE_TOLERANCE
            || c.x > self.nx as f64 + EDGE_TOLERANCE
            || c.y > self.ny as f64 + EDGE_TOLERANCE
        {
            return None;
        }
        let (x, y) = self.cell_of(p);
        let cell = y * self.nx + x;
        let range = self.cell_start[cell] as usize..self.cell_start[cell + 1] as usize;
        let mut best: Option<(f64, usize, [f64; 3])> = None;
        for &t in &self.cell_triangles[range] {
            let t = t as usize;
            let bary = self.frames[t].at(p).to_array();
            let worst = bary[0].min(bary[1]).min(bary[2]);
            if worst >= 0.0 {
                return Some((t, bary));
            }
            if best.is_none_or(|(w, _, _)| worst > w) {
                best = Some((worst, t, bary));
            }
        }
        best.filter(|&(w, _, _)| w >= -EDGE_TOLERANCE)
            .map(|(_, t, bary)| (t, bary))
    }

    /// The linear interpolation of per-vertex `values` at `p`; None outside
    /// the mesh or when `values` is shorter than the mesh's vertex count.
    pub fn interpolate(&self, values: &[f64], p: DVec2) -> Option<f64> {
        let (k, bary) = self.locate_kept(p)?;
        blend(&self.triangles[k], bary, values)
    }

    /// Any per-vertex value (a vector, a chart point) interpolated at `p`;
    /// None outside the mesh or when `values` is too short.
    pub fn interpolate_with<T>(&self, values: &[T], p: DVec2) -> Option<T>
    where
        T: Copy + std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T>,
    {
        let (k, w) = self.locate_kept(p)?;
        let [a, b, c] = self.triangles[k];
        Some(
            *values.get(a as usize)? * w[0]
                + *values.get(b as usize)? * w[1]
                + *values.get(c as usize)? * w[2],
        )
    }

    /// [`Locator::interpolate`] at every point, `outside` where it gives None
    /// (0 for a clamped plate's deflection).
    pub fn interpolate_all(&self, values: &[f64], points: &[DVec2], outside: f64) -> Vec<f64> {
        points
            .iter()
            .map(|&p| self.interpolate(values, p).unwrap_or(outside))
            .collect()
    }

    /// The vertex indices of triangle `triangle` of a [`Location`] (None
    /// for a triangle left out).
    pub fn triangle(&self, triangle: u32) -> Option<[u32; 3]> {
        if self.ids.is_empty() {
            return self.triangles.get(triangle as usize).copied();
        }
        let k = self.ids.binary_search(&triangle).ok()?;
        Some(self.triangles[k])
    }
}

/// The linear interpolation of per-vertex `values` at `p` by testing every
/// triangle: O(T) and no index built, for one point of a mesh that is read
/// once (a [`Locator`] pays for itself from a few dozen points on). The
/// same answer as [`Locator::interpolate`], within rounding.
pub fn interpolate_once(
    points: &[DVec2],
    triangles: &[[u32; 3]],
    values: &[f64],
    p: DVec2,
) -> Option<f64> {
    let location = locate_once(points, triangles, p)?;
    blend(
        &triangles[location.triangle as usize],
        location.barycentric,
        values,
    )
}

/// The triangle of `triangles` holding `p` (an index into `triangles`) and
/// its barycentric coordinates, by testing every triangle: [`Locator::locate`]
/// for one point, without building the index. On a shared edge, within
/// rounding, the triangle that holds it best; None outside the mesh.
pub fn locate_once(points: &[DVec2], triangles: &[[u32; 3]], p: DVec2) -> Option<Location> {
    if !p.is_finite() {
        return None;
    }
    let mut best: Option<(f64, Location)> = None;
    for (k, t) in triangles.iter().enumerate() {
        let Some(frame) = triangle_frame(points, t) else {
            continue;
        };
        let bary = frame.at(p).to_array();
        let worst = bary[0].min(bary[1]).min(bary[2]);
        if best.is_none_or(|(w, _)| worst > w) {
            let location = Location {
                triangle: k as u32,
                barycentric: bary,
            };
            best = Some((worst, location));
            if worst >= 0.0 {
                break;
            }
        }
    }
    best.filter(|&(w, _)| w >= -EDGE_TOLERANCE).map(|(_, l)| l)
}

/// Σ bary_k values[triangle_k]; None when `values` is too short.
fn blend(triangle: &[u32; 3], bary: [f64; 3], values: &[f64]) -> Option<f64> {
    let mut sum = 0.0;
    for (k, &v) in triangle.iter().enumerate() {
        sum += bary[k] * values.get(v as usize)?;
    }
    Some(sum)
}

/// The barycentric frame of a triangle with valid indices, finite points
/// and some area.
fn triangle_frame(points: &[DVec2], t: &[u32; 3]) -> Option<BarycentricFrame> {
    BarycentricFrame::new([
        *points.get(t[0] as usize)?,
        *points.get(t[1] as usize)?,
        *points.get(t[2] as usize)?,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A regular grid of n × n cells over [0, 1]², two triangles per cell.
    fn square(n: usize) -> (Vec<DVec2>, Locator) {
        let (points, triangles) = grid(n);
        let locator = Locator::new(&points, &triangles);
        (points, locator)
    }

    /// The points and triangles of [`square`].
    fn grid(n: usize) -> (Vec<DVec2>, Vec<[u32; 3]>) {
        let mut points = Vec::new();
        for j in 0..=n {
            for i in 0..=n {
                points.push(DVec2::new(i as f64, j as f64) / n as f64);
            }
        }
        let at = |i: usize, j: usize| (j * (n + 1) + i) as u32;
        let mut triangles = Vec::new();
        for j in 0..n {
            for i in 0..n {
                triangles.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
                triangles.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
            }
        }
        (points, triangles)
    }

    #[test]
    fn linear_values_are_reproduced_and_outside_is_none() {
        let (points, grid) = square(17);
        let values: Vec<f64> = points.iter().map(|p| 2.0 * p.x - 3.0 * p.y + 1.0).collect();
        for p in [
            DVec2::new(0.31, 0.77),
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.5),
            DVec2::new(0.5, 1.0),
        ] {
            let v = grid.interpolate(&values, p).unwrap();
            assert!(
                (v - (2.0 * p.x - 3.0 * p.y + 1.0)).abs() < 1e-12,
                "{p}: {v}"
            );
        }
        for p in [DVec2::new(-0.1, 0.5), DVec2::new(0.5, 1.2), DVec2::NAN] {
            assert_eq!(grid.locate(p), None);
        }
    }

    #[test]
    fn an_empty_or_broken_triangulation_holds_nothing() {
        let empty = Locator::new(&[], &[]);
        assert_eq!(empty.locate(DVec2::ZERO), None);
        let broken = Locator::new(&[DVec2::ZERO], &[[0, 1, 2]]);
        assert_eq!(broken.locate(DVec2::ZERO), None);
    }

    #[test]
    fn triangles_left_out_keep_the_others_indices() {
        let points = [
            DVec2::ZERO,
            DVec2::X,
            DVec2::Y,
            DVec2::ONE,
            DVec2::new(2.0, 0.0),
        ];
        // Triangle 0 has no area and 2 names a vertex that does not exist.
        let triangles = [[0, 1, 4], [0, 1, 2], [1, 3, 9], [1, 3, 2]];
        let locator = Locator::new(&points, &triangles);
        let p = DVec2::new(0.75, 0.5);
        let found = locator.locate(p).unwrap();
        assert_eq!(found.triangle, 3);
        assert_eq!(locator.triangle(3), Some([1, 3, 2]));
        assert_eq!(locator.triangle(2), None);
        assert_eq!(locate_once(&points, &triangles, p), Some(found));
        let near_origin = locator.locate(DVec2::new(0.25, 0.25)).unwrap();
        assert_eq!(near_origin.triangle, 1);
        assert_eq!(near_origin.barycentric, [0.5, 0.25, 0.25]);
    }

    #[test]
    fn reading_one_point_without_an_index_agrees_with_the_locator() {
        let (points, triangles) = grid(13);
        let locator = Locator::new(&points, &triangles);
        let values: Vec<f64> = points
            .iter()
            .map(|p| (3.0 * p.x).sin() * p.y * p.y)
            .collect();
        for k in 0..200 {
            // Inside, on edges and vertices (k / 13), and outside.
            let p = DVec2::new((k % 17) as f64 / 13.0 - 0.1, (k / 17) as f64 / 10.0 - 0.05);
            let once = interpolate_once(&points, &triangles, &values, p);
            let indexed = locator.interpolate(&values, p);
            match (once, indexed) {
                (Some(a), Some(b)) => assert!((a - b).abs() < 1e-12, "{p}: {a} vs {b}"),
                (a, b) => assert_eq!(a.is_some(), b.is_some(), "{p}: {a:?} vs {b:?}"),
            }
        }
        assert_eq!(
            interpolate_once(&points, &triangles, &values, DVec2::NAN),
            None
        );
        assert_eq!(interpolate_once(&[], &[], &[], DVec2::ZERO), None);
    }
}
