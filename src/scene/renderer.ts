/**
 * A WebGL 2 renderer for the paper's pixel scale: no antialiasing, no tone mapping, no colour-space
 * conversion (the materials write 255 × the specular term as it is), black background, device pixels.
 */
import { LinearSRGBColorSpace, NoToneMapping, WebGLRenderer } from 'three';
import { NO_WEBGL } from '../ui/webgl.ts';

/** A renderer on `canvas` (transparent: cleared to transparent black); throws NO_WEBGL without WebGL 2. */
export function createRenderer(
  canvas: HTMLCanvasElement,
  preserveDrawingBuffer = false,
  transparent = false,
): WebGLRenderer {
  // Throws an Error with NO_WEBGL, and logs nothing, when WebGL 2 is unavailable; a transparent renderer
  // lets the page show through where nothing is drawn.
  // Asked for here rather than by three.js, which logs a console error before throwing.
  const gl = canvas.getContext('webgl2', {
    alpha: transparent,
    antialias: false,
    depth: true,
    stencil: false,
    premultipliedAlpha: true,
    preserveDrawingBuffer,
  });
  if (!gl) throw new Error(NO_WEBGL);
  const renderer = new WebGLRenderer({ canvas, context: gl });
  renderer.outputColorSpace = LinearSRGBColorSpace;
  renderer.toneMapping = NoToneMapping;
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0x000000, transparent ? 0 : 1);
  // One clear per frame (beginFrame), not one per viewport: software WebGL pays for every clear.
  renderer.autoClear = false;
  return renderer;
}

/** Starts a frame: clears the whole canvas to black, then clips each draw to its viewport's scissor. */
export function beginFrame(renderer: WebGLRenderer): void {
  renderer.setScissorTest(false);
  renderer.clear();
  renderer.setScissorTest(true);
}
