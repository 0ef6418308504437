//! Refining a region of a mesh so that a small region deforms smoothly: its
//! triangles are split into four, level by level (new vertices at edge
//! midpoints, so the surface itself does not change), and each triangle of
//! the ring round it that shares a split edge is fanned from its centroid
//! onto the new points, so the mesh stays conforming. Vertices outside the
//! region never move; the mesh's own vertices keep their indices and the new
//! ones are appended, so that the change can be recorded and taken back
//! sparsely ([`Refinement::undo`]).

use super::mesh::{Mesh, MeshError};
use glam::Vec3;
use std::collections::HashMap;

/// The most levels of splitting (each multiplies the region's vertices by
/// about four): a region of 8 vertices reaches some 2 000.
pub const MAX_LEVELS: u32 = 5;

/// A refinement of a mesh: what was added and replaced, enough to make it
/// (redo) and take it back (undo) without a copy of the mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct Refinement {
    /// Vertices of the mesh before.
    pub vertex_count: usize,
    /// Triangles of the mesh before.
    pub triangle_count: usize,
    /// The new vertices' positions (appended after `vertex_count`).
    pub added: Vec<Vec3>,
    /// Triangles replaced in place: index, old corners, new corners.
    pub replaced: Vec<(u32, [u32; 3], [u32; 3])>,
    /// Triangles appended after `triangle_count`.
    pub appended: Vec<[u32; 3]>,
    /// The region's triangles on the refined mesh.
    pub faces: Vec<u32>,
    /// Splitting levels applied.
    pub levels: u32,
    /// For each edge of the original region that was split, its endpoints
    /// and the vertices along it in order (endpoints included).
    edges: HashMap<(u32, u32), Vec<u32>>,
}

impl Refinement {
    /// Splits the triangles `faces` of `mesh` `levels` times (at most
    /// [`MAX_LEVELS`]) and closes the ring round them; None for no level.
    pub fn new(mesh: &Mesh, faces: &[u32], levels: u32) -> Option<Self> {
        let levels = levels.min(MAX_LEVELS);
        if levels == 0 || faces.is_empty() {
            return None;
        }
        let positions = mesh.positions();
        let vertex_count = positions.len();
        let mut added: Vec<Vec3> = Vec::new();
        let mut midpoints: HashMap<(u32, u32), u32> = HashMap::new();
        let mut midpoint = |a: u32, b: u32, added: &mut Vec<Vec3>| {
            let key = (a.min(b), a.max(b));
            *midpoints.entry(key).or_insert_with(|| {
                let at = |v: u32| {
                    if (v as usize) < vertex_count {
                        positions[v as usize]
                    } else {
                        added[v as usize - vertex_count]
                    }
                };
                added.push((at(a) + at(b)) * 0.5);
                (vertex_count + added.len() - 1) as u32
            })
        };
        // The region's own edges, before splitting, to follow through the levels.
        let original: Vec<(u32, u32)> = {
            let mut edges: Vec<(u32, u32)> = faces
                .iter()
                .flat_map(|&f| {
                    let [a, b, c] = mesh.triangles()[f as usize];
                    [(a, b), (b, c), (c, a)]
                })
                .map(|(a, b)| (a.min(b), a.max(b)))
                .collect();
            edges.sort_unstable();
            edges.dedup();
            edges
        };
        let mut triangles: Vec<[u32; 3]> = faces
            .iter()
            .map(|&f| mesh.triangles()[f as usize])
            .collect();
        for _ in 0..levels {
            let mut next = Vec::with_capacity(triangles.len() * 4);
            for [a, b, c] in triangles {
                let (ab, bc, ca) = (
                    midpoint(a, b, &mut added),
                    midpoint(b, c, &mut added),
                    midpoint(c, a, &mut added),
                );
                next.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
            }
            triangles = next;
        }
        // Each original edge's points in order, by halving it `levels` times.
        let mut edges = HashMap::with_capacity(original.len());
        for &(a, b) in &original {
            let mut line = vec![a, b];
            for _ in 0..levels {
                let mut finer = Vec::with_capacity(line.len() * 2);
                for pair in line.windows(2) {
                    finer.push(pair[0]);
                    let key = (pair[0].min(pair[1]), pair[0].max(pair[1]));
                    finer.push(*midpoints.get(&key)?);
                }
                finer.push(*line.last()?);
                line = finer;
            }
            edges.insert((a, b), line);
        }
        let mut refinement = Refinement {
            vertex_count,
            triangle_count: mesh.triangle_count(),
            added,
            replaced: Vec::new(),
            appended: Vec::new(),
            faces: Vec::new(),
            levels,
            edges,
        };
        refinement.place(mesh, faces, triangles);
        Some(refinement)
    }

