/**
 * Generated embed and article URLs for the URL fuzz (tests/state/url-fuzz.browser.test.ts, `npm run
 * fuzz`): valid, out-of-range and non-numeric values, script and markup, `__proto__`/`constructor`/
 * `prototype` keys, repeated keys, percent-encodings, unknown and tracking keys, 20 kB values. Each URL
 * comes with what the page must make of it, worked out from how the URL was generated (not by parsing
 * it): the figure an embed shows and how many notes the page gives.
 */
import fc from 'fast-check';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { pageParams } from '../../src/article/page-params.ts';
import { FIGURE_NAMES, isFigureName, type FigureName } from '../../src/figures/names.ts';
import { PARAMS, urlKey, type ParamName } from '../../src/state/params.ts';

/** The figures the article's sections place (src/article/sections/*.html). */
const SECTIONS = fileURLToPath(new URL('../../src/article/sections/', import.meta.url));
const ARTICLE_FIGURES = readdirSync(SECTIONS)
  .filter((f) => f.endsWith('.html'))
  .flatMap((f) => [...readFileSync(join(SECTIONS, f), 'utf8').matchAll(/data-figure="([a-z0-9]+)"/g)])
  .map((m) => m[1] as string)
  .filter(isFigureName);

/** The parameters the article reads from its URL (as src/main.ts works them out); the others get a "does not apply" note. */
export const ARTICLE_READS: readonly ParamName[] = pageParams(ARTICLE_FIGURES);

/** What a script from the URL would set if it ran, and the marks markup from the URL would leave. */
export const RAN = '__fuzzRan';
export const INJECTED_TAG = 'fuzz-injected';
export const INJECTED_ATTR = 'data-fuzz-injected';
export const POLLUTED = 'fuzzPolluted';

/** Script and markup, as a value or a key (the short ones survive the notes' 40-character cut). */
const PAYLOADS = [
  `<img src=x onerror=${RAN}=1>`,
  `<svg onload=${RAN}=1>`,
  `<${INJECTED_TAG}>`,
  `<b ${INJECTED_ATTR}>`,
  `<script>window.${RAN}=1</script>`,
  `"><img src=x onerror="window.${RAN}=1">`,
  `'><svg onload=window.${RAN}=1>`,
  `javascript:window.${RAN}=1`,
  `<${INJECTED_TAG} ${INJECTED_ATTR}=1></${INJECTED_TAG}>`,
  `" ${INJECTED_ATTR}="1`,
  `</p><iframe srcdoc="<script>parent.${RAN}=1</script>"></iframe>`,
  `\${window.${RAN}=1}`,
  `{{constructor.constructor('window.${RAN}=1')()}}`,
];

/** Keys that pollute a prototype where a parser uses the URL's keys as property names. */
const PROTO_KEYS = [
  '__proto__',
  'constructor',
  'prototype',
  `__proto__[${POLLUTED}]`,
  `constructor[prototype][${POLLUTED}]`,
  `__proto__.${POLLUTED}`,
  'hasOwnProperty',
  'toString',
  'valueOf',
];

/** Well-known tracking keys: ignored without a note. */
const TRACKING = ['utm_source', 'utm_medium', 'utm_campaign', 'utm_term', 'utm_content', 'fbclid', 'gclid'];

/** One key=value of a URL: its decoded text, and what the page must make of it. */
export interface Pair {
  key: string;
  value: string;
  /** For a parameter of the table: its name (its URL key is `key`: `nl` for the cut-off). */
  name?: ParamName;
  /** A parameter of the table, a tracking key (ignored silently) or anything else (a note). */
  role: 'param' | 'tracking' | 'unknown';
  /** For a parameter: whether the value is one the table accepts as it is (no clamp, no default). */
  valid: boolean;
}

/** A generated URL and what it must give. */
export interface FuzzCase {
  page: 'embed' | 'article';
  /** The query string, with its leading "?". */
  query: string;
  pairs: Pair[];
  /** The figure an embed shows (the first fig= if it names one, else the default). */
  fig: FigureName | null;
  /** How many notes the page gives (0: no note at all). */
  notes: number;
}

const names = Object.keys(PARAMS) as ParamName[];

