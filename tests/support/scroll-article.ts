/** The article opened as a reader reads it: scrolled through until every figure placeholder is ready. */
import type { Page } from 'playwright-core';

/** Opens `url` (the article) and scrolls each [data-figure] into view until it has data-ready="true". */
export async function scrollArticle(page: Page, url: string): Promise<void> {
  await page.goto(url);
  const count = await page.locator('[data-figure]').count();
  for (let k = 0; k < count; k++) {
    const fig = page.locator('[data-figure]').nth(k);
    await fig.scrollIntoViewIfNeeded();
    await fig.locator('xpath=self::*[@data-ready="true"]').waitFor({ timeout: 60_000 });
  }
}
