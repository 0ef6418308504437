// Writes the Stanford bunny of the npm package `bunny` as an OBJ file (the
// tests convert it at setup; no copy is committed). Usage: node bunny-obj.mjs OUT.obj
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';

/** The bunny as OBJ text. */
export function bunnyObj() {
  const { positions, cells } = createRequire(import.meta.url)('bunny');
  const lines = ['# The Stanford bunny, from the npm package "bunny"'];
  for (const [x, y, z] of positions) lines.push(`v ${x} ${y} ${z}`);
  for (const [a, b, c] of cells) lines.push(`f ${a + 1} ${b + 1} ${c + 1}`);
  return `${lines.join('\n')}\n`;
}

if (process.argv[1] && path.resolve(process.argv[1]) === path.resolve(new URL(import.meta.url).pathname)) {
  const out = process.argv[2];
  if (!out) {
    console.error('usage: node bunny-obj.mjs OUT.obj');
    process.exit(2);
  }
  fs.mkdirSync(path.dirname(out), { recursive: true });
  fs.writeFileSync(out, bunnyObj());
}
