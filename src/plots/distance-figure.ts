/**
 * fig=distance ("Finite eyes and lights"; the paper's remark after eq. 12): the largest |Y| against the
 * distance of the eye and of a point light, and Figure 5's surface with the eye at a finite distance.
 */
import type { Layout, PlotlyStatic, Trace } from 'plotly.js/lib/core';
import type { FigureView, MountFigure } from '../figures/contract.ts';
import type { ParamName } from '../state/params.ts';
import { errorMessage } from '../ui/format.ts';
import { updatingMark } from '../ui/figure-shell.ts';
import { showMessage } from '../ui/message.ts';
import { Cancelled, createCompute } from './beyond-compute.ts';
import { axis, COLORS, panelTitle } from './plot-layout.ts';
import { plotShell, reactFitted, settlePacing } from './plot-shell.ts';
import {
  finiteParams,
  SWEEP,
  type FiniteSurface,
  type FiniteSurfaceParams,
  type SweepCurve,
} from './distance-data.ts';
import { COLORBAR, COLORSCALE, extremeMarker, heatmapLayout, Z_RANGE } from './figure5-traces.ts';
import { createRedrawRunner } from './redraw-runner.ts';
import { loadPlotlyHeatmap, plotColors, purgePlot, type PlotColors } from './plotly.ts';
import { fmt } from '../ui/format.ts';

/** The settings that change the sweeps (the others change only what is drawn over them). */
const SWEEP_PARAMS: readonly ParamName[] = ['le', 'r', 'f', 'cutoff'];

/** The two sweeps; they nearly coincide (Y is symmetric in L and E), so the eye's is wide and pale under the light's. */
const VARY = {
  eye: {
    name: 'eye at d, light directional',
    line: { color: COLORS[2], width: 6 },
    marker: { color: COLORS[2], size: 9 },
    opacity: 0.55,
  },
  light: {
    name: 'point light at d, eye at infinity',
    line: { color: COLORS[0], width: 2, dash: 'dot' },
    marker: { color: COLORS[0], size: 5 },
    opacity: 1,
  },
} as const;

/** One sweep's curve, hovered with the signed extreme and where it lies. */
function sweepTrace(c: SweepCurve): Trace {
  const v = VARY[c.vary];
  return {
    type: 'scatter',
    mode: 'lines+markers',
    name: v.name,
    x: c.d,
    y: c.value,
    customdata: c.signed.map((y, k) => [y, c.phiDeg[k], c.thetaDeg[k]]),
    line: v.line,
    marker: v.marker,
    opacity: v.opacity,
    hovertemplate:
      `${v.name}<br>d = %{x:.2f}: Y = %{customdata[0]:.2f} at φ = %{customdata[1]:.1f}°, ` +
      'θ = %{customdata[2]:.1f}°<extra></extra>',
  };
}

