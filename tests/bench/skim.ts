/**
 * The skimming reader's benchmark: a fresh load of the built article, scrolled one screen every 0.5 s
 * (and, in a second run, every 1.5 s), sampling every animation frame in the page. For each figure it
 * prints how long its place was on screen without its drawing, and whether its placeholder (title and
 * role="status" line) showed all that time. Budget: no figure place ever on screen without either.
 */
import { pathToFileURL } from 'node:url';
import type { Page } from 'playwright-core';
import { withSite } from './site-server.ts';

/** Per figure: ms on screen undrawn, and ms of that without its placeholder. */
type Waits = Record<string, { undrawn: number; bare: number }>;

/** Scrolls the article one screen per `everyMs` from a fresh load, sampling in the page each frame. */
async function skim(page: Page, url: string, everyMs: number): Promise<Waits> {
  await page.goto(url, { waitUntil: 'commit' });
  await page.waitForFunction(() => document.querySelector('[data-figure]') !== null);
  return page.evaluate(async (every) => {
    const waits: Record<string, { undrawn: number; bare: number }> = {};
    let last = performance.now();
    const sample = () => {
      const now = performance.now(),
        dt = now - last;
      last = now;
      for (const el of document.querySelectorAll<HTMLElement>('[data-figure]')) {
        const r = el.getBoundingClientRect();
        if (r.bottom <= 0 || r.top >= innerHeight || el.dataset.ready === 'true') continue;
        const name = el.dataset.figure ?? '?';
        const w = (waits[name] ??= { undrawn: 0, bare: 0 });
        w.undrawn += dt;
        const held = el.querySelector('.figure-placeholder [role="status"]')?.textContent;
        if (!held || el.getAttribute('aria-busy') !== 'true') w.bare += dt;
      }
    };
    let next = performance.now() + every;
    for (;;) {
      await new Promise((done) => requestAnimationFrame(done));
      sample();
      if (performance.now() < next) continue;
      next += every;
      if (scrollY + innerHeight >= document.documentElement.scrollHeight - 2) break;
      scrollBy(0, innerHeight);
    }
    return waits;
  }, everyMs);
}

/** Runs the skim at 0.5 s and 1.5 s a screen and prints it; returns whether no place was ever bare. */
export async function benchSkim(): Promise<boolean> {
  return withSite(async (baseUrl, browser) => {
    let pass = true;
    for (const every of [500, 1500]) {
      const page = await browser.context.newPage();
      // tsx compiles the evaluated function with esbuild's keepNames, which calls a `__name` helper.
      await page.addInitScript('globalThis.__name = (f) => f;');
      await page.route('**/*', (route) =>
        route.continue({ headers: { ...route.request().headers(), 'cache-control': 'no-cache' } }),
      );
      const waits = await skim(page, new URL('index.html', baseUrl).href, every);
      await page.close();
      const rows = Object.entries(waits).sort((a, b) => b[1].undrawn - a[1].undrawn);
      const [worst, w] = rows[0] ?? ['none', { undrawn: 0, bare: 0 }];
      const bare = rows.reduce((m, [, x]) => Math.max(m, x.bare), 0);
      const ok = bare === 0;
      pass &&= ok;
      console.log(
        `${ok ? 'PASS' : 'FAIL'}  one screen every ${every / 1000} s: longest on screen undrawn ${Math.round(w.undrawn)} ms ` +
          `(${worst}), ${ok ? 'its placeholder shown all that time' : `${Math.round(bare)} ms without a placeholder`}`,
      );
      console.log(
        `      undrawn on screen: ${rows.map(([n, x]) => `${n} ${Math.round(x.undrawn)} ms${x.bare > 0 ? ` (${Math.round(x.bare)} bare)` : ''}`).join(', ')}`,
      );
    }
    return pass;
  });
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  process.exitCode = (await benchSkim()) ? 0 : 1;
}
