//! A conforming triangulation of a region drawn in a chart, for the exact
//! plate solver; lifting it onto a surface; and a point locator that carries
//! per-vertex values to another mesh's vertices.
//!
//! The boundary (a simple polygon, either orientation, convex or not) is
//! resampled by arc length at a target spacing `h`, its corners kept; the
//! inside is filled with an equilateral lattice of the same spacing, centred
//! on the polygon's area centroid (so that a region symmetric about lines
//! through its centroid gets a symmetric point set), less the points closer
//! than `h / 2` to the boundary; spade's constrained Delaunay triangulation
//! joins them, and may optionally refine it to a minimum angle.
//!
//! May use glam and spade; not wgpu, web or scene.

pub use super::locate::{Location, Locator};
pub use super::polygon::area_centroid;
use super::polygon::{bounds, edges, perimeter, signed_area, turning_angle, without_repeats};
use glam::{DVec2, DVec3};
use spade::handles::FixedVertexHandle;
use spade::{
    AngleLimit, ConstrainedDelaunayTriangulation, Point2, RefinementParameters, Triangulation,
};
use std::collections::{HashMap, HashSet};

/// Why a polygon cannot be triangulated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TriangulateError {
    /// Fewer than three distinct points.
    #[error("the boundary needs at least 3 distinct points; it has {0}")]
    TooFewPoints(usize),
    /// A coordinate is NaN or infinite.
    #[error("boundary point {index} is not a finite point ({point})")]
    NotFinite {
        /// Its index in the polygon as given.
        index: usize,
        /// The point.
        point: DVec2,
    },
    /// Two edges of the polygon cross or overlap.
    #[error(
        "the boundary crosses itself: the edge from point {first} meets the edge from point {second}"
    )]
    SelfCrossing {
        /// The first edge, by its starting point (after duplicates are removed).
        first: usize,
        /// The second edge, likewise.
        second: usize,
    },
    /// The points are (nearly) collinear.
    #[error("the boundary encloses no area: its points are collinear")]
    Degenerate,
    /// The spacing is not a positive finite number.
    #[error("the mesh spacing {0} must be a positive finite number")]
    BadSpacing(f64),
    /// The spacing asks for more vertices than a mesh may have.
    #[error(
        "spacing {spacing} would make about {estimate} vertices, more than the limit of {limit}"
    )]
    TooManyVertices {
        /// The spacing asked for.
        spacing: f64,
        /// About how many vertices it would make.
        estimate: f64,
        /// The limit, [`MAX_VERTICES`].
        limit: usize,
    },
    /// Resampling at this spacing makes the boundary touch itself.
    #[error(
        "the region is too narrow for a mesh spacing of {0}: parts of its boundary come \
         closer than that; ask for more vertices"
    )]
    TooNarrow(f64),
    /// spade refused the input (it should not, once the checks above pass).
    #[error("the triangulation failed: {0}")]
    Triangulation(String),
}

/// The most vertices a chart mesh may have: beyond this the solve would not
/// fit in a browser's memory anyway.
pub const MAX_VERTICES: usize = 20_000_000;

/// How a chart polygon is meshed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshOptions {
    /// Target edge length h, in chart units.
    pub spacing: f64,
    /// A polygon vertex whose direction turns by more than this many degrees
    /// is a corner and is kept as a mesh vertex; the others may be dropped by
    /// the resampling (a finely sampled curve has none).
    pub corner_angle_deg: f64,
    /// Lattice points closer than this many h to the boundary are dropped,
    /// so that no sliver forms between the boundary and the lattice.
    pub margin: f64,
    /// When set, spade's Delaunay refinement adds points until no angle is
    /// below this many degrees (it may split boundary edges). Off by
    /// default: the lattice meshes' smallest angles are about 23–30°, and
    /// refining them to 30° (under 1 % more points) was measured to change
    /// the solver's error by under 1e-5 relative.
    pub refine_min_angle_deg: Option<f64>,
}

impl MeshOptions {
    /// The defaults at spacing `spacing`: corners above 10°, margin h / 2,
    /// no refinement.
    pub fn with_spacing(spacing: f64) -> Self {
        Self {
            spacing,
            corner_angle_deg: 10.0,
            margin: 0.5,
            refine_min_angle_deg: None,
        }
    }
}

