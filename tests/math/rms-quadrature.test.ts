/**
 * The RMS quadrature: rmsSlopes' S against the nodes summed with an exp per node, its derivatives against
 * central differences, and (R·E)^r by squaring against clampedPow.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { negligibleBelow } from '../../src/math/hemisphere.ts';
import { rmsNodes, rmsOnNodes, rmsSlopes, type RmsNodes } from '../../src/math/rms-quadrature.ts';

/** ∫ Y² dΩ on the nodes with (N·H)^n = exp(n·log N·H) at each node (0 below 1e-30), not rmsSlopes' products. */
function sumPerNode(q: RmsNodes, n: number): number {
  const logCut = Math.log(negligibleBelow(n));
  let s = 0;
  for (let k = 0; k < q.w.length; k++) {
    const lam = q.logNh[k] as number,
      y = (q.a[k] as number) - (lam <= logCut ? 0 : 255 * Math.exp(n * lam));
    s += (q.w[k] as number) * y * y;
  }
  return s;
}

describe('rmsSlopes', () => {
  it('gives S (an exp per node, 1e-12; = 2π·RMS²) and its first three derivatives in log f (central differences, 1e-5 relative)', () => {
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
        const at = rmsSlopes(q, r * Math.exp(x)),
          up = rmsSlopes(q, r * Math.exp(x + h)),
          down = rmsSlopes(q, r * Math.exp(x - h));
        const close = (got: number, want: number, what: string) =>
          expect(Math.abs(got - want), `${what} at [L,E] ${le}, r ${r}, f ${f}`).toBeLessThanOrEqual(
            1e-5 * Math.max(Math.abs(want), 1e-3 * at.s),
          );
        const exact = sumPerNode(q, r * Math.exp(x));
        expect(Math.abs(at.s - exact), `S at [L,E] ${le}, r ${r}, f ${f}`).toBeLessThanOrEqual(1e-12 * exact);
        close(at.s, 2 * Math.PI * rmsOnNodes(q, f * r) ** 2, 'S');
        close(at.ds, (up.s - down.s) / (2 * h), "S'");
        close(at.d2s, (up.ds - down.ds) / (2 * h), "S''");
        close(at.d3s, (up.d2s - down.d2s) / (2 * h), "S'''");
      }
    }
  });
});

describe('rmsNodes: (R·E)^r by squaring for r in steps of ½', () => {
  it('gives the RMS that clampedPow gives next to it (r and r + 1e-9, 1e-7 relative)', () => {
    // r = k/2 takes its power by repeated squaring (and √x for odd k); r + 1e-9 takes clampedPow's log and
    // exp. The RMS is continuous in r, so the two agree unless the squaring is wrong.
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 180, noNaN: true }),
        fc.integer({ min: 1, max: 2000 }),
        fc.double({ min: 0.25, max: 16, noNaN: true }),
        (le, k, f) => {
          const r = k / 2,
            n = f * r;
          const exact = rmsOnNodes(rmsNodes(le, r, n), n),
            near = rmsOnNodes(rmsNodes(le, r + 1e-9, n), n);
          expect(Math.abs(exact - near)).toBeLessThanOrEqual(1e-7 * Math.max(near, 1e-6));
        },
      ),
      { numRuns: 60, seed: 20261222 },
    );
  });
});
