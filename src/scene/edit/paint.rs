//! Painting the load: brush dabs on the closed region make the pressure
//! q (1 + s(x)) ([`crate::plate::paint`]), which the exact plate and the
//! large-deflection plate answer; the paper's formula and the size-aware
//! estimate are closed forms of a uniform load and do not.

use crate::plate::paint::{DAB_AMOUNT, Dab, PaintedLoad};
use crate::scene::{Model, Scene, SceneError};
use glam::DVec3;

impl Scene {
    /// Adds a dab of the brush's radius at `at` (a point on the surface,
    /// in the scene's units), or with `remove` takes one away. Refused,
    /// with the scene unchanged, without a closed region, under a model
    /// that cannot take a painted load, or when the load is full.
    pub fn paint_load(&mut self, at: DVec3, remove: bool) -> Result<(), SceneError> {
        self.can_paint()?;
        let dab = Dab {
            at,
            radius: self.settings.brush_radius,
            amount: if remove { -DAB_AMOUNT } else { DAB_AMOUNT },
        };
        let load = self
            .paint
            .with(dab)
            .map_err(|e| SceneError::Paint(e.to_string()))?;
        self.set_load_shape(load)
    }

    /// Replaces the load's shape (a link's, a file's, an undo's); the
    /// uniform load is always taken, a painted one as [`Scene::paint_load`].
    pub fn set_painted_load(&mut self, load: PaintedLoad) -> Result<(), SceneError> {
        if !load.is_uniform() {
            self.can_paint()?;
        }
        self.set_load_shape(load)
    }

    /// Goes back to the uniform load q.
    pub fn reset_load(&mut self) {
        // The uniform load is always accepted.
        let _ = self.set_load_shape(PaintedLoad::UNIFORM);
    }

    /// Whether a load may be painted now, and if not why.
    pub fn can_paint(&self) -> Result<(), SceneError> {
        if self.closed.is_none() {
            return Err(SceneError::Paint(
                "close a region first: the load is painted on a closed region".into(),
            ));
        }
        match self.settings.model {
            Model::Exact | Model::Large => Ok(()),
            Model::Paper | Model::SizeAware => Err(SceneError::Paint(
                "the paper's formula and the size-aware estimate take a uniform load; choose the \
                 exact or the large-deflection model to paint the load"
                    .into(),
            )),
        }
    }

    fn set_load_shape(&mut self, load: PaintedLoad) -> Result<(), SceneError> {
        if load == self.paint {
            return Ok(());
        }
        self.paint = load;
        self.reweigh();
        self.solve_inline()
    }

    /// Forgets the painted load with the region it was painted on (a new
    /// boundary, an apply): a load belongs to its region.
    pub(super) fn forget_load(&mut self) {
        self.paint = PaintedLoad::UNIFORM;
    }
}
