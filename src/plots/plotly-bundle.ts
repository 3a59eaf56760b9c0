/**
 * The one Plotly of the site, built from plotly.js's own modules: the core (with 2-D scatter) and the 2-D
 * traces drawn here, the heatmap and contour of Figure 5's 2-D view and of the finite-eye figure. The 3-D
 * surface (surface-trace.ts) is registered into this same Plotly only when Figure 5 draws it, so the
 * 2-D figures do not load the WebGL scene code.
 */
import Plotly from 'plotly.js/lib/core';
import contour from 'plotly.js/lib/contour';
import heatmap from 'plotly.js/lib/heatmap';

Plotly.register([heatmap, contour]);

export default Plotly;
