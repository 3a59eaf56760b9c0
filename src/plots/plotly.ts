/**
 * Plotly for the plots, loaded lazily so the spheres draw first: the site's one Plotly (plotly-bundle.ts:
 * the core and its scatter), with the heatmap and contour traces, or the 3-D surface, registered into it
 * only when a figure draws one. Also one shared configuration, the freeing of a graph div's WebGL contexts,
 * and keeping them restorable after a loss.
 */
import type { PlotlyStatic } from 'plotly.js/lib/core';

let loading: Promise<PlotlyStatic> | null = null;
const withTraces = new Map<string, Promise<PlotlyStatic>>();

/** The Plotly bundle (the core and its scatter: the curves), imported on first use and shared by the page. */
export function loadPlotly(): Promise<PlotlyStatic> {
  loading ??= import('./plotly-bundle.ts').then((m) => m.default);
  return loading;
}

/** The same Plotly with the traces of module `name` registered (once), imported by `load`. */
function loadWith(name: string, load: () => Promise<{ default: object | object[] }>): Promise<PlotlyStatic> {
  let P = withTraces.get(name);
  if (!P) {
    P = Promise.all([loadPlotly(), load()]).then(([plotly, m]) => {
      plotly.register(Array.isArray(m.default) ? m.default : [m.default]);
      return plotly;
    });
    withTraces.set(name, P);
  }
  return P;
}

/** The same Plotly with the heatmap and contour traces registered too (the 2-D maps). */
export function loadPlotlyHeatmap(): Promise<PlotlyStatic> {
  return loadWith('heatmap', () => import('./heatmap-traces.ts'));
}

/** The same Plotly with the 3-D surface trace registered too (Figure 5's 3-D view). */
export function loadPlotly3d(): Promise<PlotlyStatic> {
  return loadWith('surface', () => import('./surface-trace.ts'));
}

/** The pixel ratio Plotly's WebGL scenes draw at here: the screen's, between 1 and 2. */
export function glPixelRatio(): number {
  return Math.min(2, Math.max(1, window.devicePixelRatio || 1));
}

/** Plotly's options for every plot here: responsive, no logo, no editing, a short toolbar, pixel ratio 1×. */
export function plotConfig(): Record<string, unknown> {
  // The toolbar keeps zoom, reset and download: selection tools a reader has no use for would only add stops
  // to the keyboard's tab order. WebGL is drawn at the screen's pixel ratio (Plotly's default of 2
  // quadruples the pixels on ordinary screens).
  return {
    responsive: true,
    displaylogo: false,
    scrollZoom: false,
    modeBarButtonsToRemove: [
      'select2d',
      'lasso2d',
      'zoomIn2d',
      'zoomOut2d',
      'autoScale2d',
      'pan2d',
      'pan3d',
      'resetCameraLastSave3d',
      'hoverClosest3d',
      'hoverClosestCartesian',
      'hoverCompareCartesian',
      // Plotly 4's share button sends the data to a chart server, which a reader of this page has none of.
      'sendChartToCloud',
    ],
    plotGlPixelRatio: glPixelRatio(),
  };
}

/** Colours of a plot's text and grid lines. */
export interface PlotColors {
  text: string;
  grid: string;
}

/** Text and grid colours for a plot, read from the page's CSS so that light and dark themes both work. */
export function plotColors(el: HTMLElement): PlotColors {
  const text = getComputedStyle(el).color || 'rgb(0, 0, 0)';
  return { text, grid: 'rgba(128, 128, 128, 0.35)' };
}

/** The part of a Plotly 3-D scene (gd._fullLayout.scene._scene) that its recovery from a lost context reads. */
interface GlScene {
  glplot: { contextLost?: boolean; gl?: { isContextLost(): boolean } } | null;
  initializeGLPlot(): boolean;
}

/** The 3-D scenes Plotly has drawn in a graph div. */
function glScenes(gd: HTMLElement): GlScene[] {
  const full = (gd as { _fullLayout?: Record<string, { _scene?: GlScene } | undefined> })._fullLayout;
  const ids = (full?._subplots as { gl3d?: string[] } | undefined)?.gl3d ?? [];
  return ids.flatMap((id) => full?.[id]?._scene ?? []);
}

/** Purges a graph div and frees the WebGL contexts of its canvases at once. */
export function purgePlot(Plotly: PlotlyStatic, gd: HTMLElement): void {
  // Plotly leaves them to the garbage collector, and a browser keeps only about 16 alive. A 3-D scene whose
  // context is lost has a recovery pending, which polls scene.glplot.gl every frame and throws once purge
  // has set glplot to null: such a scene is left a stand-in that ends the poll on its next frame without
  // drawing (Plotly's scene.plot returns at once on a plot whose context was lost).
  const canvases = [...gd.querySelectorAll('canvas')];
  const recovering = glScenes(gd).filter((s) => s.glplot?.contextLost === true);
  Plotly.purge(gd);
  for (const scene of recovering) {
    scene.glplot = { contextLost: true, gl: { isContextLost: () => false } };
    scene.initializeGLPlot = () => true;
  }
  for (const c of canvases) {
    const gl = c.getContext('webgl') ?? c.getContext('webgl2');
    if (gl && !gl.isContextLost()) gl.getExtension('WEBGL_lose_context')?.loseContext();
  }
}

/** Keeps a graph div's WebGL plots restorable after a lost context; returns the function that stops it. */
export function keepRestorable(gd: HTMLElement): () => void {
  // A browser gives a lost context back only if the loss's event was cancelled, which Plotly's 3-D scene
  // does not do (it would wait forever for a context that never returns). With the event cancelled, Plotly
  // redraws the scene by itself, pixel for pixel, once the context is back.
  const lost = (e: Event) => e.preventDefault();
  gd.addEventListener('webglcontextlost', lost, true);
  return () => gd.removeEventListener('webglcontextlost', lost, true);
}
