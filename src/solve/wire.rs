//! A small binary form for handing jobs and results between the page and
//! its solver worker: little-endian numbers and length-prefixed arrays.
//! Reading checks every length against what is left, so a truncated or
//! hostile buffer gives an error, never a panic or a huge allocation.

use glam::{DVec2, DVec3, Vec3};

/// Why bytes could not be read back.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum WireError {
    /// The bytes end before the value does.
    #[error("the solver's message ends early (at byte {0})")]
    Truncated(usize),
    /// A tag or magic word that this version does not know.
    #[error("the solver's message is not one this version reads ({0})")]
    Unknown(&'static str),
    /// Bytes after the last value.
    #[error("the solver's message has {0} bytes too many")]
    Trailing(usize),
}

/// Appends values to a buffer.
#[derive(Debug, Default)]
pub struct Writer {
    bytes: Vec<u8>,
}

impl Writer {
    /// An empty buffer.
    pub fn new() -> Self {
        Self::default()
    }

    /// The bytes written.
    pub fn finish(self) -> Vec<u8> {
        self.bytes
    }

    /// One byte.
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }

    /// A 32-bit unsigned integer.
    pub fn u32(&mut self, v: u32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    /// A 64-bit unsigned integer.
    pub fn u64(&mut self, v: u64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    /// A double.
    pub fn f64(&mut self, v: f64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    /// A length, as a 32-bit integer.
    pub fn len(&mut self, n: usize) {
        self.u32(u32::try_from(n).unwrap_or(u32::MAX));
    }

    /// A 2D point.
    pub fn dvec2(&mut self, v: DVec2) {
        self.f64(v.x);
        self.f64(v.y);
    }

    /// A 3D point.
    pub fn dvec3(&mut self, v: DVec3) {
        self.f64(v.x);
        self.f64(v.y);
        self.f64(v.z);
    }

    /// Doubles, length first.
    pub fn f64s(&mut self, values: &[f64]) {
        self.len(values.len());
        for &v in values {
            self.f64(v);
        }
    }

    /// 2D points, length first.
    pub fn dvec2s(&mut self, values: &[DVec2]) {
        self.len(values.len());
        for &v in values {
            self.dvec2(v);
        }
    }

    /// 3D points, length first.
    pub fn dvec3s(&mut self, values: &[DVec3]) {
        self.len(values.len());
        for &v in values {
            self.dvec3(v);
        }
    }

    /// Single-precision 3D vectors, length first.
    pub fn vec3s(&mut self, values: &[Vec3]) {
        self.len(values.len());
        for v in values {
            for c in v.to_array() {
                self.bytes.extend_from_slice(&c.to_le_bytes());
            }
        }
    }

    /// Indices, length first.
    pub fn u32s(&mut self, values: &[u32]) {
        self.len(values.len());
        for &v in values {
            self.u32(v);
        }
    }

    /// Triangles, length first.
    pub fn triangles(&mut self, values: &[[u32; 3]]) {
        self.len(values.len());
        for t in values {
            for &v in t {
                self.u32(v);
            }
        }
    }
}

/// Reads values back in the order they were written.
#[derive(Debug)]
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    /// A reader at the start of `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes, at: 0 }
    }

    /// Fails unless every byte was read.
    pub fn end(&self) -> Result<(), WireError> {
        match self.bytes.len() - self.at {
            0 => Ok(()),
            n => Err(WireError::Trailing(n)),
        }
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], WireError> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or(WireError::Truncated(self.at))?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], WireError> {
        let mut out = [0u8; N];
        out.copy_from_slice(self.take(N)?);
        Ok(out)
    }

    /// One byte.
    pub fn u8(&mut self) -> Result<u8, WireError> {
        Ok(self.take(1)?[0])
    }

    /// A 32-bit unsigned integer.
    pub fn u32(&mut self) -> Result<u32, WireError> {
        Ok(u32::from_le_bytes(self.array()?))
    }

    /// A 64-bit unsigned integer.
    pub fn u64(&mut self) -> Result<u64, WireError> {
        Ok(u64::from_le_bytes(self.array()?))
    }

    /// A double.
    pub fn f64(&mut self) -> Result<f64, WireError> {
        Ok(f64::from_le_bytes(self.array()?))
    }

    /// A length of items of `item_bytes` each, checked against what is left.
    fn len(&mut self, item_bytes: usize) -> Result<usize, WireError> {
        let n = self.u32()? as usize;
        if n.saturating_mul(item_bytes) > self.bytes.len() - self.at {
            return Err(WireError::Truncated(self.at));
        }
        Ok(n)
    }

    /// A 2D point.
    pub fn dvec2(&mut self) -> Result<DVec2, WireError> {
        Ok(DVec2::new(self.f64()?, self.f64()?))
    }

    /// A 3D point.
    pub fn dvec3(&mut self) -> Result<DVec3, WireError> {
        Ok(DVec3::new(self.f64()?, self.f64()?, self.f64()?))
    }

    /// `n` items of `N` bytes each (`n` read first), each made by `item`:
    /// one bounds check for the whole run, then a loop over exact chunks
    /// (the page's module is optimised for size, where reading item by
    /// item through `Result`s cost a 65k-vertex answer about 15 ms).
    fn items<const N: usize, T>(
        &mut self,
        item: impl Fn(&[u8; N]) -> T,
    ) -> Result<Vec<T>, WireError> {
        let n = self.len(N)?;
        let bytes = self.take(n * N)?;
        Ok(bytes
            .chunks_exact(N)
            .map(|c| {
                let mut a = [0u8; N];
                a.copy_from_slice(c);
                item(&a)
            })
            .collect())
    }

    /// Doubles.
    pub fn f64s(&mut self) -> Result<Vec<f64>, WireError> {
        self.items(|c: &[u8; 8]| f64::from_le_bytes(*c))
    }

    /// 2D points.
    pub fn dvec2s(&mut self) -> Result<Vec<DVec2>, WireError> {
        self.items(|c: &[u8; 16]| DVec2::new(f64_at(c, 0), f64_at(c, 8)))
    }

    /// 3D points.
    pub fn dvec3s(&mut self) -> Result<Vec<DVec3>, WireError> {
        self.items(|c: &[u8; 24]| DVec3::new(f64_at(c, 0), f64_at(c, 8), f64_at(c, 16)))
    }

    /// Single-precision 3D vectors.
    pub fn vec3s(&mut self) -> Result<Vec<Vec3>, WireError> {
        self.items(|c: &[u8; 12]| Vec3::new(f32_at(c, 0), f32_at(c, 4), f32_at(c, 8)))
    }

    /// Indices.
    pub fn u32s(&mut self) -> Result<Vec<u32>, WireError> {
        self.items(|c: &[u8; 4]| u32::from_le_bytes(*c))
    }

    /// Triangles.
    pub fn triangles(&mut self) -> Result<Vec<[u32; 3]>, WireError> {
        self.items(|c: &[u8; 12]| [u32_at(c, 0), u32_at(c, 4), u32_at(c, 8)])
    }
}