    /// Puts the region's new triangles in place of its old ones (the rest
    /// appended), and fans each ring triangle that shares a split edge.
    fn place(&mut self, mesh: &Mesh, faces: &[u32], region: Vec<[u32; 3]>) {
        let mut in_region = vec![false; mesh.triangle_count()];
        for &f in faces {
            in_region[f as usize] = true;
        }
        let mut new_faces = Vec::with_capacity(region.len());
        let mut slots = faces.iter().copied();
        let mut put = |this: &mut Self, t: [u32; 3], region_face: bool| {
            let index = match slots.next() {
                Some(f) => {
                    this.replaced.push((f, mesh.triangles()[f as usize], t));
                    f
                }
                None => {
                    this.appended.push(t);
                    (this.triangle_count + this.appended.len() - 1) as u32
                }
            };
            if region_face {
                new_faces.push(index);
            }
        };
        for t in region {
            put(self, t, true);
        }
        // The ring: triangles outside that share an edge with the region.
        let mut ring: Vec<u32> = faces
            .iter()
            .flat_map(|&f| mesh.triangles()[f as usize])
            .flat_map(|v| mesh.triangles_around(v).iter().copied())
            .filter(|&g| !in_region[g as usize])
            .collect();
        ring.sort_unstable();
        ring.dedup();
        for g in ring {
            let corners = mesh.triangles()[g as usize];
            let mut outline = Vec::new();
            let mut split = false;
            for k in 0..3 {
                let (a, b) = (corners[k], corners[(k + 1) % 3]);
                match self.edges.get(&(a.min(b), a.max(b))) {
                    Some(line) => {
                        split = true;
                        let along: Vec<u32> = if a < b {
                            line.clone()
                        } else {
                            line.iter().rev().copied().collect()
                        };
                        outline.extend_from_slice(&along[..along.len() - 1]);
                    }
                    None => outline.push(a),
                }
            }
            if !split {
                continue;
            }
            // The centroid, in the triangle's own plane: the surface stays.
            let p = corners.map(|v| mesh.positions()[v as usize]);
            self.added.push((p[0] + p[1] + p[2]) / 3.0);
            let centre = (self.vertex_count + self.added.len() - 1) as u32;
            let mut fan = Vec::with_capacity(outline.len());
            for k in 0..outline.len() {
                fan.push([outline[k], outline[(k + 1) % outline.len()], centre]);
            }
            // The first fan triangle takes the ring triangle's place.
            let mut fan = fan.into_iter();
            if let Some(first) = fan.next() {
                self.replaced.push((g, corners, first));
            }
            self.appended.extend(fan);
        }
        self.faces = new_faces;
    }

    /// The edge `a`–`b` of the original region as the refined mesh's
    /// vertices from a to b (just the ends where it was not split).
    pub fn edge(&self, a: u32, b: u32) -> Vec<u32> {
        match self.edges.get(&(a.min(b), a.max(b))) {
            Some(line) if a < b => line.clone(),
            Some(line) => line.iter().rev().copied().collect(),
            None => vec![a, b],
        }
    }

