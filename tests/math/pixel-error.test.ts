import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  coplanarPixelError,
  errorSurface,
  lightInFrame,
  nhDot,
  normalFromAngles,
  pixelError,
  reDot,
  surfaceStats,
  EYE,
  type SurfaceOptions,
  type Vec3,
} from '../../src/math/index.ts';
import { DEG, dot3, lin3, unit3 } from './helpers.ts';

const RUNS = { numRuns: 300 };

describe('coplanarPixelError (eq. 6, Table 2)', () => {
  it('equals 255(cos^{fr}(ρ/2) − cos^r ρ) computed with Math.pow, for ρ in [0°, 90°]', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 90, noNaN: true }),
        fc.double({ min: 0, max: 500, noNaN: true }),
        fc.double({ min: 0, max: 8, noNaN: true }),
        (rho, r, f) => {
          const want = 255 * (Math.pow(Math.cos((rho / 2) * DEG), f * r) - Math.pow(Math.cos(rho * DEG), r));
          expect(Math.abs(coplanarPixelError(rho, r, f) - want)).toBeLessThanOrEqual(1e-10);
          expect(Math.abs(coplanarPixelError(rho, r) - coplanarPixelError(rho, r, 4))).toBe(0);
        },
      ),
      RUNS,
    );
  });

  it('clamps cos ρ at 0 beyond 90°, leaving only the N.H term', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 90.001, max: 180, noNaN: true }),
        fc.double({ min: 1e-3, max: 500, noNaN: true }),
        (rho, r) => {
          const want = 255 * Math.pow(Math.cos((rho / 2) * DEG), 4 * r);
          expect(Math.abs(coplanarPixelError(rho, r) - want)).toBeLessThanOrEqual(1e-10);
          expect(coplanarPixelError(rho, r)).toBeGreaterThanOrEqual(0);
        },
      ),
      RUNS,
    );
  });

  it('is minus Y for actual coplanar vectors: N at ν = ρ/2 from H in the LE plane', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 179, noNaN: true }),
        fc.double({ min: 0, max: 89.5, noNaN: true }),
        fc.double({ min: 0.5, max: 200, noNaN: true }),
        fc.double({ min: 1, max: 8, noNaN: true }),
        (le, nu, r, f) => {
          const L = lightInFrame([0, 0, 0], le);
          const H = unit3(lin3(L, 1, EYE, 1));
          const K: Vec3 = [H[2], 0, -H[0]]; // H rotated by 90° in the xz-plane
          const N = unit3(lin3(H, Math.cos(nu * DEG), K, Math.sin(nu * DEG)));
          const y = pixelError(reDot(L, N, EYE), nhDot(L, N, EYE), r, f);
          expect(Math.abs(y + coplanarPixelError(2 * nu, r, f))).toBeLessThanOrEqual(1e-8);
        },
      ),
      RUNS,
    );
  });

  it('edge exponents: r = 0 gives 0, r = 1e4 stays finite and correct, non-integer f works', () => {
    for (const rho of [0, 10, 45, 89, 90, 120, 180]) expect(coplanarPixelError(rho, 0)).toBe(0);
    for (const rho of [0.01, 0.5, 1, 5]) {
      const want = 255 * (Math.pow(Math.cos((rho / 2) * DEG), 4e4) - Math.pow(Math.cos(rho * DEG), 1e4));
      expect(Math.abs(coplanarPixelError(rho, 1e4) - want)).toBeLessThan(1e-9);
    }
    const want = 255 * (Math.pow(Math.cos(15 * DEG), 4.5 * 7) - Math.pow(Math.cos(30 * DEG), 7));
    expect(coplanarPixelError(30, 7, 4.5)).toBeCloseTo(want, 12);
  });

  it('throws a RangeError for NaN, negative or out-of-range ρ, r, f', () => {
    for (const [rho, r, f] of [
      [NaN, 10, 4],
      [-1, 10, 4],
      [180.5, 10, 4],
      [30, -1, 4],
      [30, NaN, 4],
      [30, Infinity, 4],
      [30, 10, -0.5],
      [30, 10, NaN],
    ] as [number, number, number][]) {
      expect(() => coplanarPixelError(rho, r, f)).toThrow(RangeError);
    }
    expect(() => coplanarPixelError(30, -1)).toThrow(/r must be/);
  });
});

