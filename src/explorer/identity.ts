/** fig=identity: the identity explorer (eqs. 10 and 11), its rendering, pointer and keys. */
import type { FigureView, MountFigure } from '../figures/contract.ts';
import { onNextFrame } from '../ui/frame.ts';
import { fmt } from '../ui/format.ts';
import {
  arrowRotation,
  fromView,
  FINE_STEP,
  identityTerms,
  KEY_STEP,
  pointOnSphere,
  rotate,
  START_VIEW,
  startVectors,
  tiny,
  toView,
  VECTOR_NAMES,
  type IdentityTerms,
  type VectorName,
  type View,
} from './identity-math.ts';
import { drawSphere } from './sphere-svg.ts';
import './explorer.css';

/** The rows of the readout: each term of eq. 10, their sum, and eq. 11's sides. */
const ROWS: [keyof IdentityTerms | 'diff', string][] = [
  ['le2', '(L·E)²'],
  ['en2', '(E·N)²'],
  ['nl2', '(N·L)²'],
  ['product', '−2(L·E)(E·N)(N·L)'],
  ['minusOne', '−1'],
  ['triple2', '(L×E·N)²'],
  ['sum', 'sum (eq. 10)'],
  ['gram', 'det(MᵀM)'],
  ['detSquared', 'det(M)²'],
  ['diff', 'det(MᵀM) − det(M)²'],
];

/** The DOM of the explorer: the sphere, its controls, and the readout table. */
function build(root: HTMLElement) {
  const figure = document.createElement('figure');
  figure.className = 'identity-explorer';
  figure.innerHTML = `
    <div class="identity-body">
      <div class="identity-view">
        <svg class="identity-sphere" viewBox="-1.22 -1.22 2.44 2.44" tabindex="0" role="group"
          aria-label="Sphere with the vectors L, E and N. Arrow keys rotate the selected vector; L, E or N selects one."></svg>
        <div class="identity-controls">
          <label>Vector <select class="identity-select">
            <option value="L">L</option><option value="E">E</option><option value="N">N</option>
          </select></label>
          <button type="button" class="identity-reset">Reset</button>
        </div>
        <p class="identity-help">Drag a handle to move its vector, or drag elsewhere to turn the sphere. With the
          keyboard: focus the sphere, choose a vector (or press L, E, N) and turn it with the arrow keys
          (${KEY_STEP}° a press, ${FINE_STEP}° with Shift).</p>
      </div>
      <div class="identity-terms">
        <table>
          <caption>Eq. 10 term by term, and eq. 11 for M = [L|E|N]</caption>
          <tbody></tbody>
        </table>
      </div>
    </div>
    <figcaption>Eq. 10, (L·E)² + (E·N)² + (N·L)² − 2(L·E)(E·N)(N·L) − 1 + (L×E·N)² = 0, holds for any three
      unit vectors: MᵀM is the matrix of their dot products, whose determinant is
      1 + 2(L·E)(E·N)(N·L) − (L·E)² − (E·N)² − (N·L)², and det M = L×E·N, so eq. 11, det(MᵀM) = det(M)², is
      eq. 10 (Paeth’s proof). The sum stays at zero up to floating-point rounding wherever the vectors go.</figcaption>`;
  root.append(figure);
  const q = <T extends Element>(sel: string) => figure.querySelector(sel) as T;
  const body = q<HTMLTableSectionElement>('tbody');
  const vecCells = VECTOR_NAMES.map((name) => {
    const tr = body.insertRow();
    tr.className = `vec-row vec-${name}`;
    tr.insertCell().textContent = name;
    const td = tr.insertCell();
    td.dataset.vec = name;
    return td;
  });
  const cells = ROWS.map(([key, label]) => {
    const tr = body.insertRow();
    tr.className = `term-row term-${key}`;
    tr.insertCell().textContent = label;
    const td = tr.insertCell();
    td.dataset.term = key;
    return td;
  });
  return {
    figure,
    svg: q<SVGSVGElement>('svg'),
    select: q<HTMLSelectElement>('select'),
    reset: q<HTMLButtonElement>('.identity-reset'),
    vecCells,
    cells,
  };
}

/** The explorer's elements. */
type Ui = ReturnType<typeof build>;

