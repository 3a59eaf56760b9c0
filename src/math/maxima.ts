/**
 * The largest pixel error over all normals (section "Characterizing the Maximum Error", Table 3). With
 * N = p·H + q·K + y·ŷ, Y grows with y² at fixed p = N·H, so its maximum lies on the meridian through H and
 * its minimum in the plane of L and E: two 1-D searches in the angle from H, exact for any exponent.
 * The derivation, and the cut-off's boundary supremum, are in src/math/NOTES.md ("The largest error").
 */
import { cosDeg, DEG } from './angles.ts';
import { argmaxAngle } from './minimise.ts';
import { cosPow, powOneMinus, sinSquared, yCoplanar } from './pixel-error.ts';
import { blinnExponentOf, exponent, inRange } from './validate.ts';

/** The extreme of Y with the largest magnitude (signed) and where it lies in the paper's frame. */
export interface MaxError {
  value: number;
  phiDeg: number;
  thetaDeg: number;
}

/** Y⁺ = 255((1 − 2cos²β·sin²ν)^r − cos^n ν): Y on the meridian through H at ν from H (eq. 7). */
export function yMeridian(p: number, s: number, cb2: number, r: number, n: number): number {
  // p = cos ν, s = sin²(ν/2); there R·E = 2cos²β·p² − cos 2β = 1 − 2cos²β·sin²ν (eq. 7), exact for any
  // exponent.
  return 255 * (powOneMinus(2 * cb2 * sinSquared(p, s), r) - cosPow(p, s, n));
}

/** ν in degrees from s = sin²(ν/2). */
export function nuFromS(s: number): number {
  return (2 * Math.asin(Math.sqrt(s))) / DEG;
}

/**
 * A p > 0 on the meridian where Y⁺(p) is within 0.01 of its limit Y⁺(0): Y⁺ loses at most 255·p^{fr}
 * there (the R.E term only grows with p), so p = (0.005/255)^{1/(fr)}, at most 1e−9. For f·r below about
 * 0.014 that p underflows and the smallest double is returned, which then falls short by more than 0.01.
 */
function nearGrazing(n: number): number {
  const p = n === 0 ? 1e-9 : Math.min(1e-9, Math.pow(0.005 / 255, 1 / n));
  return p > 0 ? p : Number.MIN_VALUE;
}

/** maxPixelError's positive candidate without the cut-off: u = max Y⁺ on the meridian through H (n = f·r, checked). */
export function meridianMax(leDeg: number, r: number, n: number): number {
  const cb = cosDeg(leDeg / 2),
    cb2 = cb * cb;
  const upper = (p: number, s: number) => yMeridian(p, s, cb2, r, n);
  const up = argmaxAngle(upper, Math.max(n, r, 1));
  return upper(up.p, up.s);
}

/** maxPixelError's two candidates without the cut-off: u = max Y⁺ on the meridian, v = −min Y⁻ in the plane. */
export function meridianAndPlane(leDeg: number, r: number, n: number): { u: number; v: number } {
  // u is on the meridian through H, v in the plane of L and E (NOTES.md, "The best factor"); maxPixelError's
  // extreme is u when u ≥ v, else −v. For inputs already checked (n = f·r).
  const lower = (p: number, s: number) => yCoplanar(p, s, r, n);
  const lo = argmaxAngle((p, s) => -lower(p, s), Math.max(n, r, 1));
  return { u: meridianMax(leDeg, r, n), v: -lower(lo.p, lo.s) };
}

/** Table 3: the signed extreme of Y = 255((R·E)^r − (N·H)^{fr}) of largest magnitude over all normals, with its (φ, θ). */
export function maxPixelError(leDeg: number, r: number, f = 4, cutoff = false): MaxError {
  // Over φ, θ ∈ [0°, 180°]; with `cutoff`, over the normals with N·L > 0 only (Y is 0 elsewhere). [L,E] =
  // 180° returns the limit (255 at N = [0, 1, 0] as H → [−1, 0, 0]; 0 with the cut-off, which then zeroes
  // every normal). r = 0 (both models constant 1) gives 0 at the highlight. With the cut-off the largest Y
  // may be a supremum, approached as N → ŷ on the boundary N·L = 0 (past [L,E] = 90°, when f·r is small):
  // that supremum is returned, at a drawn normal attaining it to 0.01. Exact for every finite exponent
  // (computed in the angle from H, no dot product to round past 1). Throws a RangeError for [L,E] outside
  // [0°, 180°], a negative or non-finite r or f, or f·r = Infinity.
  inRange('le', leDeg, 0, 180);
  exponent('r', r);
  const n = blinnExponentOf(r, f);
  const cb = cosDeg(leDeg / 2),
    cb2 = cb * cb;
  const phiH = 90 - leDeg / 2;
  if (r === 0 || (cutoff && leDeg === 180)) return { value: 0, phiDeg: phiH, thetaDeg: 90 };
  const m = Math.max(n, r, 1);
  const upper = (p: number, s: number) => yMeridian(p, s, cb2, r, n);
  const lower = (p: number, s: number) => yCoplanar(p, s, r, n);
  // The meridian is searched from p = 0 even with the cut-off, which zeroes that one normal (N = ŷ, N·L = 0):
  // when Y⁺ is largest there, its value is a supremum approached as p → 0, returned at a p that attains it
  // to 0.01. The plane's search starts at p = sin β, a drawn normal.
  const up = argmaxAngle(upper, m);
  const atPole = cutoff && upper(0, 0.5) >= upper(up.p, up.s);
  const lo = argmaxAngle((p, s) => -lower(p, s), m, cutoff ? Math.sin((leDeg * DEG) / 2) : 0);
  const yUp = atPole ? upper(0, 0.5) : upper(up.p, up.s),
    yLo = lower(lo.p, lo.s);
  if (yUp >= -yLo) {
    // N = p·H + √(1 − p²)·ŷ on the meridian through H: θ = 90° − ν, or atan2(p, √(1 − p²)) near the pole.
    const p = atPole ? nearGrazing(n) : up.p;
    const thetaDeg = up.s < 0.25 && !atPole ? 90 - nuFromS(up.s) : Math.atan2(p, Math.sqrt(1 - p * p)) / DEG;
    return { value: yUp, phiDeg: phiH, thetaDeg };
  }
  // N coplanar with L and E at ν from H: on the side away from L (always inside φ ≤ 180°), or, with the
  // cut-off, on L's side, where N·L = cos(β − ν) > 0 for every p ≥ sin β searched (the other side's
  // N·L = cos(β + ν) reaches 0 at that end).
  const nu = nuFromS(lo.s);
  return { value: yLo, phiDeg: cutoff ? Math.max(0, phiH - nu) : phiH + nu, thetaDeg: 90 };
}
