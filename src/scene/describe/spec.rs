//! [`SceneSpec`]: the one description of a scene that a link (the URL's
//! hash) and the command line's arguments both become, and the one place
//! that turns such a description into a [`Scene`].
//!
//! A spec names where to start (a figure, or a built-in surface at a grid
//! resolution), and what to change on top: the material, the force, a
//! boundary, the camera and the teaching views shown. Whatever it leaves
//! out keeps the start's value: a figure's own parameters, or the paper's
//! base case.

use super::presets::{self, CameraPose};
use crate::geometry::surfaces::{BuiltinSurface, DEFAULT_RESOLUTION, ResolutionError};
use crate::names::UnknownName;
use crate::plate::{Dab, ForceDirection, Load, Material, PaintedLoad, PlateError};
use crate::scene::{Scene, SceneError, Settings};
use glam::{DVec2, DVec3};

/// Beyond this share of the mesh's bounding-box diagonal a point given in
/// space is named when its boundary does not close (nearer, snapping it
/// onto the surface is what the user meant).
pub const OFF_SURFACE_SHARE: f64 = 0.02;

/// `x` to about four significant digits, for messages.
fn short(x: f64) -> String {
    let text = format!("{x:.4}");
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{x:.3e}")
    }
}

/// The boundary a spec draws, if any.
#[derive(Debug, Clone, PartialEq)]
pub enum SpecBoundary {
    /// Points in the surface's (s, t) chart (a link).
    Chart(Vec<DVec2>),
    /// Points in space, each snapped to the closest surface point (the
    /// command line).
    Near(Vec<DVec3>),
}

impl SpecBoundary {
    /// How many points it has.
    pub fn len(&self) -> usize {
        match self {
            SpecBoundary::Chart(p) => p.len(),
            SpecBoundary::Near(p) => p.len(),
        }
    }

    /// True without points.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl Default for SpecBoundary {
    fn default() -> Self {
        SpecBoundary::Chart(Vec::new())
    }
}

/// The force a spec sets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ForceSpec {
    /// A magnitude q along a direction; either may be left out, and then
    /// keeps the start's (a link's `q` and `dir`).
    Along {
        /// Signed magnitude.
        q: Option<f64>,
        /// Direction.
        direction: Option<ForceDirection>,
    },
    /// A whole load vector (the command line's `--force qx,qy,qz`).
    Vector(DVec3),
}

impl Default for ForceSpec {
    fn default() -> Self {
        ForceSpec::Along {
            q: None,
            direction: None,
        }
    }
}

/// Everything a link or the command line can say about a scene; absent
/// parts keep the start's values (the material's and the force's numbers
/// one by one; the settings are the start's unless changed).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SceneSpec {
    /// A figure to start from (its id); it wins over `surface`.
    pub preset: Option<String>,
    /// A built-in surface, by name (the plane when neither is given).
    pub surface: Option<String>,
    /// Quads per side of the surface's grid.
    pub resolution: Option<u32>,
    /// The boundary to draw.
    pub boundary: SpecBoundary,
    /// Whether to close the boundary.
    pub closed: bool,
    /// E, μ, h.
    pub material: [Option<f64>; 3],
    /// The force.
    pub force: ForceSpec,
    /// yaw, pitch (radians) and zoom (times the framing distance).
    pub camera: Option<[f64; 3]>,
    /// The teaching views shown (names from [`super::link::VIEWS`]).
    pub views: Option<Vec<&'static str>>,
    /// The scene's settings. Every start has [`Settings::default`] (a
    /// figure sets none of its own), so a spec that leaves a setting at its
    /// default leaves it as the start has it; a link carries the model, the
    /// map and the mirror, the command line every setting but the shading.
    pub settings: Settings,
    /// A painted load on the closed region: dabs in the units of the
    /// scene's source (a mesh file's own; see [`crate::plate::paint`]).
    /// Empty: the uniform load.
    pub load: Vec<Dab>,
}

