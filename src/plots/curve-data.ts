/**
 * The two small plots' numbers, from the math module: the required f of eq. 5 over ρ (Table 1 as a
 * curve) and eq. 6's coplanar pixel error over ρ for each of Table 2's r, with the paper's printed points.
 */
import { coplanarPixelError, PAPER_AXES, requiredF } from '../math/index.ts';
import published from '../data/published-tables.json';

/** A curve and the paper's points beside it. */
export interface CurveSet {
  x: number[];
  y: number[];
  paperX: number[];
  paperY: number[];
}

/** `count` ≥ 2 values of ρ from 0° towards 90° for eq. 5, even in log(90° − ρ). */
export function rhoTowards90(count = 240): number[] {
  // Even in log(90° − ρ) near the pole, where f grows without bound, so the last sample is 90°·10^−3 short
  // of it.
  return Array.from({ length: count }, (_, k) => 90 * (1 - 10 ** ((-3 * k) / (count - 1))));
}

/** Eq. 5 / Table 1: the required f over ρ, and the paper's printed (ρ, f). */
export function fCurve(count = 240): CurveSet {
  const x = rhoTowards90(count);
  return {
    x,
    y: x.map(requiredF),
    paperX: [...published.table1.rho_deg],
    paperY: [...published.table1.f],
  };
}

/** Eq. 6 / Table 2: for each r of the paper's table, the error over ρ ∈ [0°, 90°] and the paper's points. */
export function table2Curves(f = 4, step = 0.5): (CurveSet & { r: number })[] {
  const x = Array.from({ length: Math.round(90 / step) + 1 }, (_, k) => k * step);
  const p = published.table2;
  return PAPER_AXES.table2R.map((r) => {
    const j = p.r.indexOf(r);
    return {
      r,
      x,
      y: x.map((rho) => coplanarPixelError(rho, r, f)),
      paperX: j < 0 ? [] : [...p.rho_deg],
      paperY: j < 0 ? [] : p.error.map((row) => row[j] as number),
    };
  });
}
