/**
 * Figure 1's geometry: the angles it shows come from the math module and agree with the plane's own
 * angles (R is L mirrored about N, H half way between L and E); ρ = 2ν while N·H ≥ 0; eq. 5's f matches
 * the paper's Table 1 where the diagram's ρ is Table 1's; the pointer maps back to the angles.
 */
import fs from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import {
  arcMiddle,
  coplanarVectors,
  describeCoplanar,
  leFromPoint,
  phiFromPoint,
  toDiagram,
} from '../../src/diagrams/figure1-geometry.ts';
import { normalFromAngles, vec3 } from '../../src/math/index.ts';

const published = JSON.parse(
  fs.readFileSync(fileURLToPath(new URL('../../src/data/published-tables.json', import.meta.url)), 'utf8'),
) as { table1: { rho_deg: number[]; f: number[] } };

/** An angle folded into [0°, 180°]. */
const fold = (deg: number) => {
  const a = ((deg % 360) + 360) % 360;
  return a > 180 ? 360 - a : a;
};

describe('coplanarVectors', () => {
  // The plane's angles, measured from E towards the light's side: L at [L,E], N at 90° − φ, R at twice N's
  // minus L's, H at half L's.
  const cases: [number, number][] = [];
  for (const le of [0, 30, 90, 135, 170, 180])
    for (const phi of [0, 20, 55, 90, 123, 180]) cases.push([le, phi]);

  it.each(cases)('[L,E] = %s°, φ = %s°: ρ and ν are the plane’s angles', (le, phi) => {
    const c = coplanarVectors(le, phi);
    const n = 90 - phi;
    expect(c.rhoDeg).toBeCloseTo(fold(2 * n - le), 6);
    expect(c.nuDeg).toBeCloseTo(fold(n - le / 2), 6);
    expect(c.betaDeg).toBeCloseTo(le / 2, 9);
    expect(c.alphaDeg).toBeCloseTo(fold(n - le), 6);
    // Eq. 1 holds exactly while N·H ≥ 0 (ν ≤ 90°), and not beyond.
    expect(c.eq1).toBe(c.nuDeg <= 90 + 1e-9);
    if (c.eq1) expect(c.rhoDeg).toBeCloseTo(2 * c.nuDeg, 9);
    expect(c.backLit).toBe(vec3.dot(c.N, c.L) < 0);
    // All five vectors lie in the xz-plane.
    for (const v of [c.L, c.N, c.E, c.R, c.H]) expect(Math.abs(v[1])).toBeLessThan(1e-12);
  });

  it('gives Table 1’s f where its ρ is Table 1’s (N placed so that ρ = 2ν = ρ_k at [L,E] = 90°)', () => {
    published.table1.rho_deg.forEach((rho, k) => {
      // H is 45° from E; N at ν = ρ/2 beyond H, away from E.
      const c = coplanarVectors(90, 45 - rho / 2);
      expect(c.rhoDeg).toBeCloseTo(rho, 9);
      const printed = published.table1.f[k] as number;
      const decimals = String(printed).split('.')[1]?.length ?? 0;
      expect(Math.abs((c.f as number) - printed)).toBeLessThanOrEqual(0.5 * 10 ** -decimals + 1e-12);
    });
  });

  it('has no finite f for ρ ≥ 90° (R.E is 0 there), and says so', () => {
    const c = coplanarVectors(90, 180);
    expect(c.rhoDeg).toBeGreaterThanOrEqual(90);
    expect(c.f).toBeNull();
    expect(describeCoplanar(c)).toContain('no finite f');
  });
});

describe('describeCoplanar', () => {
  it('states ρ, ν, 2ν and f, which read back as the computed values', () => {
    const c = coplanarVectors(120, 70);
    const t = describeCoplanar(c).replaceAll('−', '-');
    const num = (re: RegExp) => Number(re.exec(t)?.[1]);
    expect(num(/ρ = \[R,E\] = ([\d.]+)°/)).toBeCloseTo(c.rhoDeg, 2);
    expect(num(/ν = \[N,H\] = ([\d.]+)°/)).toBeCloseTo(c.nuDeg, 2);
    expect(num(/2ν = ([\d.]+)°/)).toBeCloseTo(2 * c.nuDeg, 2);
    expect(num(/f = ([\d.]+)/)).toBeCloseTo(c.f as number, 3);
    expect(t).toContain('ρ = 2ν (eq. 1)');
    expect(t).toContain('[L,E] = 120.0°');
  });
});

describe('describeCoplanar at the edges', () => {
  it('says when the light is behind the surface, and when H is only a limit (L = −E)', () => {
    const c = coplanarVectors(180, 90);
    expect(c.backLit).toBe(true);
    const t = describeCoplanar(c);
    expect(t).toContain('N·L < 0');
    expect(t).toContain('H is drawn as its limit');
    expect(c.H).toEqual([-1, 0, expect.closeTo(0, 12)]);
    expect(describeCoplanar(coplanarVectors(90, 55))).not.toContain('N·L < 0');
  });
});

describe('the pointer', () => {
  it('maps a diagram point back to N’s φ, kept on the eye’s side', () => {
    for (const phi of [0, 10, 45, 90, 150, 180]) {
      const [x, y] = toDiagram(normalFromAngles([0, 0, 0], phi, 90), 0.7);
      expect(phiFromPoint(x, y)).toBeCloseTo(phi, 9);
    }
    // Below the eye's half plane: the nearer end of the range.
    expect(phiFromPoint(-1, 0.2)).toBe(0);
    expect(phiFromPoint(1, 0.2)).toBe(180);
    expect(phiFromPoint(0, 0)).toBeNull();
  });

  it('maps a diagram point back to [L,E], with L kept on the −x side', () => {
    for (const le of [0, 30, 90, 160, 180]) {
      const [x, y] = toDiagram([-Math.sin((le * Math.PI) / 180), 0, Math.cos((le * Math.PI) / 180)], 1.2);
      expect(leFromPoint(x, y)).toBeCloseTo(le, 9);
    }
    expect(leFromPoint(0.5, -1)).toBe(0);
    expect(leFromPoint(0.5, 1)).toBe(180);
    expect(leFromPoint(0, 0)).toBeNull();
  });

  it('writes an angle’s value half way round its arc', () => {
    const c = coplanarVectors(90, 55);
    const [mx, my] = arcMiddle(c.R, c.E, 1);
    const m: [number, number, number] = [mx, 0, -my];
    expect(vec3.length(m)).toBeCloseTo(1, 12);
    expect(vec3.dot(m, c.R)).toBeCloseTo(vec3.dot(m, c.E), 12);
    expect(vec3.dot(m, c.E)).toBeCloseTo(Math.cos((c.rhoDeg / 2) * (Math.PI / 180)), 12);
  });
});
