/**
 * The identity explorer's pure parts ("The identity explorer"; eqs. 10 and 11): the terms of
 * eq. 10 and both sides of eq. 11 for three unit vectors, from the math module; the orthographic view of
 * the sphere they are dragged on; and the rotations that move a vector by pointer or keyboard.
 */
import { eq10, eq11, vec3, type ReadonlyVec3, type Vec3 } from '../math/index.ts';

export type VectorName = 'L' | 'E' | 'N';
/** The three vectors of eq. 10, in the order of its terms. */
export const VECTOR_NAMES: readonly VectorName[] = ['L', 'E', 'N'];
export type Vectors = Record<VectorName, Vec3>;

/** The paper's frame at [L,E] = 90°: E = [0, 0, 1], L = [−sin 90°, 0, cos 90°], N = normalize([−1, 1, 1]). */
export function startVectors(): Vectors {
  const a = Math.PI / 2;
  return { L: [-Math.sin(a), 0, Math.cos(a)], E: [0, 0, 1], N: vec3.normalize([0, 0, 0], [-1, 1, 1]) };
}

/** Eq. 10's six terms, their sum (eq10) and eq. 11's two sides for M = [L|E|N] (eq11). */
export interface IdentityTerms {
  le2: number;
  en2: number;
  nl2: number;
  product: number;
  minusOne: number;
  triple2: number;
  sum: number;
  gram: number;
  detSquared: number;
}

/** Eq. 10 term by term ((L·E)², (E·N)², (N·L)², −2(L·E)(E·N)(N·L), −1, (L×E·N)²) with eq10's sum, and eq. 11. */
export function identityTerms(L: ReadonlyVec3, E: ReadonlyVec3, N: ReadonlyVec3): IdentityTerms {
  const le = vec3.dot(L, E),
    en = vec3.dot(E, N),
    nl = vec3.dot(N, L),
    t = vec3.triple(L, E, N);
  const { gram, detSquared } = eq11(L, E, N);
  return {
    le2: le * le,
    en2: en * en,
    nl2: nl * nl,
    product: -2 * le * en * nl,
    minusOne: -1,
    triple2: t * t,
    sum: eq10(L, E, N),
    gram,
    detSquared,
  };
}

/** The view of the sphere: yaw about the world's y axis, then pitch about the screen's x axis (degrees). */
export interface View {
  yaw: number;
  pitch: number;
}

/** A view that shows E = +z tilted towards the reader, so that all three axes are visible. */
export const START_VIEW: View = { yaw: 35, pitch: 20 };

/** World → view: x right, y up, z towards the reader (the orthographic projection drops z). */
export function toView(v: ReadonlyVec3, view: View): Vec3 {
  const a = (view.yaw * Math.PI) / 180,
    b = (view.pitch * Math.PI) / 180;
  const x = Math.cos(a) * v[0] + Math.sin(a) * v[2],
    z1 = -Math.sin(a) * v[0] + Math.cos(a) * v[2];
  return [x, Math.cos(b) * v[1] - Math.sin(b) * z1, Math.sin(b) * v[1] + Math.cos(b) * z1];
}

/** View → world, the inverse of toView. */
export function fromView(p: ReadonlyVec3, view: View): Vec3 {
  const a = (view.yaw * Math.PI) / 180,
    b = (view.pitch * Math.PI) / 180;
  const y = Math.cos(b) * p[1] + Math.sin(b) * p[2],
    z1 = -Math.sin(b) * p[1] + Math.cos(b) * p[2];
  return [Math.cos(a) * p[0] - Math.sin(a) * z1, y, Math.sin(a) * p[0] + Math.cos(a) * z1];
}

/** The unit vector (view space) under the point (x, y) of the unit disk, on its front or back hemisphere. */
export function pointOnSphere(x: number, y: number, front: boolean): Vec3 {
  // Front is towards the reader; a point outside the disk goes to its rim.
  const r2 = x * x + y * y;
  if (!(r2 < 1)) {
    const r = Math.sqrt(r2);
    return r > 0 ? [x / r, y / r, 0] : [0, 0, front ? 1 : -1];
  }
  const z = Math.sqrt(1 - r2);
  return [x, y, front ? z : -z];
}

/** v rotated by `deg` degrees about the unit axis (Rodrigues), renormalised against rounding drift. */
export function rotate(v: ReadonlyVec3, axis: ReadonlyVec3, deg: number): Vec3 {
  const t = (deg * Math.PI) / 180,
    c = Math.cos(t),
    s = Math.sin(t);
  const k = vec3.dot(axis, v);
  const cr = vec3.cross([0, 0, 0], axis, v);
  const out: Vec3 = [
    v[0] * c + cr[0] * s + axis[0] * k * (1 - c),
    v[1] * c + cr[1] * s + axis[1] * k * (1 - c),
    v[2] * c + cr[2] * s + axis[2] * k * (1 - c),
  ];
  return vec3.normalize(out, out);
}

/** Degrees per arrow-key press. */
export const KEY_STEP = 5;
/** Degrees per arrow-key press with Shift held. */
export const FINE_STEP = 1;

/** An arrow key's rotation of a vector as seen on screen (the tip moves the way the arrow points), or null. */
export function arrowRotation(key: string, view: View, fine: boolean): { axis: Vec3; deg: number } | null {
  // Left/Right turn about the screen's vertical axis, Up/Down about its horizontal axis, so that the tip
  // moves the way the arrow points on the front side; other keys give null.
  const step = fine ? FINE_STEP : KEY_STEP;
  const up = fromView([0, 1, 0], view),
    right = fromView([1, 0, 0], view);
  if (key === 'ArrowLeft') return { axis: up, deg: -step };
  if (key === 'ArrowRight') return { axis: up, deg: step };
  if (key === 'ArrowUp') return { axis: right, deg: -step };
  if (key === 'ArrowDown') return { axis: right, deg: step };
  return null;
}

/** A number that is zero up to rounding (eq. 10's sum): exponential with a true minus sign; exactly 0 as "0". */
export function tiny(v: number): string {
  return v === 0 ? '0' : v.toExponential(1).replace(/-/g, '−');
}
