/**
 * minimiseBySlope: the minimum of a unimodal function inside its range or at either end, from any guess;
 * brentBracket: the zero of an increasing function, bracketed to a tolerance.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { brentBracket, minimiseBySlope, type Slopes } from '../../src/math/minimise.ts';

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

describe('brentBracket', () => {
  /** Checks the bracket [a, b] of the increasing g's zero in [lo, hi]; returns the evaluations it took. */
  function bracketOf(g: (x: number) => number, lo: number, hi: number, tol: number): number {
    let calls = 0;
    const counted = (x: number) => {
      calls++;
      expect(x).toBeGreaterThan(lo);
      expect(x).toBeLessThan(hi);
      return g(x);
    };
    const [a, b] = brentBracket(counted, lo, hi, g(lo), g(hi), tol);
    expect(lo <= a && a < b && b <= hi, `[${a}, ${b}] in [${lo}, ${hi}]`).toBe(true);
    expect(b - a).toBeLessThanOrEqual(tol);
    expect(g(a)).toBeLessThan(0);
    expect(g(b)).toBeGreaterThanOrEqual(0);
    return calls;
  }

  it('brackets the zero of an increasing function to the tolerance, evaluating only inside the range', () => {
    // Smooth, steep, flat then rising (the plateau's end of bestFactor), and a step.
    const shapes: ((x: number, t: number) => number)[] = [
      (x, t) => x - t + 3 * (x - t) ** 3,
      (x, t) => Math.tanh(200 * (x - t)),
      (x, t) => (x < t ? -1e-9 : (x - t) ** 2 - 1e-9),
      (x, t) => (x < t ? -1 : 1),
      (x, t) => Math.exp(x) - Math.exp(t),
    ];
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: shapes.length - 1 }),
        fc.double({ min: -4, max: 4, noNaN: true }),
        fc.double({ min: 0.01, max: 5, noNaN: true }),
        fc.double({ min: 0.01, max: 5, noNaN: true }),
        fc.constantFrom(1e-3, 1e-9, 1e-12),
        (k, t, below, above, tol) => {
          const g = (x: number) => shapes[k]!(x, t);
          const lo = t - below,
            hi = t + above;
          fc.pre(g(lo) < 0 && g(hi) >= 0);
          // At worst a few times bisection's count (Brent's method falls back on bisection).
          expect(bracketOf(g, lo, hi, tol)).toBeLessThanOrEqual(
            3 * Math.ceil(Math.log2((hi - lo) / tol)) + 3,
          );
        },
      ),
    );
  });

  it('closes on a smooth zero in far fewer evaluations than bisection', () => {
    // Bisection would take 43 halvings from a bracket of 10 to 1e-12.
    expect(bracketOf((x) => Math.sinh(x - 1.234), -3, 7, 1e-12)).toBeLessThanOrEqual(12);
  });
});
