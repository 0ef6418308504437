// What a docs author expects of <plate-sculpt>, on WebGPU and on WebGL2
// (the conventions of <model-viewer> and Observable): a poster until the
// first frame, `alt` as the canvas's text alternative, the events `load`,
// `error` with `detail.type`, `input` and `change` (bubbling), a `value`
// that Observable's viewof can follow, `toBlob()` with real pixels,
// `::part()` hooks; and which module the loader picks, with the WebGPU-only
// module refusing WebGL2 in words.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { PNG } from 'pngjs';
import { BACKENDS, WEBGL2, WEBGPU, WWW, pageSuite, serve } from './harness.mjs';

const ROOT = process.env.PLATE_SCULPT_DIST ?? WWW;
const ALT = 'Figure 3: a triangle on a flat sheet, bulging';

const PAGES = {
  'element.html': `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>The element</title>
<link rel="icon" href="favicon.svg" type="image/svg+xml">
<link rel="stylesheet" href="element.css">
<script type="module" src="plate-sculpt.js"></script>
</head><body>
<plate-sculpt id="fig" preset="fig3" poster="poster.svg" alt="${ALT}" height="300"></plate-sculpt>
<div class="spacer"></div>
<plate-sculpt id="far" preset="fig5c" controls="none" height="200"></plate-sculpt>
</body></html>`,
  // The host page styles the element's controls through ::part().
  'element.css': `plate-sculpt::part(button) { background-color: rgb(12, 34, 56); color: white; }
plate-sculpt::part(slider) { accent-color: rgb(200, 10, 10); }
plate-sculpt::part(readout) { font-weight: 700; }
.spacer { height: 5000px; }`,
  'webgl2.html': `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>WebGL2 asked for</title>
<link rel="icon" href="favicon.svg" type="image/svg+xml">
<script type="module" src="plate-sculpt.js"></script>
</head><body><plate-sculpt id="fig" preset="fig3" webgl2></plate-sculpt></body></html>`,
  'blank.html': '<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Blank</title><link rel="icon" href="favicon.svg" type="image/svg+xml"></head><body></body></html>',
  'poster.svg': '<svg xmlns="http://www.w3.org/2000/svg" width="320" height="180"><rect width="320" height="180" fill="#c4541a"/></svg>',
};

/** Records the element events in `window.events` (capture on document) and which bubbled to it. */
function recordEvents() {
  window.events = [];
  for (const type of ['ready', 'load', 'error', 'input', 'change']) {
    document.addEventListener(type, (event) => {
      if (event.target?.localName !== 'plate-sculpt') return;
      window.events.push({ type, id: event.target.id, detail: event.detail ?? null });
    }, true);
    document.addEventListener(type, (event) => {
      if (event.target?.localName === 'plate-sculpt') window.events.push({ type: `${type} bubbled`, id: event.target.id });
    });
  }
}

const events = (page, type, id = 'fig') => page.evaluate(([t, i]) => window.events.filter((e) => e.type === t && e.id === i), [type, id]);
const clearEvents = (page) => page.evaluate(() => { window.events.length = 0; });
const shadow = (page, selector, id = 'fig') => page.locator(`#${id}`).locator(selector);
const loaded = (id = 'fig') => (i) => window.events?.some((e) => e.type === 'load' && e.id === i);

/** Decoded PNG bytes: the share of pixels unlike the top-left one. */
function drawnShare(png) {
  const [r, g, b] = png.data;
  let other = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (Math.abs(png.data[i] - r) + Math.abs(png.data[i + 1] - g) + Math.abs(png.data[i + 2] - b) > 30) other++;
  }
  return other / (png.width * png.height);
}

