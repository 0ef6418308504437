//! The harmonic map's linear algebra: the corner angles of the region's
//! triangles, the boundary loop on the unit circle by arc length, the
//! positive (mean-value or uniform) edge weights, and the sparse LU (faer)
//! of the interior system with its two right-hand sides, u and v.

use super::topology::{Edge, NONE, Topology};
use super::*;

/// Per triangle and corner: tan of half the corner's angle and its cotangent.
#[derive(Debug, Clone, Copy)]
pub(super) struct Corners {
    pub(super) tan_half: [f64; 3],
    pub(super) cot: [f64; 3],
}

/// The corner angles of every triangle, refusing degenerate ones.
pub(super) fn triangle_geometry(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
) -> Result<Vec<Corners>, HarmonicError> {
    let mut out = Vec::with_capacity(triangles.len());
    for (t, tri) in triangles.iter().enumerate() {
        let p = tri.map(|v| positions[v as usize]);
        let twice_area = (p[1] - p[0]).cross(p[2] - p[0]).length();
        let longest = (0..3)
            .map(|c| p[c].distance_squared(p[(c + 1) % 3]))
            .fold(0.0, f64::max);
        if twice_area.is_nan() || twice_area <= DEGENERATE_TRIANGLE * longest {
            return Err(HarmonicError::DegenerateTriangle { triangle: t });
        }
        let mut corners = Corners {
            tan_half: [0.0; 3],
            cot: [0.0; 3],
        };
        for c in 0..3 {
            let u = p[(c + 1) % 3] - p[c];
            let v = p[(c + 2) % 3] - p[c];
            // tan(α/2) = sin α / (1 + cos α), stable for all but α → π.
            corners.tan_half[c] = twice_area / (u.length() * v.length() + u.dot(v));
            corners.cot[c] = u.dot(v) / twice_area;
        }
        out.push(corners);
    }
    Ok(out)
}

/// Loop vertices on the unit circle at their arc-length angles, in loop order.
pub(super) fn boundary_circle(
    positions: &[DVec3],
    boundary: &[u32],
    counter_clockwise: bool,
) -> Result<Vec<DVec2>, HarmonicError> {
    let n = boundary.len();
    let point = |k: usize| positions[boundary[k % n] as usize];
    let mut arc = Vec::with_capacity(n);
    let mut s = 0.0;
    for k in 0..n {
        arc.push(s);
        s += point(k).distance(point(k + 1));
    }
    if !(s > 0.0 && s.is_finite()) {
        return Err(HarmonicError::ZeroLength);
    }
    let sign = if counter_clockwise { 1.0 } else { -1.0 };
    Ok(arc
        .into_iter()
        .map(|a| DVec2::from_angle((sign * TAU * a / s).rem_euclid(TAU)))
        .collect())
}

/// The weights (w_ab, w_ba) of every edge, in the order of `topology.edges`,
/// and the weighting used.
pub(super) fn edge_weights(
    topology: &Topology,
    triangles: &[[u32; 3]],
    positions: &[DVec3],
    geometry: &[Corners],
    loop_position: &[u32],
    weighting: Weighting,
) -> (Vec<[f64; 2]>, Weighting) {
    let weights: Vec<[f64; 2]> = topology
        .edges
        .iter()
        .map(|e| edge_weight(e, triangles, positions, geometry, weighting))
        .collect();
    if weighting != Weighting::Cotangent {
        return (weights, weighting);
    }
    // Only edges with an interior end enter the solve.
    let interior = |v: u32| loop_position[v as usize] == NONE;
    let all_positive = topology
        .edges
        .iter()
        .zip(&weights)
        .all(|(e, w)| !(interior(e.a) || interior(e.b)) || w[0] > 0.0);
    if all_positive {
        (weights, Weighting::Cotangent)
    } else {
        let fallback = Weighting::MeanValue;
        let again = topology
            .edges
            .iter()
            .map(|e| edge_weight(e, triangles, positions, geometry, fallback))
            .collect();
        (again, fallback)
    }
}

