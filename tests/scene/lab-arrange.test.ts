/**
 * The lab's arrangement (src/scene/lab-arrange.ts): the shape that holds the largest spheres, each sphere
 * inside its cell with a margin, no two cells overlapping, and an arrangement kept unless another is clearly
 * better.
 */
import { describe, expect, it } from 'vitest';
import {
  arrangeLab,
  bestArrangement,
  cellSide,
  viewportIn,
  type LabArrangement,
  type LabBox,
} from '../../src/scene/lab-arrange.ts';

const ALL: readonly LabArrangement[] = ['row', 'triangle', 'column'];

const overlap = (a: LabBox, b: LabBox) =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

describe('the lab’s arrangement', () => {
  it('is a row in a wide box, two over one in a 4:3 box, a column in a tall one', () => {
    expect(bestArrangement(ALL, 1200, 300, 20)).toBe('row');
    expect(bestArrangement(ALL, 800, 600, 20)).toBe('triangle');
    expect(bestArrangement(ALL, 300, 1000, 20)).toBe('column');
  });

  it('gives the largest cells among the choices', () => {
    for (const [w, h] of [
      [1600, 400],
      [640, 480],
      [500, 500],
      [240, 900],
    ] as const) {
      const best = bestArrangement(ALL, w, h, 24);
      for (const a of ALL) expect(cellSide(best, w, h, 24)).toBeGreaterThanOrEqual(cellSide(a, w, h, 24));
    }
  });

  it('keeps the current arrangement unless another’s cells are 5 % larger', () => {
    // A box where the triangle's cells (310 px) are a little larger than the row's (300 px).
    const [w, h] = [900, 660];
    expect(cellSide('triangle', w, h, 20)).toBeGreaterThan(cellSide('row', w, h, 20));
    expect(cellSide('triangle', w, h, 20)).toBeLessThan(1.05 * cellSide('row', w, h, 20));
    expect(bestArrangement(ALL, w, h, 20, 'row')).toBe('row');
    expect(bestArrangement(ALL, w, h, 20)).toBe('triangle');
  });

  it('puts each sphere inside its cell with a margin, its title over it, within the canvas', () => {
    for (const a of ALL)
      for (const cell of [60, 133, 400]) {
        const g = arrangeLab(a, cell, 21);
        g.cells.forEach((c, k) => {
          const s = g.spheres[k] as LabBox;
          const head = g.heads[k] as LabBox;
          expect(s.width).toBe(s.height);
          expect(s.x).toBeGreaterThan(c.x);
          expect(s.y).toBeGreaterThan(c.y);
          expect(s.x + s.width).toBeLessThan(c.x + c.width);
          expect(s.y + s.height).toBeLessThan(c.y + c.height);
          expect(head.y + head.height).toBe(c.y);
          expect(c.x + c.width).toBeLessThanOrEqual(g.width);
          expect(c.y + c.height).toBeLessThanOrEqual(g.height);
          g.cells.forEach((o, j) => j !== k && expect(overlap(c, o)).toBe(false));
        });
      }
  });

  it('maps a sphere box’s corners and centre to the viewport’s', () => {
    const box = { x: 10, y: 20, width: 100, height: 100 };
    expect(viewportIn(box, 10, 20)).toEqual([-1, 1]);
    expect(viewportIn(box, 60, 70)).toEqual([0, 0]);
    expect(viewportIn(box, 110, 120)).toEqual([1, -1]);
  });
});
