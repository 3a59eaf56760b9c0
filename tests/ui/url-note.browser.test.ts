/**
 * A long URL never hides the figure: the URLs — ten utm_* keys on a sphere in the documented
 * 300 × 300 frame, 80 unknown keys on a 640 × 480 surface, a 43 kB URL on an embed and on the article —
 * leave the figure most of its frame, with at most a one-line note whose list opens over the figure.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { collectErrors, useBrowser } from '../support/browser.ts';
import { serveWithoutQuery } from '../support/long-url.ts';

const browser = useBrowser();

/** Heights of the embed's figure body, its note (0: none) and the frame, and the note's text. */
function layout(page: Page) {
  return page.evaluate(() => {
    const h = (sel: string) => document.querySelector(sel)?.getBoundingClientRect().height ?? 0;
    return {
      figure: h('#figure > .figure-body'),
      note: h('.url-note'),
      frame: innerHeight,
      text: document.querySelector('.url-note')?.textContent ?? '',
      line: document.querySelector('.url-note summary')?.textContent ?? '',
    };
  });
}

/** A page of `width` × `height` that takes URLs of any length. */
async function frame(width: number, height: number) {
  const page = await browser().context.newPage();
  await page.setViewportSize({ width, height });
  await serveWithoutQuery(page);
  return { page, errors: collectErrors(page) };
}

const embed = (query: string) => new URL(`embed.html?${query}`, inject('baseUrl')).href;

/** A 43 kB query of 1,000 unknown keys with 30-character values. */
const HUGE = Array.from({ length: 1000 }, (_, i) => `unknown_key_${i}=${'v'.repeat(30)}`).join('&');

describe('a long URL', () => {
  it('ten utm_* keys on a sphere in a 300 × 300 frame: no note, the whole frame is the figure', async () => {
    const { page, errors } = await frame(300, 300);
    const utm = Array.from({ length: 10 }, (_, i) => `utm_x${i}=1`).join('&');
    await page.goto(embed(`fig=sphere&${utm}&fbclid=abc&gclid=def`));
    await page.waitForSelector('#figure[data-ready="true"]');
    const l = await layout(page);
    expect(l.note).toBe(0);
    expect(l.figure).toBe(300);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('80 unknown keys on a 640 × 480 surface: one line saying 80, the list on demand over the figure', async () => {
    const { page, errors } = await frame(640, 480);
    const keys = Array.from({ length: 80 }, (_, i) => `key${i}=1`).join('&');
    await page.goto(embed(`fig=surface&${keys}`));
    await page.waitForSelector('#figure[data-ready="true"]');
    const closed = await layout(page);
    expect(closed.line).toBe(
      'Note: 80 URL parameters corrected or ignored: unknown parameter "key0" ignored; …',
    );
    expect(closed.note).toBeLessThanOrEqual(48);
    expect(closed.figure).toBeGreaterThanOrEqual(480 - 48);
    await page.click('.url-note summary');
    const open = await layout(page);
    expect(open.figure).toBe(closed.figure);
    expect(open.note).toBe(closed.note);
    // The list is shown, inside the frame, over the figure, and scrolls.
    const list = await page.locator('.url-note ul').evaluate((ul) => {
      const r = ul.getBoundingClientRect();
      return {
        top: r.top,
        bottom: r.bottom,
        items: ul.children.length,
        scrolls: ul.scrollHeight > ul.clientHeight,
      };
    });
    expect(list.top).toBeGreaterThanOrEqual(0);
    expect(list.bottom).toBeLessThanOrEqual(480 - open.note + 1);
    expect(list).toMatchObject({ items: 21, scrolls: true });
    expect(open.text).toContain('… and 60 more');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a 43 kB URL on an embed: a bounded note, and the figure keeps its frame', async () => {
    const { page, errors } = await frame(300, 300);
    const url = embed(`fig=sphere&${HUGE}`);
    expect(url.length).toBeGreaterThan(43_000);
    await page.goto(url);
    await page.waitForSelector('#figure[data-ready="true"]');
    const l = await layout(page);
    expect(l.line).toMatch(/^Note: 1000 URL parameters corrected or ignored: /);
    expect(l.text.length).toBeLessThan(3000);
    expect(l.note).toBeLessThanOrEqual(48);
    expect(l.figure).toBeGreaterThanOrEqual(0.8 * l.frame);
    expect(errors).toEqual([]);
    await page.close();
  });

  for (const [width, height] of [
    [1200, 900],
    [375, 700],
  ] as const)
    it(`a 43 kB URL on the article (${width} px): the note is one line in the settings panel`, async () => {
      const { page, errors } = await frame(width, height);
      await page.goto(new URL(`index.html?${HUGE}`, inject('baseUrl')).href);
      const note = page.locator('#url-notes .url-note');
      await note.waitFor();
      expect(await note.locator('summary').textContent()).toMatch(/^Note: 1000 URL parameters/);
      expect((await note.boundingBox())?.height).toBeLessThanOrEqual(48);
      expect(((await note.textContent()) ?? '').length).toBeLessThan(3000);
      // Opened, the list scrolls within a few lines.
      await note.locator('summary').click();
      expect((await page.locator('#url-notes').boundingBox())?.height).toBeLessThanOrEqual(48 + 16 * 14);
      expect(errors).toEqual([]);
      await page.close();
    });
});