/// (w_ab, w_ba) of one edge, summed over the one or two triangles beside it.
pub(super) fn edge_weight(
    edge: &Edge,
    triangles: &[[u32; 3]],
    positions: &[DVec3],
    geometry: &[Corners],
    weighting: Weighting,
) -> [f64; 2] {
    let mut w = [0.0; 2];
    for &half in edge.halves.iter().filter(|&&h| h != NONE) {
        let (t, c) = ((half / 3) as usize, (half % 3) as usize);
        let (from, to) = (
            topology::tail(triangles, half),
            topology::head(triangles, half),
        );
        let corners = &geometry[t];
        // This triangle's share of w_from,to and w_to,from.
        let (forward, backward) = match weighting {
            Weighting::Uniform => (0.5, 0.5),
            Weighting::MeanValue => {
                let length = positions[from as usize].distance(positions[to as usize]);
                (
                    corners.tan_half[c] / length,
                    corners.tan_half[(c + 1) % 3] / length,
                )
            }
            Weighting::Cotangent => {
                let opposite = 0.5 * corners.cot[(c + 2) % 3];
                (opposite, opposite)
            }
        };
        if from == edge.a {
            w[0] += forward;
            w[1] += backward;
        } else {
            w[0] += backward;
            w[1] += forward;
        }
    }
    w
}

/// Solves Σ_j w_ij (uv_i − uv_j) = 0 for the interior vertices, boundary
/// vertices fixed: one sparse factorisation, two right-hand sides (u and v).
///
/// `symmetric` weights give a symmetric positive definite matrix (a
/// Dirichlet Laplacian of a connected mesh), solved by Cholesky, which
/// costs about half of the LU that mean-value weights need.
pub(super) fn solve_interior(
    edges: &[Edge],
    weights: &[[f64; 2]],
    loop_position: &[u32],
    symmetric: bool,
    uv: &mut [DVec2],
) -> Result<(), HarmonicError> {
    // Interior vertices numbered 0..n in vertex order.
    let mut slot = vec![NONE; uv.len()];
    let mut n = 0usize;
    for (v, &k) in loop_position.iter().enumerate() {
        if k == NONE {
            slot[v] = n as u32;
            n += 1;
        }
    }
    if n == 0 {
        return Ok(());
    }
    let mut diagonal = vec![0.0; n];
    for (e, w) in edges.iter().zip(weights) {
        for (v, wv) in [(e.a, w[0]), (e.b, w[1])] {
            if slot[v as usize] != NONE {
                diagonal[slot[v as usize] as usize] += wv;
            }
        }
    }
    // LU rows are scaled to a unit diagonal, the pivots its partial
    // pivoting then prefers being the diagonal ones (low fill); Cholesky
    // needs the symmetric rows as they are.
    let row_scale = |i: usize| if symmetric { 1.0 } else { diagonal[i] };
    let mut triplets = Vec::with_capacity(n + 2 * edges.len());
    let mut rhs = Mat::<f64>::zeros(n, 2);
    for (i, &d) in diagonal.iter().enumerate() {
        triplets.push(Triplet::new(i, i, d / row_scale(i)));
    }
    for (e, w) in edges.iter().zip(weights) {
        for (row, col, wv) in [(e.a, e.b, w[0]), (e.b, e.a, w[1])] {
            let i = slot[row as usize];
            if i == NONE {
                continue;
            }
            let i = i as usize;
            let scaled = wv / row_scale(i);
            match slot[col as usize] {
                NONE => {
                    let fixed = uv[col as usize] * scaled;
                    rhs[(i, 0)] += fixed.x;
                    rhs[(i, 1)] += fixed.y;
                }
                j => triplets.push(Triplet::new(i, j as usize, -scaled)),
            }
        }
    }
    let matrix = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &triplets)
        .map_err(|e| HarmonicError::Solver(format!("{e:?}")))?;
    let x = factor_and_solve(&matrix, &rhs, symmetric)?;
    read_solution(x.as_ref(), &slot, uv)
}

/// Cholesky for a symmetric matrix (LU if that fails, as it may for a
/// matrix that is symmetric positive definite only up to rounding), LU
/// otherwise.
pub(super) fn factor_and_solve(
    matrix: &SparseColMat<usize, f64>,
    rhs: &Mat<f64>,
    symmetric: bool,
) -> Result<Mat<f64>, HarmonicError> {
    if symmetric && let Ok(llt) = matrix.sp_cholesky(faer::Side::Lower) {
        return Ok(llt.solve(rhs));
    }
    let lu = matrix
        .sp_lu()
        .map_err(|e| HarmonicError::Solver(format!("{e:?}")))?;
    Ok(lu.solve(rhs))
}

pub(super) fn read_solution(
    x: MatRef<'_, f64>,
    slot: &[u32],
    uv: &mut [DVec2],
) -> Result<(), HarmonicError> {
    for (v, &i) in slot.iter().enumerate() {
        if i != NONE {
            let p = DVec2::new(x[(i as usize, 0)], x[(i as usize, 1)]);
            if !p.is_finite() {
                return Err(HarmonicError::Solver(format!(
                    "vertex {v} came out as ({}, {})",
                    p.x, p.y
                )));
            }
            uv[v] = p;
        }
    }
    Ok(())
}
