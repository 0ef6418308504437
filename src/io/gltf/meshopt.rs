//! EXT_meshopt_compression: buffer views compressed by meshoptimizer's
//! codecs (what `gltfpack -cc` and `gltf-transform meshopt` write), decoded
//! here before the accessors read them. Native builds only: the page's
//! module leaves this to meshoptimizer's own JavaScript decoder
//! (www/meshopt.js), fetched only for a file that needs it.
//!
//! A port of the decoders of meshoptimizer (by Arseny Kapoulkine, MIT
//! licence; vertexcodec.cpp and indexcodec.cpp, scalar paths): the vertex
//! codec version 0, the index codec versions 0 and 1 (triangles) and the
//! index sequence codec, and the EXPONENTIAL filter, the one positions use.
//! The OCTAHEDRAL and QUATERNION filters are for normals, tangents and
//! rotations, which this reader never reads: views with them are left
//! undecoded. Ported rather than bound: the `meshopt` crate (0.4.1) compiles
//! meshoptimizer's C++ with `cc`, which works natively (33 s more for a
//! clean build) but not for wasm32-unknown-unknown, and this is 400 lines of
//! safe Rust, checked at every read. Measured on a million-vertex wave
//! packed by `gltfpack -cc` (release build): its positions and six million
//! indices decode in 140 to 160 ms here, 33 to 63 ms by the crate's SIMD C++,
//! to the same bytes; the whole import takes about a second either way.

use super::super::MAX_FILE_BYTES;
use super::super::error::Problem;
use super::super::json::Json;
use super::container::MESHOPT;
use std::borrow::Cow;

/// The most bytes all compressed views of a file may decode to: twice
/// [`MAX_FILE_BYTES`]. The codecs compress zeros 64 to 1, so without it a
/// small file could ask for gigabytes.
const MAX_DECODED_BYTES: usize = 2 * MAX_FILE_BYTES;

