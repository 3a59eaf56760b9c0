/**
 * The lab's pointer: a hovered sphere point (for the readout and the markers), and dragging on a sphere,
 * which moves the light so that the highlight (R = E) follows the pointer.
 */
import { acosDeg, DEG, vec3 } from '../math/index.ts';
import { PARAMS } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { eyeDistance } from './lighting.ts';
import { sphereHit, type SphereHit } from './sphere-hit.ts';

/** Rounds to a parameter's step, as its slider would. */
function stepped(name: 'le' | 'az', v: number): number {
  const { step, min, max } = PARAMS[name];
  return Math.min(max, Math.max(min, Math.round(v / step) * step));
}

/** The sphere point under a pointer event over the three-sphere canvas, with its viewport position. */
function pick(canvas: HTMLCanvasElement, e: PointerEvent, eyeDist: number) {
  const rect = canvas.getBoundingClientRect();
  const w = rect.width / 3;
  if (w <= 0) return null;
  const px = e.clientX - rect.left,
    k = Math.min(2, Math.max(0, Math.floor(px / w)));
  const p: [number, number] = [((px - k * w) / w) * 2 - 1, 1 - ((e.clientY - rect.top) / rect.height) * 2];
  const hit = sphereHit(p[0], p[1], eyeDist);
  return hit ? { hit, p } : null;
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

/** Binds hovering and dragging on `canvas`: drags move the store's light. */
export function bindLabPointer(canvas: HTMLCanvasElement, store: Store, on: LabPointer): void {
  let dragging = false;
  const hover = (e: PointerEvent) => {
    const found = pick(canvas, e, eyeDistance(store.get()));
    if (!found) return on.leave();
    if (dragging) store.set(lightFor(found.hit, store.get().az));
    on.hover(found.hit, found.p);
  };
  canvas.addEventListener('pointermove', hover);
  canvas.addEventListener('pointerdown', (e) => {
    if (!pick(canvas, e, eyeDistance(store.get()))) return;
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
