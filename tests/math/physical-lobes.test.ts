import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { hemisphereRule, integrateHemisphere } from '../../src/math/hemisphere.ts';
import {
  alphaFromBlinnExponent,
  beckmannD,
  blinnExponentFromAlpha,
  blinnPhongNormalization,
  compareToReference,
  cookTorrance,
  cookTorranceG,
  normalizedBlinnPhong,
  normalizedPhong,
  schlickFresnel,
  threeJsBlinnPhong,
} from '../../src/math/physical-lobes.ts';
import { bruteHemisphere, cpow, DEG, dot, rel, unit, type V } from './first-principles.ts';

// The surface normal is +z throughout; hemisphere.ts's rule (tested on its own) integrates over the unit
// vectors with z ≥ 0 — here the directions L (or H) — in the paper's parametrisation, the pole at φ = θ = 90°.
const N: V = [0, 0, 1];

/** The eye at angle γ (degrees) from N in the xz-plane, on the +x side. */
const eyeAt = (gammaDeg: number): V => [Math.sin(gammaDeg * DEG), 0, Math.cos(gammaDeg * DEG)];

/**
 * The albedo ∫ brdf(L, E) (N·L) dω_L for the eye at γ, on a rule graded about the mirror direction of E
 * (φ = 90° − γ) on the lobe's scale.
 */
function albedo(brdf: (L: V, E: V) => number, gammaDeg: number, scale: number): number {
  const E = eyeAt(gammaDeg);
  const rule = hemisphereRule(90 - gammaDeg, scale, 16, true);
  const L: V = [0, 0, 0];
  return integrateHemisphere(rule, (x, y, z) => {
    L[0] = x;
    L[1] = y;
    L[2] = z;
    return brdf(L, E) * z;
  });
}

/** R·E = 2(N·L)(N·E) − L·E for N = +z. */
const reDot = (L: V, E: V) => 2 * L[2] * E[2] - dot(L, E);
/** N·H for N = +z, with H = (L + E)/|L + E|. */
const nhDot = (L: V, E: V) => unit([L[0] + E[0], L[1] + E[1], L[2] + E[2]])[2];

describe('beckmannD and the exponent mapping', () => {
  it('is a normalised microfacet distribution: ∫ D (N·H) dω_H = 1 (1e-8)', () => {
    for (const alpha of [0.02, 0.1, 0.3, 0.6, 1]) {
      const rule = hemisphereRule(90, alpha / 4);
      expect(
        rel(
          integrateHemisphere(rule, (_x, _y, z) => beckmannD(z, alpha) * z),
          1,
        ),
      ).toBeLessThan(1e-8);
    }
  });

  it('has the CDF 1 − exp(−tan²t/α²) of the angle from N (the slope distribution is Gaussian)', () => {
    const alpha = 0.4,
      t = 25 * DEG;
    const rule = hemisphereRule(90, alpha / 4);
    const within = integrateHemisphere(rule, (_x, _y, z) => (z >= Math.cos(t) ? beckmannD(z, alpha) * z : 0));
    // The cap's edge cuts the panels, so this one is only good to ~1e-3.
    expect(Math.abs(within - (1 - Math.exp(-(Math.tan(t) ** 2) / alpha ** 2)))).toBeLessThan(2e-3);
  });

  it('maps n = 2/α² − 2 so the peaks agree: D(1) = (n + 2)/(2π), and round-trips', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1e4, noNaN: true }), (n) => {
        const a = alphaFromBlinnExponent(n);
        expect(rel(beckmannD(1, a), normalizedBlinnPhong(1, n, 'ndf'))).toBeLessThan(1e-12);
        expect(Math.abs(blinnExponentFromAlpha(a) - n)).toBeLessThan(1e-9 * Math.max(1, n));
      }),
    );
    expect(alphaFromBlinnExponent(0)).toBe(1);
  });

  it('behaves like c^{n−2} next to the peak, not c^n: the lobes the comparison weighs differ in width', () => {
    for (const n of [40, 200]) {
      const a = alphaFromBlinnExponent(n),
        c = Math.cos(0.01);
      const k = Math.log(beckmannD(c, a) / beckmannD(1, a)) / Math.log(c);
      expect(Math.abs(k - (n - 2))).toBeLessThan(0.01 * n);
    }
  });

  it('is 0 for N·H ≤ 0 and rejects a bad α', () => {
    expect(beckmannD(0, 0.3)).toBe(0);
    expect(beckmannD(-0.5, 0.3)).toBe(0);
    expect(() => beckmannD(0.5, 0)).toThrow(/alpha must be at least 1e-150/);
    expect(() => beckmannD(NaN, 0.3)).toThrow(/nh must be a finite number/);
    expect(() => alphaFromBlinnExponent(-1)).toThrow(/n must be in/);
  });
});

