// In-browser measurements with performance.now(): the boundary → weights
// step on planes of 65k and 1M vertices; mesh files imported (the bunny,
// handed in by the runner as window.benchBunny, and a million-vertex mesh
// in each format) and a region's weights on them; undo of a deformation of
// about 100k vertices; and a slider change (setForce + readouts) on 1k- and
// 1M-vertex meshes; the exact plate of 16k, 65k and 250k solve vertices in
// the solver's worker. Results go to #results as JSON; `cargo xtask bench`
// reads them.
import { load } from './loader.js';
import { Solver } from './solver.js';

// The module this browser gets (the WebGPU-only build where WebGPU works);
// set before the measurements run.
let PlateSculpt, SculptCore;

const TRIANGLE = [[-2, -1.5, 0], [2, -1.5, 0], [0, 2, 0]];
const ELLIPSE = Array.from({ length: 64 }, (_, k) => {
  const t = (2 * Math.PI * k) / 64;
  return [2.5 * Math.cos(t), 1.5 * Math.sin(t), 0];
});

function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
}

/**
 * Median milliseconds per run of `action` over `repeats` samples. First it
 * runs for half a second, so that V8 has moved the hot code from its
 * baseline compiler to the optimising one (the steady state is what is
 * measured); a sample then runs `action` enough times to last 20 ms or
 * more, since the browser's clock ticks in 0.1 ms steps.
 */
function time(action, repeats) {
  const warm = performance.now();
  let runs = 0;
  while (performance.now() - warm < 500 || runs < 2) {
    action();
    runs++;
  }
  const each = (performance.now() - warm) / runs;
  const batch = Math.max(1, Math.ceil(20 / Math.max(each, 0.05)));
  const times = [];
  for (let i = 0; i < repeats; i++) {
    const start = performance.now();
    for (let k = 0; k < batch; k++) action();
    times.push((performance.now() - start) / batch);
  }
  return median(times);
}

function weights(quads, boundary, repeats) {
  const core = new SculptCore('plane', quads);
  for (const [x, y, z] of boundary) core.addPoint(x, y, z);
  const ms = time(() => core.close(), repeats);
  const vertices = core.vertexCount;
  core.free();
  return { vertices, ms, nsPerVertex: (ms * 1e6) / vertices };
}

function ring(core, centre, radius, axis) {
  for (let k = 0; k < 8; k++) {
    const a = (2 * Math.PI * k) / 8;
    const p = [...centre];
    p[(axis + 1) % 3] += radius * Math.cos(a);
    p[(axis + 2) % 3] += radius * Math.sin(a);
    core.addPoint(...p);
  }
}

function meshes(bunny) {
  const out = { import: {}, weights: {} };
  const bunnyBytes = new TextEncoder().encode(bunny);
  out.import['bunny-obj'] = time(() => SculptCore.fromMesh(bunnyBytes, 'bunny.obj').free(), 5);
  const wave = new SculptCore('wave', 999);
  for (const format of ['obj', 'stl', 'ply', 'glb']) {
    const bytes = wave.exportMesh(format);
    out.import[`1M-${format}`] = time(() => SculptCore.fromMesh(bytes, `wave.${format}`).free(), 3);
  }
  const b = SculptCore.fromMesh(bunnyBytes, 'bunny.obj');
  ring(b, [0.76, 0.48, 0.44], 0.35, 1);
  out.weights.bunny = time(() => b.close(), 7);
  b.free();
  const m = SculptCore.fromMesh(wave.exportMesh('stl'), 'wave.stl');
  ring(m, [0, 0, 0], 1.2, 2);
  out.weights['1M'] = time(() => m.close(), 3);
  m.free();
  wave.free();
  // Undo and redo of about 100k moved vertices on the million-vertex plane.
  const plane = new SculptCore('plane', 999);
  for (const [x, y] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) plane.addPoint(x, y, 0);
  plane.close();
  plane.apply();
  out.undoRedo100k = time(() => { plane.undo(); plane.redo(); }, 5);
  plane.free();
  return out;
}

function slider(app, quads) {
  app.setSurface('plane', quads);
  for (const [fx, fy] of [[0.4, 0.65], [0.62, 0.65], [0.5, 0.35]]) {
    const box = canvas.getBoundingClientRect();
    app.click(fx * box.width, fy * box.height);
  }
  app.close();
  const calls = 2000;
  const start = performance.now();
  for (let i = 0; i < calls; i++) {
    app.setForce(i % 200, 'z');
    app.readouts();
  }
  const us = ((performance.now() - start) * 1000) / calls;
  return { vertices: (quads + 1) ** 2, region: app.readouts().region, usPerChange: us };
}

