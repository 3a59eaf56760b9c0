/**
 * Issue 6's figures (section "Beyond the paper") through embed.html: each becomes ready without console
 * errors and shows the math module's numbers — bestf's curves are bestFactor, distance's line at infinity is
 * maxPixelError, reference's ratio is compareToReference's — and the identity explorer keeps eq. 10's sum
 * at zero while keys and drags move its vectors. In the article, a burst of [L,E] changes ends with the
 * distance figure showing the last one (stale sweeps are cancelled).
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject } from 'vitest';
import { bestFactor, compareToReference, maxPixelError } from '../../src/math/index.ts';
import { openFigure } from '../support/browser.ts';
import { it } from '../support/page.ts';

interface TraceData {
  name: string;
  x: number[];
  y: number[];
}

/** The traces of the `k`-th Plotly graph in the page. */
function traces(page: Page, k = 0): Promise<TraceData[]> {
  return page.evaluate((i) => {
    const gd = document.querySelectorAll('.js-plotly-plot')[i] as unknown as { data: TraceData[] };
    return gd.data.map((t) => ({ name: t.name, x: [...t.x], y: [...t.y] }));
  }, k);
}

/**
 * a equals b to rounding: the browser's V8 and Node's can differ in the last bits of Math.exp and friends
 * (maxPixelError(40, 20, 4) differs by 2e-14), so "equal" means within 1e-9 relative.
 */
function near(a: number | undefined, b: number): void {
  expect(a).toBeTypeOf('number');
  expect(Math.abs((a as number) - b)).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(b)));
}

/** The identity explorer's readout: the terms' values, the sum as printed, and two vectors as printed. */
interface Reading {
  terms: Record<string, number>;
  sumText: string;
  n: string;
  l: string;
}

/** A number as the figures print it (true minus signs). */
const num = (s: string | null) => Number((s ?? '').replace(/−/g, '-'));

