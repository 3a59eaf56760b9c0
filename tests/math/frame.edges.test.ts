import { describe, expect, it } from 'vitest';
import {
  errorSurface,
  errorSurfaceFinite,
  halfVectorInFrame,
  lightInFrame,
  maxPixelError,
  type Vec3,
} from '../../src/math/index.ts';

describe("the frame's L and H at the exact angles 0°, 90°, 180°", () => {
  it('are exact: no rounding residue of sin π or cos π/2', () => {
    const v: Vec3 = [9, 9, 9];
    expect(lightInFrame(v, 0)).toEqual([0, 0, 1]);
    expect(lightInFrame(v, 90)).toEqual([-1, 0, 0]);
    expect(lightInFrame(v, 180)).toEqual([0, 0, -1]);
    expect(halfVectorInFrame(v, 180)).toEqual([-1, 0, 0]);
    expect(halfVectorInFrame(v, 0)).toEqual([0, 0, 1]);
  });

  it('make the surfaces agree with maxPixelError at 180° with the cut-off: every sample is 0', () => {
    const o = { leDeg: 180, r: 10, f: 4, nPhi: 181, nTheta: 181, cutoff: true };
    expect(maxPixelError(180, 10, 4, true).value).toBe(0);
    for (const s of [errorSurface(o), errorSurfaceFinite(o)]) {
      expect(s.z.filter((y) => y !== 0).length).toBe(0);
    }
  });

  it('keep every sample of the surfaces within the maximum, cut-off or not, at 0°, 90°, 180°', () => {
    for (const leDeg of [0, 90, 180]) {
      for (const cutoff of [false, true]) {
        for (const [r, f] of [
          [1, 4],
          [10, 4],
          [3, 0.1],
        ] as const) {
          const o = { leDeg, r, f, nPhi: 91, nTheta: 91, cutoff };
          // The samples are Float32: 255 rounds by up to 1.5e-5.
          const bound = Math.abs(maxPixelError(leDeg, r, f, cutoff).value) + 2e-5;
          for (const s of [errorSurface(o), errorSurfaceFinite(o)]) {
            const largest = s.z.reduce((m, y) => Math.max(m, Math.abs(y)), 0);
            expect(largest, `(${leDeg}, ${r}, ${f}, ${cutoff})`).toBeLessThanOrEqual(bound);
          }
        }
      }
    }
  });
});
