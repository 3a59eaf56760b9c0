/**
 * Pixel errors on the paper's 0..255 scale: eq. 6 for coplanar L, N, E (Table 2), and Figure 5's signed
 * error Y = 255((R·E)^r − (N·H)^{fr}) over the normals of the paper's frame, with its surface and statistics.
 */
import { cosDeg, DEG, sinDeg } from './angles.ts';
import { negligibleBelow } from './hemisphere.ts';
import { clampedPow } from './models.ts';
import { blinnExponentOf, exponent, finite, inRange, integerInRange } from './validate.ts';

/** (1 − d)^e as exp(e·log1p(−d)): exact where 1 − d rounds (near the highlight); 0 for d ≥ 1 (1 if e = 0). */
export function powOneMinus(d: number, e: number): number {
  return d <= 0 ? 1 : d < 1 ? Math.exp(e * Math.log1p(-d)) : e === 0 ? 1 : 0;
}

/** sin²ν at the angle ν from H given as p = cos ν and s = sin²(ν/2), from whichever keeps its precision. */
export function sinSquared(p: number, s: number): number {
  return s < 0.25 ? 4 * s * (1 - s) : (1 - p) * (1 + p);
}

/** p^n = cos^n ν, from whichever of p and s keeps its precision. */
export function cosPow(p: number, s: number, n: number): number {
  return s < 0.25 ? powOneMinus(2 * s, n) : clampedPow(p, n);
}

/** Y⁻ = 255((cos 2ν)^r − cos^n ν): Figure 5's Y for the coplanar normal at ν from H (the negated eq. 6). */
export function yCoplanar(p: number, s: number, r: number, n: number): number {
  // N·H = p = cos ν, s = sin²(ν/2), where R·E = 2p² − 1 = 1 − 2sin²ν (eq. 3), both clamped at 0, n = fr.
  // Exact for any exponent (no dot product rounds to 1 + ε). Unchecked (an inner-loop kernel).
  return 255 * (powOneMinus(2 * sinSquared(p, s), r) - cosPow(p, s, n));
}

/** Eq. 6 / Table 2: 255(cos^{fr} ν − cos^r ρ) with ν = ρ/2 (coplanar L, N, E), cos ρ clamped at 0. */
export function coplanarPixelError(rhoDeg: number, r: number, f = 4): number {
  inRange('rho', rhoDeg, 0, 180);
  exponent('r', r);
  const n = blinnExponentOf(r, f);
  const s = Math.sin((rhoDeg * DEG) / 4) ** 2;
  return 0 - yCoplanar(Math.cos((rhoDeg * DEG) / 2), s, r, n); // 0 − y: never −0
}

/** Options of the error surface: [L,E] in degrees, r, f, grid size, and the optional N·L ≤ 0 cut-off. */
export interface SurfaceOptions {
  leDeg: number;
  r: number;
  f?: number;
  nPhi: number;
  nTheta: number;
  cutoff?: boolean;
}

/** Figure 5's grid: φ and θ run evenly over [0°, 180°]; z[j·nPhi + i] is Y at (phiDeg[i], thetaDeg[j]). */
export interface ErrorSurface {
  phiDeg: Float64Array;
  thetaDeg: Float64Array;
  z: Float32Array;
}

/** Checks the surface options, returning them with defaults filled in. */
function surfaceOptions(o: SurfaceOptions): Required<SurfaceOptions> & { n: number } {
  return {
    leDeg: inRange('le', o.leDeg, 0, 180),
    r: exponent('r', o.r),
    f: exponent('f', o.f ?? 4),
    n: blinnExponentOf(o.r, o.f ?? 4),
    nPhi: integerInRange('nPhi', o.nPhi, 2, 1 << 14),
    nTheta: integerInRange('nTheta', o.nTheta, 2, 1 << 14),
    cutoff: o.cutoff ?? false,
  };
}

