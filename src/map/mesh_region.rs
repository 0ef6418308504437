//! Regions on meshes without parameters (an imported scan): the boundary
//! runs along mesh edges, its loop cuts the surface in two and the region is
//! the side that holds the centre, and the chart is the projection onto the
//! boundary's best-fit plane, refused where the region folds over in it.

use crate::geometry::geodesic::Nearest;
use crate::geometry::mesh::Mesh;
use crate::geometry::pick;
use crate::geometry::polygon::{self, BarycentricFrame};
use crate::geometry::surfaces::Parametrization;
use glam::{DMat3, DVec2, DVec3, Vec2};
use std::collections::{BinaryHeap, HashMap, HashSet};

/// Why a loop of mesh edges does not bound a usable region.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshRegionError {
    /// No path along edges joins two points.
    #[error(
        "that point is on a separate piece of the mesh from the previous one; keep the boundary on one piece"
    )]
    Disconnected,
    /// The loop visits a vertex twice.
    #[error(
        "the boundary runs through the same point of the mesh twice; draw it without crossing or touching itself"
    )]
    TouchesItself,
    /// The loop does not separate the surface.
    #[error(
        "the boundary does not cut the surface in two there, so it has no inside; draw a loop round a patch of the surface"
    )]
    DoesNotSeparate,
    /// An edge of the boundary has more than two triangles (a duplicated
    /// face, or a face hanging off the surface).
    #[error(
        "the mesh branches along the boundary: {0} of its edges have more than two triangles (duplicated or \
         extra faces), so the boundary has no one inside there; draw it elsewhere or repair the mesh"
    )]
    NonManifold(usize),
    /// Neighbouring triangles of the region are wound in opposite ways.
    #[error(
        "the mesh's triangles are not wound consistently in the region ({0} pairs of neighbours face opposite \
         ways), so its normals are not defined there; repair the mesh (orient its faces) first"
    )]
    InconsistentWinding(usize),
    /// The region's projection overlaps itself.
    #[error(
        "seen along its average direction, the region folds over itself ({0} of its triangles face away), so it \
         has no flat chart; draw a smaller or flatter region"
    )]
    Folded(usize),
    /// The region's centre lies over no triangle of the region (a hole).
    #[error(
        "the region's centre is not on the surface (the region has a hole there); draw a region without holes"
    )]
    CentreOffSurface,
}

/// A plane with an orthonormal frame: the chart of a region on a mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    /// A point of the plane (the chart's origin).
    pub origin: DVec3,
    /// The chart's s direction.
    pub u: DVec3,
    /// The chart's t direction.
    pub v: DVec3,
    /// u × v.
    pub normal: DVec3,
}

impl Plane {
    /// The plane through the centroid of `points` that fits them best (least
    /// squares): normal along the covariance's smallest eigenvector.
    pub fn best_fit(points: &[DVec3]) -> Self {
        let origin = points.iter().copied().sum::<DVec3>() / points.len().max(1) as f64;
        let mut cov = DMat3::ZERO;
        for p in points {
            let d = *p - origin;
            cov += DMat3::from_cols(d * d.x, d * d.y, d * d.z);
        }
        let (values, vectors) = symmetric_eigen(cov);
        let mut order = [0usize, 1, 2];
        order.sort_by(|&a, &b| values[b].total_cmp(&values[a]));
        let u = vectors[order[0]].normalize_or(DVec3::X);
        let normal = u.cross(vectors[order[1]]).normalize_or(DVec3::Z);
        Plane {
            origin,
            u,
            v: normal.cross(u),
            normal,
        }
    }

    /// Chart coordinates of a point (its projection onto the plane).
    pub fn project(&self, p: DVec3) -> DVec2 {
        let d = p - self.origin;
        DVec2::new(d.dot(self.u), d.dot(self.v))
    }
}

impl Parametrization for Plane {
    fn point(&self, st: DVec2) -> DVec3 {
        self.origin + self.u * st.x + self.v * st.y
    }

    fn is_flat(&self) -> bool {
        true
    }
}

