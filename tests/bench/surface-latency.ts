/**
 * Benchmark: the latency from a control change to Figure 5's surface redrawn, in headless Chromium, against
 * its floor: Plotly's bare surface trace (tests/bench/floors/plotly.ts) redrawn with the same samples for
 * the same r at the size of Figure 5's graph. On the built site (tests/bench/site-server.ts) it opens the
 * article and sets the shared r box CHANGES times, 300 ms after the last redraw each time: each latency
 * runs in-page from the input event to Figure 5's `figure-drawn` event (Plotly.react resolved, then the
 * next animation frame) for that value; the floor's from the call that computes the samples to the frame
 * after its Plotly.react. The two pages take turns, ROUNDS blocks each, in the same run. (A drag, which
 * Figure 5 follows once the slider settles, is floors.ts's measure.)
 * Run: npx tsx tests/bench/surface-latency.ts
 */
import { pathToFileURL } from 'node:url';
import type { Page } from 'playwright-core';
import { serveFloors, surfaceSize } from './floors.ts';
import { withSite } from './site-server.ts';

const CHANGES = 30;
const ROUNDS = 3;
/**
 * The article's redraw of Figure 5 against Plotly's bare trace redrawn (median latencies): the budget of
 * the article's first figure against it alone (floors.ts), as the change also updates the views around it.
 */
const BUDGET_RATIO = 1.2;

/** The q-quantile of `xs` (nearest rank). */
function quantile(xs: number[], q: number): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.max(0, Math.ceil(q * s.length) - 1))] ?? NaN;
}

/** The r of the k-th change, as both pages are set to it. */
const rOf = (k: number) => 11 + (k % 10) * 2;

interface Part {
  computeMs: number;
  reactMs: number;
  frameMs: number;
}

/** Changes r on the article `count` times from change `from`; each change's latency and Figure 5's timings. */
function siteChanges(page: Page, from: number, count: number) {
  return page.evaluate(
    async ({ rs }) => {
      // The number box: the slider is logarithmic, so its value is a position, not r.
      const box = document.querySelector<HTMLInputElement>('#controls [data-param="r"] input[type=number]');
      if (!box) throw new Error('no r box in #controls');
      const parts: { computeMs: number; reactMs: number; frameMs: number }[] = [];
      const latencies: number[] = [];
      for (const r of rs) {
        // A separate change, as from a click or a typed number: the last redraw ended 300 ms ago.
        await new Promise((res) => setTimeout(res, 300));
        await new Promise(requestAnimationFrame);
        const done = new Promise<number>((res) => {
          const on = (e: Event) => {
            const d = (e as CustomEvent<{ r: number; computeMs: number; reactMs: number; frameMs: number }>)
              .detail;
            if (d.r !== r) return;
            document.removeEventListener('figure-drawn', on);
            parts.push({ computeMs: d.computeMs, reactMs: d.reactMs, frameMs: d.frameMs });
            res(performance.now());
          };
          document.addEventListener('figure-drawn', on);
        });
        const t0 = performance.now();
        box.value = String(r);
        box.dispatchEvent(new Event('input', { bubbles: true }));
        latencies.push((await done) - t0);
      }
      return { latencies, parts };
    },
    { rs: Array.from({ length: count }, (_, k) => rOf(from + k)) },
  );
}

/** Redraws the floor `count` times from change `from`, paced as the article's changes; each latency. */
function floorChanges(page: Page, from: number, count: number) {
  return page.evaluate(
    async ({ rs }) => {
      const redraw = (globalThis as unknown as { __renhRedraw: (r: number) => Promise<void> }).__renhRedraw;
      const latencies: number[] = [];
      for (const r of rs) {
        await new Promise((res) => setTimeout(res, 300));
        await new Promise(requestAnimationFrame);
        const t0 = performance.now();
        await redraw(r);
        latencies.push(performance.now() - t0);
      }
      return latencies;
    },
    { rs: Array.from({ length: count }, (_, k) => rOf(from + k)) },
  );
}

/** The article's and the floor's redraw latencies, in turns. */
async function measure() {
  const floors = await serveFloors();
  try {
    return await withSite(async (url, browser) => {
      const page = await browser.context.newPage();
      // tsx compiles the evaluated functions with esbuild's keepNames, which calls a `__name` helper.
      await page.addInitScript('globalThis.__name = (f) => f;');
      await page.goto(new URL('index.html', url).href);
      await page.locator('[data-figure="surface"]').scrollIntoViewIfNeeded();
      await page.waitForSelector('[data-figure="surface"] .figure5[data-revision]', { timeout: 90_000 });
      const [w, h] = await page.evaluate(surfaceSize);
      const floor = await browser.context.newPage();
      await floor.addInitScript('globalThis.__name = (f) => f;');
      await floor.goto(`${floors.url}plotly.html?w=${w}&h=${h}`);
      await floor.waitForSelector('html[data-ready="true"]', { timeout: 90_000 });
      const ours: number[] = [],
        bare: number[] = [],
        parts: Part[] = [];
      const block = CHANGES / ROUNDS;
      /** Brings `p` to the front and lets it draw its first frames there (a page back in front repaints whole). */
      const front = async (p: Page) => {
        await p.bringToFront();
        await p.waitForTimeout(1000);
      };
      for (let round = 0; round < ROUNDS; round++) {
        await front(page);
        const s = await siteChanges(page, round * block, block);
        ours.push(...s.latencies);
        parts.push(...s.parts);
        await front(floor);
        bare.push(...(await floorChanges(floor, round * block, block)));
      }
      await floor.close();
      return { ours, bare, parts, size: `${w}×${h}` };
    });
  } finally {
    await floors.close();
  }
}

/** Runs the benchmark and prints its numbers; true when the median ratio is within budget. */
export async function benchSurfaceLatency(): Promise<boolean> {
  const { ours, bare, parts, size } = await measure();
  const fmt = (v: number) => `${v.toFixed(0)} ms`;
  const spread = (xs: number[]) =>
    `median ${fmt(quantile(xs, 0.5))}, p95 ${fmt(quantile(xs, 0.95))}, max ${fmt(Math.max(...xs))}`;
  const ratio = quantile(ours, 0.5) / quantile(bare, 0.5);
  const pass = ratio <= BUDGET_RATIO;
  console.log(
    `${pass ? 'PASS' : 'FAIL'}  control change → Figure 5 redrawn vs Plotly's bare surface redrawn: ${ratio.toFixed(2)}× ` +
      `(medians of ${CHANGES} changes each, ${ROUNDS} turns; budget ≤ ${BUDGET_RATIO}×)`,
  );
  console.log(`  Figure 5 in the article: ${spread(ours)}`);
  console.log(`  Plotly's bare surface (${size} px, the same samples): ${spread(bare)}`);
  const part = (k: keyof Part) =>
    fmt(
      quantile(
        parts.map((p) => p[k]),
        0.5,
      ),
    );
  console.log(
    `  of which (medians): surface + hover data ${part('computeMs')}, Plotly.react ${part('reactMs')}, ` +
      `the frame after it (WebGL drawing) ${part('frameMs')}`,
  );
  return pass;
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  benchSurfaceLatency().then(
    (ok) => {
      console.log(ok ? 'surface latency: within budget' : 'surface latency: OVER BUDGET');
      process.exitCode = ok ? 0 : 1;
    },
    (err: unknown) => {
      console.error(err);
      process.exitCode = 1;
    },
  );
}
