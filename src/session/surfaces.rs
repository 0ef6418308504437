//! A session's surface: a built-in one or a mesh file in its place (the
//! sliders' parameters and the settings carried over), and the surface
//! written out.

use super::draw::OverlayOptions;
use super::{Session, SessionError};
use crate::geometry::camera::CameraPose;
use crate::geometry::surfaces::{BuiltinSurface, DEFAULT_RESOLUTION};
use crate::io::MeshFormat;
use crate::scene::{Scene, Source};

impl Session {
    /// Switches to the built-in surface `name` at `resolution` quads per
    /// side (default 160); the boundary is cleared, the parameters kept.
    pub fn set_surface(&mut self, name: &str, resolution: Option<u32>) -> Result<(), SessionError> {
        let surface: BuiltinSurface = name.parse()?;
        let resolution =
            BuiltinSurface::check_resolution(resolution.unwrap_or(DEFAULT_RESOLUTION))?;
        self.start_fresh(Scene::new(surface, resolution))
    }

    /// Replaces the surface with a mesh file (its name picks the format),
    /// keeping the parameters. On a bad file nothing changes.
    pub fn import_mesh(&mut self, bytes: &[u8], file_name: &str) -> Result<(), SessionError> {
        let imported = crate::io::import(bytes, file_name)?;
        self.start_fresh(Scene::imported(imported, file_name))
    }

    /// [`Session::import_mesh`] for a glTF file whose buffers are in other
    /// files, which `buffers` reads (see [`crate::io::import_with_buffers`]).
    pub fn import_mesh_with_buffers(
        &mut self,
        bytes: &[u8],
        file_name: &str,
        buffers: &mut crate::io::BufferResolver<'_>,
    ) -> Result<(), SessionError> {
        let imported = crate::io::import_with_buffers(bytes, file_name, buffers)?;
        self.start_fresh(Scene::imported(imported, file_name))
    }

    /// The current mesh with its deformation as a file in `format` ("obj",
    /// "stl", "ply", "glb" or "gltf"), in the units it was loaded in.
    pub fn export_mesh(&self, format: &str) -> Result<Vec<u8>, SessionError> {
        let format: MeshFormat = format.parse()?;
        // A glTF file's node transform is written back with the mesh.
        Ok(crate::io::export_in_frame(
            &self.scene.export_mesh()?,
            format,
            self.scene.file_frame(),
        ))
    }

    /// The mesh file's name, or "" on a built-in surface.
    pub fn mesh_name(&self) -> &str {
        match self.scene.source() {
            Source::Imported { name, .. } => name,
            Source::Builtin(_) => "",
        }
    }

    /// The built-in surface's name, or "" on a mesh file.
    pub fn surface_name(&self) -> &'static str {
        self.scene.base_surface().map_or("", |s| s.name())
    }

    /// A new surface or mesh, with nothing drawn on it yet: the sliders'
    /// parameters carry over, the camera frames it afresh.
    fn start_fresh(&mut self, mut scene: Scene) -> Result<(), SessionError> {
        scene.set_plate(self.scene.material(), self.scene.load())?;
        // The model and the map carry over; the mirror only where the new
        // surface is symmetric across it.
        scene.set_solve_mode(self.scene.solve_mode());
        scene.set_model(self.scene.model())?;
        scene.set_map_choice(self.scene.map_choice())?;
        let _ = scene.set_mirror(self.scene.mirror());
        self.replace_scene(scene, CameraPose::default(), OverlayOptions::default());
        Ok(())
    }
}