for (const backend of BACKENDS) {
  describe(`the element for docs authors on ${backend.name}`, () => {
    const suite = pageSuite(backend, ROOT, PAGES);

    /** element.html with its events recorded, once #fig has drawn its first frame. */
    async function open(setup) {
      const page = await suite.open('element.html', {
        setup: async (p) => {
          await p.addInitScript(recordEvents);
          await setup?.(p);
        },
        ready: () => window.events?.some((e) => e.type === 'load' && e.id === 'fig'),
      });
      return page;
    }

    it('shows the poster until the first frame, uses alt as the text alternative, fires ready and load once', async () => {
      let release;
      const held = new Promise((resolve) => { release = resolve; });
      const page = await suite.open('element.html', {
        // The module waits until the poster has been seen.
        setup: async (p) => {
          await p.addInitScript(recordEvents);
          await p.route(/\.wasm$/, async (route) => { await held; await route.continue(); });
        },
        ready: () => {
          const poster = document.getElementById('fig')?.shadowRoot?.querySelector('.poster');
          return poster && !poster.hidden && poster.complete && poster.naturalWidth > 0;
        },
      });
      assert.equal(await shadow(page, '.poster').isVisible(), true, 'the poster is shown while the module loads');
      assert.equal(await shadow(page, 'canvas').getAttribute('data-frames'), null, 'nothing drawn yet');
      assert.equal(await shadow(page, 'canvas').getAttribute('aria-label'), ALT);
      release();
      await page.waitForFunction(loaded(), 'fig', { timeout: 30_000 });
      assert.equal(await shadow(page, '.poster').isVisible(), false, 'the first frame replaces the poster');
      assert.equal(await shadow(page, 'canvas').getAttribute('aria-label'), ALT, 'alt stays the text alternative');
      assert.match(await shadow(page, 'canvas').getAttribute('aria-description'), /^3D view of plane: a closed region/);
      await page.evaluate(() => new Promise((resolve) => setTimeout(resolve, 300)));
      assert.equal((await events(page, 'ready')).length, 1);
      assert.equal((await events(page, 'load')).length, 1);
      assert.equal((await events(page, 'error')).length, 0);
      assert.equal(await page.getAttribute('#fig', 'data-backend'), backend.name);
      // The element far below has not started.
      assert.equal(await page.evaluate(() => document.getElementById('far').view), null);
    });

    it('input while the slider or a drag changes the scene, change after an edit; both bubble; value follows', async () => {
      const page = await open();
      const value = await page.evaluate(() => document.getElementById('fig').value);
      assert.equal(value.m, 1.70625);
      assert.equal(Number(value.D.toPrecision(6)), 0.915751);
      assert.equal(value.plate.q, 100);
      assert.equal(value.closed, true);
      assert.match(value.state, /^preset=fig3&/);
      assert.equal(value.backend, backend.name);
      assert.equal(value.module, backend.module);
      // Observable's viewof: the value is read on every input event.
      await page.evaluate(() => {
        const element = document.getElementById('fig');
        window.viewof = [];
        element.addEventListener('input', () => window.viewof.push(element.value.m));
      });
      await clearEvents(page);
      await page.evaluate(() => {
        const slider = document.getElementById('fig').shadowRoot.querySelector('input[type=range]');
        for (const q of [50, 0, -100]) {
          slider.value = String(q);
          slider.dispatchEvent(new Event('input', { bubbles: true, composed: true }));
        }
        slider.dispatchEvent(new Event('change', { bubbles: true }));
      });
      assert.equal((await events(page, 'input')).length, 3, 'one input per slider step (the native one does not leak out too)');
      assert.equal((await events(page, 'input bubbled')).length, 3, 'input bubbles');
      assert.equal((await events(page, 'change')).length, 1, 'change when the slider is let go');
      assert.equal((await events(page, 'change bubbled')).length, 1, 'change bubbles');
      assert.deepEqual(await page.evaluate(() => window.viewof), [0.853125, 0, -1.70625]);
      // A camera drag is input, not change.
      await clearEvents(page);
      const box = await shadow(page, 'canvas').boundingBox();
      await page.mouse.move(box.x + box.width * 0.9, box.y + box.height * 0.5);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width * 0.7, box.y + box.height * 0.4, { steps: 4 });
      await page.mouse.up();
      assert.ok((await events(page, 'input')).length >= 1, 'the drag is input');
      assert.equal((await events(page, 'change')).length, 0, 'and no edit');
      const turned = await page.evaluate(() => document.getElementById('fig').value.state);
      assert.notEqual(turned.match(/cam=[^&]+/)?.[0], value.state.match(/cam=[^&]+/)?.[0], 'the value carries the camera');
      // The state goes into another element's `state` attribute and comes back as the same scene.
      const state = await page.evaluate(() => document.getElementById('fig').value.state);
      await page.evaluate((s) => {
        const copy = Object.assign(document.createElement('plate-sculpt'), { id: 'copy' });
        copy.setAttribute('state', s);
        copy.setAttribute('loading', 'eager');
        document.body.prepend(copy);
      }, state);
      await page.waitForFunction(loaded(), 'copy', { timeout: 30_000 });
      const [a, b] = await page.evaluate(() => ['fig', 'copy'].map((id) => document.getElementById(id).value));
      for (const key of ['m', 'D', 'points', 'closed']) assert.equal(b[key], a[key], key);
      assert.equal(b.plate.q, -100);
      // Apply is an edit.
      await clearEvents(page);
      await shadow(page, 'button', 'fig').filter({ hasText: 'Apply' }).click();
      assert.equal((await events(page, 'change')).length, 1);
      assert.equal(await page.evaluate(() => document.getElementById('fig').value.undo), 1);
    });

    it('error events say what went wrong: bad-state, bad-file, device-lost; the scene is kept', async () => {
      const page = await open();
      const alert = () => shadow(page, '[role=alert]').textContent();
      const m = () => page.evaluate(() => document.getElementById('fig').value.m);
      await clearEvents(page);
      await page.evaluate(() => document.getElementById('fig').setAttribute('preset', 'fig99'));
      let errors = await events(page, 'error');
      assert.equal(errors.length, 1);
      assert.equal(errors[0].detail.type, 'bad-state');
      assert.match(errors[0].detail.message, /fig99/);
      assert.match(await alert(), /fig99/);
      assert.equal(await m(), 1.70625, 'the figure stays');
      await page.evaluate(() => document.getElementById('fig').setAttribute('state', 'surface=dome&E=abc'));
      errors = await events(page, 'error');
      assert.equal(errors[1].detail.type, 'bad-state');
      assert.match(errors[1].detail.message, /bad E: "abc" is not a number/);
      assert.equal(await m(), 1.70625);
      // A broken mesh file dropped on the view.
      await page.evaluate(() => {
        const frame = document.getElementById('fig').shadowRoot.querySelector('.frame');
        const data = new DataTransfer();
        data.items.add(new File(['solid broken\nfacet normal 0 0 1\n'], 'broken.stl'));
        frame.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
      });
      await page.waitForFunction(() => window.events.filter((e) => e.type === 'error').length === 3);
      errors = await events(page, 'error');
      assert.equal(errors[2].detail.type, 'bad-file');
      assert.match(errors[2].detail.message, /^Cannot open broken\.stl: /);
      assert.match(await alert(), /^Cannot open broken\.stl: /);
      assert.equal(await page.evaluate(() => document.getElementById('fig').view.surface), 'plane', 'the surface stays');
      // A lost GPU device: said, replaced, drawn again.
      const frames = () => page.evaluate(() => Number(document.getElementById('fig').shadowRoot.querySelector('canvas').dataset.frames));
      const before = await frames();
      await page.evaluate(() => document.getElementById('fig').view.session.simulateDeviceLoss());
      await page.waitForFunction((n) => Number(document.getElementById('fig').shadowRoot.querySelector('canvas').dataset.frames) > n, before, { timeout: 20_000 });
      errors = await events(page, 'error');
      assert.equal(errors[3].detail.type, 'device-lost');
      assert.match(errors[3].detail.message, /scene is kept/);
      assert.equal(await m(), 1.70625);
      assert.equal(await shadow(page, '[role=alert]').isVisible(), false, 'the alert goes once the device is back');
    });

    it('src fetches an author\'s mesh once, with progress and load, and applies the state in the file\'s units; a 404 and a CORS refusal are fetch errors', async () => {
      // The author's model: the dome, written as GLB by the page itself, served beside the page.
      const maker = await open();
      const glb = await maker.evaluate(() => {
        const view = document.getElementById('fig').view;
        view.setSurface('dome', 24);
        return Array.from(view.exportMesh('glb'));
      });
      PAGES['models/dome.glb'] = Buffer.from(glb);
      const state = 'pts=-1,-1,0.6;1,-1,0.6;0,1,0.6&closed=1&q=60';
      PAGES['src.html'] = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>An author's model</title>
<link rel="icon" href="favicon.svg" type="image/svg+xml">
<script type="module" src="plate-sculpt.js"></script>
</head><body>
<plate-sculpt id="fig" src="models/dome.glb" state="${state}" poster="poster.svg" loading="eager" height="240"></plate-sculpt>
<plate-sculpt id="twin" src="models/dome.glb" loading="eager" height="240"></plate-sculpt>
</body></html>`;
      const page = await suite.open('src.html', {
        setup: async (p) => {
          await p.addInitScript(recordEvents);
          await p.addInitScript(() => {
            window.progress = [];
            document.addEventListener('progress', (e) => {
              if (e.target?.localName === 'plate-sculpt') window.progress.push([e.target.id, e.detail.totalProgress]);
            }, true);
          });
        },
        ready: () => ['fig', 'twin'].every((id) => window.events?.some((e) => e.type === 'load' && e.id === id)),
      });
      const r = await page.evaluate(() => document.getElementById('fig').value);
      assert.ok(r.closed && r.region > 20, `the state's boundary closed a region on the mesh: ${r.region} vertices`);
      assert.ok(Math.abs(r.m - 60 / (64 * r.D)) < 1e-6 * r.m, `with the state's q: m ${r.m}`);
      assert.equal(await page.evaluate(() => document.getElementById('twin').value.closed), false);
      const progress = await page.evaluate(() => window.progress.filter(([id]) => id === 'fig').map(([, f]) => f));
      assert.equal(progress[0], 0);
      assert.equal(progress.at(-1), 1);
      assert.ok(progress.every((f, i) => i === 0 || f >= progress[i - 1]), `progress rises: ${progress}`);
      assert.equal(suite.server.log.filter((e) => e.path === 'models/dome.glb').length, 1, 'the same URL is fetched once per page');
      assert.equal(await shadow(page, '.poster').isVisible(), false, 'the mesh replaced the poster');
      assert.equal((await events(page, 'error')).length, 0);
      // Its link state opens the same scene on the same file.
      const link = await page.evaluate(() => document.getElementById('fig').value.state);
      assert.match(link, /pts=[-0-9.e]+,[-0-9.e]+,[-0-9.e]+;/);
      await page.evaluate((link) => document.getElementById('twin').setAttribute('state', link), link);
      const twin = await page.evaluate(() => document.getElementById('twin').value);
      assert.equal(twin.region, r.region);
      assert.equal(twin.max, r.max);

      // A missing file and a server that does not allow the page to read it:
      // `fetch` errors, the poster kept. (Opened beside the suite's pages:
      // the browser logs both refusals as console errors.)
      const other = await serve(ROOT, {}, '/', { 'dome.glb': Buffer.from(glb) });
      try {
        const bad = await suite.browser.newPage();
        await bad.addInitScript(recordEvents);
        await bad.goto(`${suite.server.url}element.html`);
        await bad.waitForFunction(loaded(), 'fig', { timeout: 30_000 });
        for (const [src, says] of [['models/missing.glb', /HTTP 404/], [`${other.url}dome.glb`, /CORS/]]) {
          await bad.evaluate(() => { window.events.length = 0; });
          await bad.evaluate((src) => document.getElementById('fig').setAttribute('src', src), src);
          await bad.waitForFunction(() => window.events.some((e) => e.type === 'error'), null, { timeout: 10_000 });
          const [error] = await bad.evaluate(() => window.events.filter((e) => e.type === 'error'));
          assert.equal(error.detail.type, 'fetch', src);
          assert.match(error.detail.message, says);
          assert.equal(await bad.locator('#fig').locator('.poster').isVisible(), true, 'the poster stays');
          assert.equal(await bad.evaluate(() => document.getElementById('fig').view.surface), 'plane', 'the scene stays');
        }
        await bad.close();
      } finally {
        await other.close();
      }
    });

    it('an unknown surface attribute is bad-state, with the plane shown', async () => {
      const page = await open();
      await clearEvents(page);
      await page.evaluate(() => {
        const odd = Object.assign(document.createElement('plate-sculpt'), { id: 'odd' });
        odd.setAttribute('surface', 'klein-bottle');
        odd.setAttribute('loading', 'eager');
        document.body.prepend(odd);
      });
      await page.waitForFunction(loaded(), 'odd', { timeout: 30_000 });
      const errors = await events(page, 'error', 'odd');
      assert.equal(errors.length, 1);
      assert.equal(errors[0].detail.type, 'bad-state');
      assert.match(errors[0].detail.message, /klein-bottle/);
      assert.equal(await page.evaluate(() => document.getElementById('odd').view.surface), 'plane');
    });

    it('antialias="on" multisamples on SwiftShader, where auto does not; an unknown value is bad-state, with the view started', async () => {
      const page = await open();
      await clearEvents(page);
      await page.evaluate(() => {
        for (const [id, value] of [['smooth', 'on'], ['odd', 'sixteen']]) {
          const element = Object.assign(document.createElement('plate-sculpt'), { id });
          element.setAttribute('preset', 'fig3');
          element.setAttribute('antialias', value);
          element.setAttribute('loading', 'eager');
          document.body.prepend(element);
        }
      });
      for (const id of ['smooth', 'odd']) await page.waitForFunction(loaded(), id, { timeout: 30_000 });
      const samples = (id) => page.evaluate((i) => document.getElementById(i).view.samples, id);
      assert.equal(await samples('smooth'), 4);
      assert.equal(await samples('odd'), 1);
      assert.equal(await page.evaluate(() => document.getElementById('fig').view?.samples ?? 'not started'), 1, 'SwiftShader runs on the CPU: one sample a pixel');
      assert.deepEqual(await events(page, 'error', 'smooth'), []);
      const errors = await events(page, 'error', 'odd');
      assert.equal(errors.length, 1);
      assert.equal(errors[0].detail.type, 'bad-state');
      assert.match(errors[0].detail.message, /unknown antialiasing "sixteen"; choose one of auto, on, off/);
    });

    it('toBlob(type) is a snapshot with real pixels, also of an element that had not started', async () => {
      const page = await open();
      for (const [id, type] of [['fig', 'image/png'], ['far', 'image/png'], ['fig', 'image/jpeg']]) {
        const { bytes, mime, width, height } = await page.evaluate(async ([i, t]) => {
          const element = document.getElementById(i);
          const blob = await element.toBlob(t);
          const canvas = element.shadowRoot.querySelector('canvas');
          return { bytes: [...new Uint8Array(await blob.arrayBuffer())], mime: blob.type, width: canvas.width, height: canvas.height };
        }, [id, type]);
        assert.equal(mime, type);
        if (type !== 'image/png') continue;
        const png = PNG.sync.read(Buffer.from(bytes));
        assert.deepEqual([png.width, png.height], [width, height]);
        const share = drawnShare(png);
        assert.ok(share > 0.05, `${id}: the snapshot shows the surface (${(100 * share).toFixed(0)} % not background)`);
      }
    });

    it('::part() styles the compact controls from the host page', async () => {
      const page = await open();
      const styles = await page.evaluate(() => {
        const root = document.getElementById('fig').shadowRoot;
        const style = (selector) => getComputedStyle(root.querySelector(selector));
        return {
          button: style('button').backgroundColor,
          slider: style('input[type=range]').accentColor,
          readout: style('output').fontWeight,
          parts: [...root.querySelectorAll('[part]')].flatMap((e) => e.getAttribute('part').split(' ')),
        };
      });
      assert.equal(styles.button, 'rgb(12, 34, 56)');
      assert.equal(styles.slider, 'rgb(200, 10, 10)');
      assert.equal(styles.readout, '700');
      for (const part of ['frame', 'canvas', 'poster', 'alert', 'status', 'controls', 'button', 'close', 'clear', 'apply', 'undo', 'label', 'slider', 'readout']) {
        assert.ok(styles.parts.includes(part), `part "${part}"`);
      }
    });

    it(`the loader picks the ${backend.module === 'webgpu' ? 'WebGPU-only' : 'WebGL2'} module; ?webgl2 and the webgl2 attribute pick WebGL2`, async (t) => {
      const page = await suite.open('index.html');
      const module = await page.evaluate(() => window.plateSculptView.module);
      t.diagnostic(`${backend.name}: the demo page loaded ${backend.wasm} (module ${module})`);
      assert.equal(module, backend.module);
      const forced = await suite.open('index.html?webgl2');
      assert.equal(await forced.getAttribute('[data-backend]', 'data-backend'), 'webgl2');
      assert.equal(await forced.evaluate(() => window.plateSculptView.module), 'webgl2');
      const attribute = await suite.open('webgl2.html', {
        modules: [WEBGL2.wasm],
        ready: () => document.getElementById('fig')?.dataset.backend,
      });
      assert.equal(await attribute.getAttribute('#fig', 'data-backend'), 'webgl2');
    });

    it('the WebGPU-only module refuses WebGL2 in words, and a browser without WebGPU too', async () => {
      const page = await suite.open('blank.html', { ready: () => document.body, modules: [WEBGPU.wasm] });
      const messages = await page.evaluate(async () => {
        const glue = await import(new URL('pkg/plate_sculpt.js', location.href).href);
        await glue.default();
        const attempt = async (webgl2) => {
          const canvas = document.body.appendChild(document.createElement('canvas'));
          try {
            await glue.PlateSculpt.create(canvas, undefined, webgl2);
            return 'started';
          } catch (error) {
            return error.message;
          }
        };
        return [await attempt(true), await attempt(false)];
      });
      assert.match(messages[0], /WebGPU-only build of plate-sculpt, without WebGL2; load the WebGL2 build/);
      if (backend.name === 'webgpu') assert.equal(messages[1], 'started');
      else assert.match(messages[1], /offers no WebGPU adapter, and this is the WebGPU-only build/);
    });
  });
}
