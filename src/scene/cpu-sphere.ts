/**
 * The sphere views drawn on the CPU from the math module, for browsers without WebGL 2: specularColour
 * mirrors the GLSL chunk of the same name (chunks/specular-colour.glsl.ts) for the paper's three models,
 * and drawSphere fills an RGBA image as the exact sphere's shader (sphere-material.ts) fills its canvas.
 * No DOM and no three.js: the unit tests check it against the math module pixel by pixel.
 */
import {
  blinnSpecular,
  nhDot,
  phongSpecular,
  pixelError,
  reDot,
  vec3,
  type ReadonlyVec3,
  type Vec3,
} from '../math/index.ts';
import { divergingColour } from '../shaders/colormap.ts';
import type { SpecularSettings } from '../shaders/specular-uniforms.ts';
import { sphereHit } from './sphere-hit.ts';

/** The models the CPU draws: the paper's R.E, N.H (n = f·r) and their signed error. */
export type CpuModel = 're' | 'nh' | 'error';

const L: Vec3 = [0, 0, 0],
  LE: Vec3 = [0, 0, 0];

/** specularColour of chunks/specular-colour.glsl.ts (MODELs 0–2), as sRGB bytes: 255 × the term, or the colour of Figure 5's Y = 255((R·E)^r − (N·H)^{fr}). */
export function specularColour(
  P: ReadonlyVec3,
  N: ReadonlyVec3,
  E: ReadonlyVec3,
  s: SpecularSettings,
  model: CpuModel,
): [number, number, number] {
  if (s.pointLight) vec3.normalize(L, vec3.sub(L, s.light, P));
  else vec3.set(L, s.light[0], s.light[1], s.light[2]);
  const nl = vec3.dot(N, L);
  // As the GLSL nhDot, 0 where H is undefined (L = −E) rather than the math module's RangeError.
  const nh = s.constantHalf ? vec3.dot(N, s.half) : vec3.length(vec3.add(LE, L, E)) > 0 ? nhDot(L, N, E) : 0;
  if (model === 'error') return divergingColour(pixelError(reDot(L, N, E), nh, s.r, s.f, nl, s.cutoff));
  const v =
    255 *
    (model === 're'
      ? phongSpecular(reDot(L, N, E), s.r, nl, s.cutoff)
      : blinnSpecular(nh, s.f * s.r, nl, s.cutoff));
  return [v, v, v];
}

/**
 * The exact sphere of `size` × `size` pixels into `out` (RGBA, rows from the top, opaque): each pixel
 * centre's sphereHit, its specularColour rounded as a GPU rounds to bytes, black off the sphere.
 */
export function drawSphere(
  out: Uint8ClampedArray,
  size: number,
  s: SpecularSettings,
  model: CpuModel,
  eyeDist = 0,
): void {
  for (let j = 0; j < size; j++) {
    const y = 1 - (2 * (j + 0.5)) / size;
    for (let i = 0; i < size; i++) {
      const k = 4 * (j * size + i);
      const hit = sphereHit((2 * (i + 0.5)) / size - 1, y, eyeDist);
      const c = hit ? specularColour(hit.P, hit.P, hit.E, s, model) : ([0, 0, 0] as const);
      out[k] = Math.round(c[0]);
      out[k + 1] = Math.round(c[1]);
      out[k + 2] = Math.round(c[2]);
      out[k + 3] = 255;
    }
  }
}
