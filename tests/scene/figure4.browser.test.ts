/**
 * Figure 4 in the browser: in the article, hovering Figure 5 (heatmap or surface), a Table 3 location or
 * a lab sphere moves its N to that normal's φ and θ, and dragging N in Figure 4 moves Figure 5's marker
 * there; embedded, the keys move N and the text alternative follows, GPU memory stays put, and without
 * WebGL the SVG drawing stands in (and still drags). No console errors.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { normalFromAngles } from '../../src/math/index.ts';
import { collectErrors, openFigure, useBrowser } from '../browser/browser.ts';

const browser = useBrowser();

/** Opens the article and waits until the named figures are drawn. */
async function openArticle(page: Page, query: string, figures: string[]): Promise<void> {
  await page.goto(new URL(`index.html${query}`, inject('baseUrl')).href);
  for (const name of figures) {
    const fig = page.locator(`[data-figure="${name}"]`);
    await fig.scrollIntoViewIfNeeded();
    await page.waitForSelector(`[data-figure="${name}"][data-ready="true"]`, { timeout: 60_000 });
  }
}

/** Figure 4's N, as the figure holds it. */
async function figure4N(page: Page): Promise<{ phi: number; theta: number }> {
  return page.evaluate(() => {
    const el = document.querySelector<HTMLElement>('.figure4');
    return { phi: Number(el?.dataset.phi), theta: Number(el?.dataset.theta) };
  });
}

/** φ and θ from a readout line "… φ = a°, θ = b° …". */
function anglesIn(text: string): { phi: number; theta: number } {
  const m = /φ = ([\d.]+)°, θ = ([\d.]+)°/.exec(text);
  return { phi: Number(m?.[1]), theta: Number(m?.[2]) };
}

/** Drags Figure 4's N from its handle to the overlay point (fx, fy) of its box (fractions). */
async function dragN(page: Page, fx: number, fy: number): Promise<void> {
  await page.locator('.figure4-overlay').scrollIntoViewIfNeeded();
  const handle = await page.locator('.figure4-overlay .handle').boundingBox();
  const box = await page.locator('.figure4-overlay').boundingBox();
  if (!handle || !box) throw new Error('no Figure 4 handle');
  await page.mouse.move(handle.x + handle.width / 2, handle.y + handle.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * fx, box.y + box.height * fy, { steps: 6 });
  await page.mouse.up();
}

