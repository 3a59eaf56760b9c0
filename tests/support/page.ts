/**
 * The page fixture of the browser tests: `it('…', async ({ page, errors }) => …)` gets a fresh page in a
 * fresh context, with its console errors and uncaught exceptions collected in `errors` from the start;
 * after the test the page's context is closed and the test fails if any error was collected (a test
 * that expects one removes it from `errors`). Pages come from the run's shared Chromium, or, in a
 * describe block that calls `it.override('browserArgs', [...flags])`, from a Chromium of its own
 * launched with those flags (once per file and set of flags).
 */
import { chromium, type Browser as PwBrowser, type BrowserContext } from 'playwright-core';
import { inject, test } from 'vitest';
import { CHROMIUM_ARGS, VIEWPORT, findChromium } from './browser.ts';

/** The browsers a test file has opened, by their extra flags ('' for the shared one). */
class Browsers {
  private readonly open = new Map<string, Promise<PwBrowser>>();

  /** A fresh context in the browser for `extraArgs`, connecting or launching it on first use. */
  async context(extraArgs: readonly string[]): Promise<BrowserContext> {
    const key = extraArgs.join(' ');
    let browser = this.open.get(key);
    if (!browser) {
      browser =
        extraArgs.length === 0
          ? chromium.connect(inject('chromiumEndpoint'))
          : findChromium().then(({ path }) =>
              chromium.launch({
                executablePath: path,
                headless: true,
                args: [...CHROMIUM_ARGS, ...extraArgs],
              }),
            );
      this.open.set(key, browser);
    }
    return (await browser).newContext({ viewport: VIEWPORT });
  }

  async close(): Promise<void> {
    await Promise.all([...this.open.values()].map(async (b) => (await b).close()));
  }
}

/** One line per error, for the failure message. */
const listed = (errors: readonly string[]) => errors.map((e) => `  ${e.split('\n')[0]}`).join('\n');

/** `it` with the `page`, `errors` and `browserArgs` fixtures (see the file's header). */
export const it = test
  // eslint-disable-next-line no-empty-pattern -- vitest reads a fixture's dependencies from this pattern
  .extend('browsers', { scope: 'file' }, ({}, { onCleanup }) => {
    const browsers = new Browsers();
    onCleanup(() => browsers.close());
    return browsers;
  })
  .extend('browserArgs', [] as string[])
  .extend('errors', () => [] as string[])
  .extend('page', async ({ browsers, browserArgs, errors }, { onCleanup }) => {
    const context = await browsers.context(browserArgs);
    const page = await context.newPage();
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(m.text());
    });
    page.on('pageerror', (e) => errors.push(String(e)));
    onCleanup(async () => {
      const seen = [...errors];
      await context.close();
      if (seen.length > 0) throw new Error(`the page logged ${seen.length} error(s):\n${listed(seen)}`);
    });
    return page;
  });
