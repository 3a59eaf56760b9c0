/**
 * GLSL mirror of blinnPhongNormalization (src/math/physical-lobes.ts): the factor k of k·(N·H)^n, for the
 * microfacet distribution ('ndf'), the exact BRDF (Giesen 2009, 'brdf') or RTR3's (n + 8)/(8π)
 * ('brdf-approx'). GLSL has no strings: the kind is an int, BLINN_PHONG_KIND below.
 */
import type { BlinnPhongNormalization } from '../../math/index.ts';

/** The int each kind is passed as. */
export const BLINN_PHONG_KIND: Readonly<Record<BlinnPhongNormalization, number>> = {
  ndf: 0,
  brdf: 1,
  'brdf-approx': 2,
};

export default /* glsl */ `
float blinnPhongNormalization(float n, int kind) {
  if (kind == ${BLINN_PHONG_KIND.ndf}) return (n + 2.0) / (2.0 * PI);
  if (kind == ${BLINN_PHONG_KIND.brdf}) return (n + 2.0) * (n + 4.0) / (8.0 * PI * (exp2(-0.5 * n) + n));
  return (n + 8.0) / (8.0 * PI);
}
`;
