// Prints how long the page takes to its first drawn frame, from navigation,
// in headless Chromium with WebGPU on SwiftShader: the budget is 2 s, and
// timings are printed, not asserted (they vary by machine). Run by
// `cargo xtask test` on dist/ (PLATE_SCULPT_DIST).
import { BACKENDS, WWW, launch, serve } from './harness.mjs';

const root = process.env.PLATE_SCULPT_DIST ?? WWW;
const server = await serve(root);
const browser = await launch(BACKENDS[0]);
try {
  const times = [];
  for (let run = 0; run < 3; run++) {
    const page = await browser.newPage();
    await page.addInitScript(() => {
      new MutationObserver((_, observer) => {
        if (document.getElementById('canvas')?.dataset.frames) {
          window.firstFrame = performance.now();
          observer.disconnect();
        }
      }).observe(document, { attributes: true, subtree: true, attributeFilter: ['data-frames'] });
    });
    await page.goto(`${server.url}index.html`);
    await page.waitForFunction(() => window.firstFrame);
    times.push(await page.evaluate(() => window.firstFrame));
    await page.close();
  }
  times.sort((a, b) => a - b);
  console.log(`first frame: ${times.map((t) => t.toFixed(0)).join(', ')} ms from navigation (median ${times[1].toFixed(0)} ms; budget 2000 ms)`);
} finally {
  await browser.close();
  await server.close();
}
