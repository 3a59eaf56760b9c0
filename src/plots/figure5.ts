/**
 * Figure 5 (section "Pixel Errors When N Is Not Coplanar"): the error Y over all normals as a Plotly
 * surface, or as a heatmap one click away, following the page's one store ([L,E], r, f, N·L cut-off)
 * and linked to the spheres through the hover channel. Every update is a Plotly.react, merged while one
 * is in flight; after each drawn update the figure element gets data-revision and a `figure-drawn` event
 * whose detail holds the revision, the view, the settings drawn and how long computing, Plotly.react and
 * the next frame took (for tests and the benchmark).
 */
import type { PlotlyEvent, PlotlyGraphDiv, PlotlyStatic } from 'plotly.js/lib/core';
import type { FigureView, MountFigure } from '../figures/contract.ts';
import type { ErrorSurface } from '../math/index.ts';
import type { State } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { getHover, onHover, setHover, type HoverNormal } from '../ui/hover.ts';
import { errorMessage, fmt } from '../ui/format.ts';
import { showMessage } from '../ui/message.ts';
import {
  extremeLabel,
  heatmapLayout,
  heatmapTraces,
  surfaceLayout,
  surfaceTraces,
  type Figure5Data,
} from './figure5-traces.ts';
import { createRedrawRunner } from './redraw-runner.ts';
import { hasWebGL } from '../ui/webgl.ts';
// Plotly's WebGL scene draws on the next animation frame, after Plotly.react resolves (none comes off screen).
import { nextFrame } from '../ui/next-frame.ts';
import { loadPlotly, loadPlotly3d, plotConfig, plotColors, purgePlot } from './plotly.ts';
import {
  computeSurface,
  errorAt,
  hoverCustomdata,
  normalInfo,
  onSurface,
  surfaceArrays,
  surfaceExtreme,
  transpose,
  type SurfaceParams,
} from './surface-data.ts';
import './plots.css';

type Kind = 'surface' | 'heatmap';

/** Below this width (CSS px) Figure 5's 3-D view is laid out for a phone's column. */
const NARROW_PX = 480;

/**
 * A surface redraw costs a few hundred ms of main-thread time on software WebGL (Plotly's GL work cannot
 * move to a worker; computing the surface takes 1–3 ms). So while a slider is dragged the surface redraws
 * when it pauses for 150 ms, or every 750 ms, and the spheres keep the frames in between.
 */
const PACING = { quietMs: 150, maxWaitMs: 750 };

/** Figure 5's settings from the page state. */
function surfaceParams(s: Readonly<State>): SurfaceParams {
  return { le: s.le, r: s.r, f: s.f, cutoff: s.cutoff };
}

/** The readout line for a hovered normal: φ, θ, N, ρ, ν and Y from the math module. */
function readoutText(h: HoverNormal, p: SurfaceParams): string {
  const { n, rhoDeg, nuDeg } = normalInfo(h.phiDeg, h.thetaDeg, p.le);
  const where = h.source === 'sphere' ? 'on a sphere' : 'on Figure 5';
  return (
    `Hovered ${where}: φ = ${fmt(h.phiDeg, 1)}°, θ = ${fmt(h.thetaDeg, 1)}°, ` +
    `N = [${n.map((c) => fmt(c, 3)).join(', ')}], ρ = ${fmt(rhoDeg, 2)}°, ν = ${fmt(nuDeg, 2)}°, ` +
    `Y = ${fmt(errorAt(h.phiDeg, h.thetaDeg, p), 3)}`
  );
}

/** The caption: the formula and the settings drawn, and the extreme from maxPixelError. */
function captionText(p: SurfaceParams, extreme: Figure5Data['extreme']): string {
  return (
    `Figure 5. Pixel errors Y = 255((R·E)^r − (N·H)^(f·r)) over the normals N(φ, θ), for ` +
    `[L,E] = ${p.le}°, r = ${p.r}, f = ${p.f} (n = ${fmt(p.f * p.r, 2)}), ` +
    `${p.cutoff ? 'with' : 'no'} N·L ≤ 0 cut-off. Blue: N.H brighter; red: R.E brighter. ` +
    `The marked extreme (maxPixelError): ${extremeLabel(extreme)}.`
  );
}

