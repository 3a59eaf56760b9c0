/**
 * GLSL mirror of cookTorrance (src/math/physical-lobes.ts) with its defaults, F = 1 and G = cookTorranceG:
 * Cook & Torrance 1982's D·G/(4 (N·L)(N·E)) with Beckmann D, 0 where N·L ≤ 0 or N·E ≤ 0.
 */
export default /* glsl */ `
float cookTorrance(vec3 L, vec3 N, vec3 E, float alpha) {
  float nl = dot(N, L), ne = dot(N, E);
  if (!(nl > 0.0 && ne > 0.0)) return 0.0;
  float nh = nhDot(L, N, E);
  float eh = ehDot(L, E);
  return beckmannD(nh, alpha) * cookTorranceG(nh, ne, nl, eh) / (4.0 * nl * ne);
}
`;
