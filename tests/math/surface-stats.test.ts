import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { errorSurface, leWhereStdReaches, surfaceStats } from '../../src/math/index.ts';
import { clampedPow } from '../../src/math/models.ts';
import { firstCrossing } from '../../src/math/minimise.ts';
import {
  errorSurfaceStats,
  errorSurfaceStdEstimate,
  powerBounds,
  powerTable,
} from '../../src/math/surface-stats.ts';

/** Surface settings over the ranges the controls allow, on small grids of either parity (the middle row). */
const settings = fc.record({
  leDeg: fc.oneof(fc.constantFrom(0, 90, 179, 180), fc.double({ min: 0, max: 180, noNaN: true })),
  r: fc.oneof(fc.constantFrom(0.5, 1, 10, 1000), fc.double({ min: 0.1, max: 1000, noNaN: true })),
  f: fc.oneof(fc.constantFrom(0, 4, 16), fc.double({ min: 0, max: 16, noNaN: true })),
  nPhi: fc.integer({ min: 2, max: 60 }),
  nTheta: fc.integer({ min: 2, max: 60 }),
  cutoff: fc.boolean(),
});

describe('errorSurfaceStats', () => {
  it("equals surfaceStats of errorSurface's samples (the mirror rows counted twice, the middle row once)", () => {
    fc.assert(
      fc.property(settings, (o) => {
        const a = errorSurfaceStats(o),
          b = surfaceStats(errorSurface(o).z);
        // + 0: the order of the samples decides between −0 and 0.
        expect(a.min + 0).toBe(b.min + 0);
        expect(a.max + 0).toBe(b.max + 0);
        expect(Math.abs(a.mean - b.mean)).toBeLessThanOrEqual(1e-10 * (1 + Math.abs(b.mean)));
        expect(Math.abs(a.std - b.std)).toBeLessThanOrEqual(1e-6 * (1e-3 + b.std));
      }),
      { numRuns: 300 },
    );
  });
});

describe('the estimated standard deviation', () => {
  it('bounds x^r as clampedPow computes it, convex (r ≥ 1) or concave (r < 1)', () => {
    fc.assert(
      fc.property(
        fc.oneof(fc.constantFrom(0.05, 0.5, 1, 2, 1000), fc.double({ min: 0.05, max: 1e5, noNaN: true })),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (r, u) => {
          const t = powerTable(r, 64);
          const x = t.from + u * (1 - t.from);
          fc.pre(x > t.from);
          const half = new Float64Array(1);
          const mid = powerBounds(t, x, half, 0);
          expect(half[0]).toBeGreaterThanOrEqual(0);
          expect(Math.abs(clampedPow(x, r) - mid)).toBeLessThanOrEqual(half[0] as number);
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('lies within its bound of the exact one, a bound below 0.2 for r ≥ 1', () => {
    fc.assert(
      fc.property(settings, (o) => {
        const e = errorSurfaceStdEstimate(o, powerTable(o.r, 2048));
        expect(Math.abs(e.std - errorSurfaceStats(o).std)).toBeLessThanOrEqual(e.bound);
        // Below r = 1 the power is steep near 0, where the first step's bounds are wide.
        if (o.r >= 1) expect(e.bound).toBeLessThan(0.2);
      }),
      { numRuns: 300 },
    );
  });

  it('leaves leWhereStdReaches where a scan of the exact statistics finds it (within its 0.02° tolerance)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1, max: 40, noNaN: true }),
        fc.oneof(fc.constantFrom(1, 40, 1000), fc.double({ min: 0.5, max: 1000, noNaN: true })),
        fc.double({ min: 0.5, max: 16, noNaN: true }),
        fc.boolean(),
        (level, r, f, cutoff) => {
          const exact = (le: number) =>
            errorSurfaceStats({ leDeg: le, r, f, nPhi: 61, nTheta: 61, cutoff }).std - level;
          const want = firstCrossing(exact, 0, 180, 12, 0.02),
            got = leWhereStdReaches(level, r, f, cutoff, 61);
          expect(got === null).toBe(want === null);
          // Both midpoints of brackets at most 0.02° wide about a crossing of the same scan interval.
          if (got !== null && want !== null) expect(Math.abs(got - want)).toBeLessThanOrEqual(0.02);
        },
      ),
      { numRuns: 40 },
    );
  });
});
