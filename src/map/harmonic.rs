//! The harmonic disk map: any simple region, given as a disk-topology
//! triangle mesh, onto the closed unit disk, one-to-one.
//!
//! The paper's radial map ([`crate::map::radial::RadialMap`]) needs every ray
//! from the centre to cross the boundary once, so it fails for a U, a C, a
//! crescent or a comb, and ρ has slope creases along the rays to the
//! boundary's corners. This map keeps the paper's boundary rule and replaces
//! the rays inside by a Laplace solve:
//!
//! 1. **Boundary.** Loop vertex k at arc length s_k (measured in 3D along
//!    the loop) of the total L goes to the circle point at θ_k = ±2π s_k / L;
//!    the loop's first vertex to θ = 0. The sign is the paper's
//!    ([`crate::map::region::Boundary::angle`]): counter-clockwise round the
//!    circle when the loop is counter-clockwise in its chart
//!    ([`HarmonicMap::from_chart`]). Given 3D only ([`HarmonicMap::new`]),
//!    "counter-clockwise" means "along the triangles' own winding": θ
//!    increases along the loop when the loop runs the way its triangles'
//!    edges do (the region on its left, seen from the side the triangles
//!    face), and decreases when it runs against them. Either way the map
//!    keeps orientation: every image triangle winds the way its triangle
//!    does (for a chart, the way it winds in the chart).
//! 2. **Interior.** Every interior vertex is a convex combination of its
//!    neighbours, Σ_j w_ij (uv_i − uv_j) = 0 with all w_ij > 0, so by
//!    Tutte's and Floater's theorem the map is a bijection onto the
//!    polygon of the boundary's images, which is convex (its corners lie on
//!    the circle). [`Weighting::MeanValue`] (Floater 2003), the default,
//!    uses w_ij = (tan(α_ij / 2) + tan(β_ij / 2)) / |x_i − x_j| with α, β
//!    the angles at x_i beside the edge ij in the 3D triangles: always
//!    positive, and far smoother than Tutte's uniform weights on irregular
//!    meshes. The weights are not symmetric, so the system (two right-hand
//!    sides, u and v) is solved by a sparse LU (faer).
//! 3. **Check.** All image triangles must wind one way with more than a
//!    sliver of area; positive weights guarantee it in exact arithmetic, so
//!    a failure means degenerate input, and the error names the triangle.
//!
//! Around that: the centre (the point of the region mapped to uv = 0),
//! evaluation at non-vertex points for a display mesh that differs from
//! the solve mesh, preimages of rings and rays for the teaching inset, and
//! the per-vertex ρ, w = (ρ² − 1)² and ∇w in the layout of
//! [`crate::map::weights::WeightSample`].

mod contour;
mod laplace;
mod topology;

use crate::geometry::locate::{self, Locator};
use crate::geometry::polygon;
use crate::map::gradient::area_gradient;
use crate::map::weights::{RHO_OUTSIDE, WeightSample};
use crate::plate;
use faer::prelude::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, MatRef};
use glam::{DVec2, DVec3};
use laplace::{boundary_circle, edge_weights, solve_interior, triangle_geometry};
use std::f64::consts::{PI, TAU};
use std::ops::{Add, Mul};
use std::sync::OnceLock;
use topology::NONE;

/// A triangle whose area is below this fraction of its longest edge squared
/// is degenerate (an angle of about 1e-12 radians or a zero-length edge).
const DEGENERATE_TRIANGLE: f64 = 1e-12;
/// An image triangle whose area is below this fraction of the average
/// (π / triangle count) counts as collapsed.
const COLLAPSED_IMAGE: f64 = 1e-12;

/// The weights of the interior Laplace solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Weighting {
    /// Floater's mean-value weights, measured on the 3D triangles: always
    /// positive, smooth on irregular meshes. The default.
    #[default]
    MeanValue,
    /// Tutte's uniform weights (each neighbour counts once): positive and
    /// simple, but the map follows the mesh's density rather than its shape.
    Uniform,
    /// Cotangent (discrete harmonic) weights, the closest to a true harmonic
    /// map, used only when every one that matters is positive; otherwise the
    /// map falls back to [`Weighting::MeanValue`] (see
    /// [`HarmonicMap::weighting`]).
    Cotangent,
}

