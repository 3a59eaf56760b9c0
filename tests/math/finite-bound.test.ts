/**
 * finiteBound against Y from first principles: at normals within delta of the bound's centre, |Y| never
 * exceeds it, for eyes and lights near and far, centres near the highlight (where the second-order terms
 * decide) and anywhere, and radii from a hundredth of a lobe to tens of degrees.
 */
import { describe, expect, it } from 'vitest';
import { finiteBound, type BoundScene } from '../../src/math/finite-bound.ts';
import { halfSteps, powZeroBelow } from '../../src/math/models.ts';
import { cross3, norm3 } from './helpers.ts';
import { dot, lightDir, sub, unit, yFromVectors, type V } from './first-principles.ts';

/** A deterministic generator of numbers in [0, 1). */
function lcg(seed: number): () => number {
  let x = seed >>> 0;
  return () => (x = (Math.imul(x, 1664525) + 1013904223) >>> 0) / 2 ** 32;
}

/** The bound's scene for [L,E], r, f and the distances (Infinity: at infinity). */
function scene(
  leDeg: number,
  r: number,
  f: number,
  eyeDist: number,
  lightDist: number,
  cutoff: boolean,
): BoundScene {
  const [ldx, , ldz] = lightDir(leDeg);
  return {
    r,
    n: f * r,
    cutoff,
    eyeInf: eyeDist === Infinity,
    eyeDist,
    lightInf: lightDist === Infinity,
    lightDist,
    ldx,
    ldz,
    reZero: powZeroBelow(r),
    nhZero: powZeroBelow(f * r),
    twoR: halfSteps(r),
  };
}

/** Y at the normal N from first principles: 0 where the eye does not see N, or (cut-off) N·L ≤ 0. */
function yAt(s: BoundScene, N: V): number {
  const E: V = s.eyeInf ? [0, 0, 1] : unit(sub([0, 0, s.eyeDist], N));
  const L: V = s.lightInf ? [s.ldx, 0, s.ldz] : unit(sub([s.lightDist * s.ldx, 0, s.lightDist * s.ldz], N));
  if (dot(E, N) < 0 || (s.cutoff && dot(N, L) <= 0)) return 0;
  return yFromVectors(L, N, E, s.r, s.n / s.r);
}

/** The normal t radians from the unit N0 along the tangent direction at angle a. */
function along(N0: V, a: number, t: number): V {
  const helper: V = Math.abs(N0[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const u = unit(cross3(N0, helper)),
    w = cross3(N0, u);
  const T = [0, 1, 2].map((k) => Math.cos(a) * u[k]! + Math.sin(a) * w[k]!);
  return unit([0, 1, 2].map((k) => Math.cos(t) * N0[k]! + Math.sin(t) * T[k]!));
}

/**
 * The largest |Y| over 48 normals within delta of N0 (half on the circle of radius delta, half inside it),
 * and how many of them had N_z ≥ 0 (the others, which no eye sees, are skipped).
 */
function largestNear(
  s: BoundScene,
  N0: V,
  delta: number,
  rand: () => number,
): { largest: number; sampled: number } {
  let largest = 0,
    sampled = 0;
  for (let k = 0; k < 48; k++) {
    const N = along(N0, 2 * Math.PI * rand(), delta * (k < 24 ? 1 : rand()));
    if (N[2] < 0) continue;
    largest = Math.max(largest, Math.abs(yAt(s, N)));
    sampled++;
  }
  return { largest, sampled };
}

/** A unit normal with N_z ≥ 0 close to where R·E or N·H peaks for the scene (the bisector of L and E seen from the centre). */
function nearPeak(s: BoundScene, rand: () => number, spread: number): V {
  const L: V = [s.ldx, 0, s.ldz];
  const H = unit([L[0], L[1], L[2] + 1]);
  const N = along(norm3(H) > 0 ? H : [0, 0, 1], 2 * Math.PI * rand(), spread * rand());
  return N[2] >= 0 ? N : [N[0], N[1], -N[2]];
}

describe('finiteBound', () => {
  it('is at least |Y| at every normal within delta of its centre (eyes and lights from 1.2 to infinity, r to 1000)', () => {
    const rand = lcg(7);
    let checked = 0,
      tight = 0;
    for (const leDeg of [0, 60, 120, 170, 179])
      for (const [eye, light] of [
        [1.2, Infinity],
        [1.5, Infinity],
        [5, Infinity],
        [Infinity, 1.5],
        [2, 3],
        [20, 20],
      ] as const)
        for (const [r, f] of [
          [1, 4],
          [60, 4],
          [1000, 16],
          [1000, 0.5],
        ] as const) {
          const s = scene(leDeg, r, f, eye, light, checked % 3 === 0);
          for (let c = 0; c < 12; c++) {
            const delta = 10 ** (-4 + 3.5 * rand());
            const N0 = c < 8 ? nearPeak(s, rand, 0.3) : nearPeak(s, rand, 1.5);
            const b = finiteBound(s, N0[0], N0[1], N0[2], delta);
            const { largest, sampled } = largestNear(s, N0, delta, rand);
            checked += sampled;
            expect(largest, JSON.stringify({ leDeg, eye, light, r, f, N0, delta })).toBeLessThanOrEqual(
              b * (1 + 1e-9) + 1e-9,
            );
            if (largest > 1 && largest > 0.5 * b) tight++;
          }
        }
    // Not vacuous: the samples reach |Y| > 1 and at least half the bound in many of the squares.
    expect(checked).toBeGreaterThan(20_000);
    expect(tight).toBeGreaterThan(100);
  });

  it('holds near the rim with the light behind the sphere, where R·E is largest on the rim and grows past it', () => {
    // The case the bound over the seen normals (N·E ≥ 0) is for: centres within a few degrees of the
    // silhouette, [L,E] up to 180°, the samples on both sides of it (those the eye cannot see count as 0, or,
    // with N_z < 0, are skipped).
    const rand = lcg(11);
    let checked = 0,
      tight = 0;
    for (const leDeg of [150, 170, 179, 179.9, 180])
      for (const [eye, light] of [
        [Infinity, 3],
        [Infinity, 10],
        [Infinity, 50],
        [20, 10],
        [5, Infinity],
      ] as const)
        for (const [r, f] of [
          [10, 4],
          [1000, 16],
        ] as const) {
          const s = scene(leDeg, r, f, eye, light, false);
          const rimZ = eye === Infinity ? 0 : 1 / eye;
          for (let c = 0; c < 16; c++) {
            const delta = 10 ** (-3.5 + 2.5 * rand());
            // A normal at N_z = rimZ + a few hundredths, at a random azimuth round the z axis.
            const nz = rimZ + 0.05 * rand() ** 2,
              a = 2 * Math.PI * rand(),
              t = Math.sqrt(1 - nz * nz);
            const N0: V = [t * Math.cos(a), t * Math.sin(a), nz];
            const b = finiteBound(s, N0[0], N0[1], N0[2], delta);
            const { largest, sampled } = largestNear(s, N0, delta, rand);
            checked += sampled;
            expect(largest, JSON.stringify({ leDeg, eye, light, r, f, N0, delta })).toBeLessThanOrEqual(
              b * (1 + 1e-9) + 1e-9,
            );
            if (largest > 1 && largest > 0.8 * b) tight++;
          }
        }
    expect(checked).toBeGreaterThan(10_000);
    expect(tight).toBeGreaterThan(50);
  });
});