/** Mounts Figure 5 into `root`; `fixed` = 'heatmap' draws only the 2-D view (fig=heatmap). */
async function mount(root: HTMLElement, store: Store, fixed?: Kind): Promise<FigureView> {
  const webgl = hasWebGL();
  const figure = document.createElement('figure');
  figure.className = 'plot-figure figure5';
  const toolbar = document.createElement('div');
  toolbar.className = 'plot-toolbar';
  const toggle = document.createElement('button');
  toggle.type = 'button';
  toggle.className = 'plot-toggle';
  const gd = document.createElement('div') as unknown as PlotlyGraphDiv;
  gd.className = 'plot-graph';
  const readout = document.createElement('p');
  readout.className = 'plot-readout';
  readout.setAttribute('aria-live', 'polite');
  readout.textContent = 'Hover the plot or a sphere to read a normal’s φ, θ, N, ρ, ν and Y.';
  const caption = document.createElement('figcaption');
  if (!fixed) toolbar.append(toggle);
  figure.append(toolbar, gd, readout, caption);
  root.append(figure);
  if (!webgl && fixed !== 'heatmap') {
    showMessage(
      toolbar,
      'WebGL is not available in this browser, so Figure 5 is drawn as a 2-D heatmap instead of a 3-D surface.',
      'figure-note',
    );
    toggle.disabled = true;
  }

  const kindOf = (s: Readonly<State>): Kind => fixed ?? (webgl ? s.view : 'heatmap');
  let Plotly: PlotlyStatic | null = null,
    drawnKind: Kind | null = null;
  let revision = 0;
  let surface: ErrorSurface | undefined;
  let arrays: { key: string; x: number[]; y: number[]; z: number[][] } | null = null;
  let hoverData: { le: number; rows: number[][][]; transposed: number[][][] } | null = null;
  let marker: HoverNormal | null = null;
  let failed = false;

  /** The traces' numbers for `p`, recomputed only when a setting they depend on changed. */
  const dataFor = (p: SurfaceParams): Figure5Data => {
    const key = `${p.le}|${p.r}|${p.f}|${p.cutoff}`;
    if (arrays?.key !== key) {
      surface = computeSurface(p, surface);
      arrays = { key, ...surfaceArrays(surface) };
    }
    if (hoverData?.le !== p.le && surface) {
      const rows = hoverCustomdata(surface, p.le);
      hoverData = { le: p.le, rows, transposed: transpose(rows) };
    }
    return {
      params: p,
      x: arrays.x,
      y: arrays.y,
      z: arrays.z,
      customdata: hoverData?.rows ?? [],
      customdataT: hoverData?.transposed ?? [],
      extreme: surfaceExtreme(p),
      marker: marker && { ...marker, y: errorAt(marker.phiDeg, marker.thetaDeg, p) },
    };
  };

  // A phone's column (under NARROW_PX): the colour bar below, the camera further back (figure5-traces.ts);
  // the figure redraws when its width crosses that, as a phone turns or an embedding frame resizes.
  const isNarrow = () => gd.clientWidth > 0 && gd.clientWidth < NARROW_PX;
  let drawnNarrow = false;
  const widths = new ResizeObserver(() => {
    if (drawnKind === 'surface' && isNarrow() !== drawnNarrow) runner.request();
  });
  widths.observe(gd);

  const publish = (e: PlotlyEvent) => {
    const pt = e.points?.[0];
    const at = pt && onSurface(Number(pt.x), Number(pt.y));
    if (at) setHover({ ...at, source: 'surface' });
  };

  const draw = async () => {
    const t0 = performance.now();
    const s = store.get();
    const kind = kindOf(s),
      p = surfaceParams(s);
    const d = dataFor(p);
    const computeMs = performance.now() - t0;
    const colors = plotColors(figure);
    Plotly = kind === 'surface' ? await loadPlotly3d() : (Plotly ?? (await loadPlotly()));
    // Switching views frees the other view's WebGL context at once.
    if (drawnKind !== null && drawnKind !== kind) purgePlot(Plotly, gd);
    const narrow = isNarrow();
    drawnNarrow = narrow;
    const traces = kind === 'surface' ? surfaceTraces(d, narrow) : heatmapTraces(d);
    const layout = kind === 'surface' ? surfaceLayout(d, colors, narrow) : heatmapLayout(colors);
    gd.classList.toggle('plot-graph-2d', kind === 'heatmap');
    // The text first, so that Plotly sizes the plot to the space the text leaves (embedded figures).
    toggle.textContent = kind === 'surface' ? 'Show as a 2-D heatmap' : 'Show as a 3-D surface';
    caption.textContent = captionText(p, d.extreme);
    const t1 = performance.now();
    await Plotly.react(gd, traces, layout, plotConfig());
    const t2 = performance.now();
    if (drawnKind !== kind) {
      gd.on('plotly_hover', publish);
      gd.on('plotly_unhover', () => setHover(null));
    }
    drawnKind = kind;
    figure.dataset.view = kind;
    await nextFrame();
    const timing = { computeMs, reactMs: t2 - t1, frameMs: performance.now() - t2 };
    figure.dataset.revision = String(++revision);
    figure.dispatchEvent(
      new CustomEvent('figure-drawn', { bubbles: true, detail: { revision, kind, ...p, ...timing } }),
    );
  };

  const runner = createRedrawRunner(
    draw,
    (err) => {
      if (failed) return;
      failed = true;
      if (Plotly) purgePlot(Plotly, gd);
      gd.replaceChildren();
      showMessage(gd, `Figure 5 could not be drawn: ${errorMessage(err)}`);
      runner.dispose();
    },
    PACING,
  );

  const showReadout = (h: HoverNormal | null) => {
    if (h) readout.textContent = readoutText(h, surfaceParams(store.get()));
  };
  const stopHover = onHover((h) => {
    showReadout(h);
    if (h?.source === 'surface') return;
    const next = h && onSurface(h.phiDeg, h.thetaDeg) ? h : null;
    if (next === null && marker === null) return;
    marker = next;
    runner.request();
  });
  const initial = getHover();
  if (initial?.source === 'sphere') marker = onSurface(initial.phiDeg, initial.thetaDeg) && initial;
  toggle.addEventListener('click', () => {
    store.set({ view: store.get().view === 'surface' ? 'heatmap' : 'surface' });
  });

  runner.request();
  await runner.idle();
  let disposed = false;
  return {
    update() {
      if (!disposed) runner.request();
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      widths.disconnect();
      runner.dispose();
      stopHover();
      if (Plotly) purgePlot(Plotly, gd);
      figure.remove();
    },
  };
}

/** fig=surface: Figure 5 as a 3-D surface (or the heatmap when view=heatmap or without WebGL). */
export const mountFigure5: MountFigure = (root, store) => mount(root, store);

/** fig=heatmap: Figure 5 as a 2-D heatmap with contours. */
export const mountHeatmap: MountFigure = (root, store) => mount(root, store, 'heatmap');
