/**
 * fig=vectors: the paper's Figure 1, live. L, N, E, R and H of the coplanar case around the lit point, with
 * ρ = [R,E] and ν = [N,H] marked and their values, and eq. 5's f for that ρ (Table 1's f). The reader drags
 * N or L (or turns the selected one with the arrow keys); L's angle is the page's [L,E], N's is the figure's
 * own (φ of the paper's frame in the plane θ = 90°). SVG, redrawn on demand: no WebGL needed.
 */
import type { FigureView, MountFigure } from '../figures/contract.ts';
import { vec3 } from '../math/index.ts';
import { PARAMS } from '../state/params.ts';
import { fmt } from '../ui/format.ts';
import { onNextFrame } from '../ui/frame.ts';
import {
  arcMiddle,
  arcPath,
  coplanarVectors,
  describeCoplanar,
  toDiagram,
  type CoplanarVectors,
} from './figure1-geometry.ts';
import { BIG_STEP, bindVectorsPointer, STEP, type Handle } from './figure1-pointer.ts';
import './diagrams.css';

const NS = 'http://www.w3.org/2000/svg';
/** N's starting angle: 35° from E towards the light, so that ρ and ν are both visible. */
const START_PHI = 55;
/** The radii of the ρ and ν arcs (the vectors are 1 long). */
const RHO_RADIUS = 0.36,
  NU_RADIUS = 0.6;

let ids = 0;

