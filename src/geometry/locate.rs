//! Which triangle of a 2D triangulation holds a point, and where in it:
//! for reading values stored per vertex of one mesh (a solve's) at the
//! vertices of another (the display's), or anywhere.
//!
//! A uniform grid over the triangles' bounding box lists, per cell, the
//! triangles whose boxes overlap it (about two triangles a cell); a point
//! tests only its cell's triangles, each by two dot products. Built in
//! O(T), a lookup costs a handful of triangles whatever the mesh size.

use glam::DVec2;

/// Where a point lies in a mesh: a triangle and barycentric coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Location {
    /// The triangle's index.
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
    triangles: Vec<[u32; 3]>,
    /// Per triangle: its first vertex and the inverse of its edge matrix,
    /// so that barycentric coordinates cost two dot products.
    affine: Vec<[f64; 6]>,
}

/// How far outside a triangle (in barycentric units) a point may lie and
/// still be found in it: points on the boundary must not be lost to rounding.
const EDGE_TOLERANCE: f64 = 1e-9;

impl Locator {
    /// Indexes `triangles` over `points`. Triangles with an out-of-range
    /// index, a non-finite point or no area are left out.
    pub fn new(points: &[DVec2], triangles: &[[u32; 3]]) -> Self {
        let mut kept = Vec::with_capacity(triangles.len());
        let mut affine = Vec::with_capacity(triangles.len());
        for t in triangles {
            if let Some(a) = triangle_affine(points, t) {
                kept.push(*t);
                affine.push(a);
            }
        }
        let corners = |t: &[u32; 3]| t.map(|i| points[i as usize]);
        let (lo, hi) = kept.iter().flat_map(corners).fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(p), hi.max(p)),
        );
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
            affine,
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
        let mut best: Option<(f64, Location)> = None;
        for &t in &self.cell_triangles[range] {
            let bary = barycentric(&self.affine[t as usize], p);
            let worst = bary[0].min(bary[1]).min(bary[2]);
            if worst >= 0.0 {
                return Some(Location {
                    triangle: t,
                    barycentric: bary,
                });
            }
            if best.is_none_or(|(w, _)| worst > w) {
                best = Some((
                    worst,
                    Location {
                        triangle: t,
                        barycentric: bary,
                    },
                ));
            }
        }
        best.filter(|&(w, _)| w >= -EDGE_TOLERANCE).map(|(_, l)| l)
    }

    /// The linear interpolation of per-vertex `values` at `p`; None outside
    /// the mesh or when `values` is shorter than the mesh's vertex count.
    pub fn interpolate(&self, values: &[f64], p: DVec2) -> Option<f64> {
        let location = self.locate(p)?;
        blend(
            &self.triangles[location.triangle as usize],
            location.barycentric,
            values,
        )
    }

    /// Any per-vertex value (a vector, a chart point) interpolated at `p`;
    /// None outside the mesh or when `values` is too short.
    pub fn interpolate_with<T>(&self, values: &[T], p: DVec2) -> Option<T>
    where
        T: Copy + std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T>,
    {
        let location = self.locate(p)?;
        let [a, b, c] = self.triangles[location.triangle as usize];
        let w = location.barycentric;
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

    /// The vertex indices of triangle `triangle` of a [`Location`].
    pub fn triangle(&self, triangle: u32) -> Option<[u32; 3]> {
        self.triangles.get(triangle as usize).copied()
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
    if !p.is_finite() {
        return None;
    }
    let mut best: Option<(f64, usize, [f64; 3])> = None;
    for (k, t) in triangles.iter().enumerate() {
        let Some(a) = triangle_affine(points, t) else {
            continue;
        };
        let bary = barycentric(&a, p);
        let worst = bary[0].min(bary[1]).min(bary[2]);
        if best.is_none_or(|(w, _, _)| worst > w) {
            best = Some((worst, k, bary));
            if worst >= 0.0 {
                break;
            }
        }
    }
    let (worst, k, bary) = best?;
    if worst < -EDGE_TOLERANCE {
        return None;
    }
    blend(&triangles[k], bary, values)
}

/// The barycentric coordinates of `p` in the triangle of `affine` (see
/// [`triangle_affine`]): two dot products.
fn barycentric(affine: &[f64; 6], p: DVec2) -> [f64; 3] {
    let a = affine;
    let d = p - DVec2::new(a[0], a[1]);
    let l1 = a[2] * d.x + a[3] * d.y;
    let l2 = a[4] * d.x + a[5] * d.y;
    [1.0 - l1 - l2, l1, l2]
}

/// Σ bary_k values[triangle_k]; None when `values` is too short.
fn blend(triangle: &[u32; 3], bary: [f64; 3], values: &[f64]) -> Option<f64> {
    let mut sum = 0.0;
    for (k, &v) in triangle.iter().enumerate() {
        sum += bary[k] * values.get(v as usize)?;
    }
    Some(sum)
}

/// [x0, y0, and the rows of the inverse of [p1 − p0, p2 − p0]] for a
/// triangle with valid indices, finite points and some area.
fn triangle_affine(points: &[DVec2], t: &[u32; 3]) -> Option<[f64; 6]> {
    let p = [
        *points.get(t[0] as usize)?,
        *points.get(t[1] as usize)?,
        *points.get(t[2] as usize)?,
    ];
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let det = e1.perp_dot(e2);
    let scale = e1.length_squared().max(e2.length_squared());
    if !(det.is_finite() && p[0].is_finite() && det.abs() > 1e-14 * scale) {
        return None;
    }
    // [l1, l2] = inverse([e1 e2]) (p − p0).
    Some([
        p[0].x,
        p[0].y,
        e2.y / det,
        -e2.x / det,
        -e1.y / det,
        e1.x / det,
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
