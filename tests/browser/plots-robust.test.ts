/**
 * Figure 5 and the tables under stress: a strict Content-Security-Policy, a browser without WebGL, 200
 * control changes on the article (canvases and JS heap stay flat), and the sphere lab's hover marked on
 * the surface. No console errors anywhere.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { collectErrors, launch, openFigure, useBrowser } from './browser.ts';

/**
 * A strict policy: only the site's own scripts. Plotly injects inline styles; its heatmap draws its raster
 * as a data: image (and the pages' favicon is data:), and its PNG download is a blob:.
 */
const CSP =
  "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; " +
  "object-src 'none'; base-uri 'none'; frame-ancestors 'none'";

const browser = useBrowser();

/** Serves every HTML page of `page` with the CSP header. */
async function withCsp(page: Page): Promise<void> {
  await page.route(
    (url) => url.pathname.endsWith('.html'),
    async (route) => {
      const response = await route.fetch();
      await route.fulfill({ response, headers: { ...response.headers(), 'content-security-policy': CSP } });
    },
  );
}

/** The traces' types and Figure 5's sphere-hover marker (a scene annotation). */
function figure5(page: Page) {
  return page.evaluate(() => {
    const gd = document.querySelector('.figure5 .js-plotly-plot') as unknown as {
      data: { type: string }[];
      layout: { scene?: { annotations?: { name: string; visible: boolean; x: number; y: number }[] } };
    };
    const marker = gd.layout.scene?.annotations?.find((a) => a.name === 'sphere hover');
    return { types: gd.data.map((t) => t.type), marker };
  });
}

describe('under a Content-Security-Policy of script-src self', () => {
  it.each(['surface', 'heatmap', 'table3', 'fcurve'])('fig=%s draws with no violations', async (fig) => {
    const page = await browser().context.newPage();
    const errors = collectErrors(page);
    const violations: string[] = [];
    page.on('console', (m) => {
      if (/Content Security Policy|Refused to/i.test(m.text())) violations.push(m.text());
    });
    await withCsp(page);
    await openFigure(page, inject('baseUrl'), `fig=${fig}`);
    expect(await page.locator('.figure-message').count()).toBe(0);
    if (fig === 'surface' || fig === 'heatmap') expect((await figure5(page)).types[0]).toBe(fig);
    expect(violations).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('without WebGL', () => {
  it('fig=surface falls back to the 2-D heatmap with a note, and no console errors', async () => {
    const noGl = await launch(['--disable-webgl', '--disable-3d-apis']);
    try {
      const page = await noGl.context.newPage();
      const errors = collectErrors(page);
      await openFigure(page, inject('baseUrl'), 'fig=surface');
      expect(await page.textContent('.figure5 .figure-note')).toContain('WebGL is not available');
      expect((await figure5(page)).types[0]).toBe('heatmap');
      expect(await page.locator('.figure5 .plot-toggle').isDisabled()).toBe(true);
      expect(errors).toEqual([]);
    } finally {
      await noGl.close();
    }
  });
});

describe('on the article', () => {
  it('marks a normal hovered on a sphere of the lab on Figure 5', async () => {
    const page = await browser().context.newPage();
    const errors = collectErrors(page);
    await page.goto(new URL('index.html', inject('baseUrl')).href);
    await page.locator('[data-figure="surface"]').scrollIntoViewIfNeeded();
    await page.waitForSelector('.figure5[data-revision]', { timeout: 60_000 });
    // The lab publishes the normal under the pointer; Figure 5 marks it once the pointer rests.
    const lab = page.locator('[data-figure="lab"] canvas').first();
    await lab.scrollIntoViewIfNeeded();
    const box = await lab.boundingBox();
    if (!box) throw new Error('no sphere lab canvas');
    await page.mouse.move(box.x + box.width / 6 + 5, box.y + box.height / 2 - 8, { steps: 3 });
    const markerShown = (visible: boolean) =>
      page.waitForFunction(
        (v) =>
          (
            document.querySelector('.figure5 .js-plotly-plot') as unknown as {
              layout: { scene?: { annotations?: { name: string; visible: boolean }[] } };
            }
          ).layout.scene?.annotations?.find((a) => a.name === 'sphere hover')?.visible === v,
        visible,
        { timeout: 20_000 },
      );
    await markerShown(true);
    const { marker } = await figure5(page);
    const readout = (await page.textContent('.figure5 .plot-readout')) ?? '';
    expect(readout).toContain('Hovered on a sphere');
    const shown = /φ = ([\d.]+)°, θ = ([\d.]+)°/.exec(readout);
    expect(marker?.x).toBeCloseTo(Number(shown?.[1]), 1);
    expect(marker?.y).toBeCloseTo(Number(shown?.[2]), 1);
    await page.mouse.move(box.x + 2, box.y - 20);
    await markerShown(false);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('200 control changes leave the canvases and the JS heap flat', async () => {
    const page = await browser().context.newPage();
    const errors = collectErrors(page);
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
            document.querySelector<HTMLInputElement>(`#controls input[type=range][id^="ctl-${name}-"]`);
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
    expect(draws).toBeGreaterThan(5);
    expect(draws).toBeLessThan(200);
    expect(await page.locator('canvas').count()).toBe(canvases);
    // Plotly's caches (of tick labels, for one) still grow a little at first, then level off: measured
    // +2.7, +0.8, +0.2 MB over three runs of 200 changes. A leak of the 181 × 181 arrays would be far more.
    expect(after - before).toBeLessThan(4 * 2 ** 20);
    expect(await page.locator('.figure5 .figure-message, .table-figure .figure-message').count()).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });
});
