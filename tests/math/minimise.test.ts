/** minimiseBySlope: the minimum of a unimodal function inside its range or at either end, from any guess. */
import { describe, expect, it } from 'vitest';
import { minimiseBySlope, type Slopes } from '../../src/math/minimise.ts';

/** g(x) = cosh(x − m) − 1 (convex, least at m) with its derivatives, counting the calls. */
function coshAbout(m: number, calls: { n: number }): (x: number) => Slopes {
  return (x) => {
    calls.n++;
    return { s: Math.cosh(x - m) - 1, ds: Math.sinh(x - m), d2s: Math.cosh(x - m) };
  };
}

describe('minimiseBySlope', () => {
  it('finds an inner minimum to the tolerance, and an end when the minimum lies past it, from guesses anywhere', () => {
    for (const m of [-5, -3, -1.2, 0, 0.7, 2.9, 3, 6]) {
      for (const guess of [-3, -1, 0, 1.5, 3, 10]) {
        const calls = { n: 0 };
        const { x, at } = minimiseBySlope(coshAbout(m, calls), -3, 3, 1e-9, guess);
        const want = Math.min(3, Math.max(-3, m));
        expect(Math.abs(x - want), `m ${m}, guess ${guess}`).toBeLessThanOrEqual(1e-9);
        // The slopes returned are g's at the x returned.
        expect(at.s).toBe(Math.cosh(x - m) - 1);
        expect(calls.n, `m ${m}, guess ${guess}`).toBeLessThan(40);
      }
    }
  });

  it("takes Halley's steps given g‴: the same minimum in fewer calls than Newton's", () => {
    // g = x⁴/4 + x²/2 − 2x (convex, least where x³ + x = 2, at x = 1): Newton's error squares at each
    // step, Halley's cubes.
    const quartic =
      (third: boolean, calls: { n: number }) =>
      (x: number): Slopes => {
        calls.n++;
        const v = { s: x ** 4 / 4 + x ** 2 / 2 - 2 * x, ds: x ** 3 + x - 2, d2s: 3 * x ** 2 + 1 };
        return third ? { ...v, d3s: 6 * x } : v;
      };
    for (const guess of [-2, 0, 0.4, 1.6, 2.5]) {
      const newton = { n: 0 },
        halley = { n: 0 };
      const a = minimiseBySlope(quartic(false, newton), -3, 3, 1e-12, guess);
      const b = minimiseBySlope(quartic(true, halley), -3, 3, 1e-12, guess);
      expect(Math.abs(a.x - 1), `guess ${guess}`).toBeLessThanOrEqual(1e-12);
      expect(Math.abs(b.x - 1), `guess ${guess}`).toBeLessThanOrEqual(1e-12);
      expect(halley.n, `guess ${guess}`).toBeLessThan(newton.n);
    }
  });

  it('keeps to the bracket when Newton steps would leave it (g″ ≤ 0 far from the minimum)', () => {
    // g = −exp(−(x − 1)²): concave beyond |x − 1| > 1/√2, so Newton alone would head the wrong way.
    const g = (x: number): Slopes => {
      const e = Math.exp(-((x - 1) ** 2));
      return { s: -e, ds: 2 * (x - 1) * e, d2s: (2 - 4 * (x - 1) ** 2) * e };
    };
    for (const guess of [-2.5, -1, 2.5]) {
      expect(Math.abs(minimiseBySlope(g, -3, 3, 1e-10, guess).x - 1)).toBeLessThanOrEqual(1e-9);
    }
  });
});
