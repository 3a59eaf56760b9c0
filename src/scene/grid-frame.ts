/**
 * Figure 2's frame around its canvas, shared by the WebGL grid (grid.ts) and its CPU drawing
 * (cpu-figures.ts): the [L,E] column heads, the row labels for the state's r, the paper's-r button, and
 * the canvas side that fits the column and the window.
 */
import type { Store } from '../state/store.ts';
import { fittedBox, holderBottom } from '../ui/fitted.ts';
import { GRID_LE, GRID_ROWS, PAPER_GRID_R } from './grid-cells.ts';

const MAX_SIDE = 1400;

/** The frame's element and what its owner updates. */
export interface GridFrame {
  element: HTMLElement;
  /** Labels the rows for exponent r and enables the button unless r is the paper's. */
  label(r: number): void;
  /**
   * The canvas side (CSS pixels, a multiple of 5) that fits `root`'s width and the window's height, or in
   * a fitted box (an embed's frame) the box less the heads, the row labels and the button around it.
   */
  fitSide(root: HTMLElement): number;
  /** Lays the heads and rows out for a canvas of `side` pixels. */
  setSide(side: number): void;
}

/** The row labels for exponent r. */
function rowLabels(r: number): string[] {
  return GRID_ROWS.map(({ model, f }) =>
    model === 're' ? `R.E\nr = ${r}` : `N.H f = ${f}\nn = ${+(f * r).toFixed(4)}`,
  );
}

/** Builds the frame around `canvas`; its button sets the store's r to the paper's. */
export function createGridFrame(canvas: HTMLCanvasElement, store: Store): GridFrame {
  const element = document.createElement('div');
  element.className = 'grid-figure';
  const corner = document.createElement('div');
  corner.className = 'grid-corner';
  corner.textContent = '[L,E]';
  const heads = document.createElement('div');
  heads.className = 'grid-heads';
  for (const le of GRID_LE) heads.appendChild(document.createElement('div')).textContent = `${le}°`;
  const rows = document.createElement('div');
  rows.className = 'grid-rows';
  const rowEls = GRID_ROWS.map(() => rows.appendChild(document.createElement('div')));
  const paper = document.createElement('button');
  paper.type = 'button';
  paper.className = 'grid-paper-r';
  paper.textContent = `Use r = ${PAPER_GRID_R}, as the paper’s caption implies`;
  paper.addEventListener('click', () => store.set({ r: PAPER_GRID_R }));
  // Faint silhouettes over the 25 black spheres (CSS only: the canvas keeps the paper's pixel values).
  const stage = document.createElement('div');
  stage.className = 'grid-stage';
  stage.append(canvas);
  const caption = document.createElement('p');
  caption.className = 'figure-caption grid-caption';
  element.append(corner, heads, rows, stage, paper, caption);
  return {
    element,
    label(r) {
      rowLabels(r).forEach((t, k) => ((rowEls[k] as HTMLElement).textContent = t));
      paper.disabled = r === PAPER_GRID_R;
      caption.textContent =
        `Figure 2. Normalized images comparing R.E and N.H specular highlights: columns [L,E] = ` +
        `${GRID_LE.map((le) => `${le}°`).join(', ')}; rows R.E with r = ${r}, then N.H with f = 1, 2, 4 ` +
        `and 6.`;
    },
    fitSide(root) {
      const box = fittedBox(root);
      // As wide as the column allows and no taller than the window (less the heads and the button); in a
      // fitted box, less what the heads, the button, the gaps and any note measure (the rows are the
      // canvas's height).
      const around = () => holderBottom(element, root) - element.offsetTop - rows.offsetHeight;
      const avail = box
        ? Math.min(box.width - rows.offsetWidth - 8, box.height - around())
        : Math.min((root.clientWidth || MAX_SIDE) - (rows.offsetWidth || 100) - 8, innerHeight - 90);
      return GRID_LE.length * Math.floor(Math.min(MAX_SIDE, Math.max(200, avail)) / 5);
    },
    setSide(side) {
      element.style.setProperty('--grid-side', `${side}px`);
    },
  };
}
