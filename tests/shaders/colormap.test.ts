import { describe, expect, it } from 'vitest';
import { COLORSCALE, COLOR_RANGE } from '../../src/plots/figure5-traces.ts';
import { divergingColour } from '../../src/shaders/colormap.ts';

/** Plotly's colour for `y` on `scale` over [cmin, cmax]: linear in RGB between the two stops around it. */
function plotlyColour(scale: [number, string][], y: number, cmin: number, cmax: number): number[] {
  const u = Math.min(1, Math.max(0, (y - cmin) / (cmax - cmin)));
  const rgb = (s: string) => (s.match(/\d+/g) ?? []).map(Number);
  const k = Math.max(
    1,
    scale.findIndex(([p]) => p >= u),
  );
  const [p0, c0] = scale[k - 1] as [number, string],
    [p1, c1] = scale[k] as [number, string];
  const t = p1 > p0 ? (u - p0) / (p1 - p0) : 0;
  const a = rgb(c0),
    b = rgb(c1);
  return a.map((v, i) => v + ((b[i] as number) - v) * t);
}

describe('one colour map for the spheres and the surface', () => {
  // The GLSL chunk equals divergingColour within 1e-5 (tests/browser/glsl.test.ts) and the CPU sphere's
  // error pixels round it (tests/unit/scene/cpu-sphere.test.ts); here the surface's Plotly scale is held to it.
  const ys = Array.from({ length: 511 }, (_, k) => k - 255).concat([-0.5, 0.25, 1.5, -3.7, 12.3, -100.1]);

  it("the surface's colour scale gives a Y the sphere's colour, within 3 of 255 per channel (stops rounded to bytes, chords of the square root)", () => {
    let worst = 0;
    for (const y of ys) {
      const plot = plotlyColour(COLORSCALE, y, COLOR_RANGE.cmin, COLOR_RANGE.cmax);
      const sphere = divergingColour(y);
      for (let i = 0; i < 3; i++)
        worst = Math.max(worst, Math.abs((plot[i] as number) - (sphere[i] as number)));
    }
    expect(worst).toBeLessThanOrEqual(3);
  });

  it('the scale is a different map from the old linear five-stop one (white only at Y = 0)', () => {
    expect(plotlyColour(COLORSCALE, 0, -255, 255).map(Math.round)).toEqual([247, 247, 247]);
    // Ten levels: the square-root placement reaches a fifth of the way to the end colour, a linear map 4 %.
    const c = plotlyColour(COLORSCALE, 10, -255, 255);
    expect(c[2]).toBeLessThan(230);
  });
});
