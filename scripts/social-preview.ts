/**
 * Makes public/social-preview.png, the picture a shared link shows (og:image): a screenshot of the lab
 * (embed.html?fig=lab) at 1200 × 630, taken in headless Chromium from a fresh build in a temporary folder.
 * Run: `npx tsx scripts/social-preview.ts` after changing how the lab looks.
 */
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { build, preview } from 'vite';

const root = join(import.meta.dirname, '..');
const outDir = mkdtempSync(join(tmpdir(), 'renh-preview-'));
const profile = mkdtempSync(join(tmpdir(), 'renh-chromium-'));
try {
  await build({ root, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  const server = await preview({
    root,
    build: { outDir },
    preview: { host: '127.0.0.1', port: 0 },
    logLevel: 'warn',
  });
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('vite preview did not report a URL');
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
    viewport: { width: 1200, height: 630 },
  });
  const page = await context.newPage();
  await page.goto(new URL('embed.html?fig=lab&le=60&az=20&r=20', url).href);
  await page.waitForSelector('#figure[data-ready="true"]', { timeout: 60_000 });
  // The three spheres and the error legend, without the readout's empty rows.
  await page.screenshot({
    path: join(root, 'public', 'social-preview.png'),
    clip: { x: 0, y: 0, width: 960, height: 420 },
  });
  await context.close();
  await server.close();
} finally {
  rmSync(outDir, { recursive: true, force: true });
  rmSync(profile, { recursive: true, force: true });
}
