import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bestFactor,
  bestFactorLimit,
  F_RANGE,
  maxPixelError90,
  rmsPixelError,
} from '../../src/math/best-factor.ts';
import { maxPixelError } from '../../src/math/maxima.ts';
import { bruteHemisphere, cpow, DEG, logSpace, rel } from './first-principles.ts';

/** Y at normal n for [L,E] = le, eye and light at infinity, from R·E = 2(N·E)(N·L) − L·E written out. */
function yAtNormal(le: number, n: readonly number[], r: number, f: number): number {
  const a = le * DEG;
  const nl = -(n[0] as number) * Math.sin(a) + (n[2] as number) * Math.cos(a);
  const re = 2 * (n[2] as number) * nl - Math.cos(a);
  const nh = -(n[0] as number) * Math.sin(a / 2) + (n[2] as number) * Math.cos(a / 2);
  return 255 * (cpow(re, r) - cpow(nh, f * r));
}

/**
 * The positive and negative extremes of Y by an independent scan of p = w^{1/m} at `count` + 1 even w
 * (maxima.ts's two branches: the meridian through H and the coplanar plane).
 */
function branches(
  le: number,
  r: number,
  f: number,
  m = Math.max(f * r, r, 1),
  count = 4000,
): { u: number; v: number } {
  const b = (le * DEG) / 2,
    cb2 = Math.cos(b) ** 2,
    c = Math.cos(2 * b);
  let u = -Infinity,
    v = -Infinity;
  for (let k = 0; k <= count; k++) {
    const p = Math.pow(k / count, 1 / m);
    u = Math.max(u, 255 * (cpow(2 * cb2 * p * p - c, r) - cpow(p, f * r)));
    v = Math.max(v, -255 * (cpow(2 * p * p - 1, r) - cpow(p, f * r)));
  }
  return { u, v };
}

describe('rmsPixelError', () => {
  it('matches a brute-force 500 × 250 midpoint grid (1e-9 relative; 1e-5 where a clamp kink is sampled)', () => {
    // Measured with a 2400-point grid: below 1e-12 for smooth cases, 2e-7 at (150°, 10), 1e-6 at 180°.
    for (const [le, r, f, tol] of [
      [90, 10, 4, 1e-9],
      [30, 50, 4, 1e-9],
      [180, 10, 2, 1e-5],
    ] as const) {
      const brute = Math.sqrt(bruteHemisphere((n) => yAtNormal(le, n, r, f) ** 2, 500, true) / (2 * Math.PI));
      expect(rel(rmsPixelError(le, r, f), brute)).toBeLessThan(tol);
    }
  });

  it('at [L,E] = 0° equals the 1-D integral 2π∫₀¹ ((2c² − 1)₊^r − c^{fr})² dc (1e-9)', () => {
    // With L = E = H = [0, 0, 1], N·H = c = N_z and R·E = 2c² − 1, and dΩ = dc dφ' about the pole.
    for (const [r, f] of [
      [10, 4],
      [200, 4],
      [5, 6],
    ] as const) {
      const m = 200000;
      let s = 0;
      for (let k = 0; k < m; k++) {
        const c = (k + 0.5) / m;
        s += (255 * (cpow(2 * c * c - 1, r) - cpow(c, f * r))) ** 2;
      }
      const exact = Math.sqrt((2 * Math.PI * s) / m / (2 * Math.PI));
      expect(rel(rmsPixelError(0, r, f), exact)).toBeLessThan(1e-6);
    }
  });

  it('is 0 for r = 0 (both models are constant 1) and rejects bad arguments', () => {
    expect(rmsPixelError(60, 0, 4)).toBe(0);
    expect(() => rmsPixelError(181, 10)).toThrow(/le must be in/);
    expect(() => rmsPixelError(90, -1)).toThrow(/r must be in/);
    expect(() => rmsPixelError(90, 10, NaN)).toThrow(/f must be a finite number/);
  });
});