/** The sweep plot: the curves computed so far, the value at infinity, and the page's distances marked. */
function sweepFigure(
  curves: SweepCurve[],
  p: FiniteSurfaceParams,
  colors: PlotColors,
): { traces: Trace[]; layout: Layout } {
  const inf = curves[0]?.atInfinity;
  const traces: Trace[] = curves.map(sweepTrace);
  if (inf) {
    traces.push({
      type: 'scatter',
      mode: 'lines',
      name: 'both at infinity (Table 3)',
      x: [SWEEP.dMin, SWEEP.dMax],
      y: [Math.abs(inf.value), Math.abs(inf.value)],
      line: { color: colors.text, width: 1.5, dash: 'dash' },
      hovertemplate: `at infinity: Y = ${fmt(inf.value, 2)}<extra></extra>`,
    });
  }
  const marks = [{ d: p.eyeDist, label: `eye d = ${p.eyeDist}` }];
  if (p.lightDist !== Infinity) marks.push({ d: p.lightDist, label: `light d = ${p.lightDist}` });
  return {
    traces,
    layout: {
      margin: { l: 55, r: 10, t: 10, b: 10 },
      paper_bgcolor: 'rgba(0,0,0,0)',
      plot_bgcolor: 'rgba(0,0,0,0)',
      font: { color: colors.text, size: 12 },
      hovermode: 'closest',
      // Above the plot (Plotly widens the top margin to fit): nothing is lost below the axis when an
      // embedding frame is short, and no curve runs under it.
      legend: { orientation: 'h', x: 0, xanchor: 'left', y: 1.02, yanchor: 'bottom', font: { size: 11 } },
      xaxis: axis('distance d from the sphere’s centre', colors, {
        type: 'log',
        range: [Math.log10(SWEEP.dMin), Math.log10(SWEEP.dMax)],
        tickvals: [2, 3, 5, 10, 20, 50],
      }),
      yaxis: axis('largest |Y| (pixel levels)', colors, { rangemode: 'tozero' }),
      shapes: marks.map((m) => ({
        type: 'line',
        xref: 'x',
        yref: 'paper',
        x0: m.d,
        x1: m.d,
        y0: 0,
        y1: 1,
        line: { color: colors.grid, width: 2 },
      })),
      annotations: marks.map((m, k) => ({
        text: m.label,
        x: Math.log10(m.d),
        xref: 'x',
        yref: 'paper',
        y: 0.02 + 0.08 * k,
        yanchor: 'bottom',
        xanchor: 'left',
        showarrow: false,
        font: { size: 11 },
      })),
    },
  };
}

/** Which finite scene the surface shows, in words. */
function sceneText(p: FiniteSurfaceParams): string {
  const light = p.lightDist === Infinity ? 'light directional' : `point light at d = ${p.lightDist}`;
  return `eye at d = ${p.eyeDist}, ${light}`;
}

/** The heatmap of Y for the finite scene, with its extreme marked. */
function surfaceFigure(
  sf: FiniteSurface,
  p: FiniteSurfaceParams,
  colors: PlotColors,
): { traces: Trace[]; layout: Layout } {
  const e = sf.extreme;
  const base = heatmapLayout(colors);
  return {
    traces: [
      {
        type: 'heatmap',
        name: 'Y',
        x: sf.x,
        y: sf.y,
        z: sf.z,
        colorscale: COLORSCALE,
        ...Z_RANGE,
        colorbar: COLORBAR,
        hovertemplate: 'φ = %{x:.0f}°, θ = %{y:.0f}°<br>Y = %{z:.3f} pixel levels<extra></extra>',
      },
      extremeMarker(e, 'maxPixelErrorFinite'),
    ],
    layout: {
      ...base,
      uirevision: 'distance-2d',
      margin: { l: 60, r: 10, t: 30, b: 50 },
      annotations: [panelTitle(1, `Y with the ${sceneText(p)}`)],
    },
  };
}

/** Computes the finite surface for `p` in the background and draws it in `gd`. */
async function drawFiniteSurface(
  P: PlotlyStatic,
  gd: HTMLElement,
  surfaces: ReturnType<typeof createCompute>,
  p: FiniteSurfaceParams,
  figure: HTMLElement,
): Promise<void> {
  const sf = await surfaces.run('finiteSurface', p);
  const { traces, layout } = surfaceFigure(sf, p, plotColors(figure));
  await reactFitted(P, gd, traces, layout);
}

/** The figure's caption: what each panel shows. */
const CAPTION =
  'Top: the largest |Y| over the normals the eye sees (maxErrorAgainstDistance) with the eye at distance ' +
  'd from the centre of the unit sphere and the light directional, and with a point light at d and the ' +
  'eye at infinity; the dashed line is the value with both at infinity (Table 3). Y is symmetric in L and ' +
  'E, so the two curves coincide except where the eye’s horizon (N_z < 1/d) hides the peak. Bottom: Figure 5’s ' +
  'error surface with the eye at the page’s eye distance (and the point light, when the page has one); ' +
  'normals the eye cannot see (N_z < 1/d) are left at 0. Both are computed in the background.';

