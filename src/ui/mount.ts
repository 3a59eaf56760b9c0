/**
 * Mounts figures into a page: each element with data-figure="NAME" gets that figure, loaded when it
 * first scrolls near the viewport, then kept in step with the store. The element gets data-ready="true"
 * and a `ready` event once drawn, or a clear message in its place if it cannot be drawn.
 */
import { FIGURE_LOADERS } from '../embed/figures.ts';
import type { FigureView } from '../embed/figure.ts';
import { describeFigure } from './describe.ts';
import { errorMessage } from './format.ts';
import { FIGURES, type FigureName, type ParamName } from '../state/params.ts';
import type { Store } from '../state/store.ts';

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

/** Gives `el` the figure role and a text alternative (aria-label) that follows the state. */
function describe(el: HTMLElement, name: FigureName, store: Store): void {
  el.setAttribute('role', 'figure');
  const show = () => el.setAttribute('aria-label', describeFigure(name, store.get()));
  show();
  store.subscribe(show);
}

/** Draws figure `name` into `el` and subscribes it to the store; resolves with the view, or null. */
export async function mountFigure(
  el: HTMLElement,
  name: FigureName,
  store: Store,
): Promise<FigureView | null> {
  const load = FIGURE_LOADERS[name];
  let view: FigureView | null = null;
  describe(el, name, store);
  try {
    const mount = await load();
    const before = store.get();
    view = await mount(el, store);
    const v = view;
    // A figure whose update throws says so in its place until an update succeeds; the other views and the
    // URL still follow. (Figures that redraw later, through a runner, report their own failures.)
    let failure: HTMLElement | null = null;
    store.subscribe((s, changed) => {
      try {
        v.update(s, changed);
        failure?.remove();
        failure = null;
      } catch (err) {
        failure?.remove();
        failure = showMessage(el, `This figure could not be redrawn: ${errorMessage(err)}`);
      }
    });
    // Settings changed while the figure was being drawn (a slow first draw) reach it now.
    const now = store.get();
    const missed = new Set((Object.keys(now) as ParamName[]).filter((k) => now[k] !== before[k]));
    if (missed.size > 0) v.update(now, missed);
  } catch (err) {
    showMessage(el, `This figure could not be drawn: ${errorMessage(err)}`);
  }
  markReady(el);
  return view;
}

/** Mounts every [data-figure] element under `root` lazily, as it comes within a screen of the viewport. */
export function mountAll(root: ParentNode, store: Store): void {
  const pending = new Map<Element, FigureName>();
  for (const el of root.querySelectorAll<HTMLElement>('[data-figure]')) {
    const name = el.dataset.figure as FigureName;
    if ((FIGURES as readonly string[]).includes(name)) pending.set(el, name);
    else showMessage(el, `Unknown figure "${el.dataset.figure ?? ''}".`);
  }
  const io = new IntersectionObserver(
    (entries) => {
      for (const e of entries) {
        const name = pending.get(e.target);
        if (!e.isIntersecting || name === undefined) continue;
        pending.delete(e.target);
        io.unobserve(e.target);
        void mountFigure(e.target as HTMLElement, name, store);
      }
    },
    { rootMargin: '100% 0px' },
  );
  for (const el of pending.keys()) io.observe(el);
}
