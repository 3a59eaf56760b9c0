import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { unit, type Vec3 } from '../../src/math/index.ts';
import { exponent, finite, inRange, integerInRange } from '../../src/math/validate.ts';
import { anyVector, dist3, lin3, norm3 } from './helpers.ts';

describe('unit', () => {
  it('normalises any non-zero finite vector into out and returns out', () => {
    fc.assert(
      fc.property(anyVector, (v) => {
        fc.pre(norm3(v) > 0);
        const out: Vec3 = [0, 0, 0];
        expect(unit(out, 'v', v)).toBe(out);
        expect(Math.abs(norm3(out) - 1)).toBeLessThan(1e-15);
        const l = norm3(v);
        expect(dist3(lin3(out, l, out, 0), v)).toBeLessThanOrEqual(1e-15 * l);
      }),
      { numRuns: 300 },
    );
  });

  it('takes the paper’s unnormalised form [-1, 1, 0] to [-1/√2, 1/√2, 0]', () => {
    const u = unit([0, 0, 0], 'N', [-1, 1, 0]);
    expect(u[0]).toBeCloseTo(-Math.SQRT1_2, 15);
    expect(u[1]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(u[2]).toBe(0);
  });

  it('throws a RangeError naming the argument for zero, NaN and infinite vectors', () => {
    for (const bad of [
      [0, 0, 0],
      [NaN, 1, 0],
      [0, Infinity, 0],
      [-Infinity, 1, 1],
    ] as Vec3[]) {
      expect(() => unit([0, 0, 0], 'N', bad)).toThrow(RangeError);
      expect(() => unit([0, 0, 0], 'N', bad)).toThrow(/N must be a non-zero finite vector/);
    }
  });
});

describe('scalar checks', () => {
  it('finite accepts finite numbers and rejects NaN and ±Infinity', () => {
    expect(finite('x', -3.5)).toBe(-3.5);
    for (const bad of [NaN, Infinity, -Infinity])
      expect(() => finite('x', bad)).toThrow(/x must be a finite number/);
  });

  it('inRange is inclusive at both ends', () => {
    expect(inRange('a', 0, 0, 180)).toBe(0);
    expect(inRange('a', 180, 0, 180)).toBe(180);
    expect(() => inRange('a', -1e-12, 0, 180)).toThrow(RangeError);
    expect(() => inRange('a', 180.0000001, 0, 180)).toThrow(/a must be in \[0, 180\]/);
  });

  it('integerInRange rejects fractions', () => {
    expect(integerInRange('n', 7, 2, 10)).toBe(7);
    expect(() => integerInRange('n', 2.5, 2, 10)).toThrow(/n must be an integer/);
    expect(() => integerInRange('n', 1, 2, 10)).toThrow(RangeError);
  });

  it('exponent accepts 0 and large values, rejects negatives and non-finite values', () => {
    expect(exponent('r', 0)).toBe(0);
    expect(exponent('r', 1e4)).toBe(1e4);
    for (const bad of [-1e-9, -1, NaN, Infinity]) expect(() => exponent('r', bad)).toThrow(RangeError);
  });
});
