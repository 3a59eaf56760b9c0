import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  anglesFromNormal,
  EYE,
  fromPaperFrame,
  halfVector,
  halfVectorInFrame,
  lightInFrame,
  normalFromAngles,
  toPaperFrame,
  type FrameBasis,
  type Vec3,
} from '../../src/math/index.ts';
import {
  angleDeg,
  cross3,
  DEG,
  det3,
  dist3,
  dot3,
  lin3,
  norm3,
  orthogonalTo,
  unit3,
  unitVector,
  type V,
} from './helpers.ts';

const RUNS = { numRuns: 300 };
const angle180 = fc.double({ min: 0, max: 180, noNaN: true });

function expectOrthonormalRightHanded(b: FrameBasis, tol = 1e-12) {
  for (const v of [b.x, b.y, b.z]) expect(Math.abs(norm3(v) - 1)).toBeLessThan(tol);
  expect(Math.abs(dot3(b.x, b.y))).toBeLessThan(tol);
  expect(Math.abs(dot3(b.y, b.z))).toBeLessThan(tol);
  expect(Math.abs(dot3(b.z, b.x))).toBeLessThan(tol);
  expect(Math.abs(det3(b.x, b.y, b.z) - 1)).toBeLessThan(tol);
  expect(dist3(cross3(b.x, b.y), b.z)).toBeLessThan(tol);
}

const inFrame = (b: FrameBasis, v: readonly number[]): V => [dot3(v, b.x), dot3(v, b.y), dot3(v, b.z)];

describe('the paper frame’s fixed vectors', () => {
  it('EYE is +z', () => {
    expect([...EYE]).toEqual([0, 0, 1]);
  });

  it('lightInFrame(a) is a unit vector in the xz-plane, x ≤ 0, at angle a from E', () => {
    fc.assert(
      fc.property(angle180, (a) => {
        const L = lightInFrame([0, 0, 0], a);
        expect(Math.abs(norm3(L) - 1)).toBeLessThan(1e-15);
        expect(L[1]).toBe(0);
        expect(L[0]).toBeLessThanOrEqual(0);
        expect(Math.abs(angleDeg(L, EYE) - a)).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('halfVectorInFrame(a) is halfVector(L, E) below 180° and its limit [−1, 0, 0] at 180°', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 179.9, noNaN: true }), (a) => {
        const H = halfVector([0, 0, 0], lightInFrame([0, 0, 0], a), EYE);
        expect(dist3(halfVectorInFrame([0, 0, 0], a), H)).toBeLessThan(1e-12);
      }),
      RUNS,
    );
    const lim = halfVectorInFrame([0, 0, 0], 180);
    expect(dist3(lim, [-1, 0, 0])).toBeLessThan(1e-15);
    const near = halfVector([0, 0, 0], lightInFrame([0, 0, 0], 180 - 1e-6), EYE);
    expect(dist3(near, lim)).toBeLessThan(1e-7);
  });
});

