/**
 * Figure 4's geometry: the view is an orthonormal right-handed basis; a normal's screen point maps back to
 * the normal (so dragging puts N under the pointer); the arcs of φ and θ span exactly those angles from −x
 * and +y; the hemisphere's outline holds every point of the hemisphere; the text states the angles.
 */
import { describe, expect, it } from 'vitest';
import {
  acosDeg,
  anglesFromNormal,
  normalFromAngles,
  vec3,
  type ReadonlyVec3,
} from '../../src/math/index.ts';
import {
  anglesAt,
  describeNormal,
  figure4Scene,
  hemisphereGrid,
  hemisphereOutline,
  normalAt,
  PHI_RADIUS,
  project,
  stepAngle,
  THETA_RADIUS,
  VIEW,
  viewBasis,
} from '../../src/scene/figure4-geometry.ts';

const angle = (a: ReadonlyVec3, b: ReadonlyVec3) =>
  acosDeg(vec3.dot(a, b) / (vec3.length(a) * vec3.length(b)));

describe('the view', () => {
  it.each([
    [0, 0],
    [35, 28],
    [-60, 45],
  ])('viewBasis(%s, %s) is orthonormal and right-handed, with y up', (az, el) => {
    const v = viewBasis(az, el);
    for (const a of [v.right, v.up, v.toward]) expect(vec3.length(a)).toBeCloseTo(1, 12);
    expect(vec3.dot(v.right, v.up)).toBeCloseTo(0, 12);
    expect(vec3.dot(v.up, v.toward)).toBeCloseTo(0, 12);
    const c = vec3.cross([0, 0, 0], v.right, v.up);
    for (let i = 0; i < 3; i++) expect(c[i]).toBeCloseTo(v.toward[i] as number, 12);
    expect(v.right[1]).toBeCloseTo(0, 12);
    expect(v.up[1]).toBeGreaterThan(0);
  });

  it('shows −x (the light’s side) to the left and +y up, with +z towards the reader', () => {
    expect(project([-1, 0, 0])[0]).toBeLessThan(0);
    expect(project([0, 1, 0])[1]).toBeGreaterThan(0.8);
    expect(project([0, 0, 1])[2]).toBeGreaterThan(0);
  });
});

describe('normalAt and anglesAt', () => {
  const normals: [number, number][] = [];
  for (let phi = 0; phi <= 180; phi += 15)
    for (let theta = 5; theta <= 175; theta += 17) normals.push([phi, theta]);

  it('put every normal of the hemisphere back under its own screen point', () => {
    let checked = 0;
    for (const [phi, theta] of normals) {
      const N = normalFromAngles([0, 0, 0], phi, theta);
      const [x, y, depth] = project(N);
      // A normal seen through the front of the sphere is hidden from the pointer by the front normal there,
      // unless that one is off the hemisphere (z < 0).
      const front = normalAt(x, y);
      // In degrees: acos near 1 resolves no better than acos(1 − ε) = 1.2e-6°, so 1e-5° is the float floor.
      if (depth < 0 && front[2] >= 0 && angle(front, N) > 1e-5) continue;
      expect(angle(front, N)).toBeLessThan(1e-5);
      const a = anglesAt(x, y);
      expect(a.thetaDeg).toBeCloseTo(theta, 6);
      if (theta > 1 && theta < 179) expect(a.phiDeg).toBeCloseTo(phi, 6);
      checked++;
    }
    expect(checked).toBeGreaterThan(normals.length / 2);
  });

  it('keep N on the hemisphere outside it: on the rim, N_z = 0, φ at an end of [0°, 180°]', () => {
    for (const [x, y] of [
      [-1.3, 0.9],
      [2, 2],
      [0, -1.4],
    ] as const) {
      const N = normalAt(x, y);
      expect(vec3.length(N)).toBeCloseTo(1, 12);
      expect(N[2]).toBeGreaterThanOrEqual(-1e-12);
      const { phiDeg, thetaDeg } = anglesAt(x, y);
      expect(phiDeg).toBeGreaterThanOrEqual(0);
      expect(phiDeg).toBeLessThanOrEqual(180);
      expect(thetaDeg).toBeCloseTo(anglesFromNormal(N).thetaDeg, 9);
    }
  });
});