/// Which way the boundary loop goes round the circle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Turning {
    /// Counter-clockwise when the loop runs along its triangles' winding,
    /// clockwise when against it: the map keeps the mesh's orientation.
    #[default]
    FollowTriangles,
    /// θ increases along the loop.
    CounterClockwise,
    /// θ decreases along the loop.
    Clockwise,
}

/// The point of the region that maps to the disk's centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Centre {
    /// Its position on the mesh.
    pub position: DVec3,
    /// The mesh triangle it lies in.
    pub triangle: u32,
    /// Its barycentric coordinates in that triangle (corners in the
    /// triangle's order; they sum to 1).
    pub barycentric: DVec3,
}

/// Values that can be interpolated linearly over the mesh (positions,
/// chart coordinates, colours): what [`HarmonicMap::ring_of`] and
/// [`HarmonicMap::ray_of`] carry back from the disk.
pub trait Attribute: Copy + Add<Output = Self> + Mul<f64, Output = Self> {}

impl<T: Copy + Add<Output = T> + Mul<f64, Output = T>> Attribute for T {}

/// Why a mesh and loop cannot be mapped to the disk.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HarmonicError {
    /// A position is NaN or infinite.
    #[error("vertex {0} of the region has a coordinate that is not a finite number")]
    NotFinite(u32),
    /// A triangle names a vertex that does not exist.
    #[error(
        "triangle {triangle} uses vertex {vertex}, but the region has only {vertices} vertices"
    )]
    TriangleIndex {
        /// The triangle.
        triangle: usize,
        /// The vertex index it uses.
        vertex: u32,
        /// How many vertices there are.
        vertices: usize,
    },
    /// The loop names a vertex that does not exist.
    #[error(
        "boundary point {position} is vertex {vertex}, but the region has only {vertices} vertices"
    )]
    BoundaryIndex {
        /// Position in the loop (0-based).
        position: usize,
        /// The vertex index given.
        vertex: u32,
        /// How many vertices there are.
        vertices: usize,
    },
    /// Fewer than three loop vertices.
    #[error("a boundary needs at least 3 points; this one has {0}")]
    TooFewBoundaryVertices(usize),
    /// The loop visits a vertex twice.
    #[error(
        "the boundary passes through vertex {vertex} twice (as points {first} and {second}); draw it without \
         touching itself"
    )]
    RepeatedBoundaryVertex {
        /// The vertex.
        vertex: u32,
        /// Its first position in the loop.
        first: usize,
        /// Its second position in the loop.
        second: usize,
    },
    /// More triangles than 32-bit half-edge indices can name.
    #[error("the region has {0} triangles, more than the map can index")]
    TooLarge(usize),
    /// A triangle with a repeated corner, or of (almost) no area.
    #[error(
        "triangle {triangle} of the region has (almost) no area, so it has no shape to map; remove it or \
         merge its vertices"
    )]
    DegenerateTriangle {
        /// The triangle.
        triangle: usize,
    },
    /// An edge shared by three or more triangles.
    #[error(
        "the edge between vertices {a} and {b} is shared by {triangles} triangles; a region must be a single \
         sheet"
    )]
    NonManifoldEdge {
        /// One end.
        a: u32,
        /// The other end.
        b: u32,
        /// How many triangles share it.
        triangles: usize,
    },
    /// Two triangles take a shared edge the same way.
    #[error(
        "the triangles on either side of the edge between vertices {a} and {b} wind in opposite directions; \
         the region's triangles must all face the same side"
    )]
    InconsistentOrientation {
        /// One end.
        a: u32,
        /// The other end.
        b: u32,
    },
    /// A vertex in no triangle.
    #[error("vertex {0} belongs to no triangle of the region")]
    UnusedVertex(u32),
    /// The mesh falls apart into pieces.
    #[error(
        "the region is not one piece: its triangles form {pieces} separate pieces; draw one region at a time"
    )]
    NotConnected {
        /// How many pieces.
        pieces: usize,
    },
    /// Two consecutive loop vertices share no edge.
    #[error(
        "the boundary steps from vertex {from} to vertex {to}, which share no edge of the mesh; the boundary \
         must run along the region's outline"
    )]
    LoopNotAnEdge {
        /// The step's first vertex.
        from: u32,
        /// The step's second vertex.
        to: u32,
    },
    /// A loop step along an edge inside the mesh.
    #[error(
        "the boundary steps from vertex {from} to vertex {to} along an edge inside the region, not on its \
         outline"
    )]
    LoopCrossesMesh {
        /// The step's first vertex.
        from: u32,
        /// The step's second vertex.
        to: u32,
    },
    /// The loop changes direction relative to the triangles.
    #[error(
        "the boundary turns back at the step from vertex {from} to vertex {to}: it must go round the outline \
         one way"
    )]
    LoopTurnsBack {
        /// The step's first vertex.
        from: u32,
        /// The step's second vertex.
        to: u32,
    },
    /// Boundary edges besides the loop: a hole or a second outline.
    #[error(
        "the region has a hole: besides its outline the mesh has {edges} more boundary edges; the disk map \
         needs a region without holes"
    )]
    OtherBoundary {
        /// Boundary edges not on the loop.
        edges: usize,
    },
    /// Wrong topology for a disk.
    #[error(
        "the region is not a disk: it has {handles} handle(s) (like a torus with a hole cut in it)"
    )]
    NotADisk {
        /// Handles (genus) implied by the Euler characteristic.
        handles: i64,
    },
    /// The loop has no length.
    #[error("the boundary has no length")]
    ZeroLength,
    /// The sparse solver gave up or produced non-numbers.
    #[error("the disk map's linear solve failed: {0}")]
    Solver(String),
    /// An image triangle winds the wrong way or collapses.
    #[error(
        "triangle {triangle} folds over or collapses in the disk image (signed area {area:e}); the region's \
         mesh is degenerate there"
    )]
    Folded {
        /// The triangle.
        triangle: usize,
        /// Its signed image area (positive means correctly oriented).
        area: f64,
    },
    /// No image triangle holds the disk's centre (which the image of a
    /// proper region always covers).
    #[error(
        "no triangle of the disk image covers the disk's centre; the region's mesh is degenerate"
    )]
    CentreUncovered,
    /// An attribute array of the wrong length.
    #[error("the attribute has {got} values; the region has {expected} vertices")]
    AttributeLength {
        /// The region's vertex count.
        expected: usize,
        /// The attribute's length.
        got: usize,
    },
}

