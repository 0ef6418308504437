//! Why a file could not be imported, told in one line that names the file.

use super::MeshFormat;
use crate::geometry::mesh::MeshError;

/// Why [`import`](super::import) refused a file. Its message is one line that
/// starts with the file's name.
///
/// Numbers in messages count elements from 1 (face 3 is the third face of
/// the file) and quote indices as the file writes them: from 1 in OBJ, from 0
/// in PLY and GLB.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ImportError {
    /// The extension is none of the formats this module reads.
    #[error(
        "{file} is not a mesh file this program reads: the name should end in .obj, .stl, .ply, .glb or .gltf"
    )]
    UnknownFormat {
        /// The file's name.
        file: String,
    },
    /// The file is larger than [`MAX_FILE_BYTES`](super::MAX_FILE_BYTES).
    #[error("{file} is {} MiB, larger than the {} MiB this program reads", mib(*.bytes), mib(*.limit))]
    TooLarge {
        /// The file's name.
        file: String,
        /// Its size in bytes.
        bytes: usize,
        /// The largest size read.
        limit: usize,
    },
    /// The file has no bytes at all.
    #[error("{file} is empty")]
    Empty {
        /// The file's name.
        file: String,
    },
    /// The file stops before the data it announces (a binary header's
    /// counts, an unfinished ASCII facet).
    #[error("{file} ends early: {detail}")]
    Truncated {
        /// The file's name.
        file: String,
        /// What was announced and what is there.
        detail: String,
    },
    /// The bytes do not follow the format (or are no mesh file at all).
    #[error("{file} is not a valid {format} file: {detail}")]
    Invalid {
        /// The file's name.
        file: String,
        /// The format it was read as.
        format: MeshFormat,
        /// What is wrong, and where.
        detail: String,
    },
    /// The file is valid but uses a feature this module does not read
    /// (an external glTF buffer, mesh compression).
    #[error("{file} uses something this program does not read: {detail}")]
    Unsupported {
        /// The file's name.
        file: String,
        /// The feature.
        detail: String,
    },
    /// A glTF file keeps its arrays in another file, which could not be
    /// read (not given, or not there).
    #[error("{file} keeps its arrays in {buffer}, which could not be read: {detail}")]
    MissingFile {
        /// The file's name.
        file: String,
        /// The other file's name, as the glTF document writes it.
        buffer: String,
        /// Why it could not be read.
        detail: String,
    },
    /// A coordinate is NaN or infinite.
    #[error("{file}: {element} {number} has a coordinate that is not a finite number")]
    NotFinite {
        /// The file's name.
        file: String,
        /// "vertex", or "triangle" for STL, whose vertices belong to triangles.
        element: &'static str,
        /// Which one, counted from 1.
        number: usize,
    },
    /// A face refers to a vertex the file does not have.
    #[error("{file}: face {face} refers to vertex {index} but the file has {vertices} vertices")]
    IndexOutOfRange {
        /// The file's name.
        file: String,
        /// The face, counted from 1.
        face: usize,
        /// The index as the file writes it.
        index: i64,
        /// How many vertices the file has.
        vertices: usize,
    },
    /// The file has vertices (or nothing) but no faces to make a surface of.
    #[error("{file} has no faces")]
    NoFaces {
        /// The file's name.
        file: String,
    },
    /// More vertices than [`MAX_VERTICES`](super::MAX_VERTICES), counted
    /// after welding.
    #[error("{file} has more than {limit} distinct vertices, the most this program handles")]
    TooManyVertices {
        /// The file's name.
        file: String,
        /// The most vertices accepted.
        limit: usize,
    },
    /// More vertices listed than
    /// [`MAX_LISTED_VERTICES`](super::MAX_LISTED_VERTICES), counted before
    /// welding.
    #[error(
        "{file} lists more than {limit} vertices (before equal ones are joined), the most this program reads"
    )]
    TooManyListedVertices {
        /// The file's name.
        file: String,
        /// The most vertices read.
        limit: usize,
    },
    /// More triangles than [`MAX_TRIANGLES`](super::MAX_TRIANGLES), counted
    /// after splitting polygons.
    #[error("{file} has more than {limit} triangles, the most this program handles")]
    TooManyTriangles {
        /// The file's name.
        file: String,
        /// The most triangles accepted.
        limit: usize,
    },
}

