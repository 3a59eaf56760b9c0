/**
 * The GLSL chunks agree with the TypeScript they mirror (deck.gl/luma.gl style): one table of cases per
 * function, run through src/math (or colormap.ts, sphere-hit.ts) in Node and through the GPU (a fragment
 * shader writing a float render target, read back), compared with an explicit tolerance. Inputs are
 * rounded to float32 first, as the GPU sees them.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createServer, type ViteDevServer } from 'vite';
import type { Page } from 'playwright-core';
import {
  alphaFromBlinnExponent,
  beckmannD,
  blinnPhongNormalization,
  blinnSpecular,
  cookTorrance,
  cookTorranceG,
  ehDot,
  nhDot,
  normalizedBlinnPhong,
  normalizedPhong,
  phongSpecular,
  pixelError,
  reDot,
  threeJsBlinnPhong,
  type BlinnPhongNormalization,
  type Vec3,
} from '../../src/math/index.ts';
import { clampedPow } from '../../src/math/models.ts';
import { BLINN_PHONG_KIND } from '../../src/shaders/chunks/blinn-phong-normalization.glsl.ts';
import { divergingColour } from '../../src/shaders/colormap.ts';
import { sphereHit } from '../../src/scene/sphere-hit.ts';
import { collectErrors, connect, type Browser } from '../support/browser.ts';
import type { KernelFn } from '../support/glsl-kernel.ts';

let server: ViteDevServer, browser: Browser, page: Page, errors: string[];
beforeAll(async () => {
  server = await createServer({
    configFile: false,
    root: process.cwd(),
    logLevel: 'warn',
    server: { host: '127.0.0.1', port: 0, hmr: false },
    optimizeDeps: { noDiscovery: true, include: [] },
  });
  await server.listen();
  browser = await connect();
  page = await browser.context.newPage();
  errors = collectErrors(page);
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('vite dev server did not report a URL');
  await page.goto(new URL('tests/support/glsl-kernel.html', url).href);
  await page.waitForFunction(() => typeof window.__glslKernel === 'function', null, { timeout: 60_000 });
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
});

const f32 = (cases: number[][]) => cases.map((c) => c.map((v) => Math.fround(v)));

/**
 * The relative tolerance of a power x^e computed as exp(e·log x) in float32: log x carries an absolute
 * error of about 2 ulp of 1 (2.4e-7), which the exponent multiplies; plus 1e-5 for exp itself.
 */
const powRel = (e: number) => 1e-5 + e * 2.4e-7;

/** The GPU's 4 outputs per case. */
async function gpu(fn: KernelFn, cases: number[][]): Promise<number[][]> {
  const flat = await page.evaluate(([f, c]) => window.__glslKernel?.(f, c) ?? [], [fn, cases] as const);
  return cases.map((_, i) => flat.slice(4 * i, 4 * i + 4));
}

/** Expects |gpu − ts| ≤ abs + rel·|ts| for every case, naming the case that fails. */
function agree(got: number[], want: number[], abs: number, rel: number, label: string) {
  want.forEach((w, i) => {
    const g = got[i] as number;
    expect(Math.abs(g - w), `${label}: GPU ${g} vs TS ${w}`).toBeLessThanOrEqual(abs + rel * Math.abs(w));
  });
}

/** Unit vectors spread over the sphere, plus the axes and some near-degenerate ones. */
function unitVectors(count: number): Vec3[] {
  const out: Vec3[] = [
    [0, 0, 1],
    [0, 0, -1],
    [1, 0, 0],
    [0, 1, 0],
    [-Math.SQRT1_2, 0, Math.SQRT1_2],
  ];
  for (let k = 0; k < count; k++) {
    const z = 1 - (2 * (k + 0.5)) / count,
      t = k * 2.399963229728653;
    const s = Math.sqrt(1 - z * z);
    out.push([s * Math.cos(t), s * Math.sin(t), z]);
  }
  return out;
}

