import fs from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { computeTables, maxPixelError, PAPER_AXES, table1, table2, table3 } from '../../src/math/index.ts';
import { DEG } from './helpers.ts';

interface Published {
  table1: { rho_deg: number[]; f: number[] };
  table2: { r: number[]; rho_deg: number[]; error: number[][] };
  table3: { le_deg: number[]; r: number[]; max_error: number[][] };
}

// The repository's copy of shared/paper/published-tables.json (compare.test.ts checks it is identical).
const PUBLISHED_URL = new URL('../../src/data/published-tables.json', import.meta.url);
const published = JSON.parse(fs.readFileSync(fileURLToPath(PUBLISHED_URL), 'utf8')) as Published;

/** Decimals printed for a value, at least `min` (JSON drops trailing zeros: 6.40 is stored as 6.4). */
const decimals = (v: number, min: number) => Math.max(min, (String(v).split('.')[1] ?? '').length);

describe('published-tables.json', () => {
  it('has the paper’s axes', () => {
    expect(published.table1.rho_deg).toEqual([...PAPER_AXES.table1Rho]);
    expect(published.table2.rho_deg).toEqual([...PAPER_AXES.table2Rho]);
    expect(published.table2.r).toEqual([...PAPER_AXES.table2R]);
    expect(published.table3.r).toEqual([...PAPER_AXES.table3R]);
    expect(published.table3.le_deg).toEqual([...PAPER_AXES.table3Le]);
  });
});

describe('computeTables() against the paper', () => {
  const t = computeTables();

  it('has the published shape and echoes its axes and f', () => {
    expect(t.table1.rho_deg).toEqual(published.table1.rho_deg);
    expect(t.table2.error).toHaveLength(published.table2.rho_deg.length);
    for (const row of t.table2.error) expect(row).toHaveLength(published.table2.r.length);
    expect(t.table3.max_error).toHaveLength(published.table3.r.length);
    for (const row of t.table3.max_error) expect(row).toHaveLength(published.table3.le_deg.length);
    expect(t.table2.f).toBe(4);
    expect(t.table3.f).toBe(4);
    expect(t.table1).toEqual(table1());
    expect(t.table2).toEqual(table2());
    expect(t.table3).toEqual(table3());
  });

  it('Table 1 matches to half a unit of the printed last digit (4.0038: 4 decimals, the rest 2)', () => {
    published.table1.f.forEach((p, i) => {
      const tol = 0.5 * 10 ** -decimals(p, 2) + 1e-9;
      expect(Math.abs((t.table1.f[i] as number) - p)).toBeLessThanOrEqual(tol);
    });
    expect(decimals(published.table1.f[0] as number, 2)).toBe(4);
  });

  /**
   * Table 2: our values are exact double-precision evaluations of 255(cos^{4r}(ρ/2) − cos^r ρ). Seven of
   * the 81 printed entries (ρ = 10°, r = 15..45, and ρ = 20°, r = 30) are off by up to 0.00097, more than
   * the half unit of rounding (0.0005). Evaluating the same formula in single precision (every
   * operation rounded to float32, as a 1994 C program using float and cosf would) reproduces all 81
   * printed entries to within rounding: at ρ = 10° the two terms nearly cancel, and the float32 rounding
   * of cos (relative 6e-8) is multiplied by the exponent 4r, giving errors of up to 0.001 at r = 45.
   */
  it('Table 2 matches within float32 noise (0.001), and a float32 evaluation reproduces every printed entry', () => {
    const F = Math.fround;
    const d32 = F(DEG);
    const f32 = (rho: number, r: number) => {
      const cosNu = F(Math.cos(F(F(F(rho) / 2) * d32))),
        cosRho = F(Math.cos(F(F(rho) * d32)));
      return F(255 * F(F(Math.pow(cosNu, 4 * r)) - F(Math.pow(cosRho, r))));
    };
    let beyondRounding = 0;
    published.table2.rho_deg.forEach((rho, i) => {
      published.table2.r.forEach((r, j) => {
        const p = published.table2.error[i]?.[j] as number;
        const ours = t.table2.error[i]?.[j] as number;
        expect(Math.abs(ours - p)).toBeLessThanOrEqual(0.001);
        expect(Math.abs(f32(rho, r) - p)).toBeLessThanOrEqual(0.0005 + 1e-9);
        if (Math.abs(ours - p) > 0.0005 + 1e-9) beyondRounding++;
      });
    });
    // The double-precision values differ from the print beyond rounding in a handful of entries only.
    expect(beyondRounding).toBeGreaterThan(0);
    expect(beyondRounding).toBeLessThanOrEqual(8);
  });

  it('Table 3 matches within 0.015; the [L,E] = 90° column is exactly 255/4 and 180° is 255', () => {
    published.table3.r.forEach((_, i) => {
      published.table3.le_deg.forEach((le, j) => {
        const ours = t.table3.max_error[i]?.[j] as number;
        expect(Math.abs(ours - (published.table3.max_error[i]?.[j] as number))).toBeLessThanOrEqual(0.015);
        if (le === 90) expect(ours).toBeCloseTo(255 / 4, 9);
        if (le === 180) expect(ours).toBeCloseTo(255, 9);
      });
    });
  });

  it('computeTables takes other axes and f', () => {
    const c = computeTables({
      table1Rho: [30],
      table2Rho: [25],
      table2R: [7],
      table3R: [15],
      table3Le: [75],
      f: 6,
    });
    expect(c.table1.rho_deg).toEqual([30]);
    const want2 = 255 * (Math.pow(Math.cos(12.5 * DEG), 42) - Math.pow(Math.cos(25 * DEG), 7));
    expect(c.table2.error[0]?.[0]).toBeCloseTo(want2, 10);
    expect(c.table2.f).toBe(6);
    expect(c.table3.max_error[0]?.[0]).toBe(maxPixelError(75, 15, 6).value);
    expect(c.table3.phi_deg[0]?.[0]).toBe(maxPixelError(75, 15, 6).phiDeg);
    expect(c.table3.theta_deg[0]?.[0]).toBe(maxPixelError(75, 15, 6).thetaDeg);
  });
});