/// A triangulated chart region.
#[derive(Debug, Clone, PartialEq)]
pub struct ChartMesh {
    /// The vertices: the resampled boundary (in loop order), the lattice
    /// inside, then any points the optional refinement added.
    pub points: Vec<DVec2>,
    /// Counter-clockwise triangles, indices into `points`.
    pub triangles: Vec<[u32; 3]>,
    /// The boundary loop, in the polygon's own order (either orientation),
    /// starting at the vertex of the polygon's first point.
    pub boundary: Vec<u32>,
    /// The spacing h it was built with.
    pub spacing: f64,
}

impl ChartMesh {
    /// Meshes `polygon` with edges of about `spacing` and the default options.
    pub fn new(polygon: &[DVec2], spacing: f64) -> Result<Self, TriangulateError> {
        Self::with_options(polygon, &MeshOptions::with_spacing(spacing))
    }

    /// Meshes `polygon` with about `target` vertices (boundary included),
    /// spacing chosen by [`spacing_for_vertices`].
    pub fn with_vertices(polygon: &[DVec2], target: usize) -> Result<Self, TriangulateError> {
        let spacing = spacing_for_vertices(polygon, target)?;
        Self::new(polygon, spacing)
    }

    /// Meshes `polygon` as `options` say.
    pub fn with_options(
        polygon: &[DVec2],
        options: &MeshOptions,
    ) -> Result<Self, TriangulateError> {
        let h = options.spacing;
        if !(h.is_finite() && h > 0.0) {
            return Err(TriangulateError::BadSpacing(h));
        }
        let polygon = clean_polygon(polygon)?;
        // The lattice is laid over the bounding box: a thin diagonal region
        // must not make it huge either.
        let (lo, hi) = bounds(&polygon);
        let lattice = (hi - lo).x * (hi - lo).y / (LATTICE_CELL * h * h);
        let estimate = estimate_vertices(&polygon, h).max(lattice / 16.0);
        if estimate > MAX_VERTICES as f64 {
            return Err(TriangulateError::TooManyVertices {
                spacing: h,
                estimate,
                limit: MAX_VERTICES,
            });
        }
        let boundary = resample(&polygon, h, options.corner_angle_deg);
        if check_simple(&boundary).is_err() {
            return Err(TriangulateError::TooNarrow(h));
        }
        let interior = lattice_inside(&boundary, h, options.margin * h);
        triangulate(&boundary, interior, options, signed_area(&polygon) > 0.0)
    }

    /// The mesh's vertices mapped onto a surface by its chart `surface`
    /// (for example `|st| parametrization.point(st)`).
    pub fn lift(&self, surface: impl Fn(DVec2) -> DVec3) -> Vec<DVec3> {
        self.points.iter().map(|&p| surface(p)).collect()
    }

    /// True for each vertex on the boundary loop.
    pub fn boundary_mask(&self) -> Vec<bool> {
        let mut mask = vec![false; self.points.len()];
        for &b in &self.boundary {
            mask[b as usize] = true;
        }
        mask
    }

    /// A locator of chart points in this mesh's triangles.
    pub fn locator(&self) -> Locator {
        Locator::new(&self.points, &self.triangles)
    }
}

/// The spacing h that gives about `target` vertices in `polygon`: the
/// lattice's `A / (h² √3/2)` inside, less the margin's band, plus `P / h` on
/// the boundary (A the area, P the perimeter).
pub fn spacing_for_vertices(polygon: &[DVec2], target: usize) -> Result<f64, TriangulateError> {
    let polygon = clean_polygon(polygon)?;
    let (area, perimeter) = (signed_area(&polygon).abs(), perimeter(&polygon));
    let target = target.max(polygon.len()) as f64;
    // target = a u² + b u in u = 1/h; the margin (h/2) removes a band of
    // P h / 2 from the lattice's area.
    let a = area / LATTICE_CELL;
    let b = perimeter * (1.0 - 0.5 / LATTICE_CELL);
    let u = (-b + (b * b + 4.0 * a * target).sqrt()) / (2.0 * a);
    Ok(1.0 / u)
}

