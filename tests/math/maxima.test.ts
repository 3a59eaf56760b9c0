import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { errorSurface, maxPixelError } from '../../src/math/index.ts';
import { DEG, yReference } from './helpers.ts';

interface Extreme {
  value: number;
  phi: number;
  theta: number;
}

const clamp180 = (a: number) => Math.min(180, Math.max(0, a));

/** Pattern search: a 5×5 stencil of spacing h/2 around the best point so far, shrinking h each round. */
function refine(y: (phi: number, theta: number) => number, start: Extreme, sign: number): Extreme {
  let best = start,
    h = 1;
  for (let round = 0; round < 70; round++) {
    const c = best;
    for (let a = -2; a <= 2; a++) {
      for (let b = -2; b <= 2; b++) {
        const phi = clamp180(c.phi + (a * h) / 2),
          theta = clamp180(c.theta + (b * h) / 2);
        const v = y(phi, theta);
        if (sign * v > sign * best.value) best = { value: v, phi, theta };
      }
    }
    h *= 0.7;
  }
  return best;
}

/**
 * The extreme of Y with the largest magnitude over φ, θ ∈ [0°, 180°], by brute force: a 181×181 grid
 * (1° steps), then pattern-search refinement from the best few grid-local maxima and minima.
 */
function bruteForce(le: number, r: number, f: number, cutoff = false): Extreme {
  const y = (phi: number, theta: number) => yReference(le, phi, theta, r, f, cutoff);
  const n = 181;
  const grid = new Float64Array(n * n);
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) grid[j * n + i] = y(i, j);
  const candidates = (sign: number): Extreme[] => {
    const out: Extreme[] = [];
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const v = sign * (grid[j * n + i] as number);
        let isPeak = true;
        for (let dj = -1; dj <= 1 && isPeak; dj++) {
          for (let di = -1; di <= 1; di++) {
            const ii = i + di,
              jj = j + dj;
            if (ii < 0 || jj < 0 || ii >= n || jj >= n || (di === 0 && dj === 0)) continue;
            if (sign * (grid[jj * n + ii] as number) > v) {
              isPeak = false;
              break;
            }
          }
        }
        if (isPeak) out.push({ value: sign * v, phi: i, theta: j });
      }
    }
    return out.sort((a, b) => sign * b.value - sign * a.value).slice(0, 4);
  };
  let best: Extreme = { value: 0, phi: 0, theta: 0 };
  for (const sign of [1, -1]) {
    for (const c of candidates(sign)) {
      const e = refine(y, c, sign);
      if (Math.abs(e.value) > Math.abs(best.value)) best = e;
    }
  }
  return best;
}

describe('maxPixelError against a brute-force search over (φ, θ)', () => {
  // Table 3 entries (f = 4) and other exponents.
  const cases: [number, number, number][] = [
    [0, 10, 4],
    [30, 20, 4],
    [60, 40, 4],
    [90, 100, 4],
    [120, 200, 4],
    [150, 400, 4],
    [30, 400, 4],
    [150, 10, 4],
    [0, 400, 4],
    [60, 10, 2],
    [90, 20, 6],
    [120, 40, 4.5],
    [45, 5, 2],
    [10, 60, 6],
    [170, 10, 4],
    [100, 1, 4],
    [135, 3, 1],
    // r < 1: the coplanar minimum sits on the kink where R·E reaches 0 and (R·E)^r rises like a root.
    [0, 0.5, 2.5671542342896156],
    [30, 0.3, 4],
  ];
  for (const [le, r, f] of cases) {
    it(`[L,E] = ${le}°, r = ${r}, f = ${f}`, () => {
      const m = maxPixelError(le, r, f);
      const b = bruteForce(le, r, f);
      expect(Math.abs(b.value - m.value)).toBeLessThan(0.01);
      // In fact they agree to the searches' resolution (about 1e-11 observed).
      expect(Math.abs(b.value - m.value)).toBeLessThan(1e-6);
      // The reduction is exact, so a search over all normals never beats it (beyond rounding).
      expect(Math.abs(b.value)).toBeLessThanOrEqual(Math.abs(m.value) + 1e-9);
      expect(Math.sign(b.value)).toBe(Math.sign(m.value));
      // Y at the returned normal is the returned value, and the normal lies in the parameter range.
      expect(Math.abs(yReference(le, m.phiDeg, m.thetaDeg, r, f) - m.value)).toBeLessThan(1e-8);
      for (const a of [m.phiDeg, m.thetaDeg]) {
        expect(a).toBeGreaterThanOrEqual(0);
        expect(a).toBeLessThanOrEqual(180);
      }
    });
  }
});

