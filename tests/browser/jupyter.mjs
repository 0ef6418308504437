// plate_sculpt.Widget in JupyterLab, in Chromium with WebGPU (SwiftShader):
// a notebook makes Widget(preset="fig5c"); the view draws (its pixels are
// not blank) and reads m = 1.1375; a cell sets w.q = -120 and the view
// reads m = −0.6825; the view's force slider moved, a cell prints w.q and
// shows the slider's value; a cell asks for a PNG and one reads it back;
// w.boundary holds the preset's points, and half of them set from Python
// become the view's region.
// Every step's time is printed.
//
// PLATE_SCULPT_JUPYTER is the jupyter command of an environment holding
// jupyterlab, anywidget and the wheel (cargo xtask test makes it). The
// server runs on 127.0.0.1 with a token, its root a temporary folder with
// the notebook; nothing else is reached.
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import fs from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { WEBGPU, freePort, launch, shading, stepTimer } from './harness.mjs';

const JUPYTER = process.env.PLATE_SCULPT_JUPYTER;
if (!JUPYTER) throw new Error('PLATE_SCULPT_JUPYTER: the jupyter command of an environment with the wheel');

const CELLS = [
  'import plate_sculpt\nw = plate_sculpt.Widget(preset="fig5c")\nw',
  'w.q = -120',
  'print("q is", w.q)',
  'w.to_png("snapshot.png")',
  'import pathlib\nprint("png bytes", len(w.png), pathlib.Path("snapshot.png").read_bytes()[:8] == b"\\x89PNG\\r\\n\\x1a\\n")',
  'b = w.boundary\nw.boundary = b[::2]\nprint("boundary", len(b), len(b[::2]), all(len(p) == 3 for p in b))',
  'print("now", len(w.boundary))',
];

function notebook() {
  return {
    cells: CELLS.map((source, i) => ({ id: `cell-${i + 1}`, cell_type: 'code', execution_count: null, metadata: {}, outputs: [], source })),
    metadata: { kernelspec: { display_name: 'Python 3', language: 'python', name: 'python3' } },
    nbformat: 4,
    nbformat_minor: 5,
  };
}

const started = Date.now();
const step = stepTimer();


