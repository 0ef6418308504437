//! PLY: a text header describing elements and their properties, then the
//! data as text or binary of either byte order. The `vertex` element's x, y
//! and z and the `face` element's `vertex_indices` (or `vertex_index`) list
//! are read; every other property and element is skipped.

use super::error::Problem;
use super::text::{Words, parse_f32, parse_i64, quote};
use super::weld::{RawMesh, check_finite, check_listed};
use super::{MAX_TRIANGLES, MAX_VERTICES};
use crate::geometry::mesh::Mesh;
use glam::Vec3;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    /// Both the old names (`uchar`) and the sized ones (`uint8`).
    fn named(word: &[u8]) -> Option<Self> {
        Some(match word {
            b"char" | b"int8" => Scalar::I8,
            b"uchar" | b"uint8" => Scalar::U8,
            b"short" | b"int16" => Scalar::I16,
            b"ushort" | b"uint16" => Scalar::U16,
            b"int" | b"int32" => Scalar::I32,
            b"uint" | b"uint32" => Scalar::U32,
            b"float" | b"float32" => Scalar::F32,
            b"double" | b"float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    fn is_integer(self) -> bool {
        !matches!(self, Scalar::F32 | Scalar::F64)
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    Scalar(Scalar),
    List { count: Scalar, item: Scalar },
}

#[derive(Debug)]
struct Property {
    name: Vec<u8>,
    kind: Kind,
}

#[derive(Debug)]
struct Element {
    name: Vec<u8>,
    count: usize,
    properties: Vec<Property>,
}

impl Element {
    /// Bytes per element in binary, if no property is a list.
    fn stride(&self) -> Option<usize> {
        self.properties
            .iter()
            .map(|p| match p.kind {
                Kind::Scalar(s) => Some(s.size()),
                Kind::List { .. } => None,
            })
            .sum()
    }

    /// The fewest bytes one element can take: binary lists take at least
    /// their length, text values at least a character each.
    fn least_bytes(&self, encoding: Encoding) -> usize {
        self.properties
            .iter()
            .map(|p| match (encoding, p.kind) {
                (Encoding::Ascii, _) => 1,
                (_, Kind::Scalar(s)) | (_, Kind::List { count: s, .. }) => s.size(),
            })
            .sum()
    }

    fn singular(&self) -> String {
        String::from_utf8_lossy(&self.name).into_owned()
    }

    fn plural(&self) -> String {
        match self.name.as_slice() {
            b"vertex" => "vertices".into(),
            name => format!("{}s", String::from_utf8_lossy(name)),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Encoding {
    Ascii,
    LittleEndian,
    BigEndian,
}

#[derive(Debug)]
struct Header {
    encoding: Encoding,
    elements: Vec<Element>,
    /// Where the data starts, just after the `end_header` line.
    data_start: usize,
    /// Lines in the header, for the line numbers of ASCII data.
    lines: usize,
}

fn parse_header(bytes: &[u8]) -> Result<Header, Problem> {
    let invalid = |line: usize, what: &str| Problem::Invalid(format!("line {line}: {what}"));
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut at = 0;
    let mut line = 0;
    while at < bytes.len() {
        let end = bytes[at..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |n| at + n);
        let text = &bytes[at..end];
        at = (end + 1).min(bytes.len());
        line += 1;
        let mut words = Words::new(text, line);
        let keyword = words.next();
        if line == 1 {
            if keyword != Some(b"ply") || words.next().is_some() {
                return Err(Problem::Invalid(
                    "it does not start with a \"ply\" line".into(),
                ));
            }
            continue;
        }
        match keyword {
            Some(b"format") => {
                encoding = Some(match words.next() {
                    Some(b"ascii") => Encoding::Ascii,
                    Some(b"binary_little_endian") => Encoding::LittleEndian,
                    Some(b"binary_big_endian") => Encoding::BigEndian,
                    _ => return Err(invalid(line, "unknown format")),
                });
            }
            Some(b"comment" | b"obj_info") | None => {}
            Some(b"element") => {
                let (Some(name), Some(count)) = (words.next(), words.next()) else {
                    return Err(invalid(line, "an element needs a name and a count"));
                };
                let count = parse_i64(count)
                    .and_then(|c| usize::try_from(c).ok())
                    .ok_or_else(|| invalid(line, &format!("{} is not a count", quote(count))))?;
                elements.push(Element {
                    name: name.to_vec(),
                    count,
                    properties: Vec::new(),
                });
            }
            Some(b"property") => {
                let Some(element) = elements.last_mut() else {
                    return Err(invalid(line, "a property before any element"));
                };
                let scalar = |word: Option<&[u8]>| {
                    word.and_then(Scalar::named)
                        .ok_or_else(|| invalid(line, "unknown property type"))
                };
                let kind = match words.next() {
                    Some(b"list") => {
                        let count = scalar(words.next())?;
                        let item = scalar(words.next())?;
                        if !count.is_integer() {
                            return Err(invalid(line, "a list's length must be an integer type"));
                        }
                        Kind::List { count, item }
                    }
                    word => Kind::Scalar(scalar(word)?),
                };
                let name = words
                    .next()
                    .ok_or_else(|| invalid(line, "a property needs a name"))?;
                element.properties.push(Property {
                    name: name.to_vec(),
                    kind,
                });
            }
            Some(b"end_header") => {
                let encoding = encoding
                    .ok_or_else(|| Problem::Invalid("the header has no format line".into()))?;
                return Ok(Header {
                    encoding,
                    elements,
                    data_start: at,
                    lines: line,
                });
            }
            Some(word) => {
                return Err(invalid(
                    line,
                    &format!("{} is not a header keyword", quote(word)),
                ));
            }
        }
    }
    Err(Problem::Truncated(
        "its header has no end_header line".into(),
    ))
}

/// Why reading a value stopped.
enum Stop {
    Ended,
    NotANumber { line: usize, word: String },
}

/// Reads values of the data section, one at a time.
trait Values {
    fn coordinate(&mut self, s: Scalar) -> Result<f32, Stop>;
    fn integer(&mut self, s: Scalar) -> Result<i64, Stop>;
    fn skip(&mut self, s: Scalar) -> Result<(), Stop>;
    /// Skips `n` whole elements of `stride` bytes (binary) or `words` words.
    fn skip_elements(&mut self, n: usize, stride: usize, words: usize) -> Result<(), Stop>;
    fn remaining_bytes(&self) -> usize;
}

struct Binary<'a> {
    bytes: &'a [u8],
    at: usize,
    big_endian: bool,
}

impl Binary<'_> {
    fn take<const N: usize>(&mut self) -> Result<[u8; N], Stop> {
        let bytes = self.bytes.get(self.at..self.at + N).ok_or(Stop::Ended)?;
        self.at += N;
        let mut word = [0; N];
        word.copy_from_slice(bytes);
        if self.big_endian {
            word.reverse();
        }
        Ok(word)
    }

    fn value(&mut self, s: Scalar) -> Result<f64, Stop> {
        Ok(match s {
            Scalar::I8 => i8::from_le_bytes(self.take()?).into(),
            Scalar::U8 => u8::from_le_bytes(self.take()?).into(),
            Scalar::I16 => i16::from_le_bytes(self.take()?).into(),
            Scalar::U16 => u16::from_le_bytes(self.take()?).into(),
            Scalar::I32 => i32::from_le_bytes(self.take()?).into(),
            Scalar::U32 => u32::from_le_bytes(self.take()?).into(),
            Scalar::F32 => f32::from_le_bytes(self.take()?).into(),
            Scalar::F64 => f64::from_le_bytes(self.take()?),
        })
    }
}

impl Values for Binary<'_> {
    fn coordinate(&mut self, s: Scalar) -> Result<f32, Stop> {
        match s {
            Scalar::F32 => Ok(f32::from_le_bytes(self.take()?)),
            _ => Ok(self.value(s)? as f32),
        }
    }

    fn integer(&mut self, s: Scalar) -> Result<i64, Stop> {
        // Every integer type fits an f64 exactly; float indices are refused
        // with the header.
        Ok(self.value(s)? as i64)
    }

    fn skip(&mut self, s: Scalar) -> Result<(), Stop> {
        self.skip_elements(1, s.size(), 1)
    }

    fn skip_elements(&mut self, n: usize, stride: usize, _: usize) -> Result<(), Stop> {
        let len = n.checked_mul(stride).ok_or(Stop::Ended)?;
        if len > self.remaining_bytes() {
            return Err(Stop::Ended);
        }
        self.at += len;
        Ok(())
    }

    fn remaining_bytes(&self) -> usize {
        self.bytes.len() - self.at
    }
}

struct Ascii<'a> {
    words: Words<'a>,
}

impl<'a> Ascii<'a> {
    fn word(&mut self) -> Result<&'a [u8], Stop> {
        self.words.next().ok_or(Stop::Ended)
    }

    fn not_a_number(&self, word: &[u8]) -> Stop {
        Stop::NotANumber {
            line: self.words.line(),
            word: quote(word),
        }
    }
}

