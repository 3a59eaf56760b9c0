/**
 * Figure 1's geometry (section "Organization and Definitions"): L, N, E, R and H of the coplanar case, in
 * the plane of the paper's frame that holds them all (the xz-plane, θ = 90°), and the angles ρ = [R, E] and
 * ν = [N, H] with the f of eq. 5, all from the math module. Pure: no DOM. The diagram draws the plane with E
 * pointing up: a paper-frame vector [x, 0, z] is at the diagram point (x, −z) (SVG's y points down).
 */
import {
  acosDeg,
  alphaDeg,
  anglesFromNormal,
  betaDeg,
  coplanarRhoDeg,
  EYE,
  halfVectorInFrame,
  lightInFrame,
  normalFromAngles,
  reflectLight,
  requiredF,
  rhoDeg,
  vec3,
  type ReadonlyVec3,
  type Vec3,
} from '../math/index.ts';
import { fmt } from '../ui/format.ts';

/** The vectors and angles of Figure 1 for one light angle [L,E] and one in-plane normal angle φ. */
export interface CoplanarVectors {
  leDeg: number;
  phiDeg: number;
  L: Vec3;
  N: Vec3;
  E: ReadonlyVec3;
  R: Vec3;
  H: Vec3;
  rhoDeg: number;
  nuDeg: number;
  alphaDeg: number;
  betaDeg: number;
  /** Eq. 5's f for this ρ, or null for ρ ≥ 90° (R.E is 0 there: no finite f matches it). */
  f: number | null;
  /** Whether ρ = 2ν (eq. 1) holds to rounding: it does while N·H ≥ 0. */
  eq1: boolean;
  /** N·L < 0: the light is behind the surface at this normal. */
  backLit: boolean;
}

/** Figure 1's vectors: L = [−sin a, 0, cos a], E = [0, 0, 1], N = N(φ, 90°), R = 2(L·N)N − L, H (eq. 1, 5). */
export function coplanarVectors(leDeg: number, phiDeg: number): CoplanarVectors {
  const L = lightInFrame([0, 0, 0], leDeg);
  const N = normalFromAngles([0, 0, 0], phiDeg, 90);
  // The frame's H is defined at [L,E] = 180° too (its limit), where (L + E)/|L + E| is 0/0.
  const H = halfVectorInFrame([0, 0, 0], leDeg);
  const R = reflectLight([0, 0, 0], L, N);
  const rho = rhoDeg(L, N, EYE),
    nu = acosDeg(vec3.dot(N, H));
  return {
    leDeg,
    phiDeg,
    L,
    N,
    E: EYE,
    R,
    H,
    rhoDeg: rho,
    nuDeg: nu,
    alphaDeg: alphaDeg(L, N),
    betaDeg: betaDeg(L, EYE),
    f: rho < 90 ? requiredF(rho) : null,
    eq1: Math.abs(rho - coplanarRhoDeg(nu)) < 1e-9,
    backLit: vec3.dot(N, L) < 0,
  };
}

/** The diagram point of a paper-frame vector of the xz-plane, scaled by `k`. */
export function toDiagram(v: ReadonlyVec3, k = 1): [number, number] {
  return [v[0] * k, -v[2] * k];
}

/** The normal's φ for a diagram point (the pointer), kept on the eye's side: φ ∈ [0°, 180°]. */
export function phiFromPoint(x: number, y: number): number | null {
  if (Math.hypot(x, y) < 1e-9) return null;
  const { phiDeg } = anglesFromNormal([x, 0, -y]);
  if (phiDeg >= 0) return phiDeg;
  return phiDeg > -90 ? 0 : 180;
}

/** [L,E] for a diagram point: the light stays on the paper's −x side, so [L,E] ∈ [0°, 180°]. */
export function leFromPoint(x: number, y: number): number | null {
  const len = Math.hypot(x, y);
  if (len < 1e-9) return null;
  if (x > 0) return y < 0 ? 0 : 180;
  return acosDeg(-y / len);
}

/** An SVG arc path of radius `radius` from direction a to direction b (plane vectors), the short way. */
export function arcPath(a: ReadonlyVec3, b: ReadonlyVec3, radius: number): string {
  const [ax, ay] = toDiagram(a, radius),
    [bx, by] = toDiagram(b, radius);
  // Diagram angles grow clockwise on screen (y down); sweep-flag 1 draws clockwise.
  const cross = ax * by - ay * bx;
  return `M${ax.toFixed(4)} ${ay.toFixed(4)}A${radius} ${radius} 0 0 ${cross > 0 ? 1 : 0} ${bx.toFixed(4)} ${by.toFixed(4)}`;
}

/** The diagram point half way round the short arc from a to b, at distance `radius`. */
export function arcMiddle(a: ReadonlyVec3, b: ReadonlyVec3, radius: number): [number, number] {
  const m = vec3.add([0, 0, 0], a, b);
  const len = vec3.length(m);
  // Opposite directions: either half way round will do; take the one turned +90° from a.
  const dir: ReadonlyVec3 = len > 1e-9 ? vec3.scale(m, m, 1 / len) : [a[2], 0, -a[0]];
  return toDiagram(dir, radius);
}

/** The figure's text alternative: where L and N are, ρ, ν and 2ν, and eq. 5's f for that ρ. */
export function describeCoplanar(c: CoplanarVectors): string {
  const parts = [
    `[L,E] = ${fmt(c.leDeg, 1)}°, N at φ = ${fmt(c.phiDeg, 1)}° in the plane of L and E (θ = 90°)`,
    `ρ = [R,E] = ${fmt(c.rhoDeg, 2)}°, ν = [N,H] = ${fmt(c.nuDeg, 2)}°, 2ν = ${fmt(2 * c.nuDeg, 2)}°`,
    c.eq1 ? 'ρ = 2ν (eq. 1)' : 'ρ ≠ 2ν: N·H < 0, outside eq. 1’s range',
    c.f === null
      ? 'ρ ≥ 90°: R.E is 0 here, so no finite f matches it'
      : `eq. 5: the N.H exponent must be f = ${fmt(c.f, 3)} times the R.E exponent for this ρ`,
  ];
  if (c.backLit) parts.push('N·L < 0: the light is behind the surface');
  if (c.leDeg === 180) parts.push('L = −E, where H = (L+E)/|L+E| is 0/0: H is drawn as its limit');
  return `${parts.join('; ')}.`;
}
