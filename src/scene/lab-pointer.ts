/**
 * The lab's pointer: a hovered sphere point (for the readout and the markers), and dragging on a sphere,
 * which moves the light so that the highlight (R = E) follows the pointer.
 */
import { acosDeg, DEG, vec3 } from '../math/index.ts';
import { PARAMS } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { viewportIn, type LabGrid } from './lab-arrange.ts';
import { eyeDistance } from './lighting.ts';
import { sphereHit, type SphereHit } from './sphere-hit.ts';

/** Rounds to a parameter's step, as its slider would. */
function stepped(name: 'le' | 'az', v: number): number {
  const { step, min, max } = PARAMS[name];
  return Math.min(max, Math.max(min, Math.round(v / step) * step));
}

/** The sphere point under a pointer event over the lab's canvas laid out as `grid`, with its viewport position. */
function pick(canvas: HTMLCanvasElement, grid: LabGrid | null, e: PointerEvent, eyeDist: number) {
  const rect = canvas.getBoundingClientRect();
  if (!grid || rect.width <= 0 || rect.height <= 0) return null;
  // CSS px of the grid (an embed may scale the whole figure).
  const px = ((e.clientX - rect.left) / rect.width) * grid.width,
    py = ((e.clientY - rect.top) / rect.height) * grid.height;
  for (const box of grid.spheres) {
    const p = viewportIn(box, px, py);
    const hit = Math.abs(p[0]) <= 1 && Math.abs(p[1]) <= 1 ? sphereHit(p[0], p[1], eyeDist) : null;
    if (hit) return { hit, p };
  }
  return null;
}

/** The light's [L,E] and azimuth that put the highlight's peak at `hit`: L = M, the eye reflected about N. */
function lightFor({ P: N, E }: SphereHit, az: number): { le: number; az: number } {
  const L = vec3.scaleAndAdd([0, 0, 0], vec3.scale([0, 0, 0], E, -1), N, 2 * vec3.dot(N, E));
  const le = stepped('le', acosDeg(L[2]));
  return { le, az: Math.hypot(L[0], L[1]) > 1e-9 ? stepped('az', Math.atan2(L[1], -L[0]) / DEG) : az };
}

/** What the lab does with the pointer: show a hovered point, or clear it when the pointer leaves. */
export interface LabPointer {
  hover(hit: SphereHit, p: [number, number]): void;
  leave(): void;
}

/** Binds hovering and dragging on `canvas`, laid out as `grid()`: drags move the store's light. */
export function bindLabPointer(
  canvas: HTMLCanvasElement,
  store: Store,
  grid: () => LabGrid | null,
  on: LabPointer,
): void {
  let dragging = false;
  const hover = (e: PointerEvent) => {
    const found = pick(canvas, grid(), e, eyeDistance(store.get()));
    if (!found) return on.leave();
    if (dragging) store.set(lightFor(found.hit, store.get().az));
    on.hover(found.hit, found.p);
  };
  canvas.addEventListener('pointermove', hover);
  canvas.addEventListener('pointerdown', (e) => {
    if (!pick(canvas, grid(), e, eyeDistance(store.get()))) return;
    dragging = true;
    canvas.setPointerCapture(e.pointerId);
    hover(e);
  });
  const stop = () => (dragging = false);
  canvas.addEventListener('pointerup', stop);
  canvas.addEventListener('pointercancel', stop);
  canvas.addEventListener('pointerleave', () => {
    if (!dragging) on.leave();
  });
}
