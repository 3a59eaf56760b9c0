/**
 * Figure 5's split (npm run bench, floors.ts): Plotly drawing Figure 5's own trace and layout
 * (src/plots/figure5-traces.ts: the colour scale and bar, the 10° grid lines, the hover data, the extreme's
 * mark) with the same samples, from the same plotly.js modules, in a graph of the size `?w=&h=` (CSS px)
 * Figure 5's graph has, in an empty page: what the figure's content costs over Plotly's bare trace, and what
 * the rest of the site's page costs over it. The root gets data-ready and a `ready` event once Plotly.react
 * resolves.
 */
import Plotly from 'plotly.js/lib/core';
import surface from 'plotly.js/lib/surface';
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
const width = Number(q.get('w')) || 640,
  height = Number(q.get('h')) || 480;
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
// The site's WebGL pixel ratio (plots/plotly.ts), so both draw as many pixels.
const plotGlPixelRatio = Math.min(2, Math.max(1, devicePixelRatio || 1));
const layout = {
  ...surfaceLayout(data, { text: 'rgb(0, 0, 0)', grid: 'rgba(128, 128, 128, 0.35)' }),
  width,
  height,
};
void Plotly.react(gd, surfaceTraces(data), layout, { plotGlPixelRatio, displaylogo: false }).then(() => {
  document.documentElement.dataset.ready = 'true';
  document.documentElement.dispatchEvent(new CustomEvent('ready', { bubbles: true }));
});
