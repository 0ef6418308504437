//! What a solve is asked and what it answers, as plain data that can cross
//! to a Web Worker and back ([`RegionJob::encode`], [`RegionSolution::decode`]).
//!
//! A job names the region's domain — a chart polygon on a (sculpted)
//! parametric surface, to be triangulated and lifted, or an imported mesh's
//! own triangles with the loop as boundary — what to compute (the harmonic
//! map, the exact plate), and the display vertices to evaluate the answer
//! at. The answer carries the values there, the solve mesh with its values
//! (a field the scene reads anywhere: queries, the profile), and what the
//! teaching views draw.

use super::wire::{Reader, WireError, Writer};
use crate::geometry::locate::Locator;
use crate::geometry::sculpted::SculptedSurface;
use crate::geometry::surfaces::BuiltinSurface;
use crate::plate::{Dab, Edge, InPlane, PaintedLoad};
use glam::{DVec2, DVec3};

/// Solve vertices of a chart domain when nobody says: the exact plate's
/// maxima are within 0.1 % of the references there (docs/method.md), and a
/// solve takes a few tenths of a second in the browser's worker.
pub const DEFAULT_SOLVE_VERTICES: u32 = 20_000;

/// The most solve vertices a job may ask for.
pub const MAX_SOLVE_VERTICES: u32 = 1_000_000;

/// Where a region lives.
#[derive(Debug, Clone)]
pub enum Domain {
    /// A closed polygon in a parametric surface's chart (consecutive
    /// points at nearest copies on a wrapping chart), meshed conformingly
    /// and lifted by the surface.
    Chart {
        /// The polygon, in the order it was drawn.
        polygon: Vec<DVec2>,
        /// The surface with what has been applied to it.
        surface: SculptedSurface,
    },
    /// A region of an imported mesh: its own vertices and triangles.
    Mesh {
        /// Positions of the region's vertices.
        positions: Vec<DVec3>,
        /// Its triangles, indices into `positions`.
        triangles: Vec<[u32; 3]>,
        /// The boundary loop, from the first point drawn, in drawing order.
        boundary: Vec<u32>,
        /// Each vertex's point in the region's projection chart.
        chart: Vec<DVec2>,
    },
}

/// One region to solve on.
#[derive(Debug, Clone)]
pub struct RegionJob {
    /// Which boundary this is for: an answer for an older one is dropped.
    pub generation: u64,
    /// Which part of the region (the drawn one, or its mirror image).
    pub part: u32,
    /// Compute the harmonic disk map.
    pub harmonic: bool,
    /// Compute the exact plate.
    pub exact: bool,
    /// Where.
    pub domain: Domain,
    /// Chart points of the display vertices to evaluate at (a chart
    /// domain); a mesh domain is evaluated at its own vertices.
    pub targets: Vec<DVec2>,
    /// Vertices of the solve mesh of a chart domain.
    pub solve_vertices: u32,
    /// How the plate is held (the exact and the large plate).
    pub support: SupportSpec,
    /// Solve the large-deflection plate too, with these parameters.
    pub large: Option<LargeSpec>,
    /// The load's shape (uniform, or painted), for the exact plate and
    /// the large one alike.
    pub paint: PaintedLoad,
}

/// How a solve holds the plate: what the linear plate's φ depends on
/// besides the mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SupportSpec {
    /// Clamped or simply supported.
    pub edge: Edge,
    /// Read the boundary as a sampled smooth curve (its curvature enters
    /// a simply supported edge's moment condition), not as a polygon
    /// whose corners are real (docs/method.md).
    pub smooth: bool,
    /// μ: a simply supported smooth edge's condition, and the moments.
    pub poisson_ratio: f64,
}

impl Default for SupportSpec {
    fn default() -> Self {
        Self {
            edge: Edge::Clamped,
            smooth: false,
            poisson_ratio: 0.3,
        }
    }
}