impl ImportError {
    /// The name of the file the error is about.
    pub fn file_name(&self) -> &str {
        match self {
            ImportError::UnknownFormat { file }
            | ImportError::TooLarge { file, .. }
            | ImportError::Empty { file }
            | ImportError::Truncated { file, .. }
            | ImportError::Invalid { file, .. }
            | ImportError::Unsupported { file, .. }
            | ImportError::MissingFile { file, .. }
            | ImportError::NotFinite { file, .. }
            | ImportError::IndexOutOfRange { file, .. }
            | ImportError::NoFaces { file }
            | ImportError::TooManyVertices { file, .. }
            | ImportError::TooManyListedVertices { file, .. }
            | ImportError::TooManyTriangles { file, .. } => file,
        }
    }
}

/// A size in MiB with one decimal, rounded up so that a file just over the
/// limit never reads as equal to it.
fn mib(bytes: usize) -> String {
    const MIB: u64 = 1024 * 1024;
    let tenths = (bytes as u64 * 10).div_ceil(MIB);
    if tenths.is_multiple_of(10) {
        format!("{}", tenths / 10)
    } else {
        format!("{}.{}", tenths / 10, tenths % 10)
    }
}

/// What a reader finds wrong, before [`import`](super::import) adds the
/// file's name and format (so the readers need not carry them around).
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Problem {
    Truncated(String),
    Invalid(String),
    Unsupported(String),
    MissingFile {
        name: String,
        detail: String,
    },
    NotFinite {
        element: &'static str,
        number: usize,
    },
    IndexOutOfRange {
        face: usize,
        index: i64,
        vertices: usize,
    },
    NoFaces,
    TooManyVertices,
    TooManyListedVertices,
    TooManyTriangles,
}

impl Problem {
    pub(crate) fn in_file(self, file: &str, format: MeshFormat) -> ImportError {
        let file = file.to_owned();
        match self {
            Problem::Truncated(detail) => ImportError::Truncated { file, detail },
            Problem::Invalid(detail) => ImportError::Invalid {
                file,
                format,
                detail,
            },
            Problem::Unsupported(detail) => ImportError::Unsupported { file, detail },
            Problem::MissingFile { name, detail } => ImportError::MissingFile {
                file,
                buffer: name,
                detail,
            },
            Problem::NotFinite { element, number } => ImportError::NotFinite {
                file,
                element,
                number,
            },
            Problem::IndexOutOfRange {
                face,
                index,
                vertices,
            } => ImportError::IndexOutOfRange {
                file,
                face,
                index,
                vertices,
            },
            Problem::NoFaces => ImportError::NoFaces { file },
            Problem::TooManyVertices => ImportError::TooManyVertices {
                file,
                limit: super::MAX_VERTICES,
            },
            Problem::TooManyListedVertices => ImportError::TooManyListedVertices {
                file,
                limit: super::MAX_LISTED_VERTICES,
            },
            Problem::TooManyTriangles => ImportError::TooManyTriangles {
                file,
                limit: super::MAX_TRIANGLES,
            },
        }
    }
}

// The readers check what `Mesh::new` checks, in the file's own numbering, so
// this only turns a check they missed into a message rather than a panic.
impl From<MeshError> for Problem {
    fn from(e: MeshError) -> Self {
        match e {
            MeshError::NoTriangles => Problem::NoFaces,
            MeshError::NotFinite(v) => Problem::NotFinite {
                element: "vertex",
                number: v + 1,
            },
            MeshError::IndexOutOfRange {
                triangle,
                index,
                vertices,
            } => Problem::IndexOutOfRange {
                face: triangle + 1,
                index: index.into(),
                vertices,
            },
            other => Problem::Invalid(other.to_string()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_round_up_to_a_tenth_of_a_mib() {
        assert_eq!(mib(64 * 1024 * 1024), "64");
        assert_eq!(mib(64 * 1024 * 1024 + 1), "64.1");
        assert_eq!(mib(1536 * 1024), "1.5");
    }

    #[test]
    fn mesh_errors_become_problems_in_file_numbering() {
        assert_eq!(Problem::from(MeshError::NoTriangles), Problem::NoFaces);
        assert_eq!(
            Problem::from(MeshError::NotFinite(16)),
            Problem::NotFinite {
                element: "vertex",
                number: 17
            }
        );
        let e = Problem::from(MeshError::IndexOutOfRange {
            triangle: 2,
            index: 99,
            vertices: 8,
        })
        .in_file("cube.obj", MeshFormat::Obj);
        assert_eq!(
            e.to_string(),
            "cube.obj: face 3 refers to vertex 99 but the file has 8 vertices"
        );
        assert_eq!(e.file_name(), "cube.obj");
    }
}
