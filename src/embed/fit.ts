/**
 * Fitting an embedded figure to its frame, whatever its size (240×180 to 1600×1200 and beyond): the
 * padding (pad=), the sphere's size=auto (the largest sphere the frame holds), the compact layout of the
 * plots in small frames (fit.css) and Figure 5's fall-back to its heatmap in a frame too small for the
 * 3-D surface. The figure modules stay as they are: this sets the state they follow and the frame's classes.
 */
import type { FigureFrames } from '../figures/frames.ts';
import { figureRow } from '../figures/registry.ts';
import type { State } from '../state/params.ts';
import { PARAMS } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { markFitted } from '../ui/fitted.ts';
import { showMessage } from '../ui/message.ts';
import './fit.css';

/** An embed's query with size=auto taken out (the parameter table's size is a number), and whether it asked for it. */
export function embedSearch(search: string): { search: string; autoSize: boolean } {
  const q = new URLSearchParams(search);
  const size = q.getAll('size');
  const autoSize = size.length === 0 || size[0] === 'auto';
  if (size[0] === 'auto') {
    const rest = size.slice(1);
    q.delete('size');
    for (const v of rest) q.append('size', v);
  }
  return { search: q.toString(), autoSize };
}

/** The sphere's side in a content box of w × h CSS px, leaving `below` px for the legend under it. */
export function autoSphereSize(w: number, h: number, below = 0): number {
  const { min, max } = PARAMS.size;
  return Math.max(min, Math.min(max, Math.floor(Math.min(w, h - below))));
}

/** Whether a content box of w × h CSS px is too small for Figure 5's 3-D surface. */
export function tooSmallForSurface(w: number, h: number): boolean {
  const { width, height } = figureRow('surface').minFrame;
  return w < width || h < height;
}

/** The scale (≤ 1) at which a layout of at least `min` fits a frame of w × h CSS px. */
export function fitScale(w: number, h: number, min: { width: number; height: number }): number {
  return Math.min(1, w / min.width, h / min.height);
}

/** How much a table grows at most in a frame larger than it: its type at twice the article's. */
const MAX_GROWTH = 2;

/** Whether anything in `body` (the body itself or a box inside it) scrolls: its content does not fit. */
function overflows(body: HTMLElement): boolean {
  if (body.scrollHeight > body.clientHeight + 1 || body.scrollWidth > body.clientWidth + 1) return true;
  for (const el of body.querySelectorAll<HTMLElement>('*'))
    if (el.scrollWidth > el.clientWidth + 1 && getComputedStyle(el).overflowX !== 'visible') return true;
  return false;
}

/**
 * The largest scale (1 to MAX_GROWTH, to a hundredth) at which a figure that scrolls in a small frame (a
 * table) still fits a frame larger than it, its rows, text and columns growing alike; `layOut(k)` lays the
 * body out at scale k. The first guess stretches the content's height to the frame's.
 */
function growScale(body: HTMLElement, h: number, layOut: (k: number) => void): number {
  const bottom = Math.max(0, ...[...body.children].map((c) => (c as HTMLElement).offsetTop + c.clientHeight));
  const used = bottom + (parseFloat(body.style.padding) || 0);
  const fits = (k: number) => (layOut(k), !overflows(body));
  let lo = 1,
    hi = MAX_GROWTH;
  const guess = Math.min(hi, h / Math.max(1, used));
  if (fits(guess)) lo = guess;
  else hi = guess;
  while (hi - lo > 0.01) {
    const mid = (lo + hi) / 2;
    if (fits(mid)) lo = mid;
    else hi = mid;
  }
  layOut(lo);
  return lo;
}

/**
 * Lays `body` over the w × h stage with `pad` px of padding, at the scale its figure's smallest legible
 * frame needs there, scaled down to fit; a figure whose height follows its width (the canvases) may still
 * be taller than that: then it is scaled further, keeping the width it was laid out at (so that a figure
 * sized by its width does not grow again) and centred across. A table scrolls in a smaller frame and
 * grows to fill a larger one (growScale). Returns the scale and the left offset.
 */
