/**
 * The gem's vectors (section "Organization and Definitions"). L, N and E are unit vectors anchored at the
 * lit point: to the light, the surface normal, to the eye. Inputs are assumed normalised; `unit` in
 * validate.ts normalises and checks vectors given in unnormalised form.
 */
import { acosDeg } from './angles.ts';
import { dot, set, type ReadonlyVec3, type Vec3 } from './vec3.ts';

/** x clamped to [−1, 1]: a dot product of unit vectors, where rounding may put it a few ulps outside. */
function clampUnit(x: number): number {
  return Math.min(1, Math.max(-1, x));
}

/** R = 2(L·N)N − L, the reflected light vector. */
export function reflectLight(out: Vec3, L: ReadonlyVec3, N: ReadonlyVec3): Vec3 {
  const ln = dot(L, N);
  const lx = L[0],
    ly = L[1],
    lz = L[2];
  return set(out, 2 * ln * N[0] - lx, 2 * ln * N[1] - ly, 2 * ln * N[2] - lz);
}

/** M = 2(E·N)N − E, the reflected eye vector (one per normal, shared by every light). */
export function reflectEye(out: Vec3, E: ReadonlyVec3, N: ReadonlyVec3): Vec3 {
  return reflectLight(out, E, N);
}

/**
 * |L + E|², the squared length of the unnormalised half vector (2 + 2L·E for unit vectors); throws when
 * L = −E. Summed from L + E itself rather than as 2 + 2L·E: for unit vectors given in floating point,
 * L·E of L = −E rounds to −1 ± 1 ulp, so 2 + 2L·E can be a positive rounding residue while L + E = 0,
 * and near L = −E the cancellation in 2 + 2L·E costs relative accuracy ε/|L+E|² against ε/|L+E| here.
 */
function halfLengthSquared(L: ReadonlyVec3, E: ReadonlyVec3): number {
  const x = L[0] + E[0],
    y = L[1] + E[1],
    z = L[2] + E[2];
  const h2 = x * x + y * y + z * z;
  if (!(h2 > 0)) throw new RangeError('L = −E: the half vector H = (L+E)/|L+E| is undefined');
  return h2;
}

/** H = (L + E)/|L + E| = (L + E)/√(2 + 2L·E), the half-angle vector; throws a RangeError when L = −E. */
export function halfVector(out: Vec3, L: ReadonlyVec3, E: ReadonlyVec3): Vec3 {
  const inv = 1 / Math.sqrt(halfLengthSquared(L, E));
  return set(out, (L[0] + E[0]) * inv, (L[1] + E[1]) * inv, (L[2] + E[2]) * inv);
}

/** R·E computed as L·M = 2(E·N)(L·N) − L·E (section "Motivations": one reflection per normal). */
export function reDot(L: ReadonlyVec3, N: ReadonlyVec3, E: ReadonlyVec3): number {
  return clampUnit(2 * dot(E, N) * dot(L, N) - dot(L, E));
}

/** N·H computed as (N·L + N·E)/√(2 + 2L·E) (section "Motivations"), the root taken as |L + E|. */
export function nhDot(L: ReadonlyVec3, N: ReadonlyVec3, E: ReadonlyVec3): number {
  // Throws a RangeError when L = −E.
  return clampUnit((dot(N, L) + dot(N, E)) / Math.sqrt(halfLengthSquared(L, E)));
}

/** E·H = √((1 + L·E)/2) = cos β, β = [L,E]/2 (Figure 1): the same for every normal, 0 at L = −E. */
export function ehDot(L: ReadonlyVec3, E: ReadonlyVec3): number {
  // It depends on L·E alone; 0 at L = −E is the limit of any H there.
  return Math.sqrt(Math.min(1, Math.max(0, (1 + dot(L, E)) / 2)));
}

/** α = [L, N] = [N, R] in degrees (Figure 1). */
export function alphaDeg(L: ReadonlyVec3, N: ReadonlyVec3): number {
  return acosDeg(dot(L, N));
}

/** β = [L, H] = [H, E] = [L, E]/2 in degrees (Figure 1). */
export function betaDeg(L: ReadonlyVec3, E: ReadonlyVec3): number {
  return acosDeg(dot(L, E)) / 2;
}

/** ρ = [R, E] in degrees, cos ρ = R·E (Figure 1). */
export function rhoDeg(L: ReadonlyVec3, N: ReadonlyVec3, E: ReadonlyVec3): number {
  return acosDeg(reDot(L, N, E));
}

/** ν = [N, H] in degrees, cos ν = N·H (Figure 1); throws a RangeError when L = −E. */
export function nuDeg(L: ReadonlyVec3, N: ReadonlyVec3, E: ReadonlyVec3): number {
  return acosDeg(nhDot(L, N, E));
}
