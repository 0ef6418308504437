//! The seed paper's figures as ready-made scenes: surface, region(s),
//! parameters and a camera pose. `fig3` is the triangle on a flat sheet;
//! `fig4a`–`e` vary E, μ and h on a curved surface (the reference table of
//! docs/method.md);
//! `fig5a`–`d` vary the force on an ellipse; `fig6a`–`f` sculpt a bust
//! with several local regions, applied one after the other.

pub use crate::geometry::camera::CameraPose;
use crate::geometry::surfaces::BuiltinSurface;
use crate::names::UnknownName;
use crate::plate::{Load, Material};
use crate::scene::{Scene, SceneError};
use glam::{DVec2, DVec3};
use std::f64::consts::{PI, TAU};

/// One region and the plate that deforms it.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// The boundary in the surface's (s, t) chart.
    pub boundary: Vec<DVec2>,
    /// E, μ, h.
    pub material: (f64, f64, f64),
    /// The load.
    pub load: Load,
}

/// A figure of the paper as a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Preset {
    /// Short name: `fig5c`.
    pub id: &'static str,
    /// What the menu shows.
    pub title: &'static str,
    /// The surface.
    pub surface: BuiltinSurface,
    /// Quads per side.
    pub resolution: u32,
    /// Deformations applied (baked) before the live one.
    pub applied: Vec<Step>,
    /// The live region, whose parameters the sliders then control.
    pub live: Option<Step>,
    /// Whether the figure shows its boundaries.
    pub show_boundary: bool,
    /// Camera.
    pub camera: CameraPose,
}

impl Preset {
    /// Builds the scene: surface, applied deformations, live region and its
    /// parameters.
    pub fn scene(&self) -> Result<Scene, SceneError> {
        let mut scene = Scene::new(self.surface, self.resolution);
        for step in &self.applied {
            load_step(&mut scene, step)?;
            scene.apply()?;
        }
        if let Some(step) = &self.live {
            load_step(&mut scene, step)?;
        }
        Ok(scene)
    }
}

fn load_step(scene: &mut Scene, step: &Step) -> Result<(), SceneError> {
    let (e, nu, h) = step.material;
    scene.set_plate(Material::new(e, nu, h)?, step.load)?;
    for &p in &step.boundary {
        scene.add_chart_point(p)?;
    }
    scene.close()
}

/// An ellipse of `n` points round `centre` with semi-axes `radii`, in the chart.
fn ellipse(centre: (f64, f64), radii: (f64, f64), n: usize) -> Vec<DVec2> {
    (0..n)
        .map(|k| {
            let t = TAU * k as f64 / n as f64;
            DVec2::new(centre.0 + radii.0 * t.cos(), centre.1 + radii.1 * t.sin())
        })
        .collect()
}

const BASE: (f64, f64, f64) = (10000.0, 0.3, 0.1);
const UP: DVec3 = DVec3::Z;

