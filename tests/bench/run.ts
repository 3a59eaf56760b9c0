/**
 * `npm run bench`: timings of the math module, printed side by side with a C -O3 baseline compiled and
 * run in the same run (tests/bench/surface.c), the slow math at its worst settings beside its goals
 * (math.ts; `--before` adds the former implementation), the npm package's sizes (package.ts), then the browser
 * benchmarks (grid.ts, surface-latency.ts, site.ts, embeds.ts, floors.ts, skim.ts; `npm run bench -- --node-only` skips them).
 * `npm run bench -- math [--before]` prints the slow math alone (math.ts). Not a test
 * (vitest never runs it): it prints figures and PASS/FAIL lines, then exits 1 if any line FAILed so that a
 * human notices. Budget lines compare medians; the C comparison compares best against best.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { errorSurface, table3, type SurfaceOptions } from '../../src/math/index.ts';
import { benchEmbeds } from './embeds.ts';
import { benchFloors } from './floors.ts';
import { benchGrid } from './grid.ts';
import { benchMath } from './math.ts';
import { benchPackage } from './package.ts';
import { benchSite } from './site.ts';
import { benchSkim } from './skim.ts';
import { benchSurfaceLatency } from './surface-latency.ts';

/** Best and median of `runs` timed calls after `warmup` untimed ones, in ms. */
function time(fn: () => unknown, warmup: number, runs: number): { best: number; median: number } {
  let sink = 0;
  for (let k = 0; k < warmup; k++) sink += Number(Boolean(fn()));
  const ms: number[] = [];
  for (let k = 0; k < runs; k++) {
    const t0 = performance.now();
    sink += Number(Boolean(fn()));
    ms.push(performance.now() - t0);
  }
  if (sink < 0) console.log(sink); // keeps the results alive
  ms.sort((a, b) => a - b);
  const mid = ms.length >> 1;
  const median = ms.length % 2 ? (ms[mid] as number) : ((ms[mid - 1] as number) + (ms[mid] as number)) / 2;
  return { best: ms[0] as number, median };
}

const lines: string[] = [];
let failed = false;
/** Prints a PASS/FAIL (or SKIP) line and remembers a FAIL. */
function verdict(pass: boolean | undefined, text: string): void {
  const tag = pass === undefined ? 'SKIP' : pass ? 'PASS' : 'FAIL';
  if (pass === false) failed = true;
  lines.push(`${tag}  ${text}`);
  console.log(`${tag}  ${text}`);
}

if (process.argv.slice(2).includes('math')) {
  console.log(
    `Node ${process.version}, ${process.platform}/${process.arch}\n\nthe slow math (tests/bench/math.ts):`,
  );
  verdict(benchMath(process.argv.includes('--before')), 'the slow math within its goals');
  process.exit(failed ? 1 : 0);
}

const ms = (v: number) => `${v.toFixed(3)} ms`;
const nsPer = (v: number, samples: number) => `${((v * 1e6) / samples).toFixed(2)} ns/sample`;

console.log(`Node ${process.version}, ${process.platform}/${process.arch}\n`);

// 1. errorSurface 1024 × 1024 (Figure 5's setting) against the same formula in C -O3.
const N = 1024;
const big: SurfaceOptions = { leDeg: 90, r: 10, f: 4, nPhi: N, nTheta: N };
const samples = N * N;
const js = time(() => errorSurface(big), 5, 15);
const reuse = errorSurface(big);
const jsReuse = time(() => errorSurface(big, reuse), 5, 15);
console.log(`errorSurface ${N}x${N} (le 90, r 10, f 4), Node, 5 warm-up + 15 runs:`);
console.log(
  `  new arrays each call:  best ${ms(js.best)} (${nsPer(js.best, samples)}), median ${ms(js.median)}`,
);
console.log(
  `  reusing \`out\`:        best ${ms(jsReuse.best)} (${nsPer(jsReuse.best, samples)}), median ${ms(jsReuse.median)}`,
);