describe('normalizedPhong, (r + 2)/(2π)·max(R·E, 0)^r (modified Phong, Lewis 1994)', () => {
  it('has albedo ∫ f (N·L) dω_L = 1 (1e-9) for the eye along N, for any r', () => {
    for (const r of [0, 1, 10, 100, 1000]) {
      const a = albedo((L, E) => normalizedPhong(reDot(L, E), r), 0, 0.5 / Math.sqrt(1 + r));
      expect(rel(a, 1)).toBeLessThan(1e-9);
    }
  });

  it('has albedo below 1 for oblique eyes, falling as the eye tilts (the tilted lobe is clipped)', () => {
    const r = 20;
    const a = [30, 60, 85].map((g) =>
      albedo((L, E) => normalizedPhong(reDot(L, E), r), g, 0.5 / Math.sqrt(1 + r)),
    );
    expect(a[0] as number).toBeLessThan(1);
    expect(a[1] as number).toBeLessThan(a[0] as number);
    expect(a[2] as number).toBeLessThan(a[1] as number);
  });

  it('normalises the lobe without the cosine by (r + 1)/(2π) instead: ∫ max(R·E, 0)^r dω_L = 2π/(r + 1)', () => {
    const r = 30;
    const a = albedo((L, E) => cpow(reDot(L, E), r) / L[2], 0, 0.5 / Math.sqrt(1 + r));
    expect(rel(a, (2 * Math.PI) / (r + 1))).toBeLessThan(1e-9);
  });
});

describe('normalizedBlinnPhong', () => {
  it("'ndf', (n + 2)/(2π): ∫ D (N·H) dω_H = 1 exactly, for any n", () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 2000, noNaN: true }), (n) => {
        const rule = hemisphereRule(90, 0.5 / Math.sqrt(1 + n));
        const s = integrateHemisphere(rule, (_x, _y, z) => normalizedBlinnPhong(z, n, 'ndf') * z);
        // The quadrature's own error: about 1e-9 at n → 0, where the graded rule is widest.
        expect(rel(s, 1)).toBeLessThan(1e-8);
      }),
      { numRuns: 20 },
    );
  });

  it("'brdf', (n + 2)(n + 4)/(8π(2^{−n/2} + n)) (Giesen 2009): albedo 1 for the eye along N (1e-9)", () => {
    for (const n of [0, 1, 4, 10, 100, 1000]) {
      const a = albedo((L, E) => normalizedBlinnPhong(nhDot(L, E), n, 'brdf'), 0, 0.5 / Math.sqrt(1 + n));
      expect(rel(a, 1)).toBeLessThan(1e-9);
    }
  });

  it("'brdf-approx', (n + 8)/(8π) (Real-Time Rendering): exact at n = 0, at most ~7.5% too bright", () => {
    const excess = (n: number) => ((n + 8) * (n + Math.pow(2, -n / 2))) / ((n + 2) * (n + 4));
    for (const n of [0, 2, 10, 100]) {
      const a = albedo(
        (L, E) => normalizedBlinnPhong(nhDot(L, E), n, 'brdf-approx'),
        0,
        0.5 / Math.sqrt(1 + n),
      );
      expect(rel(a, excess(n))).toBeLessThan(1e-9);
    }
    expect(excess(0)).toBe(1);
    let worst = 0,
      at = 0;
    for (let n = 0; n <= 2000; n += 0.05) {
      if (excess(n) > worst) {
        worst = excess(n);
        at = n;
      }
      expect(excess(n)).toBeGreaterThanOrEqual(1);
    }
    // Measured: the largest excess is 1.0750 near n = 10.1; for large n it is about 1 + 2/n.
    expect(worst).toBeGreaterThan(1.07);
    expect(worst).toBeLessThan(1.08);
    expect(at).toBeGreaterThan(8);
    expect(at).toBeLessThan(12);
    expect(Math.abs((excess(1000) - 1) * 1000 - 2)).toBeLessThan(0.05);
  });

  it('has the three factors in the documented order and rejects an unknown kind', () => {
    for (const n of [1, 10, 100]) {
      expect(blinnPhongNormalization(n, 'brdf')).toBeLessThan(blinnPhongNormalization(n, 'brdf-approx'));
      expect(blinnPhongNormalization(n, 'brdf')).toBeLessThan(blinnPhongNormalization(n, 'ndf'));
    }
    expect(() => blinnPhongNormalization(10, 'phong' as 'ndf')).toThrow(/kind must be/);
  });
});

