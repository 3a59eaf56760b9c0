/** GLSL mirror of normalizedPhong (src/math/physical-lobes.ts): Lewis 1994's (r + 2)/(2π)·max(R·E, 0)^r. */
export default /* glsl */ `
float normalizedPhong(float re, float r) {
  return (r + 2.0) / (2.0 * PI) * clampedPow(re, r);
}
`;
