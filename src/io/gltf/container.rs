//! Where a glTF document's bytes live: the GLB container's JSON and BIN
//! chunks, buffers embedded as `data:` URIs, and buffers in other files,
//! which the caller's resolver reads.

use super::super::error::Problem;
use super::super::json::Json;
use super::invalid;
use std::borrow::Cow;

pub(super) const MAGIC: &[u8; 4] = b"glTF";
pub(super) const JSON_CHUNK: u32 = 0x4e4f_534a;
pub(super) const BIN_CHUNK: u32 = 0x004e_4942;

/// The extension names of meshopt compression: EXT_ is what gltfpack and
/// gltf-transform write; KHR_ is its ratified successor, the same JSON.
pub(super) const MESHOPT: [&str; 2] = ["EXT_meshopt_compression", "KHR_meshopt_compression"];

/// The extension name of Draco compression, on a primitive and in
/// `extensionsRequired`.
pub(super) const DRACO: &str = "KHR_draco_mesh_compression";

pub(super) fn u32_at(bytes: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_le_bytes(bytes.get(at..at + 4)?.try_into().ok()?))
}

/// A GLB file's JSON chunk and its BIN chunk, if it has one.
pub(super) fn split_glb(bytes: &[u8]) -> Result<(&[u8], Option<&[u8]>), Problem> {
    if !bytes.starts_with(MAGIC) {
        return Err(invalid("it does not start with \"glTF\""));
    }
    let (Some(version), Some(length)) = (u32_at(bytes, 4), u32_at(bytes, 8)) else {
        return Err(Problem::Truncated(format!(
            "a GLB file starts with a 12-byte header, but the file has {} bytes",
            bytes.len()
        )));
    };
    if version != 2 {
        return Err(Problem::Unsupported(format!(
            "glTF version {version} (this program reads version 2)"
        )));
    }
    let length = length as usize;
    if length > bytes.len() {
        return Err(Problem::Truncated(format!(
            "its header announces {length} bytes but the file has {}",
            bytes.len()
        )));
    }
    let bytes = &bytes[..length];
    let mut json = None;
    let mut bin = None;
    let mut at = 12;
    while at < bytes.len() {
        let (Some(chunk_length), Some(kind)) = (u32_at(bytes, at), u32_at(bytes, at + 4)) else {
            return Err(Problem::Truncated(format!(
                "a chunk header at byte {at} is cut off"
            )));
        };
        // Checked: a u32 length overflows wasm32's usize past `at`.
        let end = (at + 8).checked_add(chunk_length as usize);
        let data = end.and_then(|end| bytes.get(at + 8..end)).ok_or_else(|| {
            Problem::Truncated(format!(
                "the chunk at byte {at} announces {chunk_length} bytes but only {} follow",
                bytes.len() - at - 8
            ))
        })?;
        match kind {
            JSON_CHUNK if json.is_none() => json = Some(data),
            BIN_CHUNK if bin.is_none() => bin = Some(data),
            // Chunks of unknown kinds are to be skipped, says the spec.
            _ => {}
        }
        at += 8 + chunk_length as usize;
    }
    let json = json.ok_or_else(|| invalid("it has no JSON chunk"))?;
    Ok((json, bin))
}

/// Every buffer of the document, by index: the BIN chunk, a decoded `data:`
/// URI, or what `resolve` read for another URI; `None` for a meshopt
/// fallback buffer, which holds no bytes (its views are all compressed).
pub(super) fn load_buffers<'a>(
    doc: &Json,
    bin: Option<&'a [u8]>,
    resolve: &mut super::super::BufferResolver<'_>,
) -> Result<Vec<Option<Cow<'a, [u8]>>>, Problem> {
    let buffers = doc.get("buffers").map_or(&[][..], Json::items);
    let mut loaded = Vec::with_capacity(buffers.len());
    for (b, buffer) in buffers.iter().enumerate() {
        let length = buffer.get("byteLength").and_then(Json::as_usize);
        let data: Cow<'a, [u8]> = match buffer.get("uri").map(|u| u.as_str()) {
            Some(None) => return Err(invalid(format!("buffer {b}'s uri is not a string"))),
            Some(Some(uri)) if uri.starts_with("data:") => {
                Cow::Owned(data_uri(uri).map_err(|e| invalid(format!("buffer {b}'s {e}")))?)
            }
            Some(Some(uri)) => {
                let name = percent_decoded(uri);
                // No file is named so, and the name goes into a one-line
                // message: a newline (or a %0A) would break it.
                if name.chars().any(char::is_control) {
                    return Err(invalid(format!(
                        "buffer {b}'s uri is neither a data: URI nor a file name (it holds control characters)"
                    )));
                }
                Cow::Owned(resolve(&name).map_err(|detail| Problem::MissingFile {
                    name: name.clone(),
                    detail,
                })?)
            }
            // Only the first buffer may be the BIN chunk, says the spec.
            None if b == 0 && bin.is_some() => Cow::Borrowed(bin.unwrap_or_default()),
            None if is_meshopt_fallback(buffer) => {
                loaded.push(None);
                continue;
            }
            None => {
                return Err(invalid(format!(
                    "buffer {b} has no uri and is not the GLB's BIN chunk"
                )));
            }
        };
        if let Some(length) = length
            && data.len() < length
        {
            return Err(Problem::Truncated(format!(
                "buffer {b} announces {length} bytes but has {}",
                data.len()
            )));
        }
        loaded.push(Some(data));
    }
    Ok(loaded)
}

