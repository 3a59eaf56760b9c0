import { describe, expect, it } from 'vitest';
import { cosDeg, sinDeg } from '../../src/math/angles.ts';

describe('sinDeg and cosDeg', () => {
  it('are exact at every multiple of 90° (no −0)', () => {
    const want = [
      [0, 1],
      [1, 0],
      [0, -1],
      [-1, 0],
    ];
    for (let k = -8; k <= 8; k++) {
      const [s, c] = want[((k % 4) + 4) % 4] as [number, number];
      expect(Object.is(sinDeg(90 * k), s), `sin ${90 * k}°`).toBe(true);
      expect(Object.is(cosDeg(90 * k), c), `cos ${90 * k}°`).toBe(true);
    }
  });

  it('agree with Math.sin and Math.cos elsewhere to 1e-15, and sine is odd', () => {
    for (let x = -720; x <= 720; x += 0.37) {
      const r = (x * Math.PI) / 180;
      expect(Math.abs(sinDeg(x) - Math.sin(r))).toBeLessThan(1e-15 * (1 + Math.abs(x) / 90));
      expect(Math.abs(cosDeg(x) - Math.cos(r))).toBeLessThan(1e-15 * (1 + Math.abs(x) / 90));
      expect(sinDeg(-x) + sinDeg(x)).toBe(0);
    }
  });
});