impl Values for Ascii<'_> {
    fn coordinate(&mut self, _: Scalar) -> Result<f32, Stop> {
        let word = self.word()?;
        parse_f32(word).ok_or_else(|| self.not_a_number(word))
    }

    fn integer(&mut self, _: Scalar) -> Result<i64, Stop> {
        let word = self.word()?;
        parse_i64(word).ok_or_else(|| self.not_a_number(word))
    }

    fn skip(&mut self, _: Scalar) -> Result<(), Stop> {
        self.word().map(|_| ())
    }

    fn skip_elements(&mut self, n: usize, _: usize, words: usize) -> Result<(), Stop> {
        for _ in 0..n.saturating_mul(words) {
            self.word()?;
        }
        Ok(())
    }

    fn remaining_bytes(&self) -> usize {
        self.words.rest_len()
    }
}

/// Reads a PLY file's vertices and faces.
pub(crate) fn read(bytes: &[u8]) -> Result<RawMesh, Problem> {
    let header = parse_header(bytes)?;
    let data = &bytes[header.data_start..];
    match header.encoding {
        Encoding::Ascii => read_data(
            &header,
            Ascii {
                words: Words::new(data, header.lines + 1),
            },
        ),
        Encoding::LittleEndian | Encoding::BigEndian => read_data(
            &header,
            Binary {
                bytes: data,
                at: 0,
                big_endian: header.encoding == Encoding::BigEndian,
            },
        ),
    }
}

