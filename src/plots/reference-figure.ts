/**
 * fig=reference ("Against a physical reference"; the paper's quotation of Hall that N·H follows
 * Torrance–Sparrow more closely than R·E): the R.E lobe (R·E)^r, the N.H lobe (N·H)^{fr} and the Beckmann
 * lobe of matching roughness, each 1 at N = H, along the meridian through H and along the plane of L and E,
 * and compareToReference's measure of which is closer over the whole hemisphere.
 */
import type { Trace } from 'plotly.js/lib/core';
import type { FigureView, MountFigure } from '../figures/contract.ts';
import type { ReferenceComparison } from '../math/index.ts';
import type { State } from '../state/params.ts';
import { axis, COLORS, twoPanelLayout } from './plot-layout.ts';
import { plotShell, runPlotFigure } from './plot-shell.ts';
import { plotColors, type PlotColors } from './plotly.ts';
import { comparison, lobeProfile, type LobeProfile } from './reference-data.ts';
import { fmt } from '../ui/format.ts';

/** The three lobes of one profile; panel 1 carries the legend. */
function profileTraces(p: LobeProfile, panel: 1 | 2, colors: PlotColors): Trace[] {
  const axes = panel === 1 ? {} : { xaxis: 'x2', yaxis: 'y2' };
  const lobes: [string, number[], Record<string, unknown>][] = [
    ['R.E: (R·E)^r', p.re, { color: COLORS[0], width: 2 }],
    ['N.H: (N·H)^(fr)', p.nh, { color: COLORS[2], width: 2 }],
    ['Beckmann D, scaled to 1 at H', p.ref, { color: colors.text, width: 1.5, dash: 'dash' }],
  ];
  return lobes.map(([name, y, line]) => ({
    type: 'scatter',
    mode: 'lines',
    name,
    legendgroup: name,
    showlegend: panel === 1,
    x: p.x,
    y,
    line,
    ...axes,
    hovertemplate: `${name}<br>%{x:.2f}° from H: %{y:.4f}<extra></extra>`,
  }));
}

/** The verdict line, with the ratio in its own element (.ref-ratio) for readers and tests. */
function showVerdict(el: HTMLElement, c: ReferenceComparison | string): void {
  if (typeof c === 'string') {
    el.textContent = c;
    return;
  }
  const ratio = document.createElement('strong');
  ratio.className = 'ref-ratio';
  ratio.dataset.value = String(c.ratio);
  ratio.textContent = fmt(c.ratio, 2);
  el.replaceChildren(
    `Distance from the Beckmann lobe (n = ${fmt(c.n, 2)}, α = ${fmt(c.alpha, 3)}; relative L² over the ` +
      `hemisphere of normals): R.E ${fmt(c.re.relL2, 3)}, N.H ${fmt(c.nh.relL2, 3)}. Ratio R.E/N.H = `,
    ratio,
    `: ${c.closer === 'nh' ? 'N.H' : 'R.E'} is closer.`,
  );
}

/** fig=reference: the three lobes along two circles through H, and which of R.E and N.H is closer. */
export const mountReference: MountFigure = (root, store): Promise<FigureView> => {
  const shell = plotShell(root, 'reference-figure two-panel-figure');
  shell.caption.textContent =
    'The specular lobes over the normals N, each scaled to 1 at N = H: R.E, N.H with n = f·r, and the ' +
    'Beckmann microfacet distribution with the matching roughness α = √(2/(n + 2)). Top: along the ' +
    'meridian through H, across the plane of L and E, where R.E’s lobe is wider. Bottom: in the plane of ' +
    'L and E. Eye and light at infinity, no N·L cut-off; the ratio compares the whole hemisphere ' +
    '(compareToReference).';
  return runPlotFigure(shell, () => {
    const s: Readonly<State> = store.get(),
      colors = plotColors(shell.figure);
    const meridian = lobeProfile('meridian', s.le, s.r, s.f),
      coplanar = lobeProfile('coplanar', s.le, s.r, s.f);
    const traces = [...profileTraces(meridian, 1, colors), ...profileTraces(coplanar, 2, colors)];
    const layout = twoPanelLayout(
      colors,
      [`Meridian through H (φ = ${fmt(90 - s.le / 2, 1)}°)`, 'Plane of L and E (θ = 90°)'],
      {
        xaxis: axis('angle from H (°), + towards +y', colors),
        yaxis: axis('lobe', colors, { rangemode: 'tozero' }),
        xaxis2: axis('angle from H (°), − towards L, + towards E', colors),
        yaxis2: axis('lobe', colors, { rangemode: 'tozero' }),
      },
    );
    showVerdict(shell.status, comparison(s.le, s.r, s.f));
    return { traces, layout };
  });
};