/** An SVG element with attributes (and text). */
function el(name: string, attrs: Record<string, string | number>, text?: string): SVGElement {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

/** A vector from the lit point: its shaft, arrow head and letter; a round handle when it can be dragged. */
function arrow(name: string, v: readonly number[], handle: boolean, selected: boolean): SVGElement {
  const [x, y] = toDiagram(v as [number, number, number]);
  const g = el('g', { class: `vec vec-${name}${selected ? ' selected' : ''}`, 'data-vec': name });
  const head = 0.09,
    ux = x,
    uy = y,
    px = -uy,
    py = ux;
  const bx = x - head * ux,
    by = y - head * uy;
  g.append(el('line', { x1: 0, y1: 0, x2: bx, y2: by }));
  g.append(
    el('polygon', {
      points: [
        [x, y],
        [bx + 0.045 * px, by + 0.045 * py],
        [bx - 0.045 * px, by - 0.045 * py],
      ]
        .map((p) => p.map((c) => c.toFixed(4)).join(','))
        .join(' '),
    }),
  );
  if (handle) g.append(el('circle', { cx: x, cy: y, r: 0.075, class: 'handle' }));
  const [lx, ly] = [x * 1.17, y * 1.17 + 0.04];
  g.append(el('text', { x: lx.toFixed(4), y: ly.toFixed(4), class: 'vec-label' }, name));
  return g;
}

/** The drawing for one set of vectors, into `svg`. */
function draw(svg: SVGSVGElement, c: CoplanarVectors, selected: Handle): void {
  const g = el('g', {});
  // The surface: the tangent line through the lit point, shaded on the side away from N.
  const [tx, tz] = [c.N[2], -c.N[0]],
    [nx, nz] = [c.N[0], c.N[2]];
  const pts = (
    [
      [1.35, 0],
      [-1.35, 0],
      [-1.35, -0.22],
      [1.35, -0.22],
    ] as const
  ).map(([a, b]) => toDiagram([a * tx + b * nx, 0, a * tz + b * nz]));
  g.append(
    el('polygon', {
      points: pts.map((p) => p.map((v) => v.toFixed(4)).join(',')).join(' '),
      class: 'surface',
    }),
  );
  const [s0, s1] = pts as [[number, number], [number, number]];
  g.append(el('line', { x1: s0[0], y1: s0[1], x2: s1[0], y2: s1[1], class: 'surface-line' }));
  // The angles: ρ between R and E, ν between N and H; their values over the vectors, to be read.
  const labels: SVGElement[] = [];
  for (const [name, a, b, radius, value] of [
    ['rho', c.R, c.E, RHO_RADIUS, c.rhoDeg],
    ['nu', c.N, c.H, NU_RADIUS, c.nuDeg],
  ] as const) {
    g.append(el('path', { d: arcPath(a, b, radius), class: `angle angle-${name}` }));
    const [mx, my] = arcMiddle(a, b, radius + 0.14);
    const letter = name === 'rho' ? 'ρ' : 'ν';
    labels.push(
      el(
        'text',
        { x: mx.toFixed(4), y: (my + 0.03).toFixed(4), class: `angle-label angle-${name}` },
        `${letter} ${fmt(value, 1)}°`,
      ),
    );
  }
  for (const [name, v] of [
    ['E', c.E],
    ['H', c.H],
    ['R', c.R],
  ] as const)
    g.append(arrow(name, v, false, false));
  // The draggable ones last, so that their handles are on top; the selected one topmost.
  const order: Handle[] = selected === 'N' ? ['L', 'N'] : ['N', 'L'];
  for (const name of order) g.append(arrow(name, c[name], true, name === selected));
  g.append(el('circle', { cx: 0, cy: 0, r: 0.03, class: 'lit-point' }), ...labels);
  svg.replaceChildren(g);
}

/** The readout under the diagram: the angles, eq. 1's check and eq. 5's f. */
function readoutRows(c: CoplanarVectors): [string, string][] {
  return [
    ['ρ = [R,E]', `${fmt(c.rhoDeg, 2)}°`],
    ['ν = [N,H]', `${fmt(c.nuDeg, 2)}°`],
    ['2ν', `${fmt(2 * c.nuDeg, 2)}°${c.eq1 ? ' = ρ (eq. 1)' : ' ≠ ρ (N·H < 0)'}`],
    ['α = [L,N], β = [L,H]', `${fmt(c.alphaDeg, 1)}°, ${fmt(c.betaDeg, 1)}°`],
    ['f (eq. 5, Table 1)', c.f === null ? 'none: R.E is 0 for ρ ≥ 90°' : fmt(c.f, 3)],
    ['N·L', `${fmt(vec3.dot(c.N, c.L), 3)}${c.backLit ? ': the light is behind the surface' : ''}`],
  ];
}

/** Figure 1's elements: the diagram, the vector menu and the readout's value cells. */
function layout(root: HTMLElement) {
  const id = `figure1-${++ids}`;
  const figure = document.createElement('figure');
  figure.className = 'figure1';
  figure.innerHTML = `
    <div class="figure1-body">
      <svg class="figure1-svg" viewBox="-1.42 -1.38 2.84 2.76" tabindex="0" role="img"
        aria-describedby="${id}-help"></svg>
      <div class="figure1-side">
        <label class="figure1-pick">Move <select>
          <option value="N">N, the normal</option><option value="L">L, the light ([L,E])</option>
        </select></label>
        <table class="figure1-readout"><tbody></tbody></table>
        <p class="figure1-help" id="${id}-help">Drag the round handle of N or L around the lit point. With the
          keyboard: focus the diagram, press N or L to choose, ← and → turn it (${STEP}°, ${BIG_STEP}° with
          Shift), Home and End go to the ends of its range.</p>
      </div>
    </div>
    <figcaption>Figure 1. Vectors associated with the R.E and N.H lighting models in the coplanar case:
      R mirrors L about N, H is half way between L and E. While L, N and E share this plane, ρ = 2ν (eq. 1),
      and (R·E)^r = (N·H)^(fr) needs f = log cos ρ / log cos(ρ/2) (eq. 5, Table 1): 4 at the highlight’s
      centre, more away from it, without bound as ρ nears 90°.</figcaption>`;
  root.append(figure);
  const body = figure.querySelector('tbody') as HTMLTableSectionElement;
  const cells = readoutRows(coplanarVectors(90, START_PHI)).map(([label]) => {
    const tr = body.insertRow();
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = label;
    tr.append(th);
    return tr.insertCell();
  });
  return {
    figure,
    svg: figure.querySelector('svg') as SVGSVGElement,
    select: figure.querySelector('select') as HTMLSelectElement,
    cells,
  };
}

/** fig=vectors: Figure 1. */
export const mountVectors: MountFigure = (root, store): Promise<FigureView> => {
  const { figure, svg, select, cells } = layout(root);
  let phi = START_PHI,
    selected: Handle = 'N';
  const le = () => store.get().le;
  const render = () => {
    const c = coplanarVectors(le(), phi);
    draw(svg, c, selected);
    readoutRows(c).forEach(([, text], k) => void ((cells[k] as HTMLElement).textContent = text));
    svg.setAttribute('aria-label', `Figure 1: ${describeCoplanar(c)}`);
    figure.dataset.rho = String(c.rhoDeg);
    figure.dataset.nu = String(c.nuDeg);
    figure.dataset.phi = String(phi);
    select.value = selected;
  };
  const frame = onNextFrame(render);
  const { min, max, step } = PARAMS.le;
  const choose = (name: Handle) => {
    selected = name;
    frame.request();
  };
  bindVectorsPointer(svg, {
    selected: () => selected,
    select: choose,
    phi: () => phi,
    setPhi(v) {
      phi = Math.min(180, Math.max(0, v));
      frame.request();
    },
    le,
    setLe: (v) => store.set({ le: Math.min(max, Math.max(min, Math.round(v / step) * step)) }),
    vectors: () => coplanarVectors(le(), phi),
  });
  select.addEventListener('change', () => choose(select.value as Handle));
  render();
  return Promise.resolve({
    update(_s, changed) {
      if (changed.has('le')) frame.request();
    },
    dispose() {
      frame.cancel();
      figure.remove();
    },
  });
};
