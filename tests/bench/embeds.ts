/**
 * The docs author's page: every figure as a <renh-figure> on a page of another origin (a second local
 * server). Prints the time until every element has dispatched `ready` (no budget: it is reported) and the
 * JavaScript the docs page loads itself, gzip-compressed (goal: renh-figure.js under 3 kB).
 */
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { gzipSync } from 'node:zlib';
import { FIGURE_NAMES } from '../../src/figures/names.ts';
import { withSite } from './site-server.ts';

const GOAL_BYTES = 3 * 1024;

/** Runs the benchmark `runs` times; resolves whether the element met its size goal. */
export async function benchEmbeds(runs = 3): Promise<boolean> {
  return withSite(async (baseUrl, browser) => {
    const script = new URL('renh-figure.js', baseUrl).href;
    const body = FIGURE_NAMES.map((f) => `<renh-figure fig="${f}"></renh-figure>`).join('\n');
    const html = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>docs</title><script type="module" src="${script}"></script></head><body>${body}</body></html>`;
    const server = createServer((req, res) => {
      if (req.url !== '/docs/') return void res.writeHead(req.url === '/favicon.ico' ? 204 : 404).end();
      res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8' }).end(html);
    });
    await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
    const docs = `http://127.0.0.1:${(server.address() as AddressInfo).port}/docs/`;
    try {
      const times: number[] = [];
      let parentJs = 0;
      for (let k = 0; k < runs; k++) {
        const page = await browser.context.newPage();
        const own: Promise<number>[] = [];
        // The scripts the docs page itself loads (its frames' own scripts are the embed page's business).
        page.on('response', (res) => {
          if (res.frame() === page.mainFrame() && res.request().resourceType() === 'script')
            own.push(res.body().then((b) => gzipSync(b).length));
        });
        await page.addInitScript((n: number) => {
          const start = performance.now();
          let ready = 0;
          (window as unknown as { __all: Promise<number> }).__all = new Promise((done) =>
            addEventListener(
              'ready',
              (e) => {
                if ((e.target as Element).localName === 'renh-figure' && ++ready === n)
                  done(performance.now() - start);
              },
              true,
            ),
          );
        }, FIGURE_NAMES.length);
        await page.goto(docs);
        times.push(await page.evaluate(() => (window as unknown as { __all: Promise<number> }).__all));
        parentJs = (await Promise.all(own)).reduce((a, b) => a + b, 0);
        await page.close();
      }
      times.sort((a, b) => a - b);
      const median = times[times.length >> 1] as number;
      console.log(
        `  ${FIGURE_NAMES.length} <renh-figure> on a cross-origin page, every one ready: median ${median.toFixed(0)} ms, ` +
          `best ${(times[0] as number).toFixed(0)} ms (${runs} loads; reported, no budget)`,
      );
      console.log(
        `  JS the docs page loads itself (renh-figure.js), gzip: ${parentJs} B (goal < ${GOAL_BYTES} B)`,
      );
      return parentJs > 0 && parentJs < GOAL_BYTES;
    } finally {
      await new Promise((resolve) => server.close(resolve));
    }
  });
}
