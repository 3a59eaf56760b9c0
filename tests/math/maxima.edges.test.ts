import { describe, expect, it } from 'vitest';
import { maxPixelError } from '../../src/math/index.ts';
import { bruteMaxError, yAt } from '../support/math-brute-force.ts';

const RAD = Math.PI / 180;

describe('maxPixelError with the cut-off, where the extreme is a supremum on its boundary', () => {
  it('is 255·(−cos[L,E])^r for f·r < 1 past 90°, approached at the grazing normal N → ŷ', () => {
    expect(maxPixelError(170, 1, 0.1, true).value).toBeCloseTo(255 * Math.cos(10 * RAD), 9);
    expect(maxPixelError(160, 3, 0.1, true).value).toBeCloseTo(255 * Math.pow(Math.cos(20 * RAD), 3), 9);
  });

  it('agrees with a dense brute-force search, and its location attains the value to 0.01', () => {
    for (const le of [100, 150, 179]) {
      for (const [r, f] of [
        [1, 0.1],
        [3, 0.1],
        [2, 0.3],
      ] as const) {
        const m = maxPixelError(le, r, f, true);
        const brute = bruteMaxError(le, r, f, true, 0.5);
        const at = `(${le}, ${r}, ${f})`;
        expect(Math.abs(m.value - brute.value), at).toBeLessThan(0.01);
        // A supremum is at least every value attained.
        expect(m.value, at).toBeGreaterThanOrEqual(brute.value - 1e-9);
        expect(yAt(le, m.phiDeg, m.thetaDeg, r, f, true), at).toBeGreaterThanOrEqual(m.value - 0.01);
      }
    }
  }, 120_000);
});
