/**
 * Figure 4's pointer and keyboard: dragging over the hemisphere moves N to the point under the pointer,
 * ← and → change φ, ↑ and ↓ change θ.
 */
import { anglesAt, stepAngle } from './figure4-geometry.ts';

/** The arrow keys' step, and with Shift. */
export const STEP = 1,
  BIG_STEP = 10;

/** N's angles in the paper's frame, in degrees. */
export interface NormalAngles {
  phiDeg: number;
  thetaDeg: number;
}

/** What the pointer and keys read and change: N's angles. */
export interface NormalControl {
  angles(): NormalAngles;
  moveTo(a: NormalAngles): void;
}

/** The pointer in the view's coordinates (y up). */
function pointer(svg: SVGSVGElement, e: PointerEvent): [number, number] {
  const m = svg.getScreenCTM();
  if (!m) return [0, 0];
  const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
  return [p.x, -p.y];
}

/** Binds dragging N and the arrow keys on `svg`. */
export function bindNormalPointer(svg: SVGSVGElement, on: NormalControl): void {
  let dragging = false;
  svg.addEventListener('pointerdown', (e) => {
    dragging = true;
    svg.setPointerCapture(e.pointerId);
    svg.focus({ preventScroll: true });
    e.preventDefault();
    on.moveTo(anglesAt(...pointer(svg, e)));
  });
  svg.addEventListener('pointermove', (e) => {
    if (dragging) on.moveTo(anglesAt(...pointer(svg, e)));
  });
  const end = () => void (dragging = false);
  svg.addEventListener('pointerup', end);
  svg.addEventListener('pointercancel', end);
  svg.addEventListener('keydown', (e) => {
    const by = e.shiftKey ? BIG_STEP : STEP;
    const { phiDeg, thetaDeg } = on.angles();
    if (e.key === 'ArrowLeft') on.moveTo({ phiDeg: stepAngle(phiDeg, -by), thetaDeg });
    else if (e.key === 'ArrowRight') on.moveTo({ phiDeg: stepAngle(phiDeg, by), thetaDeg });
    else if (e.key === 'ArrowUp') on.moveTo({ phiDeg, thetaDeg: stepAngle(thetaDeg, -by) });
    else if (e.key === 'ArrowDown') on.moveTo({ phiDeg, thetaDeg: stepAngle(thetaDeg, by) });
    else return;
    e.preventDefault();
  });
}
