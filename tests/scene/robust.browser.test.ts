/**
 * The three.js figures under stress: the same pixels after a lost WebGL context is restored, their CPU drawing
 * without WebGL, and garbled URL parameters clamped or defaulted with a visible note (200 parameter
 * changes: gpu-memory.soak.test.ts).
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject } from 'vitest';
import { blinnSpecular, EYE, lightInFrame, nhDot } from '../../src/math/index.ts';
import { openFigure } from '../support/browser.ts';
import { it } from '../support/page.ts';
import { pixelNormal, readCanvas } from '../support/pixels.ts';
import { compare } from '../support/sphere-reference.ts';

/** Loses the embedded figure's WebGL context, restores it, and returns how many frames figure `name` drew since. */
function loseAndRestore(page: Page, name: string): Promise<number> {
  return page.evaluate(async (fig) => {
    const canvas = document.querySelector<HTMLCanvasElement>('#figure canvas');
    const ext = canvas?.getContext('webgl2')?.getExtension('WEBGL_lose_context');
    const hook = window.__renhDebug?.[fig];
    if (!canvas || !ext || !hook) throw new Error('no canvas, extension or hook');
    const event = (type: string) => new Promise((r) => canvas.addEventListener(type, r, { once: true }));
    const before = hook.frames();
    const lost = event('webglcontextlost');
    ext.loseContext();
    await lost;
    // Restoring is allowed only once the lost event has finished dispatching.
    await new Promise((r) => setTimeout(r, 0));
    const restored = event('webglcontextrestored');
    ext.restoreContext();
    await restored;
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return hook.frames() - before;
  }, name);
}

describe('WebGL context loss', () => {
  it('the exact sphere redraws, pixel for pixel, after WEBGL_lose_context restores the context', async ({
    page,
  }) => {
    await openFigure(page, inject('baseUrl'), 'fig=sphere&model=nh&le=90&r=10&f=4&size=96');
    const drawn = await loseAndRestore(page, 'sphere');
    expect(drawn).toBeGreaterThan(0);
    const px = await readCanvas(page, 'canvas');
    const L = lightInFrame([0, 0, 0], 90);
    let inside = 0,
      good = 0;
    for (let j = 0; j < 96; j++)
      for (let i = 0; i < 96; i++) {
        const N = pixelNormal(i, j, 96);
        if (!N) continue;
        inside++;
        const want = 255 * blinnSpecular(nhDot(L, N, EYE), 40);
        if (Math.abs((px.data[4 * (j * 96 + i)] as number) - want) <= 2) good++;
      }
    expect(good / inside).toBeGreaterThanOrEqual(0.99);
  });

  it.for(['lab', 'grid', 'quadrics', 'normal'])(
    'fig=%s redraws the same pixels after the context is restored',
    async (fig, { page }) => {
      await openFigure(page, inject('baseUrl'), `fig=${fig}`);
      const canvas = page.locator('#figure canvas');
      const before = await canvas.screenshot();
      const drawn = await loseAndRestore(page, fig);
      expect(drawn).toBeGreaterThan(0);
      // Figure 4 clears to the page's colour, which three.js forgets on restoring a context.
      expect((await canvas.screenshot()).equals(before)).toBe(true);
      expect(await page.locator('#figure .figure-message').count()).toBe(0);
    },
  );
});

describe('garbled URL parameters', () => {
  it('are clamped or defaulted with a visible note, and the sphere is still drawn', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=sphere&model=shiny&le=abc&r=-3&f=NaN&nl=2&size=5');
    const note = (await page.textContent('.figure-note')) ?? '';
    for (const part of [
      'model="shiny"',
      'le="abc" is not a number',
      'r=-3 is outside',
      'f="NaN"',
      'nl="2"',
      'size=5',
    ])
      expect(note).toContain(part);
    // r clamps to 0, so the sphere is white wherever R·E ≥ 0: drawn, 16 × 16 (size's minimum).
    const px = await readCanvas(page, 'canvas');
    expect([px.width, px.height]).toEqual([16, 16]);
    expect(px.data[4 * (8 * 16 + 8)]).toBe(255);
  });
});

/** The RGBA pixels of the 2-D canvas at `selector` (the CPU drawing), through base64 as readCanvas does. */
async function read2d(page: Page, selector: string) {
  const { width, height, b64 } = await page.evaluate((sel) => {
    const c = document.querySelector<HTMLCanvasElement>(sel);
    const ctx = c?.getContext('2d');
    if (!c || !ctx) throw new Error(`no 2-D canvas at ${sel}`);
    const data = ctx.getImageData(0, 0, c.width, c.height).data;
    let s = '';
    for (let i = 0; i < data.length; i += 0x8000) s += String.fromCharCode(...data.subarray(i, i + 0x8000));
    return { width: c.width, height: c.height, b64: btoa(s) };
  }, selector);
  return { width, height, data: new Uint8Array(Buffer.from(b64, 'base64')) };
}

