//! From a region's disk map to per-vertex weights, and from weights and the
//! plate amplitude m to displaced positions.
//!
//! The weight of a vertex is w = (ρ² − 1)² inside the region
//! ([`crate::plate::disk`]) and 0 outside; its displacement is w · m. Weights
//! depend only on the boundary, m only on the sliders, so the weights are
//! computed once per boundary and a slider change touches none of them.

use crate::geometry::mesh::{Mesh, share_across_seams};
use crate::map::gradient;
use crate::map::radial::RadialMap;
use crate::plate::{self, Amplitude};
use glam::{DVec2, Vec2, Vec3};
use std::ops::Range;

/// ρ stored for vertices outside the region (anything ≥ 1 means outside).
pub const RHO_OUTSIDE: f32 = 2.0;

/// What one vertex needs to be displaced and shaded, laid out for the GPU:
/// the renderer adds `weight` · m to the position (m mirrored where
/// `mirror` is 1) and bends the normal by `gradient`; `rho` draws the disk
/// map's rings and `colour` is what the colour map shows.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct WeightSample {
    /// Disk radius ρ of the vertex; exact below 1, clamped to [`RHO_OUTSIDE`] beyond.
    pub rho: f32,
    /// w: what the amplitude m is multiplied by at this vertex (0 outside).
    pub weight: f32,
    /// The colour map's value, 0 to 1 (w over the largest w, or a difference).
    pub colour: f32,
    /// 1 where the vertex belongs to a mirrored region (a fixed force acts
    /// mirrored there), 0 elsewhere.
    pub mirror: f32,
    /// Surface gradient ∇w in 3D (tangent to the surface), the area-weighted
    /// average of the gradients of w on the triangles around the vertex.
    pub gradient: Vec3,
}

/// One vertex's share of a region, before gradients: what a map or a solve
/// gives for the vertices it covers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Entry {
    /// The vertex.
    pub vertex: u32,
    /// Its disk radius (below 1: inside).
    pub rho: f32,
    /// Its w.
    pub weight: f32,
    /// What the colour map shows there (0 to 1); `None`: w over the largest w.
    pub colour: Option<f32>,
    /// Whether it belongs to a mirrored region.
    pub mirror: bool,
}

impl WeightSample {
    /// A vertex the deformation leaves alone.
    pub const OUTSIDE: WeightSample = WeightSample {
        rho: RHO_OUTSIDE,
        weight: 0.0,
        colour: 0.0,
        mirror: 0.0,
        gradient: Vec3::ZERO,
    };

    /// The sample of a vertex at chart point `x` (gradient still zero).
    #[inline]
    pub fn at(map: &RadialMap, x: Vec2) -> Self {
        Self::in_box(map, x).unwrap_or(WeightSample::OUTSIDE)
    }

    /// [`WeightSample::at`] for a chart point inside the boundary's
    /// bounding box, None (an outside sample) beyond it.
    #[inline]
    fn in_box(map: &RadialMap, x: Vec2) -> Option<Self> {
        let rho = map.rho_in_box(DVec2::new(x.x as f64, x.y as f64))?;
        Some(match rho {
            rho if rho < 1.0 => {
                let weight = plate::weight(rho) as f32;
                WeightSample {
                    rho: rho as f32,
                    weight,
                    colour: weight,
                    mirror: 0.0,
                    gradient: Vec3::ZERO,
                }
            }
            rho => WeightSample {
                rho: rho.min(RHO_OUTSIDE as f64) as f32,
                ..WeightSample::OUTSIDE
            },
        })
    }

    /// w: the vertex moves by w m.
    #[inline]
    pub fn weight(&self) -> f32 {
        self.weight
    }

    /// True when the vertex lies strictly inside the region.
    #[inline]
    pub fn is_inside(&self) -> bool {
        self.rho < 1.0
    }
}

