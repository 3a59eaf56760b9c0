/**
 * Numbers in the prose, computed by the math module from the page's state: LIVE[NAME](state) is the text of
 * <output data-live=NAME>, with the parameters it reads. Pure (no DOM): the slow ones are computed in the
 * beyond-the-paper figures' worker (beyond-jobs.ts), the others by live.ts on the page.
 */
import {
  bestFactor,
  bestFactorLimit,
  blinnSpecular,
  compareToReference,
  coplanarExponentAt,
  cosRhoEq8,
  errorSurface,
  leWhereStdReaches,
  lightInFrame,
  maxPixelError,
  maxPixelErrorFinite,
  normalFromAngles,
  reDot,
  requiredF,
  rhoDeg,
  surfaceStats,
  EYE,
  type Vec3,
} from '../math/index.ts';
import type { ParamName, State } from '../state/params.ts';
import { fmt } from '../ui/format.ts';

/** A live number: the parameters it reads, how to compute its text, and whether that is slow (> 10 ms: the worker computes it). */
export interface Live {
  reads: readonly ParamName[];
  text: (s: Readonly<State>) => string;
  slow?: boolean;
}

const fixed = (v: number, digits = 2) => fmt(v, digits);
const deg = (v: number) => `${fmt(v, 1)}°`;

/** Table 3's entry for the state: the extreme of Figure 5's error and where it lies. */
const peak = (s: Readonly<State>) => maxPixelError(s.le, s.r, s.f);

/** At [L,E] = 0 every normal is coplanar with L = E, so Table 3's first column is eq. 6's extreme. */
const coplanarPeak = (s: Readonly<State>) => maxPixelError(0, s.r, s.f);

/** A threshold that may not exist: `show(v)`, or "none in range" when it is null. */
const orNone = (v: number | null, show: (v: number) => string) => (v === null ? 'none in range' : show(v));

/** The normal where the error is largest, in the paper's frame. */
function peakNormal(s: Readonly<State>): Vec3 {
  const m = peak(s);
  return normalFromAngles([0, 0, 0], m.phiDeg, m.thetaDeg);
}

/** Every live number of the prose, by its data-live name. */
export const LIVE: Readonly<Record<string, Live>> = {
  'max-error': { reads: ['le', 'r', 'f'], text: (s) => fixed(peak(s).value) },
  'max-phi': { reads: ['le', 'r', 'f'], text: (s) => deg(peak(s).phiDeg) },
  'max-theta': { reads: ['le', 'r', 'f'], text: (s) => deg(peak(s).thetaDeg) },
  'required-f-80': { reads: [], text: () => fixed(requiredF(80)) },
  'coplanar-max': { reads: ['r', 'f'], text: (s) => fixed(Math.abs(coplanarPeak(s).value), 3) },
  'coplanar-rho': {
    reads: ['r', 'f'],
    text: (s) => {
      const m = coplanarPeak(s);
      return deg(rhoDeg(EYE, normalFromAngles([0, 0, 0], m.phiDeg, m.thetaDeg), EYE));
    },
  },
  'coplanar-r1': { reads: [], text: () => orNone(coplanarExponentAt(1), (r) => fmt(r, 1)), slow: true },
  'coplanar-r10': { reads: [], text: () => orNone(coplanarExponentAt(10), (r) => fmt(r, 1)), slow: true },
  'coplanar-worst': { reads: [], text: () => fixed(Math.abs(maxPixelError(0, 1, 4).value)) },
  // The paper's second extreme case: ρ = 90° while ν runs down to 45°, an N.H exponent of 10.
  'extreme-45': { reads: [], text: () => fixed(255 * blinnSpecular(Math.SQRT1_2, 10), 1) },
  'std10-r40': { reads: [], text: () => orNone(leWhereStdReaches(10, 40), deg), slow: true },
  'std10-r180': { reads: [], text: () => orNone(leWhereStdReaches(10, 180), deg), slow: true },
  'eq8-lhs': {
    reads: ['le', 'r', 'f'],
    text: (s) => fixed(reDot(lightInFrame([0, 0, 0], s.le), peakNormal(s), EYE), 6),
  },
  'eq8-rhs': {
    reads: ['le', 'r', 'f'],
    text: (s) =>
      s.le >= 180
        ? 'undefined (L = −E)'
        : fixed(cosRhoEq8(lightInFrame([0, 0, 0], s.le), EYE, peakNormal(s)), 6),
  },
  // bestFactor's 'max' search takes up to 20 ms (r near 0.5): too long for a frame of a drag.
  'best-f': { reads: ['le', 'r'], text: (s) => fixed(best(s).f), slow: true },
  'best-f-error': { reads: ['le', 'r'], text: (s) => fixed(best(s).error), slow: true },
  'best-f-rms': { reads: ['le', 'r'], text: (s) => fixed(bestFactor(s.le, s.r, 'rms').f), slow: true },
  'best-f-limit': { reads: ['le'], text: (s) => fixed(bestFactorLimit(s.le).f) },
  'f4-error': { reads: ['le', 'r'], text: (s) => fixed(Math.abs(maxPixelError(s.le, s.r, 4).value)) },
  'finite-5': {
    reads: ['le', 'r', 'f'],
    text: (s) => fixed(maxPixelErrorFinite({ leDeg: s.le, r: s.r, f: s.f, eyeDist: 5 }).value),
    slow: true,
  },
  'ref-ratio': {
    reads: ['le', 'r', 'f'],
    // With f·r = 0, (N·H)^0 = 1 everywhere: there is no N.H lobe (and no Blinn roughness) to compare.
    text: (s) =>
      s.f * s.r > 0
        ? fixed(compareToReference({ leDeg: s.le, r: s.r, f: s.f }).ratio, 1)
        : 'undefined (no N.H lobe at f·r = 0)',
    slow: true,
  },
  'surface-mean': { reads: ['le', 'r', 'f', 'cutoff'], text: (s) => fixed(stats(s).mean, 3), slow: true },
  'surface-std': { reads: ['le', 'r', 'f', 'cutoff'], text: (s) => fixed(stats(s).std, 2), slow: true },
};

let bestKey = '';
let bestValue = { f: 4, error: 0 };
/** The max-metric best factor for the state's [L,E] and r, cached: two numbers in the prose read it. */
function best(s: Readonly<State>): { f: number; error: number } {
  const key = `${s.le}|${s.r}`;
  if (key !== bestKey) {
    bestValue = bestFactor(s.le, s.r);
    bestKey = key;
  }
  return bestValue;
}

let statsKey = '';
let statsValue = { mean: 0, std: 0 };
/** Mean and standard deviation of Figure 5's surface on a 181 × 181 grid, cached per state. */
function stats(s: Readonly<State>): { mean: number; std: number } {
  const key = `${s.le}|${s.r}|${s.f}|${s.cutoff}`;
  if (key !== statsKey) {
    statsKey = key;
    statsValue = surfaceStats(
      errorSurface({ leDeg: s.le, r: s.r, f: s.f, nPhi: 181, nTheta: 181, cutoff: s.cutoff }).z,
    );
  }
  return statsValue;
}

/** The text of live number `name` for the state (the worker's job for the slow ones); throws for an unknown name. */
export function liveText(a: { name: string; state: State }): string {
  const live = LIVE[a.name];
  if (!live) throw new RangeError(`unknown live number "${a.name}"`);
  return live.text(a.state);
}
