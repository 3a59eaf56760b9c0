/**
 * Benchmark of the math a slider drives: each slow function timed at a spread of settings covering the
 * ranges the controls allow (src/state/params.ts: [L,E] 0–180°, r up to 1000, f up to 16, eye and light
 * distances 1.5–20, the cut-off), the worst of them printed beside its goal. With `--before`, the
 * implementation these replaced (tests/support/math-reference) is timed in the same run at each
 * function's worst setting (minutes: the old distance sweep alone takes seconds). Run:
 * `npm run bench -- math [--before]` or npx tsx tests/bench/math.ts [--before] (exits 1 if a goal is missed).
 */
import { pathToFileURL } from 'node:url';
import {
  bestFactor,
  leWhereStdReaches,
  maxErrorAgainstDistance,
  maxPixelErrorFinite,
  type DistanceSweepOptions,
  type FiniteOptions,
} from '../../src/math/index.ts';
import { bestFactor as bestFactorBefore } from '../support/math-reference/best-factor.ts';
import {
  maxErrorAgainstDistance as sweepBefore,
  maxPixelErrorFinite as finiteBefore,
} from '../support/math-reference/finite.ts';
import { leWhereStdReaches as stdBefore } from '../support/math-reference/thresholds.ts';

/** One function: its settings, how to call the current and the former implementation, and its goal. */
interface Case<A> {
  name: string;
  goalMs: number;
  settings: A[];
  now: (a: A) => unknown;
  before: (a: A) => unknown;
  show: (a: A) => string;
  /** Settings no control reaches (a URL's or the API's values), timed and printed beside, not in the verdict. */
  beyond?: { label: string; settings: A[] };
}

/** One timed call, in ms, its result kept alive. */
function timedMs(fn: () => unknown): number {
  const t0 = performance.now();
  const out = fn();
  const ms = performance.now() - t0;
  if (out === timedMs) console.log(out); // never true: keeps the result alive
  return ms;
}

const cross = <T, U>(xs: readonly T[], ys: readonly U[]): [T, U][] =>
  xs.flatMap((x) => ys.map((y) => [x, y] as [T, U]));

/** Settings of the finite-distance search: the eye near or far, or a near point light, directional otherwise. */
const SCENES: Pick<FiniteOptions, 'eyeDist' | 'lightDist'>[] = [
  { eyeDist: 1.5 },
  { eyeDist: 20 },
  { lightDist: 1.5 },
  { eyeDist: 1.5, lightDist: 1.5 },
  { lightDist: 50 },
];
/**
 * The finite-distance figures read [L,E], r and f, so the settings span them, closer near [L,E] = 180°,
 * where the light nears the silhouette, |Y| spreads into broad plateaus and the bound prunes least.
 */
const LES_FINITE = [0, 90, 150, 170, 178, 179.9, 180];
const finiteSettings: FiniteOptions[] = cross(LES_FINITE, cross([1, 10, 100, 1000], [0, 4, 16])).flatMap(
  ([leDeg, [r, f]]) => SCENES.map((sc) => ({ leDeg, r, f, ...sc })),
);
finiteSettings.push({ leDeg: 90, r: 1000, f: 16, eyeDist: 1.5, cutoff: true });

const sweepSettings: DistanceSweepOptions[] = cross(
  LES_FINITE,
  cross([100, 1000], cross([4, 16], ['eye', 'light'] as const)),
).map(([leDeg, [r, [f, vary]]]) => ({ leDeg, r, f, vary, dMin: 1.5, dMax: 50, count: 24 }));

/**
 * bestFactor reads the article's [L,E] and r, so its settings span both controls: [L,E] every 20° and
 * closer near 180°, where the optima move fastest, and r from 0.1 to 1000 about three to a decade (the
 * slowest settings often lie between the decades, and move from run to run: the bench prints each one's).
 */
const factorSettings = cross(
  [0, 20, 40, 60, 80, 100, 120, 130, 140, 150, 160, 165, 170, 175, 179, 180],
  [0.1, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000],
);

