/**
 * The mean and standard deviation of Figure 5's surface (the paper's last section) without the surface:
 * exactly, as surfaceStats of errorSurface's samples, and as an estimate with a proven bound, from a table
 * of the R.E power instead of one power per sample, which decides most comparisons with a level at a
 * fraction of the cost (NOTES.md, "The surface's standard deviation").
 */
import { negligibleBelow } from './hemisphere.ts';
import { clampedPow } from './models.ts';
import {
  reflectedDot,
  sampleY,
  surfaceScene,
  type SurfaceOptions,
  type SurfaceStats,
} from './pixel-error.ts';

/** The mean, standard deviation and range of errorSurface(options)'s samples, without the surface: surfaceStats of its z. */
export function errorSurfaceStats(options: SurfaceOptions): SurfaceStats {
  // Each sample is rounded to float32 as the surface stores it; a row θ < 90° counts twice (for its mirror
  // row), the middle row of an odd grid once. One pass over y − c, c the first sample (so that a surface
  // of nearly equal samples keeps its small variance): the variance is Σ(y − c)²/N − (mean − c)².
  const grid = surfaceScene(options);
  const nPhi = grid.cosPhi.length,
    nTheta = grid.thetaDeg.length;
  const row = new Float64Array(4),
    c = firstSample(grid);
  let sum = 0,
    squares = 0,
    min = Infinity,
    max = -Infinity;
  for (let j = 0; j < grid.rowSin.length; j++) {
    statsRow(grid, j, c, row);
    const weight = 2 * j === nTheta - 1 ? 1 : 2;
    sum += weight * (row[0] as number);
    squares += weight * (row[1] as number);
    min = Math.min(min, row[2] as number);
    max = Math.max(max, row[3] as number);
  }
  return { ...shiftedMoments(c, sum, squares, nPhi * nTheta), min, max };
}

/** The mean and standard deviation of `count` samples y from Σ(y − c) and Σ(y − c)²: c + Σ/N and √(Σ²/N − (Σ/N)²). */
function shiftedMoments(
  c: number,
  sum: number,
  squares: number,
  count: number,
): { mean: number; std: number } {
  const shifted = sum / count;
  return { mean: c + shifted, std: Math.sqrt(Math.max(0, squares / count - shifted * shifted)) };
}

/** The sample at φ = θ = 0° of a surface's scene, float32-rounded: the shift of the sums of squares. */
function firstSample(g: ReturnType<typeof surfaceScene>): number {
  const st = g.rowSin[0] as number;
  const re = reflectedDot(-st * (g.cosPhi[0] as number), st * (g.sinPhi[0] as number), g.scene);
  return Math.fround(sampleY(re, (g.rowSinN[0] as number) * (g.cosN[0] as number), g.scene));
}

/** Row j of errorSurfaceStats: Σ(y − c), Σ(y − c)², min and max of its float32 samples y, into `out`. */
function statsRow(g: ReturnType<typeof surfaceScene>, j: number, c: number, out: Float64Array): void {
  const { cosPhi, sinPhi, cosN, scene } = g;
  const st = g.rowSin[j] as number,
    stN = g.rowSinN[j] as number;
  let sum = 0,
    squares = 0,
    min = Infinity,
    max = -Infinity;
  for (let i = 0; i < cosPhi.length; i++) {
    const re = reflectedDot(-st * (cosPhi[i] as number), st * (sinPhi[i] as number), scene);
    const y = Math.fround(sampleY(re, stN * (cosN[i] as number), scene));
    sum += y - c;
    squares += (y - c) * (y - c);
    if (y < min) min = y;
    if (y > max) max = y;
  }
  out[0] = sum;
  out[1] = squares;
  out[2] = min;
  out[3] = max;
}

/**
 * x^r at even steps of x from `from` (R·E's cut, below which the R.E power counts as 0) to 1, for bounds on
 * x^r in between (powerBounds): entry m, entries[5m … 5m + 4], holds the step's start x_m, the end the
 * bounds are taken from (x_m for r ≥ 1, x_{m+1} for r < 1), its power, and the slopes of the bounds'
 * midpoint and half-width in the distance from it.
 */
export interface PowerTable {
  r: number;
  from: number;
  perStep: number;
  steps: number;
  entries: Float64Array;
}

/** Entries per step in PowerTable. */
const STRIDE = 5;