/** A value the table takes as it is. */
function validValue(name: ParamName): fc.Arbitrary<string> {
  const p = PARAMS[name];
  if (p.kind === 'boolean') return fc.constantFrom('0', '1', 'true', 'false');
  if (p.kind === 'choice') return fc.constantFrom(...(p.choices as readonly string[]));
  const ends = fc.constantFrom(String(p.min), String(p.max), String(p.default));
  if ('integer' in p && p.integer) return fc.oneof(ends, fc.integer({ min: p.min, max: p.max }).map(String));
  return fc.oneof(
    ends,
    fc.double({ min: p.min, max: p.max, noNaN: true, noDefaultInfinity: true }).map(String),
  );
}

/** Text that is no number, no 0/1 and no choice (its first character sees to that), possibly hostile. */
const garbage: fc.Arbitrary<string> = fc.oneof(
  fc.constantFrom('NaN', 'Infinity', '-Infinity', '1e', '0x10', '1,5', '--1', 'x', ''),
  fc.string({ maxLength: 12, unit: 'grapheme' }).map((s) => `~${s}`),
  fc.constantFrom(...PAYLOADS),
  // A 20 kB value: long enough to have filled a page with one note, once.
  fc.constantFrom(...PAYLOADS, 'x').map((s) => `~${s.repeat(Math.ceil(20_000 / s.length))}`),
);

/** A value the table does not take as it is: garbage, or a number out of its range (or not whole). */
function invalidValue(name: ParamName): fc.Arbitrary<string> {
  const p = PARAMS[name];
  if (p.kind !== 'number') return garbage;
  const out = fc.oneof(
    fc.double({ min: 1e-6, max: 1e6, noNaN: true }).map((d) => String(p.max + d)),
    fc.double({ min: 1e-6, max: 1e6, noNaN: true }).map((d) => String(p.min - d)),
    fc.constantFrom('1e999', '-1e999'),
  );
  const options = [garbage, out];
  if ('integer' in p && p.integer)
    options.push(fc.integer({ min: p.min, max: p.max - 1 }).map((v) => `${v}.5`));
  return fc.oneof(...options);
}

/** A key=value pair of every kind. */
const pair: fc.Arbitrary<Pair> = fc.oneof(
  { weight: 6, arbitrary: fc.constantFrom(...names).chain((key) => param(key, true)) },
  { weight: 4, arbitrary: fc.constantFrom(...names).chain((key) => param(key, false)) },
  {
    weight: 1,
    arbitrary: fc.record({ key: fc.constantFrom(...TRACKING), value: fc.string() }).map(tracking),
  },
  {
    weight: 3,
    arbitrary: fc
      .record({
        key: fc.oneof(
          fc.constantFrom(...PROTO_KEYS),
          fc.constantFrom(...PAYLOADS),
          fc.string({ minLength: 1, maxLength: 10, unit: 'grapheme' }).map((s) => `x-${s}`),
        ),
        value: fc.oneof(fc.constantFrom('1', ''), garbage),
      })
      .map(({ key, value }): Pair => ({ key, value, role: 'unknown', valid: false })),
  },
);

function param(key: ParamName, valid: boolean): fc.Arbitrary<Pair> {
  return (valid ? validValue(key) : invalidValue(key)).map((value) => ({
    key: urlKey(key),
    name: key,
    value,
    role: 'param',
    valid,
  }));
}

function tracking({ key, value }: { key: string; value: string }): Pair {
  return { key, value, role: 'tracking', valid: true };
}

/** Percent-encodes every UTF-8 byte of `s` (upper or lower case hex). */
function encodeAll(s: string, lower: boolean): string {
  const hex = [...new TextEncoder().encode(s)].map((b) => `%${b.toString(16).padStart(2, '0')}`).join('');
  return lower ? hex : hex.toUpperCase();
}

/** One key or value in the URL: as encodeURIComponent writes it, every byte escaped, or raw where safe. */
const encoding = fc.constantFrom('component', 'all', 'all-lower', 'raw');
function encode(s: string, how: string): string {
  if (how === 'all' || how === 'all-lower') return encodeAll(s, how === 'all-lower');
  if (how === 'raw' && /^[\w.~-]*$/.test(s)) return s;
  return encodeURIComponent(s);
}

/** The number of notes the page gives for `pairs`, from how they were generated (first one of a key counts). */
export function expectedNotes(pairs: readonly Pair[], reads: readonly ParamName[]): number {
  const seen = new Set<string>();
  let n = 0;
  for (const { key, name, role, valid } of pairs) {
    if (role === 'tracking') continue;
    if (role === 'unknown' || seen.has(key)) {
      n++;
      continue;
    }
    seen.add(key);
    if (name === undefined || !reads.includes(name) || !valid) n++;
  }
  return n;
}

