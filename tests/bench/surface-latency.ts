/**
 * Benchmark: the latency from a control change to Figure 5's surface redrawn, in headless Chromium.
 * On the built site (tests/bench/site-server.ts) it opens the article and sets the shared r slider 30 times, 300 ms after the last redraw each time: each
 * latency runs in-page from the input event to Figure 5's `figure-drawn` event (Plotly.react resolved,
 * then the next animation frame) for that value. Then a 3 s drag (an input every 16 ms) measures the coalescing: how
 * many redraws it took, and the animation frames' intervals meanwhile (what the spheres get).
 * Run: npx tsx tests/bench/surface-latency.ts
 */
import { pathToFileURL } from 'node:url';
import { withSite } from './site-server.ts';

const CHANGES = 30;
const DRAG_MS = 3000;
/**
 * Budgets for software WebGL on 2 cores, where the article's three.js figures redraw on the same change
 * (shared/ENVIRONMENT.md: Plotly alone, a 181 × 181 react and redraw ≈ 300 ms).
 */
const BUDGET_MEDIAN_MS = 800;
const BUDGET_P95_MS = 1500;

/** The q-quantile of `xs` (nearest rank). */
function quantile(xs: number[], q: number): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.max(0, Math.ceil(q * s.length) - 1))] ?? NaN;
}

/** Runs the benchmark and prints its numbers; true when the median and p95 are within budget. */
export async function benchSurfaceLatency(): Promise<boolean> {
  return withSite(async (url, browser) => {
    const page = await browser.context.newPage();
    // tsx compiles the evaluated function with esbuild's keepNames, which calls a `__name` helper.
    await page.addInitScript('globalThis.__name = (f) => f;');
    await page.goto(new URL('index.html', url).href);
    const figure = page.locator('[data-figure="surface"]');
    await figure.scrollIntoViewIfNeeded();
    await page.waitForSelector('[data-figure="surface"] .figure5[data-revision]', { timeout: 90_000 });
    const result = await page.evaluate(
      async ({ changes, dragMs }) => {
        // The number box: the slider is logarithmic, so its value is a position, not r.
        const slider = document.querySelector<HTMLInputElement>(
          '#controls [data-param="r"] input[type=number]',
        );
        if (!slider) throw new Error('no r box in #controls');
        const frame = () => new Promise<number>((res) => requestAnimationFrame(res));
        interface Drawn {
          r: number;
          computeMs: number;
          reactMs: number;
          frameMs: number;
        }
        const parts: Omit<Drawn, 'r'>[] = [];
        /** Resolves with the time when Figure 5 has drawn r = `r`. */
        const drawn = (r: number) =>
          new Promise<number>((res) => {
            const on = (e: Event) => {
              const d = (e as CustomEvent<Drawn>).detail;
              if (d.r !== r) return;
              document.removeEventListener('figure-drawn', on);
              parts.push({ computeMs: d.computeMs, reactMs: d.reactMs, frameMs: d.frameMs });
              res(performance.now());
            };
            document.addEventListener('figure-drawn', on);
          });
        const set = (r: number) => {
          slider.value = String(r);
          slider.dispatchEvent(new Event('input', { bubbles: true }));
        };
        const latencies: number[] = [];
        for (let k = 0; k < changes; k++) {
          const r = 11 + (k % 10) * 2;
          // A separate change, as from a click or a typed number: the last redraw ended 300 ms ago.
          await new Promise((res) => setTimeout(res, 300));
          await frame();
          const done = drawn(r);
          const t0 = performance.now();
          set(r);
          latencies.push((await done) - t0);
        }
        // A drag: an input every 16 ms (as a pointer would send them) for dragMs, while every animation
        // frame's interval is recorded; the redraws are counted until the last value is drawn.
        let draws = 0,
          lastR = NaN;
        const count = (e: Event) => {
          draws++;
          lastR = (e as CustomEvent<{ r: number }>).detail.r;
        };
        document.addEventListener('figure-drawn', count);
        const frames: number[] = [];
        let dragging = true;
        const watch = (async () => {
          let last = await frame();
          while (dragging) {
            const t = await frame();
            frames.push(t - last);
            last = t;
          }
        })();
        let inputs = 0,
          r = 20;
        const start = performance.now();
        while (performance.now() - start < dragMs) {
          r += 0.5;
          set(r);
          inputs++;
          await new Promise((res) => setTimeout(res, 16));
        }
        if (lastR !== r) await drawn(r);
        dragging = false;
        await watch;
        document.removeEventListener('figure-drawn', count);
        return { latencies, draws, inputs, frames, parts: parts.slice(0, changes) };
      },
      { changes: CHANGES, dragMs: DRAG_MS },
    );
    const med = quantile(result.latencies, 0.5),
      p95 = quantile(result.latencies, 0.95);
    const fmt = (v: number) => `${v.toFixed(0)} ms`;
    console.log(
      `surface latency (control change → Figure 5 redrawn, ${CHANGES} changes): median ${fmt(med)}, ` +
        `p95 ${fmt(p95)}, max ${fmt(Math.max(...result.latencies))} ` +
        `(budget: median ≤ ${BUDGET_MEDIAN_MS} ms, p95 ≤ ${BUDGET_P95_MS} ms)`,
    );
    const part = (k: 'computeMs' | 'reactMs' | 'frameMs') =>
      fmt(
        quantile(
          result.parts.map((p) => p[k]),
          0.5,
        ),
      );
    console.log(
      `  of which (medians): surface + hover data ${part('computeMs')}, Plotly.react ${part('reactMs')}, ` +
        `the frame after it (WebGL drawing) ${part('frameMs')}`,
    );
    console.log(
      `drag for ${DRAG_MS} ms (${result.inputs} inputs, one per 16 ms): ${result.draws} surface redraws; ` +
        `frame interval meanwhile median ${fmt(quantile(result.frames, 0.5))}, ` +
        `p95 ${fmt(quantile(result.frames, 0.95))}, max ${fmt(Math.max(...result.frames))} (${result.frames.length} frames)`,
    );
    return med <= BUDGET_MEDIAN_MS && p95 <= BUDGET_P95_MS && result.draws < result.inputs;
  });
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