/// Per-vertex weights of one region on one mesh.
#[derive(Debug, Clone)]
pub struct Weights {
    samples: Vec<WeightSample>,
    region_vertices: usize,
    max_weight: f32,
    /// The vertices strictly inside, in increasing order.
    inside: Vec<u32>,
    /// Every sample outside this index range is [`WeightSample::OUTSIDE`]:
    /// the next region on the same mesh rewrites only what lies in it or
    /// in its own bounding box, not the whole mesh.
    dirty: Range<usize>,
    /// Scratch for the gradient pass: the vertices outside the region
    /// whose gradient it set.
    rim: Vec<u32>,
}

/// Equal samples make equal weights, whatever the scratch state.
impl PartialEq for Weights {
    fn eq(&self, other: &Self) -> bool {
        self.samples == other.samples
            && self.region_vertices == other.region_vertices
            && self.max_weight == other.max_weight
            && self.inside == other.inside
    }
}

impl Weights {
    /// No region: every vertex stays where it is.
    pub fn none(vertex_count: usize) -> Self {
        Weights {
            samples: vec![WeightSample::OUTSIDE; vertex_count],
            region_vertices: 0,
            max_weight: 0.0,
            inside: Vec::new(),
            dirty: 0..0,
            rim: Vec::new(),
        }
    }

    /// Every sample [`WeightSample::OUTSIDE`] except, on storage of this
    /// length already, those in the returned range, which the caller
    /// must overwrite or clear.
    fn reset(&mut self, vertex_count: usize) -> Range<usize> {
        if self.samples.len() == vertex_count {
            std::mem::replace(&mut self.dirty, 0..0)
        } else {
            self.samples.clear();
            self.samples.resize(vertex_count, WeightSample::OUTSIDE);
            self.dirty = 0..0;
            0..0
        }
    }

    /// Weights and gradients of every vertex of `mesh`, whose chart
    /// coordinates are `chart` (one per vertex), for the region of `map`.
    ///
    /// Work beyond one cheap pass over the vertices is proportional to the
    /// region: only vertices inside the boundary's bounding box are mapped,
    /// and only triangles around vertices inside the region get gradients.
    pub fn compute(mesh: &Mesh, chart: &[Vec2], map: &RadialMap) -> Self {
        let mut weights = Weights::none(0);
        weights.recompute(mesh, chart, map);
        weights
    }

    /// Weights from what maps or solves gave for the vertices they cover
    /// (every other vertex is outside), with gradients, into this value's
    /// storage. A vertex named twice keeps its first entry; entries with
    /// ρ ≥ 1 are outside. Colours left `None` become w over the largest w
    /// (when every entry leaves it `None`).
    pub fn recompute_from(&mut self, mesh: &Mesh, entries: impl IntoIterator<Item = Entry>) {
        let dirty = self.reset(mesh.vertex_count());
        self.samples[dirty].fill(WeightSample::OUTSIDE);
        let mut inside = std::mem::take(&mut self.inside);
        inside.clear();
        let mut max_weight = 0.0f32;
        let mut custom_colour = false;
        for e in entries {
            let Some(sample) = self.samples.get_mut(e.vertex as usize) else {
                continue;
            };
            if sample.is_inside() || e.rho.is_nan() || e.rho >= 1.0 || !e.weight.is_finite() {
                continue;
            }
            custom_colour |= e.colour.is_some();
            *sample = WeightSample {
                rho: e.rho.max(0.0),
                weight: e.weight,
                colour: e.colour.unwrap_or(0.0),
                mirror: if e.mirror { 1.0 } else { 0.0 },
                gradient: Vec3::ZERO,
            };
            inside.push(e.vertex);
            max_weight = max_weight.max(e.weight.abs());
        }
        inside.sort_unstable();
        let written = match (inside.first(), inside.last()) {
            (Some(&first), Some(&last)) => first as usize..last as usize + 1,
            _ => 0..0,
        };
        self.finish(mesh, inside, max_weight, !custom_colour, written);
    }

    /// The vertices strictly inside, in increasing order.
    pub fn inside(&self) -> &[u32] {
        &self.inside
    }