/**
 * Why Table 3 wobbles by 0.01. At [L,E] = 90° the exact maximum is 255/4 for every r (on the meridian
 * through H, p = N·H gives Y = 255(p^{2r} − p^{4r}), maximal at p^{2r} = 1/2), yet the paper prints
 * 63.76 for r = 300 and 400. Evaluating Y in single precision (Math.fround after every operation) on a
 * dense grid around the peak shows the mechanism: rounding the bases R·E and N·H to float32 (relative
 * ~6e-8) is amplified by the exponents r and 4r, so the noise in Y grows in proportion to r, and the
 * maximum over many samples picks the largest positive noise. Here the float32 maximum exceeds 255/4 by
 * about 0.0002 at r = 10, 0.003 at r = 200 and 0.005–0.007 at r = 300–400, which is just enough to round
 * to 63.76 from r = 300 on, as printed. (Table 2's float32 reproduction above points the same way.)
 * The other entries off by more than half a unit go both ways (e.g. 120.5658 printed 120.56 at r = 200,
 * 26.850 printed 26.86 at r = 300): a finite search falls short of the true extreme while float noise
 * overshoots it, and without the paper's grid neither can be reproduced exactly; 0.015 covers both.
 */
describe('Table 3: float32 noise explains 63.76 at [L,E] = 90°', () => {
  const F = Math.fround;
  const d32 = F(DEG);

  /** The float32 maximum of Y on a 401×401 grid (0.0005° steps) around the exact peak, minus 255/4. */
  function float32Excess(r: number): number {
    const n = 4 * r;
    const a = F(90 * d32);
    const lx = F(-F(Math.sin(a))),
      lz = F(Math.cos(a));
    const sz = F(lz + 1); // (L + E)_z; (L + E)_x = lx
    const hl = F(Math.sqrt(F(F(lx * lx) + F(sz * sz))));
    const hx = F(lx / hl),
      hz = F(sz / hl);
    const thetaPeak = Math.asin(Math.pow(2, -1 / (2 * r))) / DEG; // p = sin θ, p^{2r} = 1/2
    let best = -Infinity;
    for (let i = -200; i <= 200; i++) {
      const phi = F(F(45 + i * 0.0005) * d32);
      const cp = F(Math.cos(phi)),
        sp = F(Math.sin(phi));
      for (let j = -200; j <= 200; j++) {
        const st = F(Math.sin(F(F(thetaPeak + j * 0.0005) * d32)));
        const nx = F(-F(st * cp)),
          nz = F(st * sp);
        const nl = F(F(nx * lx) + F(nz * lz));
        const re = F(F(F(2 * nz) * nl) - lz); // R·E = L·M = 2(N·E)(N·L) − L·E
        const nh = F(F(nx * hx) + F(nz * hz));
        const y = F(255 * F(F(Math.pow(Math.max(re, 0), r)) - F(Math.pow(Math.max(nh, 0), n))));
        if (y > best) best = y;
      }
    }
    return best - 255 / 4;
  }

  it('the float32 maximum overshoots 255/4 by an amount that grows with r', () => {
    const rs = [10, 100, 200, 300, 400];
    const excess = rs.map(float32Excess);
    for (const r of rs) expect(maxPixelError(90, r).value).toBeCloseTo(255 / 4, 9);
    const [e10, e100, e200, e300, e400] = excess as [number, number, number, number, number];
    // Never below the exact value by more than float noise: the grid reaches the peak.
    for (const e of excess) expect(e).toBeGreaterThan(-1e-4);
    expect(e10).toBeLessThan(0.0005);
    expect(e300).toBeGreaterThan(0.001);
    expect(e400).toBeGreaterThan(0.001);
    expect(e300).toBeGreaterThan(5 * e10);
    expect(e400).toBeGreaterThan(5 * e10);
    expect(e200).toBeGreaterThan(e100);
    // Rounded to the paper's two decimals: 63.75 up to r = 200, 63.76 at r = 400 (as printed).
    expect((255 / 4 + e200).toFixed(2)).toBe('63.75');
    expect((255 / 4 + e400).toFixed(2)).toBe('63.76');
    const printed = (r: number) =>
      published.table3.max_error[published.table3.r.indexOf(r)]?.[published.table3.le_deg.indexOf(90)];
    expect(printed(200)).toBe(63.75);
    expect(printed(400)).toBe(63.76);
  });
});
