// Runs www/bench.html in headless Chromium (WebGPU on SwiftShader) and
// prints its measurements. Used by `cargo xtask bench`; not a test.
import { BACKENDS, launch, serve } from './harness.mjs';
import { bunnyObj } from './bunny-obj.mjs';
import { writeFile } from 'node:fs/promises';

const server = await serve();
const browser = await launch(BACKENDS[0]);
try {
  const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
  // The bench page measures mesh files with the bunny handed in before it runs.
  await page.addInitScript((text) => { window.benchBunny = text; }, bunnyObj());
  await page.goto(`${server.url}bench.html`);
  await page.waitForSelector('#results[data-done]', { timeout: 300_000 });
  const text = await page.locator('#results').textContent();
  if ((await page.getAttribute('#results', 'data-done')) !== 'true') throw new Error(text);
  const results = JSON.parse(text);
  // `cargo xtask bench` prints the weights next to the native ones from this.
  if (process.env.PLATE_SCULPT_BENCH_JSON) await writeFile(process.env.PLATE_SCULPT_BENCH_JSON, text);
  console.log(`browser: ${results.userAgent}`);
  console.log(`backend for the slider runs: ${results.backend}`);
  console.log('boundary -> weights (wasm, median):');
  for (const [name, r] of Object.entries(results.weights)) {
    console.log(`  ${name.padEnd(14)} ${String(r.vertices).padStart(8)} vertices  ${r.ms.toFixed(2).padStart(8)} ms  ${r.nsPerVertex.toFixed(2).padStart(6)} ns/vertex`);
  }
  if (results.meshes) {
    console.log('mesh files (wasm, median):');
    for (const [name, ms] of Object.entries(results.meshes.import)) console.log(`  import ${name.padEnd(10)} ${ms.toFixed(1).padStart(8)} ms`);
    for (const [name, ms] of Object.entries(results.meshes.weights)) console.log(`  region weights ${name.padEnd(6)} ${ms.toFixed(2).padStart(8)} ms`);
    console.log(`  undo + redo of 100k of 1M vertices ${results.meshes.undoRedo100k.toFixed(1)} ms`);
  }
  console.log('exact plate in the solver worker (median; worker = its own clock, round trip = posted to answered):');
  for (const [name, r] of Object.entries(results.exact)) {
    console.log(`  ${name.padEnd(6)} ${String(r.vertices).padStart(8)} solve vertices  worker ${r.workerMs.toFixed(0).padStart(6)} ms  round trip ${r.roundTripMs.toFixed(0).padStart(6)} ms  answer taken ${r.finishMs.toFixed(1).padStart(6)} ms`);
  }
  console.log('large-deflection plate in the solver worker (median round trip):');
  for (const [name, r] of Object.entries(results.large)) {
    console.log(`  ${name.padEnd(6)} ${String(r.vertices).padStart(8)} solve vertices  ${r.roundTripMs.toFixed(0).padStart(6)} ms  (max ${r.max.toFixed(4)})`);
  }
  console.log('slider change (setForce + readouts, wasm):');
  for (const [name, r] of Object.entries(results.slider)) {
    console.log(`  ${name.padEnd(14)} ${String(r.vertices).padStart(8)} vertices  ${r.usPerChange.toFixed(2).padStart(8)} µs per change (region ${r.region})`);
  }
} finally {
  await browser.close();
  await server.close();
}