    /// [`Weights::compute`] into this value's storage: a second region on
    /// the same mesh reuses the buffers instead of allocating (and, for a
    /// large mesh, page-faulting in) fresh ones.
    pub fn recompute(&mut self, mesh: &Mesh, chart: &[Vec2], map: &RadialMap) {
        debug_assert_eq!(chart.len(), mesh.vertex_count());
        let mut inside = std::mem::take(&mut self.inside);
        inside.clear();
        let mut max_weight = 0.0f32;
        // Only a vertex in the boundary's box or in the last region's range
        // is written: the rest of the mesh is read (its chart point), not
        // rewritten.
        let dirty = self.reset(chart.len());
        let (mut lo, mut hi) = (usize::MAX, 0);
        for (i, (&x, sample)) in chart.iter().zip(&mut self.samples).enumerate() {
            match WeightSample::in_box(map, x) {
                Some(found) => {
                    if found.is_inside() {
                        inside.push(i as u32);
                        max_weight = max_weight.max(found.weight());
                    }
                    *sample = found;
                    lo = lo.min(i);
                    hi = i;
                }
                None => {
                    // Written without looking: reading the sample to compare
                    // costs as much as the write, and a branch on it more.
                    if dirty.contains(&i) {
                        *sample = WeightSample::OUTSIDE;
                    }
                }
            }
        }
        let written = if lo > hi { 0..0 } else { lo..hi + 1 };
        self.finish(mesh, inside, max_weight, false, written);
    }

    /// The common end of every computation: seam vertices share their
    /// representative's sample (then the inside list and the largest w are
    /// gathered again), colours become w over the largest w where
    /// `normalise_colour`, and the gradients are accumulated. `written`
    /// holds every sample set so far that may differ from an outside one.
    fn finish(
        &mut self,
        mesh: &Mesh,
        mut inside: Vec<u32>,
        mut max_weight: f32,
        normalise_colour: bool,
        written: Range<usize>,
    ) {
        let (mut lo, mut hi) = (written.start, written.end);
        // A seam point is one point: all its vertices take the
        // representative's sample (their chart coordinates differ by a
        // period, which rounds differently).
        // The inside list and the largest w still hold unless a vertex
        // changes sides or the largest w may change (a seam vertex on the
        // boundary, or at the top): only then is every sample read again,
        // which would otherwise be a second pass over the mesh for every
        // region across a seam.
        let mut rescan = false;
        for &[other, rep] in mesh.seams() {
            let shared = self.samples[rep as usize];
            let sample = &mut self.samples[other as usize];
            if *sample != shared {
                rescan |= sample.is_inside() != shared.is_inside()
                    || (sample.is_inside() && sample.weight.abs() >= max_weight)
                    || (shared.is_inside() && shared.weight.abs() > max_weight);
                *sample = shared;
                lo = lo.min(other as usize);
                hi = hi.max(other as usize + 1);
            }
        }
        if rescan {
            inside.clear();
            max_weight = 0.0;
            for (i, sample) in self.samples.iter().enumerate() {
                if sample.is_inside() {
                    inside.push(i as u32);
                    max_weight = max_weight.max(sample.weight.abs());
                }
            }
        }
        if normalise_colour && max_weight > 0.0 {
            for &v in &inside {
                let sample = &mut self.samples[v as usize];
                sample.colour = sample.weight.abs() / max_weight;
            }
        }
        self.region_vertices = inside.len();
        self.max_weight = max_weight;
        if let Some((first, last)) = self.accumulate_gradients(mesh, &inside) {
            lo = lo.min(first);
            hi = hi.max(last + 1);
        }
        self.dirty = if lo < hi { lo..hi } else { 0..0 };
        self.inside = inside;
    }

