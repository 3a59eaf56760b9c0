/**
 * Figure 5 in the browser (embed.html?fig=surface|heatmap): the Plotly trace is the math module's
 * errorSurface exactly, the extreme mark is maxPixelError's, the heatmap is one click away, hovering
 * publishes the normal, and bad parameters are clamped with a note. No console errors anywhere.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject } from 'vitest';
import { errorSurface, maxPixelError } from '../../src/math/index.ts';
import { openFigure } from '../support/browser.ts';
import { it } from '../support/page.ts';

interface TraceData {
  type: string;
  x: number[];
  y: number[];
  z: number[][];
  text?: string[];
  visible?: boolean;
}

/** The traces of Figure 5's graph div, as plain data. */
function traces(page: Page): Promise<TraceData[]> {
  return page.evaluate(() => {
    const gd = document.querySelector('.figure5 .js-plotly-plot') as unknown as { data: TraceData[] };
    return gd.data.map(({ type, x, y, z, text, visible }) => ({ type, x, y, z, text, visible }));
  });
}

interface Mark {
  name: string;
  x: number;
  y: number;
  z: number;
  text: string;
  visible: boolean;
}

/** The 3-D scene's annotation named `name` (the extreme, or the sphere-hover marker). */
function mark(page: Page, name: string): Promise<Mark | undefined> {
  return page.evaluate((n) => {
    const gd = document.querySelector('.figure5 .js-plotly-plot') as unknown as {
      layout: { scene?: { annotations?: Mark[] } };
    };
    return gd.layout.scene?.annotations?.find((a) => a.name === n);
  }, name);
}

/** Expects `t` to be errorSurface for these settings, sample for sample. */
function expectSurface(t: TraceData | undefined, le: number, r: number, f: number, cutoff: boolean): void {
  expect(t).toBeDefined();
  const n = t?.x.length ?? 0;
  expect(n).toBeGreaterThanOrEqual(61);
  expect(t?.y).toHaveLength(n);
  const ref = errorSurface({ leDeg: le, r, f, nPhi: n, nTheta: n, cutoff });
  expect(t?.x).toEqual(Array.from(ref.phiDeg));
  expect(t?.y).toEqual(Array.from(ref.thetaDeg));
  expect(t?.x[0]).toBe(0);
  expect(t?.x[n - 1]).toBe(180);
  let mismatches = 0;
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) if (t?.z[j]?.[i] !== ref.z[j * n + i]) mismatches++;
  expect(mismatches).toBe(0);
}

/** Waits until Figure 5 has drawn a revision after `after`, in view `kind`. */
async function drawnAfter(page: Page, after: number, kind: string): Promise<number> {
  const h = await page.waitForFunction(
    ([a, k]) => {
      const el = document.querySelector<HTMLElement>('.figure5');
      const rev = Number(el?.dataset.revision ?? 0);
      return rev > a && el?.dataset.view === k ? rev : false;
    },
    [after, kind] as const,
    { timeout: 60_000 },
  );
  return (await h.jsonValue()) as number;
}