/// No decoded views, or the first meshopt-compressed view refused: in the
/// page's module the page decodes them before the reader sees the file.
#[cfg(target_arch = "wasm32")]
pub(super) fn refuse_meshopt(doc: &Json) -> Result<Vec<Option<Vec<u8>>>, Problem> {
    let views = doc.get("bufferViews").map_or(&[][..], Json::items);
    match views.iter().position(|view| {
        MESHOPT
            .iter()
            .any(|name| view.get("extensions").and_then(|e| e.get(name)).is_some())
    }) {
        Some(v) => Err(Problem::Unsupported(format!(
            "buffer view {v} compressed with meshopt, which the module alone does not decode (the page's loadMesh decodes it first with meshoptimizer's decoder)"
        ))),
        None => Ok(Vec::new()),
    }
}

fn is_meshopt_fallback(buffer: &Json) -> bool {
    MESHOPT.iter().any(|name| {
        buffer
            .get("extensions")
            .and_then(|e| e.get(name))
            .and_then(|e| e.get("fallback"))
            == Some(&Json::Bool(true))
    })
}

/// The bytes of a `data:` URI, which glTF writers encode in base64 (with the
/// media type application/octet-stream or application/gltf-buffer).
fn data_uri(uri: &str) -> Result<Vec<u8>, String> {
    let Some((head, data)) = uri.split_once(',') else {
        return Err("data: URI has no comma before its data".to_owned());
    };
    if !head.ends_with(";base64") {
        return Err("data: URI is not base64 (this program reads base64 data: URIs)".to_owned());
    }
    base64_decode(data.as_bytes()).ok_or_else(|| "data: URI is not valid base64".to_owned())
}

/// A URI reference's path with its %XX escapes decoded (a buffer named
/// "my%20model.bin" is the file "my model.bin"); invalid escapes stay.
fn percent_decoded(uri: &str) -> String {
    let bytes = uri.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        match (bytes[i], bytes.get(i + 1), bytes.get(i + 2)) {
            (b'%', Some(&h), Some(&l)) if hex(h).is_some() && hex(l).is_some() => {
                out.push((hex(h).unwrap_or(0) * 16 + hex(l).unwrap_or(0)) as u8);
                i += 3;
            }
            (b, _, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Standard base64 (RFC 4648 §4), with or without its `=` padding.
pub(super) fn base64_decode(text: &[u8]) -> Option<Vec<u8>> {
    let text = text
        .strip_suffix(b"==")
        .or_else(|| text.strip_suffix(b"="))
        .unwrap_or(text);
    if text.len() % 4 == 1 {
        return None;
    }
    let value = |c: u8| ALPHABET.iter().position(|&a| a == c).map(|v| v as u32);
    let mut out = Vec::with_capacity(text.len() / 4 * 3 + 2);
    for group in text.chunks(4) {
        let mut bits = 0u32;
        for (i, &c) in group.iter().enumerate() {
            bits |= value(c)? << (18 - 6 * i);
        }
        let bytes = bits.to_be_bytes();
        out.extend_from_slice(&bytes[1..group.len()]);
    }
    Some(out)
}

/// Standard base64 with padding.
pub(super) fn base64_encode(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for group in bytes.chunks(3) {
        let mut padded = [0u8; 3];
        padded[..group.len()].copy_from_slice(group);
        let bits = u32::from_be_bytes([0, padded[0], padded[1], padded[2]]);
        for i in 0..4 {
            if i <= group.len() {
                out.push(ALPHABET[(bits >> (18 - 6 * i) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_round_trips_every_length() {
        let bytes: Vec<u8> = (0..=255).collect();
        for n in 0..10 {
            let text = base64_encode(&bytes[..n]);
            assert_eq!(text.len() % 4, 0);
            assert_eq!(base64_decode(text.as_bytes()).unwrap(), &bytes[..n]);
        }
        assert_eq!(base64_encode(b"glTF"), "Z2xURg==");
        assert_eq!(base64_decode(b"Z2xURg").unwrap(), b"glTF");
        assert_eq!(base64_decode(b"Z2x*Rg=="), None);
        assert_eq!(base64_decode(b"Z"), None);
    }

    #[test]
    fn data_uris_and_escaped_names() {
        assert_eq!(
            data_uri("data:application/gltf-buffer;base64,AAEC").unwrap(),
            [0, 1, 2]
        );
        assert_eq!(
            data_uri("data:application/octet-stream;base64,AAEC").unwrap(),
            [0, 1, 2]
        );
        assert_eq!(
            data_uri("data:text/plain,abc").unwrap_err(),
            "data: URI is not base64 (this program reads base64 data: URIs)"
        );
        assert_eq!(percent_decoded("my%20model.bin"), "my model.bin");
        assert_eq!(percent_decoded("100%.bin"), "100%.bin");
    }

    #[test]
    fn a_buffer_named_with_control_characters_is_refused_in_one_line() {
        for uri in ["a\nb.bin", "a%0Ab.bin", "tab%09.bin"] {
            let doc = Json::parse(
                format!(r#"{{"buffers":[{{"byteLength":4,"uri":{uri:?}}}]}}"#).as_bytes(),
            )
            .unwrap();
            let err = load_buffers(&doc, None, &mut |_| Ok(vec![0; 4])).unwrap_err();
            let Problem::Invalid(message) = err else {
                panic!("{err:?}")
            };
            assert!(message.contains("control characters"), "{message}");
            assert!(!message.contains('\n'));
        }
    }
}