const source = fileURLToPath(new URL('./surface.c', import.meta.url));
const gcc = spawnSync('gcc', ['--version'], { encoding: 'utf8' });
if (gcc.error || gcc.status !== 0) {
  console.log('  C baseline: gcc not found, C comparison skipped');
  verdict(undefined, 'JS no slower than C -O3 (gcc missing)');
} else {
  const dir = mkdtempSync(join(tmpdir(), 'rehn-bench-'));
  try {
    const exe = join(dir, 'surface');
    const cc = spawnSync('gcc', ['-O3', '-o', exe, source, '-lm'], { encoding: 'utf8' });
    const out = cc.status === 0 ? spawnSync(exe, [String(N), '15'], { encoding: 'utf8' }) : undefined;
    let c: { ms: number; n: number; checksum: number } | undefined;
    try {
      c = out?.status === 0 ? (JSON.parse(out.stdout) as typeof c) : undefined;
    } catch {
      c = undefined;
    }
    if (!c) {
      const why = cc.status !== 0 ? `gcc failed: ${cc.stderr.trim().split('\n')[0] ?? ''}` : 'run failed';
      console.log(`  C baseline: ${why}`);
      verdict(false, `JS no slower than C -O3 (C baseline ${why})`);
    } else {
      const version = gcc.stdout.split('\n')[0] ?? 'gcc';
      console.log(`  C -O3 (${version}), best of 15: ${ms(c.ms)} (${nsPer(c.ms, c.n * c.n)})`);
      console.log(
        `  ratio JS/C (best vs best): ${(js.best / c.ms).toFixed(2)} new arrays, ${(jsReuse.best / c.ms).toFixed(2)} reusing out`,
      );
      console.log(
        '  (errorSurface evaluates half the rows, Y being even in cos θ, and uses exp/log for pow;',
      );
      console.log(
        '   the C loop evaluates every sample with pow: this compares implementations, not formulas)',
      );
      verdict(
        js.best <= c.ms,
        `errorSurface 1024² vs C -O3 (trigonometry hoisted): ratio ${(js.best / c.ms).toFixed(2)}, goal ≤ 1.00 ` +
          `(JS best ${ms(js.best)}, C best ${ms(c.ms)})`,
      );
      // The C file prints z[(n/3)·n + n/4]; errorSurface lays z out the same way (z[j·nPhi + i]).
      const k = Math.floor(N / 3) * N + Math.floor(N / 4);
      const z = reuse.z[k] as number;
      const diff = Math.abs(z - c.checksum);
      verdict(
        diff <= 1e-4 * Math.max(1, Math.abs(z)),
        `same formula: JS z[${k}] = ${z.toFixed(6)}, C checksum = ${c.checksum.toFixed(6)} (|diff| ${diff.toExponential(1)})`,
      );
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

// 2. The whole Table 3: 9 r × 7 [L,E] = 63 maxima.
console.log('');
const t3 = time(() => table3(), 5, 20);
console.log(`table3() (63 maxima), 5 warm-up + 20 runs: best ${ms(t3.best)}, median ${ms(t3.median)}`);
verdict(t3.median < 50, `Table 3 under 50 ms: median ${ms(t3.median)}`);

// 3. errorSurface 181 × 181 (1° steps), which a later issue needs under 5 ms.
console.log('');
const small: SurfaceOptions = { leDeg: 90, r: 10, f: 4, nPhi: 181, nTheta: 181 };
const s = time(() => errorSurface(small), 20, 50);
console.log(
  `errorSurface 181x181, 20 warm-up + 50 runs: best ${ms(s.best)} (${nsPer(s.best, 181 * 181)}), median ${ms(s.median)}`,
);
verdict(s.median < 5, `errorSurface 181x181 under 5 ms: median ${ms(s.median)}`);

// 4. The math a slider drives, each at its worst setting beside its goal (math.ts; --before adds the
//    former implementation, kept in tests/support/math-reference, timed at the same setting).
console.log('\nthe slow math (tests/bench/math.ts):');
verdict(benchMath(process.argv.includes('--before')), 'the slow math within its goals');

// 5. The npm package's sizes: tarball, installed, ES module gzip, requiredF alone after tree-shaking.
console.log('\nthe npm package (npm pack, installed into a fresh project):');
verdict(await benchPackage(), 'the package within its size goals');

// 6. In headless Chromium (skipped with --node-only): Figure 2's frame time beside MeshPhongMaterial,
//    a control change to Figure 5 redrawn beside Plotly's bare surface redrawn, the article's load, and a docs page of <renh-figure> elements.
if (!process.argv.includes('--node-only')) {
  const browserBenches = [
    ['Figure 2 grid, ours vs MeshPhongMaterial', benchGrid],
    ['control change to Figure 5 redrawn, vs Plotly redrawing its bare surface', benchSurfaceLatency],
    ['article load', benchSite],
    ['every figure as <renh-figure> on a docs page', benchEmbeds],
    ['the floors: ours vs bare three.js and bare Plotly, and dragging r', benchFloors],
    ['a skimming reader: figure places on screen before they are drawn', benchSkim],
  ] as const;
  for (const [what, bench] of browserBenches) {
    console.log(`\n${what} (headless Chromium, SwiftShader):`);
    verdict(await bench(), what);
  }
}

console.log(`\n${failed ? 'Some lines FAILED' : 'All lines passed'} (${lines.length} checks)`);
process.exitCode = failed ? 1 : 0;
