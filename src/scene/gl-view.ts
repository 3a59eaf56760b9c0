/** What every three.js figure shares: one renderer on one canvas, drawn on demand, and its dispose. */
import { Color, type BufferGeometry, type Material, type WebGLRenderer } from 'three';
import type { FigureView } from '../figures/contract.ts';
import type { State } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { printable } from '../print/snapshot.ts';
import { onNextFrame } from '../ui/frame.ts';
import { exposeForTests, type DebugHandle } from './debug.ts';
import { beginFrame, createRenderer } from './renderer.ts';

/** A figure's renderer and its on-demand drawing. */
export interface GlView {
  canvas: HTMLCanvasElement;
  renderer: WebGLRenderer;
  /** Draws now (at mount, so the figure is drawn when mount resolves). */
  draw(): void;
  /** Draws once on the next animation frame. */
  request(): void;
  /** Whether dispose has run (late updates and events are then ignored). */
  readonly disposed: boolean;
  /** Adds `fn` to what dispose runs before the renderer is freed, however the view is disposed (the figure's or the test hook's). */
  onDispose(fn: () => void): void;
  dispose(): void;
}

/** Options of a GlView: the figure's name (for the hook), its draw function and what to free. */
export interface GlViewOptions {
  name: string;
  store: Store;
  draw(renderer: WebGLRenderer): void;
  resources: { geometries: BufferGeometry[]; materials: Material[] };
  preserveDrawingBuffer?: boolean;
  /** Cleared to transparent rather than black (the figure paints its own black where it draws). */
  transparent?: boolean;
  /** Extra members for the test hook. */
  debug?: Record<string, unknown>;
}

/** Creates the canvas's renderer (throws when there is no WebGL 2) and the view around `draw`. */
export function createGlView(canvas: HTMLCanvasElement, o: GlViewOptions): GlView {
  const renderer = createRenderer(canvas, o.preserveDrawingBuffer, o.transparent);
  let frames = 0,
    disposed = false;
  const cleanups: (() => void)[] = [];
  const draw = () => {
    if (disposed) return;
    frame.cancel();
    beginFrame(renderer);
    o.draw(renderer);
    frames++;
  };
  const frame = onNextFrame(draw);
  const request = () => {
    if (!disposed) frame.request();
  };
  // A restored context gets a new three.js background, cleared to black: the figure's colour is kept.
  const clear = { color: new Color(), alpha: 1 };
  const lost = () => {
    renderer.getClearColor(clear.color);
    clear.alpha = renderer.getClearAlpha();
  };
  const restored = () => {
    renderer.setClearColor(clear.color, clear.alpha);
    request();
  };
  canvas.addEventListener('webglcontextlost', lost);
  canvas.addEventListener('webglcontextrestored', restored);
  cleanups.push(printable(canvas, draw));
  const view: GlView = {
    canvas,
    renderer,
    draw,
    request,
    get disposed() {
      return disposed;
    },
    onDispose: (fn) => void cleanups.push(fn),
    dispose() {
      if (disposed) return;
      disposed = true;
      frame.cancel();
      canvas.removeEventListener('webglcontextlost', lost);
      canvas.removeEventListener('webglcontextrestored', restored);
      for (const fn of cleanups) fn();
      for (const g of o.resources.geometries) g.dispose();
      for (const m of o.resources.materials) m.dispose();
      renderer.dispose();
      unexpose();
    },
  };
  const handle: DebugHandle = {
    memory: () => ({ ...renderer.info.memory }),
    frames: () => frames,
    set: (patch) => o.store.set(patch),
    dispose: () => view.dispose(),
    ...o.debug,
  };
  const unexpose = exposeForTests(o.name, handle);
  return view;
}

/** The end of a resizable figure's mount (Figures 2 and 3): draws now, then on a resize or an update. */
export function runResizableView(
  view: GlView,
  root: HTMLElement,
  store: Store,
  apply: (s: Readonly<State>) => void,
  resize: () => boolean,
): Promise<FigureView> {
  // It applies the state, sizes the canvas and draws; then redraws when `root` resizes (`resize` returns
  // whether the size changed) or on an update, and stops watching the size on dispose.
  const resizer = new ResizeObserver(() => {
    if (resize()) view.request();
  });
  resizer.observe(root);
  view.onDispose(() => resizer.disconnect());
  apply(store.get());
  resize();
  view.draw();
  return Promise.resolve({
    update(s) {
      if (view.disposed) return;
      apply(s);
      view.request();
    },
    dispose: () => view.dispose(),
  });
}
