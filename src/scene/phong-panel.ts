/**
 * The lab's three.js sphere (lobe 'three'): the unit sphere drawn by three.js's own MeshPhongMaterial,
 * specular only (colour black, specular white, shininess n = f·r, no ambient light), seen as the exact
 * spheres are (orthographic from +z, or from [0, 0, d] with the sphere inscribed) and lit by the same
 * light: a DirectionalLight towards L, or a PointLight at the light's position without fall-off (decay
 * 0), of intensity E, the lab's exposure. three.js then writes E·(N·L)·BRDF_BlinnPhong, clamped to 1
 * (the renderer does no tone mapping or colour conversion): threeJsBlinnPhong in src/math/physical-lobes.ts.
 * Its normals are interpolated over a 256 × 128 tessellation, so it differs from the exact sphere by a
 * few levels near the silhouette.
 */
import {
  Color,
  DirectionalLight,
  Mesh,
  MeshPhongMaterial,
  OrthographicCamera,
  PerspectiveCamera,
  PointLight,
  Scene,
  SphereGeometry,
  type WebGLRenderer,
} from 'three';
import type { SpecularSettings } from '../shaders/specular-uniforms.ts';

/** The three.js sphere: set it from the lab's settings, draw it into the current viewport, free it. */
export interface PhongPanel {
  update(s: SpecularSettings, eyeDist: number, exposure: number): void;
  draw(renderer: WebGLRenderer): void;
  dispose(): void;
}

/** three.js's MeshPhongMaterial sphere as the lab's 'three' lobe shows it (r187's BRDF_BlinnPhong). */
export function createPhongPanel(): PhongPanel {
  const geometry = new SphereGeometry(1, 256, 128);
  const material = new MeshPhongMaterial({ color: new Color(0, 0, 0), specular: new Color(1, 1, 1) });
  const directional = new DirectionalLight(0xffffff, 1);
  const point = new PointLight(0xffffff, 1, 0, 0);
  const scene = new Scene().add(new Mesh(geometry, material), directional, point);
  const ortho = new OrthographicCamera(-1, 1, 1, -1, 0.5, 4);
  ortho.position.z = 2;
  const perspective = new PerspectiveCamera(30, 1, 0.1, 100);
  let camera: OrthographicCamera | PerspectiveCamera = ortho;
  return {
    update(s, eyeDist, exposure) {
      material.shininess = s.f * s.r;
      directional.visible = !s.pointLight;
      point.visible = s.pointLight;
      directional.position.fromArray(s.light);
      // three.js normalises L + E, which is 0 for a light straight behind the sphere at [L,E] = 180°
      // (every visible point is unlit there, but 0·NaN is NaN): turn its light by 10⁻⁵ rad off the axis.
      if (!s.pointLight && s.light[2] < -1 + 1e-10) directional.position.set(1e-5, 0, -1);
      point.position.fromArray(s.light);
      directional.intensity = point.intensity = exposure;
      if (eyeDist > 0) {
        // The sphere inscribed in the view: the tangent rays make the half angle asin(1/d) with the axis.
        perspective.fov = (2 * Math.asin(1 / eyeDist) * 180) / Math.PI;
        perspective.position.z = eyeDist;
        perspective.updateProjectionMatrix();
        camera = perspective;
      } else camera = ortho;
    },
    draw: (renderer) => renderer.render(scene, camera),
    dispose() {
      geometry.dispose();
      material.dispose();
      directional.dispose();
      point.dispose();
    },
  };
}
