//! The plate's parameters, and the deformations applied with them: apply
//! bakes the shown one into the mesh, undo and redo walk the history, reset
//! goes back to the loaded mesh.

use super::history::Applied;
use crate::plate::{Load, Material, PlateError};
use crate::scene::{Scene, SceneError, Source};
use glam::Vec3;

impl Scene {
    /// Sets material and load together; on failure nothing changes.
    pub fn set_plate(&mut self, material: Material, load: Load) -> Result<(), PlateError> {
        self.amplitude = material.amplitude_of(load)?;
        self.material = material;
        self.load = load;
        self.plate_changed();
        Ok(())
    }

    /// Bakes the current deformation into the mesh (and the parametric
    /// surface), so that a new region can be drawn on the result; the
    /// boundary is cleared. Undo takes it back.
    pub fn apply(&mut self) -> Result<(), SceneError> {
        if self
            .closed
            .as_ref()
            .is_some_and(|r| r.solving(&self.plan()))
        {
            return Err(SceneError::Solve(
                "the region is still being solved; apply once it is drawn".into(),
            ));
        }
        let Some(region) = self.closed.take() else {
            return Err(SceneError::NothingToApply);
        };
        let samples = region.weights.samples();
        let moved: Vec<u32> = (0..samples.len() as u32)
            .filter(|&i| samples[i as usize].weight() != 0.0)
            .collect();
        let step = Applied {
            mirror: self.settings.mirror.map(|axis| {
                let mirrored = moved
                    .iter()
                    .map(|&i| samples[i as usize].mirror > 0.5)
                    .collect();
                (axis, mirrored)
            }),
            before: moved
                .iter()
                .map(|&i| self.mesh.positions()[i as usize])
                .collect(),
            weights: moved
                .iter()
                .map(|&i| samples[i as usize].weight())
                .collect(),
            moved,
            amplitude: self.amplitude,
            traces: region.parts.iter().map(|p| p.chart.trace.clone()).collect(),
            refinement: region.refinement.map(|(r, _)| r),
        };
        let after = step.after(&self.mesh);
        self.changed = self.mesh.move_vertices(after);
        self.history.push(step);
        self.spare = Some(region.weights);
        self.outline.clear();
        self.forget_load();
        self.follow_mesh();
        Ok(())
    }

    /// Keeps the parametric surface in step with the mesh after vertices of
    /// the last (un)done step moved.
    fn follow_mesh(&mut self) {
        let moved = self.history.last_moved();
        let depth = self.history.undo_depth();
        if let Source::Builtin(surface) = &mut self.source {
            surface.follow(&self.mesh, &moved, depth);
        }
    }

    /// Takes back the last applied deformation, restoring the moved vertices
    /// exactly (only they and their neighbours' normals are touched). The
    /// current boundary is cleared. False if there is none.
    pub fn undo(&mut self) -> bool {
        if self.history.undo_depth() == 0 {
            return false;
        }
        self.clear();
        let mut unrefined = None;
        if let Some(step) = self.history.undo() {
            self.changed = self.mesh.move_vertices(step.undo_moves());
            // A refined step takes its new vertices and triangles with it.
            unrefined = step.refinement.as_ref().map(|r| r.undo(&self.mesh));
        }
        if let Some(Ok(mesh)) = unrefined {
            self.replace_mesh(mesh);
            self.changed = None;
        }
        self.follow_mesh();
        true
    }

    /// Applies again the last undone deformation. False if there is none.
    pub fn redo(&mut self) -> bool {
        if self.history.redo_depth() == 0 {
            return false;
        }
        self.clear();
        let refined = self
            .history
            .next_redo()
            .and_then(|step| step.refinement.as_ref())
            .map(|r| r.apply(&self.mesh));
        let was_refined = refined.is_some();
        if let Some(Ok(mesh)) = refined {
            self.replace_mesh(mesh);
        }
        if let Some(step) = self.history.redo() {
            let after = step.after(&self.mesh);
            self.changed = self.mesh.move_vertices(after);
        }
        if was_refined {
            self.changed = None;
        }
        self.follow_mesh();
        true
    }

    /// Undoes every applied deformation: back to the loaded mesh (redo
    /// brings them back one by one). Returns how many were undone.
    pub fn reset(&mut self) -> usize {
        let mut count = 0;
        while self.undo() {
            count += 1;
        }
        count
    }

    /// The boundaries of the applied deformations, drawn on the surface as
    /// it is now.
    pub fn applied_boundary_polylines(&self) -> Vec<Vec<Vec3>> {
        self.history
            .applied()
            .flat_map(|step| &step.traces)
            .map(|trace| trace.polyline(self.sculpted(), &self.mesh))
            .collect()
    }
}
