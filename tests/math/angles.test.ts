import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { acosDeg, DEG } from '../../src/math/angles.ts';

describe('angles', () => {
  it('DEG is π/180', () => {
    expect(Math.abs(DEG * 180 - Math.PI)).toBeLessThan(1e-15);
  });

  it('acosDeg inverts cos on [0°, 180°]', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 180, noNaN: true }), (a) => {
        // acos loses about √ε near ±1, so allow 2e-6° there.
        expect(Math.abs(acosDeg(Math.cos((a * Math.PI) / 180)) - a)).toBeLessThan(2e-6);
      }),
      { numRuns: 300 },
    );
  });

  it('clamps arguments just past ±1 instead of returning NaN', () => {
    expect(acosDeg(1 + 1e-15)).toBe(0);
    expect(acosDeg(-1 - 1e-15)).toBe(180);
    expect(acosDeg(0)).toBeCloseTo(90, 12);
  });
});
