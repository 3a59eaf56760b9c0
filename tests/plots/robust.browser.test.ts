/**
 * Figure 5 and the tables under stress: a strict Content-Security-Policy, a browser without WebGL, the
 * sphere lab's hover marked on the surface, and a lost WebGL context restored (200 control changes:
 * article-changes.soak.test.ts). No console errors anywhere.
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

/** Loses the WebGL context of Figure 5's 3-D surface (WEBGL_lose_context); resolves once it is lost. */
function loseSurface(page: Page): Promise<void> {
  return page.evaluate(async () => {
    const canvas = document.querySelector<HTMLCanvasElement>('.figure5 canvas');
    const gl = canvas && (canvas.getContext('webgl') ?? canvas.getContext('webgl2'));
    const ext = gl?.getExtension('WEBGL_lose_context');
    if (!canvas || !ext) throw new Error('no surface canvas or WEBGL_lose_context');
    (window as unknown as { __lost: WEBGL_lose_context }).__lost = ext;
    const lost = new Promise((r) => canvas.addEventListener('webglcontextlost', r, { once: true }));
    ext.loseContext();
    await lost;
    // Restoring is allowed only once the lost event has finished dispatching.
    await new Promise((r) => setTimeout(r, 0));
  });
}

/** Restores the context loseSurface lost; throws if the browser refuses (the loss was not restorable). */
function restoreSurface(page: Page): Promise<void> {
  return page.evaluate(async () => {
    const ext = (window as unknown as { __lost?: WEBGL_lose_context }).__lost;
    if (!ext) throw new Error('no lost surface');
    const canvas = document.querySelector<HTMLCanvasElement>('.figure5 canvas');
    const restored = new Promise((r) => canvas?.addEventListener('webglcontextrestored', r, { once: true }));
    ext.restoreContext();
    const refused = new Promise((_, no) => setTimeout(() => no(new Error('context not restored')), 10_000));
    await Promise.race([restored, refused]);
  });
}

/** Figure 5's data-revision (one more per finished draw). */
const revision = (page: Page) =>
  page.evaluate(() => Number(document.querySelector<HTMLElement>('.figure5')?.dataset.revision ?? 0));

/** Waits until Figure 5 has drawn past revision `after`. */
function drawnPast(page: Page, after: number): Promise<unknown> {
  return page.waitForFunction(
    (n) => Number(document.querySelector<HTMLElement>('.figure5')?.dataset.revision) > n,
    after,
    { timeout: 60_000 },
  );
}

/** A screenshot of Figure 5's plot once it stopped changing (two shots in a row alike). */
async function settledShot(page: Page): Promise<Buffer> {
  const plot = page.locator('.figure5 .js-plotly-plot');
  let last = await plot.screenshot();
  for (;;) {
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const next = await plot.screenshot();
    if (next.equals(last)) return next;
    last = next;
  }
}

describe('Figure 5 after a lost WebGL context', () => {
  it('fig=surface is restorable and redraws the same pixels', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=surface');
    const before = await settledShot(page);
    await loseSurface(page);
    expect((await settledShot(page)).equals(before)).toBe(false);
    await restoreSurface(page);
    // Plotly redraws the scene itself: data-revision counts the figure's own draws only.
    await expect.poll(async () => (await settledShot(page)).equals(before), { timeout: 60_000 }).toBe(true);
    expect((await figure5(page)).types[0]).toBe('surface');
  });

  it('fig=surface toggles to the heatmap while lost and back, with no error', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=surface');
    await loseSurface(page);
    let rev = await revision(page);
    await page.click('.figure5 .plot-toggle');
    await drawnPast(page, rev);
    expect((await figure5(page)).types[0]).toBe('heatmap');
    expect(await page.locator('.figure5 canvas').count()).toBe(0);
    // Plotly's recovery of the lost scene polls it every frame: give it frames to throw in.
    await page.evaluate(() => new Promise((r) => setTimeout(r, 500)));
    rev = await revision(page);
    await page.click('.figure5 .plot-toggle');
    await drawnPast(page, rev);
    expect((await figure5(page)).types[0]).toBe('surface');
    // The purged scene's context coming back after all draws nothing and throws nothing.
    await page.evaluate(() => (window as unknown as { __lost: WEBGL_lose_context }).__lost.restoreContext());
    await page.evaluate(() => new Promise((r) => setTimeout(r, 500)));
    expect(await page.locator('.figure5 canvas').count()).toBe(1);
    expect(await page.locator('.figure5 .figure-message').count()).toBe(0);
  });

  it('on the article it follows a change of r made while lost once restored, and after', async ({ page }) => {
    await page.goto(new URL('index.html', inject('baseUrl')).href);
    await page.locator('[data-figure="surface"]').scrollIntoViewIfNeeded();
    await drawnPast(page, 0);
    const r = page.getByRole('spinbutton', { name: 'r (R.E exponent) value' });
    const original = await r.inputValue();
    const setR = async (value: string) => {
      const rev = await revision(page);
      await r.fill(value);
      await drawnPast(page, rev);
    };
    const atOriginal = await settledShot(page);
    await setR('40');
    const at40 = await settledShot(page);
    expect(at40.equals(atOriginal)).toBe(false);
    await setR(original);
    await loseSurface(page);
    await setR('40');
    await restoreSurface(page);
    await expect.poll(async () => (await settledShot(page)).equals(at40), { timeout: 60_000 }).toBe(true);
    await setR(original);
    expect((await settledShot(page)).equals(atOriginal)).toBe(true);
    expect(await page.locator('.figure5 .figure-message').count()).toBe(0);
    // Five surface draws on the whole article: 45 s alone, over 120 s beside a full run's other files.
  }, 300_000);
});
