// Sculpting a real mesh in the page, on WebGPU and on WebGL2: the Stanford
// bunny (converted from the npm package at setup) through the file picker
// and by drag-and-drop; a region, apply, undo, redo (buttons and keys);
// export as a download that parses; broken files refused with the old mesh
// kept; the force along the surface normal; and glTF as the tools write it
// (quantized, meshopt- and Draco-compressed, a .gltf with its .bin), made
// at setup; the circle tool's geodesic circle on a mesh file.
import { describe, it, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import {
  BACKENDS, pageSuite, afterFrame, readouts, readoutTexts,
  clickCanvas, canvasPixels, changedFraction, setInput,
} from './harness.mjs';
import { bunnyObj } from './bunny-obj.mjs';
import { makeFixtures } from './gltf-fixtures.mjs';

/** The tools' glTF files of the bunny, made once (cargo xtask test makes them before the Rust tests). */
const GLTF = path.resolve(new URL('../../target/test-data/gltf', import.meta.url).pathname);

/** A ring round the top of the bunny's back in its own units, as the CLI's test (tests/suite/gltf_tools.rs) draws it. */
const RING = Array.from({ length: 7 }, (_, k) => {
  const a = (2 * Math.PI * k) / 7;
  return `${2 + 1.1 * Math.cos(a)},6.1,${1.2 + 1.1 * Math.sin(a)}`;
}).join(';');

const BACKGROUND = [231, 235, 240];

/** The centre of what is drawn (pixels unlike the background), as canvas fractions. */
function silhouetteCentre(shot) {
  let [sx, sy, n] = [0, 0, 0];
  for (let y = 10; y < shot.height - 10; y += 3) {
    for (let x = 10; x < shot.width - 10; x += 3) {
      const p = shot.at(x, y);
      if (Math.abs(p[0] - BACKGROUND[0]) + Math.abs(p[1] - BACKGROUND[1]) + Math.abs(p[2] - BACKGROUND[2]) > 30) {
        sx += x;
        sy += y;
        n++;
      }
    }
  }
  return [sx / n / shot.width, sy / n / shot.height];
}

for (const backend of BACKENDS) {
  describe(`meshes on ${backend.name}`, () => {
    /** The glTF files served beside the page, under models/. */
    const served = {};
    const suite = pageSuite(backend, undefined, served);
    let dir;
    let bunny;

    before(async () => {
      makeFixtures(GLTF);
      for (const name of ['copy.gltf', 'copy.bin']) served[`models/${name}`] = await fs.readFile(path.join(GLTF, name));
      dir = await fs.mkdtemp(path.join(os.tmpdir(), 'plate-sculpt-mesh-'));
      bunny = path.join(dir, 'bunny.obj');
      await fs.writeFile(bunny, bunnyObj());
    });
    after(async () => {
      if (dir) await fs.rm(dir, { recursive: true, force: true });
    });

    const open = () => suite.open('index.html', { width: 1100, height: 800 });

    async function openBunny(page) {
      await afterFrame(page, () => page.setInputFiles('#mesh-file', bunny));
      assert.match(await page.locator('#status').textContent(), /^bunny\.obj: /);
    }

    async function regionOnTheBunny(page) {
      const [cx, cy] = silhouetteCentre(await canvasPixels(page));
      for (const [dx, dy] of [[-0.035, -0.035], [0.035, -0.035], [0.035, 0.035], [-0.035, 0.035]]) {
        await clickCanvas(page, cx + dx, cy + dy);
      }
      await afterFrame(page, () => page.keyboard.press('Enter'));
      const r = await readouts(page);
      assert.equal(await page.locator('[role=alert]').isVisible(), false, await page.locator('[role=alert]').textContent());
      assert.ok(r.region > 5, `region of ${r.region} vertices`);
      assert.equal(r.m, 1.70625);
      assert.ok(r.max > 0.5 * r.m && r.max <= r.m, JSON.stringify(r));
    }

    it('the bunny opens, takes a region, applies, undoes and redoes exactly', async () => {
      const page = await open();
      const plane = await canvasPixels(page);
      await openBunny(page);
      assert.equal(await page.getByLabel('Surface', { exact: true }).inputValue(), '');
      assert.match(await page.getByLabel('Surface', { exact: true }).locator('option:checked').textContent(), /Mesh: bunny\.obj/);
      const loaded = await canvasPixels(page);
      assert.ok(changedFraction(plane, loaded) > 0.1, 'the bunny is drawn');
      await regionOnTheBunny(page);
      const bulged = await canvasPixels(page);
      assert.ok(changedFraction(loaded, bulged) > 0.003, 'the region bulges');

      await afterFrame(page, () => page.getByRole('button', { name: 'Apply', exact: true }).click());
      const button = (name) => page.getByRole('button', { name, exact: true });
      const states = async () => Promise.all(['Apply', 'Undo', 'Redo', 'Reset'].map((n) => button(n).isEnabled()));
      assert.equal((await readouts(page)).region, 0, 'the boundary is cleared');
      assert.deepEqual(await states(), [false, true, false, true], 'Apply, Undo, Redo, Reset enabled?');
      const applied = await canvasPixels(page);
      assert.ok(changedFraction(loaded, applied) > 0.003, 'the bulge stays once applied');
      await afterFrame(page, () => page.getByRole('button', { name: 'Undo' }).click());
      assert.ok(changedFraction(loaded, await canvasPixels(page)) < 0.001, 'undo gives the loaded bunny back');
      await afterFrame(page, () => page.getByRole('button', { name: 'Redo' }).click());
      assert.ok(changedFraction(applied, await canvasPixels(page)) < 0.001, 'redo gives the applied bunny back');
      await afterFrame(page, () => page.keyboard.press('Control+z'));
      assert.ok(changedFraction(loaded, await canvasPixels(page)) < 0.001, 'Ctrl+Z undoes');
      await afterFrame(page, () => page.keyboard.press('Control+Shift+Z'));
      assert.ok(changedFraction(applied, await canvasPixels(page)) < 0.001, 'Ctrl+Shift+Z redoes');
      assert.deepEqual(await states(), [false, true, false, true]);
      await afterFrame(page, () => page.getByRole('button', { name: 'Reset', exact: true }).click());
      assert.ok(changedFraction(loaded, await canvasPixels(page)) < 0.001, 'reset gives the loaded bunny back');
      assert.deepEqual(await states(), [false, false, true, false]);
    });

    it('the sculpted bunny downloads as OBJ and STL in its own units', async () => {
      const page = await open();
      await openBunny(page);
      // The file's own vertices, compared one by one below: no refinement
      // (which appends vertices; tests/bunny.rs exports a refined apply).
      await page.getByLabel('Refine small regions on meshes').uncheck();
      await regionOnTheBunny(page);
      await page.getByRole('button', { name: 'Apply' }).click();
      const original = (await fs.readFile(bunny, 'utf8')).split('\n').filter((l) => l.startsWith('v ')).map((l) => l.slice(2).split(' ').map(Number));
      await page.getByLabel('Export format').selectOption('obj');
      const [obj] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download the mesh' }).click()]);
      assert.equal(obj.suggestedFilename(), 'bunny-sculpted.obj');
      const text = await fs.readFile(await obj.path(), 'utf8');
      const vertices = text.split('\n').filter((l) => l.startsWith('v ')).map((l) => l.slice(2).trim().split(/\s+/).map(Number));
      assert.equal(vertices.length, original.length);
      assert.equal(text.split('\n').filter((l) => l.startsWith('f ')).length, 3674);
      let moved = 0;
      vertices.forEach((v, i) => {
        const d = Math.hypot(v[0] - original[i][0], v[1] - original[i][1], v[2] - original[i][2]);
        if (d > 1e-4) moved++;
        else assert.ok(d < 2e-5, `vertex ${i} is the file's own: off by ${d}`);
      });
      assert.ok(moved > 5, `${moved} vertices sculpted`);
      await page.getByLabel('Export format').selectOption('stl');
      const [stl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download the mesh' }).click()]);
      const bytes = await fs.readFile(await stl.path());
      assert.equal(bytes.readUInt32LE(80), 3674, 'binary STL: the triangle count');
      assert.equal(bytes.length, 84 + 50 * 3674);
    });

    it('broken files are refused with the problem named, and the mesh stays', async () => {
      const page = await open();
      await openBunny(page);
      const shot = await canvasPixels(page);
      const cases = [
        ['garbage.ply', Buffer.from(Array.from({ length: 4000 }, (_, i) => (i * 7919) % 256)), /garbage\.ply/],
        ['short.stl', Buffer.concat([Buffer.alloc(80), Buffer.from([100, 0, 0, 0]), Buffer.alloc(50)]), /short\.stl ends early/],
        ['nan.obj', Buffer.from('v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n'), /nan\.obj: vertex 2 has a coordinate that is not a finite number/],
        ['index.obj', Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n'), /index\.obj: face 1 refers to vertex 9/],
        ['empty.obj', Buffer.from('# nothing\n'), /empty\.obj/],
        ['model.dae', Buffer.from('<COLLADA/>'), /model\.dae/],
      ];
      for (const [name, buffer, message] of cases) {
        await page.setInputFiles('#mesh-file', { name, mimeType: 'application/octet-stream', buffer });
        await page.waitForFunction(() => !document.querySelector('[role=alert]').hidden);
        assert.match(await page.locator('[role=alert]').textContent(), message);
        assert.match(await page.locator('#status').textContent(), /^bunny\.obj: /, `${name}: the bunny stays`);
      }
      await afterFrame(page, () => setInput(page, 'Force q', 100));
      assert.ok(changedFraction(shot, await canvasPixels(page)) < 0.001, 'the picture is the bunny still');
    });

    it('a file dropped on the view opens', async () => {
      const page = await open();
      const text = bunnyObj();
      await afterFrame(page, async () => {
        const transfer = await page.evaluateHandle((content) => {
          const data = new DataTransfer();
          data.items.add(new File([content], 'dropped-bunny.obj'));
          return data;
        }, text);
        await page.dispatchEvent('.viewport', 'drop', { dataTransfer: transfer });
      });
      assert.match(await page.locator('#status').textContent(), /^dropped-bunny\.obj: /);
    });

    it('glTF files as the tools write them open and deform like their source', async () => {
      const page = await open();
      const fixture = (name) => path.join(GLTF, name);
      // The same boundary on each, in the file's units.
      const sculpt = async (files, name) => {
        await afterFrame(page, () => page.setInputFiles('#mesh-file', files.map(fixture)));
        assert.equal(await page.locator('[role=alert]').isVisible(), false, await page.locator('[role=alert]').textContent());
        assert.match(await page.locator('#status').textContent(), new RegExp(`^${name.replace('.', '\\.')}: `));
        await afterFrame(page, () => page.evaluate((pts) => window.plateSculptView.loadState(`pts=${pts}&closed=1&refine=off`), RING));
        return readouts(page);
      };
      const source = await sculpt(['bunny.glb'], 'bunny.glb');
      assert.ok(source.region > 20 && source.max > 0, `region of ${source.region} vertices`);
      // meshoptimizer's decoder and Draco's are each fetched once a file needs it, and only then.
      const fetched = (name) => suite.server.log.filter((e) => e.path === name).length;
      for (const [files, meshopt, draco] of [[['quantize.glb'], 0, 0], [['gltfpack-cc.glb'], 1, 0], [['meshopt.glb'], 1, 0], [['copy.gltf', 'copy.bin'], 1, 0], [['draco.glb'], 1, 1], [['sparse.glb'], 1, 1]]) {
        const r = await sculpt(files, files[0]);
        assert.equal(fetched('meshopt-decoder.js'), meshopt, `${files[0]}: meshopt-decoder.js fetched ${fetched('meshopt-decoder.js')} times`);
        for (const decoder of ['draco-decoder.js', 'draco-decoder.wasm']) {
          assert.equal(fetched(decoder), draco, `${files[0]}: ${decoder} fetched ${fetched(decoder)} times`);
        }
        assert.equal(r.region, source.region, `${files[0]}: the region's vertices`);
        assert.ok(Math.abs(r.max - source.max) <= 1e-3 * source.max, `${files[0]}: largest displacement ${r.max}, the source's ${source.max}`);
      }
      // The .gltf alone: its .bin is named.
      await page.setInputFiles('#mesh-file', fixture('copy.gltf'));
      await page.waitForFunction(() => !document.querySelector('[role=alert]').hidden);
      assert.match(await page.locator('[role=alert]').textContent(), /copy\.gltf keeps its arrays in copy\.bin, which could not be read: only the file itself was given/);
    });

    it('a .gltf and its .bin dropped together open, and a link and `src` fetch the .bin beside the .gltf', async () => {
      const page = await open();
      await afterFrame(page, async () => {
        const files = await Promise.all(['copy.bin', 'copy.gltf'].map(async (name) => [name, [...await fs.readFile(path.join(GLTF, name))]]));
        const transfer = await page.evaluateHandle((list) => {
          const data = new DataTransfer();
          for (const [name, bytes] of list) data.items.add(new File([new Uint8Array(bytes)], name));
          return data;
        }, files);
        await page.dispatchEvent('.viewport', 'drop', { dataTransfer: transfer });
      });
      assert.match(await page.locator('#status').textContent(), /^copy\.gltf: /);
      const linked = await suite.open('index.html#mesh=models%2Fcopy.gltf', { width: 1100, height: 800 });
      await linked.waitForFunction(() => /^copy\.gltf: /.test(document.querySelector('#status').textContent));
      assert.equal(suite.server.log.filter((e) => e.path === 'models/copy.bin').length, 1, 'the .bin is fetched beside the .gltf');
      // An element's `src` too, with a state on it.
      served['gltf-src.html'] = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>A .gltf by src</title>
<link rel="icon" href="favicon.svg" type="image/svg+xml">
<script type="module" src="plate-sculpt.js"></script>
</head><body>
<plate-sculpt id="fig" src="models/copy.gltf" state="pts=${RING}&amp;closed=1" loading="eager" height="240"></plate-sculpt>
</body></html>`;
      const element = await suite.open('gltf-src.html', { ready: () => document.getElementById('fig')?.value?.closed === true });
      const r = await element.evaluate(() => document.getElementById('fig').value);
      assert.ok(r.region > 20, `the state's ring closed a region on copy.gltf: ${r.region} vertices`);
      assert.equal(suite.server.log.filter((e) => e.path === 'models/copy.bin').length, 2, 'fetched again by the new page');
    });

    it('on a mesh file the circle tool draws a geodesic circle of the radius dragged; one off the mesh is refused', async () => {
      // A plane of 100 × 100 quads as an OBJ whose half-diagonal is 3: the
      // page places it in view at scale 1, so its units are the world's.
      const half = 3 / Math.SQRT2;
      const n = 100;
      const lines = [];
      for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) lines.push(`v ${-half + (2 * half * i) / n} ${-half + (2 * half * j) / n} 0`);
      const at = (i, j) => j * (n + 1) + i + 1;
      for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) lines.push(`f ${at(i, j)} ${at(i + 1, j)} ${at(i + 1, j + 1)}`, `f ${at(i, j)} ${at(i + 1, j + 1)} ${at(i, j + 1)}`);
      const page = await open();
      await afterFrame(page, () => page.setInputFiles('#mesh-file', { name: 'grid.obj', mimeType: 'text/plain', buffer: Buffer.from(lines.join('\n')) }));
      assert.match(await page.locator('#status').textContent(), /^grid\.obj: /);
      const box = await page.locator('#canvas').boundingBox();
      const px = (x, y) => page.evaluate(([x, y]) => window.plateSculpt.project(x, y, 0), [x, y]);
      const drag = async (from, to) => {
        await page.mouse.move(box.x + from[0], box.y + from[1]);
        await page.mouse.down();
        await page.mouse.move(box.x + (from[0] + to[0]) / 2, box.y + (from[1] + to[1]) / 2);
        await page.mouse.move(box.x + to[0], box.y + to[1]);
        await page.mouse.up();
      };
      // Unrefined, so that the region counts the file's own vertices.
      await page.evaluate(() => window.plateSculptView.set('refine', 'off'));
      await page.getByLabel('Tool', { exact: true }).selectOption('circle');
      await drag(await px(0.2, 0.1), await px(1.0, 0.1));
      const circled = (await readouts(page)).region;
      // The boundary runs through vertices, each within 0.75 of a quad's
      // side of the circle: the region holds every vertex nearer the centre
      // than 0.8 less that, and none farther than 0.8 more.
      const edge = (2 * half) / n;
      const within = (r) => {
        let count = 0;
        for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) if (Math.hypot(-half + edge * i - 0.2, -half + edge * j - 0.1) < r) count++;
        return count;
      };
      const [least, most] = [within(0.8 - 0.75 * edge), within(0.8 + 0.75 * edge)];
      assert.ok(circled >= least && circled <= most, `a circle of radius 0.8 holds ${circled} vertices, not ${least} to ${most}`);
      // The boundary, read back in the file's units: each point 0.8 from the centre, to half a quad's diagonal.
      const ring = await page.evaluate(() => window.plateSculptView.boundary());
      for (const [x, y] of ring) {
        const r = Math.hypot(x - 0.2, y - 0.1);
        assert.ok(Math.abs(r - 0.8) < 0.75 * edge + 0.01, `a boundary point ${r.toFixed(3)} from the centre, not 0.8`);
      }
      await drag(await px(0, 0), await px(1.9, 1.9));
      assert.match(await page.locator('#alert').textContent(), /edge/);
      assert.equal((await readouts(page)).region, circled, 'the region before the refused circle stays');
    });

    it('the force along the normal pushes a cap on the sphere outwards', async () => {
      const page = await open();
      await afterFrame(page, () => page.getByLabel('Surface', { exact: true }).selectOption('sphere'));
      for (const [fx, fy] of [[0.44, 0.44], [0.56, 0.44], [0.56, 0.56], [0.44, 0.56]]) await clickCanvas(page, fx, fy);
      await afterFrame(page, () => page.keyboard.press('Enter'));
      const up = await canvasPixels(page);
      await afterFrame(page, () => page.getByLabel('Force direction').selectOption('normal'));
      const r = await readoutTexts(page);
      assert.equal(r.m, '1.70625');
      assert.ok(changedFraction(up, await canvasPixels(page)) > 0.005, 'along the normal is not along z');
      const normal = await canvasPixels(page);
      await afterFrame(page, () => setInput(page, 'Force q value', -100));
      assert.equal((await readoutTexts(page)).m, '-1.70625');
      assert.ok(changedFraction(normal, await canvasPixels(page)) > 0.005, 'pushing in differs from pulling out');
    });
  });
}
