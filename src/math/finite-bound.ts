/**
 * An upper bound of |Y| = 255|(R·E)^r − (N·H)^n| over the normals near a given one, for an eye and a light
 * at finite distances: what finite.ts's search prunes its grid by. NOTES.md ("Finite eyes and lights")
 * derives the rates and curvatures it uses.
 */
import { clampedPow, stepPow } from './models.ts';

/** (R·E)^r of the scene for R·E ≤ 1 (eq. 1's Phong term): 0 below reZero, by squaring when 2r is whole (stepPow). */
export function rePow(s: BoundScene, re: number): number {
  return re < s.reZero ? 0 : stepPow(re, s.r, s.twoR);
}

/** (N·H)^n of the scene for N·H ≤ 1 (eq. 2's Blinn term): 0 below nhZero, else by log and exp. */
export function nhPow(s: BoundScene, nh: number): number {
  // Not by squaring: n = f·r runs to 16 000, where its ~14 squarings are slower than a log and an exp.
  return nh < s.nhZero ? 0 : clampedPow(nh, s.n);
}

/** What the bound reads of a finite scene (finite.ts's Scene has all of it). */
export interface BoundScene {
  r: number;
  n: number;
  cutoff: boolean;
  eyeInf: boolean;
  eyeDist: number;
  lightInf: boolean;
  lightDist: number;
  /** The light's direction from the centre, [ldx, 0, ldz]. */
  ldx: number;
  ldz: number;
  /** powZeroBelow(r) and powZeroBelow(n): R·E and N·H below these give a power of exactly 0. */
  reZero: number;
  nhZero: number;
  /** halfSteps(r): 2r when r is a multiple of ½ (every value the r control takes), else 0. */
  twoR: number;
}

/**
 * The geometry at the bound's centre N: E, L, the reciprocal distances 1/|eye − N| and 1/|light − N| (0 at
 * infinity), N·E, N·L, L·E and the tangential parts E_t = E − (N·E)N, L_t = L − (N·L)N.
 */
const AT = {
  nx: 0,
  ny: 0,
  nz: 1,
  ex: 0,
  ey: 0,
  ez: 1,
  lx: 0,
  ly: 0,
  lz: 1,
  iE: 0,
  iL: 0,
  en: 0,
  nl: 0,
  le: 0,
  etx: 0,
  ety: 0,
  etz: 0,
  ltx: 0,
  lty: 0,
  ltz: 0,
};

/** Fills AT for the unit normal N. */
function geometryAt(s: BoundScene, nx: number, ny: number, nz: number): void {
  const a = AT;
  a.nx = nx;
  a.ny = ny;
  a.nz = nz;
  a.ex = 0;
  a.ey = 0;
  a.ez = 1;
  a.iE = 0;
  a.lx = s.ldx;
  a.ly = 0;
  a.lz = s.ldz;
  a.iL = 0;
  if (!s.eyeInf) {
    const uz = s.eyeDist - nz,
      k = 1 / Math.sqrt(nx * nx + ny * ny + uz * uz);
    a.ex = -nx * k;
    a.ey = -ny * k;
    a.ez = uz * k;
    a.iE = k;
  }
  if (!s.lightInf) {
    const ux = s.lightDist * s.ldx - nx,
      uz = s.lightDist * s.ldz - nz,
      k = 1 / Math.sqrt(ux * ux + ny * ny + uz * uz);
    a.lx = ux * k;
    a.ly = -ny * k;
    a.lz = uz * k;
    a.iL = k;
  }
  a.en = nx * a.ex + ny * a.ey + nz * a.ez;
  a.nl = nx * a.lx + ny * a.ly + nz * a.lz;
  a.le = a.lx * a.ex + a.ly * a.ey + a.lz * a.ez;
  a.etx = a.ex - a.en * nx;
  a.ety = a.ey - a.en * ny;
  a.etz = a.ez - a.en * nz;
  a.ltx = a.lx - a.nl * nx;
  a.lty = a.ly - a.nl * ny;
  a.ltz = a.lz - a.nl * nz;
}

/** An upper bound of |Y| (Figure 5's error at finite distances) over the normals within `delta` radians of the unit normal N. */
export function finiteBound(s: BoundScene, nx: number, ny: number, nz: number, delta: number): number {
  // Y lies between −255(N·H)^n and 255(R·E)^r, and each of R·E and N·H is bounded by the smaller of its
  // value at N plus a bound of its rate times delta, and its value plus its exact gradient at N times delta
  // plus a bound of its second derivative times delta²/2 (NOTES.md). 0 where the eye sees none of those
  // normals (or the cut-off removes them all).
  const kE = s.eyeInf ? 0 : 1 / (s.eyeDist - 1),
    kL = s.lightInf ? 0 : 1 / (s.lightDist - 1);
  geometryAt(s, nx, ny, nz);
  const { en, nl, le } = AT;
  if (en + (1 + kE) * delta < 0 || (s.cutoff && nl + (1 + kL) * delta <= 0)) return 0;
  const re0 = 2 * en * nl - le,
    re = Math.min(
      re0 + (4 + 3 * (kE + kL)) * delta,
      re0 + reGradient() * delta + reCurvature(kE, kL) * delta * delta,
      reSeen(kE, kL, delta),
    );
  const sx = AT.lx + AT.ex,
    sy = AT.ly + AT.ey,
    sz = AT.lz + AT.ez,
    sLen = Math.sqrt(sx * sx + sy * sy + sz * sz),
    k = kE + kL,
    sMin = sLen - k * delta;
  let nh = 1;
  if (sMin > 0) {
    const nh0 = (nl + en) / sLen;
    const mE = kE + 2 * kE * kE,
      mL = kL + 2 * kL * kL;
    const curvature = 1 + (2 * k + mE + mL) / sMin + (2 * k * k) / (sMin * sMin);
    nh = Math.min(
      nh0 + (1 + k / sMin) * delta,
      nh0 + nhGradient(nh0, sx / sLen, sy / sLen, sz / sLen, sLen) * delta + (curvature / 2) * delta * delta,
    );
  }
  return 255 * Math.max(rePow(s, Math.min(1, re)), nhPow(s, Math.min(1, nh)));
}

