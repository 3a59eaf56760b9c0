/**
 * GLSL mirror of beckmannD (src/math/physical-lobes.ts): Beckmann's exp((c² − 1)/(α²c²))/(π α² c⁴) for
 * c = N·H > 0, 0 for c ≤ 0 (α > 0). In float32 the quotient is taken inside the exponential,
 * exp((c² − 1)/(α²c²) − 2 ln c²)/(π α²), so that a tiny c⁴ cannot flush to 0 and give 0/0; c² is kept at
 * or above 1e-18, where the exponential is exp(−10¹⁸/α²) = 0 for any α the lab uses (α ≤ 1).
 */
export default /* glsl */ `
float beckmannD(float nh, float alpha) {
  if (nh <= 0.0) return 0.0;
  float c2 = max(nh * nh, 1e-18);
  float a2 = alpha * alpha;
  return exp((c2 - 1.0) / (a2 * c2) - 2.0 * log(c2)) / (PI * a2);
}
`;
