import { describe, expect, it } from 'vitest';
import {
  extremeLabel,
  heatmapLayout,
  heatmapTraces,
  surfaceLayout,
  surfaceMarks,
  surfaceTraces,
  type Figure5Data,
} from '../../src/plots/figure5-traces.ts';
import {
  computeSurface,
  hoverCustomdata,
  surfaceArrays,
  surfaceExtreme,
  transpose,
} from '../../src/plots/surface-data.ts';

const params = { le: 90, r: 10, f: 4, cutoff: false };
const s = computeSurface(params);
const data: Figure5Data = {
  params,
  ...surfaceArrays(s),
  customdata: hoverCustomdata(s, 90),
  customdataT: transpose(hoverCustomdata(s, 90)),
  extreme: surfaceExtreme(params),
  marker: null,
};
const colors = { text: 'rgb(0, 0, 0)', grid: '#ccc' };

describe('surfaceTraces', () => {
  it('draws the surface from the arrays, with the hover of φ, θ, N, ρ, ν and Y', () => {
    const [surface] = surfaceTraces(data);
    expect(surface).toMatchObject({
      type: 'surface',
      x: data.x,
      y: data.y,
      z: data.z,
      cmin: -255,
      cmax: 255,
    });
    // Plotly's surface reads customdata as [i][j] for (x[i], y[j]): the transposed rows.
    expect(surface?.customdata).toBe(data.customdataT);
    const hover = String(surface?.hovertemplate);
    for (const part of ['φ', 'θ', 'N = [', 'ρ', 'ν', 'Y = %{z']) expect(hover).toContain(part);
    expect(surface?.colorbar).toMatchObject({ title: { text: 'Y (pixel levels)' } });
  });

  it('marks the extreme of maxPixelError with its value, and shows the sphere marker only when set', () => {
    const [extreme, marker] = surfaceMarks(data, colors);
    expect(extreme).toMatchObject({
      name: 'extreme',
      x: data.extreme.phiDeg,
      y: data.extreme.thetaDeg,
      z: data.extreme.value,
      text: '63.75',
      hovertext: extremeLabel(data.extreme),
    });
    expect(marker?.visible).toBe(false);
    const [, shown] = surfaceMarks({ ...data, marker: { phiDeg: 30, thetaDeg: 80, y: 5 } }, colors);
    expect(shown).toMatchObject({ name: 'sphere hover', visible: true, x: 30, y: 80, z: 5 });
    const scene = (surfaceLayout(data, colors) as { scene: { annotations: unknown } }).scene;
    expect(scene.annotations).toEqual(surfaceMarks(data, colors));
  });

  it('labels the extreme with its value and place', () => {
    expect(extremeLabel(data.extreme)).toBe('Y = 63.75 at φ = 45.0°, θ = 75.0° (the largest |Y|)');
  });
});

describe('layouts', () => {
  it('titles the axes with units and keeps the camera and zoom across updates', () => {
    const l = surfaceLayout(data, colors) as {
      uirevision: string;
      scene: Record<string, { title: { text: string } }>;
    };
    expect(l.uirevision).toBeTruthy();
    expect(l.scene.xaxis?.title.text).toBe('φ (°)');
    expect(l.scene.yaxis?.title.text).toBe('θ (°)');
    expect(l.scene.zaxis?.title.text).toBe('Y (pixel levels)');
    const h = heatmapLayout(colors) as Record<string, { title?: { text: string } }>;
    expect(h.xaxis?.title?.text).toBe('φ (°)');
    expect(h.yaxis?.title?.text).toBe('θ (°)');
  });

  it('stands the camera further back, in the same direction, in a narrow column', () => {
    type Eye = { scene: { camera: { eye: { x: number; y: number; z: number } } } };
    const wide = (surfaceLayout(data, colors) as Eye).scene.camera.eye;
    const narrow = (surfaceLayout(data, colors, true) as Eye).scene.camera.eye;
    const k = narrow.x / wide.x;
    expect(k).toBeGreaterThan(1);
    expect(narrow.y / wide.y).toBeCloseTo(k, 12);
    expect(narrow.z / wide.z).toBeCloseTo(k, 12);
  });

  it('puts the colour bar under the plot in a narrow column, at its side otherwise', () => {
    type Bar = { colorbar: { orientation?: string } };
    expect((surfaceTraces(data, true)[0] as Bar).colorbar.orientation).toBe('h');
    expect((surfaceTraces(data)[0] as Bar).colorbar.orientation).toBeUndefined();
    // …which then names the units, so the z axis keeps only "Y".
    type Z = { scene: { zaxis: { title: { text: string } } } };
    expect((surfaceLayout(data, colors, true) as Z).scene.zaxis.title.text).toBe('Y');
  });

  it('draws the same z as a heatmap with contours in 2-D', () => {
    const [heat, contour, extreme] = heatmapTraces(data);
    expect(heat).toMatchObject({ type: 'heatmap', x: data.x, y: data.y, z: data.z, zmin: -255, zmax: 255 });
    expect(heat?.customdata).toBe(data.customdata);
    expect(contour).toMatchObject({ type: 'contour', z: data.z, visible: true });
    const { start, size, end } = (contour?.contours ?? {}) as Record<string, number>;
    const levels = Array.from({ length: 12 }, (_, k) => (start as number) + k * (size as number));
    expect(levels.every((v) => Math.abs(v) > 1)).toBe(true);
    expect(levels.at(-1)).toBeLessThanOrEqual(end as number);
    expect(extreme).toMatchObject({ type: 'scatter', x: [45], text: ['63.75'] });
  });
});
