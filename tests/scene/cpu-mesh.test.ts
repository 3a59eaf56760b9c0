/**
 * The CPU rasteriser of Figure 3 (cpu-mesh.ts) on a mesh with a known answer: three.js's sphere of radius
 * 0.85 covers the pixel centres inside its silhouette (but for its polygonal rim), with normals within the
 * tessellation's error of the exact ones, seen from any side; nothing drawn stays black when shaded.
 */
import { Matrix4, SphereGeometry } from 'three';
import { describe, expect, it } from 'vitest';
import { rasteriseNormals, shadeNormals } from '../../src/scene/cpu-mesh.ts';

const R = 0.85,
  SIZE = 64;
const g = new SphereGeometry(R, 64, 32);
const mesh = {
  positions: g.getAttribute('position').array,
  normals: g.getAttribute('normal').array,
  index: g.index?.array ?? [],
};

/** The pixel centre (i, j) in view coordinates, x right and y up. */
const centre = (i: number, j: number) => [((i + 0.5) / SIZE) * 2 - 1, 1 - ((j + 0.5) / SIZE) * 2] as const;

describe('rasteriseNormals', () => {
  for (const [name, m] of [
    ['as built', new Matrix4()],
    ['turned about y and x', new Matrix4().makeRotationY(2.1).multiply(new Matrix4().makeRotationX(-0.7))],
  ] as const) {
    it(`covers the sphere's silhouette with its exact normals (${name})`, () => {
      const img = rasteriseNormals(mesh, m.elements, SIZE);
      let inside = 0,
        worstDeg = 0;
      for (let j = 0; j < SIZE; j++) {
        for (let i = 0; i < SIZE; i++) {
          const [x, y] = centre(i, j);
          const rho = Math.hypot(x, y);
          const k = 3 * (j * SIZE + i);
          const drawn = !Number.isNaN(img.normals[k]);
          // Away from the rim (the 64-gon's edge lies within 0.1 % of R) coverage is exact.
          if (rho < R * 0.995) expect(drawn).toBe(true);
          if (rho > R * 1.001) expect(drawn).toBe(false);
          if (!drawn || rho > R * 0.95) continue;
          inside++;
          const n = [x / R, y / R, Math.sqrt(R * R - rho * rho) / R];
          const dot = n[0]! * img.normals[k]! + n[1]! * img.normals[k + 1]! + n[2]! * img.normals[k + 2]!;
          worstDeg = Math.max(worstDeg, (Math.acos(Math.min(1, dot)) * 180) / Math.PI);
        }
      }
      expect(inside).toBeGreaterThan(0.6 * Math.PI * (R * SIZE * 0.5) ** 2);
      // Interpolated vertex normals of a 64 × 32 sphere: well within a degree of the exact normal.
      expect(worstDeg).toBeLessThan(1);
    });
  }

  it('keeps only front faces: a triangle wound counter-clockwise as seen is drawn, clockwise is not', () => {
    const positions = [-0.5, -0.5, 0, 0.5, -0.5, 0, 0, 0.5, 0],
      normals = [0, 0, 1, 0, 0, 1, 0, 0, 1];
    const drawn = (index: number[]) =>
      rasteriseNormals({ positions, normals, index }, new Matrix4().elements, 16).normals.filter(
        (v) => !Number.isNaN(v),
      ).length / 3;
    // Its area is 8 × 8 / 2 = 32 pixels.
    expect(drawn([0, 1, 2])).toBeGreaterThan(24);
    expect(drawn([0, 2, 1])).toBe(0);
  });
});

describe('shadeNormals', () => {
  it('shades drawn pixels and leaves the rest black and opaque', () => {
    const img = rasteriseNormals(mesh, new Matrix4().elements, SIZE);
    const out = new Uint8ClampedArray(4 * SIZE * SIZE);
    shadeNormals(out, img, (N) => [255 * N[2], 0, 0]);
    const centreK = 4 * ((SIZE / 2) * SIZE + SIZE / 2);
    expect(out[centreK]).toBeGreaterThan(250);
    expect([out[0], out[1], out[2], out[3]]).toEqual([0, 0, 0, 255]);
  });
});
