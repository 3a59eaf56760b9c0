/** Figure 3's two arrangements: every image in its own cell inside the canvas, the panels a half cell apart. */
import { describe, expect, it } from 'vitest';
import {
  canvasCells,
  cellOrigin,
  EXPONENTS,
  MODELS,
  SHAPES,
  type QuadricsLayout,
} from '../../src/scene/quadrics-frame.ts';

const COLUMNS = MODELS.length * EXPONENTS.length;

describe.each<QuadricsLayout>(['wide', 'tall'])('the %s layout', (layout) => {
  const cells = Array.from({ length: COLUMNS }, (_, k) => SHAPES.map((_, s) => cellOrigin(layout, k, s)));

  it('puts the 24 images in distinct cells inside the canvas', () => {
    const { across, down } = canvasCells(layout);
    const seen = new Set(cells.flat().map(([x, y]) => `${x},${y}`));
    expect(seen.size).toBe(COLUMNS * SHAPES.length);
    for (const [x, y] of cells.flat()) {
      expect(x).toBeGreaterThanOrEqual(0);
      expect(y).toBeGreaterThanOrEqual(0);
      expect(x + 1).toBeLessThanOrEqual(across);
      expect(y + 1).toBeLessThanOrEqual(down);
    }
  });

  it('leaves a half-cell gap between the R.E panel and the N.H panel', () => {
    const xs = (p: number) =>
      cells
        .slice(p * EXPONENTS.length, (p + 1) * EXPONENTS.length)
        .flat()
        .map(([x]) => x);
    expect(Math.min(...xs(1)) - (Math.max(...xs(0)) + 1)).toBe(0.5);
  });
});

describe('the two layouts', () => {
  it('are each other’s transpose within a panel: exponent and shape swap axes', () => {
    for (let k = 0; k < COLUMNS; k++)
      SHAPES.forEach((_, s) => {
        const [wx, wy] = cellOrigin('wide', k, s);
        const [tx, ty] = cellOrigin('tall', k, s);
        const panel = Math.floor(k / EXPONENTS.length);
        expect([wx - panel * (EXPONENTS.length + 0.5), wy]).toEqual([ty, tx - panel * (SHAPES.length + 0.5)]);
      });
  });

  it('give the paper’s wide canvas 8.5 × 3 cells and its transpose 6.5 × 4', () => {
    expect(canvasCells('wide')).toEqual({ across: 8.5, down: 3 });
    expect(canvasCells('tall')).toEqual({ across: 6.5, down: 4 });
  });
});
