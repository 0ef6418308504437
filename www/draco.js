// KHR_draco_mesh_compression in the browser: each Draco-compressed
// primitive of a glTF file decoded by Google's decoder (draco-decoder.js
// and draco-decoder.wasm, draco3dgltf's glTF build: 73 KB gzipped, where
// draco3d's full decoder is 94 KB) and the file rewritten as a plain one
// before the Rust reader sees it. view.js imports this module, and so the
// decoder, only when a file names the extension: no other page fetches
// either. (The command line decodes with the draco-core crate, which the
// page's module leaves out.)

import { glbChunks, glbOf, isGlb } from './meshopt.js';

/** The URI of the buffer that holds the decoded arrays, passed to the reader beside the file's own. */
const DECODED = 'plate-sculpt-draco-decoded.bin';
const EXTENSION = 'KHR_draco_mesh_compression';
const FLOAT = 5126;
const UNSIGNED_INT = 5125;

/** The decoder module, made once (and made again after a stream broke it). */
let decoderModule;

function decoder() {
  decoderModule ??= import('./draco-decoder.js').then(({ default: create }) =>
    create({ locateFile: (file) => new URL(file.endsWith('.wasm') ? 'draco-decoder.wasm' : file, import.meta.url).href }));
  return decoderModule;
}

/**
 * `bytes` (a GLB or a .gltf) with each Draco-compressed primitive's
 * positions and triangles decoded into new accessors of one new buffer, the
 * extension removed, and `buffers` (the file's other buffer files) with that
 * buffer added: what `importMesh` takes.
 * @param {Uint8Array} bytes
 * @param {Map<string, Uint8Array> | undefined} buffers
 * @returns {Promise<{ bytes: Uint8Array, buffers: Map<string, Uint8Array> }>}
 */
