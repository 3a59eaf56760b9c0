/**
 * GLSL mirror of divergingColour (src/shaders/colormap.ts): a signed pixel error's RdBu colour, 0..1. The
 * same piecewise-linear map, written as the first stop plus the first segment's slope times x plus, at
 * each inner stop k, the change of slope there times max(x − k, 0): no branch and no lookup. On a
 * software GPU (SwiftShader) the lab's three spheres draw in 16 ms instead of 18 with the stops picked by
 * a chain of comparisons, and its first frame (the programs compiled) comes ~20 ms sooner.
 */
import { DIVERGING } from '../colormap.ts';

const n = DIVERGING.length;
const colour = (k: number) => (DIVERGING[k] as readonly number[]).map((v) => v / 255);
/** The slope of segment k (stop k to stop k + 1), per unit of x. */
const slope = (k: number) => colour(k + 1).map((v, i) => v - (colour(k)[i] as number));
const vec3 = (c: readonly number[]) => `vec3(${c.map((v) => v.toFixed(8)).join(', ')})`;
// At stop k (k = 1 … n − 2) the slope changes from segment k − 1's to segment k's.
const kinks = Array.from({ length: n - 2 }, (_, j) => {
  const change = slope(j + 1).map((v, i) => v - (slope(j)[i] as number));
  return `  c += ${vec3(change)} * max(x - ${(j + 1).toFixed(1)}, 0.0);`;
}).join('\n');

export default /* glsl */ `
vec3 divergingColour(float e) {
  float a = clamp(e / 255.0, -1.0, 1.0);
  float x = (0.5 + 0.5 * sign(a) * sqrt(abs(a))) * ${(n - 1).toFixed(1)};
  vec3 c = ${vec3(colour(0))} + ${vec3(slope(0))} * x;
${kinks}
  return c;
}
`;
