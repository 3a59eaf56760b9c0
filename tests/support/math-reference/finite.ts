/**
 * The math module as it was before it was made fast enough for a slider, kept as the reference the
 * faster implementations are tested against (tests/math/fast-vs-reference.test.ts) and benchmarked
 * beside (tests/bench/math.ts). Not part of the package.
 *
 * Figure 5's error for an eye and a light at finite distances from the unit sphere (the paper's remark after
 * eq. 12: "the error increases as the eye is brought closer"): the surface, its largest value by a 2-D
 * search, the sweep over distance, and the highlight point. The scene, visibility and degenerate cases are
 * set out in src/math/NOTES.md ("Finite eyes and lights").
 */
import { cosDeg, DEG, sinDeg } from '../../../src/math/angles.ts';
import { lobeWidth } from '../../../src/math/hemisphere.ts';
import { surfaceGrid, type ErrorSurface } from './pixel-error.ts';
import type { MaxError } from '../../../src/math/maxima.ts';
import { maxPixelError } from '../../../src/math/maxima.ts';
import { bisectWhere } from './minimise.ts';
import { clampedPow } from '../../../src/math/models.ts';
import {
  blinnExponentOf,
  exponent,
  finite,
  inRange,
  integerInRange,
  sampledExponents,
} from '../../../src/math/validate.ts';

/** The scene of a finite-distance error: [L,E], r, f, the eye and light distances, the N·L cut-off. */
export interface FiniteOptions {
  leDeg: number;
  r: number;
  f?: number;
  /** Distance of the eye from the sphere's centre, above 1; Infinity (the default) is the paper's case. */
  eyeDist?: number;
  /** Distance of a point light from the centre, above 1; Infinity (the default) is a directional light. */
  lightDist?: number;
  cutoff?: boolean;
}

/** FiniteOptions and the grid size of the surface. */
export interface FiniteSurfaceOptions extends FiniteOptions {
  nPhi: number;
  nTheta: number;
}

/** The checked scene, with everything a sample needs precomputed. */
interface Scene {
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
  /** H when both are at infinity: [−sin(a/2), 0, cos(a/2)]. */
  hx: number;
  hz: number;
}

/** Throws unless d is Infinity or a finite number above 1 (outside the unit sphere); returns it. */
function distance(name: string, d: number): number {
  if (d === Infinity) return d;
  if (finite(name, d) <= 1) {
    throw new RangeError(`${name} must be above 1 (outside the unit sphere) or Infinity, got ${d}`);
  }
  return d;
}

/** Checks the options and precomputes the scene. */
function sceneOf(o: FiniteOptions): Scene {
  const leDeg = inRange('le', o.leDeg, 0, 180),
    r = exponent('r', o.r),
    n = blinnExponentOf(r, o.f ?? 4);
  const eyeDist = distance('eyeDist', o.eyeDist ?? Infinity),
    lightDist = distance('lightDist', o.lightDist ?? Infinity);
  return {
    r,
    n,
    cutoff: o.cutoff ?? false,
    eyeInf: eyeDist === Infinity,
    eyeDist,
    lightInf: lightDist === Infinity,
    lightDist,
    ldx: 0 - sinDeg(leDeg),
    ldz: cosDeg(leDeg),
    hx: 0 - sinDeg(leDeg / 2),
    hz: cosDeg(leDeg / 2),
  };
}

/**
 * Y at the point with unit normal N of the scene, or 0 where the eye cannot see it (E·N < 0) or, with the
 * cut-off, where N·L ≤ 0. With both at infinity the arithmetic is errorSurface's, operation for operation.
 */
