/** Plotly's 3-D surface trace (gl3d), registered into the site's Plotly by loadPlotly3d (plotly.ts). */
import surface from 'plotly.js/lib/surface';

export default surface;