describe('maxPixelError where the meridian peaks at small p (a small f)', () => {
  it('matches a dense scan of Y along the meridian through H (a search in w = p^m alone misses it)', () => {
    const [le, r, f] = [179, 20, 0.3];
    const m = maxPixelError(le, r, f);
    let best = -Infinity;
    for (let k = 0; k <= 900_000; k++) best = Math.max(best, yReference(le, 90 - le / 2, k / 10_000, r, f));
    expect(m.phiDeg).toBeCloseTo(90 - le / 2, 12);
    expect(Math.abs(m.value - best)).toBeLessThan(1e-6);
    expect(Math.abs(yReference(le, m.phiDeg, m.thetaDeg, r, f) - m.value)).toBeLessThan(1e-8);
  });
});

describe('maxPixelError with the N·L cut-off, against a brute-force search of the zeroed Y', () => {
  // Without the cut-off these cases' extreme is the coplanar minimum at N·L ≤ 0 (ν ≥ 90° − [L,E]/2).
  const cases: [number, number, number][] = [
    [90, 0.5, 4],
    [100, 1, 1],
    [120, 1, 2],
    [150, 0.5, 4],
    [170, 2, 1],
    // The plane's search ends at p = sin β, where ν rounds to just below 90° − β: L's side is drawn.
    [95, 1, 1],
    [104, 1, 1],
    // The meridian's peak at small p (near the pole, which the cut-off zeroes).
    [175, 60, 0.05],
    // and cases where it changes nothing.
    [90, 10, 4],
    [30, 1, 1],
    [150, 40, 4],
  ];
  for (const [le, r, f] of cases) {
    it(`[L,E] = ${le}°, r = ${r}, f = ${f}`, () => {
      const m = maxPixelError(le, r, f, true);
      const b = bruteForce(le, r, f, true);
      expect(Math.abs(b.value - m.value)).toBeLessThan(1e-6);
      // The returned normal is drawn (N·L > 0) and carries the value.
      expect(Math.abs(yReference(le, m.phiDeg, m.thetaDeg, r, f, true) - m.value)).toBeLessThan(1e-6);
      // Where the cut-off leaves the plain extreme drawn, it is that extreme; else a smaller one.
      const plain = maxPixelError(le, r, f);
      if (Math.abs(yReference(le, plain.phiDeg, plain.thetaDeg, r, f, true) - plain.value) < 1e-9)
        expect(m.value).toBeCloseTo(plain.value, 9);
      else expect(Math.abs(m.value)).toBeLessThanOrEqual(Math.abs(plain.value) + 1e-9);
    });
  }

  it('is 0 at [L,E] = 180°, where the cut-off zeroes every normal (N·L = −N·E ≤ 0)', () => {
    expect(maxPixelError(180, 10, 4, true).value).toBe(0);
  });
});