impl SupportSpec {
    /// Whether a linear answer solved for `self` still holds for `now`:
    /// the clamped φ does not depend on μ (only its moments do, which
    /// are then read at the μ solved for), the simply supported one
    /// does on a smooth edge.
    pub fn linear_holds_for(&self, now: &SupportSpec) -> bool {
        self.edge == now.edge
            && self.smooth == now.smooth
            && (self.edge == Edge::Clamped || self.poisson_ratio == now.poisson_ratio)
    }
}

/// What the large-deflection plate needs beyond the support: it is not
/// linear in the load, so every parameter is the solve's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LargeSpec {
    /// Young's modulus E.
    pub youngs_modulus: f64,
    /// Thickness h.
    pub thickness: f64,
    /// The pressure along `axis` (negative pushes).
    pub load: f64,
    /// The direction the load acts along at the region (a unit vector):
    /// the plate's plane is the one across the solve mesh's mean normal,
    /// turned towards it.
    pub axis: DVec3,
    /// How the edge holds the plate in its plane.
    pub in_plane: InPlane,
    /// The painted load's [`PaintedLoad::key`] (its dabs are the job's):
    /// the large plate is not linear in the load's shape either.
    pub paint: u64,
}

/// The solve mesh in its chart, with which the scene reads the answer at
/// any chart point.
#[derive(Debug, Clone, PartialEq)]
pub struct Field {
    /// Chart points of the solve mesh's vertices.
    pub chart: Vec<DVec2>,
    /// Its triangles.
    pub triangles: Vec<[u32; 3]>,
}

impl Field {
    /// A point locator over the field.
    pub fn locator(&self) -> Locator {
        Locator::new(&self.chart, &self.triangles)
    }
}

/// The harmonic map's answer.
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicAnswer {
    /// Disk point of every target.
    pub targets: Vec<DVec2>,
    /// Disk point of every field vertex.
    pub field: Vec<DVec2>,
    /// The region's centre: the point that maps to the disk's centre, in
    /// the chart and on the surface.
    pub centre_chart: DVec2,
    /// The same on the surface.
    pub centre_point: DVec3,
    /// Chart polylines of the rings ρ = 1/4, 1/2, 3/4 (a ring may come in pieces).
    pub rings: Vec<Vec<Vec<DVec2>>>,
    /// Chart polylines of the rays at disk angles 2πk/8, from the centre out.
    pub rays: Vec<Vec<DVec2>>,
}

/// The exact plate's answer: φ with Δ²φ = 1 and φ = ∂φ/∂n = 0 on the
/// boundary, so that the deflection is (q / D) φ = 64 m φ.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactAnswer {
    /// φ at every target.
    pub targets: Vec<f64>,
    /// φ at every field vertex.
    pub field: Vec<f64>,
    /// The largest φ (refined between vertices).
    pub max: f64,
    /// Where it is, in the chart and on the surface.
    pub max_chart: DVec2,
    /// The same on the surface.
    pub max_at: DVec3,
    /// Vertices of the solve mesh.
    pub vertices: u32,
    /// Seconds the solve took (triangulation to solution), where a clock was given.
    pub seconds: f64,
    /// The support it was solved for.
    pub support: SupportSpec,
    /// The principal bending moment of largest magnitude for a unit load
    /// (q = 1: the moment is q times it), signed (negative: hogging).
    pub moment_max: f64,
    /// Where it is, on the surface.
    pub moment_at: DVec3,
    /// The principal moment of largest magnitude at every target, for a
    /// unit load (signed; the stress view's colours).
    pub moment_targets: Vec<f64>,
    /// The [`PaintedLoad::key`] of the load shape it was solved for (0:
    /// uniform); φ is then the shaped load's over q.
    pub paint: u64,
    /// `∫ (1 + s) dA` over the solve mesh: the total load over q (the
    /// region's area for a uniform load).
    pub load_total: f64,
    /// The largest load factor `1 + s` at a solve vertex (1 when uniform).
    pub load_max: f64,
}

