//! Writing meshes out.

use crate::mesh::Mesh;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::BuiltinSurface;

    #[test]
    fn obj_lists_every_vertex_and_face() {
        let mesh = BuiltinSurface::Plane.tessellate(2);
        let mut bytes = Vec::new();
        write_obj(&mesh, &mut bytes).unwrap();
        let text = String::from_utf8(bytes).unwrap();
        assert_eq!(text.lines().filter(|l| l.starts_with("v ")).count(), 9);
        assert_eq!(text.lines().filter(|l| l.starts_with("vn ")).count(), 9);
        assert_eq!(text.lines().filter(|l| l.starts_with("f ")).count(), 8);
        assert!(text.contains("v -3 -3 0"));
    }
}
