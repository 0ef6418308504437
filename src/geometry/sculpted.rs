//! A built-in surface with the deformations applied to it so far, still a
//! parametric surface: S'(s, t) = S(s, t) + d(s, t), where d is the applied
//! displacement of the mesh vertices interpolated over the tessellation's
//! triangles. Boundaries drawn after an apply follow the deformed surface
//! and are measured on it, whatever direction the earlier forces had.

use crate::geometry::mesh::Mesh;
use crate::geometry::surfaces::{BuiltinSurface, Parametrization};
use glam::{DVec2, DVec3, Vec3};

/// A built-in surface and the displacement applied to its grid.
#[derive(Debug, Clone)]
pub struct SculptedSurface {
    base: BuiltinSurface,
    /// Quads per side of the tessellation the offsets belong to.
    quads: usize,
    /// Per grid vertex, the applied displacement; None until the first apply.
    offsets: Option<Vec<Vec3>>,
    applied: usize,
}

impl SculptedSurface {
    /// The undeformed surface, tessellated at `quads` per side.
    pub fn new(base: BuiltinSurface, quads: usize) -> Self {
        SculptedSurface {
            base,
            quads,
            offsets: None,
            applied: 0,
        }
    }

    /// The undeformed surface.
    pub fn base(&self) -> BuiltinSurface {
        self.base
    }

    /// Quads per side of the tessellation.
    pub fn quads(&self) -> usize {
        self.quads
    }

    /// How many deformations are applied.
    pub fn applied(&self) -> usize {
        self.applied
    }

    /// The applied displacement per grid vertex, None before the first apply.
    pub fn offsets(&self) -> Option<&[Vec3]> {
        self.offsets.as_deref()
    }

    /// The surface from its parts (as [`SculptedSurface::base`],
    /// [`SculptedSurface::quads`], [`SculptedSurface::offsets`] and
    /// [`SculptedSurface::applied`] give them), for sending it elsewhere;
    /// None if the offsets do not fit the grid.
    pub fn from_parts(
        base: BuiltinSurface,
        quads: usize,
        offsets: Option<Vec<Vec3>>,
        applied: usize,
    ) -> Option<Self> {
        let vertices = (quads + 1).checked_mul(quads + 1)?;
        if quads == 0 || offsets.as_ref().is_some_and(|o| o.len() != vertices) {
            return None;
        }
        Some(SculptedSurface {
            base,
            quads,
            offsets,
            applied,
        })
    }

    /// Records that `mesh` (the tessellation, `moved` vertices just moved)
    /// now holds `applied` deformations.
    ///
    /// Each offset is the vertex's position less the one the tessellation
    /// gave it, so a vertex moved back (undo, reset) has exactly no offset,
    /// and the surface is exactly the one a replay of the steps still
    /// applied gives.
    pub fn follow(&mut self, mesh: &Mesh, moved: &[u32], applied: usize) {
        let side = self.quads + 1;
        let offsets = self
            .offsets
            .get_or_insert_with(|| vec![Vec3::ZERO; mesh.vertex_count()]);
        for &v in moved {
            let (i, j) = (v as usize % side, v as usize / side);
            let rest = self.base.grid_position(self.quads, i, j);
            offsets[v as usize] = mesh.positions()[v as usize] - rest;
        }
        self.applied = applied;
    }

    /// The applied displacement at a chart point: barycentric in the grid
    /// triangle holding it, as the mesh itself is.
    fn offset(&self, st: DVec2) -> DVec3 {
        let Some(offsets) = &self.offsets else {
            return DVec3::ZERO;
        };
        let n = self.quads;
        let (lo, hi) = self.base.domain();
        let periods = self.base.periods();
        let mut cell = [0usize; 2];
        let mut frac = [0.0f64; 2];
        for axis in 0..2 {
            let mut u = (st[axis] - lo[axis]) / (hi[axis] - lo[axis]) * n as f64;
            if periods[axis].is_some() {
                u = u.rem_euclid(n as f64);
            }
            let u = u.clamp(0.0, n as f64);
            let i = (u.floor() as usize).min(n - 1);
            cell[axis] = i;
            frac[axis] = u - i as f64;
        }
        let index = |i: usize, j: usize| j * (n + 1) + i;
        let (i, j) = (cell[0], cell[1]);
        let (fu, fv) = (frac[0], frac[1]);
        let at = |k: usize| offsets[k].as_dvec3();
        // The tessellation splits each quad along (i, j)–(i+1, j+1).
        if fu >= fv {
            at(index(i, j)) * (1.0 - fu)
                + at(index(i + 1, j)) * (fu - fv)
                + at(index(i + 1, j + 1)) * fv
        } else {
            at(index(i, j)) * (1.0 - fv)
                + at(index(i + 1, j + 1)) * fu
                + at(index(i, j + 1)) * (fv - fu)
        }
    }
}

impl Parametrization for SculptedSurface {
    fn point(&self, st: DVec2) -> DVec3 {
        self.base.point(st) + self.offset(st)
    }

    fn is_flat(&self) -> bool {
        self.base.is_flat() && self.applied == 0
    }

    fn periods(&self) -> [Option<f64>; 2] {
        self.base.periods()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_offsets_interpolate_the_mesh() {
        let mut mesh = BuiltinSurface::Wave.tessellate(20);
        let mut surface = SculptedSurface::new(BuiltinSurface::Wave, 20);
        let moved: Vec<u32> = (0..mesh.vertex_count() as u32)
            .filter(|v| v % 3 == 0)
            .collect();
        let lifted: Vec<(u32, Vec3)> = moved
            .iter()
            .map(|&v| (v, mesh.positions()[v as usize] + Vec3::new(0.1, -0.2, 0.3)))
            .collect();
        mesh.move_vertices(lifted);
        surface.follow(&mesh, &moved, 1);
        assert!(!surface.is_flat());
        let chart = mesh.chart().unwrap();
        for (c, p) in chart.iter().zip(mesh.positions()) {
            let q = surface.point(DVec2::new(c.x as f64, c.y as f64));
            assert!((q - p.as_dvec3()).length() < 1e-5, "{q} vs {p}");
        }
        // Between vertices the surface is the mesh's triangle.
        let [a, b, c] = mesh.triangles()[7].map(|i| i as usize);
        let centre = (chart[a] + chart[b] + chart[c]) / 3.0;
        let expected = (mesh.positions()[a] + mesh.positions()[b] + mesh.positions()[c]) / 3.0;
        let base = BuiltinSurface::Wave.point(centre.as_dvec2());
        let flat_expected = (BuiltinSurface::Wave.point(chart[a].as_dvec2())
            + BuiltinSurface::Wave.point(chart[b].as_dvec2())
            + BuiltinSurface::Wave.point(chart[c].as_dvec2()))
            / 3.0;
        let got = surface.point(centre.as_dvec2());
        // The surface keeps its own curvature; the offset is interpolated.
        assert!((got - base - (expected.as_dvec3() - flat_expected)).length() < 1e-5);
    }
}
