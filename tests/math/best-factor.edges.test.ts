import { describe, expect, it } from 'vitest';
import {
  bestFactor,
  bestFactorLimit,
  F_RANGE,
  factorRange,
  maxPixelError,
  rmsPixelError,
} from '../../src/math/index.ts';
import { bruteMaxError, bruteRms, rmsAtZero } from '../support/math-brute-force.ts';

describe('bestFactor near [L,E] = 180°, where the optimum falls below 1/16', () => {
  it('finds f ≈ 0.03 at (179°, r = 1000), better than f = 0.035 (243.81), a minimum by brute force', () => {
    const b = bestFactor(179, 1000);
    expect(b.f).toBeGreaterThan(0.03);
    expect(b.f).toBeLessThan(0.04);
    const at = (f: number) => Math.abs(bruteMaxError(179, 1000, f, false, 0.5).value);
    expect(at(0.035)).toBeCloseTo(243.81, 2);
    expect(b.error).toBeLessThan(243.81);
    expect(Math.abs(at(b.f) - b.error)).toBeLessThan(0.01);
    // Nearby factors, judged by the brute-force reference, are no better.
    for (const f of [b.f * 0.9, b.f * 1.1, F_RANGE[0]]) expect(at(f)).toBeGreaterThan(b.error - 0.01);
  }, 60_000);

  it('searches down to a quarter of the limit 4cos([L,E]/2), and nothing below 1/16 beats its result', () => {
    for (const le of [170, 175, 178, 179, 179.5, 179.9]) {
      const lo = factorRange(le)[0];
      expect(lo).toBeCloseTo(Math.min(1 / 16, Math.cos((le / 2) * (Math.PI / 180)) / 4), 15);
      for (const r of [10, 100, 1000]) {
        const b = bestFactor(le, r);
        const at = `(${le}, ${r})`;
        // Once the meridian lobe is not flat (r·cos²β not tiny) the optimum lies inside the range; for
        // smaller r a plateau of minimisers may reach below it.
        if (r * Math.cos((le / 2) * (Math.PI / 180)) ** 2 >= 0.02) expect(b.f, at).toBeGreaterThan(lo);
        for (let f = lo; f < 1 / 16; f *= 1.1) {
          expect(b.error, at).toBeLessThanOrEqual(Math.abs(maxPixelError(le, r, f).value) * (1 + 1e-9));
        }
      }
    }
  });

  it('bestFactorLimit(180) is exactly f = 0 with error 255, and 4cos([L,E]/2) just below', () => {
    expect(bestFactorLimit(180)).toEqual({ f: 0, error: 255 });
    expect(bestFactorLimit(0)).toEqual({ f: 4, error: 0 });
    expect(bestFactorLimit(179).f).toBeCloseTo(4 * Math.cos((89.5 * Math.PI) / 180), 15);
  });
});

describe('rmsPixelError to 1e-6 relative for every r ≥ 1', () => {
  const rel = (a: number, b: number) => Math.abs(a - b) / Math.abs(b);

  it('equals the exact 1-D integral at [L,E] = 0° (Y depends on N·H alone there)', () => {
    expect(rmsAtZero(1, 4)).toBeCloseTo(24.221697, 6);
    for (const r of [1, 1.03, 1.5, 2, 5, 10, 100, 1000]) {
      for (const f of [0.25, 1, 3.8, 4, 16]) {
        expect(rel(rmsPixelError(0, r, f), rmsAtZero(r, f)), `(0, ${r}, ${f})`).toBeLessThan(1e-6);
      }
    }
  }, 120_000);

  it('agrees with nested adaptive quadrature in polar coordinates about H', () => {
    const cases: [number, number, number][] = [
      [90, 2, 1],
      [66.5, 1.03, 3.8],
      [179, 1000, 1],
      [120, 1, 2],
      [150, 40, 4],
      [30, 1000, 16],
      [170, 1.2, 0.5],
      [180, 10, 4],
      [45, 1, 0.25],
      [100, 3, 16],
    ];
    for (const [le, r, f] of cases) {
      expect(rel(rmsPixelError(le, r, f), bruteRms(le, r, f)), `(${le}, ${r}, ${f})`).toBeLessThan(1e-6);
    }
  }, 120_000);
});
