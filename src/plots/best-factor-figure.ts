/**
 * fig=bestf ("The best factor"; section "Beyond the paper"): f* against [L,E] for r = 10, 40 and
 * 200 beside the paper's f = 4 and the large-r limit 4cos([L,E]/2), and below it the largest |Y| that f*
 * leaves against the one f = 4 leaves. The curves (≈ 0.5 s of bestFactor calls) are computed once per page
 * in a worker; only the marker of the page's [L,E] and r follows the state, computed in a worker too (a
 * 'max' bestFactor search takes up to 20 ms), the one in flight cancelled when the state moves on.
 */
import type { Trace } from 'plotly.js/lib/core';
import type { FigureView, MountFigure } from '../figures/contract.ts';
import { factorRange } from '../math/index.ts';
import type { State } from '../state/params.ts';
import { BEST_F_RS, limitCurve, type BestFactorCurve, type BestFactorPoint } from './best-factor-data.ts';
import { Cancelled, createCompute, type Compute } from './beyond-compute.ts';
import { axis, COLORS, twoPanelLayout } from './plot-layout.ts';
import { plotShell, runPlotFigure } from './plot-shell.ts';
import { plotColors, type PlotColors } from './plotly.ts';
import { fmt } from '../ui/format.ts';

const LIMIT = limitCurve();
/** The curves nearly coincide past r = 40, so each r also has its own marker. */
const SYMBOLS = ['circle', 'square', 'triangle-up'];
const LE_AXIS = { range: [0, 180], tickvals: [0, 30, 60, 90, 120, 150, 180] };

let curves: Promise<BestFactorCurve[]> | null = null;

/** The r = 10, 40, 200 curves, computed once per page in a worker (again after a failure). */
function loadCurves(): Promise<BestFactorCurve[]> {
  if (!curves) {
    const compute = createCompute();
    curves = compute.run('bestFactorCurves', BEST_F_RS).finally(() => compute.dispose());
    curves.catch(() => (curves = null));
  }
  return curves;
}

/** Hover notes where f* is not unique (near [L,E] = 180° every f up to fHigh ties). */
function tieNotes(c: BestFactorCurve): string[] {
  return c.f.map((f, i) => {
    const hi = c.fHigh[i] as number;
    return hi > f * (1 + 1e-6) ? `<br>every f from ${fmt(f, 3)} to ${fmt(hi, 3)} ties` : '';
  });
}

/** The traces of one r: f* on the top panel, the errors of f* (solid) and of f = 4 (dashed) below. */
function curveTraces(c: BestFactorCurve, color: string, symbol: string): Trace[] {
  const group = { legendgroup: `r${c.r}`, line: { color, width: 2 } };
  return [
    {
      type: 'scatter',
      mode: 'lines+markers',
      marker: { size: 6, color, symbol },
      name: `r = ${c.r}`,
      ...group,
      x: c.le,
      y: c.f,
      text: tieNotes(c),
      hovertemplate: `r = ${c.r}, [L,E] = %{x}°: f* = %{y:.3f}%{text}<extra></extra>`,
    },
    {
      type: 'scatter',
      mode: 'lines',
      name: `r = ${c.r}, error with f*`,
      showlegend: false,
      ...group,
      x: c.le,
      y: c.error,
      xaxis: 'x2',
      yaxis: 'y2',
      hovertemplate: `r = ${c.r}, [L,E] = %{x}°: max |Y| = %{y:.2f} with f*<extra></extra>`,
    },
    {
      type: 'scatter',
      mode: 'lines',
      name: `r = ${c.r}, error with f = 4`,
      showlegend: false,
      ...group,
      line: { color, width: 1.5, dash: 'dash' },
      x: c.le,
      y: c.errorF4,
      xaxis: 'x2',
      yaxis: 'y2',
      hovertemplate: `r = ${c.r}, [L,E] = %{x}°: max |Y| = %{y:.2f} with f = 4<extra></extra>`,
    },
  ];
}