describe('Figure 4 linked to Figure 5', () => {
  it.each(['heatmap', 'surface'])(
    'hovering Figure 5’s %s moves N there; dragging N moves Figure 5’s marker',
    async (view) => {
      const page = await browser().context.newPage();
      await page.setViewportSize({ width: 1280, height: 900 });
      const errors = collectErrors(page);
      await openArticle(page, `?view=${view}`, ['normal', 'surface']);
      const gd = page.locator('.figure5 .js-plotly-plot');
      await gd.scrollIntoViewIfNeeded();
      await page.waitForSelector(`.figure5[data-view="${view}"][data-revision]`, { timeout: 60_000 });
      const box = await gd.boundingBox();
      if (!box) throw new Error('no graph div');
      let readout = '';
      for (const [fx, fy] of [
        [0.4, 0.5],
        [0.35, 0.6],
        [0.45, 0.4],
        [0.3, 0.45],
        [0.55, 0.55],
      ] as const) {
        await page.mouse.move(box.x + box.width * fx, box.y + box.height * fy, { steps: 4 });
        await page.waitForTimeout(500);
        readout = (await page.textContent('.figure5 .plot-readout')) ?? '';
        if (readout.includes('Hovered on Figure 5')) break;
      }
      expect(readout).toContain('Hovered on Figure 5');
      const hovered = anglesIn(readout);
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const n = await figure4N(page);
      expect(Math.abs(n.phi - hovered.phi)).toBeLessThan(0.5);
      expect(Math.abs(n.theta - hovered.theta)).toBeLessThan(0.5);
      expect(await page.textContent('.figure4-from')).toContain('N from Figure 5');
      // The text alternative states the same angles.
      const alt = (await page.getAttribute('.figure4-overlay', 'aria-label')) ?? '';
      const a = /φ = ([\d.]+)° from −x and θ = ([\d.]+)° from \+y/.exec(alt);
      expect(Math.abs(Number(a?.[1]) - hovered.phi)).toBeLessThan(0.5);
      expect(Math.abs(Number(a?.[2]) - hovered.theta)).toBeLessThan(0.5);

      // Now the other way: drag N in Figure 4 to a new place; Figure 5 marks it and reads it out.
      await dragN(page, 0.62, 0.3);
      const dragged = await figure4N(page);
      expect(Math.abs(dragged.phi - n.phi) + Math.abs(dragged.theta - n.theta)).toBeGreaterThan(5);
      await page.waitForFunction(
        ([phi, theta]) => {
          const g = document.querySelector('.figure5 .js-plotly-plot') as unknown as {
            data: {
              mode?: string;
              visible?: boolean;
              x: number[] | number;
              y: number[] | number;
              name?: string;
            }[];
            layout: { scene?: { annotations?: { name: string; x: number; y: number; visible: boolean }[] } };
          };
          const close = (x: number, y: number) => Math.abs(x - phi) < 0.5 && Math.abs(y - theta) < 0.5;
          const trace = g.data.find((t) => t.mode === 'markers' && t.visible !== false);
          const xs = trace && (Array.isArray(trace.x) ? trace.x : [trace.x]);
          const ys = trace && (Array.isArray(trace.y) ? trace.y : [trace.y]);
          if (xs && ys && close(Number(xs[0]), Number(ys[0]))) return true;
          // The 3-D surface marks it as a scene annotation.
          return (g.layout.scene?.annotations ?? []).some((m) => m.visible && close(m.x, m.y));
        },
        [dragged.phi, dragged.theta] as const,
        { timeout: 30_000 },
      );
      const after = (await page.textContent('.figure5 .plot-readout')) ?? '';
      expect(after).toContain('Hovered on Figure 4');
      const shown = anglesIn(after);
      expect(Math.abs(shown.phi - dragged.phi)).toBeLessThan(0.06);
      expect(Math.abs(shown.theta - dragged.theta)).toBeLessThan(0.06);
      expect(errors).toEqual([]);
      await page.close();
    },
  );

  it('hovering a Table 3 location or a lab sphere moves N there', async () => {
    const page = await browser().context.newPage();
    await page.setViewportSize({ width: 1280, height: 900 });
    const errors = collectErrors(page);
    await openArticle(page, '?le=90&view=heatmap', ['lab', 'normal', 'surface', 'table3']);
    const frames = () =>
      page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    // Row r = 20, columns [L,E] = 90° (the page's) and 150°.
    for (const le of [90, 150]) {
      const cell = page.locator(`.compare-table3 tbody tr:nth-child(2) td[data-le="${le}"]`);
      await cell.scrollIntoViewIfNeeded();
      await cell.hover();
      const at = await cell.evaluate((td: HTMLElement) => ({
        phi: Number(td.dataset.phi),
        theta: Number(td.dataset.theta),
      }));
      await frames();
      expect(await figure4N(page)).toEqual(at);
      expect(await page.textContent('.figure4-from')).toContain(`Table 3 location, found for [L,E] = ${le}°`);
      // Figure 5, drawn for the page's [L,E] = 90°, reads out only the location found for 90°.
      const shown = anglesIn((await page.textContent('.figure5 .plot-readout')) ?? '');
      const off = Math.abs(shown.phi - at.phi) + Math.abs(shown.theta - at.theta);
      if (le === 90) expect(off).toBeLessThan(0.1);
      else expect(Number.isNaN(off) || off > 0.1).toBe(true);
    }

    const canvas = page.locator('.lab-canvas');
    await canvas.scrollIntoViewIfNeeded();
    // A point on the first sphere, off its centre. One move right after the scroll missed the sphere in 3 of
    // 4 runs on 2026-12-22 (the page records no layout shift; the lab, or the figures mounting as they come
    // near, had not settled): each try measures the canvas again and moves the pointer there.
    await expect
      .poll(async () => {
        const box = await canvas.boundingBox();
        if (!box) return '';
        await page.mouse.move(box.x + box.width / 6 + box.width * 0.05, box.y + box.height * 0.4);
        return page.textContent('.figure4-from');
      })
      .toContain('N from a lab sphere');
    await frames();
    const shown = await page.evaluate(() => {
      const dts = [...document.querySelectorAll('.lab-readout dt')];
      return dts.find((d) => d.textContent === 'φ, θ')?.nextElementSibling?.textContent ?? '';
    });
    const [phi, theta] = shown.split(',').map((s) => Number.parseFloat(s));
    const n = await figure4N(page);
    expect(Math.abs(n.phi - (phi as number))).toBeLessThan(0.06);
    expect(Math.abs(n.theta - (theta as number))).toBeLessThan(0.06);
    expect(await page.textContent('.figure4-from')).toContain('N from a lab sphere');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('fig=normal', () => {
  it('moves N with the keys, states its angles and N, and keeps its GPU memory', async () => {
    const page = await browser().context.newPage();
    const errors = collectErrors(page);
    await openFigure(page, inject('baseUrl'), 'fig=normal&le=120');
    expect(await page.getAttribute('.figure4', 'data-renderer')).toBe('webgl');
    const start = await figure4N(page);
    await page.focus('.figure4-overlay');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowDown');
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const n = await figure4N(page);
    expect(n).toEqual({ phi: start.phi + 1, theta: start.theta + 10 });
    const alt = (await page.getAttribute('.figure4-overlay', 'aria-label')) ?? '';
    const N = normalFromAngles([0, 0, 0], n.phi, n.theta).map((c) => c.toFixed(3).replace('-', '−'));
    expect(alt).toContain(`φ = ${n.phi.toFixed(1)}° from −x and θ = ${n.theta.toFixed(1)}° from +y`);
    expect(alt).toContain(`N = [${N.join(', ')}]`);
    expect(alt).toContain('[L,E] = 120.0°');
    const memory = await page.evaluate(async () => {
      const hook = window.__renhDebug?.normal;
      if (!hook) throw new Error('no test hook for normal');
      const frame = () => new Promise((r) => requestAnimationFrame(r));
      const before = hook.memory(),
        frames = hook.frames();
      const overlay = document.querySelector('.figure4-overlay') as SVGElement;
      for (let i = 0; i < 60; i++) {
        hook.set({ le: (i * 7) % 181 });
        overlay.dispatchEvent(
          new KeyboardEvent('keydown', { key: i % 2 ? 'ArrowLeft' : 'ArrowUp', bubbles: true }),
        );
        await frame();
      }
      // The last change reaches the store, then the figure, then the GPU: a few frames.
      for (let i = 0; i < 4; i++) await frame();
      const after = hook.memory(),
        drawn = hook.frames() - frames;
      hook.dispose();
      return { before, after, drawn, end: hook.memory() };
    });
    expect(memory.after).toEqual(memory.before);
    expect(memory.drawn).toBeGreaterThan(0);
    expect(memory.end).toEqual({ geometries: 0, textures: 0 });
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('fig=normal without WebGL', () => {
  const noGl = useBrowser(['--disable-webgl']);

  it('draws the same figure in SVG with a note, and N still drags', async () => {
    const page = await noGl().context.newPage();
    const errors = collectErrors(page);
    await openFigure(page, inject('baseUrl'), 'fig=normal&le=90');
    expect(await page.getAttribute('.figure4', 'data-renderer')).toBe('svg');
    expect(await page.locator('.figure4 canvas').count()).toBe(0);
    expect(await page.textContent('.figure4 .figure-note')).toContain('no WebGL 2');
    // The drawing itself: the hemisphere, its grid, the axes, the three vectors and both arcs.
    for (const sel of [
      '.hemisphere',
      '.grid',
      '.axis',
      'path.vec-E',
      'path.vec-L',
      'path.vec-N',
      '.angle-phi',
      '.angle-theta',
    ])
      expect(await page.locator(`.figure4-overlay ${sel}`).count(), sel).toBeGreaterThan(0);
    const before = await figure4N(page);
    await dragN(page, 0.35, 0.35);
    const after = await figure4N(page);
    expect(Math.abs(after.phi - before.phi) + Math.abs(after.theta - before.theta)).toBeGreaterThan(5);
    const label = await page.textContent('.figure4-overlay .angle-label.angle-phi');
    expect(label).toBe(`φ ${after.phi.toFixed(1)}°`);
    expect(errors).toEqual([]);
    await page.close();
  });
});