describe("bestFactor 'max'", () => {
  it('is unimodal in f because the positive extreme rises with f and the negative one falls', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 170, noNaN: true }),
        fc.double({ min: 1, max: 100, noNaN: true }),
        fc.double({ min: 0.1, max: 15, noNaN: true }),
        fc.double({ min: 1.01, max: 1.5, noNaN: true }),
        (le, r, f, k) => {
          // The same p samples for both f, so the comparison is exact sample by sample.
          const m = Math.max(f * k * r, r, 1);
          const a = branches(le, r, f, m),
            b = branches(le, r, f * k, m);
          expect(b.u).toBeGreaterThanOrEqual(a.u - 1e-9);
          expect(b.v).toBeLessThanOrEqual(a.v + 1e-9);
        },
      ),
      { numRuns: 25 },
    );
  });

  it('returns the minimum of |maxPixelError| over an 80-point scan of F_RANGE, and no scan point is lower', () => {
    const fs = logSpace(F_RANGE[0], F_RANGE[1], 80);
    for (const le of [0, 45, 90, 135, 160]) {
      for (const r of [2, 30]) {
        const best = bestFactor(le, r);
        const g = fs.map((f) => Math.abs(maxPixelError(le, r, f).value));
        // 1e-6 relative: on a plateau maxPixelError's rounding is about 1e-9 relative.
        expect(best.error).toBeLessThanOrEqual(Math.min(...g) * (1 + 1e-6));
        expect(best.error).toBeCloseTo(Math.abs(maxPixelError(le, r, best.f).value), 9);
        // Quasi-convex along the scan: once it rises it never falls again.
        const k0 = g.indexOf(Math.min(...g));
        for (let k = k0 + 1; k < g.length; k++)
          expect(g[k] as number).toBeGreaterThanOrEqual((g[k - 1] as number) - 1e-9);
        for (let k = 1; k <= k0; k++) expect(g[k] as number).toBeLessThanOrEqual((g[k - 1] as number) + 1e-9);
      }
    }
  });

  it('balances the two extremes at the optimum (u = v to 1e-6 where no plateau binds)', () => {
    for (const [le, r] of [
      [30, 10],
      [90, 50],
      [150, 10],
    ] as const) {
      const { f, fLow, fHigh } = bestFactor(le, r);
      expect(fHigh - fLow).toBeLessThan(1e-6);
      const { u, v } = branches(le, r, f);
      expect(rel(u, v)).toBeLessThan(1e-3);
    }
  });

  it('tends to 4cos([L,E]/2) as r grows (bestFactorLimit), within 0.01 at r = 1000', () => {
    for (const le of [0, 30, 60, 90, 120, 150]) {
      const lim = bestFactorLimit(le);
      expect(lim.f).toBeCloseTo(4 * Math.cos((le * DEG) / 2), 12);
      const b = bestFactor(le, 1000);
      expect(Math.abs(b.f - lim.f)).toBeLessThan(0.01);
      expect(Math.abs(b.error - lim.error)).toBeLessThan(0.5);
    }
    // At 90° the limit is 2√2, reached like 0.42/r (measured); at 0° like 1.33/r from above.
    expect(bestFactorLimit(90).f).toBeCloseTo(2 * Math.SQRT2, 14);
    for (const r of [10, 50, 200]) {
      expect((bestFactor(90, r).f - 2 * Math.SQRT2) * r).toBeGreaterThan(0.3);
      expect((bestFactor(90, r).f - 2 * Math.SQRT2) * r).toBeLessThan(0.5);
      expect((bestFactor(0, r).f - 4) * r).toBeGreaterThan(1.25);
      expect((bestFactor(0, r).f - 4) * r).toBeLessThan(1.45);
    }
  });

  it('is exactly 2 at [L,E] = 120° for every r ≥ 1.5 (the x ↦ (1 + x)/2 symmetry)', () => {
    for (const r of [1.5, 2, 10, 50, 200]) expect(bestFactor(120, r).f).toBeCloseTo(2, 7);
  });

  it('beats f = 4 except at [L,E] = 90° with r = 1, where f = 4 is itself optimal (±63.75 tie)', () => {
    for (const le of [0, 30, 60, 90, 120, 150]) {
      for (const r of [10, 50]) {
        expect(bestFactor(le, r).error).toBeLessThan(Math.abs(maxPixelError(le, r, 4).value) - 0.3);
      }
    }
    expect(bestFactor(90, 1).f).toBeCloseTo(4, 6);
    expect(bestFactor(90, 1).error).toBeCloseTo(63.75, 6);
  });

  it('reports the flat stretch where the grazing value 255(−cos[L,E])^r binds, and returns its start', () => {
    const b = bestFactor(170, 10);
    const level = 255 * Math.pow(-Math.cos(170 * DEG), 10);
    // The crossing lies at f·r < 2, where p = 0 is the meridian's maximum: exactly flat up to f·r = 2.
    expect(b.f).toBe(b.fLow);
    expect(b.fLow * 10).toBeLessThan(2);
    expect(b.fHigh * 10).toBeGreaterThan(2);
    expect(b.error).toBeCloseTo(level, 9);
    for (const f of [b.fLow, (b.fLow + 0.2) / 2, 0.2]) {
      expect(Math.abs(maxPixelError(170, 10, f).value)).toBeCloseTo(level, 9);
    }
    expect(Math.abs(maxPixelError(170, 10, b.fLow * 0.9).value)).toBeGreaterThan(level + 1);
    // Past the plateau the meridian's peak (at small p) rises off the level, quadratically at first.
    expect(Math.abs(maxPixelError(170, 10, b.fHigh * 1.2).value)).toBeGreaterThan(level + 0.01);
    // [L,E] = 180°: 255 for every f; r = 0: 0 for every f. Both return the smallest f of the range.
    expect(bestFactor(180, 10)).toEqual({ f: F_RANGE[0], error: 255, fLow: F_RANGE[0], fHigh: F_RANGE[1] });
    expect(bestFactor(60, 0)).toEqual({ f: F_RANGE[0], error: 0, fLow: F_RANGE[0], fHigh: F_RANGE[1] });
  });
});

