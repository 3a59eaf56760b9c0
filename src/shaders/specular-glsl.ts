/** The fragment-stage GLSL every specular material includes: the mirrored math chunks, in dependency order. */
import { all } from '../glsl/index.ts';
import divergingColour from './chunks/diverging-colour.glsl.ts';
import specularColour from './chunks/specular-colour.glsl.ts';

/** The math chunks alone (the GLSL-vs-TS test evaluates these): the package's `all`, and the colour map. */
export const MATH_GLSL = all + divergingColour;

/** The math chunks and specularColour(P, N, E) with its uniforms. */
export const SPECULAR_GLSL = MATH_GLSL + specularColour;

/** The header of every fragment shader: GLSL ES 3.00 (three.js prepends #version), full precision. */
export const FRAGMENT_HEADER = /* glsl */ `
precision highp float;
precision highp int;
`;