/// Area per lattice point in units of h²: √3 / 2.
const LATTICE_CELL: f64 = 0.866_025_403_784_438_6;

fn estimate_vertices(polygon: &[DVec2], h: f64) -> f64 {
    signed_area(polygon).abs() / (LATTICE_CELL * h * h) + perimeter(polygon) / h
}

/// Checks for finite points, drops repeated consecutive points (a closing
/// copy of the first point included), and checks that the polygon is simple
/// and encloses some area.
fn clean_polygon(polygon: &[DVec2]) -> Result<Vec<DVec2>, TriangulateError> {
    if let Some((index, &point)) = polygon.iter().enumerate().find(|(_, p)| !p.is_finite()) {
        return Err(TriangulateError::NotFinite { index, point });
    }
    let clean = without_repeats(polygon, 0.0);
    if clean.len() < 3 {
        return Err(TriangulateError::TooFewPoints(clean.len()));
    }
    // A crossing is the more useful message (a bowtie also has no area).
    check_simple(&clean)
        .map_err(|(first, second)| TriangulateError::SelfCrossing { first, second })?;
    let (lo, hi) = bounds(&clean);
    let extent = (hi - lo).max_element();
    if signed_area(&clean).abs() <= 1e-12 * extent * extent {
        return Err(TriangulateError::Degenerate);
    }
    Ok(clean)
}

/// Ok when no two edges of the closed polygon meet except consecutive ones
/// at their shared point; else the two edges' starting indices.
///
/// Edges are bucketed on a uniform grid so that only nearby pairs are
/// tested: the boundary of a fine mesh has thousands of edges.
fn check_simple(polygon: &[DVec2]) -> Result<(), (usize, usize)> {
    let n = polygon.len();
    let (lo, hi) = bounds(polygon);
    let cells_per_side = ((n as f64).sqrt().ceil() as usize).clamp(1, 1024);
    let cell = ((hi - lo) / cells_per_side as f64).max(DVec2::splat(f64::MIN_POSITIVE));
    let cell_of = |p: DVec2| {
        let c = ((p - lo) / cell).floor();
        (
            (c.x.max(0.0) as usize).min(cells_per_side - 1),
            (c.y.max(0.0) as usize).min(cells_per_side - 1),
        )
    };
    let mut buckets: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        let (c0, c1) = (cell_of(a.min(b)), cell_of(a.max(b)));
        for cx in c0.0..=c1.0 {
            for cy in c0.1..=c1.1 {
                let bucket = buckets.entry((cx, cy)).or_default();
                for &j in bucket.iter() {
                    if edges_meet(polygon, i, j) {
                        return Err((j.min(i), j.max(i)));
                    }
                }
                bucket.push(i);
            }
        }
    }
    Ok(())
}

/// Whether edges i and j (i ≠ j) meet where they should not.
fn edges_meet(polygon: &[DVec2], i: usize, j: usize) -> bool {
    let n = polygon.len();
    let (a, b) = (polygon[i], polygon[(i + 1) % n]);
    let (c, d) = (polygon[j], polygon[(j + 1) % n]);
    if (i + 1) % n == j || (j + 1) % n == i {
        // Consecutive edges share a point; they may only fold back onto
        // each other (a spike), which is a crossing.
        let (shared, p, q) = if (i + 1) % n == j {
            (b, a, d)
        } else {
            (a, b, c)
        };
        let (u, v) = (p - shared, q - shared);
        return u.perp_dot(v) == 0.0 && u.dot(v) > 0.0;
    }
    segments_meet(a, b, c, d)
}

/// Whether the closed segments ab and cd have a point in common.
fn segments_meet(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let orient = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |p: DVec2, q: DVec2, r: DVec2| {
        r.x >= p.x.min(q.x) && r.x <= p.x.max(q.x) && r.y >= p.y.min(q.y) && r.y <= p.y.max(q.y)
    };
    (d1 == 0.0 && on(c, d, a))
        || (d2 == 0.0 && on(c, d, b))
        || (d3 == 0.0 && on(a, b, c))
        || (d4 == 0.0 && on(a, b, d))
}

