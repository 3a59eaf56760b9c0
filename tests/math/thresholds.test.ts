import { describe, expect, it } from 'vitest';
import {
  coplanarExponentAt,
  coplanarPixelError,
  errorSurface,
  leWhereStdReaches,
  surfaceStats,
} from '../../src/math/index.ts';
import { bisectWhere, firstCrossing } from '../../src/math/minimise.ts';

/** The worst coplanar |error| at exponent r, by a dense scan of eq. 6 over ρ (independent of maxima.ts). */
function worstCoplanar(r: number, f: number): number {
  let worst = 0;
  for (let k = 0; k <= 18000; k++) worst = Math.max(worst, Math.abs(coplanarPixelError(k / 100, r, f)));
  return worst;
}

const std = (le: number, r: number) =>
  surfaceStats(errorSurface({ leDeg: le, r, f: 4, nPhi: 181, nTheta: 181 }).z).std;

describe('bisectWhere and firstCrossing', () => {
  it('narrow a bracket to the tolerance, find the first of several crossings, and report none', () => {
    const [a, b] = bisectWhere((x) => x * x > 2, 0, 2, 1e-12);
    expect(b - a).toBeLessThanOrEqual(1e-12);
    expect(a).toBeLessThanOrEqual(Math.SQRT2);
    expect(b).toBeGreaterThanOrEqual(Math.SQRT2);
    // cos x − 0.5 crosses at π/3 and 5π/3: the first one.
    expect(firstCrossing((x) => Math.cos(x) - 0.5, 0, 6, 60, 1e-12)).toBeCloseTo(Math.PI / 3, 11);
    expect(firstCrossing((x) => x + 1, 0, 1, 10, 1e-6)).toBeNull();
  });
});

describe('coplanarExponentAt', () => {
  it('is the exponent where the worst coplanar error crosses the level (eq. 6, scanned over ρ)', () => {
    for (const [level, f] of [
      [10, 4],
      [1, 4],
      [3, 4],
    ] as const) {
      const r = coplanarExponentAt(level, f);
      expect(r).not.toBeNull();
      expect(worstCoplanar((r as number) * 0.99, f)).toBeGreaterThan(level);
      expect(worstCoplanar((r as number) * 1.01, f)).toBeLessThan(level);
    }
  });
  it('is null when the error never crosses the level, and rejects bad input', () => {
    expect(coplanarExponentAt(300)).toBeNull();
    // With f = 3 the two terms disagree at every exponent: the worst error tends to a constant above 5.
    expect(worstCoplanar(1000, 3)).toBeGreaterThan(5);
    expect(coplanarExponentAt(5, 3)).toBeNull();
    expect(() => coplanarExponentAt(Number.NaN)).toThrow(RangeError);
    expect(() => coplanarExponentAt(10, -1)).toThrow(RangeError);
  });
});

describe('leWhereStdReaches', () => {
  it('is the [L,E] at which the standard deviation of the 181 × 181 surface reaches the level', () => {
    for (const r of [40, 180]) {
      const le = leWhereStdReaches(10, r);
      expect(le).not.toBeNull();
      expect(std((le as number) - 0.5, r)).toBeLessThan(10);
      expect(std((le as number) + 0.5, r)).toBeGreaterThan(10);
    }
  });
  it('finds the first crossing where the standard deviation first falls (r = 1), not only a monotone one', () => {
    // At r = 1 the standard deviation falls from [L,E] = 0° to about 60°, then rises past 100 levels.
    expect(std(0, 1)).toBeGreaterThan(15);
    expect(std(60, 1)).toBeLessThan(15);
    const le = leWhereStdReaches(15, 1) as number;
    expect(le).not.toBeNull();
    expect(std(le - 0.5, 1)).toBeGreaterThan(15);
    expect(std(le + 0.5, 1)).toBeLessThan(15);
  });
  it('moves to larger [L,E] as the exponent grows, and is null for an unreachable level', () => {
    expect(leWhereStdReaches(10, 180) as number).toBeGreaterThan(leWhereStdReaches(10, 40) as number);
    expect(leWhereStdReaches(1000, 40)).toBeNull();
    expect(() => leWhereStdReaches(10, Number.POSITIVE_INFINITY)).toThrow(RangeError);
  });
});
