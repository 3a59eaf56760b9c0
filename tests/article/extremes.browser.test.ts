/**
 * The article at every edge of the parameter table: each parameter it reads set, through the page's own
 * controls, to its minimum, its maximum and back to its default (each value of a switch or a choice).
 * Every live number then shows what LIVE computes for that state (a number, or a sentence saying why
 * there is none), and every figure stays drawn: no "could not be drawn" message, no NaN, no console error.
 */
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, inject, it } from 'vitest';
import { LIVE } from '../../src/article/live.ts';
import { defaultState, PARAMS, type ParamName, type State } from '../../src/state/params.ts';
import { formatParams } from '../../src/state/url.ts';
import { collectErrors, useBrowser } from '../support/browser.ts';
import { scrollArticle } from '../support/scroll-article.ts';
import { ARTICLE_READS } from '../support/url-fuzz.ts';

const browser = useBrowser();

/** The values a parameter is swept through, ending at its default. */
function sweep(name: ParamName): unknown[] {
  const p = PARAMS[name];
  if (p.kind === 'number') return [p.min, p.max, p.default];
  if (p.kind === 'boolean') return [!p.default, p.default];
  return [...p.choices.filter((c) => c !== p.default), p.default];
}

/** Sets `name` to `value` through the first control for it on the page (Figure 5's view: its toggle). */
async function set(page: Page, name: ParamName, value: unknown): Promise<void> {
  const p = PARAMS[name];
  if (name === 'view') {
    const toggle = page.getByRole('button', { name: value === 'heatmap' ? /2-D heatmap/ : /3-D surface/ });
    await toggle.first().click();
  } else if (p.kind === 'number') {
    await page
      .getByRole('spinbutton', { name: `${p.label} value`, exact: true })
      .first()
      .fill(String(value));
  } else if (p.kind === 'boolean') {
    await page
      .getByRole('checkbox', { name: p.label, exact: true })
      .first()
      .setChecked(value === true);
  } else {
    await page.getByRole('combobox', { name: p.label, exact: true }).first().selectOption(String(value));
  }
}

/**
 * The setting under which `name` applies (its control is disabled otherwise): for the eye distance a near
 * eye, for the light distance a point light; nothing for the others.
 */
function context(name: ParamName): Partial<Record<ParamName, unknown>> {
  const p = PARAMS[name];
  const rule = 'inactive' in p ? p.inactive : undefined;
  if (!rule) return {};
  const other = PARAMS[rule.param as ParamName];
  const choices = other.kind === 'choice' ? other.choices : [];
  return { [rule.param]: choices.find((c) => c !== rule.value) };
}

/** Every live number's text on the page, by its name. */
function liveTexts(page: Page): Promise<[string, string][]> {
  return page.$$eval('output[data-live]', (els) =>
    els.map((el): [string, string] => [(el as HTMLElement).dataset.live ?? '', el.textContent ?? '']),
  );
}

describe('the article at the edges of the parameter table', () => {
  let page: Page;
  let errors: string[] = [];
  beforeAll(async () => {
    page = await browser().context.newPage();
    errors = collectErrors(page);
    await scrollArticle(page, new URL('index.html', inject('baseUrl')).href);
  });

  for (const name of ARTICLE_READS)
    it(`${name}: ${sweep(name).map(String).join(', ')}`, { timeout: 300_000 }, async () => {
      const ctx = context(name);
      for (const [n, v] of Object.entries(ctx)) await set(page, n as ParamName, v);
      for (const value of sweep(name)) {
        const state = { ...defaultState(), ...ctx, [name]: value } as State;
        await set(page, name, value);
        // The control reached the state: the URL, a view of it, says so.
        await expect.poll(() => new URL(page.url()).search).toBe(formatParams(state, ARTICLE_READS));
        // The numbers of this state (the slow ones come after the page is idle), each as LIVE computes it.
        const want = Object.fromEntries(Object.entries(LIVE).map(([key, live]) => [key, live.text(state)]));
        await expect
          .poll(async () => (await liveTexts(page)).filter(([key, text]) => text !== want[key]), {
            timeout: 60_000,
            message: `${name}=${String(value)}: live numbers that differ from LIVE's`,
          })
          .toEqual([]);
        for (const [, text] of await liveTexts(page)) expect(text).not.toMatch(/—|NaN|Infinity|^$/);
        // The figures have redrawn (a draw is one animation frame, a Plotly redraw a few) and say nothing bad.
        await page.waitForTimeout(1000);
        const figures = await page.$$eval('[data-figure]', (els) =>
          els.map((el) => ({
            name: (el as HTMLElement).dataset.figure,
            ready: (el as HTMLElement).dataset.ready,
            messages: [...el.querySelectorAll('.figure-message')].map((m) => m.textContent),
            nan: /NaN|Infinity/.test(el.textContent ?? ''),
          })),
        );
        expect(
          figures.filter((f) => f.ready !== 'true' || f.messages.length > 0 || f.nan),
          `${name}=${String(value)}`,
        ).toEqual([]);
        expect(errors, `${name}=${String(value)}`).toEqual([]);
      }
      for (const n of Object.keys(ctx)) await set(page, n as ParamName, defaultState()[n as ParamName]);
    });
});
