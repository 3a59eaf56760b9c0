/**
 * The faster searches and surfaces against the implementations they replaced (tests/support/math-reference),
 * on grids of settings over the ranges the controls allow: the same extremes, the same optima, the same
 * samples, to the tolerances the other tests hold.
 */
import { describe, expect, it } from 'vitest';
import {
  bestFactor,
  errorSurface,
  leWhereStdReaches,
  maxErrorAgainstDistance,
  maxPixelErrorFinite,
  type FiniteOptions,
} from '../../src/math/index.ts';
import { bestFactor as bestFactorRef } from '../support/math-reference/best-factor.ts';
import {
  maxErrorAgainstDistance as sweepRef,
  maxPixelErrorFinite as finiteRef,
} from '../support/math-reference/finite.ts';
import { yFinite } from './first-principles.ts';
import { errorSurface as surfaceRef } from '../support/math-reference/pixel-error.ts';
import { leWhereStdReaches as stdRef } from '../support/math-reference/thresholds.ts';

const SCENES: Pick<FiniteOptions, 'eyeDist' | 'lightDist'>[] = [
  { eyeDist: 1.5 },
  { eyeDist: 5 },
  { lightDist: 1.5 },
  { eyeDist: 2, lightDist: 3 },
  { eyeDist: 20, lightDist: 20 },
];

/**
 * maxPixelErrorFinite and the full-grid search agree on `o`: the value to 1e-7, and the normal reported
 * attains the reference's extreme, from first principles, to 1e-9. Where the extreme is unique that is its
 * normal (1e-3° away, Y already differs by more at r ≥ 10); where it ties (a ring at [L,E] = 0°, the eye
 * and light on one axis; a mirror pair equal to rounding) either search may report any of the tied normals.
 */
function expectSameExtreme(o: FiniteOptions): void {
  const a = maxPixelErrorFinite(o),
    b = finiteRef(o);
  const where = JSON.stringify(o);
  expect(Math.abs(a.value - b.value), where).toBeLessThanOrEqual(1e-7 * Math.max(1, Math.abs(b.value)));
  // |Y| = 255 is a plateau (f = 0: −255 wherever R·E ≤ 0) and |Y| below 1e-12 is taken as 0: any normal
  // there is the extreme.
  if (Math.abs(b.value) < 255 - 1e-9 && Math.abs(b.value) > 1e-6) {
    const attained = yFinite(o, a.phiDeg, a.thetaDeg);
    expect(Math.abs(attained - b.value), where).toBeLessThanOrEqual(1e-9 * Math.abs(b.value));
  }
}

describe('maxPixelErrorFinite against the full-grid search it replaced', () => {
  it('finds the same extreme (1e-7 relative; a normal attaining it, the same where it is unique) over [L,E], r, f, eye and light', () => {
    let k = 0;
    for (const leDeg of [0, 60, 120, 170, 179.9, 180])
      for (const r of [1, 10, 60])
        for (const f of [0, 0.5, 4, 16])
          for (const sc of SCENES) expectSameExtreme({ leDeg, r, f, ...sc, cutoff: k++ % 2 === 1 });
  }, 180_000);

  it('finds the same extreme at [L,E] = 0° and 180° with the eye or the light within 0.002 of the sphere', () => {
    // The 1-D search on the axis once missed these (its grid did not follow how fast E and L turn near a
    // close eye or light); the first, at [L,E] = 0°, had given −3e-12 against 120.39.
    for (const o of [
      { leDeg: 0, r: 100, f: 16, eyeDist: 3, lightDist: 1.0001 },
      { leDeg: 180, r: 2.3, f: 0.01, eyeDist: 1.002 },
      { leDeg: 0, r: 10, f: 4, eyeDist: 1.001 },
      { leDeg: 180, r: 10, f: 4, lightDist: 1.001, eyeDist: 2 },
    ])
      expectSameExtreme(o);
  });

  it('finds the same extreme at r = 1000 (the worst settings of the bench: the widest grids and the tightest lobes)', () => {
    // Each scene at f = 4 and 16, the [L,E] going round 0°–179° (each about three times), the cut-off on
    // every third: the full-grid search takes ~0.4 s a case at r = 1000, so not every combination.
    const les = [0, 90, 150, 170, 179];
    const scenes = [...SCENES, { eyeDist: 1.5, lightDist: 1.5 }, { eyeDist: 50 }];
    let k = 0;
    scenes.forEach((sc, i) =>
      [4, 16].forEach((f, j) => {
        const leDeg = les[(2 * i + j) % les.length]!;
        expectSameExtreme({ leDeg, r: 1000, f, ...sc, cutoff: k++ % 3 === 2 });
      }),
    );
  }, 600_000);

  it('gives the same sweep over distance at r = 200 and 1000, f = 16 (the narrow lobes the bound prunes most)', () => {
    for (const [leDeg, r, vary, cutoff] of [
      [90, 200, 'eye', false],
      [90, 200, 'light', false],
      [170, 1000, 'eye', false],
      [0, 1000, 'light', true],
    ] as const) {
      const o = { leDeg, r, f: 16, vary, count: 6, cutoff };
      const a = maxErrorAgainstDistance(o),
        b = sweepRef(o);
      // As expectSameExtreme: 1e-7 relative, or absolute below 1 pixel (|Y| below 1e-12 is taken as 0).
      for (let k = 0; k < 6; k++) {
        const want = b.value[k] as number;
        expect(Math.abs((a.value[k] as number) - want), `${JSON.stringify(o)} [${k}]`).toBeLessThanOrEqual(
          1e-7 * Math.max(1, Math.abs(want)),
        );
      }
    }
  }, 120_000);
});

