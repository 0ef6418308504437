//! Closing the drawn boundary into a region: its chart and disk map, the
//! mirror image, the refinement of a small region on a coarse mesh (put in
//! place for the region and taken back when it goes), the display vertices
//! each part covers and their weights. Like every edit, a refused close
//! leaves the scene as it was.

use super::region::{self, ClosedRegion, RegionPart};
use crate::geometry::mesh::Mesh;
use crate::geometry::metric;
use crate::geometry::mirror::{Axis, MirrorPlane};
use crate::geometry::pick;
use crate::geometry::refine::{self, Refinement};
use crate::geometry::surfaces::Parametrization;
use crate::map::outline::{self, Outline, RegionChart, Trace};
use crate::map::weights::Weights;
use crate::scene::{MapChoice, MapKind, Model, Scene, SceneError, Shading};
use glam::DVec2;

impl Scene {
    /// Closes the boundary from the last point to the first and computes
    /// the region's weights (and, with the mirror on, its mirror image's).
    /// A region the paper's map cannot take gets a harmonic one (map
    /// "auto"); what needs a solve is solved at once where this build has
    /// the solver, else handed out by [`Scene::jobs`]. On failure the open
    /// boundary stays as it was.
    pub fn close(&mut self) -> Result<(), SceneError> {
        // Back to the mesh the boundary was drawn on, if a refined region
        // shows; a refused close (again, after a map or mirror change) puts
        // the refined mesh back under the region that still shows.
        let shown = self.unrefine();
        let result = self.close_on_drawn_mesh();
        if let (Err(_), Some((refinement, refined)), Some(region)) =
            (&result, shown, self.closed.as_mut())
        {
            let original = std::mem::replace(&mut self.mesh, refined);
            region.refinement = Some((refinement, original));
            self.mesh_generation += 1;
            self.spare = None;
        }
        result
    }

    fn close_on_drawn_mesh(&mut self) -> Result<(), SceneError> {
        let chart = self.outline.region(self.sculpted(), &self.mesh)?;
        let mut charts = vec![(chart, false)];
        if let Some(axis) = self.settings.mirror {
            charts.push((self.mirrored_chart(axis)?, true));
        }
        let refined = self.refine_for(&mut charts)?;
        let result = self.close_charts(charts, refined.is_some());
        match (result, refined) {
            (Ok(()), Some(refined)) => {
                if let Some(region) = &mut self.closed {
                    region.refinement = Some(refined);
                }
                Ok(())
            }
            (Ok(()), None) => Ok(()),
            (Err(e), Some((_, original))) => {
                self.replace_mesh(original);
                Err(e)
            }
            (Err(e), None) => Err(e),
        }
    }

    /// On an imported mesh, where the region holds fewer vertices than the
    /// refinement asks for: splits its triangles (and closes the ring round
    /// them), puts the refined mesh in place and redraws `charts` on it;
    /// returns the refinement and the mesh as it was.
    fn refine_for(
        &mut self,
        charts: &mut [(RegionChart, bool)],
    ) -> Result<Option<(Refinement, Mesh)>, SceneError> {
        let Some(target) = self.settings.refine.target() else {
            return Ok(None);
        };
        let mut faces: Vec<u32> = charts
            .iter()
            .filter_map(|(c, _)| c.faces.as_ref())
            .flatten()
            .copied()
            .collect();
        if faces.is_empty() || self.sculpted().is_some() {
            return Ok(None);
        }
        faces.sort_unstable();
        faces.dedup();
        let vertices = self.mesh.corners_of(&faces).len();
        let levels = refine::levels_for(vertices / charts.len(), target);
        let Some(refinement) = Refinement::new(&self.mesh, &faces, levels) else {
            return Ok(None);
        };
        let refined = refinement
            .apply(&self.mesh)
            .map_err(|e| SceneError::Solve(format!("refining the region: {e}")))?;
        let original = std::mem::replace(&mut self.mesh, refined);
        for (chart, _) in charts.iter_mut() {
            let (Trace::Vertices(loop_), Some(corners)) = (&chart.trace, &chart.corners) else {
                continue;
            };
            let n = loop_.len();
            let finer: Vec<u32> = (0..n)
                .flat_map(|i| {
                    let along = refinement.edge(loop_[i], loop_[(i + 1) % n]);
                    along[..along.len() - 1].to_vec()
                })
                .collect();
            match outline::region_on_mesh(&self.mesh, finer, corners) {
                Ok(mut finer_chart) => {
                    // Drawn again after an apply as the visitor drew it.
                    finer_chart.trace = chart.trace.clone();
                    *chart = finer_chart;
                }
                Err(e) => {
                    self.mesh = original;
                    return Err(e.into());
                }
            }
        }
        self.mesh_generation += 1;
        Ok(Some((refinement, original)))
    }

