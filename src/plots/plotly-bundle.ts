/**
 * The one Plotly of the site, built from plotly.js's own modules: the core, with its 2-D scatter (the
 * curves). The other traces are registered into this same Plotly when a figure first draws one: the
 * heatmap and contour (heatmap-traces.ts) of Figure 5's 2-D view and of the finite-eye figure, and the 3-D
 * surface (surface-trace.ts) of Figure 5, so a figure loads only the trace code it draws.
 */
import Plotly from 'plotly.js/lib/core';

export default Plotly;
