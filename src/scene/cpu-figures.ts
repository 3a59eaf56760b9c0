/**
 * The three.js figures drawn on the CPU where the browser gives no WebGL 2 (the registry's fallback):
 * the exact sphere, the lab, Figure 2 and Figure 3, from the same lighting as their WebGL versions.
 */
import type { FigureView, MountFigure } from '../figures/contract.ts';
import { EYE } from '../math/index.ts';
import type { State } from '../state/params.ts';
import { onNextFrame } from '../ui/frame.ts';
import { showMessage } from '../ui/message.ts';
import { rasteriseNormals, shadeNormals, type NormalImage } from './cpu-mesh.ts';
import { drawSphere, specularColour, type CpuModel } from './cpu-sphere.ts';
import { cellLighting, GRID_CELLS, GRID_LE } from './grid-cells.ts';
import { createGridFrame } from './grid-frame.ts';
import { arrangeLab } from './lab-arrange.ts';
import { createLabLayout } from './lab-layout.ts';
import { errorLegend } from './legend.ts';
import { exactSphereLighting, eyeDistance, sphereLighting } from './lighting.ts';
import { LOBE_PANELS, panelTitle } from './lobes.ts';
import {
  canvasCells,
  cellOrigin,
  columnLighting,
  createQuadricsFrame,
  EXPONENTS,
  MODELS,
} from './quadrics-frame.ts';
import './scene.css';

const NOTE =
  'This browser gives the page no WebGL 2, so the math module draws this figure on the CPU instead: ' +
  'it follows the settings, but cannot be dragged or hovered.';

/** A 2-D canvas and its context, which only a browser without 2-D canvases fails to give. */
function canvas2d(className: string): { canvas: HTMLCanvasElement; ctx: CanvasRenderingContext2D } {
  const canvas = document.createElement('canvas');
  canvas.className = className;
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('this browser gives the page neither WebGL 2 nor a 2-D canvas');
  return { canvas, ctx };
}

/** Sizes `canvas` to w × h pixels, only when that changes (assigning a size clears and reallocates it). */
function sizeCanvas(canvas: HTMLCanvasElement, w: number, h: number): void {
  if (canvas.width !== Math.trunc(w)) canvas.width = w;
  if (canvas.height !== Math.trunc(h)) canvas.height = h;
}

/** Draws one sphere of `size` pixels at (x, y) of `ctx`, through one image buffer per size. */
function putSphere(
  ctx: CanvasRenderingContext2D,
  x: number,
  y: number,
  size: number,
  ...args: [Parameters<typeof drawSphere>[2], CpuModel, number?]
): void {
  if (scratch?.width !== size) scratch = ctx.createImageData(size, size);
  drawSphere(scratch.data, size, ...args);
  ctx.putImageData(scratch, x, y);
}
let scratch: ImageData | null = null;

/**
 * A view that draws now, then again (on the next frame, merged) on an update or, with
 * `fitTo`, when that element's width changes (the lab, Figure 2 and Figure 3 size themselves to it, as
 * their WebGL versions do); dispose removes `el` and stops watching.
 */
function cpuView(el: HTMLElement, draw: () => void, fitTo?: HTMLElement): FigureView {
  let width = fitTo?.clientWidth;
  const redraw = () => {
    draw();
    width = fitTo?.clientWidth;
  };
  const { request, cancel } = onNextFrame(redraw);
  const resizer = new ResizeObserver(() => {
    if (fitTo && fitTo.clientWidth !== width) request();
  });
  if (fitTo) resizer.observe(fitTo);
  redraw();
  return {
    update() {
      request();
    },
    dispose() {
      resizer.disconnect();
      cancel();
      el.remove();
    },
  };
}

/** fig=sphere on the CPU: the exact sphere at the paper's pixel scale, as sphere.ts draws it. */
export const mountSphereWithoutWebGL: MountFigure = (root, store) => {
  const { canvas, ctx } = canvas2d('exact-sphere');
  const legend = errorLegend();
  const element = document.createElement('div');
  element.className = 'exact-sphere-figure';
  element.append(canvas, legend);
  root.append(element);
  showMessage(element, NOTE, 'figure-note');
  return Promise.resolve(
    cpuView(element, () => {
      const s = store.get();
      sizeCanvas(canvas, s.size, s.size);
      canvas.style.width = `${s.size}px`;
      legend.hidden = s.model !== 'error';
      putSphere(ctx, 0, 0, s.size, exactSphereLighting(s), s.model);
    }),
  );
};

