/**
 * The one Plotly bundle of the site, built from plotly.js's own modules: the core (with 2-D scatter) and
 * only the traces drawn here, the 3-D surface of Figure 5 and the heatmap and contour of its 2-D view and
 * of the finite-eye figure. One bundle instead of the gl3d and cartesian dist files: the page
 * evaluates Plotly once, and the heatmap costs nothing extra.
 */
import Plotly from 'plotly.js/lib/core';
import contour from 'plotly.js/lib/contour';
import heatmap from 'plotly.js/lib/heatmap';
import surface from 'plotly.js/lib/surface';

Plotly.register([surface, heatmap, contour]);

export default Plotly;
