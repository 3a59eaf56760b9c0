/**
 * The normal under the pointer, shared by the linked views: hovering a sphere publishes its (φ, θ) in
 * the paper's frame, hovering the error surface publishes its sample, a Table 3 cell its extreme's location,
 * and Figure 4 the normal dragged there; each view marks the others'.
 * Transient, so it is not part of the URL state.
 */

/** A hovered normal in the paper's frame, and which view it came from. */
export interface HoverNormal {
  phiDeg: number;
  thetaDeg: number;
  source: 'sphere' | 'surface' | 'table' | 'figure4';
  /** The [L,E] the normal was found for, when it need not be the page's (a Table 3 column's). */
  leDeg?: number;
}

type HoverListener = (h: HoverNormal | null) => void;

const listeners = new Set<HoverListener>();
let current: HoverNormal | null = null;

/** The normal under the pointer now, or null. */
export function getHover(): HoverNormal | null {
  return current;
}

/** Publishes the hovered normal (null when the pointer leaves). */
export function setHover(h: HoverNormal | null): void {
  current = h;
  for (const l of listeners) l(h);
}

/** Calls `listener` on every change; returns the unsubscribe function. */
export function onHover(listener: HoverListener): () => void {
  listeners.add(listener);
  return () => listeners.delete(listener);
}
