//! Wavefront OBJ: `v` lines and `f` lines; everything else (normals, texture
//! coordinates, groups, materials, lines and points) is skipped.

use super::error::Problem;
use super::text::{Words, first_binary_byte, parse_f32, parse_i64, quote};
use super::weld::{RawMesh, check_finite};
use crate::geometry::mesh::Mesh;
use glam::Vec3;
use std::borrow::Cow;
use std::io::{self, Write};

/// Writes `mesh` as Wavefront OBJ: positions, normals and triangles
/// (1-based, each corner with its own normal).
pub fn write_obj(mesh: &Mesh, out: &mut impl Write) -> io::Result<()> {
    writeln!(
        out,
        "# plate-sculpt: {} vertices, {} triangles",
        mesh.vertex_count(),
        mesh.triangle_count()
    )?;
    // `{}` prints the shortest decimal that reads back as the same f32.
    for p in mesh.positions() {
        writeln!(out, "v {} {} {}", p.x, p.y, p.z)?;
    }
    for n in mesh.normals() {
        writeln!(out, "vn {} {} {}", n.x, n.y, n.z)?;
    }
    for [a, b, c] in mesh.triangles() {
        let (a, b, c) = (a + 1, b + 1, c + 1);
        writeln!(out, "f {a}//{a} {b}//{b} {c}//{c}")?;
    }
    Ok(())
}

/// Reads the vertices and faces of an OBJ file.
pub(crate) fn read(bytes: &[u8]) -> Result<RawMesh, Problem> {
    // Unknown statements are skipped, so without this random bytes would
    // pass as a file without faces.
    if let Some(at) = first_binary_byte(bytes) {
        return Err(Problem::Invalid(format!(
            "it holds binary data (byte {at} is not text)"
        )));
    }
    let mut mesh = RawMesh::default();
    let mut faces = 0;
    let mut corners = Vec::new();
    // Positive indices may name vertices that come later (rare, but not
    // forbidden); they are checked once the vertex count is known.
    let mut forward: Vec<(usize, i64)> = Vec::new();
    for (line_number, line) in lines(bytes) {
        let content = match line.iter().position(|&b| b == b'#') {
            Some(comment) => &line[..comment],
            None => &line[..],
        };
        let mut words = Words::new(content, line_number);
        match words.next() {
            Some(b"v") => {
                let mut xyz = [0.0; 3];
                for c in &mut xyz {
                    let word = words.next().ok_or_else(|| {
                        Problem::Invalid(format!(
                            "line {line_number}: a vertex needs three coordinates"
                        ))
                    })?;
                    *c = parse_f32(word).ok_or_else(|| {
                        Problem::Invalid(format!(
                            "line {line_number}: {} is not a number",
                            quote(word)
                        ))
                    })?;
                }
                let p = Vec3::from_array(xyz);
                check_finite(p, "vertex", mesh.positions.len() + 1)?;
                mesh.push_position(p)?;
            }
            Some(b"f") => {
                faces += 1;
                corners.clear();
                for word in words {
                    let index_word = word.split(|&b| b == b'/').next().unwrap_or(word);
                    let index = parse_i64(index_word).ok_or_else(|| {
                        Problem::Invalid(format!(
                            "line {line_number}: {} is not a vertex index",
                            quote(word)
                        ))
                    })?;
                    corners.push(resolve(index, faces, mesh.positions.len(), &mut forward)?);
                }
                if corners.len() < 3 {
                    return Err(Problem::Invalid(format!(
                        "line {line_number}: face {faces} has {} corners, and a face needs at least 3",
                        corners.len()
                    )));
                }
                mesh.push_polygon(&corners)?;
            }
            _ => {}
        }
    }
    let vertices = mesh.positions.len();
    if let Some(&(face, index)) = forward.iter().find(|(_, i)| *i as usize > vertices) {
        return Err(Problem::IndexOutOfRange {
            face,
            index,
            vertices,
        });
    }
    if faces == 0 {
        return Err(Problem::NoFaces);
    }
    Ok(mesh)
}

