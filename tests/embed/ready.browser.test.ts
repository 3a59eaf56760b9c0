/**
 * Ready wherever it is: a docs page on another origin with every figure in a column of iframes, most of
 * them below the fold, gets every figure's renh:ready without scrolling; and the messages say what the
 * parent needs (the parameters in force, the notes, an error for a request that was not met).
 */
import { describe, expect, inject, it } from 'vitest';
import { FIGURE_NAMES } from '../../src/figures/registry.ts';
import { collectErrors, useBrowser } from '../browser/browser.ts';
import { received, recordMessages, useDocsServer, type Received } from './docs-page.ts';

const browser = useBrowser();
const docs = useDocsServer(() => inject('baseUrl'));

/** Waits (polling, up to `ms`) until `done` holds for the recorded messages; returns them. */
async function waitFor(page: import('playwright-core').Page, done: (m: Received[]) => boolean, ms: number) {
  const until = Date.now() + ms;
  for (;;) {
    const msgs = await received(page);
    if (done(msgs) || Date.now() > until) return msgs;
    await page.waitForTimeout(250);
  }
}

const frame = (base: string, query: string) =>
  `<iframe src="${new URL(`embed.html?${query}`, base).href.replace(/&/g, '&amp;')}" width="640" height="480"></iframe>`;

describe('embedded figures on another origin', () => {
  it('every figure posts renh:ready within 20 s, most of them below the fold, without scrolling', async () => {
    const base = inject('baseUrl');
    const page = await browser().context.newPage();
    const errors = collectErrors(page);
    await recordMessages(page);
    const url = docs().serve('p1.html', FIGURE_NAMES.map((f) => frame(base, `fig=${f}`)).join(''));
    // Loading seventeen frames' documents on a loaded machine can take longer than goto's default 30 s.
    await page.goto(url, { timeout: 120_000 });
    const below = await page.evaluate(
      () =>
        [...document.querySelectorAll('iframe')].filter((f) => f.getBoundingClientRect().top > innerHeight)
          .length,
    );
    expect(below).toBeGreaterThan(FIGURE_NAMES.length / 2);
    // Counted from the moment the page has loaded its frames' documents.
    const msgs = await waitFor(
      page,
      (m) => m.filter((x) => x.data.type === 'renh:ready').length >= FIGURE_NAMES.length,
      20_000,
    );
    const ready = msgs.filter((m) => m.data.type === 'renh:ready');
    expect(ready.map((m) => m.data.fig).sort()).toEqual([...FIGURE_NAMES].sort());
    expect(ready.map((m) => m.frame).sort((a, b) => a - b)).toEqual(FIGURE_NAMES.map((_, k) => k));
    expect(await page.evaluate(() => scrollY)).toBe(0);
    expect(msgs.filter((m) => m.data.type === 'renh:error')).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('renh:ready carries the parameters in force after clamping and the notes; a broken request posts renh:error', async () => {
    const base = inject('baseUrl');
    const page = await browser().context.newPage();
    await recordMessages(page);
    const url = docs().serve(
      'p2.html',
      frame(base, 'fig=surface&le=999&r=20&view=heatmap') +
        frame(base, 'fig=nope') +
        frame(base, 'fig=table2&f=2'),
    );
    await page.goto(url);
    const msgs = await waitFor(
      page,
      (m) => m.filter((x) => x.data.type === 'renh:ready').length >= 3,
      60_000,
    );
    const of = (k: number, type: string) =>
      msgs.filter((m) => m.frame === k && m.data.type === type).map((m) => m.data);
    const [clamped] = of(0, 'renh:ready');
    expect(clamped?.fig).toBe('surface');
    expect(clamped?.params).toMatchObject({
      le: 180,
      r: 20,
      f: 4,
      nl: false,
      view: 'heatmap',
      theme: 'auto',
      pad: 4,
    });
    expect(clamped?.notes?.join(' ')).toContain('le=999 is outside 0–180°');
    expect(of(0, 'renh:error')[0]?.message).toContain('le=999');
    // An unknown figure: the error names it, then the fallback figure is ready (its note in the notes).
    expect(of(1, 'renh:error')[0]).toMatchObject({ fig: 'nope' });
    expect(of(1, 'renh:error')[0]?.message).toContain('Unknown figure "nope"');
    expect(of(1, 'renh:ready')[0]?.fig).toBe('sphere');
    expect(of(1, 'renh:ready')[0]?.notes?.join(' ')).toContain('fig="nope"');
    expect(of(1, 'renh:ready')[0]?.params).toMatchObject({ size: 'auto' });
    // A request met as asked: no error, no notes.
    expect(of(2, 'renh:error')).toEqual([]);
    expect(of(2, 'renh:ready')[0]).toEqual({
      type: 'renh:ready',
      fig: 'table2',
      params: { f: 2, theme: 'auto', pad: 4 },
      notes: [],
    });
    await page.close();
  });
});
