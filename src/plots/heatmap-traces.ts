/** Plotly's heatmap and contour traces, registered into the site's Plotly by loadPlotlyHeatmap (plotly.ts). */
import contour from 'plotly.js/lib/contour';
import heatmap from 'plotly.js/lib/heatmap';

export default [heatmap, contour];