describe('threeJsBlinnPhong (three.js r187 BRDF_BlinnPhong)', () => {
  it('with F = 1 has albedo (n + 2^{−n/2})/(n + 4) < 1 for the eye along N: G = (N·L)(N·E) darkens it', () => {
    for (const n of [1, 30, 300]) {
      const a = albedo(
        (L, E) => threeJsBlinnPhong(nhDot(L, E), dot(E, unit([L[0] + E[0], L[1] + E[1], L[2] + E[2]])), n, 1),
        0,
        0.5 / Math.sqrt(1 + n),
      );
      expect(rel(a, (n + Math.pow(2, -n / 2)) / (n + 4))).toBeLessThan(1e-9);
    }
  });

  it('uses Epic’s fit of Schlick: ≈ f0 at normal incidence, 1 at grazing, within 0.015 of (1 − c)⁵', () => {
    // The fit 2^{−12.54} at c = 1 is 1.7e-4, not 0.
    expect(Math.abs(threeJsBlinnPhong(1, 1, 10, 0.04) / (0.25 * (6 / Math.PI)) - 0.04)).toBeLessThan(2e-4);
    expect(threeJsBlinnPhong(1, 0, 10, 0.04) / (0.25 * (6 / Math.PI))).toBeCloseTo(1, 12);
    for (let c = 0; c <= 1; c += 0.01) {
      const ours = threeJsBlinnPhong(1, c, 0, 0) / (0.25 / Math.PI);
      expect(Math.abs(ours - schlickFresnel(0, c))).toBeLessThan(0.015);
    }
  });
});

describe('cookTorrance', () => {
  it('with F = G = 1 has albedo 1 − exp(−1/α²) for the eye along N (the Beckmann mass with θ_H ≤ 45°)', () => {
    for (const alpha of [0.2, 0.5, 0.8]) {
      const a = albedo((L, E) => cookTorrance(L, N, E, alpha, undefined, false), 0, alpha / 4);
      expect(Math.abs(a - (1 - Math.exp(-1 / alpha ** 2)))).toBeLessThan(1e-6);
    }
  });

  it('loses energy to G and to Fresnel, never gains: albedo ≤ 1 for any eye and roughness', () => {
    for (const alpha of [0.1, 0.4, 0.9]) {
      for (const g of [0, 45, 80]) {
        const plain = albedo((L, E) => cookTorrance(L, N, E, alpha, undefined, false), g, alpha / 4);
        const withG = albedo((L, E) => cookTorrance(L, N, E, alpha), g, alpha / 4);
        const withF = albedo((L, E) => cookTorrance(L, N, E, alpha, 0.04), g, alpha / 4);
        expect(withG).toBeLessThanOrEqual(plain + 1e-12);
        expect(withF).toBeLessThan(withG);
        expect(withG).toBeLessThanOrEqual(1 + 1e-12);
      }
    }
  });

  it('is reciprocal, f(L, E) = f(E, L), and 0 outside the BRDF domain', () => {
    const dir = fc
      .tuple(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: 0.05, max: 1, noNaN: true }),
      )
      .map((v) => unit(v));
    fc.assert(
      fc.property(dir, dir, fc.double({ min: 0.05, max: 1, noNaN: true }), (L, E, alpha) => {
        fc.pre(dot(L, E) > -0.99);
        expect(cookTorrance(L, N, E, alpha, 0.5)).toBeCloseTo(cookTorrance(E, N, L, alpha, 0.5), 9);
      }),
    );
    expect(cookTorrance([0, 0, -1], N, [0, 0, 1], 0.3)).toBe(0);
    expect(cookTorranceG(1, 0.5, 0.5, 0)).toBe(0);
    expect(() => cookTorrance([0, 0, 1], N, [0, 0, 1], 0.3, 2)).toThrow(/f0 must be in/);
  });
});

