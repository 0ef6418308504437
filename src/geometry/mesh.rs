//! Indexed triangle meshes: positions, smooth normals, per-vertex areas and,
//! for parametric surfaces, the (s, t) parameters of every vertex.

use glam::{Vec2, Vec3};

/// Why a set of arrays is not a usable mesh.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// No triangles (or no vertices).
    #[error("the mesh has no triangles")]
    NoTriangles,
    /// A coordinate is NaN or infinite.
    #[error("vertex {0} has a coordinate that is not a finite number")]
    NotFinite(usize),
    /// A triangle refers to a vertex that does not exist.
    #[error(
        "triangle {triangle} refers to vertex {index}, but the mesh has only {vertices} vertices"
    )]
    IndexOutOfRange {
        /// The triangle (0-based).
        triangle: usize,
        /// The index it holds.
        index: u32,
        /// How many vertices there are.
        vertices: usize,
    },
    /// The chart has a different number of entries than there are vertices.
    #[error("the mesh has {vertices} vertices but {chart} chart coordinates")]
    ChartLength {
        /// Vertex count.
        vertices: usize,
        /// Chart entry count.
        chart: usize,
    },
}

/// A triangle mesh with what the deformation needs of it.
///
/// Normals and vertex areas are derived from positions and kept in step with
/// them; the chart, when present, gives every vertex 2D coordinates in which
/// regions are drawn (a parametric surface's own (s, t)).
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    positions: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
    normals: Vec<Vec3>,
    vertex_areas: Vec<f32>,
    chart: Option<Vec<Vec2>>,
    adjacency: VertexTriangles,
    /// Pairs [other, representative] of vertices that are one point of the
    /// surface, split only because the chart jumps there (a seam, a pole).
    seams: Vec<[u32; 2]>,
}

/// For every vertex, the triangles around it (compressed rows: the
/// triangles of vertex v are `triangles[offsets[v]..offsets[v + 1]]`).
#[derive(Debug, Clone, PartialEq, Default)]
struct VertexTriangles {
    offsets: Vec<u32>,
    triangles: Vec<u32>,
}

impl VertexTriangles {
    fn around(&self, v: u32) -> &[u32] {
        &self.triangles[self.offsets[v as usize] as usize..self.offsets[v as usize + 1] as usize]
    }

    fn new(vertex_count: usize, triangles: &[[u32; 3]]) -> Self {
        let mut offsets = vec![0u32; vertex_count + 1];
        for tri in triangles {
            for &v in tri {
                offsets[v as usize + 1] += 1;
            }
        }
        for v in 0..vertex_count {
            offsets[v + 1] += offsets[v];
        }
        let mut next = offsets.clone();
        let mut list = vec![0u32; 3 * triangles.len()];
        for (t, tri) in triangles.iter().enumerate() {
            for &v in tri {
                list[next[v as usize] as usize] = t as u32;
                next[v as usize] += 1;
            }
        }
        VertexTriangles {
            offsets,
            triangles: list,
        }
    }
}

impl Mesh {
    /// Checks the arrays (finite positions, indices in range, at least one
    /// triangle, chart of matching length) and derives normals and areas.
    pub fn new(
        positions: Vec<Vec3>,
        triangles: Vec<[u32; 3]>,
        chart: Option<Vec<Vec2>>,
    ) -> Result<Self, MeshError> {
        Self::with_seams(positions, triangles, chart, Vec::new())
    }

