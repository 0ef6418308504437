//! The mesh's boundary as the edge conditions need it: which vertices lie
//! on it, the length of boundary each one carries and its discrete
//! curvature (the turning angle of the boundary polygon over that length).

use super::PlateMesh;
use glam::DVec3;
use std::collections::HashMap;

/// How the boundary's shape is to be read when an edge condition depends
/// on its curvature (the simply supported edge does; the clamped does not).
#[derive(Debug, Clone, PartialEq, Default)]
pub enum BoundaryShape {
    /// A polygon with real corners: every side is straight (κ = 0) and the
    /// corners are pinned. A polygon that approaches a circle then converges
    /// to the plate with Δw = 0 on the rim, not to the simply supported disk
    /// (Babuška's paradox).
    #[default]
    Polygon,
    /// A smooth curve sampled by the boundary vertices: its curvature at
    /// each is the polygon's turning angle there over the length it carries.
    Smooth,
    /// The curvature at each vertex (1 / length, positive where the region
    /// is convex), given by a caller that knows the curve (0 on straight
    /// sides); only the boundary vertices' entries are read.
    Curvature(Vec<f64>),
}

/// Per vertex: on the boundary or not, its share of the boundary's length
/// and the boundary's curvature there.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryGeometry {
    /// True for a vertex on an edge that only one triangle has.
    pub on_boundary: Vec<bool>,
    /// Half the length of the vertex's boundary edges (0 inside).
    pub length: Vec<f64>,
    /// The signed turning angle over `length` (0 inside, and where the
    /// boundary is not a simple curve through the vertex).
    pub curvature: Vec<f64>,
}

impl BoundaryGeometry {
    /// The boundary of `mesh`: the edges one triangle uses.
    pub fn of(mesh: &PlateMesh) -> Self {
        let n = mesh.positions.len();
        let mut uses: HashMap<(u32, u32), u32> = HashMap::with_capacity(mesh.triangles.len() * 3);
        for t in &mesh.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *uses.entry((a.min(b), a.max(b))).or_default() += 1;
            }
        }
        let mut neighbours: Vec<Vec<u32>> = vec![Vec::new(); n];
        for (&(a, b), &count) in &uses {
            if count == 1 {
                neighbours[a as usize].push(b);
                neighbours[b as usize].push(a);
            }
        }
        // Which side is inside: from the vertex towards its triangles.
        let mut inward = vec![DVec3::ZERO; n];
        for t in &mesh.triangles {
            let p = t.map(|i| mesh.positions[i as usize]);
            let centroid = (p[0] + p[1] + p[2]) / 3.0;
            for k in 0..3 {
                inward[t[k] as usize] += centroid - p[k];
            }
        }
        let mut geometry = Self {
            on_boundary: neighbours.iter().map(|v| !v.is_empty()).collect(),
            length: vec![0.0; n],
            curvature: vec![0.0; n],
        };
        for (j, nb) in neighbours.iter().enumerate() {
            let p = mesh.positions[j];
            geometry.length[j] = nb
                .iter()
                .map(|&k| (mesh.positions[k as usize] - p).length())
                .sum::<f64>()
                / 2.0;
            if let [a, b] = nb[..] {
                let (pa, pb) = (mesh.positions[a as usize], mesh.positions[b as usize]);
                let (d1, d2) = (p - pa, pb - p);
                let angle = d1.cross(d2).length().atan2(d1.dot(d2));
                let convex = ((pa + pb) / 2.0 - p).dot(inward[j]) >= 0.0;
                let signed = if convex { angle } else { -angle };
                if geometry.length[j] > 0.0 {
                    geometry.curvature[j] = signed / geometry.length[j];
                }
            }
        }
        geometry
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plate::exact::test_meshes::{disk, square};

    #[test]
    fn a_disk_has_curvature_one_and_a_square_none_on_its_sides() {
        let mesh = disk(16);
        let g = BoundaryGeometry::of(&mesh);
        let rim: Vec<usize> = (0..mesh.positions.len())
            .filter(|&v| g.on_boundary[v])
            .collect();
        assert_eq!(rim.len(), 96);
        let total: f64 = rim.iter().map(|&v| g.length[v]).sum();
        // The inscribed 96-gon's perimeter.
        assert!((total - 192.0 * (std::f64::consts::PI / 96.0).sin()).abs() < 1e-12);
        for &v in &rim {
            assert!(
                (g.curvature[v] - 1.0).abs() < 1e-3,
                "κ = {}",
                g.curvature[v]
            );
        }
        let mesh = square(8, 1.0);
        let g = BoundaryGeometry::of(&mesh);
        assert_eq!(g.on_boundary.iter().filter(|&&b| b).count(), 32);
        let corners = g.curvature.iter().filter(|&&k| k != 0.0).count();
        assert_eq!(corners, 4);
        assert!((g.curvature[0] - std::f64::consts::FRAC_PI_2 / 0.125).abs() < 1e-12);
    }
}
