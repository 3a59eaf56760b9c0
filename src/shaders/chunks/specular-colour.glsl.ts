/**
 * The pixel of one model at a lit point (section "Some History", Figure 5): R = G = B = (R·E)^r for
 * MODEL 0, (N·H)^{f·r} for MODEL 1, and the signed error's colour for MODEL 2. The light is a direction
 * (uLight, a unit vector) or, with POINT_LIGHT, a point light's position. With CONSTANT_HALF, N·H uses
 * the constant H of a directional light seen by an eye at infinity (section "Motivations"), which also
 * holds the limit at [L,E] = 180°. The model and the two switches are compile-time defines, so each
 * program holds only the arithmetic it needs (software GPUs run both sides of a uniform branch).
 *
 * MODELs 3 to 7 are the physically based lobes of src/math/physical-lobes.ts, drawn as radiance
 * f_r·max(N·L, 0)·uExposure (a white light of irradiance uExposure), clipped at 1: 3 normalizedPhong,
 * 4 normalizedBlinnPhong 'brdf', 5 'brdf-approx', 7 cookTorrance with α = alphaFromBlinnExponent(f·r);
 * 6 is the signed difference threeJsBlinnPhong (f0 = 1) − 'brdf' in pixel levels, in the error's colours.
 * Needs the math chunks of specular-glsl.ts.
 */
import { BLINN_PHONG_KIND } from './blinn-phong-normalization.glsl.ts';

export default /* glsl */ `
uniform vec3 uLight;
uniform vec3 uHalf;
uniform float uR;
uniform float uF;
uniform bool uCutoff;
uniform float uExposure;

vec3 specularColour(vec3 P, vec3 N, vec3 E) {
#ifdef POINT_LIGHT
  vec3 L = normalize(uLight - P);
#else
  vec3 L = uLight;
#endif
  float nl = dot(N, L);
#ifdef CONSTANT_HALF
  float nh = dot(N, uHalf);
#else
  float nh = nhDot(L, N, E);
#endif
#if MODEL >= 3
  float n = uF * uR;
  float lit = uExposure * max(nl, 0.0);
#endif
#if MODEL == 0
  return vec3(phongSpecular(reDot(L, N, E), uR, nl, uCutoff));
#elif MODEL == 1
  return vec3(blinnSpecular(nh, uF * uR, nl, uCutoff));
#elif MODEL == 2
  return divergingColour(pixelError(reDot(L, N, E), nh, uR, uF, nl, uCutoff));
#elif MODEL == 3
  return vec3(min(1.0, lit * normalizedPhong(reDot(L, N, E), uR)));
#elif MODEL == 4
  return vec3(min(1.0, lit * normalizedBlinnPhong(nh, n, ${BLINN_PHONG_KIND.brdf})));
#elif MODEL == 5
  return vec3(min(1.0, lit * normalizedBlinnPhong(nh, n, ${BLINN_PHONG_KIND['brdf-approx']})));
#elif MODEL == 6
#ifdef CONSTANT_HALF
  float eh = dot(E, uHalf);
#else
  float eh = ehDot(L, E);
#endif
  float three = threeJsBlinnPhong(nh, eh, n, 1.0);
  return divergingColour(255.0 * lit * (three - normalizedBlinnPhong(nh, n, ${BLINN_PHONG_KIND.brdf})));
#else
  return vec3(min(1.0, lit * cookTorrance(L, N, E, alphaFromBlinnExponent(n))));
#endif
}
`;