/// The boundary at spacing about h: the corners (and the first point) kept,
/// each stretch between two of them cut into equal arc-length pieces.
fn resample(polygon: &[DVec2], h: f64, corner_angle_deg: f64) -> Vec<DVec2> {
    let n = polygon.len();
    let threshold = corner_angle_deg.to_radians();
    let corners: Vec<usize> = (0..n)
        .filter(|&i| i == 0 || turning_angle(polygon, i).abs() > threshold)
        .collect();
    let mut out = Vec::new();
    for (k, &start) in corners.iter().enumerate() {
        let end = corners.get(k + 1).copied().unwrap_or(n);
        let stretch: Vec<DVec2> = (start..=end).map(|i| polygon[i % n]).collect();
        resample_stretch(&stretch, h, &mut out);
    }
    out
}

/// Appends the points of an open polyline at equal arc length, its first
/// point included and its last left for the next stretch.
fn resample_stretch(stretch: &[DVec2], h: f64, out: &mut Vec<DVec2>) {
    let lengths: Vec<f64> = stretch.windows(2).map(|w| w[0].distance(w[1])).collect();
    let total: f64 = lengths.iter().sum();
    let pieces = (total / h).round().max(1.0) as usize;
    let step = total / pieces as f64;
    out.push(stretch[0]);
    let (mut segment, mut walked) = (0, 0.0);
    for k in 1..pieces {
        let s = k as f64 * step;
        while segment + 1 < lengths.len() && walked + lengths[segment] < s {
            walked += lengths[segment];
            segment += 1;
        }
        let t = ((s - walked) / lengths[segment]).clamp(0.0, 1.0);
        out.push(stretch[segment].lerp(stretch[segment + 1], t));
    }
}

/// The equilateral lattice of spacing h centred on the polygon's centroid,
/// clipped to the inside less a band of width `margin` along the boundary.
fn lattice_inside(boundary: &[DVec2], h: f64, margin: f64) -> Vec<DVec2> {
    let lattice = Lattice::covering(boundary, h);
    let mut inside = vec![false; lattice.rows * lattice.cols];
    let mut crossings = Vec::new();
    for row in 0..lattice.rows {
        let y = lattice.y(row);
        crossings.clear();
        // Half-open in y so that a vertex on the scan line counts once.
        for (a, b) in edges(boundary) {
            if (a.y > y) != (b.y > y) {
                crossings.push(a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x));
            }
        }
        crossings.sort_by(f64::total_cmp);
        for span in crossings.chunks_exact(2) {
            for col in lattice.cols_between(row, span[0], span[1]) {
                inside[row * lattice.cols + col] = true;
            }
        }
    }
    for (a, b) in edges(boundary) {
        let (lo, hi) = (a.min(b) - margin, a.max(b) + margin);
        for row in lattice.rows_between(lo.y, hi.y) {
            for col in lattice.cols_between(row, lo.x, hi.x) {
                if distance_to_segment(lattice.point(row, col), a, b) < margin {
                    inside[row * lattice.cols + col] = false;
                }
            }
        }
    }
    (0..lattice.rows)
        .flat_map(|row| (0..lattice.cols).map(move |col| (row, col)))
        .filter(|&(row, col)| inside[row * lattice.cols + col])
        .map(|(row, col)| lattice.point(row, col))
        .collect()
}

/// Rows `y = c.y + (row − row0) h √3/2`, points `x = c.x + (col − col0 + ½
/// [row odd]) h`: symmetric about the horizontal and vertical lines through
/// the centre c.
struct Lattice {
    centre: DVec2,
    h: f64,
    dy: f64,
    row0: i64,
    col0: i64,
    rows: usize,
    cols: usize,
}

impl Lattice {
    fn covering(boundary: &[DVec2], h: f64) -> Self {
        let centre = area_centroid(boundary);
        let (lo, hi) = bounds(boundary);
        let dy = h * LATTICE_CELL;
        let reach = (hi - centre).max(centre - lo);
        let row0 = (reach.y / dy).ceil() as i64 + 1;
        let col0 = (reach.x / h).ceil() as i64 + 1;
        Self {
            centre,
            h,
            dy,
            row0,
            col0,
            rows: (2 * row0 + 1) as usize,
            cols: (2 * col0 + 1) as usize,
        }
    }