    /// As [`Mesh::new`], for a mesh whose chart is cut open: each
    /// `[other, representative]` pair in `seams` is one point of the surface
    /// held by two vertices (the chart differs, the position must not).
    /// Normals, areas and gradients are summed over both, so the seam does
    /// not show. A representative must not itself be an `other`.
    pub fn with_seams(
        positions: Vec<Vec3>,
        triangles: Vec<[u32; 3]>,
        chart: Option<Vec<Vec2>>,
        seams: Vec<[u32; 2]>,
    ) -> Result<Self, MeshError> {
        if triangles.is_empty() || positions.is_empty() {
            return Err(MeshError::NoTriangles);
        }
        if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
            return Err(MeshError::NotFinite(i));
        }
        let vertices = positions.len();
        for (triangle, tri) in triangles.iter().enumerate() {
            if let Some(&index) = tri.iter().find(|&&i| i as usize >= vertices) {
                return Err(MeshError::IndexOutOfRange {
                    triangle,
                    index,
                    vertices,
                });
            }
        }
        if let Some(&[other, rep]) = seams
            .iter()
            .find(|p| p.iter().any(|&i| i as usize >= vertices))
        {
            return Err(MeshError::IndexOutOfRange {
                triangle: 0,
                index: other.max(rep),
                vertices,
            });
        }
        if let Some(chart) = &chart
            && chart.len() != vertices
        {
            return Err(MeshError::ChartLength {
                vertices,
                chart: chart.len(),
            });
        }
        let adjacency = VertexTriangles::new(positions.len(), &triangles);
        let (normals, vertex_areas) = normals_and_areas(&positions, &triangles, &adjacency, &seams);
        Ok(Mesh {
            positions,
            triangles,
            normals,
            vertex_areas,
            chart,
            adjacency,
            seams,
        })
    }

    /// Vertex positions.
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }

    /// Triangles as vertex index triples, counter-clockwise seen from the front.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// Unit vertex normals, area-weighted averages of the face normals.
    pub fn normals(&self) -> &[Vec3] {
        &self.normals
    }

    /// A third of the area of every triangle around each vertex.
    pub fn vertex_areas(&self) -> &[f32] {
        &self.vertex_areas
    }

    /// The (s, t) chart coordinates of each vertex, if the mesh has them.
    pub fn chart(&self) -> Option<&[Vec2]> {
        self.chart.as_deref()
    }

    /// The indices of the triangles that have vertex `v` as a corner.
    pub fn triangles_around(&self, v: u32) -> &[u32] {
        self.adjacency.around(v)
    }

    /// The vertices that are corners of any of `faces`, each once, in
    /// increasing order.
    pub fn corners_of(&self, faces: &[u32]) -> Vec<u32> {
        let mut vertices: Vec<u32> = faces
            .iter()
            .flat_map(|&f| self.triangles[f as usize])
            .collect();
        vertices.sort_unstable();
        vertices.dedup();
        vertices
    }

    /// The [other, representative] vertex pairs that are one surface point.
    pub fn seams(&self) -> &[[u32; 2]] {
        &self.seams
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// Axis-aligned bounds: (lower corner, upper corner).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        self.positions.iter().fold(
            (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        )
    }
}

/// Adds each seam vertex's value into its representative's, then gives the
/// total back to both: one surface point, one value. `field` picks the value
/// out of an item (`|v| v` for a plain slice of values).
pub fn share_across_seams<T, V: Copy + std::ops::AddAssign>(
    items: &mut [T],
    seams: &[[u32; 2]],
    field: impl Fn(&mut T) -> &mut V,
) {
    for &[other, rep] in seams {
        let v = *field(&mut items[other as usize]);
        *field(&mut items[rep as usize]) += v;
    }
    for &[other, rep] in seams {
        let total = *field(&mut items[rep as usize]);
        *field(&mut items[other as usize]) = total;
    }
}

impl Mesh {
    /// Moves some vertices in place and brings normals and areas up to date
    /// around them only: the work is proportional to the vertices moved, and
    /// nothing of the mesh is copied (undo of a large deformation relies on
    /// this). Positions must be finite; non-finite ones are skipped.
    /// Returns the range of vertex indices whose position or normal changed.
    pub fn move_vertices(
        &mut self,
        moves: impl IntoIterator<Item = (u32, Vec3)>,
    ) -> Option<std::ops::RangeInclusive<u32>> {
        let mut moved = Vec::new();
        for (v, p) in moves {
            if p.is_finite() && (v as usize) < self.positions.len() {
                self.positions[v as usize] = p;
                moved.push(v);
            }
        }
        if moved.is_empty() {
            return None;
        }
        // Normals change for every corner of a triangle that has a moved corner.
        let mut marked = vec![false; self.positions.len()];
        let mut affected = Vec::new();
        for &v in &moved {
            for &t in self.triangles_around(v) {
                for c in self.triangles[t as usize] {
                    if !std::mem::replace(&mut marked[c as usize], true) {
                        affected.push(c);
                    }
                }
            }
        }
        // A seam point's value is shared by all its vertices: redo them all.
        for _ in 0..2 {
            for &[other, rep] in &self.seams {
                let (o, r) = (other as usize, rep as usize);
                if marked[o] != marked[r] {
                    let newcomer = if marked[o] { rep } else { other };
                    marked[o] = true;
                    marked[r] = true;
                    affected.push(newcomer);
                }
            }
        }
        for &v in &affected {
            let (n, area) = vertex_sums(&self.positions, &self.triangles, self.adjacency.around(v));
            self.normals[v as usize] = n;
            self.vertex_areas[v as usize] = area;
        }
        let seams: Vec<[u32; 2]> = self
            .seams
            .iter()
            .copied()
            .filter(|&[o, _]| marked[o as usize])
            .collect();
        share_across_seams(&mut self.normals, &seams, |n| n);
        share_across_seams(&mut self.vertex_areas, &seams, |a| a);
        for &v in &affected {
            let n = &mut self.normals[v as usize];
            *n = n.try_normalize().unwrap_or(Vec3::Z);
        }
        let lo = affected.iter().copied().min()?;
        let hi = affected.iter().copied().max()?;
        Some(lo..=hi)
    }
}