/// Every buffer view's decoded bytes, where it is meshopt-compressed with a
/// filter this reader applies (none, or EXPONENTIAL); `None` elsewhere.
pub(crate) fn decode_views(
    doc: &Json,
    buffers: &[Option<Cow<'_, [u8]>>],
) -> Result<Vec<Option<Vec<u8>>>, Problem> {
    let views = doc.get("bufferViews").map_or(&[][..], Json::items);
    let mut decoded = Vec::with_capacity(views.len());
    let mut total = 0usize;
    for (v, view) in views.iter().enumerate() {
        let Some(ext) = MESHOPT
            .iter()
            .find_map(|name| view.get("extensions").and_then(|e| e.get(name)))
        else {
            decoded.push(None);
            continue;
        };
        let number = |key: &str| ext.get(key).and_then(Json::as_usize);
        let bad = |what: &str| Problem::Invalid(format!("buffer view {v}'s meshopt {what}"));
        let (Some(count), Some(stride)) = (number("count"), number("byteStride")) else {
            return Err(bad("count or byteStride is missing"));
        };
        let filter = ext.get("filter").and_then(Json::as_str).unwrap_or("NONE");
        if filter != "NONE" && filter != "EXPONENTIAL" {
            decoded.push(None);
            continue;
        }
        let size = count
            .checked_mul(stride)
            .filter(|&s| s <= MAX_DECODED_BYTES - total)
            .ok_or_else(|| {
                Problem::Unsupported(format!(
                    "meshopt-compressed views that decode to more than {} MiB",
                    MAX_DECODED_BYTES >> 20
                ))
            })?;
        total += size;
        let b = number("buffer").unwrap_or(0);
        let offset = number("byteOffset").unwrap_or(0);
        let length = number("byteLength").unwrap_or(0);
        let source = buffers
            .get(b)
            .and_then(Option::as_ref)
            .and_then(|buffer| buffer.get(offset..offset.checked_add(length)?))
            .ok_or_else(|| bad("data is not inside its buffer"))?;
        let mode = ext.get("mode").and_then(Json::as_str).unwrap_or("");
        // Refused before the output is allocated: a few bytes may not ask
        // for hundreds of MiB only to fail on the first block.
        if source.len() < least_encoded_len(mode, count, stride) {
            return Err(Problem::Invalid(format!(
                "buffer view {v}'s meshopt data {TRUNCATED}"
            )));
        }
        let mut out = vec![0u8; size];
        let result = match mode {
            "ATTRIBUTES" => decode_vertex_buffer(&mut out, count, stride, source),
            "TRIANGLES" => decode_index_buffer(&mut out, count, stride, source),
            "INDICES" => decode_index_sequence(&mut out, count, stride, source),
            _ => {
                return Err(bad(&format!(
                    "mode {mode:?} is none of ATTRIBUTES, TRIANGLES, INDICES"
                )));
            }
        };
        result.map_err(|e| Problem::Invalid(format!("buffer view {v}'s meshopt data {e}")))?;
        if filter == "EXPONENTIAL" {
            if stride % 4 != 0 {
                return Err(bad(
                    "EXPONENTIAL filter needs a stride of whole 4-byte values",
                ));
            }
            exponential_filter(&mut out);
        }
        decoded.push(Some(out));
    }
    Ok(decoded)
}

const VERTEX_HEADER: u8 = 0xa0;
const INDEX_HEADER: u8 = 0xe0;
const SEQUENCE_HEADER: u8 = 0xd0;
const VERTEX_BLOCK_SIZE_BYTES: usize = 8192;
const VERTEX_BLOCK_MAX_SIZE: usize = 256;
const BYTE_GROUP_SIZE: usize = 16;
const BYTE_GROUP_DECODE_LIMIT: usize = 24;
const TAIL_MIN_SIZE: usize = 32;

/// The data's first byte names a codec version this port does not have.
fn unknown_version(header: u8) -> String {
    format!(
        "has codec version {} (this program reads meshopt's vertex codec 0 and index codecs 0 and 1)",
        header & 0x0f
    )
}

const TRUNCATED: &str = "ends before its elements do";
const TRAILING: &str = "has bytes after its elements";

/// The fewest bytes an encoding of `count` elements of `stride` bytes can
/// have: a vertex block has at least a header byte per byte of a vertex, a
/// triangle a code byte, an index of a sequence a byte; then the tail.
fn least_encoded_len(mode: &str, count: usize, stride: usize) -> usize {
    match mode {
        "ATTRIBUTES" if stride > 0 && stride <= 256 => {
            let blocks = count.div_ceil(vertex_block_size(stride).max(1));
            1usize
                .saturating_add(blocks.saturating_mul(stride))
                .saturating_add(stride.max(TAIL_MIN_SIZE))
        }
        "TRIANGLES" => 1 + count / 3 + 16,
        "INDICES" => 1usize.saturating_add(count).saturating_add(4),
        _ => 0,
    }
}

/// Vertices per block: as many as fit 8 KiB, in whole byte groups, at most 256.
fn vertex_block_size(vertex_size: usize) -> usize {
    ((VERTEX_BLOCK_SIZE_BYTES / vertex_size) & !(BYTE_GROUP_SIZE - 1)).min(VERTEX_BLOCK_MAX_SIZE)
}

/// meshopt_decodeVertexBuffer: `count` vertices of `size` bytes into `out`.
fn decode_vertex_buffer(
    out: &mut [u8],
    count: usize,
    size: usize,
    data: &[u8],
) -> Result<(), String> {
    if size == 0 || size > 256 || !size.is_multiple_of(4) {
        return Err(format!(
            "has a vertex size of {size} bytes (meshopt's are 4 to 256, in fours)"
        ));
    }
    if data.len() < 1 + size {
        return Err(TRUNCATED.to_owned());
    }
    if data[0] & 0xf0 != VERTEX_HEADER {
        return Err("does not start with the vertex codec's header".to_owned());
    }
    if data[0] & 0x0f > 0 {
        return Err(unknown_version(data[0]));
    }
    // The tail holds the first vertex, which the deltas start from.
    let mut last = [0u8; 256];
    last[..size].copy_from_slice(&data[data.len() - size..]);
    let block = vertex_block_size(size);
    let mut at = 1;
    let mut offset = 0;
    while offset < count {
        let n = block.min(count - offset);
        at = decode_vertex_block(
            data,
            at,
            &mut out[offset * size..(offset + n) * size],
            n,
            size,
            &mut last,
        )
        .ok_or(TRUNCATED)?;
        offset += n;
    }
    if data.len() - at != size.max(TAIL_MIN_SIZE) {
        return Err(TRAILING.to_owned());
    }
    Ok(())
}

fn decode_vertex_block(
    data: &[u8],
    mut at: usize,
    out: &mut [u8],
    count: usize,
    size: usize,
    last: &mut [u8; 256],
) -> Option<usize> {
    let mut buffer = [0u8; VERTEX_BLOCK_MAX_SIZE];
    let aligned = count.div_ceil(BYTE_GROUP_SIZE) * BYTE_GROUP_SIZE;
    for k in 0..size {
        at = decode_bytes(data, at, &mut buffer[..aligned])?;
        // Each byte of a vertex is a delta, zigzag-coded, from the byte
        // before it in the stream.
        let mut p = last[k];
        for (i, &b) in buffer[..count].iter().enumerate() {
            let v = ((b >> 1) ^ (b & 1).wrapping_neg()).wrapping_add(p);
            out[i * size + k] = v;
            p = v;
        }
        last[k] = p;
    }
    Some(at)
}

/// One byte of every vertex of a block: groups of 16 of 0, 2, 4 or 8 bits
/// each, as the 2-bit header fields say.
fn decode_bytes(data: &[u8], mut at: usize, buffer: &mut [u8]) -> Option<usize> {
    let groups = buffer.len() / BYTE_GROUP_SIZE;
    let header_size = groups.div_ceil(4);
    let header = data.get(at..at + header_size)?;
    at += header_size;
    for (g, group) in buffer.chunks_exact_mut(BYTE_GROUP_SIZE).enumerate() {
        // As the C++ does: every valid stream has its tail after the groups.
        if data.len() - at < BYTE_GROUP_DECODE_LIMIT {
            return None;
        }
        let bits = (header[g / 4] >> ((g % 4) * 2)) & 3;
        at = decode_bytes_group(data, at, group, bits)?;
    }
    Some(at)
}

fn decode_bytes_group(data: &[u8], at: usize, group: &mut [u8], bitslog2: u8) -> Option<usize> {
    match bitslog2 {
        0 => {
            group.fill(0);
            Some(at)
        }
        3 => {
            group.copy_from_slice(data.get(at..at + BYTE_GROUP_SIZE)?);
            Some(at + BYTE_GROUP_SIZE)
        }
        _ => {
            // 2 or 4 bits a value, high bits first; the all-ones value means
            // "a whole byte follows the packed bits".
            let bits = 1usize << bitslog2;
            let packed = BYTE_GROUP_SIZE * bits / 8;
            let selectors = data.get(at..at + packed)?;
            let mut extra = at + packed;
            let escape = (1u8 << bits) - 1;
            for (i, out) in group.iter_mut().enumerate() {
                let bit = i * bits;
                let v = (selectors[bit / 8] >> (8 - bits - bit % 8)) & escape;
                *out = if v == escape {
                    let byte = *data.get(extra)?;
                    extra += 1;
                    byte
                } else {
                    v
                };
            }
            Some(extra)
        }
    }
}

/// Writes index `i` of `out` as `size` (2 or 4) little-endian bytes.
fn write_index(out: &mut [u8], i: usize, size: usize, value: u32) {
    if size == 2 {
        out[2 * i..2 * i + 2].copy_from_slice(&(value as u16).to_le_bytes());
    } else {
        out[4 * i..4 * i + 4].copy_from_slice(&value.to_le_bytes());
    }
}

/// A variable-length integer: 7 bits a byte, low first, at most 5 bytes.
fn decode_vbyte(data: &[u8], at: &mut usize) -> Option<u32> {
    let lead = *data.get(*at)?;
    *at += 1;
    if lead < 128 {
        return Some(lead.into());
    }
    let mut result = u32::from(lead & 127);
    let mut shift = 7;
    for _ in 0..4 {
        let group = *data.get(*at)?;
        *at += 1;
        result |= u32::from(group & 127) << shift;
        shift += 7;
        if group < 128 {
            break;
        }
    }
    Some(result)
}

/// A zigzag-coded delta from `last`.
fn decode_index(data: &[u8], at: &mut usize, last: u32) -> Option<u32> {
    let v = decode_vbyte(data, at)?;
    let d = (v >> 1) ^ (v & 1).wrapping_neg();
    Some(last.wrapping_add(d))
}

/// meshopt_decodeIndexBuffer: `count` triangle corners of `size` bytes.
fn decode_index_buffer(
    out: &mut [u8],
    count: usize,
    size: usize,
    data: &[u8],
) -> Result<(), String> {
    if !count.is_multiple_of(3) || (size != 2 && size != 4) {
        return Err(format!(
            "has {count} triangle corners of {size} bytes (meshopt's are 2 or 4, in threes)"
        ));
    }
    if data.len() < 1 + count / 3 + 16 {
        return Err(TRUNCATED.to_owned());
    }
    if data[0] & 0xf0 != INDEX_HEADER {
        return Err("does not start with the index codec's header".to_owned());
    }
    let version = data[0] & 0x0f;
    if version > 1 {
        return Err(unknown_version(data[0]));
    }
    let mut edges = [[u32::MAX; 2]; 16];
    let mut vertices = [u32::MAX; 16];
    let (mut edge_at, mut vertex_at) = (0usize, 0usize);
    let (mut next, mut last) = (0u32, 0u32);
    let fecmax = if version >= 1 { 13 } else { 15 };
    let codes = &data[1..1 + count / 3];
    let mut at = 1 + count / 3;
    // The last 16 bytes are the table of common corner codes.
    let safe_end = data.len() - 16;
    let table = &data[safe_end..];
    let push_vertex = |vertices: &mut [u32; 16], at: &mut usize, v: u32, cond: bool| {
        vertices[*at] = v;
        *at = (*at + usize::from(cond)) & 15;
    };
    let push_edge = |edges: &mut [[u32; 2]; 16], at: &mut usize, a: u32, b: u32| {
        edges[*at] = [a, b];
        *at = (*at + 1) & 15;
    };
    for (t, &codetri) in codes.iter().enumerate() {
        let i = 3 * t;
        if at > safe_end {
            return Err(TRUNCATED.to_owned());
        }
        let (a, b, c);
        if codetri < 0xf0 {
            // An edge from the edge FIFO and a third corner.
            let fe = usize::from(codetri >> 4);
            [a, b] = edges[(edge_at.wrapping_sub(1 + fe)) & 15];
            let fec = usize::from(codetri & 15);
            if fec < fecmax {
                let cf = vertices[(vertex_at.wrapping_sub(1 + fec)) & 15];
                c = if fec == 0 { next } else { cf };
                next += u32::from(fec == 0);
                push_vertex(&mut vertices, &mut vertex_at, c, fec == 0);
            } else {
                // 13 and 14 are deltas of −1 and +1 from the last free
                // index (version 1), 15 a free index.
                c = if fec != 15 {
                    last.wrapping_add((fec as u32).wrapping_sub(fec as u32 ^ 3))
                } else {
                    decode_index(&data[..safe_end], &mut at, last).ok_or(TRUNCATED)?
                };
                last = c;
                push_vertex(&mut vertices, &mut vertex_at, c, true);
            }
            push_edge(&mut edges, &mut edge_at, c, b);
            push_edge(&mut edges, &mut edge_at, a, c);
        } else {
            let (fea, feb, fec, codeaux);
            if codetri < 0xfe {
                codeaux = table[usize::from(codetri & 15)];
                fea = 0;
            } else {
                codeaux = *data[..safe_end].get(at).ok_or(TRUNCATED)?;
                at += 1;
                fea = if codetri == 0xfe { 0 } else { 15 };
            }
            feb = usize::from(codeaux >> 4);
            fec = usize::from(codeaux & 15);
            if codetri >= 0xfe && codeaux == 0 {
                // A reset: codeaux 0 written as a full byte.
                next = 0;
            }
            let corner = |fe: usize, next: &mut u32| {
                if fe == 0 {
                    *next += 1;
                    *next - 1
                } else {
                    vertices[vertex_at.wrapping_sub(fe) & 15]
                }
            };
            let mut a0 = if fea == 0 { corner(0, &mut next) } else { 0 };
            let mut b0 = corner(feb, &mut next);
            let mut c0 = corner(fec, &mut next);
            if codetri >= 0xfe {
                let free = &data[..safe_end];
                if fea == 15 {
                    a0 = decode_index(free, &mut at, last).ok_or(TRUNCATED)?;
                    last = a0;
                }
                if feb == 15 {
                    b0 = decode_index(free, &mut at, last).ok_or(TRUNCATED)?;
                    last = b0;
                }
                if fec == 15 {
                    c0 = decode_index(free, &mut at, last).ok_or(TRUNCATED)?;
                    last = c0;
                }
            }
            (a, b, c) = (a0, b0, c0);
            push_vertex(&mut vertices, &mut vertex_at, a, true);
            push_vertex(&mut vertices, &mut vertex_at, b, feb == 0 || feb == 15);
            push_vertex(&mut vertices, &mut vertex_at, c, fec == 0 || fec == 15);
            push_edge(&mut edges, &mut edge_at, b, a);
            push_edge(&mut edges, &mut edge_at, c, b);
            push_edge(&mut edges, &mut edge_at, a, c);
        }
        write_index(out, i, size, a);
        write_index(out, i + 1, size, b);
        write_index(out, i + 2, size, c);
    }
    if at != safe_end {
        return Err(TRAILING.to_owned());
    }
    Ok(())
}

/// meshopt_decodeIndexSequence: `count` indices of `size` bytes, each a
/// delta from one of two baselines.
fn decode_index_sequence(
    out: &mut [u8],
    count: usize,
    size: usize,
    data: &[u8],
) -> Result<(), String> {
    if size != 2 && size != 4 {
        return Err(format!(
            "has indices of {size} bytes (meshopt's are 2 or 4)"
        ));
    }
    if data.len() < 1 + count + 4 {
        return Err(TRUNCATED.to_owned());
    }
    if data[0] & 0xf0 != SEQUENCE_HEADER {
        return Err("does not start with the index sequence codec's header".to_owned());
    }
    if data[0] & 0x0f > 1 {
        return Err(unknown_version(data[0]));
    }
    let safe_end = data.len() - 4;
    let mut at = 1;
    let mut last = [0u32; 2];
    for i in 0..count {
        if at >= safe_end {
            return Err(TRUNCATED.to_owned());
        }
        let v = decode_vbyte(data, &mut at).ok_or(TRUNCATED)?;
        let current = (v & 1) as usize;
        let v = v >> 1;
        let d = (v >> 1) ^ (v & 1).wrapping_neg();
        last[current] = last[current].wrapping_add(d);
        write_index(out, i, size, last[current]);
    }
    if at != safe_end {
        return Err(TRAILING.to_owned());
    }
    Ok(())
}

/// The EXPONENTIAL filter: each 32-bit value is a signed 8-bit exponent
/// above a signed 24-bit mantissa, made into the float m · 2^e.
fn exponential_filter(data: &mut [u8]) {
    for value in data.chunks_exact_mut(4) {
        let v = i32::from_le_bytes([value[0], value[1], value[2], value[3]]);
        let e = v >> 24;
        let m = (v << 8) >> 8;
        // 2^e built from its bits, as the C++ does (e is in [−128, 127];
        // the clamp keeps the bit pattern a normal float's).
        let scale = f32::from_bits(((e + 127).clamp(1, 254) as u32) << 23);
        value.copy_from_slice(&(m as f32 * scale).to_le_bytes());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vertex_codec_decodes_meshoptimizers_own_encoding() {
        // meshopt_encodeVertexBuffer (version 0) of four 4-byte vertices
        // 0..16: one block, each byte plane a group of 2-bit deltas, then
        // the 32-byte tail holding the first vertex.
        let vertices: Vec<u8> = (0..16).collect();
        let mut encoded = vec![VERTEX_HEADER];
        for _ in 0..4 {
            // One 2-bit group: the header, then 16 2-bit values (the first
            // is the delta from the tail's byte k, the rest deltas of 4,
            // zigzag 8, written as escapes) and their escape bytes.
            encoded.push(0b01);
            let deltas: Vec<u8> = (0..16)
                .map(|i| {
                    if i == 0 {
                        0
                    } else if i < 4 {
                        8
                    } else {
                        0
                    }
                })
                .collect();
            let mut packed = [0u8; 4];
            let mut extra = Vec::new();
            for (i, &d) in deltas.iter().enumerate() {
                let v = if d >= 3 { 3 } else { d };
                packed[i / 4] |= v << (6 - 2 * (i % 4));
                if v == 3 {
                    extra.push(d);
                }
            }
            encoded.extend_from_slice(&packed);
            encoded.extend_from_slice(&extra);
        }
        let mut tail = vec![0u8; 32];
        tail[32 - 4..].copy_from_slice(&vertices[..4]);
        encoded.extend_from_slice(&tail);
        let mut out = vec![0u8; 16];
        decode_vertex_buffer(&mut out, 4, 4, &encoded).unwrap();
        assert_eq!(out, vertices);
        encoded.push(0);
        assert_eq!(
            decode_vertex_buffer(&mut out, 4, 4, &encoded).unwrap_err(),
            TRAILING
        );
        assert_eq!(
            decode_vertex_buffer(&mut out, 4, 4, &encoded[..20]).unwrap_err(),
            TRUNCATED
        );
        encoded[0] = 0xa1;
        assert!(
            decode_vertex_buffer(&mut out, 4, 4, &encoded)
                .unwrap_err()
                .contains("version 1")
        );
    }

    #[test]
    fn index_codecs_decode_free_and_fifo_corners() {
        // One triangle 0 1 2 as meshopt writes it: code 0xf0 (three new
        // vertices via the table's entry 0, codeaux 0x00: all "next").
        let mut encoded = vec![INDEX_HEADER | 1, 0xf0];
        encoded.extend_from_slice(&[0; 16]);
        let mut out = vec![0u8; 6];
        decode_index_buffer(&mut out, 3, 2, &encoded).unwrap();
        assert_eq!(out, [0, 0, 1, 0, 2, 0]);
        // A second triangle, code 0x00: the newest edge of the FIFO (the
        // first triangle's last, 0 2) and the next new vertex, 3.
        let mut encoded = vec![INDEX_HEADER | 1, 0xf0, 0x00];
        encoded.extend_from_slice(&[0; 16]);
        let mut out = vec![0u8; 12];
        decode_index_buffer(&mut out, 6, 2, &encoded).unwrap();
        assert_eq!(out, [0, 0, 1, 0, 2, 0, 0, 0, 2, 0, 3, 0]);
        // The sequence codec: 5, 6, then 4 on the second baseline.
        let zigzag = |d: i32| ((d << 1) ^ (d >> 31)) as u32;
        let mut encoded = vec![SEQUENCE_HEADER | 1];
        for (d, base) in [(5, 0), (1, 0), (4, 1)] {
            encoded.push(((zigzag(d) << 1) | base) as u8);
        }
        encoded.extend_from_slice(&[0; 4]);
        let mut out = vec![0u8; 12];
        decode_index_sequence(&mut out, 3, 4, &encoded).unwrap();
        assert_eq!(out, [5, 0, 0, 0, 6, 0, 0, 0, 4, 0, 0, 0]);
    }

    #[test]
    fn a_view_that_claims_more_than_its_bytes_can_hold_is_refused_before_decoding() {
        let doc = |count: usize| {
            Json::parse(
                format!(
                    r#"{{"bufferViews":[{{"buffer":1,"byteLength":4,"extensions":{{"EXT_meshopt_compression":
                    {{"buffer":0,"byteLength":100,"byteStride":4,"count":{count},"mode":"ATTRIBUTES"}}}}}}]}}"#
                )
                .as_bytes(),
            )
            .unwrap()
        };
        let buffers = [Some(Cow::Owned(vec![0u8; 100])), None];
        assert_eq!(
            decode_views(&doc(100_000_000), &buffers).unwrap_err(),
            Problem::Invalid("buffer view 0's meshopt data ends before its elements do".into())
        );
        assert_eq!(
            decode_views(&doc(1 << 30), &buffers).unwrap_err(),
            Problem::Unsupported(
                "meshopt-compressed views that decode to more than 512 MiB".into()
            )
        );
    }

    #[test]
    fn exponential_filter_makes_mantissa_times_a_power_of_two() {
        let mut data: Vec<u8> = [(3i32, -2i32), (-5, 4)]
            .iter()
            .flat_map(|&(m, e)| ((e << 24) | (m & 0xff_ffff)).to_le_bytes())
            .collect();
        exponential_filter(&mut data);
        let f = |i: usize| f32::from_le_bytes(data[4 * i..4 * i + 4].try_into().unwrap());
        assert_eq!((f(0), f(1)), (0.75, -80.0));
    }

    /// The test vectors of meshoptimizer's own JavaScript decoder
    /// (meshopt_decoder.test.js in the npm package `meshoptimizer` 1.2, MIT):
    /// each encoding, what it decodes to, and how it is decoded.
    /// A test's name, the encoding, the values it decodes to, each value's
    /// width in bytes, the element count and the element size.
    type Vector = (
        &'static str,
        &'static [u8],
        &'static [u32],
        usize,
        usize,
        usize,
    );

    const REFERENCE: [Vector; 10] = [
        (
            "decodeVertexBuffer",
            &[
                0xa0, 0x01, 0x3f, 0x00, 0x00, 0x00, 0x58, 0x57, 0x58, 0x01, 0x26, 0x00, 0x00, 0x00,
                0x01, 0x0c, 0x00, 0x00, 0x00, 0x58, 0x01, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                0x00, 0x01, 0x3f, 0x00, 0x00, 0x00, 0x17, 0x18, 0x17, 0x01, 0x26, 0x00, 0x00, 0x00,
                0x01, 0x0c, 0x00, 0x00, 0x00, 0x17, 0x01, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                0x00,
            ],
            &[
                0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 44, 1, 0, 0, 0, 0, 0, 0, 244, 1, 0, 0, 0, 0,
                44, 1, 0, 0, 0, 0, 0, 0, 244, 1, 44, 1, 44, 1, 0, 0, 0, 0, 244, 1, 244, 1,
            ],
            1,
            4,
            12,
        ),
        (
            "decodeVertexBuffer_More",
            &[
                0xa0, 0x00, 0x01, 0x2a, 0xaa, 0xaa, 0xaa, 0x02, 0x04, 0x44, 0x44, 0x44, 0x44, 0x44,
                0x44, 0x44, 0x03, 0x00, 0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x10,
                0x10, 0x10, 0x10, 0x10, 0x10, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
            ],
            &[
                0, 0, 0, 0, 0, 1, 2, 8, 0, 2, 4, 16, 0, 3, 6, 24, 0, 4, 8, 32, 0, 5, 10, 40, 0, 6,
                12, 48, 0, 7, 14, 56, 0, 8, 16, 64, 0, 9, 18, 72, 0, 10, 20, 80, 0, 11, 22, 88, 0,
                12, 24, 96, 0, 13, 26, 104, 0, 14, 28, 112, 0, 15, 30, 120,
            ],
            1,
            16,
            4,
        ),
        (
            "decodeVertexBuffer_Mode2",
            &[
                0xa0, 0x02, 0x08, 0x88, 0x88, 0x88, 0x88, 0x88, 0x88, 0x88, 0x02, 0x0a, 0xaa, 0xaa,
                0xaa, 0xaa, 0xaa, 0xaa, 0xaa, 0x02, 0x0c, 0xcc, 0xcc, 0xcc, 0xcc, 0xcc, 0xcc, 0xcc,
                0x02, 0x0e, 0xee, 0xee, 0xee, 0xee, 0xee, 0xee, 0xee, 0x00, 0x00, 0x00, 0x00, 0x00,
                0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
            ],
            &[
                0, 0, 0, 0, 4, 5, 6, 7, 8, 10, 12, 14, 12, 15, 18, 21, 16, 20, 24, 28, 20, 25, 30,
                35, 24, 30, 36, 42, 28, 35, 42, 49, 32, 40, 48, 56, 36, 45, 54, 63, 40, 50, 60, 70,
                44, 55, 66, 77, 48, 60, 72, 84, 52, 65, 78, 91, 56, 70, 84, 98, 60, 75, 90, 105,
            ],
            1,
            16,
            4,
        ),
        (
            "decodeIndexBuffer16",
            &[
                0xe0, 0xf0, 0x10, 0xfe, 0xff, 0xf0, 0x0c, 0xff, 0x02, 0x02, 0x02, 0x00, 0x76, 0x87,
                0x56, 0x67, 0x78, 0xa9, 0x86, 0x65, 0x89, 0x68, 0x98, 0x01, 0x69, 0x00, 0x00,
            ],
            &[0, 1, 2, 2, 1, 3, 4, 6, 5, 7, 8, 9],
            2,
            12,
            2,
        ),
        (
            "decodeIndexBuffer32",
            &[
                0xe0, 0xf0, 0x10, 0xfe, 0xff, 0xf0, 0x0c, 0xff, 0x02, 0x02, 0x02, 0x00, 0x76, 0x87,
                0x56, 0x67, 0x78, 0xa9, 0x86, 0x65, 0x89, 0x68, 0x98, 0x01, 0x69, 0x00, 0x00,
            ],
            &[0, 1, 2, 2, 1, 3, 4, 6, 5, 7, 8, 9],
            4,
            12,
            4,
        ),
        (
            "decodeIndexBufferV1",
            &[
                0xe1, 0xf0, 0x10, 0xfe, 0x1f, 0x3d, 0x00, 0x0a, 0x00, 0x76, 0x87, 0x56, 0x67, 0x78,
                0xa9, 0x86, 0x65, 0x89, 0x68, 0x98, 0x01, 0x69, 0x00, 0x00,
            ],
            &[0, 1, 2, 2, 1, 3, 0, 1, 2, 2, 1, 5, 2, 1, 4],
            4,
            15,
            4,
        ),
        (
            "decodeIndexBufferV1_More",
            &[
                0xe1, 0xf0, 0x10, 0xfe, 0xff, 0xf0, 0x0c, 0xff, 0x02, 0x02, 0x02, 0x00, 0x76, 0x87,
                0x56, 0x67, 0x78, 0xa9, 0x86, 0x65, 0x89, 0x68, 0x98, 0x01, 0x69, 0x00, 0x00,
            ],
            &[0, 1, 2, 2, 1, 3, 4, 6, 5, 7, 8, 9],
            4,
            12,
            4,
        ),
        (
            "decodeIndexBufferV1_3Edges",
            &[
                0xe1, 0xf0, 0x20, 0x30, 0x40, 0x00, 0x76, 0x87, 0x56, 0x67, 0x78, 0xa9, 0x86, 0x65,
                0x89, 0x68, 0x98, 0x01, 0x69, 0x00, 0x00,
            ],
            &[0, 1, 2, 1, 0, 3, 2, 1, 4, 0, 2, 5],
            4,
            12,
            4,
        ),
        (
            "decodeIndexSequence",
            &[
                0xd1, 0x00, 0x04, 0xcd, 0x01, 0x04, 0x07, 0x98, 0x1f, 0x00, 0x00, 0x00, 0x00,
            ],
            &[0, 1, 51, 2, 49, 1000],
            4,
            6,
            4,
        ),
        (
            "decodeFilterExp",
            &[
                0xa0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0xff, 0xf7,
                0xff, 0xff, 0x02, 0xff, 0xff, 0x7f, 0xfe,
            ],
            &[0, 0x3fc00000, 0xc2100000, 0x49fffffe],
            4,
            1,
            16,
        ),
    ];

    #[test]
    fn decodes_meshoptimizers_own_test_vectors() {
        for (name, encoded, expected, width, count, size) in REFERENCE {
            let mut out = vec![0u8; count * size];
            let result = if name.starts_with("decodeIndexBuffer") {
                decode_index_buffer(&mut out, count, size, encoded)
            } else if name.starts_with("decodeIndexSequence") {
                decode_index_sequence(&mut out, count, size, encoded)
            } else {
                decode_vertex_buffer(&mut out, count, size, encoded)
            };
            result.unwrap_or_else(|e| panic!("{name}: {e}"));
            if name == "decodeFilterExp" {
                exponential_filter(&mut out);
            }
            let values: Vec<u32> = out
                .chunks_exact(width)
                .map(|c| c.iter().rev().fold(0, |v, &b| v << 8 | u32::from(b)))
                .collect();
            assert_eq!(values, expected, "{name}");
        }
    }
}