describe('fig=surface', () => {
  it('draws errorSurface exactly, marks maxPixelError with its value, titles the axes', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=surface');
    const [surface] = await traces(page);
    expect(surface?.type).toBe('surface');
    expectSurface(surface, 90, 10, 4, false);
    const m = maxPixelError(90, 10, 4);
    const extreme = await mark(page, 'extreme');
    expect(extreme?.x).toBeCloseTo(m.phiDeg, 9);
    expect(extreme?.y).toBeCloseTo(m.thetaDeg, 9);
    expect(extreme?.z).toBeCloseTo(m.value, 9);
    expect(extreme?.text).toBe('63.75');
    // Plotly drew the mark: its text is in the scene's SVG layer.
    expect(await page.locator('.figure5 .annotation-text', { hasText: '63.75' }).count()).toBe(1);
    const titles = await page.evaluate(() => {
      const gd = document.querySelector('.figure5 .js-plotly-plot') as unknown as {
        layout: { scene: Record<string, { title: { text: string } }> };
      };
      return ['xaxis', 'yaxis', 'zaxis'].map((a) => gd.layout.scene[a]?.title.text);
    });
    expect(titles).toEqual(['φ (°)', 'θ (°)', 'Y (pixel levels)']);
    expect(await page.textContent('.figure5 figcaption')).toContain(
      'Y = 63.75 at φ = 45.0°, θ = 75.0° (the largest |Y|)',
    );
  });

  it('lays the 3-D view out again when its width crosses a phone column’s, both ways', async ({ page }) => {
    await page.setViewportSize({ width: 900, height: 560 });
    await openFigure(page, inject('baseUrl'), 'fig=surface');
    const orientation = () =>
      page.evaluate(() => {
        const gd = document.querySelector('.figure5 .js-plotly-plot') as unknown as {
          data: { colorbar?: { orientation?: string } }[];
        };
        return gd.data[0]?.colorbar?.orientation ?? 'v';
      });
    expect(await orientation()).toBe('v');
    await page.setViewportSize({ width: 400, height: 700 });
    await expect.poll(orientation, { timeout: 20_000 }).toBe('h');
    await page.setViewportSize({ width: 900, height: 560 });
    await expect.poll(orientation, { timeout: 20_000 }).toBe('v');
  });

  it('follows le, r, f and the N·L cut-off from the URL', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=surface&le=135&r=25&f=3.5&nl=1');
    const [surface] = await traces(page);
    expectSurface(surface, 135, 25, 3.5, true);
    // The browser's Math.exp and Math.log may differ from Node's in the last bits of a double.
    expect((await mark(page, 'extreme'))?.z).toBeCloseTo(maxPixelError(135, 25, 3.5).value, 9);
  });

  it('clamps bad parameters with a note and still draws finite numbers', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=surface&le=500&r=-4&f=abc&view=3d');
    const note = await page.textContent('.figure-note');
    expect(note).toContain('le=500 is outside');
    expect(note).toContain('r=-4 is outside');
    expect(note).toContain('f="abc" is not a number');
    const [surface] = await traces(page);
    expectSurface(surface, 180, 0, 4, false);
    expect(surface?.z.flat().every(Number.isFinite)).toBe(true);
  });

  it('switches to the heatmap and back with one click, the same data both ways', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=surface&le=60&r=20');
    const rev = await drawnAfter(page, 0, 'surface');
    await page.click('.figure5 .plot-toggle');
    const rev2 = await drawnAfter(page, rev, 'heatmap');
    const [heat] = await traces(page);
    expect(heat?.type).toBe('heatmap');
    expectSurface(heat, 60, 20, 4, false);
    expect(await page.locator('.figure5 canvas').count()).toBe(0);
    await page.click('.figure5 .plot-toggle');
    await drawnAfter(page, rev2, 'surface');
    expect((await traces(page))[0]?.type).toBe('surface');
    expect(await page.locator('.figure5 canvas').count()).toBeGreaterThan(0);
  });

  it.for(['surface', 'heatmap'])(
    'hovering the %s: Plotly’s label shows φ, θ, N, ρ, ν and Y, as the math module’s readout does',
    async (fig, { page }) => {
      await openFigure(page, inject('baseUrl'), `fig=${fig}`);
      const box = await page.locator('.figure5 .js-plotly-plot').boundingBox();
      if (!box) throw new Error('no graph div');
      let label = '';
      for (const [fx, fy] of [
        [0.4, 0.5],
        [0.35, 0.6],
        [0.45, 0.4],
        [0.3, 0.45],
      ] as const) {
        await page.mouse.move(box.x + box.width * fx, box.y + box.height * fy, { steps: 4 });
        // Plotly's 3-D hover picks on a later frame, which a loaded software-GL machine may take seconds to draw.
        const hover = page.locator('.hovertext', { hasText: 'N = [' }).first();
        await hover.waitFor({ timeout: 8000 }).catch(() => undefined);
        label = (await hover.textContent({ timeout: 1000 }).catch(() => '')) ?? '';
        if (label.includes('N = [')) break;
      }
      const parts = (text: string) => {
        const t = text.replaceAll('−', '-');
        const angles = /φ = ([\d.]+)°, θ = ([\d.]+)°/.exec(t);
        const n = /N = \[([^\]]+)\]/.exec(t);
        const rn = /ρ = ([\d.]+)°, ν = ([\d.]+)°/.exec(t);
        return {
          phi: Number(angles?.[1]),
          theta: Number(angles?.[2]),
          n: n?.[1]?.split(',').map((c) => c.trim()),
          rho: rn?.[1],
          nu: rn?.[2],
        };
      };
      // The readout is written by the hover channel's listener, so it proves setHover was called. The label
      // and the readout follow the pointer on different frames: on a loaded machine one may still show an
      // earlier position, so both are read again, the pointer still, until they name the same (φ, θ).
      let readout = '';
      await expect
        .poll(
          async () => {
            readout = (await page.textContent('.figure5 .plot-readout')) ?? '';
            const text = await page
              .locator('.hovertext', { hasText: 'N = [' })
              .first()
              .textContent({ timeout: 1000 })
              .catch(() => null);
            if (text) label = text;
            const [x, y] = [parts(label), parts(readout)];
            return x.phi === y.phi && x.theta === y.theta;
          },
          { timeout: 20_000 },
        )
        .toBe(true);
      expect(readout).toContain('Hovered on Figure 5');
      const a = parts(label),
        b = parts(readout);
      expect(a.n).toHaveLength(3);
      expect(a.phi).toBeCloseTo(b.phi, 6);
      expect(a.theta).toBeCloseTo(b.theta, 6);
      expect(a.n).toEqual(b.n);
      expect([a.rho, a.nu]).toEqual([b.rho, b.nu]);
      expect(label).toMatch(/Y = -?[\d.]+ pixel levels/);
    },
  );
});

describe('fig=heatmap', () => {
  it('draws the same data in 2-D with the extreme marked', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=heatmap&le=90&r=10&f=4');
    const t = await traces(page);
    expect(t[0]?.type).toBe('heatmap');
    expectSurface(t[0], 90, 10, 4, false);
    expect(t.find((x) => x.text)?.text).toEqual(['63.75']);
    expect(await page.locator('.figure5 .plot-toggle').count()).toBe(0);
  });
});
