/**
 * Meshes drawn on the CPU, for Figure 3 without WebGL 2: a triangle rasteriser with a depth buffer that
 * does what mesh-material.ts's shaders do under an orthographic camera looking down −z (the eye at
 * infinity, E = +z): each pixel centre covered by a triangle gets the normal interpolated from its
 * vertices, then specularColour (cpu-sphere.ts) shades it. Plain arrays in, no three.js and no DOM.
 */
import { vec3, type Vec3 } from '../math/index.ts';

/** A triangle mesh: xyz positions and normals per vertex, and three vertex indices per triangle. */
export interface MeshArrays {
  positions: ArrayLike<number>;
  normals: ArrayLike<number>;
  index: ArrayLike<number>;
}

/** The view-space normal at each pixel of a size × size image (rows from the top), or NaN where nothing is drawn. */
export interface NormalImage {
  size: number;
  /** 3 numbers per pixel. */
  normals: Float32Array;
}

/** Rasterises `mesh`, transformed by `matrix`, into a size × size image of its nearest front-facing normals. */
export function rasteriseNormals(mesh: MeshArrays, matrix: ArrayLike<number>, size: number): NormalImage {
  // `matrix` is column-major 4 × 4, model to view, the view volume x, y ∈ [−1, 1]. The nearest surface has
  // the largest view z; as three.js's default FrontSide does, only triangles wound counter-clockwise as seen
  // are kept. Normals go through the matrix's rotation part (the meshes here are only rotated) and are
  // normalised.
  const normals = new Float32Array(3 * size * size).fill(NaN);
  const depth = new Float32Array(size * size).fill(-Infinity);
  const m = (k: number) => matrix[k] as number;
  const count = mesh.positions.length / 3;
  const sx = new Float32Array(count),
    sy = new Float32Array(count),
    sz = new Float32Array(count),
    vn = new Float32Array(3 * count);
  for (let v = 0; v < count; v++) {
    const x = mesh.positions[3 * v] as number,
      y = mesh.positions[3 * v + 1] as number,
      z = mesh.positions[3 * v + 2] as number;
    // Pixel coordinates: x right, y down, pixel centres at half-integers.
    sx[v] = ((m(0) * x + m(4) * y + m(8) * z + m(12) + 1) / 2) * size;
    sy[v] = ((1 - (m(1) * x + m(5) * y + m(9) * z + m(13))) / 2) * size;
    sz[v] = m(2) * x + m(6) * y + m(10) * z + m(14);
    const a = mesh.normals[3 * v] as number,
      b = mesh.normals[3 * v + 1] as number,
      c = mesh.normals[3 * v + 2] as number;
    vn[3 * v] = m(0) * a + m(4) * b + m(8) * c;
    vn[3 * v + 1] = m(1) * a + m(5) * b + m(9) * c;
    vn[3 * v + 2] = m(2) * a + m(6) * b + m(10) * c;
  }
  for (let t = 0; t + 2 < mesh.index.length; t += 3) {
    const i0 = mesh.index[t] as number,
      i1 = mesh.index[t + 1] as number,
      i2 = mesh.index[t + 2] as number;
    const x0 = sx[i0] as number,
      y0 = sy[i0] as number,
      x1 = sx[i1] as number,
      y1 = sy[i1] as number,
      x2 = sx[i2] as number,
      y2 = sy[i2] as number;
    // With y down, a counter-clockwise (front-facing) triangle has a negative signed area.
    const area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    if (area >= 0) continue;
    const minX = Math.max(0, Math.floor(Math.min(x0, x1, x2))),
      maxX = Math.min(size - 1, Math.ceil(Math.max(x0, x1, x2))),
      minY = Math.max(0, Math.floor(Math.min(y0, y1, y2))),
      maxY = Math.min(size - 1, Math.ceil(Math.max(y0, y1, y2)));
    for (let py = minY; py <= maxY; py++) {
      const cy = py + 0.5;
      for (let px = minX; px <= maxX; px++) {
        const cx = px + 0.5;
        // Barycentric weights of the pixel centre; inside when none is negative.
        const w0 = ((x1 - cx) * (y2 - cy) - (x2 - cx) * (y1 - cy)) / area,
          w1 = ((x2 - cx) * (y0 - cy) - (x0 - cx) * (y2 - cy)) / area,
          w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const z = w0 * (sz[i0] as number) + w1 * (sz[i1] as number) + w2 * (sz[i2] as number);
        const k = py * size + px;
        if (z <= (depth[k] as number)) continue;
        depth[k] = z;
        for (let c = 0; c < 3; c++)
          normals[3 * k + c] =
            w0 * (vn[3 * i0 + c] as number) +
            w1 * (vn[3 * i1 + c] as number) +
            w2 * (vn[3 * i2 + c] as number);
      }
    }
  }
  const n: Vec3 = [0, 0, 0];
  for (let k = 0; k < size * size; k++) {
    if (Number.isNaN(normals[3 * k])) continue;
    vec3.normalize(n, [normals[3 * k] as number, normals[3 * k + 1] as number, normals[3 * k + 2] as number]);
    normals.set(n, 3 * k);
  }
  return { size, normals };
}

/** The image of a normal image shaded by `shade(N)` (sRGB bytes), black where nothing is drawn, into `out` (RGBA). */
export function shadeNormals(
  out: Uint8ClampedArray,
  img: NormalImage,
  shade: (N: Vec3) => readonly [number, number, number],
): void {
  const N: Vec3 = [0, 0, 0];
  for (let k = 0; k < img.size * img.size; k++) {
    const n = img.normals;
    const c = Number.isNaN(n[3 * k])
      ? null
      : shade(vec3.set(N, n[3 * k] as number, n[3 * k + 1] as number, n[3 * k + 2] as number));
    writeRgb(out, 4 * k, c);
  }
}

/** Writes sRGB colour `c` (black for null) at byte `k` of an RGBA image, opaque, rounded as a GPU rounds to bytes. */
export function writeRgb(
  out: Uint8ClampedArray,
  k: number,
  c: readonly [number, number, number] | null,
): void {
  out[k] = c ? Math.round(c[0]) : 0;
  out[k + 1] = c ? Math.round(c[1]) : 0;
  out[k + 2] = c ? Math.round(c[2]) : 0;
  out[k + 3] = 255;
}
