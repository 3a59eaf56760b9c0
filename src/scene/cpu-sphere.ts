/**
 * The sphere views drawn on the CPU from the math module, for browsers without WebGL 2: specularColour
 * mirrors the GLSL chunk of the same name (chunks/specular-colour.glsl.ts) for the paper's three models,
 * and drawSphere fills an RGBA image as the exact sphere's shader (sphere-material.ts) fills its canvas.
 * No DOM and no three.js: the unit tests check it against the math module pixel by pixel.
 */
import type { ReadonlyVec3 } from '../math/index.ts';
import { divergingColour } from '../shaders/colormap.ts';
import type { SpecularSettings } from '../shaders/specular-uniforms.ts';
import { writeRgb } from './cpu-mesh.ts';
import { litPoint, paperPixels } from './lit-point.ts';
import { sphereHit } from './sphere-hit.ts';

/** The models the CPU draws: the paper's R.E, N.H (n = f·r) and their signed error. */
export type CpuModel = 're' | 'nh' | 'error';

/** specularColour of chunks/specular-colour.glsl.ts (MODELs 0–2), as sRGB bytes: 255 × the term, or the colour of Figure 5's Y = 255((R·E)^r − (N·H)^{fr}). */
export function specularColour(
  P: ReadonlyVec3,
  N: ReadonlyVec3,
  E: ReadonlyVec3,
  s: SpecularSettings,
  model: CpuModel,
): readonly [number, number, number] {
  const px = paperPixels(litPoint(P, N, E, s), s);
  if (model === 'error') return divergingColour(px.error);
  const v = model === 're' ? px.rePixel : px.nhPixel;
  return [v, v, v];
}

/** The exact sphere of `size` × `size` pixels into `out` (RGBA, rows from the top, opaque). */
export function drawSphere(
  out: Uint8ClampedArray,
  size: number,
  s: SpecularSettings,
  model: CpuModel,
  eyeDist = 0,
): void {
  // Each pixel centre's sphereHit, its specularColour rounded as a GPU rounds to bytes, black off the
  // sphere.
  for (let j = 0; j < size; j++) {
    const y = 1 - (2 * (j + 0.5)) / size;
    for (let i = 0; i < size; i++) {
      const k = 4 * (j * size + i);
      const hit = sphereHit((2 * (i + 0.5)) / size - 1, y, eyeDist);
      writeRgb(out, k, hit ? specularColour(hit.P, hit.P, hit.E, s, model) : null);
    }
  }
}
