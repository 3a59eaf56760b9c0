/**
 * The CPU sphere (cpu-sphere.ts, the sphere views without WebGL 2) against the math module, on the cases
 * the WebGL sphere's browser test draws: every pixel centre within the byte rounding of the expected
 * value, black outside; and the lab's lighting (azimuth, point light, near eye) reaching specularColour.
 */
import { describe, expect, it } from 'vitest';
import { blinnSpecular, EYE, nhDot, phongSpecular, reDot, vec3 } from '../../src/math/index.ts';
import { drawSphere, specularColour } from '../../src/scene/cpu-sphere.ts';
import { lightDirection, sphereLighting } from '../../src/scene/lighting.ts';
import { defaultState } from '../../src/state/params.ts';
import { CASES, compare } from '../support/sphere-reference.ts';

describe('drawSphere', () => {
  for (const c of [...CASES, { model: 'error', le: 90, r: 10, f: 4, nl: false, size: 128 } as const]) {
    it(`${c.model}, [L,E] = ${c.le}°, r = ${c.r}, f = ${c.f}, cut-off ${c.nl}: every pixel rounds the math module's value`, () => {
      const data = new Uint8ClampedArray(4 * c.size * c.size);
      const s = sphereLighting({ ...defaultState(), le: c.le, r: c.r, f: c.f, cutoff: c.nl });
      drawSphere(data, c.size, s, c.model);
      const r = compare(c, { width: c.size, height: c.size, data: new Uint8Array(data.buffer) }, 0.5 + 1e-9);
      expect(r.inside).toBeGreaterThan(0.75 * c.size * c.size);
      expect(r.share).toBe(1);
      expect(r.outsideLit).toBe(0);
      for (let k = 3; k < data.length; k += 4) expect(data[k]).toBe(255);
    });
  }
});

describe('specularColour', () => {
  it('turns the light by the azimuth and lights from a point light or for a near eye', () => {
    const N = vec3.normalize([0, 0, 0], [0.3, -0.4, 0.8]);
    const base = { ...defaultState(), le: 60, r: 10, az: 40 };
    const L = lightDirection(60, 40);
    const want = 255 * phongSpecular(reDot(L, N, EYE), 10);
    expect(specularColour(N, N, EYE, sphereLighting(base), 're')[0]).toBeCloseTo(want, 9);
    // A point light at distance 3 along L: the light at N is normalize(3L − N).
    const point = sphereLighting({ ...base, light: 'point', lightDist: 3 });
    const Lp = vec3.normalize([0, 0, 0], vec3.sub([0, 0, 0], vec3.scale([0, 0, 0], L, 3), N));
    expect(specularColour(N, N, EYE, point, 're')[0]).toBeCloseTo(
      255 * phongSpecular(reDot(Lp, N, EYE), 10),
      9,
    );
    // A near eye: N.H from L, N and the per-point E (nhDot), not the constant H; N between L and E.
    const E = vec3.normalize([0, 0, 0], [0.1, 0.2, 1]);
    const Nh = vec3.normalize([0, 0, 0], vec3.add([0, 0, 0], L, E));
    const near = sphereLighting({ ...base, eye: 'near', eyeDist: 5 });
    const got = specularColour(Nh, Nh, E, near, 'nh')[0];
    expect(got).toBeCloseTo(255 * blinnSpecular(nhDot(L, Nh, E), 40), 9);
    expect(got).toBeCloseTo(255, 6);
  });
});
