/**
 * The numbers of the finite-distance figure ("Finite eyes and lights"; the paper's remark that an
 * eye nearer than about 5 units raises the error), from the math module: the largest error against the
 * distance d of the eye or of a point light, and the error surface with the eye at the page's distance.
 */
import {
  errorSurfaceFinite,
  maxErrorAgainstDistance,
  maxPixelErrorFinite,
  type MaxError,
} from '../math/index.ts';
import type { State } from '../state/params.ts';
import { GRID, surfaceArrays } from './surface-data.ts';

/** The distances swept: log-spaced from 1.5 to 50 units from the sphere's centre. */
export const SWEEP = { dMin: 1.5, dMax: 50, count: 24 } as const;

/** The scene of a sweep: Figure 5's settings and which of the eye and the light comes in from infinity. */
export interface SweepParams {
  le: number;
  r: number;
  f: number;
  cutoff: boolean;
  vary: 'eye' | 'light';
}

/** A sweep in Plotly's shapes: the largest |Y| at each d, its signed value and normal, and the limit. */
export interface SweepCurve {
  vary: 'eye' | 'light';
  d: number[];
  value: number[];
  signed: number[];
  phiDeg: number[];
  thetaDeg: number[];
  atInfinity: MaxError;
}

/** maxErrorAgainstDistance over SWEEP for one scene, magnitudes beside the signed extremes. */
export function distanceSweep(p: SweepParams): SweepCurve {
  const s = maxErrorAgainstDistance({
    leDeg: p.le,
    r: p.r,
    f: p.f,
    cutoff: p.cutoff,
    vary: p.vary,
    ...SWEEP,
  });
  return {
    vary: p.vary,
    d: Array.from(s.d),
    value: Array.from(s.value, Math.abs),
    signed: Array.from(s.value),
    phiDeg: Array.from(s.phiDeg),
    thetaDeg: Array.from(s.thetaDeg),
    atInfinity: s.atInfinity,
  };
}

/** The scene of the surface: Figure 5's settings, the eye's distance and the light's (Infinity: directional). */
export interface FiniteSurfaceParams {
  le: number;
  r: number;
  f: number;
  cutoff: boolean;
  eyeDist: number;
  lightDist: number;
}

/** The sweeps' and the surface's settings from the page state (the light is a point light when light=point). */
export function finiteParams(s: Readonly<State>): FiniteSurfaceParams {
  return {
    le: s.le,
    r: s.r,
    f: s.f,
    cutoff: s.cutoff,
    eyeDist: s.eyeDist,
    lightDist: s.light === 'point' ? s.lightDist : Infinity,
  };
}

/** The surface as rows (z[j][i] at φ = x[i], θ = y[j]) and its extreme. */
export interface FiniteSurface {
  x: number[];
  y: number[];
  z: number[][];
  extreme: MaxError;
}

/** errorSurfaceFinite on Figure 5's 1° grid and maxPixelErrorFinite, for one finite scene. */
export function finiteSurface(p: FiniteSurfaceParams): FiniteSurface {
  const o = { leDeg: p.le, r: p.r, f: p.f, cutoff: p.cutoff, eyeDist: p.eyeDist, lightDist: p.lightDist };
  return {
    ...surfaceArrays(errorSurfaceFinite({ ...o, nPhi: GRID, nTheta: GRID })),
    extreme: maxPixelErrorFinite(o),
  };
}
