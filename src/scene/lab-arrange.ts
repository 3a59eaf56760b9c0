/**
 * Where the lab's three spheres and their titles go on its canvas: in a row, two over one (a triangle) or
 * in a column, whichever gives the largest spheres in the room there is. Each sphere is inscribed in its
 * cell with a black margin, so that its disc is round and whole, never cut by the canvas' edge.
 */

/** The three ways to lay out the spheres. */
export type LabArrangement = 'row' | 'triangle' | 'column';

/** A box in CSS px from the canvas' top left. */
export interface LabBox {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** The lab's canvas laid out: its size, and per sphere its cell (black), its sphere's square and its title. */
export interface LabGrid {
  arrangement: LabArrangement;
  cell: number;
  width: number;
  height: number;
  cells: [LabBox, LabBox, LabBox];
  spheres: [LabBox, LabBox, LabBox];
  heads: [LabBox, LabBox, LabBox];
}

/** Each arrangement's columns and rows of cells, and each sphere's place in them (column, row). */
const SHAPES: Record<LabArrangement, { cols: number; rows: number; places: readonly [number, number][] }> = {
  row: {
    cols: 3,
    rows: 1,
    places: [
      [0, 0],
      [1, 0],
      [2, 0],
    ],
  },
  triangle: {
    cols: 2,
    rows: 2,
    places: [
      [0, 0],
      [1, 0],
      [0.5, 1],
    ],
  },
  column: {
    cols: 1,
    rows: 3,
    places: [
      [0, 0],
      [0, 1],
      [0, 2],
    ],
  },
};

/** The black margin around each sphere in its cell, as a fraction of the cell (at least 1 px). */
export const SPHERE_MARGIN = 0.03;

/** The side of the cells of arrangement `a` in a w × h box, with a title band of `title` px over each row. */
export function cellSide(a: LabArrangement, w: number, h: number, title: number): number {
  const { cols, rows } = SHAPES[a];
  return Math.floor(Math.min(w / cols, (h - rows * title) / rows));
}

/** The arrangement among `choices` with the largest cells in a w × h box, keeping `current` unless another's are 5 % larger. */
export function bestArrangement(
  choices: readonly LabArrangement[],
  w: number,
  h: number,
  title: number,
  current?: LabArrangement,
): LabArrangement {
  // The first of equals wins; `current` is kept so that a layout whose room depends on its arrangement (the
  // text under the spheres wraps) settles rather than flips back and forth.
  let best = choices[0] ?? 'row';
  for (const a of choices) if (cellSide(a, w, h, title) > cellSide(best, w, h, title)) best = a;
  const kept = current && choices.includes(current) ? current : best;
  return cellSide(best, w, h, title) > 1.05 * cellSide(kept, w, h, title) ? best : kept;
}

/** Lays out arrangement `a` with cells of `cell` px and title bands of `title` px. */
export function arrangeLab(a: LabArrangement, cell: number, title: number): LabGrid {
  const { cols, rows, places } = SHAPES[a];
  const margin = Math.max(1, Math.round(cell * SPHERE_MARGIN));
  const band = cell + title;
  const box = (k: number, f: (x: number, y: number) => LabBox): LabBox => {
    const [col, row] = places[k] as [number, number];
    return f(Math.floor(col * cell), row * band);
  };
  const three = (f: (x: number, y: number) => LabBox): [LabBox, LabBox, LabBox] => [
    box(0, f),
    box(1, f),
    box(2, f),
  ];
  return {
    arrangement: a,
    cell,
    width: cols * cell,
    height: rows * band,
    heads: three((x, y) => ({ x, y, width: cell, height: title })),
    cells: three((x, y) => ({ x, y: y + title, width: cell, height: cell })),
    spheres: three((x, y) => ({
      x: x + margin,
      y: y + title + margin,
      width: cell - 2 * margin,
      height: cell - 2 * margin,
    })),
  };
}

/** The viewport position (x, y) ∈ [−1, 1]² in sphere `box` of canvas point (px, py), CSS px. */
export function viewportIn(box: LabBox, px: number, py: number): [number, number] {
  return [((px - box.x) / box.width) * 2 - 1, 1 - ((py - box.y) / box.height) * 2];
}