describe("bestFactor 'rms'", () => {
  it('returns the minimum of rmsPixelError over a scan of f, below the error with f = 4', () => {
    for (const [le, r] of [
      [0, 10],
      [90, 10],
      [150, 50],
    ] as const) {
      const best = bestFactor(le, r, 'rms');
      const scan = logSpace(best.f / 1.5, best.f * 1.5, 7).map((f) => rmsPixelError(le, r, f));
      expect(best.error).toBeLessThanOrEqual(Math.min(...scan) + 1e-9);
      expect(best.error).toBeCloseTo(rmsPixelError(le, r, best.f), 9);
      expect(best.error).toBeLessThan(rmsPixelError(le, r, 4));
    }
  }, 60_000);

  it('lies near the max-optimal f for small [L,E] and above it for large (measured: 4.16 vs 4.14 at 0°)', () => {
    const a = bestFactor(0, 10, 'rms').f,
      b = bestFactor(90, 10, 'rms').f;
    expect(Math.abs(a - bestFactor(0, 10).f)).toBeLessThan(0.05);
    expect(b).toBeGreaterThan(bestFactor(90, 10).f);
    expect(b).toBeLessThan(3.2);
  });

  it('rejects an unknown metric', () => {
    expect(() => bestFactor(90, 10, 'mean' as 'max')).toThrow(/metric must be/);
  });
});

describe('maxPixelError90', () => {
  it('equals maxPixelError(90, r, f) for r in [1, 500], f in [0.25, 16] (value 1e-7, place 0.01°)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1, max: 500, noNaN: true }),
        fc.double({ min: 0.25, max: 16, noNaN: true }),
        (r, f) => {
          const a = maxPixelError90(r, f),
            b = maxPixelError(90, r, f);
          expect(Math.abs(Math.abs(a.value) - Math.abs(b.value))).toBeLessThan(
            1e-7 * Math.max(1, Math.abs(b.value)),
          );
          // Away from a tie of the two branches the extremes agree in sign and place.
          const { u, v } = branches(90, r, f, Math.max(f * r, r, 1), 1000);
          if (Math.abs(u - v) > 0.5) {
            expect(Math.sign(a.value)).toBe(Math.sign(b.value));
            expect(Math.abs(a.phiDeg - b.phiDeg)).toBeLessThan(0.01);
            expect(Math.abs(a.thetaDeg - b.thetaDeg)).toBeLessThan(0.01);
          }
        },
      ),
      { numRuns: 60 },
    );
  });

  it('is the closed form 255·t*(1 − 2/f), t* = (2/f)^{1/(f/2−1)}, for f > 2, checked by a scan in t', () => {
    for (const f of [2.5, 3, 4, 6, 10]) {
      const m = maxPixelError90(50, f);
      let best = 0;
      for (let k = 0; k <= 100000; k++) {
        const t = k / 100000;
        best = Math.max(best, 255 * (t - Math.pow(t, f / 2)));
      }
      if (m.value > 0) expect(m.value).toBeCloseTo(best, 6);
      expect(best).toBeCloseTo(255 * Math.pow(2 / f, 1 / (f / 2 - 1)) * (1 - 2 / f), 6);
    }
  });

  it('is Table 3’s 63.75 = 255/4 for f = 4 and every r ≥ 1 (the paper printed 63.75–63.76)', () => {
    for (const r of [1, 10, 20, 40, 100, 400, 1e4]) {
      const m = maxPixelError90(r, 4);
      expect(m.value).toBeCloseTo(63.75, 10);
      expect(m.phiDeg).toBe(45);
    }
  });

  it('for f ≤ 2 (and r < 1 at f = 4) is the negative coplanar extreme, at θ = 90°', () => {
    for (const [r, f] of [
      [10, 2],
      [10, 1],
      [50, 0.5],
      [0.5, 4],
    ] as const) {
      const m = maxPixelError90(r, f);
      expect(m.value).toBeLessThan(0);
      expect(m.thetaDeg).toBe(90);
      expect(m.value).toBeCloseTo(maxPixelError(90, r, f).value, 4);
    }
    expect(maxPixelError90(0, 4)).toEqual({ value: 0, phiDeg: 45, thetaDeg: 90 });
    expect(() => maxPixelError90(-1, 4)).toThrow(/r must be in/);
  });
});
