//! The boundary as the visitor draws it, and the region it closes into.
//!
//! On a parametric surface the points live in its (s, t) chart and the
//! curve between two of them is the straight chart segment; the region's
//! map is measured on the surface. On a mesh without parameters the points
//! are mesh vertices, the curve between two is the shortest path along
//! edges, and the region is the side of the loop that holds its centre,
//! charted by projection ([`crate::map::mesh_region`]).

use crate::geometry::mesh::Mesh;
use crate::geometry::metric;
use crate::geometry::periodic::{Periods, nearest_copy};
use crate::geometry::pick::SurfacePoint;
use crate::geometry::sculpted::SculptedSurface;
use crate::geometry::surfaces::Parametrization;
use crate::map::mesh_region::{self, MeshRegionError, Plane};
use crate::map::radial::RadialMap;
use crate::map::region::{Boundary, Region, RegionError};
use glam::{DVec2, DVec3, Vec2, Vec3};

/// Why a boundary cannot be drawn or closed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OutlineError {
    /// The chart polygon is unusable.
    #[error("{0}")]
    Region(#[from] RegionError),
    /// The loop on a mesh is unusable.
    #[error("{0}")]
    Mesh(#[from] MeshRegionError),
    /// The boundary winds round a periodic chart coordinate.
    #[error("{0}")]
    WrapsAround(String),
}

/// Segments drawn per chart edge so that it follows a curved surface.
const SAMPLES_PER_EDGE: usize = 24;

/// A closed boundary's region in its chart, ready for a disk map: the
/// paper's radial one where it is star-shaped from its centroid, else a
/// harmonic one (solved elsewhere, on the region's own triangulation).
#[derive(Debug, Clone)]
pub struct RegionChart {
    /// The boundary polygon in the chart (arc length measured on the surface).
    pub boundary: Boundary,
    /// The area centroid in the chart (area measured on the surface).
    pub centroid_chart: DVec2,
    /// The paper's radial map, or why the region has none (it is not
    /// star-shaped from its centroid: a U, a C).
    pub radial: Result<RadialMap, RegionError>,
    /// The chart's periods (a wrapping chart).
    pub periods: Periods,
    /// Per-vertex chart coordinates for the weights, when they are not the
    /// mesh's own chart (a projection chart on an imported mesh).
    pub vertex_chart: Option<Vec<Vec2>>,
    /// The centroid on the surface.
    pub centre_point: DVec3,
    /// The surface normal there.
    pub centre_normal: DVec3,
    /// The projection plane, on a mesh without parameters.
    pub plane: Option<Plane>,
    /// The boundary as it was drawn, for drawing it again after an apply.
    pub trace: Trace,
    /// On a mesh: the triangles inside the loop.
    pub faces: Option<Vec<u32>>,
    /// On a mesh: the clicked vertices the loop runs through.
    pub corners: Option<Vec<u32>>,
}

impl RegionChart {
    /// The display vertices' chart points the region was drawn with: its
    /// own projection on an imported mesh, else the mesh's chart (empty
    /// for a mesh with neither).
    pub fn vertex_chart_on<'a>(&'a self, mesh: &'a Mesh) -> &'a [Vec2] {
        self.vertex_chart
            .as_deref()
            .or(mesh.chart())
            .unwrap_or_default()
    }
}

/// A boundary as drawn: chart points, or mesh vertices.
#[derive(Debug, Clone, PartialEq)]
pub enum Trace {
    /// A closed chart polygon on a parametric surface.
    Chart(Vec<DVec2>),
    /// A closed loop of mesh vertices.
    Vertices(Vec<u32>),
}

impl Trace {
    /// The closed trace as a polyline on the surface as it is now.
    pub fn polyline(&self, surface: Option<&SculptedSurface>, mesh: &Mesh) -> Vec<Vec3> {
        match (self, surface) {
            (Trace::Chart(chart), Some(surface)) => chart_polyline(surface, chart, true),
            (Trace::Vertices(loop_), _) => {
                let mut line: Vec<Vec3> = loop_
                    .iter()
                    .map(|&v| mesh.positions()[v as usize])
                    .collect();
                line.extend(line.first().copied());
                line
            }
            (Trace::Chart(_), None) => Vec::new(),
        }
    }
}

/// One clicked point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryPoint {
    /// Where it lies in the surface's chart (parametric surfaces); on a
    /// chart that wraps round, the copy nearest the previous point.
    pub chart: Option<DVec2>,
    /// The mesh vertex it snapped to (meshes without parameters).
    pub vertex: Option<u32>,
    /// Where it lies in space.
    pub position: Vec3,
}