    /// The mesh before a closed region's refinement, back in place.
    /// Puts back the mesh a refined region was drawn on; returns the
    /// refinement and the refined mesh, if there was one.
    pub(super) fn unrefine(&mut self) -> Option<(Refinement, Mesh)> {
        let (refinement, original) = self.closed.as_mut()?.refinement.take()?;
        let refined = std::mem::replace(&mut self.mesh, original);
        self.mesh_generation += 1;
        self.spare = None;
        Some((refinement, refined))
    }

    fn close_charts(
        &mut self,
        charts: Vec<(RegionChart, bool)>,
        refined: bool,
    ) -> Result<(), SceneError> {
        let single = charts.len() == 1;
        let mut parts = Vec::with_capacity(charts.len());
        let mut dense = None;
        // The buffers of a region no longer shown: the weights are written
        // into them rather than into fresh ones, which a large mesh would
        // page-fault in (most of a close's time at a million vertices).
        let mut buffers = self.spare.take();
        for (chart, mirrored) in charts {
            let (part, weights) = match self.part(chart, mirrored, &mut buffers) {
                Ok(found) => found,
                Err(e) => {
                    self.spare = buffers;
                    return Err(e);
                }
            };
            parts.push(part);
            match weights {
                Some(weights) if single => dense = Some(weights),
                Some(weights) => buffers = Some(weights),
                None => {}
            }
        }
        self.spare = buffers;
        if let [a, b] = &parts[..] {
            let shared = overlap(&a.targets, &b.targets);
            if shared > 0 {
                return Err(SceneError::MirrorOverlaps(shared));
            }
        }
        // Closing again (a repeated Enter) recomputes into the same buffers.
        self.open();
        if refined {
            // The buffers were for the mesh before its refinement.
            self.spare = None;
        }
        self.generation += 1;
        // The paper's weights of one radial region are the ones its map
        // just gave: no second pass over the mesh.
        // (Clamped: the map's weights are the clamped closed form's.)
        let fast = self.settings.model == Model::Paper
            && self.settings.shading == Shading::Displacement
            && self.settings.edge == crate::plate::Edge::Clamped;
        let (weights, fresh) = match dense.filter(|_| fast) {
            Some(weights) => (weights, false),
            None => (self.spare.take().unwrap_or_else(|| Weights::none(0)), true),
        };
        let mut region = ClosedRegion {
            parts,
            weights,
            generation: self.generation,
            shown: Model::Paper,
            refinement: None,
            summary: Default::default(),
        };
        let plan = self.plan();
        if fresh {
            region.reweigh(&self.mesh, &plan);
        } else {
            region.summarise(&plan);
        }
        let empty = region.parts.iter().any(|p| p.targets.is_empty())
            || (!region.solving(&plan) && region.weights.region_vertices() == 0);
        if empty {
            self.spare = Some(region.weights);
            return Err(SceneError::EmptyRegion);
        }
        self.closed = Some(region);
        self.solve_inline()
    }

