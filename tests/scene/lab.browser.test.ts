/**
 * The sphere lab (embed.html?fig=lab): the readout under the pointer is the math module's, dragging moves
 * the light so the highlight follows the pointer, nothing is drawn while nothing changes, and each sphere
 * is drawn round and whole, in any frame and in the article.
 */
import { describe, expect, inject } from 'vitest';
import type { Page } from 'playwright-core';
import { openFigure } from '../support/browser.ts';
import { it } from '../support/page.ts';
import { readCanvas } from '../support/pixels.ts';

/** The page position of viewport point (x, y) ∈ [−1, 1]² of the lab's sphere k (its outline rings it). */
async function spherePoint(page: Page, k: number, x: number, y: number): Promise<[number, number]> {
  const box = await page.locator('.lab-outline').nth(k).boundingBox();
  if (!box) throw new Error('no lab outline');
  return [box.x + ((x + 1) / 2) * box.width, box.y + ((1 - y) / 2) * box.height];
}

/**
 * The lit disc of the signed-error sphere (lit everywhere on the sphere, black around it), measured on the
 * drawing buffer near its outline: its bounding box, its area in pixels, and whether a black, opaque ring of
 * pixels surrounds the box (the disc is whole: not cut by the canvas' edge or run into a neighbour).
 */
async function errorDisc(page: Page) {
  const px = await readCanvas(page, '.lab-canvas', 'lab');
  const { outline, canvas } = await page.evaluate(() => {
    const rect = (el: Element | null | undefined) => {
      const r = el!.getBoundingClientRect();
      return { x: r.x, y: r.y, width: r.width, height: r.height };
    };
    return {
      outline: rect(document.querySelectorAll('.lab-outline')[2]),
      canvas: rect(document.querySelector('.lab-canvas')),
    };
  });
  // The canvas' CSS box has its buffer's aspect (it is not stretched), within a pixel's worth.
  const aspect = canvas.width / canvas.height / (px.width / px.height);
  const sx = px.width / canvas.width,
    sy = px.height / canvas.height;
  // Search the outline's box, grown by a tenth on every side, for lit pixels.
  const grow = 0.1 * outline.width;
  const x0 = Math.max(0, Math.floor((outline.x - grow - canvas.x) * sx)),
    x1 = Math.min(px.width - 1, Math.ceil((outline.x + outline.width + grow - canvas.x) * sx));
  const y0 = Math.max(0, Math.floor((outline.y - grow - canvas.y) * sy)),
    y1 = Math.min(px.height - 1, Math.ceil((outline.y + outline.height + grow - canvas.y) * sy));
  const at = (i: number, j: number) => 4 * (j * px.width + i);
  const lit = (i: number, j: number) => Math.max(...px.data.subarray(at(i, j), at(i, j) + 3)) > 24;
  let l = Infinity,
    r = -1,
    t = Infinity,
    b = -1,
    area = 0;
  for (let j = y0; j <= y1; j++)
    for (let i = x0; i <= x1; i++)
      if (lit(i, j)) {
        area++;
        [l, r, t, b] = [Math.min(l, i), Math.max(r, i), Math.min(t, j), Math.max(b, j)];
      }
  // The ring just outside the box: every pixel in the canvas, opaque and black.
  let ringed = l > 0 && t > 0 && r < px.width - 1 && b < px.height - 1;
  for (let i = l - 1; ringed && i <= r + 1; i++)
    for (const j of [t - 1, b + 1]) ringed &&= !lit(i, j) && px.data[at(i, j) + 3] === 255;
  for (let j = t - 1; ringed && j <= b + 1; j++)
    for (const i of [l - 1, r + 1]) ringed &&= !lit(i, j) && px.data[at(i, j) + 3] === 255;
  return { aspect, width: r - l + 1, height: b - t + 1, area, ringed };
}

