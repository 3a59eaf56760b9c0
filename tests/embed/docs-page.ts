/**
 * A docs author's page on another origin than the site's (the browser tests' embed server): a second
 * local server, on its own port, serving the pages a test gives it under a policy that lets scripts and
 * frames come only from the site and allows no inline script or style.
 */
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll } from 'vitest';

/** The docs pages' stylesheet (no inline style: the policy forbids it). */
const STYLES = 'main { width: 600px } iframe { display: block }';

/** The docs server: `serve` publishes a page's body and returns its address. */
export interface DocsServer {
  serve(name: string, body: string): string;
}

/** Starts the docs server before the file's tests (for the site at `baseUrl`) and stops it after. */
export function useDocsServer(baseUrl: () => string): () => DocsServer {
  const pages = new Map<string, string>();
  let server: Server | undefined;
  let origin = '';
  beforeAll(async () => {
    const site = new URL(baseUrl()).origin;
    server = createServer((req, res) => {
      if (req.url === '/docs/docs.css')
        return void res.writeHead(200, { 'Content-Type': 'text/css' }).end(STYLES);
      if (req.url === '/favicon.ico') return void res.writeHead(204).end();
      const body = pages.get(req.url ?? '');
      if (body === undefined) return void res.writeHead(404).end();
      res.writeHead(200, {
        'Content-Type': 'text/html; charset=utf-8',
        'Content-Security-Policy': `default-src 'self'; script-src ${site}; frame-src ${site}`,
      });
      res.end(
        `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>docs</title><link rel="stylesheet" href="/docs/docs.css"></head><body>${body}</body></html>`,
      );
    });
    await new Promise<void>((resolve) => server!.listen(0, '127.0.0.1', resolve));
    origin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
  });
  afterAll(async () => {
    await new Promise((resolve) => server?.close(resolve));
  });
  return () => ({
    serve(name, body) {
      pages.set(`/docs/${name}`, body);
      return `${origin}/docs/${name}`;
    },
  });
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
