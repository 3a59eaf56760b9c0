/**
 * A figure's place until it is drawn: the placeholder the build writes into the article (its title and what
 * it is computing, at about its drawn size, busy for assistive technology; figures/places.ts), removed once
 * the figure is drawn; and, on a redraw that takes longer than REDRAW_MARK_MS, a quiet mark on the figure
 * until the redraw is done.
 */
import { figureRow, type FigureName } from '../figures/registry.ts';

/** How long a redraw may take before its figure shows that it is busy. */
export const REDRAW_MARK_MS = 150;

/** Holds `el`'s place until its figure is drawn; returns the remover of its placeholder and busy mark. */
export function holdPlace(el: HTMLElement): () => void {
  // The placeholder (the figure's title and a role="status" line saying what is being computed, over its
  // reserved room, with aria-busy="true") is in the article's HTML, written by the build
  // (vite-plugins/figure-places.ts from figures/places.ts). It goes when the figure is drawn or a message
  // takes its place.
  const box = el.querySelector(':scope > .figure-placeholder');
  return () => {
    box?.remove();
    el.removeAttribute('aria-busy');
  };
}

/** One frame drawn after `done` resolves: the figure's new picture has reached the screen. */
const painted = (done: Promise<void>) =>
  done.then(() => new Promise<void>((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0))));

/** The busy mark of a figure's redraws that take longer than REDRAW_MARK_MS. */
export function redrawMark(el: HTMLElement, name: FigureName): (done: Promise<void>) => void {
  // `track(done)` after each update marks `el` busy (aria-busy, the `redrawing` class that dims its
  // caption's numbers, a role="status" line) if `done` has not settled and been painted within
  // REDRAW_MARK_MS, and clears the mark once the newest tracked redraw is painted.
  const text = `${figureRow(name).busy.replace(/^(drawing|computing)/, 're$1')}…`;
  let latest = 0,
    timer: ReturnType<typeof setTimeout> | undefined,
    mark: HTMLElement | null = null;
  const show = () => {
    el.setAttribute('aria-busy', 'true');
    el.classList.add('redrawing');
    mark ??= document.createElement('p');
    mark.className = 'figure-busy';
    mark.setAttribute('role', 'status');
    mark.textContent = text;
    if (!mark.isConnected) el.prepend(mark);
  };
  const clear = () => {
    el.removeAttribute('aria-busy');
    el.classList.remove('redrawing');
    mark?.remove();
  };
  return (done) => {
    const id = ++latest;
    clearTimeout(timer);
    timer = setTimeout(() => id === latest && show(), REDRAW_MARK_MS);
    void painted(done.catch(() => undefined)).then(() => {
      if (id !== latest) return;
      clearTimeout(timer);
      clear();
    });
  };
}