/// A region mapped onto the unit disk, ready for queries.
#[derive(Debug, Clone)]
pub struct HarmonicMap {
    positions: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
    boundary: Vec<u32>,
    uv: Vec<DVec2>,
    /// |uv|, exactly 1 on the boundary.
    rho: Vec<f64>,
    /// ∇w per vertex, area-weighted over the triangles around it.
    gradients: Vec<DVec3>,
    /// Position in the loop, or NONE for interior vertices.
    loop_position: Vec<u32>,
    centre: Centre,
    weighting: Weighting,
    counter_clockwise: bool,
    /// Finds the triangle under a disk point; built by the first
    /// [`HarmonicMap::locate`].
    image_locator: OnceLock<Locator>,
}

impl HarmonicMap {
    /// Maps a 3D region, the boundary turning with the triangles
    /// ([`Turning::FollowTriangles`]; see the module docs).
    ///
    /// `boundary` is the region's outline as vertex indices in drawing
    /// order, its first vertex going to θ = 0; it must be the mesh's only
    /// boundary, without repeats.
    pub fn new(
        positions: &[DVec3],
        triangles: &[[u32; 3]],
        boundary: &[u32],
        weighting: Weighting,
    ) -> Result<Self, HarmonicError> {
        Self::with_turning(
            positions,
            triangles,
            boundary,
            weighting,
            Turning::FollowTriangles,
        )
    }

    /// Maps a region drawn in a 2D chart (lifted to z = 0), the paper's way:
    /// counter-clockwise round the circle when the loop is counter-clockwise
    /// in the chart, whichever way the triangles wind.
    pub fn from_chart(
        chart: &[DVec2],
        triangles: &[[u32; 3]],
        boundary: &[u32],
        weighting: Weighting,
    ) -> Result<Self, HarmonicError> {
        let positions: Vec<DVec3> = chart.iter().map(|p| p.extend(0.0)).collect();
        Self::with_turning(
            &positions,
            triangles,
            boundary,
            weighting,
            chart_turning(chart, boundary),
        )
    }