/** Y at (φ, θ) from the module's building blocks; [L,E] = 180° uses the limit H = [−1, 0, 0]. */
function yAt(le: number, phi: number, theta: number, r: number, f: number, cutoff: boolean): number {
  const L = lightInFrame([0, 0, 0], le);
  const N = normalFromAngles([0, 0, 0], phi, theta);
  const nh = le === 180 ? -N[0] : nhDot(L, N, EYE);
  return pixelError(reDot(L, N, EYE), nh, r, f, dot3(N, L), cutoff);
}

function checkSurface(o: SurfaceOptions) {
  const s = errorSurface(o);
  expect(s.phiDeg.length).toBe(o.nPhi);
  expect(s.thetaDeg.length).toBe(o.nTheta);
  expect(s.z).toBeInstanceOf(Float32Array);
  expect(s.z.length).toBe(o.nPhi * o.nTheta);
  for (let j = 0; j < o.nTheta; j++) {
    for (let i = 0; i < o.nPhi; i++) {
      const phi = s.phiDeg[i] as number,
        theta = s.thetaDeg[j] as number;
      // Y jumps at N·L = 0 under the cut-off; there a rounding of N·L either way is right.
      if (
        o.cutoff &&
        Math.abs(dot3(normalFromAngles([0, 0, 0], phi, theta), lightInFrame([0, 0, 0], o.leDeg))) < 1e-12
      )
        continue;
      const want = yAt(o.leDeg, phi, theta, o.r, o.f ?? 4, o.cutoff ?? false);
      const got = s.z[j * o.nPhi + i] as number;
      // float32 storage: half an ulp is 2^-24 relative; the two double evaluations differ by far less.
      expect(Math.abs(got - want)).toBeLessThanOrEqual(Math.abs(want) * 2 ** -23 + 1e-9);
    }
  }
  return s;
}

describe('errorSurface (Figure 5)', () => {
  it('runs φ and θ evenly over [0°, 180°] inclusive', () => {
    for (const [nPhi, nTheta] of [
      [2, 2],
      [3, 7],
      [181, 91],
      [64, 33],
    ]) {
      const s = errorSurface({ leDeg: 90, r: 10, nPhi: nPhi as number, nTheta: nTheta as number });
      for (const a of [s.phiDeg, s.thetaDeg]) {
        expect(a[0]).toBe(0);
        expect(a[a.length - 1]).toBe(180);
        const step = 180 / (a.length - 1);
        for (let k = 1; k < a.length; k++)
          expect(Math.abs((a[k] as number) - (a[k - 1] as number) - step)).toBeLessThan(1e-12);
      }
    }
  });

  it('z[j·nPhi + i] is Y at (phiDeg[i], thetaDeg[j]) for several [L,E], r, f (odd and even nTheta)', () => {
    for (const leDeg of [0, 30, 90, 135, 179, 180]) {
      for (const [r, f] of [
        [1, 4],
        [10, 4],
        [37.5, 2.5],
        [0, 4],
      ] as [number, number][]) {
        checkSurface({ leDeg, r, f, nPhi: 37, nTheta: 25 });
        checkSurface({ leDeg, r, f, nPhi: 20, nTheta: 24 });
      }
    }
  });

  it('defaults f to 4 and matches Figure 5’s setting ([L,E] = 90°, r = 10): peak 255/4 on the meridian φ = 45°', () => {
    const s = checkSurface({ leDeg: 90, r: 10, nPhi: 181, nTheta: 181 });
    const g = errorSurface({ leDeg: 90, r: 10, f: 4, nPhi: 181, nTheta: 181 });
    expect(Array.from(s.z)).toEqual(Array.from(g.z));
    // On the meridian, Y = 255(p^{2r} − p^{4r}) ≤ 255/4: no sample exceeds it.
    expect(Math.max(...s.z)).toBeLessThanOrEqual(255 / 4 + 1e-5);
    expect(Math.max(...s.z)).toBeGreaterThan(63);
  });

  it('the N·L cut-off zeroes Y where N·L ≤ 0 and leaves the rest unchanged', () => {
    for (const leDeg of [60, 135, 160]) {
      const o = { leDeg, r: 4, f: 2, nPhi: 31, nTheta: 19 };
      const cut = checkSurface({ ...o, cutoff: true });
      const raw = errorSurface(o);
      let zeroed = 0;
      const L = lightInFrame([0, 0, 0], leDeg);
      for (let j = 0; j < o.nTheta; j++) {
        for (let i = 0; i < o.nPhi; i++) {
          const N = normalFromAngles([0, 0, 0], cut.phiDeg[i] as number, cut.thetaDeg[j] as number);
          const k = j * o.nPhi + i;
          const nl = dot3(N, L);
          if (Math.abs(nl) < 1e-12) continue; // the jump itself: either side is right
          if (nl <= 0) {
            expect(cut.z[k]).toBe(0);
            if (raw.z[k] !== 0) zeroed++;
          } else expect(cut.z[k]).toBe(raw.z[k]);
        }
      }
      expect(zeroed).toBeGreaterThan(0);
    }
  });

  it('reuses the arrays of `out` when their sizes match, and allocates when they do not', () => {
    const a = errorSurface({ leDeg: 45, r: 10, nPhi: 16, nTheta: 12 });
    const { phiDeg, thetaDeg, z } = a;
    const b = errorSurface({ leDeg: 120, r: 3, f: 6, nPhi: 16, nTheta: 12 }, a);
    expect(b.phiDeg).toBe(phiDeg);
    expect(b.thetaDeg).toBe(thetaDeg);
    expect(b.z).toBe(z);
    expect(Array.from(b.z)).toEqual(
      Array.from(errorSurface({ leDeg: 120, r: 3, f: 6, nPhi: 16, nTheta: 12 }).z),
    );
    const c = errorSurface({ leDeg: 120, r: 3, nPhi: 17, nTheta: 12 }, b);
    expect(c.phiDeg).not.toBe(phiDeg);
    expect(c.phiDeg.length).toBe(17);
    expect(c.thetaDeg).toBe(thetaDeg);
    expect(c.z).not.toBe(z);
    expect(c.z.length).toBe(17 * 12);
    checkSurface({ leDeg: 120, r: 3, nPhi: 17, nTheta: 12 });
    expect(Array.from(c.z)).toEqual(Array.from(errorSurface({ leDeg: 120, r: 3, nPhi: 17, nTheta: 12 }).z));
  });

  it('throws a RangeError for bad options', () => {
    const good: SurfaceOptions = { leDeg: 90, r: 10, nPhi: 8, nTheta: 8 };
    const bad: Partial<SurfaceOptions>[] = [
      { leDeg: -1 },
      { leDeg: 180.01 },
      { leDeg: NaN },
      { r: -1 },
      { r: NaN },
      { r: Infinity },
      { f: -2 },
      { f: NaN },
      { nPhi: 1 },
      { nPhi: 0 },
      { nPhi: 2.5 },
      { nPhi: NaN },
      { nPhi: -4 },
      { nPhi: (1 << 14) + 1 },
      { nTheta: 1 },
      { nTheta: 3.5 },
    ];
    for (const b of bad) expect(() => errorSurface({ ...good, ...b })).toThrow(RangeError);
    expect(() => errorSurface({ ...good, nPhi: 1 })).toThrow(/nPhi/);
    expect(() => errorSurface({ ...good, nTheta: 2.5 })).toThrow(/nTheta must be an integer/);
  });
});

