/**
 * Page-load benchmark of the built article in headless Chromium: time to the first figure ready, time to
 * every figure ready (scrolling each into view, as a reader would), and the JavaScript loaded before the
 * first figure was ready, gzip-compressed. Budgets: 1 s and 250 kB; the scroll-through and its waits are
 * information (Figure 5 alone needs about as long as Plotly's bare surface: floors.ts holds the ratios).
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
  // The scroll-through runs in the page, so that it times the page and not the driver's round trips:
  // each figure is scrolled into view, then awaited until it is ready.
  const inPage = await page.evaluate(async () => {
    const figs = [...document.querySelectorAll<HTMLElement>('[data-figure]')];
    const out: [string, number][] = [];
    for (const [k, el] of figs.entries()) {
      const at = performance.now();
      el.scrollIntoView({ block: 'nearest' });
      if (el.dataset.ready !== 'true')
        await new Promise((done, fail) => {
          el.addEventListener('ready', done, { once: true });
          setTimeout(() => fail(new Error(`${el.dataset.figure ?? '?'} not ready in 30 s`)), 30_000);
        });
      out.push([`${k + 1}. ${el.dataset.figure ?? '?'}`, Math.round(performance.now() - at)]);
    }
    return out;
  });
  const waits = new Map(inPage);
  const all = Date.now() - t0;
  page.off('response', onResponse);
  let jsBeforeFirst = 0;
  for (const s of scripts) if (s.at <= firstAt) jsBeforeFirst += await s.bytes;
  return { first, all, jsBeforeFirst, waits };
}

/**
 * Figure 5 alone (embed.html?fig=surface), for reference: ms from navigation to its ready event, and to the
 * end of the next animation frame (the software GPU finishing the surface's first frame).
 */
async function surfaceAlone(page: Page, url: string): Promise<{ ready: number; frame: number }> {
  await page.goto(url);
  return page.evaluate(async () => {
    const root = document.querySelector<HTMLElement>('[data-ready]') ?? document.body;
    if (root.dataset.ready !== 'true')
      await new Promise((done) => document.addEventListener('ready', done, { once: true, capture: true }));
    const ready = performance.now();
    await new Promise((done) => requestAnimationFrame(() => setTimeout(done, 0)));
    return { ready: Math.round(ready), frame: Math.round(performance.now()) };
  });
}

/** Runs the page-load benchmark and prints it; returns whether every budget held. */
export async function benchSite(runs = 5): Promise<boolean> {
  return withSite(async (baseUrl, browser) => {
    const results: Awaited<ReturnType<typeof loadOnce>>[] = [];
    const alone: { ready: number; frame: number }[] = [];
    for (let k = 0; k < runs; k++) {
      const page = await browser.context.newPage();
      await page.route('**/*', (route) =>
        route.continue({ headers: { ...route.request().headers(), 'cache-control': 'no-cache' } }),
      );
      results.push(await loadOnce(page, new URL('index.html', baseUrl).href));
      alone.push(await surfaceAlone(page, new URL('embed.html?fig=surface', baseUrl).href));
      await page.close();
    }
    const median = (xs: number[]) => xs.sort((a, b) => a - b)[xs.length >> 1] as number;
    const first = median(results.map((r) => r.first));
    const all = median(results.map((r) => r.all));
    const js = Math.max(...results.map((r) => r.jsBeforeFirst));
    const checks: [boolean, string][] = [
      [first < 1000, `first figure ready: median ${first} ms over ${runs} loads (budget 1000 ms)`],
      [js < 250_000, `JS before the first figure: ${(js / 1000).toFixed(1)} kB gzip (budget 250 kB)`],
    ];
    for (const [pass, text] of checks) console.log(`${pass ? 'PASS' : 'FAIL'}  ${text}`);
    console.log(`      every figure ready, scrolling through: median ${all} ms`);
    // Where the scroll-through waits: each figure's median time from scrolled-to to ready, longest first.
    const waits = [...(results[0]?.waits.keys() ?? [])].map(
      (name) => [name, median(results.map((r) => r.waits.get(name) ?? 0))] as const,
    );
    waits.sort((a, b) => b[1] - a[1]);
    console.log(`      waits, scrolled-to → ready: ${waits.map(([n, t]) => `${n} ${t} ms`).join(', ')}`);
    const aloneReady = median(alone.map((a) => a.ready)),
      aloneFrame = median(alone.map((a) => a.frame));
    console.log(
      `      for reference, Figure 5 alone (embed.html?fig=surface): ready ${aloneReady} ms after navigation, ` +
        `its first frame done at ${aloneFrame} ms (medians)`,
    );
    return checks.every(([pass]) => pass);
  });
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  process.exitCode = (await benchSite()) ? 0 : 1;
}
