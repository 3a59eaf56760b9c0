/** Degree/radian conversions, trigonometry in degrees, and a clamped arccosine, at the module's degree-valued boundary. */

/** Radians in one degree. */
export const DEG = Math.PI / 180;

/** acos(x) in degrees, with x clamped to [−1, 1] so rounding just past ±1 gives 0° or 180°, not NaN. */
export function acosDeg(x: number): number {
  return Math.acos(Math.min(1, Math.max(-1, x))) / DEG;
}

/** [sin x, cos x] for x in degrees, exact at every multiple of 90° and odd in x (sinDeg and cosDeg each compute both). */
export function sinCosDeg(x: number): [number, number] {
  // Reduced to the nearest multiple of 90° first: exact (0, ±1) at every multiple of 90°, where Math.sin(π)
  // = 1.2e−16 would put the paper's L = [−sin a, 0, cos a] a rounding off the plane N·L = 0.
  // Rounded half away from zero, so that the reduction (and so sine's oddness) is symmetric.
  const q = Math.sign(x) * Math.round(Math.abs(x) / 90),
    t = (x - 90 * q) * DEG;
  const s = Math.sin(t),
    c = Math.cos(t);
  // + 0 turns the −0 of an exact zero into +0.
  switch (((q % 4) + 4) % 4) {
    case 0:
      return [s + 0, c + 0];
    case 1:
      return [c + 0, -s + 0];
    case 2:
      return [-s + 0, -c + 0];
    default:
      return [-c + 0, s + 0];
  }
}

/** sin x for x in degrees, exact at multiples of 90° (sin 180° = 0, not 1.2e−16). */
export function sinDeg(x: number): number {
  return sinCosDeg(x)[0];
}

/** cos x for x in degrees, exact at multiples of 90° (cos 90° = 0, not 6.1e−17). */
export function cosDeg(x: number): number {
  return sinCosDeg(x)[1];
}