    /// Area-weighted average of the per-triangle gradients of the piecewise
    /// linear w, for every vertex of a triangle with a corner inside.
    ///
    /// On a triangle with unit normal n̂ and the edge e_i opposite corner i,
    /// A ∇w = ½ Σ w_i (n̂ × e_i). Each such triangle is visited once, from its
    /// first corner that is inside, and adds A ∇w to its three corners;
    /// dividing by the area around each vertex then gives the average.
    ///
    /// Every gradient is zero on entry. Returns the first and last vertex
    /// whose gradient it set, None for none.
    fn accumulate_gradients(&mut self, mesh: &Mesh, inside: &[u32]) -> Option<(usize, usize)> {
        let positions = mesh.positions();
        let triangles = mesh.triangles();
        let samples = &mut self.samples[..];
        // The vertices outside the region that get a gradient: with the
        // inside list, all that the division below must visit (a vertex
        // may come twice if its sum passes through zero, hence the dedup).
        let rim = &mut self.rim;
        rim.clear();
        // The touched vertices lie in this index range; on a grid it spans
        // only the rows the region covers.
        let (mut lo, mut hi) = (usize::MAX, 0);
        for &vertex in inside {
            let v = vertex as usize;
            for &t in mesh.triangles_around(vertex) {
                let [a, b, c] = triangles[t as usize];
                let (a, b, c) = (a as usize, b as usize, c as usize);
                // Owned by its first corner inside, v or another; v is
                // inside, so when neither a nor b is that corner, c (= v) is.
                // The index comparisons come first: they need no load.
                let owned =
                    a == v || (!samples[a].is_inside() && (b == v || !samples[b].is_inside()));
                if !owned {
                    continue;
                }
                let p = [positions[a], positions[b], positions[c]];
                let w = [samples[a].weight, samples[b].weight, samples[c].weight];
                let Some((area_gradient, _)) = gradient::area_gradient(p, w) else {
                    continue;
                };
                for i in [a, b, c] {
                    let sample = &mut samples[i];
                    if sample.gradient == Vec3::ZERO && !sample.is_inside() {
                        rim.push(i as u32);
                    }
                    sample.gradient += area_gradient;
                }
                lo = lo.min(a.min(b).min(c));
                hi = hi.max(a.max(b).max(c));
            }
        }
        if lo > hi {
            return None;
        }
        // A seam vertex gets the gradient of the triangles on both sides.
        share_across_seams(samples, mesh.seams(), |s| &mut s.gradient);
        for &[other, rep] in mesh.seams() {
            // Sharing leaves both with the same sum.
            if samples[other as usize].gradient != Vec3::ZERO {
                lo = lo.min(other.min(rep) as usize);
                hi = hi.max(other.max(rep) as usize);
                rim.extend(
                    [other, rep]
                        .into_iter()
                        .filter(|&v| !samples[v as usize].is_inside()),
                );
            }
        }
        rim.sort_unstable();
        rim.dedup();
        let areas = mesh.vertex_areas();
        for &v in inside.iter().chain(rim.iter()) {
            let (sample, area) = (&mut samples[v as usize], areas[v as usize]);
            // vertex_areas holds a third of the surrounding area.
            if sample.gradient != Vec3::ZERO && area > 0.0 {
                sample.gradient /= 3.0 * area;
            }
        }
        Some((lo, hi))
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
    pub fn max_displacement(&self, m: f64) -> f64 {
        self.max_weight as f64 * m.abs()
    }

    /// Positions displaced by w m (along each vertex's normal for a normal
    /// load): what the GPU draws, computed on the CPU for export.
    ///
    /// `mirror` is the mirror plane's unit normal (zero for none): a
    /// mirrored vertex takes the mirror image of a fixed m, as on the GPU.
    pub fn displaced_positions(&self, mesh: &Mesh, m: Amplitude, mirror: Vec3) -> Vec<Vec3> {
        let (fixed, along) = match m {
            Amplitude::Fixed(v) => (v.as_vec3(), 0.0),
            Amplitude::Normal(s) => (Vec3::ZERO, s as f32),
        };
        let mirrored = fixed - 2.0 * fixed.dot(mirror) * mirror;
        mesh.positions()
            .iter()
            .zip(mesh.normals())
            .zip(&self.samples)
            .map(|((p, n), s)| {
                let m = if s.mirror > 0.5 { mirrored } else { fixed };
                *p + s.weight() * (m + *n * along)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::surfaces::BuiltinSurface;
    use crate::map::region::{Boundary, Region};
    use crate::plate;
    use glam::DVec3;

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
                assert!(
                    (s.gradient.x as f64 - expected).abs() < 0.02,
                    "{p}: {:?} vs {expected}",
                    s.gradient
                );
                assert!(s.gradient.y.abs() < 0.02 && s.gradient.z.abs() < 1e-6);
                checked += 1;
            }
        }
        assert!(checked > 100);
    }

    #[test]
    fn a_region_across_the_seam_lists_what_its_samples_say() {
        use crate::map::outline::Outline;
        let surface = crate::geometry::sculpted::SculptedSurface::new(BuiltinSurface::Sphere, 40);
        let mesh = BuiltinSurface::Sphere.tessellate(40);
        let mut outline = Outline::default();
        for k in 0..16 {
            let t = std::f64::consts::TAU * k as f64 / 16.0;
            outline.push_chart(&surface, DVec2::new(0.9 * t.cos(), 0.2 + 0.6 * t.sin()));
        }
        let chart = outline.region(Some(&surface), &mesh).unwrap();
        let w = Weights::compute(&mesh, mesh.chart().unwrap(), chart.radial.as_ref().unwrap());
        let samples = w.samples();
        let inside: Vec<u32> = (0..samples.len() as u32)
            .filter(|&v| samples[v as usize].is_inside())
            .collect();
        assert!(inside.len() > 50);
        assert_eq!(w.inside(), &inside[..]);
        assert_eq!(w.region_vertices(), inside.len());
        let largest = inside
            .iter()
            .map(|&v| samples[v as usize].weight)
            .fold(0.0f32, f32::max);
        assert_eq!(w.max_weight(), largest);
        // Both sides of the seam hold the same sample.
        let crossing = mesh
            .seams()
            .iter()
            .filter(|[other, rep]| {
                let (a, b) = (samples[*other as usize], samples[*rep as usize]);
                assert_eq!(a, b);
                a.is_inside()
            })
            .count();
        assert!(crossing > 0);
    }

    #[test]
    fn a_second_region_on_reused_storage_equals_a_fresh_one() {
        let mesh = BuiltinSurface::Plane.tessellate(60);
        let chart = mesh.chart().unwrap();
        let (large, small) = (square_map(2.0), square_map(0.5));
        let mut reused = Weights::compute(&mesh, chart, &large);
        reused.recompute(&mesh, chart, &small);
        let fresh = Weights::compute(&mesh, chart, &small);
        assert_eq!(reused, fresh);
        assert_eq!(reused.samples()[0], WeightSample::OUTSIDE);
        assert!(fresh.region_vertices() > 0);
        // And back to the large one, and to entries given one by one.
        reused.recompute(&mesh, chart, &large);
        assert_eq!(reused, Weights::compute(&mesh, chart, &large));
        let entry = Entry {
            vertex: 5,
            rho: 0.5,
            weight: 0.5625,
            colour: None,
            mirror: false,
        };
        reused.recompute_from(&mesh, [entry]);
        let mut single = Weights::none(mesh.vertex_count());
        single.recompute_from(&mesh, [entry]);
        assert_eq!(reused, single);
        assert_eq!(reused.inside(), &[5]);
        assert_eq!(reused.samples()[2000], WeightSample::OUTSIDE);
    }

    #[test]
    fn displacement_is_weight_times_m() {
        let mesh = BuiltinSurface::Plane.tessellate(30);
        let w = Weights::compute(&mesh, mesh.chart().unwrap(), &square_map(1.5));
        let m = DVec3::new(0.0, 0.0, 1.70625);
        let moved = w.displaced_positions(&mesh, Amplitude::Fixed(m), Vec3::ZERO);
        for ((p, q), s) in mesh.positions().iter().zip(&moved).zip(w.samples()) {
            assert!(((*q - *p).z - s.weight() * 1.70625).abs() < 1e-6);
        }
        assert!((w.max_displacement(m.z) - 1.70625).abs() < 1e-6);
    }
}
