// Sharing and embedding, on WebGPU and on WebGL2: links that reproduce a
// scene, Copy link, malformed links, embed.html with two elements and one
// destroyed, a sub-path under a strict Content-Security-Policy, keyboard-only
// use, touch, a narrow screen, and a browser with no GPU API at all. Where
// the test runner names a dist/ folder (PLATE_SCULPT_DIST), the built
// product is what is served.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';
import {
  BACKENDS, WEBGL2, WWW, pageSuite, serve, afterFrame, readouts, readoutTexts,
  clickCanvas, canvasPixels, changedFraction, setInput,
} from './harness.mjs';

const ROOT = process.env.PLATE_SCULPT_DIST ?? WWW;
const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'";
const TRIANGLE = [[0.4, 0.65], [0.62, 0.65], [0.5, 0.35]];

for (const backend of BACKENDS) {
  describe(`sharing and embedding on ${backend.name}`, () => {
    const suite = pageSuite(backend, ROOT);

    const open = (suffix = '', size) => suite.open(`index.html${suffix}`, size);

    async function settledHash(page) {
      // The page writes the link 200 ms after the last change.
      await page.waitForTimeout(400);
      return page.evaluate(() => location.hash);
    }

    it('a link reproduces the scene: boundary, parameters, camera and views', async () => {
      const page = await open();
      for (const [fx, fy] of TRIANGLE) await clickCanvas(page, fx, fy);
      await page.keyboard.press('Enter');
      await setInput(page, "Young's modulus E value", 20000);
      await setInput(page, 'Force q value', -50);
      await page.getByLabel('Force direction').selectOption('normal');
      await page.getByLabel('Colour by displacement').check();
      await page.locator('#canvas').scrollIntoViewIfNeeded();
      const box = await page.locator('#canvas').boundingBox();
      await afterFrame(page, async () => {
        await page.mouse.move(box.x + box.width * 0.9, box.y + box.height * 0.5);
        await page.mouse.down();
        await page.mouse.move(box.x + box.width * 0.8, box.y + box.height * 0.45, { steps: 4 });
        await page.mouse.up();
      });
      const hash = await settledHash(page);
      assert.match(hash, /^#surface=plane&pts=[^&]+&closed=1&E=20000&nu=0\.3&h=0\.1&q=-50&dir=normal&cam=[^&]+&views=mapping,profile,formulas,colours$/);
      const before = await readoutTexts(page);
      const shot = await canvasPixels(page);

      const copy = await open(hash);
      assert.deepEqual(await readoutTexts(copy), before);
      assert.equal(await copy.getByLabel('Force direction').inputValue(), 'normal');
      assert.equal(await copy.getByLabel('Colour by displacement').isChecked(), true);
      assert.equal(await copy.locator('[role=alert]').isVisible(), false);
      // Same camera, same colours: the picture matches but for sub-pixel edges.
      assert.ok(changedFraction(shot, await canvasPixels(copy)) < 0.02, 'the same picture');
    });

    it('Copy link puts a link on the clipboard that opens the same scene', async () => {
      const context = await suite.browser.newContext({ viewport: { width: 1000, height: 720 } });
      await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: suite.server.url });
      const page = await context.newPage();
      await page.goto(`${suite.server.url}index.html#preset=fig5d`);
      await page.waitForSelector('#canvas[data-frames]');
      await setInput(page, 'Thickness h value', 0.12);
      await page.getByRole('button', { name: 'Copy link' }).click();
      await page.waitForFunction(() => /Link copied/.test(document.getElementById('status').textContent));
      const url = await page.evaluate(() => navigator.clipboard.readText());
      assert.match(url, /#preset=fig5d&.*h=0\.12/);
      const again = await context.newPage();
      await again.goto(url);
      await again.waitForSelector('#canvas[data-frames]');
      assert.deepEqual(await readoutTexts(again), await readoutTexts(page));
      await context.close();
    });

    it('a malformed link says so and shows the default scene; unknown keys only warn', async () => {
      const bad = await open('#surface=torus&E=abc&pts=0,0;1,0;0,1');
      assert.match(await bad.locator('[role=alert]').textContent(), /cannot be shown, so here is the default one: the link's scene has a bad E: "abc" is not a number/);
      const { D, m, max, region } = await readouts(bad);
      assert.deepEqual({ D, m, max, region }, { D: 0.915751, m: 1.70625, max: 0, region: 0 });
      // No region: the exact plate's readouts are empty.
      assert.equal((await readoutTexts(bad)).exact, '');
      assert.equal(await bad.getByLabel('Surface', { exact: true }).inputValue(), 'plane');
      const odd = await open('#q=50&sparkle=1');
      assert.match(await odd.locator('[role=alert]').textContent(), /ignored: ignored the unknown key "sparkle"/);
      assert.equal((await readoutTexts(odd)).m, '0.853125');
      const hostile = await open('#preset=%3Cimg%20src=x%20onerror=alert(1)%3E');
      assert.match(await hostile.locator('[role=alert]').textContent(), /unexpected character/);
      assert.equal(await hostile.locator('[role=alert] img').count(), 0, 'nothing from the link becomes HTML');
    });

    it('keyboard only: Tab reaches the force slider and the arrows change m', async () => {
      const page = await open('#preset=fig3');
      const before = (await readouts(page)).m;
      let focused = '';
      for (let i = 0; i < 40 && focused !== 'q'; i++) {
        await page.keyboard.press('Tab');
        focused = await page.evaluate(() => document.activeElement?.id ?? '');
      }
      assert.equal(focused, 'q', 'Tab reaches the force slider');
      const outline = await page.evaluate(() => getComputedStyle(document.activeElement).outlineStyle);
      assert.notEqual(outline, 'none', 'the focus is visible');
      await afterFrame(page, () => page.keyboard.press('ArrowRight'));
      const after = (await readouts(page)).m;
      assert.ok(after > before, `m went from ${before} to ${after}`);
      // The canvas takes keys too: focus it and orbit with the arrows.
      await page.locator('#canvas').focus();
      const shot = await canvasPixels(page);
      await afterFrame(page, () => page.keyboard.press('ArrowLeft'));
      assert.ok(changedFraction(shot, await canvasPixels(page)) > 0.01, 'arrow keys orbit the focused view');
      assert.match(await page.locator('#canvas').getAttribute('aria-label'), /^3D view of plane: a closed region of \d+ vertices is displaced along z/);
    });

    it('touch: taps place points, a long press closes, a pinch zooms', async () => {
      const page = await open();
      const box = await page.locator('#canvas').boundingBox();
      const touch = (type, id, fx, fy) => page.dispatchEvent('#canvas', type, {
        pointerId: id, pointerType: 'touch', isPrimary: id === 1, bubbles: true,
        clientX: box.x + fx * box.width, clientY: box.y + fy * box.height,
      });
      for (const [fx, fy] of TRIANGLE) {
        await touch('pointerdown', 1, fx, fy);
        await touch('pointerup', 1, fx, fy);
      }
      assert.match(await page.locator('#status').textContent(), /^3 points placed/);
      await afterFrame(page, async () => {
        await touch('pointerdown', 1, 0.9, 0.9);
        await page.waitForTimeout(800);
        await touch('pointerup', 1, 0.9, 0.9);
      });
      assert.ok((await readouts(page)).region > 100, 'the long press closed the boundary');
      const shot = await canvasPixels(page);
      await afterFrame(page, async () => {
        await touch('pointerdown', 1, 0.45, 0.5);
        await touch('pointerdown', 2, 0.55, 0.5);
        await touch('pointermove', 2, 0.75, 0.5);
        await touch('pointerup', 1, 0.45, 0.5);
        await touch('pointerup', 2, 0.75, 0.5);
      });
      assert.ok(changedFraction(shot, await canvasPixels(page)) > 0.05, 'the pinch zoomed');
      assert.ok((await readouts(page)).region > 100, 'and placed no point');
    });

    it('reads at 320 pixels wide', async () => {
      const page = await open('#preset=fig3', { width: 320, height: 640 });
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth);
      assert.ok(overflow <= 320, `the page is ${overflow} px wide`);
      const canvas = await page.locator('#canvas').boundingBox();
      assert.ok(canvas.width >= 280, 'the view keeps the width');
    });

    it('follows a dark or light colour scheme, and keeps its look on a new GPU device', async () => {
      const page = await open('#preset=fig3');
      const background = () => page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor);
      const near = (pixel, want) => pixel.every((v, i) => Math.abs(v - want[i]) <= 2);
      assert.equal(await background(), 'rgb(244, 245, 247)');
      assert.deepEqual((await canvasPixels(page)).at(12, 12), [231, 235, 240]);
      await afterFrame(page, () => page.emulateMedia({ colorScheme: 'dark' }));
      assert.equal(await background(), 'rgb(21, 26, 34)');
      const dark = (await canvasPixels(page)).at(12, 12);
      assert.ok(near(dark, [32, 37, 47]), `a dark canvas background: ${dark}`);
      await afterFrame(page, () => page.getByLabel('Colour by displacement').check());
      const shot = await canvasPixels(page);
      await page.evaluate(() => window.plateSculpt.simulateDeviceLoss());
      await page.waitForFunction(() => /has been restored/.test(document.querySelector('[role=alert]').textContent), null, { timeout: 20_000 });
      await afterFrame(page, () => setInput(page, 'Force q', 100));
      assert.ok(changedFraction(shot, await canvasPixels(page)) < 0.001, 'dark and coloured by displacement on the new device too');
      await afterFrame(page, () => page.emulateMedia({ colorScheme: 'light' }));
      assert.deepEqual((await canvasPixels(page)).at(12, 12), [231, 235, 240]);
    });

    it('embed.html shows both elements, and destroying one leaves the other running', async () => {
      const page = await suite.open('embed.html', {
        ready: () => ['first', 'second'].every((id) => document.getElementById(id).view && document.getElementById(id).dataset.backend),
      });
      const frames = (id) => page.evaluate((i) => Number(document.getElementById(i).shadowRoot.querySelector('canvas').dataset.frames ?? 0), id);
      assert.equal(await page.getAttribute('#first', 'data-backend'), backend.name);
      const m = () => page.evaluate(() => document.getElementById('first').shadowRoot.querySelector('output.m').textContent);
      assert.equal(await m(), '1.1375');
      assert.equal(await page.evaluate(() => document.getElementById('second').view.readouts().m), 1.70625);
      for (const id of ['#first', '#second']) {
        const shot = await page.locator(id).locator('canvas').screenshot();
        assert.ok(shot.length > 5000, `${id} drew something`);
      }
      await page.getByRole('button', { name: 'Remove this figure' }).click();
      assert.equal(await page.locator('#second').count(), 0);
      const before = await frames('first');
      await page.evaluate(() => {
        const slider = document.getElementById('first').shadowRoot.querySelector('input[type=range]');
        slider.value = '-120';
        slider.dispatchEvent(new Event('input'));
      });
      await page.waitForFunction((n) => Number(document.getElementById('first').shadowRoot.querySelector('canvas').dataset.frames) > n, before);
      assert.equal(await m(), '-0.6825', 'the first figure still runs after the second was destroyed');
    });

    it('works from a sub-path under a strict Content-Security-Policy', async () => {
      const strict = await serve(ROOT, { 'content-security-policy': CSP }, '/course/notes/demo/');
      try {
        for (const file of ['index.html#preset=fig4c', 'embed.html']) {
          const page = await suite.browser.newPage();
          const problems = [];
          page.on('console', (msg) => {
            if (msg.type() === 'error' || /Content Security Policy/i.test(msg.text())) problems.push(msg.text());
          });
          page.on('pageerror', (e) => problems.push(e.message));
          await page.addInitScript(() => {
            window.violations = [];
            document.addEventListener('securitypolicyviolation', (e) => window.violations.push(`${e.violatedDirective}: ${e.blockedURI}`));
          });
          await page.goto(`${strict.url}${file}`);
          if (file.startsWith('index')) {
            await page.waitForSelector('#canvas[data-frames]');
            assert.equal((await readoutTexts(page)).m, '0.853125');
          } else {
            await page.waitForFunction(() => document.getElementById('first')?.dataset.backend);
          }
          assert.deepEqual(await page.evaluate(() => window.violations), [], `${file}: no CSP violations`);
          assert.deepEqual(problems, [], `${file}: no console errors`);
          await page.close();
        }
      } finally {
        await strict.close();
      }
    });
  });
}

