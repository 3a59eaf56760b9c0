/**
 * The presentation mode (`index.html?present`, `?present=N` for step N, or the Present button): one figure
 * at a time, filling the screen at a scale that makes its labels large, stepped through the paper's key
 * states (script.ts) with the keyboard, each with its caption. Escape returns to the article, at the
 * state of the step, scrolled to that figure.
 */
import './present.css';
import type { FigureView } from '../figures/contract.ts';
import { figureRow, type FigureName } from '../figures/registry.ts';
import type { ParamName } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { errorMessage } from '../ui/format.ts';
import { markReady, showMessage } from '../ui/message.ts';
import { SCRIPT } from './script.ts';

/** The URL key of the presentation, and the step a query names (1-based; null when not presenting). */
export const PRESENT_KEY = 'present';

/** The step (0-based) that `search` asks to present, or null; the query without the key, for the state. */
export function readPresent(search: string): { step: number | null; rest: string } {
  const q = new URLSearchParams(search);
  if (!q.has(PRESENT_KEY)) return { step: null, rest: search };
  const n = Number(q.get(PRESENT_KEY) || '1');
  q.delete(PRESENT_KEY);
  const step = Number.isInteger(n) ? Math.min(SCRIPT.length, Math.max(1, n)) - 1 : 0;
  const rest = q.toString();
  return { step, rest: rest ? `?${rest}` : '' };
}

/** `query` (formatParams's) with the presentation's key for `step` (0-based) added, or as it is for null. */
export function withPresent(query: string, step: number | null): string {
  if (step === null) return query;
  const q = new URLSearchParams(query);
  q.set(PRESENT_KEY, String(step + 1));
  return `?${q.toString()}`;
}

/** Mounts figure `name` into `el`, following the store; returns the function that frees it. */
async function show(el: HTMLElement, name: FigureName, store: Store): Promise<() => void> {
  const row = figureRow(name);
  const follows = new Set<ParamName>([...row.follows, 'theme']);
  let view: FigureView | null = null,
    unsubscribe = () => {};
  try {
    view = await (await row.load())(el, store);
    const v = view;
    unsubscribe = store.subscribe((s, changed) => {
      const names = new Set([...changed].filter((n) => follows.has(n)));
      if (names.size > 0) v.update(s, names);
    });
  } catch (err) {
    showMessage(el, `This figure could not be drawn: ${errorMessage(err)}`);
  }
  markReady(el);
  return () => {
    unsubscribe();
    view?.dispose();
  };
}

/** The presentation's elements: the dialog, its title line, the stage for the figure, the caption. */
function frame() {
  const root = document.createElement('div');
  root.className = 'present';
  root.setAttribute('role', 'dialog');
  root.setAttribute('aria-modal', 'true');
  root.setAttribute('aria-label', 'Presentation of the paper’s key states');
  root.tabIndex = -1;
  const head = document.createElement('p');
  head.className = 'present-head';
  const stage = document.createElement('div');
  stage.className = 'present-stage';
  const caption = document.createElement('p');
  caption.className = 'present-caption';
  caption.setAttribute('aria-live', 'polite');
  const hint = document.createElement('p');
  hint.className = 'present-hint';
  hint.textContent = '→ or Space: next · ←: back · Home / End · Esc: back to the article';
  root.append(head, stage, caption, hint);
  return { root, head, stage, caption };
}

/** The step key `key` goes to from step `k`, within the script, or null for any other key. */
function target(key: string, k: number): number | null {
  const to: Record<string, number> = {
    ArrowRight: k + 1,
    ArrowDown: k + 1,
    PageDown: k + 1,
    ' ': k + 1,
    ArrowLeft: k - 1,
    ArrowUp: k - 1,
    PageUp: k - 1,
    Home: 0,
    End: SCRIPT.length - 1,
  };
  const n = to[key];
  return n === undefined ? null : Math.min(SCRIPT.length - 1, Math.max(0, n));
}

/** Scales the figure, laid out at its frame's width, to fill the stage (its labels grow with it). */
function fit(el: HTMLElement, name: FigureName, stage: HTMLElement): void {
  const { width, height } = figureRow(name).frame;
  const room = stage.getBoundingClientRect();
  el.style.width = `${width}px`;
  el.style.zoom = '1';
  const tall = Math.max(el.scrollHeight, el.dataset.ready ? 1 : height);
  el.style.zoom = String(Math.max(1, Math.min(room.width / width, room.height / tall)));
}

/** The presentation's controller: `start(step)` opens it; `onChange` hears the step (null on leaving). */
export interface Presenter {
  start(step: number): void;
  readonly step: number | null;
}

/** Builds the presentation over the page; `onChange` is told the step shown (null once back in the article). */
export function createPresenter(store: Store, onChange: (step: number | null) => void): Presenter {
  let current: number | null = null,
    shown: { name: FigureName; free: () => void; el: HTMLElement } | null = null,
    returnFocus: Element | null = null;
  const { root, head, stage, caption } = frame();

  addEventListener('resize', () => {
    if (shown) fit(shown.el, shown.name, stage);
  });

  const render = (k: number) => {
    const s = SCRIPT[k];
    if (!s) return;
    store.set(s.patch);
    head.textContent = `${k + 1} / ${SCRIPT.length} · ${figureRow(s.figure).title}`;
    caption.textContent = s.caption(store.get());
    if (shown?.name !== s.figure) {
      shown?.free();
      shown?.el.remove();
      const el = document.createElement('div');
      el.className = 'present-figure';
      el.dataset.figure = s.figure;
      stage.append(el);
      fit(el, s.figure, stage);
      const entry = { name: s.figure, free: () => {}, el };
      shown = entry;
      void show(el, s.figure, store).then((free) => {
        if (shown !== entry) return free();
        entry.free = free;
        fit(el, s.figure, stage);
      });
    }
    current = k;
    onChange(k);
  };

  const stop = () => {
    const name = shown?.name;
    shown?.free();
    shown?.el.remove();
    shown = null;
    root.remove();
    document.documentElement.classList.remove('presenting');
    current = null;
    onChange(null);
    const there = name ? document.querySelector<HTMLElement>(`#article [data-figure="${name}"]`) : null;
    there?.scrollIntoView({ block: 'center' });
    if (returnFocus instanceof HTMLElement) returnFocus.focus();
  };

  root.addEventListener('keydown', (e) => {
    if (current === null) return;
    const to = target(e.key, current);
    if (e.key === 'Escape') stop();
    else if (to !== null) render(to);
    else return;
    e.preventDefault();
  });

  return {
    start(k) {
      returnFocus = document.activeElement;
      document.documentElement.classList.add('presenting');
      document.body.append(root);
      root.focus();
      render(k);
    },
    get step() {
      return current;
    },
  };
}

/** The Present button, which opens the presentation at its first step. */
export function presentButton(presenter: Presenter): HTMLButtonElement {
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'present-button';
  button.textContent = 'Present';
  button.title =
    'One figure at a time, full screen, stepped through the paper’s key states with the keyboard';
  button.addEventListener('click', () => presenter.start(0));
  return button;
}
