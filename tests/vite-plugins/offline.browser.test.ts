/**
 * The offline edition (vite-plugins/offline.ts), built here into a temporary folder as
 * `npm run build:offline` builds it: one file and nothing else, which Chromium opens from file:// with
 * every figure drawn, the live numbers following the settings, the figures' worker running from a blob:
 * URL, no policy violation and no console error. And the plain build opened from disk (the run's site,
 * tests/support/global-setup.ts) shows the note saying how to serve it, which a served page never shows.
 */
import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, inject } from 'vitest';
import { LIVE } from '../../src/article/live.ts';
import { defaultState } from '../../src/state/params.ts';
import { OFFLINE_MODE, offlinePolicy, scriptHash } from '../../vite-plugins/offline.ts';
import { it } from '../support/page.ts';
import { scrollArticle } from '../support/scroll-article.ts';

let outDir = '';

beforeAll(async () => {
  outDir = mkdtempSync(join(tmpdir(), 'renh-offline-'));
  await build({
    mode: OFFLINE_MODE,
    logLevel: 'warn',
    build: { outDir, emptyOutDir: true, rolldownOptions: { checks: { pluginTimings: false } } },
  });
});
afterAll(() => rmSync(outDir, { recursive: true, force: true }));

/** The text of the offline file's one inline script. */
function inlineScript(html: string): string {
  const m = /<script type="module">([\s\S]*)<\/script>/.exec(html);
  if (!m?.[1]) throw new Error('the offline file has no inline module script');
  return m[1];
}

describe('the offline edition', () => {
  it('is one file that loads nothing from elsewhere, and its policy allows its script by hash', () => {
    expect(readdirSync(outDir)).toEqual(['index.html']);
    const html = readFileSync(join(outDir, 'index.html'), 'utf8');
    // The page's own tags, not the text of its inline script (whose embedding guide quotes a <script src>).
    const tags = html.replace(/(<script\b[^>]*>)[\s\S]*?<\/script>/g, '$1</script>');
    expect(tags).not.toMatch(/<(script|link|img)[^>]+(src|href)="(?!data:|#)/);
    expect(html).toContain(`content="${offlinePolicy(scriptHash(inlineScript(html)))}"`);
    // The note for the plain build opened from disk has no business here, nor has a font fallback.
    expect(html).not.toContain('file-note.js');
    expect(html).not.toMatch(/font\/(woff|ttf);|\.ttf\b/);
  });

  it('opens from file:// with every figure drawn, its worker on a blob: URL and no violation', async ({
    page,
  }) => {
    const workers: string[] = [];
    page.on('worker', (w) => workers.push(w.url()));
    await page.addInitScript(() => {
      const w = window as unknown as { __violations: string[] };
      w.__violations = [];
      document.addEventListener('securitypolicyviolation', (e) =>
        w.__violations.push(`${e.effectiveDirective} ${e.blockedURI}`),
      );
    });
    const url = pathToFileURL(join(outDir, 'index.html')).href;
    await scrollArticle(page, url);
    expect(await page.locator('.figure-message').allTextContents()).toEqual([]);
    expect(await page.evaluate(() => (window as unknown as { __violations: string[] }).__violations)).toEqual(
      [],
    );
    expect(workers.length).toBeGreaterThan(0);
    expect(workers.every((u) => u.startsWith('blob:'))).toBe(true);
    // KaTeX's fonts came from the file (a missing font leaves the fallback serif in its place).
    expect(await page.evaluate(() => document.fonts.check('16px KaTeX_Main'))).toBe(true);
    expect(await page.locator('#file-note').isVisible()).toBe(false);
  });

  it('computes its live numbers from the state in its URL, from file://', async ({ page }) => {
    const state = { ...defaultState(), le: 30, r: 40 };
    await page.goto(`${pathToFileURL(join(outDir, 'index.html')).href}?le=30&r=40`);
    const live = page.locator('output[data-live="max-error"]').first();
    await expect.poll(() => live.textContent()).toBe(LIVE['max-error']?.text(state));
  });
});

describe('the plain build opened from disk', () => {
  it('shows the note on how to serve it or where the offline file is', async ({ page, errors }) => {
    // The run's site (tests/support/global-setup.ts) is served from a folder that the preview names.
    const site = inject('siteDir');
    await page.goto(pathToFileURL(join(site, 'index.html')).href);
    const note = page.locator('#file-note');
    await expect.poll(() => note.isVisible()).toBe(true);
    expect(await note.textContent()).toMatch(/build:offline/);
    // What a file:// page logs for its blocked module and stylesheet is the browser's, not the page's.
    errors.splice(0, errors.length);
  });

  it('never shows the note when it is served', async ({ page }) => {
    await page.goto(new URL('index.html', inject('baseUrl')).href);
    await page.locator('[data-figure][data-ready="true"]').first().waitFor({ timeout: 60_000 });
    expect(await page.locator('#file-note').isVisible()).toBe(false);
  });
});
