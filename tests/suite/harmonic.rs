//! The harmonic disk map on structured meshes of regions the radial map
//! cannot take (U, C, crescent, comb) and of ones it can (square,
//! equilateral triangle, disk), with real numbers: boundary angles,
//! bijectivity, symmetry, closeness to the identity on a disk, the slope
//! crease along the rays to corners compared with the radial map, the
//! inverse curves, and the errors for meshes that are not disks.

#![cfg(feature = "solver")]

use crate::support::U;
use glam::{DVec2, DVec3};
use plate_sculpt::map::harmonic::{HarmonicError, HarmonicMap, Turning, Weighting};
use plate_sculpt::map::radial::RadialMap;
use plate_sculpt::map::region::{Boundary, Region};
use plate_sculpt::plate;
use std::collections::HashMap;
use std::f64::consts::TAU;

/// A planar test mesh: chart positions, counter-clockwise triangles, and
/// the boundary loop traced along the triangles (counter-clockwise).
#[derive(Debug, Clone)]
struct TestMesh {
    chart: Vec<DVec2>,
    triangles: Vec<[u32; 3]>,
    boundary: Vec<u32>,
}

impl TestMesh {
    fn map(&self) -> HarmonicMap {
        HarmonicMap::from_chart(
            &self.chart,
            &self.triangles,
            &self.boundary,
            Weighting::MeanValue,
        )
        .unwrap()
    }

    fn lifted(&self) -> Vec<DVec3> {
        self.chart.iter().map(|p| p.extend(0.0)).collect()
    }
}

/// Turns every triangle counter-clockwise in the chart.
fn counter_clockwise(chart: &[DVec2], triangles: &mut [[u32; 3]]) {
    for t in triangles {
        let [a, b, c] = t.map(|v| chart[v as usize]);
        if (b - a).perp_dot(c - a) < 0.0 {
            t.swap(1, 2);
        }
    }
}

