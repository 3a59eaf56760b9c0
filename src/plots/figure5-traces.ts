/**
 * Figure 5's Plotly traces and layouts, as plain objects built from the math module's numbers: the 3-D
 * surface with its extreme and the linked-hover marker, and the 2-D heatmap with contours of the same
 * data. Every key is a constant here; only validated numbers go into the values.
 */
import type { Layout, Trace } from 'plotly.js/lib/core';
import type { MaxError } from '../math/index.ts';
import { DIVERGING_RANGE, plotlyColorscale } from '../shaders/colormap.ts';
import type { PlotColors } from './plotly.ts';
import { fmt } from '../ui/format.ts';
import type { SurfaceParams } from './surface-data.ts';

/** What one drawing of Figure 5 shows. */
export interface Figure5Data {
  params: SurfaceParams;
  x: number[];
  y: number[];
  z: number[][];
  /** customdata[j][i] = [N_x, N_y, N_z, ρ, ν] at (x[i], y[j]), and its transpose for the surface. */
  customdata: number[][][];
  customdataT: number[][][];
  extreme: MaxError;
  /** The normal hovered on a sphere, with its Y, or null. */
  marker: { phiDeg: number; thetaDeg: number; y: number } | null;
}

// Also the finite-eye figure's: blue where N.H is brighter, red where R.E is, white at 0, so a hovered
// normal has one colour on the spheres and here.
/** The spheres' colour map (shaders/colormap.ts) over Y = −255..255, as a Plotly colour scale. */
export const COLORSCALE = plotlyColorscale();
/** The colour scale's fixed range (the same Y, the same colour, whatever the surface's extremes). */
export const COLOR_RANGE = { cmin: DIVERGING_RANGE.min, cmax: DIVERGING_RANGE.max };
/** The same range for heatmaps. */
export const Z_RANGE = { zmin: DIVERGING_RANGE.min, zmax: DIVERGING_RANGE.max };

const HOVER =
  'φ = %{x:.0f}°, θ = %{y:.0f}°<br>' +
  'N = [%{customdata[0]:.3f}, %{customdata[1]:.3f}, %{customdata[2]:.3f}]<br>' +
  'ρ = %{customdata[3]:.2f}°, ν = %{customdata[4]:.2f}°<br>' +
  'Y = %{z:.3f} pixel levels<extra></extra>';

/** Y's colour bar (also the finite-eye figure's): the title above the bar, as beside it it collides with wide tick labels (±0.5 at small errors). */
export const COLORBAR = { title: { text: 'Y (pixel levels)', side: 'top' }, thickness: 14, len: 0.8 };
/** In a phone's column the colour bar lies under the plot, leaving the 3-D box the whole width. */
const COLORBAR_NARROW = {
  ...COLORBAR,
  orientation: 'h',
  thickness: 10,
  len: 0.9,
  y: -0.02,
  yanchor: 'top',
};

/** A 2-D heatmap's mark of the extreme found by `source`, its value beside it, clear of the plot's edges. */
export function extremeMarker(e: MaxError, source: string): Trace {
  return {
    type: 'scatter',
    name: 'extreme',
    mode: 'markers+text',
    x: [e.phiDeg],
    y: [e.thetaDeg],
    text: [fmt(e.value, 2)],
    // The extreme often lies at φ near 0° or 180°.
    textposition: e.phiDeg < 20 ? 'top right' : e.phiDeg > 160 ? 'top left' : 'top center',
    // Dark on a white halo: the heatmap's colours are the same in both themes, pale near the extreme's label.
    textfont: { size: 14, color: '#111', weight: 700, shadow: '0 0 2px #fff, 0 0 4px #fff' },
    marker: { size: 10, color: '#111', symbol: 'diamond' },
    hovertemplate: `${extremeLabel(e)}<extra>${source}</extra>`,
    showlegend: false,
  };
}

/** The extreme's label: its value (signed) and where it lies; also the finite-eye figure's. */
export function extremeLabel(e: Figure5Data['extreme']): string {
  const at = `φ = ${fmt(e.phiDeg, 1)}°, θ = ${fmt(e.thetaDeg, 1)}°`;
  return `Y = ${fmt(e.value, 2)} at ${at} (the largest |Y|)`;
}

/** The angle axes' common settings: 0°–180° in 30° steps. */
function angleAxis(title: string, colors: PlotColors): Layout {
  return {
    title: { text: title },
    range: [0, 180],
    tickvals: [0, 30, 60, 90, 120, 150, 180],
    gridcolor: colors.grid,
    zeroline: false,
  };
}

/** Figure 5 in 3-D: the surface of Y with its hover (φ, θ, N, ρ, ν, Y) and contours every 10°. */
export function surfaceTraces(d: Figure5Data, narrow = false): Trace[] {
  // In a `narrow` column (a phone) the colour bar goes under the plot.
  return [
    {
      type: 'surface',
      name: 'Y',
      x: d.x,
      y: d.y,
      z: d.z,
      customdata: d.customdataT,
      hovertemplate: HOVER,
      colorscale: COLORSCALE,
      ...COLOR_RANGE,
      colorbar: narrow ? COLORBAR_NARROW : COLORBAR,
      contours: {
        x: { show: true, start: 0, end: 180, size: 10, color: 'rgba(0,0,0,0.25)', highlight: false },
        y: { show: true, start: 0, end: 180, size: 10, color: 'rgba(0,0,0,0.25)', highlight: false },
        z: { highlight: false },
      },
    },
  ];
}

