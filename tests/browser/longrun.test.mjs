// Long sessions, on WebGPU and on WebGL2.
//
// A seeded monkey: thousands of random clicks, drags, wheel turns, key
// presses, slider moves, surface, preset, model, map and mirror changes,
// closes, applies, undos, redos and resets on the demo page, as events
// dispatched inside the page (a round trip to the test per action would
// take minutes). After every action the readouts must be finite numbers
// or words, never NaN, Infinity or undefined; the alert box may refuse an
// edit in words but never show a panic; the page logs no console error
// (the suite's check); at the end the canvas still draws a surface.
// PLATE_SCULPT_MONKEY_SEED=N and PLATE_SCULPT_MONKEY_ACTIONS=N try others.
//
// And 100 create/destroy cycles of PlateSculptView on one page: the views'
// device counter, the browser's own count of GPU devices (WebGPU devices
// made minus destroyed, WebGL2 contexts made minus lost), the solver
// workers and the listeners on window, document and media queries all come
// back to where they started; the JS heap (after a forced GC) is printed
// after 10 and after 100 cycles and may not grow by more than noise.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { BACKENDS, countGpu, drawnShare, pageSuite } from './harness.mjs';

const SEED = Number(process.env.PLATE_SCULPT_MONKEY_SEED ?? 20261215);
const ACTIONS = Number(process.env.PLATE_SCULPT_MONKEY_ACTIONS ?? 3000);
const SOLVER = 'pkg/plate_sculpt_solver_bg.wasm';
const CYCLES = Number(process.env.PLATE_SCULPT_CYCLES ?? 100);
/**
 * Heap growth from cycle 10 to cycle 100 that counts as noise (measured:
 * about 100 KiB on either backend). A view kept alive holds only 4.5 KiB
 * of JS heap (its session's memory is the module's), so the counters below
 * catch a leaked view at once and the heap catches leaks of other things.
 */
const HEAP_NOISE = 512 << 10;

const PAGES = {
  'cycles.html': `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Create and destroy</title>
<link rel="icon" href="favicon.svg" type="image/svg+xml"></head>
<body><div id="host" style="width: 320px; height: 200px"></div></body></html>`,
};

/**
 * Runs `count` random actions from `seed` on the demo page, checking after
 * each; returns what happened, or the first fault with the actions before it.
 */
