import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { vec3, type Vec3 } from '../../src/math/index.ts';
import { anyVector, det3, norm3, unitVector } from './helpers.ts';

const RUNS = { numRuns: 300 };
const scalar = fc.double({ min: -1e3, max: 1e3, noNaN: true });
const close = (a: readonly number[], b: readonly number[], tol: number) => {
  for (let k = 0; k < 3; k++) expect(Math.abs((a[k] as number) - (b[k] as number))).toBeLessThanOrEqual(tol);
};

describe('vec3 constructors', () => {
  it('create defaults to zero and stores its arguments', () => {
    expect(vec3.create()).toEqual([0, 0, 0]);
    expect(vec3.create(1, -2, 3.5)).toEqual([1, -2, 3.5]);
  });

  it('clone copies without sharing storage', () => {
    const a: Vec3 = [1, 2, 3];
    const b = vec3.clone(a);
    expect(b).toEqual(a);
    b[0] = 9;
    expect(a[0]).toBe(1);
  });

  it('set writes into out and returns out', () => {
    const out: Vec3 = [0, 0, 0];
    expect(vec3.set(out, 4, 5, 6)).toBe(out);
    expect(out).toEqual([4, 5, 6]);
  });
});

describe('vec3 arithmetic against its definition', () => {
  it('add, sub, scale, scaleAndAdd agree with component formulas', () => {
    fc.assert(
      fc.property(anyVector, anyVector, scalar, (a, b, s) => {
        const out: Vec3 = [0, 0, 0];
        expect(vec3.add(out, a, b)).toBe(out);
        expect(out).toEqual([a[0] + b[0], a[1] + b[1], a[2] + b[2]]);
        expect(vec3.sub(out, a, b)).toEqual([a[0] - b[0], a[1] - b[1], a[2] - b[2]]);
        expect(vec3.scale(out, a, s)).toEqual([a[0] * s, a[1] * s, a[2] * s]);
        expect(vec3.scaleAndAdd(out, a, b, s)).toEqual([a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s]);
      }),
      RUNS,
    );
  });

  it('dot is symmetric and |a|² = a·a', () => {
    fc.assert(
      fc.property(anyVector, anyVector, (a, b) => {
        expect(vec3.dot(a, b)).toBe(vec3.dot(b, a));
        const l = vec3.length(a);
        expect(Math.abs(l * l - vec3.dot(a, a))).toBeLessThanOrEqual(1e-14 * vec3.dot(a, a));
      }),
      RUNS,
    );
  });

  it('cross is right-handed on the axes', () => {
    const out: Vec3 = [0, 0, 0];
    expect(vec3.cross(out, [1, 0, 0], [0, 1, 0])).toEqual([0, 0, 1]);
    expect(vec3.cross(out, [0, 1, 0], [0, 0, 1])).toEqual([1, 0, 0]);
    expect(vec3.cross(out, [0, 0, 1], [1, 0, 0])).toEqual([0, 1, 0]);
  });

  it('cross is orthogonal to its inputs, anticommutative and obeys Lagrange |a×b|² = |a|²|b|² − (a·b)²', () => {
    fc.assert(
      fc.property(unitVector, unitVector, (a, b) => {
        const c = vec3.cross([0, 0, 0], a, b);
        expect(Math.abs(vec3.dot(c, a))).toBeLessThan(1e-15);
        expect(Math.abs(vec3.dot(c, b))).toBeLessThan(1e-15);
        const d = vec3.cross([0, 0, 0], b, a);
        close(c, [-d[0], -d[1], -d[2]], 0);
        const ab = vec3.dot(a, b);
        expect(Math.abs(vec3.dot(c, c) - (1 - ab * ab))).toBeLessThan(1e-15);
      }),
      RUNS,
    );
  });

  it('triple equals det[a|b|c] (Sarrus), (a×b)·c, and is cyclic', () => {
    fc.assert(
      fc.property(anyVector, anyVector, anyVector, (a, b, c) => {
        const scaleTol = 1e-13 * norm3(a) * norm3(b) * norm3(c) + 1e-300;
        const t = vec3.triple(a, b, c);
        expect(Math.abs(t - det3(a, b, c))).toBeLessThanOrEqual(scaleTol);
        expect(Math.abs(t - vec3.dot(vec3.cross([0, 0, 0], a, b), c))).toBeLessThanOrEqual(scaleTol);
        expect(Math.abs(t - vec3.triple(b, c, a))).toBeLessThanOrEqual(scaleTol);
        expect(Math.abs(t + vec3.triple(b, a, c))).toBeLessThanOrEqual(scaleTol);
      }),
      RUNS,
    );
  });

  it('length is the Euclidean norm and does not overflow for large components', () => {
    expect(vec3.length([3, 4, 12])).toBe(13);
    expect(Math.abs(vec3.length([3e200, 4e200, 0]) / 5e200 - 1)).toBeLessThan(1e-15);
  });

  it('normalize gives a unit vector parallel to the input, NaN for zero or non-finite input', () => {
    fc.assert(
      fc.property(anyVector, (a) => {
        fc.pre(norm3(a) > 1e-100);
        const n = vec3.normalize([0, 0, 0], a);
        expect(Math.abs(vec3.length(n) - 1)).toBeLessThan(1e-15);
        const c = vec3.cross([0, 0, 0], n, a);
        expect(vec3.length(c)).toBeLessThanOrEqual(1e-15 * norm3(a));
        expect(vec3.dot(n, a)).toBeGreaterThan(0);
      }),
      RUNS,
    );
    for (const bad of [
      [0, 0, 0],
      [NaN, 0, 1],
      [Infinity, 0, 0],
    ] as Vec3[]) {
      const n = vec3.normalize([0, 0, 0], bad);
      expect(n.every((x) => Number.isNaN(x))).toBe(true);
    }
  });
});

