// Mesh files fetched by URL (the element's `src`, the page's `mesh=`):
// once per page per URL, with progress, refused past the size limit, an
// error of fetching told apart from an error of the file; a .gltf's buffer
// files fetched beside it; the mesh among files dropped together.
import { messageOf } from './format.js';

/** The mesh files `src` fetched, by absolute URL: each is fetched once per page. */
const meshes = new Map();

/** An error of fetching (the network, CORS, an HTTP status), not of the file. */
export class FetchError extends Error {}

/**
 * The bytes at `url` (at most `limit`), reporting `progress(fraction)` as
 * they arrive; a second ask for the same URL shares the first fetch.
 * @returns {Promise<Uint8Array>}
 */
export function fetchMesh(url, limit, progress) {
  if (!meshes.has(url)) {
    const bytes = download(url, limit, progress);
    meshes.set(url, bytes);
    // A failure is not kept: a later ask tries again.
    bytes.catch(() => meshes.delete(url));
  }
  return meshes.get(url);
}

async function download(url, limit, progress) {
  let response;
  try {
    response = await fetch(url);
  } catch (error) {
    throw new FetchError(`Cannot fetch ${url}: ${messageOf(error)} (the network, or the server does not allow this page to read it: CORS)`);
  }
  if (!response.ok) throw new FetchError(`Cannot fetch ${url}: HTTP ${response.status} ${response.statusText}`.trim());
  const total = Number(response.headers.get('content-length')) || 0;
  const tooBig = (size) => new Error(`${url} is ${(size / 2 ** 20).toFixed(0)} MiB, more than the ${limit / 2 ** 20} MiB limit`);
  if (total > limit) throw tooBig(total);
  const chunks = [];
  let received = 0;
  const reader = response.body.getReader();
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    chunks.push(value);
    received += value.length;
    if (received > limit) throw tooBig(received);
    if (total) progress(received / total);
  }
  const bytes = new Uint8Array(received);
  let at = 0;
  for (const chunk of chunks) {
    bytes.set(chunk, at);
    at += chunk.length;
  }
  return bytes;
}

/** The file name at the end of `url` (what the readers and messages call it). */
export function meshName(url) {
  return decodeURIComponent(new URL(url, location.href).pathname.split('/').pop() || 'mesh');
}

/**
 * The files a .gltf at `url` keeps its arrays in (its buffers' URIs other than `data:`),
 * fetched beside it: a Map of the URIs as the Rust reader asks for them (%-escapes decoded)
 * to their bytes, or undefined for any other file.
 * @returns {Promise<Map<string, Uint8Array> | undefined>}
 */
export async function fetchBuffers(url, bytes, limit) {
  if (!/\.gltf$/i.test(new URL(url, location.href).pathname)) return undefined;
  let document;
  try {
    document = JSON.parse(new TextDecoder().decode(bytes));
  } catch {
    return undefined; // The reader says what is wrong with it.
  }
  const uris = (Array.isArray(document?.buffers) ? document.buffers : [])
    .map((b) => b?.uri).filter((uri) => typeof uri === 'string' && !uri.startsWith('data:'));
  const files = await Promise.all(uris.map((uri) => fetchMesh(new URL(uri, url).href, limit, () => {})));
  return new Map(uris.map((uri, i) => [decodeURIComponent(uri), files[i]]));
}

/** Mesh files by extension, a .gltf first: the one to open among files dropped or picked together. */
const MESH_FILE = [/\.gltf$/i, /\.(glb|obj|stl|ply)$/i];

/**
 * The mesh among `files` dropped or picked together, and the others (a .gltf's buffer files):
 * a .gltf first, else a GLB, OBJ, STL or PLY, else the first file (refused by its name).
 * @returns {{ file: File | undefined, others: File[] }}
 */
export function meshAmong(files) {
  const list = [...(files ?? [])];
  const file = MESH_FILE.map((re) => list.find((f) => re.test(f.name))).find(Boolean) ?? list[0];
  return { file, others: list.filter((f) => f !== file) };
}