    /// Maps a 3D region with the boundary turning as the caller says (for a
    /// curved surface's region drawn in its chart: [`chart_turning`]).
    pub fn with_turning(
        positions: &[DVec3],
        triangles: &[[u32; 3]],
        boundary: &[u32],
        weighting: Weighting,
        turning: Turning,
    ) -> Result<Self, HarmonicError> {
        if let Some(v) = positions.iter().position(|p| !p.is_finite()) {
            return Err(HarmonicError::NotFinite(v as u32));
        }
        let topology = topology::analyse(positions.len(), triangles, boundary)?;
        let geometry = triangle_geometry(positions, triangles)?;
        let counter_clockwise = match turning {
            Turning::FollowTriangles => topology.loop_follows_triangles,
            Turning::CounterClockwise => true,
            Turning::Clockwise => false,
        };
        let loop_position = loop_positions(positions.len(), boundary);
        let mut uv = vec![DVec2::ZERO; positions.len()];
        for (&v, p) in boundary
            .iter()
            .zip(boundary_circle(positions, boundary, counter_clockwise)?)
        {
            uv[v as usize] = p;
        }
        let (weights, weighting) = edge_weights(
            &topology,
            triangles,
            positions,
            &geometry,
            &loop_position,
            weighting,
        );
        // Uniform and cotangent weights are symmetric: a Cholesky solve.
        let symmetric = weighting != Weighting::MeanValue;
        solve_interior(
            &topology.edges,
            &weights,
            &loop_position,
            symmetric,
            &mut uv,
        )?;
        // Image triangles wind like their triangles when the loop turns the
        // way it runs along them.
        let sign = if counter_clockwise == topology.loop_follows_triangles {
            1.0
        } else {
            -1.0
        };
        check_image(&uv, triangles, sign)?;
        let rho = radii(&uv, &loop_position);
        let gradients = weight_gradients(positions, triangles, &rho);
        let centre = find_centre(positions, triangles, &uv)?;
        Ok(HarmonicMap {
            positions: positions.to_vec(),
            triangles: triangles.to_vec(),
            boundary: boundary.to_vec(),
            uv,
            rho,
            gradients,
            loop_position,
            centre,
            weighting,
            counter_clockwise,
            image_locator: OnceLock::new(),
        })
    }

    /// Disk coordinates per vertex: on the unit circle for boundary
    /// vertices, strictly inside for the others.
    pub fn uv(&self) -> &[DVec2] {
        &self.uv
    }

    /// ρ = |uv| of a vertex (exactly 1 on the boundary).
    ///
    /// # Panics
    /// If `vertex` is not a vertex of the mesh.
    pub fn rho(&self, vertex: u32) -> f64 {
        self.rho[vertex as usize]
    }

    /// The plate profile w = (ρ² − 1)² of a vertex (exactly 0 on the boundary).
    ///
    /// # Panics
    /// If `vertex` is not a vertex of the mesh.
    pub fn weight(&self, vertex: u32) -> f64 {
        plate::weight(self.rho(vertex))
    }

    /// The surface gradient ∇w per vertex (3D, tangent to the mesh): the
    /// area-weighted average of the gradients of the piecewise-linear w on
    /// the triangles around it, as [`crate::map::weights::Weights`] computes them.
    pub fn gradients(&self) -> &[DVec3] {
        &self.gradients
    }

    /// Per-vertex samples for the GPU, as [`crate::map::weights::Weights::samples`]
    /// holds them for the radial map (for a display mesh that is the solve
    /// mesh; otherwise see [`HarmonicMap::sample_at`]).
    pub fn weight_samples(&self) -> Vec<WeightSample> {
        self.rho
            .iter()
            .zip(&self.gradients)
            .map(|(&rho, g)| sample(rho, *g))
            .collect()
    }

    /// The point mapped to the disk's centre.
    pub fn centre(&self) -> Centre {
        self.centre
    }

    /// The disk point of the mesh point at barycentric coordinates `w` of
    /// `triangle` (None for a triangle that does not exist): linear in the
    /// triangle, except on an edge of the outline (one coordinate exactly
    /// 0), where it is the paper's rule, the circle point at the point's
    /// arc-length angle, so that display vertices on the outline get ρ = 1
    /// (w = 0) too and not a chord's ρ < 1.
    pub fn at(&self, triangle: u32, w: DVec3) -> Option<DVec2> {
        let tri = self.triangles.get(triangle as usize)?;
        let on_outline = (0..3).find(|&c| {
            let (a, b) = ((c + 1) % 3, (c + 2) % 3);
            w[c] == 0.0 && w[a] + w[b] > 0.0 && self.is_loop_edge(tri[a], tri[b])
        });
        Some(match on_outline {
            Some(c) => {
                let (a, b) = (tri[(c + 1) % 3], tri[(c + 2) % 3]);
                let (wa, wb) = (w[(c + 1) % 3], w[(c + 2) % 3]);
                let t = wb / (wa + wb);
                let (ua, ub) = (self.uv[a as usize], self.uv[b as usize]);
                DVec2::from_angle(ua.to_angle() + t * wrap_angle(ub.to_angle() - ua.to_angle()))
            }
            None => contour::combine(tri, w, &self.uv),
        })
    }

