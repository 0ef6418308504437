// In-browser measurements with performance.now(): the boundary → weights
// step on planes of 65k and 1M vertices, and the cost of one slider change
// (setForce + readouts) on 1k- and 1M-vertex meshes. Results go to #results
// as JSON; `cargo xtask bench` reads them.
import init, { PlateSculpt, SculptCore } from './pkg/plate_sculpt.js';

const TRIANGLE = [[-2, -1.5, 0], [2, -1.5, 0], [0, 2, 0]];
const ELLIPSE = Array.from({ length: 64 }, (_, k) => {
  const t = (2 * Math.PI * k) / 64;
  return [2.5 * Math.cos(t), 1.5 * Math.sin(t), 0];
});

function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
}

function weights(quads, boundary, repeats) {
  const core = new SculptCore('plane', quads);
  for (const [x, y, z] of boundary) core.addPoint(x, y, z);
  core.close(); // warm up: the first close also allocates the buffers
  const times = [];
  for (let i = 0; i < repeats; i++) {
    const start = performance.now();
    core.close();
    times.push(performance.now() - start);
  }
  const ms = median(times);
  const vertices = core.vertexCount;
  core.free();
  return { vertices, ms, nsPerVertex: (ms * 1e6) / vertices };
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

const canvas = document.getElementById('canvas');
const out = document.getElementById('results');
try {
  await init();
  const results = {
    userAgent: navigator.userAgent,
    weights: {
      'triangle/65k': weights(255, TRIANGLE, 15),
      'ellipse64/65k': weights(255, ELLIPSE, 15),
      'triangle/1M': weights(999, TRIANGLE, 7),
      'ellipse64/1M': weights(999, ELLIPSE, 7),
    },
  };
  const app = await PlateSculpt.create(canvas, 'plane');
  results.backend = app.backend;
  results.slider = { '1k': slider(app, 31), '1M': slider(app, 999) };
  out.textContent = JSON.stringify(results, null, 2);
  out.dataset.done = 'true';
} catch (error) {
  out.textContent = `benchmark failed: ${error?.message ?? error}`;
  out.dataset.done = 'error';
}
