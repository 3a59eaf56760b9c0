import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  alphaDeg,
  betaDeg,
  ehDot,
  halfVector,
  nhDot,
  nuDeg,
  reDot,
  reflectEye,
  reflectLight,
  rhoDeg,
  vec3,
  type Vec3,
} from '../../src/math/index.ts';
import { angleDeg, cross3, dist3, dot3, lin3, norm3, unit3, unitVector } from './helpers.ts';

const RUNS = { numRuns: 300 };
/** L and E not (nearly) opposite, so H is well conditioned. */
const notOpposite = (L: Vec3, E: Vec3) => norm3([L[0] + E[0], L[1] + E[1], L[2] + E[2]]) > 1e-3;

describe('ehDot', () => {
  it('is E·H for the explicit half vector, cos([L,E]/2), and 0 where L = −E', () => {
    fc.assert(
      fc.property(unitVector, unitVector, (L, E) => {
        fc.pre(notOpposite(L, E));
        const H = unit3(lin3(L, 1, E, 1));
        expect(Math.abs(ehDot(L, E) - dot3(E, H))).toBeLessThan(1e-12);
        expect(Math.abs(ehDot(L, E) - Math.cos((angleDeg(L, E) * Math.PI) / 360))).toBeLessThan(1e-7);
      }),
      RUNS,
    );
    expect(ehDot([1, 0, 0], [-1, 0, 0])).toBe(0);
  });
});

describe('reflectLight and reflectEye', () => {
  it('R = 2(L·N)N − L is a unit vector in the LN plane with [N, R] = [L, N]', () => {
    fc.assert(
      fc.property(unitVector, unitVector, (L, N) => {
        const R = reflectLight([0, 0, 0], L, N);
        expect(Math.abs(norm3(R) - 1)).toBeLessThan(1e-14);
        expect(Math.abs(dot3(N, R) - dot3(L, N))).toBeLessThan(1e-14);
        // Mirror image: L + R is along N, R − L is orthogonal to N, and L, N, R are coplanar.
        expect(norm3(cross3(lin3(L, 1, R, 1), N))).toBeLessThan(1e-13);
        expect(Math.abs(dot3(lin3(R, 1, L, -1), N))).toBeLessThan(1e-14);
        expect(Math.abs(vec3.triple(L, N, R))).toBeLessThan(1e-14);
      }),
      RUNS,
    );
  });

  it('R·E = L·M: one eye reflection serves every light (section "Motivations")', () => {
    fc.assert(
      fc.property(unitVector, unitVector, unitVector, (L, N, E) => {
        const R = reflectLight([0, 0, 0], L, N);
        const M = reflectEye([0, 0, 0], E, N);
        expect(Math.abs(dot3(R, E) - dot3(L, M))).toBeLessThan(1e-14);
      }),
      RUNS,
    );
  });

  it('reflecting twice gives back L, and out may alias L or N', () => {
    fc.assert(
      fc.property(unitVector, unitVector, (L, N) => {
        const R = reflectLight([0, 0, 0], L, N);
        const back = reflectLight([0, 0, 0], R, N);
        expect(dist3(back, L)).toBeLessThan(1e-14);
        const l1: Vec3 = [...L];
        expect(reflectLight(l1, l1, N)).toEqual(R);
        const n1: Vec3 = [...N];
        expect(reflectLight(n1, L, n1)).toEqual(R);
      }),
      RUNS,
    );
  });
});

describe('halfVector', () => {
  it('is a unit vector that bisects L and E, in their plane, and equals normalize(L + E)', () => {
    fc.assert(
      fc.property(unitVector, unitVector, (L, E) => {
        fc.pre(notOpposite(L, E));
        const H = halfVector([0, 0, 0], L, E);
        // H = (L + E)/|L + E| carries the rounding of L + E divided by |L + E|: near L = −E it grows.
        const tol = 1e-13 / Math.min(1, norm3(lin3(L, 1, E, 1)));
        expect(Math.abs(norm3(H) - 1)).toBeLessThan(1e-14);
        expect(Math.abs(dot3(H, L) - dot3(H, E))).toBeLessThan(tol);
        expect(Math.abs(vec3.triple(L, E, H))).toBeLessThan(tol);
        const ref = unit3(lin3(L, 1, E, 1));
        expect(dist3(H, ref)).toBeLessThan(1e-10);
        // β = [L, H] = [H, E] = [L, E]/2.
        expect(Math.abs(angleDeg(L, H) - angleDeg(L, E) / 2)).toBeLessThan(1e-9);
      }),
      RUNS,
    );
  });

  it('is defined for L nearly opposite E (not exactly)', () => {
    const E: Vec3 = [0, 0, 1];
    const L = unit3([1e-9, 0, -1]);
    const H = halfVector([0, 0, 0], L, E);
    expect(Math.abs(norm3(H) - 1)).toBeLessThan(1e-6);
    expect(Math.abs(H[0] - 1)).toBeLessThan(1e-6);
  });

  it('throws a RangeError naming the problem when L = −E (exactly, as floating-point unit vectors)', () => {
    fc.assert(
      fc.property(unitVector, (E) => {
        const L: Vec3 = [-E[0], -E[1], -E[2]];
        expect(() => halfVector([0, 0, 0], L, E)).toThrow(RangeError);
        expect(() => halfVector([0, 0, 0], L, E)).toThrow(/L = −E.*half vector/);
        expect(() => nhDot(L, [0, 1, 0], E)).toThrow(/L = −E.*half vector/);
        expect(() => nuDeg(L, [0, 1, 0], E)).toThrow(RangeError);
      }),
      RUNS,
    );
    expect(() => halfVector([0, 0, 0], [0, 0, -1], [0, 0, 1])).toThrow(RangeError);
  });
});

