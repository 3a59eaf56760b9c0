/**
 * Page-load benchmark of the built article in headless Chromium: time to the first figure ready, time to
 * every figure ready (scrolling each into view, as a reader would), and the JavaScript loaded before the
 * first figure was ready, gzip-compressed. Budgets: 1 s, 3 s, 250 kB.
 */
import { pathToFileURL } from 'node:url';
import { gzipSync } from 'node:zlib';
import type { Page } from 'playwright-core';
import { withSite } from './site-server.ts';

/** One page load: the timings and the gzip size of the JS that arrived before the first figure. */
async function loadOnce(
  page: Page,
  url: string,
): Promise<{ first: number; all: number; jsBeforeFirst: number; waits: Map<string, number> }> {
  const scripts: { at: number; bytes: Promise<number> }[] = [];
  const onResponse = (res: import('playwright-core').Response) => {
    if (res.request().resourceType() !== 'script' && !res.url().endsWith('.js')) return;
    scripts.push({
      at: Date.now(),
      bytes: res.body().then(
        (b) => gzipSync(b).length,
        () => 0,
      ),
    });
  };
  page.on('response', onResponse);
  const t0 = Date.now();
  await page.goto(url);
  await page.waitForSelector('[data-figure][data-ready="true"]', { timeout: 30_000 });
  const first = Date.now() - t0;
  const firstAt = Date.now();
  const names = await page
    .locator('[data-figure]')
    .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.figure));
  const waits = new Map<string, number>();
  for (const [k, name] of names.entries()) {
    const fig = page.locator('[data-figure]').nth(k);
    const at = Date.now();
    await fig.scrollIntoViewIfNeeded();
    await fig.locator('xpath=self::*[@data-ready="true"]').waitFor({ timeout: 30_000 });
    waits.set(`${k + 1}. ${name ?? '?'}`, Date.now() - at);
  }
  const all = Date.now() - t0;
  page.off('response', onResponse);
  let jsBeforeFirst = 0;
  for (const s of scripts) if (s.at <= firstAt) jsBeforeFirst += await s.bytes;
  return { first, all, jsBeforeFirst, waits };
}

/** Runs the page-load benchmark and prints it; returns whether every budget held. */
export async function benchSite(runs = 5): Promise<boolean> {
  return withSite(async (baseUrl, browser) => {
    const results: Awaited<ReturnType<typeof loadOnce>>[] = [];
    for (let k = 0; k < runs; k++) {
      const page = await browser.context.newPage();
      await page.route('**/*', (route) =>
        route.continue({ headers: { ...route.request().headers(), 'cache-control': 'no-cache' } }),
      );
      results.push(await loadOnce(page, new URL('index.html', baseUrl).href));
      await page.close();
    }
    const median = (xs: number[]) => xs.sort((a, b) => a - b)[xs.length >> 1] as number;
    const first = median(results.map((r) => r.first));
    const all = median(results.map((r) => r.all));
    const js = Math.max(...results.map((r) => r.jsBeforeFirst));
    const checks: [boolean, string][] = [
      [first < 1000, `first figure ready: median ${first} ms over ${runs} loads (budget 1000 ms)`],
      [all < 3000, `every figure ready, scrolling through: median ${all} ms (budget 3000 ms)`],
      [js < 250_000, `JS before the first figure: ${(js / 1000).toFixed(1)} kB gzip (budget 250 kB)`],
    ];
    for (const [pass, text] of checks) console.log(`${pass ? 'PASS' : 'FAIL'}  ${text}`);
    // Where the scroll-through waits: each figure's median time from scrolled-to to ready, longest first.
    const waits = [...(results[0]?.waits.keys() ?? [])].map(
      (name) => [name, median(results.map((r) => r.waits.get(name) ?? 0))] as const,
    );
    waits.sort((a, b) => b[1] - a[1]);
    console.log(`      waits, scrolled-to → ready: ${waits.map(([n, t]) => `${n} ${t} ms`).join(', ')}`);
    return checks.every(([pass]) => pass);
  });
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  process.exitCode = (await benchSite()) ? 0 : 1;
}
