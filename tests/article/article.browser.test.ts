/**
 * The article as a reader uses it (that it loads without console errors and every figure becomes ready is
 * the smoke test's, tests/smoke/pages.smoke.test.ts): the controls and the scrubbable numbers move the figures, the URL holds the state, a phone has no
 * horizontal scrolling, and a browser without WebGL still shows the text with notes in the figures' place.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject } from 'vitest';
import { it } from '../support/page.ts';
import { scrollArticle } from '../support/scroll-article.ts';

/** Opens the article and scrolls through it until every figure placeholder is ready. */
const openArticle = (page: Page, query = '') =>
  scrollArticle(page, new URL(`index.html${query}`, inject('baseUrl')).href);

/** The figure element's pixels, for "did it change" comparisons. */
async function pixels(page: Page, figure: string): Promise<Buffer> {
  const el = page.locator(`[data-figure="${figure}"]`);
  await el.scrollIntoViewIfNeeded();
  return el.screenshot({ animations: 'disabled' });
}

/** Waits two animation frames, so a state change has reached every view. */
async function settle(page: Page): Promise<void> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.waitForTimeout(300);
}

describe('the article', () => {
  it('a control change moves the figures, the live numbers and the URL', async ({ page }) => {
    await openArticle(page);
    const before = await pixels(page, 'surface');
    const live = page.locator('output[data-live="max-error"]').first();
    const liveBefore = await live.textContent();
    const box = page.getByRole('spinbutton', { name: '[L,E] value' });
    await box.fill('135');
    await settle(page);
    expect(new URL(page.url()).searchParams.get('le')).toBe('135');
    expect(await live.textContent()).not.toBe(liveBefore);
    await page.waitForTimeout(1000);
    expect((await pixels(page, 'surface')).equals(before)).toBe(false);
    // A value out of range, or garbage, typed in a box: leaving the box shows the value in use.
    await box.fill('400');
    await box.blur();
    expect(await box.inputValue()).toBe('180');
    await box.focus();
    await page.keyboard.press('Control+A');
    await page.keyboard.type('abc');
    await box.blur();
    expect(await box.inputValue()).toBe('180');
  });

  it('a scrubbed number in the prose changes the state, the sliders and the figures', async ({ page }) => {
    await openArticle(page);
    const scrub = page.locator('.scrub[data-param="r"]').first();
    await scrub.scrollIntoViewIfNeeded();
    const before = await pixels(page, 'lab');
    await scrub.focus();
    for (let k = 0; k < 4; k++) await page.keyboard.press('ArrowRight');
    await settle(page);
    expect(await scrub.getAttribute('aria-valuenow')).toBe('12');
    expect(new URL(page.url()).searchParams.get('r')).toBe('12');
    expect(await page.getByRole('spinbutton', { name: 'r (R.E exponent) value' }).inputValue()).toBe('12');
    await page.waitForTimeout(500);
    expect((await pixels(page, 'lab')).equals(before)).toBe(false);
  });

  it('the URL reproduces the state, and reload restores it', async ({ page }) => {
    await openArticle(page, '?le=135&r=20&f=5&nl=1');
    const read = () =>
      page.evaluate(() => ({
        le: (document.querySelector('input[aria-label="[L,E] value"]') as HTMLInputElement).value,
        r: (document.querySelector('input[aria-label="r (R.E exponent) value"]') as HTMLInputElement).value,
        f: (document.querySelector('input[aria-label="f (n = f·r) value"]') as HTMLInputElement).value,
        nl: (document.querySelector('.control-boolean input') as HTMLInputElement).checked,
        search: location.search,
      }));
    const first = await read();
    expect(first).toMatchObject({ le: '135', r: '20', f: '5', nl: true });
    await page.reload();
    await page.locator('[data-figure="lab"]').scrollIntoViewIfNeeded();
    await page.waitForSelector('[data-figure="lab"][data-ready="true"]');
    expect(await read()).toEqual(first);
  });

  it('fits a 375 px wide phone without horizontal scrolling', async ({ page }) => {
    await page.setViewportSize({ width: 375, height: 740 });
    await openArticle(page);
    await page.waitForTimeout(500);
    const { scroll, client } = await page.evaluate(() => ({
      scroll: document.documentElement.scrollWidth,
      client: document.documentElement.clientWidth,
    }));
    expect(scroll).toBeLessThanOrEqual(client);
    // The embedding guide's parameter tables, opened, still fit.
    await page.evaluate(() =>
      document.querySelectorAll<HTMLDetailsElement>('#embed-docs details').forEach((d) => (d.open = true)),
    );
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(client);
    // A numbered equation wider than the phone scrolls with its number after it, not under it.
    const overlaps = await page.evaluate(() =>
      [...document.querySelectorAll('.katex-display')].flatMap((d) => {
        const tag = d.querySelector('.katex-tag');
        const bases = d.querySelectorAll('.katex-html > .katex-base');
        const last = bases[bases.length - 1];
        if (!tag || !last) return [];
        return tag.getBoundingClientRect().left < last.getBoundingClientRect().right - 1
          ? [d.textContent]
          : [];
      }),
    );
    expect(overlaps).toEqual([]);
  });
});

describe('the article without WebGL', () => {
  it.override('browserArgs', ['--disable-webgl', '--disable-3d-apis']);

  it('still reads in full, with a clear note where each WebGL figure would be, and no console errors', async ({
    page,
  }) => {
    await page.goto(new URL('index.html', inject('baseUrl')).href);
    for (const name of ['lab', 'grid', 'quadrics', 'surface']) {
      const fig = page.locator(`[data-figure="${name}"]`);
      await fig.scrollIntoViewIfNeeded();
      await page.waitForSelector(`[data-figure="${name}"][data-ready="true"]`, { timeout: 60_000 });
      expect(await fig.innerText()).toMatch(/WebGL/);
    }
    expect(await page.locator('main h2').count()).toBeGreaterThanOrEqual(9);
    expect(await page.locator('output[data-live="max-error"]').first().textContent()).toMatch(
      /^−?\d+\.\d\d$/,
    );
  });
});
