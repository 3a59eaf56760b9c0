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
const layout = {
  ...surfaceLayout(data, plotColors(gd)),
  width,
  height,
};
void Plotly.react(gd, surfaceTraces(data), layout, { plotGlPixelRatio, displaylogo: false }).then(
  signalReady,
);
