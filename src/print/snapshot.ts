/**
 * Pictures of the WebGL canvases for printing. A WebGL canvas keeps its pixels only until they reach the
 * screen, so a printed page would show it empty: just before printing, each canvas is drawn once more and
 * copied, in the same task, into an <img> beside it that print.css shows in the canvas's place.
 */

/** A canvas that can be drawn now and copied (a three.js figure's), or that copies itself (Plotly's 3-D scene). */
interface Source {
  canvas: HTMLCanvasElement;
  picture(): string;
}

const sources = new Set<Source>();

/** Registers a WebGL canvas and its synchronous draw for printing; returns the function that unregisters it. */
export function printable(canvas: HTMLCanvasElement, draw: () => void): () => void {
  const source: Source = {
    canvas,
    picture: () => {
      draw();
      return canvas.toDataURL('image/png');
    },
  };
  sources.add(source);
  return () => void sources.delete(source);
}

/** What this file reads of a Plotly graph div with a 3-D scene (Plotly 4.1's own export, scene.toImage). */
interface PlotlyScene {
  glplot?: { canvas?: HTMLCanvasElement };
  toImage?: (format: string) => string;
}

/** The 3-D scenes of the Plotly graphs under `root`, as sources (Plotly draws and reads them itself). */
function plotlyScenes(root: ParentNode): Source[] {
  return [...root.querySelectorAll<HTMLElement>('.js-plotly-plot')].flatMap((gd) => {
    const layout = (gd as unknown as { _fullLayout?: { scene?: { _scene?: PlotlyScene } } })._fullLayout;
    const scene = layout?.scene?._scene;
    const canvas = scene?.glplot?.canvas;
    if (!scene?.toImage || !canvas?.isConnected) return [];
    return [{ canvas, picture: () => (scene.toImage as (f: string) => string)('png') }];
  });
}

/** Removes the pictures taken by snapshotAll. */
export function clearSnapshots(root: ParentNode): void {
  for (const img of root.querySelectorAll('img.print-snapshot')) img.remove();
  for (const c of root.querySelectorAll('.has-print-snapshot')) c.classList.remove('has-print-snapshot');
}

/** Replaces, for printing, every registered or Plotly WebGL canvas under `root` by a picture of it as drawn now. */
export function snapshotAll(root: ParentNode): number {
  clearSnapshots(root);
  let taken = 0;
  for (const s of [...sources, ...plotlyScenes(root)]) {
    if (!s.canvas.isConnected || !root.contains(s.canvas) || s.canvas.clientWidth === 0) continue;
    const img = document.createElement('img');
    img.src = s.picture();
    img.alt = '';
    img.className = `${s.canvas.className} print-snapshot`;
    img.style.cssText = s.canvas.style.cssText;
    if (!img.style.width) img.style.width = `${s.canvas.clientWidth}px`;
    s.canvas.classList.add('has-print-snapshot');
    s.canvas.after(img);
    taken++;
  }
  return taken;
}
