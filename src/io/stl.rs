//! STL: binary (an 80-byte header, a triangle count, 50 bytes a triangle)
//! and ASCII (`solid … facet … vertex x y z … endsolid`). Each triangle lists
//! its own corners; welding joins them afterwards.

use super::MAX_TRIANGLES;
use super::error::Problem;
use super::text::{Words, first_binary_byte, parse_f32, quote};
use super::weld::{RawMesh, check_finite};
use crate::geometry::mesh::Mesh;
use glam::Vec3;

const HEADER: usize = 84;
const TRIANGLE: usize = 50;

/// Reads binary or ASCII STL, deciding by size: binary files are exactly
/// `84 + 50 n` bytes for the `n` in their header, and some start with
/// "solid" just as ASCII files do.
pub(crate) fn read(bytes: &[u8]) -> Result<RawMesh, Problem> {
    // In u64: 50 times a u32 count overflows wasm32's usize.
    let announced = |count: usize| HEADER as u64 + TRIANGLE as u64 * count as u64;
    if let Some(count) = binary_count(bytes)
        && announced(count) == bytes.len() as u64
    {
        return read_binary(bytes, count);
    }
    // A binary file whose size is off still has binary bytes in its first
    // triangles, even if its header starts with "solid".
    let start = &bytes[..bytes.len().min(512)];
    if bytes.trim_ascii_start().starts_with(b"solid") && first_binary_byte(start).is_none() {
        return read_ascii(bytes);
    }
    let Some(count) = binary_count(bytes) else {
        return Err(Problem::Truncated(format!(
            "a binary STL file starts with an {HEADER}-byte header, but the file has {} bytes",
            bytes.len()
        )));
    };
    let announced = announced(count);
    if (bytes.len() as u64) < announced {
        return Err(Problem::Truncated(format!(
            "its header announces {count} triangles ({announced} bytes) but the file has {} bytes",
            bytes.len()
        )));
    }
    // Some writers pad the end; the triangles are all there.
    read_binary(bytes, count)
}

/// The triangle count of a binary header, if there is a header.
fn binary_count(bytes: &[u8]) -> Option<usize> {
    let count = bytes.get(80..HEADER)?;
    Some(u32::from_le_bytes(count.try_into().ok()?) as usize)
}

fn read_binary(bytes: &[u8], count: usize) -> Result<RawMesh, Problem> {
    if count == 0 {
        return Err(Problem::NoFaces);
    }
    if count > MAX_TRIANGLES {
        return Err(Problem::TooManyTriangles);
    }
    let mut mesh = RawMesh {
        positions: Vec::with_capacity(3 * count),
        triangles: Vec::with_capacity(count),
    };
    for (t, record) in bytes[HEADER..HEADER + TRIANGLE * count]
        .chunks_exact(TRIANGLE)
        .enumerate()
    {
        // After the normal (12 bytes): three corners of three f32s.
        let f = |i: usize| {
            let at = 12 + 4 * i;
            f32::from_le_bytes([record[at], record[at + 1], record[at + 2], record[at + 3]])
        };
        let first = mesh.positions.len() as u32;
        for corner in 0..3 {
            let p = Vec3::new(f(3 * corner), f(3 * corner + 1), f(3 * corner + 2));
            check_finite(p, "triangle", t + 1)?;
            mesh.positions.push(p);
        }
        mesh.triangles.push([first, first + 1, first + 2]);
    }
    Ok(mesh)
}

fn read_ascii(bytes: &[u8]) -> Result<RawMesh, Problem> {
    let mut words = Words::new(bytes, 1);
    let mut mesh = RawMesh::default();
    let mut corners = Vec::with_capacity(3);
    let mut facets = 0;
    let unfinished = |facets: usize| {
        Problem::Truncated(format!(
            "it stops inside facet {}, before its endfacet",
            facets
        ))
    };
    loop {
        // At the start of a solid: its name is the rest of the line.
        match words.next() {
            Some(b"solid") => words.skip_line(),
            Some(word) => {
                return Err(Problem::Invalid(format!(
                    "line {}: expected \"solid\", found {}",
                    words.line(),
                    quote(word)
                )));
            }
            None if facets == 0 => return Err(Problem::NoFaces),
            None => return Ok(mesh),
        }
        loop {
            match words.next() {
                Some(b"facet") => {}
                Some(b"endsolid") => {
                    words.skip_line();
                    break;
                }
                Some(word) => {
                    return Err(Problem::Invalid(format!(
                        "line {}: expected \"facet\" or \"endsolid\", found {}",
                        words.line(),
                        quote(word)
                    )));
                }
                None => {
                    return Err(Problem::Truncated(format!(
                        "it stops after facet {facets}, before endsolid"
                    )));
                }
            }
            facets += 1;
            // The facet's normal is recomputed from the corners, so its
            // words are skipped up to "outer loop".
            loop {
                match words.next() {
                    Some(b"outer") => break,
                    Some(_) => {}
                    None => return Err(unfinished(facets)),
                }
            }
            if words.next() != Some(b"loop") {
                return Err(Problem::Invalid(format!(
                    "line {}: expected \"loop\" after \"outer\"",
                    words.line()
                )));
            }
            corners.clear();
            loop {
                match words.next() {
                    Some(b"vertex") => {
                        let mut xyz = [0.0; 3];
                        for c in &mut xyz {
                            let word = words.next().ok_or_else(|| unfinished(facets))?;
                            *c = parse_f32(word).ok_or_else(|| {
                                Problem::Invalid(format!(
                                    "line {}: {} is not a number",
                                    words.line(),
                                    quote(word)
                                ))
                            })?;
                        }
                        let p = Vec3::from_array(xyz);
                        check_finite(p, "triangle", facets)?;
                        corners.push(mesh.positions.len() as u32);
                        mesh.push_position(p)?;
                    }
                    Some(b"endloop") => break,
                    Some(word) => {
                        return Err(Problem::Invalid(format!(
                            "line {}: expected \"vertex\" or \"endloop\", found {}",
                            words.line(),
                            quote(word)
                        )));
                    }
                    None => return Err(unfinished(facets)),
                }
            }
            match words.next() {
                Some(b"endfacet") => {}
                Some(word) => {
                    return Err(Problem::Invalid(format!(
                        "line {}: expected \"endfacet\", found {}",
                        words.line(),
                        quote(word)
                    )));
                }
                None => return Err(unfinished(facets)),
            }
            if corners.len() < 3 {
                return Err(Problem::Invalid(format!(
                    "facet {facets} has {} corners, and a facet needs 3",
                    corners.len()
                )));
            }
            mesh.push_polygon(&corners)?;
        }
    }
}

