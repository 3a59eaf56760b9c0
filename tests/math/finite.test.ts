import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { errorSurface } from '../../src/math/pixel-error.ts';
import {
  errorSurfaceFinite,
  highlightPoint,
  maxErrorAgainstDistance,
  maxPixelErrorFinite,
  type FiniteOptions,
} from '../../src/math/finite.ts';
import { maxPixelError } from '../../src/math/maxima.ts';
import { DEG, dot, lightDir, normal, rel, sub, unit, yFinite, type V } from './first-principles.ts';

/** The brute-force extreme of largest magnitude over a grid of step h degrees (φ ≤ 180°, θ ≤ 90°). */
function bruteMax(o: FiniteOptions, h: number): number {
  let best = 0;
  for (let t = 0; t <= 90 + 1e-9; t += h) {
    for (let p = 0; p <= 180 + 1e-9; p += h) {
      const y = yFinite(o, p, t);
      if (Math.abs(y) > Math.abs(best)) best = y;
    }
  }
  return best;
}

const f32ulp = (x: number) => Math.max(Math.abs(x) * 2 ** -23, 1e-30);

describe('errorSurfaceFinite', () => {
  it('with the eye and light at infinity is errorSurface, sample for sample (float32)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 180, noNaN: true }),
        fc.double({ min: 0, max: 200, noNaN: true }),
        fc.double({ min: 0, max: 8, noNaN: true }),
        fc.boolean(),
        fc.integer({ min: 2, max: 40 }),
        fc.integer({ min: 2, max: 40 }),
        (leDeg, r, f, cutoff, nPhi, nTheta) => {
          const a = errorSurfaceFinite({ leDeg, r, f, cutoff, nPhi, nTheta });
          const b = errorSurface({ leDeg, r, f, cutoff, nPhi, nTheta });
          for (let k = 0; k < b.z.length; k++) {
            expect(Math.abs((a.z[k] as number) - (b.z[k] as number))).toBeLessThanOrEqual(
              f32ulp(b.z[k] as number),
            );
          }
        },
      ),
      { numRuns: 60 },
    );
    // [L,E] = 180°, where H is errorSurface's limit.
    const a = errorSurfaceFinite({ leDeg: 180, r: 10, nPhi: 19, nTheta: 19 });
    expect(Array.from(a.z)).toEqual(Array.from(errorSurface({ leDeg: 180, r: 10, nPhi: 19, nTheta: 19 }).z));
  });

  it('matches Y computed from first principles at each sample (1e-3, float32), eye and point light near', () => {
    for (const o of [
      { leDeg: 60, r: 10, eyeDist: 2 },
      { leDeg: 120, r: 20, f: 3, lightDist: 1.5 },
      { leDeg: 90, r: 5, eyeDist: 3, lightDist: 4 },
    ]) {
      const s = errorSurfaceFinite({ ...o, nPhi: 37, nTheta: 19 });
      for (let j = 0; j < 19; j++) {
        for (let i = 0; i < 37; i++) {
          const y = yFinite(o, s.phiDeg[i] as number, s.thetaDeg[j] as number);
          expect(Math.abs((s.z[j * 37 + i] as number) - y)).toBeLessThan(1e-3 + 1e-6 * Math.abs(y));
        }
      }
    }
  });

  it('converges to errorSurface as d → ∞: within 0.01 at d = 1e6 on the normals that eye can see', () => {
    for (const leDeg of [30, 90, 150]) {
      const o = { leDeg, r: 10, nPhi: 91, nTheta: 91 };
      const inf = errorSurface(o),
        near = errorSurfaceFinite({ ...o, eyeDist: 1e6, lightDist: 1e6 });
      let worst = 0;
      for (let j = 0; j < 91; j++) {
        for (let i = 0; i < 91; i++) {
          const nz = Math.sin((inf.thetaDeg[j] as number) * DEG) * Math.sin((inf.phiDeg[i] as number) * DEG);
          if (nz > 1e-3)
            worst = Math.max(worst, Math.abs((near.z[j * 91 + i] as number) - (inf.z[j * 91 + i] as number)));
        }
      }
      expect(worst).toBeLessThan(0.01);
    }
  });

  it('is 0 behind the silhouette N_z < 1/d and, symmetric in y, equal on rows θ and 180° − θ', () => {
    const s = errorSurfaceFinite({ leDeg: 45, r: 2, eyeDist: 3, nPhi: 61, nTheta: 61 });
    let hidden = 0;
    for (let j = 0; j < 61; j++) {
      for (let i = 0; i < 61; i++) {
        const nz = Math.sin((s.thetaDeg[j] as number) * DEG) * Math.sin((s.phiDeg[i] as number) * DEG);
        if (nz < 1 / 3 - 1e-9) {
          expect(s.z[j * 61 + i]).toBe(0);
          hidden++;
        }
        expect(s.z[j * 61 + i]).toBe(s.z[(60 - j) * 61 + i]);
      }
    }
    expect(hidden).toBeGreaterThan(500);
  });

  it('reuses `out` and rejects distances inside the sphere or bad grids', () => {
    const a = errorSurfaceFinite({ leDeg: 30, r: 10, eyeDist: 2, nPhi: 8, nTheta: 9 });
    expect(errorSurfaceFinite({ leDeg: 30, r: 10, eyeDist: 2, nPhi: 8, nTheta: 9 }, a).z).toBe(a.z);
    expect(() => errorSurfaceFinite({ leDeg: 30, r: 10, eyeDist: 1, nPhi: 8, nTheta: 8 })).toThrow(
      /eyeDist must be above 1/,
    );
    expect(() => errorSurfaceFinite({ leDeg: 30, r: 10, lightDist: NaN, nPhi: 8, nTheta: 8 })).toThrow(
      /lightDist must be a finite number/,
    );
    expect(() => errorSurfaceFinite({ leDeg: 30, r: 10, nPhi: 1, nTheta: 8 })).toThrow(/nPhi/);
  });
});

