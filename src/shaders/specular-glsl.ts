/** The fragment-stage GLSL every specular material includes: the mirrored math chunks, in dependency order. */
import alphaFromBlinnExponent from './chunks/alpha-from-blinn-exponent.glsl.ts';
import beckmannD from './chunks/beckmann-d.glsl.ts';
import blinnPhongNormalization from './chunks/blinn-phong-normalization.glsl.ts';
import blinnSpecular from './chunks/blinn-specular.glsl.ts';
import clampedPow from './chunks/clamped-pow.glsl.ts';
import cookTorranceG from './chunks/cook-torrance-g.glsl.ts';
import cookTorrance from './chunks/cook-torrance.glsl.ts';
import divergingColour from './chunks/diverging-colour.glsl.ts';
import ehDot from './chunks/eh-dot.glsl.ts';
import nhDot from './chunks/nh-dot.glsl.ts';
import normalizedBlinnPhong from './chunks/normalized-blinn-phong.glsl.ts';
import normalizedPhong from './chunks/normalized-phong.glsl.ts';
import phongSpecular from './chunks/phong-specular.glsl.ts';
import pi from './chunks/pi.glsl.ts';
import pixelError from './chunks/pixel-error.glsl.ts';
import reDot from './chunks/re-dot.glsl.ts';
import specularColour from './chunks/specular-colour.glsl.ts';
import threeJsBlinnPhong from './chunks/three-js-blinn-phong.glsl.ts';

/** The math chunks alone (the GLSL-vs-TS test evaluates these). */
export const MATH_GLSL = [
  clampedPow,
  reDot,
  nhDot,
  ehDot,
  phongSpecular,
  blinnSpecular,
  pixelError,
  divergingColour,
  // The physically based references of src/math/physical-lobes.ts.
  pi,
  normalizedPhong,
  blinnPhongNormalization,
  normalizedBlinnPhong,
  threeJsBlinnPhong,
  alphaFromBlinnExponent,
  beckmannD,
  cookTorranceG,
  cookTorrance,
].join('');

/** The math chunks and specularColour(P, N, E) with its uniforms. */
export const SPECULAR_GLSL = MATH_GLSL + specularColour;

/** The header of every fragment shader: GLSL ES 3.00 (three.js prepends #version), full precision. */
export const FRAGMENT_HEADER = /* glsl */ `
precision highp float;
precision highp int;
`;
