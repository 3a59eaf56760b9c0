/**
 * Figure 3's layout and frame, shared by the WebGL figure (quadrics.ts) and its CPU drawing
 * (cpu-figures.ts): R.E with r = 4, 8, 16, 32 on the left and N.H with n = f·r on the right, a half-cell gap
 * between the panels, the three shapes down the left (or, in a fitted frame that holds it larger, its
 * transpose); the light both use; the titles, column heads and row labels around the canvas, and the cell
 * size that fits the column or the frame.
 */
import type { Vec3 } from '../math/index.ts';
import type { SpecularSettings } from '../shaders/specular-uniforms.ts';
import { fittedBox, holderBottom, offsetBottom, type BoxSize } from '../ui/fitted.ts';
import { directionalLighting, halfDirection } from './lighting.ts';

/** Figure 3's R.E exponents, one per column (N.H uses four times each). */
export const EXPONENTS = [4, 8, 16, 32] as const;
/** Figure 3's two images: R.E on the left, N.H on the right. */
export const MODELS = ['re', 'nh'] as const;
/** Figure 3's three shapes. */
export const SHAPES = ['bottle cap', 'cylinder', 'sphere'] as const;
/** The light: [L,E] and its azimuth about the eye axis (from the upper left). The paper does not give its own. */
const LIGHT_LE = 50;
const LIGHT_AZ = 40;
const MAX_WIDTH = 1600;
/**
 * Figure 3's arrangements: 'wide' is the paper's (the shapes down the left, each panel's four exponents
 * across), 'tall' its transpose (the exponents down the left, each panel's three shapes across), which a
 * squarer frame holds at a larger cell.
 */
export type QuadricsLayout = 'wide' | 'tall';
const LAYOUTS: readonly QuadricsLayout[] = ['wide', 'tall'];

/** Figure 3's half vector H in view space (E = +z), for its light. */
export function figure3Half(): Vec3 {
  return halfDirection(LIGHT_LE, LIGHT_AZ);
}

/** The specular settings of column k (0–7: R.E's four r, then N.H's) for the state's f. */
export function columnLighting(k: number, f: number): SpecularSettings {
  return directionalLighting(LIGHT_LE, LIGHT_AZ, EXPONENTS[k % EXPONENTS.length] as number, f, true);
}

/** The cells a panel has across and down in a layout. */
function panelCells(layout: QuadricsLayout): { across: number; down: number } {
  return layout === 'wide'
    ? { across: EXPONENTS.length, down: SHAPES.length }
    : { across: SHAPES.length, down: EXPONENTS.length };
}

/** The canvas's size in cells: two panels side by side with a half-cell gap between them. */
export function canvasCells(layout: QuadricsLayout): { across: number; down: number } {
  const { across, down } = panelCells(layout);
  return { across: MODELS.length * across + 0.5, down };
}

/** The top-left corner, in cells, of column k's (0–7: R.E's four exponents, then N.H's) image of shape s. */
export function cellOrigin(layout: QuadricsLayout, k: number, s: number): [number, number] {
  const panel = Math.floor(k / EXPONENTS.length),
    e = k % EXPONENTS.length;
  const left = panel * (panelCells(layout).across + 0.5);
  return layout === 'wide' ? [left + e, s] : [left + s, e];
}

/** The frame's element and what its owner updates. */
export interface QuadricsFrame {
  element: HTMLElement;
  /** Titles, column heads and row labels for the state's f. */
  label(f: number): void;
  /**
   * The layout and cell size (CSS pixels) that fit `root`: the paper's layout as wide as its column and
   * no taller than the window, or in a fitted box (an embed's frame) the layout with the larger cells.
   */
  fit(root: HTMLElement): { layout: QuadricsLayout; cell: number };
  /** Lays the heads and rows out for cells of `cell` pixels. */
  setCell(cell: number): void;
}

/** `n` divs of class `className`. */
function divs(n: number, className: string): HTMLElement[] {
  return Array.from({ length: n }, () => {
    const d = document.createElement('div');
    d.className = className;
    return d;
  });
}

/** The frame's labelled parts. */
interface Parts {
  element: HTMLElement;
  titles: HTMLElement[];
  heads: HTMLElement[];
  rows: HTMLElement;
  rowLabels: HTMLElement[];
}

