//! Is the mesh a disk whose only boundary is the given loop? And its edges,
//! each with the one or two half-edges that use it, for the weights.
//!
//! A half-edge `3 t + c` runs from corner c to corner (c + 1) % 3 of
//! triangle t. Edges are found by bucketing half-edges by their smaller
//! vertex (a counting sort, O(V + T)) and matching within each small bucket,
//! which beats a hash map or a global sort on a 100k-vertex region.

use super::HarmonicError;

/// No second half-edge: a boundary edge.
pub(super) const NONE: u32 = u32::MAX;

/// One undirected edge of the mesh.
#[derive(Debug, Clone, Copy)]
pub(super) struct Edge {
    /// The smaller vertex index.
    pub a: u32,
    /// The larger vertex index.
    pub b: u32,
    /// The half-edges using this edge; the second is [`NONE`] on the boundary.
    pub halves: [u32; 2],
}

/// What the checks found out about a valid disk mesh.
#[derive(Debug, Clone)]
pub(super) struct Topology {
    /// Every undirected edge once.
    pub edges: Vec<Edge>,
    /// True when the loop runs the same way as its triangles' edges (the
    /// region on the loop's left, seen from the side the triangles face).
    pub loop_follows_triangles: bool,
}

/// The vertex a half-edge starts from.
#[inline]
pub(super) fn tail(triangles: &[[u32; 3]], half: u32) -> u32 {
    triangles[(half / 3) as usize][(half % 3) as usize]
}

/// The vertex a half-edge ends at.
#[inline]
pub(super) fn head(triangles: &[[u32; 3]], half: u32) -> u32 {
    triangles[(half / 3) as usize][((half + 1) % 3) as usize]
}

/// All checks of the mesh and its loop, in the order that gives the most
/// telling message first (a bad index before anything that would read it).
pub(super) fn analyse(
    vertex_count: usize,
    triangles: &[[u32; 3]],
    boundary: &[u32],
) -> Result<Topology, HarmonicError> {
    check_indices(vertex_count, triangles, boundary)?;
    check_loop_vertices(vertex_count, boundary)?;
    let edges = edges(vertex_count, triangles)?;
    check_every_vertex_used(vertex_count, triangles)?;
    check_connected(vertex_count, &edges)?;
    let loop_follows_triangles = check_loop_edges(triangles, &edges, boundary)?;
    let boundary_edges = edges.iter().filter(|e| e.halves[1] == NONE).count();
    if boundary_edges > boundary.len() {
        return Err(HarmonicError::OtherBoundary {
            edges: boundary_edges - boundary.len(),
        });
    }
    // Connected, one boundary loop: χ = V − E + F = 1 − 2g for g handles.
    let euler = vertex_count as i64 - edges.len() as i64 + triangles.len() as i64;
    if euler != 1 {
        return Err(HarmonicError::NotADisk {
            handles: (1 - euler).max(0) / 2,
        });
    }
    Ok(Topology {
        edges,
        loop_follows_triangles,
    })
}

fn check_indices(
    vertex_count: usize,
    triangles: &[[u32; 3]],
    boundary: &[u32],
) -> Result<(), HarmonicError> {
    for (t, tri) in triangles.iter().enumerate() {
        if let Some(&v) = tri.iter().find(|&&v| v as usize >= vertex_count) {
            return Err(HarmonicError::TriangleIndex {
                triangle: t,
                vertex: v,
                vertices: vertex_count,
            });
        }
        if tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0] {
            return Err(HarmonicError::DegenerateTriangle { triangle: t });
        }
    }
    if let Some(k) = boundary.iter().position(|&v| v as usize >= vertex_count) {
        return Err(HarmonicError::BoundaryIndex {
            position: k,
            vertex: boundary[k],
            vertices: vertex_count,
        });
    }
    Ok(())
}

fn check_loop_vertices(vertex_count: usize, boundary: &[u32]) -> Result<(), HarmonicError> {
    if boundary.len() < 3 {
        return Err(HarmonicError::TooFewBoundaryVertices(boundary.len()));
    }
    let mut seen = vec![NONE; vertex_count];
    for (k, &v) in boundary.iter().enumerate() {
        let first = seen[v as usize];
        if first != NONE {
            return Err(HarmonicError::RepeatedBoundaryVertex {
                vertex: v,
                first: first as usize,
                second: k,
            });
        }
        seen[v as usize] = k as u32;
    }
    Ok(())
}

