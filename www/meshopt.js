// EXT_meshopt_compression in the browser: the compressed buffer views of a
// glTF file decoded by meshoptimizer's own decoder (meshopt-decoder.js, a
// small wasm module inside JavaScript, 7.7 KB gzipped) before the Rust
// reader sees them. view.js imports this module, and so the decoder, only
// when a file names the extension: no other page fetches either. (The
// command line decodes with the Rust port in src/io/gltf/meshopt.rs, which
// would cost the page's module 3 KB gzipped for every visitor.)

/** The URI of the buffer that holds the decoded views, passed to the reader beside the file's own. */
const DECODED = 'plate-sculpt-meshopt-decoded.bin';
const EXTENSIONS = ['EXT_meshopt_compression', 'KHR_meshopt_compression'];

/**
 * `bytes` (a GLB or a .gltf) with its compressed views pointing at one new
 * buffer of their decoded bytes, and `buffers` (the file's other buffer files)
 * with that buffer added: what `importMesh` takes.
 * @param {Uint8Array} bytes
 * @param {Map<string, Uint8Array> | undefined} buffers
 * @returns {Promise<{ bytes: Uint8Array, buffers: Map<string, Uint8Array> }>}
 */
export async function decodeMeshopt(bytes, buffers) {
  const glb = isGlb(bytes);
  const json = glb ? glbChunks(bytes).json : bytes;
  const bin = glb ? glbChunks(bytes).bin : undefined;
  let doc;
  try {
    doc = JSON.parse(new TextDecoder().decode(json));
  } catch {
    return { bytes, buffers }; // The reader says what is wrong with it.
  }
  const { MeshoptDecoder } = await import('./meshopt-decoder.js');
  await MeshoptDecoder.ready;
  const files = new Map(buffers ?? []);
  const source = async (index) => {
    const buffer = doc.buffers?.[index];
    if (!buffer) throw new Error(`it refers to buffers ${index}, which it does not have`);
    if (buffer.uri === undefined) return bin;
    if (buffer.uri.startsWith('data:')) return new Uint8Array(await (await fetch(buffer.uri)).arrayBuffer());
    const name = decodeURIComponent(buffer.uri);
    return files.get(name) ?? files.get(name.split('/').pop());
  };
  /** @type {[number, Uint8Array][]} */
  const parts = [];
  let length = 0;
  for (const [v, view] of (doc.bufferViews ?? []).entries()) {
    const name = EXTENSIONS.find((e) => view.extensions?.[e]);
    if (!name) continue;
    const ext = view.extensions[name];
    const data = await source(ext.buffer ?? 0);
    if (!data) continue; // The reader names the missing file.
    const offset = ext.byteOffset ?? 0;
    const target = new Uint8Array(ext.count * ext.byteStride);
    try {
      MeshoptDecoder.decodeGltfBuffer(target, ext.count, ext.byteStride, data.subarray(offset, offset + ext.byteLength), ext.mode, ext.filter ?? 'NONE');
    } catch (error) {
      throw new Error(`buffer view ${v}'s meshopt data cannot be decoded: ${error?.message ?? error}`);
    }
    delete view.extensions[name];
    // The decoded views in one buffer, each at a 4-byte boundary.
    length = Math.ceil(length / 4) * 4;
    Object.assign(view, { buffer: doc.buffers.length, byteOffset: length, byteLength: target.length });
    parts.push([length, target]);
    length += target.length;
  }
  const decoded = new Uint8Array(length);
  for (const [at, part] of parts) decoded.set(part, at);
  doc.buffers = [...(doc.buffers ?? []), { uri: DECODED, byteLength: length }];
  files.set(DECODED, decoded);
  const text = new TextEncoder().encode(JSON.stringify(doc));
  return { bytes: glb ? glbOf(text, bin) : text, buffers: files };
}

/** Whether `bytes` are a GLB (by its magic word). */
export function isGlb(bytes) {
  return bytes.length >= 12 && bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46;
}

/**
 * A GLB's JSON and BIN chunks (the reader checks the rest).
 * @param {Uint8Array} bytes
 * @returns {{ json?: Uint8Array, bin?: Uint8Array }}
 */
export function glbChunks(bytes) {
  const data = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const chunks = {};
  for (let at = 12; at + 8 <= bytes.length;) {
    const length = data.getUint32(at, true);
    const kind = data.getUint32(at + 4, true);
    const body = bytes.subarray(at + 8, at + 8 + length);
    if (kind === 0x4e4f534a) chunks.json ??= body;
    if (kind === 0x004e4942) chunks.bin ??= body;
    at += 8 + length;
  }
  return chunks;
}

/**
 * A GLB of `json` (padded with spaces) and `bin`.
 * @param {Uint8Array} json
 * @param {Uint8Array | undefined} bin
 */
export function glbOf(json, bin) {
  const pad = (n) => Math.ceil(n / 4) * 4;
  const jsonLength = pad(json.length);
  const binLength = bin ? pad(bin.length) : 0;
  const total = 12 + 8 + jsonLength + (bin ? 8 + binLength : 0);
  const out = new Uint8Array(total);
  const data = new DataView(out.buffer);
  out.set([0x67, 0x6c, 0x54, 0x46]);
  data.setUint32(4, 2, true);
  data.setUint32(8, total, true);
  data.setUint32(12, jsonLength, true);
  data.setUint32(16, 0x4e4f534a, true);
  out.fill(0x20, 20, 20 + jsonLength);
  out.set(json, 20);
  if (bin) {
    data.setUint32(20 + jsonLength, binLength, true);
    data.setUint32(24 + jsonLength, 0x004e4942, true);
    out.set(bin, 28 + jsonLength);
  }
  return out;
}