/// The large-deflection plate's answer: the deflection itself (it is not
/// a unit-load field: every parameter is the solve's), along the load's
/// axis.
#[derive(Debug, Clone, PartialEq)]
pub struct LargeAnswer {
    /// w at every target.
    pub targets: Vec<f64>,
    /// w at every field vertex.
    pub field: Vec<f64>,
    /// The largest |w|, signed along the load.
    pub max: f64,
    /// Where it is, in the chart.
    pub max_chart: DVec2,
    /// The same on the surface.
    pub max_at: DVec3,
    /// Newton iterations over all load steps.
    pub newton_steps: u32,
    /// Seconds the solve took, where a clock was given.
    pub seconds: f64,
    /// The largest principal membrane force (force per length) of any
    /// triangle.
    pub membrane_max: f64,
    /// The principal bending moment of largest magnitude (moment per
    /// length: the solve's own load, not a unit one), signed.
    pub moment_max: f64,
    /// The principal moment of largest magnitude at every target, signed.
    pub moment_targets: Vec<f64>,
    /// The support it was solved for.
    pub support: SupportSpec,
    /// The parameters it was solved for.
    pub spec: LargeSpec,
}

/// Everything a job computed.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionSolution {
    /// The job's generation.
    pub generation: u64,
    /// The job's part.
    pub part: u32,
    /// The solve mesh.
    pub field: Field,
    /// The harmonic map, if asked.
    pub harmonic: Option<HarmonicAnswer>,
    /// The exact plate, if asked.
    pub exact: Option<ExactAnswer>,
    /// The large-deflection plate, if asked.
    pub large: Option<LargeAnswer>,
}

/// A job's failure, said for the visitor, with its generation and part.
#[derive(Debug, Clone, PartialEq)]
pub struct SolveFailure {
    /// The job's generation.
    pub generation: u64,
    /// The job's part.
    pub part: u32,
    /// Why.
    pub message: String,
}

// Version 2: the support and the large-deflection plate; version 3 of
// the solution: the moments at the targets (a page and its worker come
// from one build, so no older version is read).
// Version 3 of the job and 4 of the solution: the painted load.
const JOB_MAGIC: &[u8; 4] = b"PSJ3";
const SOLUTION_MAGIC: &[u8; 4] = b"PSS4";

fn write_support(w: &mut Writer, s: &SupportSpec) {
    w.u8(Edge::ALL.iter().position(|e| *e == s.edge).unwrap_or(0) as u8);
    w.u8(u8::from(s.smooth));
    w.f64(s.poisson_ratio);
}

fn read_support(r: &mut Reader<'_>) -> Result<SupportSpec, WireError> {
    let edge = *Edge::ALL
        .get(r.u8()? as usize)
        .ok_or(WireError::Unknown("edge"))?;
    let smooth = match r.u8()? {
        0 => false,
        1 => true,
        _ => return Err(WireError::Unknown("boundary shape")),
    };
    Ok(SupportSpec {
        edge,
        smooth,
        poisson_ratio: r.f64()?,
    })
}

fn write_large_spec(w: &mut Writer, s: &LargeSpec) {
    w.f64(s.youngs_modulus);
    w.f64(s.thickness);
    w.f64(s.load);
    w.dvec3(s.axis);
    w.u8(InPlane::ALL
        .iter()
        .position(|e| *e == s.in_plane)
        .unwrap_or(0) as u8);
    w.u64(s.paint);
}

fn write_paint(w: &mut Writer, paint: &PaintedLoad) {
    let values: Vec<f64> = paint
        .dabs()
        .iter()
        .flat_map(|d| [d.at.x, d.at.y, d.at.z, d.radius, d.amount])
        .collect();
    w.f64s(&values);
}

fn read_paint(r: &mut Reader<'_>) -> Result<PaintedLoad, WireError> {
    let values = r.f64s()?;
    if values.len() % 5 != 0 {
        return Err(WireError::Unknown("painted load"));
    }
    let dabs = values
        .chunks_exact(5)
        .map(|d| Dab {
            at: DVec3::new(d[0], d[1], d[2]),
            radius: d[3],
            amount: d[4],
        })
        .collect();
    PaintedLoad::new(dabs).map_err(|_| WireError::Unknown("painted load"))
}

