/** Layout helpers of the 2-D Plotly figures: axes, panel titles, a two-panel layout, and line colours for both themes. */
import type { Layout, Trace } from 'plotly.js/lib/core';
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

/** Below this graph width or height (CSS px) a plot takes its compact layout (compactLayout). */
export const COMPACT_BELOW = { width: 420, height: 280 } as const;
/** Below this graph width or height the legend goes too: the lines keep the little room there is. */
const NO_LEGEND_BELOW = { width: 300, height: 200 } as const;

/** An axis or panel title without its parenthesis, cut to `max` characters with an ellipsis. */
export function shortTitle(text: string, max = Infinity): string {
  // "error (pixel levels)" → "error".
  const short = text.replace(/\s*\([^)]*\)\s*$/, '') || text;
  return short.length <= max ? short : `${short.slice(0, Math.max(1, max - 1)).trimEnd()}…`;
}

/** Axis `a` for a compact graph: short title in small type, fewer ticks, every other fixed tick. */
function compactAxis(a: Layout, max: number): Layout {
  const title = a.title as { text?: string } | undefined;
  const tickvals = Array.isArray(a.tickvals)
    ? (a.tickvals as unknown[]).filter((_, k) => k % 2 === 0)
    : undefined;
  return {
    ...a,
    nticks: 4,
    tickfont: { size: 9 },
    ...(tickvals ? { tickvals } : {}),
    ...(title?.text !== undefined
      ? { title: { ...title, text: shortTitle(title.text, max), font: { size: 10 } } }
      : {}),
  };
}

/** `layout` for a graph of w × h CSS px: as it is from COMPACT_BELOW up, compact below it. */
export function compactLayout(layout: Layout, w: number, h: number): Layout {
  // Compact: small type, short titles, four ticks an axis, narrow margins, the legend in one small line at
  // the foot or none in the smallest graphs (an embed's 240×180 frame), so that no label is clipped or
  // overlaps.
  if (w === 0 || h === 0 || (w >= COMPACT_BELOW.width && h >= COMPACT_BELOW.height)) return layout;
  const out: Layout = { ...layout };
  for (const key of Object.keys(layout))
    if (/^[xy]axis\d*$/.test(key))
      out[key] = compactAxis(layout[key] as Layout, Math.floor((key.startsWith('x') ? w : h) / 7));
  // Stacked panels sharing an x title: only the lower one keeps it (the upper one's would sit on the panel below).
  const x2 = layout.xaxis2 as Layout | undefined;
  if (x2 && JSON.stringify((layout.xaxis as Layout | undefined)?.title) === JSON.stringify(x2.title))
    out.xaxis = { ...(out.xaxis as Layout), title: { text: '' } };
  const margin = (layout.margin ?? {}) as Record<string, number>;
  const m = { l: 36, r: 6, t: Math.min(margin.t ?? 10, 20), b: 28 };
  out.margin = m;
  out.font = { ...(layout.font as Layout | undefined), size: 10 };
  out.annotations = ((layout.annotations ?? []) as Layout[]).map((a) => ({
    ...a,
    // A panel title starts at the plot's left edge: the graph's width less the margins, at about 6.5 px a
    // character of 10 px type.
    text: typeof a.text === 'string' ? shortTitle(a.text, Math.floor((w - m.l - m.r) / 6.5)) : a.text,
    font: { ...(a.font as Layout | undefined), size: 10 },
  }));
  const tiny = w < NO_LEGEND_BELOW.width || h < NO_LEGEND_BELOW.height;
  out.showlegend = tiny ? false : layout.showlegend;
  if (!tiny && layout.legend)
    out.legend = { ...(layout.legend as Layout), orientation: 'h', font: { size: 9 }, itemwidth: 30 };
  return out;
}

/** `traces` for a graph of w × h CSS px: in a compact one (compactLayout) a thin colour bar with small type. */
export function compactTraces(traces: Trace[], w: number, h: number): Trace[] {
  if (w === 0 || h === 0 || (w >= COMPACT_BELOW.width && h >= COMPACT_BELOW.height)) return traces;
  return traces.map((t) => {
    const bar = t.colorbar as Layout | undefined;
    if (!bar) return t;
    const title = bar.title as { text?: string } | undefined;
    const text = title?.text === undefined ? undefined : shortTitle(title.text, 3);
    return {
      ...t,
      colorbar: {
        ...bar,
        thickness: 8,
        nticks: 4,
        tickfont: { size: 9 },
        ...(text !== undefined ? { title: { ...title, text, font: { size: 9 } } } : {}),
      },
    };
  });
}
