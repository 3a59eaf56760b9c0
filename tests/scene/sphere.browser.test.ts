/**
 * The exact sphere (embed.html?fig=sphere) against the math module: every pixel inside the silhouette is
 * 255 × the specular term of src/math for its pixel centre's normal, within 2 levels for ≥ 99 % of them;
 * the error model's colours match colormap.ts; outside is black.
 */
import { describe, expect, inject } from 'vitest';
import { CASES, compare, type Case } from '../support/sphere-reference.ts';
import { openFigure } from '../support/browser.ts';
import { it } from '../support/page.ts';
import { readCanvas } from '../support/pixels.ts';

const query = (c: Case) =>
  `fig=sphere&model=${c.model}&le=${c.le}&r=${c.r}&f=${c.f}&nl=${c.nl ? 1 : 0}&size=${c.size}`;

describe('the exact sphere agrees with the math module', () => {
  for (const c of CASES) {
    it(`${query(c)}: ≥ 99 % of the inside pixels within 2 levels of 255 × specular, black outside`, async ({
      page,
    }) => {
      await openFigure(page, inject('baseUrl'), query(c));
      const px = await readCanvas(page, '#figure canvas');
      expect([px.width, px.height]).toEqual([c.size, c.size]);
      const r = compare(c, px, 2);
      expect(r.inside).toBeGreaterThan(0.75 * c.size * c.size);
      expect(r.share).toBeGreaterThanOrEqual(0.99);
      expect(r.outsideLit).toBe(0);
      if (c.le === 90 && c.model === 're') {
        // L is at −x: the highlight lies left of centre.
        expect(r.brightest).toBe(255);
        expect(r.brightestX).toBeLessThan(-0.5);
      }
    });
  }

  it('model=error: the signed error colour-mapped as colormap.ts maps it (within 3 levels), with a legend', async ({
    page,
  }) => {
    const c: Case = { model: 'error', le: 90, r: 10, f: 4, nl: false, size: 128 };
    await openFigure(page, inject('baseUrl'), query(c));
    const r = compare(c, await readCanvas(page, '#figure canvas'), 3);
    expect(r.share).toBeGreaterThanOrEqual(0.99);
    expect(await page.isVisible('.error-legend')).toBe(true);
    expect(await page.textContent('.error-legend')).toContain('−255');
  });
});