/** The figure's shell: the sweep, the status line, the surface, the caption, and one "updating" mark for both graphs. */
function distanceShell(root: HTMLElement) {
  const shell = plotShell(root, 'distance-figure', ['distance-sweep', 'distance-surface']);
  const [sweepGd, surfaceGd] = shell.graphs as [HTMLElement, HTMLElement];
  surfaceGd.before(shell.status);
  shell.caption.textContent = CAPTION;
  return { shell, sweepGd, surfaceGd, mark: updatingMark(shell.figure) };
}

/** fig=distance: the largest error against d for the eye and for a point light, and the finite surface. */
export const mountDistance: MountFigure = async (root, store): Promise<FigureView> => {
  const { shell, sweepGd, surfaceGd, mark } = distanceShell(root);
  const [sweeps, surfaces] = [createCompute(), createCompute()];
  let Plotly: PlotlyStatic | null = null,
    sweepKey = '',
    curves: SweepCurve[] = [],
    revision = 0,
    sweeping = false,
    failed = false;
  const load = async () => (Plotly ??= await loadPlotlyHeatmap());

  const drawSweep = async () => {
    const P = await load();
    const p = finiteParams(store.get());
    const key = `${p.le}|${p.r}|${p.f}|${p.cutoff}`;
    const react = () => {
      const { traces, layout } = sweepFigure(curves, p, plotColors(shell.figure));
      return reactFitted(P, sweepGd, traces, layout);
    };
    if (key !== sweepKey) {
      curves = [];
      sweeping = true;
      const t0 = performance.now();
      try {
        for (const vary of ['eye', 'light'] as const) {
          shell.status.textContent = `Computing the largest error at ${SWEEP.count} distances (${VARY[vary].name})…`;
          curves.push(
            await sweeps.run('distanceSweep', { le: p.le, r: p.r, f: p.f, cutoff: p.cutoff, vary }),
          );
          await react();
        }
      } finally {
        sweeping = false;
      }
      sweepKey = key;
      shell.figure.dataset.sweepMs = String(Math.round(performance.now() - t0));
      const inf = curves[0]?.atInfinity.value ?? 0;
      shell.status.textContent = `With both at infinity the largest |Y| is ${fmt(Math.abs(inf), 2)} levels.`;
    } else await react();
    shell.figure.dataset.revision = String(++revision);
  };

  const drawSurface = async () => {
    await drawFiniteSurface(await load(), surfaceGd, surfaces, finiteParams(store.get()), shell.figure);
    shell.figure.dataset.surfaceRevision = String(++revision);
  };

  const onError = (err: unknown) => {
    if (err instanceof Cancelled || failed) return;
    failed = true;
    stop();
    shell.status.textContent = '';
    showMessage(shell.graphs[0] as HTMLElement, `This figure could not be drawn: ${errorMessage(err)}`);
  };
  const sweepRunner = createRedrawRunner(drawSweep, onError, settlePacing(mark));
  const surfaceRunner = createRedrawRunner(drawSurface, onError, settlePacing(mark));
  /** Stops both runners and frees the plots. */
  const stop = () => {
    for (const r of [sweepRunner, surfaceRunner]) r.dispose();
    if (Plotly) for (const gd of shell.graphs) purgePlot(Plotly, gd);
  };
  const idle = () => Promise.all([sweepRunner.idle(), surfaceRunner.idle()]).then(() => undefined);
  [sweepRunner, surfaceRunner].forEach((r) => r.request());
  await idle();
  return {
    update(_s, changed) {
      // A sweep of stale settings is stopped; the runner then starts one of the newest.
      if (sweeping && SWEEP_PARAMS.some((n) => changed.has(n))) sweeps.cancel();
      sweepRunner.request();
      surfaces.cancel();
      surfaceRunner.request();
    },
    idle,
    dispose() {
      stop();
      [sweeps, surfaces].forEach((c) => c.dispose());
      shell.figure.remove();
    },
  };
};