/** The paper's f = 4 and the r → ∞ limit (f and its error), and the marker of the page's state. */
function referenceTraces(s: Readonly<State>, p: BestFactorPoint, colors: PlotColors): Trace[] {
  const marker = { color: colors.text, size: 11, symbol: 'diamond', line: { color: colors.text, width: 1 } };
  const limit = { legendgroup: 'limit', line: { color: colors.text, width: 1.5, dash: 'dot' } };
  return [
    {
      type: 'scatter',
      mode: 'lines',
      name: 'f = 4 (the paper)',
      x: [0, 180],
      y: [4, 4],
      line: { color: 'rgb(128,128,128)', width: 1.5, dash: 'dash' },
      hoverinfo: 'skip',
    },
    {
      type: 'scatter',
      mode: 'lines',
      name: 'r → ∞: 4cos([L,E]/2)',
      ...limit,
      x: LIMIT.le,
      y: LIMIT.f,
      hovertemplate: 'r → ∞, [L,E] = %{x}°: f* = %{y:.3f}<extra></extra>',
    },
    {
      type: 'scatter',
      mode: 'lines',
      name: 'r → ∞ error',
      showlegend: false,
      ...limit,
      x: LIMIT.le,
      y: LIMIT.error,
      xaxis: 'x2',
      yaxis: 'y2',
      hovertemplate: 'r → ∞, [L,E] = %{x}°: max |Y| = %{y:.2f} with f*<extra></extra>',
    },
    {
      type: 'scatter',
      mode: 'markers',
      name: `this page: r = ${s.r}`,
      legendgroup: 'state',
      x: [s.le],
      y: [p.f],
      marker,
      hovertemplate: `[L,E] = ${s.le}°, r = ${s.r}: f* = ${fmt(p.f, 3)}<extra></extra>`,
    },
    {
      type: 'scatter',
      mode: 'markers',
      name: 'this page: errors',
      legendgroup: 'state',
      showlegend: false,
      x: [s.le, s.le],
      y: [p.error, p.errorF4],
      xaxis: 'x2',
      yaxis: 'y2',
      marker: { ...marker, symbol: ['diamond', 'diamond-open'] },
      text: ['f*', 'f = 4'],
      hovertemplate: `[L,E] = ${s.le}°, r = ${s.r}: max |Y| = %{y:.2f} with %{text}<extra></extra>`,
    },
  ];
}

/** The status line: the page's f* (and the f that tie with it, or the search's bound) and the two errors. */
function statusText(s: Readonly<State>, p: BestFactorPoint): string {
  const ties = p.fHigh > p.f * (1 + 1e-6) ? ` (every f up to ${fmt(p.fHigh, 3)} ties)` : '';
  const [lowest] = factorRange(s.le);
  const bound =
    p.f <= lowest ? ` (the search's lower bound ${fmt(lowest, 4)}; the best f is at or below it)` : '';
  return (
    `For [L,E] = ${s.le}° and r = ${s.r}: f* = ${fmt(p.f, 3)}${ties || bound}, leaving ${fmt(p.error, 2)} ` +
    `levels where f = 4 leaves ${fmt(p.errorF4, 2)}.`
  );
}

/**
 * The marker's numbers for the store's newest [L,E] and r, from the worker; asks again when a newer state
 * cancelled the search, unless the figure is `gone` (disposed: the Cancelled goes to the runner, which ignores it).
 */
async function markerPoint(
  point: Compute,
  state: () => Readonly<State>,
  gone: () => boolean,
): Promise<{ s: Readonly<State>; p: BestFactorPoint }> {
  for (;;) {
    const s = state();
    try {
      return { s, p: await point.run('bestFactorPoint', { le: s.le, r: s.r }) };
    } catch (err) {
      if (!(err instanceof Cancelled) || gone()) throw err;
    }
  }
}

/** fig=bestf: the best factor against [L,E] and the errors it leaves, with the page's state marked. */
export const mountBestF: MountFigure = async (root, store): Promise<FigureView> => {
  const shell = plotShell(root, 'bestf-figure two-panel-figure');
  shell.caption.textContent =
    'Top: the factor f* that minimises the largest |Y| over all normals (bestFactor) for r = 10, 40 and 200, ' +
    'the paper’s f = 4, and the large-r limit 4cos([L,E]/2). Bottom: the largest |Y| left with f* (solid) ' +
    'and with f = 4 (dashed), and the limit’s. Diamonds: the page’s [L,E] and r. At [L,E] = 180° every f ' +
    'ties (Y = 255 at the grazing normal).';
  shell.status.textContent = 'Computing the curves…';
  const point = createCompute();
  let gone = false;
  const view = await runPlotFigure(
    shell,
    async () => {
      const all = await loadCurves();
      const { s, p } = await markerPoint(
        point,
        () => store.get(),
        () => gone,
      );
      const colors = plotColors(shell.figure);
      const traces = [
        ...all.flatMap((c, k) => curveTraces(c, COLORS[k] as string, SYMBOLS[k] as string)),
        ...referenceTraces(s, p, colors),
      ];
      const layout = twoPanelLayout(colors, ['Best factor f*', 'Largest |Y| (pixel levels)'], {
        xaxis: axis('[L,E] (°)', colors, LE_AXIS),
        yaxis: axis('f*', colors, { rangemode: 'tozero' }),
        xaxis2: axis('[L,E] (°)', colors, LE_AXIS),
        yaxis2: axis('max |Y|', colors, { rangemode: 'tozero' }),
      });
      shell.status.textContent = statusText(s, p);
      return { traces, layout: { ...layout, uirevision: 'bestf' } };
    },
    true,
  );
  return {
    ...view,
    update(s, changed) {
      // The marker's search in flight is for an older state: stop it (markerPoint asks again).
      point.cancel();
      view.update(s, changed);
    },
    dispose() {
      gone = true;
      point.dispose();
      view.dispose();
    },
  };
};
