/**
 * Figure 5's error for an eye and a light at finite distances from the unit sphere (the paper's remark after
 * eq. 12: "the error increases as the eye is brought closer"): the surface, its largest value by a 2-D
 * search, the sweep over distance, and the highlight point. The scene, visibility and degenerate cases are
 * set out in src/math/NOTES.md ("Finite eyes and lights").
 */
import { cosDeg, DEG, sinCosDeg, sinDeg } from './angles.ts';
import { lobeWidth } from './hemisphere.ts';
import { errorSurface, surfaceGrid, type ErrorSurface } from './pixel-error.ts';
import { maxPixelError, type MaxError } from './maxima.ts';
import { bisectWhere } from './minimise.ts';
import { finiteBound, nhPow, rePow, type BoundScene } from './finite-bound.ts';
import { MaxHeap } from './max-heap.ts';
import { halfSteps, powZeroBelow } from './models.ts';
import { blinnExponentOf, exponent, finite, inRange, integerInRange, sampledExponents } from './validate.ts';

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

/** The checked scene, with everything a sample needs precomputed (what the bound reads, too). */
type Scene = BoundScene;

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
    reZero: powZeroBelow(r),
    twoR: halfSteps(r),
    nhZero: powZeroBelow(n),
  };
}

/**
 * Y at the point with unit normal N of the scene, or 0 where the eye cannot see it (E·N < 0) or, with the
 * cut-off, where N·L ≤ 0. Never called with both at infinity: errorSurfaceFinite and maxPixelErrorFinite
 * hand that case to errorSurface and maxPixelError.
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
  const hx = lx + ex,
    hy = ly + ey,
    hz = lz + ez;
  const h2 = hx * hx + hy * hy + hz * hz;
  // L = −E to rounding (|L + E| ≤ 1e-12, the front pole at [L,E] = 180°): H is undefined, N·H taken as
  // 0 (its limit there); the quotient of two roundings would be anything up to 1.
  const nh = Math.min(1, h2 > 1e-24 ? (nl + en) / Math.sqrt(h2) : 0);
  return 255 * (rePow(s, re) - nhPow(s, nh));
}

/** Y at the paper's (φ, θ) in degrees for the scene. */
function yAt(s: Scene, phiDeg: number, thetaDeg: number): number {
  const st = sinDeg(thetaDeg);
  return sceneY(s, 0 - st * cosDeg(phiDeg), cosDeg(thetaDeg), st * sinDeg(phiDeg));
}

