import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { run } from '../../src/cli/run.ts';
import { tablesJson } from '../../src/cli/json.ts';
import { computeTables, PAPER_AXES } from '../../src/math/index.ts';

describe('run (the command, in process)', () => {
  it('prints the three tables as Markdown by default, exit 0, nothing on stderr', () => {
    const res = run([]);
    expect(res.code).toBe(0);
    expect(res.stderr).toBe('');
    expect(res.stdout).toContain('Table 1. Required f for ρ given any exponent, coplanar LNE');
    expect(res.stdout).toContain('Table 2. Pixel value errors for r from 5 to 45, coplanar LNE');
    expect(res.stdout).toContain('Table 3. Maximum pixel error over all normals, f = 4');
  });

  it('prints --help on stdout, exit 0, documenting the Infinity choice', () => {
    const res = run(['--help']);
    expect(res.code).toBe(0);
    expect(res.stdout).toMatch(/^Usage: /);
    expect(res.stdout).toContain('"Infinity"');
    for (const flag of ['--json', '--rho', '--r', '--le', '--f']) expect(res.stdout).toContain(flag);
  });

  it('--help names the published tables by a path a clone has, and says lists are sorted', () => {
    const help = run(['--help']).stdout;
    const named = /[\w./-]*published-tables\.json/.exec(help)?.[0];
    expect(named).toBe('src/data/published-tables.json');
    expect(existsSync(fileURLToPath(new URL(`../../${named}`, import.meta.url)))).toBe(true);
    expect(help).toMatch(/ascending order/);
  });

  it("an unsorted --r gets its columns sorted, so the title's range matches them", () => {
    const res = run(['--r', '5,10,0.5', '--rho', '10']);
    expect(res.code).toBe(0);
    expect(res.stdout).toContain('Table 2. Pixel value errors for r from 0.5 to 10, coplanar LNE');
    const header = res.stdout.split('\n').find((l) => l.startsWith('| ρ (deg.) \\ r'));
    expect(
      header
        ?.split('|')
        .map((c) => c.trim())
        .filter(Boolean)
        .slice(1),
    ).toEqual(['0.5', '5', '10']);
    const t = JSON.parse(run(['--json', '--r', '5,10,0.5']).stdout) as ReturnType<typeof computeTables>;
    expect(t.table2.r).toEqual([0.5, 5, 10]);
    expect(t.table3.r).toEqual([0.5, 5, 10]);
  });

  it("refuses --r ' 5' with exit 2, like any other malformed number", () => {
    for (const argv of [
      ['--r', ' 5'],
      ['--r', 'x5'],
    ]) {
      const res = run(argv);
      expect(res.code).toBe(2);
      expect(res.stdout).toBe('');
      expect(res.stderr).toMatch(/^tables: --r: ".*" is not a number/);
    }
  });

  it('uses the paper axes by default and applies --rho to Tables 1 and 2, --r to Tables 2 and 3', () => {
    const def = JSON.parse(run(['--json']).stdout) as ReturnType<typeof computeTables>;
    expect(def.table1.rho_deg).toEqual(PAPER_AXES.table1Rho);
    expect(def.table2.rho_deg).toEqual(PAPER_AXES.table2Rho);
    expect(def.table3.le_deg).toEqual(PAPER_AXES.table3Le);
    const t = JSON.parse(
      run(['--json', '--rho', '10,20', '--r=5', '--le', '0,90', '--f', '2']).stdout,
    ) as ReturnType<typeof computeTables>;
    expect(t.table1.rho_deg).toEqual([10, 20]);
    expect(t.table2.rho_deg).toEqual([10, 20]);
    expect(t.table2.r).toEqual([5]);
    expect(t.table3.r).toEqual([5]);
    expect(t.table3.le_deg).toEqual([0, 90]);
    expect(t.table2.f).toBe(2);
    expect(t.table3.f).toBe(2);
    expect(t.table2.error).toEqual(computeTables({ table2Rho: [10, 20], table2R: [5], f: 2 }).table2.error);
  });

  it('writes Table 1 f = Infinity (ρ ≥ 90) as ∞ in Markdown and as "Infinity" in JSON, never null', () => {
    const md = run(['--rho', '60,90,120']);
    expect(md.code).toBe(0);
    expect(md.stdout).toMatch(/\| Required f +\| +4\.8188 \| +∞ \| +∞ \|/);
    const res = run(['--json', '--rho', '60,90,120']);
    expect(res.code).toBe(0);
    expect(res.stdout).not.toContain('null');
    const t = JSON.parse(res.stdout) as { table1: { f: unknown[] }; table2: { error: number[][] } };
    expect(t.table1.f.slice(1)).toEqual(['Infinity', 'Infinity']);
    expect(typeof t.table1.f[0]).toBe('number');
    expect(t.table2.error.flat().every(Number.isFinite)).toBe(true);
  });

  it('prints JSON that round-trips to the computed tables (rows kept on one line)', () => {
    const text = tablesJson(computeTables());
    expect(JSON.parse(text)).toEqual(computeTables());
    expect(text).toContain('"rho_deg": [5, 20, 40, 60, 80, 85, 87, 89, 89.5, 89.9]');
  });

  it('turns a bad argument into one stderr line and exit 2, with no table', () => {
    const res = run(['--r', 'abc']);
    expect(res).toEqual({ code: 2, stdout: '', stderr: 'tables: --r: "abc" is not a number\n' });
  });

  it.each([
    [['--rho', '180']],
    [['--le', '200']],
    [['--r', '-1']],
    [['--f', 'NaN']],
    [['--bogus']],
    [['--r']],
    [['--le=']],
  ])('%j → exit 2, one line', (argv) => {
    const res = run(argv);
    expect(res.code).toBe(2);
    expect(res.stdout).toBe('');
    expect(res.stderr).toMatch(/^tables: [^\n]+\n$/);
  });

  it("turns the math module's RangeError into one stderr line and exit 2, not a stack trace", () => {
    const res = run(['--rho', '10'], () => {
      throw new RangeError('rho must be in [0, 180],\n got 200');
    });
    expect(res).toEqual({ code: 2, stdout: '', stderr: 'tables: rho must be in [0, 180], got 200\n' });
  });

  it('lets any other error through (a bug, with its stack)', () => {
    expect(() =>
      run([], () => {
        throw new TypeError('boom');
      }),
    ).toThrow(TypeError);
  });

  it('refuses to print a table holding NaN or a value beyond ±255 (exit 1, one line)', () => {
    const withNaN = () => {
      const t = computeTables();
      (t.table3.max_error[1] as number[])[2] = NaN;
      return t;
    };
    expect(run([], withNaN)).toEqual({
      code: 1,
      stdout: '',
      stderr: 'tables: Table 3 gives NaN at r = 20, le = 60 (not a pixel error)\n',
    });
    const tooBig = () => {
      const t = computeTables();
      (t.table2.error[0] as number[])[0] = 300;
      return t;
    };
    expect(run(['--json'], tooBig).stderr).toBe(
      'tables: Table 2 gives 300 at rho = 10, r = 5 (not a pixel error)\n',
    );
  });

  it('gives finite tables at the edges of the accepted ranges (never NaN)', () => {
    for (const argv of [
      ['--r', '0,1e6', '--f', '1000'],
      ['--r', '0', '--f', '0'],
      ['--rho', '0,179.999', '--le', '0,180'],
    ]) {
      const res = run(['--json', ...argv]);
      expect(res.code, argv.join(' ')).toBe(0);
      expect(res.stdout).not.toMatch(/NaN|null/);
    }
  });
});