/// Eigenvalues and unit eigenvectors of a symmetric 3 × 3 matrix, by
/// Jacobi rotations (Numerical Recipes' convention: A ← Pᵀ A P zeroes A_pq).
fn symmetric_eigen(m: DMat3) -> ([f64; 3], [DVec3; 3]) {
    let at = |a: &DMat3, row: usize, col: usize| a.col(col)[row];
    let (mut a, mut v) = (m, DMat3::IDENTITY);
    for _ in 0..50 {
        let (p, q) = [(0, 1), (0, 2), (1, 2)]
            .into_iter()
            .max_by(|x, y| at(&a, x.0, x.1).abs().total_cmp(&at(&a, y.0, y.1).abs()))
            .unwrap_or((0, 1));
        let apq = at(&a, p, q);
        if apq.abs() <= 1e-300 {
            break;
        }
        let theta = (at(&a, q, q) - at(&a, p, p)) / (2.0 * apq);
        let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
        let c = 1.0 / (t * t + 1.0).sqrt();
        let s = t * c;
        let mut r = DMat3::IDENTITY.to_cols_array_2d();
        r[p][p] = c;
        r[q][q] = c;
        r[q][p] = s; // row p, column q
        r[p][q] = -s; // row q, column p
        let r = DMat3::from_cols_array_2d(&r);
        a = r.transpose() * a * r;
        v *= r;
    }
    (
        [at(&a, 0, 0), at(&a, 1, 1), at(&a, 2, 2)],
        [v.x_axis, v.y_axis, v.z_axis],
    )
}

/// The shortest path along mesh edges from `from` to `to` (both included),
/// found by A* with the straight-line distance as estimate, so that only
/// the part of the mesh near the path is searched.
pub fn shortest_path(mesh: &Mesh, from: u32, to: u32) -> Result<Vec<u32>, MeshRegionError> {
    let positions = mesh.positions();
    let goal = positions[to as usize];
    let mut best: HashMap<u32, (f64, u32)> = HashMap::new();
    let mut heap = BinaryHeap::new();
    best.insert(from, (0.0, from));
    heap.push(Nearest {
        distance: positions[from as usize].distance(goal) as f64,
        vertex: from,
    });
    while let Some(Nearest { vertex, .. }) = heap.pop() {
        if vertex == to {
            let mut path = vec![to];
            let mut at = to;
            while at != from {
                at = best[&at].1;
                path.push(at);
            }
            path.reverse();
            return Ok(path);
        }
        let travelled = best[&vertex].0;
        let here = positions[vertex as usize];
        for &t in mesh.triangles_around(vertex) {
            for next in mesh.triangles()[t as usize] {
                if next == vertex {
                    continue;
                }
                let there = positions[next as usize];
                let cost = travelled + here.distance(there) as f64;
                if best.get(&next).is_none_or(|&(c, _)| cost < c) {
                    best.insert(next, (cost, vertex));
                    heap.push(Nearest {
                        distance: cost + there.distance(goal) as f64,
                        vertex: next,
                    });
                }
            }
        }
    }
    Err(MeshRegionError::Disconnected)
}

/// A region cut out of a mesh by a loop of edges, with its projection chart.
#[derive(Debug, Clone)]
pub struct MeshRegion {
    /// The chart plane.
    pub plane: Plane,
    /// Per mesh vertex: its chart coordinates if it belongs to the region,
    /// infinity otherwise (so every disk-map test puts it outside).
    pub chart: Vec<Vec2>,
    /// The clicked corners in the chart: the region's polygon.
    pub polygon: Vec<DVec2>,
    /// The area centroid of the region in the chart, area measured on the mesh.
    pub centre_chart: DVec2,
    /// The surface point over the centre, and the surface normal there.
    pub centre_point: DVec3,
    /// The interpolated vertex normal at the centre.
    pub centre_normal: DVec3,
    /// The triangles inside the loop.
    pub faces: Vec<u32>,
}

