import { describe, expect, it } from 'vitest';
import { errorSurfaceFinite, maxPixelError, maxPixelErrorFinite } from '../../src/math/index.ts';
import { defaultState } from '../../src/state/params.ts';
import { distanceSweep, finiteParams, finiteSurface, SWEEP } from '../../src/plots/distance-data.ts';

describe('distance figure data', () => {
  it('sweeps log-spaced d from 1.5 to 50; magnitudes beside signed values; the limit is maxPixelError', () => {
    const s = distanceSweep({ le: 90, r: 10, f: 4, cutoff: false, vary: 'eye' });
    expect(s.d).toHaveLength(SWEEP.count);
    expect(s.d[0]).toBeCloseTo(1.5, 12);
    expect(s.d.at(-1)).toBeCloseTo(50, 10);
    const ratio = (s.d[1] as number) / (s.d[0] as number);
    for (let k = 1; k < s.d.length; k++)
      expect((s.d[k] as number) / (s.d[k - 1] as number)).toBeCloseTo(ratio, 10);
    s.value.forEach((v, k) => expect(v).toBe(Math.abs(s.signed[k] as number)));
    expect(s.atInfinity).toEqual(maxPixelError(90, 10, 4));
    // The paper: an eye nearer than about 5 units raises the error.
    expect(s.value[0]).toBeGreaterThan(Math.abs(s.atInfinity.value));
  });

  it('the light comes in from infinity with vary = light, and Y is symmetric in L and E', () => {
    const eye = distanceSweep({ le: 60, r: 20, f: 4, cutoff: false, vary: 'eye' });
    const light = distanceSweep({ le: 60, r: 20, f: 4, cutoff: false, vary: 'light' });
    expect(light.vary).toBe('light');
    light.value.forEach((v, k) => expect(v).toBeCloseTo(eye.value[k] as number, 6));
  });

  it('takes the surface scene from the page: the eye distance, and the light distance for a point light', () => {
    const s = defaultState();
    expect(finiteParams(s).lightDist).toBe(Infinity);
    expect(finiteParams({ ...s, light: 'point', lightDist: 3 }).lightDist).toBe(3);
    expect(finiteParams({ ...s, eyeDist: 2 }).eyeDist).toBe(2);
  });

  it('the surface is errorSurfaceFinite on the 1° grid as rows, and its extreme maxPixelErrorFinite', () => {
    const p = { le: 90, r: 10, f: 4, cutoff: false, eyeDist: 5, lightDist: Infinity };
    const sf = finiteSurface(p);
    expect(sf.x).toHaveLength(181);
    expect(sf.z).toHaveLength(181);
    const ref = errorSurfaceFinite({ leDeg: 90, r: 10, f: 4, eyeDist: 5, nPhi: 181, nTheta: 181 });
    expect(sf.z[30]?.[45]).toBe(ref.z[30 * 181 + 45]);
    expect(sf.extreme).toEqual(maxPixelErrorFinite({ leDeg: 90, r: 10, f: 4, eyeDist: 5, cutoff: false }));
  });
});
