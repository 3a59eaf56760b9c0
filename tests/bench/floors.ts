/**
 * The floors our libraries set, and how close the site comes to them (issue: speed as ratios, because
 * absolute times on shared machines swing by 40 % from hour to hour). Builds the bare pages of
 * tests/bench/floors/ (three.js with one minimal ShaderMaterial drawing three spheres where the lab draws
 * its own, on a canvas of the lab's size and pixel ratio; Plotly's surface trace with Figure 5's
 * 181 × 181 samples at its graph's size) into a temp folder, serves them beside the built site, loads
 * them interleaved with ours (a warm-up round, then medians of RUNS), and prints each ratio beside its
 * budget, the lab's split at its own three materials drawn in an empty page (lab-shaders.ts) and Figure 5's
 * at its own trace and layout drawn by Plotly in an empty page (figure5-plotly.ts). "On
 * screen" = the page's `ready` event, then the next animation frame done, in ms since navigation
 * (performance.now() in the page). Last, a 3 s drag of r (an input every 16 ms) on the article with
 * Figure 5 on screen, and its longest frame.
 * Run: npx tsx tests/bench/floors.ts (also part of npm run bench); `npx tsx tests/bench/floors.ts lab` (or
 * `surface`) times only the lab (or Figure 5), its floor and its split, and `first` only the article's
 * first figure in view against it alone in the embed page; `parts` prices each part of Figure 5's trace and
 * layout (figure5-plotly.ts `?drop=`).
 */
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { BrowserContext } from 'playwright-core';
import { build, preview } from 'vite';
import { plotlySource } from '../../vite-plugins/plotly-source.ts';
import { withSite } from './site-server.ts';

const RUNS = 5;
const FLOORS = join(import.meta.dirname, 'floors');
const BUDGET = { lab: 1.15, first: 1.2, surface: 1.1, dragMs: 150 };

/**
 * Records, for every element that fires `ready` (captured on the document), when it did and when the
 * next animation frame after it was done. The key is the element's data-figure, else "page".
 */
const RECORD_READY = `(() => {
  const seen = {};
  globalThis.__renhReady = seen;
  document.addEventListener('ready', (e) => {
    const el = e.target;
    const key = (el && el.dataset && el.dataset.figure) || 'page';
    if (key in seen) return;
    const t = { ready: performance.now(), frame: 0 };
    seen[key] = t;
    requestAnimationFrame(() => setTimeout(() => { t.frame = performance.now(); }, 0));
  }, true);
})();`;

/** Builds the floor pages into a temp folder and serves them; returns the base URL and a closer. */
export async function serveFloors(): Promise<{ url: string; close(): Promise<void> }> {
  const outDir = mkdtempSync(join(tmpdir(), 'renh-floors-'));
  const config = {
    root: FLOORS,
    base: './',
    configFile: false as const,
    logLevel: 'warn' as const,
    plugins: [plotlySource()],
    build: {
      outDir,
      emptyOutDir: true,
      target: 'es2022',
      chunkSizeWarningLimit: 5000,
      rollupOptions: {
        input: {
          three: join(FLOORS, 'three.html'),
          labShaders: join(FLOORS, 'lab-shaders.html'),
          plotly: join(FLOORS, 'plotly.html'),
          figure5Plotly: join(FLOORS, 'figure5-plotly.html'),
        },
      },
    },
  };
  await build(config);
  const server = await preview({ ...config, preview: { host: '127.0.0.1', port: 0, strictPort: false } });
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('vite preview of the floors did not report a URL');
  return {
    url,
    async close() {
      await server.close();
      rmSync(outDir, { recursive: true, force: true });
    },
  };
}

/**
 * Loads `url` in a fresh page; resolves with the on-screen time of `key` (see RECORD_READY; null = the
 * first [data-figure] whose box meets the viewport at load) and `probe()`'s value.
 */
