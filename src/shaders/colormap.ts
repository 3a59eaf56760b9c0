/**
 * The signed-error colour map: ColorBrewer's RdBu (11 classes, safe for colour-blind readers), blue for
 * N.H brighter than R.E, red for R.E brighter, near-white for no error. Pixel levels −255..255 are placed
 * on it by a signed square root, so that the few-level errors the paper tabulates stay visible; the
 * legend's ticks are placed the same way. The one colour map: the GLSL chunk diverging-colour.glsl.ts, the
 * CPU drawings and Plotly's colour scale (plotlyColorscale) are all built from this file.
 */

/** RdBu from −255 to +255, as sRGB bytes (written to the canvas as they are: no colour conversion). */
export const DIVERGING: readonly (readonly [number, number, number])[] = [
  [0x05, 0x30, 0x61],
  [0x21, 0x66, 0xac],
  [0x43, 0x93, 0xc3],
  [0x92, 0xc5, 0xde],
  [0xd1, 0xe5, 0xf0],
  [0xf7, 0xf7, 0xf7],
  [0xfd, 0xdb, 0xc7],
  [0xf4, 0xa5, 0x82],
  [0xd6, 0x60, 0x4d],
  [0xb2, 0x18, 0x2b],
  [0x67, 0x00, 0x1f],
];

/** Where a signed error in pixel levels falls on the map, 0 (−255) to 1 (+255): 0.5 + ½·sign·√(|e|/255). */
export function divergingPosition(e: number): number {
  const a = Math.min(1, Math.max(-1, e / 255));
  return 0.5 + 0.5 * Math.sign(a) * Math.sqrt(Math.abs(a));
}

/** The colour of a signed error in pixel levels, as sRGB bytes (fractional), interpolated linearly. */
export function divergingColour(e: number): [number, number, number] {
  const x = divergingPosition(e) * (DIVERGING.length - 1);
  const i = Math.min(Math.floor(x), DIVERGING.length - 2);
  const a = DIVERGING[i] as readonly [number, number, number],
    b = DIVERGING[i + 1] as readonly [number, number, number];
  const t = x - i;
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

/** The range of signed errors the map spans, in pixel levels: Plotly's cmin/cmax (zmin/zmax) for it. */
export const DIVERGING_RANGE = { min: -255, max: 255 } as const;

/** The map as a Plotly colour scale over DIVERGING_RANGE, within 3 of 255 per channel of divergingColour. */
export function plotlyColorscale(n = 32): [number, string][] {
  // Stops at errors ±255·(k/n)², dense near 0 where the square root is steep, so that Plotly's linear
  // interpolation between stops stays within 3 of 255 per channel.
  const errors = [...Array.from({ length: n }, (_, k) => -255 * ((n - k) / n) ** 2), 0];
  for (let k = 1; k <= n; k++) errors.push(255 * (k / n) ** 2);
  return errors.map((e) => {
    const [r, g, b] = divergingColour(e).map(Math.round) as [number, number, number];
    return [(e - DIVERGING_RANGE.min) / (DIVERGING_RANGE.max - DIVERGING_RANGE.min), `rgb(${r},${g},${b})`];
  });
}
