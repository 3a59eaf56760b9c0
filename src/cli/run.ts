/**
 * The tables command as a pure function: argv in, exit code and the text of stdout and stderr out.
 * src/cli/tables.ts does the I/O. Exit codes: 0 success, 2 a bad argument, 1 a result that is not a
 * number (a bug in the math, never printed as a table).
 */
import { computeTables, type TableAxes, type Tables } from '../math/index.ts';
import { HELP, parseArgs, type CliOptions } from './args.ts';
import { tablesJson } from './json.ts';
import { tablesMarkdown } from './markdown.ts';

/** What the command writes and returns. */
export interface RunResult {
  code: 0 | 1 | 2;
  stdout: string;
  stderr: string;
}

/** The math module's axes for the options: --rho feeds Tables 1 and 2, --r Tables 2 and 3. */
function axesOf(o: CliOptions): TableAxes {
  const axes: TableAxes = {};
  if (o.rho) axes.table1Rho = axes.table2Rho = o.rho;
  if (o.r) axes.table2R = axes.table3R = o.r;
  if (o.le) axes.table3Le = o.le;
  if (o.f !== undefined) axes.f = o.f;
  return axes;
}

/** The first value that no pixel error can be (non-finite or beyond ±255), described in one line. */
function badValue(t: Tables): string | undefined {
  const bad = (v: number) => !Number.isFinite(v) || Math.abs(v) > 255 + 1e-9;
  for (const [i, row] of t.table2.error.entries()) {
    const j = row.findIndex(bad);
    if (j >= 0) return `Table 2 gives ${row[j]} at rho = ${t.table2.rho_deg[i]}, r = ${t.table2.r[j]}`;
  }
  for (const [i, row] of t.table3.max_error.entries()) {
    const j = row.findIndex(bad);
    if (j >= 0) return `Table 3 gives ${row[j]} at r = ${t.table3.r[i]}, le = ${t.table3.le_deg[j]}`;
  }
  const k = t.table1.f.findIndex((f) => Number.isNaN(f));
  if (k >= 0) return `Table 1 gives NaN at rho = ${t.table1.rho_deg[k]}`;
  return undefined;
}

/** Runs the command for the arguments after the script name (`compute` is replaceable for tests). */
export function run(
  argv: readonly string[],
  compute: (axes: TableAxes) => Tables = computeTables,
): RunResult {
  const parsed = parseArgs(argv);
  if (!parsed.ok) return { code: 2, stdout: '', stderr: `tables: ${parsed.error}\n` };
  const o = parsed.options;
  if (o.help) return { code: 0, stdout: `${HELP}\n`, stderr: '' };
  let tables: Tables;
  try {
    tables = compute(axesOf(o));
  } catch (e) {
    // The math module's own checks (RangeError) become one line, like a bad argument.
    if (e instanceof RangeError) return { code: 2, stdout: '', stderr: `tables: ${oneLine(e.message)}\n` };
    throw e;
  }
  const bad = badValue(tables);
  if (bad !== undefined) return { code: 1, stdout: '', stderr: `tables: ${bad} (not a pixel error)\n` };
  return { code: 0, stdout: o.json ? tablesJson(tables) : tablesMarkdown(tables), stderr: '' };
}

/** `s` on one line. */
function oneLine(s: string): string {
  return s.replace(/\s*\n\s*/g, ' ');
}
