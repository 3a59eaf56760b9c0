/**
 * The numbers of the best-factor figure ("The best factor"), all from the math module: f* and the
 * error it leaves against [L,E] for a few r, the error of the paper's f = 4 beside it, and the large-r limit
 * 4cos([L,E]/2) with its error.
 */
import { bestFactor, bestFactorLimit, maxPixelError } from '../math/index.ts';

/** The exponents drawn as curves: a low, a middle and a high one of Table 3's range. */
export const BEST_F_RS: readonly number[] = [10, 40, 200];

/** [L,E] from 0° to 180° in 5° steps (37 samples). */
export const LE_SAMPLES: readonly number[] = Array.from({ length: 37 }, (_, k) => 5 * k);

/** One r's curves over [L,E]: f* (the smallest minimiser), the largest f tying it, and the two errors. */
export interface BestFactorCurve {
  r: number;
  le: number[];
  f: number[];
  fHigh: number[];
  error: number[];
  errorF4: number[];
}

/** bestFactor(le, r, 'max') and |maxPixelError(le, r, 4)| at each [L,E] of `les`. */
export function bestFactorCurve(r: number, les: readonly number[] = LE_SAMPLES): BestFactorCurve {
  const c: BestFactorCurve = { r, le: [...les], f: [], fHigh: [], error: [], errorF4: [] };
  for (const le of les) {
    const b = bestFactorAt(le, r);
    c.f.push(b.f);
    c.fHigh.push(b.fHigh);
    c.error.push(b.error);
    c.errorF4.push(b.errorF4);
  }
  return c;
}

/** bestFactorCurve for each r of `rs`. */
export function bestFactorCurves(rs: readonly number[] = BEST_F_RS): BestFactorCurve[] {
  return rs.map((r) => bestFactorCurve(r));
}

/** The large-r limit (bestFactorLimit) over [L,E] on a fine grid: f = 4cos([L,E]/2) and its error. */
export function limitCurve(step = 1): { le: number[]; f: number[]; error: number[] } {
  const le = Array.from({ length: Math.round(180 / step) + 1 }, (_, k) => k * step);
  const lim = le.map(bestFactorLimit);
  return { le, f: lim.map((l) => l.f), error: lim.map((l) => l.error) };
}

/** One point of a curve: f*, the largest f tying it, the error f* leaves and the error of f = 4. */
export interface BestFactorPoint {
  f: number;
  fHigh: number;
  error: number;
  errorF4: number;
}

/** bestFactor(le, r, 'max') beside |maxPixelError(le, r, 4)|, for one [L,E] and r. */
export function bestFactorAt(le: number, r: number): BestFactorPoint {
  const b = bestFactor(le, r);
  return { f: b.f, fHigh: b.fHigh, error: b.error, errorF4: Math.abs(maxPixelError(le, r, 4).value) };
}

/** bestFactorAt for the page's [L,E] and r, as one argument (the worker's job of the figure's marker). */
export function bestFactorPoint(a: { le: number; r: number }): BestFactorPoint {
  return bestFactorAt(a.le, a.r);
}
