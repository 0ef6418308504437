// The demo in the other engines a visitor may use: Debian's Firefox ESR and
// WebKitGTK (see driver.mjs), both on the WebGL2 module (neither offers
// WebGPU here). Real pointer input, real keys, real pixels and readouts: the
// page draws, a clicked region bulges by m, the handle pulls it to the
// pointer's height, the lasso and circle close the regions drawn (with the
// mouse, and with touch and pen where the engine can send them), the exact
// plate solves in the worker, the load brush paints pressure it answers, and
// the two-element page runs. The Chromium
// suites (tests/browser/*.test.mjs) hold the rest; this one finds what the
// other engines do differently.
import { describe, it as nodeIt, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { serve } from '../harness.mjs';
import { chosenEngines, launchEngine, unanswered } from './driver.mjs';

/**
 * How long one try of a test may take: a test takes 2–11 s, 30 s at most
 * beside the other suites' load (a fresh clone's run, WebKit: 2.7–11.1 s).
 * A hang waits this long before the retry, so it is not longer.
 */
const TRY_MS = 60_000;

/**
 * A test tried again, once, when a try gets no answer in TRY_MS: WebKit's
 * WebDriver left one call unanswered under load once or twice a run (a
 * different test each time, and each time the call was "new session": a
 * MiniBrowser starting, then one a test). Since driver.mjs starts one
 * MiniBrowser per suite, no run has hung (5 runs, 3 of them beside two
 * busy cores). The retry stays for a hang that comes back: it says so in
 * the log, with the WebDriver calls still unanswered (driver.mjs
 * `unanswered`), on a new session; a second hang, or any other failure,
 * fails the test.
 */
const it = (name, fn) => nodeIt(name, { timeout: 2 * TRY_MS + 30_000 }, async (t) => {
  for (let attempt = 1; ; attempt++) {
    let timer;
    const hung = new Promise((_, reject) => {
      timer = setTimeout(() => reject(Object.assign(new Error(`no answer in ${TRY_MS / 1000} s`), { hung: true })), TRY_MS);
    });
    const run = fn(t);
    // A hung try that fails later must not surface as an unhandled rejection.
    run.catch(() => {});
    try {
      return await Promise.race([run, hung]);
    } catch (error) {
      if (attempt >= 2 || !error.hung) throw error;
      const waiting = unanswered();
      console.log(`  ${name}: tried again after a WebDriver call gave no answer in ${TRY_MS / 1000} s (unanswered: ${waiting.length ? waiting.join('; ') : 'none'})`);
    } finally {
      clearTimeout(timer);
    }
  }
});

const BACKGROUND = [231, 235, 240];
// A triangle in the middle of the default view of the plane, as canvas fractions (as page.test.mjs).
const TRIANGLE = [[0.4, 0.65], [0.62, 0.65], [0.5, 0.35]];
const INSIDE = [0.507, 0.55];

/** Largest per-channel difference of two pixels. */
const unlike = (p, q) => Math.max(...p.map((v, i) => Math.abs(v - q[i])));

/** The readout texts by `data-readout` key. */
const texts = (page) => page.evaluate(() => Object.fromEntries(
  [...document.querySelectorAll('[data-readout]')].map((n) => [n.dataset.readout, n.textContent]),
));

/** The readouts as numbers. */
const numbers = async (page) => Object.fromEntries(Object.entries(await texts(page)).map(([k, v]) => [k, Number(v)]));

/** Runs `action`, then waits for a new frame of the demo's canvas. */
async function afterFrame(page, action) {
  const before = await page.evaluate(() => Number(document.getElementById('canvas').dataset.frames));
  await action();
  await page.waitFor((n) => Number(document.getElementById('canvas').dataset.frames) > n, before, 15_000);
}

/** The canvas point (fx, fy), as fractions of its size, in page pixels. */
async function onCanvas(page, fx, fy) {
  const box = await page.box('#canvas');
  return [box.x + fx * box.width, box.y + fy * box.height];
}

/** The plane's point (x, y, z) in page pixels. */
async function project(page, x, y, z = 0) {
  const box = await page.box('#canvas');
  const [px, py] = await page.evaluate(([x, y, z]) => window.plateSculpt.project(x, y, z), [x, y, z]);
  return [box.x + px, box.y + py];
}

/** Clicks the triangle's corners on the canvas and closes it with Enter. */
async function closeTriangle(page) {
  for (const [fx, fy] of TRIANGLE) await page.click(...(await onCanvas(page, fx, fy)));
  await afterFrame(page, () => page.press('Enter'));
}

/** Chooses `value` in the select labelled by the element `id`, as a visitor's choice fires it. */
const choose = (page, id, value) => page.evaluate(([id, value]) => {
  const select = document.getElementById(id);
  select.value = value;
  select.dispatchEvent(new Event('change', { bubbles: true }));
}, [id, value]);

for (const name of chosenEngines()) {
  describe(`${name} (WebGL2)`, () => {
    let engine;
    let server;
    let opened = [];
    const open = async (file = 'index.html', ready = () => !!document.querySelector('#canvas[data-frames]')) => {
      const page = await engine.open(`${server.url}${file}`);
      opened.push(page);
      await page.waitFor(ready, null, 60_000);
      return page;
    };
    before(async () => {
      server = await serve();
      engine = await launchEngine(name);
    });
    after(async () => {
      await engine?.close();
      await server?.close();
    });
    afterEach(async () => {
      const pages = opened;
      opened = [];
      for (const page of pages) {
        const problems = await page.problems();
        await page.close();
        assert.deepEqual(problems, [], 'no errors in the page');
      }
    });

    it('opens the demo on WebGL2 and draws the plane, with the readouts of the default plate', async () => {
      const page = await open();
      assert.equal(await page.evaluate(() => document.querySelector('[data-backend]').dataset.backend), 'webgl2');
      const shot = await page.pixels('#canvas');
      // (40, 40), not a corner: WebKit's screenshot shows the canvas's rounded corners black.
      assert.ok(unlike(shot.at(40, 40), BACKGROUND) <= 2, `background ${shot.at(40, 40)}`);
      const centre = shot.at(shot.width / 2, shot.height / 2);
      assert.ok(unlike(centre, BACKGROUND) > 30, `the plane is drawn at the centre: ${centre}`);
      const t = await texts(page);
      assert.equal(t.D, '0.915751');
      assert.equal(t.m, '1.70625');
      assert.equal(t.region, '0');
    });

    it('a clicked triangle closed with Enter bulges by m = 1.70625', async () => {
      const page = await open();
      const before = await page.pixels('#canvas');
      await closeTriangle(page);
      const r = await numbers(page);
      assert.equal(r.m, 1.70625);
      assert.ok(r.region > 100, `the region has ${r.region} vertices`);
      assert.ok(r.max > 0.9 * r.m && r.max <= r.m, `largest displacement ${r.max}`);
      assert.match(await page.evaluate(() => document.getElementById('status').textContent), /Region closed/);
      const after = await page.pixels('#canvas');
      const [x, y] = [INSIDE[0] * after.width, INSIDE[1] * after.height];
      assert.ok(unlike(before.at(x, y), after.at(x, y)) > 20, `the region is drawn changed: ${before.at(x, y)} → ${after.at(x, y)}`);
    });

    it('dragging the handle pulls the largest displacement to the pointer; the q slider follows', async () => {
      const page = await open();
      await closeTriangle(page);
      const view = () => page.evaluate(() => {
        const r = window.plateSculptView.readouts();
        return { centre: r.centre, m: r.m, max: r.max, q: window.plateSculptView.plate().q };
      });
      const start = await view();
      const [hx, hy] = await project(page, start.centre[0], start.centre[1], start.centre[2] + start.m);
      await page.stroke([[hx + 3, hy - 2], [hx + 3, hy - 15], [hx + 3, hy - 30], [hx + 3, hy - 42]]);
      // The height whose image is 42 pixels above the handle, by bisection on the projection.
      let [lo, hi] = [start.m, start.m * 10];
      for (let k = 0; k < 40; k++) {
        const mid = (lo + hi) / 2;
        const [, y] = await project(page, start.centre[0], start.centre[1], start.centre[2] + mid);
        if (y > hy - 42) lo = mid; else hi = mid;
      }
      const end = await view();
      assert.ok(Math.abs(end.max / lo - 1) < 0.01, `the largest displacement ${end.max} is the pointer's height ${lo}`);
      assert.ok(Math.abs(end.q / start.q - end.max / start.max) < 1e-3 * (end.q / start.q), `q follows: ${start.q} → ${end.q}`);
      const slider = Number(await page.evaluate(() => document.getElementById('q').value));
      assert.ok(Math.abs(slider - end.q) <= 1, `the force slider moved to ${slider}`);
    });

    it('a pen pulls the handle at twice the pressure the page sees (at 1 where the engine reports none)', async (t) => {
      const page = await open();
      if (!page.strokeKinds.includes('pen')) {
        t.skip(`${name} sends no pen input here (WebKit's driver does)`);
        return;
      }
      await closeTriangle(page);
      const start = await page.evaluate(() => {
        const r = window.plateSculptView.readouts();
        return { centre: r.centre, m: r.m };
      });
      const [hx, hy] = await project(page, start.centre[0], start.centre[1], start.centre[2] + start.m);
      // The height whose image is `pixels` above the handle, by bisection on the projection.
      const height = async (pixels) => {
        let [lo, hi] = [start.m, start.m * 10];
        for (let k = 0; k < 40; k++) {
          const mid = (lo + hi) / 2;
          const [, y] = await project(page, start.centre[0], start.centre[1], start.centre[2] + mid);
          if (y > hy - pixels) lo = mid; else hi = mid;
        }
        return lo;
      };
      await page.evaluate(() => {
        window.penPressures = [];
        document.getElementById('canvas').addEventListener('pointermove', (e) => window.penPressures.push(e.pressure));
      });
      await page.stroke([[hx + 3, hy - 2], [hx + 3, hy - 20], [hx + 3, hy - 42], [hx + 3, hy - 62]], 'pen', { pressure: 0.25 });
      const pressures = await page.evaluate(() => window.penPressures);
      assert.ok(pressures.length > 0 && new Set(pressures).size === 1, `one pressure throughout: ${pressures}`);
      // WebKitGTK reports a pen's pressure as 0 (no pressure sensing): the pull then follows the pen.
      const rate = pressures[0] > 0 ? 2 * pressures[0] : 1;
      const expected = await height(2 + rate * 60);
      const max = await page.evaluate(() => window.plateSculptView.readouts().max);
      console.log(`  ${name}: pen pressure seen ${pressures[0]} (sent 0.25), pull rate ${rate}`);
      assert.ok(Math.abs(max / expected - 1) < 0.02, `the largest displacement ${max} is at the pulled height ${expected}`);
    });

    it('the lasso closes a region of the area drawn, the circle the radius asked; a stroke that crosses itself is refused', async () => {
      const page = await open();
      // 120 quads a side on the 6-wide plane: 400 vertices per unit area.
      await page.evaluate(() => window.plateSculptView.setSurface('plane', 120));
      const region = () => page.evaluate(() => window.plateSculptView.readouts().region);
      const path = async (f, n) => {
        const out = [];
        for (let k = 0; k <= n; k++) out.push(await project(page, ...f((2 * Math.PI * k) / n)));
        return out;
      };
      await choose(page, 'tool', 'lasso');
      await page.stroke(await path((t) => [Math.cos(t), Math.sin(t)], 24));
      const lassoed = await region();
      assert.ok(Math.abs(lassoed / (Math.PI * 400) - 1) < 0.05, `a lasso round the unit circle holds ${lassoed} vertices, against ${(Math.PI * 400).toFixed(0)}`);
      await choose(page, 'tool', 'circle');
      const [c, e] = [await project(page, 0.5, 0.5), await project(page, 1.3, 0.5)];
      await page.stroke([c, [(c[0] + e[0]) / 2, (c[1] + e[1]) / 2], e]);
      const circled = await region();
      assert.ok(Math.abs(circled / (Math.PI * 0.64 * 400) - 1) < 0.05, `a circle of radius 0.8 holds ${circled} vertices, against ${(Math.PI * 0.64 * 400).toFixed(0)}`);
      await choose(page, 'tool', 'lasso');
      await page.stroke(await path((t) => [1.5 * Math.sin(t), 0.8 * Math.sin(2 * t)], 32));
      assert.match(await page.evaluate(() => document.getElementById('alert').textContent), /crosses itself/);
      assert.equal(await region(), circled, 'the region before the stroke stays');
    });

    it('a lasso drawn with touch or a pen, as the engine can send them, closes the same region as the mouse', async () => {
      const page = await open();
      await page.evaluate(() => {
        window.plateSculptView.setSurface('plane', 120);
        window.pointerTypes = [];
        document.getElementById('canvas').addEventListener('pointerdown', (e) => window.pointerTypes.push(e.pointerType));
      });
      await choose(page, 'tool', 'lasso');
      const ring = [];
      for (let k = 0; k <= 24; k++) ring.push(await project(page, Math.cos((2 * Math.PI * k) / 24), Math.sin((2 * Math.PI * k) / 24)));
      const kinds = page.strokeKinds.filter((k) => k !== 'mouse');
      assert.ok(kinds.length > 0, `${name} sends touch or pen input`);
      for (const kind of kinds) {
        await page.stroke(ring, kind);
        const region = await page.evaluate(() => window.plateSculptView.readouts().region);
        assert.ok(Math.abs(region / (Math.PI * 400) - 1) < 0.05, `${kind}: a lasso round the unit circle holds ${region} vertices`);
      }
      assert.deepEqual([...new Set(await page.evaluate(() => window.pointerTypes))].sort(), [...kinds].sort(), 'the page saw the pointer kinds sent');
      console.log(`  ${name}: lasso strokes from ${kinds.join(' and ')} input`);
    });

    it('the exact plate solves in the worker: 0.1648 on the equilateral triangle, ratio 10.35', async () => {
      // From a link, not clicks: WebDriver moves the pointer to whole pixels,
      // and the triangle's w grows as its size to the fourth.
      const pts = [[0, 1], [-Math.sqrt(3) / 2, -0.5], [Math.sqrt(3) / 2, -0.5]].map((p) => p.map((v) => v.toFixed(6)).join(',')).join(';');
      const page = await open(`index.html#surface=plane&pts=${pts}&closed=1&model=exact`);
      await page.waitFor(() => !document.querySelector('.viewport').dataset.solving && document.querySelector('[data-readout=exact]').textContent !== '', null, 120_000);
      const r = await numbers(page);
      assert.ok(Math.abs(r.exact / 0.164781 - 1) < 0.005, `exact max ${r.exact}`);
      assert.ok(Math.abs(r.ratio / 10.35 - 1) < 0.01, `ratio ${r.ratio}`);
      assert.ok(Math.abs(r.max / r.exact - 1) < 0.02, `the exact surface is shown: max ${r.max}`);
    });

    it('the load brush paints pressure the worker answers: the load readout rises by n × 0.25 q π r² / 3', async () => {
      const circle = Array.from({ length: 64 }, (_, k) => {
        const t = (2 * Math.PI * k) / 64;
        return `${Math.cos(t).toFixed(6)},${Math.sin(t).toFixed(6)}`;
      }).join(';');
      const page = await open(`index.html#surface=plane&res=96&pts=${circle}&closed=1&model=exact&tool=load&brush=0.3`);
      const settled = async () => {
        await page.waitFor(() => {
          const r = window.plateSculptView.readouts();
          return r.exact !== null && !r.solving && !document.querySelector('.viewport').dataset.solving;
        }, null, 120_000);
        return page.evaluate(() => {
          const r = window.plateSculptView.readouts();
          return { exact: r.exact, load: r.load, dabs: window.plateSculptView.loadDabs };
        });
      };
      const uniform = await settled();
      assert.ok(Math.abs(uniform.load / (100 * Math.PI) - 1) < 3e-3, `uniform total load ${uniform.load}`);
      const ring = [];
      for (let k = 0; k <= 12; k++) ring.push(await project(page, 0.3 * Math.cos((Math.PI * k) / 6), 0.3 * Math.sin((Math.PI * k) / 6)));
      await page.stroke(ring);
      const painted = await settled();
      assert.ok(painted.dabs >= 3, `the stroke laid ${painted.dabs} dabs`);
      const expected = 100 * (Math.PI + painted.dabs * 0.25 * Math.PI * 0.09 / 3);
      assert.ok(Math.abs(painted.load / expected - 1) < 5e-3, `painted total load ${painted.load} against ${expected}`);
      assert.ok(painted.exact > uniform.exact * 1.05, `the exact plate rose from ${uniform.exact} to ${painted.exact}`);
      const times = await page.evaluate(() => window.plateSculptView.paintTimes);
      const sorted = [...times].sort((a, b) => a - b);
      console.log(`  ${name}: brush dab main-thread time, median ${sorted[sorted.length >> 1].toFixed(1)} ms, max ${sorted.at(-1).toFixed(1)} ms over ${times.length} dabs`);
    });

    it('embed.html draws both elements and each runs its own slider', async () => {
      const page = await open('embed.html', () => ['first', 'second'].every((id) => !!document.getElementById(id)?.shadowRoot?.querySelector('canvas[data-frames]')));
      for (const id of ['first', 'second']) {
        assert.equal(await page.evaluate((i) => document.getElementById(i).dataset.backend, id), 'webgl2');
        const shot = await page.pixels(`#${id}`);
        const centre = shot.at(shot.width / 2, shot.height / 2);
        assert.ok(unlike(centre, shot.at(2, 2)) > 20 || unlike(centre, BACKGROUND) > 30, `#${id} drew a surface: ${centre}`);
      }
      const m = () => page.evaluate(() => document.getElementById('first').shadowRoot.querySelector('output.m').textContent);
      assert.equal(await m(), '1.1375');
      await page.evaluate(() => {
        const slider = document.getElementById('first').shadowRoot.querySelector('input[type=range]');
        slider.value = '-120';
        slider.dispatchEvent(new Event('input'));
      });
      await page.waitFor(() => document.getElementById('first').shadowRoot.querySelector('output.m').textContent === '-0.6825');
      assert.equal(await page.evaluate(() => document.getElementById('second').view.readouts().m), 1.70625, 'the second keeps its own plate');
    });
  });
}