/// Every undirected edge once, checked to be used by one or two triangles,
/// and by two only in opposite directions (a consistently oriented mesh).
fn edges(vertex_count: usize, triangles: &[[u32; 3]]) -> Result<Vec<Edge>, HarmonicError> {
    let halves = 3 * triangles.len();
    if halves >= NONE as usize {
        return Err(HarmonicError::TooLarge(triangles.len()));
    }
    let lower = |h: u32| tail(triangles, h).min(head(triangles, h));
    let upper = |h: u32| tail(triangles, h).max(head(triangles, h));
    // Counting sort of half-edges by their smaller vertex.
    let mut start = vec![0u32; vertex_count + 1];
    for h in 0..halves as u32 {
        start[lower(h) as usize + 1] += 1;
    }
    for v in 0..vertex_count {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut sorted = vec![0u32; halves];
    for h in 0..halves as u32 {
        let slot = &mut fill[lower(h) as usize];
        sorted[*slot as usize] = h;
        *slot += 1;
    }
    let mut edges = Vec::with_capacity(halves / 2 + vertex_count);
    for v in 0..vertex_count {
        let bucket = &mut sorted[start[v] as usize..start[v + 1] as usize];
        // A vertex has a handful of edges: sorting its bucket is cheap.
        bucket.sort_unstable_by_key(|&h| upper(h));
        for group in bucket.chunk_by(|&x, &y| upper(x) == upper(y)) {
            edges.push(edge_of(triangles, group)?);
        }
    }
    Ok(edges)
}

fn edge_of(triangles: &[[u32; 3]], group: &[u32]) -> Result<Edge, HarmonicError> {
    let h = group[0];
    let (a, b) = {
        let (t, u) = (tail(triangles, h), head(triangles, h));
        (t.min(u), t.max(u))
    };
    match *group {
        [only] => Ok(Edge {
            a,
            b,
            halves: [only, NONE],
        }),
        [first, second] if tail(triangles, first) != tail(triangles, second) => Ok(Edge {
            a,
            b,
            halves: [first, second],
        }),
        [_, _] => Err(HarmonicError::InconsistentOrientation { a, b }),
        _ => Err(HarmonicError::NonManifoldEdge {
            a,
            b,
            triangles: group.len(),
        }),
    }
}

fn check_every_vertex_used(
    vertex_count: usize,
    triangles: &[[u32; 3]],
) -> Result<(), HarmonicError> {
    let mut used = vec![false; vertex_count];
    for tri in triangles {
        for &v in tri {
            used[v as usize] = true;
        }
    }
    match used.iter().position(|u| !u) {
        Some(v) => Err(HarmonicError::UnusedVertex(v as u32)),
        None => Ok(()),
    }
}

/// Union-find over the edges: one piece, or the count of pieces.
fn check_connected(vertex_count: usize, edges: &[Edge]) -> Result<(), HarmonicError> {
    let mut parent: Vec<u32> = (0..vertex_count as u32).collect();
    fn root(parent: &mut [u32], mut v: u32) -> u32 {
        while parent[v as usize] != v {
            // Path halving keeps the trees flat.
            let up = parent[parent[v as usize] as usize];
            parent[v as usize] = up;
            v = up;
        }
        v
    }
    let mut pieces = vertex_count;
    for e in edges {
        let (ra, rb) = (root(&mut parent, e.a), root(&mut parent, e.b));
        if ra != rb {
            parent[ra as usize] = rb;
            pieces -= 1;
        }
    }
    if pieces > 1 {
        return Err(HarmonicError::NotConnected { pieces });
    }
    Ok(())
}

/// Each step of the loop must be a boundary edge of the mesh, all taken the
/// same way relative to their triangles; returns that way.
fn check_loop_edges(
    triangles: &[[u32; 3]],
    edges: &[Edge],
    boundary: &[u32],
) -> Result<bool, HarmonicError> {
    let n = boundary.len();
    let mut follows = None;
    for k in 0..n {
        let (from, to) = (boundary[k], boundary[(k + 1) % n]);
        let key = (from.min(to), from.max(to));
        let found = edges
            .binary_search_by(|e| (e.a, e.b).cmp(&key))
            .map(|i| edges[i]);
        let edge = match found {
            Ok(edge) if edge.halves[1] == NONE => edge,
            Ok(_) => return Err(HarmonicError::LoopCrossesMesh { from, to }),
            Err(_) => return Err(HarmonicError::LoopNotAnEdge { from, to }),
        };
        let this_way = tail(triangles, edge.halves[0]) == from;
        if *follows.get_or_insert(this_way) != this_way {
            return Err(HarmonicError::LoopTurnsBack { from, to });
        }
    }
    Ok(follows.unwrap_or(true))
}
