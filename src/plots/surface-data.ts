/**
 * Figure 5's numbers in the shapes Plotly wants, all from the math module: the error surface as rows,
 * the hover's N, ρ and ν per sample, one normal's values for the linked hover, and the extreme's label.
 */
import {
  acosDeg,
  EYE,
  errorSurface,
  halfVectorInFrame,
  lightInFrame,
  maxPixelError,
  normalFromAngles,
  pixelError,
  reDot,
  vec3,
  type ErrorSurface,
  type MaxError,
} from '../math/index.ts';

/** Samples per axis of Figure 5's grid: φ and θ in 1° steps from 0° to 180°. */
export const GRID = 181;

/** The settings Figure 5 depends on (a subset of the page state). */
export interface SurfaceParams {
  le: number;
  r: number;
  f: number;
  cutoff: boolean;
}

/** Figure 5 (section "Pixel Errors When N Is Not Coplanar"): errorSurface on the GRID × GRID grid. */
export function computeSurface(p: SurfaceParams, out?: ErrorSurface): ErrorSurface {
  return errorSurface({ leDeg: p.le, r: p.r, f: p.f, nPhi: GRID, nTheta: GRID, cutoff: p.cutoff }, out);
}

/** The surface as Plotly's arrays: x = φ, y = θ in degrees, z[j][i] = Y at (x[i], y[j]) (Figure 5). */
export function surfaceArrays(s: ErrorSurface): { x: number[]; y: number[]; z: number[][] } {
  const nPhi = s.phiDeg.length;
  const z: number[][] = [];
  for (let j = 0; j < s.thetaDeg.length; j++) z.push(Array.from(s.z.subarray(j * nPhi, (j + 1) * nPhi)));
  return { x: Array.from(s.phiDeg), y: Array.from(s.thetaDeg), z };
}

/** One normal of the paper's frame: N(φ, θ), ρ = [R, E] and ν = [N, H] for [L,E] = le (Figure 4). */
export interface NormalInfo {
  n: vec3.Vec3;
  rhoDeg: number;
  nuDeg: number;
  nl: number;
  re: number;
  nh: number;
}

const L: vec3.Vec3 = [0, 0, 0],
  H: vec3.Vec3 = [0, 0, 0];

/** N = [−sin θ cos φ, cos θ, sin θ sin φ] (Figure 4) and its angles ρ, ν (eq. 7) for [L,E] = le. */
export function normalInfo(phiDeg: number, thetaDeg: number, leDeg: number): NormalInfo {
  // H is the frame's [−sin(le/2), 0, cos(le/2)], so [L,E] = 180° uses the limit, as errorSurface does.
  const n = normalFromAngles([0, 0, 0], phiDeg, thetaDeg);
  lightInFrame(L, leDeg);
  halfVectorInFrame(H, leDeg);
  const re = reDot(L, n, EYE),
    nh = vec3.dot(n, H);
  return { n, rhoDeg: acosDeg(re), nuDeg: acosDeg(nh), nl: vec3.dot(n, L), re, nh };
}

/** Figure 5's Y = 255((R·E)^r − (N·H)^{fr}) at one normal, with the N·L cut-off when `cutoff` is set. */
export function errorAt(phiDeg: number, thetaDeg: number, p: SurfaceParams): number {
  const i = normalInfo(phiDeg, thetaDeg, p.le);
  return pixelError(i.re, i.nh, p.r, p.f, i.nl, p.cutoff);
}

/** The hover's numbers for every sample: customdata[j][i] = [N_x, N_y, N_z, ρ, ν] at (x[i], y[j]). */
export function hoverCustomdata(s: ErrorSurface, leDeg: number): number[][][] {
  // They depend on [L,E] only, so a change of r, f or the cut-off reuses them. normalInfo's numbers, with
  // the frame's L and H and the sines and cosines of each φ and θ taken once (normalInfo takes them per
  // normal: a quarter of a second for Figure 5's grid): N(φ, 90°) = [−cos φ, 0, sin φ] and
  // N(90°, θ) = [−0, cos θ, sin θ] exactly, so N(φ, θ) = [−sin θ cos φ, cos θ, sin θ sin φ] is the same.
  lightInFrame(L, leDeg);
  halfVectorInFrame(H, leDeg);
  const equator = Array.from(s.phiDeg, (phi) => normalFromAngles([0, 0, 0], phi, 90));
  const n: vec3.Vec3 = [0, 0, 0];
  return Array.from(s.thetaDeg, (theta) => {
    const [, ct, st] = normalFromAngles([0, 0, 0], 90, theta);
    return equator.map(([mc, , sp]) => {
      vec3.set(n, 0 - st * (0 - mc), ct, st * sp);
      return [n[0], n[1], n[2], acosDeg(reDot(L, n, EYE)), acosDeg(vec3.dot(n, H))];
    });
  });
}

/** rows[j][i] → out[i][j], for the customdata of Plotly's surface trace. */
export function transpose<T>(rows: readonly (readonly T[])[]): T[][] {
  // Plotly's surface trace looks its hover's customdata up as customdata[i][j] for (x[i], y[j]), transposed
  // against z (its heatmap uses [j][i] like z): checked by a browser test.
  const n = rows[0]?.length ?? 0;
  return Array.from({ length: n }, (_, i) => rows.map((row) => row[i] as T));
}

/** The extreme of the surface drawn: Table 3's entry, over the normals the N·L cut-off (if on) leaves. */
export function surfaceExtreme(p: SurfaceParams): MaxError {
  return maxPixelError(p.le, p.r, p.f, p.cutoff);
}

/** A hovered (φ, θ) that lies in the paper's range [0°, 180°]², or null (off the surface). */
export function onSurface(phiDeg: number, thetaDeg: number): { phiDeg: number; thetaDeg: number } | null {
  const ok = (a: number) => Number.isFinite(a) && a >= 0 && a <= 180;
  return ok(phiDeg) && ok(thetaDeg) ? { phiDeg, thetaDeg } : null;
}
