/**
 * The lab's floor (npm run bench, floors.ts): three.js drawing three ray-cast unit spheres side by side
 * with one minimal ShaderMaterial (a Phong highlight, no defines, no readouts, no DOM besides the canvas),
 * at the size `?w=&h=` (CSS px) the lab's canvas has. The root gets data-ready and a `ready` event once
 * the first frame is drawn, as the embed page's does.
 */
import { BufferAttribute, BufferGeometry, Camera, Mesh, Scene, ShaderMaterial, WebGLRenderer } from 'three';

const q = new URLSearchParams(location.search);
const w = Number(q.get('w')) || 900,
  h = Number(q.get('h')) || 300;
const canvas = document.getElementById('c') as HTMLCanvasElement;
const renderer = new WebGLRenderer({ canvas, antialias: false });
renderer.setPixelRatio(devicePixelRatio || 1);
renderer.setSize(w, h);
renderer.setScissorTest(true);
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
const cell = Math.min(w / 3, h);
for (let k = 0; k < 3; k++) {
  renderer.setViewport(k * cell, 0, cell, cell);
  renderer.setScissor(k * cell, 0, cell, cell);
  renderer.render(scene, camera);
}
document.documentElement.dataset.ready = 'true';
document.documentElement.dispatchEvent(new CustomEvent('ready', { bubbles: true }));
