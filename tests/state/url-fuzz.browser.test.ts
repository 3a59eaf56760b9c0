/**
 * The URL fuzz: generated embed and article URLs (tests/support/url-fuzz.ts), loaded one after another in
 * one page. Each must become ready in time with no page or console error and no dialog, inject nothing
 * (no element or attribute from the URL, no script run), leave Object.prototype untouched, give the note
 * it should (one line with the count, none for a clean URL) and leave the figure most of its frame.
 * FUZZ_N and FUZZ_SEED choose other URLs (`npm run fuzz -- --n 5000 --seed 7`).
 */
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, inject, it } from 'vitest';
import { FIGURE_NAMES, figureRow } from '../../src/figures/registry.ts';
import { collectErrors, useBrowser } from '../support/browser.ts';
import { serveWithoutQuery } from '../support/long-url.ts';
import { fuzzCases, INJECTED_ATTR, INJECTED_TAG, POLLUTED, RAN, type FuzzCase } from '../support/url-fuzz.ts';

const N = Number(process.env.FUZZ_N ?? 200);
const SEED = Number(process.env.FUZZ_SEED ?? 15);
const BATCH = 40;
/** Pages loading cases side by side. */
const TABS = 2;
/** The embed's frame (a docs author's small iframe) and the article's window. */
const FRAME = { width: 400, height: 300 };
const ARTICLE = { width: 1100, height: 800 };

const browser = useBrowser();

/** What a loaded page shows, read inside it. */
interface Report {
  ran: boolean;
  injected: string[];
  scripts: string[];
  proto: string[];
  polluted: boolean;
  noteCount: number;
  noteLine: string;
  noteHeight: number;
  figureHeight: number;
  frameHeight: number;
  shown: string;
}

function read(page: Page): Promise<Report> {
  return page.evaluate(
    ({ ran, tag, attr, polluted }) => {
      const injected: string[] = [];
      for (const el of document.querySelectorAll('*')) {
        const name = el.tagName.toLowerCase();
        // The embedding guide's own live example (a fixed src, whatever the URL) is the page's, not the URL's.
        const guide = name === 'iframe' && el.closest('#embed-element-docs') !== null;
        const example = guide && el.getAttribute('src')?.endsWith('/embed.html?fig=fcurve&theme=light');
        if (name === tag || name === 'img' || (name === 'iframe' && !example)) injected.push(name);
        for (const a of el.attributes)
          if (a.name === attr || a.name.startsWith('on')) injected.push(`${name}[${a.name}]`);
      }
      const note = document.querySelector('.url-note');
      const line = note?.querySelector('summary')?.textContent ?? '';
      const count = !note ? 0 : Number(/^Note: (\d+) URL parameters/.exec(line)?.[1] ?? 1);
      const body = document.querySelector('#figure > .figure-body');
      return {
        ran: ran in window,
        injected,
        scripts: [...document.scripts].map((s) => (s.src ? new URL(s.src).pathname : 'inline')),
        proto: Object.getOwnPropertyNames(Object.prototype).sort(),
        polluted: polluted in {} || polluted in Object.prototype || 'polluted' in {},
        noteCount: count,
        noteLine: line,
        noteHeight: note?.getBoundingClientRect().height ?? 0,
        figureHeight: body?.getBoundingClientRect().height ?? 0,
        frameHeight: innerHeight,
        shown: body?.getAttribute('aria-label') ?? '',
      };
    },
    { ran: RAN, tag: INJECTED_TAG, attr: INJECTED_ATTR, polluted: POLLUTED },
  );
}

/** What is wrong with the page a case left, or nothing. */
function problems(c: FuzzCase, r: Report, proto: string[], errors: string[], dialogs: number): string[] {
  const out: string[] = [];
  if (r.ran) out.push('a script from the URL ran');
  if (r.injected.length > 0) out.push(`injected: ${r.injected.join(', ')}`);
  // The site's own scripts: its bundles, the <renh-figure> element the embedding guide loads, and the
  // classic script that explains a page opened from disk.
  const own = (s: string) => s.startsWith('/assets/') || s === '/renh-figure.js' || s === '/file-note.js';
  if (!r.scripts.every(own)) out.push(`scripts: ${r.scripts.join(', ')}`);
  if (r.proto.join() !== proto.join() || r.polluted) out.push('Object.prototype changed');
  if (r.noteCount !== c.notes)
    out.push(`${r.noteCount} notes shown ("${r.noteLine.slice(0, 80)}"), ${c.notes} due`);
  // One line of note at most (14 px text, its padding and border): the rest of the frame is the figure's.
  if (r.noteHeight > 48) out.push(`the note is ${r.noteHeight} px high`);
  if (c.page === 'embed' && r.figureHeight < 0.8 * r.frameHeight)
    out.push(`the figure has ${r.figureHeight} of ${r.frameHeight} px`);
  if (c.fig && !r.shown.startsWith(figureRow(c.fig).title))
    out.push(`not ${c.fig}: "${r.shown.slice(0, 60)}"`);
  if (errors.length > 0) out.push(`errors: ${errors.join(' | ').slice(0, 300)}`);
  if (dialogs > 0) out.push(`${dialogs} dialogs`);
  return out;
}