function sceneY(s: Scene, nx: number, ny: number, nz: number): number {
  let ex = 0,
    ey = 0,
    ez = 1;
  if (!s.eyeInf) {
    ex = -nx;
    ey = -ny;
    ez = s.eyeDist - nz;
    const k = 1 / Math.sqrt(ex * ex + ey * ey + ez * ez);
    ex *= k;
    ey *= k;
    ez *= k;
  }
  const en = nx * ex + ny * ey + nz * ez;
  if (en < 0) return 0;
  let lx = s.ldx,
    ly = 0,
    lz = s.ldz;
  if (!s.lightInf) {
    lx = s.lightDist * s.ldx - nx;
    ly = -ny;
    lz = s.lightDist * s.ldz - nz;
    const k = 1 / Math.sqrt(lx * lx + ly * ly + lz * lz);
    lx *= k;
    ly *= k;
    lz *= k;
  }
  const nl = nx * lx + ny * ly + nz * lz;
  if (s.cutoff && nl <= 0) return 0;
  // Both dot products are clamped to 1 where they are formed (see errorSurface).
  const re = Math.min(1, 2 * en * nl - (lx * ex + ly * ey + lz * ez));
  let nh: number;
  if (s.eyeInf && s.lightInf) nh = nx * s.hx + nz * s.hz;
  else {
    const hx = lx + ex,
      hy = ly + ey,
      hz = lz + ez;
    const h2 = hx * hx + hy * hy + hz * hz;
    nh = h2 > 0 ? (nl + en) / Math.sqrt(h2) : 0;
  }
  nh = Math.min(1, nh);
  return 255 * (clampedPow(re, s.r) - clampedPow(nh, s.n));
}

/** Y at the paper's (φ, θ) in degrees for the scene. */
function yAt(s: Scene, phiDeg: number, thetaDeg: number): number {
  const st = sinDeg(thetaDeg);
  return sceneY(s, 0 - st * cosDeg(phiDeg), cosDeg(thetaDeg), st * sinDeg(phiDeg));
}

/**
 * Figure 5's Y for an eye and light at finite distances, on errorSurface's grid and layout
 * (z[j·nPhi + i] at (phiDeg[i], thetaDeg[j]), φ, θ evenly over [0°, 180°], the normals facing +z).
 * Samples the eye cannot see (E·N < 0, i.e. N_z < 1/d) are 0; see the module comment for the silhouette.
 * At eyeDist = lightDist = Infinity it equals errorSurface. Rows θ and 180° − θ are computed once (Y is
 * even in N_y). Pass `out` to reuse its arrays. Throws a RangeError for bad options.
 */
export function errorSurfaceFinite(options: FiniteSurfaceOptions, out?: ErrorSurface): ErrorSurface {
  const s = sceneOf(options);
  const { nPhi, nTheta } = options;
  const { phiDeg, thetaDeg, z, cosPhi, sinPhi } = surfaceGrid(nPhi, nTheta, out);
  const half = nTheta >> 1;
  for (let j = 0; j < nTheta - half; j++) {
    const st = sinDeg(thetaDeg[j] as number),
      ct = cosDeg(thetaDeg[j] as number);
    const row = j * nPhi,
      mirror = (nTheta - 1 - j) * nPhi;
    for (let i = 0; i < nPhi; i++) {
      const nx = -st * (cosPhi[i] as number),
        nz = st * (sinPhi[i] as number);
      z[row + i] = sceneY(s, nx, ct, nz);
      // Exactly even in N_y; at the middle row (j = mirror) this rewrites the same sample.
      if (mirror !== row) z[mirror + i] = sceneY(s, nx, -ct, nz);
    }
  }
  return { phiDeg, thetaDeg, z };
}

/** The coarse grid's spacing in degrees (at most 2°): a quarter of the narrower lobe's width 1/√(1 + max(n, 4r)). */
function gridStepDeg(s: Scene): number {
  const width = lobeWidth(s.n, s.r);
  return Math.min(2, (0.25 * width) / DEG);
}

/**
 * A local maximum of sign·Y near (φ, θ), θ kept in [0°, 90°] and φ in [0°, 180°]: a 5 × 5 pattern of
 * spacing h about the best point so far, recentred on its best sample, with h halved whenever that best
 * is the centre or an inner sample (so the window keeps up with a ridge in any direction) down to 1e-9°.
 */
function refine(s: Scene, sign: number, phi0: number, theta0: number, h0: number): MaxError {
  let phi = phi0,
    theta = theta0,
    best = sign * yAt(s, phi, theta);
  for (let h = h0, guard = 0; h > 1e-9 && guard < 10_000; guard++) {
    let bi = 0,
      bj = 0;
    for (let dj = -2; dj <= 2; dj++) {
      for (let di = -2; di <= 2; di++) {
        if (di === 0 && dj === 0) continue;
        const p = phi + di * h,
          t = theta + dj * h;
        if (p < 0 || p > 180 || t < 0 || t > 90) continue;
        const v = sign * yAt(s, p, t);
        if (v > best) {
          best = v;
          bi = di;
          bj = dj;
        }
      }
    }
    phi += bi * h;
    theta += bj * h;
    if (Math.abs(bi) < 2 && Math.abs(bj) < 2) h /= 2;
  }
  return { value: sign * best, phiDeg: phi, thetaDeg: theta };
}

