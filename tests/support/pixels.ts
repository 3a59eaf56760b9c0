/** Reading a figure's WebGL canvas back, and the exact sphere's pixel centres, for the browser tests. */
import type { Page } from 'playwright-core';

/** RGBA bytes of a canvas, rows from the top, read with gl.readPixels (the canvas keeps its buffer). */
export interface Pixels {
  width: number;
  height: number;
  data: Uint8Array;
}

/** Reads the WebGL canvas at `selector`: just drawn, preserved, or drawn here by the test hook `drawHook`. */
export async function readCanvas(page: Page, selector: string, drawHook?: string): Promise<Pixels> {
  const { width, height, b64 } = await page.evaluate(
    ([sel, hookName]) => {
      if (hookName !== undefined) {
        const hook = window.__renhDebug?.[hookName] as unknown as { draw?: () => void } | undefined;
        if (!hook?.draw) throw new Error(`no test hook ${hookName} with draw()`);
        hook.draw();
      }
      const canvas = document.querySelector<HTMLCanvasElement>(sel);
      const gl = canvas?.getContext('webgl2');
      if (!canvas || !gl) throw new Error(`no WebGL 2 canvas at ${sel}`);
      const w = gl.drawingBufferWidth,
        h = gl.drawingBufferHeight;
      const buf = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, buf);
      // Flip to rows from the top, then base64 (a compact way through page.evaluate).
      const flipped = new Uint8Array(buf.length);
      for (let y = 0; y < h; y++) flipped.set(buf.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
      let s = '';
      for (let i = 0; i < flipped.length; i += 0x8000)
        s += String.fromCharCode(...flipped.subarray(i, i + 0x8000));
      return { width: w, height: h, b64: btoa(s) };
    },
    [selector, drawHook] as const,
  );
  return { width, height, data: new Uint8Array(Buffer.from(b64, 'base64')) };
}

/** The unit-sphere point at pixel (i, j) of an n × n image (x right, y up, centres), or null outside. */
export function pixelNormal(i: number, j: number, n: number): [number, number, number] | null {
  const x = ((i + 0.5) / n) * 2 - 1,
    y = 1 - ((j + 0.5) / n) * 2;
  const q = 1 - x * x - y * y;
  return q >= 0 ? [x, y, Math.sqrt(q)] : null;
}
