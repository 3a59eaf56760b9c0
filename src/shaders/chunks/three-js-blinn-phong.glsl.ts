/**
 * GLSL mirror of threeJsBlinnPhong (src/math/physical-lobes.ts): three.js r187's BRDF_BlinnPhong,
 * F_Schlick(f0, 1, E·H)·(1/4)·(n/2 + 1)/π·(N·H)^n, with Epic's exp2 fit for (1 − E·H)⁵ and N·H, E·H
 * clamped as three.js's saturate does.
 */
export default /* glsl */ `
float threeJsBlinnPhong(float nh, float eh, float n, float f0) {
  float c = clamp(eh, 0.0, 1.0);
  float fr = exp2((-5.55473 * c - 6.98316) * c);
  float F = f0 * (1.0 - fr) + fr;
  float D = (n * 0.5 + 1.0) / PI * clampedPow(min(1.0, nh), n);
  return F * 0.25 * D;
}
`;