/// The boundary loop of a planar mesh with counter-clockwise triangles,
/// along the triangles' winding, starting at the vertex nearest `start`.
fn trace_boundary(chart: &[DVec2], triangles: &[[u32; 3]], start: DVec2) -> Vec<u32> {
    let mut count: HashMap<(u32, u32), u32> = HashMap::new();
    for t in triangles {
        for c in 0..3 {
            let (a, b) = (t[c], t[(c + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let mut next = HashMap::new();
    for t in triangles {
        for c in 0..3 {
            let (a, b) = (t[c], t[(c + 1) % 3]);
            if count[&(a.min(b), a.max(b))] == 1 {
                assert!(next.insert(a, b).is_none(), "pinched boundary at {a}");
            }
        }
    }
    let first = *next
        .keys()
        .min_by(|&&a, &&b| {
            chart[a as usize]
                .distance(start)
                .total_cmp(&chart[b as usize].distance(start))
        })
        .unwrap();
    let mut lp = vec![first];
    while let Some(&v) = next.get(lp.last().unwrap()) {
        if v == first {
            break;
        }
        lp.push(v);
        assert!(lp.len() <= next.len(), "boundary does not close");
    }
    lp
}

fn inside_polygon(polygon: &[DVec2], p: DVec2) -> bool {
    let n = polygon.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    inside
}

/// Grid cells of size 1/k inside a polygon whose corners lie on the grid,
/// each split into four triangles at its centre (symmetric under the
/// square's symmetries); the loop starts at the polygon's first corner.
fn masked_grid(corners: &[(f64, f64)], k: i64) -> TestMesh {
    let polygon: Vec<DVec2> = corners.iter().map(|&(x, y)| DVec2::new(x, y)).collect();
    let (lo, hi) = polygon.iter().fold(
        (DVec2::splat(f64::MAX), DVec2::splat(f64::MIN)),
        |(l, h), p| (l.min(*p), h.max(*p)),
    );
    let cell = |x: f64| (x * k as f64).round() as i64;
    // Keys in half cells: corners at even, centres at odd coordinates, so
    // that key / 2k is exact and symmetric about 0.
    let mut index: HashMap<(i64, i64), u32> = HashMap::new();
    let mut chart = Vec::new();
    let mut vertex = |key: (i64, i64)| {
        *index.entry(key).or_insert_with(|| {
            chart.push(DVec2::new(key.0 as f64, key.1 as f64) / (2 * k) as f64);
            (chart.len() - 1) as u32
        })
    };
    let mut triangles = Vec::new();
    for i in cell(lo.x)..cell(hi.x) {
        for j in cell(lo.y)..cell(hi.y) {
            let middle = DVec2::new(i as f64 + 0.5, j as f64 + 0.5) / k as f64;
            if !inside_polygon(&polygon, middle) {
                continue;
            }
            let c = vertex((2 * i + 1, 2 * j + 1));
            let a = vertex((2 * i, 2 * j));
            let b = vertex((2 * i + 2, 2 * j));
            let d = vertex((2 * i + 2, 2 * j + 2));
            let e = vertex((2 * i, 2 * j + 2));
            triangles.extend([[a, b, c], [b, d, c], [d, e, c], [e, a, c]]);
        }
    }
    let boundary = trace_boundary(&chart, &triangles, polygon[0]);
    TestMesh {
        chart,
        triangles,
        boundary,
    }
}

/// Not the U turned: a thin top arm, a deep mouth, the loop starting top left.
const C: [(f64, f64); 8] = [
    (-1.5, 1.5),
    (-1.5, -1.5),
    (1.5, -1.5),
    (1.5, -0.5),
    (-0.5, -0.5),
    (-0.5, 1.0),
    (1.5, 1.0),
    (1.5, 1.5),
];
/// A base with three teeth and two deep gaps.
const COMB: [(f64, f64); 12] = [
    (0.0, 0.0),
    (5.0, 0.0),
    (5.0, 3.0),
    (4.0, 3.0),
    (4.0, 1.0),
    (3.0, 1.0),
    (3.0, 3.0),
    (2.0, 3.0),
    (2.0, 1.0),
    (1.0, 1.0),
    (1.0, 3.0),
    (0.0, 3.0),
];
const SQUARE: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];

/// The crescent: the unit disk minus the disk of radius 0.8 about
/// (0.6, 0); its horns meet at (0.6, ±0.8). Columns run from horn to horn,
/// each from the inner arc to the outer one; fans close the horns.
fn crescent(columns: usize, rows: usize) -> TestMesh {
    let outer_from = 0.8f64.atan2(0.6);
    let outer = |s: f64| DVec2::from_angle(outer_from + s * (TAU - 2.0 * outer_from));
    let inner = |s: f64| DVec2::new(0.6, 0.0) + 0.8 * DVec2::from_angle(TAU / 4.0 + s * TAU / 2.0);
    let mut chart = vec![outer(0.0), outer(1.0)];
    let at = |i: usize, j: usize| (2 + (i - 1) * (rows + 1) + j) as u32;
    for i in 1..columns {
        let s = i as f64 / columns as f64;
        for j in 0..=rows {
            chart.push(inner(s).lerp(outer(s), j as f64 / rows as f64));
        }
    }
    let mut triangles = Vec::new();
    for j in 0..rows {
        triangles.push([0, at(1, j), at(1, j + 1)]);
        triangles.push([1, at(columns - 1, j + 1), at(columns - 1, j)]);
        for i in 1..columns - 1 {
            triangles.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            triangles.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    counter_clockwise(&chart, &mut triangles);
    let boundary = trace_boundary(&chart, &triangles, DVec2::new(-1.0, 0.0));
    TestMesh {
        chart,
        triangles,
        boundary,
    }
}

/// The equilateral triangle of circumradius 1, corners at 90°, 210° and
/// 330°, in n² equilateral triangles; the loop starts at the top corner.
fn equilateral(n: usize) -> (TestMesh, [DVec2; 3]) {
    let corners = [90.0f64, 210.0, 330.0].map(|d| DVec2::from_angle(d.to_radians()));
    let [a, b, c] = corners;
    let mut index = HashMap::new();
    let mut chart = Vec::new();
    for i in 0..=n {
        for j in 0..=n - i {
            index.insert((i, j), chart.len() as u32);
            chart.push(a + (b - a) * (i as f64 / n as f64) + (c - a) * (j as f64 / n as f64));
        }
    }
    let mut triangles = Vec::new();
    for i in 0..n {
        for j in 0..n - i {
            triangles.push([index[&(i, j)], index[&(i + 1, j)], index[&(i, j + 1)]]);
            if i + j + 1 < n {
                triangles.push([
                    index[&(i + 1, j)],
                    index[&(i + 1, j + 1)],
                    index[&(i, j + 1)],
                ]);
            }
        }
    }
    counter_clockwise(&chart, &mut triangles);
    let boundary = trace_boundary(&chart, &triangles, a);
    (
        TestMesh {
            chart,
            triangles,
            boundary,
        },
        corners,
    )
}

/// A disk of radius R in n rings, ring j with 6j vertices evenly spaced
/// from angle 0, zipped to the next ring by angle.
fn disk(radius: f64, n: usize) -> TestMesh {
    let mut chart = vec![DVec2::ZERO];
    let mut rings: Vec<Vec<u32>> = vec![vec![0]];
    for j in 1..=n {
        let count = 6 * j;
        let ring = (0..count)
            .map(|k| {
                chart.push(
                    DVec2::from_angle(TAU * k as f64 / count as f64) * radius * j as f64 / n as f64,
                );
                (chart.len() - 1) as u32
            })
            .collect();
        rings.push(ring);
    }
    let mut triangles = Vec::new();
    for j in 0..n {
        let (inner, outer) = (&rings[j], &rings[j + 1]);
        let (m, big) = (inner.len(), outer.len());
        let (mut a, mut b) = (0, 0);
        while a < m || b < big {
            // Advance along the ring whose next vertex comes first in angle.
            let outer_first = b < big && (a == m || (b + 1) * m <= (a + 1) * big);
            if outer_first {
                triangles.push([inner[a % m], outer[b], outer[(b + 1) % big]]);
                b += 1;
            } else {
                triangles.push([inner[a % m], outer[b % big], inner[(a + 1) % m]]);
                a += 1;
            }
        }
    }
    triangles.retain(|t| t[0] != t[1] && t[1] != t[2] && t[2] != t[0]);
    counter_clockwise(&chart, &mut triangles);
    let boundary = rings[n].clone();
    TestMesh {
        chart,
        triangles,
        boundary,
    }
}

/// The four shapes the radial map refuses.
fn not_star_shaped() -> Vec<(&'static str, TestMesh)> {
    vec![
        ("U", masked_grid(&U, 8)),
        ("C", masked_grid(&C, 8)),
        ("crescent", crescent(64, 12)),
        ("comb", masked_grid(&COMB, 6)),
    ]
}

fn signed_area(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    0.5 * (b - a).perp_dot(c - a)
}

#[test]
fn the_radial_map_refuses_these_shapes() {
    for corners in [&U[..], &C[..], &COMB[..]] {
        let b = Boundary::new(corners.iter().map(|&(x, y)| DVec2::new(x, y))).unwrap();
        assert!(Region::new(b).is_err());
    }
}

#[test]
fn boundary_vertices_land_on_the_circle_at_their_arc_length_angles() {
    let mut shapes = not_star_shaped();
    shapes.push(("square", masked_grid(&SQUARE, 6)));
    shapes.push(("triangle", equilateral(12).0));
    shapes.push(("disk", disk(2.0, 8)));
    for (name, mesh) in shapes {
        let map = mesh.map();
        let b = &mesh.boundary;
        let n = b.len();
        let total: f64 = (0..n)
            .map(|k| mesh.chart[b[k] as usize].distance(mesh.chart[b[(k + 1) % n] as usize]))
            .sum();
        let mut s = 0.0;
        for k in 0..n {
            let p = map.uv()[b[k] as usize];
            assert!(
                (p.length() - 1.0).abs() < 1e-12,
                "{name} {k}: |uv| = {}",
                p.length()
            );
            let expected = DVec2::from_angle(TAU * s / total);
            assert!(
                (p - expected).length() < 1e-12,
                "{name} {k}: {p} vs {expected}"
            );
            s += mesh.chart[b[k] as usize].distance(mesh.chart[b[(k + 1) % n] as usize]);
        }
        assert_eq!(
            map.uv()[b[0] as usize],
            DVec2::X,
            "{name}: the first point at angle 0"
        );
    }
}

#[test]
fn regions_that_are_not_star_shaped_map_one_to_one() {
    for (name, mesh) in not_star_shaped() {
        let map = mesh.map();
        let on_loop: Vec<bool> = {
            let mut v = vec![false; mesh.chart.len()];
            mesh.boundary.iter().for_each(|&b| v[b as usize] = true);
            v
        };
        let (mut least, mut most) = (f64::MAX, 0.0f64);
        for (v, p) in map.uv().iter().enumerate() {
            if on_loop[v] {
                assert_eq!(
                    map.weight(v as u32),
                    0.0,
                    "{name}: no displacement on the boundary"
                );
            } else {
                least = least.min(p.length());
                most = most.max(p.length());
                assert!(map.weight(v as u32) > 0.0, "{name} {v}");
            }
        }
        assert!(most < 1.0, "{name}: interior reaches the circle ({most})");
        // Every image triangle counter-clockwise, like its chart triangle.
        let smallest = mesh
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|v| map.uv()[v as usize]);
                signed_area(a, b, c)
            })
            .fold(f64::MAX, f64::min);
        assert!(
            smallest > 0.0,
            "{name}: a flipped image triangle ({smallest})"
        );
        println!(
            "{name}: {} vertices, interior |uv| in [{least:.4}, {most:.6}], smallest image area {smallest:.2e}",
            mesh.chart.len()
        );
    }
}

#[test]
fn a_disk_maps_close_to_the_identity() {
    let radius = 2.0;
    let mesh = disk(radius, 16);
    let map = mesh.map();
    let (mut uv_error, mut w_error) = (0.0f64, 0.0f64);
    for (x, p) in mesh.chart.iter().zip(map.uv()) {
        uv_error = uv_error.max((*p - *x / radius).length());
        let r = x.length() / radius;
        w_error = w_error.max((plate::weight(p.length()) - (1.0 - r * r).powi(2)).abs());
    }
    println!("disk: max |uv - x/R| = {uv_error:.2e}, max |w - (1 - r^2)^2| = {w_error:.2e}");
    // Mean-value coordinates reproduce linear functions on a flat mesh, and
    // the boundary is the identity here: so is the whole map.
    assert!(uv_error < 1e-12, "{uv_error}");
    assert!(w_error < 1e-12, "{w_error}");
    // The centre vertex stays at the centre.
    assert!(map.uv()[0].length() < 1e-12);
    assert!(map.centre().position.length() < 1e-12);
}

#[test]
fn a_square_map_has_the_square_symmetries() {
    let k = 6;
    let mesh = masked_grid(&SQUARE, k);
    let map = mesh.map();
    // Vertices by their exact chart position (symmetric by construction).
    let key = |p: DVec2| {
        (
            (p.x * 2.0 * k as f64).round() as i64,
            (p.y * 2.0 * k as f64).round() as i64,
        )
    };
    let index: HashMap<(i64, i64), usize> = mesh
        .chart
        .iter()
        .enumerate()
        .map(|(i, p)| (key(*p), i))
        .collect();
    let mut worst = 0.0f64;
    for (i, x) in mesh.chart.iter().enumerate() {
        let (a, b) = key(*x);
        let p = map.uv()[i];
        // A quarter turn moves the first corner to the next: θ + π/2.
        let turned = map.uv()[index[&(-b, a)]];
        worst = worst.max((turned - p.perp()).length());
        // The mirror in the diagonal through the first corner reverses θ.
        let mirrored = map.uv()[index[&(b, a)]];
        worst = worst.max((mirrored - DVec2::new(p.x, -p.y)).length());
    }
    assert!(worst < 1e-12, "{worst}");
    assert!(map.centre().position.length() < 1e-12);
}

/// The gradient of the piecewise-linear `weight` in the chart triangle
/// holding `p`.
fn triangle_gradient(mesh: &TestMesh, weight: &[f64], p: DVec2) -> DVec2 {
    let t = mesh
        .triangles
        .iter()
        .find(|t| {
            let [a, b, c] = t.map(|v| mesh.chart[v as usize]);
            [
                signed_area(a, b, p),
                signed_area(b, c, p),
                signed_area(c, a, p),
            ]
            .iter()
            .all(|s| *s >= 0.0)
        })
        .unwrap();
    let [a, b, c] = t.map(|v| mesh.chart[v as usize]);
    let [wa, wb, wc] = t.map(|v| weight[v as usize]);
    // g from w(b) − w(a) = g·(b − a) and w(c) − w(a) = g·(c − a).
    let (e1, e2) = (b - a, c - a);
    let det = e1.perp_dot(e2);
    DVec2::new(
        ((wb - wa) * e2.y - (wc - wa) * e1.y) / det,
        ((wc - wa) * e1.x - (wb - wa) * e2.x) / det,
    )
}

/// The slope crease of w along the ray from O (the chart origin) to a
/// corner, measured on the mesh around the ray's midpoint (ρ ≈ 0.5).
///
/// At a point q on the ray, the one-sided gradients g+ and g− at the ray
/// are estimated from the piecewise-linear w on either side: its gradient
/// in the triangles holding q ± δ ν for δ = 1.5 h, 2.5 h, 3.5 h, 4.5 h (ν
/// the ray's normal, h the edge length; none of these triangles touches
/// the ray), extrapolated to δ = 0 by a least-squares line, so that the
/// smooth turning of ∇w across the offset does not count as a crease. The
/// relative jump is |g+ − g−| / ((|g+| + |g−|) / 2), averaged over q at 45,
/// 50 and 55 % of the way from O to the corner: 0 for a smooth w; for the
/// radial map ∇ρ turns by 120° across a corner ray of the equilateral
/// triangle, a relative jump of 2 sin 60° = √3.
fn crease(mesh: &TestMesh, weight: &[f64], corner: DVec2, h: f64) -> f64 {
    let normal = corner.normalize().perp();
    let offsets = [1.5, 2.5, 3.5, 4.5].map(|k| k * h);
    let mean_offset = offsets.iter().sum::<f64>() / 4.0;
    let spread: f64 = offsets.iter().map(|d| (d - mean_offset).powi(2)).sum();
    let at_ray = |q: DVec2, sign: f64| {
        let g = offsets.map(|d| triangle_gradient(mesh, weight, q + normal * sign * d));
        let mean = g.iter().sum::<DVec2>() / 4.0;
        let slope = (0..4)
            .map(|k| (g[k] - mean) * (offsets[k] - mean_offset))
            .sum::<DVec2>()
            / spread;
        mean - slope * mean_offset
    };
    let jumps = [0.45, 0.5, 0.55].map(|t| {
        let q = corner * t;
        let (plus, minus) = (at_ray(q, 1.0), at_ray(q, -1.0));
        (plus - minus).length() / (0.5 * (plus.length() + minus.length()))
    });
    jumps.iter().sum::<f64>() / 3.0
}

#[test]
fn no_slope_crease_along_the_rays_to_corners() {
    let mut last = [f64::INFINITY; 3];
    for n in [48, 96] {
        let (mesh, corners) = equilateral(n);
        let h = 3f64.sqrt() / n as f64;
        let harmonic = mesh.map();
        let radial = {
            let b = Boundary::new(corners).unwrap();
            RadialMap::new(&Region::new(b).unwrap())
        };
        let radial_w: Vec<f64> = mesh
            .chart
            .iter()
            .map(|x| plate::weight(radial.rho(*x)))
            .collect();
        let harmonic_w: Vec<f64> = (0..mesh.chart.len() as u32)
            .map(|v| harmonic.weight(v))
            .collect();
        for (k, corner) in corners.into_iter().enumerate() {
            let r = crease(&mesh, &radial_w, corner, h);
            let m = crease(&mesh, &harmonic_w, corner, h);
            println!("n = {n}, corner {corner:.3}: relative jump radial {r:.4}, harmonic {m:.4}");
            assert!((r - 3f64.sqrt()).abs() < 0.02, "radial {r}");
            assert!(
                m < 0.5 * last[k],
                "the harmonic crease shrinks with refinement: {m}"
            );
            last[k] = m;
        }
    }
    assert!(last.iter().all(|&m| m < 0.1), "{last:?}");
}

#[test]
fn reversing_the_loop_gives_the_same_map() {
    // Clockwise from the same first point: θ = −2π (L − s) / L ≡ 2π s / L.
    let mesh = masked_grid(&U, 4);
    let forward = mesh.map();
    let mut reversed = mesh.boundary.clone();
    reversed[1..].reverse();
    let backward = HarmonicMap::from_chart(
        &mesh.chart,
        &mesh.triangles,
        &reversed,
        Weighting::MeanValue,
    )
    .unwrap();
    assert!(!backward.is_counter_clockwise());
    for (p, q) in forward.uv().iter().zip(backward.uv()) {
        assert!((*p - *q).length() < 1e-12);
    }
    // Triangles wound the other way round change nothing in a chart.
    let flipped: Vec<[u32; 3]> = mesh.triangles.iter().map(|t| [t[0], t[2], t[1]]).collect();
    let other =
        HarmonicMap::from_chart(&mesh.chart, &flipped, &mesh.boundary, Weighting::MeanValue)
            .unwrap();
    assert!(other.is_counter_clockwise());
    for (p, q) in forward.uv().iter().zip(other.uv()) {
        assert!((*p - *q).length() < 1e-12);
    }
    // In 3D only, the loop turns with the triangles: against them, clockwise.
    let lifted = mesh.lifted();
    let against =
        HarmonicMap::new(&lifted, &flipped, &mesh.boundary, Weighting::MeanValue).unwrap();
    assert!(!against.is_counter_clockwise());
    assert!((against.uv()[mesh.boundary[1] as usize].to_angle()) < 0.0);
    let explicit = HarmonicMap::with_turning(
        &lifted,
        &flipped,
        &mesh.boundary,
        Weighting::MeanValue,
        Turning::CounterClockwise,
    )
    .unwrap();
    assert!(explicit.is_counter_clockwise());
}

#[test]
fn a_curved_region_is_measured_in_3d() {
    // The U on a paraboloid: arc length and weights from the 3D positions.
    let mesh = masked_grid(&U, 6);
    let lift = |p: &DVec2| DVec3::new(p.x, p.y, 0.3 * p.length_squared());
    let positions: Vec<DVec3> = mesh.chart.iter().map(lift).collect();
    let map = HarmonicMap::new(
        &positions,
        &mesh.triangles,
        &mesh.boundary,
        Weighting::MeanValue,
    )
    .unwrap();
    let b = &mesh.boundary;
    let step =
        |k: usize| positions[b[k] as usize].distance(positions[b[(k + 1) % b.len()] as usize]);
    let total: f64 = (0..b.len()).map(step).sum();
    let s: f64 = (0..b.len() / 3).map(step).sum();
    let p = map.uv()[b[b.len() / 3] as usize];
    assert!((p - DVec2::from_angle(TAU * s / total)).length() < 1e-12);
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|v| map.uv()[v as usize]);
        assert!(signed_area(a, b, c) > 0.0);
    }
    // ∇w is tangent to the surface: orthogonal to the triangle normals.
    let centre = map.centre();
    let tri = mesh.triangles[centre.triangle as usize];
    let [pa, pb, pc] = tri.map(|v| positions[v as usize]);
    let normal = (pb - pa).cross(pc - pa).normalize();
    let g = map.gradients()[tri[0] as usize];
    assert!(g.dot(normal).abs() < 0.05 * g.length());
}

#[test]
fn weightings() {
    let mesh = masked_grid(&U, 4);
    let lifted = mesh.lifted();
    let uniform =
        HarmonicMap::new(&lifted, &mesh.triangles, &mesh.boundary, Weighting::Uniform).unwrap();
    assert_eq!(uniform.weighting(), Weighting::Uniform);
    // Right angles opposite the grid edges: cotangent weights of zero.
    let cot = HarmonicMap::new(
        &lifted,
        &mesh.triangles,
        &mesh.boundary,
        Weighting::Cotangent,
    )
    .unwrap();
    assert_eq!(cot.weighting(), Weighting::MeanValue);
    // All angles 60°: cotangent, mean-value and uniform weights agree.
    let (even, _) = equilateral(8);
    let lifted = even.lifted();
    let cot = HarmonicMap::new(
        &lifted,
        &even.triangles,
        &even.boundary,
        Weighting::Cotangent,
    )
    .unwrap();
    let mean = even.map();
    for (p, q) in cot.uv().iter().zip(mean.uv()) {
        assert!((*p - *q).length() < 1e-12);
    }
    assert_eq!(cot.weighting(), Weighting::Cotangent);
}

#[test]
fn refining_the_mesh_converges() {
    // The disk point of a fixed chart point in the U's left arm.
    let probe = DVec2::new(-1.0, 0.5);
    let at = |k: i64| {
        let mesh = masked_grid(&U, k);
        let map = mesh.map();
        let v = mesh
            .chart
            .iter()
            .position(|p| (*p - probe).length() < 1e-9)
            .unwrap();
        map.uv()[v]
    };
    let (a, b, c) = (at(2), at(4), at(8));
    let (coarse, fine) = ((a - b).length(), (b - c).length());
    println!("U probe: {a:.5} {b:.5} {c:.5}; changes {coarse:.2e}, {fine:.2e}");
    assert!(fine < 0.6 * coarse && fine < 0.02, "{coarse} then {fine}");
}

#[test]
fn centre_and_points_between_vertices() {
    let mesh = masked_grid(&U, 8);
    let map = mesh.map();
    let centre = map.centre();
    assert!(
        map.at(centre.triangle, centre.barycentric)
            .unwrap()
            .length()
            < 1e-12
    );
    assert!((centre.barycentric.element_sum() - 1.0).abs() < 1e-12);
    assert!(centre.barycentric.min_element() >= -1e-12);
    let c = centre.position.truncate();
    assert!(inside_polygon(&U.map(|(x, y)| DVec2::new(x, y)), c), "{c}");
    // By the U's mirror symmetry the centre is on its axis, in the base.
    assert!(c.x.abs() < 1e-9 && c.y < -0.5, "{c}");
    let tri = mesh.triangles[7];
    assert_eq!(map.at(7, DVec3::X), Some(map.uv()[tri[0] as usize]));
    let mid = map.at(7, DVec3::splat(1.0 / 3.0)).unwrap();
    let mean = tri.iter().map(|&v| map.uv()[v as usize]).sum::<DVec2>() / 3.0;
    assert!((mid - mean).length() < 1e-15);
    assert_eq!(map.at(u32::MAX, DVec3::X), None);
    let s = map.sample_at(7, DVec3::splat(1.0 / 3.0)).unwrap();
    assert!((s.rho as f64 - mean.length()).abs() < 1e-6);
    // On an outline edge: on the circle at the arc-length angle, w = 0.
    let b = &mesh.boundary;
    let edge = mesh
        .triangles
        .iter()
        .enumerate()
        .find_map(|(t, tri)| {
            let c = (0..3).find(|&c| tri[c] == b[3] && tri[(c + 1) % 3] == b[4])?;
            Some((t as u32, c))
        })
        .unwrap();
    let mut w = DVec3::ZERO;
    w[edge.1] = 0.25;
    w[(edge.1 + 1) % 3] = 0.75;
    let on = map.at(edge.0, w).unwrap();
    let (a3, a4) = (
        map.uv()[b[3] as usize].to_angle(),
        map.uv()[b[4] as usize].to_angle(),
    );
    assert!((on - DVec2::from_angle(a3 + 0.75 * (a4 - a3))).length() < 1e-12);
    assert_eq!(map.sample_at(edge.0, w).unwrap().weight(), 0.0);
    // locate inverts at.
    let (t, w) = map.locate(mid).unwrap();
    assert!((map.at(t, w).unwrap() - mid).length() < 1e-12);
    assert_eq!(map.locate(DVec2::new(1.0, 1.0)), None);
    // The GPU samples agree with the f64 values.
    let samples = map.weight_samples();
    for (v, s) in samples.iter().enumerate() {
        assert!((s.rho as f64 - map.rho(v as u32)).abs() < 1e-6);
        assert!((s.weight() as f64 - map.weight(v as u32)).abs() < 1e-6);
    }
}

#[test]
fn gradients_on_a_disk_match_the_profile() {
    let radius = 2.0;
    let mesh = disk(radius, 24);
    let map = mesh.map();
    let mut worst = 0.0f64;
    for (x, g) in mesh.chart.iter().zip(map.gradients()) {
        let r = x.length() / radius;
        if !(0.2..=0.8).contains(&r) {
            continue;
        }
        // w = (1 − r²)², ∇w = −4 (1 − r²) r / R · x̂.
        let expected = -4.0 * (1.0 - r * r) * r / radius * x.normalize();
        worst = worst.max((g.truncate() - expected).length() / expected.length());
    }
    println!("disk gradients: worst relative error {worst:.2e}");
    assert!(worst < 0.03, "{worst}");
}

#[test]
fn rings_and_rays_on_a_disk() {
    let radius = 2.0;
    let mesh = disk(radius, 16);
    let map = mesh.map();
    let rings = map.ring(0.5);
    assert_eq!(rings.len(), 1, "one closed ring");
    let ring = &rings[0];
    assert_eq!(ring.first(), ring.last(), "closed");
    assert!(ring.len() > 50);
    for p in ring {
        assert!((p.length() - 0.5 * radius).abs() < 0.01, "{p}");
    }
    let chart_ring = map.ring_of(0.25, &mesh.chart).unwrap();
    assert!(
        chart_ring[0]
            .iter()
            .all(|p| (p.length() - 0.25 * radius).abs() < 0.01)
    );
    for theta in [0.0, 1.0, 2.5, 4.0] {
        let ray = map.ray(theta);
        assert!(ray[0].length() < 1e-9, "starts at the centre");
        // The boundary point at arc length θ / 2π of the way round: on the
        // chord between two of the 96 boundary vertices, by angle.
        let step = TAU / 96.0;
        let k = (theta / step).floor();
        let (a, b) = (
            DVec2::from_angle(k * step),
            DVec2::from_angle((k + 1.0) * step),
        );
        let expected = a.lerp(b, theta / step - k) * radius;
        let end = *ray.last().unwrap();
        assert!(
            (end.truncate() - expected).length() < 1e-9,
            "{end} vs {expected}"
        );
        for w in ray.windows(2) {
            assert!(w[1].length() > w[0].length() - 1e-12, "outwards");
            let dir = w[1].truncate().normalize_or_zero();
            assert!(dir == DVec2::ZERO || (dir - DVec2::from_angle(theta)).length() < 0.02);
        }
    }
    assert!(map.ring(0.0).is_empty() && map.ring(1.0).is_empty());
    assert!(matches!(
        map.ray_of(0.0, &[0.0f64; 3]),
        Err(HarmonicError::AttributeLength { expected, got: 3 }) if expected == mesh.chart.len()
    ));
}

#[test]
fn rings_and_rays_on_a_u() {
    let mesh = masked_grid(&U, 8);
    let map = mesh.map();
    let polygon = U.map(|(x, y)| DVec2::new(x, y));
    for r in [0.25, 0.5, 0.75, 0.95] {
        let rings = map.ring_of(r, &mesh.chart).unwrap();
        assert_eq!(rings.len(), 1, "r = {r}");
        let ring = &rings[0];
        assert_eq!(ring.first(), ring.last());
        for p in ring {
            assert!(inside_polygon(&polygon, *p), "{p}");
        }
    }
    // A ring very near the rim leaves the image polygon between boundary
    // vertices: open pieces, still inside the U.
    let rim = map.ring_of(0.99999, &mesh.chart).unwrap();
    assert!(!rim.is_empty());
    for piece in &rim {
        assert_ne!(piece.first(), piece.last(), "open");
        let inner = &piece[1..piece.len() - 1];
        assert!(inner.iter().all(|p| inside_polygon(&polygon, *p)));
    }
    // θ = π/4: arc length 2 of 16 from the first corner, on the bottom edge.
    let ray = map.ray_of(TAU / 8.0, &mesh.chart).unwrap();
    let end = *ray.last().unwrap();
    assert!((end - DVec2::new(0.5, -1.5)).length() < 1e-9, "{end}");
    assert!((ray[0] - map.centre().position.truncate()).length() < 1e-12);
}

#[test]
fn meshes_that_are_not_disks_are_refused_with_a_reason() {
    // An annulus: the disk mesh without its centre and first ring
    // (vertices 0 to 6), renumbered.
    let round = disk(1.0, 6);
    let chart: Vec<DVec2> = round.chart[7..].to_vec();
    let triangles: Vec<[u32; 3]> = round
        .triangles
        .iter()
        .filter(|t| t.iter().all(|&v| v >= 7))
        .map(|t| t.map(|v| v - 7))
        .collect();
    let boundary: Vec<u32> = round.boundary.iter().map(|&v| v - 7).collect();
    let err =
        HarmonicMap::from_chart(&chart, &triangles, &boundary, Weighting::MeanValue).unwrap_err();
    assert!(matches!(err, HarmonicError::OtherBoundary { .. }), "{err}");
    assert!(err.to_string().contains("hole"), "{err}");

    // Two squares side by side, not touching.
    let a = masked_grid(&SQUARE, 2);
    let mut chart = a.chart.clone();
    chart.extend(a.chart.iter().map(|p| *p + DVec2::new(5.0, 0.0)));
    let offset = a.chart.len() as u32;
    let mut triangles = a.triangles.clone();
    triangles.extend(a.triangles.iter().map(|t| t.map(|v| v + offset)));
    let err =
        HarmonicMap::from_chart(&chart, &triangles, &a.boundary, Weighting::MeanValue).unwrap_err();
    assert_eq!(err, HarmonicError::NotConnected { pieces: 2 });
    assert!(err.to_string().contains("not one piece"), "{err}");

    // A zero-area triangle: an interior vertex moved onto a neighbour.
    let mut squashed = masked_grid(&SQUARE, 2);
    let interior = (0..squashed.chart.len() as u32)
        .find(|v| !squashed.boundary.contains(v))
        .unwrap();
    let neighbour = squashed
        .triangles
        .iter()
        .find(|t| t.contains(&interior))
        .unwrap();
    let other = *neighbour.iter().find(|&&v| v != interior).unwrap();
    squashed.chart[interior as usize] = squashed.chart[other as usize];
    let err = squashed_err(&squashed);
    assert!(
        matches!(err, HarmonicError::DegenerateTriangle { .. }),
        "{err}"
    );
    assert!(err.to_string().contains("no area"), "{err}");

    // A loop that repeats a vertex, and one that skips along the outline.
    let square = masked_grid(&SQUARE, 2);
    let mut repeated = square.boundary.clone();
    repeated.push(square.boundary[2]);
    let err = HarmonicMap::from_chart(
        &square.chart,
        &square.triangles,
        &repeated,
        Weighting::MeanValue,
    )
    .unwrap_err();
    assert!(
        matches!(err, HarmonicError::RepeatedBoundaryVertex { .. }),
        "{err}"
    );
    let skipping: Vec<u32> = square.boundary.iter().copied().step_by(2).collect();
    let err = HarmonicMap::from_chart(
        &square.chart,
        &square.triangles,
        &skipping,
        Weighting::MeanValue,
    )
    .unwrap_err();
    assert!(matches!(err, HarmonicError::LoopNotAnEdge { .. }), "{err}");
    let mut nan = square.chart.clone();
    nan[3].x = f64::NAN;
    let err = HarmonicMap::from_chart(
        &nan,
        &square.triangles,
        &square.boundary,
        Weighting::MeanValue,
    )
    .unwrap_err();
    assert_eq!(err, HarmonicError::NotFinite(3));
}

#[test]
fn broken_meshes_are_refused_with_a_reason() {
    let square = masked_grid(&SQUARE, 2);
    let map = |chart: &[DVec2], triangles: &[[u32; 3]], boundary: &[u32]| {
        HarmonicMap::from_chart(chart, triangles, boundary, Weighting::MeanValue).unwrap_err()
    };
    // One triangle turned over.
    let mut turned = square.triangles.clone();
    turned[5].swap(0, 1);
    let err = map(&square.chart, &turned, &square.boundary);
    assert!(
        matches!(err, HarmonicError::InconsistentOrientation { .. }),
        "{err}"
    );
    // A third triangle on an edge.
    let mut fin = square.triangles.clone();
    let mut chart = square.chart.clone();
    chart.push(DVec2::new(0.1, 0.2));
    let [a, b, _] = square.triangles[5];
    fin.push([a, b, (chart.len() - 1) as u32]);
    let err = map(&chart, &fin, &square.boundary);
    assert!(
        matches!(err, HarmonicError::NonManifoldEdge { triangles: 3, .. }),
        "{err}"
    );
    // A vertex no triangle uses, and a triangle naming one that does not exist.
    let err = map(&chart, &square.triangles, &square.boundary);
    assert_eq!(err, HarmonicError::UnusedVertex((chart.len() - 1) as u32));
    let mut wild = square.triangles.clone();
    wild[0][1] = 999;
    let err = map(&square.chart, &wild, &square.boundary);
    assert!(
        matches!(
            err,
            HarmonicError::TriangleIndex {
                triangle: 0,
                vertex: 999,
                ..
            }
        ),
        "{err}"
    );
    let err = map(&square.chart, &square.triangles, &[0, 1]);
    assert_eq!(err, HarmonicError::TooFewBoundaryVertices(2));
}

#[test]
fn a_torus_with_a_hole_is_not_a_disk() {
    let (n, m) = (8u32, 6u32);
    let id = |i: u32, j: u32| (i % n) * m + j % m;
    let positions: Vec<DVec3> = (0..n)
        .flat_map(|i| (0..m).map(move |j| (i, j)))
        .map(|(i, j)| {
            let (u, v) = (TAU * i as f64 / n as f64, TAU * j as f64 / m as f64);
            let r = 2.0 + v.cos();
            DVec3::new(r * u.cos(), r * u.sin(), v.sin())
        })
        .collect();
    let mut triangles = Vec::new();
    for i in 0..n {
        for j in 0..m {
            if (i, j) != (0, 0) {
                triangles.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                triangles.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
    }
    let hole = [id(0, 0), id(1, 0), id(1, 1), id(0, 1)];
    let err = HarmonicMap::new(&positions, &triangles, &hole, Weighting::MeanValue).unwrap_err();
    assert_eq!(err, HarmonicError::NotADisk { handles: 1 });
    assert!(err.to_string().contains("not a disk"), "{err}");
}

fn squashed_err(mesh: &TestMesh) -> HarmonicError {
    HarmonicMap::from_chart(
        &mesh.chart,
        &mesh.triangles,
        &mesh.boundary,
        Weighting::MeanValue,
    )
    .unwrap_err()
}