/** `count` angles evenly from 0° to 180° inclusive, into `out` when it has that length. */
function evenAngles(count: number, out?: Float64Array): Float64Array {
  const a = out?.length === count ? out : new Float64Array(count);
  for (let i = 0; i < count; i++) a[i] = (180 * i) / (count - 1);
  return a;
}

/** Figure 5's grid angles for nPhi × nTheta samples (reusing `out`'s arrays when they fit), with cos φ and sin φ per column. */
function gridAngles(nPhi: number, nTheta: number, out?: ErrorSurface) {
  integerInRange('nPhi', nPhi, 2, 1 << 14);
  integerInRange('nTheta', nTheta, 2, 1 << 14);
  const phiDeg = evenAngles(nPhi, out?.phiDeg),
    thetaDeg = evenAngles(nTheta, out?.thetaDeg);
  const cosPhi = new Float64Array(nPhi),
    sinPhi = new Float64Array(nPhi);
  for (let i = 0; i < nPhi; i++) {
    cosPhi[i] = cosDeg(phiDeg[i] as number);
    sinPhi[i] = sinDeg(phiDeg[i] as number);
  }
  return { phiDeg, thetaDeg, cosPhi, sinPhi };
}

/** The samples' array of an nPhi × nTheta surface: `out`'s when it fits. */
function samplesFor(nPhi: number, nTheta: number, out?: ErrorSurface): Float32Array {
  return out?.z.length === nPhi * nTheta ? out.z : new Float32Array(nPhi * nTheta);
}

/** Figure 5's grid for nPhi × nTheta samples (reusing `out`'s arrays when they fit), with cos φ and sin φ per column. */
export function surfaceGrid(
  nPhi: number,
  nTheta: number,
  out?: ErrorSurface,
): ErrorSurface & { cosPhi: Float64Array; sinPhi: Float64Array } {
  return { ...gridAngles(nPhi, nTheta, out), z: samplesFor(nPhi, nTheta, out) };
}

/** What every sample shares: the light's x and z, the R.E exponent, the cut-off, and the R·E below which (R·E)^r < 1e-30. */
export interface SampleScene {
  lx: number;
  lz: number;
  r: number;
  cutoff: boolean;
  reCut: number;
}

/** R·E at the normal [nx, ·, nz], clamped to 1, or NaN where the cut-off zeroes the sample (N·L ≤ 0). */
export function reflectedDot(nx: number, nz: number, s: SampleScene): number {
  // nx = −sin θ cos φ, nz = sin θ sin φ. Unchecked (an inner-loop kernel), as sampleY.
  const nl = nx * s.lx + nz * s.lz;
  // R·E = L·M = 2(N·E)(N·L) − L·E with E = [0, 0, 1], clamped to 1 where it is formed (a rounding to
  // 1 + ε, raised to a huge exponent, would overflow).
  return s.cutoff && nl <= 0 ? NaN : Math.min(1, 2 * nz * nl - s.lz);
}

/** Figure 5's Y = 255((R·E)^r − (N·H)^n) from R·E (reflectedDot) and (N·H)^n: errorSurface's one sample formula. */
export function sampleY(re: number, nhN: number, s: SampleScene): number {
  // Before the surface's float32 rounding; shared with its statistics (surface-stats.ts). 0 where cut off,
  // and (R·E)^r below 1e-30 (R·E ≤ reCut) taken as 0, which spares the power over most of a narrow lobe's
  // surface.
  if (re !== re) return 0;
  return 255 * ((re > s.reCut ? clampedPow(re, s.r) : 0) - nhN);
}

