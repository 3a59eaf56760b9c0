/**
 * Figure 2's layout (section "Images Relating the Two Lighting Models"): columns [L,E] = 0°, 45°, 90°,
 * 135°, 160°; rows R.E, then N.H with f = 1, 2, 4, 6; E = [0, 0, 1], L = [Lx, 0, Lz], N·L cut-off on.
 */
import type { Model, SpecularSettings } from '../shaders/specular-uniforms.ts';
import { directionalLighting } from './lighting.ts';

/** Figure 2's columns: the angles [L,E] between light and eye, in degrees. */
export const GRID_LE = [0, 45, 90, 135, 160] as const;
/** Figure 2's rows: R.E on top, then N.H with f = 1, 2, 4, 6. */
export const GRID_ROWS: readonly { model: Model; f: number }[] = [
  { model: 're', f: 4 },
  { model: 'nh', f: 1 },
  { model: 'nh', f: 2 },
  { model: 'nh', f: 4 },
  { model: 'nh', f: 6 },
];

/** The paper's r for Figure 2: its caption's exponent 8 at 135° is the N.H row with f = 1. */
export const PAPER_GRID_R = 8;

/** One sphere of the grid: its row and column, [L,E] and f. */
export interface GridCell {
  row: number;
  col: number;
  le: number;
  model: Model;
  f: number;
}

/** The 25 cells, row by row from the top. */
export const GRID_CELLS: readonly GridCell[] = GRID_ROWS.flatMap(({ model, f }, row) =>
  GRID_LE.map((le, col) => ({ row, col, le, model, f })),
);

/** Draws every cell into its square of a side × side canvas (CSS pixels; GL's y runs up). */
export function forEachViewport(
  side: number,
  each: (cell: GridCell, index: number, x: number, y: number, size: number) => void,
): void {
  const size = side / GRID_LE.length;
  GRID_CELLS.forEach((cell, k) => each(cell, k, cell.col * size, side - (cell.row + 1) * size, size));
}

/** A cell's lighting for exponent r: the paper's frame at its [L,E], directional, constant H, N·L cut-off on. */
export function cellLighting(cell: GridCell, r: number): SpecularSettings {
  return directionalLighting(cell.le, 0, r, cell.f, true);
}
