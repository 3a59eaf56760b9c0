/** Messages and readiness on a figure's element: what pages show and what tests wait for. */

/** Marks a figure element ready: the attribute and the event that pages and tests wait for. */
export function markReady(el: HTMLElement): void {
  el.dataset.ready = 'true';
  el.dispatchEvent(new CustomEvent('ready', { bubbles: true }));
}

/** A visible message inside `el`. */
export function showMessage(el: HTMLElement, text: string, className = 'figure-message'): HTMLElement {
  const p = document.createElement('p');
  p.className = className;
  p.textContent = text;
  el.append(p);
  return p;
}