describe("bestFactor 'rms' against the scan and golden section it replaced", () => {
  it('finds the same f (1e-6 relative, the former tolerance in log f) and an RMS no larger', () => {
    for (const le of [0, 90, 150, 179, 180]) {
      for (const r of [0.5, 30, 1000]) {
        const a = bestFactor(le, r, 'rms'),
          b = bestFactorRef(le, r, 'rms');
        expect(Math.abs(a.f - b.f) / b.f, `${le}, ${r}`).toBeLessThan(1e-6);
        expect(a.error, `${le}, ${r}`).toBeLessThanOrEqual(b.error * (1 + 1e-12));
        expect(a.error, `${le}, ${r}`).toBeGreaterThan(b.error * (1 - 1e-7));
      }
    }
  }, 180_000);
});

describe("bestFactor 'max' against the bisections it replaced", () => {
  it('finds the same crossing, error and plateau end (1e-8 relative, the crossing being found to 1e-12·16)', () => {
    for (const le of [0, 45, 90, 120, 150, 165, 172, 176, 179, 180]) {
      for (const r of [0.1, 0.5, 1.5, 3, 10, 100, 1000]) {
        const a = bestFactor(le, r, 'max'),
          b = bestFactorRef(le, r, 'max');
        const at = `${le}, ${r}`;
        expect(Math.abs(a.f - b.f), at).toBeLessThanOrEqual(1e-8 * b.f + 1e-10);
        expect(Math.abs(a.error - b.error), at).toBeLessThanOrEqual(1e-8 * Math.max(1, b.error));
        expect(Math.abs(a.fHigh - b.fHigh), at).toBeLessThanOrEqual(1e-8 * b.fHigh + 1e-10);
      }
    }
  }, 120_000);
});

describe('errorSurface against the two-power loop it replaced', () => {
  it('gives the same samples (one float32 rounding, or 1e-9 where the two terms cancel)', () => {
    for (const leDeg of [0, 37, 90, 143, 180]) {
      for (const [r, f] of [
        [0, 4],
        [1, 0],
        [10, 4],
        [200, 16],
        [1000, 0.25],
      ] as const) {
        for (const cutoff of [false, true]) {
          const o = { leDeg, r, f, cutoff, nPhi: 61, nTheta: 47 };
          const a = errorSurface(o).z,
            b = surfaceRef(o).z;
          for (let k = 0; k < b.length; k++) {
            const tol = Math.max(Math.abs(b[k] as number) * 2 ** -23, 1e-9);
            expect(
              Math.abs((a[k] as number) - (b[k] as number)),
              `${JSON.stringify(o)} [${k}]`,
            ).toBeLessThanOrEqual(tol);
          }
        }
      }
    }
  });

  it('moves leWhereStdReaches by less than its 0.02° tolerance', () => {
    for (const [r, cutoff] of [
      [1, false],
      [40, false],
      [180, true],
    ] as const) {
      const a = leWhereStdReaches(10, r, 4, cutoff),
        b = stdRef(10, r, 4, cutoff);
      expect(a === null).toBe(b === null);
      if (a !== null && b !== null) expect(Math.abs(a - b)).toBeLessThan(0.02);
    }
  });
});