/** The lab on the CPU: R.E | N.H | signed error for the page's light and eye, in the lab's layout (lab-layout.ts). */
export const mountLabWithoutWebGL: MountFigure = (root, store) => {
  const { canvas, ctx } = canvas2d('lab-canvas');
  const layout = createLabLayout(root, canvas, store, { interactive: false });
  const panels = LOBE_PANELS.paper;
  showMessage(layout.element, NOTE, 'figure-note');
  const view = cpuView(
    layout.element,
    () => {
      const s: Readonly<State> = store.get();
      const cell = Math.max(96, Math.min(200, Math.floor((root.clientWidth || 600) / 3)));
      panels.forEach((p, k) => ((layout.heads[k] as HTMLElement).textContent = panelTitle(p, s)));
      const grid = arrangeLab('row', cell, layout.titleHeight(cell));
      layout.place(grid);
      sizeCanvas(canvas, grid.width, grid.height);
      ctx.clearRect(0, 0, grid.width, grid.height);
      ctx.fillStyle = '#000';
      const light = sphereLighting(s);
      panels.forEach((p, k) => {
        const { x, y, width, height } = grid.cells[k as 0 | 1 | 2];
        ctx.fillRect(x, y, width, height);
        const sphere = grid.spheres[k as 0 | 1 | 2];
        putSphere(ctx, sphere.x, sphere.y, sphere.width, light, p as CpuModel, eyeDistance(s));
      });
    },
    root,
  );
  return Promise.resolve({
    ...view,
    dispose() {
      layout.dispose();
      view.dispose();
    },
  });
};

/** Figure 2 on the CPU: the 25 spheres of grid-cells.ts, N·L cut-off on, r from the state. */
export const mountGridWithoutWebGL: MountFigure = (root, store) => {
  const { canvas, ctx } = canvas2d('grid-canvas');
  const frame = createGridFrame(canvas, store);
  const element = document.createElement('div');
  element.append(frame.element);
  root.append(element);
  showMessage(element, NOTE, 'figure-note');
  return Promise.resolve(
    cpuView(
      element,
      () => {
        const s = store.get();
        const side = frame.fitSide(root),
          size = side / GRID_LE.length;
        sizeCanvas(canvas, side, side);
        frame.setSide(side);
        frame.label(s.r);
        for (const c of GRID_CELLS)
          putSphere(ctx, c.col * size, c.row * size, size, cellLighting(c, s.r), c.model as CpuModel);
      },
      root,
    ),
  );
};

/** Figure 3 on the CPU: each shape rasterised once per cell size, then shaded for each column's model and exponent. */
export const mountQuadricsWithoutWebGL: MountFigure = async (root, store) => {
  // three.js for the shapes' geometry only (nothing of it draws here).
  const meshes = (await import('./quadrics-shapes.ts')).createQuadricMeshes();
  const arrays = meshes.map((m) => {
    const g = m.geometry;
    const positions = g.getAttribute('position').array,
      normals = g.getAttribute('normal').array;
    const index = g.index?.array ?? Array.from({ length: positions.length / 3 }, (_, k) => k);
    return { mesh: { positions, normals, index }, matrix: m.matrixWorld.elements };
  });
  const { canvas, ctx } = canvas2d('quadrics-canvas');
  const frame = createQuadricsFrame(canvas);
  const element = document.createElement('div');
  element.append(frame.element);
  root.append(element);
  showMessage(element, NOTE, 'figure-note');
  let rasters: { cell: number; images: NormalImage[] } | null = null;
  return cpuView(
    element,
    () => {
      const s = store.get();
      const { layout, cell } = frame.fit(root);
      if (rasters?.cell !== cell)
        rasters = { cell, images: arrays.map((a) => rasteriseNormals(a.mesh, a.matrix, cell)) };
      const { across, down } = canvasCells(layout);
      sizeCanvas(canvas, Math.round(across * cell), down * cell);
      frame.setCell(cell);
      frame.label(s.f);
      ctx.fillStyle = '#000';
      ctx.fillRect(0, 0, canvas.width, canvas.height);
      const image = ctx.createImageData(cell, cell);
      for (let k = 0; k < MODELS.length * EXPONENTS.length; k++) {
        const light = columnLighting(k, s.f),
          model = MODELS[Math.floor(k / EXPONENTS.length)] as CpuModel;
        rasters.images.forEach((img, s) => {
          shadeNormals(image.data, img, (N) => specularColour(N, N, EYE, light, model));
          const [cx, cy] = cellOrigin(layout, k, s);
          ctx.putImageData(image, Math.round(cx * cell), cy * cell);
        });
      }
    },
    root,
  );
};
