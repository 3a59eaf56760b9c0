import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  gaussLegendre,
  gradedRule,
  hemisphereRule,
  integrateHemisphere,
  negligibleBelow,
} from '../../src/math/hemisphere.ts';
import { bruteHemisphere, rel } from './first-principles.ts';

describe('gaussLegendre', () => {
  it('integrates every monomial of degree ≤ 2n − 1 exactly on [−1, 1] (1e-13)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 40 }), fc.nat(), (n, k0) => {
        const k = k0 % (2 * n);
        const { x, w } = gaussLegendre(n);
        let s = 0;
        for (let i = 0; i < n; i++) s += (w[i] as number) * Math.pow(x[i] as number, k);
        const exact = k % 2 === 1 ? 0 : 2 / (k + 1);
        expect(Math.abs(s - exact)).toBeLessThan(1e-13);
      }),
    );
  });

  it('is not exact one degree higher (x^{2n}), so the test above could fail', () => {
    for (const n of [1, 2, 3, 5]) {
      const { x, w } = gaussLegendre(n);
      let s = 0;
      for (let i = 0; i < n; i++) s += (w[i] as number) * Math.pow(x[i] as number, 2 * n);
      expect(Math.abs(s - 2 / (2 * n + 1))).toBeGreaterThan(1e-3);
    }
  });

  it('has ascending nodes inside (−1, 1) and positive weights', () => {
    for (const n of [1, 7, 16, 64]) {
      const { x, w } = gaussLegendre(n);
      for (let i = 0; i < n; i++) {
        expect(Math.abs(x[i] as number)).toBeLessThan(1);
        expect(w[i] as number).toBeGreaterThan(0);
        if (i > 0) expect(x[i] as number).toBeGreaterThan(x[i - 1] as number);
      }
    }
  });

  it('rejects a non-integer or out-of-range n', () => {
    expect(() => gaussLegendre(0)).toThrow(RangeError);
    expect(() => gaussLegendre(2.5)).toThrow(/n must be an integer/);
    expect(() => gaussLegendre(NaN)).toThrow(RangeError);
  });
});

describe('gradedRule', () => {
  it('resolves a Gaussian of width σ = 1e-3 on [0, π] to 1e-12 with panels graded from σ', () => {
    const sigma = 1e-3,
      c = 1.1;
    const { x, w } = gradedRule(0, Math.PI, c, sigma);
    let s = 0;
    for (let i = 0; i < x.length; i++)
      s += (w[i] as number) * Math.exp(-((((x[i] as number) - c) / sigma) ** 2));
    expect(rel(s, sigma * Math.sqrt(Math.PI))).toBeLessThan(1e-12);
    // A few hundred nodes, not the ~3000 a uniform rule would need for the same panel width.
    expect(x.length).toBeLessThan(400);
  });

  it('integrates polynomials exactly whatever the centre and extra breakpoints', () => {
    const { x, w } = gradedRule(-1, 3, 2.9, 0.01, 4, [0.5, 5]);
    let s = 0;
    for (let i = 0; i < x.length; i++) s += (w[i] as number) * (x[i] as number) ** 7;
    expect(rel(s, (3 ** 8 - 1) / 8)).toBeLessThan(1e-13);
  });

  it('rejects an empty interval or a non-positive scale', () => {
    expect(() => gradedRule(1, 1, 1, 0.1)).toThrow(/a must be below b/);
    expect(() => gradedRule(0, 1, 0.5, 0)).toThrow(/s must be above 0/);
    expect(() => gradedRule(0, 1, NaN, 0.1)).toThrow(RangeError);
  });
});

describe('hemisphereRule', () => {
  it('has total weight 2π, the hemisphere’s solid angle (1e-13)', () => {
    for (const even of [false, true]) {
      const rule = hemisphereRule(37, 0.02, 16, even);
      expect(
        rel(
          integrateHemisphere(rule, () => 1),
          2 * Math.PI,
        ),
      ).toBeLessThan(1e-13);
    }
  });

  it('integrates the cosine lobe N_z^n about the pole to 2π/(n + 1) (1e-10), narrow or wide', () => {
    for (const n of [0, 1, 10, 100, 1000, 10000]) {
      const rule = hemisphereRule(90, 1 / Math.sqrt(1 + n));
      expect(
        rel(
          integrateHemisphere(rule, (_x, _y, z) => Math.pow(z, n)),
          (2 * Math.PI) / (n + 1),
        ),
      ).toBeLessThan(1e-10);
    }
  });

  it('integrates a lobe about a tilted axis like a fine brute-force grid (1e-6)', () => {
    const a = 50 * (Math.PI / 180);
    const g = (x: number, _y: number, z: number) =>
      Math.pow(Math.max(0, -x * Math.sin(a) + z * Math.cos(a)), 40);
    const q = integrateHemisphere(hemisphereRule(40, 1 / Math.sqrt(41)), g);
    const b = bruteHemisphere((n) => g(n[0], n[1], n[2]), 2000);
    expect(rel(q, b)).toBeLessThan(1e-6);
  });

  it('with evenInY matches the full rule for even integrands and (by design) not for odd ones', () => {
    const full = hemisphereRule(60, 0.05),
      half = hemisphereRule(60, 0.05, 16, true);
    const even = (x: number, y: number, z: number) => Math.exp(2 * x - y * y + z);
    expect(rel(integrateHemisphere(half, even), integrateHemisphere(full, even))).toBeLessThan(1e-12);
    const odd = (_x: number, y: number) => y;
    expect(Math.abs(integrateHemisphere(full, odd))).toBeLessThan(1e-12);
    expect(integrateHemisphere(half, odd)).toBeGreaterThan(1);
  });

  it('rejects a centre outside [0°, 180°]', () => {
    expect(() => hemisphereRule(-1, 0.1)).toThrow(/phiCenter must be in/);
  });
});

describe('negligibleBelow', () => {
  it('bounds max(x, 0)^e by 1e-30 below it, and is −Infinity for e = 0', () => {
    for (const e of [0.5, 1, 10, 1000]) {
      const c = negligibleBelow(e);
      expect(Math.pow(c * (1 - 1e-9), e)).toBeLessThan(1e-30);
      expect(Math.pow(c, e)).toBeCloseTo(1e-30, 40);
    }
    expect(negligibleBelow(0)).toBe(-Infinity);
  });
});