/** Grid cells of a coarse scan kept as starting points for refinement. */
const STARTS = 4;

/**
 * The extreme of Y with the largest magnitude (signed) over the normals the eye can see, and its
 * (φ, θ) with θ ≤ 90° (Y is even in cos θ). A 2-D search: a coarse grid over φ ∈ [0°, 180°],
 * θ ∈ [0°, 90°] a quarter of the highlight's width apart (at most 2°), then compass-search refinement from
 * the best few local extremes of each sign. With both at infinity this is maxPixelError (the 1-D
 * reduction of maxima.ts, which holds only there), cut-off included. Throws a RangeError for bad options.
 */
export function maxPixelErrorFinite(options: FiniteOptions): MaxError {
  const s = sceneOf(options);
  if (s.eyeInf && s.lightInf) return maxPixelError(options.leDeg, s.r, options.f ?? 4, s.cutoff);
  sampledExponents(s.r, options.f ?? 4);
  if (s.r === 0) return { value: 0, phiDeg: 90 - options.leDeg / 2, thetaDeg: 90 };
  const step = gridStepDeg(s);
  const nP = Math.min(4096, Math.ceil(180 / step)) + 1,
    nT = Math.min(2048, Math.ceil(90 / step)) + 1;
  const hP = 180 / (nP - 1),
    hT = 90 / (nT - 1);
  const grid = new Float64Array(nP * nT);
  for (let j = 0; j < nT; j++) for (let i = 0; i < nP; i++) grid[j * nP + i] = yAt(s, i * hP, j * hT);
  let best: MaxError = { value: 0, phiDeg: 90 - options.leDeg / 2, thetaDeg: 90 };
  for (const sign of [1, -1]) {
    for (const k of localExtremes(grid, nP, nT, sign)) {
      const m = refine(s, sign, (k % nP) * hP, Math.floor(k / nP) * hT, Math.max(hP, hT));
      if (Math.abs(m.value) > Math.abs(best.value)) best = m;
    }
  }
  return best;
}

/** Indices of the STARTS largest grid values of sign·Y that are ≥ their 8 neighbours (and > 0). */
function localExtremes(grid: Float64Array, nP: number, nT: number, sign: number): number[] {
  const found: { k: number; v: number }[] = [];
  for (let j = 0; j < nT; j++) {
    for (let i = 0; i < nP; i++) {
      const v = sign * (grid[j * nP + i] as number);
      if (!(v > 0) || !isLocalMax(grid, nP, nT, i, j, sign, v)) continue;
      found.push({ k: j * nP + i, v });
      if (found.length > 4 * STARTS) {
        found.sort((a, b) => b.v - a.v);
        found.length = STARTS;
      }
    }
  }
  found.sort((a, b) => b.v - a.v);
  return found.slice(0, STARTS).map((e) => e.k);
}

/** Whether sign·grid at (i, j) is at least each of its (up to 8) neighbours'. */
function isLocalMax(
  grid: Float64Array,
  nP: number,
  nT: number,
  i: number,
  j: number,
  sign: number,
  v: number,
): boolean {
  for (let dj = -1; dj <= 1; dj++) {
    for (let di = -1; di <= 1; di++) {
      const ii = i + di,
        jj = j + dj;
      if ((di === 0 && dj === 0) || ii < 0 || jj < 0 || ii >= nP || jj >= nT) continue;
      if (sign * (grid[jj * nP + ii] as number) > v) return false;
    }
  }
  return true;
}

/** Options of `maxErrorAgainstDistance`: the scene, which distance varies, and the log-spaced range. */
export interface DistanceSweepOptions {
  leDeg: number;
  r: number;
  f?: number;
  /** 'eye': the eye at d, light directional; 'light': a point light at d, eye at infinity; 'both'. */
  vary?: 'eye' | 'light' | 'both';
  dMin?: number;
  dMax?: number;
  count?: number;
  cutoff?: boolean;
}

/** The largest error at each distance d, and at infinity (the paper's Table 3 value). */
export interface DistanceSweep {
  d: Float64Array;
  value: Float64Array;
  phiDeg: Float64Array;
  thetaDeg: Float64Array;
  atInfinity: MaxError;
}