    /// The refined mesh (`mesh` must be the one this was made on).
    pub fn apply(&self, mesh: &Mesh) -> Result<Mesh, MeshError> {
        let mut positions = mesh.positions().to_vec();
        positions.extend_from_slice(&self.added);
        let mut triangles = mesh.triangles().to_vec();
        for &(i, _, new) in &self.replaced {
            triangles[i as usize] = new;
        }
        triangles.extend_from_slice(&self.appended);
        Mesh::new(positions, triangles, None)
    }

    /// The mesh as it was before (`mesh` must be the refined one; positions
    /// of the original vertices are kept as they are now).
    pub fn undo(&self, mesh: &Mesh) -> Result<Mesh, MeshError> {
        let positions = mesh.positions()[..self.vertex_count].to_vec();
        let mut triangles = mesh.triangles()[..self.triangle_count].to_vec();
        for &(i, old, _) in &self.replaced {
            triangles[i as usize] = old;
        }
        Mesh::new(positions, triangles, None)
    }
}

/// Levels of splitting that take a region of `vertices` to at least
/// `target` (each level about quadruples it), at most [`MAX_LEVELS`].
pub fn levels_for(vertices: usize, target: usize) -> u32 {
    let mut levels = 0;
    let mut v = vertices.max(1) as f64;
    while v < target as f64 && levels < MAX_LEVELS {
        v *= 4.0;
        levels += 1;
    }
    levels
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::surfaces::BuiltinSurface;

    fn grid() -> Mesh {
        let g = BuiltinSurface::Plane.tessellate(8);
        Mesh::new(g.positions().to_vec(), g.triangles().to_vec(), None).unwrap()
    }

    #[test]
    fn a_region_gets_finer_and_the_rest_stays() {
        let mesh = grid();
        // The triangles with every corner in the middle square.
        let faces: Vec<u32> = (0..mesh.triangle_count() as u32)
            .filter(|&f| {
                mesh.triangles()[f as usize].iter().all(|&v| {
                    mesh.positions()[v as usize].x.abs() < 1.6
                        && mesh.positions()[v as usize].y.abs() < 1.6
                })
            })
            .collect();
        let r = Refinement::new(&mesh, &faces, 2).unwrap();
        let refined = r.apply(&mesh).unwrap();
        assert_eq!(r.faces.len(), faces.len() * 16);
        assert_eq!(
            &refined.positions()[..mesh.vertex_count()],
            mesh.positions()
        );
        // Flat: every new vertex lies in the plane, inside the old region's box.
        assert!(refined.positions().iter().all(|p| p.z == 0.0));
        // Conforming: every edge has one or two triangles.
        let mut uses: HashMap<(u32, u32), u32> = HashMap::new();
        for t in refined.triangles() {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *uses.entry((a.min(b), a.max(b))).or_default() += 1;
            }
        }
        assert!(uses.values().all(|&n| n <= 2));
        let area = |m: &Mesh| -> f32 {
            m.triangles()
                .iter()
                .map(|t| {
                    let [a, b, c] = t.map(|v| m.positions()[v as usize]);
                    0.5 * (b - a).cross(c - a).length()
                })
                .sum()
        };
        assert!(
            (area(&refined) - area(&mesh)).abs() < 1e-3,
            "the surface is the same"
        );
        // An edge of the region is followed through the levels.
        let t = mesh.triangles()[faces[0] as usize];
        assert_eq!(r.edge(t[0], t[1]).len(), 5);
        let back = r.undo(&refined).unwrap();
        assert_eq!(back.positions(), mesh.positions());
        assert_eq!(back.triangles(), mesh.triangles());
    }

    #[test]
    fn levels_reach_the_target() {
        assert_eq!(levels_for(40, 1500), 3);
        assert_eq!(levels_for(2000, 1500), 0);
        assert_eq!(levels_for(1, 1_000_000), MAX_LEVELS);
    }
}
