/**
 * The lab's `lobe` setting (issue 6): every setting draws with no console errors and different pixels;
 * three.js's own MeshPhongMaterial sphere is threeJsBlinnPhong of src/math (so we know what three.js
 * draws), beside our exact normalised Blinn–Phong sphere and their difference; the readout shows the math
 * module's values of the models on screen; and switching lobes leaks no GPU memory.
 */
import { describe, expect, inject } from 'vitest';
import type { Page } from 'playwright-core';
import {
  blinnPhongNormalization,
  cookTorrance,
  alphaFromBlinnExponent,
  normalizedBlinnPhong,
  normalizedPhong,
  reDot,
  threeJsBlinnPhong,
  vec3,
  type Vec3,
} from '../../src/math/index.ts';
import { divergingColour } from '../../src/shaders/colormap.ts';
import { lightDirection } from '../../src/scene/lighting.ts';
import type { LabBox, LabGrid } from '../../src/scene/lab-arrange.ts';
import { sphereHit } from '../../src/scene/sphere-hit.ts';
import { openFigure } from '../support/browser.ts';
import { it } from '../support/page.ts';
import { readCanvas, type Pixels } from '../support/pixels.ts';

const LOBES = ['paper', 'normalized', 'three', 'beckmann'] as const;

/** The lab's hook with the members the lab adds (draw now, the renderer's program count). */
interface LabHook {
  memory(): { geometries: number; textures: number };
  set(patch: Record<string, unknown>): void;
  dispose(): void;
  draw(): void;
  programs(): number;
  grid(): LabGrid | null;
}

/** The lab's pixels and where its spheres are in them (CSS px, which are pixels here: the tests' DPR is 1). */
type LabPixels = Pixels & { spheres: LabBox[] };

/** Draws the lab and reads its canvas in the same task (the lab does not preserve its drawing buffer). */
async function readLab(page: Page): Promise<LabPixels> {
  const px = await readCanvas(page, '.lab-canvas', 'lab');
  const grid = await page.evaluate(() => (window.__renhDebug?.lab as unknown as LabHook).grid());
  if (!grid) throw new Error('the lab is not laid out');
  return { ...px, spheres: grid.spheres };
}

/** Sets the state through the hook and waits for the store's frame and the lab's redraw. */
async function setLab(page: Page, patch: Record<string, unknown>): Promise<void> {
  await page.evaluate(async (p) => {
    (window.__renhDebug?.lab as unknown as LabHook).set(p);
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  }, patch);
}

interface Scene {
  le: number;
  az: number;
  r: number;
  f: number;
  /** Eye distance, 0 at infinity. */
  eye: number;
  /** Point light distance, 0 for a directional light. */
  light: number;
}

/** The exposure the lab states: 1 over the largest normalised peak. */
const exposureOf = (s: Scene) =>
  1 /
  Math.max(
    normalizedPhong(1, s.r),
    blinnPhongNormalization(s.f * s.r, 'brdf'),
    blinnPhongNormalization(s.f * s.r, 'brdf-approx'),
  );

/** The pixel centre (i, j) of a cell × cell sphere: its point, eye direction, and the light there. */
function pointAt(s: Scene, i: number, j: number, cell: number) {
  const hit = sphereHit(((i + 0.5) / cell) * 2 - 1, 1 - ((j + 0.5) / cell) * 2, s.eye);
  if (!hit) return null;
  const dir = lightDirection(s.le, s.az);
  const L: Vec3 =
    s.light > 0
      ? vec3.normalize([0, 0, 0], vec3.sub([0, 0, 0], vec3.scale([0, 0, 0], dir, s.light), hit.P))
      : dir;
  const N = hit.P,
    E = hit.E;
  const s2 = vec3.add([0, 0, 0], L, E);
  const H = vec3.length(s2) > 1e-9 ? vec3.normalize([0, 0, 0], s2) : null;
  return {
    N,
    E,
    L,
    nl: vec3.dot(N, L),
    re: reDot(L, N, E),
    nh: H ? vec3.dot(N, H) : 0,
    eh: H ? vec3.dot(E, H) : 0,
  };
}

