/**
 * Figure 1's pointer and keyboard: dragging N or L around the lit point (the nearer tip when the press is
 * elsewhere), N or L to choose one, the arrow keys to turn it, Home and End for the ends of its range.
 */
import { PARAMS } from '../state/params.ts';
import { leFromPoint, phiFromPoint, toDiagram, type CoplanarVectors } from './figure1-geometry.ts';

/** The vector the reader moves. */
export type Handle = 'N' | 'L';
/** The arrow keys' turn, and with Shift. */
export const STEP = 1,
  BIG_STEP = 10;

/** What the pointer and keys read and change: the selected vector, N's φ and the page's [L,E]. */
export interface VectorsControl {
  selected(): Handle;
  select(name: Handle): void;
  phi(): number;
  setPhi(v: number): void;
  le(): number;
  setLe(v: number): void;
  /** The vectors for the current φ and [L,E]. */
  vectors(): CoplanarVectors;
}

/** The pointer in the diagram's coordinates. */
function pointer(svg: SVGSVGElement, e: PointerEvent): [number, number] {
  const m = svg.getScreenCTM();
  if (!m) return [0, 0];
  const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
  return [p.x, p.y];
}

/** The vector a press picks: the one whose handle it is on, else the nearer of the two tips. */
function pressed(svg: SVGSVGElement, e: PointerEvent, c: CoplanarVectors): Handle {
  const name = (e.target as Element).closest('[data-vec]')?.getAttribute('data-vec');
  if (name === 'N' || name === 'L') return name;
  const [x, y] = pointer(svg, e);
  const d = (v: readonly number[]) => {
    const [vx, vy] = toDiagram(v as [number, number, number]);
    return Math.hypot(vx - x, vy - y);
  };
  return d(c.L) < d(c.N) ? 'L' : 'N';
}

/** Binds dragging on `svg`: the selected vector follows the pointer. */
function bindDrag(svg: SVGSVGElement, on: VectorsControl): void {
  const moveTo = (e: PointerEvent) => {
    const [x, y] = pointer(svg, e);
    if (on.selected() === 'N') {
      const v = phiFromPoint(x, y);
      if (v !== null) on.setPhi(v);
    } else {
      const v = leFromPoint(x, y);
      if (v !== null) on.setLe(v);
    }
  };
  let dragging = false;
  svg.addEventListener('pointerdown', (e) => {
    on.select(pressed(svg, e, on.vectors()));
    dragging = true;
    svg.setPointerCapture(e.pointerId);
    svg.focus({ preventScroll: true });
    e.preventDefault();
    moveTo(e);
  });
  svg.addEventListener('pointermove', (e) => {
    if (dragging) moveTo(e);
  });
  const end = () => void (dragging = false);
  svg.addEventListener('pointerup', end);
  svg.addEventListener('pointercancel', end);
}

/** Binds the keys on `svg`: N or L chooses, ← and → turn, Home and End go to the ends of the range. */
function bindKeys(svg: SVGSVGElement, on: VectorsControl): void {
  const { min, max } = PARAMS.le;
  svg.addEventListener('keydown', (e) => {
    const key = e.key.toUpperCase();
    const by = e.shiftKey ? BIG_STEP : STEP;
    const n = on.selected() === 'N';
    if (key === 'N' || key === 'L') on.select(key);
    else if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
      // Anticlockwise (←) lowers N's φ and raises [L,E]: both are measured from a direction on the left.
      const turn = e.key === 'ArrowRight' ? by : -by;
      if (n) on.setPhi(on.phi() + turn);
      else on.setLe(on.le() - turn);
    } else if (e.key === 'Home' || e.key === 'End') {
      const atEnd = e.key === 'End';
      if (n) on.setPhi(atEnd ? 180 : 0);
      else on.setLe(atEnd ? max : min);
    } else return;
    e.preventDefault();
  });
}

/** Binds Figure 1's dragging and keys on `svg`. */
export function bindVectorsPointer(svg: SVGSVGElement, on: VectorsControl): void {
  bindDrag(svg, on);
  bindKeys(svg, on);
}
