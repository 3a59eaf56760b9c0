/**
 * Tables 1–3 as Markdown, laid out as in the paper: Table 1 as two rows (ρ and the required f),
 * Table 2 with ρ rows and r columns, Table 3 with r rows and [L,E] columns, followed by where each of
 * Table 3's extremes lies. Pure: Tables in, text out.
 */
import type { Tables } from '../math/index.ts';

/** Decimals printed: Table 1's f, Table 2's error, Table 3's maximum and its angles. */
const DECIMALS = { table1: 4, table2: 3, table3: 2, angle: 1 } as const;

/** `v` to `decimals` places; Infinity is "∞", and a value that rounds to zero is printed unsigned. */
export function formatNumber(v: number, decimals: number): string {
  if (v === Infinity) return '∞';
  if (v === -Infinity) return '-∞';
  const s = v.toFixed(decimals);
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s;
}

/** An axis value as given (5, 89.9, 0.25): the inputs are the user's, so they are not rounded. */
function formatAxis(v: number): string {
  return String(v);
}

/** Characters, not UTF-16 units, so that columns line up in a terminal. */
function width(s: string): number {
  return [...s].length;
}

/** A Markdown table with a first column of labels left-aligned and the others right-aligned, padded. */
export function markdownTable(header: readonly string[], rows: readonly (readonly string[])[]): string {
  const widths = header.map((h, c) => Math.max(3, width(h), ...rows.map((row) => width(row[c] ?? ''))));
  const pad = (s: string, c: number) => {
    const fill = ' '.repeat((widths[c] as number) - width(s));
    return c === 0 ? s + fill : fill + s;
  };
  const line = (cells: readonly string[]) =>
    `| ${header.map((_, c) => pad(cells[c] ?? '', c)).join(' | ')} |`;
  const rule = `|${widths.map((w, c) => (c === 0 ? ` :${'-'.repeat(w - 1)} ` : ` ${'-'.repeat(w - 1)}: `)).join('|')}|`;
  return [line(header), rule, ...rows.map(line)].join('\n');
}

/** ", f = x" unless f is the paper's 4. */
function fNote(f: number): string {
  return f === 4 ? '' : `, f = ${formatAxis(f)}`;
}

/** "r from 5 to 45", or "r = 5" for a single value. */
function rangeOf(name: string, values: readonly number[]): string {
  if (values.length === 1) return `${name} = ${formatAxis(values[0] as number)}`;
  const lo = Math.min(...values),
    hi = Math.max(...values);
  return `${name} from ${formatAxis(lo)} to ${formatAxis(hi)}`;
}

/** Table 1 as two rows: ρ (degrees) | values, and Required f | values. */
export function table1Markdown(t: Tables['table1']): string {
  const table = markdownTable(
    ['ρ (degrees)', ...t.rho_deg.map(formatAxis)],
    [['Required f', ...t.f.map((f) => formatNumber(f, DECIMALS.table1))]],
  );
  return [
    'Table 1. Required f for ρ given any exponent, coplanar LNE',
    '',
    table,
    '',
    'Given ρ = 2ν, f makes cos^r ρ = cos^(fr) ν true for any r; ∞ for ρ ≥ 90° (cos ρ ≤ 0: no finite f).',
  ].join('\n');
}

/** Table 2: ρ rows, r columns, eq. 6's pixel error to 3 decimals. */
export function table2Markdown(t: Tables['table2']): string {
  const table = markdownTable(
    ['ρ (deg.) \\ r', ...t.r.map(formatAxis)],
    t.rho_deg.map((rho, i) => [
      formatAxis(rho),
      ...(t.error[i] ?? []).map((v) => formatNumber(v, DECIMALS.table2)),
    ]),
  );
  const n = t.f === 4 ? '4r' : `${formatAxis(t.f)}r`;
  return [
    `Table 2. Pixel value errors for ${rangeOf('r', t.r)}, coplanar LNE${fNote(t.f)}`,
    '',
    table,
    '',
    `Table value = 255(cos^(${n}) ν − cos^r ρ), ρ = 2ν, pixel values from 0 to 255.`,
  ].join('\n');
}

/** Table 3: r rows, [L,E] columns, the signed maximum error to 2 decimals, then where each one lies. */
export function table3Markdown(t: Tables['table3']): string {
  const header = ['r \\ [L,E] (deg.)', ...t.le_deg.map(formatAxis)];
  const values = markdownTable(
    header,
    t.r.map((r, i) => [
      formatAxis(r),
      ...(t.max_error[i] ?? []).map((v) => formatNumber(v, DECIMALS.table3)),
    ]),
  );
  const angle = (v: number) => `${formatNumber(v, DECIMALS.angle)}°`;
  const where = markdownTable(
    header,
    t.r.map((r, i) => [
      formatAxis(r),
      ...(t.phi_deg[i] ?? []).map((phi, j) => `(${angle(phi)}, ${angle(t.theta_deg[i]?.[j] ?? NaN)})`),
    ]),
  );
  const n = t.f === 4 ? '4r' : `${formatAxis(t.f)}r`;
  return [
    `Table 3. Maximum pixel error over all normals, f = ${formatAxis(t.f)}; columns: [L,E], the angle between L and E (degrees)`,
    '',
    values,
    '',
    `Table value = the signed extreme of largest magnitude of Y = 255((R·E)^r − (N·H)^(${n})), no N·L cut-off.`,
    '',
    'Table 3, where each extreme lies: (φ, θ) in degrees, N = [−sin θ cos φ, cos θ, sin θ sin φ]',
    '',
    where,
  ].join('\n');
}

/** All three tables, separated by blank lines, ending with a newline. */
export function tablesMarkdown(t: Tables): string {
  return `${[table1Markdown(t.table1), table2Markdown(t.table2), table3Markdown(t.table3)].join('\n\n')}\n`;
}
