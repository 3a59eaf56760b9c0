/**
 * The presentation mode in the browser (src/present/): `?present` opens it over the article, the keys
 * step through the script (the URL, the state, the figure shown and its caption follow), and Escape
 * returns to the article at that step's state, with the figure's place in view; the Present button opens it.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject } from 'vitest';
import { SCRIPT } from '../../src/present/script.ts';
import { defaultState } from '../../src/state/params.ts';
import { it } from '../support/page.ts';

const url = (query: string) => new URL(`index.html${query}`, inject('baseUrl')).href;

/** The figure the presentation shows once it is drawn, and its caption. */
async function shown(page: Page): Promise<{ figure: string; caption: string }> {
  const fig = page.locator('.present .present-figure[data-ready="true"]');
  await fig.waitFor({ timeout: 90_000 });
  return {
    figure: (await fig.getAttribute('data-figure')) ?? '',
    caption: (await page.locator('.present-caption').textContent()) ?? '',
  };
}

const stateOf = (k: number) => ({ ...defaultState(), ...SCRIPT[k]?.patch });

describe('the presentation mode', () => {
  it('opens from ?present, steps with the keys, and Escape returns to the article at that state', async ({
    page,
  }) => {
    await page.setViewportSize({ width: 1280, height: 720 });
    await page.goto(url('?present'));
    expect(await shown(page)).toEqual({ figure: SCRIPT[0]?.figure, caption: SCRIPT[0]?.caption(stateOf(0)) });
    // The figure fills the screen: scaled to most of the width or the height.
    const box = await page.locator('.present-figure').boundingBox();
    expect(Math.max((box?.width ?? 0) / 1280, (box?.height ?? 0) / 720)).toBeGreaterThan(0.6);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    expect(await shown(page)).toEqual({ figure: 'lab', caption: SCRIPT[2]?.caption(stateOf(2)) });
    await expect.poll(() => new URL(page.url()).searchParams.get('present')).toBe('3');
    expect(new URL(page.url()).searchParams.get('le')).toBe('45');
    const labPixels = await page.locator('.present-figure canvas').first().screenshot();
    await page.keyboard.press('ArrowRight');
    expect((await shown(page)).caption).toBe(SCRIPT[3]?.caption(stateOf(3)));
    // Same figure, new state: the drawing changes with it.
    await expect
      .poll(async () => (await page.locator('.present-figure canvas').first().screenshot()).equals(labPixels))
      .toBe(false);
    await page.keyboard.press('End');
    const last = SCRIPT.length - 1;
    expect(await shown(page)).toEqual({
      figure: SCRIPT[last]?.figure,
      caption: SCRIPT[last]?.caption(stateOf(last)),
    });
    await page.keyboard.press('Escape');
    await expect.poll(() => page.locator('.present').count()).toBe(0);
    const after = new URL(page.url()).searchParams;
    expect(after.has('present')).toBe(false);
    expect(after.get('le')).toBe(null); // the last step's [L,E] = 90° is the default
    // The article shows that state: its controls and the figure's place.
    expect(await page.locator('#controls input[type="number"]').first().inputValue()).toBe(
      String(stateOf(last).le),
    );
    await expect
      .poll(() => page.locator(`#article [data-figure="${SCRIPT[last]?.figure}"]`).isVisible())
      .toBe(true);
  });

  it('opens at its first step from the Present button, and at step N from ?present=N', async ({ page }) => {
    await page.goto(url(''));
    await page.getByRole('button', { name: 'Present' }).click();
    expect((await shown(page)).figure).toBe(SCRIPT[0]?.figure);
    await page.keyboard.press('Escape');
    await expect.poll(() => page.locator('.present').count()).toBe(0);
    await page.goto(url('?present=9&r=3'));
    expect(await shown(page)).toEqual({ figure: SCRIPT[8]?.figure, caption: SCRIPT[8]?.caption(stateOf(8)) });
    expect(await page.locator('.url-note').count()).toBe(0);
  });
});
