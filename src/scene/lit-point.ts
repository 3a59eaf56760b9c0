/**
 * A point of a sphere view lit as the shaders light it (chunks/specular-colour.glsl.ts): the light from
 * the settings (a point light's direction from P, or the directional one), N·H from the constant H or from
 * nhDot, and the paper's two pixel values and their difference. The lab's readout and the CPU drawings
 * (cpu-sphere.ts) both read a pixel through here.
 */
import {
  blinnSpecular,
  ehDot,
  nhDot,
  phongSpecular,
  pixelError,
  reDot,
  vec3,
  type ReadonlyVec3,
} from '../math/index.ts';
import type { SpecularSettings } from '../shaders/specular-uniforms.ts';
import type { LitPoint } from './lobes.ts';

/** The point P with normal N, seen along E, lit by `s`; N·H (and E·H) are 0 where H is undefined (L = −E), as in GLSL. */
export function litPoint(P: ReadonlyVec3, N: ReadonlyVec3, E: ReadonlyVec3, s: SpecularSettings): LitPoint {
  const L = s.pointLight ? vec3.normalize([0, 0, 0], vec3.sub([0, 0, 0], s.light, P)) : vec3.clone(s.light);
  let nh = 0,
    eh: number;
  if (s.constantHalf) {
    nh = vec3.dot(N, s.half);
    eh = vec3.dot(E, s.half);
  } else {
    if (vec3.length(vec3.add([0, 0, 0], L, E)) > 0) nh = nhDot(L, N, E);
    eh = ehDot(L, E);
  }
  return { L, N: vec3.clone(N), E: vec3.clone(E), nl: vec3.dot(N, L), re: reDot(L, N, E), nh, eh };
}

/** The paper's pixels at a lit point: 255·(R·E)^r, 255·(N·H)^{fr} and Figure 5's Y, cut off as `s` says. */
export function paperPixels(
  p: LitPoint,
  s: SpecularSettings,
): { rePixel: number; nhPixel: number; error: number } {
  return {
    rePixel: 255 * phongSpecular(p.re, s.r, p.nl, s.cutoff),
    nhPixel: 255 * blinnSpecular(p.nh, s.f * s.r, p.nl, s.cutoff),
    error: pixelError(p.re, p.nh, s.r, s.f, p.nl, s.cutoff),
  };
}
