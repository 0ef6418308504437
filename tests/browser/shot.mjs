import { launch, serve, openPage, BACKENDS, clickCanvas, readouts } from './harness.mjs';
const server = await serve();
const browser = await launch(BACKENDS[0]);
try {
  const { page, problems } = await openPage(browser, server.url + 'index.html', { width: 1200, height: 1000 });
  await page.setInputFiles('#mesh-file', '/tmp/bunny.obj');
  await page.waitForTimeout(800);
  console.log(await page.locator('#status').textContent(), await page.locator('[role=alert]').textContent());
  await page.screenshot({ path: '/tmp/bunny1.png' });
  for (const [fx, fy] of [[0.45, 0.45], [0.55, 0.45], [0.55, 0.55], [0.45, 0.55]]) await clickCanvas(page, fx, fy);
  await page.keyboard.press('Enter');
  await page.waitForTimeout(500);
  console.log(await readouts(page), await page.locator('[role=alert]').textContent(), problems);
  await page.screenshot({ path: '/tmp/bunny2.png' });
} finally { await browser.close(); await server.close(); }
