/**
 * Figure 4's SVG layer, over the three.js canvas: the arcs of φ and θ with their values, N's foot in the
 * xz-plane, the letters of the axes and vectors, and N's handle (the drag and focus target). Without WebGL 2
 * it draws the rest too: the hemisphere's outline and grid, the axes, E, L and N, projected with the same
 * view (figure4-geometry.ts).
 */
import type { ReadonlyVec3 } from '../math/index.ts';
import { fmt } from '../ui/format.ts';
import { hemisphereGrid, hemisphereOutline, project, type Figure4Scene } from './figure4-geometry.ts';

const NS = 'http://www.w3.org/2000/svg';

/** An SVG element with attributes (and text). */
function el(name: string, attrs: Record<string, string | number>, text?: string): SVGElement {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

/** The SVG point of a frame point (SVG's y points down). */
function at(p: ReadonlyVec3): [number, number] {
  const [x, y] = project(p);
  return [x, -y];
}

/** A polyline of frame points as path data. */
function pathOf(points: readonly ReadonlyVec3[]): string {
  return points
    .map((p, k) => {
      const [x, y] = at(p);
      return `${k === 0 ? 'M' : 'L'}${x.toFixed(4)} ${y.toFixed(4)}`;
    })
    .join('');
}

/** A text label at a frame point. */
function label(p: ReadonlyVec3, text: string, cls: string): SVGElement {
  const [x, y] = at(p);
  return el('text', { x: x.toFixed(4), y: (y + 0.035).toFixed(4), class: cls }, text);
}

/** The axes from the centre: x both ways (φ is measured from −x), y both ways, z towards the eye. */
export const AXES: { from: ReadonlyVec3; to: ReadonlyVec3 }[] = [
  { from: [-1.25, 0, 0], to: [1.25, 0, 0] },
  { from: [0, -1.25, 0], to: [0, 1.25, 0] },
  { from: [0, 0, 0], to: [0, 0, 1.3] },
];

/** The grid and outline, computed once. */
const GRID = hemisphereGrid();
const OUTLINE = hemisphereOutline();

/** The hemisphere, axes and vectors (the fallback's drawing of what three.js draws otherwise). */
function lines(g: SVGElement, s: Figure4Scene): void {
  g.append(
    el('polygon', {
      points: OUTLINE.map(([x, y]) => `${x.toFixed(4)},${(-y).toFixed(4)}`).join(' '),
      class: 'hemisphere',
    }),
  );
  for (const line of GRID.lines) g.append(el('path', { d: pathOf(line), class: 'grid' }));
  g.append(el('path', { d: pathOf(GRID.rim), class: 'rim' }));
  for (const a of AXES) g.append(el('path', { d: pathOf([a.from, a.to]), class: 'axis' }));
  for (const [name, v] of [
    ['E', s.E],
    ['L', s.L],
    ['N', s.N],
  ] as const)
    g.append(el('path', { d: pathOf([[0, 0, 0], v]), class: `vec vec-${name}` }));
}

/** Redraws the layer for `s`: the lines too when `full` (no WebGL 2); the labels and N's handle always. */
export function drawFigure4Svg(svg: SVGSVGElement, s: Figure4Scene, full: boolean): void {
  const g = el('g', {});
  if (full) lines(g, s);
  g.append(el('path', { d: pathOf([[0, 0, 0], s.foot, s.N]), class: 'foot' }));
  g.append(el('path', { d: pathOf(s.phiArc), class: 'angle angle-phi' }));
  g.append(el('path', { d: pathOf(s.thetaArc), class: 'angle angle-theta' }));
  for (const [p, text] of [
    [[-1.36, 0, 0], '−x'],
    [[1.36, 0, 0], 'x'],
    [[0, 1.36, 0], 'y'],
    [[0, 0, 1.42], 'z'],
  ] as const)
    g.append(label(p, text, 'axis-label'));
  g.append(label([s.E[0] * 1.12 + 0.06, s.E[1] * 1.12, s.E[2] * 1.12], 'E', 'vec-label vec-E'));
  g.append(label([s.L[0] * 1.14, s.L[1] * 1.14 + 0.04, s.L[2] * 1.14], 'L', 'vec-label vec-L'));
  g.append(label(s.phiLabel, `φ ${fmt(s.phiDeg, 1)}°`, 'angle-label angle-phi'));
  g.append(label(s.thetaLabel, `θ ${fmt(s.thetaDeg, 1)}°`, 'angle-label angle-theta'));
  const [nx, ny] = at(s.N);
  const handle = el('g', { class: 'vec vec-N handle-group', 'data-vec': 'N' });
  handle.append(el('circle', { cx: nx.toFixed(4), cy: ny.toFixed(4), r: 0.075, class: 'handle' }));
  handle.append(label([s.N[0] * 1.16, s.N[1] * 1.16, s.N[2] * 1.16], 'N', 'vec-label vec-N'));
  g.append(handle);
  svg.replaceChildren(g);
}
