// plate_sculpt.Widget in marimo (mo.ui.anywidget), in Chromium with WebGPU
// (SwiftShader): an app makes the widget for fig5c; the view draws (its
// pixels are not blank) and reads m = 1.1375. Every step's time is printed.
//
// PLATE_SCULPT_MARIMO is the marimo command of an environment holding
// marimo, anywidget and the wheel (cargo xtask test makes it). It serves on
// 127.0.0.1, the app in a temporary folder; nothing else is reached.
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import fs from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { WEBGPU, freePort, launch, shading, stepTimer } from './harness.mjs';

const MARIMO = process.env.PLATE_SCULPT_MARIMO;
if (!MARIMO) throw new Error('PLATE_SCULPT_MARIMO: the marimo command of an environment with the wheel');

const APP = `import marimo

app = marimo.App()


@app.cell
def _():
    import marimo as mo
    import plate_sculpt

    view = mo.ui.anywidget(plate_sculpt.Widget(preset="fig5c"))
    view
    return


if __name__ == "__main__":
    app.run()
`;

const started = Date.now();
const step = stepTimer();


const root = await fs.mkdtemp(path.join(os.tmpdir(), 'plate-sculpt-marimo-'));
await fs.writeFile(path.join(root, 'app.py'), APP);
const port = await freePort();
const log = [];
const server = spawn(MARIMO, ['run', 'app.py', '--headless', '--host', '127.0.0.1', '--port', String(port)], {
  cwd: root,
  env: { ...process.env, HOME: root, MARIMO_SERVER_SKIP_UPDATE_CHECK: '1' },
  stdio: ['ignore', 'pipe', 'pipe'],
});
server.stdout.on('data', (d) => log.push(String(d)));
server.stderr.on('data', (d) => log.push(String(d)));

let browser;
try {
  const url = `http://127.0.0.1:${port}/`;
  for (let i = 0; ; i++) {
    if (server.exitCode !== null) throw new Error(`marimo exited with ${server.exitCode}`);
    if (i > 600) throw new Error('marimo did not start within a minute');
    try {
      if ((await fetch(url)).ok) break;
    } catch {
      // Not listening yet.
    }
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  step('marimo run started');
  browser = await launch(WEBGPU);
  const page = await browser.newPage({ viewport: { width: 1200, height: 1000 } });
  page.setDefaultTimeout(90_000);
  const problems = [];
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  page.on('console', (message) => { if (message.type() === 'error') problems.push(`console: ${message.text()}`); });
  await page.goto(url);
  // marimo puts outputs in shadow roots: locators pierce them.
  const element = page.locator('plate-sculpt');
  const canvas = element.locator('canvas');
  await canvas.waitFor();
  for (let i = 0; !(Number(await canvas.getAttribute('data-frames')) > 0); i++) {
    if (i > 300) throw new Error(`the view drew no frame within 90 s (${await element.locator('.alert').textContent()}; ${await element.locator('.status').textContent()}; ${problems.join('; ')})`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  step('the app open, the widget drawn');
  assert.equal(await element.locator('output[data-readout=m]').textContent(), '1.1375', 'the view reads fig5c\'s m');
  // Not blank: the commonest colour (the background) is not all of it, and it has shading.
  const { colours, share } = shading(await canvas.screenshot());
  assert.ok(colours >= 16, `the view is shaded (${colours} colours)`);
  assert.ok(share > 0.05, `the view shows a surface (${(share * 100).toFixed(1)} % of its pixels unlike the commonest colour)`);
  step(`pixels checked (${(share * 100).toFixed(1)} % drawn), m = 1.1375`);
  assert.deepEqual(problems, [], 'no page errors');
  console.log(`marimo widget test passed in ${((Date.now() - started) / 1000).toFixed(1)} s`);
} catch (error) {
  console.error(log.join('').slice(-4000));
  throw error;
} finally {
  await browser?.close();
  server.kill('SIGTERM');
  await new Promise((resolve) => (server.exitCode !== null ? resolve() : server.once('exit', resolve)));
  await fs.rm(root, { recursive: true, force: true });
}
