/**
 * Figure 5's floor (npm run bench, floors.ts): Plotly's own surface trace, from the plotly.js modules the
 * site uses (core + surface), drawing the same 181 × 181 samples as Figure 5 at the default settings, in
 * a graph of the size `?w=&h=` (CSS px) Figure 5's graph has, with Plotly's default layout. The root gets
 * data-ready and a `ready` event once Plotly.react resolves, as the embed page's does. For the redraw
 * latency (surface-latency.ts), `__renhRedraw(r)` computes the samples for r, reacts with them and resolves
 * after the next animation frame, as Figure 5 does on a change of r.
 */
import Plotly from 'plotly.js/lib/core';
import surface from 'plotly.js/lib/surface';
import { frameSize, signalReady } from './floor-page.ts';
import { glPixelRatio } from '../../../src/plots/plotly.ts';
import { computeSurface, surfaceArrays } from '../../../src/plots/surface-data.ts';
import { defaultState } from '../../../src/state/params.ts';

Plotly.register([surface]);
const q = new URLSearchParams(location.search);
const { w: width, h: height } = frameSize(q, 640, 480);
const s = defaultState();
const gd = document.getElementById('gd') as HTMLElement;
// The site's WebGL pixel ratio, so both draw as many pixels.
const plotGlPixelRatio = glPixelRatio();
/** Plotly's bare surface of the samples at the default settings with `r`. */
const draw = (r: number) => {
  const { x, y, z } = surfaceArrays(computeSurface({ le: s.le, r, f: s.f, cutoff: s.cutoff }));
  return Plotly.react(gd, [{ type: 'surface', x, y, z }], { width, height }, { plotGlPixelRatio });
};
void draw(s.r).then(signalReady);
Object.assign(globalThis, {
  __renhRedraw: async (r: number) => {
    await draw(r);
    await new Promise(requestAnimationFrame);
  },
});
