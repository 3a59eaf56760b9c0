/** GLSL mirror of cookTorranceG (src/math/physical-lobes.ts): min(1, 2(N·H)(N·E)/(E·H), 2(N·H)(N·L)/(E·H)). */
export default /* glsl */ `
float cookTorranceG(float nh, float ne, float nl, float eh) {
  if (!(eh > 0.0)) return 0.0;
  return max(0.0, min(1.0, min(2.0 * nh * ne / eh, 2.0 * nh * nl / eh)));
}
`;