/** Where a case's page is: the URL the browser is given (its query never reaches the server). */
const url = (c: FuzzCase) =>
  new URL(`${c.page === 'embed' ? 'embed.html' : 'index.html'}${c.query}`, inject('baseUrl')).href;

/** A page that loads cases one after another, with what it collects (emptied before each case). */
interface Tab {
  page: Page;
  errors: string[];
  dialogs: number;
}

async function openTab(): Promise<Tab> {
  const page = await browser().context.newPage();
  const tab: Tab = { page, errors: collectErrors(page), dialogs: 0 };
  page.on('dialog', (d) => {
    tab.dialogs++;
    void d.dismiss();
  });
  // A 20 kB value makes a URL longer than a server takes.
  await serveWithoutQuery(page);
  return tab;
}

/** Loads case `c` in `tab`; returns what is wrong with the page it leaves (nothing: an empty list). */
async function check(tab: Tab, c: FuzzCase, proto: string[]): Promise<string[]> {
  const { page } = tab;
  tab.errors.length = 0;
  tab.dialogs = 0;
  try {
    await page.setViewportSize(c.page === 'embed' ? FRAME : ARTICLE);
    await page.goto(url(c));
    // The embed is ready when its figure is drawn; the article when its controls and numbers are filled
    // (its figures are drawn as they scroll into view).
    await page.waitForSelector(
      c.page === 'embed' ? '#figure[data-ready="true"]' : 'output[data-live]:not(:empty)',
      { timeout: 30_000 },
    );
    return problems(c, await read(page), proto, tab.errors, tab.dialogs);
  } catch (err) {
    return [`not ready: ${String(err).split('\n')[0]}`];
  }
}

describe(`URL fuzz: ${N} URLs from seed ${SEED}`, () => {
  const cases = fuzzCases(N, SEED);
  const tabs: Tab[] = [];
  let proto: string[] = [];
  beforeAll(async () => {
    for (let k = 0; k < TABS; k++) tabs.push(await openTab());
    const page = tabs[0]?.page as Page;
    await page.goto(new URL('embed.html?fig=table1', inject('baseUrl')).href);
    await page.waitForSelector('#figure[data-ready="true"]');
    proto = await page.evaluate(() => Object.getOwnPropertyNames(Object.prototype).sort());
  });

  if (N >= 200)
    it('the cases hold every figure, clean and hostile URLs, both pages and 20 kB values', () => {
      const figs = new Set(cases.map((c) => c.fig));
      expect(FIGURE_NAMES.filter((f) => !figs.has(f))).toEqual([]);
      expect(cases.filter((c) => c.notes === 0).length).toBeGreaterThan(N / 4);
      expect(cases.filter((c) => c.page === 'article').length).toBeGreaterThan(N / 20);
      expect(cases.filter((c) => c.query.length > 20_000).length).toBeGreaterThan(N / 20);
    });

  for (let start = 0; start < N; start += BATCH) {
    const batch = cases.slice(start, start + BATCH);
    it(`URLs ${start}–${start + batch.length - 1}`, { timeout: 60_000 + batch.length * 15_000 }, async () => {
      const failures: string[] = [];
      const queue = [...batch.entries()];
      await Promise.all(
        tabs.map(async (tab) => {
          for (let next = queue.shift(); next; next = queue.shift()) {
            const [k, c] = next;
            const found = await check(tab, c, proto);
            if (found.length > 0)
              failures.push(
                `#${start + k} ${c.page}${c.query.slice(0, 200)}${c.query.length > 200 ? '…' : ''}\n  ${found.join('\n  ')}`,
              );
          }
        }),
      );
      expect(failures, `replay: npm run fuzz -- --n ${N} --seed ${SEED}`).toEqual([]);
    });
  }
});
