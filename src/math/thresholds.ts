/**
 * Where an error crosses a level, for the claims of the paper's text: the exponent below which the
 * coplanar error (eq. 6) exceeds a number of pixel levels, and the [L,E] at which the standard deviation
 * of Figure 5's surface (the paper's last section) reaches one. Both by bisection on a monotone error.
 */
import { errorSurface, surfaceStats } from './errors.ts';
import { maxPixelError } from './maxima.ts';
import { bisect } from './minimise.ts';
import { exponent, finite, inRange } from './validate.ts';

/**
 * Eq. 6 / Table 2's text ("when the exponent is less than 5 … the maximum pixel error may be from 10 to
 * greater than 60"): the r in [rMin, rMax] at which the worst coplanar |error| with factor f equals `level`
 * (for f = 4 it falls as r grows; for other f it tends to a constant). Null when the error stays on one
 * side of `level` over the whole range.
 */
export function coplanarExponentAt(level: number, f = 4, rMin = 1, rMax = 1000): number | null {
  finite('level', level);
  exponent('f', f);
  exponent('rMin', rMin);
  exponent('rMax', rMax);
  const g = (r: number) => Math.abs(maxPixelError(0, r, f).value) - level;
  if (g(rMin) * g(rMax) > 0) return null;
  return bisect(g, rMin, rMax, 1e-6 * rMax);
}

/**
 * The paper's last section ("standard deviations … less than 10 for exponents of 40 and [L,E] less than
 * 120°"): the [L,E] at which the standard deviation of Figure 5's surface (a grid × grid sampling of φ, θ,
 * as errorSurface) reaches `level`; it grows with [L,E]. Null when it stays on one side over 0°–180°.
 */
export function leWhereStdReaches(
  level: number,
  r: number,
  f = 4,
  cutoff = false,
  grid = 181,
): number | null {
  finite('level', level);
  exponent('r', r);
  exponent('f', f);
  inRange('grid', grid, 2, 4096);
  const std = (le: number) =>
    surfaceStats(errorSurface({ leDeg: le, r, f, nPhi: grid, nTheta: grid, cutoff }).z).std - level;
  if (std(0) * std(180) > 0) return null;
  return bisect(std, 0, 180, 0.02);
}
