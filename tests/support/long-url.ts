/**
 * URLs longer than a server takes (Node's HTTP server, vite preview, refuses request heads over 16 kB):
 * the browser keeps the URL it is given, and the server is asked for the page without its query, which
 * only the page itself reads.
 */
import type { Page } from 'playwright-core';

/** Routes `page`'s requests for embed.html and index.html to the same pages without their query. */
export async function serveWithoutQuery(page: Page): Promise<void> {
  await page.route(
    (u) => u.search !== '' && /\/(embed|index)\.html$/.test(u.pathname),
    async (route) => {
      const bare = new URL(route.request().url());
      bare.search = '';
      await route.fulfill({ response: await route.fetch({ url: bare.href }) });
    },
  );
}
