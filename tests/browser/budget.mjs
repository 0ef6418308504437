// The budgets: what a first visit transfers, measured from what the browser
// actually fetched. The test server records every response; each page is
// loaded in a fresh browser context (an empty cache) until its first frame
// is drawn and the network is idle, and every response's body is gzipped at
// level 9, as a server would send it. One line per budget; the exit code is
// 1 when one is over. Run by `cargo xtask test` on dist/ (PLATE_SCULPT_DIST).
import zlib from 'node:zlib';
import { BACKENDS, WWW, launch, serve } from './harness.mjs';

const root = process.env.PLATE_SCULPT_DIST ?? WWW;

/** A documentation page with one figure, as an author writes it. */
const FIGURE = `<!doctype html>
<html lang="en">
<head>
  <meta charset="utf-8">
  <meta name="viewport" content="width=device-width, initial-scale=1">
  <title>A clamped plate</title>
  <script type="module" src="plate-sculpt.js"></script>
</head>
<body>
  <h1>A clamped plate</h1>
  <p>The paper's Figure 5c: an ellipse on a wave, pulled up with q = 200.</p>
  <plate-sculpt preset="fig5c" alt="An ellipse on a wave surface pulled up"></plate-sculpt>
</body>
</html>
`;

const demoDrawn = () => Number(document.getElementById('canvas')?.dataset.frames) > 0;
const figureDrawn = () => Number(document.querySelector('plate-sculpt')?.shadowRoot?.querySelector('canvas')?.dataset.frames) > 0;

const PAGES = [
  { name: 'demo page', file: 'index.html', drawn: demoDrawn },
  { name: 'one-element embed page', file: 'figure.html', drawn: figureDrawn },
];

/** Bytes, gzipped, per backend and page. */
const BUDGETS = {
  // The embed page's was 260 000 until wave 3's element features (the
  // stress view, the handle, the view keys, `src`, links on meshes) took
  // its wasm from 224 to 242 KB gzipped, then 275 000 until glTF as the web
  // ships it (.gltf, quantized, sparse) and the widget's boundary took it to
  // 250 KB, then 280 000 until the load brush and glTF's node frame took it
  // to 257 KB; docs/embedding.md has the figures.
  webgpu: { 'demo page': 300_000, 'one-element embed page': 290_000 },
  webgl2: { 'demo page': 900_000, 'one-element embed page': 900_000 },
};

const gzipped = (body) => zlib.gzipSync(body, { level: 9 }).length;
const grouped = (n) => String(n).replace(/\B(?=(\d{3})+(?!\d))/g, ' ');

const server = await serve(root, {}, '/', { 'figure.html': FIGURE });
let over = 0;
try {
  for (const backend of BACKENDS) {
    const browser = await launch(backend);
    try {
      for (const { name, file, drawn } of PAGES) {
        const context = await browser.newContext({ viewport: { width: 1000, height: 720 } });
        server.log.length = 0;
        const page = await context.newPage();
        await page.goto(`${server.url}${file}`);
        await page.waitForFunction(drawn, null, { timeout: 30_000 });
        await page.waitForLoadState('networkidle');
        const files = server.log.map(({ path, body }) => ({ path, bytes: gzipped(body) }));
        await context.close();
        const total = files.reduce((sum, f) => sum + f.bytes, 0);
        const wasm = files.filter((f) => f.path.endsWith('.wasm'));
        const glue = files.filter((f) => f.path.startsWith('pkg/') && f.path.endsWith('.js'));
        const rest = files.length - wasm.length - glue.length;
        const budget = BUDGETS[backend.name][name];
        const sum = (list) => grouped(list.reduce((s, f) => s + f.bytes, 0));
        const verdict = total <= budget ? 'within' : 'OVER';
        console.log(
          `budget ${backend.name.padEnd(6)} ${name.padEnd(22)} ${grouped(total).padStart(9)} B gzipped, ${verdict} ${grouped(budget)} B` +
            ` (${wasm.map((f) => f.path).join(', ')} ${sum(wasm)} B; glue ${sum(glue)} B; ${rest} other files ${grouped(total - wasm.concat(glue).reduce((s, f) => s + f.bytes, 0))} B)`,
        );
        if (total > budget) over++;
      }
    } finally {
      await browser.close();
    }
  }
} finally {
  await server.close();
}
if (over) {
  console.error(`${over} budget${over === 1 ? ' is' : 's are'} over`);
  process.exitCode = 1;
}
