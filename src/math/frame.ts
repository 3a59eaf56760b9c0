/**
 * The paper's reference frame (section "Pixel Errors When N Is Not Coplanar", Figure 4): E = [0,0,1],
 * L = [−sin a, 0, cos a] with a = [L,E] (L, H, E in the xz-plane, x ≤ 0), and the normal
 * N(φ, θ) = [−sin θ cos φ, cos θ, sin θ sin φ], φ measured from −x, θ from +y, both in [0°, 180°] for the
 * normals that face the eye (N_z ≥ 0). Angles are in degrees.
 */
import { acosDeg, cosDeg, DEG, sinDeg } from './angles.ts';
import { cross, dot, length, scale, scaleAndAdd, set, type ReadonlyVec3, type Vec3 } from './vec3.ts';
import { unit } from './validate.ts';

/** The eye vector of the paper's frame, E = [0, 0, 1]. */
export const EYE: ReadonlyVec3 = [0, 0, 1];

/** L = [−sin a, 0, cos a] for a = [L,E] in degrees, exact at 0°, 90° and 180°. */
export function lightInFrame(out: Vec3, leDeg: number): Vec3 {
  return set(out, 0 - sinDeg(leDeg), 0, cosDeg(leDeg));
}

/** H = [−sin(a/2), 0, cos(a/2)]: the half vector, and its limit as a → 180° where (L+E)/|L+E| is 0/0. */
export function halfVectorInFrame(out: Vec3, leDeg: number): Vec3 {
  return set(out, 0 - sinDeg(leDeg / 2), 0, cosDeg(leDeg / 2));
}

/** N(φ, θ) = [−sin θ cos φ, cos θ, sin θ sin φ] (the paper's normal parametrisation), exact on the axes. */
export function normalFromAngles(out: Vec3, phiDeg: number, thetaDeg: number): Vec3 {
  const st = sinDeg(thetaDeg);
  return set(out, 0 - st * cosDeg(phiDeg), cosDeg(thetaDeg), st * sinDeg(phiDeg));
}

/** The inverse of `normalFromAngles` for a unit N (Figure 4's φ, θ): θ = acos N_y, φ = atan2(N_z, −N_x). */
export function anglesFromNormal(N: ReadonlyVec3): { phiDeg: number; thetaDeg: number } {
  // θ is in [0°, 180°], φ in (−180°, 180°] (in [0°, 180°] exactly when N_z ≥ 0). At the poles θ = 0° or 180°
  // φ is arbitrary: 0.
  const x = N[0],
    z = N[2];
  const phiDeg = x === 0 && z === 0 ? 0 : Math.atan2(z, -x) / DEG;
  return { phiDeg: phiDeg === -180 ? 180 : phiDeg, thetaDeg: acosDeg(N[1]) };
}

/** An orthonormal right-handed basis: the paper frame's axes written in world coordinates. */
export interface FrameBasis {
  x: Vec3;
  y: Vec3;
  z: Vec3;
}

/** Puts any L, N, E into the paper's frame (z along E, L in the xz-plane, x ≤ 0): [L,E], φ, θ, N, basis. */
export function toPaperFrame(
  L: ReadonlyVec3,
  N: ReadonlyVec3,
  E: ReadonlyVec3,
): { leDeg: number; phiDeg: number; thetaDeg: number; normal: Vec3; basis: FrameBasis } {
  // Unnormalised vectors are allowed; the basis goes back (`fromPaperFrame`). When L is parallel to E the
  // LHE plane is undefined and any plane through E serves: the basis is then chosen from the world axis
  // least aligned with E. Throws a RangeError for zero or non-finite vectors.
  const l = unit([0, 0, 0], 'L', L),
    n = unit([0, 0, 0], 'N', N),
    z = unit([0, 0, 0], 'E', E);
  const le = dot(l, z);
  // −x is the direction of L's component across E.
  const x: Vec3 = set([0, 0, 0], z[0] * le - l[0], z[1] * le - l[1], z[2] * le - l[2]);
  const len = length(x);
  if (len > 1e-12) {
    scale(x, x, 1 / len);
    // When L is nearly parallel to E, x is a small difference whose rounding leaves a z component of
    // order ε/len: remove it again (one more Gram–Schmidt step) so the basis stays orthonormal.
    scaleAndAdd(x, x, z, -dot(x, z));
    scale(x, x, 1 / length(x));
  } else {
    // L ∥ E: start from the world axis least aligned with E and remove its E component.
    const i =
      Math.abs(z[0]) <= Math.abs(z[1]) && Math.abs(z[0]) <= Math.abs(z[2])
        ? 0
        : Math.abs(z[1]) <= Math.abs(z[2])
          ? 1
          : 2;
    set(x, i === 0 ? 1 : 0, i === 1 ? 1 : 0, i === 2 ? 1 : 0);
    scaleAndAdd(x, x, z, -z[i]);
    scale(x, x, 1 / length(x));
  }
  const y = cross([0, 0, 0], z, x);
  const normal: Vec3 = [dot(n, x), dot(n, y), dot(n, z)];
  const { phiDeg, thetaDeg } = anglesFromNormal(normal);
  return { leDeg: acosDeg(le), phiDeg, thetaDeg, normal, basis: { x, y, z } };
}

/** Maps a vector v given in the paper's frame back to world coordinates: v_x·x + v_y·y + v_z·z. */
export function fromPaperFrame(out: Vec3, basis: FrameBasis, v: ReadonlyVec3): Vec3 {
  const { x, y, z } = basis;
  const a = v[0],
    b = v[1],
    c = v[2];
  return set(
    out,
    a * x[0] + b * y[0] + c * z[0],
    a * x[1] + b * y[1] + c * z[1],
    a * x[2] + b * y[2] + c * z[2],
  );
}
