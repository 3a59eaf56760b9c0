/**
 * Figure 4's geometry (section "Pixel Errors When N Is Not Coplanar"): the hemisphere of normals N_z ≥ 0 in
 * the paper's frame, its axes, E and L, a normal N(φ, θ) and the arcs of φ (in the xz-plane, from −x to N's
 * foot there) and θ (from +y to N), all as polylines in the frame, and the one fixed orthographic view both
 * drawings (three.js and SVG) project them with. Pure: no DOM, no three.js.
 */
import {
  acosDeg,
  anglesFromNormal,
  EYE,
  halfVectorInFrame,
  lightInFrame,
  normalFromAngles,
  rhoDeg,
  vec3,
  type ReadonlyVec3,
  type Vec3,
} from '../math/index.ts';
import { fmt } from '../ui/format.ts';

/** The view: screen right, screen up and the direction towards the viewer, in the paper's frame. */
export interface ViewBasis {
  right: Vec3;
  up: Vec3;
  toward: Vec3;
}

/** The view from azimuth `azDeg` about +y (from +z towards −x) and elevation `elDeg` above the xz-plane. */
export function viewBasis(azDeg: number, elDeg: number): ViewBasis {
  const a = (azDeg * Math.PI) / 180,
    e = (elDeg * Math.PI) / 180;
  const toward: Vec3 = [-Math.sin(a) * Math.cos(e), Math.sin(e), Math.cos(a) * Math.cos(e)];
  const right = vec3.normalize([0, 0, 0], vec3.cross([0, 0, 0], [0, 1, 0], toward));
  const up = vec3.cross([0, 0, 0], toward, right);
  return { right, up, toward };
}

/** Figure 4's view: y up, the eye's axis z towards the reader and to the right, −x (the light's side) left. */
export const VIEW = viewBasis(35, 28);

/** Half the width of the square the view shows, in units of the sphere's radius. */
export const VIEW_HALF = 1.4;

/** A point's screen position (x right, y up) and depth (towards the viewer) in the view. */
export function project(p: ReadonlyVec3, v: ViewBasis = VIEW): [number, number, number] {
  return [vec3.dot(p, v.right), vec3.dot(p, v.up), vec3.dot(p, v.toward)];
}

/** The normal under a screen point: the hemisphere N_z ≥ 0 seen there, else the nearest normal on its rim. */
export function normalAt(x: number, y: number, v: ViewBasis = VIEW): Vec3 {
  // The front of the sphere first, else its back; off the hemisphere, the nearest normal on its rim (N_z =
  // 0).
  const len = Math.hypot(x, y);
  const sx = len > 1 ? x / len : x,
    sy = len > 1 ? y / len : y;
  const depth = Math.sqrt(Math.max(0, 1 - sx * sx - sy * sy));
  const at = (d: number): Vec3 => [
    sx * v.right[0] + sy * v.up[0] + d * v.toward[0],
    sx * v.right[1] + sy * v.up[1] + d * v.toward[1],
    sx * v.right[2] + sy * v.up[2] + d * v.toward[2],
  ];
  const front = at(depth);
  if (front[2] >= 0) return front;
  const back = at(-depth);
  if (back[2] >= 0) return back;
  const rim: Vec3 = [front[0], front[1], 0];
  const r = vec3.length(rim);
  return r > 1e-9 ? vec3.scale(rim, rim, 1 / r) : [0, 1, 0];
}

/** φ and θ of the normal under a screen point, both in [0°, 180°]. */
export function anglesAt(x: number, y: number, v: ViewBasis = VIEW): { phiDeg: number; thetaDeg: number } {
  const a = anglesFromNormal(normalAt(x, y, v));
  return { phiDeg: Math.min(180, Math.max(0, a.phiDeg)), thetaDeg: a.thetaDeg };
}

/** N(φ, t) for t from `from` to `to` in `steps` steps, scaled by `radius`. */
function sweep(f: (t: number) => Vec3, from: number, to: number, steps: number, radius = 1): Vec3[] {
  return Array.from({ length: steps + 1 }, (_, k) => {
    const p = f(from + ((to - from) * k) / steps);
    return vec3.scale(p, p, radius);
  });
}

/** The hemisphere's grid: meridians φ = 30°, 60°, … 150° and parallels θ = 30°, 60°, … 150°, and its rim (z = 0). */
export function hemisphereGrid(): { lines: Vec3[][]; rim: Vec3[] } {
  const lines: Vec3[][] = [];
  for (let phi = 30; phi < 180; phi += 30)
    lines.push(sweep((t) => normalFromAngles([0, 0, 0], phi, t), 0, 180, 36));
  for (let theta = 30; theta < 180; theta += 30)
    lines.push(sweep((t) => normalFromAngles([0, 0, 0], t, theta), 0, 180, 36));
  const rim = sweep((t) => [Math.cos((t * Math.PI) / 180), Math.sin((t * Math.PI) / 180), 0], 0, 360, 72);
  return { lines, rim };
}

