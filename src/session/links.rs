//! A session's scene from a description: a figure of the paper, a link's
//! hash, and the link that gives the session back.

use super::draw::OverlayOptions;
use super::{Session, SessionError};
use crate::geometry::camera::OrbitCamera;
use crate::geometry::surfaces::DEFAULT_RESOLUTION;
use crate::scene::link::{self, LinkError};
use crate::scene::spec::{Built, ForceSpec, SpecBoundary, SpecError};
use crate::scene::{SceneSpec, presets};

/// What loading a link gave besides the scene.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkOutcome {
    /// Parts of the link that were ignored.
    pub warnings: Vec<String>,
    /// The teaching views the link shows, if it says.
    pub views: Option<Vec<&'static str>>,
}

impl Session {
    /// Loads one of the paper's figures: its surface, regions, parameters
    /// and camera.
    pub fn load_preset(&mut self, id: &str) -> Result<(), SessionError> {
        let built = SceneSpec {
            preset: Some(id.to_string()),
            ..SceneSpec::default()
        }
        .build()?;
        self.show(built);
        Ok(())
    }

    /// Loads a scene from a link's hash. On a link that cannot be used,
    /// says why in the link's terms and keeps the session as it was.
    pub fn load_state(&mut self, hash: &str) -> Result<LinkOutcome, SessionError> {
        let (spec, warnings) =
            SceneSpec::from_link(hash).map_err(|e: LinkError| SessionError::Link(e.to_string()))?;
        // A link that names no figure or surface was made on a mesh file
        // (a built-in surface's link names it): on a mesh it applies there,
        // its points in the file's units.
        let on_mesh = self.scene.base_surface().is_none()
            && spec.preset.is_none()
            && spec.surface.is_none()
            && spec.resolution.is_none();
        if !on_mesh
            && spec.preset.is_none()
            && spec.surface.is_none()
            && matches!(spec.boundary, SpecBoundary::Near(_))
        {
            return Err(SessionError::Link(
                "the link's boundary points are a mesh file's (x,y,z): open that file, then the link"
                    .into(),
            ));
        }
        let built = if on_mesh {
            spec.build_on(self.scene.clone())
        } else {
            spec.build()
        }
        .map_err(|e| SessionError::Link(in_link(&e)))?;
        self.show(built);
        Ok(LinkOutcome {
            warnings,
            views: spec.views,
        })
    }

    /// The session as a link's hash (without `#`): figure or surface,
    /// boundary, parameters, camera, and the teaching views named in
    /// `views` (comma-separated). A scene on an imported mesh links its
    /// boundary in the file's units, parameters and camera (not the file:
    /// the link applies to the mesh it is opened on).
    pub fn share_state(&self, views: &str) -> String {
        let builtin = self.scene.base_surface();
        let m = self.scene.material();
        let (lo, hi) = self.scene.mesh().bounds();
        let framed = OrbitCamera::framing(lo, hi).distance;
        // A surface at another grid than the default says so, or the link
        // would open it at the default one, with other readouts.
        let resolution = self
            .scene
            .sculpted()
            .filter(|_| self.preset.is_none())
            .map(|s| s.quads() as u32)
            .filter(|&quads| quads != DEFAULT_RESOLUTION);
        SceneSpec {
            preset: self.preset.clone(),
            surface: builtin
                .filter(|_| self.preset.is_none())
                .map(|s| s.name().to_string()),
            resolution,
            // On a mesh file the points go in its own units.
            boundary: if builtin.is_some() {
                SpecBoundary::Chart(self.scene.points().iter().filter_map(|p| p.chart).collect())
            } else {
                let placement = self.scene.placement();
                SpecBoundary::Near(
                    self.scene
                        .points()
                        .iter()
                        .map(|p| placement.point_to_file(p.position.as_dvec3()))
                        .collect(),
                )
            },
            closed: self.scene.region().is_some(),
            material: [
                Some(m.youngs_modulus()),
                Some(m.poisson_ratio()),
                Some(m.thickness()),
            ],
            force: ForceSpec::Along {
                q: Some(self.direction.magnitude(self.scene.load())),
                direction: Some(self.direction),
            },
            camera: Some([
                self.camera.yaw as f64,
                self.camera.pitch as f64,
                (self.camera.distance / framed) as f64,
            ]),
            views: Some(
                link::VIEWS
                    .into_iter()
                    .filter(|v| views.split(',').any(|w| w == *v))
                    .collect(),
            ),
            // The link writes those of the table's settings that have a
            // link key and are not the defaults (so that links stay short).
            settings: self.scene.settings(),
            load: {
                let placement = self.scene.placement();
                self.scene
                    .painted_load()
                    .dabs()
                    .iter()
                    .map(|d| crate::plate::Dab {
                        at: placement.point_to_file(d.at),
                        radius: d.radius / placement.scale,
                        amount: d.amount,
                    })
                    .collect()
            },
        }
        .to_link()
    }

    /// Shows a built scene: its camera pose, overlay, slider direction and figure.
    fn show(&mut self, built: Built) {
        self.direction = built.direction;
        self.replace_scene(
            built.scene,
            built.pose,
            OverlayOptions {
                boundary: built.show_boundary,
                applied: built.show_boundary,
                hot_handle: false,
            },
        );
        self.preset = built.preset;
    }
}

/// A spec's error as the page words it for a link.
fn in_link(error: &SpecError) -> String {
    match error {
        SpecError::UnknownPreset(name) => {
            format!("the link names an unknown figure \"{}\"", name.name)
        }
        SpecError::Material(e) => format!("the link's plate: {e}"),
        SpecError::Force(e) => format!("the link's force: {e}"),
        SpecError::Close(e) => format!("the link's boundary: {e}"),
        SpecError::Point { error, .. } => error.to_string(),
        e => e.to_string(),
    }
}

/// The figures as (id, title), for menus.
pub fn preset_menu() -> Vec<(&'static str, &'static str)> {
    presets::all().iter().map(|p| (p.id, p.title)).collect()
}