describe('a WebGL 2 context refused after the probe succeeded', () => {
  it('the figure is drawn on the CPU instead of showing an error', async ({ page }) => {
    // The probe asks without options, the renderer with its own: refuse only the renderer.
    await page.addInitScript(() => {
      const proto = HTMLCanvasElement.prototype as unknown as {
        getContext: (this: HTMLCanvasElement, kind: string, opts?: unknown) => RenderingContext | null;
      };
      const get = proto.getContext;
      proto.getContext = function (this: HTMLCanvasElement, kind: string, opts?: unknown) {
        if (kind === 'webgl2' && opts !== undefined) return null;
        return get.call(this, kind, opts);
      };
    });
    await openFigure(page, inject('baseUrl'), 'fig=sphere&model=nh&le=60&r=10&f=4&size=96');
    expect(await page.textContent('#figure .figure-note')).toMatch(/no WebGL 2.*on the CPU/);
    expect(await page.locator('#figure .figure-message').count()).toBe(0);
    const c = { model: 'nh', le: 60, r: 10, f: 4, nl: false, size: 96 } as const;
    expect(compare(c, await read2d(page, '#figure canvas'), 0.5 + 1e-9).share).toBe(1);
  });
});

describe('without WebGL', () => {
  it.override('browserArgs', ['--disable-webgl', '--disable-3d-apis']);

  it('the three.js figures are drawn on the CPU by the math module, with a note; controls work', async ({
    page,
  }) => {
    const c = { model: 'nh', le: 60, r: 10, f: 4, nl: false, size: 96 } as const;
    await openFigure(page, inject('baseUrl'), `fig=sphere&model=nh&le=60&r=10&f=4&size=96`);
    expect(await page.textContent('#figure .figure-note')).toMatch(/no WebGL 2.*on the CPU/);
    const cmp = compare(c, await read2d(page, '#figure canvas'), 0.5 + 1e-9);
    expect(cmp.share).toBe(1);
    expect(cmp.outsideLit).toBe(0);

    await page.goto(new URL('index.html', inject('baseUrl')).href);
    for (const fig of ['lab', 'grid', 'quadrics']) {
      const el = page.locator(`[data-figure="${fig}"]`);
      await el.scrollIntoViewIfNeeded();
      await page.waitForSelector(`[data-figure="${fig}"][data-ready="true"]`, { timeout: 60_000 });
      expect(await el.locator('.figure-note').textContent()).toMatch(/no WebGL 2.*on the CPU/);
      expect(await el.locator('canvas').count()).toBe(1);
      // Something is drawn: the shapes' highlights reach full brightness.
      const px = await read2d(page, `[data-figure="${fig}"] canvas`);
      let brightest = 0;
      for (let k = 0; k < px.data.length; k += 4) brightest = Math.max(brightest, px.data[k] as number);
      expect(brightest).toBeGreaterThan(200);
    }
    // They fit a narrower window, as the WebGL figures do.
    const gridWidth = () =>
      page.evaluate(
        () => document.querySelector<HTMLCanvasElement>('[data-figure="grid"] canvas')?.width ?? 0,
      );
    const wide = await gridWidth();
    await page.setViewportSize({ width: 600, height: 900 });
    await expect.poll(gridWidth).toBeLessThan(wide);
    // A control change redraws the CPU lab: its R.E sphere is then the math module's for [L,E] = 45°.
    const le = page.locator('#controls input[type="number"]').first();
    await le.fill('45');
    await page.waitForFunction(() => location.search.includes('le=45'));
    // The R.E sphere's square on the canvas: its outline rings it (a 2-D canvas' pixels are CSS px here),
    // read with the canvas at each poll, so that a layout the narrower window has not yet settled is
    // followed; the CPU redraw may trail the URL on a loaded machine, hence the long timeout.
    const reSphere = () =>
      page.evaluate(() => {
        const canvas = document.querySelector<HTMLCanvasElement>('[data-figure="lab"] canvas')!;
        const c = canvas.getBoundingClientRect();
        const o = document.querySelector('[data-figure="lab"] .lab-outline')!.getBoundingClientRect();
        const [x, y, size] = [Math.round(o.x - c.x), Math.round(o.y - c.y), Math.round(o.width)];
        const px = canvas.getContext('2d')!.getImageData(x, y, size, size);
        return { size, data: Array.from(px.data) };
      });
    await expect
      .poll(
        async () => {
          const { size, data } = await reSphere();
          const want = { model: 're', le: 45, r: 10, f: 4, nl: false, size } as const;
          return compare(want, { width: size, height: size, data: Uint8Array.from(data) }, 0.5 + 1e-9).share;
        },
        { timeout: 30_000 },
      )
      .toBe(1);
  });
});
