/**
 * Not a floor but the split of the lab's ratio (npm run bench, floors.ts): three.js drawing the lab's own
 * three sphere materials (R.E, N.H and the signed error, lit as the lab lights them at the default
 * settings) in an empty page, in the squares `?w=&h=&s=` of the lab's canvas (as three.ts reads them).
 * Against bare three.js it prices the lab's shaders; the lab against it, the rest of the lab's page.
 */
import { Camera, Mesh, Scene } from 'three';
import { drawIn, signalReady, sphereRenderer, squaresFrom } from './floor-page.ts';
import { eyeDistance, sphereLighting } from '../../../src/scene/lighting.ts';
import { createSphereMaterial, createViewportTriangle } from '../../../src/shaders/sphere-material.ts';
import { setSpecular } from '../../../src/shaders/specular-uniforms.ts';
import { defaultState } from '../../../src/state/params.ts';

const q = new URLSearchParams(location.search);
const { renderer, w, h } = sphereRenderer(q);
const s = defaultState();
const materials = (['re', 'nh', 'error'] as const).map((model) => {
  const m = createSphereMaterial(model);
  setSpecular(m, sphereLighting(s));
  m.uniforms.uEyeDist.value = eyeDistance(s);
  return m;
});
const mesh = new Mesh(createViewportTriangle(), materials[0]);
mesh.frustumCulled = false;
const scene = new Scene().add(mesh);
const camera = new Camera();
squaresFrom(q, w, h).forEach((square, k) => {
  drawIn(renderer, square, h);
  mesh.material = materials[k] ?? mesh.material;
  renderer.render(scene, camera);
});
signalReady();
