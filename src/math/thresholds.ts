/**
 * Where an error crosses a level, for the claims of the paper's text: the exponent below which the
 * coplanar error (eq. 6) exceeds a number of pixel levels, and the [L,E] at which the standard deviation
 * of Figure 5's surface (the paper's last section) reaches one. Both by a scan for the first crossing,
 * then Brent's method (firstCrossing): neither error need be monotone.
 */
import { errorSurfaceStats, errorSurfaceStdEstimate, powerTable } from './surface-stats.ts';
import { maxPixelError } from './maxima.ts';
import { firstCrossing } from './minimise.ts';
import { exponent, finite, inRange } from './validate.ts';

/** Table 2's text: the smallest r in [rMin, rMax] where the worst coplanar |error| with factor f crosses `level`. */
export function coplanarExponentAt(level: number, f = 4, rMin = 1, rMax = 1000): number | null {
  // The paper: "when the exponent is less than 5 … the maximum pixel error may be from 10 to greater than
  // 60" (eq. 6). For f = 4 the error falls as r grows; for other f it tends to a constant. Scanned in log r;
  // null when the scan sees no crossing.
  finite('level', level);
  exponent('f', f);
  exponent('rMin', rMin);
  exponent('rMax', rMax);
  const g = (lr: number) => Math.abs(maxPixelError(0, Math.exp(lr), f).value) - level;
  const lr = firstCrossing(g, Math.log(Math.max(rMin, 1e-6)), Math.log(rMax), 48, 1e-7);
  return lr === null ? null : Math.exp(lr);
}

/** Steps of the R.E power's table for leWhereStdReaches' estimates: its bounds shrink as the square. */
const POWER_STEPS = 2048;

/** The paper's last section: the smallest [L,E] where the standard deviation of Figure 5's surface crosses `level`. */
export function leWhereStdReaches(
  level: number,
  r: number,
  f = 4,
  cutoff = false,
  grid = 181,
): number | null {
  // The paper: "standard deviations … less than 10 for exponents of 40 and [L,E] less than 120°". The
  // surface is a grid × grid sampling of φ, θ, as errorSurface; scanned every 15° (for small r it first
  // falls, then rises). Null when the scan sees no crossing.
  finite('level', level);
  exponent('r', r);
  exponent('f', f);
  inRange('grid', grid, 2, 4096);
  // Each point's side of the level from the estimate where its proven bound decides it (most of the
  // scan), from the exact statistics otherwise (near the crossing): the same sides as the exact ones.
  const table = r > 0 ? powerTable(r, POWER_STEPS) : null;
  const std = (le: number) => {
    const o = { leDeg: le, r, f, nPhi: grid, nTheta: grid, cutoff };
    if (table) {
      const e = errorSurfaceStdEstimate(o, table);
      if (Math.abs(e.std - level) > e.bound) return e.std - level;
    }
    return errorSurfaceStats(o).std - level;
  };
  return firstCrossing(std, 0, 180, 12, 0.02);
}
