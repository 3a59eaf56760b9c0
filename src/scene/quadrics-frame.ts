/**
 * Figure 3's layout and frame, shared by the WebGL figure (quadrics.ts) and its CPU drawing
 * (cpu-figures.ts): R.E with r = 4, 8, 16, 32 on the left and N.H with n = f·r on the right, a half-cell gap
 * between the panels, the three shapes down the left; the light both use; the titles, column heads and
 * row labels around the canvas, and the cell size that fits the column.
 */
import type { Vec3 } from '../math/index.ts';
import type { SpecularSettings } from '../shaders/specular-uniforms.ts';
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
/** The canvas's width in cells: the last column's left edge (columnX, with the half-cell gap) plus one. */
export const COLUMNS = columnX(MODELS.length * EXPONENTS.length - 1) + 1;

/** Figure 3's half vector H in view space (E = +z), for its light. */
export function figure3Half(): Vec3 {
  return halfDirection(LIGHT_LE, LIGHT_AZ);
}

/** The specular settings of column k (0–7: R.E's four r, then N.H's) for the state's f. */
export function columnLighting(k: number, f: number): SpecularSettings {
  return directionalLighting(LIGHT_LE, LIGHT_AZ, EXPONENTS[k % EXPONENTS.length] as number, f, true);
}

/** The left edge of column k in cells (the second panel starts after a half-cell gap). */
export function columnX(k: number): number {
  return Math.floor(k / EXPONENTS.length) * (EXPONENTS.length + 0.5) + (k % EXPONENTS.length);
}

/** The frame's element and what its owner updates. */
export interface QuadricsFrame {
  element: HTMLElement;
  /** Titles and column heads for the state's f. */
  label(f: number): void;
  /** The cell size (CSS pixels) that fits `root`'s width. */
  fitCell(root: HTMLElement): number;
  /** Lays the heads and rows out for cells of `cell` pixels. */
  setCell(cell: number): void;
}

/** Builds the frame around `canvas`. */
export function createQuadricsFrame(canvas: HTMLCanvasElement): QuadricsFrame {
  const element = document.createElement('div');
  element.className = 'quadrics-figure';
  const titles = MODELS.map((_, p) => {
    const t = document.createElement('div');
    t.className = `quadrics-title quadrics-panel-${p}`;
    return t;
  });
  const columns = MODELS.length * EXPONENTS.length;
  const heads = Array.from({ length: columns }, (_, k) => {
    const h = document.createElement('div');
    h.className = `quadrics-head quadrics-panel-${Math.floor(k / EXPONENTS.length)}`;
    h.style.gridColumn = String(2 + k + Math.floor(k / EXPONENTS.length)); // the gap's own grid column
    return h;
  });
  const rows = document.createElement('div');
  rows.className = 'quadrics-rows';
  for (const s of SHAPES) rows.appendChild(document.createElement('div')).textContent = s;
  const caption = document.createElement('p');
  caption.className = 'figure-caption quadrics-caption';
  element.append(...titles, ...heads, rows, canvas, caption);
  return {
    element,
    label(f) {
      // The exponent's name in the panel title, the values over the columns (short enough for phones).
      (titles[0] as HTMLElement).textContent = 'R.E: (R·E)^r, r =';
      (titles[1] as HTMLElement).textContent = `N.H: (N·H)^n, n = ${f}r =`;
      heads.forEach((h, k) => {
        const r = EXPONENTS[k % EXPONENTS.length] as number;
        h.textContent = String(k < EXPONENTS.length ? r : +(f * r).toFixed(4));
      });
      caption.textContent =
        `Figure 3. Some quadric surfaces comparing R.E and N.H specular highlights: a bottle cap, a ` +
        `cylinder and a sphere under one directional light, R.E with r = ${EXPONENTS.join(', ')} on the ` +
        `left, N.H with n = ${f}r on the right.`;
    },
    fitCell(root) {
      // As wide as the column allows and no taller than the window (less the titles and heads).
      const avail = (root.clientWidth || MAX_WIDTH) - (rows.offsetWidth || 90) - 8;
      const byHeight = (innerHeight - 70) / SHAPES.length;
      return Math.max(24, Math.floor(Math.min(MAX_WIDTH / COLUMNS, avail / COLUMNS, byHeight)));
    },
    setCell(cell) {
      element.style.setProperty('--quadrics-cell', `${cell}px`);
    },
  };
}
