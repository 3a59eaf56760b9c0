import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  betaDeg,
  blinnExponent,
  coplanarReFromNh,
  coplanarRhoDeg,
  cosRhoEq7,
  cosRhoEq8,
  cosRhoEq8H,
  eq10,
  eq11,
  halfVector,
  nhDot,
  nuDeg,
  phongExponent,
  reDot,
  reEq9,
  requiredF,
  rhoDeg,
  toPaperFrame,
  vec3,
} from '../../src/math/index.ts';
import {
  angleDeg,
  anyVector,
  DEG,
  det3,
  dot3,
  lin3,
  norm3,
  orthogonalTo,
  unit3,
  unitVector,
  type V,
} from './helpers.ts';

const RUNS = { numRuns: 300 };
const notOpposite = (L: V, E: V) => norm3(lin3(L, 1, E, 1)) > 1e-3;

/** Coplanar unit L, N, E: three angles in the plane spanned by orthonormal u, v. */
const coplanarTriple = fc
  .tuple(
    unitVector,
    unitVector,
    fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
    fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
    fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  )
  .map(([u0, w, a, b, c]) => {
    const v = orthogonalTo(u0, w);
    if (v === null) return null;
    const u = unit3(lin3(u0, 1, v, -dot3(u0, v)));
    const inPlane = (t: number) => unit3(lin3(u, Math.cos(t), v, Math.sin(t)));
    return { L: inPlane(a), N: inPlane(b), E: inPlane(c) };
  })
  .filter((t): t is { L: V; N: V; E: V } => t !== null && notOpposite(t.L, t.E))
  .filter(({ L, N, E }) => nhDot(L, N, E) > 1e-6);

