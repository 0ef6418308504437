//! From a region's disk map to per-vertex weights, and from weights and the
//! plate amplitude m to displaced positions.
//!
//! The weight of a vertex is w = (ρ² − 1)² inside the region and 0 outside;
//! its displacement is w · m. Weights depend only on the boundary, m only on
//! the sliders, so the weights are computed once per boundary and a slider
//! change touches none of them.

use crate::disk_map::RadialMap;
use crate::mesh::Mesh;
use crate::plate;
use glam::{DVec2, DVec3, Vec2, Vec3};

/// ρ stored for vertices outside the region (anything ≥ 1 means outside).
pub const RHO_OUTSIDE: f32 = 2.0;

/// What one vertex needs to be displaced and shaded, laid out for the GPU.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct WeightSample {
    /// Disk radius ρ of the vertex; exact below 1, clamped to [`RHO_OUTSIDE`] beyond.
    pub rho: f32,
    /// Surface gradient ∇w in 3D (tangent to the surface), the area-weighted
    /// average of the gradients of w on the triangles around the vertex.
    pub gradient: [f32; 3],
}

impl WeightSample {
    /// A vertex the deformation leaves alone.
    pub const OUTSIDE: WeightSample = WeightSample {
        rho: RHO_OUTSIDE,
        gradient: [0.0; 3],
    };

    /// w = (ρ² − 1)² inside, 0 outside.
    #[inline]
    pub fn weight(&self) -> f32 {
        plate::weight(self.rho as f64) as f32
    }

    /// True when the vertex lies strictly inside the region.
    #[inline]
    pub fn is_inside(&self) -> bool {
        self.rho < 1.0
    }
}

/// Per-vertex weights of one region on one mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct Weights {
    samples: Vec<WeightSample>,
    region_vertices: usize,
    max_weight: f32,
}

impl Weights {
    /// No region: every vertex stays where it is.
    pub fn none(vertex_count: usize) -> Self {
        Weights {
            samples: vec![WeightSample::OUTSIDE; vertex_count],
            region_vertices: 0,
            max_weight: 0.0,
        }
    }

    /// Weights and gradients of every vertex of `mesh`, whose chart
    /// coordinates are `chart` (one per vertex), for the region of `map`.
    pub fn compute(mesh: &Mesh, chart: &[Vec2], map: &RadialMap) -> Self {
        debug_assert_eq!(chart.len(), mesh.vertex_count());
        let mut samples = Vec::with_capacity(chart.len());
        let mut region_vertices = 0;
        let mut max_weight = 0.0f32;
        for &x in chart {
            let x = DVec2::new(x.x as f64, x.y as f64);
            let rho = if map.may_contain(x) { map.rho(x) } else { f64::INFINITY };
            let sample = WeightSample {
                rho: rho.min(RHO_OUTSIDE as f64) as f32,
                gradient: [0.0; 3],
            };
            if sample.is_inside() {
                region_vertices += 1;
                max_weight = max_weight.max(sample.weight());
            }
            samples.push(sample);
        }
        if region_vertices > 0 {
            accumulate_gradients(mesh, &mut samples);
        }
        Weights {
            samples,
            region_vertices,
            max_weight,
        }
    }

    /// One sample per vertex.
    pub fn samples(&self) -> &[WeightSample] {
        &self.samples
    }

    /// Number of vertices strictly inside the region.
    pub fn region_vertices(&self) -> usize {
        self.region_vertices
    }

    /// The largest weight over the vertices (≤ 1; 1 only if a vertex sits on O).
    pub fn max_weight(&self) -> f32 {
        self.max_weight
    }

    /// The largest displacement of any vertex for amplitude m.
    pub fn max_displacement(&self, m: DVec3) -> f64 {
        self.max_weight as f64 * m.length()
    }

    /// Positions displaced by w · m: what the GPU draws, computed on the CPU
    /// for baking, picking on the deformed surface and export.
    pub fn displaced_positions(&self, mesh: &Mesh, m: DVec3) -> Vec<Vec3> {
        let m = m.as_vec3();
        mesh.positions()
            .iter()
            .zip(&self.samples)
            .map(|(p, s)| *p + s.weight() * m)
            .collect()
    }
}

