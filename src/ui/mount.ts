/**
 * Mounts figures into a page: each element with data-figure="NAME" gets that figure, loaded when it
 * first scrolls near the viewport or the keyboard reaches it, then kept in step with the store through the
 * parameters its registry row follows. The element gets data-ready="true" once drawn, or a clear message
 * in its place. In the article, each figure's place shows its placeholder until then, and a slow redraw
 * marks the figure busy (placeholder.ts).
 */
import type { FigureView } from '../figures/contract.ts';
import { figureRow, isFigureName, type FigureName } from '../figures/registry.ts';
import type { ParamName, State } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { describeFigure } from './describe.ts';
import { errorMessage } from './format.ts';
import { markReady, showMessage } from './message.ts';
import { holdPlace, redrawMark } from './placeholder.ts';
import { figureReset } from './settings-actions.ts';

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
  describe(el, name, store);
  try {
    const mount = await row.load();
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

/**
 * Keeps a waiting figure's place in the tab order: the keyboard reaching it mounts it at once, and once
 * drawn, focus moves on to its first control (if focus is still there), so one Tab pass reaches every
 * figure's controls in reading order.
 */
function holdFocus(el: HTMLElement, mountNow: () => Promise<unknown>): void {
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

/**
 * Mounts every [data-figure] element under `root` lazily, as it comes within a screen of the viewport or
 * the keyboard reaches it; until drawn each shows its placeholder.
 */
export function mountAll(
  root: ParentNode,
  store: Store,
  own: (name: FigureName) => ParamName[] = () => [],
): void {
  const pending = new Map<Element, () => Promise<unknown>>();
  const io = new IntersectionObserver(
    (entries) => {
      for (const e of entries) if (e.isIntersecting) void pending.get(e.target)?.();
    },
    { rootMargin: '100% 0px' },
  );
  for (const el of root.querySelectorAll<HTMLElement>('[data-figure]')) {
    const name = el.dataset.figure ?? '';
    if (!isFigureName(name)) {
      showMessage(el, `Unknown figure "${name}".`);
      continue;
    }
    const placed = holdPlace(el, name);
    let mounted: Promise<unknown> | null = null;
    const mountNow = () => {
      if (!mounted) {
        pending.delete(el);
        io.unobserve(el);
        mounted = mountFigure(el, name, store, { placed, redrawing: redrawMark(el, name) }).then((view) => {
          const mine = own(name);
          if (view && mine.length > 0) el.append(figureReset(store, mine));
        });
      }
      return mounted;
    };
    pending.set(el, mountNow);
    holdFocus(el, mountNow);
    io.observe(el);
  }
  // The keyboard moving on mounts the next waiting figure ahead of it, so its controls are there in time.
  document.addEventListener('focusin', (e) => {
    const at = e.target as Node;
    for (const [el, mountNow] of pending) {
      if (!(at.compareDocumentPosition(el) & Node.DOCUMENT_POSITION_FOLLOWING)) continue;
      void mountNow();
      return;
    }
  });
}
