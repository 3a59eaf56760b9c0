/**
 * The sphere lab (embed.html?fig=lab): the readout under the pointer is the math module's, dragging moves
 * the light so the highlight follows the pointer, and nothing is drawn while nothing changes.
 */
import { describe, expect, inject } from 'vitest';
import type { Page } from 'playwright-core';
import { openFigure } from '../support/browser.ts';
import { it } from '../support/page.ts';

/** The page position of viewport point (x, y) ∈ [−1, 1]² of the lab's sphere k. */
async function spherePoint(page: Page, k: number, x: number, y: number): Promise<[number, number]> {
  const box = await page.locator('.lab-canvas').boundingBox();
  if (!box) throw new Error('no lab canvas');
  const w = box.width / 3;
  return [box.x + (k + (x + 1) / 2) * w, box.y + ((1 - y) / 2) * box.height];
}

const frames = (page: Page) => page.evaluate(() => window.__renhDebug?.lab?.frames() ?? -1);

/** The readout's rows as { label: value }. */
async function readout(page: Page): Promise<Record<string, string>> {
  return page.evaluate(() => {
    const out: Record<string, string> = {};
    for (const dt of document.querySelectorAll('.lab-readout dt'))
      out[dt.textContent ?? ''] = dt.nextElementSibling?.textContent ?? '';
    return out;
  });
}

describe('the sphere lab', () => {
  it('reads out the pixel under the pointer, draws nothing on hover, and moves the light on drag', async ({
    page,
  }) => {
    await openFigure(page, inject('baseUrl'), 'fig=lab&le=90&r=10&f=4');
    const before = await frames(page);
    await page.waitForTimeout(300);
    expect(await frames(page)).toBe(before);

    // The centre of the R.E sphere: N = E = [0, 0, 1], so R·E = L·E = cos 90° = 0 and N·H = cos 45°.
    await page.mouse.move(...(await spherePoint(page, 0, 0, 0)));
    const centre = await readout(page);
    expect(centre['N (paper frame)']).toBe('[0.000, 0.000, 1.000]');
    expect(centre['φ, θ']).toBe('90.0°, 90.0°');
    expect(centre['R·E']).toBe('0.0000');
    expect(centre['N·H']).toBe('0.7071');
    expect(centre['ρ = [R, E]']).toBe('90.00°');
    expect(centre['ν = [N, H]']).toBe('45.00°');
    // (cos 45°)^40 × 255 = 255/2^20.
    expect(centre['N.H pixel']).toBe('0.00');
    expect(await page.isVisible('.lab-marker')).toBe(true);
    await page.waitForTimeout(100);
    expect(await frames(page)).toBe(before);

    // Drag to x = −0.5 on the N.H sphere: N_z = cos 30°, so the light goes to [L,E] = 60° (azimuth 0).
    await page.mouse.down();
    await page.mouse.move(...(await spherePoint(page, 1, -0.5, 0)), { steps: 4 });
    await page.mouse.up();
    await page.waitForFunction(() =>
      document.querySelector('[role=figure]')?.getAttribute('aria-label')?.includes('[L,E] 60°'),
    );
    expect(await frames(page)).toBeGreaterThan(before);
    const peak = await readout(page);
    expect(peak['ρ = [R, E]']).toBe('0.00°');
    expect(peak['N.H pixel']).toBe('255.00');
    expect(peak['R.E pixel']).toBe('255.00');
    expect(await page.locator('.lab-titles').textContent()).toContain('n = f·r = 40');
  });
});
