//! The paper's region → disk map: arc-length angles on the boundary, the
//! area centroid as centre, the star-shape test, and bijectivity inside.

use glam::DVec2;
use plate_sculpt::map::radial::RadialMap;
use plate_sculpt::map::region::{Region, RegionError};
use std::f64::consts::TAU;

use crate::support::boundary;

#[test]
fn square_corners_map_to_quarter_turns() {
    let square = boundary(&[(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)]);
    let map = RadialMap::new(&Region::new(square).unwrap());
    for (k, &(x, y)) in [(2.0, 0.0), (2.0, 2.0), (0.0, 2.0)].iter().enumerate() {
        let p = map.map(DVec2::new(x, y));
        assert!((p.rho - 1.0).abs() < 1e-12);
        assert!(
            (p.theta - (k + 1) as f64 * TAU / 4.0).abs() < 1e-12,
            "corner {k}: {}",
            p.theta
        );
    }
    // The first boundary point maps to angle 0; mid-edge points to odd eighths.
    assert!(
        map.map(DVec2::new(0.0, 0.0))
            .theta
            .min(TAU - map.map(DVec2::new(0.0, 0.0)).theta)
            < 1e-12
    );
    assert!((map.map(DVec2::new(1.0, 0.0)).theta - TAU / 8.0).abs() < 1e-12);
}

#[test]
fn triangle_angles_follow_arc_length_not_polar_angle() {
    // Sides 3, 4, 5: the corners sit at arc length 0, 3 and 7 of 12.
    let triangle = boundary(&[(0.0, 0.0), (3.0, 0.0), (3.0, 4.0)]);
    assert_eq!(triangle.length(), 12.0);
    assert!((triangle.angle(1) - TAU * 3.0 / 12.0).abs() < 1e-12);
    assert!((triangle.angle(2) - TAU * 7.0 / 12.0).abs() < 1e-12);
    let map = RadialMap::new(&Region::new(triangle).unwrap());
    let on_hypotenuse = DVec2::new(1.5, 2.0); // arc length 7 + 2.5
    assert!((map.map(on_hypotenuse).theta - TAU * 9.5 / 12.0).abs() < 1e-12);
}

#[test]
fn l_shape_centre_is_its_area_centroid() {
    let l = boundary(&[
        (0.0, 0.0),
        (2.0, 0.0),
        (2.0, 1.0),
        (1.0, 1.0),
        (1.0, 2.0),
        (0.0, 2.0),
    ]);
    assert!((l.signed_area() - 3.0).abs() < 1e-12);
    let region = Region::new(l).unwrap();
    assert!((region.centre() - DVec2::splat(5.0 / 6.0)).length() < 1e-12);
    // The vertex average would be (1, 1): on the boundary, a useless centre.
}

#[test]
fn u_shape_is_refused_as_not_star_shaped() {
    let u = boundary(&[
        (0.0, 0.0),
        (3.0, 0.0),
        (3.0, 3.0),
        (2.0, 3.0),
        (2.0, 1.0),
        (1.0, 1.0),
        (1.0, 3.0),
        (0.0, 3.0),
    ]);
    let err = Region::new(u).unwrap_err();
    assert!(matches!(err, RegionError::CentreOutside(_)));
    assert!(err.to_string().contains("not star-shaped"), "{err}");
}

#[test]
fn inside_maps_into_the_disk_one_to_one() {
    let star = boundary(&[
        (0.0, -2.0),
        (0.6, -0.6),
        (2.0, 0.0),
        (0.6, 0.6),
        (0.0, 2.0),
        (-0.6, 0.6),
        (-2.0, 0.0),
        (-0.6, -0.6),
    ]);
    let map = RadialMap::new(&Region::new(star).unwrap());
    let o = map.centre();
    let mut images = Vec::new();
    for k in 0..90 {
        let dir = DVec2::from_angle(k as f64 * 4f64.to_radians());
        let mut last = -1.0;
        for step in 1..40 {
            let x = o + dir * (step as f64 * 0.05);
            let p = map.map(x);
            if p.rho >= 1.0 {
                break;
            }
            assert!(p.rho > last, "ρ increases along each ray");
            last = p.rho;
            assert!(p.uv().length() < 1.0);
            images.push(p.uv());
        }
    }
    // Distinct chart points have distinct images.
    images.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    assert!(images.windows(2).all(|w| w[0].distance(w[1]) > 1e-9));
}