fn read_large_spec(r: &mut Reader<'_>) -> Result<LargeSpec, WireError> {
    Ok(LargeSpec {
        youngs_modulus: r.f64()?,
        thickness: r.f64()?,
        load: r.f64()?,
        axis: r.dvec3()?,
        in_plane: *InPlane::ALL
            .get(r.u8()? as usize)
            .ok_or(WireError::Unknown("in-plane edge"))?,
        paint: r.u64()?,
    })
}

impl RegionJob {
    /// The job as bytes.
    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer::new();
        for &b in JOB_MAGIC {
            w.u8(b);
        }
        w.u64(self.generation);
        w.u32(self.part);
        w.u8(u8::from(self.harmonic) | u8::from(self.exact) << 1);
        w.u32(self.solve_vertices);
        match &self.domain {
            Domain::Chart { polygon, surface } => {
                w.u8(0);
                w.dvec2s(polygon);
                w.u8(BuiltinSurface::ALL
                    .iter()
                    .position(|s| *s == surface.base())
                    .unwrap_or(0) as u8);
                w.u32(surface.quads() as u32);
                w.u32(surface.applied() as u32);
                match surface.offsets() {
                    Some(offsets) => {
                        w.u8(1);
                        w.vec3s(offsets);
                    }
                    None => w.u8(0),
                }
            }
            Domain::Mesh {
                positions,
                triangles,
                boundary,
                chart,
            } => {
                w.u8(1);
                w.dvec3s(positions);
                w.triangles(triangles);
                w.u32s(boundary);
                w.dvec2s(chart);
            }
        }
        w.dvec2s(&self.targets);
        write_support(&mut w, &self.support);
        match &self.large {
            Some(spec) => {
                w.u8(1);
                write_large_spec(&mut w, spec);
            }
            None => w.u8(0),
        }
        write_paint(&mut w, &self.paint);
        w.finish()
    }

    /// A job from [`RegionJob::encode`]'s bytes.
    pub fn decode(bytes: &[u8]) -> Result<Self, WireError> {
        let mut r = Reader::new(bytes);
        if (0..4).map(|_| r.u8()).collect::<Result<Vec<_>, _>>()? != JOB_MAGIC {
            return Err(WireError::Unknown("not a job"));
        }
        let generation = r.u64()?;
        let part = r.u32()?;
        let wants = r.u8()?;
        let solve_vertices = r.u32()?;
        let domain = match r.u8()? {
            0 => {
                let polygon = r.dvec2s()?;
                let base = *BuiltinSurface::ALL
                    .get(r.u8()? as usize)
                    .ok_or(WireError::Unknown("surface"))?;
                let quads = r.u32()? as usize;
                let applied = r.u32()? as usize;
                let offsets = match r.u8()? {
                    0 => None,
                    1 => Some(r.vec3s()?),
                    _ => return Err(WireError::Unknown("offsets")),
                };
                let surface = SculptedSurface::from_parts(base, quads, offsets, applied)
                    .ok_or(WireError::Unknown("surface grid"))?;
                Domain::Chart { polygon, surface }
            }
            1 => Domain::Mesh {
                positions: r.dvec3s()?,
                triangles: r.triangles()?,
                boundary: r.u32s()?,
                chart: r.dvec2s()?,
            },
            _ => return Err(WireError::Unknown("domain")),
        };
        let targets = r.dvec2s()?;
        let support = read_support(&mut r)?;
        let large = match r.u8()? {
            0 => None,
            1 => Some(read_large_spec(&mut r)?),
            _ => return Err(WireError::Unknown("large")),
        };
        let paint = read_paint(&mut r)?;
        r.end()?;
        Ok(RegionJob {
            generation,
            part,
            harmonic: wants & 1 != 0,
            exact: wants & 2 != 0,
            domain,
            targets,
            solve_vertices,
            support,
            large,
            paint,
        })
    }
}

