//! The deformation core without a canvas, for measuring it in the browser
//! and for pages that want the numbers without the picture.

use super::{error, js};
use crate::geometry::surfaces::BuiltinSurface;
use crate::plate::{ForceDirection, Load, Material};
use crate::scene::Scene;
use glam::DVec3;
use js_sys::Object;
use wasm_bindgen::prelude::*;

/// A surface, a boundary given in world coordinates, and the readouts.
#[wasm_bindgen]
pub struct SculptCore {
    scene: Scene,
}

#[wasm_bindgen]
impl SculptCore {
    /// A built-in surface at `resolution` quads per side (1 to 1024).
    #[wasm_bindgen(constructor)]
    pub fn new(surface: &str, resolution: u32) -> Result<SculptCore, JsError> {
        let surface: BuiltinSurface = surface.parse().map_err(error)?;
        let resolution = BuiltinSurface::check_resolution(resolution).map_err(error)?;
        Ok(SculptCore {
            scene: Scene::new(surface, resolution),
        })
    }

    /// A scene on a mesh file (see `PlateSculpt.importMesh`).
    #[wasm_bindgen(js_name = fromMesh)]
    pub fn from_mesh(bytes: &[u8], file_name: &str) -> Result<SculptCore, JsError> {
        let imported = crate::io::import(bytes, file_name).map_err(error)?;
        Ok(SculptCore {
            scene: Scene::imported(imported, file_name),
        })
    }

    /// The deformed mesh as a file: "obj", "stl", "ply" or "glb".
    #[wasm_bindgen(js_name = exportMesh)]
    pub fn export_mesh(&self, format: &str) -> Result<Vec<u8>, JsError> {
        let format: crate::io::MeshFormat = format.parse().map_err(error)?;
        let mesh = self.scene.export_mesh().map_err(error)?;
        Ok(crate::io::export(&mesh, format))
    }

    /// Bakes the current deformation in (see `PlateSculpt.apply`).
    pub fn apply(&mut self) -> Result<(), JsError> {
        self.scene.apply().map_err(error)
    }

    /// Takes back the last apply; false if there is none.
    pub fn undo(&mut self) -> bool {
        self.scene.undo()
    }

    /// Applies again the last undone deformation; false if there is none.
    pub fn redo(&mut self) -> bool {
        self.scene.redo()
    }

    /// Number of mesh vertices.
    #[wasm_bindgen(getter, js_name = vertexCount)]
    pub fn vertex_count(&self) -> u32 {
        self.scene.mesh().vertex_count() as u32
    }

    /// Adds the surface point closest to (x, y, z) to the boundary.
    #[wasm_bindgen(js_name = addPoint)]
    pub fn add_point(&mut self, x: f32, y: f32, z: f32) -> Result<(), JsError> {
        let p = glam::Vec3::new(x, y, z);
        if !p.is_finite() {
            return Err(error(
                "the point has a coordinate that is not a finite number",
            ));
        }
        self.scene.add_point_near(p).map_err(error)
    }

    /// Closes the boundary and computes the weights; returns the number of
    /// vertices in the region.
    pub fn close(&mut self) -> Result<u32, JsError> {
        self.scene.close().map_err(error)?;
        Ok(self.scene.readouts().region_vertices as u32)
    }

    /// Sets the material and the force vector (qx, qy, qz).
    #[wasm_bindgen(js_name = setPlate)]
    pub fn set_plate(
        &mut self,
        e: f64,
        nu: f64,
        h: f64,
        qx: f64,
        qy: f64,
        qz: f64,
    ) -> Result<(), JsError> {
        let material = Material::new(e, nu, h).map_err(error)?;
        self.scene
            .set_plate(material, Load::Fixed(DVec3::new(qx, qy, qz)))
            .map_err(error)
    }

    /// The readouts, as `PlateSculpt.readouts()` with m along z.
    #[wasm_bindgen(unchecked_return_type = "Readouts")]
    pub fn readouts(&self) -> Object {
        js::readouts(&self.scene.readouts().entries(ForceDirection::Z))
    }
}
