//! Why an edit on a scene was refused.

use crate::map::outline::OutlineError;
use crate::map::region::RegionError;
use crate::plate::PlateError;
use glam::DVec2;

/// Why an edit was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneError {
    /// The boundary does not make a usable region.
    #[error("{0}")]
    Outline(#[from] OutlineError),
    /// The plate parameters are unusable.
    #[error("{0}")]
    Plate(#[from] PlateError),
    /// The region holds no vertex of the mesh, so nothing would move.
    #[error(
        "the region is too small to contain any vertex of the mesh; draw a larger one or raise the resolution"
    )]
    EmptyRegion,
    /// Apply needs a closed boundary.
    #[error("there is no closed region to apply; close a boundary first")]
    NothingToApply,
    /// A chart point far outside the surface's chart.
    #[error("the point ({}, {}) is off the surface: its chart runs from ({}, {}) to ({}, {})", short(chart.x), short(chart.y), short(lo.x), short(lo.y), short(hi.x), short(hi.y))]
    OffChart {
        /// The point.
        chart: DVec2,
        /// The chart's lower corner.
        lo: DVec2,
        /// Its upper corner.
        hi: DVec2,
    },
    /// Chart points only exist on parametric surfaces.
    #[error("an imported mesh has no (s, t) chart; place points on it by clicking")]
    NoChart,
    /// The mirror plane cannot be used on this surface.
    #[error("{0}")]
    Mirror(String),
    /// The drawn region and its mirror image share vertices.
    #[error(
        "the region and its mirror image overlap ({0} vertices are in both); draw the region \
         further from the mirror plane, or turn the mirror off"
    )]
    MirrorOverlaps(usize),
    /// A solve failed.
    #[error("{0}")]
    Solve(String),
    /// The load cannot be painted (no region, a model of a uniform load, a
    /// bad dab).
    #[error("{0}")]
    Paint(String),
}

/// A number as a message shows it: plainly where it is of a usual size,
/// else in scientific notation.
fn short(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        let text = format!("{x:.4}");
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{x:.3e}")
    }
}

impl From<RegionError> for SceneError {
    fn from(e: RegionError) -> Self {
        SceneError::Outline(e.into())
    }
}