describe('reDot and nhDot', () => {
  it('reDot(L, N, E) = R·E with R = reflectLight(L, N)', () => {
    fc.assert(
      fc.property(unitVector, unitVector, unitVector, (L, N, E) => {
        const R = reflectLight([0, 0, 0], L, N);
        expect(Math.abs(reDot(L, N, E) - vec3.dot(R, E))).toBeLessThan(1e-14);
      }),
      RUNS,
    );
  });

  it('nhDot(L, N, E) = N·H with H = halfVector(L, E), and = N·normalize(L + E)', () => {
    fc.assert(
      fc.property(unitVector, unitVector, unitVector, (L, N, E) => {
        fc.pre(notOpposite(L, E));
        const H = halfVector([0, 0, 0], L, E);
        expect(Math.abs(nhDot(L, N, E) - vec3.dot(N, H))).toBeLessThan(1e-12);
        expect(Math.abs(nhDot(L, N, E) - dot3(N, unit3(lin3(L, 1, E, 1))))).toBeLessThan(1e-10);
      }),
      RUNS,
    );
  });

  it('the highlights of both models peak at the mirror direction: N = H gives R·E = N·H = 1', () => {
    fc.assert(
      fc.property(unitVector, unitVector, (L, E) => {
        fc.pre(notOpposite(L, E));
        const H = halfVector([0, 0, 0], L, E);
        expect(Math.abs(reDot(L, H, E) - 1)).toBeLessThan(1e-12);
        expect(Math.abs(nhDot(L, H, E) - 1)).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });
});

describe('angles α, β, ρ, ν', () => {
  it('agree with atan2(|a×b|, a·b) of the defining vectors', () => {
    fc.assert(
      fc.property(unitVector, unitVector, unitVector, (L, N, E) => {
        fc.pre(notOpposite(L, E));
        const R = reflectLight([0, 0, 0], L, N);
        const H = unit3(lin3(L, 1, E, 1));
        // acos-based angles lose about √ε (≈1e-6°) next to 0° and 180°.
        const tol = 1e-5;
        expect(Math.abs(alphaDeg(L, N) - angleDeg(L, N))).toBeLessThan(tol);
        expect(Math.abs(alphaDeg(L, N) - angleDeg(N, R))).toBeLessThan(tol);
        expect(Math.abs(betaDeg(L, E) - angleDeg(L, H))).toBeLessThan(tol);
        expect(Math.abs(betaDeg(L, E) - angleDeg(H, E))).toBeLessThan(tol);
        expect(Math.abs(rhoDeg(L, N, E) - angleDeg(R, E))).toBeLessThan(tol);
        expect(Math.abs(nuDeg(L, N, E) - angleDeg(N, H))).toBeLessThan(tol);
      }),
      RUNS,
    );
  });

  it('reproduce the paper’s second extreme example: E = z, L = −x, N = y gives ρ = 90°, ν = 90°', () => {
    const E: Vec3 = [0, 0, 1],
      L: Vec3 = [-1, 0, 0];
    expect(rhoDeg(L, [0, 1, 0], E)).toBeCloseTo(90, 10);
    expect(nuDeg(L, [0, 1, 0], E)).toBeCloseTo(90, 10);
    // Rotating N about z towards −x keeps ρ = 90° while ν falls to 45°.
    const N = unit3([-1, 0, 0]);
    expect(rhoDeg(L, N, E)).toBeCloseTo(90, 10);
    expect(nuDeg(L, N, E)).toBeCloseTo(45, 10);
  });

  it('reproduce the first extreme example: E = z, L = [−ε, 0, −1], N in the xy-plane gives ρ ≈ 0 while ν sweeps 0°..90°', () => {
    const E: Vec3 = [0, 0, 1];
    const L = unit3([-1e-6, 0, -1]);
    for (const [N, nu] of [
      [[-1, 0, 0], 0],
      [unit3([-1, 1, 0]), 45],
      [[0, 1, 0], 90],
    ] as [Vec3, number][]) {
      expect(rhoDeg(L, N, E)).toBeLessThan(0.01);
      expect(Math.abs(nuDeg(L, N, E) - nu)).toBeLessThan(0.01);
    }
  });
});