/// Binary STL: an 80-byte header, the triangle count, then each triangle's
/// unit normal (zero for a degenerate one), three corners and two zero bytes.
pub(crate) fn write(mesh: &Mesh) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEADER + TRIANGLE * mesh.triangle_count());
    // Not "solid …": readers that sniff the first word would take it for ASCII.
    let mut header = [b' '; 80];
    let title = b"binary STL from plate-sculpt";
    header[..title.len()].copy_from_slice(title);
    out.extend_from_slice(&header);
    out.extend_from_slice(&(mesh.triangle_count() as u32).to_le_bytes());
    let p = mesh.positions();
    for &[a, b, c] in mesh.triangles() {
        let [pa, pb, pc] = [a, b, c].map(|i| p[i as usize]);
        let normal = (pb - pa).cross(pc - pa).normalize_or_zero();
        for v in [normal, pa, pb, pc] {
            for c in v.to_array() {
                out.extend_from_slice(&c.to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn binary(header: &[u8], triangles: &[[[f32; 3]; 3]]) -> Vec<u8> {
        let mut out = vec![0u8; 80];
        out[..header.len()].copy_from_slice(header);
        out.extend_from_slice(&(triangles.len() as u32).to_le_bytes());
        for t in triangles {
            out.extend_from_slice(&[0; 12]);
            for c in t.iter().flatten() {
                out.extend_from_slice(&c.to_le_bytes());
            }
            out.extend_from_slice(&[0, 0]);
        }
        out
    }

    const TRI: [[f32; 3]; 3] = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 2.5]];

    #[test]
    fn binary_with_a_solid_header_is_read_as_binary() {
        let raw = read(&binary(b"solid but binary", &[TRI, TRI])).unwrap();
        assert_eq!(raw.triangles, vec![[0, 1, 2], [3, 4, 5]]);
        assert_eq!(raw.positions[5], Vec3::new(0.0, 1.0, 2.5));
    }

    #[test]
    fn padded_binary_is_read_and_short_binary_refused() {
        let mut padded = binary(b"", &[TRI]);
        padded.extend_from_slice(&[0; 7]);
        assert_eq!(read(&padded).unwrap().triangles.len(), 1);
        let mut short = binary(b"", &[TRI, TRI]);
        short.truncate(120);
        assert_eq!(
            read(&short).unwrap_err(),
            Problem::Truncated(
                "its header announces 2 triangles (184 bytes) but the file has 120 bytes".into()
            )
        );
        assert_eq!(
            read(b"binary?").unwrap_err(),
            Problem::Truncated(
                "a binary STL file starts with an 84-byte header, but the file has 7 bytes".into()
            )
        );
        assert_eq!(read(&binary(b"", &[])).unwrap_err(), Problem::NoFaces);
        // Refused before any memory is reserved for the triangles.
        assert_eq!(
            read_binary(&[0; HEADER], MAX_TRIANGLES + 1).unwrap_err(),
            Problem::TooManyTriangles
        );
    }

    #[test]
    fn ascii_quads_are_split_and_structure_errors_named() {
        let quad = b"solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n\
                     vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid q\n";
        assert_eq!(read(quad).unwrap().triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!(
            read(b"solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\nendfacet\nendsolid\n")
                .unwrap_err(),
            Problem::Invalid("facet 1 has 1 corners, and a facet needs 3".into())
        );
        assert_eq!(
            read(b"solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1").unwrap_err(),
            Problem::Truncated("it stops inside facet 1, before its endfacet".into())
        );
        assert_eq!(
            read(b"solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n")
                .unwrap_err(),
            Problem::Truncated("it stops after facet 1, before endsolid".into())
        );
        assert_eq!(
            read(b"solid q\nfacets\n").unwrap_err(),
            Problem::Invalid("line 2: expected \"facet\" or \"endsolid\", found \"facets\"".into())
        );
        assert_eq!(
            read(b"solid empty\nendsolid empty\n").unwrap_err(),
            Problem::NoFaces
        );
    }

    #[test]
    fn writes_a_header_that_does_not_look_like_ascii() {
        let mesh = crate::geometry::surfaces::BuiltinSurface::Plane.tessellate(1);
        let bytes = write(&mesh);
        assert_eq!(bytes.len(), 84 + 2 * 50);
        assert!(!bytes.starts_with(b"solid"));
        assert_eq!(u32::from_le_bytes(bytes[80..84].try_into().unwrap()), 2);
        // The plane faces +z: so do the written normals.
        assert_eq!(&bytes[84..96], &[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x80, 0x3f]);
    }
}