/** |∇(R·E)| at AT's N, R·E = 2(N·E)(N·L) − L·E with E and L turning as N moves. */
function reGradient(): number {
  // ∇(N·E) = E_t(1 + (N·E)/|eye − N|), ∇(N·L) likewise, ∇(L·E) = −(E_t − (L·E)L_t)/|light − N| − (L_t − (L·E)E_t)/|eye − N|.
  const { en, nl, le, iE, iL } = AT;
  const a = 2 * nl * (1 + en * iE) + iL - le * iE,
    b = 2 * en * (1 + nl * iL) + iE - le * iL;
  const gx = a * AT.etx + b * AT.ltx,
    gy = a * AT.ety + b * AT.lty,
    gz = a * AT.etz + b * AT.ltz;
  return Math.sqrt(gx * gx + gy * gy + gz * gz);
}

/**
 * A bound of R·E over the normals within delta of AT's N that the eye sees: there N·E ≥ 0, so
 * 2(N·E)(N·L) ≤ 2·max(N·E)·max(N·L, 0), and −L·E is bounded to second order. Near the rim with the light
 * behind (N·L < 0), where R·E peaks on the rim and grows past it, this is much the tightest.
 */
function reSeen(kE: number, kL: number, delta: number): number {
  const { en, nl, le, iE, iL } = AT;
  const enMax = en + (1 + kE) * delta,
    nlMax = nl + (1 + kL) * delta;
  // ∇(L·E) = −(E_t − (L·E)L_t)/|light − N| − (L_t − (L·E)E_t)/|eye − N|; |(L·E)''| ≤ m_E + m_L + 2k_E k_L.
  const gx = -iL * (AT.etx - le * AT.ltx) - iE * (AT.ltx - le * AT.etx),
    gy = -iL * (AT.ety - le * AT.lty) - iE * (AT.lty - le * AT.ety),
    gz = -iL * (AT.etz - le * AT.ltz) - iE * (AT.ltz - le * AT.etz);
  const mE = kE + 2 * kE * kE,
    mL = kL + 2 * kL * kL;
  const leMin =
    le - Math.sqrt(gx * gx + gy * gy + gz * gz) * delta - ((mE + mL + 2 * kE * kL) / 2) * delta * delta;
  return 2 * Math.max(0, enMax) * Math.max(0, nlMax) - leMin;
}

/** Half a bound of |d²(R·E)/dt²| along any unit-speed great circle (4 with both at infinity; NOTES.md). */
function reCurvature(kE: number, kL: number): number {
  const mE = kE + 2 * kE * kE,
    mL = kL + 2 * kL * kL;
  const c1 = 1 + 2 * kE + mE,
    c2 = 1 + 2 * kL + mL,
    c3 = mE + mL + 2 * kE * kL;
  return (2 * (c1 + 2 * (1 + kE) * (1 + kL) + c2) + c3) / 2;
}

/** |∇(N·H)| at AT's N, N·H = N·Ŝ with Ŝ = [hx, hy, hz] = S/|S|, S = L + E, turning as N moves. */
function nhGradient(nh: number, hx: number, hy: number, hz: number, sLen: number): number {
  // For v ⊥ N: dE = −(v − E(E·v))/|eye − N|, dL likewise, and d(N·H) = v·Ŝ + (N·dS − (N·H)(Ŝ·dS))/|S|, with
  // N·dE = (N·E)(E·v)/|eye − N| and Ŝ·E = Ŝ·L = (1 + L·E)/|S| = q.
  const { en, nl, le, iE, iL } = AT;
  const q = (1 + le) / sLen;
  const a = 1 + (nh * (iE + iL)) / sLen,
    b = (iE * (en - nh * q)) / sLen,
    c = (iL * (nl - nh * q)) / sLen;
  const gx = a * (hx - nh * AT.nx) + b * AT.etx + c * AT.ltx,
    gy = a * (hy - nh * AT.ny) + b * AT.ety + c * AT.lty,
    gz = a * (hz - nh * AT.nz) + b * AT.etz + c * AT.ltz;
  return Math.sqrt(gx * gx + gy * gy + gz * gz);
}
