import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { eq10, eq11, vec3, type Vec3 } from '../../src/math/index.ts';
import {
  arrowRotation,
  fromView,
  identityTerms,
  pointOnSphere,
  rotate,
  START_VIEW,
  startVectors,
  tiny,
  toView,
} from '../../src/explorer/identity-math.ts';

const unitVec = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter((v) => Math.hypot(...v) > 0.1)
  .map((v) => vec3.normalize([0, 0, 0], v));
const view = fc.record({
  yaw: fc.double({ min: -360, max: 360, noNaN: true }),
  pitch: fc.double({ min: -89, max: 89, noNaN: true }),
});

describe('identity explorer math', () => {
  it('starts from the paper’s frame: E = z, L at 90° from it, N = normalize([−1, 1, 1])', () => {
    const { L, E, N } = startVectors();
    expect(E).toEqual([0, 0, 1]);
    expect(vec3.dot(L, E)).toBeCloseTo(0, 15);
    expect(L[0]).toBe(-1);
    for (const c of N) expect(Math.abs(c)).toBeCloseTo(1 / Math.sqrt(3), 15);
  });

  it('the terms are eq. 10’s, their sum is eq10, and eq. 11’s sides agree, for any unit vectors', () => {
    fc.assert(
      fc.property(unitVec, unitVec, unitVec, (L, E, N) => {
        const t = identityTerms(L, E, N);
        const sum = t.le2 + t.en2 + t.nl2 + t.product + t.minusOne + t.triple2;
        expect(t.sum).toBe(eq10(L, E, N));
        expect(Math.abs(sum - t.sum)).toBeLessThan(1e-14);
        expect(Math.abs(t.sum)).toBeLessThan(1e-14);
        expect(t.gram).toBe(eq11(L, E, N).gram);
        expect(Math.abs(t.gram - t.detSquared)).toBeLessThan(1e-14);
        expect(t.le2).toBeCloseTo(vec3.dot(L, E) ** 2, 15);
      }),
    );
  });

  it('fromView inverts toView, and pointOnSphere gives unit vectors on the asked side', () => {
    fc.assert(
      fc.property(unitVec, view, (v, w) => {
        const back = fromView(toView(v, w), w);
        back.forEach((c, k) => expect(c).toBeCloseTo(v[k] as number, 12));
      }),
    );
    expect(pointOnSphere(0.6, 0, true)).toEqual([0.6, 0, 0.8]);
    expect(pointOnSphere(0.6, 0, false)[2]).toBeCloseTo(-0.8, 15);
    expect(pointOnSphere(3, 4, true)).toEqual([0.6, 0.8, 0]);
    expect(vec3.length(pointOnSphere(0, 0, false))).toBe(1);
  });

  it('rotate keeps the length and turns by the asked angle about a perpendicular axis', () => {
    fc.assert(
      fc.property(unitVec, fc.double({ min: -180, max: 180, noNaN: true }), (v, deg) => {
        const axis = vec3.normalize([0, 0, 0], vec3.cross([0, 0, 0], v, [0.3, -0.5, 0.8]));
        const w = rotate(v, axis, deg);
        expect(vec3.length(w)).toBeCloseTo(1, 14);
        const angle = Math.atan2(vec3.length(vec3.cross([0, 0, 0], v, w)), vec3.dot(v, w));
        expect((angle * 180) / Math.PI).toBeCloseTo(Math.abs(deg), 9);
      }),
    );
  });

  it('an arrow key moves a front vector’s tip on screen the way the arrow points', () => {
    const v: Vec3 = fromView([0, 0, 1], START_VIEW);
    const moved = (key: string) => {
      const r = arrowRotation(key, START_VIEW, false);
      if (!r) throw new Error(key);
      return toView(rotate(v, r.axis, r.deg), START_VIEW);
    };
    expect(moved('ArrowRight')[0]).toBeGreaterThan(0.08);
    expect(moved('ArrowLeft')[0]).toBeLessThan(-0.08);
    expect(moved('ArrowUp')[1]).toBeGreaterThan(0.08);
    expect(moved('ArrowDown')[1]).toBeLessThan(-0.08);
    expect(arrowRotation('ArrowUp', START_VIEW, true)?.deg).toBe(-1);
    expect(arrowRotation('x', START_VIEW, false)).toBeNull();
  });

  it('formats a rounding-level sum with a true minus sign, and exact zero as 0', () => {
    expect(tiny(0)).toBe('0');
    expect(tiny(-1.1102230246251565e-16)).toBe('−1.1e−16');
    expect(tiny(2.7e-16)).toBe('2.7e−16');
  });
});
