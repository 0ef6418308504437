// The demo page in headless Chromium, once with WebGPU and once with the
// WebGL2 fallback: real clicks, real pixels, real readouts.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  BACKENDS, pageSuite, afterFrame, readouts, readoutTexts,
  clickCanvas, canvasPixels, difference, changedFraction, setInput, saveArtifact, decodePixels, WWW,
} from './harness.mjs';

/** Files the tests make and serve beside the page (a mesh file for `mesh=`). */
const PAGES = {};

// A triangle in the middle of the default view of the plane, as canvas fractions.
const TRIANGLE = [[0.4, 0.65], [0.62, 0.65], [0.5, 0.35]];
const INSIDE = [0.507, 0.55];

/**
 * The share of the canvas's rows whose first pixel off the background is a
 * blend of the background and the surface (less than 3/4 of the way to the
 * surface's colour three pixels further in): 0 where edges are aliased.
 */
function partialEdges(img) {
  const background = img.at(2, 2);
  const away = (p) => p.reduce((sum, v, i) => sum + Math.abs(v - background[i]), 0);
  let rows = 0;
  let blended = 0;
  for (let y = 0; y < img.height; y++) {
    let x = 1;
    while (x < img.width - 4 && away(img.at(x, y)) <= 6) x++;
    const inner = away(img.at(x + 3, y));
    if (x >= img.width - 4 || inner < 30) continue;
    rows++;
    if (away(img.at(x, y)) < 0.75 * inner) blended++;
  }
  return blended / Math.max(rows, 1);
}

async function clickTriangle(page) {
  for (const [fx, fy] of TRIANGLE) await clickCanvas(page, fx, fy);
}