impl RegionSolution {
    /// The solution as bytes.
    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer::new();
        for &b in SOLUTION_MAGIC {
            w.u8(b);
        }
        w.u64(self.generation);
        w.u32(self.part);
        w.dvec2s(&self.field.chart);
        w.triangles(&self.field.triangles);
        match &self.harmonic {
            Some(h) => {
                w.u8(1);
                w.dvec2s(&h.targets);
                w.dvec2s(&h.field);
                w.dvec2(h.centre_chart);
                w.dvec3(h.centre_point);
                w.len(h.rings.len());
                for ring in &h.rings {
                    w.len(ring.len());
                    for piece in ring {
                        w.dvec2s(piece);
                    }
                }
                w.len(h.rays.len());
                for ray in &h.rays {
                    w.dvec2s(ray);
                }
            }
            None => w.u8(0),
        }
        match &self.exact {
            Some(e) => {
                w.u8(1);
                w.f64s(&e.targets);
                w.f64s(&e.field);
                w.f64(e.max);
                w.dvec2(e.max_chart);
                w.dvec3(e.max_at);
                w.u32(e.vertices);
                w.f64(e.seconds);
                write_support(&mut w, &e.support);
                w.f64(e.moment_max);
                w.dvec3(e.moment_at);
                w.f64s(&e.moment_targets);
                w.u64(e.paint);
                w.f64(e.load_total);
                w.f64(e.load_max);
            }
            None => w.u8(0),
        }
        match &self.large {
            Some(l) => {
                w.u8(1);
                w.f64s(&l.targets);
                w.f64s(&l.field);
                w.f64(l.max);
                w.dvec2(l.max_chart);
                w.dvec3(l.max_at);
                w.u32(l.newton_steps);
                w.f64(l.seconds);
                w.f64(l.membrane_max);
                w.f64(l.moment_max);
                w.f64s(&l.moment_targets);
                write_support(&mut w, &l.support);
                write_large_spec(&mut w, &l.spec);
            }
            None => w.u8(0),
        }
        w.finish()
    }

    /// A solution from [`RegionSolution::encode`]'s bytes.
    pub fn decode(bytes: &[u8]) -> Result<Self, WireError> {
        let mut r = Reader::new(bytes);
        if (0..4).map(|_| r.u8()).collect::<Result<Vec<_>, _>>()? != SOLUTION_MAGIC {
            return Err(WireError::Unknown("not a solution"));
        }
        let generation = r.u64()?;
        let part = r.u32()?;
        let field = Field {
            chart: r.dvec2s()?,
            triangles: r.triangles()?,
        };
        let harmonic = match r.u8()? {
            0 => None,
            1 => {
                let targets = r.dvec2s()?;
                let field = r.dvec2s()?;
                let centre_chart = r.dvec2()?;
                let centre = r.dvec3()?;
                let rings = (0..r.u32()?.min(64))
                    .map(|_| (0..r.u32()?.min(4096)).map(|_| r.dvec2s()).collect())
                    .collect::<Result<_, _>>()?;
                let rays = (0..r.u32()?.min(64))
                    .map(|_| r.dvec2s())
                    .collect::<Result<_, _>>()?;
                Some(HarmonicAnswer {
                    targets,
                    field,
                    centre_chart,
                    centre_point: centre,
                    rings,
                    rays,
                })
            }
            _ => return Err(WireError::Unknown("harmonic")),
        };
        let exact = match r.u8()? {
            0 => None,
            1 => Some(ExactAnswer {
                targets: r.f64s()?,
                field: r.f64s()?,
                max: r.f64()?,
                max_chart: r.dvec2()?,
                max_at: r.dvec3()?,
                vertices: r.u32()?,
                seconds: r.f64()?,
                support: read_support(&mut r)?,
                moment_max: r.f64()?,
                moment_at: r.dvec3()?,
                moment_targets: r.f64s()?,
                paint: r.u64()?,
                load_total: r.f64()?,
                load_max: r.f64()?,
            }),
            _ => return Err(WireError::Unknown("exact")),
        };
        let large = match r.u8()? {
            0 => None,
            1 => Some(LargeAnswer {
                targets: r.f64s()?,
                field: r.f64s()?,
                max: r.f64()?,
                max_chart: r.dvec2()?,
                max_at: r.dvec3()?,
                newton_steps: r.u32()?,
                seconds: r.f64()?,
                membrane_max: r.f64()?,
                moment_max: r.f64()?,
                moment_targets: r.f64s()?,
                support: read_support(&mut r)?,
                spec: read_large_spec(&mut r)?,
            }),
            _ => return Err(WireError::Unknown("large")),
        };
        r.end()?;
        Ok(RegionSolution {
            generation,
            part,
            field,
            harmonic,
            exact,
            large,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn jobs_and_solutions_cross_and_come_back_the_same() {
        let mut surface = SculptedSurface::new(BuiltinSurface::Dome, 2);
        let grid = BuiltinSurface::Dome.tessellate(2);
        surface.follow(&grid, &[], 1);
        let job = RegionJob {
            generation: 9,
            part: 1,
            harmonic: true,
            exact: false,
            domain: Domain::Chart {
                polygon: vec![DVec2::ZERO, DVec2::X, DVec2::Y],
                surface,
            },
            targets: vec![DVec2::splat(0.25)],
            solve_vertices: 500,
            support: SupportSpec {
                edge: Edge::SimplySupported,
                smooth: true,
                poisson_ratio: 0.25,
            },
            large: Some(LargeSpec {
                youngs_modulus: 1e4,
                thickness: 0.1,
                load: -10.0,
                axis: DVec3::Z,
                in_plane: InPlane::Sliding,
                paint: 7,
            }),
            paint: PaintedLoad::new(vec![Dab {
                at: DVec3::X,
                radius: 0.5,
                amount: -0.25,
            }])
            .unwrap(),
        };
        let back = RegionJob::decode(&job.encode()).unwrap();
        assert_eq!(back.encode(), job.encode());
        assert!(back.harmonic && !back.exact);
        assert_eq!(back.support, job.support);
        assert_eq!(back.large, job.large);
        assert_eq!(back.paint, job.paint);
        let Domain::Chart { surface, .. } = &back.domain else {
            panic!("a chart domain")
        };
        assert_eq!(surface.offsets().map(<[Vec3]>::len), Some(9));

        let solution = RegionSolution {
            generation: 9,
            part: 1,
            field: Field {
                chart: vec![DVec2::ZERO, DVec2::X, DVec2::Y],
                triangles: vec![[0, 1, 2]],
            },
            harmonic: Some(HarmonicAnswer {
                targets: vec![DVec2::splat(0.1)],
                field: vec![DVec2::X, DVec2::Y, -DVec2::X],
                centre_chart: DVec2::splat(0.3),
                centre_point: DVec3::ONE,
                rings: vec![vec![vec![DVec2::X, DVec2::Y]], vec![]],
                rays: vec![vec![DVec2::ZERO, DVec2::X]],
            }),
            exact: Some(ExactAnswer {
                targets: vec![0.01],
                field: vec![0.0, 0.0, 0.0],
                max: 0.02,
                max_chart: DVec2::splat(0.3),
                max_at: DVec3::Z,
                vertices: 3,
                seconds: 0.5,
                support: SupportSpec::default(),
                moment_max: -0.05,
                moment_at: DVec3::X,
                moment_targets: vec![-0.04],
                paint: 7,
                load_total: 3.5,
                load_max: 1.25,
            }),
            large: Some(LargeAnswer {
                targets: vec![0.1],
                field: vec![0.0, 0.2, 0.0],
                max: 0.2,
                max_chart: DVec2::Y,
                max_at: DVec3::Y,
                newton_steps: 17,
                seconds: 0.25,
                membrane_max: 3.5,
                moment_max: 0.7,
                moment_targets: vec![0.6],
                support: SupportSpec::default(),
                spec: LargeSpec {
                    youngs_modulus: 1e4,
                    thickness: 0.1,
                    load: 10.0,
                    axis: DVec3::Z,
                    in_plane: InPlane::Held,
                    paint: 0,
                },
            }),
        };
        let bytes = solution.encode();
        assert_eq!(RegionSolution::decode(&bytes), Ok(solution));
        for cut in [0, 3, 10, bytes.len() - 1] {
            assert!(
                RegionSolution::decode(&bytes[..cut]).is_err(),
                "cut at {cut}"
            );
        }
        assert!(
            RegionJob::decode(&bytes).is_err(),
            "a solution is not a job"
        );
    }
}
