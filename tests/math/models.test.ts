import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { blinnSpecular, phongSpecular, pixelError } from '../../src/math/index.ts';
import { clampedPow, halfSteps, powZeroBelow, stepPow } from '../../src/math/models.ts';

const RUNS = { numRuns: 300 };
const dotValue = fc.double({ min: -1, max: 1, noNaN: true });
const expo = fc.double({ min: 0, max: 2000, noNaN: true });

describe('clampedPow', () => {
  it('agrees with Math.pow within 1e-12 relative for e in [0, 2000], x in (0, 1]', () => {
    fc.assert(
      fc.property(fc.double({ min: Number.MIN_VALUE, max: 1, noNaN: true }), expo, (x, e) => {
        const want = Math.pow(x, e);
        // Below ~1e-300 the results are (nearly) subnormal and carry few significant bits: compare absolutely.
        expect(Math.abs(clampedPow(x, e) - want)).toBeLessThanOrEqual(1e-12 * want + 1e-300);
      }),
      { numRuns: 500 },
    );
  });

  it('agrees on a deterministic grid that includes the highlight region x → 1 and large e', () => {
    for (const x of [1, 1 - 1e-12, 0.999999, 0.9995, 0.99, 0.9, 0.7071, 0.5, 0.1, 1e-5]) {
      for (const e of [0, 1e-9, 0.5, 1, 4, 40, 400, 1600, 2000]) {
        const want = Math.pow(x, e);
        expect(Math.abs(clampedPow(x, e) - want)).toBeLessThanOrEqual(1e-12 * want + 1e-300);
      }
    }
  });

  it('clamps negative bases to 0 and uses 0^0 = 1', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1, max: 0, noNaN: true }),
        fc.double({ min: 1e-300, max: 2000, noNaN: true }),
        (x, e) => {
          expect(clampedPow(x, e)).toBe(0);
          expect(clampedPow(x, 0)).toBe(1);
        },
      ),
      RUNS,
    );
    expect(clampedPow(0, 0)).toBe(1);
    expect(clampedPow(-0, 0)).toBe(1);
    expect(clampedPow(0, 3)).toBe(0);
    expect(clampedPow(1, 0)).toBe(1);
    expect(clampedPow(1, 2000)).toBe(1);
  });
});

describe('phongSpecular and blinnSpecular', () => {
  it('are max(d, 0)^e, with an exponent of 0 giving a constant 1', () => {
    for (const fn of [phongSpecular, blinnSpecular]) {
      fc.assert(
        fc.property(dotValue, expo, (d, e) => {
          const want = e === 0 ? 1 : d <= 0 ? 0 : Math.pow(d, e);
          expect(Math.abs(fn(d, e) - want)).toBeLessThanOrEqual(1e-12 * want + 1e-300);
          expect(fn(d, 0)).toBe(1);
        }),
        RUNS,
      );
    }
  });

  it('the N·L cut-off gives 0 where N·L ≤ 0 and changes nothing where N·L > 0', () => {
    for (const fn of [phongSpecular, blinnSpecular]) {
      fc.assert(
        fc.property(dotValue, expo, dotValue, (d, e, nl) => {
          const cut = fn(d, e, nl, true);
          if (nl <= 0) expect(cut).toBe(0);
          else expect(cut).toBe(fn(d, e));
          // Without the flag, N·L is ignored.
          expect(fn(d, e, nl, false)).toBe(fn(d, e));
        }),
        RUNS,
      );
      expect(fn(0.9, 0, 0, true)).toBe(0);
      expect(fn(0.9, 10, -0, true)).toBe(0);
      expect(fn(0.9, 10, 1e-300, true)).toBeCloseTo(Math.pow(0.9, 10), 14);
    }
  });
});

