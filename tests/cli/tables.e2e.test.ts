/**
 * End to end: spawns the real command (node --import tsx src/cli/tables.ts) and checks its exit code,
 * its stdout, and its JSON against the paper's published tables.
 */
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const repoRoot = fileURLToPath(new URL('../../', import.meta.url));
/** The repository's copy of shared/paper/published-tables.json (compare.test.ts checks it is identical). */
const publishedPath = resolve(repoRoot, 'src/data/published-tables.json');

interface Published {
  table1: { rho_deg: number[]; f: number[] };
  table2: { r: number[]; rho_deg: number[]; error: number[][] };
  table3: { r: number[]; le_deg: number[]; max_error: number[][] };
}

interface Printed {
  table1: { rho_deg: number[]; f: (number | string)[] };
  table2: { r: number[]; rho_deg: number[]; error: number[][] };
  table3: {
    r: number[];
    le_deg: number[];
    max_error: number[][];
    phi_deg: number[][];
    theta_deg: number[][];
  };
}

function tables(...args: string[]) {
  const res = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/tables.ts', ...args], {
    cwd: repoRoot,
    encoding: 'utf8',
    timeout: 60_000,
  });
  if (res.error) throw res.error;
  return res;
}

/** Half a unit of the last digit the paper printed (at least 2 decimals, as the paper prints them). */
function halfUnit(v: number): number {
  const decimals = Math.max(2, String(v).split('.')[1]?.length ?? 0);
  return 0.5 * 10 ** -decimals;
}

/**
 * Table 2 entries where the paper's last digit is one unit off the exact eq. 6 value (|Δ| in
 * (0.0005, 0.001]): its ρ = 10° row for r ≥ 15 is high by 0.0006–0.001 (e.g. r = 45: 0.3380 printed
 * 0.339), and ρ = 20°, r = 30 (1.16155) is printed 1.161. These are held to 0.001, all others to 0.0005.
 */
const TABLE2_PAPER_OFF_BY_ONE = new Set(['10,15', '10,20', '10,30', '10,35', '10,40', '10,45', '20,30']);

describe('npm run tables (spawned)', { timeout: 60_000 }, () => {
  it('prints Tables 1-3 as Markdown and exits 0', () => {
    const res = tables();
    expect(res.status).toBe(0);
    expect(res.stderr).toBe('');
    for (const caption of [
      'Table 1. Required f for ρ',
      'Table 2. Pixel value errors',
      'Table 3. Maximum pixel',
    ]) {
      expect(res.stdout).toContain(caption);
    }
    expect(res.stdout).toContain('| Required f  | 4.0038 |');
    expect(res.stdout).not.toMatch(/NaN|undefined/);
  });

  it('--json parses and matches published-tables.json', () => {
    const res = tables('--json');
    expect(res.status).toBe(0);
    const got = JSON.parse(res.stdout) as Printed;
    const pub = JSON.parse(readFileSync(publishedPath, 'utf8')) as Published;

    expect(got.table1.rho_deg).toEqual(pub.table1.rho_deg);
    pub.table1.f.forEach((f, i) => {
      const v = got.table1.f[i];
      expect(typeof v).toBe('number');
      expect(Math.abs((v as number) - f), `Table 1, rho = ${pub.table1.rho_deg[i]}`).toBeLessThanOrEqual(
        halfUnit(f),
      );
    });

    expect(got.table2.rho_deg).toEqual(pub.table2.rho_deg);
    expect(got.table2.r).toEqual(pub.table2.r);
    expect(got.table2.error).toHaveLength(pub.table2.rho_deg.length);
    pub.table2.error.forEach((row, i) => {
      expect(got.table2.error[i]).toHaveLength(pub.table2.r.length);
      row.forEach((e, j) => {
        const key = `${pub.table2.rho_deg[i]},${pub.table2.r[j]}`;
        const tol = TABLE2_PAPER_OFF_BY_ONE.has(key) ? 0.001 : 0.0005;
        expect(
          Math.abs((got.table2.error[i]?.[j] as number) - e),
          `Table 2, rho,r = ${key}`,
        ).toBeLessThanOrEqual(tol);
      });
    });

    expect(got.table3.r).toEqual(pub.table3.r);
    expect(got.table3.le_deg).toEqual(pub.table3.le_deg);
    pub.table3.max_error.forEach((row, i) => {
      row.forEach((e, j) => {
        const key = `r = ${pub.table3.r[i]}, le = ${pub.table3.le_deg[j]}`;
        expect(Math.abs((got.table3.max_error[i]?.[j] as number) - e), `Table 3, ${key}`).toBeLessThanOrEqual(
          0.015,
        );
        for (const a of [got.table3.phi_deg[i]?.[j], got.table3.theta_deg[i]?.[j]]) {
          expect(a).toBeGreaterThanOrEqual(0);
          expect(a).toBeLessThanOrEqual(180);
        }
      });
    });
  });

  it('accepts --r=5,10 and --r 5,10 alike', () => {
    const a = tables('--json', '--r=5,10');
    const b = tables('--json', '--r', '5,10');
    expect(a.status).toBe(0);
    expect(a.stdout).toBe(b.stdout);
    expect((JSON.parse(a.stdout) as Printed).table3.r).toEqual([5, 10]);
  });

  it('writes Table 1 f for rho >= 90 as "Infinity" in JSON', () => {
    const res = tables('--json', '--rho', '89,90');
    expect(res.status).toBe(0);
    expect((JSON.parse(res.stdout) as Printed).table1.f[1]).toBe('Infinity');
  });

  it.each([
    [['--r', 'abc'], 'tables: --r: "abc" is not a number'],
    [['--rho', '180'], 'tables: --rho: "180" is out of range [0, 180)'],
    [['--f'], 'tables: --f: missing value'],
    [['--nope'], 'tables: unknown argument "--nope" (see --help)'],
  ])('a bad argument %j exits 2 with one stderr line', (argv, line) => {
    const res = tables(...argv);
    expect(res.status).toBe(2);
    expect(res.stdout).toBe('');
    expect(res.stderr).toBe(`${line}\n`);
  });
});
