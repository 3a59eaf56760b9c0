/**
 * Figure 5's split (npm run bench, floors.ts): Plotly drawing Figure 5's own trace and layout
 * (src/plots/figure5-traces.ts: the colour scale and bar, the 10° grid lines, the hover data, the extreme's
 * mark) with the same samples, from the same plotly.js modules, in a graph of the size `?w=&h=` (CSS px)
 * Figure 5's graph has, in an empty page: what the figure's content costs over Plotly's bare trace, and what
 * the rest of the site's page costs over it. The root gets data-ready and a `ready` event once Plotly.react
 * resolves. `?drop=` (comma-separated: contours, hover, colorbar, marks) leaves those parts out, so that
 * `floors.ts parts` can price each.
 */
import Plotly from 'plotly.js/lib/core';
import surface from 'plotly.js/lib/surface';
import { frameSize, signalReady } from './floor-page.ts';
import { glPixelRatio, plotColors } from '../../../src/plots/plotly.ts';
import { surfaceLayout, surfaceTraces } from '../../../src/plots/figure5-traces.ts';
import {
  computeSurface,
  hoverCustomdata,
  surfaceArrays,
  surfaceExtreme,
  transpose,
} from '../../../src/plots/surface-data.ts';
import { defaultState } from '../../../src/state/params.ts';

Plotly.register([surface]);
const q = new URLSearchParams(location.search);
const { w: width, h: height } = frameSize(q, 640, 480);
const s = defaultState();
const params = { le: s.le, r: s.r, f: s.f, cutoff: s.cutoff };
const computed = computeSurface(params);
const rows = hoverCustomdata(computed, params.le);
const data = {
  params,
  ...surfaceArrays(computed),
  customdata: rows,
  customdataT: transpose(rows),
  extreme: surfaceExtreme(params),
  marker: null,
};
const gd = document.getElementById('gd') as HTMLElement;
// The site's WebGL pixel ratio, so both draw as many pixels.
const plotGlPixelRatio = glPixelRatio();
const drop = new Set((q.get('drop') ?? '').split(','));
const layout = surfaceLayout(data, plotColors(gd));
if (drop.has('marks')) layout.scene = { ...(layout.scene as object), annotations: [] };
const traces = surfaceTraces(data).map((t) => {
  const u = { ...t };
  if (drop.has('contours')) delete u.contours;
  if (drop.has('hover')) [u.customdata, u.hovertemplate] = [undefined, undefined];
  if (drop.has('colorbar')) u.showscale = false;
  return u;
});
void Plotly.react(gd, traces, { ...layout, width, height }, { plotGlPixelRatio, displaylogo: false }).then(
  signalReady,
);
