/**
 * Shared arbitraries and independent reference computations for the math module's unit tests.
 * Nothing here calls the module under test, so the references stay independent of it.
 */
import fc from 'fast-check';

export type V = [number, number, number];

export const DEG = Math.PI / 180;

/** Component-wise helpers written out here (not the module's vec3) for reference computations. */
export const dot3 = (a: readonly number[], b: readonly number[]): number =>
  (a[0] as number) * (b[0] as number) +
  (a[1] as number) * (b[1] as number) +
  (a[2] as number) * (b[2] as number);

export const cross3 = (a: readonly number[], b: readonly number[]): V => {
  const [ax, ay, az] = a as V,
    [bx, by, bz] = b as V;
  return [ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx];
};

export const norm3 = (a: readonly number[]): number => Math.sqrt(dot3(a, a));

export const unit3 = (a: readonly number[]): V => {
  const l = norm3(a);
  return [(a[0] as number) / l, (a[1] as number) / l, (a[2] as number) / l];
};

export const lin3 = (a: readonly number[], s: number, b: readonly number[], t: number): V => [
  (a[0] as number) * s + (b[0] as number) * t,
  (a[1] as number) * s + (b[1] as number) * t,
  (a[2] as number) * s + (b[2] as number) * t,
];

/** Max-norm distance between two 3-vectors. */
export const dist3 = (a: readonly number[], b: readonly number[]): number =>
  Math.max(
    Math.abs((a[0] as number) - (b[0] as number)),
    Math.abs((a[1] as number) - (b[1] as number)),
    Math.abs((a[2] as number) - (b[2] as number)),
  );

/** The angle between a and b in degrees, by atan2(|a×b|, a·b): accurate near 0° and 180°, unlike acos. */
export const angleDeg = (a: readonly number[], b: readonly number[]): number =>
  Math.atan2(norm3(cross3(a, b)), dot3(a, b)) / DEG;

/** 3×3 determinant of the matrix with rows a, b, c, by the rule of Sarrus. */
export const det3 = (a: readonly number[], b: readonly number[], c: readonly number[]): number => {
  const [a0, a1, a2] = a as V,
    [b0, b1, b2] = b as V,
    [c0, c1, c2] = c as V;
  return a0 * b1 * c2 + a1 * b2 * c0 + a2 * b0 * c1 - a2 * b1 * c0 - a0 * b2 * c1 - a1 * b0 * c2;
};

const coord = fc.double({ min: -1, max: 1, noNaN: true });

/** Three floats in [−1, 1], rejecting near-zero lengths (scale-free), normalised. */
export const unitVector: fc.Arbitrary<V> = fc
  .tuple(coord, coord, coord)
  .filter((v) => norm3(v) > 1e-3)
  .map((v) => unit3(v));

/** A float in [−1, 1] with magnitudes below 1e−3 flushed to exact zero (so products cannot underflow). */
const coordOrZero = coord.map((x) => (Math.abs(x) < 1e-3 ? 0 : x));

/** Any vector: three floats in [−1, 1] times 10^k, k in [−3, 3] (not normalised, possibly zero). */
export const anyVector: fc.Arbitrary<V> = fc
  .tuple(coordOrZero, coordOrZero, coordOrZero, fc.double({ min: -3, max: 3, noNaN: true }))
  .map(([x, y, z, k]) => {
    const s = Math.pow(10, k);
    return [x * s, y * s, z * s] as V;
  });

/** A unit vector orthogonal to `v` built from a second random unit vector `w` (null when w ∥ v). */
export function orthogonalTo(v: V, w: V): V | null {
  const c = cross3(v, w);
  return norm3(c) > 1e-3 ? unit3(c) : null;
}

/** Y = 255((R·E)^r − (N·H)^{fr}) in the paper's frame, from first principles (explicit R and H). */
export function yReference(
  leDeg: number,
  phiDeg: number,
  thetaDeg: number,
  r: number,
  f: number,
  cutoff = false,
): number {
  const a = leDeg * DEG;
  const L: V = [-Math.sin(a), 0, Math.cos(a)];
  const E: V = [0, 0, 1];
  const st = Math.sin(thetaDeg * DEG);
  const N: V = [-st * Math.cos(phiDeg * DEG), Math.cos(thetaDeg * DEG), st * Math.sin(phiDeg * DEG)];
  const nl = dot3(N, L);
  if (cutoff && nl <= 0) return 0;
  const R = lin3(N, 2 * nl, L, -1);
  // H = (L+E)/|L+E|, with its limit [−1, 0, 0] at [L,E] = 180°.
  const H: V = leDeg === 180 ? [-1, 0, 0] : unit3([L[0] + E[0], L[1] + E[1], L[2] + E[2]]);
  const re = Math.max(dot3(R, E), 0),
    nh = Math.max(dot3(N, H), 0);
  return 255 * (Math.pow(re, r) - Math.pow(nh, f * r));
}
