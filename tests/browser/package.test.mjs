// The npm package (dist/package/, written by `cargo xtask dist`) as a docs
// author meets it: packed with `npm pack`, installed offline from the
// tarball into a scratch project in a temporary folder that has never seen
// the repository, resolved by its name through its `exports` as Node
// resolves them, type-checked against its declarations, and imported by a
// page served from the scratch folder alone, where a PlateSculptView and a
// <plate-sculpt> element draw on each backend.
import { describe, it, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { BACKENDS, launch, serve, trackModules } from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const DIST = process.env.PLATE_SCULPT_DIST;
const skip = DIST ? false : 'needs dist/ (cargo xtask dist; cargo xtask test sets PLATE_SCULPT_DIST)';

/** What a docs author's page writes: an import map for the package's name, then plain module code. */
const page = (entry) => `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>A page that installed plate-sculpt</title>
<link rel="icon" href="data:,">
<script type="importmap">{ "imports": { "plate-sculpt": "${entry}" } }</script>
<script type="module" src="app.js"></script>
</head><body>
<canvas id="canvas" style="width: 480px; height: 320px"></canvas>
<plate-sculpt id="fig" preset="fig5c" loading="eager" height="240"></plate-sculpt>
</body></html>`;

const APP = `import { PlateSculptView, PlateSculptElement } from 'plate-sculpt';
window.defined = customElements.get('plate-sculpt') === PlateSculptElement;
window.view = await PlateSculptView.create(document.getElementById('canvas'), { preset: 'fig3' });
`;

const CHECK = `import { PlateSculptView, PlateSculptElement, type Readouts, type SceneValue } from 'plate-sculpt';
export async function use(canvas: HTMLCanvasElement): Promise<number> {
  const view = await PlateSculptView.create(canvas, { preset: 'fig3' });
  const r: Readouts = view.readouts();
  const element = document.querySelector('plate-sculpt');
  const value: SceneValue | null = element instanceof PlateSculptElement ? element.value : null;
  return r.m + (value?.plate.q ?? 0) + PlateSculptView.liveDevices;
}
`;

function drawnShare(png) {
  const [r, g, b] = png.data;
  let other = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (Math.abs(png.data[i] - r) + Math.abs(png.data[i + 1] - g) + Math.abs(png.data[i + 2] - b) > 30) other++;
  }
  return other / (png.width * png.height);
}

describe('the npm package, installed from its tarball', { skip }, () => {
  let scratch;
  let entry;

  before(() => {
    scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'plate-sculpt-package-'));
    const run = (command, args, cwd) => execFileSync(command, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
    const tarball = run('npm', ['pack', '--pack-destination', scratch, '--silent'], path.join(DIST, 'package')).trim().split('\n').pop();
    fs.writeFileSync(path.join(scratch, 'package.json'), JSON.stringify({ name: 'docs-site', private: true }));
    run('npm', ['install', '--offline', '--no-audit', '--no-fund', path.join(scratch, tarball)], scratch);
    // The name resolves through the package's exports, as Node (and bundlers) resolve it.
    fs.writeFileSync(path.join(scratch, 'resolve.mjs'), "for (const n of ['plate-sculpt', 'plate-sculpt/plate-sculpt.css', 'plate-sculpt/package.json']) console.log(import.meta.resolve(n));");
    const [main, css, manifest] = run('node', ['resolve.mjs'], scratch).trim().split('\n').map((u) => fileURLToPath(u));
    entry = `./${path.relative(scratch, main).split(path.sep).join('/')}`;
    assert.ok(fs.existsSync(css), 'the stylesheet is exported');
    const json = JSON.parse(fs.readFileSync(manifest, 'utf8'));
    assert.equal(json.type, 'module');
    assert.match(json.version, /^\d+\.\d+\.\d+/);
    fs.writeFileSync(path.join(scratch, 'index.html'), page(entry));
    fs.writeFileSync(path.join(scratch, 'app.js'), APP);
    fs.writeFileSync(path.join(scratch, 'check.ts'), CHECK);
  });

  after(() => {
    if (scratch) fs.rmSync(scratch, { recursive: true, force: true });
  });

  it('holds what its package.json lists, and its declarations type-check from the name', (t) => {
    const installed = path.join(scratch, 'node_modules/plate-sculpt');
    const json = JSON.parse(fs.readFileSync(path.join(installed, 'package.json'), 'utf8'));
    assert.equal(json.name, 'plate-sculpt');
    assert.deepEqual(Object.keys(json.exports['.']), ['types', 'default'], 'types first: the first matching condition wins');
    for (const file of [...json.files, 'README.md']) assert.ok(fs.existsSync(path.join(installed, file)), `${file} is in the package`);
    assert.equal(entry, './node_modules/plate-sculpt/plate-sculpt.js');
    const tsc = path.resolve(here, '../../xtask/node_modules/.bin/tsc');
    if (!fs.existsSync(tsc)) {
      t.diagnostic('TypeScript is not installed (cargo xtask test installs it): the type check is left out');
      return;
    }
    execFileSync(tsc, ['--noEmit', '--strict', '--target', 'es2022', '--module', 'es2022', '--moduleResolution', 'bundler', '--lib', 'es2022,esnext.disposable,dom', 'check.ts'], { cwd: scratch, stdio: 'pipe' });
  });

  for (const backend of BACKENDS) {
    it(`draws a view and an element on ${backend.name}`, async () => {
      const server = await serve(scratch);
      const browser = await launch(backend);
      try {
        const tab = await browser.newPage({ viewport: { width: 1000, height: 720 } });
        tab.setDefaultTimeout(30_000);
        const problems = [];
        tab.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
        tab.on('pageerror', (e) => problems.push(e.message));
        const modules = trackModules(tab);
        await tab.goto(`${server.url}index.html`);
        await tab.waitForFunction(() => Number(document.getElementById('canvas').dataset.frames) > 0
          && Number(document.getElementById('fig').shadowRoot?.querySelector('canvas')?.dataset.frames) > 0);
        assert.equal(await tab.evaluate(() => window.defined), true, 'importing the package defines <plate-sculpt>');
        assert.equal(await tab.evaluate(() => window.view.module), backend.module);
        assert.equal(await tab.evaluate(() => window.view.readouts().m), 1.70625);
        assert.equal(await tab.getAttribute('#fig', 'data-backend'), backend.name);
        assert.equal(await tab.evaluate(() => document.getElementById('fig').value.m), 1.1375);
        for (const canvas of [tab.locator('#canvas'), tab.locator('#fig').locator('canvas')]) {
          const share = drawnShare(PNG.sync.read(await canvas.screenshot()));
          assert.ok(share > 0.05, `a surface is drawn (${(100 * share).toFixed(0)} % of the canvas)`);
        }
        assert.deepEqual([...new Set(modules)], [backend.wasm], `the ${backend.module} module, from the package`);
        assert.deepEqual(problems, []);
      } finally {
        await browser.close();
        await server.close();
      }
    });
  }
});