describe('surfaceStats', () => {
  it('matches a direct computation of mean, population standard deviation, min and max', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -255, max: 255, noNaN: true }), { minLength: 1, maxLength: 200 }),
        (xs) => {
          const s = surfaceStats(xs);
          const n = xs.length;
          // Welford's one-pass update, a different algorithm from the two-pass one under test.
          let mean = 0,
            m2 = 0;
          xs.forEach((x, k) => {
            const d = x - mean;
            mean += d / (k + 1);
            m2 += d * (x - mean);
          });
          expect(Math.abs(s.mean - mean)).toBeLessThan(1e-10);
          expect(Math.abs(s.std - Math.sqrt(Math.max(m2, 0) / n))).toBeLessThan(1e-7);
          expect(s.min).toBe(Math.min(...xs));
          expect(s.max).toBe(Math.max(...xs));
        },
      ),
      RUNS,
    );
  });

  it('works on a Float32Array surface and gives a small mean with a sharp peak (last section)', () => {
    const { z } = errorSurface({ leDeg: 90, r: 40, nPhi: 91, nTheta: 91 });
    const s = surfaceStats(z);
    let sum = 0;
    for (const v of z) sum += v;
    expect(Math.abs(s.mean - sum / z.length)).toBeLessThan(1e-9);
    expect(Math.abs(s.mean)).toBeLessThan(1);
    expect(s.max).toBeGreaterThan(10 * s.std);
  });

  it('throws for an empty sample or a non-finite sample', () => {
    expect(() => surfaceStats([])).toThrow(RangeError);
    expect(() => surfaceStats([1, NaN, 2])).toThrow(/sample must be a finite number/);
    expect(() => surfaceStats(new Float32Array([1, Infinity]))).toThrow(RangeError);
  });
});
