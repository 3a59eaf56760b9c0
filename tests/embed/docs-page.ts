/**
 * A docs author's page on another origin than the site's (the browser tests' embed server): the test's
 * browser serves it itself (page.route), at http://localhost:<port + 1>/docs/, with a policy that lets
 * scripts come only from the site and allows no inline script or style.
 */
import type { Page } from 'playwright-core';

/** The docs page's address for a site at `baseUrl` (another origin: another host and port). */
export function docsUrl(baseUrl: string, name = 'page.html'): string {
  const site = new URL(baseUrl);
  return `http://localhost:${Number(site.port) + 1}/docs/${name}`;
}

/** Serves `body` (HTML inside <body>) as the docs page `docsUrl(baseUrl, name)`; returns its address. */
export async function serveDocsPage(
  page: Page,
  baseUrl: string,
  body: string,
  name = 'page.html',
): Promise<string> {
  const url = docsUrl(baseUrl, name);
  const site = new URL(baseUrl).origin;
  await page.route(url, (route) =>
    route.fulfill({
      contentType: 'text/html',
      headers: { 'Content-Security-Policy': `default-src 'self'; script-src ${site}; frame-src ${site}` },
      body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>docs</title></head><body>${body}</body></html>`,
    }),
  );
  return url;
}

/** A renh:* message the docs page received, with the frame it came from (its index among the iframes). */
export interface Received {
  frame: number;
  data: { type: string; fig: string; params?: Record<string, unknown>; notes?: string[]; message?: string };
}

/** Starts recording, on the docs page, every renh:* message from its iframes (call before navigating). */
export async function recordMessages(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const log: unknown[] = [];
    (window as unknown as { __renh: unknown[] }).__renh = log;
    addEventListener('message', (e: MessageEvent) => {
      const frames = [...document.querySelectorAll('iframe')];
      const frame = frames.findIndex((f) => f.contentWindow === e.source);
      const data = e.data as { type?: unknown };
      if (typeof data?.type === 'string' && data.type.startsWith('renh:')) log.push({ frame, data });
    });
  });
}

/** The renh:* messages recorded so far. */
export function received(page: Page): Promise<Received[]> {
  return page.evaluate(() => (window as unknown as { __renh: Received[] }).__renh);
}
