/**
 * The package's `./glsl` entry: the GLSL chunks that mirror the math module's functions, each under the
 * name of the function it mirrors (same arguments in the same order, same clamping), plus `all`, every
 * chunk in dependency order. They are GLSL ES 3.00 source (WebGL 2) and use nothing beyond GLSL ES 1.00
 * (WebGL 1); they need `precision highp float`. No `#version` line, no uniforms, no `main`: paste them
 * after your shader's header.
 */
import alphaFromBlinnExponentChunk from '../shaders/chunks/alpha-from-blinn-exponent.glsl.ts';
import beckmannDChunk from '../shaders/chunks/beckmann-d.glsl.ts';
import blinnPhongNormalizationChunk from '../shaders/chunks/blinn-phong-normalization.glsl.ts';
import blinnSpecularChunk from '../shaders/chunks/blinn-specular.glsl.ts';
import clampedPowChunk from '../shaders/chunks/clamped-pow.glsl.ts';
import cookTorranceGChunk from '../shaders/chunks/cook-torrance-g.glsl.ts';
import cookTorranceChunk from '../shaders/chunks/cook-torrance.glsl.ts';
import ehDotChunk from '../shaders/chunks/eh-dot.glsl.ts';
import nhDotChunk from '../shaders/chunks/nh-dot.glsl.ts';
import normalizedBlinnPhongChunk from '../shaders/chunks/normalized-blinn-phong.glsl.ts';
import normalizedPhongChunk from '../shaders/chunks/normalized-phong.glsl.ts';
import phongSpecularChunk from '../shaders/chunks/phong-specular.glsl.ts';
import piChunk from '../shaders/chunks/pi.glsl.ts';
import pixelErrorChunk from '../shaders/chunks/pixel-error.glsl.ts';
import reDotChunk from '../shaders/chunks/re-dot.glsl.ts';
import threeJsBlinnPhongChunk from '../shaders/chunks/three-js-blinn-phong.glsl.ts';

export { BLINN_PHONG_KIND } from '../shaders/chunks/blinn-phong-normalization.glsl.ts';

/** `float clampedPow(float x, float e)`: max(x, 0)^e with 0^0 = 1 (the power of eq. 1 and 2). */
export const clampedPow: string = clampedPowChunk;
/** `float reDot(vec3 L, vec3 N, vec3 E)`: R·E as 2(E·N)(L·N) − L·E (section "Motivations"). */
export const reDot: string = reDotChunk;
/** `float nhDot(vec3 L, vec3 N, vec3 E)`: N·H = (N·L + N·E)/|L + E|, 0 where L = −E. */
export const nhDot: string = nhDotChunk;
/** `float ehDot(vec3 L, vec3 E)`: E·H = √((1 + L·E)/2). */
export const ehDot: string = ehDotChunk;
/** `float phongSpecular(float re, float r, float nl, bool cutoff)`: (R·E)^r, eq. 1. Needs clampedPow. */
export const phongSpecular: string = phongSpecularChunk;
/** `float blinnSpecular(float nh, float n, float nl, bool cutoff)`: (N·H)^n, eq. 2. Needs clampedPow. */
export const blinnSpecular: string = blinnSpecularChunk;
// Needs phongSpecular and blinnSpecular.
/** `float pixelError(float re, float nh, float r, float f, float nl, bool cutoff)`: Figure 5's Y = 255((R·E)^r − (N·H)^{fr}). */
export const pixelError: string = pixelErrorChunk;
/** `const float PI`, used by the normalised lobes below. */
export const PI: string = piChunk;
/** `float normalizedPhong(float re, float r)`: (r + 2)/(2π)·(R·E)^r. Needs PI and clampedPow. */
export const normalizedPhong: string = normalizedPhongChunk;
/** `float blinnPhongNormalization(float n, int kind)`: the k of k·(N·H)^n, kind from BLINN_PHONG_KIND. */
export const blinnPhongNormalization: string = blinnPhongNormalizationChunk;
/** `float normalizedBlinnPhong(float nh, float n, int kind)`: k·(N·H)^n. */
export const normalizedBlinnPhong: string = normalizedBlinnPhongChunk;
/** `float threeJsBlinnPhong(float nh, float eh, float n, float f0)`: three.js r187's BRDF_BlinnPhong. */
export const threeJsBlinnPhong: string = threeJsBlinnPhongChunk;
/** `float alphaFromBlinnExponent(float n)`: Beckmann's α = √(2/(n + 2)) for a Blinn exponent n. */
export const alphaFromBlinnExponent: string = alphaFromBlinnExponentChunk;
/** `float beckmannD(float nh, float alpha)`: the Beckmann distribution. Needs PI. */
export const beckmannD: string = beckmannDChunk;
/** `float cookTorranceG(float nh, float ne, float nl, float eh)`: Cook–Torrance's geometry term. */
export const cookTorranceG: string = cookTorranceGChunk;
/** `float cookTorrance(vec3 L, vec3 N, vec3 E, float alpha)`: D·G/(4(N·L)(N·E)) with F = 1. */
export const cookTorrance: string = cookTorranceChunk;

/** Every chunk above, each after the chunks it calls. */
export const all: string = [
  clampedPow,
  reDot,
  nhDot,
  ehDot,
  phongSpecular,
  blinnSpecular,
  pixelError,
  PI,
  normalizedPhong,
  blinnPhongNormalization,
  normalizedBlinnPhong,
  threeJsBlinnPhong,
  alphaFromBlinnExponent,
  beckmannD,
  cookTorranceG,
  cookTorrance,
].join('');