describe('vec3 out may alias an input (gl-matrix style)', () => {
  type Binary = (out: Vec3, a: Vec3, b: Vec3) => Vec3;
  const binaries: [string, Binary][] = [
    ['add', (o, a, b) => vec3.add(o, a, b)],
    ['sub', (o, a, b) => vec3.sub(o, a, b)],
    ['cross', (o, a, b) => vec3.cross(o, a, b)],
    ['scaleAndAdd', (o, a, b) => vec3.scaleAndAdd(o, a, b, -1.75)],
  ];
  for (const [name, fn] of binaries) {
    it(`${name}(a, a, b), ${name}(b, a, b) and ${name}(a, a, a) equal the non-aliased result`, () => {
      fc.assert(
        fc.property(anyVector, anyVector, (a, b) => {
          const expected = fn([0, 0, 0], [...a], [...b]);
          const a1: Vec3 = [...a];
          expect(fn(a1, a1, [...b])).toBe(a1);
          expect(a1).toEqual(expected);
          const b1: Vec3 = [...b];
          expect(fn(b1, [...a], b1)).toBe(b1);
          expect(b1).toEqual(expected);
          const self = fn([0, 0, 0], [...a], [...a]);
          const a2: Vec3 = [...a];
          expect(fn(a2, a2, a2)).toEqual(self);
        }),
        RUNS,
      );
    });
  }

  it('scale(a, a, s) and normalize(a, a) equal the non-aliased result', () => {
    fc.assert(
      fc.property(anyVector, scalar, (a, s) => {
        const scaled = vec3.scale([0, 0, 0], a, s);
        const a1: Vec3 = [...a];
        expect(vec3.scale(a1, a1, s)).toBe(a1);
        expect(a1).toEqual(scaled);
        const normed = vec3.normalize([0, 0, 0], a);
        const a2: Vec3 = [...a];
        expect(vec3.normalize(a2, a2)).toBe(a2);
        expect(a2).toEqual(normed);
      }),
      RUNS,
    );
  });
});