    /// The GPU sample of a mesh point given by triangle and barycentric
    /// coordinates: ρ of [`HarmonicMap::at`] (not interpolated ρ, which
    /// would never reach 0 between vertices), ∇w interpolated.
    pub fn sample_at(&self, triangle: u32, w: DVec3) -> Option<WeightSample> {
        let tri = self.triangles.get(triangle as usize)?;
        let rho = self.at(triangle, w)?.length();
        Some(sample(rho, contour::combine(tri, w, &self.gradients)))
    }

    /// The mesh triangle and barycentric coordinates of the point mapped to
    /// `uv`, None outside the image polygon. The first call indexes the
    /// image triangles (O(T)); each query after it tests a few.
    pub fn locate(&self, uv: DVec2) -> Option<(u32, DVec3)> {
        let locator = self
            .image_locator
            .get_or_init(|| Locator::new(&self.uv, &self.triangles));
        let found = locator.locate(uv)?;
        Some((found.triangle, DVec3::from_array(found.barycentric)))
    }

    /// The preimage of the circle |uv| = radius on the mesh, as polylines
    /// of positions running counter-clockwise in the disk; closed ones
    /// repeat their first point at the end. Empty unless 0 < radius < 1.
    pub fn ring(&self, radius: f64) -> Vec<Vec<DVec3>> {
        self.ring_unchecked(radius, &self.positions)
    }

    /// [`HarmonicMap::ring`] of any per-vertex attribute (chart
    /// coordinates, say).
    pub fn ring_of<T: Attribute>(
        &self,
        radius: f64,
        attribute: &[T],
    ) -> Result<Vec<Vec<T>>, HarmonicError> {
        self.check_attribute(attribute.len())?;
        Ok(self.ring_unchecked(radius, attribute))
    }

    fn ring_unchecked<T: Attribute>(&self, radius: f64, attribute: &[T]) -> Vec<Vec<T>> {
        if !(radius > 0.0 && radius < 1.0) {
            return Vec::new();
        }
        contour::ring(&self.uv, &self.triangles, radius, attribute)
    }

    /// The preimage of the disk ray at angle θ as a polyline of positions:
    /// from the centre out to the boundary point whose arc-length angle is
    /// θ (the paper's ray O → P, bent to fit the region).
    pub fn ray(&self, theta: f64) -> Vec<DVec3> {
        self.ray_unchecked(theta, &self.positions)
    }

    /// [`HarmonicMap::ray`] of any per-vertex attribute.
    pub fn ray_of<T: Attribute>(
        &self,
        theta: f64,
        attribute: &[T],
    ) -> Result<Vec<T>, HarmonicError> {
        self.check_attribute(attribute.len())?;
        Ok(self.ray_unchecked(theta, attribute))
    }

    fn ray_unchecked<T: Attribute>(&self, theta: f64, attribute: &[T]) -> Vec<T> {
        let centre = &self.triangles[self.centre.triangle as usize];
        let mut line = vec![contour::combine(centre, self.centre.barycentric, attribute)];
        let points = contour::ray_crossings(&self.uv, &self.triangles, theta);
        let count = points.len();
        for (k, p) in points.into_iter().enumerate() {
            if p.t <= 1e-12 {
                continue; // the centre itself, on an edge
            }
            let (a, b) = p.edge;
            // The exit point: at arc length, not where the chord crosses.
            let along = if k + 1 == count {
                self.boundary_fraction(a, b, theta).unwrap_or(p.along)
            } else {
                p.along
            };
            line.push(attribute[a as usize] * (1.0 - along) + attribute[b as usize] * along);
        }
        line
    }

    /// Where θ falls on the loop edge a–b as a fraction from a (arc length
    /// being proportional to angle), or None if a–b is not a loop edge.
    fn boundary_fraction(&self, a: u32, b: u32, theta: f64) -> Option<f64> {
        if !self.is_loop_edge(a, b) {
            return None;
        }
        let angle = |v: u32| self.uv[v as usize].to_angle();
        let span = wrap_angle(angle(b) - angle(a));
        Some((wrap_angle(theta - angle(a)) / span).clamp(0.0, 1.0))
    }

