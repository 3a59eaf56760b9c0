/**
 * A slider on the scale of a quantity that spans decades (an exponent, a distance): positions map to
 * values logarithmically, the arrow keys step through the nice values 1, 2, 5, 10, 20, 50, … and Page
 * Up/Down move by a decade. Pure: no DOM.
 */

/** A number setting's range as the log slider sees it: `low` is its smallest slider value above `min`. */
export interface LogRange {
  min: number;
  max: number;
  low: number;
  step: number;
}

/** The slider's positions: 0 (at `low`, or below it) to POSITIONS (at max). */
export const POSITIONS = 1000;

const clamp = (v: number, r: LogRange) => Math.min(r.max, Math.max(r.min, v));

/** The slider position of `v`. */
export function toPosition(v: number, r: LogRange): number {
  if (!(v > r.low)) return 0;
  const t = Math.log(Math.min(v, r.max) / r.low) / Math.log(r.max / r.low);
  return Math.round(t * POSITIONS);
}

/** `v` to two significant digits and then to a multiple of `step`: what a dragged slider sets. */
function roundForSlider(v: number, step: number): number {
  const digits = 10 ** (Math.floor(Math.log10(v)) - 1);
  const two = Math.round(v / digits) * digits;
  return Math.max(step, Math.round(two / step) * step);
}

/** The value at slider position `pos`. */
export function fromPosition(pos: number, r: LogRange): number {
  const t = Math.min(POSITIONS, Math.max(0, pos)) / POSITIONS;
  if (t === 0) return r.low;
  if (t === 1) return r.max;
  return clamp(+roundForSlider(r.low * (r.max / r.low) ** t, r.step).toPrecision(12), r);
}

/** The nice values (1, 2, 5 times a power of ten) of the decade of `v`, and the next decade's 1. */
function niceAround(v: number): number[] {
  const d = 10 ** Math.floor(Math.log10(v));
  return [1, 2, 5, 10].map((k) => +(k * d).toPrecision(12));
}

/** The next nice value above `v` (arrow up), within the range. */
export function niceUp(v: number, r: LogRange): number {
  if (!(v >= r.low)) return r.low;
  const next = niceAround(v).find((n) => n > v * (1 + 1e-9));
  return clamp(next ?? v, r);
}

/** The next nice value below `v` (arrow down), within the range: below `low`, the minimum. */
export function niceDown(v: number, r: LogRange): number {
  if (!(v > r.low)) return r.min;
  const below = [...niceAround(v / 10), ...niceAround(v)].filter((n) => n < v * (1 - 1e-9));
  const next = below.at(-1) ?? r.low;
  return next < r.low ? r.low : clamp(next, r);
}

/** A decade up (Page Up) or down (Page Down) from `v`, within the range. */
export function decade(v: number, up: boolean, r: LogRange): number {
  const from = Math.max(v, r.low);
  if (up) return clamp(+(from * 10).toPrecision(12), r);
  if (!(v > r.low)) return r.min;
  return Math.max(r.low, clamp(+(from / 10).toPrecision(12), r));
}