const CASES: Case<never>[] = [
  {
    name: 'maxErrorAgainstDistance (24 distances)',
    goalMs: 100,
    settings: sweepSettings,
    // r off the controls' steps of ½ takes (R·E)^r by log and exp, not by squaring (finite-bound.ts, rePow).
    beyond: {
      label: "r off the controls' steps of ½",
      settings: [170, 179.9].map((leDeg) => ({
        ...sweepSettings[0]!,
        leDeg,
        r: 999.7,
        f: 16,
        vary: 'light' as const,
      })),
    },
    now: (o: DistanceSweepOptions) => maxErrorAgainstDistance(o),
    before: (o: DistanceSweepOptions) => sweepBefore(o),
    show: (o: DistanceSweepOptions) => `le ${o.leDeg}, r ${o.r}, f ${o.f}, ${o.vary} 1.5–50`,
  } satisfies Case<DistanceSweepOptions>,
  {
    name: 'maxPixelErrorFinite',
    goalMs: 10,
    settings: finiteSettings,
    beyond: {
      label: "r off the controls' steps of ½",
      settings: [170, 179.9].map((leDeg) => ({ leDeg, r: 999.7, f: 16, lightDist: 50 })),
    },
    now: (o: FiniteOptions) => maxPixelErrorFinite(o),
    before: (o: FiniteOptions) => finiteBefore(o),
    show: (o: FiniteOptions) =>
      `le ${o.leDeg}, r ${o.r}, f ${o.f}, eye ${o.eyeDist ?? '∞'}, light ${o.lightDist ?? '∞'}` +
      (o.cutoff ? ', cut-off' : ''),
  } satisfies Case<FiniteOptions>,
  {
    name: "bestFactor(…, 'rms')",
    goalMs: 16,
    settings: factorSettings,
    // r off the controls' steps of ½ takes (R·E)^r by log and exp, not by squaring (rms-quadrature.ts).
    beyond: { label: "r off the controls' steps of ½", settings: cross([130, 150, 179], [7.3, 233.3]) },
    now: ([le, r]: [number, number]) => bestFactor(le, r, 'rms'),
    before: ([le, r]: [number, number]) => bestFactorBefore(le, r, 'rms'),
    show: ([le, r]: [number, number]) => `le ${le}, r ${r}`,
  } satisfies Case<[number, number]>,
  {
    name: "bestFactor(…, 'max')",
    goalMs: 5,
    settings: factorSettings,
    now: ([le, r]: [number, number]) => bestFactor(le, r, 'max'),
    before: ([le, r]: [number, number]) => bestFactorBefore(le, r, 'max'),
    show: ([le, r]: [number, number]) => `le ${le}, r ${r}`,
  } satisfies Case<[number, number]>,
  {
    name: 'leWhereStdReaches (181² grid)',
    goalMs: 10,
    settings: cross([1, 10, 40, 180, 1000], [false, true]),
    now: ([r, cutoff]: [number, boolean]) => leWhereStdReaches(10, r, 4, cutoff),
    before: ([r, cutoff]: [number, boolean]) => stdBefore(10, r, 4, cutoff),
    show: ([r, cutoff]: [number, boolean]) => `level 10, r ${r}, f 4${cutoff ? ', cut-off' : ''}`,
  } satisfies Case<[number, boolean]>,
] as unknown as Case<never>[];

/** Runs the benchmark and prints one line per function; returns whether every worst case met its goal. */
export function benchMath(withBefore: boolean): boolean {
  let pass = true;
  console.log(
    `each function at every setting listed in tests/bench/math.ts, after one untimed pass over them all, ${PASSES} timed passes: ` +
      'the worst setting by its median over the passes (the verdict) and the worst best (less swayed by a loaded machine)' +
      (withBefore ? ', and the former implementation at the worst setting (one run)' : ''),
  );
  for (const c of CASES) {
    // One untimed pass over every setting first: the engine's tier-up (a first call several times slower)
    // would otherwise be charged to whichever setting comes first, as a slider's drag never sees it.
    for (const a of c.settings) c.now(a);
    const { worst, worstBest, at } = worstOf(c, c.settings);
    const where = c.show(at);
    const before = withBefore ? `, before ${timedMs(() => c.before(at)).toFixed(1)} ms` : '';
    const ok = worst.median <= c.goalMs;
    pass &&= ok;
    console.log(
      `${ok ? 'PASS' : 'FAIL'}  ${c.name}: worst median ${worst.median.toFixed(2)} ms (${where}), ` +
        `worst best ${worstBest.toFixed(2)} ms, goal ≤ ${c.goalMs} ms${before}`,
    );
    if (c.beyond) {
      const b = worstOf(c, c.beyond.settings);
      console.log(
        `      (${c.beyond.label}: worst median ${b.worst.median.toFixed(2)} ms (${c.show(b.at)}), not in the verdict)`,
      );
    }
  }
  return pass;
}

/** Timed passes over a function's settings: each setting's median and best are over the passes. */
const PASSES = 5;

/**
 * The setting of `settings` with the worst median over PASSES passes, and the worst best. Each pass times
 * every setting once, so a burst of load from elsewhere (these shared machines have them) lands in one
 * pass, which the median leaves out, rather than in all the runs of one setting.
 */
function worstOf<A>(
  c: Case<A>,
  settings: A[],
): { worst: { best: number; median: number }; worstBest: number; at: A } {
  const times = settings.map(() => [] as number[]);
  for (let pass = 0; pass < PASSES; pass++)
    settings.forEach((a, k) => times[k]?.push(timedMs(() => c.now(a))));
  let worst = { best: -1, median: -1 },
    worstBest = -1,
    at = settings[0] as A;
  settings.forEach((a, k) => {
    const ms = (times[k] as number[]).sort((x, y) => x - y);
    const t = { best: ms[0] as number, median: ms[ms.length >> 1] as number };
    if (t.median > worst.median) [worst, at] = [t, a];
    worstBest = Math.max(worstBest, t.best);
  });
  return { worst, worstBest, at };
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  process.exitCode = benchMath(process.argv.includes('--before')) ? 0 : 1;
}
