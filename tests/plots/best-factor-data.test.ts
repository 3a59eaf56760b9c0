import { describe, expect, it } from 'vitest';
import { bestFactor, bestFactorLimit, maxPixelError } from '../../src/math/index.ts';
import {
  bestFactorAt,
  bestFactorCurve,
  BEST_F_RS,
  LE_SAMPLES,
  limitCurve,
} from '../../src/plots/best-factor-data.ts';

describe('best-factor figure data', () => {
  it('samples [L,E] at 37 points from 0° to 180° and draws r = 10, 40, 200', () => {
    expect(LE_SAMPLES).toHaveLength(37);
    expect(LE_SAMPLES[0]).toBe(0);
    expect(LE_SAMPLES.at(-1)).toBe(180);
    expect(BEST_F_RS).toEqual([10, 40, 200]);
  });

  it('a curve is bestFactor and |maxPixelError(f = 4)| at each [L,E]', () => {
    const les = [0, 45, 90, 135, 170, 180];
    const c = bestFactorCurve(40, les);
    expect(c.le).toEqual(les);
    les.forEach((le, k) => {
      const b = bestFactor(le, 40);
      expect(c.f[k]).toBe(b.f);
      expect(c.fHigh[k]).toBe(b.fHigh);
      expect(c.error[k]).toBe(b.error);
      expect(c.errorF4[k]).toBe(Math.abs(maxPixelError(le, 40, 4).value));
    });
    // f* never leaves more error than the paper's f = 4.
    c.error.forEach((e, k) => expect(e).toBeLessThanOrEqual((c.errorF4[k] as number) + 1e-9));
  });

  it('the state point matches bestFactor; r = 0 gives no error and no NaN', () => {
    expect(bestFactorAt(90, 10).f).toBe(bestFactor(90, 10).f);
    const z = bestFactorAt(90, 0);
    expect(Object.values(z).every(Number.isFinite)).toBe(true);
    expect(z.error).toBe(0);
  });

  it('the limit curve is 4cos([L,E]/2): 4 at 0°, 2 at 120°, 0 at 180°', () => {
    const l = limitCurve();
    expect(l.le).toHaveLength(181);
    expect(l.f[0]).toBe(4);
    expect(l.f[120]).toBeCloseTo(2, 12);
    expect(l.f[180]).toBeCloseTo(0, 12);
    l.le.forEach((le, k) => expect(l.error[k]).toBe(bestFactorLimit(le).error));
  });
});