/// Why a spec cannot be built. Each shell words the context itself (a
/// link says "the link's plate: …", the command line names its flag).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpecError {
    /// No figure has this id.
    #[error("{0}")]
    UnknownPreset(UnknownName),
    /// The figure's own scene could not be built.
    #[error("cannot build {id}: {error}")]
    Preset {
        /// The figure.
        id: String,
        /// Why.
        error: SceneError,
    },
    /// No built-in surface has this name.
    #[error("{0}")]
    UnknownSurface(UnknownName),
    /// The grid is too coarse or too fine.
    #[error("{0}")]
    Resolution(ResolutionError),
    /// E, μ or h is unusable.
    #[error("{0}")]
    Material(PlateError),
    /// The force is unusable with this material.
    #[error("{0}")]
    Force(PlateError),
    /// A boundary point could not be placed.
    #[error("boundary point {index}: {error}")]
    Point {
        /// 1-based, as a person counts.
        index: usize,
        /// Why.
        error: SceneError,
    },
    /// The boundary does not close into a usable region.
    #[error("{0}")]
    Close(SceneError),
    /// The boundary, its points snapped onto the mesh, does not close: one
    /// of them lies far off the surface, which is likely why.
    #[error(
        "boundary point {index} ({}, {}, {}) lies {} from the surface (in the units the points are given in), so the boundary was snapped onto the mesh, where {error}",
        short(point.x), short(point.y), short(point.z), short(*distance)
    )]
    OffSurface {
        /// 1-based, as a person counts: the point farthest off.
        index: usize,
        /// The point, in the units of the scene's source.
        point: DVec3,
        /// Its distance from the surface, in the same units.
        distance: f64,
        /// Why the snapped boundary does not close.
        error: SceneError,
    },
    /// The model, map or mirror cannot be used on this scene.
    #[error("{0}")]
    Setting(SceneError),
    /// The painted load cannot be used (no closed region, a model of a
    /// uniform load, a bad dab).
    #[error("the painted load: {0}")]
    Load(String),
    /// A spec for an existing scene (an imported mesh) names a start.
    #[error("a figure or a built-in surface cannot be combined with a mesh file")]
    StartGiven,
}

/// A built scene and what a shell needs to show it as the spec says.
#[derive(Debug, Clone)]
pub struct Built {
    /// The scene.
    pub scene: Scene,
    /// The camera pose (the figure's, the spec's, or the default).
    pub pose: CameraPose,
    /// Whether the boundaries are shown (a figure may hide its own; a spec
    /// that draws a boundary shows it).
    pub show_boundary: bool,
    /// The direction the force slider acts along.
    pub direction: ForceDirection,
    /// The figure it started from.
    pub preset: Option<String>,
}

impl SceneSpec {
    /// Builds the scene from its start: the figure, else the surface (the
    /// plane by default) at the resolution (160 quads per side by default).
    pub fn build(&self) -> Result<Built, SpecError> {
        let (scene, pose, show_boundary) = match &self.preset {
            Some(id) => {
                let preset = presets::find(id).map_err(SpecError::UnknownPreset)?;
                let scene = preset.scene().map_err(|error| SpecError::Preset {
                    id: id.clone(),
                    error,
                })?;
                (scene, preset.camera, preset.show_boundary)
            }
            None => {
                let surface: BuiltinSurface = self
                    .surface
                    .as_deref()
                    .unwrap_or("plane")
                    .parse()
                    .map_err(SpecError::UnknownSurface)?;
                let resolution =
                    BuiltinSurface::check_resolution(self.resolution.unwrap_or(DEFAULT_RESOLUTION))
                        .map_err(SpecError::Resolution)?;
                (Scene::new(surface, resolution), CameraPose::default(), true)
            }
        };
        self.finish(scene, pose, show_boundary)
    }

    /// Builds on a scene that already exists (a mesh file): the spec's
    /// parameters, boundary and camera on top of it. A spec that names a
    /// start is refused.
    pub fn build_on(&self, scene: Scene) -> Result<Built, SpecError> {
        if self.preset.is_some() || self.surface.is_some() || self.resolution.is_some() {
            return Err(SpecError::StartGiven);
        }
        self.finish(scene, CameraPose::default(), true)
    }

