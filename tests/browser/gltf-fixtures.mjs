// Writes the bunny as glTF files the way people's tools write them (the
// tests make them at setup; no copy is committed): obj2gltf, gltf-transform
// (quantize, meshopt, reorder, unweld, weld, draco, sparse, simplify, copy
// to .gltf + .bin)
// and gltfpack (defaults, -cc). Usage: node gltf-fixtures.mjs OUT_DIR
// (the bunny OBJ is OUT_DIR/bunny.obj; files already there are kept).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { bunnyObj } from './bunny-obj.mjs';

const here = path.dirname(new URL(import.meta.url).pathname);
const bin = (tool) => path.join(here, 'node_modules', '.bin', tool);

/** Each fixture: its file name, and the command that makes it from the source (`bunny.glb`) in `dir`. */
export const FIXTURES = [
  ['bunny.glb', ['obj2gltf', '-i', 'bunny.obj', '-o', 'bunny.glb']],
  ['bunny-embedded.gltf', ['obj2gltf', '-i', 'bunny.obj', '-o', 'bunny-embedded.gltf']],
  ['quantize.glb', ['gltf-transform', 'quantize', 'bunny.glb', 'quantize.glb']],
  ['quantize-8.glb', ['gltf-transform', 'quantize', 'bunny.glb', 'quantize-8.glb', '--quantize-position', '8']],
  ['meshopt.glb', ['gltf-transform', 'meshopt', 'bunny.glb', 'meshopt.glb']],
  ['reorder.glb', ['gltf-transform', 'reorder', 'bunny.glb', 'reorder.glb']],
  ['unweld.glb', ['gltf-transform', 'unweld', 'bunny.glb', 'unweld.glb']],
  ['weld.glb', ['gltf-transform', 'weld', 'unweld.glb', 'weld.glb']],
  ['draco.glb', ['gltf-transform', 'draco', 'bunny.glb', 'draco.glb']],
  ['sparse.glb', ['gltf-transform', 'sparse', 'bunny.glb', 'sparse.glb']],
  ['simplify.glb', ['gltf-transform', 'simplify', 'bunny.glb', 'simplify.glb', '--ratio', '0.5', '--error', '0.01']],
  ['copy.gltf', ['gltf-transform', 'copy', 'bunny.glb', 'copy.gltf']],
  ['gltfpack.glb', ['gltfpack', '-i', 'bunny.glb', '-o', 'gltfpack.glb']],
  ['gltfpack-cc.glb', ['gltfpack', '-i', 'bunny.glb', '-o', 'gltfpack-cc.glb', '-cc']],
];

/** Makes the fixtures missing from `dir` (and the bunny OBJ they start from). */
export function makeFixtures(dir) {
  fs.mkdirSync(dir, { recursive: true });
  const obj = path.join(dir, 'bunny.obj');
  if (!fs.existsSync(obj)) fs.writeFileSync(obj, bunnyObj());
  for (const [name, [tool, ...args]] of FIXTURES) {
    if (fs.existsSync(path.join(dir, name))) continue;
    execFileSync(bin(tool), args, { cwd: dir, stdio: ['ignore', 'ignore', 'inherit'] });
  }
}

if (process.argv[1] && path.resolve(process.argv[1]) === path.resolve(new URL(import.meta.url).pathname)) {
  const out = process.argv[2];
  if (!out) {
    console.error('usage: node gltf-fixtures.mjs OUT_DIR');
    process.exit(2);
  }
  makeFixtures(out);
}
