/**
 * The f of eq. 4 that makes (N·H)^{fr} closest to (R·E)^r over all normals, for the largest |Y| ('max',
 * Table 3's measure: the crossing of the meridian and coplanar extremes, found by Brent's method) or the
 * solid-angle RMS of Y ('rms'); the r → ∞ limit f = 4cos([L,E]/2); Table 3's 90° column in closed form.
 * Derivations in src/math/NOTES.md ("The best factor").
 */
import { cosDeg } from './angles.ts';
import { yCoplanar } from './pixel-error.ts';
import { maxPixelError, meridianAndPlane, meridianMax, nuFromS, type MaxError } from './maxima.ts';
import { argmaxAngle, brentBracket, minimiseBySlope } from './minimise.ts';
import { rmsNodes, rmsOnNodes, rmsSlopes } from './rms-quadrature.ts';
import { blinnExponentOf, exponent, inRange, sampledExponents } from './validate.ts';

/** The range of f searched by `bestFactor` up to [L,E] = 172°: [1/16, 16] (past it, see factorRange). */
export const F_RANGE: readonly [number, number] = [1 / 16, 16];

/** The f searched at [L,E]: F_RANGE, reaching down to cos([L,E]/2)/4 where that falls below 1/16. */
export function factorRange(leDeg: number): [number, number] {
  // Its lower end is lowered to cos([L,E]/2)/4 — a quarter of the large-r optimum 4cos([L,E]/2), which
  // finite r only raises — once that falls below 1/16 (past ≈ 172°). [L,E] = 180° keeps F_RANGE: every f
  // leaves the error 255 there.
  inRange('le', leDeg, 0, 180);
  const quarter = cosDeg(leDeg / 2) / 4;
  return [leDeg < 180 ? Math.min(F_RANGE[0], quarter) : F_RANGE[0], F_RANGE[1]];
}

/** The best f, the error it leaves, and the interval of f attaining that error (fLow = f; fHigh = f unless flat). */
export interface BestFactor {
  f: number;
  error: number;
  fLow: number;
  fHigh: number;
}

/** The RMS of Figure 5's Y over the hemisphere of normals, √(∫ Y² dΩ / 2π), to 1e-6 relative. */
export function rmsPixelError(leDeg: number, r: number, f = 4): number {
  // dΩ = sin θ dθ dφ, no N·L cut-off; [L,E] = 180° uses H's limit [−1, 0, 0]. Every panel edge lies on a
  // kink of Y² (where R·E or N·H is clamped) and the panels follow the lobe's width, so the relative
  // accuracy is 1e-6 or better for every r ≥ 1 (tested against the exact 1-D integral at [L,E] = 0° and
  // adaptive quadrature elsewhere). Throws a RangeError for [L,E] outside [0°, 180°], a bad r or f, or r or
  // f·r above 1e8.
  inRange('le', leDeg, 0, 180);
  const n = sampledExponents(r, f);
  return rmsOnNodes(rmsNodes(leDeg, r, n), n);
}

/** |maxPixelError| as a function of f (inputs already checked). */
function maxAbs(leDeg: number, r: number, f: number): number {
  return Math.abs(maxPixelError(leDeg, r, f).value);
}

/**
 * The crossing of u and v: the least f in [lo, hi] where u ≥ v (maxPixelError's extreme is positive), to
 * 1e-12·hi, and |maxPixelError| there (max(u, v), from the search's own evaluation). u − v rises with f, so
 * Brent's method (brentBracket) closes in on its zero in a few steps.
 */
function crossing(leDeg: number, r: number, lo: number, hi: number): { f: number; error: number } {
  const seen = new Map<number, number>();
  const d = (f: number) => {
    const { u, v } = meridianAndPlane(leDeg, r, f * r);
    seen.set(f, Math.max(u, v));
    return u - v;
  };
  const dLo = d(lo),
    dHi = d(hi);
  const f = dLo >= 0 ? lo : dHi < 0 ? hi : brentBracket(d, lo, hi, dLo, dHi, 1e-12 * hi)[1];
  return { f, error: seen.get(f) as number };
}

/**
 * The largest f in [lo, hi] whose |maxPixelError| is within 1e-7 (relative) of `level`: steps from lo
 * growing fourfold until one leaves that level, then Brent's method (brentBracket) on |maxPixelError| − that
 * level, which is continuous and rises past the plateau, to 1e-12·hi; the tolerance absorbs maxPixelError's
 * own rounding on the plateau (about 1e-9 relative).
 */
function plateauEnd(leDeg: number, r: number, lo: number, hi: number, level: number): number {
  const cap = level * (1 + 1e-7) + 1e-12;
  // Every f evaluated lies past the crossing (at least 1e-9·hi above lo, the crossing found to 1e-12·hi),
  // where u ≥ v: |maxPixelError| is u there, and the plane's search is not needed.
  const excess = (f: number) => meridianMax(leDeg, r, f * r) - cap;
  // At lo the error is `level` itself (bestForMax passes its own minimiser).
  let a = lo,
    ea = level - cap;
  for (let step = 1e-9 * hi; a < hi; step *= 4) {
    const b = Math.min(hi, a + step),
      eb = excess(b);
    if (eb > 0) return ea < 0 ? brentBracket(excess, a, b, ea, eb, 1e-12 * hi)[0] : a;
    [a, ea] = [b, eb];
  }
  return hi;
}

/** The 'max' metric: the crossing of u and v, and the plateau of minimisers that may follow it. */
function bestForMax(leDeg: number, r: number): BestFactor {
  const [lo, hi] = factorRange(leDeg);
  const { f: fc, error: atFc } = crossing(leDeg, r, lo, hi);
  // Just below the crossing v dominates, just above u: take the better side.
  const below = Math.max(lo, fc * (1 - 1e-12)),
    atBelow = maxAbs(leDeg, r, below);
  const [fBest, error] = atBelow < atFc ? [below, atBelow] : [fc, atFc];
  return { f: fBest, error, fLow: fBest, fHigh: plateauEnd(leDeg, r, fBest, hi, error) };
}

