import { describe, expect, it } from 'vitest';
import {
  alphaFromBlinnExponent,
  beckmannD,
  compareToReference,
  normalFromAngles,
  reDot,
  lightInFrame,
  EYE,
  halfVectorInFrame,
  vec3,
} from '../../src/math/index.ts';
import { comparison, lobeProfile } from '../../src/plots/reference-data.ts';

describe('reference figure data', () => {
  it('each lobe is 1 at H (x = 0) and within [0, 1] for n ≥ 2', () => {
    for (const kind of ['meridian', 'coplanar'] as const) {
      const p = lobeProfile(kind, 90, 10, 4);
      const k = p.x.indexOf(0);
      expect(k).toBeGreaterThan(0);
      for (const lobe of [p.re, p.nh, p.ref]) {
        expect(lobe[k]).toBeCloseTo(1, 12);
        expect(lobe.every((v) => v >= 0 && v <= 1 + 1e-12)).toBe(true);
      }
      for (let i = 1; i < p.x.length; i++) expect(p.x[i]).toBeGreaterThanOrEqual(p.x[i - 1] as number);
    }
  });

  it('samples the meridian φ = 90° − [L,E]/2 at θ = 90° − x, from the math module', () => {
    const p = lobeProfile('meridian', 60, 10, 4);
    const i = 100,
      x = p.x[i] as number;
    const N = normalFromAngles([0, 0, 0], 60, 90 - x);
    const L = lightInFrame([0, 0, 0], 60),
      H = halfVectorInFrame([0, 0, 0], 60);
    expect(p.re[i]).toBeCloseTo(Math.max(0, reDot(L, N, EYE)) ** 10, 12);
    const a = alphaFromBlinnExponent(40);
    expect(p.ref[i]).toBeCloseTo(beckmannD(vec3.dot(N, H), a) / beckmannD(1, a), 12);
  });

  it('the plotted range covers the lobes and narrows as the exponent grows', () => {
    const wide = lobeProfile('coplanar', 90, 10, 4),
      narrow = lobeProfile('coplanar', 90, 1000, 4);
    const span = (p: typeof wide) => (p.x.at(-1) as number) - (p.x[0] as number);
    expect(span(narrow)).toBeLessThan(span(wide) / 5);
    expect(narrow.nh[0]).toBeLessThan(1e-3);
    expect(narrow.re.at(-1)).toBeLessThan(1e-3);
  });

  it('the verdict is compareToReference, or a sentence when there is no lobe', () => {
    expect(comparison(90, 10, 4)).toEqual(compareToReference({ leDeg: 90, r: 10, f: 4 }));
    expect(typeof comparison(90, 0, 4)).toBe('string');
    expect(typeof comparison(90, 10, 0)).toBe('string');
    const flat = lobeProfile('meridian', 90, 0, 4);
    expect([...flat.re, ...flat.nh, ...flat.ref].every(Number.isFinite)).toBe(true);
  });
});