/** What the explorer shows: the three vectors, the sphere's orientation and the vector the keys move. */
interface Explorer {
  vectors: ReturnType<typeof startVectors>;
  view: View;
  selected: VectorName;
}

/** Draws the sphere and fills the vectors' and the terms' cells for `x`. */
function render(ui: Ui, x: Explorer): void {
  drawSphere(ui.svg, x.vectors, x.view, x.selected);
  const t = identityTerms(x.vectors.L, x.vectors.E, x.vectors.N);
  VECTOR_NAMES.forEach((name, k) => {
    (ui.vecCells[k] as HTMLElement).textContent = `[${x.vectors[name].map((c) => fmt(c, 3)).join(', ')}]`;
  });
  ROWS.forEach(([key], k) => {
    const v = key === 'diff' ? t.gram - t.detSquared : t[key];
    const td = ui.cells[k] as HTMLElement;
    td.dataset.value = String(v);
    td.textContent = key === 'sum' || key === 'diff' ? tiny(v) : fmt(v, 6);
  });
  ui.select.value = x.selected;
}

/** Dragging: a vector's tip moves it over the sphere; anywhere else turns the sphere. */
function bindPointer(ui: Ui, x: Explorer, changed: () => void): void {
  /** The pointer's position in the sphere's view space (the SVG's coordinates with y up). */
  const pointer = (e: PointerEvent): [number, number] => {
    const m = ui.svg.getScreenCTM();
    if (!m) return [0, 0];
    const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
    return [p.x, -p.y];
  };
  let drag: { kind: 'vector'; front: boolean } | { kind: 'view'; x: number; y: number } | null = null;
  ui.svg.addEventListener('pointerdown', (e) => {
    const name = (e.target as Element).closest('[data-vec]')?.getAttribute('data-vec') as VectorName | null;
    if (name) {
      x.selected = name;
      drag = { kind: 'vector', front: toView(x.vectors[name], x.view)[2] >= 0 };
    } else {
      const [px, py] = pointer(e);
      drag = { kind: 'view', x: px, y: py };
    }
    ui.svg.setPointerCapture(e.pointerId);
    ui.svg.focus({ preventScroll: true });
    e.preventDefault();
    changed();
  });
  ui.svg.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const [px, py] = pointer(e);
    if (drag.kind === 'vector') x.vectors[x.selected] = fromView(pointOnSphere(px, py, drag.front), x.view);
    else {
      x.view = {
        yaw: x.view.yaw + (px - drag.x) * 90,
        pitch: Math.max(-89, Math.min(89, x.view.pitch - (py - drag.y) * 90)),
      };
      drag = { kind: 'view', x: px, y: py };
    }
    changed();
  });
  const end = () => void (drag = null);
  ui.svg.addEventListener('pointerup', end);
  ui.svg.addEventListener('pointercancel', end);
}

/** The keys (L, E, N pick a vector; arrows turn it), the vector menu and the reset button. */
function bindKeys(ui: Ui, x: Explorer, changed: () => void): void {
  ui.svg.addEventListener('keydown', (e) => {
    const key = e.key.toUpperCase();
    if (key === 'L' || key === 'E' || key === 'N') x.selected = key;
    else {
      const rot = arrowRotation(e.key, x.view, e.shiftKey);
      if (!rot) return;
      x.vectors[x.selected] = rotate(x.vectors[x.selected], rot.axis, rot.deg);
    }
    e.preventDefault();
    changed();
  });
  ui.select.addEventListener('change', () => {
    x.selected = ui.select.value as VectorName;
    changed();
  });
  ui.reset.addEventListener('click', () => {
    x.vectors = startVectors();
    x.view = { ...START_VIEW };
    changed();
  });
}

/** fig=identity: the identity explorer. */
export const mountIdentity: MountFigure = (root): Promise<FigureView> => {
  const ui = build(root);
  const x: Explorer = { vectors: startVectors(), view: { ...START_VIEW }, selected: 'N' };
  const frame = onNextFrame(() => render(ui, x));
  bindPointer(ui, x, frame.request);
  bindKeys(ui, x, frame.request);
  render(ui, x);
  return Promise.resolve({
    update() {},
    dispose() {
      frame.cancel();
      ui.figure.remove();
    },
  });
};
