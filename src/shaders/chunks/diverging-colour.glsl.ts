/**
 * GLSL mirror of divergingColour (src/shaders/colormap.ts): a signed pixel error's RdBu colour, 0..1. The
 * two stops either side are picked by a chain of comparisons rather than by indexing a constant array:
 * the same values, and on a software GPU (SwiftShader) the signed error's sphere draws in about a third
 * less time this way.
 */
import { DIVERGING } from '../colormap.ts';

const n = DIVERGING.length;
const stop = (k: number) => {
  const c = DIVERGING[k] as readonly number[];
  return `vec3(${c.map((v) => (v / 255).toFixed(6)).join(', ')})`;
};
// Stop k and k + 1 once x has passed stop k (k = 1 … n − 2), each overriding the one before.
const picks = Array.from(
  { length: n - 2 },
  (_, j) => `  if (k >= ${(j + 1).toFixed(1)}) { lo = ${stop(j + 1)}; hi = ${stop(j + 2)}; }`,
).join('\n');

export default /* glsl */ `
vec3 divergingColour(float e) {
  float a = clamp(e / 255.0, -1.0, 1.0);
  float x = (0.5 + 0.5 * sign(a) * sqrt(abs(a))) * ${(n - 1).toFixed(1)};
  float k = min(floor(x), ${(n - 2).toFixed(1)});
  vec3 lo = ${stop(0)}, hi = ${stop(1)};
${picks}
  return mix(lo, hi, x - k);
}
`;
