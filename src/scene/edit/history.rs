//! The deformations already applied, for undo and redo.
//!
//! Each step is kept sparsely — the vertices it moved, where they were, their
//! weights and the amplitude — so undo costs what the step moved, never a
//! copy of the mesh, and redo recomputes the same bits apply wrote.

use crate::geometry::mesh::Mesh;
use crate::geometry::mirror::Axis;
use crate::geometry::refine::Refinement;
use crate::map::outline::Trace;
use crate::plate::Amplitude;
use glam::Vec3;
use std::collections::VecDeque;

/// Applied deformations kept for undo; older ones are dropped.
pub const HISTORY_LIMIT: usize = 200;

/// One applied deformation.
#[derive(Debug, Clone)]
pub struct Applied {
    /// The boundaries it was drawn with (and their mirror images), for
    /// drawing them again.
    pub traces: Vec<Trace>,
    /// m when it was applied.
    pub amplitude: Amplitude,
    /// The vertices it moved.
    pub moved: Vec<u32>,
    /// Their positions before.
    pub before: Vec<Vec3>,
    /// Their weights w.
    pub weights: Vec<f32>,
    /// The mirror plane and which moved vertices were in the mirror image
    /// (a fixed m acts mirrored there).
    pub mirror: Option<(Axis, Vec<bool>)>,
    /// The region's refinement, made before the step moved vertices and
    /// taken back after undoing them.
    pub refinement: Option<Refinement>,
}

impl Applied {
    /// Where the moved vertices go, on `mesh` as it was when this was
    /// applied: before + w m (along each vertex's normal for a normal load),
    /// the renderer's arithmetic, so apply and redo land on the same bits.
    pub fn after(&self, mesh: &Mesh) -> Vec<(u32, Vec3)> {
        let mirrored = |k: usize| match &self.mirror {
            Some((axis, flags)) if flags[k] => Some(*axis),
            _ => None,
        };
        self.moved
            .iter()
            .zip(&self.before)
            .zip(&self.weights)
            .enumerate()
            .map(|(k, ((&i, p), &w))| {
                let normal = mesh.normals()[i as usize];
                (
                    i,
                    *p + w * displacement_direction(self.amplitude, normal, mirrored(k)),
                )
            })
            .collect()
    }

    /// The moves that take the vertices back.
    pub fn undo_moves(&self) -> impl Iterator<Item = (u32, Vec3)> + '_ {
        self.moved.iter().copied().zip(self.before.iter().copied())
    }
}

/// What w multiplies at a vertex with this normal, in f32 as on the GPU: a
/// fixed m (its mirror image across `mirror` in a mirrored region), or m
/// along the normal.
pub fn displacement_direction(amplitude: Amplitude, normal: Vec3, mirror: Option<Axis>) -> Vec3 {
    match (amplitude, mirror) {
        (Amplitude::Fixed(m), None) => m.as_vec3(),
        (Amplitude::Fixed(m), Some(axis)) => {
            // As the shader: m − 2 (m·n) n in f32.
            let (m, n) = (m.as_vec3(), axis.unit().as_vec3());
            m - 2.0 * m.dot(n) * n
        }
        (Amplitude::Normal(m), _) => normal * m as f32,
    }
}

/// The applied steps (oldest first) and the undone ones (last undone last).
#[derive(Debug, Clone, Default)]
pub struct History {
    done: VecDeque<Applied>,
    undone: Vec<Applied>,
}

impl History {
    /// Records a new step; the undone ones are forgotten, and beyond
    /// [`HISTORY_LIMIT`] the oldest is dropped.
    pub fn push(&mut self, step: Applied) {
        self.done.push_back(step);
        if self.done.len() > HISTORY_LIMIT {
            self.done.pop_front();
        }
        self.undone.clear();
    }

    /// Takes the last applied step off to undo it.
    pub fn undo(&mut self) -> Option<&Applied> {
        let step = self.done.pop_back()?;
        self.undone.push(step);
        self.undone.last()
    }

    /// Takes the last undone step back to redo it.
    pub fn redo(&mut self) -> Option<&Applied> {
        let step = self.undone.pop()?;
        self.done.push_back(step);
        self.done.back()
    }

    /// The step [`History::redo`] would redo.
    pub fn next_redo(&self) -> Option<&Applied> {
        self.undone.last()
    }

    /// Steps that can be undone.
    pub fn undo_depth(&self) -> usize {
        self.done.len()
    }

    /// Steps that can be redone.
    pub fn redo_depth(&self) -> usize {
        self.undone.len()
    }

    /// The applied steps, oldest first.
    pub fn applied(&self) -> impl Iterator<Item = &Applied> {
        self.done.iter()
    }

    /// The vertices moved by the last applied and the last undone step.
    pub fn last_moved(&self) -> Vec<u32> {
        self.done
            .back()
            .map(|s| &s.moved)
            .into_iter()
            .chain(self.undone.last().map(|s| &s.moved))
            .flatten()
            .copied()
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    fn step(i: u32) -> Applied {
        Applied {
            traces: vec![Trace::Vertices(vec![i])],
            mirror: None,
            refinement: None,
            amplitude: Amplitude::Fixed(DVec3::Z),
            moved: vec![i],
            before: vec![Vec3::ZERO],
            weights: vec![1.0],
        }
    }

    #[test]
    fn the_oldest_steps_go_beyond_the_limit_and_redo_follows_undo() {
        let mut history = History::default();
        for i in 0..(HISTORY_LIMIT as u32 + 5) {
            history.push(step(i));
        }
        assert_eq!(history.undo_depth(), HISTORY_LIMIT);
        assert_eq!(history.applied().next().unwrap().moved, vec![5]);
        assert_eq!(
            history.undo().unwrap().moved,
            vec![HISTORY_LIMIT as u32 + 4]
        );
        assert_eq!(history.redo_depth(), 1);
        assert_eq!(
            history.redo().unwrap().moved,
            vec![HISTORY_LIMIT as u32 + 4]
        );
        history.undo();
        history.push(step(999));
        assert_eq!(
            history.redo_depth(),
            0,
            "a new step forgets the undone ones"
        );
    }
}
