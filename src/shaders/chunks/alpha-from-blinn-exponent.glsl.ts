/** GLSL mirror of alphaFromBlinnExponent (src/math/physical-lobes.ts): Walter et al. 2007's α = √(2/(n + 2)). */
export default /* glsl */ `
float alphaFromBlinnExponent(float n) {
  return sqrt(2.0 / (n + 2.0));
}
`;