/**
 * Sphere k against `want` (RGB, or one channel for grey): the share of inside pixels within `tol` levels,
 * and the worst difference away from the silhouette (N·E ≥ 0.1), where the tessellated sphere of
 * three.js ends a pixel sooner than the exact one.
 */
function compare(
  px: LabPixels,
  k: number,
  s: Scene,
  want: (p: NonNullable<ReturnType<typeof pointAt>>) => number[],
  tol: number,
) {
  const box = px.spheres[k] as LabBox;
  const cell = box.width;
  let inside = 0,
    good = 0,
    worst = 0;
  for (let j = 0; j < cell; j++)
    for (let i = 0; i < cell; i++) {
      const p = pointAt(s, i, j, cell);
      if (!p) continue;
      inside++;
      const at = 4 * ((box.y + j) * px.width + box.x + i);
      const d = Math.max(...want(p).map((v, c) => Math.abs((px.data[at + c] as number) - v)));
      if (d <= tol) good++;
      if (vec3.dot(p.N, p.E) >= 0.1) worst = Math.max(worst, d);
    }
  return { share: good / inside, worst };
}

const SCENES: Scene[] = [
  { le: 90, az: 0, r: 10, f: 4, eye: 0, light: 0 },
  { le: 30, az: 0, r: 40, f: 4, eye: 0, light: 0 },
  { le: 120, az: 35, r: 5, f: 2.5, eye: 0, light: 0 },
  { le: 70, az: -20, r: 10, f: 4, eye: 4, light: 3 },
  { le: 0, az: 0, r: 0, f: 4, eye: 0, light: 0 },
  { le: 60, az: 10, r: 250, f: 4, eye: 0, light: 0 },
  { le: 150, az: 0, r: 20, f: 4, eye: 0, light: 0 },
  { le: 180, az: 0, r: 10, f: 4, eye: 0, light: 0 },
];

/** The lab state of a scene. */
const stateOf = (s: Scene) => ({
  le: s.le,
  az: s.az,
  r: s.r,
  f: s.f,
  eye: s.eye > 0 ? 'near' : 'inf',
  eyeDist: s.eye || 5,
  light: s.light > 0 ? 'point' : 'directional',
  lightDist: s.light || 5,
});

/** The URL query of a scene. */
const query = (s: Scene, lobe: string) =>
  `fig=lab&lobe=${lobe}&le=${s.le}&az=${s.az}&r=${s.r}&f=${s.f}` +
  (s.eye > 0 ? `&eye=near&eyeDist=${s.eye}` : '') +
  (s.light > 0 ? `&light=point&lightDist=${s.light}` : '');

