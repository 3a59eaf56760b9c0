/**
 * The article printed (src/print/): switched to print media, it mounts every figure and says so
 * (data-print-ready); Chromium's page.pdf() then fires beforeprint, which puts a picture of each WebGL
 * canvas, as drawn, in its place. Checked in the page (every figure drawn, every WebGL canvas pictured with
 * something in the picture, no control printed) and in the PDF, rasterised by poppler's pdftoppm (Debian's
 * poppler-utils, which .ci/run installs; elsewhere, without it, that check is skipped with a message):
 * each figure printed alone has ink in mid tones, clearly more than the same page with the figure's
 * drawing hidden (the empty box this guards against).
 */
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, inject } from 'vitest';
import { midToneShare, pdftoppmPath, rasterise } from '../support/pdf-raster.ts';
import { it } from '../support/page.ts';

const PDFTOPPM = pdftoppmPath();

beforeAll(() => {
  if (!PDFTOPPM)
    console.warn(
      'print test: pdftoppm (poppler-utils) is not installed, so the PDF is not rasterised; apt-get install poppler-utils runs that check',
    );
});

/** What the page saw at each print: per figure, its pictures and whether each has something drawn in it. */
type Printed = Record<string, { pictures: number; drawn: number }>;

/** Records, at each afterprint (before the page removes its pictures), the pictures each figure had. */
async function watchPrints(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { __printed: Record<string, { pictures: number; drawn: number }>[] };
    w.__printed = [];
    addEventListener('afterprint', () => {
      const seen: Record<string, { pictures: number; drawn: number }> = {};
      for (const fig of document.querySelectorAll<HTMLElement>('[data-figure]')) {
        const imgs = [...fig.querySelectorAll<HTMLImageElement>('img.print-snapshot')];
        const drawn = imgs.filter((img) => {
          const c = document.createElement('canvas');
          c.width = img.naturalWidth;
          c.height = img.naturalHeight;
          const ctx = c.getContext('2d');
          if (!ctx || c.width === 0) return false;
          ctx.drawImage(img, 0, 0);
          const px = ctx.getImageData(0, 0, c.width, c.height).data;
          let lit = 0;
          for (let i = 0; i < px.length; i += 4) if (Math.max(px[i]!, px[i + 1]!, px[i + 2]!) > 40) lit++;
          return lit > c.width * c.height * 0.005;
        });
        seen[fig.dataset.figure ?? ''] = { pictures: imgs.length, drawn: drawn.length };
      }
      w.__printed.push(seen);
    });
  });
}

const lastPrint = (page: Page) =>
  page.evaluate(() => {
    const all = (window as unknown as { __printed: Printed[] }).__printed;
    return all[all.length - 1] ?? {};
  });

/** The article in print media, every figure mounted and drawn. */
async function openForPrint(page: Page): Promise<string[]> {
  await watchPrints(page);
  await page.goto(new URL('index.html?le=120&r=20', inject('baseUrl')).href);
  await page.emulateMedia({ media: 'print' });
  await page.locator('html[data-print-ready="true"]').waitFor({ timeout: 300_000 });
  return page
    .locator('[data-figure]')
    .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.figure ?? ''));
}

/** CSS that prints figure `name` alone (and, for the control, with its drawing hidden: an empty box). */
const alone = (name: string, emptyBox: boolean) => `@media print {
  .masthead, main section > :not([data-figure]):not(.figure-row), .figure-row > :not([data-figure]),
  [data-figure]:not([data-figure="${name}"]), main section:not(:has([data-figure="${name}"])) {
    display: none !important;
  }
  main section { break-before: auto !important; }
  ${emptyBox ? `[data-figure="${name}"] :is(canvas, img, svg, table) { visibility: hidden !important; }` : ''}
}`;

/** Prints figure `name` alone (or its empty box); returns the PDF. */
async function printAlone(page: Page, name: string, emptyBox = false): Promise<Buffer> {
  const style = await page.addStyleTag({ content: alone(name, emptyBox) });
  const pdf = await page.pdf({ printBackground: true });
  await style.evaluate((el) => (el as Element).remove());
  return pdf;
}

describe('printing the article', () => {
  it('mounts every figure, pictures every WebGL canvas as drawn, and prints no control', async ({ page }) => {
    const names = await openForPrint(page);
    expect(names.length).toBeGreaterThan(10);
    expect(await page.locator('[data-figure]:not([data-ready="true"])').count()).toBe(0);
    expect(await page.locator('.figure-message').allTextContents()).toEqual([]);
    const hidden = await page.evaluate(() =>
      [...document.querySelectorAll('button, input, select, .panel')].every(
        (el) => getComputedStyle(el).display === 'none',
      ),
    );
    expect(hidden).toBe(true);
    const pdf = await page.pdf({ printBackground: true });
    expect(pdf.subarray(0, 5).toString()).toBe('%PDF-');
    const printed = await lastPrint(page);
    // The three.js figures and Figure 5's 3-D surface draw with WebGL: each printed a picture with something in it.
    for (const name of ['lab', 'grid', 'quadrics', 'normal', 'surface']) {
      expect(printed[name]?.pictures, name).toBeGreaterThan(0);
      expect(printed[name]?.drawn, name).toBe(printed[name]?.pictures);
    }
    // After printing, the page shows its canvases again.
    expect(await page.locator('img.print-snapshot').count()).toBe(0);
  });

  it.skipIf(!PDFTOPPM && !process.env.CI)(
    'gives each figure, printed alone, a drawing on its page: no empty box (needs pdftoppm)',
    { timeout: 600_000 },
    async ({ page }) => {
      if (!PDFTOPPM)
        throw new Error('CI needs pdftoppm (Debian poppler-utils, which .ci/run installs) for this check');
      const names = await openForPrint(page);
      const shares: Record<string, { printed: number; empty: number }> = {};
      for (const name of names) {
        const [first] = rasterise(await printAlone(page, name), 20);
        const [control] = rasterise(await printAlone(page, name, true), 20);
        shares[name] = {
          printed: first ? midToneShare(first) : 0,
          empty: control ? midToneShare(control) : 0,
        };
      }
      console.log('print test: share of mid-tone pixels per figure page', JSON.stringify(shares));
      for (const [name, s] of Object.entries(shares)) {
        expect(s.printed, name).toBeGreaterThan(0.004);
        // A fifth of a percent of the page more than the same page with the figure's drawing hidden: the
        // drawing itself is on the page.
        expect(s.printed - s.empty, name).toBeGreaterThan(0.002);
      }
    },
  );
});
