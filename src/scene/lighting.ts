/**
 * The light and eye of the sphere views, from the state: the paper's frame (section "Pixel Errors When N
 * Is Not Coplanar", E = [0, 0, 1], L = [−sin le, 0, cos le]) turned by the light's azimuth `az` about the
 * eye axis, so that a drag can put the light anywhere. az = 0 is the paper's frame itself.
 */
import {
  DEG,
  fromPaperFrame,
  halfVectorInFrame,
  lightInFrame,
  type FrameBasis,
  type Vec3,
} from '../math/index.ts';
import type { State } from '../state/params.ts';
import type { SpecularSettings } from '../shaders/specular-uniforms.ts';

/** The paper frame's axes for azimuth az: x = [cos az, −sin az, 0], y = [sin az, cos az, 0], z = E. */
export function azimuthBasis(azDeg: number): FrameBasis {
  const c = Math.cos(azDeg * DEG),
    s = Math.sin(azDeg * DEG);
  return { x: [c, -s, 0], y: [s, c, 0], z: [0, 0, 1] };
}

/** The unit direction to the light, L = [−sin le cos az, sin le sin az, cos le]. */
export function lightDirection(leDeg: number, azDeg: number): Vec3 {
  return fromPaperFrame([0, 0, 0], azimuthBasis(azDeg), lightInFrame([0, 0, 0], leDeg));
}

/** The unit half vector H between that light and the eye E = +z. */
export function halfDirection(leDeg: number, azDeg: number): Vec3 {
  return fromPaperFrame([0, 0, 0], azimuthBasis(azDeg), halfVectorInFrame([0, 0, 0], leDeg));
}

/** The settings that light a sphere view (the lab's, and its CPU drawing's). */
export type LightingState = Pick<
  State,
  'le' | 'az' | 'r' | 'f' | 'cutoff' | 'eye' | 'eyeDist' | 'light' | 'lightDist'
>;

/** The eye distance the sphere material and picking use: 0 for the eye at infinity. */
export function eyeDistance(s: Pick<State, 'eye' | 'eyeDist'>): number {
  return s.eye === 'near' ? s.eyeDist : 0;
}

/** The specular uniforms for a sphere view: a directional or point light, H constant when it can be. */
export function sphereLighting(s: LightingState): SpecularSettings {
  const dir = lightDirection(s.le, s.az);
  const pointLight = s.light === 'point';
  return {
    light: pointLight ? [dir[0] * s.lightDist, dir[1] * s.lightDist, dir[2] * s.lightDist] : dir,
    pointLight,
    half: halfDirection(s.le, s.az),
    constantHalf: !pointLight && s.eye === 'inf',
    r: s.r,
    f: s.f,
    cutoff: s.cutoff,
  };
}

/** The exact sphere's lighting (the fig=sphere contract): the paper's light, no azimuth, the eye at infinity. */
export function exactSphereLighting(s: LightingState): SpecularSettings {
  return sphereLighting({ ...s, az: 0, eye: 'inf', light: 'directional' });
}

/** A directional light at (le, az) seen from infinity, so H is constant: Figure 2's cells, Figure 3's columns. */
export function directionalLighting(
  leDeg: number,
  azDeg: number,
  r: number,
  f: number,
  cutoff: boolean,
): SpecularSettings {
  const light = lightDirection(leDeg, azDeg);
  return { light, pointLight: false, half: halfDirection(leDeg, azDeg), constantHalf: true, r, f, cutoff };
}
