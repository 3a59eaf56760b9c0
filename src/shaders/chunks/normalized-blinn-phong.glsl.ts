/** GLSL mirror of normalizedBlinnPhong (src/math/physical-lobes.ts): k·max(N·H, 0)^n, k by kind. */
export default /* glsl */ `
float normalizedBlinnPhong(float nh, float n, int kind) {
  return blinnPhongNormalization(n, kind) * clampedPow(nh, n);
}
`;
