import { describe, expect, it } from 'vitest';
import {
  beckmannD,
  compareToReference,
  cookTorrance,
  cookTorranceG,
  type Vec3,
} from '../../src/math/index.ts';

const throwsNaming = (fn: () => unknown, name: string) => {
  expect(fn).toThrow(RangeError);
  expect(fn).toThrow(new RegExp(`^${name} `));
};

describe('no silent NaN from the physically based lobes', () => {
  it('compareToReference at [L,E] = 180° with the cut-off (every lobe zero) is a RangeError naming le', () => {
    throwsNaming(() => compareToReference({ leDeg: 180, r: 10, cutoff: true }), 'le');
    // Without the cut-off, or just below 180°, the comparison is defined and finite.
    for (const c of [
      compareToReference({ leDeg: 180, r: 10 }),
      compareToReference({ leDeg: 179.9, r: 10, cutoff: true }),
    ]) {
      for (const v of [c.ratio, c.re.relL2, c.nh.relL2, c.re.rms, c.nh.rms])
        expect(Number.isFinite(v)).toBe(true);
    }
  });

  it('beckmannD: a roughness whose square underflows is a RangeError naming alpha; tiny valid ones are finite', () => {
    throwsNaming(() => beckmannD(1, 1e-200), 'alpha');
    throwsNaming(() => beckmannD(0.5, 1e-160), 'alpha');
    // The smallest accepted α: the peak 1/(πα²) is finite, and off the peak D underflows to 0, not NaN.
    expect(beckmannD(1, 1e-150)).toBeCloseTo(1 / (Math.PI * 1e-300), -290);
    expect(Number.isFinite(beckmannD(1, 1e-150))).toBe(true);
    expect(beckmannD(0.999, 1e-150)).toBe(0);
  });

  it('cookTorranceG with a NaN or infinite argument is a RangeError naming it', () => {
    throwsNaming(() => cookTorranceG(NaN, 1, 1, 1), 'nh');
    throwsNaming(() => cookTorranceG(1, NaN, 1, 1), 'ne');
    throwsNaming(() => cookTorranceG(1, 1, Infinity, 1), 'nl');
    throwsNaming(() => cookTorranceG(1, 1, 1, NaN), 'eh');
    expect(cookTorranceG(1, 1, 1, 1)).toBe(1);
  });

  it('cookTorrance with a NaN or infinite vector component is a RangeError naming the vector', () => {
    const ok: Vec3 = [0, 0, 1];
    throwsNaming(() => cookTorrance([NaN, 0, 1], ok, ok, 0.5), 'L');
    throwsNaming(() => cookTorrance(ok, [0, Infinity, 1], ok, 0.5), 'N');
    throwsNaming(() => cookTorrance(ok, ok, [0, 0, NaN], 0.5), 'E');
    expect(cookTorrance(ok, ok, ok, 0.5)).toBeCloseTo(1 / (4 * Math.PI * 0.25), 12);
  });
});
