// The exact plate beside the paper's, in the page on WebGPU and on WebGL2:
// a clicked equilateral triangle solved in the worker reads the reference
// maximum and ratio; the difference view, the stress view (yellowest by the
// edges, where the clamped plate's moment is largest) and both profile curves draw; the
// solver module is fetched only when first needed; the page answers clicks
// during a 65k-vertex solve; and a new boundary cancels a solve in flight.
// Figure 3 as the large-deflection plate: w/h and the note that the paper's
// formula is outside its theory, the large plate solved in the worker while
// the page answers clicks and drawn lower, and the simply supported edge.
// The load brush: painted pressure the worker answers with its kept factor.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  BACKENDS, pageSuite, afterFrame, readouts, canvasPixels, changedFraction, canvas2d, changed2d, setInput,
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

/** The colour map's yellowness, (R − B) / (R + G + B), of a pixel. */
function yellowness([r, g, b]) {
  return (r - b) / Math.max(1, r + g + b);
}

/**
 * The yellowness of the canvas at the triangle's centre (lifted by the
 * plate's largest displacement) and, along the median down to the bottom
 * edge's middle, the largest within 0.1 of that edge (short of the drawn
 * boundary line).
 */
async function alongBottomMedian(page, pixels, lift) {
  const box = await page.locator('#canvas').boundingBox();
  const scale = pixels.width / box.width;
  const at = async (x, y, z) => {
    const [px, py] = await page.evaluate(([x, y, z]) => window.plateSculpt.project(x, y, z), [x, y, z]);
    return yellowness(pixels.at(px * scale, py * scale));
  };
  const centre = await at(0, 0, lift);
  let edge = -1;
  for (let y = -0.48; y <= -0.4; y += 0.01) edge = Math.max(edge, await at(0, y, 0));
  return { centre, edge };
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
      // The stress view: the clamped triangle's largest bending moment is at
      // its edges' middles, so by the bottom edge the colour map is near its
      // top (viridis's yellow) and at the centre it is not; the colours by
      // displacement are the other way round.
      await afterFrame(page, () => page.getByLabel('Colour by bending stress').check());
      assert.equal(await page.getByLabel('Difference from the exact plate').isChecked(), false, 'one colour map at a time');
      const stressed = await alongBottomMedian(page, await canvasPixels(page), r.max);
      await afterFrame(page, async () => {
        await page.getByLabel('Colour by bending stress').uncheck();
        await page.getByLabel('Colour by displacement').check();
      });
      const displaced = await alongBottomMedian(page, await canvasPixels(page), r.max);
      console.log(`  ${backend.name}: yellowness (R − B)/(R + G + B) at the centre and by the edge: stress ${stressed.centre.toFixed(2)}, ${stressed.edge.toFixed(2)}; displacement ${displaced.centre.toFixed(2)}, ${displaced.edge.toFixed(2)}`);
      assert.ok(stressed.edge > stressed.centre + 0.2, `the stress view is yellowest by the edge: ${JSON.stringify(stressed)}`);
      assert.ok(displaced.centre > displaced.edge + 0.2, `the displacement's colours peak at the centre: ${JSON.stringify(displaced)}`);
      await afterFrame(page, async () => {
        await page.getByLabel('Colour by displacement').uncheck();
        await page.getByLabel('Colour by bending stress').check();
      });
      const again = await alongBottomMedian(page, await canvasPixels(page), r.max);
      assert.ok(again.edge > again.centre + 0.2, `and back to the stress: ${JSON.stringify(again)}`);
      const rs = await readouts(page);
      assert.ok(rs.stress > 0, `stress ${rs.stress}`);
      assert.match(await page.locator('#legend').textContent(), /σ max = [0-9.]+ \(6 \|M\| \/ h²\)/);
      await page.waitForFunction(() => /views=[a-z,]*stress/.test(location.hash));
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

      // The handle dragged on the 65k-vertex plate: each pointer move's
      // handlers (capture at the window to the end of the canvas's own), and
      // every main-thread task over 50 ms meanwhile. Printed, not asserted.
      await page.evaluate(() => {
        window.longTasks = [];
        window.pullMs = [];
        let started = 0;
        window.addEventListener('pointermove', () => { started = performance.now(); }, { capture: true });
        document.getElementById('canvas').addEventListener('pointermove', () => {
          queueMicrotask(() => window.pullMs.push(performance.now() - started));
        });
      });
      // The formulas panel back as it was (it may cover the view), and at
      // q = 1: at 100 the 5 × 5 square rises 86, far off the screen.
      await formulas.click();
      await setInput(page, 'Force q', 1);
      const centre = await page.evaluate(() => {
        const r = window.plateSculptView.readouts();
        return [r.centre[0], r.centre[1], r.centre[2] + r.max];
      });
      const [hx, hy] = await page.evaluate((p) => window.plateSculpt.project(...p), centre);
      // (The click on the formulas scrolled the page.)
      await page.locator('#canvas').scrollIntoViewIfNeeded();
      const box = await page.locator('#canvas').boundingBox();
      await page.mouse.move(box.x + hx + 2, box.y + hy - 1);
      await page.mouse.down();
      for (let k = 1; k <= 6; k++) await page.mouse.move(box.x + hx + 2, box.y + hy - 1 - 6 * k);
      await page.mouse.up();
      await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
      const pulls = (await page.evaluate(() => window.pullMs)).sort((a, b) => a - b);
      const dragLongest = Math.max(0, ...(await page.evaluate(() => window.longTasks)));
      assert.ok(pulls.length >= 6, `the drag's moves were handled: ${pulls.length}`);
      console.log(`  ${backend.name}: handle drag on the 65k-vertex plate: ${pulls.length} pointer moves, main-thread time per move median ${pulls[pulls.length >> 1].toFixed(1)} ms, most ${pulls.at(-1).toFixed(1)} ms; longest task meanwhile ${dragLongest.toFixed(0)} ms (over 50 ms only)`);

      // The load brushed over the 65k-vertex plate: each dab's main-thread
      // time, the stroke updates' worker jobs, and every main-thread task
      // over 50 ms until the last update is drawn. Printed, not asserted.
      await page.evaluate(() => { window.longTasks = []; });
      await page.getByLabel('Tool', { exact: true }).selectOption('load');
      const dabsBefore = (await page.evaluate(() => window.plateSculptView.paintTimes)).length;
      const onPlane = (x, y) => page.evaluate(([x, y]) => window.plateSculpt.project(x, y, 0), [x, y]);
      const path = [];
      for (let k = 0; k <= 8; k++) path.push(await onPlane(-1 + k / 4, 0.3 * Math.sin(k)));
      await page.mouse.move(box.x + path[0][0], box.y + path[0][1]);
      await page.mouse.down();
      for (const [x, y] of path.slice(1)) await page.mouse.move(box.x + x, box.y + y, { steps: 2 });
      await page.mouse.up();
      await solved(page, 120_000);
      const dabMs = (await page.evaluate(() => window.plateSculptView.paintTimes)).slice(dabsBefore).sort((a, b) => a - b);
      const paintLongest = Math.max(0, ...(await page.evaluate(() => window.longTasks)));
      const job = await page.evaluate(() => window.plateSculptView.readouts().exactSeconds);
      assert.ok(dabMs.length >= 3, `the stroke laid ${dabMs.length} dabs`);
      console.log(`  ${backend.name}: load brushed on the 65k-vertex plate: ${dabMs.length} dabs, main-thread time per dab median ${dabMs[dabMs.length >> 1].toFixed(1)} ms, most ${dabMs.at(-1).toFixed(1)} ms; the last stroke update's worker job ${(1000 * job).toFixed(0)} ms; longest task meanwhile ${paintLongest.toFixed(0)} ms (over 50 ms only)`);
      await page.getByLabel('Tool', { exact: true }).selectOption('points');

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

    it('Figure 3 as the large-deflection plate: w/h, the validity note, a solve that leaves the page live, the simply supported edge', async () => {
      const page = await suite.open('index.html#preset=fig3', { modules: [backend.wasm, SOLVER] });
      const texts = () => page.$$eval('[data-readout]', (nodes) => Object.fromEntries(nodes.map((n) => [n.dataset.readout, n.textContent])));
      const h = Number(await page.locator('#h').inputValue());
      let r = await readouts(page);
      // The paper's formula on Figure 3: tens of thicknesses, and the page says so.
      assert.ok(Math.abs(r['w-over-h'] - r.max / h) < 1e-3 * r['w-over-h'], `w/h ${r['w-over-h']} against max ${r.max} over h ${h}`);
      assert.ok(r['w-over-h'] > 10, `w/h ${r['w-over-h']}`);
      const note = (await texts()).validity;
      assert.match(note, /beyond small-deflection theory/);
      assert.match(note, /an estimate/, 'before any solve the note estimates from the disk');
      assert.equal(await page.locator('#validity').isVisible(), true);
      const paper = await canvasPixels(page);
      const paperMax = r.max;

      // The large-deflection plate, solved in the worker (a coarser solve
      // mesh than the page's default: the suite's time) while the page answers.
      await page.evaluate(() => window.plateSculptView.setSolveVertices(4000));
      await page.getByLabel('Model', { exact: true }).selectOption('large');
      await page.waitForFunction(() => document.querySelector('.viewport').dataset.solving === '1');
      const formulas = page.getByLabel('Formulas');
      const before = await formulas.isChecked();
      await formulas.click();
      assert.equal(await formulas.isChecked(), !before, 'a click is answered during the solve');
      await page.waitForFunction(
        () => !document.querySelector('.viewport').dataset.solving && document.querySelector('[data-readout=large]').textContent !== '',
        null,
        { timeout: 180_000 },
      );
      r = await readouts(page);
      assert.ok(r.large > 0 && r.large < paperMax / 3, `the large plate rises ${r.large}, the paper's ${paperMax}`);
      assert.ok(Math.abs(r.max / r.large - 1) < 0.02, `the large plate is shown: max ${r.max}, large ${r.large}`);
      assert.ok(Math.abs(r['w-over-h'] - r.max / h) < 1e-3 * r['w-over-h'], `w/h ${r['w-over-h']}`);
      assert.equal((await texts()).validity, '', 'the large-deflection model is within its theory');
      await afterFrame(page, () => page.evaluate(() => window.plateSculptView.requestRender()));
      assert.ok(changedFraction(paper, await canvasPixels(page)) > 0.01, 'the lower surface is drawn');
      await page.waitForFunction(() => location.hash.includes('model=large'));

      // Back to the paper's formula: the note now uses the solved large plate.
      await page.getByLabel('Model', { exact: true }).selectOption('paper');
      await page.waitForFunction(() => /solved/.test(document.querySelector('[data-readout=validity]').textContent));
      const ratio = Number((await texts()).validity.match(/overstates it ([\d.]+)×/)[1]);
      assert.ok(Math.abs(ratio - paperMax / r.large) < 0.01 * ratio, `the note's ratio ${ratio}, paper over large ${paperMax / r.large}`);

      // A simply supported edge: the paper's centre m (5 + μ)/(1 + μ) against m when clamped.
      const mu = Number(await page.locator('#nu').inputValue());
      await page.getByLabel('Edge', { exact: true }).selectOption('simply-supported');
      await page.waitForFunction(() => location.hash.includes('edge=simply-supported'));
      const supported = await readouts(page);
      const expected = (5 + mu) / (1 + mu);
      assert.ok(Math.abs(supported.max / paperMax / expected - 1) < 1e-4, `simply supported over clamped ${supported.max / paperMax}, expected ${expected}`);

      // The simply supported large plate, coloured by its own bending
      // stress, with its membrane force: the stretching's share.
      await page.getByLabel('Colour by bending stress').check();
      await page.getByLabel('Model', { exact: true }).selectOption('large');
      const solvedLarge = () => page.waitForFunction(
        () => !document.querySelector('.viewport').dataset.solving && document.querySelector('[data-readout=large]').textContent !== '',
        null,
        { timeout: 180_000 },
      );
      await solvedLarge();
      const ss = await readouts(page);
      assert.ok(ss.large > r.large, `the simply supported large plate ${ss.large} rises above the clamped one ${r.large}`);
      assert.ok(ss.stress > 0 && ss.membrane > 0, `stress ${ss.stress}, membrane force ${ss.membrane}`);
      assert.match(await page.locator('#legend').textContent(), /σ max = /);
      assert.equal(await page.locator('#updating').isVisible(), false);
      // A new load: the last answer stays drawn, scaled to it and labelled
      // "updating", until the new solve lands.
      const q = Number(await page.locator('#q-value').inputValue());
      // What the page shows on the first change after the new load, seen
      // from a listener (after the page's own): the solve now lands in
      // about a second, sooner than a poll could be sure to look.
      await page.evaluate(() => {
        window.seenUpdating = null;
        window.plateSculptView.addEventListener('change', () => {
          const r = window.plateSculptView.readouts();
          if (r.updating && !window.seenUpdating) {
            window.seenUpdating = {
              max: r.max,
              label: !document.getElementById('updating').hidden,
              status: document.getElementById('status').textContent,
            };
          }
        });
      });
      // The slider, as a hand moves it.
      await page.locator('#q').fill(String(q / 2));
      const seen = await (await page.waitForFunction(() => window.seenUpdating)).jsonValue();
      assert.equal(seen.label, true, 'the label says the surface is updating');
      assert.match(seen.status, /^Updating/);
      assert.ok(Math.abs(seen.max / ss.max - 0.5) < 0.01, `scaled with the load: ${seen.max} against ${ss.max}`);
      await solvedLarge();
      await page.waitForFunction(() => document.getElementById('updating').hidden);
      const half = await readouts(page);
      // Stiffer as it stretches: half the load moves it more than half as far.
      assert.ok(half.large > 0.55 * ss.large && half.large < ss.large, `half the load: ${half.large} against ${ss.large}`);
      console.log(`  ${backend.name}: simply supported large plate ${ss.large} (σ max ${ss.stress}, N max ${ss.membrane}); at half the load ${half.large}`);
    });

    it('the load brush paints pressure the exact plate answers: the load readout is q (π + n a π r²/3), Alt takes it away, Reset load goes back', async () => {
      // The unit disk, exact, with the brush.
      const circle = Array.from({ length: 64 }, (_, k) => {
        const t = 2 * Math.PI * k / 64;
        return `${Math.cos(t).toFixed(6)},${Math.sin(t).toFixed(6)}`;
      }).join(';');
      const page = await suite.open(`index.html#surface=plane&res=96&pts=${circle}&closed=1&model=exact&tool=load&brush=0.3`, { modules: [backend.wasm, SOLVER] });
      const view = () => page.evaluate(() => {
        const v = window.plateSculptView;
        const r = v.readouts();
        return { exact: r.exact, load: r.load, solving: r.solving, dabs: v.loadDabs, seconds: r.exactSeconds };
      });
      const settled = async () => {
        await page.waitForFunction(() => {
          const r = window.plateSculptView.readouts();
          return r.exact !== null && !r.solving && !document.querySelector('[data-solving]');
        }, null, { timeout: 120_000 });
        return view();
      };
      const uniform = await settled();
      assert.ok(Math.abs(uniform.load / (100 * Math.PI) - 1) < 3e-3, `uniform total load ${uniform.load} against 100 π`);
      assert.equal(uniform.dabs, 0);
      const box = await page.locator('#canvas').boundingBox();
      const px = (x, y) => page.evaluate(([x, y]) => window.plateSculpt.project(x, y, 0), [x, y]);
      const brush = async (points, alt = false) => {
        if (alt) await page.keyboard.down('Alt');
        await page.mouse.move(box.x + points[0][0], box.y + points[0][1]);
        await page.mouse.down();
        for (const [x, y] of points.slice(1)) await page.mouse.move(box.x + x, box.y + y, { steps: 2 });
        await page.mouse.up();
        if (alt) await page.keyboard.up('Alt');
      };
      // A stroke round O at 0.3, well inside the disk (dabs of radius 0.3 reach 0.6).
      const stroke = [];
      for (let k = 0; k <= 12; k++) stroke.push(await px(0.3 * Math.cos(Math.PI * k / 6), 0.3 * Math.sin(Math.PI * k / 6)));
      await brush(stroke);
      const painted = await settled();
      assert.ok(painted.dabs >= 5, `the stroke laid ${painted.dabs} dabs`);
      // Each dab inside adds 0.25 q over π r² / 3.
      const expected = 100 * (Math.PI + painted.dabs * 0.25 * Math.PI * 0.09 / 3);
      assert.ok(Math.abs(painted.load / expected - 1) < 5e-3, `painted total load ${painted.load} against ${expected}`);
      assert.ok(painted.exact > uniform.exact * 1.05, `the exact plate rose from ${uniform.exact} to ${painted.exact}`);
      assert.match(await page.locator('[data-readout="load"]').textContent(), /^\d/);
      await page.waitForFunction(() => location.hash.includes('load='));
      const times = await page.evaluate(() => window.plateSculptView.paintTimes);
      const sorted = [...times].sort((a, b) => a - b);
      console.log(`# ${backend.name}: brush dab main-thread time, median ${sorted[sorted.length >> 1].toFixed(1)} ms, max ${sorted.at(-1).toFixed(1)} ms over ${times.length} dabs; the worker's job ${(1000 * uniform.seconds).toFixed(0)} ms first, ${(1000 * painted.seconds).toFixed(0)} ms for the last stroke update`);
      // Alt takes pressure away where it brushes.
      await brush([await px(0, 0), await px(0.05, 0), await px(0.1, 0)], true);
      const lighter = await settled();
      assert.ok(lighter.dabs > painted.dabs && lighter.load < painted.load, `Alt: ${lighter.load} after ${painted.load}`);
      // Reset load: the uniform plate again, to the digit.
      await page.getByRole('button', { name: 'Reset load' }).click();
      const back = await settled();
      assert.equal(back.dabs, 0);
      assert.ok(Math.abs(back.exact / uniform.exact - 1) < 1e-9, `${back.exact} vs ${uniform.exact}`);
      // Under the paper's model the brush says why not, and nothing changes.
      await page.getByLabel('Model', { exact: true }).selectOption('paper');
      await brush([await px(0, 0), await px(0.1, 0)]);
      assert.match(await page.locator('#alert').textContent(), /choose the exact or the large-deflection model/);
      assert.equal(await page.evaluate(() => window.plateSculptView.loadDabs), 0);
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
