import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { table1, table2, table3 } from '../../src/math/index.ts';
import { table1Comparison, table2Comparison, table3Comparison, toCsv } from '../../src/tables/compare.ts';

const ROOT = resolve(import.meta.dirname, '../..');
const COPY = resolve(ROOT, 'src/data/published-tables.json');
const SHARED = resolve(ROOT, '../shared/paper/published-tables.json');
const published = JSON.parse(readFileSync(COPY, 'utf8')) as {
  table1: { f: number[] };
  table2: { error: number[][] };
  table3: { max_error: number[][] };
};

describe('the copy of the published tables', () => {
  it.runIf(existsSync(SHARED))('is byte-identical to ../shared/paper/published-tables.json', () => {
    expect(readFileSync(COPY).equals(readFileSync(SHARED))).toBe(true);
  });
});

describe('table comparisons', () => {
  it('Table 1: ours from requiredF, the paper’s printed f, and the difference', () => {
    const t = table1Comparison(),
      ref = table1();
    expect(t.rows.map((r) => r.value)).toEqual(ref.rho_deg);
    t.rows.forEach((row, i) => {
      const c = row.cells[0];
      expect(c?.ours).toBe(ref.f[i]);
      expect(c?.paper).toBe(published.table1.f[i]);
      expect(c?.diff).toBe((ref.f[i] as number) - (published.table1.f[i] as number));
    });
    expect(t.rows.every((r) => r.cells[0]?.agrees)).toBe(true);
  });

  it('Table 2: eq. 6 for the given f beside the paper’s f = 4 values', () => {
    const t = table2Comparison(4),
      ref = table2();
    t.rows.forEach((row, i) =>
      row.cells.forEach((c, j) => {
        expect(c.ours).toBe(ref.error[i]?.[j]);
        expect(c.paper).toBe(published.table2.error[i]?.[j]);
        expect(Math.abs(c.diff as number)).toBeLessThan(0.0015);
      }),
    );
    expect(table2Comparison(5).rows[0]?.cells[0]?.ours).toBe(table2(undefined, undefined, 5).error[0]?.[0]);
  });

  it('Table 3: maxPixelError for any f, where each extreme lies, beside the paper', () => {
    const t = table3Comparison(4.5),
      ref = table3(undefined, undefined, 4.5);
    expect(t.f).toBe(4.5);
    t.rows.forEach((row, i) =>
      row.cells.forEach((c, j) => {
        expect(c.ours).toBe(ref.max_error[i]?.[j]);
        expect(c.at).toEqual({ phiDeg: ref.phi_deg[i]?.[j], thetaDeg: ref.theta_deg[i]?.[j] });
        expect(c.paper).toBe(published.table3.max_error[i]?.[j]);
      }),
    );
    const paper = table3Comparison(4);
    expect(paper.rows.flatMap((r) => r.cells).every((c) => Math.abs(c.diff as number) < 0.015)).toBe(true);
  });
});

describe('toCsv', () => {
  it('writes one line per cell with full-precision numbers', () => {
    const t = table3Comparison();
    const lines = toCsv(t).trimEnd().split('\n');
    expect(lines[0]).toBe('r,le_deg,f,ours,paper,difference,phi_deg,theta_deg');
    expect(lines).toHaveLength(1 + 9 * 7);
    const [r, le, f, ours, paper, diff, phi, theta] = (lines[4] as string).split(',').map(Number);
    const c = t.rows[0]?.cells[3];
    expect([r, le, f]).toEqual([10, 90, 4]);
    expect([ours, paper, diff, phi, theta]).toEqual([
      c?.ours,
      c?.paper,
      c?.diff,
      c?.at?.phiDeg,
      c?.at?.thetaDeg,
    ]);
    expect(toCsv(table1Comparison()).split('\n')[0]).toBe('rho_deg,ours,paper,difference');
    expect(toCsv(table2Comparison()).split('\n')[0]).toBe('rho_deg,r,f,ours,paper,difference');
  });
});