describe('maxPixelErrorFinite', () => {
  it('finds the extreme a brute-force 0.25° grid finds, at least as large and within 0.5%', () => {
    for (const o of [
      { leDeg: 60, r: 10, eyeDist: 2 },
      { leDeg: 120, r: 30, lightDist: 3 },
      { leDeg: 90, r: 10, eyeDist: 5, lightDist: 5 },
      { leDeg: 20, r: 50, eyeDist: 1.5 },
    ]) {
      const m = maxPixelErrorFinite(o),
        b = bruteMax(o, 0.25);
      expect(Math.sign(m.value)).toBe(Math.sign(b));
      expect(Math.abs(m.value)).toBeGreaterThanOrEqual(Math.abs(b) - 1e-9);
      expect(rel(m.value, b)).toBeLessThan(5e-3);
      expect(m.value).toBeCloseTo(yFinite(o, m.phiDeg, m.thetaDeg), 6);
    }
  });

  it('at [L,E] = 0° and 180° (eye and light on one axis: a 1-D search) finds the extreme of a 0.5° grid, at a normal attaining it', () => {
    const cases: FiniteOptions[] = [
      // Two scenes where the 2-D search reported −255 at the front pole N = [0, 0, 1], a point light straight
      // behind it: L = −E there, to rounding, and first principles give 0.
      { leDeg: 180, r: 100, f: 2.8130574226379395, lightDist: 10.407277748847537 },
      { leDeg: 180, r: 1, f: 7.566499710083008, lightDist: 21.211786874647732 },
    ];
    for (const leDeg of [0, 180])
      for (const sc of [{ eyeDist: 3 }, { lightDist: 10.4 }, { eyeDist: 2, lightDist: 6 }])
        for (const [r, f, cutoff] of [
          [10, 4, false],
          [100, 2.8, false],
          [5, 16, true],
        ] as const)
          cases.push({ leDeg, r, f, cutoff, ...sc });
    for (const o of cases) {
      const m = maxPixelErrorFinite(o),
        b = bruteMax(o, 0.5),
        where = JSON.stringify(o);
      expect(Math.abs(yFinite(o, m.phiDeg, m.thetaDeg) - m.value), where).toBeLessThanOrEqual(
        1e-9 * Math.max(1, Math.abs(m.value)),
      );
      expect(Math.abs(m.value), where).toBeGreaterThanOrEqual(Math.abs(b) - 1e-9);
      expect(Math.abs(m.value - b), where).toBeLessThanOrEqual(0.02 * Math.abs(b) + 1e-9);
    }
  });

  it('where every |Y| is 0 returns 0 at H, in the 1-D search as in the 2-D one', () => {
    // [L,E] = 180° with the cut-off and the light directional: every normal the eye sees has N·L ≤ 0.
    for (const leDeg of [180, 179.999])
      expect(maxPixelErrorFinite({ leDeg, r: 10, eyeDist: 3, cutoff: true })).toEqual({
        value: 0,
        phiDeg: 90 - leDeg / 2,
        thetaDeg: 90,
      });
  });

  it('is maxPixelError at infinity, and within 1e-6 of it through the 2-D search at d = 1e9', () => {
    for (const leDeg of [30, 90, 150]) {
      const t = maxPixelError(leDeg, 10, 4);
      expect(maxPixelErrorFinite({ leDeg, r: 10 })).toEqual(t);
      const far = maxPixelErrorFinite({ leDeg, r: 10, eyeDist: 1e9, lightDist: 1e9 });
      expect(rel(far.value, t.value)).toBeLessThan(1e-6);
      expect(Math.abs(far.phiDeg - t.phiDeg)).toBeLessThan(0.01);
      expect(Math.abs(far.thetaDeg - t.thetaDeg)).toBeLessThan(0.01);
    }
  });

  it('is explained by the local [L,E] at the highlight: within 4% of maxPixelError at that angle', () => {
    // Measured: at most 2.3% for an eye or a point light alone, 3.3% for both at d = 1.5.
    for (const vary of ['eye', 'light', 'both'] as const) {
      for (const leDeg of [30, 90, 120]) {
        for (const d of [1.5, 3, 10]) {
          const o = {
            leDeg,
            r: 10,
            eyeDist: vary === 'light' ? Infinity : d,
            lightDist: vary === 'eye' ? Infinity : d,
          };
          const h = highlightPoint(o);
          if (!h.visible) continue;
          expect(rel(maxPixelErrorFinite(o).value, maxPixelError(h.localLeDeg, 10).value)).toBeLessThan(
            vary === 'both' ? 0.04 : 0.025,
          );
        }
      }
    }
  });

  it('with the cut-off at infinity is maxPixelError with the cut-off, at a normal the cut-off draws', () => {
    const m = maxPixelErrorFinite({ leDeg: 150, r: 10, cutoff: true });
    expect(m).toEqual(maxPixelError(150, 10, 4, true));
    expect(m.value).toBeCloseTo(yFinite({ leDeg: 150, r: 10 }, m.phiDeg, m.thetaDeg), 6);
    const N = normal(m.phiDeg, m.thetaDeg);
    expect(dot(N, lightDir(150))).toBeGreaterThan(0);
  });
});

