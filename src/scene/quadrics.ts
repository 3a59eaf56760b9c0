/**
 * Figure 3 (figure "quadrics"): a bottle cap, a cylinder and a sphere lit by one directional light, R.E
 * with r = 4, 8, 16, 32 on the left and N.H with n = f·r (the paper's f = 4) on the right, one canvas.
 * The paper does not give its light: ours is fixed at [L,E] = 50° from the upper left, N·L cut-off on.
 */
import { OrthographicCamera, Scene, type Mesh } from 'three';
import type { MountFigure } from '../figures/contract.ts';
import type { State } from '../state/params.ts';
import { createMeshMaterial } from '../shaders/mesh-material.ts';
import { setSpecular } from '../shaders/specular-uniforms.ts';
import { createGlView, runResizableView } from './gl-view.ts';
import {
  canvasCells,
  cellOrigin,
  columnLighting,
  createQuadricsFrame,
  EXPONENTS,
  MODELS,
  type QuadricsLayout,
} from './quadrics-frame.ts';
import { createQuadricMeshes } from './quadrics-shapes.ts';
import './scene.css';

/** Mounts Figure 3 into `root`; resolves once its first frame is drawn. */
export const mountQuadrics: MountFigure = (root, store) => {
  const canvas = document.createElement('canvas');
  canvas.className = 'quadrics-canvas';
  const meshes = createQuadricMeshes();
  const geometries = meshes.map((m) => m.geometry);
  const scenes = meshes.map((m) => new Scene().add(m));
  const materials = MODELS.flatMap((model) => EXPONENTS.map(() => createMeshMaterial(model)));
  const camera = new OrthographicCamera(-1, 1, 1, -1, 0.5, 4);
  camera.position.z = 2;
  let cell = 0,
    layout: QuadricsLayout = 'wide';
  const view = createGlView(canvas, {
    name: 'quadrics',
    store,
    resources: { geometries, materials },
    draw(renderer) {
      const { down } = canvasCells(layout);
      materials.forEach((material, k) => {
        scenes.forEach((scene, s) => {
          (meshes[s] as Mesh).material = material;
          const [cx, cy] = cellOrigin(layout, k, s);
          // The viewport's y counts from the canvas's bottom.
          const x = Math.round(cx * cell),
            y = (down - 1 - cy) * cell;
          renderer.setViewport(x, y, cell, cell);
          renderer.setScissor(x, y, cell, cell);
          renderer.render(scene, camera);
        });
      });
    },
  });

  const frame = createQuadricsFrame(canvas);
  const element = frame.element;
  view.onDispose(() => element.remove());
  root.append(element);

  const apply = (s: Readonly<State>) => {
    materials.forEach((m, k) => setSpecular(m, columnLighting(k, s.f)));
    frame.label(s.f);
  };

  const resize = () => {
    const next = frame.fit(root);
    if (next.cell === cell && next.layout === layout) return false;
    ({ cell, layout } = next);
    const { across, down } = canvasCells(layout);
    view.renderer.setSize(across * cell, down * cell);
    frame.setCell(cell);
    return true;
  };
  return runResizableView(view, root, store, apply, resize);
};