describe('the lab’s lobes', () => {
  it('each setting is ready with no console errors, and its pixels differ from the others’', async ({
    page,
  }) => {
    const seen: string[] = [];
    for (const lobe of LOBES) {
      await page.setViewportSize({ width: 660, height: 420 });
      await openFigure(page, inject('baseUrl'), `fig=lab&lobe=${lobe}`);
      const px = await readLab(page);
      seen.push(Buffer.from(px.data).toString('base64'));
      expect(await page.locator('.lab-titles').textContent()).not.toBe('');
    }
    expect(new Set(seen).size).toBe(LOBES.length);
  });

  it('three.js’s MeshPhongMaterial draws threeJsBlinnPhong of src/math; our spheres draw reference.ts', async ({
    page,
  }) => {
    await page.setViewportSize({ width: 660, height: 420 });
    await openFigure(page, inject('baseUrl'), query(SCENES[0] as Scene, 'three'));
    for (const s of SCENES) {
      await setLab(page, stateOf(s));
      const px = await readLab(page);
      const E0 = exposureOf(s),
        n = s.f * s.r;
      const lit = (p: { nl: number }) => E0 * Math.max(p.nl, 0);
      const three = compare(
        px,
        0,
        s,
        (p) => [255 * Math.min(1, lit(p) * threeJsBlinnPhong(p.nh, p.eh, n, 1))],
        3,
      );
      const exact = compare(
        px,
        1,
        s,
        (p) => [255 * Math.min(1, lit(p) * normalizedBlinnPhong(p.nh, n, 'brdf'))],
        1,
      );
      const diff = compare(
        px,
        2,
        s,
        (p) =>
          divergingColour(
            255 * lit(p) * (threeJsBlinnPhong(p.nh, p.eh, n, 1) - normalizedBlinnPhong(p.nh, n, 'brdf')),
          ),
        1,
      );
      const label = JSON.stringify(s);
      // SwiftShader, 213-pixel spheres: three.js's worst is 1.5 levels (n = 1000), ours 0.5 (rounding).
      expect(three.share, `three.js ${label}`).toBeGreaterThanOrEqual(0.999);
      expect(three.worst, `three.js ${label}`).toBeLessThanOrEqual(3);
      expect(exact.share, `exact ${label}`).toBe(1);
      expect(diff.share, `difference ${label}`).toBe(1);
    }
  });

  it('the normalised and Cook–Torrance spheres draw normalizedPhong, normalizedBlinnPhong and cookTorrance', async ({
    page,
  }) => {
    await page.setViewportSize({ width: 660, height: 420 });
    await openFigure(page, inject('baseUrl'), 'fig=lab&lobe=normalized');
    for (const s of SCENES) {
      await setLab(page, stateOf(s));
      const E0 = exposureOf(s),
        n = s.f * s.r;
      const lit = (p: { nl: number }) => E0 * Math.max(p.nl, 0);
      const grey = (v: number) => [255 * Math.min(1, v)];
      const label = JSON.stringify(s);
      await setLab(page, { lobe: 'normalized' });
      let px = await readLab(page);
      const phong = compare(px, 0, s, (p) => grey(lit(p) * normalizedPhong(p.re, s.r)), 1);
      const approx = compare(px, 2, s, (p) => grey(lit(p) * normalizedBlinnPhong(p.nh, n, 'brdf-approx')), 1);
      expect(phong.share, `Phong ${label}`).toBe(1);
      expect(approx.share, `(n + 8)/8π ${label}`).toBe(1);
      await setLab(page, { lobe: 'beckmann' });
      px = await readLab(page);
      const alpha = alphaFromBlinnExponent(n);
      const ct = compare(px, 2, s, (p) => grey(lit(p) * cookTorrance(p.L, p.N, p.E, alpha)), 1);
      expect(ct.share, `Cook–Torrance ${label}`).toBeGreaterThanOrEqual(0.999);
      expect(ct.worst, `Cook–Torrance ${label}`).toBeLessThanOrEqual(2);
    }
  });

  it('the readout shows the math module’s values of the models on screen, at the highlight', async ({
    page,
  }) => {
    // [L,E] = 60°: at viewport (−0.5, 0), N = H = [−sin 30°, 0, cos 30°], R·E = N·H = 1, N·L = cos 30°.
    const s: Scene = { le: 60, az: 0, r: 10, f: 4, eye: 0, light: 0 };
    await openFigure(page, inject('baseUrl'), query(s, 'paper'));
    const N: Vec3 = [-0.5, 0, Math.sqrt(3) / 2],
      L = lightDirection(60, 0),
      E: Vec3 = [0, 0, 1];
    const nl = vec3.dot(N, L),
      E0 = exposureOf(s),
      n = 40;
    const pixel = (brdf: number) => 255 * Math.min(1, E0 * brdf * nl);
    const three = threeJsBlinnPhong(1, Math.sqrt(3) / 2, n, 1),
      exact = normalizedBlinnPhong(1, n, 'brdf');
    const want: Record<string, Record<string, number[]>> = {
      normalized: {
        'Phong (r+2)/2π': [normalizedPhong(1, 10), pixel(normalizedPhong(1, 10))],
        'Blinn–Phong exact': [exact, pixel(exact)],
        'Blinn–Phong (n+8)/8π': [
          normalizedBlinnPhong(1, n, 'brdf-approx'),
          pixel(normalizedBlinnPhong(1, n, 'brdf-approx')),
        ],
      },
      three: {
        'three.js': [three, pixel(three)],
        'Blinn–Phong exact': [exact, pixel(exact)],
        'three.js − exact': [255 * E0 * (three - exact) * nl],
      },
      beckmann: {
        'Cook–Torrance': [
          cookTorrance(L, N, E, alphaFromBlinnExponent(n)),
          pixel(cookTorrance(L, N, E, alphaFromBlinnExponent(n))),
        ],
      },
    };
    for (const [lobe, rows] of Object.entries(want)) {
      await setLab(page, { lobe });
      // Viewport point (−0.5, 0) of the first sphere: its outline rings it.
      const box = await page.locator('.lab-outline').first().boundingBox();
      if (!box) throw new Error('no lab outline');
      await page.mouse.move(box.x + 0.25 * box.width, box.y + box.height / 2);
      const shown = await page.evaluate(() => {
        const out: Record<string, string> = {};
        for (const dt of document.querySelectorAll('.lab-readout dt'))
          out[dt.textContent ?? ''] = dt.nextElementSibling?.textContent ?? '';
        return out;
      });
      // The readout writes a true minus sign (ui/format.ts).
      const num = (t: string) => Number(t.replace('−', '-'));
      expect(num(shown['N·L'] ?? ''), lobe).toBeCloseTo(nl, 2);
      for (const [label, values] of Object.entries(rows)) {
        const got = (shown[label] ?? '').match(/[-+−]?\d+\.\d+/g)?.map(num) ?? [];
        expect(got.length, `${lobe}: ${label} = ${shown[label]}`).toBe(values.length);
        // The pointer lands within a fraction of a pixel of the peak, where the lobes are flat and N·L
        // changes by about 0.5 per unit of viewport: 1 % covers it.
        values.forEach((v, i) =>
          expect(Math.abs((got[i] as number) - v), `${lobe}: ${label} = ${shown[label]}`).toBeLessThanOrEqual(
            0.01 * Math.abs(v) + 0.01,
          ),
        );
      }
    }
  });

  it('switching lobes 50 times leaves GPU memory and programs where they were; teardown frees all', async ({
    page,
  }) => {
    await page.setViewportSize({ width: 360, height: 320 });
    await openFigure(page, inject('baseUrl'), 'fig=lab');
    const result = await page.evaluate(async (lobes) => {
      const hook = window.__renhDebug?.lab as unknown as LabHook | undefined;
      if (!hook) throw new Error('no lab hook');
      const frame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const start = hook.memory();
      const memories: { geometries: number; textures: number }[] = [];
      const programs: number[] = [];
      const withThree: number[] = [];
      for (let i = 1; i <= 52; i++) {
        hook.set({ lobe: lobes[i % lobes.length], r: 5 + (i % 7), le: (i * 13) % 181 });
        await frame();
        if (lobes[i % lobes.length] === 'three') withThree.push(hook.memory().geometries);
        if (i % lobes.length === 0) {
          memories.push(hook.memory());
          programs.push(hook.programs());
        }
      }
      const during = hook.memory();
      hook.dispose();
      return { start, memories, programs, withThree, during, end: hook.memory() };
    }, LOBES);
    // The three.js sphere's geometry is counted while it is shown (so a leak would show) ...
    expect(new Set(result.withThree)).toEqual(new Set([result.start.geometries + 1]));
    // ... and back on 'paper' after every full cycle: the three.js sphere's geometry was freed each time.
    for (const m of result.memories) expect(m).toEqual(result.start);
    expect(result.during).toEqual(result.start);
    // Programs are cached per material and define set, so they stop growing after the first cycle.
    expect(new Set(result.programs.slice(1)).size).toBe(1);
    expect(result.programs.at(-1)).toBe(result.programs[0]);
    expect(result.end).toEqual({ geometries: 0, textures: 0 });
  });
});