/** Expects the error sphere's disc to be round and whole. */
async function expectRound(page: Page, where: string) {
  const d = await errorDisc(page);
  expect(d.width, where).toBeGreaterThan(40);
  expect(Math.abs(d.aspect - 1), `${where}: the canvas is stretched`).toBeLessThan(0.01);
  expect(Math.abs(d.width - d.height), `${where}: ${d.width} × ${d.height}`).toBeLessThanOrEqual(1);
  // A disc fills π/4 of its box; one cut flat at the top and bottom fills more.
  expect(Math.abs(d.area / (d.width * d.height) - Math.PI / 4), where).toBeLessThan(0.02);
  expect(d.ringed, `${where}: the disc touches its canvas' edge`).toBe(true);
}

const frames = (page: Page) => page.evaluate(() => window.__renhDebug?.lab?.frames() ?? -1);

/** The readout's rows as { label: value }. */
async function readout(page: Page): Promise<Record<string, string>> {
  return page.evaluate(() => {
    const out: Record<string, string> = {};
    for (const dt of document.querySelectorAll('.lab-readout dt'))
      out[dt.textContent ?? ''] = dt.nextElementSibling?.textContent ?? '';
    return out;
  });
}

describe('the sphere lab', () => {
  it('reads out the pixel under the pointer, draws nothing on hover, and moves the light on drag', async ({
    page,
  }) => {
    await openFigure(page, inject('baseUrl'), 'fig=lab&le=90&r=10&f=4');
    const before = await frames(page);
    await page.waitForTimeout(300);
    expect(await frames(page)).toBe(before);

    // The centre of the R.E sphere: N = E = [0, 0, 1], so R·E = L·E = cos 90° = 0 and N·H = cos 45°.
    await page.mouse.move(...(await spherePoint(page, 0, 0, 0)));
    const centre = await readout(page);
    expect(centre['N (paper frame)']).toBe('[0.000, 0.000, 1.000]');
    expect(centre['φ, θ']).toBe('90.0°, 90.0°');
    expect(centre['R·E']).toBe('0.0000');
    expect(centre['N·H']).toBe('0.7071');
    expect(centre['ρ = [R, E]']).toBe('90.00°');
    expect(centre['ν = [N, H]']).toBe('45.00°');
    // (cos 45°)^40 × 255 = 255/2^20.
    expect(centre['N.H pixel']).toBe('0.00');
    expect(await page.isVisible('.lab-marker')).toBe(true);
    await page.waitForTimeout(100);
    expect(await frames(page)).toBe(before);

    // Drag to x = −0.5 on the N.H sphere: N_z = cos 30°, so the light goes to [L,E] = 60° (azimuth 0).
    await page.mouse.down();
    await page.mouse.move(...(await spherePoint(page, 1, -0.5, 0)), { steps: 4 });
    await page.mouse.up();
    await page.waitForFunction(() =>
      document.querySelector('[role=figure]')?.getAttribute('aria-label')?.includes('[L,E] 60°'),
    );
    expect(await frames(page)).toBeGreaterThan(before);
    const peak = await readout(page);
    expect(peak['ρ = [R, E]']).toBe('0.00°');
    expect(peak['N.H pixel']).toBe('255.00');
    expect(peak['R.E pixel']).toBe('255.00');
    expect(await page.locator('.lab-titles').textContent()).toContain('n = f·r = 40');
  });

  it('draws each sphere round and whole in frames of any shape', async ({ page }) => {
    for (const [width, height] of [
      [240, 180],
      [640, 480],
      [1600, 1200],
      [1200, 300],
      [320, 900],
    ] as const) {
      await page.setViewportSize({ width, height });
      await openFigure(page, inject('baseUrl'), 'fig=lab');
      // The refit after the first draw runs on a timer.
      await page.waitForTimeout(300);
      await expectRound(page, `${width}×${height}`);
    }
  });

  it('draws each sphere round and whole in the article at 1280 and 375 px', async ({ page }) => {
    for (const width of [1280, 375]) {
      await page.setViewportSize({ width, height: 900 });
      await page.goto(new URL('index.html', inject('baseUrl')).href);
      const lab = page.locator('[data-figure="lab"]');
      await lab.scrollIntoViewIfNeeded();
      await page.waitForSelector('[data-figure="lab"][data-ready="true"]', { timeout: 60_000 });
      await expectRound(page, `article at ${width} px`);
    }
  });
});
