/**
 * Browser side of the GLSL-vs-TS test (served by Vite's dev server): evaluates one mirrored GLSL chunk
 * for a table of cases on the GPU, in a fragment shader with the materials' precision, writing each
 * case's result to one texel of a float render target that is read back (deck.gl/luma.gl style).
 */
import {
  Camera,
  DataTexture,
  FloatType,
  GLSL3,
  Mesh,
  NearestFilter,
  RawShaderMaterial,
  RGBAFormat,
  Scene,
  WebGLRenderer,
  WebGLRenderTarget,
} from 'three';
import sphereHit from '../../src/shaders/chunks/sphere-hit.glsl.ts';
import { FRAGMENT_HEADER, MATH_GLSL } from '../../src/shaders/specular-glsl.ts';
import { createViewportTriangle } from '../../src/shaders/sphere-material.ts';

/** Each function's result from the three input texels a, b, c of a case (12 floats). */
const EXPRESSIONS = {
  clampedPow: 'vec4(clampedPow(a.x, a.y))',
  reDot: 'vec4(reDot(a.xyz, b.xyz, c.xyz))',
  nhDot: 'vec4(nhDot(a.xyz, b.xyz, c.xyz))',
  ehDot: 'vec4(ehDot(a.xyz, c.xyz))',
  phongSpecular: 'vec4(phongSpecular(a.x, a.y, a.z, a.w > 0.5))',
  blinnSpecular: 'vec4(blinnSpecular(a.x, a.y, a.z, a.w > 0.5))',
  pixelError: 'vec4(pixelError(a.x, a.y, a.z, a.w, b.x, b.y > 0.5))',
  divergingColour: 'vec4(divergingColour(a.x), 0.0)',
  normalizedPhong: 'vec4(normalizedPhong(a.x, a.y))',
  blinnPhongNormalization: 'vec4(blinnPhongNormalization(a.x, int(a.y)))',
  normalizedBlinnPhong: 'vec4(normalizedBlinnPhong(a.x, a.y, int(a.z)))',
  threeJsBlinnPhong: 'vec4(threeJsBlinnPhong(a.x, a.y, a.z, a.w))',
  alphaFromBlinnExponent: 'vec4(alphaFromBlinnExponent(a.x))',
  beckmannD: 'vec4(beckmannD(a.x, a.y))',
  cookTorranceG: 'vec4(cookTorranceG(a.x, a.y, a.z, a.w))',
  cookTorrance: 'vec4(cookTorrance(a.xyz, b.xyz, c.xyz, a.w))',
  sphereHitP: 'sphereHitP(a.xy, a.z)',
  sphereHitE: 'sphereHitE(a.xy, a.z)',
} as const;
export type KernelFn = keyof typeof EXPRESSIONS;

const fragment = (fn: KernelFn) => /* glsl */ `${FRAGMENT_HEADER}
uniform highp sampler2D uIn;
out vec4 fragColor;
${MATH_GLSL}
${sphereHit}
vec4 sphereHitP(vec2 p, float d) { vec3 P, E; bool hit = sphereHit(p, d, P, E); return vec4(P, hit ? 1.0 : 0.0); }
vec4 sphereHitE(vec2 p, float d) { vec3 P, E; bool hit = sphereHit(p, d, P, E); return vec4(E, hit ? 1.0 : 0.0); }
void main() {
  int i = int(gl_FragCoord.x);
  vec4 a = texelFetch(uIn, ivec2(i, 0), 0);
  vec4 b = texelFetch(uIn, ivec2(i, 1), 0);
  vec4 c = texelFetch(uIn, ivec2(i, 2), 0);
  fragColor = ${EXPRESSIONS[fn]};
}
`;

const vertexShader = /* glsl */ `
in vec3 position;
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }
`;

const renderer = new WebGLRenderer();
const geometry = createViewportTriangle();

/** Runs `fn` on each case (up to 12 inputs, zero-padded) and returns 4 floats per case. */
function evaluate(fn: KernelFn, cases: number[][]): number[] {
  const n = cases.length;
  const input = new Float32Array(n * 12);
  cases.forEach((c, i) => c.forEach((v, k) => (input[Math.floor(k / 4) * n * 4 + i * 4 + (k % 4)] = v)));
  const texture = new DataTexture(input, n, 3, RGBAFormat, FloatType);
  texture.minFilter = texture.magFilter = NearestFilter;
  texture.needsUpdate = true;
  const material = new RawShaderMaterial({
    glslVersion: GLSL3,
    vertexShader,
    fragmentShader: fragment(fn),
    uniforms: { uIn: { value: texture } },
  });
  const target = new WebGLRenderTarget(n, 1, { type: FloatType, format: RGBAFormat, depthBuffer: false });
  const mesh = new Mesh(geometry, material);
  mesh.frustumCulled = false;
  renderer.setRenderTarget(target);
  renderer.render(new Scene().add(mesh), new Camera());
  const out = new Float32Array(n * 4);
  renderer.readRenderTargetPixels(target, 0, 0, n, 1, out);
  renderer.setRenderTarget(null);
  target.dispose();
  material.dispose();
  texture.dispose();
  return Array.from(out);
}

declare global {
  interface Window {
    __glslKernel?: typeof evaluate;
  }
}
window.__glslKernel = evaluate;