    fn finish(
        &self,
        mut scene: Scene,
        pose: CameraPose,
        show_boundary: bool,
    ) -> Result<Built, SpecError> {
        let current = scene.material();
        let [e, nu, h] = self.material;
        let material = Material::new(
            e.unwrap_or(current.youngs_modulus()),
            nu.unwrap_or(current.poisson_ratio()),
            h.unwrap_or(current.thickness()),
        )
        .map_err(SpecError::Material)?;
        let (load, direction) = self.load(scene.load());
        scene.set_plate(material, load).map_err(SpecError::Force)?;
        scene
            .set_settings(self.settings)
            .map_err(SpecError::Setting)?;
        if !self.boundary.is_empty() {
            scene.clear();
            let placed = match &self.boundary {
                SpecBoundary::Chart(points) => points
                    .iter()
                    .enumerate()
                    .try_for_each(|(i, &p)| scene.add_chart_point(p).map_err(|e| (i, e))),
                SpecBoundary::Near(points) => {
                    let placement = scene.placement();
                    points.iter().enumerate().try_for_each(|(i, &p)| {
                        let world_point = placement.point_to_world(p).as_vec3();
                        scene.add_point_near(world_point).map_err(|e| (i, e))
                    })
                }
            };
            placed.map_err(|(i, error)| SpecError::Point {
                index: i + 1,
                error,
            })?;
            if self.closed {
                scene
                    .close()
                    .map_err(|error| self.off_surface(&scene, error))?;
            }
        }
        if !self.load.is_empty() {
            let placement = scene.placement();
            let dabs = self
                .load
                .iter()
                .map(|d| Dab {
                    at: placement.point_to_world(d.at),
                    radius: d.radius * placement.scale,
                    amount: d.amount,
                })
                .collect();
            let load = PaintedLoad::new(dabs).map_err(|e| SpecError::Load(e.to_string()))?;
            scene
                .set_painted_load(load)
                .map_err(|e| SpecError::Load(e.to_string()))?;
        }
        let pose = self.camera.map_or(pose, |[yaw, pitch, zoom]| {
            CameraPose::new(yaw as f32, pitch as f32, zoom as f32)
        });
        Ok(Built {
            scene,
            pose,
            show_boundary: show_boundary || !self.boundary.is_empty(),
            direction,
            preset: self.preset.clone(),
        })
    }

    /// Why closing failed, in the terms of points given in space: their
    /// farthest from the surface is named where it lies more than
    /// [`OFF_SURFACE_SHARE`] of the mesh's size off it (snapping it may
    /// have folded the boundary onto itself).
    fn off_surface(&self, scene: &Scene, error: SceneError) -> SpecError {
        let SpecBoundary::Near(points) = &self.boundary else {
            return SpecError::Close(error);
        };
        let placement = scene.placement();
        let mesh = scene.mesh();
        let (lo, hi) = mesh.bounds();
        let tolerance = OFF_SURFACE_SHARE * lo.distance(hi) as f64;
        let farthest = points
            .iter()
            .enumerate()
            .map(|(i, &p)| {
                let world = placement.point_to_world(p).as_vec3();
                let hit = crate::geometry::pick::closest_point(mesh, world);
                (i, p, hit.position.distance(world) as f64)
            })
            .max_by(|a, b| a.2.total_cmp(&b.2));
        match farthest {
            Some((i, point, distance)) if distance > tolerance => SpecError::OffSurface {
                index: i + 1,
                point,
                distance: distance / placement.scale,
                error,
            },
            _ => SpecError::Close(error),
        }
    }

