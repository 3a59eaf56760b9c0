/** What WebGL this browser gives the page: Figure 5's surface needs WebGL 1, the sphere views WebGL 2. */

/** The error a three.js figure throws when the browser refuses it a WebGL 2 context (figures.ts then draws it on the CPU). */
export const NO_WEBGL =
  'this browser gives this figure no WebGL 2 context (it may be turned off, or out of contexts)';

const known = new Map<string, boolean>();

/** Whether a context of `kind` can be created; asked once per kind, the context freed at once. */
function canCreate(kind: 'webgl' | 'webgl2'): boolean {
  let ok = known.get(kind);
  if (ok === undefined) {
    try {
      const gl = document.createElement('canvas').getContext(kind) as WebGLRenderingContext | null;
      ok = gl !== null;
      gl?.getExtension('WEBGL_lose_context')?.loseContext();
    } catch {
      ok = false;
    }
    known.set(kind, ok);
  }
  return ok;
}

/** Whether this browser can create a WebGL context (Figure 5's 3-D surface needs one). */
export const hasWebGL = (): boolean => canCreate('webgl');

/** Whether this browser can create a WebGL 2 context (the three.js sphere views need one). */
export const hasWebGL2 = (): boolean => canCreate('webgl2');
