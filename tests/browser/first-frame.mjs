// Prints how long the demo page takes to its first drawn frame, from
// navigation, in headless Chromium on each backend: WebGPU on SwiftShader
// (the WebGPU-only module) and WebGL2 (its module). Three loads each, in
// fresh contexts (an empty cache); the budget is 2 s, and timings are
// printed, not asserted (they vary by machine). Run by `cargo xtask test`
// on dist/ (PLATE_SCULPT_DIST).
import { BACKENDS, WWW, launch, serve } from './harness.mjs';

const root = process.env.PLATE_SCULPT_DIST ?? WWW;
const server = await serve(root);
try {
  for (const backend of BACKENDS) {
    const browser = await launch(backend);
    try {
      const times = [];
      for (let run = 0; run < 3; run++) {
        const context = await browser.newContext();
        const page = await context.newPage();
        await page.addInitScript(() => {
          new MutationObserver((_, observer) => {
            if (document.getElementById('canvas')?.dataset.frames) {
              window.firstFrame = performance.now();
              observer.disconnect();
            }
          }).observe(document, { attributes: true, subtree: true, attributeFilter: ['data-frames'] });
        });
        await page.goto(`${server.url}index.html`);
        await page.waitForFunction(() => window.firstFrame, null, { timeout: 30_000 });
        times.push(await page.evaluate(() => window.firstFrame));
        await context.close();
      }
      times.sort((a, b) => a - b);
      console.log(`first frame on ${backend.name.padEnd(6)} (${backend.wasm}): ${times.map((t) => t.toFixed(0)).join(', ')} ms from navigation (median ${times[1].toFixed(0)} ms; budget 2000 ms)`);
    } finally {
      await browser.close();
    }
  }
} finally {
  await server.close();
}