    /// The load the spec asks for on top of `current`, and the direction
    /// the slider then shows.
    fn load(&self, current: Load) -> (Load, ForceDirection) {
        match self.force {
            ForceSpec::Vector(q) => (Load::Fixed(q), ForceDirection::of(Load::Fixed(q))),
            ForceSpec::Along {
                q: None,
                direction: None,
            } => (current, ForceDirection::of(current)),
            ForceSpec::Along { q, direction } => {
                let direction = direction.unwrap_or(ForceDirection::of(current));
                let q = q.unwrap_or(direction.magnitude(current));
                (direction.load(q), direction)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangle() -> SpecBoundary {
        SpecBoundary::Chart(vec![
            DVec2::new(-2.0, -1.5),
            DVec2::new(2.0, -1.5),
            DVec2::new(0.0, 2.0),
        ])
    }

    #[test]
    fn an_empty_spec_is_the_default_scene() {
        let built = SceneSpec::default().build().unwrap();
        assert_eq!(built.scene.base_surface(), Some(BuiltinSurface::Plane));
        assert_eq!(built.scene.mesh().vertex_count(), 161 * 161);
        assert_eq!(built.scene.material(), Material::PAPER_BASE);
        assert_eq!(built.direction, ForceDirection::Z);
        assert!(built.scene.region().is_none());
    }

    #[test]
    fn a_figure_keeps_its_parameters_unless_overridden() {
        let spec = SceneSpec {
            preset: Some("fig5c".into()),
            ..SceneSpec::default()
        };
        let built = spec.build().unwrap();
        assert!((built.scene.readouts().amplitude.z - 1.1375).abs() < 1e-9);
        let spec = SceneSpec {
            preset: Some("fig5c".into()),
            force: ForceSpec::Along {
                q: Some(-120.0),
                direction: None,
            },
            ..SceneSpec::default()
        };
        let built = spec.build().unwrap();
        assert!((built.scene.readouts().amplitude.z + 0.6825).abs() < 1e-9);
        assert_eq!(built.preset.as_deref(), Some("fig5c"));
    }

    #[test]
    fn every_figure_starts_with_the_default_settings() {
        // A spec's settings are the built scene's, and a link leaves out
        // those at their defaults: a figure with settings of its own would
        // lose them to its own link.
        for preset in presets::all() {
            let scene = preset.scene().unwrap();
            assert_eq!(scene.settings(), Settings::default(), "{}", preset.id);
        }
    }

    #[test]
    fn a_figure_takes_the_settings_a_spec_names() {
        let spec = SceneSpec {
            preset: Some("fig5c".into()),
            settings: Settings {
                model: crate::scene::Model::SizeAware,
                ..Settings::default()
            },
            ..SceneSpec::default()
        };
        let scene = spec.build().unwrap().scene;
        assert_eq!(scene.model(), crate::scene::Model::SizeAware);
        assert_eq!(scene.readouts().shown, crate::scene::Model::SizeAware);
        assert_eq!(scene.map_choice(), crate::scene::MapChoice::Auto);
    }

    #[test]
    fn a_boundary_closes_with_the_spec_parameters() {
        let spec = SceneSpec {
            boundary: triangle(),
            closed: true,
            material: [Some(20000.0), None, None],
            ..SceneSpec::default()
        };
        let built = spec.build().unwrap();
        let r = built.scene.readouts();
        assert!((r.amplitude.z - 0.853125).abs() < 1e-9);
        assert!(r.region_vertices > 100);
        assert!(built.show_boundary);
    }

    #[test]
    fn points_in_space_snap_to_the_surface() {
        let spec = SceneSpec {
            boundary: SpecBoundary::Near(vec![
                DVec3::new(-2.0, -1.5, 5.0),
                DVec3::new(2.0, -1.5, 5.0),
                DVec3::new(0.0, 2.0, 5.0),
            ]),
            closed: true,
            ..SceneSpec::default()
        };
        let scene = spec.build().unwrap().scene;
        assert!(scene.points().iter().all(|p| p.position.z == 0.0));
        assert!(scene.region().is_some());
    }

    #[test]
    fn each_problem_is_its_own_error() {
        let err = |spec: SceneSpec| spec.build().unwrap_err();
        assert!(matches!(
            err(SceneSpec {
                preset: Some("fig99".into()),
                ..SceneSpec::default()
            }),
            SpecError::UnknownPreset(_)
        ));
        let surface = err(SceneSpec {
            surface: Some("teapot".into()),
            ..SceneSpec::default()
        });
        assert!(
            surface
                .to_string()
                .starts_with("unknown surface \"teapot\"; choose one of plane, dome")
        );
        assert!(matches!(
            err(SceneSpec {
                resolution: Some(5000),
                ..SceneSpec::default()
            }),
            SpecError::Resolution(_)
        ));
        assert!(matches!(
            err(SceneSpec {
                material: [None, Some(1.0), None],
                ..SceneSpec::default()
            }),
            SpecError::Material(PlateError::PoissonOutOfRange(_))
        ));
        let two = SceneSpec {
            boundary: SpecBoundary::Chart(vec![DVec2::ZERO, DVec2::X]),
            closed: true,
            ..SceneSpec::default()
        };
        assert!(matches!(err(two), SpecError::Close(_)));
    }

    #[test]
    fn a_spec_on_a_mesh_may_not_name_a_start() {
        let scene = Scene::new(BuiltinSurface::Plane, 8);
        let spec = SceneSpec {
            surface: Some("dome".into()),
            ..SceneSpec::default()
        };
        assert_eq!(spec.build_on(scene).unwrap_err(), SpecError::StartGiven);
    }
}
