import { describe, expect, it } from 'vitest';
import { defaultState } from '../../src/state/params.ts';
import { halfVector, lightInFrame, pixelError, vec3 } from '../../src/math/index.ts';
import { divergingColour, divergingPosition, DIVERGING } from '../../src/shaders/colormap.ts';
import { pixelValues } from '../../src/scene/lab-readout.ts';
import { lightDirection, sphereLighting, type LightingState } from '../../src/scene/lighting.ts';

const state: LightingState = defaultState();

describe('the sphere views’ light', () => {
  it('az = 0 is the paper’s frame, L = [−sin le, 0, cos le]; az turns it about the eye axis', () => {
    for (const le of [0, 45, 90, 160]) {
      lightDirection(le, 0).forEach((v, k) =>
        expect(v).toBeCloseTo(lightInFrame([0, 0, 0], le)[k] as number, 15),
      );
    }
    const up = lightDirection(90, 90);
    expect(up[0]).toBeCloseTo(0, 15);
    expect(up[1]).toBeCloseTo(1, 15);
  });

  it('a directional light seen from infinity uses the constant H = (L + E)/|L + E|', () => {
    const s = sphereLighting({ ...state, le: 60, az: 30 });
    expect(s.constantHalf).toBe(true);
    const H = halfVector([0, 0, 0], s.light, [0, 0, 1]);
    s.half.forEach((v, k) => expect(v).toBeCloseTo(H[k] as number, 14));
    expect(sphereLighting({ ...state, light: 'point' }).constantHalf).toBe(false);
    expect(sphereLighting({ ...state, eye: 'near' }).constantHalf).toBe(false);
  });

  it('the readout’s pixels are the math module’s, and their difference is pixelError', () => {
    const N = vec3.normalize([0, 0, 0], [-0.4, 0.3, 0.866]);
    const v = pixelValues({ P: N, E: [0, 0, 1] }, sphereLighting(state));
    // L = [−1, 0, 0], E = [0, 0, 1]: R·E = 2(N·E)(N·L) − L·E = −2 N_z N_x; φ = atan2(N_z, −N_x).
    expect(v.re).toBeCloseTo(-2 * N[2] * N[0], 12);
    expect(v.rePixel - v.nhPixel).toBeCloseTo(v.error, 10);
    expect(v.error).toBeCloseTo(pixelError(v.re, v.nh, 10, 4), 12);
    expect(v.phiDeg).toBeCloseTo((Math.atan2(N[2], -N[0]) * 180) / Math.PI, 10);
  });
});

describe('the error colour map', () => {
  it('runs from RdBu’s blue at −255 through white at 0 to its red at +255, monotone in position', () => {
    expect(divergingPosition(-255)).toBe(0);
    expect(divergingPosition(0)).toBe(0.5);
    expect(divergingPosition(255)).toBe(1);
    expect(divergingPosition(1000)).toBe(1);
    expect(divergingColour(-255)).toEqual([...(DIVERGING[0] as readonly number[])]);
    expect(divergingColour(0)).toEqual([...(DIVERGING[5] as readonly number[])]);
    expect(divergingColour(255)).toEqual([...(DIVERGING[10] as readonly number[])]);
    for (let e = -255; e < 255; e += 5)
      expect(divergingPosition(e + 5)).toBeGreaterThan(divergingPosition(e));
  });
});
