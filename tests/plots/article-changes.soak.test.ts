/**
 * Figure 5 and the tables soaked: 200 control changes on the article leave the canvases and the JS heap
 * flat, and draw fewer times than they change (npm run test:soak). No console errors.
 */
import { describe, expect, inject } from 'vitest';
import { it } from '../support/page.ts';

describe('on the article', () => {
  it('200 control changes leave the canvases and the JS heap flat', async ({ page }) => {
    // Only this issue's figures, so that the numbers are Figure 5's (the spheres have their own tests).
    await page.route(
      (url) => url.pathname.endsWith('/index.html'),
      async (route) => {
        const response = await route.fetch();
        const body = (await response.text()).replace(
          /data-figure="(?!surface"|table3"|fcurve")[a-z0-9]+"/g,
          'data-removed=""',
        );
        await route.fulfill({ response, body });
      },
    );
    await page.goto(new URL('index.html', inject('baseUrl')).href);
    await page.locator('[data-figure="surface"]').scrollIntoViewIfNeeded();
    await page.waitForSelector('.figure5[data-revision]', { timeout: 60_000 });
    const cdp = await page.context().newCDPSession(page);
    const heap = async () => {
      await cdp.send('HeapProfiler.collectGarbage');
      return (await cdp.send('Runtime.getHeapUsage')).usedSize;
    };
    /** `n` changes (numbered from `from`) of the shared controls and Figure 5's view, 30 ms apart. */
    const changes = (n: number, from = 0) =>
      page.evaluate(
        async ([total, first]) => {
          const input = (name: string) =>
            document.querySelector<HTMLInputElement>(`#controls [data-param="${name}"] input[type=number]`);
          const nl = document.querySelector<HTMLInputElement>(
            '#controls input[type=checkbox][id^="ctl-cutoff-"]',
          );
          const toggle = document.querySelector<HTMLButtonElement>('.figure5 .plot-toggle');
          let draws = 0;
          const counter = () => void draws++;
          document.addEventListener('figure-drawn', counter);
          for (let k = first; k < first + total; k++) {
            const which = k % 4;
            if (which === 3 && k % 50 === 47) toggle?.click();
            else if (which === 3 && nl) {
              nl.checked = !nl.checked;
              nl.dispatchEvent(new Event('change', { bubbles: true }));
            } else {
              const el = input(['le', 'r', 'f'][which] as string);
              if (!el) throw new Error('missing control');
              const [lo, hi] = [
                [30, 150],
                [5, 60],
                [2, 8],
              ][which] as [number, number];
              el.value = String(lo + ((k * 7) % 20) * ((hi - lo) / 20));
              el.dispatchEvent(new Event('input', { bubbles: true }));
            }
            await new Promise((r) => setTimeout(r, 30));
          }
          // Let the last change draw: wait until no redraw came for a second.
          await new Promise<void>((resolve) => {
            let timer = setTimeout(resolve, 1000);
            document.addEventListener('figure-drawn', () => {
              clearTimeout(timer);
              timer = setTimeout(resolve, 1000);
            });
          });
          document.removeEventListener('figure-drawn', counter);
          return draws;
        },
        [n, from] as const,
      );
    // Warm up with a round trip to the heatmap (its Plotly bundle loads once), back on the surface.
    await changes(12, 40);
    await changes(12, 140);
    const canvases = await page.locator('canvas').count();
    const before = await heap();
    const draws = await changes(200);
    const after = await heap();
    expect(canvases).toBeGreaterThan(0);
    // Figure 5 waits for the controls to settle (settlePacing), so it draws far fewer times than they change.
    expect(draws).toBeGreaterThanOrEqual(1);
    expect(draws).toBeLessThan(200);
    expect(await page.locator('canvas').count()).toBe(canvases);
    // Plotly's caches (of tick labels, for one) still grow a little at first, then level off: measured
    // +2.7, +0.8, +0.2 MB over three runs of 200 changes. A leak of the 181 × 181 arrays would be far more.
    expect(after - before).toBeLessThan(4 * 2 ** 20);
    expect(await page.locator('.figure5 .figure-message, .table-figure .figure-message').count()).toBe(0);
  });
});
