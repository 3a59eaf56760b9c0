/** rmsSlopes: ∫ Y² dΩ on the quadrature's nodes and its derivatives in log f, against central differences. */
import { describe, expect, it } from 'vitest';
import { rmsNodes, rmsOnNodes, rmsSlopes } from '../../src/math/rms-quadrature.ts';

describe('rmsSlopes', () => {
  it('gives S = 2π·RMS² and its first three derivatives in log f (central differences, 1e-5 relative)', () => {
    for (const [le, r] of [
      [0, 10],
      [90, 3],
      [150, 40],
      [179, 10],
      [120, 1000],
    ] as const) {
      const q = rmsNodes(le, r, 16 * r, r / 16);
      for (const f of [0.5, 1, 3.7]) {
        const x = Math.log(f),
          h = 1e-4;
        const at = rmsSlopes(q, r, x),
          up = rmsSlopes(q, r, x + h),
          down = rmsSlopes(q, r, x - h);
        const close = (got: number, want: number, what: string) =>
          expect(Math.abs(got - want), `${what} at [L,E] ${le}, r ${r}, f ${f}`).toBeLessThanOrEqual(
            1e-5 * Math.max(Math.abs(want), 1e-3 * at.s),
          );
        close(at.s, 2 * Math.PI * rmsOnNodes(q, f * r) ** 2, 'S');
        close(at.ds, (up.s - down.s) / (2 * h), "S'");
        close(at.d2s, (up.ds - down.ds) / (2 * h), "S''");
        close(at.d3s, (up.d2s - down.d2s) / (2 * h), "S'''");
      }
    }
  });
});
