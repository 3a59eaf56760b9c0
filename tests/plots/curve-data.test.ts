import { describe, expect, it } from 'vitest';
import { coplanarPixelError, PAPER_AXES, requiredF } from '../../src/math/index.ts';
import { fCurve, rhoTowards90, table2Curves } from '../../src/plots/curve-data.ts';

describe('curve data', () => {
  it('samples ρ from 0° up to just short of 90°, increasing', () => {
    const x = rhoTowards90(50);
    expect(x[0]).toBe(0);
    expect(x.at(-1)).toBeCloseTo(89.91, 10);
    for (let k = 1; k < x.length; k++) expect(x[k]).toBeGreaterThan(x[k - 1] as number);
  });

  it('Table 1 as a curve: requiredF at every sample, the paper’s points beside', () => {
    const c = fCurve(40);
    c.x.forEach((rho, k) => expect(c.y[k]).toBe(requiredF(rho)));
    expect(c.y.every(Number.isFinite)).toBe(true);
    expect(c.paperX).toEqual([...PAPER_AXES.table1Rho]);
    expect(c.paperY[0]).toBe(4.0038);
  });

  it('Table 2 as curves: eq. 6 for each r over 0°–90°, with the paper’s column for that r', () => {
    const curves = table2Curves(4, 10);
    expect(curves.map((c) => c.r)).toEqual([...PAPER_AXES.table2R]);
    const c = curves[1];
    expect(c?.x).toEqual([0, 10, 20, 30, 40, 50, 60, 70, 80, 90]);
    expect(c?.y[3]).toBe(coplanarPixelError(30, 10, 4));
    expect(c?.paperX).toEqual([...PAPER_AXES.table2Rho]);
    expect(c?.paperY[1]).toBe(1.33);
  });
});
