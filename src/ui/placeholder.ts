/**
 * What a figure's place shows while it is not drawn: its title and what it is computing, at about its
 * drawn size (figures/places.ts), busy for assistive technology; and, on a redraw that takes
 * longer than REDRAW_MARK_MS, a quiet mark on the figure until the redraw is done.
 */
import { placeholderMarkup } from '../figures/places.ts';
import { figureRow, type FigureName } from '../figures/registry.ts';

/** How long a redraw may take before its figure shows that it is busy. */
export const REDRAW_MARK_MS = 150;

/** Writes figure `name`'s placeholder (figures/places.ts) into `el`; returns its box. */
function writePlaceholder(el: HTMLElement, name: FigureName): HTMLElement {
  const markup = placeholderMarkup(name);
  for (const [key, value] of Object.entries(markup.attributes)) el.setAttribute(key, value);
  for (const [key, value] of Object.entries(markup.style)) el.style.setProperty(key, value);
  const box = document.createElement('div');
  box.className = 'figure-placeholder';
  const title = document.createElement('p');
  title.className = 'figure-placeholder-title';
  title.textContent = markup.title;
  const status = document.createElement('p');
  status.className = 'figure-placeholder-status';
  status.setAttribute('role', 'status');
  status.textContent = markup.status;
  box.append(title, status);
  el.prepend(box);
  return box;
}

/** Holds `el`'s place for figure `name` until drawn (the build's placeholder, else a new one); returns its remover. */
export function holdPlace(el: HTMLElement, name: FigureName): () => void {
  // The placeholder is the figure's title and a role="status" line saying what is being computed, over its
  // reserved room, with aria-busy="true"; the build writes it into the article's HTML (vite-plugins/
  // article-html.ts). It is removed when the figure is drawn or a message takes its place.
  const box = el.querySelector<HTMLElement>(':scope > .figure-placeholder') ?? writePlaceholder(el, name);
  return () => {
    box.remove();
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