function scaleBody(body: HTMLElement, w: number, h: number, pad: number, row: FigureFrames) {
  const inner = { w: Math.max(1, w - 2 * pad), h: Math.max(1, h - 2 * pad) };
  const k0 = row.scrolls || row.relayouts ? 1 : fitScale(inner.w, inner.h, row.minFrame);
  const layOut = (k: number) => {
    body.style.padding = `${pad / k}px`;
    body.style.width = `${w / k}px`;
    body.style.height = `${h / k}px`;
  };
  layOut(k0);
  let k = k0;
  if (row.scrolls && !overflows(body)) k = growScale(body, h, layOut);
  else if (!row.scrolls) {
    const contentH = body.scrollHeight;
    const contentW = Math.max(body.clientWidth, body.scrollWidth);
    k = Math.min(k0, h / Math.max(1, contentH), w / Math.max(1, contentW));
    if (k < k0) body.style.height = `${h / k}px`;
  }
  body.style.transform = k === 1 ? '' : `scale(${k})`;
  return { k, left: Math.max(0, (w - body.offsetWidth * k) / 2) };
}

/** Fits the figure of `store` to the frame and keeps it fitted; returns its notes and the function that stops it. */
export function fitFigure(
  root: HTMLElement,
  body: HTMLElement,
  store: Store,
  autoSize: boolean,
): { notes: () => string[]; stop: () => void } {
  // It pads the body, marks `root` for fit.css, and follows the frame's size. A frame smaller than the
  // figure's smallest legible layout (its registry row's minFrame) gets that layout scaled down to fit,
  // labels and all, unless the figure scrolls instead (the tables, which a larger frame scales up); the
  // sphere (size=auto) and Figure 5 (its heatmap in a small frame) change their state.
  const s0: Readonly<State> = store.get();
  root.classList.add('fit', `fit-${s0.fig}`);
  root.classList.toggle('fit-outline', s0.outline);
  markFitted(body);
  // The stage holds the body's place in the frame (above the notes); the body lies over it, scaled to fit.
  const stage = document.createElement('div');
  stage.className = 'fit-stage';
  stage.setAttribute('aria-hidden', 'true');
  body.before(stage);
  const askedView = s0.view;
  let note: HTMLElement | null = null;
  const fit = () => {
    const w = stage.clientWidth,
      h = stage.clientHeight;
    if (w === 0 || h === 0) return;
    const s = store.get();
    root.classList.toggle('fit-small', w < 400 || h < 300);
    let shown = s.fig;
    if (s.fig === 'surface' && askedView === 'surface') {
      const small = tooSmallForSurface(w, h);
      if (small !== (s.view === 'heatmap')) store.set({ view: small ? 'heatmap' : 'surface' });
      if (small) shown = 'heatmap';
      if (small && !note) {
        const { width, height } = figureRow('surface').minFrame;
        note = showMessage(
          root,
          // One short line in a 240 px frame: the note keeps the figure most of a small frame.
          `Heatmap: the 3-D view needs ${width}×${height} px.`,
          'figure-note',
        );
      } else if (!small && note) {
        note.remove();
        note = null;
      }
    }
    const { minFrame } = figureRow(shown);
    root.classList.toggle('fit-compact', w < minFrame.width || h < minFrame.height);
    const { k, left } = scaleBody(body, w, h, s.pad, figureRow(shown));
    body.style.top = `${stage.offsetTop}px`;
    body.style.left = `${stage.offsetLeft + left}px`;
    root.dataset.scale = k.toFixed(3);
    if (s.fig === 'sphere' && autoSize) {
      const legend = body.querySelector<HTMLElement>('.error-legend:not([hidden])');
      const below = legend ? legend.offsetHeight + 8 : 0;
      const padPx = parseFloat(body.style.padding) || 0;
      const size = autoSphereSize(body.clientWidth - 2 * padPx, body.clientHeight - 2 * padPx, below);
      if (size !== s.size) store.set({ size });
    }
  };
  // Refitted after the frame or the figure changes size (the figure draws after the first fit), on a
  // timer: no animation frame comes in an off-screen cross-origin frame.
  let timer = 0;
  const request = () => void (timer ||= window.setTimeout(() => ((timer = 0), fit())));
  const watch = new ResizeObserver(request);
  watch.observe(stage);
  const children = new MutationObserver(() => {
    for (const c of body.children) watch.observe(c);
    request();
  });
  children.observe(body, { childList: true });
  fit();
  return {
    notes: () => (note?.textContent ? [note.textContent] : []),
    stop: () => {
      clearTimeout(timer);
      watch.disconnect();
      children.disconnect();
    },
  };
}
