/**
 * The two specular models (section "Some History"): Phong's (R·E)^r and Blinn's (N·H)^n. Negative dot
 * products are clamped to 0 and those past 1 (a rounding of unit vectors) to 1, and 0^0 = 1, so an exponent of 0 gives a constant 1. With `cutoff`, the term
 * is 0 where N·L ≤ 0, as most renderers do (the discontinuity the paper points out in Figure 2).
 * The GLSL chunks in src/shaders mirror these functions under the same names (stepPow and
 * powZeroBelow, a CPU loop's shortcuts to clampedPow, have no twin). The three model functions check their arguments (a RangeError names a
 * non-finite dot product or a negative or non-finite exponent); the inner loops of the error surfaces,
 * searches and quadratures call clampedPow on numbers already checked.
 */
import { blinnExponentOf, exponent, finite } from './validate.ts';

/** max(x, 0)^e for e ≥ 0, with 0^0 = 1, computed as exp(e·log x) as GLSL's pow is. */
export function clampedPow(x: number, e: number): number {
  // GLSL's pow goes via exp2/log2: in V8 this is about three times faster than Math.pow and within a few
  // ulps of it for the exponents used here.
  return x > 0 ? Math.exp(e * Math.log(x)) : e === 0 ? 1 : 0;
}

/** The x below which clampedPow(x, e) is exactly 0, e·log x being below −750, past exp's underflow (−745.1); −∞ for e = 0. */
export function powZeroBelow(e: number): number {
  // A margin of 5 past the underflow keeps a rounding of log x from mattering: a skip by this returns the
  // same 0 that clampedPow would.
  return e > 0 ? Math.exp(-750 / e) : -Infinity;
}

/** 2e when e > 0 is a multiple of ½ up to 2^19 (the r control moves in steps of ½), for halfIntegerPow; else 0. */
export function halfSteps(e: number): number {
  return Number.isInteger(2 * e) && e > 0 && 2 * e <= 1 << 20 ? 2 * e : 0;
}

/** x^(k/2) for x in (0, 1] and a whole k ≥ 1 (halfSteps), by repeated squaring and √x for an odd k. */
function halfIntegerPow(x: number, k: number): number {
  // At most 20 squarings: about five times faster than clampedPow's log and exp, within 1e-13 of it. The
  // RMS quadrature and the finite-distance search take (R·E)^r by it (stepPow); the shaders, and the
  // other searches, keep clampedPow.
  let p = k & 1 ? Math.sqrt(x) : 1,
    b = x;
  for (let e = k >> 1; e > 0; e >>= 1) {
    if (e & 1) p *= b;
    b *= b;
  }
  return p;
}

/** clampedPow(x, e) for x ≤ 1, by halfIntegerPow when twoE = halfSteps(e) is not 0. */
export function stepPow(x: number, e: number, twoE: number): number {
  return twoE > 0 ? (x > 0 ? halfIntegerPow(x, twoE) : 0) : clampedPow(x, e);
}

/** (max(R·E, 0))^r, or 0 where `cutoff` and N·L ≤ 0: Phong's R.E model. */
export function phongSpecular(re: number, r: number, nl = 1, cutoff = false): number {
  finite('re', re);
  exponent('r', r);
  return cutoff && finite('nl', nl) <= 0 ? 0 : clampedPow(Math.min(1, re), r);
}

/** (max(N·H, 0))^n, or 0 where `cutoff` and N·L ≤ 0: Blinn's N.H model. */
export function blinnSpecular(nh: number, n: number, nl = 1, cutoff = false): number {
  finite('nh', nh);
  exponent('n', n);
  return cutoff && finite('nl', nl) <= 0 ? 0 : clampedPow(Math.min(1, nh), n);
}

/** Figure 5's signed pixel error Y = 255((R·E)^r − (N·H)^{fr}), both terms clamped (and cut off) as above. */
export function pixelError(re: number, nh: number, r: number, f: number, nl = 1, cutoff = false): number {
  exponent('r', r);
  const n = blinnExponentOf(r, f);
  return 255 * (phongSpecular(re, r, nl, cutoff) - blinnSpecular(nh, n, nl, cutoff));
}