/// The points placed so far and the curve through them.
#[derive(Debug, Clone, Default)]
pub struct Outline {
    points: Vec<BoundaryPoint>,
    /// On a mesh: the edge path from each point to the next (excluding its
    /// start, including its end).
    paths: Vec<Vec<u32>>,
}

impl Outline {
    /// The points.
    pub fn points(&self) -> &[BoundaryPoint] {
        &self.points
    }

    /// Removes every point.
    pub fn clear(&mut self) {
        self.points.clear();
        self.paths.clear();
    }

    /// Removes the last point; false if there was none.
    pub fn pop(&mut self) -> bool {
        self.paths.truncate(self.points.len().saturating_sub(2));
        self.points.pop().is_some()
    }

    /// Adds a chart point on a parametric surface.
    pub fn push_chart(&mut self, surface: &SculptedSurface, chart: DVec2) {
        let chart = match self.points.last().and_then(|p| p.chart) {
            Some(last) => nearest_copy(chart, last, surface.periods()),
            None => chart,
        };
        self.points.push(BoundaryPoint {
            chart: Some(chart),
            vertex: None,
            position: surface.point(chart).as_vec3(),
        });
    }

    /// Adds a mesh point, snapped to the hit triangle's nearest corner and
    /// joined to the previous point along edges. A click on the previous
    /// point adds nothing.
    pub fn push_vertex(&mut self, mesh: &Mesh, hit: SurfacePoint) -> Result<(), OutlineError> {
        let corners = mesh.triangles()[hit.triangle as usize];
        let vertex = corners[hit.barycentric.max_position()];
        if let Some(last) = self.points.last().and_then(|p| p.vertex) {
            if last == vertex {
                return Ok(());
            }
            let path = mesh_region::shortest_path(mesh, last, vertex)?;
            self.paths.push(path[1..].to_vec());
        }
        self.points.push(BoundaryPoint {
            chart: None,
            vertex: Some(vertex),
            position: mesh.positions()[vertex as usize],
        });
        Ok(())
    }

    /// The curve as a polyline on the surface; closed back to the first
    /// point if `closed`.
    pub fn polyline(
        &self,
        surface: Option<&SculptedSurface>,
        mesh: &Mesh,
        closed: bool,
    ) -> Vec<Vec3> {
        match surface {
            Some(surface) => {
                let chart: Vec<DVec2> = self.points.iter().filter_map(|p| p.chart).collect();
                chart_polyline(surface, &chart, closed)
            }
            None => {
                let Some(first) = self.points.first() else {
                    return Vec::new();
                };
                let mut line = vec![first.position];
                for path in &self.paths {
                    line.extend(path.iter().map(|&v| mesh.positions()[v as usize]));
                }
                if closed && let Ok(back) = self.closing_path(mesh) {
                    line.extend(back.iter().map(|&v| mesh.positions()[v as usize]));
                }
                line
            }
        }
    }

    fn closing_path(&self, mesh: &Mesh) -> Result<Vec<u32>, OutlineError> {
        let (Some(first), Some(last)) = (self.points.first(), self.points.last()) else {
            return Ok(Vec::new());
        };
        let (Some(a), Some(b)) = (last.vertex, first.vertex) else {
            return Ok(Vec::new());
        };
        Ok(mesh_region::shortest_path(mesh, a, b)?[1..].to_vec())
    }

    /// The region the points close into (last point back to the first), on
    /// a parametric surface if `surface` is given, else on the mesh.
    pub fn region(
        &self,
        surface: Option<&SculptedSurface>,
        mesh: &Mesh,
    ) -> Result<RegionChart, OutlineError> {
        match surface {
            Some(surface) => {
                let chart: Vec<DVec2> = self.points.iter().filter_map(|p| p.chart).collect();
                chart_region(surface, &chart)
            }
            None => {
                if self.points.len() < 3 {
                    return Err(RegionError::TooFewPoints(self.points.len()).into());
                }
                let mut loop_: Vec<u32> = self
                    .points
                    .iter()
                    .take(1)
                    .filter_map(|p| p.vertex)
                    .collect();
                for path in &self.paths {
                    loop_.extend_from_slice(path);
                }
                let back = self.closing_path(mesh)?;
                loop_.extend_from_slice(&back[..back.len().saturating_sub(1)]);
                let corners: Vec<u32> = self.points.iter().filter_map(|p| p.vertex).collect();
                region_on_mesh(mesh, loop_, &corners)
            }
        }
    }
}