/** Figure 5's scene for `o` (checked): grid angles, sample scene, cos^n(φ − φ_H) per column, sin θ and (sin θ)^n per row. */
export function surfaceScene(o: SurfaceOptions, out?: ErrorSurface) {
  // The rows computed are θ ≤ 90°: Y is even in cos θ (it depends on N only through N·L and N·E), so rows
  // θ and 180° − θ are one. No N·L cut-off unless asked. [L,E] = 180° uses the limit H = [−1, 0, 0].
  const { leDeg, r, n, nPhi, nTheta, cutoff } = surfaceOptions(o);
  const { phiDeg, thetaDeg, cosPhi, sinPhi } = gridAngles(nPhi, nTheta, out);
  // L = [−sin a, 0, cos a] and N·H = N·(L+E)/|L+E| with (L+E)/|L+E| = [−sin(a/2), 0, cos(a/2)], exact up
  // to a = 180° (and exact at 0°, 90°, 180°: at 180° N·L = −N_z must not round above 0 on the border).
  const lx = 0 - sinDeg(leDeg),
    lz = cosDeg(leDeg),
    hx = 0 - sinDeg(leDeg / 2),
    hz = cosDeg(leDeg / 2);
  // N·H = sin θ·cos(φ − φ_H) factors, so (N·H)^n = (sin θ)^n·cos^n(φ − φ_H) is a row's factor times a
  // column's, cos(φ − φ_H) = N·H / sin θ clamped to 1 as N·H is.
  const cosN = new Float64Array(nPhi);
  for (let i = 0; i < nPhi; i++) {
    cosN[i] = clampedPow(Math.min(1, -(cosPhi[i] as number) * hx + (sinPhi[i] as number) * hz), n);
  }
  const rows = nTheta - (nTheta >> 1);
  const rowSin = new Float64Array(rows),
    rowSinN = new Float64Array(rows);
  for (let j = 0; j < rows; j++) {
    rowSin[j] = sinDeg(thetaDeg[j] as number);
    rowSinN[j] = clampedPow(rowSin[j] as number, n);
  }
  const scene: SampleScene = { lx, lz, r, cutoff, reCut: r > 0 ? negligibleBelow(r) : -Infinity };
  return { phiDeg, thetaDeg, cosPhi, sinPhi, cosN, rowSin, rowSinN, scene };
}

/** Figure 5: Y = 255((R·E)^r − (N·H)^{fr}) on an nPhi × nTheta grid of the paper's frame. */
export function errorSurface(options: SurfaceOptions, out?: ErrorSurface): ErrorSurface {
  // Pass `out` to reuse its arrays. Each row θ ≤ 90° is written at its mirror row 180° − θ too.
  const { phiDeg, thetaDeg, cosPhi, sinPhi, cosN, rowSin, rowSinN, scene } = surfaceScene(options, out);
  const nPhi = phiDeg.length,
    nTheta = thetaDeg.length,
    z = samplesFor(nPhi, nTheta, out);
  for (let j = 0; j < rowSin.length; j++) {
    const st = rowSin[j] as number,
      stN = rowSinN[j] as number;
    const row = j * nPhi,
      mirror = (nTheta - 1 - j) * nPhi;
    for (let i = 0; i < nPhi; i++) {
      const re = reflectedDot(-st * (cosPhi[i] as number), st * (sinPhi[i] as number), scene);
      const y = sampleY(re, stN * (cosN[i] as number), scene);
      z[row + i] = y;
      z[mirror + i] = y;
    }
  }
  return { phiDeg, thetaDeg, z };
}

/** The paper's last section: a surface's mean and standard deviation (and its range). */
export interface SurfaceStats {
  mean: number;
  std: number;
  min: number;
  max: number;
}

/** The paper's last section: mean and standard deviation of a surface's samples (and their range). */
export function surfaceStats(z: ArrayLike<number>): SurfaceStats {
  if (z.length === 0) throw new RangeError('surfaceStats needs at least one sample');
  let sum = 0,
    min = Infinity,
    max = -Infinity;
  for (let k = 0; k < z.length; k++) {
    const v = z[k] as number;
    // finite() only where it throws: a call per sample would cost as much as the surface.
    if (!Number.isFinite(v)) finite('sample', v);
    sum += v;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  const mean = sum / z.length;
  let ss = 0;
  for (let k = 0; k < z.length; k++) {
    const d = (z[k] as number) - mean;
    ss += d * d;
  }
  return { mean, std: Math.sqrt(ss / z.length), min, max };
}
