/**
 * What the 2-D Plotly figures share (the small curves of curves.ts and issue 6's best factor, finite
 * distance and physical reference): the DOM of a figure and the redraw loop of a one-graph one, a
 * two-panel layout (transparent background, the page's text and grid colours), and colours that read on
 * both the light and the dark theme.
 */
import type { Layout, PlotlyStatic, Trace } from 'plotly.js/lib/core';
import type { FigureView } from '../figures/contract.ts';
import { errorMessage } from '../ui/format.ts';
import { showMessage } from '../ui/message.ts';
import { createLatestRunner } from './latest.ts';
import { loadPlotly, plotConfig, purgePlot, type PlotColors } from './plotly.ts';
import './plots.css';
import './beyond.css';

/**
 * How the figures' redraws are paced while a slider is dragged (createLatestRunner's pacing): a Plotly
 * redraw costs 50–200 ms of main thread on these machines, so during a drag they wait for a pause of
 * 120 ms, or redraw every 600 ms, and leave the frames in between to the spheres (as Figure 5 does).
 */
export const DRAG_PACING = { quietMs: 120, maxWaitMs: 600 };

/** Line colours legible on both themes (Okabe–Ito hues, the blue lightened for dark backgrounds). */
export const COLORS = ['#d55e00', '#009e73', '#3b82d8', '#cc79a7', '#e69f00'] as const;

/** A figure's elements: the graph divs, a status line for slow work, and the caption. */
export interface PlotShell {
  figure: HTMLElement;
  graphs: HTMLElement[];
  status: HTMLElement;
  caption: HTMLElement;
}

/**
 * Builds a <figure> with a graph div per class of `graphs`, a polite status line and a caption, appended to
 * `root`. The graphs take their size from CSS (plots.css, beyond.css), as every plot here does.
 */
export function plotShell(root: HTMLElement, className: string, graphs: readonly string[] = ['']): PlotShell {
  const figure = document.createElement('figure');
  figure.className = `plot-figure ${className}`;
  const gds = graphs.map((cls) => {
    const gd = document.createElement('div');
    gd.className = `plot-graph ${cls}`.trim();
    return gd;
  });
  const status = document.createElement('p');
  status.className = 'plot-readout';
  status.setAttribute('aria-live', 'polite');
  const caption = document.createElement('figcaption');
  figure.append(...gds, status, caption);
  root.append(figure);
  return { figure, graphs: gds, status, caption };
}

/** Draws `figure()` in the shell's one graph, and again (paced) on every update. */
export async function runPlotFigure(
  shell: PlotShell,
  figure: () => Promise<{ traces: Trace[]; layout: Layout }> | { traces: Trace[]; layout: Layout },
): Promise<FigureView> {
  const gd = shell.graphs[0] as HTMLElement;
  let Plotly: PlotlyStatic | null = null,
    revision = 0;
  const draw = async () => {
    Plotly ??= await loadPlotly();
    // `figure` writes the status text first: embedded, the graph takes the height the text leaves when
    // Plotly measures it.
    const { traces, layout } = await figure();
    await Plotly.react(gd, traces, layout, plotConfig());
    shell.figure.dataset.revision = String(++revision);
  };
  const runner = createLatestRunner(
    draw,
    (err) => {
      if (Plotly) purgePlot(Plotly, gd);
      shell.status.textContent = '';
      showMessage(gd, `This figure could not be drawn: ${errorMessage(err)}`);
      runner.dispose();
    },
    DRAG_PACING,
  );
  runner.request();
  await runner.idle();
  return {
    update() {
      runner.request();
    },
    dispose() {
      runner.dispose();
      if (Plotly) purgePlot(Plotly, gd);
      shell.figure.remove();
    },
  };
}

/** One axis: a title, the page's grid colour, no zero line. */
export function axis(title: string, colors: PlotColors, extra: Layout = {}): Layout {
  return { title: { text: title }, gridcolor: colors.grid, zeroline: false, automargin: true, ...extra };
}

/** A panel title above subplot `k` (1 or 2), left-aligned on its domain. */
export function panelTitle(k: number, text: string): Layout {
  const s = k === 1 ? '' : String(k);
  return {
    text,
    xref: `x${s} domain`,
    yref: `y${s} domain`,
    x: 0,
    y: 1.02,
    xanchor: 'left',
    yanchor: 'bottom',
    showarrow: false,
    font: { size: 13 },
  };
}

/** Two stacked panels sharing a legend below them, titled `titles` (x, y and x2, y2 go in `axes`). */
export function twoPanelLayout(colors: PlotColors, titles: [string, string], axes: Layout): Layout {
  return {
    margin: { l: 55, r: 10, t: 30, b: 10 },
    paper_bgcolor: 'rgba(0,0,0,0)',
    plot_bgcolor: 'rgba(0,0,0,0)',
    font: { color: colors.text, size: 12 },
    hovermode: 'closest',
    grid: { rows: 2, columns: 1, pattern: 'independent', roworder: 'top to bottom', ygap: 0.3 },
    // At the foot of the whole plot, not a fraction of it below the lower panel, so that in a short frame
    // it never runs into the lower x-axis title.
    legend: { orientation: 'h', x: 0, y: 0, yref: 'container', yanchor: 'bottom', font: { size: 11 } },
    annotations: [panelTitle(1, titles[0]), panelTitle(2, titles[1])],
    ...axes,
  };
}
