import { describe, expect, it } from 'vitest';
import { sphereHit, viewportOf } from '../../src/scene/sphere-hit.ts';

describe('sphereHit and viewportOf', () => {
  it('eye at infinity: P = [x, y, √(1 − x² − y²)], E = +z, null outside the unit disc', () => {
    expect(sphereHit(0, 0, 0)).toEqual({ P: [0, 0, 1], E: [0, 0, 1] });
    const h = sphereHit(0.6, 0, 0);
    expect(h?.P[2]).toBeCloseTo(0.8, 15);
    expect(sphereHit(0.8, 0.61, 0)).toBeNull();
  });

  it('eye at a distance: P is on the unit sphere, E points from P to the eye, the silhouette is inscribed', () => {
    for (const d of [1.5, 5]) {
      for (const [x, y] of [
        [0, 0],
        [0.5, -0.3],
        [-0.9, 0.2],
      ] as const) {
        const h = sphereHit(x, y, d);
        if (!h) throw new Error('expected a hit');
        expect(Math.hypot(...h.P)).toBeCloseTo(1, 12);
        const toEye = [-h.P[0], -h.P[1], d - h.P[2]];
        const len = Math.hypot(...toEye);
        toEye.forEach((v, k) => expect(h.E[k]).toBeCloseTo(v / len, 12));
      }
      expect(sphereHit(0.999, 0, d)).not.toBeNull();
      expect(sphereHit(1.001, 0, d)).toBeNull();
    }
  });

  it('viewportOf inverts sphereHit for visible points and hides the far side', () => {
    for (const d of [0, 1.5, 5]) {
      const h = sphereHit(0.3, -0.55, d);
      if (!h) throw new Error('expected a hit');
      const p = viewportOf(h.P, d);
      expect(p?.[0]).toBeCloseTo(0.3, 12);
      expect(p?.[1]).toBeCloseTo(-0.55, 12);
      expect(viewportOf([0, 0, -1], d)).toBeNull();
    }
  });
});