export async function decodeDraco(bytes, buffers) {
  const glb = isGlb(bytes);
  const { json, bin } = glb ? glbChunks(bytes) : { json: bytes, bin: undefined };
  let doc;
  try {
    doc = JSON.parse(new TextDecoder().decode(json));
  } catch {
    return { bytes, buffers }; // The reader says what is wrong with it.
  }
  const files = new Map(buffers ?? []);
  const source = async (index) => {
    const buffer = doc.buffers?.[index];
    if (!buffer) return undefined;
    if (buffer.uri === undefined) return bin;
    if (buffer.uri.startsWith('data:')) return new Uint8Array(await (await fetch(buffer.uri)).arrayBuffer());
    const name = decodeURIComponent(buffer.uri);
    return files.get(name) ?? files.get(name.split('/').pop());
  };
  const view = async (v) => {
    const found = doc.bufferViews?.[v];
    const data = found && await source(found.buffer ?? 0);
    if (!data) return undefined; // The reader names what is missing.
    const offset = found.byteOffset ?? 0;
    return data.subarray(offset, offset + (found.byteLength ?? 0));
  };
  /** @type {[number, Uint8Array][]} */
  const parts = [];
  let length = 0;
  const add = (array) => {
    const part = new Uint8Array(array.buffer, array.byteOffset, array.byteLength);
    parts.push([length, part]);
    doc.bufferViews.push({ buffer: doc.buffers.length, byteOffset: length, byteLength: part.length });
    length += Math.ceil(part.length / 4) * 4;
    return doc.bufferViews.length - 1;
  };
  let module;
  for (const [m, mesh] of (doc.meshes ?? []).entries()) {
    for (const [p, primitive] of (mesh.primitives ?? []).entries()) {
      const ext = primitive.extensions?.[EXTENSION];
      if (!ext) continue;
      const data = await view(ext.bufferView);
      if (!data) continue;
      module ??= await decoder();
      let decoded;
      try {
        decoded = decode(module, data, ext.attributes?.POSITION);
      } catch (error) {
        // A stream that aborts the decoder leaves it unusable: a fresh one next time.
        if (error instanceof WebAssembly.RuntimeError) decoderModule = undefined;
        throw new Error(`mesh ${m}'s primitive ${p}'s Draco data cannot be decoded: ${error?.message ?? error}`);
      }
      const { positions, indices } = decoded;
      const lo = [Infinity, Infinity, Infinity];
      const hi = [-Infinity, -Infinity, -Infinity];
      for (let i = 0; i < positions.length; i += 1) {
        lo[i % 3] = Math.min(lo[i % 3], positions[i]);
        hi[i % 3] = Math.max(hi[i % 3], positions[i]);
      }
      doc.bufferViews ??= [];
      doc.accessors ??= [];
      doc.buffers ??= [];
      // New accessors rather than the primitive's own, which other
      // primitives may share.
      doc.accessors.push({ bufferView: add(positions), componentType: FLOAT, count: positions.length / 3, type: 'VEC3', min: lo, max: hi });
      primitive.attributes = { ...primitive.attributes, POSITION: doc.accessors.length - 1 };
      doc.accessors.push({ bufferView: add(indices), componentType: UNSIGNED_INT, count: indices.length, type: 'SCALAR' });
      primitive.indices = doc.accessors.length - 1;
      // Draco decodes to a list of triangles.
      primitive.mode = 4;
      delete primitive.extensions[EXTENSION];
    }
  }
  if (!parts.length) return { bytes, buffers };
  const still = (doc.meshes ?? []).some((mesh) => (mesh.primitives ?? []).some((p) => p.extensions?.[EXTENSION]));
  if (!still) {
    for (const list of ['extensionsUsed', 'extensionsRequired']) {
      if (doc[list]) doc[list] = doc[list].filter((name) => name !== EXTENSION);
    }
  }
  const decodedBytes = new Uint8Array(length);
  for (const [at, part] of parts) decodedBytes.set(part, at);
  doc.buffers.push({ uri: DECODED, byteLength: length });
  files.set(DECODED, decodedBytes);
  const text = new TextEncoder().encode(JSON.stringify(doc));
  return { bytes: glb ? glbOf(text, bin) : text, buffers: files };
}

/**
 * The positions (floats, three a point) and triangle corners of the Draco
 * stream `data`, its positions being the attribute of unique id `position`.
 * @returns {{ positions: Float32Array, indices: Uint32Array }}
 */
function decode(module, data, position) {
  const decoder = new module.Decoder();
  const mesh = new module.Mesh();
  const free = [];
  try {
    const status = decoder.DecodeArrayToMesh(data, data.length, mesh);
    if (!status.ok() || mesh.ptr === 0) throw new Error(status.error_msg());
    if (!Number.isInteger(position)) throw new Error('it names no POSITION attribute');
    const attribute = decoder.GetAttributeByUniqueId(mesh, position);
    if (!attribute || attribute.ptr === 0) throw new Error(`it has no attribute ${position}, which its POSITION names`);
    if (attribute.num_components() !== 3) throw new Error(`its positions have ${attribute.num_components()} components, not 3`);
    const points = mesh.num_points();
    const corners = mesh.num_faces() * 3;
    const at = module._malloc(points * 12);
    free.push(at);
    decoder.GetAttributeDataArrayForAllPoints(mesh, attribute, module.DT_FLOAT32, points * 12, at);
    // As floats: Draco maps normalized integers to [-1, 1] or [0, 1] itself.
    const positions = new Float32Array(module.HEAPF32.buffer, at, points * 3).slice();
    const corner = module._malloc(corners * 4);
    free.push(corner);
    decoder.GetTrianglesUInt32Array(mesh, corners * 4, corner);
    const indices = new Uint32Array(module.HEAPU32.buffer, corner, corners).slice();
    return { positions, indices };
  } finally {
    for (const at of free) module._free(at);
    module.destroy(mesh);
    module.destroy(decoder);
  }
}
