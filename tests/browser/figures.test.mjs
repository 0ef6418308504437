// The paper's figures and the teaching views in the page, on WebGPU and on
// the WebGL2 fallback: presets from the menu and from the URL, the mapping
// inset, the deflection profile, the formulas and the colour map.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  BACKENDS, pageSuite, afterFrame, readouts, readoutTexts,
  clickCanvas, canvasPixels, changedFraction, setInput, canvas2d, changed2d, saveArtifact,
} from './harness.mjs';

for (const backend of BACKENDS) {
  describe(`figures on ${backend.name}`, () => {
    const suite = pageSuite(backend);

    const open = (suffix = '', size) => suite.open(`index.html${suffix}`, size);

    it('a figure chosen from the menu shows the table\'s numbers, and 5b and 5c look different', async () => {
      const page = await open();
      const menu = page.getByLabel('Paper figure', { exact: true });
      await afterFrame(page, () => menu.selectOption('fig5b'));
      assert.deepEqual(await readoutTexts(page).then(({ D, m }) => ({ D, m })), { D: '2.74725', m: '0.284375' });
      assert.equal(await page.getByLabel('Surface', { exact: true }).inputValue(), 'wave');
      assert.equal(await page.getByLabel("Young's modulus E value", { exact: true }).inputValue(), '30000');
      const b = await canvasPixels(page);
      await afterFrame(page, () => menu.selectOption('fig5c'));
      assert.equal((await readoutTexts(page)).m, '1.1375');
      await page.waitForFunction(() => location.hash.startsWith('#preset=fig5c&'));
      const c = await canvasPixels(page);
      assert.ok(changedFraction(b, c) > 0.02, 'the strong pull changes the picture');
      await afterFrame(page, () => menu.selectOption('fig5d'));
      assert.equal((await readoutTexts(page)).m, '-0.6825');
      assert.equal(await page.getByLabel('Force q value', { exact: true }).inputValue(), '-120');
    });

    it('a figure named in the URL loads with its parameters and warnings', async () => {
      const page = await open('#preset=fig4d');
      const r = await readoutTexts(page);
      assert.equal(r.m, '1.2');
      assert.equal(r.D, '1.30208');
      assert.ok(Number(r.region) > 500);
      assert.match(await page.locator('#warnings').textContent(), /non-physical/);
      assert.equal(await page.getByLabel("Poisson's ratio μ value", { exact: true }).inputValue(), '0.6');
      const bust = await open('#preset=fig6e');
      const rb = await readouts(bust);
      assert.ok(rb.region > 100 && rb.max > 0, JSON.stringify(rb));
      assert.equal(await bust.getByLabel('Force direction', { exact: true }).inputValue(), 'y');
      const undeformed = await open('#preset=fig5a');
      assert.deepEqual(await readouts(undeformed).then(({ m, max }) => ({ m, max })), { m: 0, max: 0 });
      const bad = await open('#preset=fig99');
      assert.match(await bad.locator('[role=alert]').textContent(), /cannot be shown, so here is the default one: the link names an unknown figure "fig99"/);
      assert.equal((await readouts(bad)).region, 0, 'the default scene stays');
    });

    it('the mapping inset and the profile draw, and follow the force when it changes sign', async () => {
      const page = await open('#preset=fig3');
      await saveArtifact(page, `${backend.name}-fig3-teaching.png`);
      for (const id of ['mapping-view', 'profile-view', 'formulas']) {
        assert.equal(await page.locator(`#${id}`).isVisible(), true, `${id} is shown on a wide screen`);
      }
      const mapping = await canvas2d(page, 'mapping');
      const profile = await canvas2d(page, 'profile');
      assert.ok(mapping.painted > 0.1 * mapping.total, `inset painted ${mapping.painted} of ${mapping.total}`);
      assert.ok(profile.painted > 0.02 * profile.total, `profile painted ${profile.painted} of ${profile.total}`);
      assert.match(await page.locator('#formula-m').textContent(), /= 100 \/ \(64 × 0\.915751\) = 1\.70625$/);
      await afterFrame(page, () => setInput(page, 'Force q value', -100));
      assert.match(await page.locator('#formula-m').textContent(), /= -1\.70625$/);
      assert.ok(changed2d(mapping, await canvas2d(page, 'mapping')) > 0.02, 'the disk turns from warm to cool');
      assert.ok(changed2d(profile, await canvas2d(page, 'profile')) > 0.005, 'the profile flips');
    });

    it('the inset follows the boundary while it is drawn', async () => {
      const page = await open();
      await clickCanvas(page, 0.4, 0.65);
      await clickCanvas(page, 0.62, 0.65);
      const two = await canvas2d(page, 'mapping');
      await clickCanvas(page, 0.5, 0.35);
      const three = await canvas2d(page, 'mapping');
      assert.ok(three.painted > 2 * two.painted, 'three points make a region to map, before closing');
      await page.keyboard.press('Enter');
      assert.ok((await readouts(page)).region > 0);
    });

    it('colour by displacement shows a legend and recolours the surface', async () => {
      const page = await open('#preset=fig3');
      const tinted = await canvasPixels(page);
      await afterFrame(page, () => page.getByLabel('Colour by displacement').check());
      assert.equal(await page.locator('#legend').isVisible(), true);
      assert.match(await page.locator('#legend').textContent(), /\|m\| = 1\.70625/);
      assert.ok(changedFraction(tinted, await canvasPixels(page)) > 0.2, 'the whole surface is recoloured');
    });

    it('the teaching views start hidden on a small screen', async () => {
      const page = await open('#preset=fig3', { width: 420, height: 800 });
      for (const id of ['show-mapping', 'show-profile', 'show-formulas']) {
        assert.equal(await page.locator(`#${id}`).isChecked(), false, id);
      }
      assert.equal(await page.locator('#mapping-view').isVisible(), false);
    });

    it('the sphere, the torus and the bust render', async () => {
      const page = await open();
      let last = await canvasPixels(page);
      for (const name of ['sphere', 'torus', 'bust']) {
        await afterFrame(page, () => page.getByLabel('Surface', { exact: true }).selectOption(name));
        const shot = await canvasPixels(page);
        assert.ok(changedFraction(last, shot) > 0.05, `${name} looks different`);
        last = shot;
      }
    });
  });
}
