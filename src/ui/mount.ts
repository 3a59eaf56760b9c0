/**
 * Mounts figures into a page: each element with data-figure="NAME" gets that figure, loaded when it
 * first scrolls near the viewport, then kept in step with the store through the parameters its registry
 * row follows. The element gets data-ready="true" once drawn, or a clear message in its place.
 */
import type { FigureView } from '../figures/contract.ts';
import { figureRow, isFigureName, type FigureName } from '../figures/registry.ts';
import type { ParamName, State } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { describeFigure } from './describe.ts';
import { errorMessage } from './format.ts';
import { markReady, showMessage } from './message.ts';

/** Gives `el` the figure role and a text alternative (aria-label) that follows the state. */
function describe(el: HTMLElement, name: FigureName, store: Store): void {
  el.setAttribute('role', 'figure');
  const show = () => el.setAttribute('aria-label', describeFigure(name, store.get()));
  show();
  store.subscribe(show);
}

/** The names in `changed` that a figure following `follows` (and the theme) sees. */
function seen(follows: ReadonlySet<ParamName>, changed: Iterable<ParamName>): Set<ParamName> {
  return new Set([...changed].filter((n) => follows.has(n)));
}

/**
 * Keeps `view` in step with the store: it hears of a change only to a parameter it follows. A figure whose
 * update throws says so in its place until an update succeeds; the other views and the URL still follow.
 */
function follow(el: HTMLElement, view: FigureView, follows: ReadonlySet<ParamName>, store: Store): void {
  let failure: HTMLElement | null = null;
  const update = (s: Readonly<State>, changed: Iterable<ParamName>) => {
    const names = seen(follows, changed);
    if (names.size === 0) return;
    try {
      view.update(s, names);
      failure?.remove();
      failure = null;
    } catch (err) {
      failure?.remove();
      failure = showMessage(el, `This figure could not be redrawn: ${errorMessage(err)}`);
    }
  };
  return void store.subscribe(update);
}

/** Draws figure `name` into `el` and subscribes it to the store; resolves with the view, or null. */
export async function mountFigure(
  el: HTMLElement,
  name: FigureName,
  store: Store,
): Promise<FigureView | null> {
  const row = figureRow(name);
  const follows = new Set<ParamName>([...row.follows, 'theme']);
  let view: FigureView | null = null;
  describe(el, name, store);
  try {
    const mount = await row.load();
    const before = store.get();
    view = await mount(el, store);
    follow(el, view, follows, store);
    // Settings changed while the figure was being drawn (a slow first draw) reach it now.
    const now = store.get();
    const missed = seen(
      follows,
      (Object.keys(now) as ParamName[]).filter((k) => now[k] !== before[k]),
    );
    if (missed.size > 0) view.update(now, missed);
  } catch (err) {
    showMessage(el, `This figure could not be drawn: ${errorMessage(err)}`);
  }
  markReady(el);
  return view;
}

/**
 * Mounts every [data-figure] element under `root` lazily, as it comes within a screen of the viewport.
 * Returns a function that mounts the rest at once and resolves when every figure is drawn (for printing).
 */
export function mountAll(root: ParentNode, store: Store): () => Promise<void> {
  const pending = new Map<Element, FigureName>();
  const started: Promise<unknown>[] = [];
  for (const el of root.querySelectorAll<HTMLElement>('[data-figure]')) {
    const name = el.dataset.figure ?? '';
    if (isFigureName(name)) pending.set(el, name);
    else showMessage(el, `Unknown figure "${name}".`);
  }
  const start = (el: Element, name: FigureName) => {
    pending.delete(el);
    io.unobserve(el);
    started.push(mountFigure(el as HTMLElement, name, store));
  };
  const io = new IntersectionObserver(
    (entries) => {
      for (const e of entries) {
        const name = pending.get(e.target);
        if (e.isIntersecting && name !== undefined) start(e.target, name);
      }
    },
    { rootMargin: '100% 0px' },
  );
  for (const el of pending.keys()) io.observe(el);
  return async () => {
    for (const [el, name] of [...pending]) start(el, name);
    await Promise.all(started);
  };
}