for (const backend of BACKENDS) {
  describe(`page on ${backend.name}`, () => {
    const suite = pageSuite(backend, WWW, PAGES);

    const open = (query = '') => suite.open(`index.html${query}`);

    it(`renders the plane with ${backend.name}`, async () => {
      const page = await open();
      assert.equal(await page.getAttribute('[data-backend]', 'data-backend'), backend.name);
      const shot = await canvasPixels(page);
      // Linear background 0.80, 0.83, 0.87 through an sRGB target: the same bytes on both backends.
      assert.deepEqual(shot.at(12, 12), [231, 235, 240]);
      const centre = shot.at(shot.width / 2, shot.height / 2);
      assert.ok(difference(shot, { at: () => [231, 235, 240] }, shot.width / 2, shot.height / 2) > 30, `plane drawn at the centre: ${centre}`);
      // Before a region, the solved plates' readouts and the validity note are empty.
      assert.deepEqual(await readoutTexts(page), {
        D: '0.915751', m: '1.70625', max: '0', region: '0', map: '', paper: '0', exact: '', ratio: '', shape: '', estimate: '',
        large: '', 'w-over-h': '0', stress: '', membrane: '', validity: '', load: '',
      });
    });

    it('multisamples on SwiftShader only when asked, in the same colours; a wrong ?antialias= is refused in words', async () => {
      const samples = (p) => p.evaluate(() => window.plateSculptView.samples);
      // SwiftShader runs on the CPU: one sample a pixel unless the link asks.
      const page = await open();
      assert.equal(await samples(page), 1);
      const single = await page.locator('#canvas').screenshot();
      const asked = await open('?antialias=on');
      assert.equal(await samples(asked), 4);
      const multi = await asked.locator('#canvas').screenshot();
      // The multisampled frame is resolved and copied (architecture.md):
      // the sRGB encoding survives it, in the background and on the plane.
      const [a, b] = [decodePixels(single), decodePixels(multi)];
      assert.deepEqual(b.at(12, 12), [231, 235, 240]);
      assert.ok(difference(a, b, a.width / 2, a.height / 2, 2) <= 2, 'the plane reads the same bytes at the centre');
      // The plane's outline blends into the background where it is
      // multisampled (the grid lines are smoothed by their shader either way).
      const [hard, soft] = [partialEdges(a), partialEdges(b)];
      assert.ok(hard < 0.05, `${(100 * hard).toFixed(0)} % of the rows start with a blended pixel, one sample a pixel`);
      assert.ok(soft > 0.3, `${(100 * soft).toFixed(0)} % of the rows start with a blended pixel, multisampled`);
      const off = await open('?antialias=off');
      assert.equal(await samples(off), 1);
      const wrong = await open('?antialias=8x');
      assert.equal(await samples(wrong), 1, 'the page starts as it would without the parameter');
      assert.match(await wrong.locator('[role=alert]').textContent(), /could not be used, so the page started without it: unknown antialiasing "8x"; choose one of auto, on, off/);
    });

    it('a clicked triangle closed with Enter bulges with m = 1.70625', async () => {
      const page = await open();
      await clickTriangle(page);
      const open3 = await canvasPixels(page);
      await afterFrame(page, () => page.keyboard.press('Enter'));
      const texts = await readoutTexts(page);
      assert.equal(texts.m, '1.70625');
      assert.equal(texts.D, '0.915751');
      const r = await readouts(page);
      assert.ok(r.region > 100, `region has ${r.region} vertices`);
      assert.ok(r.max > 0.9 * r.m && r.max <= r.m, `largest displacement ${r.max}`);
      assert.match(await page.locator('#status').textContent(), /Region closed/);
      const closed = await canvasPixels(page);
      await saveArtifact(page, `${backend.name}-triangle.png`);
      const [x, y] = [INSIDE[0] * closed.width, INSIDE[1] * closed.height];
      assert.ok(difference(open3, closed, x, y, 3) > 20, 'the region changed when it closed');
      assert.equal(await page.locator('[role=alert]').isVisible(), false);
    });

    it('the force slider moves the pixels inside the region and not the corners', async () => {
      const page = await open();
      await clickTriangle(page);
      await afterFrame(page, () => page.keyboard.press('Enter'));
      const pushed = await canvasPixels(page);
      await afterFrame(page, () => setInput(page, 'Force q', 0));
      assert.equal((await readouts(page)).m, 0);
      assert.equal((await readouts(page)).max, 0);
      const flat = await canvasPixels(page);
      await afterFrame(page, () => setInput(page, 'Force q', 100));
      assert.equal((await readoutTexts(page)).m, '1.70625');
      const again = await canvasPixels(page);

      const [x, y] = [INSIDE[0] * flat.width, INSIDE[1] * flat.height];
      assert.ok(difference(pushed, flat, x, y, 4) > 20, 'the bulge went away at q = 0');
      for (const [cx, cy] of [[1, 1], [flat.width - 2, 1], [1, flat.height - 2], [flat.width - 2, flat.height - 2]]) {
        assert.equal(difference(pushed, flat, cx, cy, 1), 0, `corner (${cx}, ${cy}) unchanged`);
      }
      // With q = 0 the region is still tinted: the visitor sees where the plate is.
      const [red, , blue] = flat.at(x, y);
      assert.ok(red - blue > 40, `region tint ${flat.at(x, y)}`);
      assert.ok(changedFraction(pushed, again) < 0.001, 'back at q = 100 the picture is the same');
    });

    it('two points and Enter show an alert, and the page keeps working', async () => {
      const page = await open();
      await clickCanvas(page, ...TRIANGLE[0]);
      await clickCanvas(page, ...TRIANGLE[1]);
      await page.keyboard.press('Enter');
      const alert = page.locator('[role=alert]');
      assert.equal(await alert.isVisible(), true);
      assert.match(await alert.textContent(), /at least 3 distinct points; this one has 2/);
      assert.equal((await readouts(page)).region, 0);
      await clickCanvas(page, ...TRIANGLE[2]);
      await afterFrame(page, () => page.keyboard.press('Enter'));
      assert.equal(await alert.isVisible(), false);
      assert.ok((await readouts(page)).region > 100);
    });

    it('points are drawn; Backspace, Escape, the first point and the Close button edit the boundary', async () => {
      const page = await open();
      const before = await canvasPixels(page);
      await afterFrame(page, () => clickCanvas(page, ...TRIANGLE[0]));
      const marked = await canvasPixels(page);
      const [x0, y0] = [TRIANGLE[0][0] * marked.width, TRIANGLE[0][1] * marked.height];
      assert.ok(difference(before, marked, x0, y0, 1) > 40, 'the clicked point is drawn');
      await clickCanvas(page, ...TRIANGLE[1]);
      await clickCanvas(page, ...TRIANGLE[2]);
      const status = page.locator('#status');
      assert.match(await status.textContent(), /^3 points placed/);
      // A click beside the surface says so and places nothing.
      await clickCanvas(page, 0.02, 0.02);
      assert.match(await status.textContent(), /missed the surface/);
      await page.keyboard.press('Backspace');
      await clickCanvas(page, ...TRIANGLE[2]);
      await page.keyboard.press('Backspace');
      assert.match(await status.textContent(), /^2 points placed/);
      await clickCanvas(page, ...TRIANGLE[2]);
      // A click on the first point closes the boundary.
      await afterFrame(page, () => clickCanvas(page, ...TRIANGLE[0]));
      assert.ok((await readouts(page)).region > 100);
      await page.keyboard.press('Escape');
      assert.deepEqual(await readouts(page).then(({ D, m, max, region }) => ({ D, m, max, region })), { D: 0.915751, m: 1.70625, max: 0, region: 0 });
      assert.match(await status.textContent(), /^Click on the surface/);
      await clickTriangle(page);
      await afterFrame(page, () => page.getByRole('button', { name: 'Close' }).click());
      assert.ok((await readouts(page)).region > 100);
    });

    it('typed parameters update the readouts; bad ones are refused with a message', async () => {
      const page = await open();
      await clickTriangle(page);
      await page.keyboard.press('Enter');
      await setInput(page, "Young's modulus E value", 20000);
      assert.equal((await readoutTexts(page)).m, '0.853125');
      assert.equal((await readoutTexts(page)).D, '1.8315');
      await setInput(page, "Poisson's ratio μ value", 0.6);
      assert.equal((await readoutTexts(page)).m, '0.6');
      assert.match(await page.locator('#warnings').textContent(), /non-physical/);
      await setInput(page, "Poisson's ratio μ value", 1);
      const alert = page.locator('[role=alert]');
      assert.match(await alert.textContent(), /Poisson's ratio μ = 1 is out of range/);
      assert.equal((await readoutTexts(page)).m, '0.6', 'the last good parameters stay');
      await setInput(page, 'Thickness h value', 0.15);
      assert.equal(await alert.isVisible(), true, 'μ = 1 is still in its box, so the material is still refused');
      await setInput(page, "Poisson's ratio μ value", 0.3);
      assert.equal(await alert.isVisible(), false);
      // E 20000, μ 0.3, h 0.15: D = 6.18132, m = 0.252778.
      assert.equal((await readoutTexts(page)).m, '0.252778');
    });

    it('dragging orbits and the wheel zooms without placing points', async () => {
      const page = await open();
      const start = await canvasPixels(page);
      const box = await page.locator('#canvas').boundingBox();
      await afterFrame(page, async () => {
        await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
        await page.mouse.down();
        await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.55, { steps: 8 });
        await page.mouse.up();
      });
      const orbited = await canvasPixels(page);
      assert.ok(changedFraction(start, orbited) > 0.05, 'the view turned');
      assert.match(await page.locator('#status').textContent(), /^Click on the surface/, 'a drag is not a click');
      await afterFrame(page, async () => {
        await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
        await page.mouse.wheel(0, 400);
      });
      assert.ok(changedFraction(orbited, await canvasPixels(page)) > 0.05, 'the view zoomed');
    });

    it('the view keys look from the front, side and top, and F and Home frame the region and the surface', async () => {
      const page = await open();
      await page.locator('#canvas').focus();
      const at = (x, y, z) => page.evaluate(([x, y, z]) => window.plateSculpt.project(x, y, z), [x, y, z]);
      /** Screen directions of the world axes from the origin: [dx, dy] per axis. */
      const axes = async () => {
        const o = await at(0, 0, 0);
        const d = async (x, y, z) => (await at(x, y, z)).map((v, i) => v - o[i]);
        return { o, x: await d(1, 0, 0), y: await d(0, 1, 0), z: await d(0, 0, 1) };
      };
      const press = (key) => afterFrame(page, () => page.keyboard.press(key));
      await press('1');
      let a = await axes();
      assert.ok(a.x[0] > 10 && Math.abs(a.x[1]) < 1, `front: +x to the right ${a.x}`);
      assert.ok(a.z[1] < -10 && Math.abs(a.z[0]) < 1, `front: +z up ${a.z}`);
      await page.waitForFunction(() => /cam=-1\.57/.test(location.hash));
      await press('3');
      a = await axes();
      assert.ok(a.y[0] > 10 && Math.abs(a.y[1]) < 1, `side: +y to the right ${a.y}`);
      assert.ok(a.z[1] < -10, `side: +z up ${a.z}`);
      await press('7');
      a = await axes();
      assert.ok(a.x[0] > 10 && a.y[1] < -10, `top: +x right, +y up ${a.x} ${a.y}`);
      // A small region, framed by F: it then spans much of the canvas; Home frames the plane again.
      for (const [x, y] of [[0.5, 0.5], [1, 0.5], [0.75, 1]]) {
        const [px, py] = await at(x, y, 0);
        const box = await page.locator('#canvas').boundingBox();
        await page.mouse.click(box.x + px, box.y + py);
      }
      await page.keyboard.press('Enter');
      await page.locator('#canvas').focus();
      const edits = await readoutTexts(page);
      const span = async () => {
        const [p, q] = [await at(0.5, 0.5, 0), await at(1, 0.5, 0)];
        return Math.hypot(q[0] - p[0], q[1] - p[1]);
      };
      const before = await span();
      await press('f');
      const framed = await span();
      const width = (await page.locator('#canvas').boundingBox()).width;
      assert.ok(framed > 2 * before && framed < width, `F frames the region and its bulge: its side ${before.toFixed(1)} → ${framed.toFixed(1)} px`);
      const centre = await at(0.75, 2 / 3, 0);
      assert.ok(Math.abs(centre[0] - width / 2) < 0.1 * width, `and centres it: ${centre}`);
      await press('Home');
      assert.ok(Math.abs((await span()) - before) < 0.05 * before, `Home frames the surface again: ${await span()} against ${before}`);
      assert.deepEqual(await readoutTexts(page), edits, 'the keys change no edit and no readout');
    });

    it('dragging the handle O pulls the region to the pointer\'s height; the q slider, readouts and link follow; H and the arrows too', async () => {
      const page = await open();
      await clickTriangle(page);
      await page.keyboard.press('Enter');
      const view = () => page.evaluate(() => {
        const r = window.plateSculptView.readouts();
        return { centre: r.centre, m: r.m, max: r.max, q: window.plateSculptView.plate().q };
      });
      const project = (p) => page.evaluate((p) => window.plateSculpt.project(...p), p);
      const before = await view();
      const box = await page.locator('#canvas').boundingBox();
      const [tx, ty] = await project([before.centre[0], before.centre[1], before.centre[2] + before.m]);
      // Over the handle the cursor says it can be grabbed.
      await page.mouse.move(box.x + tx + 3, box.y + ty - 2);
      assert.equal(await page.locator('#canvas').evaluate((c) => c.style.cursor), 'grab');
      await page.mouse.down();
      await page.mouse.move(box.x + tx + 3, box.y + ty - 42, { steps: 6 });
      await page.mouse.up();
      // The height whose image is at the pointer (42 pixels above the handle), by bisection on the projection.
      let [lo, hi] = [before.m, before.m * 10];
      for (let k = 0; k < 40; k++) {
        const mid = (lo + hi) / 2;
        const [, y] = await project([before.centre[0], before.centre[1], before.centre[2] + mid]);
        if (y > ty - 42) lo = mid; else hi = mid;
      }
      const after = await view();
      assert.ok(Math.abs(after.max / lo - 1) < 0.01, `the largest displacement ${after.max} is the pointer's height ${lo}`);
      assert.ok(Math.abs(after.q / before.q - after.max / before.max) < 1e-3 * (after.q / before.q), `q follows: ${before.q} → ${after.q}`);
      const slider = Number(await page.locator('#q').inputValue());
      assert.ok(Math.abs(slider - after.q) <= 1, `the force slider moved to ${slider} (its step rounds ${after.q})`);
      assert.equal(Number(await page.locator('#q-value').inputValue()), after.q, 'and its box shows q');
      const shown = (await readouts(page)).m;
      assert.ok(Math.abs(shown - after.m) < 1e-5 * after.m, `the readout follows: ${shown}`);
      // (The link writes 7 significant digits.)
      await page.waitForFunction((q) => Math.abs(Number(new URLSearchParams(location.hash.slice(1)).get('q')) / q - 1) < 1e-6, after.q);
      assert.equal(after.centre.join(), before.centre.join(), 'no point was placed and the region stays');
      // The keyboard: H takes the handle, each arrow up adds 5 % of the height; Escape lets go.
      await page.locator('#canvas').focus();
      await page.keyboard.press('h');
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('ArrowUp');
      const keyed = await view();
      assert.ok(Math.abs(keyed.max / (after.max * 1.05 * 1.05) - 1) < 1e-6, `two steps up: ${after.max} → ${keyed.max}`);
      await page.keyboard.press('Escape');
      await page.keyboard.press('ArrowUp');
      assert.equal((await view()).max, keyed.max, 'let go, the arrows orbit again');
      assert.equal(await page.evaluate(() => window.plateSculptView.readouts().points), 3, 'Escape let go of the handle, not of the boundary');
    });

    it('a pen pulls the handle at twice its pressure: held lightly, half as far', async () => {
      const page = await open();
      await clickTriangle(page);
      await page.keyboard.press('Enter');
      const start = await page.evaluate(() => {
        const r = window.plateSculptView.readouts();
        return { centre: r.centre, m: r.m };
      });
      const project = (p) => page.evaluate((p) => window.plateSculpt.project(...p), p);
      const box = await page.locator('#canvas').boundingBox();
      const [tx, ty] = await project([start.centre[0], start.centre[1], start.centre[2] + start.m]);
      // Playwright sends no pen: the pen's events as the browser would fire them.
      const pen = (type, dy, pressure) => page.dispatchEvent('#canvas', type, {
        pointerId: 7, pointerType: 'pen', isPrimary: true, bubbles: true, button: 0, buttons: type === 'pointerup' ? 0 : 1,
        pressure, clientX: box.x + tx + 3, clientY: box.y + ty - 2 - dy,
      });
      await pen('pointerdown', 0, 0.25);
      for (const dy of [20, 40, 60]) await pen('pointermove', dy, 0.25);
      await pen('pointerup', 60, 0);
      // 60 pixels of pen at the rate 2 × 0.25: the height 30 pixels above the grab.
      let [lo, hi] = [start.m, start.m * 10];
      for (let k = 0; k < 40; k++) {
        const mid = (lo + hi) / 2;
        const [, y] = await project([start.centre[0], start.centre[1], start.centre[2] + mid]);
        if (y > ty - 2 - 30) lo = mid; else hi = mid;
      }
      const max = await page.evaluate(() => window.plateSculptView.readouts().max);
      assert.ok(Math.abs(max / lo - 1) < 0.01, `the largest displacement ${max} is half the pen's stroke up, ${lo}`);
    });

    it('the lasso closes a region of the area drawn, the circle the radius asked; a stroke that crosses itself is refused', async () => {
      const page = await open();
      // 120 quads a side on the 6-wide plane: 400 vertices per unit area.
      await page.evaluate(() => window.plateSculptView.setSurface('plane', 120));
      const box = await page.locator('#canvas').boundingBox();
      const px = (x, y) => page.evaluate(([x, y]) => window.plateSculpt.project(x, y, 0), [x, y]);
      const stroke = async (points) => {
        await page.mouse.move(box.x + points[0][0], box.y + points[0][1]);
        await page.mouse.down();
        for (const [x, y] of points.slice(1)) await page.mouse.move(box.x + x, box.y + y);
        await page.mouse.up();
      };
      // (Few moves: each is a frame, and SwiftShader's frames are slow.)
      const path = async (f, n = 24) => {
        const out = [];
        for (let k = 0; k <= n; k++) out.push(await px(...f(2 * Math.PI * k / n)));
        return out;
      };
      const region = () => page.evaluate(() => window.plateSculptView.readouts().region);
      await page.getByLabel('Tool', { exact: true }).selectOption('lasso');
      await stroke(await path((t) => [Math.cos(t), Math.sin(t)]));
      const lassoed = await region();
      assert.ok(Math.abs(lassoed / (Math.PI * 400) - 1) < 0.05, `a lasso round the unit circle holds ${lassoed} vertices, against ${(Math.PI * 400).toFixed(0)}`);
      await page.waitForFunction(() => location.hash.includes('tool=lasso'));
      await page.getByLabel('Tool', { exact: true }).selectOption('circle');
      const [c, e] = [await px(0.5, 0.5), await px(1.3, 0.5)];
      await stroke([c, [(c[0] + e[0]) / 2, (c[1] + e[1]) / 2], e]);
      const circled = await region();
      assert.ok(Math.abs(circled / (Math.PI * 0.64 * 400) - 1) < 0.05, `a circle of radius 0.8 holds ${circled} vertices, against ${(Math.PI * 0.64 * 400).toFixed(0)}`);
      await page.getByLabel('Tool', { exact: true }).selectOption('lasso');
      await stroke(await path((t) => [1.5 * Math.sin(t), 0.8 * Math.sin(2 * t)], 32));
      assert.match(await page.locator('#alert').textContent(), /crosses itself/);
      assert.equal(await region(), circled, 'the region before the stroke stays');
    });

    it('a link with mesh= opens that mesh file with its boundary, and its own link reopens the same scene', async () => {
      const maker = await open();
      PAGES['models/dome.glb'] = Buffer.from(await maker.evaluate(() => {
        window.plateSculptView.setSurface('dome', 24);
        return Array.from(window.plateSculptView.exportMesh('glb'));
      }));
      const page = await open('#mesh=models%2Fdome.glb&pts=-1,-1,0.6;1,-1,0.6;0,1,0.6&closed=1&q=60');
      await page.waitForFunction(() => window.plateSculptView.meshName === 'dome.glb' && window.plateSculptView.readouts().closed);
      const r = await readouts(page);
      assert.ok(r.region > 20, `the link's boundary closed a region on the mesh: ${r.region}`);
      await page.waitForFunction(() => location.hash.startsWith('#mesh=models%2Fdome.glb&') && /pts=[^&]+,[^&]+,[^&;]+;/.test(location.hash));
      const hash = await page.evaluate(() => location.hash);
      const again = await open(hash);
      await again.waitForFunction(() => window.plateSculptView.meshName === 'dome.glb' && window.plateSculptView.readouts().closed);
      const back = await readouts(again);
      assert.equal(back.region, r.region);
      assert.equal(back.max, r.max);
      assert.equal(suite.server.log.filter((e) => e.path === 'models/dome.glb').length, 2, 'one fetch per page');
    });

    it('switching to the dome draws it, and a region on it still bulges by m', async () => {
      const page = await open();
      const plane = await canvasPixels(page);
      await afterFrame(page, () => page.getByLabel('Surface', { exact: true }).selectOption('dome'));
      const dome = await canvasPixels(page);
      assert.ok(changedFraction(plane, dome) > 0.02, 'the dome looks different');
      // The dome is framed from further away: a smaller triangle on its top.
      for (const [fx, fy] of [[0.42, 0.62], [0.6, 0.62], [0.5, 0.45]]) await clickCanvas(page, fx, fy);
      await afterFrame(page, () => page.keyboard.press('Enter'));
      const r = await readouts(page);
      assert.equal(r.m, 1.70625);
      assert.ok(r.region > 100 && r.max > 0.9 * r.m, JSON.stringify(r));
    });

    it('a lost GPU device is replaced and the scene is kept', async () => {
      const page = await open();
      await clickTriangle(page);
      await afterFrame(page, () => page.keyboard.press('Enter'));
      const before = await readouts(page);
      const shot = await canvasPixels(page);
      await page.evaluate(() => window.plateSculpt.simulateDeviceLoss());
      // The page notices by itself, with no further input, and restores.
      const alert = page.locator('[role=alert]');
      await page
        .waitForFunction(() => /has been restored/.test(document.querySelector('[role=alert]').textContent), null, { timeout: 20_000 })
        .catch(async (error) => {
          const state = await page.evaluate(() => ({ alert: document.querySelector('[role=alert]').textContent, frames: document.getElementById('canvas').dataset.frames }));
          throw new Error(`${error.message}: ${JSON.stringify(state)}`);
        });
      assert.equal(await alert.isVisible(), true);
      await afterFrame(page, () => setInput(page, 'Force q', 100));
      assert.deepEqual(await readouts(page), before);
      assert.ok(changedFraction(shot, await canvasPixels(page)) < 0.001, 'the same picture on the new device');
    });
  });
}