/// Every preset, in menu order.
pub fn all() -> Vec<Preset> {
    let flat_triangle = vec![
        DVec2::new(-2.0, -1.5),
        DVec2::new(2.0, -1.5),
        DVec2::new(0.0, 2.0),
    ];
    // On the dome's chart, [0, 1]² over [-3, 3]² in x, y.
    let dome_triangle = vec![
        DVec2::new(0.22, 0.28),
        DVec2::new(0.78, 0.28),
        DVec2::new(0.5, 0.8),
    ];
    let wave_ellipse = ellipse((0.4, -0.3), (1.8, 1.1), 64);
    // On the bust's chart: s round the body (front at 3π/2), t up it.
    let chest = ellipse((1.5 * PI + 0.48, 0.6), (0.42, 0.1), 40);
    let shoulder = ellipse((1.5 * PI + 1.05, 0.8), (0.32, 0.05), 40);
    let belly = ellipse((1.5 * PI - 0.25, 0.28), (0.5, 0.1), 40);
    let bust_material = (20000.0, 0.3, 0.1);
    let chest_step = Step {
        boundary: chest,
        material: bust_material,
        load: Load::Fixed(DVec3::new(0.0, -40.0, 0.0)),
    };
    let shoulder_step = Step {
        boundary: shoulder,
        material: bust_material,
        load: Load::Fixed(DVec3::new(0.0, 0.0, -30.0)),
    };
    let belly_step = Step {
        boundary: belly,
        material: bust_material,
        load: Load::Fixed(DVec3::new(0.0, 30.0, 0.0)),
    };
    let front = CameraPose {
        yaw: -1.2,
        pitch: 0.2,
        zoom: 0.85,
    };
    let single = |id, title, surface, resolution, boundary: &Vec<DVec2>, material, q: f64| Preset {
        id,
        title,
        surface,
        resolution,
        applied: Vec::new(),
        live: Some(Step {
            boundary: boundary.clone(),
            material,
            load: Load::Fixed(q * UP),
        }),
        show_boundary: true,
        camera: CameraPose::default(),
    };
    let bust = |id, title, applied: Vec<Step>, live: Option<Step>, show_boundary| Preset {
        id,
        title,
        surface: BuiltinSurface::Bust,
        resolution: 200,
        applied,
        live,
        show_boundary,
        camera: front,
    };
    vec![
        single(
            "fig3",
            "Fig. 3 — triangle on a flat sheet",
            BuiltinSurface::Plane,
            160,
            &flat_triangle,
            BASE,
            100.0,
        ),
        single(
            "fig4a",
            "Fig. 4a — curved surface, undeformed",
            BuiltinSurface::Dome,
            160,
            &dome_triangle,
            BASE,
            0.0,
        ),
        single(
            "fig4b",
            "Fig. 4b — base: E 10000, μ 0.3, h 0.1",
            BuiltinSurface::Dome,
            160,
            &dome_triangle,
            BASE,
            100.0,
        ),
        single(
            "fig4c",
            "Fig. 4c — stiffer: E 20000",
            BuiltinSurface::Dome,
            160,
            &dome_triangle,
            (20000.0, 0.3, 0.1),
            100.0,
        ),
        single(
            "fig4d",
            "Fig. 4d — μ 0.6 (non-physical)",
            BuiltinSurface::Dome,
            160,
            &dome_triangle,
            (10000.0, 0.6, 0.1),
            100.0,
        ),
        single(
            "fig4e",
            "Fig. 4e — thicker: h 0.15",
            BuiltinSurface::Dome,
            160,
            &dome_triangle,
            (10000.0, 0.3, 0.15),
            100.0,
        ),
        single(
            "fig5a",
            "Fig. 5a — ellipse, undeformed",
            BuiltinSurface::Wave,
            160,
            &wave_ellipse,
            (30000.0, 0.3, 0.1),
            0.0,
        ),
        single(
            "fig5b",
            "Fig. 5b — ellipse, pull q 50",
            BuiltinSurface::Wave,
            160,
            &wave_ellipse,
            (30000.0, 0.3, 0.1),
            50.0,
        ),
        single(
            "fig5c",
            "Fig. 5c — ellipse, strong pull q 200",
            BuiltinSurface::Wave,
            160,
            &wave_ellipse,
            (30000.0, 0.3, 0.1),
            200.0,
        ),
        single(
            "fig5d",
            "Fig. 5d — ellipse, push q −120",
            BuiltinSurface::Wave,
            160,
            &wave_ellipse,
            (30000.0, 0.3, 0.1),
            -120.0,
        ),
        bust(
            "fig6a",
            "Fig. 6a — bust, undeformed",
            Vec::new(),
            None,
            false,
        ),
        bust(
            "fig6b",
            "Fig. 6b — chest pulled forward",
            Vec::new(),
            Some(chest_step.clone()),
            false,
        ),
        bust(
            "fig6c",
            "Fig. 6c — shoulder pressed down",
            Vec::new(),
            Some(shoulder_step.clone()),
            false,
        ),
        bust(
            "fig6d",
            "Fig. 6d — belly pushed in",
            Vec::new(),
            Some(belly_step.clone()),
            false,
        ),
        bust(
            "fig6e",
            "Fig. 6e — all three",
            vec![chest_step.clone(), shoulder_step.clone()],
            Some(belly_step.clone()),
            false,
        ),
        bust(
            "fig6f",
            "Fig. 6f — all three, boundaries shown",
            vec![chest_step, shoulder_step],
            Some(belly_step),
            true,
        ),
    ]
}

/// The preset with this id, or the error that lists the ids there are.
pub fn find(id: &str) -> Result<Preset, UnknownName> {
    let mut presets = all();
    match presets.iter().position(|p| p.id == id) {
        Some(i) => Ok(presets.swap_remove(i)),
        None => Err(UnknownName::new("preset", id, presets.iter().map(|p| p.id))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_unique_and_every_preset_builds() {
        let presets = all();
        for (i, p) in presets.iter().enumerate() {
            assert!(presets[..i].iter().all(|q| q.id != p.id), "{} twice", p.id);
            let scene = p.scene().unwrap_or_else(|e| panic!("{}: {e}", p.id));
            assert_eq!(scene.region().is_some(), p.live.is_some(), "{}", p.id);
            assert_eq!(scene.undo_depth(), p.applied.len());
        }
    }
}