/** PowerTable for x^r (r > 0) on [R·E's cut, 1] in `steps` even steps, from clampedPow. */
export function powerTable(r: number, steps: number): PowerTable {
  // The cut is errorSurface's (negligibleBelow): above it each sample takes the power.
  const from = negligibleBelow(r),
    step = (1 - from) / steps;
  const x = (m: number) => (m === steps ? 1 : from + m * step);
  const entries = new Float64Array(STRIDE * (steps + 1));
  let p1 = clampedPow(from, r);
  for (let m = 0; m < steps; m++) {
    const x0 = x(m),
      x1 = x(m + 1),
      p0 = p1;
    p1 = clampedPow(x1, r);
    // On the step x^r lies between its chord (slope c) and the tangent at either end (slope r·x^r / x):
    // below the chord and above the tangents for r ≥ 1 (convex), the other way round for r < 1 (concave).
    // The tangent is taken at x0 for r ≥ 1 and at x1 for r < 1 (at x0 it may be vertical, x0 = 0), so
    // the bounds meet at that end and part linearly from it.
    const c = (p1 - p0) / (x1 - x0);
    const [ref, pRef] = r >= 1 ? [x0, p0] : [x1, p1];
    const tangent = (r * pRef) / ref;
    entries.set([x0, ref, pRef, (c + tangent) / 2, Math.abs(c - tangent) / 2], STRIDE * m);
  }
  entries.set([1, 1, 1, 0, 0], STRIDE * steps);
  return { r, from, perStep: 1 / step, steps, entries };
}

/**
 * The slack on each bound, relative to the upper one: the roundings of clampedPow (a few ulps) and of the
 * chord and tangent, each a sum of terms at most the upper bound (NOTES.md).
 */
const POW_SLACK = 1e-12;

/** Bounds on clampedPow(xv, r) for xv in (t.from, 1] from the table: returns their midpoint, writes their half-width into half[at]. */
export function powerBounds(t: PowerTable, xv: number, half: Float64Array, at: number): number {
  // The bounds are the chord and the tangent on the step holding xv; the half-width includes the slack.
  const { entries } = t;
  // The step's index to within one (the product rounds), then the step that holds xv.
  let k = STRIDE * Math.min(t.steps - 1, Math.floor((xv - t.from) * t.perStep));
  if (k > 0 && xv < (entries[k] as number)) k -= STRIDE;
  else if (xv > (entries[k + STRIDE] as number)) k += STRIDE;
  const d = xv - (entries[k + 1] as number);
  const mid = (entries[k + 2] as number) + (entries[k + 3] as number) * d,
    width = (entries[k + 4] as number) * Math.abs(d);
  half[at] = width + POW_SLACK * (mid + width);
  return mid;
}

/** An estimate of a standard deviation and a bound on its distance from the exact one. */
export interface StdEstimate {
  std: number;
  bound: number;
}

/** A bound on |fround(y) − y| for |y| ≤ 255: 2^−24·|y| (float32's relative rounding). */
const FLOAT32_ROUNDING = 255 * 2 ** -24;
/** A bound on the rounding of a standard deviation from sums of squares at |Y| ≤ 255, either way (NOTES.md). */
const STD_ROUNDING = 2e-4;

/** errorSurfaceStats(options).std to within `bound`, proven, each R.E power from `table` (made for options.r). */
export function errorSurfaceStdEstimate(options: SurfaceOptions, table: PowerTable): StdEstimate {
  // Each sample's R.E power is the midpoint of powerBounds' bounds; the standard deviation moves by at
  // most the root mean square of the samples' moves (NOTES.md). Only the samples that may take the power
  // are visited; the others of a row are summed from the columns' sums (columnsByReach).
  const grid = surfaceScene(options);
  if (grid.scene.r !== table.r)
    throw new RangeError(`the power table is for r = ${table.r}, not ${grid.scene.r}`);
  const nPhi = grid.cosPhi.length,
    nTheta = grid.thetaDeg.length;
  const row = new Float64Array(4),
    c = firstSample(grid),
    columns = columnsByReach(grid);
  let sum = 0,
    squares = 0,
    moves = 0;
  for (let j = 0; j < grid.rowSin.length; j++) {
    estimateRow(grid, j, c, table, columns, row);
    const weight = 2 * j === nTheta - 1 ? 1 : 2;
    sum += weight * (row[0] as number);
    squares += weight * (row[1] as number);
    moves += weight * (row[2] as number);
  }
  const count = nPhi * nTheta;
  return { std: shiftedMoments(c, sum, squares, count).std, bound: Math.sqrt(moves / count) + STD_ROUNDING };
}

