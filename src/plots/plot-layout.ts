/** Layout helpers of the 2-D Plotly figures: axes, panel titles, a two-panel layout, and line colours for both themes. */
import type { Layout } from 'plotly.js/lib/core';
import type { PlotColors } from './plotly.ts';

/** Line colours legible on both themes (Okabe–Ito hues, the blue lightened for dark backgrounds). */
export const COLORS = ['#d55e00', '#009e73', '#3b82d8', '#cc79a7', '#e69f00'] as const;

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
