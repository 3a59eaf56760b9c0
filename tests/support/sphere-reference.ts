/**
 * The exact sphere's expected pixels from the math module, for the WebGL sphere's browser test and the CPU
 * sphere's unit test: the RGB of a pixel centre's normal, and how an image compares with it.
 */
import {
  blinnSpecular,
  EYE,
  halfVectorInFrame,
  lightInFrame,
  nhDot,
  phongSpecular,
  pixelError,
  reDot,
  vec3,
} from '../../src/math/index.ts';
import { divergingColour } from '../../src/shaders/colormap.ts';
import { pixelNormal, type Pixels } from './pixels.ts';

export interface Case {
  model: 're' | 'nh' | 'error';
  le: number;
  r: number;
  f: number;
  nl: boolean;
  size: number;
}

/** The expected RGB of a pixel centre's normal N, from the math module. */
export function expected(c: Case, N: [number, number, number]): [number, number, number] {
  const L = lightInFrame([0, 0, 0], c.le);
  const nl = vec3.dot(N, L);
  const re = reDot(L, N, EYE);
  // At [L,E] = 180° nhDot is undefined (L = −E): the frame's limit H = [−1, 0, 0] is the figure's.
  const nh = c.le < 180 ? nhDot(L, N, EYE) : vec3.dot(N, halfVectorInFrame([0, 0, 0], c.le));
  if (c.model === 'error') return divergingColour(pixelError(re, nh, c.r, c.f, nl, c.nl));
  const v =
    255 * (c.model === 're' ? phongSpecular(re, c.r, nl, c.nl) : blinnSpecular(nh, c.f * c.r, nl, c.nl));
  return [v, v, v];
}

/** Compares an image with the math module: the share of inside pixels within `tol` levels, and more. */
export function compare(c: Case, px: Pixels, tol: number) {
  let inside = 0,
    good = 0,
    worst = 0,
    outsideLit = 0,
    brightest = -1,
    brightestX = 0;
  for (let j = 0; j < c.size; j++) {
    for (let i = 0; i < c.size; i++) {
      const k = 4 * (j * c.size + i);
      const got = [px.data[k] as number, px.data[k + 1] as number, px.data[k + 2] as number];
      const N = pixelNormal(i, j, c.size);
      if (!N) {
        if (got.some((v) => v !== 0)) outsideLit++;
        continue;
      }
      inside++;
      const want = expected(c, N);
      const d = Math.max(...want.map((w, ch) => Math.abs((got[ch] as number) - w)));
      worst = Math.max(worst, d);
      if (d <= tol) good++;
      if ((got[0] as number) > brightest) {
        brightest = got[0] as number;
        brightestX = N[0];
      }
    }
  }
  return { inside, share: good / inside, worst, outsideLit, brightest, brightestX };
}

/** The settings both tests draw. */
export const CASES: Case[] = [
  { model: 're', le: 90, r: 10, f: 4, nl: false, size: 256 },
  { model: 're', le: 0, r: 50, f: 4, nl: false, size: 128 },
  { model: 're', le: 160, r: 10, f: 4, nl: true, size: 128 },
  { model: 're', le: 135, r: 10, f: 4, nl: false, size: 128 },
  { model: 'nh', le: 90, r: 10, f: 4, nl: false, size: 256 },
  { model: 'nh', le: 0, r: 10, f: 1, nl: false, size: 128 },
  { model: 'nh', le: 160, r: 50, f: 4, nl: true, size: 128 },
  { model: 'nh', le: 90, r: 50, f: 1, nl: true, size: 128 },
  { model: 'nh', le: 180, r: 10, f: 4, nl: false, size: 128 },
];
