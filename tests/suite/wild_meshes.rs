//! Meshes as they come from the wild: zero-area and duplicate triangles,
//! an edge with three triangles, several pieces, vertices no triangle uses,
//! inconsistent winding, a closed surface and one that is all boundary.
//! Each is imported from an OBJ file and given a region (a triangle of
//! boundary points snapped to its vertices, as clicks are): either the
//! region works — it moves vertices inside it, keeps its boundary and
//! every other piece where they were — or it is refused with a message
//! that says what is wrong. Nothing panics.

use glam::Vec3;
use plate_sculpt::io;
use plate_sculpt::scene::{Refine, Scene};

/// An OBJ of `positions` and `faces` (1-based, as OBJ counts).
fn obj(positions: &[[f32; 3]], faces: &[Vec<u32>]) -> String {
    let mut text = String::new();
    for p in positions {
        text += &format!("v {} {} {}\n", p[0], p[1], p[2]);
    }
    for f in faces {
        let corners: Vec<String> = f.iter().map(|i| i.to_string()).collect();
        text += &format!("f {}\n", corners.join(" "));
    }
    text
}

/// A flat sheet of `n` × `n` quads on [0, n]² at height `z`, offset by
/// `first` vertices (for meshes of several pieces), two triangles a quad.
fn sheet(n: u32, x0: f32, z: f32, first: u32) -> (Vec<[f32; 3]>, Vec<Vec<u32>>) {
    let side = n + 1;
    let mut positions = Vec::new();
    for j in 0..side {
        for i in 0..side {
            positions.push([x0 + i as f32, j as f32, z]);
        }
    }
    let mut faces = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let v = first + j * side + i + 1;
            faces.push(vec![v, v + 1, v + side + 1]);
            faces.push(vec![v, v + side + 1, v + side]);
        }
    }
    (positions, faces)
}

/// What closing a triangle of points at `corners` (file units) gave.
enum Outcome {
    /// The region moved this many vertices; the scene is kept for checks.
    Works(Box<Scene>, usize),
    /// The message of the refusal (of a point, or of closing).
    Refused(String),
}

fn region(text: &str, corners: &[[f32; 3]]) -> Outcome {
    region_refined(text, corners, Refine::Off)
}

/// [`region`] with small regions refined as `refine` says. The tests count
/// the vertices of the mesh as the file gives it, so they turn off the
/// refinement the page applies to small regions (on by default).
fn region_refined(text: &str, corners: &[[f32; 3]], refine: Refine) -> Outcome {
    let imported = io::import(text.as_bytes(), "wild.obj").unwrap_or_else(|e| panic!("{e}"));
    let mut scene = Scene::imported(imported, "wild.obj");
    scene.set_refine(refine);
    let placement = scene.placement();
    for c in corners {
        let world = placement.to_world(Vec3::from_array(*c));
        if let Err(e) = scene.add_point_near(world) {
            return Outcome::Refused(e.to_string());
        }
    }
    match scene.close() {
        Ok(()) => {
            let moved = moved(&scene).len();
            Outcome::Works(Box::new(scene), moved)
        }
        Err(e) => Outcome::Refused(e.to_string()),
    }
}

impl std::fmt::Debug for Outcome {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Outcome::Works(_, n) => write!(f, "works, moving {n} vertices"),
            Outcome::Refused(m) => write!(f, "refused: {m}"),
        }
    }
}

/// The vertices the region's deformation moves by more than 1e-9 (the
/// boundary's corners move by 1e-13: their ρ, from single-precision chart
/// coordinates, is 1 to 1e-7).
fn moved(scene: &Scene) -> Vec<usize> {
    scene
        .mesh()
        .positions()
        .iter()
        .zip(scene.deformed_positions())
        .enumerate()
        .filter(|(_, (p, q))| p.distance(*q) > 1e-9)
        .map(|(i, _)| i)
        .collect()
}

/// The corners of a triangle round the middle of a sheet of `n` quads.
fn triangle_on(n: u32, x0: f32, z: f32) -> Vec<[f32; 3]> {
    let m = n as f32;
    vec![
        [x0 + 0.2 * m, 0.2 * m, z],
        [x0 + 0.8 * m, 0.2 * m, z],
        [x0 + 0.5 * m, 0.8 * m, z],
    ]
}

/// Asserts that the region works: it moves `expected` vertices, each where
/// `may_move` allows and none a boundary point; returns them.
#[track_caller]
fn works(outcome: Outcome, expected: usize, may_move: impl Fn(Vec3) -> bool) -> Vec<usize> {
    let Outcome::Works(scene, count) = outcome else {
        panic!("refused: {outcome:?}");
    };
    let placement = scene.placement();
    let moved = moved(&scene);
    assert_eq!(count, expected, "vertices moved");
    for &v in &moved {
        let p = placement.to_file(scene.mesh().positions()[v]);
        assert!(may_move(p), "vertex {v} at {p} moved");
    }
    for point in scene.points() {
        assert!(
            !moved.contains(&(point.vertex.unwrap() as usize)),
            "a boundary point moved"
        );
    }
    assert!(scene.readouts().max_displacement > 0.0);
    moved
}

