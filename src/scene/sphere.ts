/**
 * embed.html?fig=sphere: the exact sphere at the paper's pixel scale. One canvas of size × size CSS
 * pixels holds the unit sphere seen orthographically from +z, inscribed, on black; for model re and nh
 * each pixel is R = G = B = 255 × the specular term, with L = [−sin le, 0, cos le] (Figure 5's frame).
 */
import { Camera, Mesh, Scene } from 'three';
import type { MountFigure } from '../figures/contract.ts';
import type { State } from '../state/params.ts';
import { createSphereMaterial, createViewportTriangle } from '../shaders/sphere-material.ts';
import { setModel, setSpecular } from '../shaders/specular-uniforms.ts';
import { createGlView } from './gl-view.ts';
import { errorLegend } from './legend.ts';
import { exactSphereLighting } from './lighting.ts';
import './scene.css';

/** Mounts the exact sphere into `root`; resolves once its first frame is drawn. */
export const mountSphere: MountFigure = (root, store) => {
  const canvas = document.createElement('canvas');
  canvas.className = 'exact-sphere';
  const geometry = createViewportTriangle();
  const material = createSphereMaterial(store.get().model);
  const mesh = new Mesh(geometry, material);
  mesh.frustumCulled = false;
  const scene = new Scene().add(mesh);
  const camera = new Camera();
  const view = createGlView(canvas, {
    name: 'sphere',
    store,
    preserveDrawingBuffer: true,
    resources: { geometries: [geometry], materials: [material] },
    draw(renderer) {
      const size = store.get().size;
      renderer.setViewport(0, 0, size, size);
      renderer.setScissor(0, 0, size, size);
      renderer.render(scene, camera);
    },
  });
  const legend = errorLegend();
  const apply = (s: Readonly<State>) => {
    // setSize reallocates the drawing buffer even for the same size: only when it changes.
    if (canvas.style.width !== `${s.size}px`) view.renderer.setSize(s.size, s.size);
    setModel(material, s.model);
    setSpecular(material, exactSphereLighting(s));
    legend.hidden = s.model !== 'error';
  };
  apply(store.get());
  const element = document.createElement('div');
  element.className = 'exact-sphere-figure';
  element.append(canvas, legend);
  root.append(element);
  view.draw();
  return Promise.resolve({
    update(s) {
      if (view.disposed) return;
      apply(s);
      view.request();
    },
    dispose() {
      view.dispose();
      element.remove();
    },
  });
};
