/**
 * Figure 2 (figure "grid"): 25 spheres in one canvas with scissored viewports, labelled like the
 * paper's, N·L cut-off on as in the paper. r follows the state (the paper's caption implies r = 8; a
 * button sets it). The test hook also drives the benchmark: the same cells with MeshPhongMaterial.
 */
import { Mesh, OrthographicCamera, Scene, SphereGeometry, type WebGLRenderer } from 'three';
import type { MountFigure } from '../figures/contract.ts';
import type { State } from '../state/params.ts';
import { createMeshMaterial } from '../shaders/mesh-material.ts';
import { setSpecular } from '../shaders/specular-uniforms.ts';
import { createGlView, runResizableView } from './gl-view.ts';
import { cellLighting, forEachViewport, GRID_CELLS } from './grid-cells.ts';
import { createGridFrame } from './grid-frame.ts';
import { beginFrame } from './renderer.ts';
import './scene.css';

/** The benchmark's members of the grid's test hook (tests/bench/grid.ts). */
export interface GridBenchHook {
  /** Fixes the canvas side (CSS pixels), as the benchmark's 1024 × 1024. */
  setSide(px: number): void;
  /** Draws the grid now, with our materials or with the MeshPhongMaterial baseline. */
  drawWith(kind: 'ours' | 'phong'): Promise<void>;
}

/** Mounts Figure 2 into `root`; resolves once its first frame is drawn. */
export const mountGrid: MountFigure = (root, store) => {
  const canvas = document.createElement('canvas');
  canvas.className = 'grid-canvas';
  const geometry = new SphereGeometry(1, 64, 32);
  const materials = GRID_CELLS.map((c) => createMeshMaterial(c.model));
  const mesh = new Mesh(geometry, materials[0]);
  const scene = new Scene().add(mesh);
  const camera = new OrthographicCamera(-1, 1, 1, -1, 0.5, 4);
  camera.position.z = 2;
  let side = 0,
    fixedSide = 0,
    baseline: ((r: WebGLRenderer, side: number) => void) | null = null,
    disposeBaseline = () => {};
  const drawOurs = (renderer: WebGLRenderer) =>
    forEachViewport(side, (_cell, k, x, y, size) => {
      mesh.material = materials[k] ?? mesh.material;
      renderer.setViewport(x, y, size, size);
      renderer.setScissor(x, y, size, size);
      renderer.render(scene, camera);
    });
  const view = createGlView(canvas, {
    name: 'grid',
    store,
    resources: { geometries: [geometry], materials },
    draw: drawOurs,
    debug: {
      setSide(px) {
        fixedSide = px;
        if (resize()) view.request();
      },
      async drawWith(kind) {
        beginFrame(view.renderer);
        if (kind === 'ours') return drawOurs(view.renderer);
        if (!baseline) {
          const b = (await import('./phong-baseline.ts')).createPhongBaseline(geometry, store.get().r);
          baseline = b.draw;
          disposeBaseline = b.dispose;
        }
        baseline(view.renderer, side);
      },
    } satisfies GridBenchHook,
  });

  const frame = createGridFrame(canvas, store);
  const element = frame.element;
  view.onDispose(() => {
    disposeBaseline();
    element.remove();
  });
  root.append(element);

  const apply = (s: Readonly<State>) => {
    GRID_CELLS.forEach((c, k) =>
      setSpecular(materials[k] as (typeof materials)[number], cellLighting(c, s.r)),
    );
    frame.label(s.r);
  };

  const resize = () => {
    const next = fixedSide || frame.fitSide(root);
    if (next === side) return false;
    side = next;
    view.renderer.setSize(side, side);
    frame.setSide(side);
    return true;
  };
  return runResizableView(view, root, store, apply, resize);
};