/**
 * The exact plate in the solver's Web Worker, as the page runs it: a disk
 * of radius 2.5 on the plane with about `vertices` solve vertices; the job
 * comes from the session, the time from the worker's own clock (its answer's
 * `exact.seconds`: triangulation, assembly, ordering, factorisation, solve,
 * reading at the display vertices) and, round trip, from this page's.
 * Median of `repeats` after one run that starts the worker and compiles its
 * module. Each run is another region (the worker keeps a region's factor
 * for its next job on the same region, which would then be a repaint's two
 * triangular solves, not a first solve).
 */
async function exact(app, vertices, repeats) {
  // Radius 2.5, a little larger each run: another region, the same work.
  const disk = (run) => Array.from({ length: 128 }, (_, k) => {
    const t = (2 * Math.PI * k) / 128;
    const r = 2.5 + 1e-4 * run;
    return `${(r * Math.cos(t)).toFixed(5)},${(r * Math.sin(t)).toFixed(5)}`;
  }).join(';');
  app.setSurface('plane', 160);
  app.setSolveVertices(vertices);
  const solver = new Solver();
  const worker = [];
  const roundTrip = [];
  const finish = [];
  let solveVertices = 0;
  for (let i = 0; i <= repeats; i++) {
    app.loadState(`surface=plane&pts=${disk(i)}&closed=1&model=exact`);
    const [{ generation, part }] = app.jobs();
    const job = { generation, part, job: app.jobBytes(generation, part) };
    const start = performance.now();
    const answer = await solver.run(job);
    const taken = performance.now();
    app.finishSolve(answer);
    const done = performance.now();
    const r = app.readouts();
    // The first run starts the worker and compiles its module.
    if (i === 0) continue;
    worker.push(r.exactSeconds * 1000);
    roundTrip.push(taken - start);
    finish.push(done - taken);
    solveVertices = r.exactVertices;
  }
  solver.destroy();
  return {
    vertices: solveVertices,
    workerMs: median(worker),
    roundTripMs: median(roundTrip),
    finishMs: median(finish),
  };
}

/**
 * The large-deflection plate of Figure 3 (`preset=fig3&model=large`, the
 * default solve vertices) in the solver worker: the round trip of its job
 * (the linear plate, then Newton's method on von Kármán's plate), median of
 * `repeats` after one run that starts the worker and compiles its module.
 */
async function large(app, repeats) {
  // The page's default (the exact benchmark above left 250k set).
  app.setSolveVertices(20_000);
  const solver = new Solver();
  const roundTrip = [];
  let answerOk = false;
  for (let i = 0; i <= repeats; i++) {
    // Another region each run, as above: Figure 3's triangle on the plane
    // at 160 quads a side, its top corner a little higher each run.
    app.loadState(`surface=plane&res=160&pts=-2,-1.5;2,-1.5;0,${(2 + 1e-4 * i).toFixed(4)}&closed=1&model=large`);
    const [{ generation, part }] = app.jobs();
    const job = { generation, part, job: app.jobBytes(generation, part) };
    const start = performance.now();
    const answer = await solver.run(job);
    const taken = performance.now();
    answerOk = app.finishSolve(answer);
    if (i > 0) roundTrip.push(taken - start);
  }
  solver.destroy();
  const r = app.readouts();
  if (!answerOk || typeof r.large !== 'number') throw new Error('the large-deflection solve gave no answer');
  return { vertices: r.exactVertices, max: r.large, roundTripMs: median(roundTrip) };
}

const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('canvas'));
const out = document.getElementById('results');
try {
  ({ PlateSculpt, SculptCore } = await load());
  const results = {
    userAgent: navigator.userAgent,
    weights: {
      'triangle/65k': weights(255, TRIANGLE, 31),
      'ellipse64/65k': weights(255, ELLIPSE, 31),
      'triangle/1M': weights(999, TRIANGLE, 7),
      'ellipse64/1M': weights(999, ELLIPSE, 7),
    },
  };
  if (window.benchBunny) results.meshes = meshes(window.benchBunny);
  const app = await PlateSculpt.create(canvas, 'plane');
  results.backend = app.backend;
  results.slider = { '1k': slider(app, 31), '1M': slider(app, 999) };
  results.exact = {
    '16k': await exact(app, 16_000, 5),
    '65k': await exact(app, 65_000, 3),
    '250k': await exact(app, 250_000, 1),
  };
  results.large = { fig3: await large(app, 3) };
  out.textContent = JSON.stringify(results, null, 2);
  out.dataset.done = 'true';
} catch (error) {
  out.textContent = `benchmark failed: ${error?.message ?? error}`;
  out.dataset.done = 'error';
}
