/**
 * The smoke test `npm test` runs in the browser (the other browser tests are `npm run test:browser`'s): the
 * article loads without console errors, every figure becomes ready without the text jumping, every live
 * number is filled; one embedded figure draws from its URL and tells its parent so.
 */
import { expect, inject } from 'vitest';
import { it } from '../support/page.ts';
import { scrollArticle } from '../support/scroll-article.ts';

it('the article loads with no console errors and every figure becomes ready, without the text jumping', async ({
  page,
}) => {
  await page.addInitScript(() => {
    const w = window as unknown as { shift: number };
    w.shift = 0;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries() as unknown as { value: number; hadRecentInput: boolean }[])
        if (!e.hadRecentInput) w.shift += e.value;
    }).observe({ type: 'layout-shift', buffered: true });
  });
  await scrollArticle(page, new URL('index.html', inject('baseUrl')).href);
  // Cumulative layout shift over the load and the scroll-through: placeholders keep the figures' room.
  expect(await page.evaluate(() => (window as unknown as { shift: number }).shift)).toBeLessThan(0.25);
  expect(await page.locator('[data-figure]').count()).toBeGreaterThanOrEqual(9);
  expect(await page.locator('[data-figure]:not([data-ready="true"])').count()).toBe(0);
  expect(await page.locator('.figure-message').allTextContents()).toEqual([]);
  expect(await page.locator('.katex').count()).toBeGreaterThan(20);
  expect(await page.content()).not.toMatch(/\\\(|\\\[/); // no raw TeX left
  // Every live number in the prose is filled (the slow ones after a short delay) with a number.
  await expect
    .poll(() => page.locator('output[data-live]').allTextContents(), { timeout: 10_000 })
    .toSatisfy((texts: string[]) => texts.length > 20 && texts.every((t) => /^−?\d+(\.\d+)?°?$/.test(t)));
});

it('an embedded figure draws from its URL, with the parameters it was given', async ({ page }) => {
  await page.goto(new URL('embed.html?fig=table2&f=2', inject('baseUrl')).href);
  await page.waitForSelector('#figure[data-ready="true"]', { timeout: 60_000 });
  expect(await page.locator('.figure-message').allTextContents()).toEqual([]);
  // Table 2 computed at f = 2: its caption says so, and each cell starts with its computed number.
  expect(await page.locator('#figure caption').first().textContent()).toMatch(/f = 2$/);
  const cells = await page.locator('#figure td').allTextContents();
  expect(cells.length).toBeGreaterThan(20);
  expect(cells.every((t) => /^−?\d+\.\d+/.test(t.trim()))).toBe(true);
});
