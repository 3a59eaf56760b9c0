import { describe, expect, it } from 'vitest';
import {
  formatNumber,
  markdownTable,
  table1Markdown,
  table2Markdown,
  table3Markdown,
  tablesMarkdown,
} from '../../src/cli/markdown.ts';
import { computeTables, table1, table2, table3 } from '../../src/math/index.ts';

/** The rows of the first Markdown table in `text`, as trimmed cells (the rule row included). */
function tableRows(text: string, which = 0): string[][] {
  const blocks = text.split('\n\n').filter((b) => b.startsWith('|'));
  const block = blocks[which];
  if (block === undefined) throw new Error(`no Markdown table #${which}`);
  return block.split('\n').map((line) =>
    line
      .slice(1, -1)
      .split('|')
      .map((c) => c.trim()),
  );
}

const decimals = (s: string) => s.split('.')[1]?.length ?? 0;

describe('formatNumber', () => {
  it('rounds to the given decimals', () => {
    expect(formatNumber(4.003816, 4)).toBe('4.0038');
    expect(formatNumber(63.750000001, 2)).toBe('63.75');
  });
  it('prints Infinity as ∞', () => {
    expect(formatNumber(Infinity, 4)).toBe('∞');
  });
  it('drops the sign of values that round to zero', () => {
    expect(formatNumber(-0.0001, 3)).toBe('0.000');
    expect(formatNumber(-0, 2)).toBe('0.00');
    expect(formatNumber(-0.0051, 2)).toBe('-0.01');
  });
});

describe('markdownTable', () => {
  it('pads cells so every line has the same width, with a rule row', () => {
    const t = markdownTable(
      ['a', 'bb'],
      [
        ['xyz', '1'],
        ['q', '22222'],
      ],
    );
    const lines = t.split('\n');
    expect(lines).toHaveLength(4);
    expect(new Set(lines.map((l) => l.length)).size).toBe(1);
    expect(lines[1]).toMatch(/^\| :-+ \| -+: \|$/);
    expect(lines[2]).toBe('| xyz |     1 |');
  });
});

describe('Table 1', () => {
  const t = table1();
  const text = table1Markdown(t);

  it('has the paper caption', () => {
    expect(text.split('\n')[0]).toBe('Table 1. Required f for ρ given any exponent, coplanar LNE');
  });

  it('is two rows: ρ (degrees) | values, then Required f | values, 4 decimals', () => {
    const rows = tableRows(text);
    expect(rows).toHaveLength(3); // header, rule, one body row
    expect(rows[0]).toEqual(['ρ (degrees)', ...t.rho_deg.map(String)]);
    expect(rows[2]?.[0]).toBe('Required f');
    expect(rows[2]).toHaveLength(t.rho_deg.length + 1);
    expect(rows[2]?.[1]).toBe('4.0038');
    for (const cell of rows[2]?.slice(1) ?? []) expect(decimals(cell)).toBe(4);
  });

  it('prints ∞ for ρ ≥ 90', () => {
    // f(45°) = log cos 45° / log cos 22.5° = 4.3774
    const rows = tableRows(table1Markdown(table1([45, 90, 135])));
    expect(rows[2]?.slice(1)).toEqual(['4.3774', '∞', '∞']);
  });
});

describe('Table 2', () => {
  const t = table2();
  const text = table2Markdown(t);

  it('has the paper caption', () => {
    expect(text.split('\n')[0]).toBe('Table 2. Pixel value errors for r from 5 to 45, coplanar LNE');
  });

  it('has ρ rows and r columns, 3 decimals', () => {
    const rows = tableRows(text);
    expect(rows).toHaveLength(2 + t.rho_deg.length);
    expect(rows[0]).toEqual(['ρ (deg.) \\ r', ...t.r.map(String)]);
    expect(rows.slice(2).map((r) => r[0])).toEqual(t.rho_deg.map(String));
    for (const row of rows.slice(2)) {
      expect(row).toHaveLength(t.r.length + 1);
      for (const cell of row.slice(1)) expect(cell).toMatch(/^-?\d+\.\d{3}$/);
    }
    expect(rows[3]?.[2]).toBe('1.330'); // ρ = 20, r = 10, as printed in the paper
  });

  it('names a custom r range and f in the caption', () => {
    const caption = table2Markdown(table2([10], [3, 7], 2)).split('\n')[0];
    expect(caption).toBe('Table 2. Pixel value errors for r from 3 to 7, coplanar LNE, f = 2');
    expect(table2Markdown(table2([10], [3])).split('\n')[0]).toContain('for r = 3,');
  });
});

describe('Table 3', () => {
  const t = table3();
  const text = table3Markdown(t);

  it('has a caption and r rows by [L,E] columns, 2 decimals', () => {
    expect(text.split('\n')[0]).toMatch(/^Table 3\. Maximum pixel error over all normals, f = 4/);
    const rows = tableRows(text);
    expect(rows).toHaveLength(2 + t.r.length);
    expect(rows[0]).toEqual(['r \\ [L,E] (deg.)', ...t.le_deg.map(String)]);
    expect(rows.slice(2).map((r) => r[0])).toEqual(t.r.map(String));
    for (const row of rows.slice(2)) {
      expect(row).toHaveLength(t.le_deg.length + 1);
      for (const cell of row.slice(1)) expect(cell).toMatch(/^-?\d+\.\d{2}$/);
    }
    expect(rows[2]?.slice(1)).toEqual(['-3.63', '4.73', '25.56', '63.75', '122.24', '198.52', '255.00']);
  });

  it('then gives where each extreme lies, (φ, θ) in degrees, same rows and columns', () => {
    expect(text).toContain('Table 3, where each extreme lies: (φ, θ) in degrees');
    const rows = tableRows(text, 1);
    expect(rows).toHaveLength(2 + t.r.length);
    for (const row of rows.slice(2)) {
      expect(row).toHaveLength(t.le_deg.length + 1);
      for (const cell of row.slice(1)) expect(cell).toMatch(/^\(\d+\.\d°, \d+\.\d°\)$/);
    }
    expect(rows[2]?.[4]).toBe('(45.0°, 75.0°)'); // r = 10, [L,E] = 90°
  });
});

describe('tablesMarkdown', () => {
  it('prints the three tables in order, ending with a newline', () => {
    const text = tablesMarkdown(computeTables());
    const captions = text.split('\n').filter((l) => /^Table \d\. /.test(l));
    expect(captions.map((c) => c.slice(0, 8))).toEqual(['Table 1.', 'Table 2.', 'Table 3.']);
    expect(text.endsWith('|\n')).toBe(true);
    expect(text).not.toMatch(/NaN|undefined/);
  });
});
