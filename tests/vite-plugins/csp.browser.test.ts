/**
 * The Content-Security-Policy of vite-plugins/csp.ts, sent as an HTTP header by a proxy in front of the built
 * site (as a host would send it): the article scrolled through (every figure mounted, its worker started)
 * and every embed load with no policy violation and no console error; both pages carry the same policy
 * as a <meta>, and the README gives hosts the same header.
 */
import { readFileSync } from 'node:fs';
import { createServer, request, type Server } from 'node:http';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { CONTENT_SECURITY_POLICY } from '../../vite-plugins/csp.ts';
import { FIGURE_NAMES } from '../../src/figures/names.ts';
import { collectErrors, openFigure, useBrowser } from '../support/browser.ts';
import { scrollArticle } from '../support/scroll-article.ts';

const browser = useBrowser();

let server: Server | undefined;
let base = '';

/** A proxy to the test site that adds the policy header to every response. */
beforeAll(async () => {
  const site = new URL(inject('baseUrl'));
  server = createServer((req, res) => {
    const upstream = request(
      new URL(req.url ?? '/', site),
      { method: req.method, headers: { ...req.headers, host: site.host } },
      (r) => {
        res.writeHead(r.statusCode ?? 502, {
          ...r.headers,
          'content-security-policy': CONTENT_SECURITY_POLICY,
        });
        r.pipe(res);
      },
    );
    upstream.on('error', () => res.writeHead(502).end());
    req.pipe(upstream);
  });
  await new Promise<void>((resolve) => server?.listen(0, '127.0.0.1', resolve));
  const address = server.address();
  if (address === null || typeof address === 'string') throw new Error('the proxy has no port');
  base = `http://127.0.0.1:${address.port}/`;
});
afterAll(() => new Promise<void>((resolve) => (server ? server.close(() => resolve()) : resolve())));

/** A page that records every securitypolicyviolation event (document and workers report to the page). */
async function watchedPage(): Promise<{ page: Page; errors: string[]; violations: () => Promise<string[]> }> {
  const page = await browser().context.newPage();
  const errors = collectErrors(page);
  await page.addInitScript(() => {
    const w = window as unknown as { __violations: string[] };
    w.__violations = [];
    document.addEventListener('securitypolicyviolation', (e) =>
      w.__violations.push(`${e.effectiveDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`),
    );
  });
  const violations = () =>
    page.evaluate(() => (window as unknown as { __violations: string[] }).__violations);
  return { page, errors, violations };
}

describe('Content-Security-Policy', () => {
  it('is sent by the proxy, and the watch sees an inline script it blocks (the check can fail)', async () => {
    const { page, errors, violations } = await watchedPage();
    const response = await page.goto(new URL('embed.html?fig=table1', base).href);
    expect(response?.headers()['content-security-policy']).toBe(CONTENT_SECURITY_POLICY);
    await page.waitForSelector('#figure[data-ready="true"]');
    await page.evaluate(() => {
      const s = document.createElement('script');
      s.textContent = 'window.__ran = 1';
      document.body.append(s);
    });
    // Reported twice: the header's policy and the <meta>'s both block it.
    const inline: unknown = expect.stringMatching(/^script-src-elem inline /);
    await expect.poll(violations).toEqual([inline, inline]);
    expect(await page.evaluate(() => (window as unknown as { __ran?: number }).__ran)).toBeUndefined();
    expect(errors.some((e) => /Content Security Policy/.test(e))).toBe(true);
    await page.close();
  });

  it('both built pages carry it as a <meta>, no font is inlined, and the README gives it as the header', async () => {
    for (const name of ['index.html', 'embed.html']) {
      const html = await (await fetch(new URL(name, inject('baseUrl')))).text();
      const meta = /<meta http-equiv="Content-Security-Policy" content="([^"]+)">/.exec(html)?.[1];
      expect(meta?.replaceAll('&#39;', "'")).toBe(CONTENT_SECURITY_POLICY);
      expect(html).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/); // no inline script
    }
    // Fonts are files (font-src 'self'), and the article still preloads the two it uses most.
    const index = await (await fetch(new URL('index.html', inject('baseUrl')))).text();
    for (const font of ['Main-Regular', 'Math-Italic'])
      expect(index).toMatch(
        new RegExp(`<link rel="preload" as="font" [^>]*href="./assets/KaTeX_${font}-[\\w-]+\\.woff2">`),
      );
    const sheets = [...index.matchAll(/<link rel="stylesheet" crossorigin href="([^"]+)">/g)].map(
      (m) => m[1] ?? '',
    );
    const css = await Promise.all(
      sheets.map(async (h) => (await fetch(new URL(h, inject('baseUrl')))).text()),
    );
    // KaTeX_Size3, the font small enough that Vite would inline it, is a file.
    expect(css.join('\n')).toMatch(
      /font-family:KaTeX_Size3;[^}]*src:url\(\.\/KaTeX_Size3-Regular-[\w-]+\.woff2\)/,
    );
    expect(css.join('\n')).not.toMatch(/url\(["']?data:/);
    const readme = readFileSync(join(import.meta.dirname, '..', '..', 'README.md'), 'utf8');
    expect(readme).toContain(`Content-Security-Policy: ${CONTENT_SECURITY_POLICY}`);
  });

  it('the article, scrolled through, loads every figure with no violation or console error', async () => {
    const { page, errors, violations } = await watchedPage();
    await scrollArticle(page, new URL('index.html?le=120&unknown=1', base).href);
    // The slow live numbers (and the worker's sweeps) finish after the figures are ready.
    await expect
      .poll(() => page.locator('output[data-live]').allTextContents(), { timeout: 30_000 })
      .toSatisfy((texts: string[]) => texts.length > 20 && texts.every((t) => t !== ''));
    await page.locator('#url-notes summary').click();
    await page.waitForTimeout(500);
    expect(await page.locator('[data-figure]:not([data-ready="true"])').count()).toBe(0);
    expect(await violations()).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('every embed loads with no violation or console error', async () => {
    const { page, errors, violations } = await watchedPage();
    const seen: string[] = [];
    for (const fig of FIGURE_NAMES) {
      await openFigure(page, base, `fig=${fig}`);
      seen.push(...(await violations()).map((v) => `${fig}: ${v}`));
    }
    expect(seen).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });
});
