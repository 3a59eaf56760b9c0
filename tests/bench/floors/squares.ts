/** Where the floor pages draw their three spheres: the lab's squares from `?s=x,y,side;…`, else a row. */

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
