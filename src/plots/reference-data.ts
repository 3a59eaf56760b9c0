/**
 * The numbers of the physical-reference figure ("Against a physical reference"; Hall's remark,
 * quoted by the paper, that N·H follows Torrance–Sparrow more closely than R·E): the three lobes along two
 * great circles through H, and compareToReference's verdict. Everything from the math module.
 */
import {
  alphaFromBlinnExponent,
  beckmannD,
  blinnSpecular,
  compareToReference,
  phongSpecular,
  type ReferenceComparison,
} from '../math/index.ts';
import { normalInfo } from './surface-data.ts';

/** The two great circles through the highlight N = H of the paper's frame (Figure 4). */
export type ProfileKind = 'meridian' | 'coplanar';

/** The three lobes along one circle, each 1 at N = H, against the signed angle from H in degrees. */
export interface LobeProfile {
  kind: ProfileKind;
  x: number[];
  re: number[];
  nh: number[];
  ref: number[];
}

/** Lobe values below this are drawn but do not widen the plotted range. */
const VISIBLE = 1e-3;

/** Samples of a drawn profile. */
const SAMPLES = 400;

/**
 * The normal at signed angle x from H: on the meridian φ = 90° − [L,E]/2, θ = 90° − x (x > 0 towards +y);
 * in the coplanar plane θ = 90°, φ = φ_H + x (x > 0 towards E, x < 0 towards L).
 */
function anglesAt(kind: ProfileKind, le: number, x: number): { phi: number; theta: number } {
  const phiH = 90 - le / 2;
  return kind === 'meridian' ? { phi: phiH, theta: 90 - x } : { phi: phiH + x, theta: 90 };
}

/** The x range of a circle within the hemisphere of Figure 4 (φ, θ ∈ [0°, 180°]). */
function domain(kind: ProfileKind, le: number): [number, number] {
  const phiH = 90 - le / 2;
  return kind === 'meridian' ? [-90, 90] : [-phiH, 180 - phiH];
}

/** (R·E)^r, (N·H)^{fr} and D(N·H)/D(1) (Beckmann, α = √(2/(fr + 2))) at one signed angle from H. */
function lobesAt(kind: ProfileKind, le: number, r: number, f: number, alpha: number, x: number) {
  const { phi, theta } = anglesAt(kind, le, x);
  const { re, nh } = normalInfo(phi, theta, le);
  return {
    re: phongSpecular(re, r),
    nh: blinnSpecular(nh, f * r),
    ref: nh > 0 ? beckmannD(Math.min(1, nh), alpha) / beckmannD(1, alpha) : 0,
  };
}

/**
 * The farthest x from H, on the side `sign`, where a lobe still reaches VISIBLE, within [0, limit]: the lobes
 * fall away from H (for n ≥ 2), so steps doubling from 0.1° bracket it and a bisection narrows it to 0.01°.
 */
function extent(g: (x: number) => number, sign: 1 | -1, limit: number): number {
  let inside = 0,
    step = 0.1;
  while (inside < limit && g(sign * Math.min(limit, inside + step)) >= VISIBLE) {
    inside = Math.min(limit, inside + step);
    step *= 2;
  }
  let outside = Math.min(limit, inside + step);
  if (inside >= limit) return limit;
  while (outside - inside > 0.01) {
    const mid = (inside + outside) / 2;
    if (g(sign * mid) >= VISIBLE) inside = mid;
    else outside = mid;
  }
  return outside;
}

/** The R.E, N.H and Beckmann lobes along one circle through H, at 400 samples where any reaches 1e-3. */
export function lobeProfile(kind: ProfileKind, le: number, r: number, f: number): LobeProfile {
  // For [L,E], r and f, over the range where any of them reaches 1e-3, padded by 10%, with x = 0 among the
  // samples.
  const alpha = alphaFromBlinnExponent(f * r);
  const [a, b] = domain(kind, le);
  const g = (x: number) => {
    const v = lobesAt(kind, le, r, f, alpha, x);
    return Math.max(v.re, v.nh, v.ref);
  };
  let lo = -extent(g, -1, -a),
    hi = extent(g, 1, b);
  const pad = Math.max(0.5, 0.1 * (hi - lo));
  lo = Math.max(a, lo - pad);
  hi = Math.min(b, hi + pad);
  const xs = Array.from({ length: SAMPLES }, (_, k) => lo + ((hi - lo) * k) / (SAMPLES - 1));
  xs.push(0);
  xs.sort((p, q) => p - q);
  const out: LobeProfile = { kind, x: xs, re: [], nh: [], ref: [] };
  for (const x of xs) {
    const v = lobesAt(kind, le, r, f, alpha, x);
    out.re.push(v.re);
    out.nh.push(v.nh);
    out.ref.push(v.ref);
  }
  return out;
}

/** compareToReference (Beckmann, no cut-off) for the settings, or the reason it is undefined (r or f = 0). */
export function comparison(le: number, r: number, f: number): ReferenceComparison | string {
  if (!(r > 0 && f > 0)) return 'There is no lobe to compare for r = 0 or f = 0 (n = f·r must be above 0).';
  return compareToReference({ leDeg: le, r, f });
}