/**
 * The columns of a scene by how far R·E reaches in them: R·E = sin²θ·G − L_z with G = 2 sin φ·(N·L / sin θ),
 * so a row takes the power only in the columns of largest G. `order` lists the columns that are not cut
 * off by G, largest first, with G and the suffix sums of cos^n(φ − φ_H) and its square in that order;
 * `cut` counts the columns the cut-off zeroes (N·L / sin θ clearly ≤ 0), `border` lists those too close to
 * its edge to tell (visited in every row).
 */
interface ColumnsByReach {
  order: Int32Array;
  reach: Float64Array;
  sum1: Float64Array;
  sum2: Float64Array;
  cut: number;
  border: number[];
}

/** The scene's ColumnsByReach (ties in the cut-off's sign: |N·L / sin θ| ≤ 1e-9 counts as the border). */
function columnsByReach(g: ReturnType<typeof surfaceScene>): ColumnsByReach {
  const { cosPhi, sinPhi, cosN, scene } = g;
  const kept: number[] = [],
    border: number[] = [];
  let cut = 0;
  const reachOf = new Float64Array(cosPhi.length);
  for (let i = 0; i < cosPhi.length; i++) {
    const a = -(cosPhi[i] as number) * scene.lx + (sinPhi[i] as number) * scene.lz;
    reachOf[i] = 2 * (sinPhi[i] as number) * a;
    if (!scene.cutoff || a > 1e-9) kept.push(i);
    else if (a < -1e-9) cut++;
    else border.push(i);
  }
  kept.sort((p, q) => (reachOf[q] as number) - (reachOf[p] as number));
  const n = kept.length,
    order = Int32Array.from(kept),
    reach = new Float64Array(n),
    sum1 = new Float64Array(n + 1),
    sum2 = new Float64Array(n + 1);
  for (let k = n - 1; k >= 0; k--) {
    const i = order[k] as number,
      cn = cosN[i] as number;
    reach[k] = reachOf[i] as number;
    sum1[k] = (sum1[k + 1] as number) + cn;
    sum2[k] = (sum2[k + 1] as number) + cn * cn;
  }
  return { order, reach, sum1, sum2, cut, border };
}

/** How many of `reach` (largest first) exceed `limit`. */
function countAbove(reach: Float64Array, limit: number): number {
  let lo = 0,
    hi = reach.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if ((reach[mid] as number) > limit) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/** Row j of errorSurfaceStdEstimate: Σ(y − c), Σ(y − c)² of its estimated samples y and Σe² of their bounds e, into out[0..2]. */
function estimateRow(
  g: ReturnType<typeof surfaceScene>,
  j: number,
  c: number,
  table: PowerTable,
  cols: ColumnsByReach,
  out: Float64Array,
): void {
  const { scene } = g;
  const st = g.rowSin[j] as number,
    stN = g.rowSinN[j] as number;
  // The columns that may take the power: R·E = st²·G − L_z > cut, with 1e-12 to spare for R·E's
  // rounding (the pole row, st = 0, is visited whole).
  const visit =
    st > 0 ? countAbove(cols.reach, (scene.reCut + scene.lz - 1e-12) / (st * st)) : cols.order.length;
  let sum = 0,
    squares = 0,
    moves = 0;
  for (let k = 0; k < visit + cols.border.length; k++) {
    const i = k < visit ? (cols.order[k] as number) : (cols.border[k - visit] as number);
    const re = reflectedDot(-st * (g.cosPhi[i] as number), st * (g.sinPhi[i] as number), scene);
    const nhN = stN * (g.cosN[i] as number);
    let y: number,
      e = FLOAT32_ROUNDING;
    if (re > scene.reCut) {
      // out[3] receives the power's half-width.
      y = 255 * (powerBounds(table, re, out, 3) - nhN);
      e += 255 * (out[3] as number);
    } else {
      // Cut off (NaN) or no power, as sampleY: the sample itself, up to its float32 rounding.
      y = sampleY(re, nhN, scene);
    }
    sum += y - c;
    squares += (y - c) * (y - c);
    moves += e * e;
  }
  // The rest: y = −255·stN·cos^n(φ − φ_H) (no power), and 0 in the columns cut off.
  const rest = cols.order.length - visit,
    ry = -255 * stN * (cols.sum1[visit] as number),
    ry2 = 255 * 255 * stN * stN * (cols.sum2[visit] as number);
  const zeros = cols.cut;
  out[0] = sum + ry - c * rest - c * zeros;
  out[1] = squares + ry2 - 2 * c * ry + c * c * rest + c * c * zeros;
  out[2] = moves + rest * FLOAT32_ROUNDING * FLOAT32_ROUNDING;
}
