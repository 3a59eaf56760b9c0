import { describe, expect, it } from 'vitest';
import {
  blinnPhongNormalization,
  cookTorrance,
  alphaFromBlinnExponent,
  normalizedBlinnPhong,
  normalizedPhong,
  threeJsBlinnPhong,
  vec3,
} from '../../src/math/index.ts';
import { defaultState, PARAMS } from '../../src/state/params.ts';
import { labValues, readoutRows } from '../../src/scene/lab-readout.ts';
import { sphereLighting, type LightingState } from '../../src/scene/lighting.ts';
import {
  LOBE_PANELS,
  lobeCaption,
  panelTitle,
  peakOfNormalizedLobes,
  type Lobe,
} from '../../src/scene/lobes.ts';
import { sphereHit } from '../../src/scene/sphere-hit.ts';

const state: LightingState = defaultState();
const LOBES = PARAMS.lobe.choices;

describe('the lab’s lobes', () => {
  it('every lobe choice has three panels; the paper’s are the paper’s models', () => {
    expect(Object.keys(LOBE_PANELS).sort()).toEqual([...LOBES].sort());
    expect(LOBE_PANELS.paper).toEqual(['re', 'nh', 'error']);
    expect(LOBE_PANELS.three).toContain('meshPhong');
  });

  it('the exposure is 1 over the largest normalised peak, so Phong, exact and (n + 8)/8π never clip', () => {
    // f = 4: (n + 8)/(8π) = (4r + 8)/(8π) = (r + 2)/(2π), the approximation equals Phong's peak.
    expect(peakOfNormalizedLobes(10, 4)).toBeCloseTo(12 / (2 * Math.PI), 14);
    expect(peakOfNormalizedLobes(10, 4)).toBeGreaterThan(blinnPhongNormalization(40, 'brdf'));
    for (const r of [0, 0.5, 10, 1000])
      for (const f of [0, 1, 4, 16]) {
        const k = peakOfNormalizedLobes(r, f);
        expect(Number.isFinite(1 / k) && k > 0).toBe(true);
        expect(k).toBeGreaterThanOrEqual(normalizedPhong(1, r));
        expect(k).toBeGreaterThanOrEqual(blinnPhongNormalization(f * r, 'brdf'));
      }
  });

  it('the readout’s readings are the math module’s, at every pixel, with no NaN at the extremes', () => {
    for (const lobe of LOBES)
      for (const s of [
        state,
        { ...state, le: 180 },
        { ...state, le: 0, r: 0, f: 0 },
        { ...state, r: 1000, f: 16, le: 30 },
        { ...state, eye: 'near' as const, light: 'point' as const, lightDist: 1.5, eyeDist: 1.5 },
      ]) {
        const lit = sphereLighting(s);
        const E0 = 1 / peakOfNormalizedLobes(s.r, s.f),
          n = s.f * s.r;
        for (let x = -1; x <= 1; x += 0.25)
          for (let y = -1; y <= 1; y += 0.25) {
            const hit = sphereHit(x, y, s.eye === 'near' ? s.eyeDist : 0);
            if (!hit) continue;
            const v = labValues(hit, lit, lobe, E0);
            for (const [, format] of readoutRows(lobe)) expect(format(v)).not.toMatch(/NaN|undefined/);
            const nl = Math.max(v.nl, 0);
            const { blinnExact, cookTorrance: ct, meshPhong, threeMinusExact } = v.readings;
            if (blinnExact) {
              expect(blinnExact.brdf).toBe(normalizedBlinnPhong(v.nh, n, 'brdf'));
              expect(blinnExact.pixel).toBeCloseTo(255 * Math.min(1, E0 * blinnExact.brdf * nl), 10);
            }
            if (ct) {
              const L = s.light === 'point' ? undefined : lit.light;
              if (L) expect(ct.brdf).toBe(cookTorrance(L, hit.P, hit.E, alphaFromBlinnExponent(n)));
              expect(ct.pixel).toBeLessThanOrEqual(255);
            }
            if (meshPhong && threeMinusExact) {
              expect(meshPhong.brdf).toBeCloseTo(threeJsBlinnPhong(v.nh, 1, n, 1), 12);
              expect(threeMinusExact.pixel).toBeCloseTo(
                255 * E0 * (meshPhong.brdf - normalizedBlinnPhong(v.nh, n, 'brdf')) * nl,
                9,
              );
            }
          }
      }
  });

  it('titles and captions show finite numbers for every lobe, at the extremes of r, f and [L,E]', () => {
    for (const lobe of LOBES as readonly Lobe[])
      for (const s of [
        { le: 90, r: 10, f: 4 },
        { le: 180, r: 0, f: 0 },
        { le: 0, r: 1000, f: 16 },
      ]) {
        const text = [...LOBE_PANELS[lobe].map((p) => panelTitle(p, s)), lobeCaption(lobe, s) ?? ''].join(
          ' ',
        );
        expect(text).not.toMatch(/NaN|Infinity|undefined/);
      }
    expect(lobeCaption('paper', state)).toBeNull();
    expect(lobeCaption('three', state)).toContain('0.909');
    expect(panelTitle('blinnExact', state)).toBe('Blinn–Phong exact: 1.838·(N·H)^40');
  });

  it('the three.js reading uses E·H of the constant H: with white specular F = 1 whatever it is', () => {
    const lit = sphereLighting({ ...state, le: 60 });
    const hit = { P: vec3.normalize([0, 0, 0], [-0.5, 0, 0.866]), E: [0, 0, 1] as [number, number, number] };
    const v = labValues(hit, lit, 'three', 1);
    expect(v.readings.meshPhong?.brdf).toBeCloseTo(threeJsBlinnPhong(v.nh, Math.cos(Math.PI / 6), 40, 1), 14);
    expect(v.readings.meshPhong?.brdf).toBeCloseTo(
      0.25 * blinnPhongNormalization(40, 'ndf') * v.nh ** 40,
      12,
    );
  });
});
