/**
 * Figure 5 ("Pixel Errors When N Is Not Coplanar"): the error Y over all normals as a Plotly surface or a
 * heatmap, linked to the spheres through the hover channel. Holds its shell, surface cache and drawing.
 */
import type { PlotlyEvent, PlotlyGraphDiv, PlotlyStatic } from 'plotly.js/lib/core';
import type { FigureView, MountFigure } from '../figures/contract.ts';
import type { ErrorSurface } from '../math/index.ts';
import type { State } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { getHover, onHover, setHover, type HoverNormal } from '../ui/hover.ts';
import { errorMessage, fmt } from '../ui/format.ts';
import { showMessage } from '../ui/message.ts';
import { updatingMark } from '../ui/figure-shell.ts';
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
import {
  keepRestorable,
  loadPlotly3d,
  loadPlotlyHeatmap,
  plotConfig,
  plotColors,
  purgePlot,
} from './plotly.ts';
import { compactLayout, compactTraces } from './plot-layout.ts';
import { isCompact, plotShell, settlePacing } from './plot-shell.ts';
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
 * move to a worker; computing the surface takes 1–3 ms), one long frame: so while a slider is dragged the
 * surface waits until it settles (settlePacing), marked as updating, and the spheres keep every frame.
 */

/** Figure 5's settings from the page state. */
function surfaceParams(s: Readonly<State>): SurfaceParams {
  return { le: s.le, r: s.r, f: s.f, cutoff: s.cutoff };
}

