/**
 * Figure 3's three shapes as three.js meshes, placed as both drawings show them (a row each): a bottle cap
 * tipped towards the eye, a cylinder lying across H, a sphere.
 */
import { CylinderGeometry, Mesh, SphereGeometry, Vector3, type BufferGeometry } from 'three';
import { vec3, type Vec3 } from '../math/index.ts';
import { createBottleCap } from './bottle-cap.ts';
import { figure3Half } from './quadrics-frame.ts';

/** The cylinder's axis: across H, so that some normals meet H (a full-length highlight line), tilted 25° out of the picture so its top shows. */
function cylinderAxis(): Vec3 {
  const H = figure3Half();
  const across = vec3.normalize([0, 0, 0], vec3.cross([0, 0, 0], H, [0, 0, 1]));
  const out = vec3.normalize([0, 0, 0], vec3.cross([0, 0, 0], across, H));
  const t = (25 * Math.PI) / 180;
  return vec3.normalize(
    [0, 0, 0],
    vec3.scaleAndAdd([0, 0, 0], vec3.scale([0, 0, 0], across, Math.cos(t)), out, Math.sin(t)),
  );
}

/** Figure 3's three shapes, placed as drawn (a row each): the cap tipped towards the eye, the cylinder across H. */
export function createQuadricMeshes(): Mesh[] {
  const geometries: BufferGeometry[] = [
    createBottleCap(),
    new CylinderGeometry(0.5, 0.5, 1.45, 96, 1),
    new SphereGeometry(0.85, 64, 32),
  ];
  const meshes = geometries.map((g) => new Mesh(g));
  (meshes[0] as Mesh).rotation.set(0.9, 0, 0);
  (meshes[1] as Mesh).quaternion.setFromUnitVectors(new Vector3(0, 1, 0), new Vector3(...cylinderAxis()));
  for (const m of meshes) m.updateMatrixWorld();
  return meshes;
}
