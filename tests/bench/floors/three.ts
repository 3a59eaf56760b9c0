/**
 * The lab's floor (npm run bench, floors.ts): three.js drawing three ray-cast unit spheres with one
 * minimal ShaderMaterial (a Phong highlight, no defines, no readouts, no DOM besides the canvas), on a
 * canvas of the size `?w=&h=` (CSS px) the lab's has, each sphere in the square the lab draws it in
 * (`?s=x,y,side;…`, CSS px from the canvas' top left; without it, side by side). The root gets data-ready
 * and a `ready` event once the first frame is drawn, as the embed page's does.
 */
import { BufferAttribute, BufferGeometry, Camera, Mesh, Scene, ShaderMaterial } from 'three';
import { drawIn, signalReady, sphereRenderer, squaresFrom } from './floor-page.ts';

const q = new URLSearchParams(location.search);
const { renderer, w, h } = sphereRenderer(q);
const geometry = new BufferGeometry();
geometry.setAttribute('position', new BufferAttribute(new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), 3));
const material = new ShaderMaterial({
  vertexShader: `varying vec2 vP; void main() { vP = position.xy; gl_Position = vec4(position.xy, 0.0, 1.0); }`,
  fragmentShader: `
    varying vec2 vP;
    void main() {
      float d = dot(vP, vP);
      if (d > 1.0) { gl_FragColor = vec4(0.0, 0.0, 0.0, 1.0); return; }
      vec3 N = vec3(vP, sqrt(1.0 - d));
      vec3 L = normalize(vec3(1.0, 0.0, 1.0));
      vec3 R = reflect(-L, N);
      float s = pow(max(R.z, 0.0), 10.0);
      gl_FragColor = vec4(vec3(s), 1.0);
    }`,
  depthTest: false,
  depthWrite: false,
});
const mesh = new Mesh(geometry, material);
mesh.frustumCulled = false;
const scene = new Scene().add(mesh);
const camera = new Camera();
for (const square of squaresFrom(q, w, h)) {
  drawIn(renderer, square, h);
  renderer.render(scene, camera);
}
signalReady();
