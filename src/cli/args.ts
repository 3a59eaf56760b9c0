/**
 * The tables command's arguments: argv in, options or a one-line error out. Pure: no I/O, no exit.
 * Each value is checked here (number syntax, range), so the math module never sees a bad one.
 */

/** The parsed command line. A list or f left out means "the paper's" (PAPER_AXES, f = 4). */
export interface CliOptions {
  json: boolean;
  help: boolean;
  /** Rows of Tables 1 and 2. */
  rho?: number[];
  /** r of Tables 2 and 3. */
  r?: number[];
  /** Columns of Table 3. */
  le?: number[];
  /** The factor of Tables 2 and 3. */
  f?: number;
}

/** Options, or an error of one line that names the argument and the bad value. */
export type ParseResult = { ok: true; options: CliOptions } | { ok: false; error: string };

/** Largest r accepted: far beyond any shininess, and below where double precision spoils Table 3. */
export const MAX_R = 1e6;
/** Largest f accepted, so that f·r ≤ 1e9 stays well inside double precision too. */
export const MAX_F = 1000;

/** The accepted range of one kind of value: [min, max], or [min, max) when `maxOpen`. */
interface Range {
  min: number;
  max: number;
  maxOpen?: boolean;
}

const LISTS = {
  '--rho': { key: 'rho', range: { min: 0, max: 180, maxOpen: true } },
  '--r': { key: 'r', range: { min: 0, max: MAX_R } },
  '--le': { key: 'le', range: { min: 0, max: 180 } },
} as const satisfies Record<string, { key: 'rho' | 'r' | 'le'; range: Range }>;

const F_ARG_RANGE: Range = { min: 0, max: MAX_F };

/** The tables command's --help text. */
export const HELP = `Usage: npm run -s tables -- [--json] [--rho a,b,...] [--r a,b,...] [--le a,b,...] [--f x]
       (or: npx tsx src/cli/tables.ts [options])

Prints Fisher & Woo's Tables 1-3 ("R.E versus N.H Specular Highlights", Graphics Gems IV),
computed by src/math, as Markdown laid out as in the paper, or as JSON.

Options (a list is comma-separated numbers, printed in ascending order whatever order they are
given in; "--r 5,10" and "--r=5,10" both work; a number is plain decimal, such as 5, 0.5, .5, 1e2,
with no spaces around it, the same rule for every list and for --f):
  --rho a,b,...  rows of Tables 1 and 2, rho in degrees, 0 <= rho < 180
                 (default 5,20,40,60,80,85,87,89,89.5,89.9 for Table 1 and
                  10,20,30,40,50,60,70,80,85 for Table 2)
  --r a,b,...    shininess exponents r of Tables 2 and 3, 0 <= r <= ${MAX_R} (beyond, double
                 precision spoils Table 3's maxima)
                 (default 5,10,...,45 for Table 2 and 10,20,40,60,80,100,200,300,400 for Table 3)
  --le a,b,...   columns of Table 3, the angle [L,E] in degrees, 0 <= le <= 180
                 (default 0,30,60,90,120,150,180)
  --f x          the factor f of Tables 2 and 3 (N.H exponent = f*r), 0 <= f <= ${MAX_F} (default 4)
  --json         print one JSON object shaped like src/data/published-tables.json:
                 {table1: {rho_deg, f}, table2: {r, rho_deg, error, f},
                  table3: {r, le_deg, max_error, phi_deg, theta_deg, f}},
                 error[i][j] for rho_deg[i], r[j]; max_error[i][j] for r[i], le_deg[j]
  -h, --help     print this help

For rho >= 90 no finite f makes cos^r(rho) = cos^(f r)(rho/2) (cos rho <= 0), so Table 1's f is
infinite: printed as "∞" in Markdown and as the string "Infinity" in JSON (JSON has no infinity).

Exit status: 0 on success, 2 on a bad argument (one line on stderr naming it and its value),
1 if a computed value is not a pixel error (NaN or beyond ±255: a bug, never printed as a table).
Use "npm run -s" (or npx tsx) to keep npm's banner out of the JSON.`;

/**
 * Plain decimal syntax, the whole text: no hex, no "Infinity" or "NaN", no empty string and no
 * surrounding whitespace (Number() accepts all of those).
 */
const NUMBER = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;

/** `text` as a number in `range`, or an error naming `flag` and the text. */
function parseNumber(flag: string, text: string, range: Range): number | string {
  if (!NUMBER.test(text)) {
    const hint = text.trim() !== text && NUMBER.test(text.trim()) ? ' (no spaces around a number)' : '';
    return `${flag}: ${JSON.stringify(text)} is not a number${hint}`;
  }
  const v = Number(text) + 0; // + 0 turns −0 into 0
  if (!Number.isFinite(v)) return `${flag}: ${JSON.stringify(text)} is not a finite number`;
  if (v < range.min || (range.maxOpen ? v >= range.max : v > range.max)) {
    const bounds = `[${range.min}, ${range.max}${range.maxOpen ? ')' : ']'}`;
    return `${flag}: ${JSON.stringify(text)} is out of range ${bounds}`;
  }
  return v;
}

/** A comma-separated list of numbers in `range`, sorted ascending, or an error. */
function parseList(flag: string, text: string, range: Range): number[] | string {
  if (text.trim() === '') return `${flag}: ${JSON.stringify(text)} is an empty list`;
  const items = text.split(',');
  if (items.some((s) => s.trim() === '')) return `${flag}: ${JSON.stringify(text)} has an empty item`;
  const values: number[] = [];
  for (const item of items) {
    const v = parseNumber(flag, item, range);
    if (typeof v === 'string') return v;
    values.push(v);
  }
  return values.sort((a, b) => a - b);
}

/** Parses the arguments after the script name. -h/--help anywhere wins over everything else. */
export function parseArgs(argv: readonly string[]): ParseResult {
  const options: CliOptions = { json: false, help: false };
  if (argv.includes('--help') || argv.includes('-h'))
    return { ok: true, options: { ...options, help: true } };
  const seen = new Set<string>();
  for (let k = 0; k < argv.length; k++) {
    const arg = argv[k] as string;
    const eq = arg.startsWith('--') ? arg.indexOf('=') : -1;
    const flag = eq >= 0 ? arg.slice(0, eq) : arg;
    const inline = eq >= 0 ? arg.slice(eq + 1) : undefined;
    if (flag === '--json') {
      if (inline !== undefined)
        return { ok: false, error: `--json: takes no value, got ${JSON.stringify(inline)}` };
      if (seen.has(flag)) return { ok: false, error: `--json: given more than once` };
      seen.add(flag);
      options.json = true;
      continue;
    }
    if (!(flag in LISTS) && flag !== '--f') {
      return { ok: false, error: `unknown argument ${JSON.stringify(arg)} (see --help)` };
    }
    if (seen.has(flag)) return { ok: false, error: `${flag}: given more than once` };
    seen.add(flag);
    let value = inline;
    if (value === undefined) {
      const next = argv[k + 1];
      if (next === undefined || next.startsWith('--')) return { ok: false, error: `${flag}: missing value` };
      value = next;
      k++;
    }
    if (flag === '--f') {
      const f = parseNumber(flag, value, F_ARG_RANGE);
      if (typeof f === 'string') return { ok: false, error: f };
      options.f = f;
    } else {
      const spec = LISTS[flag as keyof typeof LISTS];
      const list = parseList(flag, value, spec.range);
      if (typeof list === 'string') return { ok: false, error: list };
      options[spec.key] = list;
    }
  }
  return { ok: true, options };
}