fn read_data(header: &Header, mut values: impl Values) -> Result<RawMesh, Problem> {
    let vertex_element = header.elements.iter().position(|e| e.name == b"vertex");
    let vertex_count = vertex_element.map_or(0, |v| header.elements[v].count);
    let mut mesh = RawMesh::default();
    let mut faces_read = false;
    let mut corners = Vec::new();
    for (e, element) in header.elements.iter().enumerate() {
        let ended = |i: usize| {
            Problem::Truncated(format!(
                "its header announces {} {} but the data stops in {} {}",
                element.count,
                element.plural(),
                element.singular(),
                i + 1
            ))
        };
        let stop = |s: Stop, i: usize| match s {
            Stop::Ended => ended(i),
            Stop::NotANumber { line, word } => {
                Problem::Invalid(format!("line {line}: {word} is not a number"))
            }
        };
        let stride = element.stride();
        // Refuse counts the bytes cannot hold before reserving memory for
        // them (or looping over elements without properties).
        if element
            .count
            .saturating_mul(element.least_bytes(header.encoding))
            > values.remaining_bytes()
        {
            let announced = match (header.encoding, stride) {
                (Encoding::Ascii, _) | (_, None) => String::new(),
                (_, Some(s)) => format!(" ({} bytes)", element.count.saturating_mul(s)),
            };
            return Err(Problem::Truncated(format!(
                "its header announces {} {}{announced} but only {} bytes are left for them",
                element.count,
                element.plural(),
                values.remaining_bytes()
            )));
        }
        if Some(e) == vertex_element {
            let axis = |name: &[u8]| {
                element
                    .properties
                    .iter()
                    .position(|p| p.name == name && matches!(p.kind, Kind::Scalar(_)))
            };
            let (Some(x), Some(y), Some(z)) = (axis(b"x"), axis(b"y"), axis(b"z")) else {
                return Err(Problem::Invalid(
                    "its vertex element has no x, y and z properties".into(),
                ));
            };
            check_listed(0, element.count)?;
            mesh.positions.reserve(element.count.min(MAX_VERTICES * 4));
            for i in 0..element.count {
                let mut p = Vec3::ZERO;
                for (k, property) in element.properties.iter().enumerate() {
                    match property.kind {
                        Kind::Scalar(s) if k == x => {
                            p.x = values.coordinate(s).map_err(|s| stop(s, i))?
                        }
                        Kind::Scalar(s) if k == y => {
                            p.y = values.coordinate(s).map_err(|s| stop(s, i))?
                        }
                        Kind::Scalar(s) if k == z => {
                            p.z = values.coordinate(s).map_err(|s| stop(s, i))?
                        }
                        kind => skip(&mut values, kind).map_err(|s| stop(s, i))?,
                    }
                }
                check_finite(p, "vertex", i + 1)?;
                mesh.positions.push(p);
            }
        } else if element.name == b"face" && !faces_read {
            faces_read = true;
            let Some(list) = element.properties.iter().position(|p| {
                (p.name == b"vertex_indices" || p.name == b"vertex_index")
                    && matches!(p.kind, Kind::List { .. })
            }) else {
                return Err(Problem::Invalid(
                    "its face element has no vertex_indices list".into(),
                ));
            };
            if let Kind::List { item, .. } = element.properties[list].kind
                && !item.is_integer()
            {
                return Err(Problem::Invalid(
                    "its vertex indices are not of an integer type".into(),
                ));
            }
            mesh.triangles.reserve(element.count.min(MAX_TRIANGLES));
            for i in 0..element.count {
                for (k, property) in element.properties.iter().enumerate() {
                    match property.kind {
                        Kind::List { count, item } if k == list => {
                            let n = values.integer(count).map_err(|s| stop(s, i))?;
                            if n < 3 {
                                return Err(Problem::Invalid(format!(
                                    "face {} has {n} corners, and a face needs at least 3",
                                    i + 1
                                )));
                            }
                            corners.clear();
                            for _ in 0..n {
                                let index = values.integer(item).map_err(|s| stop(s, i))?;
                                let Some(v) = u32::try_from(index)
                                    .ok()
                                    .filter(|&v| (v as usize) < vertex_count)
                                else {
                                    return Err(Problem::IndexOutOfRange {
                                        face: i + 1,
                                        index,
                                        vertices: vertex_count,
                                    });
                                };
                                corners.push(v);
                            }
                        }
                        kind => skip(&mut values, kind).map_err(|s| stop(s, i))?,
                    }
                }
                mesh.push_polygon(&corners)?;
            }
        } else if let Some(stride) = stride {
            // Nothing to read in it: skip it whole.
            values
                .skip_elements(element.count, stride, element.properties.len())
                .map_err(|_| ended(0))?;
        } else {
            for i in 0..element.count {
                for property in &element.properties {
                    skip(&mut values, property.kind).map_err(|s| stop(s, i))?;
                }
            }
        }
    }
    if mesh.triangles.is_empty() {
        return Err(Problem::NoFaces);
    }
    Ok(mesh)
}