describe('coplanar L, N, E (eqs. 1–3)', () => {
  it('eq. 1: ρ = 2ν whenever N·H > 0', () => {
    fc.assert(
      fc.property(coplanarTriple, ({ L, N, E }) => {
        expect(Math.abs(vec3.triple(L, N, E))).toBeLessThan(1e-14);
        const R = lin3(N, 2 * dot3(L, N), L, -1);
        const H = unit3(lin3(L, 1, E, 1));
        const rho = angleDeg(R, E),
          nu = angleDeg(N, H);
        expect(Math.abs(coplanarRhoDeg(nu) - rho)).toBeLessThan(1e-8);
        // The module's acos-based angles agree too (to acos's √ε near 0°).
        expect(Math.abs(coplanarRhoDeg(nuDeg(L, N, E)) - rhoDeg(L, N, E))).toBeLessThan(1e-5);
      }),
      RUNS,
    );
  });

  it('eq. 3: R·E = 2(N·H)² − 1', () => {
    fc.assert(
      fc.property(coplanarTriple, ({ L, N, E }) => {
        expect(Math.abs(coplanarReFromNh(nhDot(L, N, E)) - reDot(L, N, E))).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('eq. 3 is the double-angle formula cos ρ = cos 2ν = 2cos²ν − 1 (eq. 2)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 90, noNaN: true }), (nu) => {
        expect(Math.abs(coplanarReFromNh(Math.cos(nu * DEG)) - Math.cos(2 * nu * DEG))).toBeLessThan(1e-15);
      }),
      RUNS,
    );
  });

  it('eq. 3 fails off the plane (ρ ≠ 2ν in general)', () => {
    const L = unit3([-1, 0, 1]),
      E: V = [0, 0, 1],
      N = unit3([-0.2, 0.6, 1]);
    expect(Math.abs(coplanarReFromNh(nhDot(L, N, E)) - reDot(L, N, E))).toBeGreaterThan(0.01);
  });
});

describe('scalar inputs of the identities', () => {
  it('a NaN or infinite argument throws a RangeError that names it', () => {
    expect(() => coplanarRhoDeg(Number.NaN)).toThrow(/nu must be a finite number/);
    expect(() => coplanarReFromNh(Number.POSITIVE_INFINITY)).toThrow(/nh must be a finite number/);
    expect(() => cosRhoEq7(10, Number.NaN, 90)).toThrow(/beta must be a finite number/);
    expect(() => reEq9(0.5, Number.NaN)).toThrow(/lhn must be a finite number/);
  });
});

describe('requiredF (eq. 5, Table 1)', () => {
  it('satisfies its definition cos ρ = cos^f(ρ/2) on (0°, 89.9°]', () => {
    fc.assert(
      fc.property(fc.double({ min: 1e-3, max: 89.9, noNaN: true }), (rho) => {
        const f = requiredF(rho);
        const lhs = Math.pow(Math.cos((rho / 2) * DEG), f),
          rhs = Math.cos(rho * DEG);
        expect(Math.abs(lhs - rhs)).toBeLessThanOrEqual(1e-12 * rhs);
      }),
      RUNS,
    );
  });

  it('equals log(cos ρ)/log(cos(ρ/2)) where the naive formula is accurate (ρ ≥ 1°)', () => {
    fc.assert(
      fc.property(fc.double({ min: 1, max: 89.99, noNaN: true }), (rho) => {
        const naive = Math.log(Math.cos(rho * DEG)) / Math.log(Math.cos((rho * DEG) / 2));
        expect(Math.abs(requiredF(rho) - naive)).toBeLessThanOrEqual(1e-10 * naive);
      }),
      RUNS,
    );
  });

  it('keeps full precision for small ρ: matches the Taylor limit f = 4 + ρ²/2 + 7ρ⁴/48 + O(ρ⁶)', () => {
    // log cos x = −x²/2 − x⁴/12 − x⁶/45 − …, so f = 4(1 + ρ²/6 + 2ρ⁴/45)/(1 + ρ²/24 + ρ⁴/360) + O(ρ⁶).
    fc.assert(
      fc.property(fc.double({ min: -12, max: 0, noNaN: true }), (k) => {
        const rho = Math.pow(10, k); // degrees, 1e-12 .. 1
        const A = (rho * DEG) ** 2;
        const taylor = 4 + A / 2 + (7 * A * A) / 48;
        expect(Math.abs(requiredF(rho) - taylor)).toBeLessThanOrEqual(4e-15 + 0.1 * A ** 3);
      }),
      RUNS,
    );
    expect(requiredF(0)).toBe(4);
    // Down to the smallest double: no 0/0 from underflowing sines.
    for (const rho of [Number.MIN_VALUE, 1e-200, 1e-152, 1e-20, 1e-7, 1e-6, 2e-6]) {
      const A = (rho * DEG) ** 2;
      expect(Math.abs(requiredF(rho) - (4 + A / 2))).toBeLessThanOrEqual(1e-15);
    }
  });

  it('increases with ρ and is Infinity for ρ ≥ 90° (no finite f reaches cos ρ ≤ 0)', () => {
    let prev = 4;
    for (let rho = 0.5; rho < 90; rho += 0.5) {
      const f = requiredF(rho);
      expect(f).toBeGreaterThan(prev);
      prev = f;
    }
    expect(requiredF(89.99999)).toBeGreaterThan(18.37);
    expect(Number.isFinite(requiredF(89.99999))).toBe(true);
    expect(requiredF(90)).toBe(Infinity);
    expect(requiredF(120)).toBe(Infinity);
    expect(requiredF(179.999)).toBe(Infinity);
  });

  it('throws a RangeError for ρ outside [0°, 180°), NaN or infinite', () => {
    for (const bad of [180, 180.5, -1e-9, -5, NaN, Infinity, -Infinity]) {
      expect(() => requiredF(bad)).toThrow(RangeError);
    }
    expect(() => requiredF(180)).toThrow(/rho/);
    expect(() => requiredF(NaN)).toThrow(/rho must be a finite number/);
  });
});

describe('the general relation (eqs. 7–9)', () => {
  it('eq. 7: cos ρ = cos 2ν + 2 sin²β cos²θ with θ, β from the paper frame', () => {
    fc.assert(
      fc.property(unitVector, unitVector, unitVector, (L, N, E) => {
        fc.pre(notOpposite(L, E));
        const { thetaDeg, leDeg } = toPaperFrame(L, N, E);
        const beta = betaDeg(L, E);
        // Both are acos-based: √ε ≈ 1e-6° apart at worst, next to [L,E] = 0°.
        expect(Math.abs(beta - leDeg / 2)).toBeLessThan(2e-6);
        expect(Math.abs(cosRhoEq7(nuDeg(L, N, E), beta, thetaDeg) - reDot(L, N, E))).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('eq. 7 reduces to eq. 2 for coplanar normals (θ = 90°) and with β = 0', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 90, noNaN: true }),
        fc.double({ min: 0, max: 90, noNaN: true }),
        fc.double({ min: 0, max: 180, noNaN: true }),
        (nu, beta, theta) => {
          const c2nu = Math.cos(2 * nu * DEG);
          expect(Math.abs(cosRhoEq7(nu, beta, 90) - c2nu)).toBeLessThan(1e-15);
          expect(Math.abs(cosRhoEq7(nu, 0, theta) - c2nu)).toBeLessThan(1e-15);
        },
      ),
      RUNS,
    );
  });

  it('eq. 8, both forms: cos ρ = cos 2ν + 2(L×H·N)² = cos 2ν + (L×E·N)²/(1 + L·E)', () => {
    fc.assert(
      fc.property(unitVector, unitVector, unitVector, (L, N, E) => {
        fc.pre(notOpposite(L, E));
        const H = halfVector([0, 0, 0], L, E);
        const re = dot3(lin3(N, 2 * dot3(L, N), L, -1), E);
        expect(Math.abs(cosRhoEq8H(L, H, N) - re)).toBeLessThan(1e-12);
        expect(Math.abs(cosRhoEq8(L, E, N) - re)).toBeLessThan(1e-9);
      }),
      RUNS,
    );
  });

  it('eq. 9: R·E = 2(N·H)² − 1 + 2(L×H·N)²', () => {
    fc.assert(
      fc.property(unitVector, unitVector, unitVector, (L, N, E) => {
        fc.pre(notOpposite(L, E));
        const H = unit3(lin3(L, 1, E, 1));
        expect(Math.abs(reEq9(dot3(N, H), det3(L, H, N)) - reDot(L, N, E))).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('the ingredients of eq. 8: |L×H| = sin β, |L×E| = sin 2β, 1 + L·E = 2cos²β', () => {
    fc.assert(
      fc.property(unitVector, unitVector, (L, E) => {
        fc.pre(notOpposite(L, E));
        const H = halfVector([0, 0, 0], L, E);
        const b = betaDeg(L, E) * DEG;
        expect(Math.abs(vec3.length(vec3.cross([0, 0, 0], L, H)) - Math.sin(b))).toBeLessThan(1e-7);
        expect(Math.abs(vec3.length(vec3.cross([0, 0, 0], L, E)) - Math.sin(2 * b))).toBeLessThan(1e-7);
        expect(Math.abs(1 + dot3(L, E) - 2 * Math.cos(b) ** 2)).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });
});

describe('the vector identity (eqs. 10, 11, 13)', () => {
  it('eq. 10 is 0 for any three unit vectors', () => {
    fc.assert(
      fc.property(unitVector, unitVector, unitVector, (L, E, N) => {
        expect(Math.abs(eq10(L, E, N))).toBeLessThan(1e-14);
      }),
      RUNS,
    );
  });

  it('eq. 10 is not an identity for unnormalised vectors (the left side depends on the lengths)', () => {
    expect(Math.abs(eq10([2, 0, 0], [0, 1, 0], [0, 0, 1]) - 3)).toBeLessThan(1e-15);
  });

  it('eq. 11: |MᵀM| = |M|² for M = [L|E|N], any vectors (relative tolerance)', () => {
    fc.assert(
      fc.property(anyVector, anyVector, anyVector, (L, E, N) => {
        const { gram, detSquared } = eq11(L, E, N);
        // Hadamard: both sides are at most |L|²|E|²|N|²; rounding is relative to that.
        const scale = dot3(L, L) * dot3(E, E) * dot3(N, N);
        const tol = 1e-12 * scale;
        expect(Math.abs(gram - detSquared)).toBeLessThanOrEqual(tol);
        // Each side against an independent computation: the Gram determinant by Sarrus, det M by Sarrus.
        const G = [
          [dot3(L, L), dot3(L, E), dot3(L, N)],
          [dot3(E, L), dot3(E, E), dot3(E, N)],
          [dot3(N, L), dot3(N, E), dot3(N, N)],
        ] as const;
        expect(Math.abs(gram - det3(G[0], G[1], G[2]))).toBeLessThanOrEqual(tol);
        expect(Math.abs(detSquared - det3(L, E, N) ** 2)).toBeLessThanOrEqual(tol);
        expect(detSquared).toBeGreaterThanOrEqual(0);
      }),
      RUNS,
    );
  });

  it('eq. 11 with unit vectors gives eq. 10: 1 − |MᵀM| + |M|² − 1 = −eq10 + … = 0', () => {
    fc.assert(
      fc.property(unitVector, unitVector, unitVector, (L, E, N) => {
        const { gram, detSquared } = eq11(L, E, N);
        const le = dot3(L, E),
          en = dot3(E, N),
          nl = dot3(N, L);
        expect(Math.abs(gram - (1 + 2 * le * en * nl - le * le - en * en - nl * nl))).toBeLessThan(1e-14);
        expect(Math.abs(eq10(L, E, N) - (detSquared - gram))).toBeLessThan(1e-14);
      }),
      RUNS,
    );
  });
});

describe('exponent conversions (eq. 4)', () => {
  it('blinnExponent is f·r (f = 4 by default) and phongExponent inverts it', () => {
    fc.assert(
      fc.property(
        fc.oneof(fc.constant(0), fc.double({ min: 1e-3, max: 1e4, noNaN: true })),
        fc.double({ min: 1e-3, max: 20, noNaN: true }),
        (r, f) => {
          expect(blinnExponent(r)).toBe(4 * r);
          expect(blinnExponent(r, f)).toBe(f * r);
          expect(Math.abs(phongExponent(blinnExponent(r, f), f) - r)).toBeLessThanOrEqual(1e-15 * r);
          expect(phongExponent(4 * r)).toBe(r);
        },
      ),
      RUNS,
    );
  });

  it('reject negative, NaN and infinite exponents, and f = 0 when converting back', () => {
    for (const bad of [-1, NaN, Infinity]) {
      expect(() => blinnExponent(bad)).toThrow(RangeError);
      expect(() => blinnExponent(10, bad)).toThrow(RangeError);
      expect(() => phongExponent(bad)).toThrow(RangeError);
      expect(() => phongExponent(10, bad)).toThrow(RangeError);
    }
    expect(() => phongExponent(10, 0)).toThrow(/f must be above 0/);
    expect(blinnExponent(10, 0)).toBe(0);
  });
});