describe('normalFromAngles and anglesFromNormal', () => {
  it('N(φ, θ) = [−sin θ cos φ, cos θ, sin θ sin φ] is a unit vector facing the eye (N_z ≥ 0)', () => {
    fc.assert(
      fc.property(angle180, angle180, (phi, theta) => {
        const N = normalFromAngles([0, 0, 0], phi, theta);
        expect(Math.abs(norm3(N) - 1)).toBeLessThan(1e-15);
        expect(N[2]).toBeGreaterThanOrEqual(0);
        // θ from +y, φ from −x (measured in the plane orthogonal to y).
        expect(Math.abs(angleDeg(N, [0, 1, 0]) - theta)).toBeLessThan(1e-12);
        if (Math.sin(theta * DEG) > 1e-6) {
          expect(Math.abs(angleDeg([N[0], 0, N[2]], [-1, 0, 0]) - phi)).toBeLessThan(1e-9);
        }
      }),
      RUNS,
    );
  });

  it('round-trips on [0°, 180°]² (φ arbitrary only at the poles θ = 0°, 180°)', () => {
    fc.assert(
      fc.property(angle180, angle180, (phi, theta) => {
        const N = normalFromAngles([0, 0, 0], phi, theta);
        const a = anglesFromNormal(N);
        // acos N_y loses about √ε near the poles.
        expect(Math.abs(a.thetaDeg - theta)).toBeLessThan(2e-6);
        expect(a.phiDeg).toBeGreaterThanOrEqual(0);
        expect(a.phiDeg).toBeLessThanOrEqual(180);
        if (N[0] !== 0 || N[2] !== 0) expect(Math.abs(a.phiDeg - phi)).toBeLessThan(1e-9);
        expect(dist3(normalFromAngles([0, 0, 0], a.phiDeg, a.thetaDeg), N)).toBeLessThan(1e-7);
      }),
      RUNS,
    );
  });

  it('hits the ends: φ = 0° and 180° on the xy-plane, poles give φ = 0', () => {
    expect(anglesFromNormal([-1, 0, 0])).toEqual({ phiDeg: 0, thetaDeg: 90 });
    expect(anglesFromNormal([1, 0, 0]).phiDeg).toBe(180);
    expect(anglesFromNormal([1, 0, -0]).phiDeg).toBe(180);
    expect(anglesFromNormal([0, 0, 1]).phiDeg).toBe(90);
    expect(anglesFromNormal([0, 1, 0])).toEqual({ phiDeg: 0, thetaDeg: 0 });
    expect(anglesFromNormal([0, -1, 0])).toEqual({ phiDeg: 0, thetaDeg: 180 });
  });

  it('any unit normal, including back-facing ones (φ in (−180°, 0°)), is reconstructed', () => {
    fc.assert(
      fc.property(unitVector, (N) => {
        const a = anglesFromNormal(N);
        expect(a.phiDeg).toBeGreaterThan(-180);
        expect(a.phiDeg).toBeLessThanOrEqual(180);
        if (N[2] >= 0) expect(a.phiDeg).toBeGreaterThanOrEqual(0);
        // (A z of −1e−321 next to x = 1e−305 rounds atan2 to −180°, reported as 180°: only test clear signs.)
        if (N[2] < -1e-12) expect(a.phiDeg).toBeLessThan(0);
        expect(dist3(normalFromAngles([0, 0, 0], a.phiDeg, a.thetaDeg), N)).toBeLessThan(1e-7);
      }),
      RUNS,
    );
  });
});

/** Checks every promise of toPaperFrame for the (possibly unnormalised) L, N, E. */
function checkFrame(L: V, N: V, E: V, lTol = 1e-12) {
  const l = unit3(L),
    n = unit3(N),
    e = unit3(E);
  const f = toPaperFrame(L, N, E);
  expectOrthonormalRightHanded(f.basis);
  // E on +z.
  expect(dist3(inFrame(f.basis, e), [0, 0, 1])).toBeLessThan(1e-12);
  // L in the xz-plane with x ≤ 0, at the right angle from E.
  const lf = inFrame(f.basis, l);
  expect(Math.abs(lf[1])).toBeLessThan(lTol);
  expect(lf[0]).toBeLessThanOrEqual(lTol);
  expect(Math.abs(f.leDeg - angleDeg(l, e))).toBeLessThan(2e-6);
  expect(dist3(lf, lightInFrame([0, 0, 0], f.leDeg))).toBeLessThan(1e-7);
  // N in the frame, and its angles.
  const nf = inFrame(f.basis, n);
  expect(dist3(f.normal, nf)).toBeLessThan(1e-14);
  expect(dist3(normalFromAngles([0, 0, 0], f.phiDeg, f.thetaDeg), f.normal)).toBeLessThan(1e-7);
  // Dot products are preserved.
  expect(Math.abs(dot3(lf, f.normal) - dot3(l, n))).toBeLessThan(1e-14);
  expect(Math.abs(dot3(f.normal, [0, 0, 1]) - dot3(n, e))).toBeLessThan(1e-14);
  expect(Math.abs(dot3(lf, [0, 0, 1]) - dot3(l, e))).toBeLessThan(1e-14);
  // fromPaperFrame inverts it.
  expect(dist3(fromPaperFrame([0, 0, 0], f.basis, f.normal), n)).toBeLessThan(1e-14);
  expect(dist3(fromPaperFrame([0, 0, 0], f.basis, EYE), e)).toBeLessThan(1e-14);
  expect(dist3(fromPaperFrame([0, 0, 0], f.basis, lf), l)).toBeLessThan(1e-14);
  return f;
}

