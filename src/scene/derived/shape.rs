//! The deformed surface as shown and as exported.

use crate::geometry::mesh::{Mesh, MeshError};
use crate::scene::{Scene, Source};
use glam::Vec3;

impl Scene {
    /// The mesh positions with the current deformation applied.
    pub fn deformed_positions(&self) -> Vec<Vec3> {
        match self.region() {
            Some(region) => region.weights().displaced_positions(
                self.mesh(),
                self.amplitude(),
                self.mirror().map_or(Vec3::ZERO, |a| a.unit().as_vec3()),
            ),
            None => self.mesh().positions().to_vec(),
        }
    }

    /// The current mesh, deformed, in the units it came in (an imported
    /// file's own units): for export.
    pub fn export_mesh(&self) -> Result<Mesh, MeshError> {
        let mut positions = self.deformed_positions();
        if let Source::Imported { placement, .. } = self.source() {
            for p in &mut positions {
                *p = placement.to_file(*p);
            }
        }
        let mesh = self.mesh();
        Mesh::with_seams(
            positions,
            mesh.triangles().to_vec(),
            None,
            mesh.seams().to_vec(),
        )
    }
}