describe('compareToReference (Hall 1989, quoted by the paper: N·H follows Torrance–Sparrow more closely)', () => {
  it('finds N·H closer to the Beckmann lobe for [L,E] ∈ {30°, 90°, 150°}, r ∈ {10, 50}, by a growing factor', () => {
    // Measured relL2 ratios R.E/N.H: 1.15, 17.6, 95 (r = 10) and 7.1, 91, 418 (r = 50).
    for (const r of [10, 50]) {
      const c30 = compareToReference({ leDeg: 30, r }),
        c90 = compareToReference({ leDeg: 90, r }),
        c150 = compareToReference({ leDeg: 150, r });
      for (const c of [c30, c90, c150]) {
        expect(c.closer).toBe('nh');
        expect(c.re.rms).toBeGreaterThan(c.nh.rms);
        expect(c.re.maxAbs).toBeGreaterThan(c.nh.maxAbs);
      }
      expect(c30.ratio).toBeGreaterThan(1.1);
      expect(c90.ratio).toBeGreaterThan(10);
      expect(c150.ratio).toBeGreaterThan(c90.ratio);
      expect(c90.ratio).toBeGreaterThan(c30.ratio);
    }
  });

  it('against D alone, the N·H distance hardly depends on [L,E] (both are functions of N·H)', () => {
    const d = [0, 30, 60, 90, 120, 150].map((leDeg) => compareToReference({ leDeg, r: 10 }).nh.relL2);
    for (const x of d) expect(rel(x, d[0] as number)).toBeLessThan(0.1);
    // It is the c^n against c^{n−2}-like shape difference, ~1.7% of the lobe for r = 10, shrinking like 1/r.
    expect(d[0] as number).toBeLessThan(0.03);
    expect(compareToReference({ leDeg: 90, r: 50 }).nh.relL2).toBeLessThan((d[0] as number) / 3);
  });

  it('finds N·H closer to the Cook–Torrance radiance D·G/(4 N·E) too, by less (measured 1.04–6.7)', () => {
    for (const r of [10, 50]) {
      for (const leDeg of [0, 30, 90, 150]) {
        const c = compareToReference({ leDeg, r, reference: 'cookTorrance' });
        expect(c.closer).toBe('nh');
        expect(c.ratio).toBeGreaterThan(leDeg >= 90 ? 2 : 1);
      }
    }
  });

  it('agrees with a brute-force 600 × 300 grid (relL2 to 1e-4)', () => {
    const leDeg = 90,
      r = 10,
      n = 40;
    const c = compareToReference({ leDeg, r });
    const a = leDeg * DEG,
      L: V = [-Math.sin(a), 0, Math.cos(a)],
      H: V = [-Math.sin(a / 2), 0, Math.cos(a / 2)];
    const ref = (v: V) => beckmannD(dot(v, H), c.alpha) / beckmannD(1, c.alpha);
    const re = (v: V) => cpow(2 * v[2] * dot(v, L) - L[2], r);
    const d2 = bruteHemisphere((v) => (re(v) - ref(v)) ** 2, 600, true);
    const r2 = bruteHemisphere((v) => ref(v) ** 2, 600, true);
    const h2 = bruteHemisphere((v) => (cpow(dot(v, H), n) - ref(v)) ** 2, 600, true);
    expect(rel(c.re.relL2, Math.sqrt(d2 / r2))).toBeLessThan(1e-4);
    expect(rel(c.nh.relL2, Math.sqrt(h2 / r2))).toBeLessThan(1e-4);
    expect(c.n).toBe(40);
    expect(c.alpha).toBeCloseTo(Math.sqrt(2 / 42), 14);
  });

  it('rejects bad options', () => {
    expect(() => compareToReference({ leDeg: 180, r: 10, reference: 'cookTorrance' })).toThrow(/below 180/);
    expect(() => compareToReference({ leDeg: 90, r: 0 })).toThrow(/f·r must be above 0/);
    expect(() => compareToReference({ leDeg: 90, r: 10, reference: 'ggx' as 'beckmann' })).toThrow(
      /reference must be/,
    );
  });
});

describe('beckmannD at extreme inputs', () => {
  it('gives 0, not NaN, where c⁴ underflows', () => {
    expect(beckmannD(1e-100, 0.5)).toBe(0);
    expect(beckmannD(1e-160, 1)).toBe(0);
  });
});