describe('issue 6 figures in embed.html', () => {
  it('bestf: the curves are bestFactor at their samples, and the marker is the page’s [L,E] and r', async ({
    page,
  }) => {
    await openFigure(page, inject('baseUrl'), 'fig=bestf&le=60&r=25');
    const data = await traces(page);
    for (const r of [10, 40, 200]) {
      const t = data.find((d) => d.name === `r = ${r}`);
      expect(t?.x).toHaveLength(37);
      for (const k of [0, 9, 18, 27, 34]) near(t?.y[k], bestFactor(t?.x[k] as number, r).f);
    }
    const marker = data.find((d) => d.name === 'this page: r = 25');
    expect(marker?.x).toEqual([60]);
    near(marker?.y[0], bestFactor(60, 25).f);
    expect(await page.textContent('.plot-readout')).toContain(
      `r = 25: f* = ${bestFactor(60, 25).f.toFixed(3)}`,
    );
    expect(await page.locator('.figure-message').count()).toBe(0);
  });

  it('distance: the line at infinity is maxPixelError, beside the eye and the point-light sweeps', async ({
    page,
  }) => {
    await openFigure(page, inject('baseUrl'), 'fig=distance&le=60&r=20&f=4&eyeDist=3');
    const data = await traces(page);
    const inf = data.find((d) => d.name.startsWith('both at infinity'));
    const expected = Math.abs(maxPixelError(60, 20, 4).value);
    near(inf?.y[0], expected);
    near(inf?.y[1], expected);
    expect(data.find((d) => d.name.startsWith('eye at d'))?.x).toHaveLength(24);
    expect(data.find((d) => d.name.startsWith('point light at d'))?.x).toHaveLength(24);
    // The surface below is drawn for the page's eye distance.
    const surface = await traces(page, 1);
    expect(surface[0]?.x).toHaveLength(181);
    expect(await page.textContent('.distance-figure')).toContain(
      'Y with the eye at d = 3, light directional',
    );
  });

  it('reference: the ratio shown is compareToReference’s, and a lobe-less state shows a sentence, not NaN', async ({
    page,
  }) => {
    await openFigure(page, inject('baseUrl'), 'fig=reference&le=70&r=30&f=4');
    const c = compareToReference({ leDeg: 70, r: 30, f: 4 });
    expect(await page.textContent('.ref-ratio')).toBe(c.ratio.toFixed(2));
    expect(Number(await page.getAttribute('.ref-ratio', 'data-value'))).toBeCloseTo(c.ratio, 9);
    expect(await page.textContent('.plot-readout')).toContain(
      `${c.closer === 'nh' ? 'N.H' : 'R.E'} is closer`,
    );
    await openFigure(page, inject('baseUrl'), 'fig=reference&r=0');
    expect(await page.textContent('#figure')).not.toContain('NaN');
    expect(await page.textContent('.plot-readout')).toContain('no lobe');
  });

  it('identity: keys and drags move the vectors; the terms change and the sum stays within 1e-12 of 0', async ({
    page,
  }) => {
    await openFigure(page, inject('baseUrl'), 'fig=identity');
    const read = () =>
      page.evaluate(async (): Promise<Reading> => {
        // The explorer redraws on the next animation frame.
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        const text = (sel: string) => document.querySelector(sel)?.textContent ?? '';
        const terms: Record<string, number> = {};
        for (const td of document.querySelectorAll<HTMLElement>('td[data-term]')) {
          terms[td.dataset.term ?? ''] = Number(td.dataset.value);
        }
        return {
          terms,
          sumText: text('td[data-term="sum"]'),
          n: text('td[data-vec="N"]'),
          l: text('td[data-vec="L"]'),
        };
      });
    const start = await read();
    expect(Math.abs(num(start.sumText))).toBeLessThan(1e-12);
    const check = async () => {
      const now = await read();
      expect(Math.abs(num(now.sumText))).toBeLessThan(1e-12);
      expect(Math.abs(now.terms.sum as number)).toBeLessThan(1e-12);
      expect(Math.abs(now.terms.diff as number)).toBeLessThan(1e-12);
      return now;
    };
    await page.focus('.identity-sphere');
    for (const key of ['ArrowRight', 'ArrowRight', 'ArrowUp', 'Shift+ArrowLeft']) {
      await page.keyboard.press(key);
      await check();
    }
    const afterKeys = await check();
    expect(afterKeys.n).not.toBe(start.n);
    expect(afterKeys.terms.en2).not.toBe(start.terms.en2);
    await page.keyboard.press('l');
    await page.keyboard.press('ArrowDown');
    const afterL = await check();
    expect(afterL.l).not.toBe(start.l);
    expect(afterL.terms.le2).not.toBe(afterKeys.terms.le2);
    // Drag E's handle.
    const box = await page.locator('.vec-E .handle').boundingBox();
    if (!box) throw new Error('no handle for E');
    const x = box.x + box.width / 2,
      y = box.y + box.height / 2;
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let k = 1; k <= 5; k++) await page.mouse.move(x - 12 * k, y - 8 * k);
    await page.mouse.up();
    const afterDrag = await check();
    expect(afterDrag.terms.le2).not.toBe(afterL.terms.le2);
    expect(await page.inputValue('.identity-select')).toBe('E');
  });
});

describe('issue 6 figures in the article', () => {
  it('after a burst of [L,E] changes the distance figure shows the last one', async ({ page }) => {
    await page.goto(new URL('index.html?r=20#finite-h', inject('baseUrl')).href);
    const fig = page.locator('[data-figure="distance"]');
    await fig.scrollIntoViewIfNeeded();
    await fig.locator('xpath=self::*[@data-ready="true"]').waitFor({ timeout: 60_000 });
    const box = page.getByRole('spinbutton', { name: '[L,E] value' });
    for (const le of ['80', '70', '60', '50', '40']) {
      await box.fill(le);
      await page.waitForTimeout(60);
    }
    const expected = Math.abs(maxPixelError(40, 20, 4).value);
    await page.waitForFunction(
      (want) => {
        const gd = document.querySelector('.distance-figure .js-plotly-plot') as unknown as {
          data?: { name: string; y: number[] }[];
        };
        const inf = gd.data?.find((t) => t.name.startsWith('both at infinity'));
        const light = gd.data?.find((t) => t.name.startsWith('point light'));
        return (
          inf !== undefined && Math.abs((inf.y[0] as number) - want) < 1e-9 * want && light !== undefined
        );
      },
      expected,
      { timeout: 30_000 },
    );
  });
});