async function waitForServer(url, child) {
  for (let i = 0; i < 600; i++) {
    if (child.exitCode !== null) throw new Error(`jupyter lab exited with ${child.exitCode}`);
    try {
      if ((await fetch(url)).ok) return;
    } catch {
      // Not listening yet.
    }
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  throw new Error('jupyter lab did not start within a minute');
}

const root = await fs.mkdtemp(path.join(os.tmpdir(), 'plate-sculpt-jupyter-'));
await fs.writeFile(path.join(root, 'widget.ipynb'), JSON.stringify(notebook()));
const port = await freePort();
const token = `t${Math.random().toString(36).slice(2)}`;
const log = [];
const lab = spawn(JUPYTER, [
  'lab', '--no-browser', '--ip=127.0.0.1', `--port=${port}`, `--IdentityProvider.token=${token}`,
  `--ServerApp.root_dir=${root}`, '--LabApp.expose_app_in_browser=True',
  '--ServerApp.open_browser=False', '--LabApp.news_url=', '--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate',
  // Offline: no extension manager asking PyPI.
  '--LabApp.extension_manager=readonly',
  // (Containers and CI run as root; Jupyter refuses that unless told.)
  ...(process.getuid?.() === 0 ? ['--allow-root'] : []),
], { cwd: root, env: { ...process.env, ...Object.fromEntries(['JUPYTER_CONFIG_DIR', 'JUPYTER_RUNTIME_DIR', 'JUPYTERLAB_SETTINGS_DIR', 'JUPYTERLAB_WORKSPACES_DIR'].map((v) => [v, path.join(root, `.${v.toLowerCase()}`)])) }, stdio: ['ignore', 'pipe', 'pipe'] });
lab.stdout.on('data', (d) => log.push(String(d)));
lab.stderr.on('data', (d) => log.push(String(d)));

let browser;
/** The page, for the outputs printed when a step fails. */
let opened = null;
try {
  const base = `http://127.0.0.1:${port}`;
  await waitForServer(`${base}/api/status?token=${token}`, lab);
  step('jupyter lab started');
  browser = await launch(WEBGPU);
  const page = await browser.newPage({ viewport: { width: 1200, height: 1000 } });
  opened = page;
  page.setDefaultTimeout(60_000);
  const problems = [];
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  await page.goto(`${base}/lab/tree/widget.ipynb?token=${token}`);
  await page.waitForFunction((cells) => {
    const panel = window.jupyterapp?.shell.currentWidget;
    return panel?.sessionContext?.session?.kernel?.status === 'idle' && panel.content?.widgets?.length >= cells;
  }, CELLS.length, { timeout: 120_000 });
  step('JupyterLab open, the kernel idle');

  /** Runs cell `i` and waits for the kernel to be idle again. */
  const run = async (i) => {
    await page.evaluate(async (index) => {
      const panel = window.jupyterapp.shell.currentWidget;
      panel.content.activeCellIndex = index;
      await window.jupyterapp.commands.execute('notebook:run-cell');
    }, i);
    await page.waitForFunction((index) => {
      const panel = window.jupyterapp.shell.currentWidget;
      const cell = panel.content.widgets[index];
      return panel.sessionContext.session.kernel.status === 'idle' && cell.model.executionCount !== null;
    }, i);
  };
  /** What cell `i` printed, once it has (outputs may come after the reply). */
  const output = async (i) => {
    const text = (index) => window.jupyterapp.shell.currentWidget.content.widgets[index].node.querySelector('.jp-OutputArea-output')?.textContent ?? '';
    await page.waitForFunction(text, i, { timeout: 10_000 }).catch(() => {});
    return page.evaluate(text, i);
  };
  const element = page.locator('plate-sculpt');
  const m = () => element.locator('output[data-readout=m]').textContent();

  await run(0);
  // The view counts its frames on its canvas (data-frames), in the element's shadow root.
  await page.waitForFunction(() => Number(document.querySelector('plate-sculpt')?.shadowRoot?.querySelector('canvas')?.dataset.frames) > 0, null, { timeout: 90_000 });
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  step('cell 1: Widget(preset="fig5c") made and drawn');
  assert.equal(await m(), '1.1375', 'the view reads fig5c\'s m');
  // Not blank: the commonest colour (the background) is not all of it, and it has shading.
  const { colours, share } = shading(await element.locator('canvas').screenshot());
  assert.ok(colours >= 16, `the view is shaded (${colours} colours)`);
  assert.ok(share > 0.05, `the view shows a surface (${(share * 100).toFixed(1)} % of its pixels unlike the commonest colour)`);
  const backend = await page.evaluate(() => document.querySelector('plate-sculpt').value.backend);
  step(`pixels checked (${(share * 100).toFixed(1)} % drawn, ${backend})`);

  await run(1);
  await page.waitForFunction(() => document.querySelector('plate-sculpt').shadowRoot.querySelector('output[data-readout=m]').textContent === '-0.6825', null, { timeout: 30_000 })
    .catch(async () => assert.fail(`after w.q = -120 the view reads m = ${await m()}`));
  step('cell 2: w.q = -120 reached the view (m = -0.6825)');

  // The slider moved in the view: its input event, as a visitor's drag fires it.
  await element.locator('input[type=range]').evaluate((slider) => {
    slider.value = '37';
    slider.dispatchEvent(new Event('input', { bubbles: true, composed: true }));
    slider.dispatchEvent(new Event('change', { bubbles: true }));
  });
  // The model's change goes to the kernel as a comm message; a cell after it sees it.
  await new Promise((resolve) => setTimeout(resolve, 500));
  await run(2);
  assert.match(await output(2), /q is 37\.0/, 'Python sees the slider\'s q');
  step('the view\'s slider reached Python (w.q = 37.0)');

  await run(3);
  // The view answers once the kernel is idle; the next cell reads it.
  await new Promise((resolve) => setTimeout(resolve, 1000));
  await run(4);
  const answer = await output(4);
  const bytes = Number(/png bytes (\d+)/.exec(answer)?.[1] ?? 0);
  assert.ok(bytes > 1000 && / True/.test(answer), `the snapshot is a PNG (${answer.trim()})`);
  step(`cells 4-5: to_png() gave a ${bytes}-byte PNG`);

  // The boundary: the preset's points reach Python, and every other one of
  // them, set in Python, becomes the view's region.
  await run(5);
  const [, before, half, triples] = /boundary (\d+) (\d+) (\w+)/.exec(await output(5)) ?? [];
  assert.ok(Number(before) >= 3 && triples === 'True', `w.boundary holds the preset's points (${before}, triples ${triples})`);
  await page.waitForFunction((n) => document.querySelector('plate-sculpt').view.boundary().length === n, Number(half), { timeout: 30_000 })
    .catch(async () => assert.fail(`the view's boundary has ${await page.evaluate(() => document.querySelector('plate-sculpt').view.boundary().length)} points, not ${half}`));
  await new Promise((resolve) => setTimeout(resolve, 500));
  await run(6);
  assert.match(await output(6), new RegExp(`now ${half}\\b`), 'Python reads the boundary it set');
  step(`w.boundary: ${before} points read, ${half} set and drawn`);
  assert.deepEqual(problems, [], 'no page errors');
  console.log(`JupyterLab widget test passed in ${((Date.now() - started) / 1000).toFixed(1)} s`);
} catch (error) {
  console.error(log.join('').slice(-4000));
  const outputs = await opened?.evaluate(() => [...document.querySelectorAll('.jp-Cell')].map((c, i) => `cell ${i + 1}: ${c.querySelector('.jp-OutputArea')?.textContent ?? ''}`).join('\n')).catch(() => '');
  if (outputs) console.error(`the notebook's outputs:\n${outputs}`);
  throw error;
} finally {
  await browser?.close();
  lab.kill('SIGTERM');
  await new Promise((resolve) => (lab.exitCode !== null ? resolve() : lab.once('exit', resolve)));
  await fs.rm(root, { recursive: true, force: true });
}