/// The little-endian double at byte `at` of `c` (which holds it).
fn f64_at(c: &[u8], at: usize) -> f64 {
    let mut a = [0u8; 8];
    a.copy_from_slice(&c[at..at + 8]);
    f64::from_le_bytes(a)
}

/// The little-endian float at byte `at` of `c`.
fn f32_at(c: &[u8], at: usize) -> f32 {
    let mut a = [0u8; 4];
    a.copy_from_slice(&c[at..at + 4]);
    f32::from_le_bytes(a)
}

/// The little-endian 32-bit integer at byte `at` of `c`.
fn u32_at(c: &[u8], at: usize) -> u32 {
    let mut a = [0u8; 4];
    a.copy_from_slice(&c[at..at + 4]);
    u32::from_le_bytes(a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_read_back_and_short_buffers_are_refused() {
        let mut w = Writer::new();
        w.u8(7);
        w.u64(1 << 40);
        w.f64s(&[1.5, -2.0]);
        w.dvec2s(&[DVec2::new(0.25, 3.0)]);
        w.triangles(&[[1, 2, 3]]);
        w.vec3s(&[Vec3::new(1.0, -1.0, 0.5)]);
        let bytes = w.finish();
        let mut r = Reader::new(&bytes);
        assert_eq!(r.u8(), Ok(7));
        assert_eq!(r.u64(), Ok(1 << 40));
        assert_eq!(r.f64s(), Ok(vec![1.5, -2.0]));
        assert_eq!(r.dvec2s(), Ok(vec![DVec2::new(0.25, 3.0)]));
        assert_eq!(r.triangles(), Ok(vec![[1, 2, 3]]));
        assert_eq!(r.vec3s(), Ok(vec![Vec3::new(1.0, -1.0, 0.5)]));
        assert_eq!(r.end(), Ok(()));
        for cut in 0..bytes.len() {
            let mut r = Reader::new(&bytes[..cut]);
            let all = (|| {
                r.u8()?;
                r.u64()?;
                r.f64s()?;
                r.dvec2s()?;
                r.triangles()?;
                r.vec3s()
            })();
            assert!(matches!(all, Err(WireError::Truncated(_))), "cut at {cut}");
        }
        // A length that claims more than is there allocates nothing.
        let mut huge = Writer::new();
        huge.u32(u32::MAX);
        assert!(Reader::new(&huge.finish()).dvec3s().is_err());
    }
}
