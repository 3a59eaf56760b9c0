/**
 * What the floor pages and the split pages of floors.ts share: their frame size from `?w=&h=`, the
 * renderer the three.js ones draw with, where they draw their three spheres (the lab's squares from
 * `?s=x,y,side;…`, else a row), and the `ready` event they end with, as the embed page's root fires it.
 */
import { WebGLRenderer } from 'three';

/** The frame size `?w=&h=` (CSS px) asked for in `q`, else `w` × `h`. */
export function frameSize(q: URLSearchParams, w: number, h: number): { w: number; h: number } {
  return { w: Number(q.get('w')) || w, h: Number(q.get('h')) || h };
}

/** A three.js renderer on the page's canvas #c at the size asked for in `q`, scissored to one square at a time. */
export function sphereRenderer(q: URLSearchParams): { renderer: WebGLRenderer; w: number; h: number } {
  const { w, h } = frameSize(q, 900, 300);
  const renderer = new WebGLRenderer({
    canvas: document.getElementById('c') as HTMLCanvasElement,
    antialias: false,
  });
  renderer.setPixelRatio(devicePixelRatio || 1);
  renderer.setSize(w, h);
  renderer.setScissorTest(true);
  return { renderer, w, h };
}

/** Marks the page drawn: data-ready and a `ready` event on its root. */
export function signalReady(): void {
  document.documentElement.dataset.ready = 'true';
  document.documentElement.dispatchEvent(new CustomEvent('ready', { bubbles: true }));
}

/** The three squares (x, y, side; CSS px from the canvas' top left) asked for in `q`, else side by side at the bottom. */
export function squaresFrom(q: URLSearchParams, w: number, h: number): number[][] {
  const cell = Math.min(w / 3, h);
  const row = [0, 1, 2].map((k) => [k * cell, h - cell, cell]);
  const asked = (q.get('s') ?? '').split(';').map((b) => b.split(',').map(Number));
  return asked.length === 3 && asked.every((b) => b.length === 3 && b.every(Number.isFinite)) ? asked : row;
}

/** Sets the viewport and scissor of `renderer` to square [x, y, side] of a canvas `h` CSS px tall. */
export function drawIn(
  renderer: {
    setViewport(x: number, y: number, w: number, h: number): void;
    setScissor(x: number, y: number, w: number, h: number): void;
  },
  [x = 0, y = 0, side = 0]: number[],
  h: number,
): void {
  // three.js counts viewports from the canvas' bottom left.
  renderer.setViewport(x, h - y - side, side, side);
  renderer.setScissor(x, h - y - side, side, side);
}