async function onScreen<T = undefined>(
  context: BrowserContext,
  url: string,
  key: string | null,
  probe?: () => T,
): Promise<{ ms: number; key: string; probed: T | undefined }> {
  const page = await context.newPage();
  try {
    // tsx compiles the evaluated functions with esbuild's keepNames, which calls a `__name` helper.
    await page.addInitScript('globalThis.__name = (f) => f;');
    await page.addInitScript(RECORD_READY);
    await page.goto(url);
    // Polled in the page (the site's CSP forbids the string evaluation of page.waitForFunction).
    const { k, ms } = await page.evaluate(async (want: string | null) => {
      let k = want;
      for (const el of want === null ? document.querySelectorAll<HTMLElement>('[data-figure]') : []) {
        const r = el.getBoundingClientRect();
        if (r.bottom > 0 && r.top < innerHeight && r.height > 0) {
          k = el.dataset.figure ?? null;
          break;
        }
      }
      if (k === null) throw new Error('no figure in view');
      const seen = (globalThis as unknown as { __renhReady: Record<string, { frame: number }> }).__renhReady;
      for (const until = performance.now() + 90_000; performance.now() < until;) {
        const t = seen[k];
        if (t && t.frame > 0) return { k, ms: t.frame };
        await new Promise((res) => setTimeout(res, 50));
      }
      throw new Error(`${k} not on screen in 90 s`);
    }, key);
    const probed = probe ? await page.evaluate(probe) : undefined;
    return { ms, key: k, probed };
  } finally {
    await page.close();
  }
}

/** The lab's canvas as the floor page reads it: its CSS size, and each sphere's square (x, y, side) from its top left. */
function labCanvas(): string {
  const c = document.querySelector('canvas');
  type Box = { x: number; y: number; width: number };
  const hook = (window as { __renhDebug?: { lab?: { grid(): { spheres: Box[] } | null } } }).__renhDebug;
  const spheres = hook?.lab?.grid()?.spheres ?? [];
  const s = spheres.map((b) => `${b.x},${b.y},${b.width}`).join(';');
  return `w=${c?.clientWidth ?? 0}&h=${c?.clientHeight ?? 0}&s=${s}`;
}