/**
 * The plot "largest error against d": maxPixelErrorFinite at `count` distances log-spaced from dMin
 * (default 1.5) to dMax (default 50), for the eye, a point light, or both at d; and the value at infinity.
 * Throws a RangeError for bad options (dMin must be above 1, dMax ≥ dMin, count in [2, 1024]).
 */
export function maxErrorAgainstDistance(o: DistanceSweepOptions): DistanceSweep {
  const vary = o.vary ?? 'eye';
  if (vary !== 'eye' && vary !== 'light' && vary !== 'both') {
    throw new RangeError(`vary must be 'eye', 'light' or 'both', got ${String(vary)}`);
  }
  const dMin = distance('dMin', o.dMin ?? 1.5),
    dMax = inRange('dMax', o.dMax ?? 50, dMin, Number.MAX_VALUE),
    count = integerInRange('count', o.count ?? 24, 2, 1024);
  const base = { leDeg: o.leDeg, r: o.r, f: o.f ?? 4, cutoff: o.cutoff ?? false };
  const atInfinity = maxPixelErrorFinite(base);
  const out: DistanceSweep = {
    d: new Float64Array(count),
    value: new Float64Array(count),
    phiDeg: new Float64Array(count),
    thetaDeg: new Float64Array(count),
    atInfinity,
  };
  for (let k = 0; k < count; k++) {
    const d = dMin * Math.pow(dMax / dMin, k / (count - 1));
    const m = maxPixelErrorFinite({
      ...base,
      eyeDist: vary === 'light' ? Infinity : d,
      lightDist: vary === 'eye' ? Infinity : d,
    });
    out.d[k] = d;
    out.value[k] = m.value;
    out.phiDeg[k] = m.phiDeg;
    out.thetaDeg[k] = m.thetaDeg;
  }
  return out;
}

/** Where the highlight lies for a finite eye or light, and the angle [L,E] seen from that point. */
export interface HighlightPoint {
  phiDeg: number;
  thetaDeg: number;
  /** The angle between L and E seen from the highlight point, in [0°, 180°] (at infinity: [L,E]). */
  localLeDeg: number;
  /** Whether it is a highlight the eye sees: N·H = +1 there (not −1) and E·N ≥ 0. */
  visible: boolean;
}

/** The angle of [x, 0, z] from +z towards −x, the sense in which the paper's frame measures L. */
function angleXZ(x: number, z: number): number {
  return Math.atan2(-x, z);
}

/** [angle of L, angle of E] seen from the sphere point at angle ψ in the xz-plane. */
function anglesAt(s: Scene, psi: number): [number, number] {
  const px = -Math.sin(psi),
    pz = Math.cos(psi);
  const aL = s.lightInf ? angleXZ(s.ldx, s.ldz) : angleXZ(s.lightDist * s.ldx - px, s.lightDist * s.ldz - pz);
  const aE = s.eyeInf ? 0 : angleXZ(-px, s.eyeDist - pz);
  return [aL, aE];
}

/**
 * The highlight point of a finite scene — the normal N = H(P) in the plane of L and E (θ = 90°),
 * where R·E = N·H = 1 — and the local [L,E] there, which explains the finite-distance error: the largest
 * error stays close to Table 3's value at the local angle (tested), and to first order in 1/d an eye at
 * distance d sees the local angle [L,E] + sin([L,E]/2)/d radians. Solved by bisection on ψ (N's angle from
 * +z towards L) in [0, [L,E]], where the angle of L plus that of E, less 2ψ, changes sign. When that
 * bisector points away from L + E (a local angle past 180°, an eye or light very close) there is no
 * highlight there: `visible` is false, as it is when the eye cannot see the point.
 */
export function highlightPoint(options: FiniteOptions): HighlightPoint {
  const s = sceneOf(options);
  const g = (psi: number) => {
    const [aL, aE] = anglesAt(s, psi);
    return aL + aE - 2 * psi;
  };
  const [lo, hi] = bisectWhere((t) => g(t) <= 0, 0, options.leDeg * DEG, 1e-15);
  const psi = (lo + hi) / 2;
  const [aL, aE] = anglesAt(s, psi);
  const signed = (aL - aE) / DEG;
  const seen = s.eyeInf || s.eyeDist * Math.cos(psi) >= 1;
  return {
    phiDeg: 90 - psi / DEG,
    thetaDeg: 90,
    localLeDeg: signed <= 180 ? signed : 360 - signed,
    visible: seen && signed <= 180,
  };
}
