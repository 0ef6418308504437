// The exact plate beside the paper's, in the page on WebGPU and on WebGL2:
// a clicked equilateral triangle solved in the worker reads the reference
// maximum and ratio; the difference view and both profile curves draw; the
// solver module is fetched only when first needed; the page answers clicks
// during a 65k-vertex solve; and a new boundary cancels a solve in flight.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  BACKENDS, pageSuite, afterFrame, readouts, canvasPixels, changedFraction, canvas2d, changed2d,
} from './harness.mjs';

const SOLVER = 'pkg/plate_sculpt_solver_bg.wasm';

/** The equilateral triangle of circumradius 1, centred at the origin of the plane. */
const TRIANGLE = [[0, 1], [-Math.sqrt(3) / 2, -0.5], [Math.sqrt(3) / 2, -0.5]];

/** Clicks the plane's points (x, y) on the canvas, then closes with Enter. */
async function drawOnPlane(page, points) {
  const box = await page.locator('#canvas').boundingBox();
  for (const [x, y] of points) {
    const [px, py] = await page.evaluate(([x, y]) => window.plateSculpt.project(x, y, 0), [x, y]);
    await page.mouse.click(box.x + px, box.y + py);
  }
  await page.keyboard.press('Enter');
}

/** Waits until no solve is running and the exact readout is shown. */
async function solved(page, timeout = 60_000) {
  await page.waitForFunction(
    () => !document.querySelector('.viewport').dataset.solving && document.querySelector('[data-readout=exact]').textContent !== '',
    null,
    { timeout },
  );
}

/** The page's requests for wasm modules so far. */
function wasmRequests(page) {
  const seen = [];
  page.on('request', (request) => {
    const path = new URL(request.url()).pathname;
    if (path.endsWith('.wasm')) seen.push(path.slice(path.lastIndexOf('pkg/')));
  });
  return seen;
}