/** The radii of the φ and θ arcs. */
export const PHI_RADIUS = 0.38,
  THETA_RADIUS = 0.55;

/** Everything Figure 4 draws for one [L,E] and one normal, in the paper's frame. */
export interface Figure4Scene {
  leDeg: number;
  phiDeg: number;
  thetaDeg: number;
  L: Vec3;
  E: ReadonlyVec3;
  N: Vec3;
  /** N's foot in the xz-plane, [N_x, 0, N_z], where φ is measured. */
  foot: Vec3;
  /** φ's arc in the xz-plane from −x to the foot's direction; θ's from +y to N. */
  phiArc: Vec3[];
  thetaArc: Vec3[];
  /** Where the angles' values are written. */
  phiLabel: Vec3;
  thetaLabel: Vec3;
}

/** Figure 4's vectors and arcs: L = [−sin a, 0, cos a], E = [0,0,1], N(φ, θ) and the arcs of φ and θ. */
export function figure4Scene(leDeg: number, phiDeg: number, thetaDeg: number): Figure4Scene {
  const N = normalFromAngles([0, 0, 0], phiDeg, thetaDeg);
  const inPlane = (t: number) => normalFromAngles([0, 0, 0], t, 90);
  return {
    leDeg,
    phiDeg,
    thetaDeg,
    L: lightInFrame([0, 0, 0], leDeg),
    E: EYE,
    N,
    foot: [N[0], 0, N[2]],
    phiArc: sweep(inPlane, 0, phiDeg, Math.max(2, Math.ceil(phiDeg / 5)), PHI_RADIUS),
    thetaArc: sweep(
      (t) => normalFromAngles([0, 0, 0], phiDeg, t),
      0,
      thetaDeg,
      Math.max(2, Math.ceil(thetaDeg / 5)),
      THETA_RADIUS,
    ),
    phiLabel: vec3.scale([0, 0, 0], inPlane(phiDeg / 2), PHI_RADIUS + 0.17),
    thetaLabel: vec3.scale([0, 0, 0], normalFromAngles([0, 0, 0], phiDeg, thetaDeg / 2), THETA_RADIUS + 0.17),
  };
}

/** The hemisphere's outline on screen (for the SVG drawing's fill). */
export function hemisphereOutline(v: ViewBasis = VIEW, steps = 90): [number, number][] {
  // The sphere's silhouette where it bounds the hemisphere (N_z ≥ 0), closed by the nearer half of the rim's
  // ellipse.
  const out: [number, number][] = [];
  // The silhouette is the unit circle of the screen; its point at angle t is cos t·right + sin t·up.
  for (let k = 0; k <= steps; k++) {
    const t = (2 * Math.PI * k) / steps;
    const z = Math.cos(t) * v.right[2] + Math.sin(t) * v.up[2];
    if (z >= 0) out.push([Math.cos(t), Math.sin(t)]);
  }
  // Where it leaves the hemisphere the rim takes over: the half of the rim nearer the viewer.
  for (let k = 0; k <= steps * 2; k++) {
    const t = (2 * Math.PI * k) / (steps * 2);
    const p: Vec3 = [Math.cos(t), Math.sin(t), 0];
    const [x, y, d] = project(p, v);
    if (d >= 0) out.push([x, y]);
  }
  // Ordered by angle about the centre, the two pieces make one closed outline.
  return out.sort((a, b) => Math.atan2(a[1], a[0]) - Math.atan2(b[1], b[0]));
}

/** φ or θ after a key press: moved by `delta` and kept in [0°, 180°]. */
export function stepAngle(deg: number, delta: number): number {
  return Math.min(180, Math.max(0, Math.round((deg + delta) * 10) / 10));
}

/** ρ = [R,E] and ν = [N,H] at the scene's normal, from the math module (H is the frame's, defined at 180° too). */
export function sceneAngles(s: Figure4Scene): { rhoDeg: number; nuDeg: number } {
  const H = halfVectorInFrame([0, 0, 0], s.leDeg);
  return { rhoDeg: rhoDeg(s.L, s.N, s.E), nuDeg: acosDeg(vec3.dot(s.N, H)) };
}

/** A vector written with three decimals. */
function written(v: ReadonlyVec3): string {
  return `[${v.map((c) => fmt(c, 3)).join(', ')}]`;
}

/** Figure 4's text alternative: the frame, N's angles and components, and ρ and ν there. */
export function describeNormal(s: Figure4Scene): string {
  const { rhoDeg: rho, nuDeg: nu } = sceneAngles(s);
  return (
    `N at φ = ${fmt(s.phiDeg, 1)}° from −x and θ = ${fmt(s.thetaDeg, 1)}° from +y, N = ${written(s.N)}; ` +
    `E = ${written(s.E)}, L = ${written(s.L)} for [L,E] = ${fmt(s.leDeg, 1)}°; ` +
    `there ρ = ${fmt(rho, 2)}° and ν = ${fmt(nu, 2)}°.`
  );
}