/// Area-weighted average of the per-triangle gradients of the piecewise
/// linear w, for every vertex touching a triangle with a vertex inside.
///
/// On a triangle with unit normal n̂ and the edge e_i opposite vertex i,
/// A ∇w = ½ Σ w_i (n̂ × e_i); dividing the sum of A ∇w over the triangles
/// around a vertex by the sum of their areas gives the average.
fn accumulate_gradients(mesh: &Mesh, samples: &mut [WeightSample]) {
    let positions = mesh.positions();
    let mut touched = vec![false; samples.len()];
    let mut sums = vec![Vec3::ZERO; samples.len()];
    for &[a, b, c] in mesh.triangles() {
        let (ia, ib, ic) = (a as usize, b as usize, c as usize);
        if !(samples[ia].is_inside() || samples[ib].is_inside() || samples[ic].is_inside()) {
            continue;
        }
        let (pa, pb, pc) = (positions[ia], positions[ib], positions[ic]);
        let Some(n) = (pb - pa).cross(pc - pa).try_normalize() else {
            continue;
        };
        let (wa, wb, wc) = (samples[ia].weight(), samples[ib].weight(), samples[ic].weight());
        let area_gradient = 0.5 * n.cross(wa * (pc - pb) + wb * (pa - pc) + wc * (pb - pa));
        for i in [ia, ib, ic] {
            sums[i] += area_gradient;
            touched[i] = true;
        }
    }
    let areas = mesh.vertex_areas();
    for (i, sample) in samples.iter_mut().enumerate() {
        if touched[i] && areas[i] > 0.0 {
            // vertex_areas holds a third of the surrounding area.
            sample.gradient = (sums[i] / (3.0 * areas[i])).to_array();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::region::{Boundary, Region};
    use crate::surfaces::BuiltinSurface;

    fn square_map(half: f64) -> RadialMap {
        let c = [(-half, -half), (half, -half), (half, half), (-half, half)];
        let b = Boundary::new(c.iter().map(|&(x, y)| DVec2::new(x, y))).unwrap();
        RadialMap::new(&Region::new(b).unwrap())
    }

    #[test]
    fn vertices_outside_get_nothing() {
        let mesh = BuiltinSurface::Plane.tessellate(60);
        let w = Weights::compute(&mesh, mesh.chart().unwrap(), &square_map(1.0));
        for (p, s) in mesh.positions().iter().zip(w.samples()) {
            let norm = p.x.abs().max(p.y.abs());
            if (norm - 1.0).abs() > 1e-4 {
                assert_eq!(s.is_inside(), norm < 1.0, "{p}");
            }
            if p.x.abs().max(p.y.abs()) > 1.2 {
                assert_eq!(*s, WeightSample::OUTSIDE);
            }
        }
        // The grid has a vertex on O, which moves by exactly m.
        assert_eq!(w.max_weight(), 1.0);
        assert_eq!(w.region_vertices(), 19 * 19);
    }

    #[test]
    fn gradient_matches_the_analytic_one_away_from_creases() {
        let mesh = BuiltinSurface::Plane.tessellate(120);
        let map = square_map(2.0);
        let w = Weights::compute(&mesh, mesh.chart().unwrap(), &map);
        let mut checked = 0;
        for (p, s) in mesh.positions().iter().zip(w.samples()) {
            let (x, y) = (p.x as f64, p.y as f64);
            // Inside a sector of the square, ρ = |x| / 2 (here x dominates).
            if x.abs() > 0.5 && x.abs() < 1.8 && y.abs() < x.abs() - 0.2 {
                let rho = x.abs() / 2.0;
                let expected = plate::weight_slope(rho) * x.signum() / 2.0;
                assert!((s.gradient[0] as f64 - expected).abs() < 0.02, "{p}: {:?} vs {expected}", s.gradient);
                assert!(s.gradient[1].abs() < 0.02 && s.gradient[2].abs() < 1e-6);
                checked += 1;
            }
        }
        assert!(checked > 100);
    }

    #[test]
    fn displacement_is_weight_times_m() {
        let mesh = BuiltinSurface::Plane.tessellate(30);
        let w = Weights::compute(&mesh, mesh.chart().unwrap(), &square_map(1.5));
        let m = DVec3::new(0.0, 0.0, 1.70625);
        let moved = w.displaced_positions(&mesh, m);
        for ((p, q), s) in mesh.positions().iter().zip(&moved).zip(w.samples()) {
            assert!(((*q - *p).z - s.weight() * 1.70625).abs() < 1e-6);
        }
        assert!((w.max_displacement(m) - 1.70625).abs() < 1e-6);
    }
}