/// A chart polygon (consecutive points at nearest copies) drawn on the
/// surface, each edge sampled so that it follows the surface.
pub fn chart_polyline(surface: &SculptedSurface, chart: &[DVec2], closed: bool) -> Vec<Vec3> {
    let n = chart.len();
    let edges = if closed { n } else { n.saturating_sub(1) };
    let mut line = Vec::with_capacity(edges * SAMPLES_PER_EDGE + 1);
    for i in 0..edges {
        let a = chart[i];
        let b = nearest_copy(chart[(i + 1) % n], a, surface.periods());
        for k in 0..SAMPLES_PER_EDGE {
            line.push(
                surface
                    .point(a.lerp(b, k as f64 / SAMPLES_PER_EDGE as f64))
                    .as_vec3(),
            );
        }
    }
    let end = if closed { 0 } else { n.wrapping_sub(1) };
    if let Some(last) = chart.get(end) {
        line.push(surface.point(*last).as_vec3());
    }
    line
}

/// The region inside a closed chart polygon, with arc length, centre and ρ
/// measured on `surface` unless it is flat.
fn chart_region(surface: &SculptedSurface, chart: &[DVec2]) -> Result<RegionChart, OutlineError> {
    let periods = surface.periods();
    if let (Some(first), Some(last)) = (chart.first(), chart.last()) {
        // Closing from the last point back to the first must land on the
        // first point itself, not a copy a period away: otherwise the loop
        // winds round the chart.
        let back = nearest_copy(*first, *last, periods);
        for axis in 0..2 {
            if (back[axis] - first[axis]).abs() > 1e-9 {
                return Err(OutlineError::WrapsAround(surface.base().wrap_message(axis)));
            }
        }
    }
    let boundary = Boundary::new(chart.iter().copied())?;
    let (boundary, centre) = if surface.is_flat() {
        let centre = boundary.area_centroid();
        (boundary, centre)
    } else {
        let points = boundary.points();
        let lengths = (0..points.len())
            .map(|i| metric::segment_length(surface, points[i], points[(i + 1) % points.len()]))
            .collect();
        let (centre, _) = metric::area_centroid(surface, points);
        (boundary.remeasured(lengths)?, centre)
    };
    let trace = Trace::Chart(boundary.points().to_vec());
    let radial = Region::with_centre(boundary.clone(), centre).map(|region| {
        let map = RadialMap::new(&region).with_periods(periods);
        if surface.is_flat() {
            map
        } else {
            map.measured_on(surface)
        }
    });
    Ok(RegionChart {
        centre_point: surface.point(centre),
        centre_normal: metric::normal(surface, centre),
        boundary,
        centroid_chart: centre,
        radial,
        periods,
        vertex_chart: None,
        plane: None,
        trace,
        faces: None,
        corners: None,
    })
}

/// The region inside a closed loop of mesh vertices (consecutive vertices
/// joined by edges) through the clicked `corners`.
pub fn region_on_mesh(
    mesh: &Mesh,
    loop_: Vec<u32>,
    corners: &[u32],
) -> Result<RegionChart, OutlineError> {
    let found = mesh_region::region(mesh, &loop_, corners)?;
    let boundary = Boundary::new(found.polygon.iter().copied())?;
    let radial =
        Region::with_centre(boundary.clone(), found.centre_chart).map(|r| RadialMap::new(&r));
    Ok(RegionChart {
        boundary,
        centroid_chart: found.centre_chart,
        radial,
        periods: [None, None],
        vertex_chart: Some(found.chart),
        centre_point: found.centre_point,
        centre_normal: found.centre_normal,
        plane: Some(found.plane),
        trace: Trace::Vertices(loop_),
        faces: Some(found.faces),
        corners: Some(corners.to_vec()),
    })
}