describe('a browser without WebGPU or WebGL2', () => {
  it('says so in place of the canvas; an element keeps its poster and fires error no-gpu', async () => {
    const server = await serve(ROOT);
    const browser = await chromium.launch({
      executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
      args: [...WEBGL2.args, '--disable-3d-apis', '--disable-webgl'],
    });
    try {
      const page = await browser.newPage();
      await page.goto(`${server.url}index.html`);
      await page.waitForSelector('.no-gpu', { timeout: 30_000 });
      assert.match(await page.locator('.no-gpu').textContent(), /The 3D view cannot start/);
      assert.match(await page.locator('[role=alert]').textContent(), /cannot start/);
      assert.equal(await page.locator('#canvas').count(), 0, 'the message takes the place of the canvas');
      // An element keeps its poster, says why below it, and tells the page.
      const embed = await browser.newPage();
      await embed.addInitScript(() => {
        window.errors = [];
        document.addEventListener('error', (e) => { if (e.target.id === 'first') window.errors.push(e.detail); }, true);
      });
      await embed.goto(`${server.url}embed.html`);
      const first = embed.locator('#first');
      await first.locator('.no-gpu').waitFor({ timeout: 30_000 });
      assert.match(await first.locator('.no-gpu').textContent(), /The 3D view cannot start/);
      assert.match(await first.locator('[role=alert]').textContent(), /cannot start/);
      assert.equal(await first.locator('.poster').isVisible(), true, 'the poster stays');
      assert.ok(await first.locator('.poster').evaluate((img) => img.complete && img.naturalWidth > 0), 'and is loaded');
      assert.equal(await first.locator('.poster').getAttribute('alt'), await embed.getAttribute('#first', 'alt'), 'with the alt text');
      const errors = await embed.evaluate(() => window.errors);
      assert.equal(errors.length, 1);
      assert.equal(errors[0].type, 'no-gpu');
      assert.match(errors[0].message, /The 3D view cannot start/);
    } finally {
      await browser.close();
      await server.close();
    }
  });
});
