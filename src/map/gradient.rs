//! The gradient of a weight that is linear on each triangle of a surface
//! mesh: what the radial map's weights ([`crate::map::weights`], in f32 for
//! the GPU) and the harmonic map (in f64) both average round each vertex.
//!
//! On a triangle with unit normal n̂, area A and the edge e_i opposite
//! corner i, the linear interpolant of corner values w_i has the tangent
//! gradient ∇w = (1 / 2A) Σ w_i (n̂ × e_i); so A ∇w = ½ n̂ × Σ w_i e_i, which
//! summed over the triangles round a vertex and divided by their area is
//! the area-weighted average.

use glam::{DVec3, Vec3};
use std::ops::{Add, Mul, Sub};

/// A 3D vector in either precision.
pub(crate) trait Vector:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Self::Scalar, Output = Self>
{
    /// Its component type.
    type Scalar: Copy + Mul<Output = Self::Scalar>;
    /// One half, in that type.
    const HALF: Self::Scalar;
    /// The cross product.
    fn cross(self, other: Self) -> Self;
    /// The unit vector along it and its length; None for a length that is
    /// zero or not finite (as `try_normalize`).
    fn unit_and_length(self) -> Option<(Self, Self::Scalar)>;
}

macro_rules! vector {
    ($vector:ty, $scalar:ty) => {
        impl Vector for $vector {
            type Scalar = $scalar;
            const HALF: $scalar = 0.5;
            #[inline]
            fn cross(self, other: Self) -> Self {
                <$vector>::cross(self, other)
            }
            #[inline]
            fn unit_and_length(self) -> Option<(Self, $scalar)> {
                let length = self.length();
                let rcp = length.recip();
                (rcp.is_finite() && rcp > 0.0).then(|| (self * rcp, length))
            }
        }
    };
}
vector!(Vec3, f32);
vector!(DVec3, f64);

/// A ∇w and A on the triangle of corners `p` with weights `w` at them;
/// None for a triangle of no area.
#[inline]
pub(crate) fn area_gradient<V: Vector>(p: [V; 3], w: [V::Scalar; 3]) -> Option<(V, V::Scalar)> {
    let [pa, pb, pc] = p;
    let [wa, wb, wc] = w;
    let (n, twice_area) = (pb - pa).cross(pc - pa).unit_and_length()?;
    let sum = (pc - pb) * wa + (pa - pc) * wb + (pb - pa) * wc;
    Some((n.cross(sum) * V::HALF, twice_area * V::HALF))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gradient_of_a_linear_weight_in_either_precision() {
        // w = 2x + 3y on the right triangle of legs 1 and 2 in z = 0.
        let p = [DVec3::ZERO, DVec3::X, DVec3::new(0.0, 2.0, 0.0)];
        let w = p.map(|q| 2.0 * q.x + 3.0 * q.y);
        let (g, area) = area_gradient(p, w).unwrap();
        assert_eq!(area, 1.0);
        assert_eq!(g / area, DVec3::new(2.0, 3.0, 0.0));
        // The same in f32, the corners in the other order (normal along −z).
        let p = [Vec3::ZERO, Vec3::new(0.0, 2.0, 0.0), Vec3::X];
        let (g, area) = area_gradient(p, p.map(|q| 2.0 * q.x + 3.0 * q.y)).unwrap();
        assert_eq!((g / area, area), (Vec3::new(2.0, 3.0, 0.0), 1.0));
        assert_eq!(area_gradient([Vec3::X; 3], [1.0; 3]), None);
    }
}