    fn y(&self, row: usize) -> f64 {
        self.centre.y + (row as i64 - self.row0) as f64 * self.dy
    }

    /// The half-column shift of odd rows (odd counted from the centre row,
    /// so that the shift is the same for rows mirrored about it).
    fn shift(&self, row: usize) -> f64 {
        if (row as i64 - self.row0).rem_euclid(2) == 1 {
            0.5
        } else {
            0.0
        }
    }

    fn point(&self, row: usize, col: usize) -> DVec2 {
        let x = self.centre.x + ((col as i64 - self.col0) as f64 + self.shift(row)) * self.h;
        DVec2::new(x, self.y(row))
    }

    /// The columns of `row` with x0 ≤ x ≤ x1.
    fn cols_between(&self, row: usize, x0: f64, x1: f64) -> std::ops::Range<usize> {
        let to_col = |x: f64| (x - self.centre.x) / self.h - self.shift(row) + self.col0 as f64;
        let first = to_col(x0).ceil().max(0.0) as usize;
        let last = (to_col(x1).floor() + 1.0).clamp(0.0, self.cols as f64) as usize;
        first.min(last)..last
    }

    /// The rows with y0 ≤ y ≤ y1.
    fn rows_between(&self, y0: f64, y1: f64) -> std::ops::Range<usize> {
        let to_row = |y: f64| (y - self.centre.y) / self.dy + self.row0 as f64;
        let first = to_row(y0).ceil().max(0.0) as usize;
        let last = (to_row(y1).floor() + 1.0).clamp(0.0, self.rows as f64) as usize;
        first.min(last)..last
    }
}

fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
    p.distance(a + t * ab)
}

/// The constrained Delaunay triangulation of the boundary loop and the
/// interior points, optionally refined, with the outside faces removed.
fn triangulate(
    boundary: &[DVec2],
    interior: Vec<DVec2>,
    options: &MeshOptions,
    counter_clockwise: bool,
) -> Result<ChartMesh, TriangulateError> {
    let nb = boundary.len();
    let vertices: Vec<Point2<f64>> = boundary
        .iter()
        .chain(&interior)
        .map(|p| Point2::new(p.x, p.y))
        .collect();
    let count = vertices.len();
    let constraints: Vec<[usize; 2]> = (0..nb).map(|i| [i, (i + 1) % nb]).collect();
    let mut conflicts = 0;
    let mut cdt = ConstrainedDelaunayTriangulation::<Point2<f64>>::try_bulk_load_cdt(
        vertices,
        constraints,
        |_| conflicts += 1,
    )
    .map_err(|e| TriangulateError::Triangulation(e.to_string()))?;
    if conflicts > 0 || cdt.num_vertices() != count {
        // Coincident or touching points: only a boundary closer to itself
        // than the spacing does that once the polygon is known to be simple.
        return Err(TriangulateError::TooNarrow(options.spacing));
    }
    if let Some(angle) = options.refine_min_angle_deg {
        let h = options.spacing;
        cdt.refine(
            RefinementParameters::new()
                .with_angle_limit(AngleLimit::from_deg(angle))
                .with_max_allowed_area(h * h)
                .with_max_additional_vertices(count.max(16))
                .exclude_outer_faces(true),
        );
    }
    let points: Vec<DVec2> = cdt
        .vertices()
        .map(|v| DVec2::new(v.position().x, v.position().y))
        .collect();
    let triangles = inside_triangles(&cdt);
    let boundary = boundary_loop(&triangles, points.len(), counter_clockwise)
        .ok_or_else(|| TriangulateError::Triangulation("the boundary is not one loop".into()))?;
    Ok(ChartMesh {
        points,
        triangles,
        boundary,
        spacing: options.spacing,
    })
}