#[track_caller]
fn refused(outcome: Outcome, message: &str) {
    match outcome {
        Outcome::Refused(m) => assert_eq!(m, message),
        Outcome::Works(_, n) => panic!("worked, moving {n} vertices"),
    }
}

fn inside_the_sheet(p: Vec3) -> bool {
    (0.0..=10.0).contains(&p.x) && (0.0..=10.0).contains(&p.y) && p.z.abs() < 1e-4
}

#[test]
fn a_clean_sheet_and_one_with_zero_area_triangles_give_the_same_region() {
    let (p, f) = sheet(10, 0.0, 0.0, 0);
    works(
        region(&obj(&p, &f), &triangle_on(10, 0.0, 0.0)),
        13,
        inside_the_sheet,
    );
    let mut degenerate = f.clone();
    // A triangle with a corner twice, one of three points on a line, one of
    // one point three times.
    degenerate.extend([vec![1, 1, 2], vec![1, 2, 3], vec![50, 50, 50]]);
    works(
        region(&obj(&p, &degenerate), &triangle_on(10, 0.0, 0.0)),
        13,
        inside_the_sheet,
    );
    // Refined as the page does by default, both move the same vertices too.
    let refined = |faces: &[Vec<u32>]| match region_refined(
        &obj(&p, faces),
        &triangle_on(10, 0.0, 0.0),
        Refine::Auto,
    ) {
        Outcome::Works(_, n) => n,
        Outcome::Refused(m) => panic!("refused: {m}"),
    };
    let clean = refined(&f);
    assert!(
        clean > 13 * 50,
        "refinement splits the region: {clean} vertices move"
    );
    assert_eq!(refined(&degenerate), clean);
}

#[test]
fn duplicate_triangles_are_named() {
    let (p, f) = sheet(10, 0.0, 0.0, 0);
    let twice: Vec<Vec<u32>> = f.iter().chain(&f).cloned().collect();
    refused(
        region(&obj(&p, &twice), &triangle_on(10, 0.0, 0.0)),
        "the mesh branches along the boundary: 21 of its edges have more than two triangles (duplicated or \
         extra faces), so the boundary has no one inside there; draw it elsewhere or repair the mesh",
    );
}

#[test]
fn an_edge_of_three_triangles_is_named_on_the_boundary_and_left_alone_elsewhere() {
    // A fin standing on the diagonal from (5, 5) to (6, 6).
    let (mut p, mut f) = sheet(10, 0.0, 0.0, 0);
    p.push([5.5, 5.5, 1.0]);
    let v = 5 * 11 + 5 + 1;
    f.push(vec![v, v + 12, p.len() as u32]);
    let text = obj(&p, &f);
    refused(
        region(&text, &[[5.0, 5.0, 0.0], [6.0, 6.0, 0.0], [6.0, 5.0, 0.0]]),
        "the mesh branches along the boundary: 1 of its edges have more than two triangles (duplicated or \
         extra faces), so the boundary has no one inside there; draw it elsewhere or repair the mesh",
    );
    works(
        region(&text, &[[1.0, 1.0, 0.0], [4.0, 1.0, 0.0], [2.0, 4.0, 0.0]]),
        3,
        |p| p.x < 4.5 && p.y < 4.5 && p.z.abs() < 1e-4,
    );
}

#[test]
fn a_region_on_one_piece_leaves_the_others_alone() {
    let (mut p, mut f) = sheet(10, 0.0, 0.0, 0);
    let (q, g) = sheet(10, 20.0, 0.0, p.len() as u32);
    p.extend(q);
    f.extend(g);
    let text = obj(&p, &f);
    works(
        region(&text, &triangle_on(10, 0.0, 0.0)),
        13,
        inside_the_sheet,
    );
    works(region(&text, &triangle_on(10, 20.0, 0.0)), 13, |p| {
        p.x >= 20.0
    });
    refused(
        region(&text, &[[2.0, 2.0, 0.0], [8.0, 2.0, 0.0], [25.0, 8.0, 0.0]]),
        "that point is on a separate piece of the mesh from the previous one; keep the boundary on one piece",
    );
}

#[test]
fn vertices_no_triangle_uses_stay_where_they_are() {
    let (mut p, f) = sheet(10, 0.0, 0.0, 0);
    // One far away (it widens the view box), one just above the region.
    p.push([100.0, 100.0, 100.0]);
    p.push([5.0, 5.0, 0.5]);
    works(
        region(&obj(&p, &f), &triangle_on(10, 0.0, 0.0)),
        13,
        inside_the_sheet,
    );
}