for (const backend of BACKENDS) {
  describe(`the exact plate on ${backend.name}`, () => {
    const suite = pageSuite(backend);

    it('a clicked equilateral triangle, switched to exact, reads 0.1648 and the ratio 10.35', async () => {
      const page = await suite.open('index.html', { modules: [backend.wasm, SOLVER] });
      const requests = wasmRequests(page);
      await drawOnPlane(page, TRIANGLE);
      assert.equal((await readouts(page)).m, 1.70625);
      await page.waitForTimeout(200);
      assert.ok(!requests.includes(SOLVER), 'the paper\'s model fetches no solver');
      const paper = await canvasPixels(page);
      const profileBefore = await canvas2d(page, 'profile');
      await page.getByLabel('Model', { exact: true }).selectOption('exact');
      await solved(page);
      assert.ok(requests.includes(SOLVER), 'the solver module is fetched on first use');
      const r = await readouts(page);
      assert.ok(Math.abs(r.exact / 0.164781 - 1) < 0.005, `exact max ${r.exact}`);
      assert.ok(Math.abs(r.ratio / 10.35 - 1) < 0.01, `ratio ${r.ratio}`);
      assert.ok(Math.abs(r.paper - 1.70625) < 1e-4, `the paper's max ${r.paper}`);
      assert.ok(Math.abs(r.max / r.exact - 1) < 0.02, `the exact surface is shown: max ${r.max}`);
      assert.ok(r.shape > 0.1 && r.shape < 1, `shape error ${r.shape}`);
      // The exact plate is ten times lower: the picture changes.
      await afterFrame(page, () => page.evaluate(() => window.plateSculptView.requestRender()));
      const exact = await canvasPixels(page);
      assert.ok(changedFraction(paper, exact) > 0.01, 'the exact surface is drawn');
      // Both curves in the profile: the dashed exact one adds pixels.
      const profileAfter = await canvas2d(page, 'profile');
      assert.ok(changed2d(profileBefore, profileAfter) > 0.005, 'the profile draws the exact curve');
      assert.ok(profileAfter.painted > profileBefore.painted, 'and keeps the paper\'s');
      // The difference view colours by |paper − exact|, with its legend.
      await afterFrame(page, () => page.getByLabel('Difference from the exact plate').check());
      const diff = await canvasPixels(page);
      assert.ok(changedFraction(exact, diff) > 0.01, 'the difference view recolours the region');
      assert.match(await page.locator('#legend').textContent(), /paper − exact/);
      assert.equal(await page.locator('#legend').isVisible(), true);
      // The link carries the model.
      await page.waitForFunction(() => location.hash.includes('model=exact'));
    });

    it('the page answers clicks during a 65k-vertex solve, and a new boundary cancels it', async () => {
      const page = await suite.open('index.html', { modules: [backend.wasm, SOLVER] });
      await page.evaluate(() => window.plateSculptView.setSolveVertices(65_000));
      await drawOnPlane(page, [[-2.5, -2.5], [2.5, -2.5], [2.5, 2.5], [-2.5, 2.5]]);
      // Main-thread tasks over 50 ms from the solve's start to its answer taken.
      await page.evaluate(() => {
        window.longTasks = [];
        new PerformanceObserver((list) => window.longTasks.push(...list.getEntries().map((e) => e.duration))).observe({ type: 'longtask', buffered: false });
      });
      const started = Date.now();
      await page.getByLabel('Model', { exact: true }).selectOption('exact');
      await page.waitForFunction(() => document.querySelector('.viewport').dataset.solving === '1');
      // A click on the page is answered while the worker works.
      const formulas = page.getByLabel('Formulas');
      const before = await formulas.isChecked();
      await formulas.click();
      assert.equal(await formulas.isChecked(), !before);
      assert.equal(await page.locator('#formulas').isHidden(), before, 'the formulas panel followed the click');
      assert.equal(await page.evaluate(() => document.querySelector('.viewport').dataset.solving), '1', 'still solving');
      const answeredAfter = Date.now() - started;
      await solved(page, 120_000);
      const longest = Math.max(0, ...(await page.evaluate(() => window.longTasks)));
      console.log(`  ${backend.name}: 65k-vertex exact solve ${Date.now() - started} ms; a click answered ${answeredAfter} ms in; longest main-thread task meanwhile ${longest.toFixed(0)} ms (tasks over 50 ms only)`);
      const square = (await readouts(page)).exact;
      assert.ok(square > 0, `the square's exact max ${square}`);

      // A new boundary mid-solve: the solve is dropped, nothing stale lands.
      await page.evaluate(() => window.plateSculptView.setSolveVertices(65_000));
      await drawOnPlane(page, [[-2, -2], [2, -2], [2, 2], [-2, 2]]);
      await page.waitForFunction(() => document.querySelector('.viewport').dataset.solving === '1');
      await page.keyboard.press('Escape');
      await page.waitForFunction(() => !document.querySelector('.viewport').dataset.solving);
      assert.equal(await page.evaluate(() => window.plateSculptView.solving), false, 'the worker stopped');
      await page.waitForTimeout(1500);
      const r = await readouts(page);
      assert.equal(r.region, 0, 'the cleared boundary stays cleared');
      assert.equal(await page.locator('[data-readout=exact]').textContent(), '');
    });

    it('an element with model="exact" solves in its worker and says so with data-solving', async () => {
      const page = await suite.open('index.html', { modules: [backend.wasm, SOLVER] });
      await page.evaluate(async () => {
        // The demo page uses the view alone: bring in the element.
        await import(new URL('plate-sculpt.js', location.href).href);
        const element = document.createElement('plate-sculpt');
        element.id = 'exact-figure';
        element.setAttribute('state', 'surface=plane&pts=0,1;-0.8660254,-0.5;0.8660254,-0.5&closed=1');
        element.setAttribute('model', 'exact');
        element.setAttribute('loading', 'eager');
        document.body.prepend(element);
      });
      await page.waitForFunction(() => document.getElementById('exact-figure').view);
      await page.waitForFunction(
        () => {
          const e = document.getElementById('exact-figure');
          return !e.dataset.solving && e.view.readouts().exact !== null;
        },
        null,
        { timeout: 60_000 },
      );
      const r = await page.evaluate(() => document.getElementById('exact-figure').view.readouts());
      assert.ok(Math.abs(r.exact / 0.164781 - 1) < 0.005, `exact max ${r.exact}`);
      assert.equal(r.model, 'exact');
    });
  });
}
