/**
 * Mounts a figure into a page element (the embed page's, or an article's [data-figure] place, in the
 * order article/mount-order.ts sets), then keeps it in step with the store through the parameters its
 * registry row follows. The element gets data-ready="true" once drawn, or a clear message in its place.
 * In the article, each figure's place shows its placeholder until then, and a slow redraw marks the
 * figure busy (placeholder.ts).
 */
import type { FigureView } from '../figures/contract.ts';
import { figureRow, type FigureName } from '../figures/registry.ts';
import type { ParamName, State } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { describeFigure } from './describe.ts';
import { errorMessage } from './format.ts';
import { markReady, showMessage } from './message.ts';

/** What the article adds to a mount: its placeholder's remover, and the busy mark of slow redraws. */
export interface MountMarks {
  placed?: () => void;
  redrawing?: (done: Promise<void>) => void;
}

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
function follow(
  el: HTMLElement,
  view: FigureView,
  follows: ReadonlySet<ParamName>,
  store: Store,
  redrawing?: (done: Promise<void>) => void,
): void {
  let failure: HTMLElement | null = null;
  const update = (s: Readonly<State>, changed: Iterable<ParamName>) => {
    const names = seen(follows, changed);
    if (names.size === 0) return;
    try {
      view.update(s, names);
      redrawing?.(view.idle?.() ?? Promise.resolve());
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
  marks: MountMarks = {},
): Promise<FigureView | null> {
  const row = figureRow(name);
  const follows = new Set<ParamName>([...row.follows, 'theme']);
  let view: FigureView | null = null;
  // The module is asked for first, so that it loads while the text alternative is computed.
  const loading = row.load();
  // data-mount marks a figure whose mounting has started; data-ready="true" follows once drawn (markReady).
  el.dataset.mount = 'started';
  describe(el, name, store);
  try {
    const mount = await loading;
    const before = store.get();
    view = await mount(el, store);
    follow(el, view, follows, store, marks.redrawing);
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
  marks.placed?.();
  markReady(el);
  return view;
}

/** Keeps a waiting figure's place in the tab order: reached by the keyboard, it mounts. */
export function holdFocus(el: HTMLElement, mountNow: () => Promise<unknown>): void {
  // Once drawn, focus moves on to its first control (if focus is still there), so one Tab pass reaches every
  // figure's controls in reading order.
  el.tabIndex = 0;
  el.addEventListener(
    'focus',
    () =>
      void mountNow().then(() => {
        const first = el.querySelector<HTMLElement>(FOCUSABLE);
        // Focus moves on before the place stops being a tab stop (which would drop it to the body); a
        // figure with no controls stays focused until the keyboard moves on.
        if (document.activeElement !== el) el.removeAttribute('tabindex');
        else if (first) {
          first.focus();
          el.removeAttribute('tabindex');
        } else el.addEventListener('blur', () => el.removeAttribute('tabindex'), { once: true });
      }),
    { once: true },
  );
}

/** What the keyboard can focus inside a figure. */
export const FOCUSABLE =
  'a[href], button:not([disabled]), input:not([disabled]), select:not([disabled]), textarea:not([disabled]), [tabindex]:not([tabindex="-1"])';