#[test]
fn inconsistent_winding_is_named() {
    let (p, f) = sheet(10, 0.0, 0.0, 0);
    let flipped: Vec<Vec<u32>> = f
        .iter()
        .enumerate()
        .map(|(k, t)| {
            if k % 3 == 0 {
                vec![t[0], t[2], t[1]]
            } else {
                t.clone()
            }
        })
        .collect();
    refused(
        region(&obj(&p, &flipped), &triangle_on(10, 0.0, 0.0)),
        "the mesh's triangles are not wound consistently in the region (28 pairs of neighbours face opposite \
         ways), so its normals are not defined there; repair the mesh (orient its faces) first",
    );
}

#[test]
fn a_closed_surface_takes_a_region_on_one_side() {
    works(
        region(
            &closed_box(),
            &[[0.1, 0.1, 1.0], [0.9, 0.1, 1.0], [0.5, 0.9, 1.0]],
        ),
        4,
        |p| (p.z - 1.0).abs() < 1e-4,
    );
}

#[test]
fn a_mesh_that_is_all_boundary_has_no_inside_vertex() {
    // A strip one triangle wide (consistently wound): every vertex is on
    // its boundary.
    let p: Vec<[f32; 3]> = (0..12).map(|i| [i as f32, (i % 2) as f32, 0.0]).collect();
    let f: Vec<Vec<u32>> = (1..=10)
        .map(|i| {
            if i % 2 == 1 {
                vec![i, i + 1, i + 2]
            } else {
                vec![i + 1, i, i + 2]
            }
        })
        .collect();
    refused(
        region(
            &obj(&p, &f),
            &[[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [1.0, 1.0, 0.0]],
        ),
        "the region is too small to contain any vertex of the mesh; draw a larger one or raise the resolution",
    );
    // Triangles that share nothing: a boundary cannot go from one to another.
    let mut p = Vec::new();
    let mut f = Vec::new();
    for k in 0..10u32 {
        let x = k as f32 * 2.0;
        p.extend([[x, 0.0, 0.0], [x + 1.0, 0.0, 0.0], [x, 1.0, 0.0]]);
        f.push(vec![3 * k + 1, 3 * k + 2, 3 * k + 3]);
    }
    refused(
        region(
            &obj(&p, &f),
            &[[0.0, 0.0, 0.0], [3.0, 0.0, 0.0], [2.0, 1.0, 0.0]],
        ),
        "that point is on a separate piece of the mesh from the previous one; keep the boundary on one piece",
    );
}

/// The surface of the unit cube, each face 4 × 4 quads, welded at the edges.
fn closed_box() -> String {
    let mut text = String::new();
    let n = 4;
    let mut count = 0;
    let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
        ([0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
        ([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
        ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
    ];
    for (o, u, v) in faces {
        let base = count;
        for j in 0..=n {
            for i in 0..=n {
                let (a, b) = (i as f32 / n as f32, j as f32 / n as f32);
                let p = [0, 1, 2].map(|k| o[k] + u[k] * a + v[k] * b);
                text += &format!("v {} {} {}\n", p[0], p[1], p[2]);
                count += 1;
            }
        }
        for j in 0..n {
            for i in 0..n {
                let w = base + j * (n + 1) + i + 1;
                text += &format!(
                    "f {} {} {}\nf {} {} {}\n",
                    w,
                    w + 1,
                    w + n + 2,
                    w,
                    w + n + 2,
                    w + n + 1
                );
            }
        }
    }
    text
}

/// Found by the scene fuzz target: after a refined region closed, the next
/// click (which starts a new boundary) was found on the refined mesh and
/// kept one of its vertices while the mesh went back to the file's, and the
/// second click panicked on that vertex. Now the new boundary lies on the
/// file's mesh from its first point.
#[test]
fn clicks_after_a_refined_region_start_a_boundary_on_the_files_mesh() {
    let (p, f) = sheet(10, 0.0, 0.0, 0);
    let Outcome::Works(mut scene, moved) =
        region_refined(&obj(&p, &f), &triangle_on(10, 0.0, 0.0), Refine::Auto)
    else {
        panic!("the refined region closes");
    };
    assert!(moved > 13 * 50, "refined: {moved} vertices move");
    assert!(scene.mesh().vertex_count() > p.len());
    let placement = scene.placement();
    // Points that are vertices of the refined mesh only (quarter steps).
    for c in [[2.25, 2.25, 0.0], [7.75, 2.25, 0.0], [5.25, 7.75, 0.0]] {
        let world = placement.to_world(Vec3::from_array(c));
        scene.add_point_near(world).unwrap();
        assert_eq!(
            scene.mesh().vertex_count(),
            p.len(),
            "the file's mesh is back"
        );
    }
    scene.close().unwrap();
    assert!(scene.readouts().region_vertices > 13 * 50);
}