/** Places and fills the titles, heads and row labels of `layout` for exponent factor f. */
function placeLabels({ element, titles, heads, rowLabels }: Parts, layout: QuadricsLayout, f: number): void {
  const { across, down } = panelCells(layout);
  const wide = layout === 'wide';
  element.style.setProperty('--quadrics-across', String(across));
  element.style.setProperty('--quadrics-down', String(down));
  titles.forEach((t, p) => {
    t.style.gridColumn = `${2 + p * (across + 1)} / span ${across}`;
    // The exponent's name in the panel title, its values over the columns or down the rows.
    const eq = p === 0 ? 'R.E: (R·E)^r' : `N.H: (N·H)^n, n = ${f}r`;
    t.textContent = wide ? `${eq}${p === 0 ? ', r' : ''} =` : eq;
  });
  heads.forEach((h, j) => {
    const p = Math.floor(j / across),
      i = j % across;
    h.hidden = p >= MODELS.length;
    h.style.gridColumn = String(2 + p * (across + 1) + i); // the gap has its own grid column
    const r = EXPONENTS[i] as number;
    h.textContent = wide ? String(p === 0 ? r : +(f * r).toFixed(4)) : (SHAPES[i] ?? '');
  });
  rowLabels.forEach((d, i) => {
    d.hidden = i >= down;
    d.textContent = wide ? (SHAPES[i] ?? '') : `r = ${EXPONENTS[i]}`;
  });
}

/**
 * The cell at which `layout`, laid out now, fills the box of `root`: the box less what its labels (and any
 * note below) measure, per cell.
 */
function cellIn(
  { element, heads, rows }: Parts,
  layout: QuadricsLayout,
  root: HTMLElement,
  box: BoxSize,
): number {
  const { across, down } = canvasCells(layout);
  // Layout px from the offset parent (the embed scales the body with a transform).
  const gap = parseFloat(getComputedStyle(element).rowGap) || 0;
  const headsBottom = Math.max(...heads.filter((h) => !h.hidden).map(offsetBottom));
  const below = holderBottom(element, root) - offsetBottom(rows);
  const byWidth = (box.width - rows.offsetWidth) / across;
  const byHeight = (box.height - (headsBottom - element.offsetTop + gap) - below) / down;
  return Math.max(24, Math.floor(Math.min(MAX_WIDTH / across, byWidth, byHeight)));
}

/** Builds the frame around `canvas`. */
export function createQuadricsFrame(canvas: HTMLCanvasElement): QuadricsFrame {
  const element = document.createElement('div');
  element.className = 'quadrics-figure';
  const rows = document.createElement('div');
  rows.className = 'quadrics-rows';
  const parts: Parts = {
    element,
    titles: divs(MODELS.length, 'quadrics-title'),
    // As many heads and row labels as the layout with the most of them (the other hides the rest).
    heads: divs(MODELS.length * Math.max(EXPONENTS.length, SHAPES.length), 'quadrics-head'),
    rows,
    rowLabels: divs(Math.max(EXPONENTS.length, SHAPES.length), ''),
  };
  rows.append(...parts.rowLabels);
  const caption = document.createElement('p');
  caption.className = 'figure-caption quadrics-caption';
  element.append(...parts.titles, ...parts.heads, rows, canvas, caption);
  let layout: QuadricsLayout = 'wide',
    f = 0;
  const use = (l: QuadricsLayout) => placeLabels(parts, (layout = l), f);
  const setCell = (cell: number) => element.style.setProperty('--quadrics-cell', `${cell}px`);
  /** The layout with the larger cells in `box`, and that cell once its labels are laid out at it. */
  const fitBox = (root: HTMLElement, box: BoxSize) => {
    let best = { layout, cell: 0 };
    for (const l of LAYOUTS) {
      use(l);
      const cell = cellIn(parts, l, root, box);
      if (cell > best.cell) best = { layout: l, cell };
    }
    use(best.layout);
    // Labels wrap differently at another cell: settle on a cell that fits once laid out at it.
    for (let i = 0; i < 3; i++) {
      setCell(best.cell);
      const cell = cellIn(parts, layout, root, box);
      if (cell >= best.cell) break;
      best.cell = cell;
    }
    return best;
  };
  use(layout);
  return {
    element,
    label(next) {
      f = next;
      use(layout);
      caption.textContent =
        `Figure 3. Some quadric surfaces comparing R.E and N.H specular highlights: a bottle cap, a ` +
        `cylinder and a sphere under one directional light, R.E with r = ${EXPONENTS.join(', ')} on the ` +
        `left, N.H with n = ${f}r on the right.`;
    },
    fit(root) {
      const box = fittedBox(root);
      if (box) return fitBox(root, box);
      use('wide');
      // As wide as the column allows and no taller than the window (less the titles and heads).
      const { across } = canvasCells(layout);
      const avail = (root.clientWidth || MAX_WIDTH) - (rows.offsetWidth || 90) - 8;
      const byHeight = (innerHeight - 70) / SHAPES.length;
      return {
        layout,
        cell: Math.max(24, Math.floor(Math.min(MAX_WIDTH / across, avail / across, byHeight))),
      };
    },
    setCell,
  };
}