async function monkey({ seed, count }) {
  // mulberry32: small, seeded, the same sequence in every browser.
  let state = seed >>> 0;
  const random = () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const pick = (items) => items[Math.floor(random() * items.length)];
  const $ = (id) => document.getElementById(id);
  const canvas = $('canvas');
  const frame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));

  const at = () => {
    const box = canvas.getBoundingClientRect();
    return { clientX: box.left + random() * box.width, clientY: box.top + random() * box.height };
  };
  const pointer = (type, point, id = 1) => canvas.dispatchEvent(new PointerEvent(type, {
    ...point, pointerId: id, pointerType: 'mouse', isPrimary: true, button: 0, buttons: type === 'pointerup' ? 0 : 1, bubbles: true, cancelable: true,
  }));
  const key = (k, ctrl = false, shift = false) => {
    canvas.focus();
    canvas.dispatchEvent(new KeyboardEvent('keydown', { key: k, ctrlKey: ctrl, shiftKey: shift, bubbles: true, cancelable: true }));
  };
  const slide = (id) => {
    const input = $(id);
    const [min, max, step] = [Number(input.min), Number(input.max), Number(input.step)];
    input.value = String(min + Math.round((random() * (max - min)) / step) * step);
    input.dispatchEvent(new Event('input', { bubbles: true }));
    if (random() < 0.5) input.dispatchEvent(new Event('change', { bubbles: true }));
    return `${id}=${input.value}`;
  };
  const choose = (id) => {
    const select = $(id);
    const options = [...select.options].filter((o) => !o.disabled && o.value !== '');
    if (!options.length) return `${id}: none`;
    select.value = pick(options).value;
    select.dispatchEvent(new Event('change', { bubbles: true }));
    return `${id}=${select.value}`;
  };
  const toggle = (id) => {
    $(id).click();
    return `${id} ${$(id).checked ? 'on' : 'off'}`;
  };
  const press = (id) => {
    $(id).click();
    return id;
  };

  // Weights: mostly what a visitor does most (clicks, closes, applies).
  const actions = [
    [30, () => { const p = at(); pointer('pointerdown', p); pointer('pointerup', p); return `click ${p.clientX | 0},${p.clientY | 0}`; }],
    [6, () => {
      let p = at();
      pointer('pointerdown', p);
      for (let i = 0; i < 4; i++) {
        p = { clientX: p.clientX + (random() - 0.5) * 80, clientY: p.clientY + (random() - 0.5) * 80 };
        pointer('pointermove', p);
      }
      pointer('pointerup', p);
      return 'drag';
    }],
    [3, () => { canvas.dispatchEvent(new WheelEvent('wheel', { ...at(), deltaY: (random() - 0.5) * 600, bubbles: true, cancelable: true })); return 'wheel'; }],
    [9, () => { key('Enter'); return 'Enter'; }],
    [3, () => { key('Backspace'); return 'Backspace'; }],
    [2, () => { key('Escape'); return 'Escape'; }],
    [3, () => { key('z', true); return 'ctrl+z'; }],
    [2, () => { key('y', true); return 'ctrl+y'; }],
    [2, () => { const k = pick(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', '+', '-']); key(k); return k; }],
    [8, () => slide(pick(['E', 'nu', 'h', 'q']))],
    [1, () => choose('surface')],
    [1, () => choose('preset')],
    [1, () => choose('axis')],
    [2, () => choose('model')],
    [1, () => choose('map')],
    [1, () => choose('mirror-plane')],
    [1, () => toggle('mirror')],
    [1, () => toggle('refine')],
    [2, () => toggle(pick(['show-mapping', 'show-profile', 'show-formulas', 'show-colours', 'show-difference']))],
    [3, () => press('close')],
    [1, () => press('undo-point')],
    [1, () => press('clear')],
    [5, () => press('apply')],
    [3, () => press('undo')],
    [2, () => press('redo')],
    [1, () => press('reset')],
  ];
  const total = actions.reduce((sum, [w]) => sum + w, 0);
  const draw = () => {
    let r = random() * total;
    for (const [w, act] of actions) {
      r -= w;
      if (r < 0) return act;
    }
    return actions[0][1];
  };

  const BAD_NUMBER = /NaN|Infinity|undefined|null|\[object/;
  const PANIC = /panicked|unreachable|RuntimeError|recursive use|already borrowed|null pointer/i;
  const log = [];
  const alerts = new Set();
  for (let i = 0; i < count; i++) {
    let did;
    try {
      did = draw()();
    } catch (error) {
      return { fault: `action ${i} threw: ${error}`, log: log.slice(-20) };
    }
    log.push(`${i}: ${did}`);
    for (const node of document.querySelectorAll('[data-readout]')) {
      if (BAD_NUMBER.test(node.textContent)) {
        return { fault: `after action ${i} (${did}) the ${node.dataset.readout} readout reads "${node.textContent}"`, log: log.slice(-20) };
      }
    }
    const alert = $('alert').textContent.trim();
    if (alert) {
      alerts.add(alert.replace(/[-\d.]+/g, '#').slice(0, 80));
      if (PANIC.test(alert)) return { fault: `after action ${i} (${did}) the alert says "${alert}"`, log: log.slice(-20) };
    }
    // Let frames, worker answers and timers through now and then.
    if (i % 10 === 9) await frame();
  }
  await frame();
  return { fault: null, alerts: [...alerts].sort(), frames: Number(canvas.dataset.frames) };
}

/**
 * `cycles` times: a canvas, a view on it (every tenth solving the exact
 * plate in its worker), a drawn frame, an edit, destroy, the canvas gone.
 * Counts what the page holds (see the file's comment) before, after 10 and
 * after `cycles`.
 */
async function createAndDestroy(cycles) {
  // The test's own: a forced GC, then the used JS heap.
  const measure = () => window.measureHeap();
  const { PlateSculptView } = await import(new URL('view.js', location.href).href);
  const host = document.getElementById('host');
  const counts = () => ({ live: PlateSculptView.liveDevices, gpu: { ...window.gpuCount }, workers: window.workerCount, listeners: window.globalListeners() });
  const frames = [];
  const solves = [];
  const snapshots = { before: counts() };
  for (let i = 0; i < cycles; i++) {
    const canvas = document.createElement('canvas');
    canvas.style.cssText = 'width: 320px; height: 200px; display: block';
    host.append(canvas);
    // Every tenth, a figure with a region: its exact plate is solved below.
    const preset = i % 10 === 5 ? 'fig3' : ['fig3', 'fig5c', 'fig6a'][i % 3];
    const view = await PlateSculptView.create(canvas, { preset });
    await new Promise((resolve) => {
      view.addEventListener('frame', resolve, { once: true });
      view.requestRender();
    });
    if (i % 10 === 5) {
      // The exact plate, in the view's worker: solved (or refused in words) within a minute.
      const answered = new Promise((resolve) => {
        view.addEventListener('solved', () => resolve('solved'), { once: true });
        view.addEventListener('error', (e) => resolve(`error: ${e.detail?.message}`), { once: true });
        setTimeout(() => resolve('no answer in 60 s'), 60_000);
      });
      view.setModel('exact');
      solves.push(await answered);
    }
    view.setForce(-50 - i, 'normal');
    frames.push(Number(canvas.dataset.frames));
    view.destroy();
    canvas.remove();
    if (i === 9) snapshots.ten = { ...counts(), heap: await measure() };
  }
  // Let the last destroy's device release and the workers' terminations settle.
  await new Promise((resolve) => setTimeout(resolve, 200));
  snapshots.end = { ...counts(), heap: await measure() };
  return { snapshots, frames, solves };
}

/** Counts workers started minus terminated, and listeners on window, document and other non-element targets (media queries, workers). */
function countGlobal() {
  window.workerCount = 0;
  const NativeWorker = window.Worker;
  window.Worker = class extends NativeWorker {
    #live = true;
    constructor(...args) {
      super(...args);
      window.workerCount += 1;
    }
    terminate() {
      if (this.#live) window.workerCount -= 1;
      this.#live = false;
      return super.terminate();
    }
  };
  const registered = new Map();
  // What outlives a view: the page's own targets (a view's canvas goes with it).
  const global = (target) => target === window || target === document || target === window.visualViewport
    || target instanceof MediaQueryList || target instanceof NativeWorker || target instanceof BroadcastChannel;
  const keyOf = (type, handler, options) => `${type}|${typeof options === 'boolean' ? options : Boolean(options?.capture)}`;
  const add = EventTarget.prototype.addEventListener;
  const remove = EventTarget.prototype.removeEventListener;
  EventTarget.prototype.addEventListener = function (type, handler, options) {
    if (global(this) && handler) {
      if (!registered.has(this)) registered.set(this, new Map());
      const byKey = registered.get(this);
      const key = keyOf(type, handler, options);
      if (!byKey.has(key)) byKey.set(key, new Set());
      byKey.get(key).add(handler);
    }
    return add.call(this, type, handler, options);
  };
  EventTarget.prototype.removeEventListener = function (type, handler, options) {
    registered.get(this)?.get(keyOf(type, handler, options))?.delete(handler);
    return remove.call(this, type, handler, options);
  };
  window.globalListeners = () => {
    let n = 0;
    for (const byKey of registered.values()) for (const set of byKey.values()) n += set.size;
    return n;
  };
}

for (const backend of BACKENDS) {
  describe(`long sessions on ${backend.name}`, () => {
    const suite = pageSuite(backend, undefined, PAGES);

    it(`a seeded monkey of ${ACTIONS} actions keeps every readout finite and never panics`, async () => {
      // The exact plate from the start, solved before the first action, so
      // that the solver's worker is in the session whatever the monkey's
      // timing (on a slow machine its own switches to exact may all be
      // undone before the solver is fetched).
      const page = await suite.open('index.html#preset=fig3&model=exact', { modules: [backend.wasm, SOLVER] });
      await page.waitForFunction(() => document.querySelector('[data-readout=exact]').textContent !== '', null, { timeout: 60_000 });
      const result = await page.evaluate(monkey, { seed: SEED, count: ACTIONS });
      assert.equal(result.fault, null, `seed ${SEED}: ${result.fault}\n${(result.log ?? []).join('\n')}`);
      console.log(`  monkey on ${backend.name}, seed ${SEED}: ${ACTIONS} actions, ${result.frames} frames, ${result.alerts.length} kinds of refusal in the alert box`);
      // The page still draws: a surface covers part of the canvas.
      assert.ok(await drawnShare(page) > 0.02, 'the canvas still shows a surface');
    });

    it(`${CYCLES} create/destroy cycles of PlateSculptView leave no device, worker, listener or heap behind`, async () => {
      const page = await suite.open('cycles.html', {
        ready: 'body',
        modules: [backend.wasm, SOLVER],
        setup: async (p) => {
          await p.addInitScript(countGpu);
          await p.addInitScript(countGlobal);
        },
      });
      const cdp = await page.context().newCDPSession(page);
      await page.exposeFunction('measureHeap', async () => {
        await cdp.send('HeapProfiler.collectGarbage');
        return (await cdp.send('Runtime.getHeapUsage')).usedSize;
      });
      const { snapshots, frames, solves } = await page.evaluate(createAndDestroy, CYCLES);
      const { before, ten, end } = snapshots;
      const mib = (b) => (b / 1048576).toFixed(2);
      console.log(`  ${backend.name}: JS heap ${mib(ten.heap)} MiB after 10 cycles, ${mib(end.heap)} MiB after ${CYCLES} (${end.heap - ten.heap >= 0 ? '+' : ''}${((end.heap - ten.heap) / 1024).toFixed(0)} KiB); devices ${end.live}, GPU API ${JSON.stringify(end.gpu)}, workers ${end.workers}, global listeners ${before.listeners} → ${end.listeners}`);
      assert.ok(frames.every((f) => f >= 1), 'every view drew a frame before it was destroyed');
      assert.ok(solves.length > 0 && solves.every((s) => s === 'solved'), `every tenth view solved the exact plate: ${solves}`);
      assert.equal(end.live, 0, 'no view holds a device');
      assert.deepEqual(end.gpu, { webgpu: 0, webgl2: 0 }, 'the browser holds no device or context of ours');
      assert.equal(end.workers, 0, 'every solver worker was terminated');
      assert.equal(end.listeners, before.listeners, 'no listener on window, document or a media query is left');
      assert.equal(ten.listeners, before.listeners);
      assert.ok(end.heap - ten.heap < HEAP_NOISE, `the JS heap grew by ${end.heap - ten.heap} bytes in ${CYCLES - 10} cycles`);
    });
  });
}
