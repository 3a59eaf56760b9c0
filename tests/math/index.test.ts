import { describe, expect, it } from 'vitest';
import * as math from '../../src/math/index.ts';

/**
 * The public API through its one entry (the names other projects import), each function called on a
 * geometry whose answer is known by hand: E = z, L at [L,E] = 90° in the xz-plane, so H is at 45°.
 */
describe('src/math/index.ts', () => {
  const E = math.EYE;
  const L = math.lightInFrame([0, 0, 0], 90);
  const H = math.halfVectorInFrame([0, 0, 0], 90);
  const near = (a: number, b: number) => expect(a).toBeCloseTo(b, 12);

  it('vectors and angles: at N = H the reflection meets the eye (R = E, ρ = ν = 0)', () => {
    near(math.vec3.length(L), 1);
    near(math.vec3.dot(math.halfVector([0, 0, 0], L, E), H), 1);
    near(math.vec3.dot(math.reflectLight([0, 0, 0], L, H), E), 1);
    near(math.vec3.dot(math.reflectEye([0, 0, 0], E, H), L), 1);
    near(math.reDot(L, H, E), 1);
    near(math.nhDot(L, H, E), 1);
    expect(math.rhoDeg(L, H, E)).toBeLessThan(1e-6);
    expect(math.nuDeg(L, H, E)).toBeLessThan(1e-6);
    near(math.alphaDeg(L, H), 45);
    near(math.betaDeg(L, E), 45);
    const u = math.unit([0, 0, 0], 'v', [3, 0, 4]);
    near(u[0], 0.6);
    near(u[2], 0.8);
  });

  it('models and identities: zero error at the highlight, f = 4 at its centre, eq. 10 = 0', () => {
    expect(math.phongSpecular(1, 10)).toBe(1);
    expect(math.blinnSpecular(0.5, 2)).toBe(0.25);
    expect(math.pixelError(1, 1, 10, 4)).toBe(0);
    expect(math.coplanarRhoDeg(30)).toBe(60);
    near(math.coplanarReFromNh(Math.SQRT1_2), 0);
    expect(math.requiredF(0)).toBe(4);
    near(math.cosRhoEq7(0, 45, 90), 1);
    near(math.cosRhoEq8H(L, H, H), 1);
    near(math.cosRhoEq8(L, E, H), 1);
    near(math.reEq9(1, 0), 1);
    const N = math.normalFromAngles([0, 0, 0], 30, 60);
    near(math.eq10(L, E, N), 0);
    const { gram, detSquared } = math.eq11(L, E, N);
    near(gram, detSquared);
    expect(math.blinnExponent(10)).toBe(40);
    expect(math.phongExponent(40)).toBe(10);
  });

  it('the frame, the surface and the tables agree with one another', () => {
    const N = math.normalFromAngles([0, 0, 0], 30, 60);
    const back = math.anglesFromNormal(N);
    near(back.phiDeg, 30);
    near(back.thetaDeg, 60);
    const f = math.toPaperFrame(L, N, E);
    near(f.leDeg, 90);
    near(math.vec3.dot(math.fromPaperFrame([0, 0, 0], f.basis, f.normal), N), 1);
    near(math.coplanarPixelError(0, 10), 0);
    const s = math.errorSurface({ leDeg: 90, r: 10, nPhi: 7, nTheta: 7 });
    expect(s.z).toHaveLength(49);
    expect(math.surfaceStats([1, 3]).mean).toBe(2);
    const m = math.maxPixelError(90, 10);
    near(m.value, 255 / 4); // at [L,E] = 90°, f = 4: 255(p^{2r} − p^{4r}) peaks at 1/4
    // The tables on the paper's axes: Table 1 at ρ = 5° is eq. 5 there, Table 3 at 90° the peak above.
    const t = math.computeTables();
    expect(t.table1.rho_deg[0]).toBe(5);
    expect(t.table1.f[0]).toBe(math.requiredF(5));
    expect(t.table2.error[0]?.[0]).toBe(math.coplanarPixelError(10, 5));
    expect(t.table3.le_deg[3]).toBe(90);
    near(t.table3.max_error[0]?.[3] as number, 255 / 4);
  });
});
