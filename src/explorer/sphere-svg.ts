/**
 * The identity explorer's drawing: an orthographic unit sphere in SVG with its three great
 * circles of the axes, the arcs between L, E and N, and each vector as a line from the centre to a
 * draggable, lettered handle. Parts behind the sphere are dashed and faint; nearer vectors are drawn over farther.
 * Redrawn whole on each change (a few dozen elements).
 */
import type { ReadonlyVec3, Vec3 } from '../math/index.ts';
import { toView, VECTOR_NAMES, type VectorName, type Vectors, type View } from './identity-math.ts';

const NS = 'http://www.w3.org/2000/svg';

/** An SVG element with attributes. */
function el(name: string, attrs: Record<string, string | number>): SVGElement {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  return e;
}

/** Screen coordinates of a view-space point (SVG's y points down). */
function screen(p: ReadonlyVec3): [number, number] {
  return [p[0], -p[1]];
}

/** Paths of a polyline of view-space points, split into the parts in front of and behind the sphere. */
function splitPath(points: Vec3[]): { front: string; back: string } {
  let front = '',
    back = '';
  let prev: 'f' | 'b' | null = null;
  for (let k = 0; k < points.length - 1; k++) {
    const a = points[k] as Vec3,
      b = points[k + 1] as Vec3;
    const side = a[2] + b[2] >= 0 ? 'f' : 'b';
    const [ax, ay] = screen(a),
      [bx, by] = screen(b);
    const seg = `${prev === side ? '' : `M${ax.toFixed(4)} ${ay.toFixed(4)}`}L${bx.toFixed(4)} ${by.toFixed(4)}`;
    if (side === 'f') front += seg;
    else back += seg;
    prev = side;
  }
  return { front, back };
}

/** The great circle in the plane spanned by world unit vectors u and v, in view space. */
function circle(u: ReadonlyVec3, v: ReadonlyVec3, view: View): Vec3[] {
  return Array.from({ length: 97 }, (_, k) => {
    const t = (2 * Math.PI * k) / 96;
    const c = Math.cos(t),
      s = Math.sin(t);
    return toView([c * u[0] + s * v[0], c * u[1] + s * v[1], c * u[2] + s * v[2]], view);
  });
}

/** The shorter great-circle arc from a to b (unit vectors), in view space; none when they are opposite. */
function arc(a: ReadonlyVec3, b: ReadonlyVec3, view: View): Vec3[] {
  const d = Math.min(1, Math.max(-1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]));
  const w = Math.acos(d);
  if (w < 1e-6 || Math.PI - w < 1e-6) return [];
  return Array.from({ length: 33 }, (_, k) => {
    const t = (w * k) / 32,
      s = Math.sin(w);
    const p = Math.sin(w - t) / s,
      q = Math.sin(t) / s;
    return toView([p * a[0] + q * b[0], p * a[1] + q * b[1], p * a[2] + q * b[2]], view);
  });
}

/** Appends a split polyline as two paths of class `cls` (the back one also `back`). */
function addSplit(g: SVGElement, points: Vec3[], cls: string): void {
  const { front, back } = splitPath(points);
  if (back) g.append(el('path', { d: back, class: `${cls} back` }));
  if (front) g.append(el('path', { d: front, class: cls }));
}

const AXES: [string, Vec3][] = [
  ['x', [1, 0, 0]],
  ['y', [0, 1, 0]],
  ['z', [0, 0, 1]],
];

/** Redraws the sphere into `svg` for the vectors, the view and the selected vector. */
export function drawSphere(svg: SVGSVGElement, vectors: Vectors, view: View, selected: VectorName): void {
  const g = el('g', {});
  g.append(el('circle', { cx: 0, cy: 0, r: 1, class: 'sphere' }));
  const [x, y, z] = AXES.map(([, a]) => a) as [Vec3, Vec3, Vec3];
  for (const [u, v] of [
    [x, y],
    [y, z],
    [z, x],
  ] as const)
    addSplit(g, circle(u, v, view), 'great');
  for (const [name, a] of AXES) {
    const p = toView(a, view);
    const [sx, sy] = screen(p);
    g.append(el('line', { x1: 0, y1: 0, x2: sx, y2: sy, class: `axis${p[2] < 0 ? ' back' : ''}` }));
    // Beyond the tip by more than a handle's radius, so that a vector along an axis leaves its label clear.
    const len = Math.hypot(sx, sy),
      k = len > 0.05 ? 1 + 0.17 / len : 1;
    const label = el('text', { x: sx * k, y: sy * k + 0.035, class: 'axis-label' });
    label.textContent = name;
    g.append(label);
  }
  const { L, E, N } = vectors;
  for (const [a, b] of [
    [L, E],
    [E, N],
    [N, L],
  ] as const)
    addSplit(g, arc(a, b, view), 'arc');
  const order = [...VECTOR_NAMES].sort((a, b) => toView(vectors[a], view)[2] - toView(vectors[b], view)[2]);
  for (const name of order) g.append(vectorGroup(name, vectors[name], view, name === selected));
  svg.replaceChildren(g);
}

/** One vector: the line from the centre and the handle at its tip, lettered. */
function vectorGroup(name: VectorName, v: ReadonlyVec3, view: View, selected: boolean): SVGElement {
  const p = toView(v, view);
  const [sx, sy] = screen(p);
  const cls = `vec vec-${name}${p[2] < 0 ? ' back' : ''}${selected ? ' selected' : ''}`;
  const g = el('g', { class: cls, 'data-vec': name });
  g.append(el('line', { x1: 0, y1: 0, x2: sx, y2: sy }));
  g.append(el('circle', { cx: sx, cy: sy, r: 0.1, class: 'handle' }));
  const label = el('text', { x: sx, y: sy + 0.045, class: 'vec-label' });
  label.textContent = name;
  g.append(label);
  return g;
}