/**
 * The 'rms' metric: the zero of d(∫ Y² dΩ)/d log f by safeguarded Halley steps (the third derivative costs
 * no exp more than the first two: one evaluation fewer than Newton's at [L,E] near 180°) over factorRange
 * (the RMS is unimodal in f, tested), on one rule fine enough for f = 16, from a guess near the optimum.
 */
function bestForRms(leDeg: number, r: number): BestFactor {
  const range = factorRange(leDeg);
  const nodes = rmsNodes(leDeg, r, range[1] * r, range[0] * r);
  const [lo, hi] = range.map(Math.log) as [number, number];
  // The guess: the large-r 'max' optimum 4cos([L,E]/2), at least 0.7, raised for small r (measured within
  // 40% of the RMS optimum over [L,E] and r; Halley's steps do the rest).
  const guess = Math.log(Math.max(0.7, bestFactorLimit(leDeg).f) * (1 + 1 / (2 * r)));
  const { x, at } = minimiseBySlope((t) => rmsSlopes(nodes, r * Math.exp(t)), lo, hi, NEWTON_LAST, guess);
  // The last Newton step (at most NEWTON_LAST) is taken on the quadratic model instead of evaluated: x to
  // O(step²) and S to O(step³), both far below 1e-12 relative.
  const step = at.d2s > 0 ? -at.ds / at.d2s : 0;
  const last = Math.abs(step) <= NEWTON_LAST && x + step >= lo && x + step <= hi;
  const f = Math.exp(last ? x + step : x),
    s = last ? at.s + (at.ds * step) / 2 : at.s;
  return { f, error: Math.sqrt(s / (2 * Math.PI)), fLow: f, fHigh: f };
}

/** The Newton step in log f below which bestFactor's 'rms' search takes it on the model (NOTES.md). */
const NEWTON_LAST = 1e-5;

/** The f minimising the largest |Y| ('max', Table 3's measure) or the RMS of Y ('rms'), and that error. */
export function bestFactor(leDeg: number, r: number, metric: 'max' | 'rms' = 'max'): BestFactor {
  // f is searched in factorRange([L,E]); the smallest minimiser wins when several f tie (for small r near
  // 180° a plateau of minimisers may reach below the range). r = 0 makes Y ≡ 0 for every f (f = 1/16, fHigh
  // = 16, error 0); so does [L,E] = 180° for 'max', with error 255. Throws a RangeError for [L,E] outside
  // [0°, 180°], a bad r, or an unknown metric.
  inRange('le', leDeg, 0, 180);
  exponent('r', r);
  if (metric !== 'max' && metric !== 'rms') {
    throw new RangeError(`metric must be 'max' or 'rms', got ${String(metric)}`);
  }
  if (metric === 'rms') sampledExponents(r, F_RANGE[1]);
  if (r === 0) return { f: F_RANGE[0], error: 0, fLow: F_RANGE[0], fHigh: F_RANGE[1] };
  return metric === 'max' ? bestForMax(leDeg, r) : bestForRms(leDeg, r);
}

/** The r → ∞ limit of bestFactor(le, r, 'max'): f = 4cos([L,E]/2), error 255·m^{m/(1−m)}(1 − m). */
export function bestFactorLimit(leDeg: number): { f: number; error: number } {
  // m = cos([L,E]/2): the error is 0 at [L,E] = 0° and 255 at 180° (derivation in NOTES.md). It describes
  // finite r once the meridian lobe is narrow, r·cos²([L,E]/2) ≫ 1 (within 0.01 in f at r = 1000 up to
  // 150°).
  inRange('le', leDeg, 0, 180);
  const m = cosDeg(leDeg / 2);
  if (m >= 1) return { f: 4, error: 0 };
  if (m <= 0) return { f: 0, error: 255 };
  return { f: 4 * m, error: 255 * Math.pow(m, m / (1 - m)) * (1 - m) };
}

/** Table 3 at [L,E] = 90° in closed form on the meridian: what maxPixelError(90, r, f) returns. */
export function maxPixelError90(r: number, f = 4): MaxError {
  // Y⁺ = 255(t − t^{f/2}) with t = p^{2r}, maximal at t* = (2/f)^{1/(f/2 − 1)} (NOTES.md); the coplanar
  // minimum numerically. The result is the signed extreme of larger magnitude (the positive one on a tie)
  // and its (φ, θ), θ ≤ 90°.
  exponent('r', r);
  const n = blinnExponentOf(r, f);
  if (r === 0) return { value: 0, phiDeg: 45, thetaDeg: 90 };
  let up = 0,
    sUp = 0;
  if (f > 2) {
    const t = Math.pow(2 / f, 1 / (f / 2 - 1));
    up = 255 * t * (1 - 2 / f);
    // cos^{2r} ν = t: sin²(ν/2) = (1 − t^{1/(2r)})/2, kept exact for large r.
    sUp = -Math.expm1(Math.log(t) / (2 * r)) / 2;
  }
  const lower = (p: number, s: number) => yCoplanar(p, s, r, n);
  const at = argmaxAngle((p, s) => -lower(p, s), Math.max(n, r, 1));
  const lo = lower(at.p, at.s);
  if (up >= -lo) return { value: up, phiDeg: 45, thetaDeg: 90 - nuFromS(sUp) };
  return { value: lo, phiDeg: 45 + nuFromS(at.s), thetaDeg: 90 };
}
