import { describe, expect, it } from 'vitest';
import {
  bestFactor,
  coplanarPixelError,
  errorSurface,
  errorSurfaceFinite,
  maxPixelError,
  maxPixelError90,
  maxPixelErrorFinite,
  phongSpecular,
  blinnSpecular,
  pixelError,
  reDot,
  rmsPixelError,
  compareToReference,
  type Vec3,
} from '../../src/math/index.ts';

const RAD = Math.PI / 180;

/**
 * The r → ∞ limit of Table 3's extreme, from the paper's reduction (x = rν²): on the meridian
 * e^{−2cos²β·x} − e^{−fx/2}, in the plane e^{−fx/2} − e^{−2x}, each maximal where its derivative vanishes.
 */
function limitExtreme(le: number, f: number): number {
  const a = 2 * Math.cos((le / 2) * RAD) ** 2,
    b = f / 2;
  const bump = (u: number, v: number) => {
    // max over x ≥ 0 of e^{−ux} − e^{−vx} (0 unless v > u).
    if (!(v > u)) return 0;
    const x = Math.log(v / u) / (v - u);
    return Math.exp(-u * x) - Math.exp(-v * x);
  };
  const up = bump(a, b),
    down = bump(b, 2);
  return up >= down ? 255 * up : -255 * down;
}

describe('huge exponents: every value stays a pixel error, or the exponent is rejected', () => {
  it('maxPixelError tends to its r → ∞ limit (63.75 at [L,E] = 90°, f = 4) instead of overflowing 255', () => {
    for (const r of [1e12, 1e16, 1e100, 1e300]) {
      expect(maxPixelError(90, r, 4).value).toBeCloseTo(63.75, 9);
      expect(maxPixelError90(r, 4).value).toBeCloseTo(63.75, 9);
      for (const le of [0, 30, 60, 120, 150, 179]) {
        for (const f of [1, 2, 4, 8]) {
          const m = maxPixelError(le, r, f);
          // Magnitudes: at [L,E] = 120°, f = 2 the two extremes tie (±63.75) and either sign is right.
          const want = Math.abs(limitExtreme(le, f));
          expect(Math.abs(Math.abs(m.value) - want), `(${le}, ${r}, ${f})`).toBeLessThan(1e-6);
        }
      }
    }
  });

  it("reports where: the extreme's normal carries the value for r = 1e12 (in ν = angle from H)", () => {
    const m = maxPixelError(90, 1e12, 4);
    // On the meridian φ = 45°: Y⁺ = 255(t − t²), t = cos^{2r} ν, so the peak is at cos^{2r} ν = 1/2.
    const nu = (90 - m.thetaDeg) * RAD;
    expect(m.phiDeg).toBe(45);
    // log cos ν = log1p(−2sin²(ν/2)), exact where cos ν rounds.
    const logCos = Math.log1p(-2 * Math.sin(nu / 2) ** 2);
    expect(Math.abs(2e12 * logCos - Math.log(0.5))).toBeLessThan(1e-6);
  });

  it('coplanarPixelError, pixelError, the specular terms and the surfaces stay within [−255, 255]', () => {
    const justOver = 1 + 2 * Number.EPSILON;
    for (const r of [1e12, 1e16, 1e300]) {
      expect(phongSpecular(justOver, r)).toBe(1);
      expect(blinnSpecular(justOver, r)).toBe(1);
      expect(Math.abs(pixelError(justOver, 0.5, r, 4))).toBeLessThanOrEqual(255);
      expect(coplanarPixelError(1e-9, r)).toBeLessThanOrEqual(255);
      for (const s of [
        errorSurface({ leDeg: 90, r, f: 4, nPhi: 181, nTheta: 181 }),
        errorSurfaceFinite({ leDeg: 90, r, f: 4, nPhi: 181, nTheta: 181, eyeDist: 3 }),
      ]) {
        expect(s.z.reduce((m, y) => Math.max(m, Math.abs(y)), 0)).toBeLessThanOrEqual(255);
      }
    }
    // The R·E of unit vectors never rounds past 1.
    const L: Vec3 = [-Math.SQRT1_2, 0, Math.SQRT1_2],
      N: Vec3 = [-Math.sin(22.5 * RAD), 0, Math.cos(22.5 * RAD)],
      E: Vec3 = [0, 0, 1];
    expect(reDot(L, N, E)).toBeLessThanOrEqual(1);
  });

  it('bestFactor (max) follows the limit 4cos([L,E]/2) at r = 1e16', () => {
    expect(bestFactor(90, 1e16).f).toBeCloseTo(4 * Math.SQRT1_2, 6);
  });

  it('the quadratures reject exponents past 1e8, and f·r overflowing to Infinity is rejected everywhere', () => {
    expect(() => rmsPixelError(90, 1e9, 4)).toThrow(/^r must be in \[0, 100000000\]/);
    expect(() => rmsPixelError(90, 1e8, 4)).toThrow(/^f·r must be in \[0, 100000000\]/);
    expect(() => bestFactor(90, 1e9, 'rms')).toThrow(RangeError);
    expect(() => compareToReference({ leDeg: 90, r: 1e9 })).toThrow(/^r must be/);
    expect(() => maxPixelErrorFinite({ leDeg: 90, r: 1e9, eyeDist: 3 })).toThrow(/^r must be/);
    expect(() => maxPixelError(90, 1e308, 4)).toThrow(/^f·r must be a finite number/);
    expect(() => errorSurface({ leDeg: 90, r: 1e308, nPhi: 3, nTheta: 3 })).toThrow(/^f·r must be/);
  });
});