describe('maxErrorAgainstDistance (the paper: “farther than about 5 units … roughly the eye at infinity”)', () => {
  it('approaches the eye-at-infinity value monotonically from above, like 1/d', () => {
    // Measured (r = 10): the error at d = 5 is 31%, 24%, 22%, 20% above Table 3 for [L,E] = 30°, 60°, 90°,
    // 120°, and (excess)·d stays within ~16% from d = 5 to 50: a 1/d approach, so "within 10%" needs
    // d ≈ 10–15. The paper's "about 5 units" holds for the error's shape, not its peak to 10%.
    for (const leDeg of [30, 60, 90, 120]) {
      const s = maxErrorAgainstDistance({ leDeg, r: 10, dMin: 1.5, dMax: 50, count: 12 });
      const inf = s.atInfinity.value;
      expect(inf).toBeCloseTo(maxPixelError(leDeg, 10).value, 12);
      for (let k = 1; k < s.d.length; k++)
        expect(s.value[k] as number).toBeLessThan(s.value[k - 1] as number);
      expect(s.value[s.d.length - 1] as number).toBeGreaterThan(inf);
      const at5 = maxPixelErrorFinite({ leDeg, r: 10, eyeDist: 5 }).value;
      expect((at5 - inf) / inf).toBeGreaterThan(0.15);
      expect((at5 - inf) / inf).toBeLessThan(0.35);
      const k5 = (at5 - inf) * 5,
        k50 = ((s.value[s.d.length - 1] as number) - inf) * 50;
      expect(rel(k5, k50)).toBeLessThan(0.25);
    }
  });

  it('gives the same curve for a point light as for the eye when [L,E] ≤ 120° (L ↔ E symmetry of Y)', () => {
    for (const leDeg of [30, 90, 120]) {
      const e = maxErrorAgainstDistance({ leDeg, r: 10, vary: 'eye', count: 6 }),
        l = maxErrorAgainstDistance({ leDeg, r: 10, vary: 'light', count: 6 });
      for (let k = 0; k < 6; k++) expect(rel(l.value[k] as number, e.value[k] as number)).toBeLessThan(1e-6);
    }
  });

  it('collapses for a large [L,E] with a close eye, whose highlight it cannot see', () => {
    const h = highlightPoint({ leDeg: 170, r: 10, eyeDist: 1.5 });
    expect(h.visible).toBe(false);
    const near = maxPixelErrorFinite({ leDeg: 170, r: 10, eyeDist: 1.5 }).value;
    expect(Math.abs(near)).toBeLessThan(0.5 * maxPixelError(170, 10).value);
  });

  it('rejects bad options', () => {
    expect(() => maxErrorAgainstDistance({ leDeg: 30, r: 10, dMin: 0.5 })).toThrow(/dMin must be above 1/);
    expect(() => maxErrorAgainstDistance({ leDeg: 30, r: 10, dMin: 5, dMax: 2 })).toThrow(/dMax must be in/);
    expect(() => maxErrorAgainstDistance({ leDeg: 30, r: 10, vary: 'sun' as 'eye' })).toThrow(/vary must be/);
    expect(() => maxErrorAgainstDistance({ leDeg: 30, r: 10, count: 1 })).toThrow(/count/);
  });
});