describe('pixelError', () => {
  it('is 255((R·E)^r − (N·H)^{fr}) with both terms clamped', () => {
    fc.assert(
      fc.property(
        dotValue,
        dotValue,
        fc.double({ min: 0, max: 400, noNaN: true }),
        fc.double({ min: 0, max: 8, noNaN: true }),
        (re, nh, r, f) => {
          const p = (x: number, e: number) => (e === 0 ? 1 : x <= 0 ? 0 : Math.pow(x, e));
          const want = 255 * (p(re, r) - p(nh, f * r));
          expect(Math.abs(pixelError(re, nh, r, f) - want)).toBeLessThanOrEqual(1e-9);
        },
      ),
      RUNS,
    );
  });

  it('is 0 everywhere with the cut-off where N·L ≤ 0, and bounded by ±255', () => {
    fc.assert(
      fc.property(
        dotValue,
        dotValue,
        fc.double({ min: 0, max: 400, noNaN: true }),
        fc.double({ min: 0, max: 8, noNaN: true }),
        dotValue,
        (re, nh, r, f, nl) => {
          const y = pixelError(re, nh, r, f, nl, true);
          if (nl <= 0) expect(y).toBe(0);
          else expect(y).toBe(pixelError(re, nh, r, f));
          expect(Math.abs(pixelError(re, nh, r, f))).toBeLessThanOrEqual(255);
        },
      ),
      RUNS,
    );
  });

  it('the paper’s examples: 255 cos^10 45° ≈ 8 (second extreme case), and 0 at the highlight', () => {
    // E = z, L = −x, N = [−1, 0, 0]: R·E = 0 while N·H = cos 45°.
    expect(-pixelError(0, Math.SQRT1_2, 10, 1)).toBeCloseTo(255 / 32, 12);
    expect(Math.round(-pixelError(0, Math.SQRT1_2, 10, 1))).toBe(8);
    expect(pixelError(1, 1, 10, 4)).toBe(0);
    expect(pixelError(0.5, 0.3, 0, 4)).toBe(0);
  });

  it('rejects a non-finite dot product and a negative or non-finite exponent, naming the argument', () => {
    expect(() => pixelError(Number.NaN, 0.9, 10, 4)).toThrow(/re must be a finite number/);
    expect(() => pixelError(0.9, Number.NaN, 10, 4)).toThrow(/nh must be a finite number/);
    expect(() => pixelError(0.9, 0.9, 10, -4)).toThrow(/f must be/);
    expect(() => phongSpecular(0.5, -3)).toThrow(/r must be/);
    expect(() => blinnSpecular(0.5, Number.POSITIVE_INFINITY)).toThrow(/n must be/);
    expect(() => phongSpecular(0.5, 2, Number.NaN, true)).toThrow(/nl must be/);
  });
});

describe('stepPow: x^e by squaring for e in steps of ½', () => {
  it('halfSteps gives 2e for e a positive multiple of ½ up to 2^19, and 0 otherwise', () => {
    expect([0.5, 1, 7.5, 1000, 2 ** 19].map(halfSteps)).toEqual([1, 2, 15, 2000, 2 ** 20]);
    expect([0, 0.3, 7.25, 2 ** 19 + 0.5, -1, NaN, Infinity].map(halfSteps)).toEqual([0, 0, 0, 0, 0, 0, 0]);
  });

  it('agrees with clampedPow to 1e-12 relative, and is 0 at x ≤ 0 as clampedPow is', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1e-3, max: 1, noNaN: true }),
        fc.integer({ min: 1, max: 2000 }),
        (x, k) => {
          const e = k / 2,
            want = clampedPow(x, e);
          expect(Math.abs(stepPow(x, e, halfSteps(e)) - want)).toBeLessThanOrEqual(1e-12 * want + 1e-300);
        },
      ),
      { numRuns: 500, seed: 1222 },
    );
    expect(stepPow(0, 5, halfSteps(5))).toBe(0);
    expect(stepPow(-0.5, 2.5, halfSteps(2.5))).toBe(0);
    // Off the steps it is clampedPow itself, 0^0 = 1 included.
    expect(stepPow(0.7, 7.3, halfSteps(7.3))).toBe(clampedPow(0.7, 7.3));
    expect(stepPow(0, 0, halfSteps(0))).toBe(1);
  });
});

describe('powZeroBelow: where clampedPow underflows to exactly 0', () => {
  it('every x below it gives clampedPow(x, e) = 0, for e from 1e-3 to 1e7', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1e-3, max: 1e7, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (e, u) => {
          const zero = powZeroBelow(e);
          // Just below the threshold, and anywhere below it.
          expect(clampedPow(zero * (1 - 2 ** -52), e)).toBe(0);
          expect(clampedPow(zero * u, e)).toBe(0);
        },
      ),
      { numRuns: 500 },
    );
  });

  it('is close to the true underflow point, so the skip is not idle: x a little above it gives a power > 0', () => {
    for (const e of [1, 4, 40, 1000, 16_000]) {
      const zero = powZeroBelow(e);
      // exp underflows near −745.13; at e·log x = −740 the power is still above 0 (a subnormal number).
      expect(clampedPow(Math.exp(-740 / e), e)).toBeGreaterThan(0);
      expect(Math.exp(-740 / e)).toBeGreaterThan(zero);
    }
  });

  it('is −∞ for e = 0, where 0^0 = 1 and nothing may be skipped', () => {
    expect(powZeroBelow(0)).toBe(-Infinity);
    expect(clampedPow(0, 0)).toBe(1);
  });
});