    /// One part of a region: its map, the display vertices it covers and,
    /// for the radial map, ρ there at once (with the paper's weights of the
    /// whole mesh, which a region of one radial part shows as they are).
    ///
    /// `buffers` are recycled weights: taken for the paper's weights
    /// returned, used and given back for a mirror image's.
    fn part(
        &self,
        chart: RegionChart,
        mirrored: bool,
        buffers: &mut Option<Weights>,
    ) -> Result<(RegionPart, Option<Weights>), SceneError> {
        let kind = match (self.settings.map, &chart.radial) {
            (MapChoice::Radial, Err(e)) => return Err(SceneError::from(e.clone())),
            (MapChoice::Radial, Ok(_)) | (MapChoice::Auto, Ok(_)) => MapKind::Radial,
            (MapChoice::Harmonic, _) | (MapChoice::Auto, Err(_)) => MapKind::Harmonic,
        };
        let vertex_chart = chart.vertex_chart_on(&self.mesh);
        let mut dense = None;
        if let (MapKind::Radial, Ok(map)) = (kind, &chart.radial)
            && !mirrored
        {
            let mut weights = buffers.take().unwrap_or_else(|| Weights::none(0));
            weights.recompute(&self.mesh, vertex_chart, map);
            dense = Some(weights);
        }
        let (targets, target_chart, rho) = match (&chart.faces, kind, &chart.radial) {
            // A mesh region covers its own triangles' vertices.
            (Some(faces), _, radial) => {
                let vertices = self.mesh.corners_of(faces);
                let points: Vec<DVec2> = vertices
                    .iter()
                    .map(|&v| vertex_chart[v as usize].as_dvec2())
                    .collect();
                let rho = match (kind, radial) {
                    (MapKind::Radial, Ok(map)) => {
                        Some(points.iter().map(|&p| map.rho(p).min(2.0) as f32).collect())
                    }
                    _ => None,
                };
                (vertices, Some(points), rho)
            }
            (None, MapKind::Radial, Ok(map)) => match &dense {
                Some(weights) => radial_targets(weights),
                None => {
                    let mut weights = buffers.take().unwrap_or_else(|| Weights::none(0));
                    weights.recompute(&self.mesh, vertex_chart, map);
                    let found = radial_targets(&weights);
                    *buffers = Some(weights);
                    found
                }
            },
            (None, _, _) => {
                let (targets, points) = region::chart_targets(&chart, vertex_chart);
                (targets, Some(points), None)
            }
        };
        let centre_chart = chart.centroid_chart;
        let estimate = match self.sculpted() {
            Some(surface) if !surface.is_flat() => {
                let measure = |a: DVec2, b: DVec2| metric::segment_length(surface, a, b);
                region::estimate_for(&chart, centre_chart, Some(&measure))
            }
            _ => region::estimate_for(&chart, centre_chart, None),
        };
        let part = RegionPart {
            chart,
            kind,
            mirrored,
            targets,
            target_chart,
            rho,
            harmonic: None,
            exact: None,
            large: None,
            field: None,
            exact_centre: None,
            estimate,
            failure: None,
        };
        Ok((part, dense))
    }

    /// The mirror image of the current boundary's region across `axis`.
    fn mirrored_chart(&self, axis: Axis) -> Result<RegionChart, SceneError> {
        match self.sculpted() {
            Some(surface) => {
                let mirror = surface
                    .base()
                    .mirror_chart(axis)
                    .map_err(SceneError::Mirror)?;
                let mut outline = Outline::default();
                for p in self.outline.points() {
                    if let Some(drawn_chart) = p.chart {
                        outline.push_chart(surface, mirror(drawn_chart));
                    }
                }
                Ok(outline.region(Some(surface), &self.mesh)?)
            }
            None => {
                let (lo, hi) = self.mesh.bounds();
                let plane = MirrorPlane::for_box(lo.as_dvec3(), hi.as_dvec3(), Some(axis));
                let mut outline = Outline::default();
                for p in self.outline.points() {
                    let image_point = plane.point(p.position.as_dvec3()).as_vec3();
                    outline
                        .push_vertex(&self.mesh, pick::closest_point(&self.mesh, image_point))?;
                }
                Ok(outline.region(None, &self.mesh)?)
            }
        }
    }
}

/// How many vertices two sorted lists share.
fn overlap(a: &[u32], b: &[u32]) -> usize {
    let (mut i, mut j, mut shared) = (0, 0, 0);
    while i < a.len() && j < b.len() {
        match a[i].cmp(&b[j]) {
            std::cmp::Ordering::Less => i += 1,
            std::cmp::Ordering::Greater => j += 1,
            std::cmp::Ordering::Equal => {
                shared += 1;
                i += 1;
                j += 1;
            }
        }
    }
    shared
}

/// The display vertices a radial part covers (those its weights put
/// inside), with ρ there; their chart points are left to
/// [`RegionPart::target_charts`].
fn radial_targets(weights: &Weights) -> (Vec<u32>, Option<Vec<DVec2>>, Option<Vec<f32>>) {
    let inside = weights.inside().to_vec();
    let samples = weights.samples();
    let rho = inside.iter().map(|&v| samples[v as usize].rho).collect();
    (inside, None, Some(rho))
}
