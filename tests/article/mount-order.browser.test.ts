/**
 * The article's start-up order (src/article/mount-order.ts): the first figure in view mounts alone, and
 * no other figure starts until it is on screen; the figures near the viewport then mount one at a time,
 * nearest first.
 */
import { expect, inject } from 'vitest';
import { it } from '../support/page.ts';

/** Records, in the page, when each figure starts mounting (data-mount) and when it is ready (data-ready). */
const RECORD = `(() => {
  const log = [];
  globalThis.__mountLog = log;
  const index = (el) => [...document.querySelectorAll('[data-figure]')].indexOf(el);
  new MutationObserver((records) => {
    for (const r of records) {
      const el = r.target;
      if (!(el instanceof HTMLElement) || !el.hasAttribute('data-figure')) continue;
      if (r.attributeName === 'data-mount')
        log.push({ what: 'start', k: index(el), mounting: document.querySelectorAll('[data-figure][data-mount]:not([data-ready])').length });
      if (r.attributeName === 'data-ready') log.push({ what: 'ready', k: index(el) });
    }
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-mount', 'data-ready'] });
})();`;

interface Entry {
  what: 'start' | 'ready';
  k: number;
  mounting?: number;
}

it('mounts the first figure in view alone, then the near ones one at a time, nearest first', async ({
  page,
}) => {
  await page.addInitScript(RECORD);
  await page.goto(new URL('index.html', inject('baseUrl')).href);
  // The figures within a screen of the top: every one of them, mounted and ready.
  const near = await page.evaluate(() =>
    [...document.querySelectorAll('[data-figure]')]
      .map((el, k) => ({ k, top: el.getBoundingClientRect().top }))
      .filter((f) => f.top < 2 * innerHeight)
      .map((f) => f.k),
  );
  expect(near.length).toBeGreaterThanOrEqual(2);
  for (const k of near)
    await page
      .locator('[data-figure]')
      .nth(k)
      .locator('xpath=self::*[@data-ready="true"]')
      .waitFor({ timeout: 120_000 });
  const log = (await page.evaluate(
    () => (globalThis as unknown as { __mountLog: unknown[] }).__mountLog,
  )) as Entry[];
  const starts = log.filter((e) => e.what === 'start');
  // The first figure in view starts first and alone.
  expect(starts[0]?.k).toBe(near[0]);
  const firstReady = log.findIndex((e) => e.what === 'ready' && e.k === near[0]);
  expect(firstReady).toBeGreaterThan(0);
  expect(log.slice(0, firstReady).filter((e) => e.what === 'start')).toHaveLength(1);
  // Then the others, one at a time (none starts while another is mounting), nearest first: from the top
  // of the page that is the document's order.
  for (const s of starts) expect(s.mounting).toBe(1);
  const order = starts.map((s) => s.k).filter((k) => near.includes(k));
  expect(order).toEqual([...order].sort((a, b) => a - b));
  expect(order).toEqual(near);
  // The live numbers are filled.
  await expect.poll(() => page.locator('output[data-live="max-error"]').first().textContent()).toMatch(/\d/);
}, 300_000);