/// The faces that cannot be reached from the outside without crossing a
/// constraint edge, as counter-clockwise index triples.
fn inside_triangles(cdt: &ConstrainedDelaunayTriangulation<Point2<f64>>) -> Vec<[u32; 3]> {
    let mut outside = vec![false; cdt.num_all_faces()];
    let mut stack = Vec::new();
    for face in cdt.inner_faces() {
        let touches_outer = face
            .adjacent_edges()
            .iter()
            .any(|e| e.rev().face().is_outer() && !cdt.is_constraint_edge(e.as_undirected().fix()));
        if touches_outer {
            outside[face.fix().index()] = true;
            stack.push(face.fix());
        }
    }
    while let Some(fixed) = stack.pop() {
        for edge in cdt.face(fixed).adjacent_edges() {
            if cdt.is_constraint_edge(edge.as_undirected().fix()) {
                continue;
            }
            if let Some(next) = edge.rev().face().as_inner()
                && !outside[next.fix().index()]
            {
                outside[next.fix().index()] = true;
                stack.push(next.fix());
            }
        }
    }
    let index = |v: FixedVertexHandle| v.index() as u32;
    cdt.inner_faces()
        .filter(|f| !outside[f.fix().index()])
        .map(|f| f.vertices().map(|v| index(v.fix())))
        .collect()
}

