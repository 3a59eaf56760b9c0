import { describe, expect, it } from 'vitest';
import {
  coplanarExponentAt,
  coplanarPixelError,
  errorSurface,
  leWhereStdReaches,
  surfaceStats,
} from '../../../src/math/index.ts';
import { bisect } from '../../../src/math/minimise.ts';

/** The worst coplanar |error| at exponent r, by a dense scan of eq. 6 over ρ (independent of maxima.ts). */
function worstCoplanar(r: number, f: number): number {
  let worst = 0;
  for (let k = 0; k <= 18000; k++) worst = Math.max(worst, Math.abs(coplanarPixelError(k / 100, r, f)));
  return worst;
}

const std = (le: number, r: number) =>
  surfaceStats(errorSurface({ leDeg: le, r, f: 4, nPhi: 181, nTheta: 181 }).z).std;

describe('bisect', () => {
  it('finds a crossing to the tolerance and refuses a bracket without a sign change', () => {
    expect(bisect((x) => x * x - 2, 0, 2, 1e-12)).toBeCloseTo(Math.SQRT2, 11);
    expect(bisect((x) => 1 - x, 0, 3, 1e-9)).toBeCloseTo(1, 8);
    expect(() => bisect((x) => x + 1, 0, 1, 1e-6)).toThrow(RangeError);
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
  it('moves to larger [L,E] as the exponent grows, and is null for an unreachable level', () => {
    expect(leWhereStdReaches(10, 180) as number).toBeGreaterThan(leWhereStdReaches(10, 40) as number);
    expect(leWhereStdReaches(1000, 40)).toBeNull();
    expect(() => leWhereStdReaches(10, Number.POSITIVE_INFINITY)).toThrow(RangeError);
  });
});
