// Runs tests/bench/ in headless Chromium (playwright-core, Debian's
// Chromium) and prints what it measured as JSON on stdout.
import { chromium } from 'playwright-core';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const context = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'rotmod-bench-')), {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const page = await context.newPage();
await page.goto(process.env.ROTMOD_URL);
await page.waitForFunction(() => window.__bench, null, { timeout: 300000 });
const out = await page.evaluate(() => window.__bench);
// The page itself: 1000 Monte Carlo runs of 90 min at 100 Hz with the
// STIM300 preset's noise, in the simulation workers (both cores).
if (process.env.ROTMOD_PAGE) {
  const site = await context.newPage();
  await site.goto(process.env.ROTMOD_PAGE);
  await site.waitForSelector('body[data-ready="true"]');
  await site.selectOption('#preset', 'stim300');
  await site.fill('#sim-runs', '1000');
  await site.fill('#sim-rate', '100');
  const before = await site.evaluate(() => Number(document.body.dataset.simulated || 0));
  const t0 = Date.now();
  await site.click('#sim-run');
  await site.waitForFunction((n) => Number(document.body.dataset.simulated || 0) > n, before, { timeout: 600000 });
  out.page_mc_1000 = (Date.now() - t0) / 1000;
  out.page_mc_status = await site.textContent('#sim-status');
}
console.log(JSON.stringify(out));
await context.close();