/// The boundary loop from the triangles' unpaired directed edges, walked in
/// the polygon's orientation from vertex 0 (the polygon's first point).
fn boundary_loop(triangles: &[[u32; 3]], n: usize, counter_clockwise: bool) -> Option<Vec<u32>> {
    let mut directed: HashSet<(u32, u32)> = HashSet::with_capacity(3 * triangles.len());
    for t in triangles {
        for k in 0..3 {
            directed.insert((t[k], t[(k + 1) % 3]));
        }
    }
    let mut next = vec![u32::MAX; n];
    let mut edges = 0;
    for &(a, b) in &directed {
        if !directed.contains(&(b, a)) {
            // Counter-clockwise triangles run their boundary edges
            // counter-clockwise; a clockwise polygon walks them backwards.
            let (from, to) = if counter_clockwise { (a, b) } else { (b, a) };
            if next[from as usize] != u32::MAX {
                return None;
            }
            next[from as usize] = to;
            edges += 1;
        }
    }
    let mut walk = vec![0u32];
    while walk.len() <= edges {
        let to = *next.get(*walk.last()? as usize)?;
        if to == 0 {
            break;
        }
        if to == u32::MAX {
            return None;
        }
        walk.push(to);
    }
    (walk.len() == edges).then_some(walk)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<DVec2> {
        vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
        ]
    }

    fn total_area(mesh: &ChartMesh) -> f64 {
        mesh.triangles
            .iter()
            .map(|t| {
                let p = t.map(|i| mesh.points[i as usize]);
                (p[1] - p[0]).perp_dot(p[2] - p[0]) / 2.0
            })
            .sum()
    }

    #[test]
    fn square_mesh_covers_the_square_counter_clockwise() {
        let mesh = ChartMesh::new(&square(), 0.1).unwrap();
        assert!((total_area(&mesh) - 1.0).abs() < 1e-12);
        assert_eq!(mesh.boundary.len(), 40);
        assert_eq!(mesh.boundary[0], 0);
        assert_eq!(mesh.points[0], DVec2::ZERO);
        // The corners are vertices, met in the polygon's order.
        for (k, c) in square().iter().enumerate() {
            assert_eq!(mesh.points[mesh.boundary[10 * k] as usize], *c);
        }
    }

    #[test]
    fn clockwise_and_non_convex_polygons_keep_their_order() {
        let l_shape: Vec<DVec2> = [
            (0.0, 0.0),
            (0.0, 2.0),
            (1.0, 2.0),
            (1.0, 1.0),
            (2.0, 1.0),
            (2.0, 0.0),
        ]
        .iter()
        .map(|&(x, y)| DVec2::new(x, y))
        .collect();
        let mesh = ChartMesh::new(&l_shape, 0.05).unwrap();
        assert!((total_area(&mesh) - 3.0).abs() < 1e-9);
        // Clockwise: the second boundary vertex goes up the y axis.
        let second = mesh.points[mesh.boundary[1] as usize];
        assert!(second.x == 0.0 && second.y > 0.0);
    }

    #[test]
    fn bad_polygons_are_errors() {
        let bowtie = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(0.0, 1.0),
        ];
        assert!(matches!(
            ChartMesh::new(&bowtie, 0.1),
            Err(TriangulateError::SelfCrossing { .. })
        ));
        assert_eq!(
            ChartMesh::new(&square()[..2], 0.1),
            Err(TriangulateError::TooFewPoints(2))
        );
        // Collinear points fold back onto themselves.
        let line = [DVec2::ZERO, DVec2::X, DVec2::new(2.0, 0.0)];
        assert!(matches!(
            ChartMesh::new(&line, 0.1),
            Err(TriangulateError::SelfCrossing { .. })
        ));
        let sliver = [DVec2::ZERO, DVec2::X, DVec2::new(0.5, 1e-14)];
        assert_eq!(
            ChartMesh::new(&sliver, 0.1),
            Err(TriangulateError::Degenerate)
        );
        assert_eq!(
            ChartMesh::new(&square(), 0.0),
            Err(TriangulateError::BadSpacing(0.0))
        );
        let mut nan = square();
        nan[2].y = f64::NAN;
        assert!(matches!(
            ChartMesh::new(&nan, 0.1),
            Err(TriangulateError::NotFinite { index: 2, .. })
        ));
        assert!(matches!(
            ChartMesh::new(&square(), 1e-6),
            Err(TriangulateError::TooManyVertices { .. })
        ));
    }

    fn min_angle_deg(mesh: &ChartMesh) -> f64 {
        let angle = |a: DVec2, b: DVec2, c: DVec2| (b - a).angle_to(c - a).abs().to_degrees();
        mesh.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| mesh.points[i as usize]);
                angle(a, b, c).min(angle(b, c, a)).min(angle(c, a, b))
            })
            .fold(180.0, f64::min)
    }

    #[test]
    fn refinement_raises_the_smallest_angle_and_keeps_the_region() {
        let disk: Vec<DVec2> = (0..512)
            .map(|k| DVec2::from_angle(std::f64::consts::TAU * k as f64 / 512.0))
            .collect();
        let plain = ChartMesh::new(&disk, 0.0173).unwrap();
        let options = MeshOptions {
            refine_min_angle_deg: Some(30.0),
            ..MeshOptions::with_spacing(0.0173)
        };
        let refined = ChartMesh::with_options(&disk, &options).unwrap();
        // The lattice's band along the boundary has angles down to about 23°.
        let (before, after) = (min_angle_deg(&plain), min_angle_deg(&refined));
        assert!(before < 29.0 && after > 29.5, "{before} {after}");
        assert!((total_area(&refined) - total_area(&plain)).abs() < 1e-12);
        assert!(refined.points.len() < plain.points.len() * 102 / 100);
        // The loop still starts at the polygon's first point and closes.
        assert_eq!(refined.points[refined.boundary[0] as usize], disk[0]);
        assert!(refined.boundary.len() >= plain.boundary.len());
    }

    #[test]
    fn vertex_target_is_met_within_a_few_percent() {
        let mesh = ChartMesh::with_vertices(&square(), 10_000).unwrap();
        let n = mesh.points.len() as f64;
        assert!((n / 10_000.0 - 1.0).abs() < 0.05, "{n}");
    }

    #[test]
    fn locator_finds_points_and_interpolates_linear_functions_exactly() {
        let mesh = ChartMesh::new(&square(), 0.05).unwrap();
        let locator = mesh.locator();
        let f = |p: DVec2| 2.0 * p.x - 3.0 * p.y + 1.0;
        let values: Vec<f64> = mesh.points.iter().map(|&p| f(p)).collect();
        for k in 0..=40 {
            for j in 0..=40 {
                let p = DVec2::new(k as f64 / 40.0, j as f64 / 40.0);
                let v = locator.interpolate(&values, p).unwrap();
                assert!((v - f(p)).abs() < 1e-12, "{p}");
            }
        }
        assert_eq!(locator.locate(DVec2::new(1.01, 0.5)), None);
        assert_eq!(locator.locate(DVec2::new(0.5, -1e-3)), None);
        assert_eq!(locator.locate(DVec2::NAN), None);
    }
}
