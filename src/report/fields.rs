//! The arrays a native shell hands out beside the stats: the deformed mesh
//! and its displacement, the region's vertices, and the exact plate's
//! field on its own solve mesh — all in the file's own units, like the
//! stats.

use crate::geometry::surfaces::Parametrization;
use crate::plate::ForceDirection;
use crate::scene::Scene;

/// The deformed mesh of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Deformed {
    /// Every vertex, deformed.
    pub vertices: Vec<[f64; 3]>,
    /// Every vertex's displacement (deformed minus undeformed).
    pub displacement: Vec<[f64; 3]>,
    /// The mesh's triangles.
    pub faces: Vec<[u32; 3]>,
    /// The vertices strictly inside the region (every region, mirror
    /// images too), ascending; empty without one.
    pub region: Vec<u32>,
}

impl Deformed {
    /// The scene's mesh as an export writes it, and what moved.
    pub fn of(scene: &Scene) -> Deformed {
        let placement = scene.placement();
        let deformed = scene.deformed_positions();
        let mesh = scene.mesh();
        let (vertices, displacement) = deformed
            .iter()
            .zip(mesh.positions())
            .map(|(d, p)| {
                let d = placement.point_to_file(d.as_dvec3());
                let p = placement.point_to_file(p.as_dvec3());
                (d.to_array(), (d - p).to_array())
            })
            .unzip();
        let region = scene.region().map_or_else(Vec::new, |r| {
            r.weights()
                .samples()
                .iter()
                .enumerate()
                .filter(|(_, s)| s.is_inside())
                .map(|(i, _)| i as u32)
                .collect()
        });
        Deformed {
            vertices,
            displacement,
            faces: mesh.triangles().to_vec(),
            region,
        }
    }
}

/// The exact (linear) plate's deflection on the drawn region's own solve
/// mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactField {
    /// The solve mesh's vertices on the surface.
    pub vertices: Vec<[f64; 3]>,
    /// Its triangles.
    pub triangles: Vec<[u32; 3]>,
    /// The deflection at every vertex, signed along the force (as the
    /// stats' `exact.max`).
    pub w: Vec<f64>,
}

impl ExactField {
    /// The drawn region's exact plate, once solved (a scene that shows
    /// or compares the exact plate solves it as it is built).
    pub fn of(scene: &Scene) -> Option<ExactField> {
        let part = scene.region()?.parts().first()?;
        let (field, answer) = (&part.field.as_ref()?.field, part.exact.as_ref()?);
        let placement = scene.placement();
        let readouts = scene.readouts().in_units(placement);
        // w = 64 m φ: φ is the unit-load field (Δ²φ = 1) in the view's
        // units, m in the file's.
        let scale =
            64.0 * readouts.amplitude_magnitude() * readouts.sign(ForceDirection::of(scene.load()));
        let surface = scene.chart_surface(&part.chart);
        Some(ExactField {
            vertices: field
                .chart
                .iter()
                .map(|c| placement.point_to_file(surface.point(*c)).to_array())
                .collect(),
            triangles: field.triangles.clone(),
            w: answer.field.iter().map(|phi| phi * scale).collect(),
        })
    }
}