describe('figure4Scene', () => {
  it.each([
    [90, 130, 55],
    [30, 20, 150],
    [160, 90, 90],
    [0, 180, 10],
  ])(
    '[L,E] = %s°, φ = %s°, θ = %s°: the vectors, the foot and arcs spanning exactly φ and θ',
    (le, phi, theta) => {
      const s = figure4Scene(le, phi, theta);
      expect(angle(s.L, s.E)).toBeCloseTo(le, 9);
      expect(s.L[0]).toBeLessThanOrEqual(1e-12);
      expect(s.L[1]).toBe(0);
      expect(anglesFromNormal(s.N).thetaDeg).toBeCloseTo(theta, 9);
      expect(s.foot[1]).toBe(0);
      const first = s.phiArc[0] as ReadonlyVec3,
        last = s.phiArc.at(-1) as ReadonlyVec3;
      expect(angle(first, [-1, 0, 0])).toBeCloseTo(0, 6);
      expect(angle(first, last)).toBeCloseTo(phi, 6);
      if (theta % 180 !== 0) expect(angle(last, s.foot)).toBeCloseTo(0, 6);
      for (const p of s.phiArc) {
        expect(p[1]).toBeCloseTo(0, 12);
        expect(vec3.length(p)).toBeCloseTo(PHI_RADIUS, 12);
      }
      const t0 = s.thetaArc[0] as ReadonlyVec3,
        t1 = s.thetaArc.at(-1) as ReadonlyVec3;
      expect(angle(t0, [0, 1, 0])).toBeCloseTo(0, 6);
      expect(angle(t1, s.N)).toBeCloseTo(0, 6);
      expect(angle(t0, t1)).toBeCloseTo(theta, 6);
      for (const p of s.thetaArc) expect(vec3.length(p)).toBeCloseTo(THETA_RADIUS, 12);
    },
  );

  it('states N’s angles and components, L and [L,E], ρ and ν in its text alternative', () => {
    const s = figure4Scene(90, 130, 55);
    const t = describeNormal(s);
    expect(t).toContain('φ = 130.0° from −x and θ = 55.0° from +y');
    expect(t).toContain(`N = [${s.N.map((c) => c.toFixed(3).replace('-', '−')).join(', ')}]`);
    expect(t).toContain('L = [−1.000, 0.000, 0.000] for [L,E] = 90.0°');
    expect(t).toMatch(/ρ = [\d.]+° and ν = [\d.]+°/);
  });
});

describe('hemisphereOutline', () => {
  /** Whether (x, y) is inside the polygon (even–odd rule), or within eps of its boundary. */
  const inside = (poly: [number, number][], x: number, y: number, eps = 1e-3) => {
    let odd = false;
    for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
      const [xi, yi] = poly[i] as [number, number],
        [xj, yj] = poly[j] as [number, number];
      const dx = xj - xi,
        dy = yj - yi;
      const t = Math.max(0, Math.min(1, ((x - xi) * dx + (y - yi) * dy) / (dx * dx + dy * dy || 1)));
      if (Math.hypot(xi + t * dx - x, yi + t * dy - y) < eps) return true;
      if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) odd = !odd;
    }
    return odd;
  };

  it('holds every point of the hemisphere’s grid and rim, and stays within the unit circle', () => {
    const poly = hemisphereOutline(VIEW, 180);
    for (const [x, y] of poly) expect(Math.hypot(x, y)).toBeLessThanOrEqual(1 + 1e-12);
    const { lines, rim } = hemisphereGrid();
    for (const p of [...lines.flat(), ...rim]) {
      const [x, y] = project(p);
      expect(inside(poly, x, y, 0.02)).toBe(true);
    }
    // Just inside the screen's circle, opposite where +z points, lies only the back of the sphere (z < 0).
    const [zx, zy] = project([0, 0, 1]);
    const k = -0.99 / Math.hypot(zx, zy);
    expect(inside(poly, zx * k, zy * k)).toBe(false);
    expect(normalAt(zx * k, zy * k)[2]).toBeCloseTo(0, 12);
  });
});

describe('stepAngle', () => {
  it('moves by the step and stays in [0°, 180°]', () => {
    expect(stepAngle(55, 1)).toBe(56);
    expect(stepAngle(0.5, -10)).toBe(0);
    expect(stepAngle(179, 10)).toBe(180);
  });
});