/** Figure 5's Y for an eye and light at finite distances, on errorSurface's grid and layout. */
export function errorSurfaceFinite(options: FiniteSurfaceOptions, out?: ErrorSurface): ErrorSurface {
  // z[j·nPhi + i] at (phiDeg[i], thetaDeg[j]), φ, θ evenly over [0°, 180°], the normals facing +z. Samples
  // the eye cannot see (E·N < 0, i.e. N_z < 1/d) are 0; NOTES.md explains the silhouette. At eyeDist =
  // lightDist = Infinity it is errorSurface. Rows θ and 180° − θ are computed once (Y is even in N_y). Pass
  // `out` to reuse its arrays. Throws a RangeError for bad options.
  const s = sceneOf(options);
  if (s.eyeInf && s.lightInf) return errorSurface(options, out);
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

/** The sines and cosines of the 5 × 5 pattern's φ and θ (refine), five of each, reused from step to step. */
const PATTERN = {
  cp: new Float64Array(5),
  sp: new Float64Array(5),
  ct: new Float64Array(5),
  st: new Float64Array(5),
};

/**
 * A local maximum of sign·Y near (φ, θ), θ kept in [0°, 90°] and φ in [0°, 180°]: a 5 × 5 pattern of
 * spacing h about the best point so far, recentred on its best sample, with h halved whenever that best
 * is the centre or an inner sample (so the window keeps up with a ridge in any direction) down to 1e-9°.
 * Each sample is yAt's, from the sines and cosines of its row and column computed once per step.
 */
function refine(s: Scene, sign: number, phi0: number, theta0: number, h0: number): MaxError {
  const { cp, sp, ct, st } = PATTERN;
  let phi = phi0,
    theta = theta0,
    best = sign * yAt(s, phi, theta);
  for (let h = h0, guard = 0; h > 1e-9 && guard < 10_000; guard++) {
    for (let d = 0; d < 5; d++) {
      const p = phi + (d - 2) * h,
        t = theta + (d - 2) * h;
      [sp[d], cp[d]] = sinCosDeg(p);
      [st[d], ct[d]] = sinCosDeg(t);
    }
    let bi = 0,
      bj = 0;
    for (let dj = -2; dj <= 2; dj++) {
      const t = theta + dj * h,
        sinT = st[dj + 2] as number;
      if (t < 0 || t > 90) continue;
      for (let di = -2; di <= 2; di++) {
        const p = phi + di * h;
        if ((di === 0 && dj === 0) || p < 0 || p > 180) continue;
        const v =
          sign *
          sceneY(s, 0 - sinT * (cp[di + 2] as number), ct[dj + 2] as number, sinT * (sp[di + 2] as number));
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

/** Samples per side of the blocks the coarse grid's samples are stored in. */
const BLOCK = 8;

/**
 * The coarse grid of maxPixelErrorFinite: nP × nT samples hP and hT degrees apart, the sines and cosines of
 * the rows and columns sampled and of the squares' centres (by i + i1 and j + j1, twice their index), and Y
 * on the blocks (BLOCK × BLOCK samples, bP × bT of them) sampled.
 */
interface ScanGrid {
  nP: number;
  nT: number;
  hP: number;
  hT: number;
  cosP: Float64Array;
  sinP: Float64Array;
  cosT: Float64Array;
  sinT: Float64Array;
  midCosP: Float64Array;
  midSinP: Float64Array;
  midCosT: Float64Array;
  midSinT: Float64Array;
  bP: number;
  bT: number;
  blocks: Map<number, Float64Array>;
}

/** The coarse grid for the scene, a quarter of the narrower lobe's width apart (gridStepDeg), not yet sampled. */
function scanGrid(s: Scene): ScanGrid {
  const step = gridStepDeg(s);
  const nP = Math.min(4096, Math.ceil(180 / step)) + 1,
    nT = Math.min(2048, Math.ceil(90 / step)) + 1;
  const hP = 180 / (nP - 1),
    hT = 90 / (nT - 1);
  // The sines and cosines are filled in as samples and squares need them (NaN until then): most rows and
  // columns are never sampled.
  const unset = (n: number) => new Float64Array(n).fill(NaN);
  type Four = [Float64Array, Float64Array, Float64Array, Float64Array];
  const [cosP, sinP, midCosP, midSinP] = [nP, nP, 2 * nP, 2 * nP].map(unset) as Four,
    [cosT, sinT, midCosT, midSinT] = [nT, nT, 2 * nT, 2 * nT].map(unset) as Four;
  const bP = Math.ceil(nP / BLOCK),
    bT = Math.ceil(nT / BLOCK);
  return {
    nP,
    nT,
    hP,
    hT,
    cosP,
    sinP,
    cosT,
    sinT,
    midCosP,
    midSinP,
    midCosT,
    midSinT,
    bP,
    bT,
    blocks: new Map(),
  };
}

/** Y at grid sample (i, j), 0 in a block not sampled (where |Y| is below the bound that skipped it). */
function gridAt(g: ScanGrid, i: number, j: number): number {
  const block = g.blocks.get(Math.floor(j / BLOCK) * g.bP + Math.floor(i / BLOCK));
  return block ? (block[(j % BLOCK) * BLOCK + (i % BLOCK)] as number) : 0;
}

/** The normal at the centre of a square of samples and the radius about it (squareCentre), as plain numbers. */
const CENTRE = new Float64Array(4);

/**
 * The centre's normal [nx, ny, nz] and delta of the size × size samples from (i, j), clipped to the grid, in
 * CENTRE (overwritten by the next call): each sample lies within half the clipped square's extent of its
 * centre in φ and in θ, so within delta radians of its normal (ds² = dθ² + sin²θ dφ² ≤ dθ² + dφ²).
 */
function squareCentre(g: ScanGrid, i: number, j: number, size: number): Float64Array {
  const i1 = Math.min(g.nP - 1, i + size - 1),
    j1 = Math.min(g.nT - 1, j + size - 1);
  // Many squares share a centre's row or column: their sines and cosines are computed once. By Math.sin in
  // radians, not sinCosDeg (the samples', exact at multiples of 90°): the bound needs no exact zeros, and
  // one cache for both, by half-steps, measured 1.5–2 % slower.
  const kP = i + i1,
    kT = j + j1;
  if (Number.isNaN(g.midCosP[kP])) {
    const p = (kP / 2) * g.hP * DEG;
    g.midCosP[kP] = Math.cos(p);
    g.midSinP[kP] = Math.sin(p);
  }
  if (Number.isNaN(g.midCosT[kT])) {
    const t = (kT / 2) * g.hT * DEG;
    g.midCosT[kT] = Math.cos(t);
    g.midSinT[kT] = Math.sin(t);
  }
  const st = g.midSinT[kT] as number;
  CENTRE[0] = -st * (g.midCosP[kP] as number);
  CENTRE[1] = g.midCosT[kT] as number;
  CENTRE[2] = st * (g.midSinP[kP] as number);
  const dP = (i1 - i) * g.hP,
    dT = (j1 - j) * g.hT;
  // Along the meridian to the sample's θ, then along its parallel: at most dT/2 + sin θ1·dP/2, θ1 the
  // square's largest θ (≤ 90°). Near the pole, where the grid's rows crowd, that is much the smaller.
  const kT1 = 2 * j1;
  if (Number.isNaN(g.midSinT[kT1])) {
    const t = j1 * g.hT * DEG;
    g.midCosT[kT1] = Math.cos(t);
    g.midSinT[kT1] = Math.sin(t);
  }
  const l1 = dT + (g.midSinT[kT1] as number) * dP;
  CENTRE[3] = (Math.min(l1, Math.sqrt(dP * dP + dT * dT)) * DEG) / 2;
  return CENTRE;
}

/** finiteBound of the size × size samples from grid sample (i, j). */
function squareBound(s: Scene, g: ScanGrid, i: number, j: number, size: number): number {
  const c = squareCentre(g, i, j, size);
  return finiteBound(s, c[0] as number, c[1] as number, c[2] as number, c[3] as number);
}

/** |Y| below this is taken as 0: a square whose bound is smaller is not sampled. */
const NEGLIGIBLE = 1e-12;

/**
 * A square is sampled only if its bound reaches KEEP times the largest |Y| sampled: one bounded lower holds
 * no normal whose |Y| beats a sample already taken, so it cannot hold the extreme; the margin below 1 keeps
 * the samples about each contending peak that its local-maximum test and refinement start from. (It was
 * ½; 0.9 gives the same extremes, to rounding, and skips most of the broad ridges of |Y| near
 * [L,E] = 180°, where the bound is loosest.)
 */
const KEEP = 0.9;

/** Samples per side of the smallest square bounded before it is sampled. */
const LEAF = 4;

/**
 * Samples Y on the grid by branch and bound: squares (from one covering the grid, a power of two samples a
 * side) are taken in falling order of finiteBound and split into quarters down to LEAF × LEAF samples, which
 * are sampled; it stops once the largest bound left is below KEEP times the largest |Y| known (`seed`, a |Y|
 * attained, or a sample's) or NEGLIGIBLE, or a sample reaches 255, the largest |Y| there is. Samples not
 * taken are left at 0 (gridAt). A grid a quarter of the lobe's width apart samples each peak within a few
 * per cent of its value, so no skipped sample could start the winning refinement.
 */
function sampleBestFirst(s: Scene, g: ScanGrid, seed: number): void {
  let size = LEAF;
  while (size < g.nP || size < g.nT) size *= 2;
  const heap = new MaxHeap(),
    top = new Int32Array(3);
  heap.push(squareBound(s, g, 0, 0, size), 0, 0, size);
  let largest = seed;
  while (heap.size > 0 && largest < 255) {
    const least = Math.max(NEGLIGIBLE, KEEP * largest);
    if (heap.topKey() < least) break;
    heap.pop(top);
    const i = top[0] as number,
      j = top[1] as number,
      half = (top[2] as number) / 2;
    if (2 * half === LEAF) {
      largest = Math.max(largest, sampleLeaf(s, g, i, j));
      continue;
    }
    for (let q = 0; q < 4; q++) {
      const qi = i + (q & 1) * half,
        qj = j + (q >> 1) * half;
      if (qi >= g.nP || qj >= g.nT) continue;
      const b = squareBound(s, g, qi, qj, half);
      if (b >= least) heap.push(b, qi, qj, half);
    }
  }
}

/** Samples the LEAF × LEAF square from grid sample (i, j) (clipped to the grid) into its block; returns its largest |Y|. */
function sampleLeaf(s: Scene, g: ScanGrid, i: number, j: number): number {
  const k = Math.floor(j / BLOCK) * g.bP + Math.floor(i / BLOCK);
  let block = g.blocks.get(k);
  if (!block) g.blocks.set(k, (block = new Float64Array(BLOCK * BLOCK)));
  const { cosP, sinP, cosT, sinT } = g;
  let largest = 0;
  for (let ii = i; ii < Math.min(g.nP, i + LEAF); ii++) {
    if (Number.isNaN(cosP[ii])) [sinP[ii], cosP[ii]] = sinCosDeg(ii * g.hP);
  }
  for (let jj = j; jj < Math.min(g.nT, j + LEAF); jj++) {
    if (Number.isNaN(cosT[jj])) [sinT[jj], cosT[jj]] = sinCosDeg(jj * g.hT);
    const st = sinT[jj] as number,
      ct = cosT[jj] as number;
    for (let ii = i; ii < Math.min(g.nP, i + LEAF); ii++) {
      const y = sceneY(s, 0 - st * (cosP[ii] as number), ct, st * (sinP[ii] as number));
      block[(jj % BLOCK) * BLOCK + (ii % BLOCK)] = y;
      largest = Math.max(largest, Math.abs(y));
    }
  }
  return largest;
}

/** The signed extreme of Y of largest magnitude over the normals the eye sees, at finite distances, and its (φ, θ). */
export function maxPixelErrorFinite(options: FiniteOptions): MaxError {
  // θ ≤ 90° (Y is even in cos θ). A 2-D search: a coarse grid over φ ∈ [0°, 180°], θ ∈ [0°, 90°] a quarter
  // of the highlight's width apart (at most 2°), sampled only where a bound allows a large |Y|, then
  // compass-search refinement from the best few local extremes of each sign. With both at infinity this is
  // maxPixelError (the 1-D reduction of maxima.ts, which holds only there), cut-off included. Throws a
  // RangeError for bad options.
  const s = sceneOf(options);
  if (s.eyeInf && s.lightInf) return maxPixelError(options.leDeg, s.r, options.f ?? 4, s.cutoff);
  sampledExponents(s.r, options.f ?? 4);
  // Where every |Y| is 0 (or taken as 0, or r = 0), the highlight's direction H is returned.
  const none: MaxError = { value: 0, phiDeg: 90 - options.leDeg / 2, thetaDeg: 90 };
  if (s.r === 0) return none;
  if (s.ldx === 0) return axialExtreme(s, none);
  const g = scanGrid(s);
  sampleBestFirst(s, g, 0);
  let best = none;
  const starts = localExtremes(g);
  for (const sign of [1, -1]) {
    for (const [i, j] of starts[sign > 0 ? 0 : 1]) {
      const m = refine(s, sign, i * g.hP, j * g.hT, Math.max(g.hP, g.hT));
      if (Math.abs(m.value) > Math.abs(best.value)) best = m;
    }
  }
  return best;
}

/** Samples at most of axialExtreme's grid (about 25 ms; reached at r = 1000 with the eye or light within 0.013 of the sphere). */
const AXIAL_SAMPLES = 1 << 16;

/**
 * maxPixelErrorFinite at [L,E] = 0° or 180°, where the eye and the light lie on the z axis and Y depends
 * on N_z alone: its extremes are rings, found on the meridian θ = 90° (N_z = sin φ) in one dimension: a
 * grid over the part the eye sees (N_z ≥ 1/d), its STARTS largest local extremes of each sign, each refined
 * by halving steps about the best point so far; `none` where every |Y| is 0. The grid's step is
 * gridStepDeg's over 1 + k, k = 1/(d − 1) of the nearer of the eye and the light: E and L turn up to k
 * times as fast as N, so features near a close eye or light are that much narrower (a 2-D grid at
 * gridStepDeg met them by the many distances its samples lie at from the axis).
 */
function axialExtreme(s: Scene, none: MaxError): MaxError {
  const k = Math.max(s.eyeInf ? 0 : 1 / (s.eyeDist - 1), s.lightInf ? 0 : 1 / (s.lightDist - 1));
  // With the eye near, from 1e-12° inside its silhouette N_z = 1/d, where a rounding decides whether it sees N.
  const lo = s.eyeInf ? 0 : Math.asin(1 / s.eyeDist) / DEG + 1e-12;
  const m = Math.min(AXIAL_SAMPLES, Math.ceil(((90 - lo) * (1 + k)) / gridStepDeg(s))),
    h = (90 - lo) / m;
  const y = new Float64Array(m + 1);
  for (let i = 0; i <= m; i++) y[i] = yAt(s, lo + i * h, 90);
  let best = none;
  for (const sign of [1, -1]) {
    const tops: Start[] = [];
    for (let i = 0; i <= m; i++) {
      const v = sign * (y[i] as number);
      if (v <= 0 || (i > 0 && sign * (y[i - 1] as number) > v) || (i < m && sign * (y[i + 1] as number) > v))
        continue;
      keepTop(tops, { i, j: 0, v });
    }
    for (const t of tops) {
      const found = refineAxial(s, sign, Math.min(90, lo + t.i * h), t.v, h, lo);
      if (Math.abs(found.value) > Math.abs(best.value)) best = found;
    }
  }
  return best;
}

/** A local maximum of sign·Y on the meridian θ = 90° near φ0 (where sign·Y = v0), φ kept in [lo, 90°], to 1e-12°. */
function refineAxial(s: Scene, sign: number, phi0: number, v0: number, h0: number, lo: number): MaxError {
  let phi = phi0,
    best = v0;
  // Down to 1e-12°, finer than refine's 1e-9° (two samples a step): an extreme at the eye's silhouette,
  // where Y drops to 0, is approached along a steep slope.
  for (let h = h0; h > 1e-12;) {
    const down = phi - h,
      up = phi + h;
    const vLo = down >= lo ? sign * yAt(s, down, 90) : -Infinity,
      vHi = up <= 90 ? sign * yAt(s, up, 90) : -Infinity;
    if (vLo > best && vLo >= vHi) {
      best = vLo;
      phi = down;
    } else if (vHi > best) {
      best = vHi;
      phi = up;
    } else h /= 2;
  }
  return { value: sign * best, phiDeg: phi, thetaDeg: 90 };
}

/** A candidate start: grid sample (i, j) and its sign·Y. */
interface Start {
  i: number;
  j: number;
  v: number;
}

/** Inserts `start` into `top`, kept in falling order of v (ties in the order found) and at most STARTS long. */
function keepTop(top: Start[], start: Start): void {
  let at = top.length;
  while (at > 0 && (top[at - 1] as Start).v < start.v) at--;
  top.splice(at, 0, start);
  if (top.length > STARTS) top.pop();
}

/**
 * For each sign (+1, then −1), the (i, j) of the STARTS largest sampled values of sign·Y that are ≥ their 8
 * neighbours (and > 0), ties in the order found; a sample no larger than the STARTS-th so far is not tested
 * for being a local maximum. One pass over the sampled blocks serves both signs.
 */
function localExtremes(g: ScanGrid): [[number, number][], [number, number][]] {
  const tops: [Start[], Start[]] = [[], []];
  const keys = [...g.blocks.keys()].sort((a, b) => a - b);
  for (const k of keys) {
    const block = g.blocks.get(k) as Float64Array;
    const i0 = (k % g.bP) * BLOCK,
      j0 = Math.floor(k / g.bP) * BLOCK;
    for (let j = j0; j < Math.min(g.nT, j0 + BLOCK); j++) {
      for (let i = i0; i < Math.min(g.nP, i0 + BLOCK); i++) {
        const y = block[(j - j0) * BLOCK + (i - i0)] as number;
        if (y === 0 || Number.isNaN(y)) continue;
        const sign = y > 0 ? 1 : -1,
          top = tops[y > 0 ? 0 : 1],
          v = sign * y;
        if (top.length === STARTS && v <= (top[STARTS - 1] as Start).v) continue;
        if (!isLocalMax(g, block, i, j, sign, v)) continue;
        keepTop(top, { i, j, v });
      }
    }
  }
  return [tops[0].map((e) => [e.i, e.j]), tops[1].map((e) => [e.i, e.j])];
}

/**
 * Whether sign·Y at grid sample (i, j) of `block` is at least each of its (up to 8) neighbours', read from
 * the block itself where they lie in it.
 */
function isLocalMax(
  g: ScanGrid,
  block: Float64Array,
  i: number,
  j: number,
  sign: number,
  v: number,
): boolean {
  const bi = i % BLOCK,
    bj = j % BLOCK;
  for (let dj = -1; dj <= 1; dj++) {
    for (let di = -1; di <= 1; di++) {
      const ii = i + di,
        jj = j + dj;
      if ((di === 0 && dj === 0) || ii < 0 || jj < 0 || ii >= g.nP || jj >= g.nT) continue;
      const inside = bi + di >= 0 && bi + di < BLOCK && bj + dj >= 0 && bj + dj < BLOCK;
      const y = inside ? (block[(bj + dj) * BLOCK + bi + di] as number) : gridAt(g, ii, jj);
      if (sign * y > v) return false;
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

/** The largest error against d: maxPixelErrorFinite at `count` log-spaced distances, and at infinity. */
export function maxErrorAgainstDistance(o: DistanceSweepOptions): DistanceSweep {
  // Distances from dMin (default 1.5) to dMax (default 50), for the eye, a point light, or both at d. Throws
  // a RangeError for bad options (dMin must be above 1, dMax ≥ dMin, count in [2, 1024]).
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

/** A finite scene's highlight point (N = H(P) in the plane of L and E) and the local [L,E] there. */
export function highlightPoint(options: FiniteOptions): HighlightPoint {
  // There R·E = N·H = 1. The local angle explains the finite-distance error: the largest error stays close
  // to Table 3's value at the local angle (tested), and to first order in 1/d an eye at distance d sees the
  // local angle [L,E] + sin([L,E]/2)/d radians. Solved by bisection on ψ (N's angle from +z towards L) in
  // [0, [L,E]], where the angle of L plus that of E, less 2ψ, changes sign. When that bisector points away
  // from L + E (a local angle past 180°, an eye or light very close) there is no highlight there: `visible`
  // is false, as it is when the eye cannot see the point.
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
