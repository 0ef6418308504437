// Regions the paper cannot map, and mirrored ones, in the page on WebGPU and
// on WebGL2: a U closes and deforms with the harmonic map (solved in the
// worker) and the mapping inset draws its curved rays; a boundary drawn with
// the mirror on deforms its mirror image too, one Undo restores both; the
// radial map's creases are marked; a small region on the bunny is refined.
import { describe, it, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import {
  BACKENDS, pageSuite, afterFrame, readouts, canvasPixels, changedFraction, canvas2d,
  difference,
} from './harness.mjs';
import { bunnyObj } from './bunny-obj.mjs';

const SOLVER = 'pkg/plate_sculpt_solver_bg.wasm';
const U = [[-1.5, -1.5], [1.5, -1.5], [1.5, 1.5], [0.5, 1.5], [0.5, -0.5], [-0.5, -0.5], [-0.5, 1.5], [-1.5, 1.5]];

/** The canvas pixel of the plane's point (x, y). */
const pixelOf = (page, x, y) => page.evaluate(([x, y]) => window.plateSculpt.project(x, y, 0), [x, y]);

async function drawOnPlane(page, points) {
  const box = await page.locator('#canvas').boundingBox();
  for (const [x, y] of points) {
    const [px, py] = await pixelOf(page, x, y);
    await page.mouse.click(box.x + px, box.y + py);
  }
  await page.keyboard.press('Enter');
}

/** The largest colour difference at the plane's point (x, y) between two shots. */
async function changedAt(page, a, b, x, y) {
  const [px, py] = await pixelOf(page, x, y);
  return difference(a, b, px, py, 2);
}

for (const backend of BACKENDS) {
  describe(`regions on ${backend.name}`, () => {
    const suite = pageSuite(backend);
    let dir;
    let bunnyPath;
    before(async () => {
      dir = await fs.mkdtemp(path.join(os.tmpdir(), 'plate-sculpt-regions-'));
      bunnyPath = path.join(dir, 'bunny.obj');
      await fs.writeFile(bunnyPath, bunnyObj());
    });
    after(async () => {
      await fs.rm(dir, { recursive: true, force: true });
    });

    it('a U closes and deforms with the harmonic map, and the inset draws it', async () => {
      const page = await suite.open('index.html', { modules: [backend.wasm, SOLVER] });
      const flat = await canvasPixels(page);
      await drawOnPlane(page, U);
      await page.waitForFunction(
        () => !document.querySelector('.viewport').dataset.solving && document.querySelector('[data-readout=map]').textContent === 'harmonic',
        null,
        { timeout: 60_000 },
      );
      const r = await readouts(page);
      assert.ok(r.region > 500, `${r.region} vertices in the U`);
      assert.ok(Math.abs(r.max - r.m) < 0.05 * r.m, `its centre rises by about m: ${r.max}`);
      assert.match(await page.locator('#status').textContent(), /Region closed/);
      await afterFrame(page, () => page.evaluate(() => window.plateSculptView.requestRender()));
      const bulged = await canvasPixels(page);
      // Both arms and the base move; the notch between the arms does not.
      for (const [x, y] of [[-1, 1], [1, 1], [0, -1]]) {
        assert.ok(await changedAt(page, flat, bulged, x, y) > 20, `the U moved at (${x}, ${y})`);
      }
      const inset = await canvas2d(page, 'mapping');
      assert.ok(inset.painted > 0.2 * inset.total, 'the mapping inset is drawn');
      const view = await page.evaluate(() => window.plateSculptView.mappingView());
      assert.equal(view.map, 'harmonic');
      assert.equal(view.creases.length, 0, 'the harmonic map has no creases');
      assert.ok(view.rayCurves.every((c) => c.length > 2), 'its rays are curves');
      // The paper's rays refuse it, and say why.
      await page.getByLabel('Disk map').selectOption('radial');
      assert.match(await page.locator('[role=alert]').textContent(), /not star-shaped/);
      assert.equal((await readouts(page)).region, r.region, 'the harmonic region stays');
    });

    it('the radial map marks its creases', async () => {
      const page = await suite.open('index.html#preset=fig3');
      const view = await page.evaluate(() => window.plateSculptView.mappingView());
      assert.equal(view.map, 'radial');
      assert.equal(view.creases.length, 3, 'the three rays to the corners');
    });

    it('one boundary with the mirror on deforms both, and one Undo restores both', async () => {
      const page = await suite.open('index.html');
      await page.getByLabel('Mirror the region').check();
      const flat = await canvasPixels(page);
      await drawOnPlane(page, [[0.8, -1], [2.4, -1], [2.4, 1], [0.8, 1]]);
      const r = await readouts(page);
      const counts = await page.evaluate(() => window.plateSculptView.readouts().regions);
      assert.equal(counts.length, 2);
      assert.equal(counts[0], counts[1], 'the image has as many vertices');
      assert.equal(r.region, counts[0] + counts[1]);
      await afterFrame(page, () => page.evaluate(() => window.plateSculptView.requestRender()));
      const both = await canvasPixels(page);
      assert.ok(await changedAt(page, flat, both, 1.6, 0) > 20, 'the drawn region rises');
      assert.ok(await changedAt(page, flat, both, -1.6, 0) > 20, 'its mirror image rises too');
      assert.ok(await changedAt(page, flat, both, 0, 2.5) < 5, 'between and beside them nothing moves');
      await afterFrame(page, () => page.getByRole('button', { name: 'Apply' }).click());
      const applied = await canvasPixels(page);
      await afterFrame(page, () => page.getByRole('button', { name: 'Undo' }).click());
      const undone = await canvasPixels(page);
      assert.ok(changedFraction(applied, undone) > 0.01, 'undo took the bulges back');
      assert.ok(changedFraction(flat, undone) < 0.002, 'both regions are flat again');
      await page.waitForFunction(() => location.hash.includes('mirror=x'));
    });

    it('a small region on the bunny is refined before it deforms', async () => {
      const page = await suite.open('index.html');
      await page.setInputFiles('#mesh-file', bunnyPath);
      await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('bunny.obj'));
      const vertexCount = () => page.evaluate(() => new TextDecoder().decode(window.plateSculpt.exportMesh('obj')).split('\n').filter((l) => l.startsWith('v ')).length);
      const vertices = await vertexCount();
      // Six clicks round a spot on the middle of the view: a small region.
      const box = await page.locator('#canvas').boundingBox();
      const [cx, cy] = [box.x + box.width * 0.5, box.y + box.height * 0.5];
      for (let k = 0; k < 6; k++) {
        const a = (2 * Math.PI * k) / 6;
        await page.mouse.click(cx + 22 * Math.cos(a), cy + 22 * Math.sin(a));
      }
      await page.keyboard.press('Enter');
      const fine = (await readouts(page)).region;
      assert.ok(fine >= 1500, `refined to ${fine} vertices`);
      await page.getByLabel('Refine small regions on meshes').uncheck();
      await page.locator('#canvas').focus();
      await page.keyboard.press('Enter');
      const coarse = (await readouts(page)).region;
      assert.ok(coarse < 200, `${coarse} vertices unrefined`);
      assert.equal(await vertexCount(), vertices, 'an unapplied refinement leaves the mesh as it was');
    });
  });
}