/// The region inside the closed edge loop `boundary` (consecutive vertices
/// joined by mesh edges; the last joins the first) through the clicked
/// `corners`.
///
/// The loop decides which part of the surface is inside (it follows the
/// surface, so it separates front from back where a projection would not).
/// The chart polygon is the clicked corners joined straight in the
/// projection: the edge path zig-zags along triangles and would turn back
/// round the centre, the corners are what the visitor drew. Vertices of the
/// inside and of a band one triangle wide round the loop get chart
/// coordinates, so that the disk map (ρ ≥ 1 outside the polygon) decides
/// where the plate ends, continuously across the loop.
pub fn region(
    mesh: &Mesh,
    boundary: &[u32],
    corners: &[u32],
) -> Result<MeshRegion, MeshRegionError> {
    let mut seen = HashSet::new();
    if boundary.len() < 3 || !boundary.iter().all(|v| seen.insert(*v)) {
        return Err(MeshRegionError::TouchesItself);
    }
    let positions = mesh.positions();
    let triangles = mesh.triangles();
    let key = |a: u32, b: u32| (a.min(b), a.max(b));
    let cut: HashSet<(u32, u32)> = (0..boundary.len())
        .map(|i| key(boundary[i], boundary[(i + 1) % boundary.len()]))
        .collect();
    let points: Vec<DVec3> = boundary
        .iter()
        .map(|&v| positions[v as usize].as_dvec3())
        .collect();
    let plane = Plane::best_fit(&points);
    let polygon: Vec<DVec2> = corners
        .iter()
        .map(|&v| plane.project(positions[v as usize].as_dvec3()))
        .collect();

    // The side that holds the centre: grow from the triangle nearest the
    // boundary polygon's centroid, lifted onto the plane, never crossing the cut.
    let lifted = plane.point(polygon::area_centroid(&polygon));
    let seed = pick::closest_point(mesh, lifted.as_vec3()).triangle;
    let mut inside = vec![false; triangles.len()];
    let mut stack = vec![seed];
    inside[seed as usize] = true;
    let mut faces = Vec::new();
    while let Some(f) = stack.pop() {
        faces.push(f);
        let [a, b, c] = triangles[f as usize];
        for (x, y) in [(a, b), (b, c), (c, a)] {
            if cut.contains(&key(x, y)) {
                continue;
            }
            for &g in mesh.triangles_around(x) {
                if !inside[g as usize] && triangles[g as usize].contains(&y) {
                    inside[g as usize] = true;
                    stack.push(g);
                }
            }
        }
    }
    // Every cut edge must have the region on exactly one side, and only
    // two triangles at all.
    let mut branching = 0;
    let mut one_sided = true;
    for &(x, y) in &cut {
        let sides = mesh
            .triangles_around(x)
            .iter()
            .filter(|&&g| triangles[g as usize].contains(&y));
        let (mut ins, mut outs) = (0, 0);
        for &g in sides {
            if inside[g as usize] {
                ins += 1
            } else {
                outs += 1
            }
        }
        // One side in, one out: ins == 2 (the loop runs through the
        // region) and ins + outs > 2 (a non-manifold edge) both fail here.
        if ins + outs > 2 {
            branching += 1;
        } else if ins != 1 {
            one_sided = false;
        }
    }
    if branching > 0 {
        return Err(MeshRegionError::NonManifold(branching));
    }
    if !one_sided {
        return Err(MeshRegionError::DoesNotSeparate);
    }
    // Neighbours inside must run along their shared edge in opposite
    // directions; otherwise the folds below would be counted wrongly and
    // the normals cancel.
    let directed = |g: u32, x: u32, y: u32| {
        let [a, b, c] = triangles[g as usize];
        [(a, b), (b, c), (c, a)].contains(&(x, y))
    };
    // A duplicate of a face runs the same way, and is no winding fault.
    let corners = |g: u32| {
        let mut t = triangles[g as usize];
        t.sort_unstable();
        t
    };
    let mut opposed = 0;
    for &f in &faces {
        let [a, b, c] = triangles[f as usize];
        for (x, y) in [(a, b), (b, c), (c, a)] {
            opposed += mesh
                .triangles_around(x)
                .iter()
                .filter(|&&g| {
                    g != f && inside[g as usize] && directed(g, x, y) && corners(g) != corners(f)
                })
                .count();
        }
    }
    if opposed > 0 {
        return Err(MeshRegionError::InconsistentWinding(opposed / 2));
    }
    let mut chart = vec![Vec2::splat(f32::INFINITY); positions.len()];
    let band = boundary
        .iter()
        .flat_map(|&v| mesh.triangles_around(v).iter().copied());
    for f in faces.iter().copied().chain(band) {
        for v in triangles[f as usize] {
            chart[v as usize] = plane.project(positions[v as usize].as_dvec3()).as_vec2();
        }
    }
    // Folds: every triangle's projection must turn the same way.
    let signed = |f: u32| {
        let [a, b, c] = triangles[f as usize].map(|v| chart[v as usize].as_dvec2());
        (b - a).perp_dot(c - a)
    };
    let (mut positive, mut negative) = (0usize, 0usize);
    let scale = polygon.iter().fold(0.0f64, |m, p| m.max(p.length()));
    let eps = 1e-12 * scale * scale;
    for &f in &faces {
        let s = signed(f);
        if s > eps {
            positive += 1;
        } else if s < -eps {
            negative += 1;
        }
    }
    if positive.min(negative) > 0 {
        return Err(MeshRegionError::Folded(positive.min(negative)));
    }
    // Centroid with area measured on the mesh.
    let (mut area, mut moment) = (0.0, DVec2::ZERO);
    for &f in &faces {
        let [a, b, c] = triangles[f as usize].map(|v| positions[v as usize].as_dvec3());
        let w = 0.5 * (b - a).cross(c - a).length();
        let [ca, cb, cc] = triangles[f as usize].map(|v| chart[v as usize].as_dvec2());
        area += w;
        moment += (ca + cb + cc) / 3.0 * w;
    }
    let centre = if area > 0.0 {
        moment / area
    } else {
        polygon::area_centroid(&polygon)
    };
    let (centre_point, centre_normal) = faces
        .iter()
        .find_map(|&f| {
            let corners = triangles[f as usize];
            let frame = BarycentricFrame::new(corners.map(|v| chart[v as usize].as_dvec2()))?;
            let w = frame.at(centre);
            if w.min_element() < -1e-9 {
                return None;
            }
            let lerp = |values: [DVec3; 3]| values[0] * w.x + values[1] * w.y + values[2] * w.z;
            let p = lerp(corners.map(|v| positions[v as usize].as_dvec3()));
            let n = lerp(corners.map(|v| mesh.normals()[v as usize].as_dvec3()))
                .normalize_or(plane.normal);
            Some((p, n))
        })
        .ok_or(MeshRegionError::CentreOffSurface)?;
    Ok(MeshRegion {
        plane,
        chart,
        polygon,
        centre_chart: centre,
        centre_point,
        centre_normal,
        faces,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::surfaces::BuiltinSurface;

    /// The plane as a mesh without its chart: as if imported.
    fn flat() -> Mesh {
        let grid = BuiltinSurface::Plane.tessellate(30);
        Mesh::new(grid.positions().to_vec(), grid.triangles().to_vec(), None).unwrap()
    }

    fn nearest(mesh: &Mesh, x: f32, y: f32) -> u32 {
        let hit = pick::closest_point(mesh, glam::Vec3::new(x, y, 0.0));
        let corners = mesh.triangles()[hit.triangle as usize];
        corners[hit.barycentric.max_position()]
    }

    fn loop_through(mesh: &Mesh, corners: &[(f32, f32)]) -> (Vec<u32>, Vec<u32>) {
        let ids: Vec<u32> = corners.iter().map(|&(x, y)| nearest(mesh, x, y)).collect();
        let mut boundary = Vec::new();
        for i in 0..ids.len() {
            let path = shortest_path(mesh, ids[i], ids[(i + 1) % ids.len()]).unwrap();
            boundary.extend_from_slice(&path[..path.len() - 1]);
        }
        (boundary, ids)
    }

    #[test]
    fn best_fit_plane_of_a_tilted_square() {
        let points = [
            DVec3::new(0., 0., 0.),
            DVec3::new(1., 0., 1.),
            DVec3::new(1., 1., 1.),
            DVec3::new(0., 1., 0.),
        ];
        let plane = Plane::best_fit(&points);
        let expected = DVec3::new(-1.0, 0.0, 1.0).normalize();
        assert!(
            plane.normal.dot(expected).abs() > 1.0 - 1e-9,
            "{}",
            plane.normal
        );
        assert!((plane.u.dot(plane.v)).abs() < 1e-12);
    }

    #[test]
    fn a_path_follows_the_edges() {
        let mesh = flat();
        let (a, b) = (nearest(&mesh, -2.0, 0.0), nearest(&mesh, 2.0, 0.0));
        let path = shortest_path(&mesh, a, b).unwrap();
        assert_eq!((path[0], *path.last().unwrap()), (a, b));
        for pair in path.windows(2) {
            assert!(
                mesh.triangles_around(pair[0])
                    .iter()
                    .any(|&t| mesh.triangles()[t as usize].contains(&pair[1]))
            );
        }
        // Along a grid row: 4 / 0.2 = 20 edges.
        assert_eq!(path.len(), 21);
    }

    #[test]
    fn the_region_is_the_inside_of_the_loop() {
        let mesh = flat();
        let (boundary, corners) =
            loop_through(&mesh, &[(-1.6, -1.6), (1.6, -1.6), (1.6, 1.6), (-1.6, 1.6)]);
        let region = region(&mesh, &boundary, &corners).unwrap();
        let charted = region.chart.iter().filter(|c| c.is_finite()).count();
        // 1.6 / 0.2 = 8: a 17 × 17 block of vertices, edges included, and a
        // band of the triangles round the loop: a 19 × 19 block but for the
        // two corners the grid's diagonals do not reach.
        assert_eq!(charted, 19 * 19 - 2);
        assert_eq!(region.polygon.len(), 4);
        assert!(region.centre_chart.length() < 1e-9);
        assert!((region.centre_point.length()) < 1e-6 && region.centre_normal.z.abs() > 0.999);
    }

    #[test]
    fn a_loop_that_touches_itself_is_refused() {
        let mesh = flat();
        let (mut boundary, corners) = loop_through(&mesh, &[(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0)]);
        boundary.push(boundary[1]);
        assert_eq!(
            region(&mesh, &boundary, &corners).unwrap_err(),
            MeshRegionError::TouchesItself
        );
    }
}