    /// True when a and b are neighbours in the loop.
    fn is_loop_edge(&self, a: u32, b: u32) -> bool {
        let (ka, kb) = (
            self.loop_position[a as usize],
            self.loop_position[b as usize],
        );
        let n = self.boundary.len() as u32;
        ka != NONE && kb != NONE && ((ka + 1) % n == kb || (kb + 1) % n == ka)
    }

    fn check_attribute(&self, len: usize) -> Result<(), HarmonicError> {
        if len != self.positions.len() {
            return Err(HarmonicError::AttributeLength {
                expected: self.positions.len(),
                got: len,
            });
        }
        Ok(())
    }

    /// The weights actually used ([`Weighting::Cotangent`] may have fallen
    /// back to [`Weighting::MeanValue`]).
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// True when θ increases along the loop.
    pub fn is_counter_clockwise(&self) -> bool {
        self.counter_clockwise
    }

    /// The mesh's vertex positions (a chart lifted to z = 0).
    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }

    /// The mesh's triangles.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The boundary loop, as given.
    pub fn boundary(&self) -> &[u32] {
        &self.boundary
    }
}

/// The paper's turning for a loop in a 2D chart: counter-clockwise round
/// the circle exactly when the loop is counter-clockwise in the chart
/// (positive signed area), as [`crate::map::region::Boundary::angle`].
pub fn chart_turning(chart: &[DVec2], boundary: &[u32]) -> Turning {
    if boundary.is_empty() {
        return Turning::CounterClockwise; // refused later, with a reason
    }
    let point = |k: usize| {
        chart
            .get(boundary[k % boundary.len()] as usize)
            .copied()
            .unwrap_or(DVec2::ZERO)
    };
    let polygon: Vec<DVec2> = (0..boundary.len()).map(point).collect();
    if polygon::signed_area(&polygon) >= 0.0 {
        Turning::CounterClockwise
    } else {
        Turning::Clockwise
    }
}

/// An angle difference brought into [−π, π).
fn wrap_angle(x: f64) -> f64 {
    (x + PI).rem_euclid(TAU) - PI
}

/// Each vertex's position in the loop, [`NONE`] for interior vertices.
fn loop_positions(vertex_count: usize, boundary: &[u32]) -> Vec<u32> {
    let mut position = vec![NONE; vertex_count];
    for (k, &v) in boundary.iter().enumerate() {
        position[v as usize] = k as u32;
    }
    position
}

/// ρ = |uv| per vertex, exactly 1 on the loop (whatever cos² + sin² rounds
/// to), so that w is exactly 0 there.
fn radii(uv: &[DVec2], loop_position: &[u32]) -> Vec<f64> {
    uv.iter()
        .zip(loop_position)
        .map(|(p, &k)| if k == NONE { p.length() } else { 1.0 })
        .collect()
}

/// The point whose image is the disk's centre: one point, so the image
/// triangles are tested in turn rather than indexed.
fn find_centre(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    uv: &[DVec2],
) -> Result<Centre, HarmonicError> {
    let found =
        locate::locate_once(uv, triangles, DVec2::ZERO).ok_or(HarmonicError::CentreUncovered)?;
    let barycentric = DVec3::from_array(found.barycentric);
    Ok(Centre {
        position: contour::combine(&triangles[found.triangle as usize], barycentric, positions),
        triangle: found.triangle,
        barycentric,
    })
}

/// A GPU sample from f64 ρ and ∇w, ρ clamped as the radial map's are.
fn sample(rho: f64, gradient: DVec3) -> WeightSample {
    let weight = plate::weight(rho) as f32;
    WeightSample {
        rho: rho.min(RHO_OUTSIDE as f64) as f32,
        weight,
        colour: weight,
        mirror: 0.0,
        gradient: gradient.as_vec3(),
    }
}

/// Every image triangle must wind with `sign` and have more than a sliver of area.
fn check_image(uv: &[DVec2], triangles: &[[u32; 3]], sign: f64) -> Result<(), HarmonicError> {
    let least = COLLAPSED_IMAGE * PI / triangles.len().max(1) as f64;
    for (t, tri) in triangles.iter().enumerate() {
        let [a, b, c] = tri.map(|v| uv[v as usize]);
        let area = 0.5 * sign * (b - a).perp_dot(c - a);
        if area.is_nan() || area <= least {
            return Err(HarmonicError::Folded { triangle: t, area });
        }
    }
    Ok(())
}