fn skip(values: &mut impl Values, kind: Kind) -> Result<(), Stop> {
    match kind {
        Kind::Scalar(s) => values.skip(s),
        Kind::List { count, item } => {
            let n = values.integer(count)?.max(0) as usize;
            values.skip_elements(n, item.size(), 1)
        }
    }
}

/// Binary little-endian PLY: float positions and normals per vertex, and a
/// list of three `uint` indices per face.
pub(crate) fn write(mesh: &Mesh) -> Vec<u8> {
    let header = format!(
        "ply\nformat binary_little_endian 1.0\ncomment plate-sculpt\n\
         element vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         property float nx\nproperty float ny\nproperty float nz\n\
         element face {}\nproperty list uchar uint vertex_indices\nend_header\n",
        mesh.vertex_count(),
        mesh.triangle_count()
    );
    let mut out =
        Vec::with_capacity(header.len() + 24 * mesh.vertex_count() + 13 * mesh.triangle_count());
    out.extend_from_slice(header.as_bytes());
    for (p, n) in mesh.positions().iter().zip(mesh.normals()) {
        for c in p.to_array().into_iter().chain(n.to_array()) {
            out.extend_from_slice(&c.to_le_bytes());
        }
    }
    for t in mesh.triangles() {
        out.push(3);
        for i in t {
            out.extend_from_slice(&i.to_le_bytes());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const ASCII_SQUARE: &[u8] = b"ply\nformat ascii 1.0\ncomment a unit square\n\
        element vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n\
        element face 1\nproperty list uchar int vertex_indices\nend_header\n\
        0 0 0 255\n1 0 0 0\n1 1 0 0\n0 1 0 0\n4 0 1 2 3\n";

    #[test]
    fn reads_ascii_and_splits_the_quad() {
        let raw = read(ASCII_SQUARE).unwrap();
        assert_eq!(raw.positions[2], Vec3::new(1.0, 1.0, 0.0));
        assert_eq!(raw.triangles, vec![[0, 1, 2], [0, 2, 3]]);
    }

    fn binary(big_endian: bool) -> Vec<u8> {
        let order = if big_endian { "big" } else { "little" };
        let mut out = format!(
            "ply\r\nformat binary_{order}_endian 1.0\r\nelement vertex 3\r\n\
             property double x\r\nproperty double y\r\nproperty double z\r\nproperty list uchar float junk\r\n\
             element face 1\r\nproperty uchar flags\r\nproperty list uchar ushort vertex_index\r\n\
             element edge 2\r\nproperty int a\r\nproperty int b\r\nend_header\r\n"
        )
        .into_bytes();
        let put = |out: &mut Vec<u8>, le: &[u8]| {
            let mut b = le.to_vec();
            if big_endian {
                b.reverse();
            }
            out.extend_from_slice(&b);
        };
        for p in [[0.0f64, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.25]] {
            for c in p {
                put(&mut out, &c.to_le_bytes());
            }
            out.push(1);
            put(&mut out, &7.0f32.to_le_bytes());
        }
        out.extend_from_slice(&[9, 3]);
        for i in [0u16, 1, 2] {
            put(&mut out, &i.to_le_bytes());
        }
        out.extend_from_slice(&[0; 16]);
        out
    }

    #[test]
    fn reads_binary_of_both_byte_orders_skipping_other_properties() {
        for big_endian in [false, true] {
            let raw = read(&binary(big_endian)).unwrap();
            assert_eq!(raw.positions[2], Vec3::new(0.0, 1.0, 0.25));
            assert_eq!(raw.triangles, vec![[0, 1, 2]]);
        }
    }

    #[test]
    fn names_truncation_and_bad_indices() {
        let mut short = binary(false);
        short.truncate(short.len() - 6);
        assert_eq!(
            read(&short).unwrap_err(),
            Problem::Truncated(
                "its header announces 2 edges (16 bytes) but only 10 bytes are left for them"
                    .into()
            )
        );
        short.truncate(short.len() - 14);
        assert_eq!(
            read(&short).unwrap_err(),
            Problem::Truncated("its header announces 1 faces but the data stops in face 1".into())
        );
        let text = String::from_utf8(ASCII_SQUARE.to_vec()).unwrap();
        let bad = text.replace("4 0 1 2 3", "4 0 1 2 9");
        assert_eq!(
            read(bad.as_bytes()).unwrap_err(),
            Problem::IndexOutOfRange {
                face: 1,
                index: 9,
                vertices: 4
            }
        );
        let cut = text.replace("4 0 1 2 3\n", "4 0 1");
        assert_eq!(
            read(cut.as_bytes()).unwrap_err(),
            Problem::Truncated("its header announces 1 faces but the data stops in face 1".into())
        );
        let word = text.replace("1 1 0 0", "1 one 0 0");
        assert_eq!(
            read(word.as_bytes()).unwrap_err(),
            Problem::Invalid("line 14: \"one\" is not a number".into())
        );
        let vertices = text.replace("vertex 4", "vertex 4000");
        assert!(matches!(
            read(vertices.as_bytes()),
            Err(Problem::Truncated(_))
        ));
        assert_eq!(
            read(b"ply\nformat ascii 1.0\nelement vertex 1\n").unwrap_err(),
            Problem::Truncated("its header has no end_header line".into())
        );
        assert_eq!(
            read(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n")
                .unwrap_err(),
            Problem::Invalid("its vertex element has no x, y and z properties".into())
        );
    }

    #[test]
    fn writes_a_header_readers_expect() {
        let mesh = crate::geometry::surfaces::BuiltinSurface::Plane.tessellate(1);
        let bytes = write(&mesh);
        let header = parse_header(&bytes).unwrap();
        assert_eq!(header.encoding, Encoding::LittleEndian);
        assert_eq!(header.elements[0].count, 4);
        assert_eq!(header.elements[0].stride(), Some(24));
        assert_eq!(bytes.len(), header.data_start + 4 * 24 + 2 * 13);
    }
}
