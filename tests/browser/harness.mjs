// Shared setup for the browser tests: a static server for www/, headless
// Chromium with WebGPU (SwiftShader) or without it (WebGL2), and helpers
// that read real pixels and readouts.
import { before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import http from 'node:http';
import net from 'node:net';
import fs from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
export const WWW = process.env.PLATE_SCULPT_WWW ?? path.resolve(here, '../../www');
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.json': 'application/json',
};

/**
 * Serves `root` on a free port under the URL path `prefix` (a sub-path,
 * as on a documentation site); `headers` are added to every response.
 * `pages` maps extra paths (under the prefix) to their content, for pages a
 * test writes itself. Every response sent is recorded in `log` (path and
 * body), so that tests see what the browser fetched.
 */
export async function serve(root = WWW, headers = {}, prefix = '/', pages = {}) {
  const log = [];
  const server = http.createServer(async (request, response) => {
    const url = new URL(request.url, 'http://localhost');
    if (!url.pathname.startsWith(prefix)) {
      response.writeHead(404).end('not found');
      return;
    }
    const relative = decodeURIComponent(url.pathname.slice(prefix.length));
    let file = path.join(root, relative);
    if (!file.startsWith(root)) {
      response.writeHead(403).end();
      return;
    }
    try {
      let body;
      if (Object.hasOwn(pages, relative)) {
        body = Buffer.from(pages[relative]);
        file = relative;
      } else {
        if ((await fs.stat(file)).isDirectory()) file = path.join(file, 'index.html');
        body = await fs.readFile(file);
      }
      response.writeHead(200, { 'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream', ...headers });
      response.end(body);
      log.push({ path: relative || 'index.html', body });
    } catch {
      response.writeHead(404).end('not found');
    }
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  return {
    url: `http://127.0.0.1:${server.address().port}${prefix}`,
    log,
    close: () => new Promise((resolve) => server.close(resolve)),
  };
}

// Chromium on this kind of machine: no network beyond localhost, no GPU.
const BASE_ARGS = ['--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'];
// WebGPU on the CPU through SwiftShader's Vulkan.
const WEBGPU_ARGS = ['--enable-unsafe-webgpu', '--use-angle=swiftshader', '--enable-features=Vulkan', '--use-vulkan=swiftshader'];

/** WebGPU where the browser offers it: the WebGPU-only module. `wasm` is the module's file, the one the loader must pick. */
export const WEBGPU = { name: 'webgpu', args: [...BASE_ARGS, ...WEBGPU_ARGS], module: 'webgpu', wasm: 'pkg/plate_sculpt_bg.wasm' };
/** Without WebGPU: the WebGL2 module. */
export const WEBGL2 = { name: 'webgl2', args: BASE_ARGS, module: 'webgl2', wasm: 'pkg/plate_sculpt_webgl2_bg.wasm' };

/**
 * The ways the page must work, which the suites run on: both, or the one
 * PLATE_SCULPT_BACKEND names (webgpu or webgl2; the quick loop of
 * docs/testing.md).
 */
export const BACKENDS = chosenBackends(process.env.PLATE_SCULPT_BACKEND);

function chosenBackends(name) {
  const all = [WEBGPU, WEBGL2];
  if (!name) return all;
  const chosen = all.filter((backend) => backend.name === name);
  if (chosen.length === 0) throw new Error(`PLATE_SCULPT_BACKEND=${name}: choose webgpu or webgl2`);
  return chosen;
}

/** The wasm modules a page requested, as paths like 'pkg/plate_sculpt_bg.wasm'. */
export function trackModules(page) {
  const modules = [];
  page.on('request', (request) => {
    const module = wasmModule(request);
    if (module) modules.push(module);
  });
  return modules;
}

/** The wasm module a request fetches ('pkg/NAME.wasm'), or null. */
function wasmModule(request) {
  return new URL(request.url()).pathname.match(/pkg\/[^/]+\.wasm$/)?.[0] ?? null;
}

export async function launch(backend) {
  return chromium.launch({ executablePath: CHROMIUM, args: backend.args });
}

/**
 * What a page reports while a test uses it: console errors and uncaught
 * exceptions in `problems` (tests assert it stays empty), the wasm modules
 * it fetched in `modules`. `reset()` starts both again, for a page that
 * serves the next test.
 */
function watch(page) {
  const record = {
    problems: [],
    modules: [],
    reset() {
      record.problems = [];
      record.modules = [];
    },
  };
  page.on('console', (message) => {
    if (message.type() === 'error') record.problems.push(`console: ${message.text()}`);
    if (process.env.PLATE_SCULPT_CONSOLE) console.log(`[page ${message.type()}] ${message.text()}`);
  });
  page.on('pageerror', (error) => record.problems.push(`page error: ${error.message}`));
  page.on('request', (request) => {
    const module = wasmModule(request);
    if (module) record.modules.push(module);
  });
  return record;
}

/** Navigates `page` to `url` and waits until it is `ready` (a selector or a function). */
async function load(page, url, ready) {
  await page.goto(url);
  if (typeof ready === 'function') await page.waitForFunction(ready, null, { timeout: 30_000 });
  else await page.waitForSelector(ready, { timeout: 30_000 });
}

/**
 * Opens the page and waits until it has drawn a frame (or `ready`, a
 * selector or a function). `setup(page)` runs before the page loads. Console
 * errors and uncaught exceptions are collected in `problems` (tests assert
 * it stays empty), the wasm modules fetched in `modules`.
 */
export async function openPage(browser, url, { width = 1000, height = 720, ready = '#canvas[data-frames]', setup = null } = {}) {
  const page = await browser.newPage({ viewport: { width, height } });
  // No action waits for ever.
  page.setDefaultTimeout(30_000);
  const record = watch(page);
  await setup?.(page);
  await load(page, url, ready);
  return { page, problems: record.problems, modules: record.modules, url };
}

/**
 * Sets up the current `describe` block: a server for `root` and a browser on
 * `backend`, started before its tests and closed after them, and a check
 * after every test that the pages it opened logged no errors. Returns
 * `{ browser, server, open(file, options) }`; `browser` and `server` are set
 * once the block has started, and `open` is `openPage` on
 * `server.url + file`, checked after the test: no console errors, and the
 * one wasm module it loaded is the backend's (WebGL2's where the page's
 * address asks for it with `?webgl2`), or the ones `options.modules`
 * lists. `pages` are extra pages to serve (see `serve`).
 *
 * The block keeps one tab for its tests, in a browser context of its own:
 * after a test the tab goes to about:blank, and the next test's first
 * `open` loads its page there, as a navigation costs the machine about 2 s
 * of CPU less than a new tab (docs/testing.md has the figures). Every test
 * still loads a new document, and the page stores nothing (no storage, no
 * service worker) that the next one could see. A page opened with
 * `options.setup` (init scripts and routes stay with a tab) and a test's
 * second and later pages get a tab and a context of their own, closed
 * after the test. (Keeping every tab a test opened made two WebGPU tests
 * of the page suite time out waiting for their canvas to settle in a
 * screenshot; why was not found.)
 */
export function pageSuite(backend, root = WWW, pages = {}) {
  let opened = [];
  let context = null;
  let kept = null;
  const suite = {
    browser: null,
    server: null,
    async open(file, options = {}) {
      const url = `${suite.server.url}${file}`;
      if (options.setup || opened.length > 0) {
        const { page, problems, modules } = await openPage(suite.browser, url, options);
        opened.push({ page, record: { problems, modules }, url, expected: options.modules });
        return page;
      }
      const { width = 1000, height = 720, ready = '#canvas[data-frames]' } = options;
      if (!kept) {
        const page = await context.newPage();
        page.setDefaultTimeout(30_000);
        kept = { page, record: watch(page) };
      }
      kept.record.reset();
      opened.push({ page: kept.page, record: kept.record, url, expected: options.modules });
      await kept.page.setViewportSize({ width, height });
      await load(kept.page, url, ready);
      return kept.page;
    },
  };
  before(async () => {
    suite.server = await serve(root, {}, '/', pages);
    suite.browser = await launch(backend);
    context = await suite.browser.newContext();
  });
  after(async () => {
    await suite.browser?.close();
    await suite.server?.close();
  });
  afterEach(async () => {
    const pages = opened;
    opened = [];
    for (const entry of pages) {
      if (entry.page === kept?.page) {
        // Leaving the page unloads it, as closing the tab did: what it
        // logs on the way out is still this test's.
        const left = !kept.page.isClosed() && (await kept.page.goto('about:blank').then(() => true, () => false));
        if (!left) {
          if (!kept.page.isClosed()) await kept.page.close();
          kept = null;
        }
      } else if (!entry.page.isClosed()) {
        await entry.page.close();
      }
    }
    for (const { record } of pages) assert.deepEqual(record.problems, [], 'no console errors or page errors');
    for (const { record: { modules }, url, expected } of pages) {
      const wanted = expected ?? [/[?&]webgl2\b/.test(new URL(url).search) ? WEBGL2.wasm : backend.wasm];
      assert.deepEqual([...new Set(modules)].sort(), modules.length ? [...wanted].sort() : [], `${url} loaded ${wanted.join(' and ')} only`);
    }
  });
  return suite;
}

/** The number of frames the page has drawn so far. */
export async function frames(page) {
  return Number(await page.getAttribute('#canvas', 'data-frames'));
}

/** Runs `action`, then waits until the page has drawn a new frame and the compositor has shown it. */
export async function afterFrame(page, action) {
  const before = await frames(page);
  await action();
  await page.waitForFunction((n) => Number(document.getElementById('canvas').dataset.frames) > n, before, { timeout: 15_000 });
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

/** The readouts as numbers: { D, m, max, region }. */
export async function readouts(page) {
  const entries = await page.$$eval('[data-readout]', (nodes) => nodes.map((n) => [n.dataset.readout, n.textContent]));
  return Object.fromEntries(entries.map(([key, text]) => [key, Number(text)]));
}

/** The readout texts as shown. */
export async function readoutTexts(page) {
  const entries = await page.$$eval('[data-readout]', (nodes) => nodes.map((n) => [n.dataset.readout, n.textContent]));
  return Object.fromEntries(entries);
}

/** Clicks the canvas at fractions (fx, fy) of its size. */
export async function clickCanvas(page, fx, fy) {
  await page.locator('#canvas').scrollIntoViewIfNeeded();
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.click(box.x + fx * box.width, box.y + fy * box.height);
}

/** PNG bytes as decoded pixels: { width, height, at(x, y) → [r, g, b] }. */
export function decodePixels(bytes) {
  const png = PNG.sync.read(bytes);
  return {
    width: png.width,
    height: png.height,
    at(x, y) {
      const i = (Math.round(y) * png.width + Math.round(x)) * 4;
      return [png.data[i], png.data[i + 1], png.data[i + 2]];
    },
  };
}

/** The canvas as decoded pixels (see `decodePixels`). */
export async function canvasPixels(page) {
  return decodePixels(await page.locator('#canvas').screenshot());
}

/**
 * Counts what the page holds on the GPU, from the browser's own API: WebGPU
 * devices made minus destroyed, WebGL2 contexts made minus lost plus
 * restored. Installed before the page's scripts run.
 */
export function countGpu() {
  window.gpuCount = { webgpu: 0, webgl2: 0 };
  if (window.GPUAdapter) {
    const request = GPUAdapter.prototype.requestDevice;
    GPUAdapter.prototype.requestDevice = async function (...args) {
      const device = await request.apply(this, args);
      window.gpuCount.webgpu += 1;
      const destroy = device.destroy;
      let destroyed = false;
      device.destroy = function () {
        if (!destroyed) window.gpuCount.webgpu -= 1;
        destroyed = true;
        return destroy.call(this);
      };
      return device;
    };
  }
  const contexts = new WeakSet();
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, ...args) {
    const context = getContext.call(this, type, ...args);
    if (type === 'webgl2' && context && !contexts.has(context)) {
      contexts.add(context);
      window.gpuCount.webgl2 += 1;
      this.addEventListener('webglcontextlost', () => { window.gpuCount.webgl2 -= 1; });
      this.addEventListener('webglcontextrestored', () => { window.gpuCount.webgl2 += 1; });
    }
    return context;
  };
}

/** The share of the canvas's pixels unlike its top-left one (the background): how much of it shows a surface. */
export async function drawnShare(page) {
  const png = PNG.sync.read(await page.locator('#canvas').screenshot());
  const [r, g, b] = png.data;
  let other = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (Math.abs(png.data[i] - r) + Math.abs(png.data[i + 1] - g) + Math.abs(png.data[i + 2] - b) > 30) other++;
  }
  return other / (png.width * png.height);
}

/**
 * How a screenshot (PNG bytes) is shaded: `colours`, the distinct colours
 * at 5 bits a channel, and `share`, the fraction of pixels unlike the
 * commonest colour (the background). A blank view has one colour and
 * share 0.
 */
export function shading(bytes) {
  const png = PNG.sync.read(bytes);
  const counts = new Map();
  for (let i = 0; i < png.data.length; i += 4) {
    const key = (png.data[i] >> 3) * 1024 + (png.data[i + 1] >> 3) * 32 + (png.data[i + 2] >> 3);
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  return { colours: counts.size, share: 1 - Math.max(...counts.values()) / (png.width * png.height) };
}

/** Largest per-channel difference between two images over a box of (2r+1)² pixels centred at (x, y). */
export function difference(a, b, x, y, r = 0) {
  let most = 0;
  for (let dy = -r; dy <= r; dy++) {
    for (let dx = -r; dx <= r; dx++) {
      const [p, q] = [a.at(x + dx, y + dy), b.at(x + dx, y + dy)];
      most = Math.max(most, ...p.map((v, i) => Math.abs(v - q[i])));
    }
  }
  return most;
}

/** Fraction of pixels of two same-sized images that differ. */
export function changedFraction(a, b) {
  let changed = 0;
  for (let y = 0; y < a.height; y += 2) {
    for (let x = 0; x < a.width; x += 2) {
      if (difference(a, b, x, y) > 0) changed++;
    }
  }
  return changed / (Math.ceil(a.height / 2) * Math.ceil(a.width / 2));
}

/** Sets a range or number input the way a user would and fires its events. */
export async function setInput(page, label, value) {
  const input = page.getByLabel(label, { exact: true });
  const type = await input.getAttribute('type');
  if (type === 'range') {
    await input.evaluate((element, v) => {
      element.value = v;
      element.dispatchEvent(new Event('input', { bubbles: true }));
    }, String(value));
  } else {
    await input.fill(String(value));
    await input.press('Enter');
    await input.blur();
  }
}

/** Saves a screenshot of the page under tests/browser/artifacts (not committed). */
export async function saveArtifact(page, name) {
  const dir = path.join(here, 'artifacts');
  await fs.mkdir(dir, { recursive: true });
  await page.screenshot({ path: path.join(dir, name) });
}

/**
 * A 2D canvas's pixels, every other one in each direction (enough to see a
 * change, a quarter of the transfer): how many are painted (alpha > 0), and
 * their RGBA data. Read after the next frame: the demo draws its teaching
 * views once a frame.
 */
export async function canvas2d(page, id) {
  return page.evaluate(async (canvasId) => {
    await new Promise((resolve) => requestAnimationFrame(() => resolve()));
    const c = document.getElementById(canvasId);
    const all = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const data = [];
    let painted = 0;
    for (let y = 0; y < c.height; y += 2) {
      for (let x = 0; x < c.width; x += 2) {
        const i = (y * c.width + x) * 4;
        data.push(all[i], all[i + 1], all[i + 2], all[i + 3]);
        if (all[i + 3] > 0) painted++;
      }
    }
    return { painted, total: data.length / 4, data };
  }, id);
}

/** Fraction of differing pixels between two canvas2d() results of the same size. */
export function changed2d(a, b) {
  let changed = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2] || a.data[i + 3] !== b.data[i + 3]) changed++;
  }
  return changed / a.total;
}

/** A free TCP port on 127.0.0.1 (for a server a test starts: WebKitWebDriver, JupyterLab, marimo). */
export function freePort() {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.on('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

/** A function that prints how long the step since its last call (or since this one) took. */
export function stepTimer() {
  let last = Date.now();
  return (what) => {
    const now = Date.now();
    console.log(`  ${what}: ${((now - last) / 1000).toFixed(1)} s`);
    last = now;
  };
}