describe('GLSL chunks agree with the math module', () => {
  it('clampedPow: max(x, 0)^e with 0^0 = 1, within 1e-6 + powRel(e) relative', async () => {
    const xs = [-1, -0.3, 0, 1e-6, 1e-3, 0.25, 0.5, 0.9, 0.999, 1, 1.0000001];
    const es = [0, 0.5, 1, 2, 10, 40, 200, 1000];
    const cases = f32(xs.flatMap((x) => es.map((e) => [x, e])));
    const out = await gpu('clampedPow', cases);
    cases.forEach((c, i) =>
      agree(
        [out[i]?.[0] as number],
        [clampedPow(c[0] as number, c[1] as number)],
        1e-6,
        powRel(c[1] as number),
        `(${c.join(', ')})`,
      ),
    );
  });

  it('reDot, nhDot and ehDot for unit L, N, E (nhDot = 0 where L = −E), within 1e-6', async () => {
    const vs = unitVectors(7);
    const cases = f32(
      vs.flatMap((L) => vs.flatMap((N) => vs.slice(0, 5).map((E) => [...L, 0, ...N, 0, ...E]))),
    );
    const re = await gpu('reDot', cases),
      nh = await gpu('nhDot', cases),
      eh = await gpu('ehDot', cases);
    cases.forEach((c, i) => {
      const L = c.slice(0, 3) as Vec3,
        N = c.slice(4, 7) as Vec3,
        E = c.slice(8, 11) as Vec3;
      agree([re[i]?.[0] as number], [reDot(L, N, E)], 1e-6, 0, `reDot ${String(c)}`);
      const opposite = L.every((v, k) => v === -(E[k] as number));
      agree([nh[i]?.[0] as number], [opposite ? 0 : nhDot(L, N, E)], 1e-6, 0, `nhDot ${String(c)}`);
      // x = (1 + L·E)/2 carries float32 rounding δ ≲ 1.5e-7, and |√(x + δ) − √x| ≤ min(√δ, δ/(2√x)).
      const x = (1 + L[0] * E[0] + L[1] * E[1] + L[2] * E[2]) / 2;
      const tol = 1e-6 + Math.min(Math.sqrt(1.5e-7), 1.5e-7 / (2 * Math.sqrt(Math.max(x, 1e-30))));
      agree([eh[i]?.[0] as number], [ehDot(L, E)], tol, 0, `ehDot ${String(c)}`);
    });
  });

  it('phongSpecular, blinnSpecular and pixelError, clamped and cut off alike (pixelError within ~1e-3 levels)', async () => {
    const dots = [-0.5, 0, 0.3, 0.9, 0.99, 1],
      exps = [0, 1, 10, 50],
      nls = [-0.1, 0, 0.2];
    const cases = f32(
      dots.flatMap((d) => exps.flatMap((e) => nls.flatMap((nl) => [0, 1].map((cut) => [d, e, nl, cut])))),
    );
    const phong = await gpu('phongSpecular', cases),
      blinn = await gpu('blinnSpecular', cases);
    cases.forEach(([d, e, nl, cut], i) => {
      agree(
        [phong[i]?.[0] as number],
        [phongSpecular(d as number, e as number, nl, cut === 1)],
        1e-6,
        powRel(e as number),
        `phong ${d},${e},${nl},${cut}`,
      );
      agree(
        [blinn[i]?.[0] as number],
        [blinnSpecular(d as number, e as number, nl, cut === 1)],
        1e-6,
        powRel(e as number),
        `blinn ${d},${e},${nl},${cut}`,
      );
    });
    const errorCases = f32(
      dots.flatMap((re) =>
        [0.5, 0.95, 0.999].flatMap((nh) =>
          [1, 10, 50].flatMap((r) =>
            [1, 4].flatMap((f) => nls.flatMap((nl) => [0, 1].map((cut) => [re, nh, r, f, nl, cut, 0, 0]))),
          ),
        ),
      ),
    );
    const err = await gpu('pixelError', errorCases);
    errorCases.forEach(([re, nh, r, f, nl, cut], i) => {
      const [a, b, er, ef] = [re, nh, r, f] as number[] as [number, number, number, number];
      // In pixel levels: 1e-3 plus each term's power tolerance, scaled by 255.
      const tol = 1e-3 + 255 * (clampedPow(a, er) * powRel(er) + clampedPow(b, ef * er) * powRel(ef * er));
      agree(
        [err[i]?.[0] as number],
        [pixelError(a, b, er, ef, nl, cut === 1)],
        tol,
        0,
        `pixelError ${re},${nh},${r},${f},${nl},${cut}`,
      );
    });
  });

  it('divergingColour: the colour map of colormap.ts, within 1e-5 (every segment, each stop, out of range)', async () => {
    // Every stop's error (x = 0 … 10: e = ±255·(x/5 − 1)²) and a sweep through every segment.
    const stops = Array.from({ length: 11 }, (_, k) => Math.sign(k - 5) * 255 * (k / 5 - 1) ** 2);
    const sweep = Array.from({ length: 103 }, (_, k) => -255 + 5 * k);
    const es = [-400, -0.5, 0.5, 254.9, 400, ...stops, ...sweep];
    const out = await gpu('divergingColour', f32(es.map((e) => [e])));
    es.forEach((e, i) =>
      agree(
        (out[i] as number[]).slice(0, 3),
        divergingColour(Math.fround(e)).map((v) => v / 255),
        1e-5,
        0,
        `e = ${e}`,
      ),
    );
  });

  it('normalizedPhong, blinnPhongNormalization (each kind) and normalizedBlinnPhong, within 2e-6 + powRel relative', async () => {
    const dots = [-0.5, 0, 0.3, 0.9, 0.99, 0.9999, 1],
      exps = [0, 0.5, 1, 4, 10, 40, 200, 1000, 16000];
    const phongCases = f32(dots.flatMap((d) => exps.map((e) => [d, e])));
    const phong = await gpu('normalizedPhong', phongCases);
    phongCases.forEach(([d, e], i) =>
      agree(
        [phong[i]?.[0] as number],
        [normalizedPhong(d as number, e as number)],
        1e-6,
        2e-6 + powRel(e as number),
        `normalizedPhong ${d},${e}`,
      ),
    );
    const kinds = Object.keys(BLINN_PHONG_KIND) as BlinnPhongNormalization[];
    const kCases = f32(exps.flatMap((e) => kinds.map((k) => [e, BLINN_PHONG_KIND[k]])));
    const k = await gpu('blinnPhongNormalization', kCases);
    kCases.forEach(([e, kind], i) =>
      agree(
        [k[i]?.[0] as number],
        [blinnPhongNormalization(e as number, kinds[kind as number])],
        0,
        2e-6,
        `blinnPhongNormalization ${e},${kinds[kind as number]}`,
      ),
    );
    const bCases = f32(
      dots.flatMap((d) => exps.flatMap((e) => kinds.map((kd) => [d, e, BLINN_PHONG_KIND[kd]]))),
    );
    const blinn = await gpu('normalizedBlinnPhong', bCases);
    bCases.forEach(([d, e, kind], i) =>
      agree(
        [blinn[i]?.[0] as number],
        [normalizedBlinnPhong(d as number, e as number, kinds[kind as number])],
        1e-6,
        2e-6 + powRel(e as number),
        `normalizedBlinnPhong ${d},${e},${kinds[kind as number]}`,
      ),
    );
  });

  it("threeJsBlinnPhong: three.js's BRDF_BlinnPhong with Epic's Fresnel, within 1e-5 + powRel relative", async () => {
    const nhs = [-0.2, 0, 0.5, 0.9, 0.999, 1, 1.001],
      ehs = [-0.1, 0, 0.2, 0.7071, 1, 1.2],
      ns = [0, 1, 10, 40, 400],
      f0s = [0, 0.04, 1];
    const cases = f32(
      nhs.flatMap((nh) => ehs.flatMap((eh) => ns.flatMap((n) => f0s.map((f0) => [nh, eh, n, f0])))),
    );
    const out = await gpu('threeJsBlinnPhong', cases);
    cases.forEach(([nh, eh, n, f0], i) =>
      agree(
        [out[i]?.[0] as number],
        [threeJsBlinnPhong(nh as number, eh as number, n as number, f0 as number)],
        1e-6,
        1e-5 + powRel(n as number),
        `threeJsBlinnPhong ${nh},${eh},${n},${f0}`,
      ),
    );
  });

  it('alphaFromBlinnExponent and beckmannD, within 1e-5 + 2.4e-7·(1/α² + |exponent|) relative', async () => {
    const ns = [0, 1, 10, 40, 400, 16000];
    const aCases = f32(ns.map((n) => [n]));
    const a = await gpu('alphaFromBlinnExponent', aCases);
    aCases.forEach(([n], i) =>
      agree([a[i]?.[0] as number], [alphaFromBlinnExponent(n as number)], 0, 1e-6, `alpha ${n}`),
    );
    const nhs = [-0.5, 0, 1e-12, 1e-3, 0.1, 0.5, 0.8, 0.95, 0.99, 0.999, 0.99999, 1],
      alphas = [0.0112, 0.05, 0.2, 0.5, 1, 1.5];
    const cases = f32(nhs.flatMap((nh) => alphas.map((al) => [nh, al])));
    const out = await gpu('beckmannD', cases);
    cases.forEach(([nh, al], i) => {
      const c2 = (nh as number) ** 2,
        a2 = (al as number) ** 2;
      // The float32 error of c² − 1 (about one ulp of 1) over α²c², and of the exponent's own size.
      const x = c2 > 0 ? Math.abs((c2 - 1) / (a2 * c2)) : 0;
      agree(
        [out[i]?.[0] as number],
        [beckmannD(nh as number, al as number)],
        1e-30,
        1e-5 + 2.4e-7 * (1 / a2 + x),
        `beckmannD ${nh},${al}`,
      );
    });
  });

  it('cookTorranceG and cookTorrance (F = 1) for unit L, N, E, within the error their N·H carries', async () => {
    const gCases = f32(
      [0, 0.3, 0.9, 1].flatMap((nh) =>
        [-0.1, 0, 0.05, 0.5, 1].flatMap((ne) =>
          [-0.1, 0, 0.05, 0.5, 1].flatMap((nl) => [-0.1, 0, 0.2, 0.9, 1].map((eh) => [nh, ne, nl, eh])),
        ),
      ),
    );
    const g = await gpu('cookTorranceG', gCases);
    gCases.forEach(([nh, ne, nl, eh], i) =>
      agree(
        [g[i]?.[0] as number],
        [cookTorranceG(nh as number, ne as number, nl as number, eh as number)],
        1e-6,
        1e-6,
        `cookTorranceG ${nh},${ne},${nl},${eh}`,
      ),
    );
    const vs = unitVectors(9);
    const alphas = [0.1, 0.3, 1];
    const cases = f32(
      vs.flatMap((L) =>
        vs.flatMap((N) => vs.slice(0, 5).flatMap((E) => alphas.map((al) => [...L, al, ...N, 0, ...E]))),
      ),
    );
    const out = await gpu('cookTorrance', cases);
    cases.forEach((c, i) => {
      const L = c.slice(0, 3) as Vec3,
        N = c.slice(4, 7) as Vec3,
        E = c.slice(8, 11) as Vec3,
        al = c[3] as number;
      const want = cookTorrance(L, N, E, al);
      // N·H from f32 vectors is within 1e-6 (the nhDot test); ln D changes by |2/(α²c³) − 4/c| per unit c.
      const nh = want > 0 ? nhDot(L, N, E) : 1;
      const slope = Math.abs(2 / (al * al * nh ** 3) - 4 / nh);
      agree(
        [out[i]?.[0] as number],
        [want],
        1e-6,
        1e-5 + 1e-6 * slope + 2.4e-7 / (al * al),
        `cookTorrance ${String(c)}`,
      );
    });
  });

  it('sphereHit: the same point, eye direction and silhouette as sphere-hit.ts, within 1e-5', async () => {
    const cases: number[][] = [];
    for (const d of [0, 1.5, 5])
      for (let x = -1.1; x <= 1.1; x += 0.1375)
        for (let y = -1.1; y <= 1.1; y += 0.1375) cases.push([x, y, d]);
    const input = f32(cases);
    const P = await gpu('sphereHitP', input),
      E = await gpu('sphereHitE', input);
    input.forEach(([x, y, d], i) => {
      const want = sphereHit(x as number, y as number, d as number);
      const label = `(${x}, ${y}) from ${d}`;
      // Pixels within 1e-4 of the silhouette may fall either way in float32.
      const r2 = (x as number) ** 2 + (y as number) ** 2;
      if (Math.abs(r2 - 1) < 1e-4) return;
      expect(P[i]?.[3], label).toBe(want ? 1 : 0);
      if (!want) return;
      agree((P[i] as number[]).slice(0, 3), want.P, 1e-5, 0, `P ${label}`);
      agree((E[i] as number[]).slice(0, 3), want.E, 1e-5, 0, `E ${label}`);
    });
    expect(errors).toEqual([]);
  });
});