describe('maxPixelError against closed forms', () => {
  it('[L,E] = 90°: on the meridian Y = 255(u − u^{f/2}) with u = p^{2r}, maximal at u = (2/f)^{2/(f−2)}', () => {
    for (const f of [3, 4, 4.5, 6, 8]) {
      const u = Math.pow(2 / f, 2 / (f - 2));
      const want = 255 * (u - Math.pow(u, f / 2));
      for (const r of [1, 10, 37, 400, 1e4]) {
        if (f === 3 && r === 1) continue; // the coplanar minimum wins there (next test)
        const m = maxPixelError(90, r, f);
        expect(Math.abs(m.value - want)).toBeLessThan(1e-8);
        expect(m.phiDeg).toBeCloseTo(45, 12);
        // The normal: p = sin θ with p^{2r} = u.
        expect(Math.abs(Math.sin(m.thetaDeg * DEG) - Math.pow(u, 1 / (2 * r)))).toBeLessThan(1e-6);
      }
    }
    // f = 4: 255/4 for every r.
    expect(maxPixelError(90, 300).value).toBeCloseTo(255 / 4, 10);
  });

  it('[L,E] = 90°, r = 1, f = 3: the coplanar extreme 255((2p² − 1)⁺ − p³) wins, −255/2^{3/2} at p = 1/√2', () => {
    // Its derivative p(4 − 3p) > 0 on [1/√2, 1] and −p³ falls below 1/√2: the minimum is at the kink.
    const m = maxPixelError(90, 1, 3);
    expect(Math.abs(m.value + 255 / Math.pow(2, 1.5))).toBeLessThan(1e-6);
    expect(m.thetaDeg).toBe(90);
    expect(Math.abs(m.phiDeg - 90)).toBeLessThan(1e-3);
    // and it beats the meridian maximum 255(u − u^{3/2}) = 37.78 in magnitude
    expect(Math.abs(m.value)).toBeGreaterThan(255 * (4 / 9 - Math.pow(4 / 9, 1.5)));
  });

  it('[L,E] = 180° returns the limit 255 at N = [0, 1, 0]', () => {
    for (const r of [0.5, 1, 10, 400, 1e4]) {
      for (const f of [1, 4, 6.5]) {
        const m = maxPixelError(180, r, f);
        expect(m.value).toBeCloseTo(255, 12);
        expect(m.thetaDeg).toBeCloseTo(0, 10);
        expect(yReference(180, m.phiDeg, m.thetaDeg, r, f)).toBeCloseTo(255, 10);
      }
    }
  });

  it('r < 1: the coplanar extreme on the kink R·E = 0 (p = 1/√2) is found to full precision', () => {
    // There Y = −255·p^{fr} = −255·2^{−fr/2}; just past it, (2p² − 1)^r climbs with infinite slope, so a
    // bracket midpoint a few ulps to the right would be 1e−5 too high (a bug fixed in argmaxP).
    for (const [le, r, f] of [
      [0, 0.5, 2.5671542342896156],
      [0, 0.1, 4],
      [45, 0.3, 4],
      [90, 0.1, 4],
    ] as [number, number, number][]) {
      const m = maxPixelError(le, r, f);
      expect(Math.abs(m.value + 255 * Math.pow(2, (-f * r) / 2))).toBeLessThan(1e-9);
      expect(Math.abs(m.phiDeg - (90 - le / 2 + 45))).toBeLessThan(1e-6);
    }
  });

  it('r = 0 (both models constant 1) returns 0', () => {
    for (const le of [0, 45, 90, 179, 180]) {
      for (const f of [0, 4, 7.5]) expect(maxPixelError(le, 0, f).value).toBe(0);
    }
  });

  it('[L,E] = 0°, r = 1e4: the coplanar minimum of 255(cos^r ρ − cos^{4r}(ρ/2)) from a dense 1-D scan', () => {
    const r = 1e4;
    let best = 0;
    for (let k = 0; k <= 100000; k++) {
      const rho = (5 * k) / 100000; // the extreme lies well within 5° for r = 1e4
      const v = 255 * (Math.pow(Math.cos(rho * DEG), r) - Math.pow(Math.cos((rho / 2) * DEG), 4 * r));
      if (v < best) best = v;
    }
    const m = maxPixelError(0, r);
    expect(m.value).toBeLessThan(0);
    expect(Math.abs(m.value - best)).toBeLessThan(1e-6);
    expect(m.value).toBeLessThanOrEqual(best + 1e-9);
    expect(m.thetaDeg).toBe(90);
    expect(Math.abs(yReference(0, m.phiDeg, m.thetaDeg, r, 4) - m.value)).toBeLessThan(1e-8);
  });

  it('no sample of an error surface exceeds its maximum (random [L,E], r, f)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 179.9, noNaN: true }),
        fc.double({ min: 0.05, max: 200, noNaN: true }),
        fc.double({ min: 1, max: 8, noNaN: true }),
        (le, r, f) => {
          const m = maxPixelError(le, r, f);
          const { z } = errorSurface({ leDeg: le, r, f, nPhi: 61, nTheta: 61 });
          let big = 0;
          for (const v of z) big = Math.max(big, Math.abs(v));
          expect(big).toBeLessThanOrEqual(Math.abs(m.value) * (1 + 2 ** -23) + 1e-9);
        },
      ),
      { numRuns: 40 },
    );
  });
});

describe('maxPixelError input checks', () => {
  it('throws a RangeError for NaN, negative or out-of-range [L,E], r, f', () => {
    for (const [le, r, f] of [
      [NaN, 10, 4],
      [-1, 10, 4],
      [180.001, 10, 4],
      [90, -1, 4],
      [90, NaN, 4],
      [90, Infinity, 4],
      [90, 10, -1],
      [90, 10, NaN],
    ] as [number, number, number][]) {
      expect(() => maxPixelError(le, r, f)).toThrow(RangeError);
    }
    expect(() => maxPixelError(200, 10)).toThrow(/le must be in/);
  });
});
