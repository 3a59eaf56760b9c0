/**
 * The order in which the article starts: the first figure in view is mounted at once and alone; once it
 * is on screen (drawn, and the next frame done), the rest of the start-up runs (`afterFirst`), and the
 * other figures mount as they come within a screen of the viewport, one at a time, nearest first. So
 * nothing (near figures, Plotly's load, the embedding guide) competes with the figure the reader sees.
 */
import { figureRow, isFigureName, type FigureName } from '../figures/registry.ts';
import type { Store } from '../state/store.ts';
import { showMessage } from '../ui/message.ts';
import type { ParamName } from '../state/params.ts';
import { holdFocus, mountFigure } from '../ui/mount.ts';
import { holdPlace, redrawMark } from '../ui/placeholder.ts';
import { figureReset } from '../ui/settings-actions.ts';

/** How near the viewport a figure starts to load: a screen above or below it. */
const NEAR = '100% 0px';

/** The distance (CSS px) from the viewport to `el`'s box; 0 when they meet. */
function distance(el: Element): number {
  const r = el.getBoundingClientRect();
  return r.bottom < 0 ? -r.bottom : r.top > innerHeight ? r.top - innerHeight : 0;
}

/** The next animation frame done (the figure's first frame presented). */
const frameDone = () => new Promise<void>((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));

/** The [data-figure] elements under `root` with known names; unknown names get a message in place. */
function figuresUnder(root: ParentNode): Map<HTMLElement, FigureName> {
  const figures = new Map<HTMLElement, FigureName>();
  for (const el of root.querySelectorAll<HTMLElement>('[data-figure]')) {
    const name = el.dataset.figure ?? '';
    if (isFigureName(name)) figures.set(el, name);
    else showMessage(el, `Unknown figure "${name}".`);
  }
  return figures;
}

/**
 * The first figure in view, looked for once the first frame is done: measured sooner, before the browser
 * has found which sections are out of view (content-visibility, styles.css), the whole article would be
 * laid out for it. Opened at its top, the page's first place is the one in view: its module loads during
 * that frame (a failure to load is the mount's to report).
 */
async function firstInView(figures: Map<HTMLElement, FigureName>): Promise<HTMLElement | undefined> {
  const lead = [...figures.values()][0];
  if (lead !== undefined && location.hash === '' && scrollY === 0)
    figureRow(lead)
      .load()
      .catch(() => undefined);
  await frameDone();
  return [...figures.keys()].find((el) => distance(el) === 0 && el.getBoundingClientRect().height > 0);
}

/** The article's figures, mounted in order, and the ways to mount one or all of them sooner. */
export interface ArticleMounts {
  /** Mounts `el`'s figure now if it has not started, and resolves when it is drawn. */
  now(el: HTMLElement): Promise<void>;
  /** Mounts every figure not started yet, and resolves when all are drawn (printing needs them). */
  all(): Promise<void>;
}

/** Mounts the figures under `root` in the article's order (see the file's header); `afterFirst` runs once. */
export function mountInOrder(
  root: ParentNode,
  store: Store,
  own: (name: FigureName) => ParamName[],
  afterFirst: () => void,
): ArticleMounts {
  const figures = figuresUnder(root);
  // Until drawn, each figure's place holds its size and says what it is drawing (placeholder.ts).
  const placed = new Map([...figures.keys()].map((el) => [el, holdPlace(el)]));
  const near = new Set<HTMLElement>();
  const started = new Map<HTMLElement, Promise<unknown>>();
  const start = (el: HTMLElement): Promise<unknown> => {
    let mounted = started.get(el);
    if (mounted === undefined) {
      io.unobserve(el);
      near.delete(el);
      const name = figures.get(el) as FigureName;
      const marks = { placed: placed.get(el), redrawing: redrawMark(el, name) };
      mounted = mountFigure(el, name, store, marks).then((view) => {
        const mine = own(name);
        if (view && mine.length > 0) el.append(figureReset(store, mine));
      });
      started.set(el, mounted);
    }
    return mounted;
  };
  let running = false;
  /** Mounts the figures that came near, nearest the viewport first, each after the previous is drawn. */
  const pump = async () => {
    if (running) return;
    running = true;
    while (near.size > 0) {
      const el = [...near].reduce((a, b) => (distance(b) < distance(a) ? b : a));
      await start(el);
    }
    running = false;
  };
  const io = new IntersectionObserver(
    (entries) => {
      for (const e of entries) {
        if (!e.isIntersecting || started.has(e.target as HTMLElement)) continue;
        io.unobserve(e.target);
        near.add(e.target as HTMLElement);
      }
      void pump();
    },
    { rootMargin: NEAR },
  );
  const rest = () => {
    afterFirst();
    for (const el of figures.keys()) if (!started.has(el)) io.observe(el);
  };
  // The keyboard reaching a waiting figure mounts it, and moving on mounts the next one ahead of it, so
  // one Tab pass reaches every figure's controls in reading order.
  for (const el of figures.keys()) holdFocus(el, () => start(el));
  document.addEventListener('focusin', (e) => {
    const at = e.target as Node;
    const next = [...figures.keys()].find(
      (el) => !started.has(el) && at.compareDocumentPosition(el) & Node.DOCUMENT_POSITION_FOLLOWING,
    );
    if (next) void start(next);
  });
  void firstInView(figures).then((first) => {
    if (first === undefined) rest();
    else void start(first).then(frameDone).then(rest);
  });
  return {
    now: async (el) => {
      if (figures.has(el)) await start(el);
    },
    all: async () => {
      await Promise.all([...figures.keys()].map(start));
    },
  };
}