/** The readout line for a hovered normal: φ, θ, N, ρ, ν and Y from the math module. */
function readoutText(h: HoverNormal, p: SurfaceParams): string {
  const { n, rhoDeg, nuDeg } = normalInfo(h.phiDeg, h.thetaDeg, p.le);
  const where = {
    sphere: 'on a sphere',
    surface: 'on Figure 5',
    table: 'in Table 3',
    figure4: 'on Figure 4',
  }[h.source];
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

/** Figure 5's elements: the plot shell (plot-shell.ts) with a toolbar holding the view toggle. */
function figure5Shell(root: HTMLElement, fixed: Kind | undefined, webgl: boolean) {
  const shell = plotShell(root, 'figure5');
  const gd = shell.graphs[0] as unknown as PlotlyGraphDiv;
  const toolbar = document.createElement('div');
  toolbar.className = 'plot-toolbar';
  const toggle = document.createElement('button');
  toggle.type = 'button';
  toggle.className = 'plot-toggle';
  if (!fixed) toolbar.append(toggle);
  shell.figure.prepend(toolbar);
  shell.status.textContent = 'Hover the plot or a sphere to read a normal’s φ, θ, N, ρ, ν and Y.';
  if (!webgl && fixed !== 'heatmap') {
    showMessage(
      toolbar,
      'WebGL is not available in this browser, so Figure 5 is drawn as a 2-D heatmap instead of a 3-D surface.',
      'figure-note',
    );
    toggle.disabled = true;
  }
  return { ...shell, gd, toggle };
}
type Figure5Shell = ReturnType<typeof figure5Shell>;

/** The traces' numbers for a state, recomputed only when a setting they depend on changed. */
function surfaceCache(): (p: SurfaceParams, marker: HoverNormal | null) => Figure5Data {
  let surface: ErrorSurface | undefined;
  let arrays: { key: string; x: number[]; y: number[]; z: number[][] } | null = null;
  let hoverData: { le: number; rows: number[][][]; transposed: number[][][] } | null = null;
  return (p, marker) => {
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
}

/** Publishes a hovered point of the plot on the hover channel (for the spheres). */
function publishHover(e: PlotlyEvent): void {
  const pt = e.points?.[0];
  const at = pt && onSurface(Number(pt.x), Number(pt.y));
  if (at) setHover({ ...at, source: 'surface' });
}

/**
 * Figure 5's drawing: one Plotly.react of the state's view (surface or heatmap), then data-revision and a
 * `figure-drawn` event whose detail holds the revision, the view, the settings and the timings.
 */
function figure5Drawing(ui: Figure5Shell, store: Store, kindOf: (s: Readonly<State>) => Kind) {
  const dataFor = surfaceCache();
  let Plotly: PlotlyStatic | null = null,
    drawnKind: Kind | null = null,
    drawnNarrow = false,
    drawnCompact = false,
    revision = 0;
  const d = {
    marker: null as HoverNormal | null,
    // A phone's column (under NARROW_PX): the colour bar below, the camera further back (figure5-traces.ts).
    isNarrow: () => ui.gd.clientWidth > 0 && ui.gd.clientWidth < NARROW_PX,
    /** Whether the drawn surface was laid out for the other side of NARROW_PX, the heatmap of COMPACT_BELOW. */
    stale: () => (drawnKind === 'surface' ? d.isNarrow() !== drawnNarrow : isCompact(ui.gd) !== drawnCompact),
    purge: () => void (Plotly && purgePlot(Plotly, ui.gd)),
    async draw() {
      const t0 = performance.now();
      const s = store.get();
      const kind = kindOf(s),
        p = surfaceParams(s);
      const data = dataFor(p, d.marker);
      const computeMs = performance.now() - t0;
      const colors = plotColors(ui.figure);
      Plotly = kind === 'surface' ? await loadPlotly3d() : await loadPlotlyHeatmap();
      // Switching views frees the other view's WebGL context at once.
      if (drawnKind !== null && drawnKind !== kind) purgePlot(Plotly, ui.gd);
      drawnNarrow = d.isNarrow();
      drawnCompact = isCompact(ui.gd);
      const traces =
        kind === 'surface'
          ? surfaceTraces(data, drawnNarrow)
          : compactTraces(heatmapTraces(data), ui.gd.clientWidth, ui.gd.clientHeight);
      const layout =
        kind === 'surface'
          ? surfaceLayout(data, colors, drawnNarrow)
          : compactLayout(heatmapLayout(colors), ui.gd.clientWidth, ui.gd.clientHeight);
      ui.gd.classList.toggle('plot-graph-2d', kind === 'heatmap');
      // The text first, so that Plotly sizes the plot to the space the text leaves (embedded figures).
      ui.toggle.textContent = kind === 'surface' ? 'Show as a 2-D heatmap' : 'Show as a 3-D surface';
      ui.caption.textContent = captionText(p, data.extreme);
      const t1 = performance.now();
      await Plotly.react(ui.gd, traces, layout, plotConfig());
      const t2 = performance.now();
      if (drawnKind !== kind) {
        ui.gd.on('plotly_hover', publishHover);
        ui.gd.on('plotly_unhover', () => setHover(null));
      }
      drawnKind = kind;
      ui.figure.dataset.view = kind;
      await nextFrame();
      const timing = { computeMs, reactMs: t2 - t1, frameMs: performance.now() - t2 };
      ui.figure.dataset.revision = String(++revision);
      const detail = { revision, kind, ...p, ...timing };
      ui.figure.dispatchEvent(new CustomEvent('figure-drawn', { bubbles: true, detail }));
    },
  };
  return d;
}

/**
 * The readout follows the hover channel; a normal hovered elsewhere (a sphere, Figure 4, a Table 3 cell) is
 * marked on the plot, unless it was found for another [L,E] (a Table 3 column's): then it is no point of this
 * surface.
 */
function followHover(
  ui: Figure5Shell,
  store: Store,
  drawing: { marker: HoverNormal | null },
  redraw: () => void,
) {
  const here = (h: HoverNormal | null): h is HoverNormal =>
    h !== null && (h.leDeg === undefined || h.leDeg === store.get().le);
  const stop = onHover((h) => {
    if (here(h)) ui.status.textContent = readoutText(h, surfaceParams(store.get()));
    if (h?.source === 'surface') return;
    const next = here(h) && onSurface(h.phiDeg, h.thetaDeg) ? h : null;
    if (next === null && drawing.marker === null) return;
    drawing.marker = next;
    redraw();
  });
  const initial = getHover();
  if (here(initial) && initial.source !== 'surface')
    drawing.marker = onSurface(initial.phiDeg, initial.thetaDeg) && initial;
  return stop;
}

/** Mounts Figure 5 into `root`; `fixed` = 'heatmap' draws only the 2-D view (fig=heatmap). */
async function mount(root: HTMLElement, store: Store, fixed?: Kind): Promise<FigureView> {
  const webgl = hasWebGL();
  const ui = figure5Shell(root, fixed, webgl);
  const drawing = figure5Drawing(ui, store, (s) => fixed ?? (webgl ? s.view : 'heatmap'));
  let failed = false;
  const runner = createRedrawRunner(
    () => drawing.draw(),
    (err) => {
      if (failed) return;
      failed = true;
      drawing.purge();
      ui.gd.replaceChildren();
      showMessage(ui.gd, `Figure 5 could not be drawn: ${errorMessage(err)}`);
      runner.dispose();
    },
    settlePacing(updatingMark(ui.figure)),
  );
  // The figure redraws when its size crosses NARROW_PX or COMPACT_BELOW, as a phone turns or a frame resizes.
  const widths = new ResizeObserver(() => {
    if (drawing.stale()) runner.request();
  });
  widths.observe(ui.gd);
  const stopHover = followHover(ui, store, drawing, () => runner.request());
  const stopKeep = keepRestorable(ui.gd);
  ui.toggle.addEventListener('click', () => {
    store.set({ view: store.get().view === 'surface' ? 'heatmap' : 'surface' });
  });
  runner.request();
  await runner.idle();
  let disposed = false;
  return {
    update() {
      if (!disposed) runner.request();
    },
    idle: () => runner.idle(),
    dispose() {
      if (disposed) return;
      disposed = true;
      widths.disconnect();
      runner.dispose();
      stopHover();
      stopKeep();
      drawing.purge();
      ui.figure.remove();
    },
  };
}

/** fig=surface: Figure 5 as a 3-D surface (or the heatmap when view=heatmap or without WebGL). */
export const mountFigure5: MountFigure = (root, store) => mount(root, store);

/** fig=heatmap: Figure 5 as a 2-D heatmap with contours. */
export const mountHeatmap: MountFigure = (root, store) => mount(root, store, 'heatmap');
