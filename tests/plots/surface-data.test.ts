import { fmt } from '../../src/ui/format.ts';
import { describe, expect, it } from 'vitest';
import {
  errorSurface,
  maxPixelError,
  normalFromAngles,
  nuDeg,
  rhoDeg,
  lightInFrame,
  EYE,
} from '../../src/math/index.ts';
import {
  computeSurface,
  errorAt,
  GRID,
  hoverCustomdata,
  normalInfo,
  onSurface,
  surfaceArrays,
  surfaceExtreme,
  transpose,
} from '../../src/plots/surface-data.ts';

const PAPER = { le: 90, r: 10, f: 4, cutoff: false };

describe('surfaceArrays (Figure 5 as Plotly arrays)', () => {
  it('has x = φ and y = θ evenly from 0° to 180° and z[j][i] = errorSurface at (x[i], y[j])', () => {
    const s = errorSurface({ leDeg: 60, r: 20, f: 3, nPhi: 7, nTheta: 5 });
    const a = surfaceArrays(s);
    expect(a.x).toEqual([0, 30, 60, 90, 120, 150, 180]);
    expect(a.y).toEqual([0, 45, 90, 135, 180]);
    for (let j = 0; j < 5; j++) for (let i = 0; i < 7; i++) expect(a.z[j]?.[i]).toBe(s.z[j * 7 + i]);
  });

  it('computeSurface is errorSurface on the GRID × GRID grid with the cut-off passed through', () => {
    expect(GRID).toBeGreaterThanOrEqual(61);
    const mine = computeSurface({ le: 120, r: 8, f: 4, cutoff: true });
    const ref = errorSurface({ leDeg: 120, r: 8, f: 4, nPhi: GRID, nTheta: GRID, cutoff: true });
    expect(mine.z).toEqual(ref.z);
    expect(mine.z).not.toEqual(errorSurface({ leDeg: 120, r: 8, f: 4, nPhi: GRID, nTheta: GRID }).z);
  });
});

describe('normalInfo and errorAt (the hover and the sphere marker)', () => {
  it('gives N(φ, θ), ρ and ν as the math module does', () => {
    const L = lightInFrame([0, 0, 0], 90);
    for (const [phi, theta] of [
      [45, 75],
      [10, 170],
      [120, 30],
    ] as const) {
      const i = normalInfo(phi, theta, 90);
      const N = normalFromAngles([0, 0, 0], phi, theta);
      expect(i.n).toEqual(N);
      expect(i.rhoDeg).toBeCloseTo(rhoDeg(L, N, EYE), 10);
      expect(i.nuDeg).toBeCloseTo(nuDeg(L, N, EYE), 10);
    }
  });

  it('uses the limit H = [−1, 0, 0] at [L,E] = 180° instead of throwing', () => {
    const i = normalInfo(0, 90, 180);
    expect(i.nuDeg).toBeCloseTo(0, 10);
    expect(Number.isFinite(errorAt(0, 90, { le: 180, r: 10, f: 4, cutoff: false }))).toBe(true);
  });

  it('agrees with the surface at grid points (to float32 rounding), with and without the cut-off', () => {
    for (const nl of [false, true]) {
      const p = { le: 135, r: 10, f: 4, cutoff: nl };
      const s = computeSurface(p);
      for (const [i, j] of [
        [30, 60],
        [45, 75],
        [100, 90],
        [170, 10],
      ] as const) {
        const z = s.z[j * GRID + i] as number;
        expect(errorAt(s.phiDeg[i] as number, s.thetaDeg[j] as number, p)).toBeCloseTo(z, 3);
      }
    }
  });
});

describe('hoverCustomdata', () => {
  it('holds [N_x, N_y, N_z, ρ, ν] for every sample, row j for θ[j]', () => {
    const s = errorSurface({ leDeg: 90, r: 10, nPhi: 5, nTheta: 4 });
    const c = hoverCustomdata(s, 90);
    expect(c).toHaveLength(4);
    expect(c[2]).toHaveLength(5);
    const { n, rhoDeg: rho, nuDeg: nu } = normalInfo(s.phiDeg[3] as number, s.thetaDeg[2] as number, 90);
    expect(c[2]?.[3]).toEqual([n[0], n[1], n[2], rho, nu]);
  });

  it("is normalInfo's numbers exactly at every sample of Figure 5's grid, at [L,E] 0°, 37°, 90°, 180°", () => {
    for (const le of [0, 37, 90, 180]) {
      const s = computeSurface({ le, r: 10, f: 4, cutoff: false });
      const c = hoverCustomdata(s, le);
      let differ = 0;
      s.thetaDeg.forEach((theta, j) =>
        s.phiDeg.forEach((phi, i) => {
          const { n, rhoDeg, nuDeg } = normalInfo(phi, theta, le);
          const got = c[j]?.[i] ?? [];
          if (![n[0], n[1], n[2], rhoDeg, nuDeg].every((v, k) => Object.is(v, got[k]))) differ++;
        }),
      );
      expect(differ, `[L,E] ${le}`).toBe(0);
    }
  });
});

describe('transpose', () => {
  it('swaps rows and columns', () => {
    expect(
      transpose([
        [1, 2, 3],
        [4, 5, 6],
      ]),
    ).toEqual([
      [1, 4],
      [2, 5],
      [3, 6],
    ]);
    expect(transpose([])).toEqual([]);
  });
});

describe('surfaceExtreme', () => {
  it('is maxPixelError, with the N·L cut-off when it is on', () => {
    expect(surfaceExtreme(PAPER)).toEqual(maxPixelError(90, 10, 4));
    expect(surfaceExtreme({ ...PAPER, cutoff: true })).toEqual(maxPixelError(90, 10, 4, true));
    // At [L,E] = 180° the cut-off zeroes every normal.
    expect(surfaceExtreme({ le: 180, r: 10, f: 4, cutoff: true }).value).toBe(0);
  });

  it('marks a normal the cut-off leaves drawn, and no sample of the drawn surface exceeds it', () => {
    for (const le of [0, 45, 90, 120, 150, 175])
      for (const r of [0.5, 1, 3, 10, 40])
        for (const f of [1, 4]) {
          const p = { le, r, f, cutoff: true };
          const e = surfaceExtreme(p);
          expect(normalInfo(e.phiDeg, e.thetaDeg, le).nl).toBeGreaterThan(0);
          const z = computeSurface(p).z;
          let big = 0;
          for (const v of z) big = Math.max(big, Math.abs(v));
          // z is single precision: one rounding of the float32 samples above the exact extreme.
          expect(big).toBeLessThanOrEqual(Math.abs(e.value) * (1 + 2 ** -23) + 1e-9);
        }
  });
});

describe('onSurface and fmt', () => {
  it('accepts only finite angles in [0°, 180°]', () => {
    expect(onSurface(0, 180)).toEqual({ phiDeg: 0, thetaDeg: 180 });
    expect(onSurface(-1, 90)).toBeNull();
    expect(onSurface(90, NaN)).toBeNull();
    expect(onSurface(Infinity, 3)).toBeNull();
  });

  it('prints a typographic minus and never −0', () => {
    expect(fmt(-1.5, 2)).toBe('−1.50');
    expect(fmt(-0.0001, 2)).toBe('0.00');
    expect(fmt(3, 0)).toBe('3');
  });
});
