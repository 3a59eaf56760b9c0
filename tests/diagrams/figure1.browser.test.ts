/**
 * Figure 1 in the browser (embed.html?fig=vectors): moved with the keyboard to known normals, its text
 * alternative states the ρ, ν and f the plane's angles and the math module give; L follows [L,E] and the
 * keys; dragging N puts it under the pointer. No console errors.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { requiredF } from '../../src/math/index.ts';
import { collectErrors, openFigure, useBrowser } from '../browser/browser.ts';

const browser = useBrowser();

/** ρ, ν, 2ν, f and [L,E] read from the diagram's text alternative. */
async function readAlt(page: Page) {
  const t = ((await page.getAttribute('.figure1-svg', 'aria-label')) ?? '').replaceAll('−', '-');
  const num = (re: RegExp) => Number(re.exec(t)?.[1]);
  return {
    text: t,
    le: num(/\[L,E\] = ([\d.]+)°/),
    phi: num(/φ = ([\d.]+)°/),
    rho: num(/ρ = \[R,E\] = ([\d.]+)°/),
    nu: num(/ν = \[N,H\] = ([\d.]+)°/),
    twoNu: num(/2ν = ([\d.]+)°/),
    f: num(/f = ([\d.]+) times/),
  };
}

/** Presses `key` `n` times on the focused diagram, then waits for the redraw. */
async function press(page: Page, key: string, n = 1): Promise<void> {
  for (let k = 0; k < n; k++) await page.keyboard.press(key);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

describe('fig=vectors', () => {
  it('states ρ = 2ν and eq. 5’s f for normals moved to known places with the keyboard', async () => {
    const page = await browser().context.newPage();
    const errors = collectErrors(page);
    await openFigure(page, inject('baseUrl'), 'fig=vectors&le=90');
    expect(await page.getAttribute('#figure .figure-body', 'role')).toBe('figure');
    await page.focus('.figure1-svg');
    await press(page, 'Home');
    // From φ = 0 (N along −x) by 10° and 1° steps; at [L,E] = 90° H is 45° from E, so ν = |45° − φ| and
    // ρ = 2ν: the plane's angles, against which the math module's numbers are checked.
    for (const [tens, ones] of [
      [0, 0],
      [2, 0],
      [3, 7],
      [5, 5],
      [8, 9],
    ] as const) {
      await press(page, 'Home');
      await press(page, 'Shift+ArrowRight', tens);
      await press(page, 'ArrowRight', ones);
      const phi = 10 * tens + ones;
      const a = await readAlt(page);
      expect(a.phi).toBe(phi);
      const nu = Math.abs(45 - phi);
      expect(a.nu).toBeCloseTo(nu, 2);
      expect(a.rho).toBeCloseTo(2 * nu, 2);
      expect(a.twoNu).toBeCloseTo(a.rho, 2);
      expect(a.text).toContain('ρ = 2ν (eq. 1)');
      if (2 * nu < 90) expect(a.f).toBeCloseTo(requiredF(2 * nu), 3);
      else expect(a.text).toContain('no finite f');
    }
    expect(errors).toEqual([]);
    await page.close();
  });

  it('moves L with the page’s [L,E]: the keys change it, and N stays put', async () => {
    const page = await browser().context.newPage();
    const errors = collectErrors(page);
    await openFigure(page, inject('baseUrl'), 'fig=vectors&le=60');
    const before = await readAlt(page);
    expect(before.le).toBe(60);
    await page.focus('.figure1-svg');
    await press(page, 'l');
    await press(page, 'ArrowLeft', 3);
    const after = await readAlt(page);
    expect(after.le).toBe(63);
    expect(after.phi).toBe(before.phi);
    // N at φ from −x, L at [L,E] from E: ν = |(90° − φ) − [L,E]/2|.
    expect(after.nu).toBeCloseTo(Math.abs(90 - after.phi - 63 / 2), 2);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('puts N under the pointer when its handle is dragged', async () => {
    const page = await browser().context.newPage();
    const errors = collectErrors(page);
    await openFigure(page, inject('baseUrl'), 'fig=vectors&le=90');
    /** The page point of a diagram point. */
    const client = (x: number, y: number) =>
      page.evaluate(
        ([px, py]) => {
          const svg = document.querySelector('.figure1-svg') as SVGSVGElement;
          const p = new DOMPoint(px, py).matrixTransform(svg.getScreenCTM() as DOMMatrix);
          return [p.x, p.y] as const;
        },
        [x, y] as const,
      );
    const handle = await page.locator('.figure1-svg .vec-N .handle').boundingBox();
    if (!handle) throw new Error('no N handle');
    await page.mouse.move(handle.x + handle.width / 2, handle.y + handle.height / 2);
    await page.mouse.down();
    // To φ = 120°: N = [−cos φ, 0, sin φ], drawn at (x, −z).
    const phi = (120 * Math.PI) / 180;
    const [tx, ty] = await client(-0.8 * Math.cos(phi), -0.8 * Math.sin(phi));
    await page.mouse.move(tx, ty, { steps: 5 });
    await page.mouse.up();
    await press(page, 'Shift'); // a frame for the redraw
    const a = await readAlt(page);
    expect(a.phi).toBeCloseTo(120, 0);
    expect(Math.abs(a.phi - 120)).toBeLessThan(0.5);
    expect(a.le).toBe(90);
    expect(errors).toEqual([]);
    await page.close();
  });
});