/** The CSS size of Figure 5's graph. */
export function surfaceSize(): [number, number] {
  const g = document.querySelector<HTMLElement>('.figure5 .plot-graph');
  return [g?.clientWidth ?? 0, g?.clientHeight ?? 0];
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[xs.length >> 1] as number;

/** Loads each of `pages` interleaved, RUNS times after a warm-up; returns each one's median. */
async function medians<K extends string>(
  pages: Record<K, () => Promise<{ ms: number }>>,
): Promise<Record<K, number>> {
  const times = Object.fromEntries(Object.keys(pages).map((k) => [k, [] as number[]])) as Record<K, number[]>;
  for (const load of Object.values<() => Promise<unknown>>(pages)) await load(); // warm-up: the HTTP cache and V8's code cache
  for (let run = 0; run < RUNS; run++)
    for (const [k, load] of Object.entries(pages) as [K, () => Promise<{ ms: number }>][])
      times[k].push((await load()).ms);
  return Object.fromEntries(Object.entries<number[]>(times).map(([k, v]) => [k, median(v)])) as Record<
    K,
    number
  >;
}

/** The lab and its floor, drawn where the lab draws (its canvas size and sphere squares, read from the lab). */
async function labPages(site: string, floors: string, context: BrowserContext) {
  const at = (await onScreen(context, `${site}embed.html?fig=lab`, 'page', labCanvas)).probed ?? '';
  console.log(`  the lab's canvas and spheres (CSS px, x,y,side from its top left): ${at}`);
  return {
    lab: () => onScreen(context, `${site}embed.html?fig=lab`, 'page'),
    three: () => onScreen(context, `${floors}three.html?${at}`, 'page'),
    labShaders: () => onScreen(context, `${floors}lab-shaders.html?${at}`, 'page'),
  };
}

/** Figure 5's graph size in the embed page, as the floor pages' query (`w=…&h=…`). */
async function figure5Frame(site: string, context: BrowserContext): Promise<string> {
  const [w, h] = (await onScreen(context, `${site}embed.html?fig=surface`, 'page', surfaceSize)).probed ?? [
    0, 0,
  ];
  console.log(`  Figure 5's graph: ${w}×${h} px`);
  return `w=${w}&h=${h}`;
}

/** Figure 5 alone, its floor and its split, at the size of Figure 5's graph (read from it). */
async function surfacePages(site: string, floors: string, context: BrowserContext) {
  const frame = await figure5Frame(site, context);
  return {
    surface: () => onScreen(context, `${site}embed.html?fig=surface`, 'page'),
    plotly: () => onScreen(context, `${floors}plotly.html?${frame}`, 'page'),
    figure5Plotly: () => onScreen(context, `${floors}figure5-plotly.html?${frame}`, 'page'),
  };
}

/** The parts of Figure 5's trace and layout that figure5-plotly.ts can leave out. */
const FIGURE5_PARTS = ['contours', 'hover', 'colorbar', 'marks'] as const;

/** Figure 5's own trace and layout in an empty page without each of its parts in turn, beside the bare trace. */
async function surfaceParts(site: string, floors: string, context: BrowserContext) {
  const frame = await figure5Frame(site, context);
  const at = (drop: string) => () =>
    onScreen(context, `${floors}figure5-plotly.html?${frame}&drop=${drop}`, 'page');
  return {
    plotly: () => onScreen(context, `${floors}plotly.html?${frame}`, 'page'),
    all: at(''),
    ...Object.fromEntries(FIGURE5_PARTS.map((p) => [p, at(p)])),
    none: at(FIGURE5_PARTS.join(',')),
  };
}

/** The article and its first figure in view alone in the embed page (that figure's name read from the article). */
async function firstPages(site: string, context: BrowserContext) {
  const first = (await onScreen(context, `${site}index.html`, null)).key;
  console.log(`  the article's first figure in view: ${first}`);
  return {
    first,
    pages: {
      article: () => onScreen(context, `${site}index.html`, first),
      alone: () => onScreen(context, `${site}embed.html?fig=${first}`, 'page'),
    },
  };
}

/** Times each pair of pages (ours, its floor) interleaved, RUNS times after a warm-up; returns the medians. */
async function loads(site: string, floors: string, context: BrowserContext) {
  const lab = await labPages(site, floors, context);
  const surface = await surfacePages(site, floors, context);
  const { first, pages } = await firstPages(site, context);
  const m = await medians({ ...lab, ...pages, ...surface });
  return { m, first };
}

/**
 * The article with Figure 5 scrolled into view and drawn: r dragged for 3 s (an input every 16 ms), every
 * animation frame's interval recorded; then the time until Figure 5 has drawn the final r.
 */
async function drag(site: string, context: BrowserContext) {
  const page = await context.newPage();
  try {
    await page.addInitScript('globalThis.__name = (f) => f;');
    await page.goto(`${site}index.html`);
    await page.locator('[data-figure="surface"]').scrollIntoViewIfNeeded();
    await page.waitForSelector('[data-figure="surface"][data-ready="true"]', { timeout: 90_000 });
    await page.waitForTimeout(3000); // the figures around it mount and settle
    return await page.evaluate(async (dragMs: number) => {
      const slider = document.querySelector<HTMLInputElement>('#controls input[type=range][id^="ctl-r-"]');
      if (!slider) throw new Error('no r slider in #controls');
      const frame = () => new Promise<number>((res) => requestAnimationFrame(res));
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
      // Figure 5's redraws, counted from the start (the settled one may come before the drag loop ends).
      const fig = document.querySelector<HTMLElement>('[data-figure="surface"] .figure5');
      // The slider is logarithmic (ui/log-scale.ts): its value is a position; the number box shows r.
      const box = document.querySelector<HTMLInputElement>('#controls [data-param="r"] input[type=number]');
      let pos = Number(slider.value),
        draws = 0,
        drawnR = NaN,
        drawnAt = NaN;
      fig?.addEventListener('figure-drawn', (e) => {
        draws++;
        drawnR = (e as CustomEvent<{ r: number }>).detail.r;
        drawnAt = performance.now();
      });
      const start = performance.now();
      // A drag starts with the pointer going down on the slider and ends with its release.
      slider.dispatchEvent(new PointerEvent('pointerdown', { bubbles: true }));
      while (performance.now() - start < dragMs) {
        pos = (pos + 2) % 1000;
        slider.value = String(pos);
        slider.dispatchEvent(new Event('input', { bubbles: true }));
        await new Promise((res) => setTimeout(res, 16));
      }
      slider.dispatchEvent(new PointerEvent('pointerup', { bubbles: true }));
      const r = Number(box?.value);
      const end = performance.now();
      const duringDrag = draws;
      dragging = false;
      await watch;
      for (const until = end + 60_000; drawnR !== r && performance.now() < until;)
        await new Promise((res) => setTimeout(res, 20));
      const sorted = [...frames].sort((a, b) => a - b);
      return {
        max: sorted[sorted.length - 1] ?? NaN,
        p95: sorted[Math.ceil(0.95 * sorted.length) - 1] ?? NaN,
        frames: frames.length,
        duringDrag,
        settledMs: drawnR === r ? drawnAt - end : NaN,
      };
    }, 3000);
  } finally {
    await page.close();
  }
}

const ms = (v: number) => `${v.toFixed(0)} ms`;

/** The lab's line: its ratio to bare three.js beside the budget. */
function labCheck(m: { lab: number; three: number }): [boolean, string] {
  return [
    m.lab / m.three <= BUDGET.lab,
    `lab alone vs bare three.js: ${(m.lab / m.three).toFixed(2)}× (${ms(m.lab)} vs ${ms(m.three)}; budget ≤ ${BUDGET.lab}×)`,
  ];
}

/** The lab's ratio split at its own three materials drawn in an empty page (floors/lab-shaders.ts). */
function labSplit(m: { lab: number; three: number; labShaders: number }): string {
  const x = (a: number, b: number) => `${(a / b).toFixed(2)}×`;
  return `      split: the lab's three materials alone in an empty page ${ms(m.labShaders)}, ${x(m.labShaders, m.three)} bare three.js (the shaders); the lab ${x(m.lab, m.labShaders)} that (the rest of its page)`;
}

/** The first figure's line: the article's time to it against its time alone in the embed page, beside the budget. */
function firstCheck(m: { article: number; alone: number }, first: string): [boolean, string] {
  return [
    m.article / m.alone <= BUDGET.first,
    `the article's first figure (${first}) vs it alone in the embed page: ${(m.article / m.alone).toFixed(2)}× (${ms(m.article)} vs ${ms(m.alone)}; budget ≤ ${BUDGET.first}×)`,
  ];
}

/** Figure 5's line: its ratio to Plotly's bare surface beside the budget. */
function surfaceCheck(m: { surface: number; plotly: number }): [boolean, string] {
  return [
    m.surface / m.plotly <= BUDGET.surface,
    `Figure 5 alone vs Plotly's bare surface: ${(m.surface / m.plotly).toFixed(2)}× (${ms(m.surface)} vs ${ms(m.plotly)}; budget ≤ ${BUDGET.surface}×)`,
  ];
}

/** Figure 5's ratio split at its own trace and layout drawn by Plotly in an empty page (floors/figure5-plotly.ts). */
function surfaceSplit(m: { surface: number; plotly: number; figure5Plotly: number }): string {
  const x = (a: number, b: number) => `${(a / b).toFixed(2)}×`;
  return `      split: Figure 5's own trace and layout in an empty page ${ms(m.figure5Plotly)}, ${x(m.figure5Plotly, m.plotly)} Plotly's bare surface (the figure's content); Figure 5 ${x(m.surface, m.figure5Plotly)} that (the rest of its page)`;
}

/** Prints each check's verdict; returns whether all passed. */
function verdicts(checks: [boolean, string][]): boolean {
  for (const [pass, text] of checks) console.log(`${pass ? 'PASS' : 'FAIL'}  ${text}`);
  return checks.every(([pass]) => pass);
}

/**
 * Times only the lab (`lab`) or Figure 5 (`surface`) against its floor and prints its split, or the
 * article's first figure against it alone (`first`); returns whether it held its budget.
 */
export async function benchOneFloor(which: 'lab' | 'surface' | 'first' | 'parts'): Promise<boolean> {
  if (which === 'first')
    return withSite(async (site, browser) => {
      const { first, pages } = await firstPages(site, browser.context);
      const pass = verdicts([firstCheck(await medians(pages), first)]);
      console.log(`      on screen = ready + the next frame, medians of ${RUNS} interleaved loads`);
      return pass;
    });
  const floors = await serveFloors();
  try {
    return await withSite(async (site, browser) => {
      let pass: boolean;
      if (which === 'parts') {
        const m: Record<string, number> = await medians(
          await surfaceParts(site, floors.url, browser.context),
        );
        const bare = m.plotly ?? NaN;
        const x = (k: string) => `${ms(m[k] ?? NaN)} (${((m[k] ?? NaN) / bare).toFixed(2)}× bare)`;
        console.log(
          `Figure 5's own trace and layout in an empty page: ${x('all')}; Plotly's bare trace ${ms(bare)}`,
        );
        for (const p of FIGURE5_PARTS) console.log(`  without ${p}: ${x(p)}`);
        console.log(`  without all of them: ${x('none')}`);
        pass = true;
      } else if (which === 'lab') {
        const m = await medians(await labPages(site, floors.url, browser.context));
        pass = verdicts([labCheck(m)]);
        console.log(labSplit(m));
      } else {
        const m = await medians(await surfacePages(site, floors.url, browser.context));
        pass = verdicts([surfaceCheck(m)]);
        console.log(surfaceSplit(m));
      }
      console.log(`      on screen = ready + the next frame, medians of ${RUNS} interleaved loads`);
      return pass;
    });
  } finally {
    await floors.close();
  }
}

/** Runs the floors benchmark and prints it; returns whether every ratio held its budget. */
export async function benchFloors(): Promise<boolean> {
  const floors = await serveFloors();
  try {
    return await withSite(async (site, browser) => {
      const { m, first } = await loads(site, floors.url, browser.context);
      const d = await drag(site, browser.context);
      const checks: [boolean, string][] = [
        labCheck(m),
        firstCheck(m, first),
        surfaceCheck(m),
        [
          d.max <= BUDGET.dragMs,
          `longest frame dragging r for 3 s with Figure 5 on screen: ${ms(d.max)} (p95 ${ms(d.p95)}, ${d.frames} frames; budget ≤ ${BUDGET.dragMs} ms)`,
        ],
      ];
      const pass = verdicts(checks);
      console.log(labSplit(m));
      console.log(surfaceSplit(m));
      console.log(
        `      on screen = ready + the next frame, medians of ${RUNS} interleaved loads; Figure 5 redrew ${d.duringDrag} times during the drag and drew the final r ${ms(d.settledMs)} after it`,
      );
      return pass;
    });
  } finally {
    await floors.close();
  }
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const only = process.argv[2];
  if (only !== undefined && only !== 'lab' && only !== 'surface' && only !== 'first' && only !== 'parts')
    throw new Error(`floors.ts: unknown argument ${only} (lab, surface, first, parts, or none for all)`);
  process.exitCode = (await (only === undefined ? benchFloors() : benchOneFloor(only))) ? 0 : 1;
}