describe('toPaperFrame and fromPaperFrame', () => {
  it('put E on +z, L in the xz-plane with x ≤ 0, preserve dot products, and invert', () => {
    fc.assert(
      fc.property(unitVector, unitVector, unitVector, (L, N, E) => {
        checkFrame(L, N, E);
      }),
      RUNS,
    );
  });

  it('accept unnormalised vectors: the result does not depend on their lengths', () => {
    fc.assert(
      fc.property(
        unitVector,
        unitVector,
        unitVector,
        fc.double({ min: -6, max: 6, noNaN: true }),
        fc.double({ min: -6, max: 6, noNaN: true }),
        fc.double({ min: -6, max: 6, noNaN: true }),
        (L, N, E, a, b, c) => {
          const sL = 10 ** a,
            sN = 10 ** b,
            sE = 10 ** c;
          const f = checkFrame(lin3(L, sL, L, 0), lin3(N, sN, N, 0), lin3(E, sE, E, 0));
          const g = toPaperFrame(L, N, E);
          expect(Math.abs(f.leDeg - g.leDeg)).toBeLessThan(1e-6);
          // The basis is unique unless L ∥ E, where any plane through E serves.
          const le = angleDeg(L, E);
          if (le > 1e-3 && le < 180 - 1e-3) {
            expect(dist3(f.basis.x, g.basis.x)).toBeLessThan(1e-9);
            expect(dist3(f.normal, g.normal)).toBeLessThan(1e-9);
          }
          expect(Math.abs(f.thetaDeg - g.thetaDeg) < 1e-5 || le <= 1e-3 || le >= 180 - 1e-3).toBe(true);
        },
      ),
      RUNS,
    );
  });

  it('matches the paper’s placement: world vectors already in the frame stay put', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1e-3, max: 179.999, noNaN: true }),
        angle180,
        angle180,
        (le, phi, theta) => {
          const L = lightInFrame([0, 0, 0], le);
          const N = normalFromAngles([0, 0, 0], phi, theta);
          const f = toPaperFrame(L, N, [0, 0, 1]);
          expect(dist3(f.basis.x, [1, 0, 0])).toBeLessThan(1e-12);
          expect(dist3(f.basis.y, [0, 1, 0])).toBeLessThan(1e-12);
          expect(Math.abs(f.leDeg - le)).toBeLessThan(2e-6);
          expect(Math.abs(f.thetaDeg - theta)).toBeLessThan(2e-6);
          if (Math.sin(theta * DEG) > 1e-6) expect(Math.abs(f.phiDeg - phi)).toBeLessThan(1e-6);
        },
      ),
      RUNS,
    );
  });

  it('stays orthonormal when L is nearly parallel to E (angle 1e-14 .. 1e-3 rad)', () => {
    fc.assert(
      fc.property(
        unitVector,
        unitVector,
        unitVector,
        fc.double({ min: -14, max: -3, noNaN: true }),
        fc.boolean(),
        (E, W, N, k, opposite) => {
          const p = orthogonalTo(E, W);
          fc.pre(p !== null);
          const d = 10 ** k;
          const base = opposite ? lin3(E, -1, E, 0) : E;
          const L = unit3(lin3(base, Math.cos(d), p, Math.sin(d)));
          checkFrame(L, N, E);
        },
      ),
      RUNS,
    );
  });

  it('handles the degenerate L ∥ E, L = E and L = −E, for axis-aligned and random E', () => {
    const axes: V[] = [
      [0, 0, 1],
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, -1],
      [0, -2, 0],
    ];
    const cases: V[] = [...axes];
    fc.assert(
      fc.property(unitVector, (E) => {
        cases.push(E);
        return true;
      }),
      { numRuns: 50 },
    );
    for (const E of cases) {
      for (const [s, le] of [
        [1, 0],
        [3, 0],
        [-1, 180],
        [-0.5, 180],
      ] as [number, number][]) {
        const L = lin3(E, s, E, 0);
        for (const N of [[0, 0, 1], [1, 2, 3], [-1, 0, 0], E] as V[]) {
          const f = checkFrame(L, N, E);
          expect(Math.abs(f.leDeg - le)).toBeLessThan(2e-6);
          const lf = inFrame(f.basis, unit3(L));
          expect(dist3(lf, [0, 0, le === 0 ? 1 : -1])).toBeLessThan(1e-12);
        }
      }
    }
  });

  it('throws a RangeError for zero or non-finite vectors, naming which', () => {
    const ok: Vec3 = [0, 0, 1];
    expect(() => toPaperFrame([0, 0, 0], ok, ok)).toThrow(/L must be a non-zero finite vector/);
    expect(() => toPaperFrame(ok, [NaN, 0, 1], ok)).toThrow(/N must be/);
    expect(() => toPaperFrame(ok, ok, [0, Infinity, 0])).toThrow(/E must be/);
    expect(() => toPaperFrame(ok, ok, [0, 0, 0])).toThrow(RangeError);
  });
});
