/**
 * The two small plots beside Tables 1 and 2 (section "Coplanar L, N, and E"): the required f against ρ
 * (eq. 5) with the paper's points and the f in use, and eq. 6's pixel error over ρ for each r of Table 2,
 * with the paper's points. Plotly 2-D scatter, updated with Plotly.react on f.
 */
import type { Layout, Trace } from 'plotly.js/lib/core';
import type { FigureView } from '../figures/contract.ts';
import type { State } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { fCurve, table2Curves } from './curve-data.ts';
import { plotShell, runPlotFigure } from './plot-shell.ts';
import { plotColors, type PlotColors } from './plotly.ts';
import './plots.css';

/** The shared 2-D layout of the small plots. */
function smallLayout(colors: PlotColors, x: string, y: string, yRange?: [number, number]): Layout {
  const axis = (title: string): Layout => ({
    title: { text: title },
    gridcolor: colors.grid,
    zeroline: false,
  });
  return {
    // The top margin holds Plotly's toolbar (shown on a phone's tap), above the curves' ends rather than over them.
    margin: { l: 55, r: 10, t: 34, b: 45 },
    paper_bgcolor: 'rgba(0,0,0,0)',
    plot_bgcolor: 'rgba(0,0,0,0)',
    font: { color: colors.text, size: 12 },
    legend: { orientation: 'h', y: -0.22, font: { size: 11 } },
    // A degree of room at each end: the marks at ρ = 89.9° stay whole, the x and y zeros apart.
    xaxis: { ...axis(x), range: [-1, 91], tickvals: [0, 15, 30, 45, 60, 75, 90] },
    yaxis: { ...axis(y), ...(yRange ? { range: yRange } : {}) },
  };
}

const fData = fCurve();

/** Table 1 as a curve: eq. 5 over ρ, the paper's points, and the f in use as a dashed line. */
function fCurveFigure(s: Readonly<State>, colors: PlotColors): { traces: Trace[]; layout: Layout } {
  return {
    traces: [
      {
        type: 'scatter',
        mode: 'lines',
        name: 'eq. 5 (computed)',
        x: fData.x,
        y: fData.y,
        line: { color: '#0b5fad', width: 2 },
        hovertemplate: 'ρ = %{x:.2f}°<br>f = %{y:.4f}<extra></extra>',
      },
      {
        type: 'scatter',
        mode: 'markers',
        name: 'paper, Table 1',
        x: fData.paperX,
        y: fData.paperY,
        marker: { color: '#d9480f', size: 8, symbol: 'circle-open', line: { width: 2 } },
        hovertemplate: 'paper: ρ = %{x}°, f = %{y}<extra></extra>',
      },
      {
        type: 'scatter',
        mode: 'lines',
        name: `f = ${s.f} in use`,
        x: [0, 90],
        y: [s.f, s.f],
        line: { color: colors.text, width: 1, dash: 'dash' },
        hoverinfo: 'skip',
      },
    ],
    // 0–20: eq. 5's f starts at 4 and reaches about 18 at ρ = 89.9°, and the f control ends at 16.
    layout: smallLayout(colors, 'ρ (°)', 'required f', [0, 20]),
  };
}

/** Table 2 as curves: eq. 6 over ρ for each r, with the paper's points in the same colour. */
function table2Figure(s: Readonly<State>, colors: PlotColors): { traces: Trace[]; layout: Layout } {
  const palette = [
    '#1b9e77',
    '#d95f02',
    '#7570b3',
    '#e7298a',
    '#66a61e',
    '#e6ab02',
    '#a6761d',
    '#666',
    '#1f78b4',
  ];
  const traces: Trace[] = [];
  table2Curves(s.f).forEach((c, k) => {
    const color = palette[k % palette.length];
    traces.push(
      {
        type: 'scatter',
        mode: 'lines',
        name: `r = ${c.r}`,
        legendgroup: `r${c.r}`,
        x: c.x,
        y: c.y,
        line: { color, width: 1.5 },
        hovertemplate: `r = ${c.r}: ρ = %{x:.1f}°, error = %{y:.3f}<extra></extra>`,
      },
      {
        type: 'scatter',
        mode: 'markers',
        name: `paper, r = ${c.r}`,
        legendgroup: `r${c.r}`,
        showlegend: false,
        x: c.paperX,
        y: c.paperY,
        marker: { color, size: 6, symbol: 'circle-open', line: { width: 1.5 } },
        hovertemplate: `paper, r = ${c.r}: ρ = %{x}°, error = %{y}<extra></extra>`,
      },
    );
  });
  return {
    traces,
    layout: smallLayout(colors, 'ρ (°)', 'error (pixel levels)'),
  };
}

/** Mounts a small plot drawn by `figure` from the state (runPlotFigure). */
function mountCurve(
  root: HTMLElement,
  store: Store,
  caption: string,
  figure: (s: Readonly<State>, colors: PlotColors) => { traces: Trace[]; layout: Layout },
): Promise<FigureView> {
  const shell = plotShell(root, 'curve-figure');
  shell.caption.textContent = caption;
  return runPlotFigure(shell, () => figure(store.get(), plotColors(shell.figure)));
}

/** fig=fcurve: the required f against ρ (eq. 5, Table 1 as a curve) with the paper's points. */
export function mountFCurve(root: HTMLElement, store: Store): Promise<FigureView> {
  return mountCurve(
    root,
    store,
    'Required f against ρ (eq. 5), coplanar L, N, E: the curve is computed, the circles are the paper’s Table 1; the dashed line is the f in use.',
    fCurveFigure,
  );
}

/** fig=table2curve: eq. 6's coplanar pixel error over ρ for each r of Table 2, with the paper's points. */
export function mountTable2Curve(root: HTMLElement, store: Store): Promise<FigureView> {
  return mountCurve(
    root,
    store,
    'Coplanar pixel error 255(cos^(fr) ν − cos^r ρ) against ρ (eq. 6) for each r of Table 2: curves computed for the f in use, circles the paper’s values (f = 4).',
    table2Figure,
  );
}