/// The area-weighted normal sum (twice the area times the unit normal, per
/// triangle) and a third of the area of the triangles around `v`. Gathered
/// per vertex, in the adjacency's order, so that a local update after moving
/// vertices computes exactly the bits a full rebuild would: undo and redo
/// rely on normals being a function of positions alone.
fn vertex_sums(positions: &[Vec3], triangles: &[[u32; 3]], around: &[u32]) -> (Vec3, f32) {
    let (mut n, mut area) = (Vec3::ZERO, 0.0);
    for &t in around {
        let [a, b, c] = triangles[t as usize].map(|i| positions[i as usize]);
        let cross = (b - a).cross(c - a);
        n += cross;
        area += cross.length() / 6.0;
    }
    (n, area)
}

fn normals_and_areas(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    adjacency: &VertexTriangles,
    seams: &[[u32; 2]],
) -> (Vec<Vec3>, Vec<f32>) {
    let (mut normals, mut areas): (Vec<Vec3>, Vec<f32>) = (0..positions.len())
        .map(|v| vertex_sums(positions, triangles, adjacency.around(v as u32)))
        .unzip();
    share_across_seams(&mut normals, seams, |n| n);
    share_across_seams(&mut areas, seams, |a| a);
    for n in &mut normals {
        // A vertex with only degenerate triangles keeps a usable normal.
        *n = n.try_normalize().unwrap_or(Vec3::Z);
    }
    (normals, areas)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> (Vec<Vec3>, Vec<[u32; 3]>) {
        let p = vec![Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y];
        (p, vec![[0, 1, 2], [0, 2, 3]])
    }

    #[test]
    fn derives_normals_and_areas() {
        let (p, t) = square();
        let mesh = Mesh::new(p, t, None).unwrap();
        assert!(
            mesh.normals()
                .iter()
                .all(|n| (*n - Vec3::Z).length() < 1e-6)
        );
        let total: f32 = mesh.vertex_areas().iter().sum();
        assert!((total - 1.0).abs() < 1e-6);
    }

    #[test]
    fn lists_the_triangles_around_each_vertex() {
        let (p, t) = square();
        let mesh = Mesh::new(p, t, None).unwrap();
        assert_eq!(mesh.triangles_around(0), &[0, 1]);
        assert_eq!(mesh.triangles_around(1), &[0]);
        assert_eq!(mesh.triangles_around(2), &[0, 1]);
        assert_eq!(mesh.triangles_around(3), &[1]);
    }

    #[test]
    fn lists_the_corners_of_faces_once_each_in_order() {
        let (p, t) = square();
        let mesh = Mesh::new(p, t, None).unwrap();
        assert_eq!(mesh.corners_of(&[1]), vec![0, 2, 3]);
        assert_eq!(mesh.corners_of(&[1, 0, 1]), vec![0, 1, 2, 3]);
        assert!(mesh.corners_of(&[]).is_empty());
    }

    #[test]
    fn moving_vertices_updates_normals_like_a_rebuild() {
        let mut mesh = crate::geometry::surfaces::BuiltinSurface::Sphere.tessellate(16);
        let lifted: Vec<(u32, Vec3)> = (0..mesh.vertex_count() as u32)
            .filter(|&v| mesh.positions()[v as usize].z > 1.5)
            .map(|v| (v, mesh.positions()[v as usize] * 1.2))
            .collect();
        let mut expected: Vec<Vec3> = mesh.positions().to_vec();
        for &(v, p) in &lifted {
            expected[v as usize] = p;
        }
        mesh.move_vertices(lifted);
        let rebuilt = Mesh::with_seams(
            expected,
            mesh.triangles().to_vec(),
            None,
            mesh.seams().to_vec(),
        )
        .unwrap();
        // Bit for bit: normals are a function of positions alone.
        assert_eq!(mesh.normals(), rebuilt.normals());
        assert_eq!(mesh.vertex_areas(), rebuilt.vertex_areas());
    }

    #[test]
    fn refuses_bad_arrays() {
        let (p, _) = square();
        assert_eq!(
            Mesh::new(p.clone(), vec![], None),
            Err(MeshError::NoTriangles)
        );
        assert!(matches!(
            Mesh::new(p.clone(), vec![[0, 1, 7]], None),
            Err(MeshError::IndexOutOfRange { index: 7, .. })
        ));
        let mut bad = p.clone();
        bad[2].y = f32::NAN;
        assert_eq!(
            Mesh::new(bad, vec![[0, 1, 2]], None),
            Err(MeshError::NotFinite(2))
        );
        assert!(matches!(
            Mesh::new(p, vec![[0, 1, 2]], Some(vec![Vec2::ZERO])),
            Err(MeshError::ChartLength { .. })
        ));
    }
}