/** A clean URL now and then: valid values of parameters the page reads, each once, perhaps tracking keys. */
const cleanPairs = (reads: readonly ParamName[]) =>
  fc
    .uniqueArray(fc.constantFrom(...reads), { maxLength: 5 })
    .chain((keys) => fc.tuple(...keys.map((k) => param(k, true))))
    .chain((ps) =>
      fc
        .array(fc.record({ key: fc.constantFrom(...TRACKING), value: fc.string() }).map(tracking), {
          maxLength: 3,
        })
        .map((t) => [...ps, ...t]),
    );

/** Pairs with, often, a key repeated (a copy of an earlier pair, or the same key with another value). */
const anyPairs = fc
  .array(pair, { maxLength: 8 })
  .chain((ps) =>
    ps.length === 0
      ? fc.constant(ps)
      : fc
          .array(fc.nat({ max: ps.length - 1 }), { maxLength: 2 })
          .map((repeats) => [...ps, ...repeats.map((i) => ps[i] as Pair)]),
  );

/**
 * The figures by what a load costs in software WebGL (a 3-D plot costs ten tables): the fuzz is about the
 * URL, so the cheap ones are drawn most often and every one now and then.
 */
const MEDIUM: readonly FigureName[] = [
  'lab',
  'grid',
  'quadrics',
  'normal',
  'fcurve',
  'table2curve',
  'reference',
];
const HEAVY: readonly FigureName[] = ['surface', 'heatmap', 'bestf', 'distance'];
export const FIGURE_COST: Record<'cheap' | 'medium' | 'heavy', readonly FigureName[]> = {
  // Every other figure of the registry is cheap (the tables, the SVG diagrams, the exact sphere).
  cheap: FIGURE_NAMES.filter((f) => !MEDIUM.includes(f) && !HEAVY.includes(f)),
  medium: MEDIUM,
  heavy: HEAVY,
};

/** A fig= for an embed: a figure, now and then garbage. */
const figPair: fc.Arbitrary<Pair> = fc.oneof(
  ...(
    [
      [16, 'cheap'],
      [6, 'medium'],
      [2, 'heavy'],
    ] as const
  ).map(([weight, cost]) => ({
    weight,
    arbitrary: fc
      .constantFrom(...FIGURE_COST[cost])
      .map((value): Pair => ({ key: 'fig', name: 'fig', value, role: 'param', valid: true })),
  })),
  { weight: 2, arbitrary: param('fig', false) },
);

/** One case: an embed (fig= first, then the rest, shuffled) or the article. */
export const fuzzCase: fc.Arbitrary<FuzzCase> = fc
  .record({
    page: fc.oneof(
      { weight: 9, arbitrary: fc.constant<'embed'>('embed') },
      { weight: 1, arbitrary: fc.constant<'article'>('article') },
    ),
    clean: fc.boolean(),
  })
  .chain(({ page, clean }) => {
    const reads = page === 'article' ? ARTICLE_READS : names;
    const rest = clean ? cleanPairs(reads.filter((n) => n !== 'fig')) : anyPairs;
    const all = page === 'embed' ? fc.tuple(figPair, rest).map(([f, r]) => [f, ...r]) : rest;
    return fc.tuple(fc.constant(page), all, fc.array(encoding, { minLength: 40, maxLength: 40 }));
  })
  .map(([page, pairs, how]): FuzzCase => {
    const reads = page === 'article' ? ARTICLE_READS : names;
    const query = pairs
      .map(
        (p, i) =>
          `${encode(p.key, how[(2 * i) % 40] as string)}=${encode(p.value, how[(2 * i + 1) % 40] as string)}`,
      )
      .join('&');
    const first = pairs.find((p) => p.key === 'fig');
    const fig =
      page === 'article'
        ? null
        : first?.valid && (FIGURE_NAMES as readonly string[]).includes(first.value)
          ? (first.value as FigureName)
          : PARAMS.fig.default;
    return { page, query: query ? `?${query}` : '', pairs, fig, notes: expectedNotes(pairs, reads) };
  });

/** `n` cases from `seed`: the same every run for the same numbers. */
export function fuzzCases(n: number, seed: number): FuzzCase[] {
  return fc.sample(fuzzCase, { numRuns: n, seed });
}