describe('highlightPoint', () => {
  it('is the mirror point: R·E = N·H = 1 there (1e-9), from first principles', () => {
    for (const o of [
      { leDeg: 60, r: 1, eyeDist: 2 },
      { leDeg: 100, r: 1, lightDist: 1.7 },
      { leDeg: 45, r: 1, eyeDist: 3, lightDist: 2.5 },
    ]) {
      const h = highlightPoint(o);
      const N = normal(h.phiDeg, h.thetaDeg);
      const E = o.eyeDist === undefined ? ([0, 0, 1] as V) : unit(sub([0, 0, o.eyeDist], N));
      const ld = lightDir(o.leDeg);
      const L = o.lightDist === undefined ? ld : unit(sub([o.lightDist * ld[0], 0, o.lightDist * ld[2]], N));
      const nl = dot(N, L);
      const R: V = [2 * nl * N[0] - L[0], 2 * nl * N[1] - L[1], 2 * nl * N[2] - L[2]];
      expect(1 - dot(R, E)).toBeLessThan(1e-9);
      expect(1 - dot(N, unit([L[0] + E[0], L[1] + E[1], L[2] + E[2]]))).toBeLessThan(1e-9);
      expect(Math.acos(Math.min(1, dot(L, E))) / DEG).toBeCloseTo(h.localLeDeg, 7);
      expect(h.visible).toBe(true);
    }
  });

  it('at infinity is H itself, and to first order in 1/d adds sin([L,E]/2)/d to the angle', () => {
    const h = highlightPoint({ leDeg: 70, r: 10 });
    expect(h.phiDeg).toBeCloseTo(55, 9);
    expect(h.localLeDeg).toBeCloseTo(70, 9);
    for (const leDeg of [30, 90, 120]) {
      const g = highlightPoint({ leDeg, r: 10, eyeDist: 100 });
      expect(rel(g.localLeDeg - leDeg, Math.sin((leDeg * DEG) / 2) / 100 / DEG)).toBeLessThan(0.02);
    }
  });
});
