/**
 * The paper's identities relating R.E and N.H. Each function returns one side of an equation, computed
 * from its own ingredients, so that a test (or a reader) can hold the two sides against each other.
 * Vectors are unit vectors unless a comment says otherwise.
 */
import { DEG } from './angles.ts';
import { cross, dot, triple, type ReadonlyVec3, type Vec3 } from './vec3.ts';
import { exponent, finite, inRange } from './validate.ts';
import { nhDot } from './vectors.ts';

const scratch: Vec3 = [0, 0, 0];

/** Eq. 1: ρ = 2ν for coplanar L, N, E (0° ≤ ρ < 180°): the ρ, in degrees, that a given ν implies. */
export function coplanarRhoDeg(nuDeg: number): number {
  return 2 * finite('nu', nuDeg);
}

/** Eq. 3: R·E = 2(N·H)(N·H) − 1, exact when L, N, E are coplanar. */
export function coplanarReFromNh(nh: number): number {
  finite('nh', nh);
  return 2 * nh * nh - 1;
}

/** Eq. 5: the f with cos^r ρ = cos^{fr} ν for ρ = 2ν, f = log(cos ρ)/log(cos ν), independent of r. */
export function requiredF(rhoDeg: number): number {
  // ρ = 0 gives the limit 4; ρ ≥ 90° gives Infinity (no finite f brings cos^{fr} ν down to cos ρ ≤ 0).
  // Throws a RangeError for ρ outside [0°, 180°).
  inRange('rho', rhoDeg, 0, 180);
  if (rhoDeg === 180) throw new RangeError('rho must be below 180° (N·H = 0 there), got 180');
  if (rhoDeg >= 90) return Infinity;
  // Below 1e−6° the limit 4 + ρ²/2 + … rounds to 4 (ρ²/2 < half an ulp of 4), and the sines below would
  // underflow (0/0 = NaN for ρ under ~1e−152°).
  if (rhoDeg < 1e-6) return 4;
  // log(cos x) = log1p(−2 sin²(x/2)) keeps full precision for small ρ, where both logs tend to 0.
  const s2 = Math.sin((rhoDeg * DEG) / 2),
    s4 = Math.sin((rhoDeg * DEG) / 4);
  return Math.log1p(-2 * s2 * s2) / Math.log1p(-2 * s4 * s4);
}

/** Eq. 7: cos ρ = cos 2ν + 2 sin²β cos²θ, with β = [L, E]/2 and θ the paper's angle from +y (degrees). */
export function cosRhoEq7(nuDeg: number, betaDeg: number, thetaDeg: number): number {
  finite('nu', nuDeg);
  finite('beta', betaDeg);
  finite('theta', thetaDeg);
  const sb = Math.sin(betaDeg * DEG),
    ct = Math.cos(thetaDeg * DEG);
  return Math.cos(2 * nuDeg * DEG) + 2 * sb * sb * ct * ct;
}

/** Eq. 8, first form: cos ρ = cos 2ν + 2(L×H·N)², from the half vector H. */
export function cosRhoEq8H(L: ReadonlyVec3, H: ReadonlyVec3, N: ReadonlyVec3): number {
  const nh = dot(N, H),
    t = triple(L, H, N);
  return 2 * nh * nh - 1 + 2 * t * t;
}

/** Eq. 8/12: cos ρ = cos 2ν + (L×E·N)²/(1 + L·E), where cos 2ν = 2(N·H)² − 1 with N·H from L, N, E. */
export function cosRhoEq8(L: ReadonlyVec3, E: ReadonlyVec3, N: ReadonlyVec3): number {
  const nh = nhDot(L, N, E),
    t = triple(L, E, N);
  return 2 * nh * nh - 1 + (t * t) / (1 + dot(L, E));
}

/** Eq. 9: R·E = 2(N·H)(N·H) − 1 + 2(L×H·N)², given N·H and the triple product L×H·N. */
export function reEq9(nh: number, lhn: number): number {
  finite('nh', nh);
  finite('lhn', lhn);
  return 2 * nh * nh - 1 + 2 * lhn * lhn;
}

/** Eq. 10/13's left-hand side, (L·E)² + (E·N)² + (N·L)² − 2(L·E)(E·N)(N·L) − 1 + (L×E·N)²: 0 for unit vectors. */
export function eq10(L: ReadonlyVec3, E: ReadonlyVec3, N: ReadonlyVec3): number {
  const le = dot(L, E),
    en = dot(E, N),
    nl = dot(N, L),
    t = triple(L, E, N);
  return le * le + en * en + nl * nl - 2 * le * en * nl - 1 + t * t;
}

/** Eq. 11: |MᵀM| and |M|² for M = [L|E|N] (any vectors); equal, they give eq. 10 (Paeth's proof). */
export function eq11(
  L: ReadonlyVec3,
  E: ReadonlyVec3,
  N: ReadonlyVec3,
): { gram: number; detSquared: number } {
  // MᵀM is the Gram matrix of dot products, so for unit vectors |MᵀM| = 1 + 2(L·E)(E·N)(N·L) − (L·E)² −
  // (E·N)² − (N·L)², and |M| = L×E·N.
  const ll = dot(L, L),
    ee = dot(E, E),
    nn = dot(N, N),
    le = dot(L, E),
    en = dot(E, N),
    nl = dot(N, L);
  const gram = ll * (ee * nn - en * en) - le * (le * nn - en * nl) + nl * (le * en - ee * nl);
  const d = dot(cross(scratch, L, E), N);
  return { gram, detSquared: d * d };
}

/** Eq. 4 with f = 4 by default: the N.H exponent n = f·r that mimics R.E with shininess r. */
export function blinnExponent(r: number, f = 4): number {
  return exponent('r', r) * exponent('f', f);
}

/** Eq. 4 the other way: the R.E exponent r = n/f that mimics N.H with shininess n. */
export function phongExponent(n: number, f = 4): number {
  exponent('n', n);
  if (!(exponent('f', f) > 0)) throw new RangeError('f must be above 0 to convert n to r, got 0');
  return n / f;
}