/** The 3-D scene's two marks: maxPixelError's extreme with its value, and the normal hovered elsewhere. */
export function surfaceMarks(d: Figure5Data, colors: PlotColors): Layout[] {
  // Scene annotations are drawn in SVG at their projected points, so they cost no WebGL program.
  const e = d.extreme;
  return [
    {
      name: 'extreme',
      x: e.phiDeg,
      y: e.thetaDeg,
      z: e.value,
      text: fmt(e.value, 2),
      hovertext: extremeLabel(e),
      showarrow: true,
      arrowhead: 6,
      arrowcolor: colors.text,
      ax: 0,
      ay: -28,
      font: { size: 14, color: colors.text },
    },
    {
      name: 'sphere hover',
      visible: d.marker !== null,
      x: d.marker?.phiDeg ?? 0,
      y: d.marker?.thetaDeg ?? 0,
      z: d.marker?.y ?? 0,
      text: 'hovered on a sphere',
      showarrow: true,
      arrowhead: 6,
      arrowwidth: 2,
      arrowcolor: '#e0a800',
      ax: 36,
      ay: 30,
      bgcolor: '#ffd400',
      font: { size: 11, color: '#111' },
    },
  ];
}

/** Figure 5's 3-D layout: axis titles with units, the paper's orientation, the camera kept, the marks. */
export function surfaceLayout(d: Figure5Data, colors: PlotColors, narrow = false): Layout {
  // The size comes from the graph div's CSS (plots.css), so an embedded figure fills its frame; in a
  // `narrow` one (a phone) the camera stands further back so that the whole box fits across.
  const back = narrow ? 1.5 : 1;
  return {
    uirevision: 'figure5',
    margin: { l: 0, r: 0, t: 10, b: narrow ? 60 : 0 },
    paper_bgcolor: 'rgba(0,0,0,0)',
    font: { color: colors.text },
    scene: {
      xaxis: angleAxis('φ (°)', colors),
      yaxis: angleAxis('θ (°)', colors),
      // In a phone's column the colour bar below names the units, and the long z title would be cut off.
      zaxis: { title: { text: narrow ? 'Y' : 'Y (pixel levels)' }, gridcolor: colors.grid },
      aspectmode: 'manual',
      aspectratio: { x: 1, y: 1, z: 0.6 },
      camera: { eye: { x: 1.3 * back, y: -1.3 * back, z: 0.8 * back } },
      annotations: surfaceMarks(d, colors),
    },
  };
}

/** Figure 5 in 2-D: a heatmap of Y with contour lines, the extreme and the sphere-hover marker. */
export function heatmapTraces(d: Figure5Data): Trace[] {
  const e = d.extreme;
  // 12 levels over [−m, m], m = the largest |Y|, at odd multiples of m/12: none at Y = 0, which would
  // trace the edge of the region where both terms are clamped to 0.
  const m = Math.abs(e.value);
  const levels = m > 0 ? { start: -m + m / 12, end: m, size: m / 6 } : null;
  return [
    {
      type: 'heatmap',
      name: 'Y',
      x: d.x,
      y: d.y,
      z: d.z,
      customdata: d.customdata,
      hovertemplate: HOVER,
      colorscale: COLORSCALE,
      ...Z_RANGE,
      colorbar: COLORBAR,
    },
    {
      type: 'contour',
      name: 'contours',
      x: d.x,
      y: d.y,
      z: d.z,
      visible: levels !== null,
      autocontour: false,
      contours: { coloring: 'none', ...levels },
      line: { color: 'rgba(0,0,0,0.35)', width: 1, smoothing: 0 },
      hoverinfo: 'skip',
      showscale: false,
      showlegend: false,
    },
    extremeMarker(e, 'maxPixelError'),
    {
      type: 'scatter',
      name: 'sphere hover',
      mode: 'markers',
      visible: d.marker !== null,
      x: [d.marker?.phiDeg ?? 0],
      y: [d.marker?.thetaDeg ?? 0],
      marker: { size: 12, color: '#ffd400', line: { color: '#111', width: 2 } },
      hovertemplate: 'hovered on a sphere<extra></extra>',
      showlegend: false,
    },
  ];
}

/** The 2-D layout: φ across, θ up, square cells, the zoom kept on updates. */
export function heatmapLayout(colors: PlotColors): Layout {
  return {
    uirevision: 'figure5-2d',
    margin: { l: 60, r: 10, t: 10, b: 50 },
    paper_bgcolor: 'rgba(0,0,0,0)',
    plot_bgcolor: 'rgba(0,0,0,0)',
    font: { color: colors.text },
    showlegend: false,
    xaxis: { ...angleAxis('φ (°)', colors), constrain: 'domain' },
    yaxis: { ...angleAxis('θ (°)', colors), scaleanchor: 'x', constrain: 'domain' },
  };
}
