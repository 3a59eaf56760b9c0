/**
 * Figure 4 in three.js: the translucent hemisphere of normals lit from L (the lab's lighting frame at
 * azimuth 0, which is the paper's frame), its grid and rim, the axes, and E, L and N as arrows, seen with
 * Figure 4's one orthographic view (figure4-geometry.ts), so that the SVG layer's arcs and letters sit on
 * them. Draws on demand through the shared GlView.
 */
import {
  AmbientLight,
  BufferGeometry,
  Color,
  ConeGeometry,
  CylinderGeometry,
  DirectionalLight,
  DoubleSide,
  Line,
  LineBasicMaterial,
  LinearSRGBColorSpace,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  OrthographicCamera,
  Scene,
  SphereGeometry,
  Vector3,
  type Material,
} from 'three';
import type { ReadonlyVec3 } from '../math/index.ts';
import type { Store } from '../state/store.ts';
import { hemisphereGrid, VIEW, VIEW_HALF, type Figure4Scene } from './figure4-geometry.ts';
import { AXES } from './figure4-svg.ts';
import { createGlView, type GlView } from './gl-view.ts';
import { lightDirection } from './lighting.ts';

/** The colours Figure 4 draws with, as CSS colour strings read from the page's theme. */
export interface Figure4Colours {
  bg: string;
  panel: string;
  rule: string;
  muted: string;
  L: string;
  E: string;
  N: string;
}

/** A three.js colour from a CSS colour, taken as it is (the renderer writes colours unconverted). */
function colour(css: string): Color {
  return new Color().setStyle(css, LinearSRGBColorSpace);
}

/** A line through frame points. */
function lineGeometry(points: readonly ReadonlyVec3[]): BufferGeometry {
  return new BufferGeometry().setFromPoints(points.map((p) => new Vector3(p[0], p[1], p[2])));
}

/** The translucent hemisphere N_z ≥ 0 and its light, added to `scene`. */
function hemisphere(scene: Scene) {
  // three.js's sphere is [−cos φ sin θ, cos θ, sin φ sin θ], the paper's N(φ, θ).
  const geometry = new SphereGeometry(1, 48, 24, 0, Math.PI, 0, Math.PI);
  const material = new MeshLambertMaterial({
    transparent: true,
    opacity: 0.4,
    side: DoubleSide,
    depthWrite: false,
  });
  const sun = new DirectionalLight(0xffffff, 1.2);
  const ambient = new AmbientLight(0xffffff, 1.6);
  scene.add(new Mesh(geometry, material), sun, sun.target, ambient);
  return { geometry, material, sun };
}

/** The hemisphere's grid and rim, and the axes, added to `scene`. */
function gridLines(scene: Scene) {
  const grid = hemisphereGrid();
  const materials = {
    grid: new LineBasicMaterial({ transparent: true, opacity: 0.8 }),
    rim: new LineBasicMaterial(),
    axis: new LineBasicMaterial(),
  };
  const gridGeoms = grid.lines.map(lineGeometry);
  const rimGeom = lineGeometry(grid.rim);
  const axisGeoms = AXES.map((a) => lineGeometry([a.from, a.to]));
  for (const g of gridGeoms) scene.add(new Line(g, materials.grid));
  scene.add(new Line(rimGeom, materials.rim));
  for (const g of axisGeoms) scene.add(new Line(g, materials.axis));
  return { materials, geometries: [rimGeom, ...gridGeoms, ...axisGeoms] };
}

/** E, L and N as arrows added to `scene` (a unit shaft and head, turned and placed per vector). */
function arrows(scene: Scene) {
  const shaft = new CylinderGeometry(0.016, 0.016, 1, 12);
  shaft.translate(0, 0.5, 0);
  const head = new ConeGeometry(0.05, 0.13, 16);
  head.translate(0, -0.065, 0);
  const materials = { E: new MeshBasicMaterial(), L: new MeshBasicMaterial(), N: new MeshBasicMaterial() };
  const meshes = (['E', 'L', 'N'] as const).map((name) => {
    const s = new Mesh(shaft, materials[name]),
      h = new Mesh(head, materials[name]);
    scene.add(s, h);
    return { name, s, h };
  });
  const up = new Vector3(0, 1, 0);
  /** Points the arrows along the scene's vectors. */
  const place = (f: Figure4Scene) => {
    for (const a of meshes) {
      const v = f[a.name];
      const dir = new Vector3(v[0], v[1], v[2]).normalize();
      a.s.quaternion.setFromUnitVectors(up, dir);
      a.s.scale.set(1, 0.88, 1);
      a.h.quaternion.setFromUnitVectors(up, dir);
      a.h.position.copy(dir);
    }
  };
  return { materials, geometries: [shaft, head], place };
}

/** Figure 4's three.js drawing on `canvas`, and `show` to redraw it for a scene and colours. */
export function createFigure4Gl(
  canvas: HTMLCanvasElement,
  store: Store,
): { view: GlView; show(s: Figure4Scene, c: Figure4Colours): void; resize(px: number): void } {
  const scene = new Scene();
  const camera = new OrthographicCamera(-VIEW_HALF, VIEW_HALF, VIEW_HALF, -VIEW_HALF, 0.1, 20);
  camera.up.set(...VIEW.up);
  camera.position.set(VIEW.toward[0] * 5, VIEW.toward[1] * 5, VIEW.toward[2] * 5);
  camera.lookAt(0, 0, 0);
  const dome = hemisphere(scene),
    lines = gridLines(scene),
    vectors = arrows(scene);

  let size = 1;
  const view = createGlView(canvas, {
    name: 'normal',
    store,
    resources: {
      geometries: [dome.geometry, ...lines.geometries, ...vectors.geometries],
      materials: [
        dome.material,
        ...Object.values(lines.materials),
        ...Object.values(vectors.materials),
      ] as Material[],
    },
    draw(renderer) {
      renderer.setViewport(0, 0, size, size);
      renderer.setScissor(0, 0, size, size);
      renderer.render(scene, camera);
    },
    debug: { draw: () => view.draw() },
  });
  return {
    view,
    resize(px) {
      size = Math.max(1, Math.round(px));
      view.renderer.setSize(size, size);
    },
    show(s, c) {
      view.renderer.setClearColor(colour(c.bg), 1);
      dome.material.color = colour(c.panel);
      lines.materials.grid.color = colour(c.rule);
      lines.materials.rim.color = colour(c.muted);
      lines.materials.axis.color = colour(c.muted);
      for (const name of ['E', 'L', 'N'] as const) vectors.materials[name].color = colour(c[name]);
      const dir = lightDirection(s.leDeg, 0);
      dome.sun.position.set(dir[0], dir[1], dir[2]);
      vectors.place(s);
      view.request();
    },
  };
}
