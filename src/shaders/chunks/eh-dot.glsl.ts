/** GLSL mirror of ehDot (src/math/vectors.ts): E·H = √((1 + L·E)/2), the cosine of half of [L,E]. */
export default /* glsl */ `
float ehDot(vec3 L, vec3 E) {
  return sqrt(max(0.0, (1.0 + dot(L, E)) / 2.0));
}
`;