/// ∇w per vertex: Σ_t A_t ∇w_t / Σ_t A_t over the triangles around it
/// (A ∇w from the same helper as the radial map's [`crate::map::weights`]).
fn weight_gradients(positions: &[DVec3], triangles: &[[u32; 3]], rho: &[f64]) -> Vec<DVec3> {
    let mut sum = vec![DVec3::ZERO; positions.len()];
    let mut area = vec![0.0; positions.len()];
    for tri in triangles {
        let corners = tri.map(|v| v as usize);
        let p = corners.map(|i| positions[i]);
        let w = corners.map(|i| plate::weight(rho[i]));
        // Degenerate triangles were refused before the solve.
        let Some((area_gradient, triangle_area)) = area_gradient(p, w) else {
            continue;
        };
        for i in corners {
            sum[i] += area_gradient;
            area[i] += triangle_area;
        }
    }
    sum.into_iter()
        .zip(area)
        .map(|(g, a)| if a > 0.0 { g / a } else { DVec3::ZERO })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two triangles of a unit square, counter-clockwise.
    const SQUARE: [[u32; 3]; 2] = [[0, 1, 2], [0, 2, 3]];

    #[test]
    fn a_flipped_image_triangle_is_named() {
        let good = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
        assert_eq!(check_image(&good, &SQUARE, 1.0), Ok(()));
        // Vertex 3 pulled across the diagonal folds the second triangle.
        let folded = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::new(1.0, 0.5)];
        let err = check_image(&folded, &SQUARE, 1.0).unwrap_err();
        assert!(
            matches!(err, HarmonicError::Folded { triangle: 1, area } if area < 0.0),
            "{err}"
        );
        assert!(err.to_string().contains("triangle 1 folds over"), "{err}");
        // Expecting clockwise images, the good square is all wrong.
        assert!(matches!(
            check_image(&good, &SQUARE, -1.0),
            Err(HarmonicError::Folded { triangle: 0, .. })
        ));
    }

    #[test]
    fn a_collapsed_image_triangle_is_named() {
        let collapsed = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::splat(0.5)];
        assert!(matches!(
            check_image(&collapsed, &SQUARE, 1.0),
            Err(HarmonicError::Folded { triangle: 1, .. })
        ));
    }

    #[test]
    fn half_angle_tangents_and_cotangents() {
        // A right isosceles triangle: 90° at corner 0, 45° at the others.
        let p = [DVec3::ZERO, DVec3::X, DVec3::Y];
        let g = triangle_geometry(&p, &[[0, 1, 2]]).unwrap()[0];
        let expected = [1.0, (PI / 8.0).tan(), (PI / 8.0).tan()];
        for (got, want) in g.tan_half.iter().zip(expected) {
            assert!((got - want).abs() < 1e-15, "{got} vs {want}");
        }
        assert!(g.cot[0].abs() < 1e-15 && (g.cot[1] - 1.0).abs() < 1e-15);
        let sliver = [DVec3::ZERO, DVec3::X, DVec3::new(0.5, 1e-14, 0.0)];
        assert_eq!(
            triangle_geometry(&sliver, &[[0, 1, 2]]).unwrap_err(),
            HarmonicError::DegenerateTriangle { triangle: 0 }
        );
    }

    #[test]
    fn chart_turning_follows_the_signed_area() {
        let chart = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
        assert_eq!(
            chart_turning(&chart, &[0, 1, 2, 3]),
            Turning::CounterClockwise
        );
        assert_eq!(chart_turning(&chart, &[0, 3, 2, 1]), Turning::Clockwise);
    }

    #[test]
    fn a_mesh_of_boundary_vertices_only_needs_no_solve() {
        let positions = [DVec3::ZERO, DVec3::X, DVec3::new(0.5, 0.8, 0.0)];
        let map =
            HarmonicMap::new(&positions, &[[0, 1, 2]], &[0, 1, 2], Weighting::MeanValue).unwrap();
        assert!(map.uv().iter().all(|p| (p.length() - 1.0).abs() < 1e-15));
        let centre = map.centre();
        assert!(
            map.at(centre.triangle, centre.barycentric)
                .unwrap()
                .length()
                < 1e-12
        );
    }
}
