/**
 * Figure 5 and the tables under stress: a strict Content-Security-Policy, a browser without WebGL, and
 * the sphere lab's hover marked on the surface (200 control changes: article-changes.soak.test.ts). No
 * console errors anywhere.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject } from 'vitest';
import { openFigure } from '../support/browser.ts';
import { it } from '../support/page.ts';

/**
 * A strict policy: only the site's own scripts. Plotly injects inline styles; its heatmap draws its raster
 * as a data: image (and the pages' favicon is data:), and its PNG download is a blob:.
 */
const CSP =
  "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; " +
  "object-src 'none'; base-uri 'none'; frame-ancestors 'none'";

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
  it.for(['surface', 'heatmap', 'table3', 'fcurve'])(
    'fig=%s draws with no violations',
    async (fig, { page }) => {
      const violations: string[] = [];
      page.on('console', (m) => {
        if (/Content Security Policy|Refused to/i.test(m.text())) violations.push(m.text());
      });
      await withCsp(page);
      await openFigure(page, inject('baseUrl'), `fig=${fig}`);
      expect(await page.locator('.figure-message').count()).toBe(0);
      if (fig === 'surface' || fig === 'heatmap') expect((await figure5(page)).types[0]).toBe(fig);
      expect(violations).toEqual([]);
    },
  );
});

describe('without WebGL', () => {
  it.override('browserArgs', ['--disable-webgl', '--disable-3d-apis']);

  it('fig=surface falls back to the 2-D heatmap with a note, and no console errors', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=surface');
    expect(await page.textContent('.figure5 .figure-note')).toContain('WebGL is not available');
    expect((await figure5(page)).types[0]).toBe('heatmap');
    expect(await page.locator('.figure5 .plot-toggle').isDisabled()).toBe(true);
  });
});

describe('on the article', () => {
  it('marks a normal hovered on a sphere of the lab on Figure 5', async ({ page }) => {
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
  });
});