/// The 0-based vertex of an OBJ index: from 1 counting from the start, from
/// -1 counting back from the latest vertex.
fn resolve(
    index: i64,
    face: usize,
    vertices_so_far: usize,
    forward: &mut Vec<(usize, i64)>,
) -> Result<u32, Problem> {
    let out_of_range = Problem::IndexOutOfRange {
        face,
        index,
        vertices: vertices_so_far,
    };
    match index {
        0 => Err(Problem::Invalid(format!(
            "face {face} refers to vertex 0, but OBJ counts vertices from 1"
        ))),
        i if i < 0 => {
            let back = vertices_so_far as i64 + i;
            if back < 0 {
                Err(out_of_range)
            } else {
                Ok(back as u32)
            }
        }
        i => {
            let zero_based = u32::try_from(i - 1).map_err(|_| out_of_range)?;
            if zero_based as usize >= vertices_so_far {
                forward.push((face, i));
            }
            Ok(zero_based)
        }
    }
}

/// The logical lines of the file with the number of the line each starts on:
/// a line ending in a backslash continues on the next.
fn lines(bytes: &[u8]) -> impl Iterator<Item = (usize, Cow<'_, [u8]>)> {
    let mut physical = bytes.split(|&b| b == b'\n').enumerate();
    std::iter::from_fn(move || {
        let (n, first) = physical.next()?;
        let first = first.strip_suffix(b"\r").unwrap_or(first);
        let Some(head) = first.strip_suffix(b"\\") else {
            return Some((n + 1, Cow::Borrowed(first)));
        };
        let mut joined = head.to_vec();
        for (_, next) in physical.by_ref() {
            let next = next.strip_suffix(b"\r").unwrap_or(next);
            joined.push(b' ');
            match next.strip_suffix(b"\\") {
                Some(more) => joined.extend_from_slice(more),
                None => {
                    joined.extend_from_slice(next);
                    break;
                }
            }
        }
        Some((n + 1, Cow::Owned(joined)))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_indices_in_every_corner_form() {
        let raw = read(
            b"# a quad and a triangle\nv 0 0 0\nv 1 0 0\r\nv 1 1 0 1.0\nv 0 1 0 0.5 0.5 0.5\n\
              vt 0 0\nvn 0 0 1\ng quad\nf 1/1/1 2/1/1 3//1 4 # the quad\nf -4 -2 -1\n",
        )
        .unwrap();
        assert_eq!(raw.positions.len(), 4);
        assert_eq!(raw.positions[3], Vec3::new(0.0, 1.0, 0.0));
        assert_eq!(raw.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 2, 3]]);
    }

    #[test]
    fn joins_continued_lines_and_allows_later_vertices() {
        let raw = read(b"f 1 2 \\\n 3\nv 0 0 0\nv 1 0 0\nv \\\n0 1 0\n").unwrap();
        assert_eq!(raw.triangles, vec![[0, 1, 2]]);
        assert_eq!(raw.positions[2], Vec3::Y);
    }

    #[test]
    fn names_the_line_and_face_of_a_bad_statement() {
        assert_eq!(
            read(b"v 0 0 0\nv 1 0\n").unwrap_err(),
            Problem::Invalid("line 2: a vertex needs three coordinates".into())
        );
        assert_eq!(
            read(b"v 0 0 zero\n").unwrap_err(),
            Problem::Invalid("line 1: \"zero\" is not a number".into())
        );
        assert_eq!(
            read(b"v 0 0 0\nv 1 0 0\nf 1 2\n").unwrap_err(),
            Problem::Invalid("line 3: face 1 has 2 corners, and a face needs at least 3".into())
        );
        assert_eq!(
            read(b"v 0 0 0\nv 1 0 0\nv 1 1 0\nf 0 1 2\n").unwrap_err(),
            Problem::Invalid("face 1 refers to vertex 0, but OBJ counts vertices from 1".into())
        );
        assert_eq!(
            read(b"v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 -4\n").unwrap_err(),
            Problem::IndexOutOfRange {
                face: 1,
                index: -4,
                vertices: 3
            }
        );
        assert_eq!(
            read(b"v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 x/1\n").unwrap_err(),
            Problem::Invalid("line 4: \"x/1\" is not a vertex index".into())
        );
    }

    #[test]
    fn writes_every_vertex_normal_and_face() {
        let mesh = crate::geometry::surfaces::BuiltinSurface::Plane.tessellate(2);
        let mut bytes = Vec::new();
        write_obj(&mesh, &mut bytes).unwrap();
        let text = String::from_utf8(bytes).unwrap();
        assert_eq!(text.lines().filter(|l| l.starts_with("v ")).count(), 9);
        assert_eq!(text.lines().filter(|l| l.starts_with("vn ")).count(), 9);
        assert_eq!(text.lines().filter(|l| l.starts_with("f ")).count(), 8);
        assert!(text.contains("v -3 -3 0"));
    }
}
